"""The code targets, one module each, and their registry (see :mod:`.base`).

Importing this package registers every target; the order here is the order of
the command line's choices (the first is the default)."""

from pn2plc.codegen.targets.base import FLAT, OOP, Target, closed_loop_targets, get, register, target_names
from pn2plc.codegen.targets import codesys, plcopen, st, iec, twincat, s7  # noqa: E402,F401  (registration)

DEFAULT = "codesys"

__all__ = ["Target", "register", "get", "target_names", "closed_loop_targets", "DEFAULT", "OOP", "FLAT"]
