"""The FB library: specs found by type name, their dependencies, instance parameters.

A library is a list of folders; every ``*.yaml`` file in them (one level of
sub-folders included) is one spec whose ``name`` is its type. The shipped
library is ``library/services``, ``library/silos`` and ``library/warehouse``; a project adds its own
folders in front (earlier folders win).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from pn2plc import iec
from pn2plc.errors import ModelError, Pn2plcError
from pn2plc.resources import library_dir
from pn2plc.model.handshakes import PROGRAM_KEYS
from pn2plc.services.build import build_interface, build_pou
from pn2plc.services.spec import FbSpec, load_spec, st_literal


def default_folders() -> list[Path]:
    root = library_dir()
    return [root / "services", root / "silos", root / "warehouse"]


class Library:
    def __init__(self, folders=None):
        self.folders = [Path(f) for f in (folders if folders is not None else default_folders())]
        self._files: dict[str, Path] = {}
        self._specs: dict[str, FbSpec] = {}
        for folder in reversed(self.folders):  # earlier folders override later ones
            if not folder.is_dir():
                raise Pn2plcError("library folder not found", file=str(folder))
            for path in sorted(folder.glob("*.yaml")) + sorted(folder.glob("*/*.yaml")):
                self._files[path.stem.upper()] = path

    def names(self) -> list[str]:
        return sorted(self.spec(k).name for k in self._files)

    def __contains__(self, name: str) -> bool:
        return name.upper() in self._files

    def spec(self, name: str) -> FbSpec:
        key = name.upper()
        if key not in self._specs:
            if key not in self._files:
                raise KeyError(name)
            spec = load_spec(self._files[key])
            if spec.name.upper() != key:
                raise spec.where.error(f"the file must be named after its type ({spec.name}.yaml)",
                                       f"function block '{spec.name}'")
            self._specs[key] = spec
        return self._specs[key]

    def dependencies(self, spec: FbSpec) -> list[str]:
        """Types ``spec`` needs declared before it: base, interfaces, the DFB it points to."""
        out = []
        if spec.extends:
            out.append(spec.extends)
        out += list(spec.implements)
        if spec.dfb is not None:
            out.append(spec.dfb.type)
        return out

    def closure(self, names) -> list[FbSpec]:
        """``names`` and everything they need, dependencies first (stable, deterministic)."""
        order: list[FbSpec] = []
        state: dict[str, str] = {}

        def visit(name, needed_by):
            key = name.upper()
            if state.get(key) == "done":
                return
            if state.get(key) == "active":
                raise Pn2plcError(f"library types depend on each other in a cycle through '{name}'")
            if key not in self._files:
                where = f" (needed by {needed_by.name})" if needed_by else ""
                error = Pn2plcError(f"unknown function block type '{name}'{where}; library types: "
                                    f"{', '.join(self.names())}")
                if needed_by is not None:
                    error.located(file=needed_by.where.file, line=needed_by.where.line,
                                  column=needed_by.where.column, element=f"function block '{needed_by.name}'")
                raise error
            state[key] = "active"
            spec = self.spec(name)
            for dep in self.dependencies(spec):
                visit(dep, spec)
            self._check_links(spec)
            state[key] = "done"
            order.append(spec)

        for n in names:
            visit(n, None)
        return order

    def _check_links(self, spec: FbSpec) -> None:
        """What a spec says about other types must hold for those types."""
        element = f"function block '{spec.name}'"
        if spec.extends:
            base = self.spec(spec.extends)
            if spec.kind == "interface":
                if base.kind != "interface":
                    raise spec.where.error(f"an interface can only extend an interface; {base.name} is not one",
                                           element)
            elif base.kind == "interface":
                raise spec.where.error(f"{base.name} is an interface: write it under 'implements'", element)
            elif spec.kind == "service" and base.kind == "service":
                raise spec.where.error(f"a service FB cannot extend the service FB {base.name} (both would "
                                       "declare an ECSFC); extend a device FB, or give the services to one FB",
                                       element)
        for name in spec.implements:
            interface = self.spec(name)
            if interface.kind != "interface":
                raise spec.where.error(f"{interface.name} is not an interface, so it cannot be implemented", element)
            have = {m.name.upper() for m in self._methods_with_bases(spec)}
            if spec.kind == "service":
                have |= {"SUSPEND", "RESET"}
            missing = [m.name for m in interface.methods if m.name.upper() not in have]
            if missing:
                raise spec.where.error(f"implements {interface.name} but has no method {', '.join(missing)}",
                                       element)
        if spec.dfb is not None and self.spec(spec.dfb.type).kind == "interface":
            raise spec.dfb.where.error(f"dfb type {spec.dfb.type} is an interface, not a function block", element)

    def data_inputs(self, spec: FbSpec) -> list:
        """The data inputs of ``spec`` and of the types it EXTENDS (a derived FB has its base's inputs)."""
        chain, seen = [], set()
        while spec is not None and spec.name.upper() not in seen:
            seen.add(spec.name.upper())
            chain.append(spec)
            spec = self.spec(spec.extends) if spec.extends and spec.extends in self else None
        return [v for s in reversed(chain) for v in s.data]

    def _methods_with_bases(self, spec: FbSpec) -> list:
        methods, seen = [], set()
        while spec is not None and spec.name.upper() not in seen:
            seen.add(spec.name.upper())
            methods += list(spec.methods)
            spec = self.spec(spec.extends) if spec.extends and spec.extends in self else None
        return methods

    def units(self, names, form: str = "sfc") -> tuple[tuple[iec.Interface, ...], tuple[iec.Pou, ...]]:
        """Interfaces and POUs for the types ``names`` (plus dependencies), ready for the emitters."""
        interfaces, pous = [], []
        for spec in self.closure(names):
            if spec.kind == "interface":
                interfaces.append(build_interface(spec))
            else:
                pous.append(build_pou(spec, form))
        return tuple(interfaces), tuple(pous)

    def is_a(self, type_name: str, base: str) -> bool:
        """``type_name`` is ``base`` or EXTENDS it (transitively)."""
        seen = set()
        while type_name and type_name.upper() not in seen:
            if type_name.upper() == base.upper():
                return True
            seen.add(type_name.upper())
            if type_name not in self:
                return False
            type_name = self.spec(type_name).extends
        return False

    def field_io(self, type_name: str) -> tuple[list, list]:
        """(inputs, outputs) of a device FB, base first: the ports the program wires to the field.

        Each entry is (name, IEC type text). INIT/INITOK/NSERVICES are events and
        counters, not field signals, and are left out.
        """
        chain = []
        name = type_name
        while name:
            chain.append(self.spec(name))
            name = chain[-1].extends
        inputs, outputs = [], []
        for spec in reversed(chain):
            inputs += [(v.name, v.type) for v in spec.inputs if v.name.upper() != "INIT"]
            outputs += [(v.name, v.type) for v in spec.outputs if v.name.upper() not in ("INITOK", "NSERVICES")]
        return inputs, outputs


@dataclass(frozen=True)
class InstanceBinding:
    """How the coordination program declares one FB instance of a net's ``instances``."""

    name: str
    type: str
    assignments: tuple[tuple[str, str], ...]  # (input, ST value) for ``NAME : TYPE(input := value, ...)``
    dfb_instance: str | None = None


def bind_instances(library: Library, instances: dict, *, file: str | None = None,
                   library_types_only: bool = False) -> list[InstanceBinding]:
    """Check a net's ``instances`` against the library and give their declarations.

    ``{FIL1: {type: FILLING, silo: S1}}`` -> ``FIL1 : FILLING(PTSILO := ADR(S1))``. A key equal
    to the FB's ``dfb.parameter`` names the DFB instance (which must be of the
    pointer's type or EXTEND it); every other key is a data input. Each refusal is a
    ModelError on the instance and its key. ``library_types_only``: instances of other
    types (external FBs, standard FBs) are left to the code generator's checks.
    """
    out = []
    for name, entry in instances.items():
        element = f"instance '{name}'"
        if not isinstance(entry, dict) or not isinstance(entry.get("type"), str):
            raise ModelError("an instance is a mapping with a 'type'", file=file, element=element)
        type_name = entry["type"]
        if type_name not in library:
            if library_types_only:
                continue
            raise ModelError(f"unknown function block type '{type_name}'; library types: "
                             f"{', '.join(library.names())}", file=file, element=element, key=("type",))
        spec = library.spec(type_name)
        data = {v.name.upper(): v for v in library.data_inputs(spec)}
        assignments, dfb_instance = [], None
        for key, value in entry.items():
            if key in PROGRAM_KEYS:  # the coordination program's (call, handshake ...), not the FB's
                continue
            if spec.dfb is not None and key.upper() == spec.dfb.parameter.upper():
                target = instances.get(value) if isinstance(value, str) else None
                if not isinstance(target, dict) or not isinstance(target.get("type"), str):
                    raise ModelError(f"{key}: '{value}' is not an instance of this net ({spec.name} points at "
                                     f"the {spec.dfb.type} it works on)", file=file, element=element, key=(key,))
                if not library.is_a(target["type"], spec.dfb.type):
                    raise ModelError(f"{key}: '{value}' is a {target['type']}, but {spec.name} works on a "
                                     f"{spec.dfb.type}", file=file, element=element, key=(key,))
                assignments.append((spec.dfb.name, f"ADR({value})"))
                dfb_instance = value
            elif key.upper() in data:
                assignments.append((data[key.upper()].name, st_literal(value)))
            else:
                allowed = ([spec.dfb.parameter] if spec.dfb else []) + [v.name for v in data.values()]
                raise ModelError(f"unknown parameter '{key}' for {spec.name}; allowed: "
                                 f"{', '.join(allowed) or 'none'}", file=file, element=element, key=(key,))
        if spec.dfb is not None and dfb_instance is None:
            raise ModelError(f"{spec.name} needs '{spec.dfb.parameter}: <{spec.dfb.type} instance>': the "
                             f"{spec.dfb.type} it works on", file=file, element=element, key=("type",))
        out.append(InstanceBinding(name, spec.name, tuple(assignments), dfb_instance))
    return out


def codegen_catalog(library: Library | None = None) -> dict:
    """The library in the shape of ``pn2plc.codegen.library.fb_catalog()`` entries.

    Upper-case type name -> ``{inputs, outputs, bindings, kind, path}``; ``bindings``
    maps a net.yaml instance key to the FB input it sets (``silo`` -> ``PTSILO``).
    Inputs/outputs include the generated ones (REQ_<S>, <S>OK, INIT, INITOK,
    NSERVICES, SERVICE) and those inherited through EXTENDS.
    """
    library = library or Library()
    out = {}
    for name in library.names():
        spec = library.spec(name)
        if spec.kind == "interface":
            continue
        pou = build_pou(spec, "st")
        chain, base = [pou], spec.extends
        while base:
            chain.insert(0, build_pou(library.spec(base), "st"))
            base = library.spec(base).extends
        ins = [v.name for p in chain for vl in p.var_lists if vl.kind == "VAR_INPUT" for v in vl.variables]
        outs = [v.name for p in chain for vl in p.var_lists if vl.kind == "VAR_OUTPUT" for v in vl.variables]
        bindings = {spec.dfb.parameter: spec.dfb.name} if spec.dfb is not None else {}
        out[spec.name.upper()] = {"inputs": ins, "outputs": outs, "bindings": bindings, "kind": spec.kind,
                                  "path": str(library._files[spec.name.upper()])}
    return out
