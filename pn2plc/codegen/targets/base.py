"""What a code target is: its dialect's traits as class-level flags, and how it writes files.

A target is a subclass of :class:`Target` that sets the flags where its dialect
differs from the base (CODESYS-flavoured IEC 61131-3 with the OOP extensions)
and implements :meth:`Target.emit`; ``@register`` makes it a choice of every
command (``generate``, ``verify``, ``simulate`` and the closed loop read the
registry, none keeps its own list).
"""

from __future__ import annotations

from typing import ClassVar

from pn2plc.errors import Pn2plcError

OOP, FLAT = "oop", "flat"


class Target:
    name: ClassVar[str]
    help: ClassVar[str] = ""  # one line for the command line's help
    # Dialect traits ------------------------------------------------------------------
    oop: ClassVar[bool] = True  # methods, interfaces, EXTENDS, POINTER TO: the oop style is possible
    pointer_operator: ClassVar[str] = "ADR"  # how a pointer binding takes an instance's address
    pointer_type: ClassVar[str] = "POINTER TO"  # how a pointer pin is typed (REF_TO in ed. 3)
    bindings: ClassVar[str] = "pointer"  # pointer | in_out: how an instance binding (FIL1: {silo: S1})
    #                            is written: a pointer pin set to the bound instance's address, or a
    #                            VAR_IN_OUT of the bound FB type passed at every call of the FB that binds
    pointer_initialisers: ClassVar[bool] = True  # pointer bindings may sit in instance initialisers;
    #                                              else the program assigns them every scan
    fb_arrays: ClassVar[bool] = True  # ARRAY OF <FB type>; else one TON variable per timed transition
    vendor_pins: ClassVar[bool] = True  # standard FB pins spelled CODESYS' way
    service_form: ClassVar[str | None] = "st"  # body form of shipped service FBs: sfc | st; None: the
    #                                            service library needs OOP, its FB types stay external
    container: ClassVar[str] = "st-files"  # xml | st-files (one per POU) | st-file (one for the project)
    #                                        | tc-objects (one TwinCAT object file per POU, interface, type)
    identifier_limit: ClassVar[int | None] = None  # longest identifier the target's tools document
    configuration: ClassVar[bool] = False  # the output carries a CONFIGURATION/RESOURCE/TASK
    reserved: ClassVar[tuple] = ()  # project-scope names the output declares besides the POUs

    @classmethod
    def printer(cls):
        """How statements are written: pn2plc.codegen.printer.StPrinter, or a subclass that
        overrides the methods of the nodes whose syntax differs (imported here, so that
        reading the registry stays cheap)."""
        from pn2plc.codegen.printer import StPrinter

        return StPrinter

    @classmethod
    def styles(cls) -> tuple:
        return (OOP, FLAT) if cls.oop else (FLAT,)

    @classmethod
    def default_style(cls) -> str:
        return cls.styles()[0]

    @classmethod
    def scalar_timers(cls) -> bool:
        return not cls.fb_arrays

    @classmethod
    def check(cls, style: str) -> None:
        if style not in cls.styles():
            raise Pn2plcError(f"the {cls.name} target has no OOP extensions: use --style flat" if style == OOP
                              else f"the {cls.name} target has no {style} style")

    @classmethod
    def emit(cls, project, plan, options) -> tuple[dict, str, int]:
        """({file name: bytes}, file of the program, file line of its body's line 1)."""
        raise NotImplementedError

    @classmethod
    def mapping_extra(cls, plan, options) -> dict:
        """Keys this target adds to mapping.json after ``instances``: the configuration's names."""
        if not cls.configuration:
            return {}
        names = configuration_of(plan, options)
        names.pop("program")
        return {"configuration": names}

    @classmethod
    def warnings(cls, plan) -> tuple:
        """What the user should hear about this target's output for ``plan``."""
        return ()

    @classmethod
    def check_plan(cls, plan) -> None:
        """Refuse what the target cannot write for this net (a located Pn2plcError)."""


# The configuration of the targets that write one (``configuration`` True): one resource, one cyclic
# task of interval ``--dt``, one instance of the program. Project-scope names, so the plan reserves them.
CONFIGURATION_NAMES = {"configuration": "PN_CONFIGURATION", "resource": "PN_RESOURCE", "task": "PN_TASK",
                       "instance": "PN_PROGRAM"}


def configuration_of(plan, options) -> dict:
    """The names of the configuration, the task interval as an IEC literal and the program type."""
    from pn2plc.model import format_duration

    return {**CONFIGURATION_NAMES, "interval": format_duration(options.dt_ms), "program": plan.program}


_REGISTRY: dict[str, type[Target]] = {}


def register(target: type[Target]) -> type[Target]:
    if target.name in _REGISTRY:
        raise ValueError(f"target {target.name!r} registered twice")
    _REGISTRY[target.name] = target
    return target


def target_names() -> tuple:
    return tuple(_REGISTRY)


def get(name: str) -> type[Target]:
    try:
        return _REGISTRY[name]
    except KeyError:
        raise Pn2plcError(f"unknown target {name!r} (expected {', '.join(_REGISTRY)})") from None


def closed_loop_targets() -> tuple:
    """Targets whose output carries the shipped service FBs, so a plant can be run against it."""
    return tuple(name for name, target in _REGISTRY.items() if target.service_form is not None)
