"""CI runs the README's quick start as written: .ci/quickstart.py extracts it."""

from __future__ import annotations

import importlib.util
import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def _load():
    spec = importlib.util.spec_from_file_location("ci_quickstart", ROOT / ".ci" / "quickstart.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


quickstart = _load()


def test_the_readme_quick_start_is_two_commands():
    first, second = quickstart.quickstart_commands((ROOT / "README.md").read_text(encoding="utf-8"))
    assert "python3 -m venv .venv" in first and "pip install" in first
    assert "pn2plc generate examples/silos/net.yaml" in first and "pn2plc verify examples/silos/net.yaml" in first
    assert second.strip() == "python -m pytest"


def _readme(*blocks: str, after: str = "") -> str:
    fenced = "".join(f"```sh\n{b}\n```\n\nSome text.\n\n" for b in blocks)
    return f"# x\n\n## Quick start\n\nFrom a clone:\n\n{fenced}## Next\n\n{after}"


@pytest.mark.parametrize("blocks", [(), ("a",), ("a", "b", "c")])
def test_anything_but_two_blocks_is_refused(blocks):
    with pytest.raises(quickstart.QuickstartError, match="exactly two"):
        quickstart.quickstart_commands(_readme(*blocks))


def test_only_the_quick_start_section_counts():
    text = _readme("one", "two", after="```sh\nthree\n```\n")
    assert quickstart.quickstart_commands(text) == ["one\n", "two\n"]
    text = _readme("one", "two").replace("## Next", "### Next steps\n\n```sh\nthree\n```\n\n## Next")
    assert quickstart.quickstart_commands(text) == ["one\n", "two\n"]  # a subsection ends it too
    text = _readme("one", after="```sh\ntwo\n```\n")
    with pytest.raises(quickstart.QuickstartError, match="found 1"):
        quickstart.quickstart_commands(text)
    text = _readme("one", "two").replace("```sh\none", "```yaml\none")  # other languages do not count
    with pytest.raises(quickstart.QuickstartError, match="found 1"):
        quickstart.quickstart_commands(text)


def test_missing_section_is_refused():
    with pytest.raises(quickstart.QuickstartError, match="heading"):
        quickstart.quickstart_commands("# x\n\n```sh\na\n```\n```sh\nb\n```\n")


def _bash(commands: list[str]) -> subprocess.CompletedProcess:
    return subprocess.run(["bash", "-c", quickstart.script(commands)], capture_output=True, text=True)


def test_one_shell_status_propagates_and_a_failure_stops():
    done = _bash(["X=7 && cd /\n", "echo \"$PWD\"\nexit $X\n"])  # the second sees the first's shell
    assert (done.returncode, done.stdout) == (7, "/\n")
    done = _bash(["echo one && false && echo never\n", "echo two\n"])
    assert (done.returncode, done.stdout) == (1, "one\n")
    assert _bash(["true\n", "true\n"]).returncode == 0


def test_the_cli_fails_loudly(tmp_path):
    readme = tmp_path / "README.md"
    readme.write_text(_readme("only one"), encoding="utf-8")
    done = subprocess.run(["python3", str(ROOT / ".ci" / "quickstart.py"), str(readme)], capture_output=True,
                          text=True)
    assert done.returncode == 1 and done.stdout == ""
    assert "exactly two ```sh blocks, found 1" in done.stderr


def test_ci_runs_the_extracted_commands_and_no_second_test_run():
    run = (ROOT / ".ci" / "run").read_text(encoding="utf-8")
    code = [line for line in run.splitlines() if not line.lstrip().startswith("#")]
    assert any(re.match(r"git\b.* clone ", line) for line in code)
    assert any(".ci/quickstart.py README.md" in line for line in code)
    assert not any("-m pytest" in line for line in code)
    assert any(".ci/quickstart.py --tests-run" in line for line in code)


def _junit(tmp_path, tests: int, skipped: int) -> str:
    path = tmp_path / "junit.xml"
    path.write_text(f'<testsuites><testsuite name="pytest" tests="{tests}" skipped="{skipped}" failures="0" '
                    f'errors="0"/></testsuites>')
    return str(path)


@pytest.mark.parametrize("tests,skipped,code", [(0, 0, 1), (3, 3, 1), (3, 1, 0)])
def test_a_run_with_no_test_fails(tmp_path, tests, skipped, code):
    assert quickstart.main(["--tests-run", _junit(tmp_path, tests, skipped)]) == code


def test_no_junit_file_means_no_test_run(tmp_path, capsys):
    assert quickstart.main(["--tests-run", str(tmp_path / "absent.xml")]) == 1
    assert "ran no pytest" in capsys.readouterr().err


@pytest.mark.parametrize("workers", [[], ["--numprocesses=2", "--dist=loadfile"]])  # the suite runs on two
def test_the_junit_count_is_pytests_own(tmp_path, workers):
    for name in ("one", "two"):  # with two workers, one module each: the controller writes the one file
        (tmp_path / f"test_{name}.py").write_text("import pytest\n\ndef test_a():\n    pass\n\n"
                                                  "@pytest.mark.skip(reason='x')\ndef test_b():\n    pass\n")
    (tmp_path / "pytest.ini").write_text("[pytest]\n")
    junit = tmp_path / "out.xml"
    done = subprocess.run([sys.executable, "-m", "pytest", "-q", "-p", "no:cacheprovider", f"--junitxml={junit}",
                           *workers, str(tmp_path)], cwd=tmp_path, capture_output=True, text=True,
                          env={k: v for k, v in os.environ.items() if k != "PYTEST_ADDOPTS"})
    assert done.returncode == 0, done.stdout
    assert quickstart.tests_run(str(junit)) == 2
