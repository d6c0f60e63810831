"""The continuous part of a hybrid resource: exact linear flows and threshold events.

In mode i the continuous state follows dx/dt = A x + b with b = B u constant
(section 4.2.1, figure 4.4). The flow is exact: with the augmented matrix
M = [[A, b], [0, 0]], (x(t), 1) = expm(M t) (x(0), 1), so a mode is integrated
from one discrete event to the next in one step, not by small fixed steps.
When M is nilpotent (the constant-velocity and constant-acceleration modes of
the arms) expm(M t) is the finite sum of (M t)^k / k!, used as such.

A continuous condition (``x1 >= posDec``, ``x2 = vDes``) is a linear form
g(x) = c.x - level compared with zero. Its event is the instant the condition
becomes true. Tolerances (the limits of the method):

- ``STATE_TOL``: a condition is evaluated with a band of
  ``STATE_TOL * max(1, |level|)`` on g: ``=`` holds when |g| is within the band,
  ``>=`` when g is above minus the band, ``>`` when g is above the band (and
  symmetrically for ``<=``, ``<``), so that rounding cannot hide a state that
  was reached exactly (an arm braking to a stop exactly at posDes);
- ``TIME_TOL``: crossing instants are located with ``scipy.optimize.brentq``
  to ``TIME_TOL`` seconds (absolute, plus 4 machine epsilons relative).

Crossings are bracketed by sampling the flow at a step of at most
``1 / (16 * max |eigenvalue of A|)`` (and at most 1/64 of the horizon); on
each step the sign of dg/dt = c.(A x + b) is checked too, so a condition that
is touched or crossed twice within one step is still found: the step is split
at the extremum of g. A crossing is located at the zero of g; a touch (g turns
at an extremum within the band of zero, whether or not rounding makes it cross)
is one event, at the extremum: an arm that brakes to a stop at posDes reaches
``x1 = posDes`` when it stops. Only linear modes are handled.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from functools import cached_property

import numpy as np
from scipy.linalg import expm
from scipy.optimize import brentq

STATE_TOL = 1e-9
TIME_TOL = 1e-12
OPERATORS = ("=", ">=", ">", "<=", "<")


@dataclass(frozen=True)
class LinearMode:
    """dx/dt = A x + b."""

    name: str
    A: np.ndarray
    b: np.ndarray

    @classmethod
    def of(cls, name: str, A, B, u) -> "LinearMode":
        A = np.asarray(A, dtype=float)
        B = np.asarray(B, dtype=float)
        u = np.atleast_1d(np.asarray(u, dtype=float))
        if B.size == 0:
            b = np.zeros(A.shape[0])
        else:
            b = B.reshape(A.shape[0], -1) @ u.reshape(-1)
        return cls(name=name, A=A, b=b)

    @property
    def augmented(self) -> np.ndarray:
        n = self.A.shape[0]
        M = np.zeros((n + 1, n + 1))
        M[:n, :n] = self.A
        M[:n, n] = self.b
        return M

    @cached_property
    def _series(self):
        """[M^k / k!] when M is nilpotent (A is, as for the constant-acceleration modes), else None.

        Then expm(M t) is the finite sum of M^k t^k / k!: the closed form, exact, and without
        the cost of a Pade approximant per instant."""
        M = self.augmented
        terms, power = [np.eye(len(M))], np.eye(len(M))
        for k in range(1, len(M) + 1):
            power = power @ M
            if not power.any():
                return terms
            terms.append(power / math.factorial(k))
        return None

    def propagator(self, t: float) -> np.ndarray:
        if self._series is not None:
            return sum(term * t ** k for k, term in enumerate(self._series))
        return expm(self.augmented * t)

    def state_at(self, x0, t: float) -> np.ndarray:
        """x(t) from x(0) = x0, exactly (up to the rounding of expm)."""
        n = self.A.shape[0]
        P = self.propagator(t)
        return P[:n, :n] @ np.asarray(x0, dtype=float) + P[:n, n]

    def derivative(self, x) -> np.ndarray:
        return self.A @ np.asarray(x, dtype=float) + self.b

    def sample_step(self, horizon: float) -> float:
        rate = max((abs(e) for e in np.linalg.eigvals(self.A)), default=0.0)
        step = horizon / 64
        if rate > 0:
            step = min(step, 1 / (16 * rate))
        return step


@dataclass(frozen=True)
class Threshold:
    """The condition ``c.x <op> level`` of a resource, named as in its condition table."""

    name: str
    weights: np.ndarray
    op: str
    level: float

    def __post_init__(self):
        if self.op not in OPERATORS:
            raise ValueError(f"condition '{self.name}': operator '{self.op}' is not one of {', '.join(OPERATORS)}")

    @property
    def band(self) -> float:
        return STATE_TOL * max(1.0, abs(self.level))

    def g(self, x) -> float:
        return float(self.weights @ np.asarray(x, dtype=float) - self.level)

    def holds_value(self, g: float) -> bool:
        band = self.band
        return {"=": abs(g) <= band, ">=": g >= -band, ">": g > band, "<=": g <= band, "<": g < -band}[self.op]

    def holds(self, x) -> bool:
        return self.holds_value(self.g(x))

    def crosses(self, ga: float, gb: float) -> bool:
        """Whether g, monotone from ga to gb, crosses zero towards the side where the condition holds."""
        up, down = ga < 0 <= gb or (ga == 0 < gb), ga > 0 >= gb or (ga == 0 > gb)
        return {"=": up or down, ">=": up, ">": up, "<=": down, "<": down}[self.op]

    def touches(self, ga: float, gb: float) -> bool:
        """Whether g, monotone from ga towards the side where the condition holds, ends at an extremum gb
        within the band of zero: reached up to rounding, whether or not the rounding makes it cross."""
        if abs(gb) > self.band:
            return False
        return {"=": True, ">=": gb > ga, ">": gb > ga, "<=": gb < ga, "<": gb < ga}[self.op]


def crossings(mode: LinearMode, x0, threshold: Threshold, horizon: float) -> list[float]:
    """Every instant in (0, horizon] at which ``threshold`` becomes true along the flow of ``mode`` from x0.

    An instant where it is already true at 0 is not listed (it is not a change).
    """
    return list(_entries(mode, np.asarray(x0, dtype=float), threshold, horizon))


def first_event(mode: LinearMode, x0, thresholds, horizon: float):
    """(t, names) of the earliest instant in [0, horizon] at which some thresholds are true, or None.

    A threshold already true at 0 gives t = 0. All thresholds becoming true
    within ``TIME_TOL`` of the earliest one are named, in the given order.
    """
    x0 = np.asarray(x0, dtype=float)
    found = []
    for threshold in thresholds:
        if threshold.holds(x0):
            found.append((0.0, threshold.name))
            continue
        t = next(_entries(mode, x0, threshold, horizon), None)
        if t is not None:
            found.append((t, threshold.name))
    if not found:
        return None
    earliest = min(t for t, _ in found)
    limit = earliest + TIME_TOL * max(1.0, earliest) * 8
    return earliest, tuple(name for t, name in found if t <= limit)


def _entries(mode: LinearMode, x0: np.ndarray, threshold: Threshold, horizon: float):
    """Yield, in time order, the instants in (0, horizon] at which the threshold goes from false to true."""
    if horizon <= 0:
        return
    c = threshold.weights
    step = mode.sample_step(horizon)
    count = max(1, math.ceil(horizon / step))
    step = horizon / count
    P = mode.propagator(step)
    n = len(x0)

    def advance(x):
        return P[:n, :n] @ x + P[:n, n]

    def g_at(origin, s):
        return threshold.g(mode.state_at(origin, s))

    def slope_at(origin, s):
        return float(c @ mode.derivative(mode.state_at(origin, s)))

    x, t0, last = x0, 0.0, None
    for _ in range(count):
        x_next = advance(x)
        # g is monotone on each piece: the step split at the extremum of g, if it has one
        g0, g1 = threshold.g(x), threshold.g(x_next)
        pieces = [(0.0, step, g0, g1, False)]
        d0, d1 = float(c @ mode.derivative(x)), float(c @ mode.derivative(x_next))
        if d0 * d1 < 0:
            s_star = brentq(lambda s: slope_at(x, s), 0.0, step, xtol=TIME_TOL)
            g_star = g_at(x, s_star)
            pieces = [(0.0, s_star, g0, g_star, True), (s_star, step, g_star, g1, False)]
        touched = False
        for a, b, ga, gb, ends_at_extremum in pieces:
            if ends_at_extremum and threshold.touches(ga, gb):
                s_event, touched = b, True  # g turns within the band: one event, at the extremum
            elif threshold.crosses(ga, gb) and not (touched and abs(ga) <= threshold.band):
                s_event = a if ga == 0 else brentq(lambda s: g_at(x, s), a, b, xtol=TIME_TOL)
            else:
                continue
            t = t0 + s_event
            if t > 0 and (last is None or t - last > 8 * TIME_TOL * max(1.0, t)):
                yield t
                last = t
        x, t0 = x_next, t0 + step
