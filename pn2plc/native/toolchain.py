"""Where the native toolchain is: matiec's ``iec2c`` and its C runtime, gcc, and optionally
Beremiz's PLCopen generator. pn2plc never downloads or builds them; the user points at them."""

from __future__ import annotations

import os
import shutil
from dataclasses import dataclass
from pathlib import Path

from pn2plc.errors import Pn2plcError

MATIEC_ENV = "PN2PLC_MATIEC"
BEREMIZ_ENV = "PN2PLC_BEREMIZ"

INSTALL_MATIEC = ("build matiec (https://github.com/beremiz/matiec: autoreconf -i && ./configure && make; "
                  "Debian packages bison flex autoconf automake libtool g++) and give its folder with --matiec DIR "
                  f"or {MATIEC_ENV}")
INSTALL_GCC = "install a C compiler (Debian: apt-get install gcc) or name one in CC"
INSTALL_BEREMIZ = (f"the plcopen target goes through Beremiz's PLCopen generator: give a Beremiz source folder "
                   f"(with PLCGenerator.py and plcopen/; https://github.com/beremiz/beremiz) with --beremiz DIR "
                   f"or {BEREMIZ_ENV}")


@dataclass(frozen=True)
class Toolchain:
    iec2c: Path
    lib: Path  # matiec's lib/: the standard library in IEC (for iec2c -I) and its C headers in lib/C
    cc: str
    beremiz: Path | None = None

    @property
    def headers(self) -> Path:
        return self.lib / "C"


def locate(matiec: str | None = None, beremiz: str | None = None, *, need_beremiz: bool = False) -> Toolchain:
    """The toolchain from the options, else the environment; a missing piece is a Pn2plcError
    that says what to install."""
    where = matiec or os.environ.get(MATIEC_ENV)
    if not where:
        raise Pn2plcError(f"the native executor needs matiec: {INSTALL_MATIEC}")
    root = Path(where)
    iec2c = next((p for p in (root / "iec2c", root / "bin" / "iec2c") if p.is_file() and os.access(p, os.X_OK)), None)
    if iec2c is None:
        raise Pn2plcError(f"no iec2c here (not a matiec build): {INSTALL_MATIEC}", file=str(root))
    lib = next((p for p in (root / "lib", root / "share" / "matiec" / "lib", iec2c.parent.parent / "lib")
                if (p / "ieclib.txt").is_file() and (p / "C" / "iec_std_lib.h").is_file()), None)
    if lib is None:
        raise Pn2plcError(f"matiec's lib/ (ieclib.txt, C/iec_std_lib.h) is not here: {INSTALL_MATIEC}",
                          file=str(root))
    cc = os.environ.get("CC") or "gcc"
    if shutil.which(cc) is None:
        raise Pn2plcError(f"the native executor needs a C compiler, and '{cc}' is not on PATH: {INSTALL_GCC}")
    found_beremiz = None
    where = beremiz or os.environ.get(BEREMIZ_ENV)
    if where:
        found_beremiz = Path(where)
        if not (found_beremiz / "PLCGenerator.py").is_file() or not (found_beremiz / "plcopen").is_dir():
            raise Pn2plcError(f"not a Beremiz source folder (no PLCGenerator.py, plcopen/): {INSTALL_BEREMIZ}",
                              file=str(found_beremiz))
    elif need_beremiz:
        raise Pn2plcError(INSTALL_BEREMIZ)
    return Toolchain(iec2c=iec2c, lib=lib, cc=cc, beremiz=found_beremiz)
