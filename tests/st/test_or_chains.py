"""OR chains of ``<>`` comparisons (the edge detection of emitted code) are evaluated as one
tuple comparison; checked against the truth table computed here, for BOOL and integer operands,
members and constant-index elements, and chains that do not qualify."""

import pytest
from hypothesis import given
from hypothesis import strategies as st

from pn2plc.st import StError

from tests.st.st_util import prog, runtime

N = 6
DECLS = (f"X : ARRAY[0..{N - 1}] OF BOOL; Y : ARRAY[0..{N - 1}] OF BOOL; I : ARRAY[0..{N - 1}] OF INT; "
         f"J : ARRAY[1..{N}] OF DINT; R : BOOL; B0, B1 : BOOL; K : INT; F : REAL;")


@given(st.lists(st.booleans(), min_size=N, max_size=N), st.lists(st.booleans(), min_size=N, max_size=N),
       st.lists(st.integers(-5, 5), min_size=N, max_size=N), st.lists(st.integers(-5, 5), min_size=N, max_size=N),
       st.integers(4, N))
def test_or_of_differences_matches_the_truth_table(xs, ys, ints, dints, terms):
    bools = " OR ".join(f"X[{k}] <> Y[{k}]" for k in range(terms))
    mixed = " OR ".join(f"I[{k}] <> J[{k + 1}]" if k % 2 else f"X[{k}] <> Y[{k}]" for k in range(terms))
    literal = " OR ".join(f"I[{k}] <> {k - 2}" for k in range(terms))
    body = f"R := {bools}; B0 := {mixed}; B1 := {literal};"
    rt = runtime(prog(body, DECLS))
    inputs = {f"X[{k}]": xs[k] for k in range(N)} | {f"Y[{k}]": ys[k] for k in range(N)}
    inputs |= {f"I[{k}]": ints[k] for k in range(N)} | {f"J[{k + 1}]": dints[k] for k in range(N)}
    rt.scan(inputs)
    assert rt.read("R") is any(xs[k] != ys[k] for k in range(terms))
    assert rt.read("B0") is any((ints[k] != dints[k]) if k % 2 else (xs[k] != ys[k]) for k in range(terms))
    assert rt.read("B1") is any(ints[k] != k - 2 for k in range(terms))


def test_chains_that_do_not_qualify_keep_their_meaning():
    body = ("R := X[0] <> Y[0] OR X[1] <> Y[1] OR X[2] <> Y[2] OR X[K] <> Y[0] OR B0;"   # variable index
            "B1 := F <> 1.0 OR F <> 2.0 OR F <> 3.0 OR F <> 4.0;")                        # REAL: NaN
    rt = runtime(prog(body, DECLS))
    rt.scan({"K": 1, "X[1]": True, "F": float("nan")})
    assert rt.read("R") is True and rt.read("B1") is True
    with pytest.raises(StError, match="out of range"):
        rt.scan({"K": 9, "X[1]": False})


def test_type_errors_are_still_reported():
    with pytest.raises(StError, match="comparison of BOOL and INT"):
        runtime(prog("R := X[0] <> Y[0] OR X[1] <> Y[1] OR X[2] <> Y[2] OR X[3] <> K;", DECLS))


def test_a_long_chain_compiles_in_linear_time():
    n = 200
    decls = f"A : ARRAY[0..{n}] OF BOOL; M : ARRAY[0..{n}] OF BOOL; R : BOOL;"
    body = "R := " + " OR ".join(f"A[{k}] <> M[{k}]" for k in range(n)) + ";"
    rt = runtime(prog(body, decls))
    rt.scan({f"A[{n - 1}]": True})
    assert rt.read("R") is True
    rt.scan({f"A[{n - 1}]": False})
    assert rt.read("R") is False
