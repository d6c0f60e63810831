"""``verify --executor native`` and ``simulate --engine native`` as a user runs them."""

from __future__ import annotations

import pytest

from pn2plc.cli import main
from support.nets import MUTEX


@pytest.fixture
def mutex(tmp_path):
    path = tmp_path / "mutex.yaml"
    path.write_text(MUTEX)
    return path


def native_options(toolchain):
    return ["--matiec", str(toolchain.iec2c.parent), "--beremiz", str(toolchain.beremiz)]


@pytest.mark.parametrize("target", ["iec", "plcopen"])
def test_simulate_native_writes_the_reference_trace_bytes(toolchain, mutex, tmp_path, target):
    inputs = tmp_path / "in.csv"
    inputs.write_text("scan,END_A,END_B\n0,0,0\n3,1,0\n5,0,0\n9,0,1\n12,1,1\n40,0,0\n")
    ref, native = tmp_path / "ref.csv", tmp_path / "native.csv"
    assert main(["simulate", str(mutex), "--inputs", str(inputs), "--scans", "60", "--trace", str(ref)]) == 0
    assert main(["simulate", str(mutex), "--inputs", str(inputs), "--scans", "60", "--trace", str(native),
                 "--engine", "native", "--target", target, *native_options(toolchain)]) == 0
    assert native.read_bytes() == ref.read_bytes()
    assert len(ref.read_text().splitlines()) == 61


def test_verify_native_random_and_exhaustive(toolchain, mutex, capsys):
    assert main(["verify", str(mutex), "--executor", "native", "--runs", "3",  # the iec file by default
                 *native_options(toolchain)]) == 0
    assert "target iec, style flat, alloc static, native (matiec)" in capsys.readouterr().out
    assert main(["verify", str(mutex), "--executor", "native", "--target", "iec", "--exhaustive",
                 *native_options(toolchain)]) == 0
    assert "equivalent" in capsys.readouterr().out


def test_without_matiec_verify_native_says_what_to_install(mutex, monkeypatch, tmp_path, capsys):
    monkeypatch.delenv("PN2PLC_MATIEC", raising=False)
    assert main(["verify", str(mutex), "--executor", "native", "--target", "iec"]) == 2
    err = capsys.readouterr().err
    assert "needs matiec" in err and "--matiec DIR" in err and "bison flex" in err
    assert main(["verify", str(mutex), "--executor", "native", "--target", "iec", "--matiec", str(tmp_path)]) == 2
    assert "no iec2c here" in capsys.readouterr().err


def test_verify_native_refuses_the_codesys_target(toolchain, mutex, capsys):
    assert main(["verify", str(mutex), "--executor", "native", "--target", "codesys",
                 *native_options(toolchain)]) == 2
    assert "give --target iec" in capsys.readouterr().err


def test_without_gcc_verify_native_says_what_to_install(toolchain, mutex, monkeypatch, capsys):
    monkeypatch.setenv("CC", "no-such-cc")
    assert main(["verify", str(mutex), "--executor", "native", "--target", "iec",
                 *native_options(toolchain)]) == 2
    assert "apt-get install gcc" in capsys.readouterr().err


INSTANT = """name: instant
places:
  - {name: a, marking: 1}
  - {name: b}
transitions:
  - {name: NOW, kind: timed, delay: T#0s, pre: {a: 1}, post: {b: 1}}
  - {name: BACK, kind: uncontrollable, event: DONE, pre: {b: 1}, post: {a: 1}}
"""


def test_a_zero_delay_is_said_up_front_by_generate_iec_and_verify_native(toolchain, tmp_path, capsys):
    """matiec's TON fires a 0 ms timed transition a scan late (test_a_zero_delay_fires_a_scan_late_natively):
    generate --target iec and the native executor name the transition before anything runs."""
    path = tmp_path / "instant.yaml"
    path.write_text(INSTANT)
    assert main(["generate", str(path), "--target", "iec", "-o", str(tmp_path / "out")]) == 0
    err = capsys.readouterr().err
    assert "warning: timed transition NOW has a 0 ms delay: matiec's TON" in err
    # it diverges (the scan-late TON): its counterexample goes to tmp_path, not the working directory
    main(["verify", str(path), "--executor", "native", "--runs", "1",
          "--counterexample", str(tmp_path / "instant.csv"), *native_options(toolchain)])
    assert "warning: timed transition NOW has a 0 ms delay" in capsys.readouterr().err
    assert main(["generate", str(path), "--target", "st", "-o", str(tmp_path / "st")]) == 0
    assert "0 ms delay" not in capsys.readouterr().err  # the embedded runtime's TON is not matiec's
