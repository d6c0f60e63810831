"""A maximally permissive deadlock-avoiding supervisor as monitor places, when one exists.

The idea of Chen and Li's vector-covering method for flexible manufacturing
systems: the legal markings are those the maximally permissive supervisor
admits (:mod:`pn2plc.supervisor.liveness`); the *first-met bad markings* are
the illegal ones a legal marking reaches in one firing (a controllable one:
legal markings are closed under uncontrollable firings). A set of linear
constraints ``l M <= b`` that every legal marking satisfies and every
first-met bad marking violates gives, as monitor places, a supervisor that
admits exactly the legal markings. Each constraint comes from a small
integer program (scipy's ``milp``: the sparsest ``l`` with coefficients in
``[-K, K]`` separating one bad marking from all legal ones), and each is
reused for every other bad marking it already excludes (a greedy covering,
where Chen and Li minimise the number of constraints with one larger ILP).

When no such constraint exists for some bad marking (the legal set is not the
integer points of a polyhedron there), no monitor-based supervisor is
maximally permissive with these coefficients: :class:`NotSeparable` says which.
"""

from __future__ import annotations

import numpy as np
from scipy.optimize import Bounds, LinearConstraint, milp

from pn2plc.model import Constraint

MAX_COEFFICIENT = 4


class NotSeparable(Exception):
    def __init__(self, marking: dict):
        super().__init__("no linear constraint separates a first-met bad marking from the legal ones")
        self.marking = marking


def linear_text(coeffs: dict) -> str:
    """``a - 2*b + c`` (the constraint grammar of net.yaml)."""
    text = ""
    for place, c in coeffs.items():
        sign = "-" if c < 0 else "+"
        term = place if abs(c) == 1 else f"{abs(c)}*{place}"
        text = (f"-{term}" if sign == "-" else term) if not text else f"{text} {sign} {term}"
    return text


def first_met_bad(plant, legal: np.ndarray) -> np.ndarray:
    """States outside ``legal`` that some legal state reaches in one firing."""
    edge = legal[plant.src] & ~legal[plant.dst]
    return np.unique(plant.dst[edge])


def separating_constraints(plant, legal: np.ndarray, *, prefix: str = "mp",
                           max_coefficient: int = MAX_COEFFICIENT) -> list[Constraint]:
    markings = plant.markings.astype(np.int64)
    good_rows, bad_rows = markings[legal], markings[first_met_bad(plant, legal)]
    # only a place constant over the legal AND the first-met bad markings is useless to a constraint; one
    # constant over the legal ones alone may be the very place that tells a bad marking apart
    both = np.concatenate([good_rows, bad_rows])
    varying = np.flatnonzero(np.ptp(both, axis=0)) if both.shape[0] else np.zeros(0, dtype=np.int64)
    names = [plant.net.place_names[i] for i in varying]
    good = np.unique(good_rows[:, varying], axis=0)
    bad = np.unique(bad_rows[:, varying], axis=0)
    chosen: list[tuple[np.ndarray, int]] = []
    left = list(range(bad.shape[0]))
    while left:
        l, b = _widest(good, bad[left], bad[left[0]], max_coefficient)
        if l is None:
            raise NotSeparable({names[i]: int(v) for i, v in enumerate(bad[left[0]]) if v})
        chosen.append((l, b))
        left = [j for j in left if not l @ bad[j] > b]
    out = []
    for k, (l, b) in enumerate(chosen, 1):
        coeffs = {names[i]: int(v) for i, v in enumerate(l) if v}
        out.append(Constraint(name=f"{prefix}_{k}", coeffs=coeffs, bound=b, text=f"{linear_text(coeffs)} <= {b}"))
    return out


def _widest(good: np.ndarray, bad: np.ndarray, must: np.ndarray, K: int):
    """``(l, b)`` with every good row ``l m <= b``, ``must`` violating it and as many bad rows as possible
    violating it too (binary z_j per bad row, Chen and Li's covering), then the fewest coefficients."""
    n, k = good.shape[1], bad.shape[0]
    big = K * (int(max(good.sum(axis=1).max(initial=0), bad.sum(axis=1).max(initial=0))) + 1) + 1
    # variables: l (n), b (1), |l| (n), z (k)
    size = 2 * n + 1 + k
    rows, lower, upper = [], [], []

    def row(l_part=None, b_part=0.0, abs_part=None, z_part=None):
        r = np.zeros(size)
        if l_part is not None:
            r[:n] = l_part
        r[n] = b_part
        if abs_part is not None:
            r[n + 1:2 * n + 1] = abs_part
        if z_part is not None:
            r[2 * n + 1:] = z_part
        return r

    for m in good:
        rows.append(row(m, -1)); lower.append(-np.inf); upper.append(0)
    rows.append(row(must, -1)); lower.append(1); upper.append(np.inf)
    for j, m in enumerate(bad):  # z_j = 1 only if l m - b >= 1
        z = np.zeros(k); z[j] = -big
        rows.append(row(m, -1, z_part=z)); lower.append(1 - big); upper.append(np.inf)
    for i in range(n):
        e = np.zeros(n); e[i] = 1
        rows.append(row(e, abs_part=-e)); lower.append(-np.inf); upper.append(0)
        rows.append(row(-e, abs_part=-e)); lower.append(-np.inf); upper.append(0)
    objective = row(abs_part=np.ones(n), z_part=-(2 * n * K + 1) * np.ones(k))
    bounds = Bounds(np.concatenate([-K * np.ones(n), [-big], np.zeros(n), np.zeros(k)]),
                    np.concatenate([K * np.ones(n), [big], K * np.ones(n), np.ones(k)]))
    result = milp(objective, constraints=[LinearConstraint(np.array(rows), lower, upper)],
                  integrality=np.ones(size), bounds=bounds)
    if not result.success:
        return None, None
    x = np.rint(result.x).astype(np.int64)
    return x[:n], int(x[n])
