"""Options of the native executor, shared by ``verify --executor native`` and ``simulate --engine native``."""

from __future__ import annotations

from pn2plc.errors import Pn2plcError


def add_native_options(parser) -> None:
    parser.add_argument("--matiec", metavar="DIR",
                        help="the native executor's matiec build (the folder with iec2c and lib/; default "
                             "$PN2PLC_MATIEC)")
    parser.add_argument("--beremiz", metavar="DIR",
                        help="Beremiz's source folder, for the native executor of the plcopen target (default "
                             "$PN2PLC_BEREMIZ)")


def toolchain(args, targets):
    """The located toolchain; exit 2 saying what to install when a piece is missing."""
    from pn2plc.native import locate
    from pn2plc.native.build import TARGETS

    for target in targets:
        if target not in TARGETS:
            raise Pn2plcError(f"the native executor compiles the {' and '.join(TARGETS)} targets, not {target} "
                              f"(its code needs CODESYS' extensions): give --target {TARGETS[0]}")
    if getattr(args, "artefact", None):
        raise Pn2plcError("the native executor compiles code it generates: --artefact goes with the embedded one")
    return locate(args.matiec, args.beremiz, need_beremiz="plcopen" in targets)


def native_factory(args, net, chosen):
    """options -> a NativeEngine of ``net``, the toolchain located once for all variants."""
    import sys

    from pn2plc.native import NativeEngine
    from pn2plc.native.matiec_limits import zero_delay_warning

    tools = toolchain(args, [options.target for options in chosen])
    late = zero_delay_warning(net)
    if late is not None:  # before the build and the run, not after a divergence
        sys.stderr.write(f"pn2plc: warning: {late}\n")
    return lambda options: NativeEngine(net, options, tools)
