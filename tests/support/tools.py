"""The test tools that are on no package registry (matiec, Beremiz's PLCopen reader): where the
tests find them, and what a test does without them. They come from ``../shared/tools/`` next to
the project (or ``PN2PLC_TOOLS``); matiec is built by ``.ci/run`` (``PN2PLC_MATIEC``, else the
build it caches in ``~/.cache/pn2plc-matiec/<sha256>``). Without them a test skips and says why;
in CI (``CI`` set) it fails instead: CI must run it."""

from __future__ import annotations

import hashlib
import os
import tarfile
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
MATIEC_TARBALL = "matiec-6bb2c33.tar.gz"
BEREMIZ_TARBALL = "beremiz-plcopen-9eb53af.tar.gz"


def tools_folder() -> Path:
    return Path(os.environ.get("PN2PLC_TOOLS") or ROOT.parent / "shared" / "tools")


def missing(reason: str):
    """Skip outside CI, fail inside it."""
    if os.environ.get("CI"):
        pytest.fail(f"a test tool is missing in CI: {reason}", pytrace=False)
    pytest.skip(reason)


def matiec_folder() -> Path:
    """matiec's build (the folder with iec2c and lib/)."""
    where = os.environ.get("PN2PLC_MATIEC")
    if where:
        return Path(where)
    tools = tools_folder()
    tarball = tools / MATIEC_TARBALL
    if not tarball.is_file():
        missing(f"no matiec: {tools} (the test tools next to the project) is absent and PN2PLC_MATIEC is not set")
    digest = hashlib.sha256(tarball.read_bytes()).hexdigest()
    cached = Path.home() / ".cache" / "pn2plc-matiec" / digest / "matiec-6bb2c33"
    if not (cached / "iec2c").is_file():
        missing(f"matiec is not built: run .ci/run, or build {tarball} and set PN2PLC_MATIEC")
    return cached


def beremiz_folder(scratch: Path) -> Path:
    """Beremiz's source folder (``PN2PLC_BEREMIZ``, else its tarball unpacked into ``scratch``)."""
    where = os.environ.get("PN2PLC_BEREMIZ")
    if where:
        return Path(where)
    tarball = tools_folder() / BEREMIZ_TARBALL
    if not tarball.is_file():
        missing(f"no Beremiz: {tarball} is absent and PN2PLC_BEREMIZ is not set")
    scratch.mkdir(parents=True, exist_ok=True)
    with tarfile.open(tarball) as archive:
        archive.extractall(scratch, filter="data")
    return next(p for p in scratch.iterdir() if p.is_dir())
