"""Reading a net pauses the cyclic garbage collector, and always gives it back."""

import gc

import pytest
import yaml

from pn2plc.errors import Pn2plcError
from pn2plc.gc_pause import paused_gc
from pn2plc.io import load_net


def test_the_yaml_tree_is_composed_with_the_collector_paused(tmp_path, monkeypatch):
    seen = []
    compose = yaml.compose

    def recording(*args, **kwargs):
        seen.append(gc.isenabled())
        return compose(*args, **kwargs)

    monkeypatch.setattr(yaml, "compose", recording)
    net = tmp_path / "net.yaml"
    net.write_text("name: n\nplaces: [{name: p, marking: 1}]\ntransitions: [{name: t, pre: {p: 1}}]\n")
    assert gc.isenabled()
    load_net(net)
    assert seen == [False]
    assert gc.isenabled()


def test_the_collector_resumes_after_a_refused_file(tmp_path):
    bad = tmp_path / "net.yaml"
    bad.write_text("name: n\nplaces: [\n")
    with pytest.raises(Pn2plcError):
        load_net(bad)
    assert gc.isenabled()


def test_a_pause_inside_a_pause_keeps_the_outer_one():
    with paused_gc():
        with paused_gc():
            assert not gc.isenabled()
        assert not gc.isenabled()
    assert gc.isenabled()
