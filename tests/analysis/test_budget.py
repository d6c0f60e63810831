"""The memory budget: sizes as typed on the command line, charges and the stop signal."""

from __future__ import annotations

import pytest

from pn2plc.analysis.budget import (DEFAULT_MAX_MEMORY, BudgetExceeded, MemoryBudget, format_size,
                                    parse_memory_size)
from pn2plc.cli import main
from pn2plc.errors import Pn2plcError


@pytest.mark.parametrize("text, expected", [
    ("2GiB", 2 * 1024 ** 3), ("512MiB", 512 * 1024 ** 2), ("1G", 1024 ** 3), ("100M", 100 * 1024 ** 2),
    ("100m", 100 * 1024 ** 2), ("1.5GB", 1_500_000_000), ("4194304", 4 * 1024 ** 2), (" 8 MiB ", 8 * 1024 ** 2),
])
def test_sizes_are_read_as_engineers_write_them(text, expected):
    assert parse_memory_size(text) == expected


@pytest.mark.parametrize("text", ["", "abc", "12X", "2 GiB extra", "-1G", "1e9", "10"])
def test_a_bad_size_names_the_option(text):
    with pytest.raises(Pn2plcError, match=r"^--max-memory: "):
        parse_memory_size(text)


def test_format_size_reads_back():
    for size in (DEFAULT_MAX_MEMORY, 512 * 1024 ** 2, 3 * 1024 ** 2):
        assert parse_memory_size(format_size(size)) == size
    assert DEFAULT_MAX_MEMORY == 2 * 1024 ** 3


def test_charges_stop_at_the_limit_and_reservations_are_released():
    budget = MemoryBudget(1000)
    budget.charge(600, "markings")
    with budget.reserve(300, "successors"):
        assert budget.used == 900
        assert not budget.fits(101)
    assert budget.used == 600 and budget.peak == 900 and not budget.reached
    assert budget.rows_that_fit(100) == 4 and budget.rows_that_fit(100, at_most=2) == 2
    with pytest.raises(BudgetExceeded, match="memory budget of 1000B reached .successors"):
        with budget.reserve(500, "successors"):
            pass  # pragma: no cover - never entered
    assert budget.reached and budget.used == 600


def test_the_cli_refuses_a_bad_size_with_exit_2(capsys, tmp_path):
    net = tmp_path / "net.yaml"
    net.write_text("places: {p: 1}\ntransitions: {t: {pre: {p: 1}}}\n")
    with pytest.raises(SystemExit) as stop:
        main(["analyze", str(net), "--max-memory", "lots"])
    assert stop.value.code == 2
    err = capsys.readouterr().err
    assert "argument --max-memory: 'lots' is not a memory size" in err and err.count("--max-memory:") == 1


def test_analyze_and_synthesize_take_the_budget(capsys, tmp_path):
    import json

    from pn2plc.analysis.models import random_sparse
    from pn2plc.io import save_net

    net = tmp_path / "net.yaml"
    save_net(random_sparse(2000), net)
    assert main(["analyze", str(net), "--max-memory", "16MiB", "--no-invariants", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["memory_limit"] == 16 * 1024 ** 2 and d["complete"] is False
    assert d["reason"].startswith("memory budget of 16MiB reached")
    from pn2plc.model import Constraint, PetriNet, Place, Transition

    small = tmp_path / "small.yaml"
    save_net(PetriNet("loop", [Place("a", 1), Place("b")],
                      [Transition("go", pre={"a": 1}, post={"b": 1}),
                       Transition("back", pre={"b": 1}, post={"a": 1})],
                      constraints=[Constraint("never_b", {"b": 1}, 0)]), small)
    code = main(["synthesize", str(small), "--max-memory", "8MiB", "--json"])
    assert json.loads(capsys.readouterr().out)["memory_limit"] == 8 * 1024 ** 2 and code == 0


def test_a_budget_beyond_the_memory_the_process_can_have_is_refused(monkeypatch, tmp_path, capsys):
    import pn2plc.analysis.budget as budget

    monkeypatch.setattr(budget, "memory_available", lambda: 4 * 1024 ** 3)
    with pytest.raises(Pn2plcError, match=r"'8GiB' is more than the 4GiB of memory this process can have"):
        parse_memory_size("8GiB")
    assert parse_memory_size("4GiB") == 4 * 1024 ** 3
    net = tmp_path / "net.yaml"
    net.write_text("name: n\nplaces: [{name: p, marking: 1}]\ntransitions: [{name: t, pre: {p: 1}}]\n")
    with pytest.raises(SystemExit) as stop:
        main(["analyze", str(net), "--max-memory", "1TiB"])
    assert stop.value.code == 2
    assert "'1TiB' is more than the 4GiB" in capsys.readouterr().err


def test_the_memory_available_is_at_most_the_machine_s_own():
    import pn2plc.analysis.budget as budget

    with open("/proc/meminfo") as f:  # the kernel's own count, read independently
        total = next(int(line.split()[1]) * 1024 for line in f if line.startswith("MemTotal:"))
    available = budget.memory_available()
    assert available is not None and 64 * 1024 ** 2 < available <= total
