"""``pn2plc generate``: files, synthesis first, atomic output, errors."""

import json

import pytest
from support.nets import PRESS as NET

from pn2plc.cli import main


@pytest.fixture
def net_file(tmp_path):
    path = tmp_path / "press.yaml"
    path.write_text(NET)
    return path


@pytest.mark.parametrize("target,style,expected", [
    ("codesys", None, ["press.xml"]), ("plcopen", None, ["press.xml"]),
    ("st", "flat", ["PRESS_COORDINATION.st", "PRESS_MARKING.st", "PRESS_FAULTS.st"]),
    ("st", "oop", ["PRESS_COORDINATION.st", "PRESS_MARKING.st", "PRESS_FAULTS.st", "PN_PLACE.st", "PN_TRANSITION.st", "PN_ARC.st", "PN_LINK.st",
                   "PN_MARKING.st"])])
def test_generate_writes_code_mapping_report(net_file, tmp_path, capsys, target, style, expected):
    out = tmp_path / "out"
    args = ["generate", str(net_file), "-o", str(out), "--target", target]
    if style:
        args += ["--style", style]
    assert main(args) == 0
    names = sorted(p.name for p in out.iterdir())
    assert names == sorted(expected + ["mapping.json", "press.report.txt"])
    mapping = json.loads((out / "mapping.json").read_text())
    assert "mon_one" in mapping["places"]  # the supervisor was synthesized first
    assert mapping["marking_type"] == "INT"  # bounded: analysis proved it
    stdout = capsys.readouterr().out
    assert "supervisor synthesized: 1 monitor place" in stdout and "PRESS_COORDINATION" in stdout


def test_default_output_folder(net_file, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    assert main(["generate", str(net_file), "--no-analysis"]) == 0
    assert (tmp_path / "build" / "press" / "press.xml").is_file()
    mapping = json.loads((tmp_path / "build" / "press" / "mapping.json").read_text())
    assert mapping["marking_type"] == "DINT"


def test_bad_input_exits_2_and_writes_nothing(tmp_path, capsys):
    bad = tmp_path / "bad.yaml"
    bad.write_text("places: [{name: a}]\ntransitions:\n  - {name: t, pre: {nope: 1}}\n")
    out = tmp_path / "out"
    assert main(["generate", str(bad), "-o", str(out)]) == 2
    assert "nope" in capsys.readouterr().err
    assert not out.exists() or not any(out.iterdir())


def test_plcopen_with_oop_is_refused(net_file, tmp_path, capsys):
    out = tmp_path / "out"
    assert main(["generate", str(net_file), "-o", str(out), "--target", "plcopen", "--style", "oop"]) == 2
    assert "plcopen target has no OOP" in capsys.readouterr().err
    assert not out.exists() or not any(out.iterdir())


def test_bad_creation_datetime(net_file, tmp_path, capsys):
    assert main(["generate", str(net_file), "-o", str(tmp_path / "o"), "--creation-datetime", "yesterday"]) == 2
