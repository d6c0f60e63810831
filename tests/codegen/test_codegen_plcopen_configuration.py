"""The plcopen target's ``<instances>``: one configuration with a resource, a task of
interval ``--dt`` and the program instance, so that Beremiz's generator emits a
complete program (its own reading, where the test tools are present)."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

from lxml import etree

from pn2plc.codegen import generate
from tests.codegen.codegen_nets import reference_net

ROOT = Path(__file__).resolve().parents[2]
NS = {"p": "http://www.plcopen.org/xml/tc6_0201"}


def test_one_configuration_one_resource_one_task_one_program_instance():
    project = generate(reference_net(), target="plcopen", style="flat", dt_ms=20)
    root = etree.fromstring(project.files["cell.xml"])
    configurations = root.findall("p:instances/p:configurations/p:configuration", NS)
    assert len(configurations) == 1
    resources = configurations[0].findall("p:resource", NS)
    assert len(resources) == 1
    tasks = resources[0].findall("p:task", NS)
    assert len(tasks) == 1 and tasks[0].get("interval") == "T#20ms" and tasks[0].get("priority") == "0"
    instances = tasks[0].findall("p:pouInstance", NS)
    assert [(i.get("name"), i.get("typeName")) for i in instances] == [("PN_PROGRAM", project.program)]
    assert project.mapping["configuration"] == {
        "configuration": configurations[0].get("name"), "resource": resources[0].get("name"),
        "task": tasks[0].get("name"), "instance": "PN_PROGRAM", "interval": "T#20ms"}


def test_codesys_keeps_its_instances_empty():
    # CODESYS builds its device tree on import; a configuration there is not the user's
    project = generate(reference_net(), target="codesys", style="oop")
    assert b"<configurations />" in project.files["cell.xml"] and "configuration" not in project.mapping


def test_a_net_name_cannot_take_a_configuration_name():
    from pn2plc.model import PetriNet, Place, Transition

    net = PetriNet("n", [Place("a", 1), Place("b")],
                   [Transition("t", kind="uncontrollable", signal="PN_TASK", pre={"a": 1}, post={"b": 1})])
    for target in ("plcopen", "iec"):
        assert generate(net, target=target, style="flat").mapping["inputs"] == [
            {"name": "PN_TASK_2", "original": "PN_TASK"}]
    assert generate(net, target="st", style="flat").mapping["inputs"] == [{"name": "PN_TASK", "original": "PN_TASK"}]


def test_beremiz_emits_the_configuration(tmp_path):
    from support.tools import beremiz_folder

    beremiz = beremiz_folder(tmp_path / "beremiz")
    project = generate(reference_net(), target="plcopen", style="flat", dt_ms=20)
    xml, st = tmp_path / "cell.xml", tmp_path / "cell.st"
    xml.write_bytes(project.files["cell.xml"])
    script = ROOT / "pn2plc" / "native" / "beremiz_st.py"
    done = subprocess.run([sys.executable, str(script), str(beremiz), str(xml), str(st)], capture_output=True,
                          text=True, timeout=120)
    assert done.returncode == 0, done.stderr
    words = st.read_text(encoding="utf-8").split()
    at = words.index("CONFIGURATION")
    assert words[at:at + 2] == ["CONFIGURATION", "PN_CONFIGURATION"]
    text = " ".join(words[at:])
    assert "RESOURCE PN_RESOURCE ON PLC" in text and "TASK PN_TASK(INTERVAL := T#20ms,PRIORITY := 0);" in text
    assert f"PROGRAM PN_PROGRAM WITH PN_TASK : {project.program};" in text
