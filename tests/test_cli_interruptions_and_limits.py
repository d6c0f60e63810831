"""What the command line does with a bad SOURCE_DATE_EPOCH, a SIGTERM in the middle of a run and an
inputs file that asks for a run of years: a located one-line error or a clean stop, never a
traceback or a hidden temp file left behind."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
from support.nets import MUTEX_PLANT as MUTEX

from pn2plc.cli import main

ROOT = Path(__file__).resolve().parents[1]
SILOS = ROOT / "examples" / "silos" / "net.yaml"


def _env(**changes) -> dict:
    env = {k: v for k, v in os.environ.items() if k != "SOURCE_DATE_EPOCH"}
    env.update(changes)
    return env


def _default_sigint() -> None:
    """A shell starts background jobs with SIGINT ignored, and Python then installs no handler for it:
    the child gets the default disposition back, as a command typed at a terminal has."""
    signal.signal(signal.SIGINT, signal.SIG_DFL)


def cli(*args, env=None, timeout=120, cwd=ROOT) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "pn2plc", *map(str, args)], capture_output=True, text=True,
                          cwd=cwd, env=env or _env(), timeout=timeout)


@pytest.fixture
def mutex(tmp_path) -> Path:
    path = tmp_path / "mutex.yaml"
    path.write_text(MUTEX)
    return path


# --- SOURCE_DATE_EPOCH --------------------------------------------------------------

@pytest.mark.parametrize("value", ["abc", "-5", "", "1.5", " 17", "99999999999999"])
def test_a_malformed_source_date_epoch_is_refused_before_anything_runs(tmp_path, value):
    out = tmp_path / "out"
    done = cli("generate", SILOS, "-o", out, env=_env(SOURCE_DATE_EPOCH=value))
    assert done.returncode == 2, done.stderr
    assert "Traceback" not in done.stderr
    lines = done.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("pn2plc: SOURCE_DATE_EPOCH ")
    assert not out.exists()


def test_a_malformed_source_date_epoch_is_refused_by_every_command(mutex):
    # any command may import numpy, which reads the variable at import time and crashes on it
    for args in (("check", mutex), ("simulate", mutex, "--scans", "1"), ("analyze", mutex)):
        done = cli(*args, env=_env(SOURCE_DATE_EPOCH="abc"))
        assert done.returncode == 2 and "Traceback" not in done.stderr, (args, done.stderr)
        assert "SOURCE_DATE_EPOCH must be a whole number of seconds" in done.stderr


def test_a_valid_source_date_epoch_is_the_file_header_timestamp(tmp_path):
    out = tmp_path / "out"
    done = cli("generate", SILOS, "-o", out, env=_env(SOURCE_DATE_EPOCH="0"))
    assert done.returncode == 0, done.stderr
    assert b'creationDateTime="1970-01-01T00:00:00"' in (out / "silos.xml").read_bytes()


# --- signals ------------------------------------------------------------------------

@pytest.mark.parametrize("signum,code,word", [(signal.SIGTERM, 143, "terminated"),
                                              (signal.SIGINT, 130, "interrupted")])
def test_a_signal_during_simulate_leaves_no_file_behind(tmp_path, mutex, signum, code, word):
    folder = tmp_path / "traces"
    folder.mkdir()
    proc = subprocess.Popen([sys.executable, "-m", "pn2plc", "simulate", str(mutex), "--scans", "100000000",
                             "--trace", str(folder / "t.csv")],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, cwd=ROOT, env=_env(),
                            preexec_fn=_default_sigint)
    try:
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline:  # until trace rows have reached the temp file
            temps = list(folder.glob(".t.csv.*.tmp"))
            if temps and temps[0].stat().st_size > 0:
                break
            assert proc.poll() is None, proc.communicate()
            time.sleep(0.05)
        else:
            pytest.fail("simulate wrote nothing in 60 s")
        proc.send_signal(signum)
        _, stderr = proc.communicate(timeout=60)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    assert proc.returncode == code, stderr
    assert stderr.strip() == f"pn2plc: {word}"
    assert list(folder.iterdir()) == []  # neither the temp file nor a half-written trace


# os.replace sends the signal to its own process before the given call: the moment between two
# renames of generate's output files
SIGNAL_AT_RENAME = """import os, signal, sys
signum, at = int(sys.argv[1]), int(sys.argv[2])
calls, real = [], os.replace
def replace(*args):
    calls.append(args)
    if len(calls) == at:
        os.kill(os.getpid(), signum)
    return real(*args)
os.replace = replace
from pn2plc.cli import main
sys.exit(main(sys.argv[3:]))
"""


@pytest.mark.parametrize("signum,code", [(signal.SIGTERM, 143), (signal.SIGINT, 130)])
def test_a_signal_between_two_renames_of_generate_waits_for_the_last(tmp_path, signum, code):
    clean = tmp_path / "clean"
    assert cli("generate", SILOS, "-o", clean).returncode == 0
    names = sorted(p.name for p in clean.iterdir())
    assert len(names) == 3
    out = tmp_path / "out"
    out.mkdir()
    for name in names:
        (out / name).write_text("old\n")
    done = subprocess.run([sys.executable, "-c", SIGNAL_AT_RENAME, str(int(signum)), "2", "generate", str(SILOS),
                           "-o", str(out)], capture_output=True, text=True, cwd=ROOT, env=_env(), timeout=120,
                          preexec_fn=_default_sigint)
    assert done.returncode == code, done.stderr
    # every file is the new one (a mix of old and new files would not be one generation)
    assert sorted(p.name for p in out.iterdir()) == names
    assert all((out / n).read_bytes() == (clean / n).read_bytes() for n in names)


def test_main_gives_the_sigterm_handler_back(mutex):
    before = signal.getsignal(signal.SIGTERM)
    assert main(["check", str(mutex)]) == 0
    assert signal.getsignal(signal.SIGTERM) is before


# --- the length of a run from an inputs file ----------------------------------------

def test_a_far_away_last_row_is_refused_at_that_row(tmp_path, mutex):
    inputs = tmp_path / "in.csv"
    inputs.write_text("scan,END_A\n0,0\n3,1\n1000000000,0\n")
    trace = tmp_path / "t.csv"
    done = cli("simulate", mutex, "--inputs", inputs, "--trace", trace, timeout=60)
    assert done.returncode == 2, done.stderr
    assert done.stderr.startswith(f"pn2plc: {inputs}:4:1: the last row is scan 1000000000: a run of "
                                  f"1000000001 scans, more than the limit of 1000000")
    assert "--scans" in done.stderr and "--max-scans" in done.stderr and "Traceback" not in done.stderr
    assert not trace.exists()


def test_scans_caps_a_long_inputs_file(tmp_path, mutex):
    inputs = tmp_path / "in.csv"
    inputs.write_text("scan,END_A\n0,0\n1000000000,1\n")
    done = cli("simulate", mutex, "--inputs", inputs, "--scans", "5", timeout=60)
    assert done.returncode == 0, done.stderr
    assert [line.split(",")[0] for line in done.stdout.splitlines()[1:]] == ["0", "1", "2", "3", "4"]


@pytest.mark.parametrize("last,ok", [(9, True), (10, False)])
def test_max_scans_is_the_limit(tmp_path, mutex, last, ok):
    inputs = tmp_path / "in.csv"
    inputs.write_text(f"scan,END_A\n{last},1\n")
    done = cli("simulate", mutex, "--inputs", inputs, "--max-scans", "10")
    if ok:
        assert done.returncode == 0, done.stderr
        assert len(done.stdout.splitlines()) == 1 + last + 1
    else:
        assert done.returncode == 2
        assert f"in.csv:2:1: the last row is scan {last}: a run of 11 scans, more than the limit of 10" \
            in done.stderr
