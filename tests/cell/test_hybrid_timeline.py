"""The timeline of a hybrid resource run: bands at the switch times, curves on the motion profile."""

import numpy as np
from lxml import etree

from pn2plc.cell.hybrid_timeline import curves, state_bands, svg_bytes, write_svg
from tests.cell.test_hybrid import arm_run

SVG = "{http://www.w3.org/2000/svg}"
P, A, VMAX, START = 2.0, 0.25, 0.5, 1.0  # cruise from 3 s to 5 s, stop at 7 s


def trapezoid(t):
    """Position of the arm started at START, by the textbook formula of the trapezoidal profile."""
    t1, t2, t3 = START + VMAX / A, START + P / VMAX, START + P / VMAX + VMAX / A
    if t <= START:
        return 0.0
    if t <= t1:
        return A * (t - START) ** 2 / 2
    if t <= t2:
        return VMAX * VMAX / (2 * A) + VMAX * (t - t1)
    if t <= t3:
        return P - A * (t3 - t) ** 2 / 2
    return P


def test_state_bands_switch_at_the_event_times():
    run = arm_run(P, A, VMAX, START)
    service, motion = state_bands(run)
    assert [(round(a, 9), round(b, 9), s) for a, b, s in service] == [
        (0.0, 1.0, "assigned"), (1.0, 7.0, "moving"), (7.0, 61.0, "assigned")]  # acquired at 0 s
    assert [(round(a, 9), round(b, 9), s) for a, b, s in motion] == [
        (0.0, 1.0, "stopped"), (1.0, 3.0, "accelerating"), (3.0, 5.0, "constant_speed"),
        (5.0, 7.0, "decelerating"), (7.0, 61.0, "stopped")]


def test_curves_follow_the_trapezoidal_profile():
    run = arm_run(P, A, VMAX, START)
    for times, values in curves(run):
        expected = np.array([trapezoid(t) for t in times])
        assert np.allclose(values[:, 0], expected, atol=1e-9)


def test_the_picture_has_a_band_per_stretch_a_curve_per_variable_and_the_events(tmp_path):
    run = arm_run(P, A, VMAX, START)
    data = svg_bytes(run, ("x1", "x2"))
    root = etree.fromstring(data)
    bands = sum(len(row) for row in state_bands(run))
    assert len(root.findall(f".//{SVG}rect[@class='state']")) == bands
    assert len(root.findall(f".//{SVG}polyline[@class='flow']")) == 2
    assert len(root.findall(f".//{SVG}line[@class='event']")) == 2 * len(run.events)
    path = tmp_path / "arm.svg"
    write_svg(arm_run(P, A, VMAX, START), ("x1", "x2"), path)
    assert path.read_bytes() == data  # same run, same bytes
