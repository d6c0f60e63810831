"""The native executor's tests need matiec (built) and Beremiz (its source): test tools that are
not on a package registry. They come from ``../shared/tools/`` next to the project (or
``PN2PLC_TOOLS``), matiec built by ``.ci/run`` (``PN2PLC_MATIEC``, else the build it caches in
``~/.cache/pn2plc-matiec/<sha256>``). Without them the tests skip and say why; in CI (``CI`` set)
they fail instead: CI must run them."""

from __future__ import annotations

import hashlib
import os
import tarfile
from pathlib import Path

import pytest

from support.native import CHECKED

ROOT = Path(__file__).resolve().parents[2]
MATIEC_TARBALL = "matiec-6bb2c33.tar.gz"
BEREMIZ_TARBALL = "beremiz-plcopen-9eb53af.tar.gz"


def tools_folder() -> Path:
    return Path(os.environ.get("PN2PLC_TOOLS") or ROOT.parent / "shared" / "tools")


def sha256(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def _missing(reason: str):
    if os.environ.get("CI"):
        pytest.fail(f"native tests cannot run in CI: {reason}", pytrace=False)
    pytest.skip(reason)


@pytest.fixture(scope="session")
def toolchain(tmp_path_factory):
    from pn2plc.native import locate

    tools = tools_folder()
    matiec = os.environ.get("PN2PLC_MATIEC")
    if not matiec:
        tarball = tools / MATIEC_TARBALL
        if not tarball.is_file():
            _missing(f"no matiec: {tools} (the test tools next to the project) is absent and PN2PLC_MATIEC is "
                     f"not set")
        cached = Path.home() / ".cache" / "pn2plc-matiec" / sha256(tarball) / "matiec-6bb2c33"
        if not (cached / "iec2c").is_file():
            _missing(f"matiec is not built: run .ci/run, or build {tarball} and set PN2PLC_MATIEC")
        matiec = str(cached)
    beremiz = os.environ.get("PN2PLC_BEREMIZ")
    if not beremiz:
        tarball = tools / BEREMIZ_TARBALL
        if not tarball.is_file():
            _missing(f"no Beremiz: {tarball} is absent and PN2PLC_BEREMIZ is not set")
        folder = tmp_path_factory.mktemp("beremiz")
        with tarfile.open(tarball) as archive:
            archive.extractall(folder, filter="data")
        beremiz = str(next(folder.iterdir()))
    return locate(matiec, beremiz)


def pytest_terminal_summary(terminalreporter):
    if CHECKED:
        terminalreporter.write_sep("=", "native executor (matiec + gcc) against the reference engine")
        for what, n in CHECKED.items():
            terminalreporter.write_line(f"  {what}: {n:,}")
