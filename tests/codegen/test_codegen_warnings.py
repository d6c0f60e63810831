"""generate warns (report and stderr) about an empty net and identifiers over the target's limit."""

from __future__ import annotations

import pytest

from pn2plc.cli import main
from pn2plc.codegen import generate
from pn2plc.codegen import targets
from pn2plc.model import PetriNet, Place, Transition


def guarded(guard: str) -> PetriNet:
    return PetriNet("n", [Place("a", 1), Place("b")], [Transition("t", pre={"a": 1}, post={"b": 1}, guard=guard)])


def test_an_empty_net_is_a_warning_in_the_report():
    project = generate(PetriNet("empty", [], []), target="st", style="flat")
    assert any("no places" in w and "ARRAY[1..1]" in w for w in project.warnings)
    assert any("no transitions" in w for w in project.warnings)
    for warning in project.warnings:
        assert f"WARNING: {warning}" in project.report
    assert generate(guarded("GO"), target="st", style="flat").warnings == ()


def test_generate_prints_the_empty_net_warning(tmp_path, capsys):
    net = tmp_path / "empty.yaml"
    net.write_text("places: []\ntransitions: []\n", encoding="utf-8")
    assert main(["generate", str(net), "-o", str(tmp_path / "out")]) == 0
    err = capsys.readouterr().err
    assert "pn2plc: warning: the net has no places" in err
    assert "WARNING: the net has no places" in (tmp_path / "out" / "empty.report.txt").read_text(encoding="utf-8")


def test_the_limits_are_the_documented_ones():
    limits = {name: targets.get(name).identifier_limit for name in ("codesys", "st", "plcopen")}
    assert limits == {"codesys": None, "st": None, "plcopen": 125}


@pytest.mark.parametrize("length, warned", [(125, False), (126, True)])
def test_an_identifier_over_the_plcopen_limit_is_named(length, warned):
    guard = "G" * length
    project = generate(guarded(guard), target="plcopen", style="flat")
    named = [w for w in project.warnings if guard in w]
    assert bool(named) == warned
    if warned:
        assert named == [f"identifier {guard} is {length} characters long, over the 125-character limit of the "
                         f"plcopen target; shorten the name it comes from"]
        assert f"WARNING: {named[0]}" in project.report


@pytest.mark.parametrize("target, style", [("codesys", "oop"), ("st", "flat")])
def test_targets_without_a_documented_limit_do_not_warn(target, style):
    assert generate(guarded("G" * 300), target=target, style=style).warnings == ()


def test_a_long_net_name_gives_a_long_program_name(tmp_path, capsys):
    net = tmp_path / "net.yaml"
    name = "cell_" + "x" * 120  # the program is <NAME>_COORDINATION
    net.write_text(f"name: {name}\nplaces: [{{name: a, marking: 1}}]\ntransitions: [{{name: t, pre: {{a: 1}}}}]\n",
                   encoding="utf-8")
    assert main(["generate", str(net), "--target", "plcopen", "-o", str(tmp_path / "out")]) == 0
    err = capsys.readouterr().err
    assert f"pn2plc: warning: identifier {name.upper()}_COORDINATION is {len(name) + 13} characters long" in err


def test_check_warns_about_an_empty_net(tmp_path, capsys):
    net = tmp_path / "empty.yaml"
    net.write_text("places: []\ntransitions: []\n", encoding="utf-8")
    assert main(["check", str(net)]) == 0
    assert capsys.readouterr().err == f"pn2plc: warning: {net}: the net has no places\n"
