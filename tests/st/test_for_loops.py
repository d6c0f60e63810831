"""FOR loops against a direct model of IEC 61131-3 FOR: the variable starts at the start value,
the body runs while it has not passed the end (evaluated once), then the variable is incremented
by the step with the wrap-around of its type. Loops with constant bounds run as a Python range;
the model below is written out without one, so both forms are checked against it."""

import pytest
from hypothesis import given
from hypothesis import strategies as st

from pn2plc.st import StError

from tests.st.st_util import prog, run, runtime

TYPES = {"SINT": (8, True), "INT": (16, True), "USINT": (8, False), "UINT": (16, False), "DINT": (32, True)}


def _wrap(v, bits, signed):
    v &= (1 << bits) - 1
    return v - (1 << bits) if signed and v >= 1 << (bits - 1) else v


def model(start, stop, step, bits, signed, exit_at, skip_at, budget=100_000):
    """(final variable, sum of the values the body saw, element writes) or 'endless'."""
    i = _wrap(start, bits, signed)
    total, writes, steps = 0, [], 0
    while (i <= stop) if step > 0 else (i >= stop):
        steps += 1
        if steps > budget:
            return "endless"
        if i == skip_at:
            i = _wrap(i + step, bits, signed)
            continue
        total += i
        if 0 <= i <= 9:
            writes.append(i)
        if i == exit_at:
            break
        i = _wrap(i + step, bits, signed)
    return i, total, writes


@given(type_name=st.sampled_from(sorted(TYPES)), start=st.integers(-300, 300), stop=st.integers(-300, 300),
       step=st.integers(-5, 5).filter(bool), exit_at=st.integers(-20, 20), skip_at=st.integers(-20, 20),
       constant_stop=st.booleans())
def test_for_matches_the_model(type_name, start, stop, step, exit_at, skip_at, constant_stop):
    bits, signed = TYPES[type_name]
    lo, hi = (-(1 << (bits - 1)), (1 << (bits - 1)) - 1) if signed else (0, (1 << bits) - 1)
    stop = max(lo, min(hi, stop))
    end = str(stop) if constant_stop else "E"
    body = (f"FOR I := {start} TO {end} BY {step} DO\n"
            f"  IF I = {skip_at} THEN CONTINUE; END_IF\n"
            "  T := T + I;\n"
            "  IF I >= 0 AND I <= 9 THEN A[I] := A[I] + 1; END_IF\n"
            f"  IF I = {exit_at} THEN EXIT; END_IF\n"
            "END_FOR")
    decls = f"I : {type_name}; E : {type_name} := {stop}; T : LINT; A : ARRAY[0..9] OF INT;"
    expected = model(start, stop, step, bits, signed, exit_at, skip_at)
    if expected == "endless":
        with pytest.raises(StError, match="endless loop"):
            run(prog(body, decls), step_budget=400_000)
        return
    rt = run(prog(body, decls))
    final, total, writes = expected
    assert (rt.read("I"), rt.read("T")) == (final, total)
    assert rt.read("A") == [writes.count(k) for k in range(10)]


@pytest.mark.parametrize("bounds, values", [
    ("0 TO 3", [0, 1, 2, 3]), ("1 TO 4", None), ("3 TO 0 BY -1", [3, 2, 1, 0]), ("-1 TO 2", None),
])
def test_index_checks_stay_where_the_range_leaves_the_array(bounds, values):
    src = prog(f"FOR K := {bounds} DO A[K] := K + 10; END_FOR", "K : INT; A : ARRAY[0..3] OF INT;")
    if values is None:
        with pytest.raises(StError, match="out of range"):
            run(src)
        return
    assert run(src).read("A") == [v + 10 for v in range(4)]


def test_a_body_that_writes_the_variable_keeps_the_general_form():
    rt = run(prog("FOR K := 1 TO 10 DO N := N + 1; K := K + 2; END_FOR", "K, N : INT;"))
    assert (rt.read("K"), rt.read("N")) == (13, 4)
    rt = run(prog("P := ADR(K); FOR K := 1 TO 10 DO N := N + 1; P^ := P^ + 1; END_FOR",
                  "K, N : INT; P : POINTER TO INT;"))
    assert (rt.read("K"), rt.read("N")) == (11, 5)


def test_a_property_in_the_body_may_write_the_variable():
    src = """
    FUNCTION_BLOCK F
    VAR K, N : INT; END_VAR
    PROPERTY BUMP : INT
    GET K := K + 1; BUMP := K; END_GET
    END_PROPERTY
    FOR K := 1 TO 10 DO N := N + BUMP; END_FOR
    END_FUNCTION_BLOCK
    PROGRAM MAIN
    VAR X : F; END_VAR
    X();
    END_PROGRAM
    """
    rt = run(src)
    assert (rt.read("X.K"), rt.read("X.N")) == (11, 2 + 4 + 6 + 8 + 10)


def test_statement_budget_counts_every_iteration():
    rt = run(prog("FOR K := 1 TO 100 DO N := N + 1; M := M + 1; END_FOR", "K, N, M : INT;"))
    assert rt.statements_executed == 1 + 100 * 2
    with pytest.raises(StError, match="endless loop"):
        run(prog("FOR K := 1 TO 100 DO N := N + 1; M := M + 1; END_FOR", "K, N, M : INT;"), step_budget=150)


def test_a_fault_inside_the_loop_leaves_the_state_of_that_iteration():
    src = prog("FOR K := 1 TO 10 DO A[K] := 100 / (5 - K); N := N + 1; END_FOR", "K, N : INT; A : ARRAY[1..10] OF INT;")
    rt = runtime(src)
    with pytest.raises(StError, match="division by zero"):
        rt.scan()
    assert (rt.read("K"), rt.read("N"), rt.read("A")) == (5, 4, [25, 33, 50, 100] + [0] * 6)
    assert rt.statements_executed == 1 + 5 * 2      # the faulting iteration was counted on entry


@pytest.mark.parametrize("budget, fits", [(1 + 9 * 2, True), (1 + 9 * 2 - 1, False)])
def test_the_budget_edge(budget, fits):
    """The last iteration's check sees 1 + 9 * 2 statements: the loop fits a budget of exactly that."""
    src = prog("FOR K := 1 TO 10 DO N := N + 1; M := M + 1; END_FOR", "K, N, M : INT;")
    rt = runtime(src, step_budget=budget)
    if fits:
        rt.scan()
        assert (rt.read("K"), rt.read("N"), rt.statements_executed) == (11, 10, 21)
    else:
        with pytest.raises(StError, match="endless loop"):
            rt.scan()
        assert (rt.read("K"), rt.read("N")) == (10, 9)


@given(first=st.integers(0, 9), last=st.integers(0, 9), down=st.booleans(), budget=st.sampled_from([5, 10**6]))
def test_filling_an_array(first, last, down, budget):
    step = -1 if down else 1
    src = prog(f"FOR K := {first} TO {last} BY {step} DO A[K] := 7; END_FOR N := N + 1;",
               "K, N : INT; A : ARRAY[0..9] OF INT;")
    rt = runtime(src, step_budget=budget)
    values = list(range(first, last + step, step))
    if 2 + len(values) - 1 > budget:          # iteration j is checked against 2 + j statements
        with pytest.raises(StError, match="endless loop"):
            rt.scan()
        assert rt.read("A") == [7 if k in values[:budget - 1] else 0 for k in range(10)]
        return
    rt.scan()
    assert rt.read("A") == [7 if k in values else 0 for k in range(10)]
    assert (rt.read("K"), rt.read("N")) == (values[-1] + step if values else first, 1)
    assert rt.statements_executed == 2 + len(values)
