"""The native executor's tests need matiec (built) and Beremiz (its source): test tools that are
not on a package registry. They come from ``../shared/tools/`` next to the project (or
``PN2PLC_TOOLS``), matiec built by ``.ci/run`` (``PN2PLC_MATIEC``, else the build it caches in
``~/.cache/pn2plc-matiec/<sha256>``). Without them the tests skip and say why; in CI (``CI`` set)
they fail instead: CI must run them. What they compared is summed up at the end of the run (the
suite's conftest, which also gathers it from the xdist workers)."""

from __future__ import annotations

import pytest

from support.tools import beremiz_folder, matiec_folder


@pytest.fixture(scope="session")
def toolchain(tmp_path_factory):
    from pn2plc.native import locate

    return locate(str(matiec_folder()), str(beremiz_folder(tmp_path_factory.mktemp("beremiz"))))
