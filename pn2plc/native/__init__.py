"""The native executor: the emitted code compiled by a real IEC 61131-3 compiler (matiec's
``iec2c``) and gcc, driven scan by scan; a third executor that shares no code with pn2plc's
own runtime. See toolchain (where the tools are), build, driver and engine."""

from pn2plc.native.engine import NativeEngine
from pn2plc.native.toolchain import Toolchain, locate

__all__ = ["NativeEngine", "Toolchain", "locate"]
