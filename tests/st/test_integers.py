"""IEC integer arithmetic wraps at the width of each type (never Python's unbounded ints)."""

import functools

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from tests.st.st_util import prog, run, runtime

TYPES = {"SINT": (8, True), "INT": (16, True), "DINT": (32, True), "LINT": (64, True),
         "USINT": (8, False), "UINT": (16, False), "UDINT": (32, False), "ULINT": (64, False),
         "BYTE": (8, False), "WORD": (16, False), "DWORD": (32, False), "LWORD": (64, False)}
BITSTRINGS = {"BYTE", "WORD", "DWORD", "LWORD"}


def wrap(v, bits, signed):
    v &= (1 << bits) - 1
    if signed and v >= 1 << (bits - 1):
        v -= 1 << bits
    return v


def trunc_div(a, b):
    q = abs(a) // abs(b)
    return q if (a < 0) == (b < 0) else -q


@functools.lru_cache(maxsize=None)
def arith_runtime(tname):
    ops = "" if tname in BITSTRINGS else "r_add := a + b; r_sub := a - b; r_mul := a * b;\n" \
        "IF b <> 0 THEN r_div := a / b; r_mod := a MOD b; END_IF\nr_neg := -a;"
    src = f"""PROGRAM MAIN
VAR_INPUT a, b : {tname}; END_VAR
VAR r_add, r_sub, r_mul, r_div, r_mod, r_neg, r_and, r_or, r_xor, r_not : {tname}; END_VAR
{ops}
r_and := a AND b; r_or := a OR b; r_xor := a XOR b; r_not := NOT a;
END_PROGRAM"""
    return runtime(src)


def values(tname):
    bits, signed = TYPES[tname]
    lo, hi = (-(1 << (bits - 1)), (1 << (bits - 1)) - 1) if signed else (0, (1 << bits) - 1)
    return st.integers(lo, hi)


@pytest.mark.parametrize("tname", sorted(TYPES))
@settings(max_examples=60, deadline=None)
@given(data=st.data())
def test_arithmetic_matches_wraparound_model(tname, data):
    bits, signed = TYPES[tname]
    a = data.draw(values(tname))
    b = data.draw(values(tname))
    rt = arith_runtime(tname)
    rt.scan({"a": a, "b": b})
    w = functools.partial(wrap, bits=bits, signed=signed)
    if tname not in BITSTRINGS:
        assert rt.read("r_add") == w(a + b)
        assert rt.read("r_sub") == w(a - b)
        assert rt.read("r_mul") == w(a * b)
        assert rt.read("r_neg") == w(-a)
        if b != 0:
            assert rt.read("r_div") == w(trunc_div(a, b))
            assert rt.read("r_mod") == a - b * trunc_div(a, b)
    assert rt.read("r_and") == w(a & b)
    assert rt.read("r_or") == w(a | b)
    assert rt.read("r_xor") == w(a ^ b)
    assert rt.read("r_not") == w(~a)


@pytest.mark.parametrize("decl,body,path,expected", [
    ("x : SINT := 127;", "x := x + 1;", "x", -128),
    ("x : USINT := 0;", "x := x - 1;", "x", 255),
    ("x : INT := 32767;", "x := x + 1;", "x", -32768),
    ("x : UINT := 65535;", "x := x + 1;", "x", 0),
    ("x : DINT := 2147483647;", "x := x + 1;", "x", -2147483648),
    ("x : UDINT := 0;", "x := x - 1;", "x", 4294967295),
    ("x : LINT := 9223372036854775807;", "x := x + 1;", "x", -9223372036854775808),
    ("x : ULINT := 0;", "x := x - 1;", "x", 18446744073709551615),
    ("x : BYTE := 16#F0;", "x := SHL(x, 2);", "x", 0xC0),
    ("x : WORD := 16#8001;", "x := ROL(x, 1);", "x", 0x0003),
    ("x : DWORD := 1;", "x := ROR(x, 1);", "x", 0x80000000),
    ("x : BYTE := 16#81;", "x := SHR(x, 1);", "x", 0x40),
    ("x : INT := 0; d : DINT := 100000;", "x := DINT_TO_INT(d);", "x", wrap(100000, 16, True)),
    ("x : INT := -7;", "x := x / 2;", "x", -3),
    ("x : INT := -7;", "x := x MOD 2;", "x", -1),
    ("x : SINT := -128;", "x := -x;", "x", -128),
    ("x : SINT := -128;", "x := ABS(x);", "x", -128),
    ("i : INT := 100; d : DINT;", "d := i * 1000;", "d", wrap(100000, 16, True)),
    ("w : WORD := 16#00FF;", "w := NOT w;", "w", 0xFF00),
    ("b : BYTE := 2#1010; x : BOOL;", "x := b.1; b.0 := TRUE;", "x", True),
    ("b : BYTE := 2#1010; x : BOOL;", "x := b.1; b.0 := TRUE; b.3 := FALSE;", "b", 0b0011),
])
def test_wraparound_cases(decl, body, path, expected):
    assert run(prog(body, decl)).read(path) == expected


@pytest.mark.parametrize("decl", ["a : SINT := 200;", "b : BYTE := -1;", "c : INT := INT#16#FFFF;"])
def test_a_literal_outside_its_type_is_refused_not_wrapped(decl):
    # matiec refuses all three; tests/st/test_constant_ranges.py covers every type's bounds
    with pytest.raises(StError, match="is out of range for"):
        run(prog("", decl))


def test_mixed_width_arithmetic_uses_the_wider_type():
    rt = run(prog("d := i + d2;", "i : INT := 32767; d2 : DINT := 1; d : DINT;"))
    assert rt.read("d") == 32768


# ---------------------------------------------------------------------------- random expressions
from pn2plc.st import StError  # noqa: E402


def expressions(depth=3):
    leaves = st.one_of(st.sampled_from(["a", "b", "c"]), st.integers(0, 300).map(str))
    if depth == 0:
        return leaves
    sub = expressions(depth - 1)
    return st.one_of(
        leaves,
        st.tuples(st.sampled_from(["+", "-", "*", "/", "MOD"]), sub, sub).map(lambda t: f"({t[1]} {t[0]} {t[2]})"),
        sub.map(lambda e: f"(-{e})"),
    )


def evaluate(expr, env, bits, signed):
    """Reference semantics. Every operation on a variable is done on the type's width, with
    division truncating toward zero; an untyped literal (or a literal-only subexpression,
    folded at full precision) takes the type of the other operand, wrapped to it."""
    import re
    tokens = re.findall(r"\d+|MOD|[a-c]|[-+*/()]", expr)
    pos = 0

    def w(v):
        return wrap(v, bits, signed)

    def apply(op, left, right):
        if op == "+":
            return left + right
        if op == "-":
            return left - right
        if op == "*":
            return left * right
        if right == 0:
            raise ZeroDivisionError
        if op == "/":
            return trunc_div(left, right)
        return left - right * trunc_div(left, right)

    def primary():
        """(value, typed)"""
        nonlocal pos
        t = tokens[pos]
        pos += 1
        if t == "(":
            if tokens[pos] == "-":
                pos += 1
                v, typed = primary()
                pos += 1
                return (w(-v), True) if typed else (-v, False)
            left, lt = primary()
            op = tokens[pos]
            pos += 1
            right, rt = primary()
            pos += 1
            if not lt and not rt:
                return apply(op, left, right), False
            return w(apply(op, w(left), w(right))), True
        if t in env:
            return env[t], True
        return int(t), False
    return w(primary()[0])


@functools.lru_cache(maxsize=None)
def expr_runtime(tname, expr):
    return runtime(f"PROGRAM MAIN VAR_INPUT a, b, c : {tname}; END_VAR VAR r : {tname}; END_VAR\n"
                   f"r := {expr};\nEND_PROGRAM")


@pytest.mark.parametrize("tname", ["SINT", "INT", "DINT", "UINT", "USINT", "UDINT"])
@settings(max_examples=40, deadline=None)
@given(data=st.data())
def test_random_expressions_match_the_reference(tname, data):
    bits, signed = TYPES[tname]
    expr = data.draw(expressions())
    env = {k: data.draw(values(tname)) for k in "abc"}
    if expr.strip("()-").isdigit():             # one literal (the parser folds its minus signs)
        value = (-1) ** expr.count("-") * int(expr.strip("()-"))
        lo, hi = (-(1 << bits - 1), (1 << bits - 1) - 1) if signed else (0, (1 << bits) - 1)
        if not lo <= value <= hi:               # a constant that is not a value of r's type
            with pytest.raises(StError, match=f"{value} is out of range for {tname}"):
                expr_runtime(tname, expr)
            return
    rt = expr_runtime(tname, expr)
    try:
        expected = evaluate(expr, env, bits, signed)
    except ZeroDivisionError:
        with pytest.raises(StError, match="division by zero"):
            rt.scan(env)
        return
    rt.scan(env)
    # literals are untyped: a lone literal is assigned (and wrapped) once
    assert rt.read("r") == wrap(expected, bits, signed), expr
