"""CI draws a fresh hypothesis seed each run, prints it, and --hypothesis-seed=N replays it."""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

from hypothesis import settings

ROOT = Path(__file__).resolve().parents[1]
PROBE = '''
import os
from hypothesis import given, settings, strategies as st

@settings(max_examples=5, database=None)
@given(st.integers())
def test_draw(x):
    with open(os.environ["DRAWS"], "a") as f:
        f.write(f"{x}\\n")
'''
# One of several modules: its draws, each with the xdist worker that made it, in a file of its own.
MODULE_PROBE = '''
import os
from pathlib import Path
from hypothesis import given, settings, strategies as st

@settings(max_examples=5, database=None)
@given(st.integers())
def test_draw(x):
    with open(Path(os.environ["DRAWS"]) / (Path(__file__).stem + ".txt"), "a") as f:
        f.write(f"{os.environ.get('PYTEST_XDIST_WORKER', 'main')} {x}\\n")
'''
MODULES = ("test_probe_a", "test_probe_b", "test_probe_c", "test_probe_d")
SEED_LINE = r"^hypothesis seed (\d+): reproduce with python -m pytest --hypothesis-seed=\1$"


def _pytest(tmp_path: Path, draws: Path, tests: Path, *args: str) -> str:
    """pytest with this suite's conftest as a plugin, on probe tests outside the suite, as CI runs it.
    The options come first: a -p no:xdist among them is seen before the conftest, as in the suite."""
    (tmp_path / "pytest.ini").write_text("[pytest]\n")
    # nor the worker id, count and run id of this suite's own xdist worker
    env = {k: v for k, v in os.environ.items()
           if k not in ("PYTEST_ADDOPTS", "HYPOTHESIS_PROFILE") and not k.startswith("PYTEST_XDIST_")}
    env.update(CI="true", DRAWS=str(draws), PYTHONPATH=os.pathsep.join([str(ROOT), str(ROOT / "tests")]))
    done = subprocess.run([sys.executable, "-m", "pytest", "-q", *args, "-p", "tests.conftest",
                           "-p", "no:cacheprovider", str(tests)], cwd=tmp_path, env=env, capture_output=True, text=True)
    assert done.returncode == 0, done.stdout + done.stderr
    return done.stdout


def _run(tmp_path: Path, name: str, *args: str) -> tuple[str, list[str]]:
    (tmp_path / "test_probe.py").write_text(PROBE)
    draws = tmp_path / f"{name}.txt"
    out = _pytest(tmp_path, draws, tmp_path / "test_probe.py", *args)
    return out, draws.read_text().split()


def _run_modules(tmp_path: Path, name: str, *args: str) -> tuple[str, dict[str, list[tuple[str, str]]]]:
    """Output, and each module's draws as (worker, value)."""
    probes = tmp_path / "probes"
    probes.mkdir(exist_ok=True)
    for module in MODULES:
        (probes / f"{module}.py").write_text(MODULE_PROBE)
    draws = tmp_path / name
    draws.mkdir()
    out = _pytest(tmp_path, draws, probes, *args)
    return out, {module: [tuple(line.split()) for line in (draws / f"{module}.txt").read_text().splitlines()]
                 for module in MODULES}


def test_ci_profile_is_not_derandomized():
    ci = settings.get_profile("ci")
    assert ci.derandomize is False and ci.database is None  # fresh draws, nothing replayed from disk


def test_ci_draws_a_fresh_printed_seed_that_replays(tmp_path):
    seeds, runs = [], []
    for name in ("a", "b"):
        out, draws = _run(tmp_path, name)
        (seed,) = re.findall(SEED_LINE, out, flags=re.M)
        seeds.append(seed)
        runs.append(draws)
    assert seeds[0] != seeds[1] and runs[0] != runs[1]
    out, replay = _run(tmp_path, "replay", f"--hypothesis-seed={seeds[0]}")
    assert f"hypothesis seed {seeds[0]}:" in out
    assert replay == runs[0]


def test_every_xdist_worker_draws_with_the_seed_the_run_printed(tmp_path):
    """The suite runs on two xdist workers: the seed printed once replays what both of them drew."""
    out, drawn = _run_modules(tmp_path, "workers", "--numprocesses=2", "--dist=loadfile")
    (seed,) = re.findall(SEED_LINE, out, flags=re.M)
    assert {worker for rows in drawn.values() for worker, _ in rows} == {"gw0", "gw1"}
    _, replayed = _run_modules(tmp_path, "replay", f"--hypothesis-seed={seed}", "-p", "no:xdist")
    assert all(worker == "main" for rows in replayed.values() for worker, _ in rows)
    assert ({module: [x for _, x in rows] for module, rows in drawn.items()}
            == {module: [x for _, x in rows] for module, rows in replayed.items()})


def test_without_xdist_the_addopts_worker_count_is_ignored(tmp_path):
    """-p no:xdist with the suite's addopts (--numprocesses=2 --dist=loadfile): one process, not a usage error."""
    _, drawn = _run_modules(tmp_path, "single", "-p", "no:xdist", "--numprocesses=2", "--dist=loadfile")
    assert all(worker == "main" for rows in drawn.values() for worker, _ in rows)
