"""The figures of the chapter on PH curves (S0.2-S0.6) show what the chapter says.

The generic toolkit tests (test_figure_toolkit.py) already check that every figure's frames
and drag maps are its ``compute``; here ``compute`` itself is checked against references
computed in this file (complex arithmetic by hand, ordinary curve functions of cagd.curves,
numerical quadrature), for random drags and for every frame.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from cagd import bernstein, curves, ph
from cagd.plot import REGISTRY, static
from cagd.plot.figures import ph_curves

RNG = np.random.default_rng(12)
IDS = ["S0.2-ph-cubic", "S0.3-ph-quintic", "S0.4-arc-length", "S0.5-offsets", "S0.6-hermite"]


def test_the_chapter_figures_are_registered():
    assert set(IDS) <= set(REGISTRY)


@pytest.mark.parametrize("fid", IDS)
def test_page_weight_of_each_figure_is_small(fid):
    assert len(static.html(REGISTRY[fid]())) < 250_000  # bytes: the page stays a few hundred KB


def test_S0_2_figure_shows_both_polygon_conditions_for_any_drag():
    """S0.2: for random preimages, the bars L2 and √(L1 L3) are equal, the legs are those of
    the control polygon, and they turn by equal angles; the curve is the Bézier curve of the
    polygon (cagd.curves)."""
    fig = REGISTRY["S0.2-ph-cubic"]()
    for _ in range(20):
        w = RNG.normal(size=(2, 2))
        data = fig.compute(points=w)
        bars = np.asarray(data["lengths"]["y"])
        assert math.isclose(bars[1], bars[2], rel_tol=1e-12)
        polygon = np.column_stack([data["polygon"]["x"], data["polygon"]["y"]])
        legs = np.column_stack([data["legs"]["x"], data["legs"]["y"]])[1::2]
        np.testing.assert_allclose(legs, np.diff(polygon, axis=0), rtol=1e-12, atol=1e-14)
        np.testing.assert_allclose(bars[[0, 1, 3]], np.hypot(legs[:, 0], legs[:, 1]), rtol=1e-12)
        z = legs[:, 0] + 1j * legs[:, 1]
        np.testing.assert_allclose(np.angle(z[1] / z[0]), np.angle(z[2] / z[1]), atol=1e-12)
        curve = np.column_stack([data["curve"]["x"], data["curve"]["y"]])
        np.testing.assert_allclose(curve, curves.evaluate(polygon, ph_curves.T), atol=1e-13)


def test_S0_3_figure_speed_is_the_modulus_of_w_squared_and_length_its_integral():
    """S0.3/S0.4: σ(t) = |w(t)|² with w(t) evaluated by hand, |r'| = σ from the control points,
    and s(1) equals the trapezoid rule of |r'| on a fine grid."""
    fig = REGISTRY["S0.3-ph-quintic"]()
    t = ph_curves.T
    for _ in range(10):
        w = RNG.normal(size=(3, 2))
        data = fig.compute(points=w)
        z = w[:, 0] + 1j * w[:, 1]
        wt = z[0] * (1 - t) ** 2 + 2 * z[1] * t * (1 - t) + z[2] * t * t
        np.testing.assert_allclose(data["speed"]["y"], np.abs(wt) ** 2, rtol=1e-12, atol=1e-14)
        polygon = np.column_stack([data["polygon"]["x"], data["polygon"]["y"]])
        fine = np.linspace(0, 1, 20001)
        speed = np.hypot(*bernstein.evaluate(curves.hodograph(polygon), fine).T)
        np.testing.assert_allclose(data["length"]["y"][-1], np.trapezoid(speed, fine), rtol=1e-7)


def test_S0_4_figure_point_sits_at_the_chosen_fraction_of_the_length():
    """S0.4: at every stop of the slider the point r(t) is at arc length fraction · L, by the
    trapezoid rule of |r'| (from the control points) up to that t."""
    fig = REGISTRY["S0.4-arc-length"]()
    w = ph_curves.SPEED_W
    polygon = ph.control_points(w)
    total = np.trapezoid(np.hypot(*bernstein.evaluate(curves.hodograph(polygon), np.linspace(0, 1, 20001)).T),
                         np.linspace(0, 1, 20001))
    for fraction in fig.controls[0].grid:
        data = fig.compute(fraction=fraction)
        t = data["graph point"]["x"][0]
        fine = np.linspace(0, t, 20001)
        s = np.trapezoid(np.hypot(*bernstein.evaluate(curves.hodograph(polygon), fine).T), fine)
        assert math.isclose(s, fraction * total, rel_tol=1e-6, abs_tol=1e-9)
        np.testing.assert_allclose([data["point"]["x"][0], data["point"]["y"][0]],
                                   curves.evaluate(polygon, t), atol=1e-13)


def test_S0_5_figure_offsets_are_at_distance_d_and_cusps_where_d_kappa_is_minus_one():
    """S0.5: every frame's PH offset is r + d n (normal from cagd.curves.hodograph), the
    weights are positive, the cusps satisfy 1 + d κ = 0; the ordinary offset likewise."""
    fig = REGISTRY["S0.5-offsets"]()
    w = ph_curves.OFFSET_W
    polygon = ph.control_points(w)
    t = ph_curves.T_FRAMES
    h = bernstein.evaluate(curves.hodograph(polygon), t)
    normal = np.column_stack([h[:, 1], -h[:, 0]]) / np.hypot(h[:, 0], h[:, 1])[:, None]
    g = bernstein.evaluate(curves.hodograph(ph_curves.ORDINARY), t)
    ordinary_normal = np.column_stack([g[:, 1], -g[:, 0]]) / np.hypot(g[:, 0], g[:, 1])[:, None]
    seen_cusps = 0
    for d in fig.controls[0].grid:
        data = fig.compute(d=d)
        off = np.column_stack([data["offset"]["x"], data["offset"]["y"]])
        np.testing.assert_allclose(off, curves.evaluate(polygon, t) + d * normal, atol=1e-9)
        assert np.all(ph.offset(w, d).weights > 0)
        ordinary = np.column_stack([data["ordinary offset"]["x"], data["ordinary offset"]["y"]])
        np.testing.assert_allclose(ordinary, curves.evaluate(ph_curves.ORDINARY, t) + d * ordinary_normal, atol=1e-12)
        for c in ph.offset_cusps(w, d):
            assert abs(1 + d * curves.curvature(polygon, c)) < 1e-9
        seen_cusps += len(data["cusps"]["x"])
    assert seen_cusps > 0  # some stop of the slider shows the cusps


def test_S0_6_figure_every_frame_interpolates_and_marks_one_of_the_four():
    """S0.6: at every pair of angles each quintic runs from (0,0) to (1,0) with the chosen unit
    tangents (from the sampled curve's ends), the "good" curve is one of the four, and the
    readout marks exactly one line as good."""
    fig = REGISTRY["S0.6-hermite"]()
    for values in fig.frame_values()[::5]:
        data = fig.compute(**values)
        quintics = [np.column_stack([data[f"quintic {i}"]["x"], data[f"quintic {i}"]["y"]]) for i in range(4)]
        for q in quintics:
            np.testing.assert_allclose(q[0], [0, 0], atol=1e-13)
            np.testing.assert_allclose(q[-1], [1, 0], atol=1e-12)
            direction = np.angle(complex(*(q[1] - q[0])), deg=True)
            assert abs(direction - values["theta0"]) < 10  # the first chord, t in [0, 1/60], follows r'(0)
        good = np.column_stack([data["good"]["x"], data["good"]["y"]])
        assert any(np.allclose(good, q, atol=1e-13) for q in quintics)
        assert data["label"]["text"][0].count("← good") == 1
        cubic = np.column_stack([data["cubic"]["x"], data["cubic"]["y"]])
        np.testing.assert_allclose([cubic[0], cubic[-1]], [[0, 0], [1, 0]], atol=1e-14)


def test_S0_6_figure_tangent_angles_travel_the_rotation_index():
    """S0.6: the right plot's graph of θ(t) − θ(0) (in turns) starts at 0, ends at the turn
    between the end derivatives (mod 1), and its total up-and-down travel is the rotation
    index of the readout (here checked against the tangent of the sampled curve itself)."""
    fig = REGISTRY["S0.6-hermite"]()
    for values in fig.frame_values()[::7]:
        data = fig.compute(**values)
        found = ph.hermite_quintics(*ph_curves._in_chord_frame(values["theta0"], values["theta1"]))
        for i, c in enumerate(found):
            turns = np.asarray(data[f"angle {i}"]["y"])
            if not np.isfinite(c.rotation_index):
                continue
            assert turns[0] == 0
            end = (values["theta1"] - values["theta0"]) / 360
            assert abs((turns[-1] - end + 0.5) % 1 - 0.5) < 1e-9
            t = np.linspace(0, 1, 20001)
            h = bernstein.evaluate(curves.hodograph(c.points), t)
            angle = np.unwrap(np.arctan2(h[:, 1], h[:, 0])) / (2 * np.pi)
            np.testing.assert_allclose(turns, np.interp(ph_curves.T_FRAMES, t, angle - angle[0]), atol=1e-6)
            assert math.isclose(np.abs(np.diff(angle)).sum(), c.rotation_index, rel_tol=1e-4)
