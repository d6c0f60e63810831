"""Random stable linear modes and thresholds against a fine fixed-step integrator written here.

The reference integrates dx/dt = A x + b with classical Runge-Kutta at a fixed
step and reports a crossing wherever g(x) = c.x - level changes sign between
two steps towards the side where the condition holds. Every crossing it sees
must be found by the exact flow and root finding of pn2plc.cell.hybrid within
one reference step, nothing else may be found, and the events come in time
order. Examples whose g grazes zero (an extremum closer to zero than the
reference can resolve) are left out: there the two methods may disagree by
design (a touch is one event at the extremum).
"""

import math

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from pn2plc.cell.hybrid import LinearMode, Threshold, crossings, first_event

HORIZON = 6.0
STEP = 2e-3
GRAZE = 1e-3

values = st.floats(min_value=-2.0, max_value=2.0, allow_nan=False, allow_infinity=False)


def rk4(A, b, x0, step, count):
    out = np.empty((count + 1, len(x0)))
    out[0] = x = np.asarray(x0, dtype=float)
    f = lambda y: A @ y + b  # noqa: E731
    for k in range(count):
        k1 = f(x)
        k2 = f(x + step / 2 * k1)
        k3 = f(x + step / 2 * k2)
        k4 = f(x + step * k3)
        x = x + step / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        out[k + 1] = x
    return out


def reference_crossings(g, op):
    """(t_before, t_after) of every step on which g crosses zero towards the true side."""
    out = []
    for k in range(len(g) - 1):
        up, down = g[k] < 0 <= g[k + 1], g[k] > 0 >= g[k + 1]
        if {"=": up or down, ">=": up, ">": up, "<=": down, "<": down}[op]:
            out.append((k * STEP, (k + 1) * STEP))
    return out


@st.composite
def cases(draw):
    """(A, b, x0, c, op, fraction): a stable mode, a start and a condition on c.x; the level is placed at
    ``fraction`` of the range that c.x covers, so that most examples cross it."""
    n = draw(st.sampled_from([1, 2, 3]))
    if n > 1 and draw(st.booleans()):  # a damped rotation in the first two coordinates: many crossings
        sigma, omega = draw(st.floats(0.05, 0.5)), draw(st.floats(1.0, 8.0))
        M = np.zeros((n, n))
        M[:2, :2] = [[-sigma, omega], [-omega, -sigma]]
        if n == 3:
            M[2] = [draw(values) for _ in range(3)]
    else:
        M = np.array([[draw(values) for _ in range(n)] for _ in range(n)])
    margin = draw(st.floats(min_value=0.05, max_value=2.0))
    shift = max(0.0, max(np.linalg.eigvals(M).real) + margin)
    A = M - shift * np.eye(n)  # stable: every eigenvalue has Re <= -margin
    b = np.array([draw(values) for _ in range(n)])
    x0 = np.array([draw(values) for _ in range(n)])
    weights = np.array([draw(values) for _ in range(n)])
    if np.abs(weights).max() < 0.1:
        weights[0] = 1.0
    op = draw(st.sampled_from(["=", ">=", ">", "<=", "<"]))
    return A, b, x0, weights, op, draw(st.floats(0.0, 1.0))


def reference(case):
    """The reference path, and the threshold with its level placed in the range of c.x along it."""
    A, b, x0, weights, op, fraction = case
    path = rk4(A, b, x0, STEP, round(HORIZON / STEP))
    cx = path @ weights
    level = float(cx.min() + fraction * (cx.max() - cx.min()))
    return path, Threshold(name="c", weights=weights, op=op, level=level)


@settings(max_examples=30)
@given(cases())
def test_no_crossing_is_missed_and_none_is_invented(case):
    A, b, x0 = case[:3]
    path, threshold = reference(case)
    g = path @ threshold.weights - threshold.level
    inner = g[1:-1]
    extrema = (np.diff(np.sign(np.diff(g))) != 0)
    assume(not np.any(np.abs(inner[extrema]) < GRAZE))  # no grazing
    assume(np.abs(g[0]) > GRAZE and np.abs(g[-1]) > GRAZE)
    expected = reference_crossings(g, threshold.op)
    found = crossings(LinearMode(name="m", A=A, b=b), x0, threshold, HORIZON)
    assert found == sorted(found) and len(set(found)) == len(found)
    assert len(found) == len(expected), (found, expected)
    for t, (before, after) in zip(found, expected):
        assert before - 1e-9 <= t <= after + 1e-9


@settings(max_examples=15)
@given(cases(), cases())
def test_first_event_is_the_earliest_crossing_of_all(first, second):
    A, b, x0 = first[:3]
    _, threshold = reference(first)
    assume(len(second[3]) == len(x0))
    _, other = reference((A, b, x0) + second[3:])
    other = Threshold(name="d", weights=other.weights, op=other.op, level=other.level)
    mode = LinearMode(name="m", A=A, b=b)
    hit = first_event(mode, x0, [threshold, other], HORIZON)
    starts = [th for th in (threshold, other) if th.holds(x0)]
    firsts = {th.name: crossings(mode, x0, th, HORIZON)[:1] for th in (threshold, other)}
    if starts:
        # those true at 0, and those becoming true within the time tolerance of 0 (named with them)
        assert hit[0] == 0.0 and {th.name for th in starts} <= set(hit[1])
        assert all(firsts[name] and firsts[name][0] < 1e-9 for name in set(hit[1]) - {th.name for th in starts})
        return
    times = [ts[0] for ts in firsts.values() if ts]
    if not times:
        assert hit is None
        return
    assert hit[0] == min(times)
    assert set(hit[1]) == {name for name, ts in firsts.items() if ts and ts[0] - min(times) < 1e-9}


@settings(max_examples=5)
@given(cases())
def test_crossings_are_deterministic(case):
    A, b, x0 = case[:3]
    _, threshold = reference(case)
    mode = LinearMode(name="m", A=A, b=b)
    assert crossings(mode, x0, threshold, HORIZON) == crossings(mode, x0, threshold, HORIZON)


@settings(max_examples=15)
@given(st.floats(0.1, 10.0), st.floats(0.1, 3.0), st.floats(0.1, 3.0), st.floats(0.0, 2.0))
def test_the_arm_switches_modes_at_the_times_of_its_motion_profile(p, a, vmax, start):
    from tests.cell.test_hybrid import arm_run

    assume(abs(p - vmax * vmax / a) > 1e-3)  # not on the edge between the two profiles
    run = arm_run(p, a, vmax, start, until=p / vmax + vmax / a + 2 * math.sqrt(p / a) + 1)
    t = {e["event"]: e["t"] for e in run.events}
    assert [e["t"] for e in run.events] == sorted(e["t"] for e in run.events)
    if p > vmax * vmax / a:  # trapezoid: accelerate to vmax, cruise, brake
        assert t["go_const"] == pytest.approx(start + vmax / a, abs=1e-7)
        braking, stop = start + p / vmax, start + p / vmax + vmax / a
    else:  # triangle: brake half way
        assert "go_const" not in t
        braking, stop = start + math.sqrt(p / a), start + 2 * math.sqrt(p / a)
    assert t["at_deceleration_position"] == pytest.approx(braking, abs=1e-7)
    assert t["at_final_position"] == pytest.approx(stop, abs=1e-7)
    assert run.final_x == pytest.approx((p, 0.0), abs=1e-7)
