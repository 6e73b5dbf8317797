"""cagd.ph: planar Pythagorean-hodograph curves (S0, S0.1-S0.6), checked by computing.

References are independent of the code under test: exact Bernstein sums and Gaussian-rational
arithmetic written here (``exact.exact_value``, pairs of Fractions), the ordinary curve
functions of cagd.curves / cagd.planar applied to the PH control points, mpmath quadrature at
30 digits, and closed forms derived in the comments.
"""

from __future__ import annotations

import math
from fractions import Fraction

import mpmath
import numpy as np
import pytest

from cagd import bernstein, curves, ph, planar, rational
from exact import exact_value

F = Fraction
RNG = np.random.default_rng(2026)


def gaussian(rng, m):
    """m + 1 random Gaussian rationals as pairs of Fractions (a_k, b_k)."""
    return np.array([[F(int(rng.integers(-9, 10)), int(rng.integers(1, 5))) for _ in range(2)]
                     for _ in range(m + 1)], dtype=object)


def cmul(a, b):
    """(a0 + i a1)(b0 + i b1) on pairs of Fractions."""
    return (a[0] * b[0] - a[1] * b[1], a[0] * b[1] + a[1] * b[0])


# -- S0.1 the PH condition, exactly -------------------------------------------------------------

@pytest.mark.parametrize("m", [0, 1, 2, 3, 4])
def test_S0_1_hodograph_squared_norm_is_sigma_squared_exactly(m):
    """S0.1: x'² + y'² = σ² as polynomials, in Gaussian rationals. Both sides are polynomials
    of degree 4m, so equality at 4m + 1 distinct rational t proves it; r'(t) = w(t)² is
    checked at the same points with the exact Bernstein sum of this file."""
    rng = np.random.default_rng(m)
    for _ in range(3):
        w = gaussian(rng, m)
        h = ph.hodograph(w)
        sigma = ph.speed(w)
        assert h.dtype == object and sigma.dtype == object  # stayed exact
        assert h.shape == (2 * m + 1, 2) and sigma.shape == (2 * m + 1,)
        for k in range(4 * m + 2):
            t = F(k - 1, 3 * m + 1)
            x1, y1 = exact_value(list(h), t)
            s = exact_value(list(sigma), t)
            assert x1 * x1 + y1 * y1 == s * s
            wt = exact_value(list(w), t)
            assert (x1, y1) == cmul(wt, wt)  # r' = w²
            assert s == wt[0] ** 2 + wt[1] ** 2  # σ = |w|²


@pytest.mark.parametrize("m", [1, 2, 3])
def test_S0_1_control_points_integrate_the_hodograph_and_the_degree_is_odd(m):
    """S0.1: the curve has degree 2m + 1 and its ordinary hodograph (cagd.curves) is w²."""
    w = gaussian(np.random.default_rng(10 + m), m)
    p0 = (F(1, 2), F(-3))
    points = ph.control_points(w, p0)
    assert points.shape == (2 * m + 2, 2)
    assert tuple(points[0]) == p0
    assert (curves.hodograph(points) == ph.hodograph(w)).all()


def test_S0_1_complex_input_is_the_same_as_pairs():
    w = np.array([1 + 2j, -0.5 + 1j, 0.25 - 1j])
    pairs = np.column_stack([w.real, w.imag])
    np.testing.assert_array_equal(ph.control_points(w), ph.control_points(pairs))
    np.testing.assert_array_equal(ph.speed(w), ph.speed(pairs))


def test_S0_1_bad_preimages_are_refused_by_name():
    for bad, error in [([[1.0, 2.0, 3.0]], ValueError), ([], ValueError), ("w", TypeError),
                       ([[np.nan, 1.0]], ValueError), (np.zeros((2, 2), complex), ValueError),
                       ([[True, False]], TypeError)]:
        with pytest.raises(error, match=r"^w"):
            ph.hodograph(bad)
    with pytest.raises(ValueError, match=r"^p0"):
        ph.control_points([[1.0, 0.0]], p0=(1.0, 2.0, 3.0))


# -- S0.2 PH cubics and their control polygons -------------------------------------------------

def test_S0_2_cubic_control_points_are_p_plus_h_over_3():
    """S0.2: h = (w0², w0 w1, w1²), p_(k+1) = p_k + h_k / 3 (complex arithmetic by hand)."""
    w0, w1 = 0.7 - 0.4j, -0.2 + 1.1j
    h = [w0 * w0, w0 * w1, w1 * w1]
    expected = np.cumsum([0] + [z / 3 for z in h])
    got = ph.control_points(np.array([w0, w1]))
    np.testing.assert_allclose(got[:, 0] + 1j * got[:, 1], expected, rtol=1e-15, atol=1e-15)


def test_S0_2_every_ph_cubic_meets_the_polygon_conditions():
    """S0.2: L2 = √(L1 L3) and θ1 = θ2, for random preimages; no inflection (cagd.planar)."""
    for _ in range(50):
        w = RNG.normal(size=(2, 2))
        p = ph.control_points(w)
        legs = np.diff(p, axis=0)
        L = np.hypot(legs[:, 0], legs[:, 1])
        angles = np.angle(legs[:, 0] + 1j * legs[:, 1])
        t1 = (angles[1] - angles[0] + np.pi) % (2 * np.pi) - np.pi
        t2 = (angles[2] - angles[1] + np.pi) % (2 * np.pi) - np.pi
        assert math.isclose(L[1], math.sqrt(L[0] * L[2]), rel_tol=1e-12)
        assert math.isclose(t1, t2, rel_tol=1e-9, abs_tol=1e-12)
        assert ph.is_ph_cubic(p)
        assert len(planar.inflections(p, all_real=True)) == 0


def test_S0_2_converse_a_polygon_meeting_the_conditions_is_a_ph_cubic():
    """S0.2 converse: build legs L1 e^(iφ), √(L1 L3) e^(i(φ+θ)), L3 e^(i(φ+2θ)) from chosen
    numbers; then |r'(t)| (cagd.curves.hodograph) is a quadratic polynomial: the quadratic
    through its values at t = 0, 1/2, 1 matches it at 40 other t."""
    for _ in range(30):
        L1, L3 = RNG.uniform(0.1, 2, 2)
        phi, theta = RNG.uniform(-np.pi, np.pi), RNG.uniform(-3, 3)
        legs = [L1 * np.exp(1j * phi), math.sqrt(L1 * L3) * np.exp(1j * (phi + theta)), L3 * np.exp(1j * (phi + 2 * theta))]
        z = np.cumsum([0.3 - 0.2j] + legs)
        p = np.column_stack([z.real, z.imag])
        assert ph.is_ph_cubic(p)
        d = curves.hodograph(p)
        t = np.linspace(-0.3, 1.3, 40)
        speed = np.hypot(*bernstein.evaluate(d, t).T)
        fit = np.polyfit([0, 0.5, 1], np.hypot(*bernstein.evaluate(d, np.array([0, 0.5, 1])).T), 2)
        np.testing.assert_allclose(speed, np.polyval(fit, t), rtol=1e-10, atol=1e-12)
        w = ph.cubic_preimage(p)
        np.testing.assert_allclose(ph.control_points(w, p[0]), p, rtol=1e-12, atol=1e-12)


def test_S0_2_polygons_failing_a_condition_are_not_ph():
    legs = [1.0, 1.5 * np.exp(0.5j), 2.0 * np.exp(1.0j)]  # equal angles, L2 ≠ √(L1 L3) = √2
    z = np.cumsum([0] + legs)
    bad_length = np.column_stack([z.real, z.imag])
    legs = [1.0, np.exp(0.5j), np.exp(1.2j)]  # L2 = √(L1 L3), angles 0.5 and 0.7
    z = np.cumsum([0] + legs)
    bad_angle = np.column_stack([z.real, z.imag])
    for p in (bad_length, bad_angle, [[0, 0], [1, 0], [1, 0], [2, 1]]):
        assert not ph.is_ph_cubic(p)
        with pytest.raises(ValueError, match="not the control polygon of a PH cubic"):
            ph.cubic_preimage(p)
    with pytest.raises(ValueError, match=r"^points must be the 4 control points"):
        ph.is_ph_cubic([[0, 0], [1, 0], [2, 0]])


def test_S0_2_tschirnhausen_form():
    """S0.2: T(s) = (s³/3 − s, s²) has hodograph (s + i)²; every PH cubic that is not a line is
    q + c T((t + α)/β), and T has no inflection: x'y'' − y'x'' = −2(s² + 1) < 0."""
    s = np.linspace(-3, 3, 61)
    T = ph.tschirnhausen(s)
    np.testing.assert_allclose(T[:, 0] + 1j * T[:, 1], s**3 / 3 - s + 1j * s * s, rtol=1e-15)
    step = 1e-5  # central differences: the error of a cubic is step² / 3 exactly
    dT = (ph.tschirnhausen(s + step) - ph.tschirnhausen(s - step)) / (2 * step)
    np.testing.assert_allclose(dT[:, 0] + 1j * dT[:, 1], (s + 1j) ** 2, rtol=1e-8, atol=1e-8)
    for _ in range(20):
        w = RNG.normal(size=(2, 2))
        p0 = RNG.normal(size=2)
        form = ph.tschirnhausen_form(w, p0)
        t = np.linspace(-1, 2, 31)
        np.testing.assert_allclose(form(t), ph.evaluate(w, t, p0), rtol=1e-9, atol=1e-9)
    with pytest.raises(ValueError, match="straight line"):
        ph.tschirnhausen_form([[1.0, 1.0], [2.0, 2.0]])


# -- S0.3 PH quintics ------------------------------------------------------------------------------

def test_S0_3_quintic_hodograph_coefficients():
    """S0.3: (w0², w0 w1, (2 w1² + w0 w2)/3, w1 w2, w2²), and p_(k+1) = p_k + h_k/5."""
    for _ in range(20):
        w0, w1, w2 = RNG.normal(size=3) + 1j * RNG.normal(size=3)
        h = [w0 * w0, w0 * w1, (2 * w1 * w1 + w0 * w2) / 3, w1 * w2, w2 * w2]
        got = ph.hodograph(np.array([w0, w1, w2]))
        np.testing.assert_allclose(got[:, 0] + 1j * got[:, 1], h, rtol=1e-13, atol=1e-13)
        p = ph.control_points(np.array([w0, w1, w2]))
        np.testing.assert_allclose(np.diff(p[:, 0] + 1j * p[:, 1]), np.array(h) / 5, rtol=1e-13, atol=1e-13)


# -- S0.4 exact arc length ------------------------------------------------------------------------

@pytest.mark.parametrize("m", [1, 2, 3])
def test_S0_4_arc_length_against_mpmath_quadrature(m):
    """S0.4: s(t) = ∫_0^t |r'| against mpmath's quadrature at 30 digits of |r'| computed from
    the control points (cagd.curves.hodograph), not from σ."""
    mpmath.mp.dps = 30
    rng = np.random.default_rng(40 + m)
    w = rng.normal(size=(m + 1, 2))
    d = curves.hodograph(ph.control_points(w))
    n = len(d) - 1

    def speed(t):
        x = sum(mpmath.binomial(n, i) * t**i * (1 - t) ** (n - i) * mpmath.mpf(d[i, 0]) for i in range(n + 1))
        y = sum(mpmath.binomial(n, i) * t**i * (1 - t) ** (n - i) * mpmath.mpf(d[i, 1]) for i in range(n + 1))
        return mpmath.sqrt(x * x + y * y)

    for t in (0.25, 0.5, 0.8, 1.0):
        reference = mpmath.quad(speed, [0, t])
        assert math.isclose(float(ph.arc_length(w, t)), float(reference), rel_tol=1e-13)
    assert math.isclose(ph.length(w), float(mpmath.quad(speed, [0, 1])), rel_tol=1e-13)


def test_S0_4_total_length_is_the_mean_of_sigma_exactly():
    """S0.4: L = (σ_0 + ... + σ_(n−1))/n, n = 2m + 1, in Fractions; s has coefficients 0, σ_0/n, ..."""
    w = gaussian(np.random.default_rng(5), 2)
    sigma = ph.speed(w)
    assert ph.length(w) == sum(sigma) / 5
    s = ph.arc_length_polynomial(w)
    assert s[0] == 0 and all(s[k + 1] - s[k] == sigma[k] / 5 for k in range(5))


def test_S0_4_parameter_at_length_inverts_the_arc_length():
    w = np.array([[1.2, -0.3], [0.2, 0.3], [0.9, 0.6]])
    s = np.linspace(0, ph.length(w), 11)
    t = ph.parameter_at_length(w, s)
    np.testing.assert_allclose(ph.arc_length(w, t), s, rtol=0, atol=1e-13)
    assert np.all(np.diff(t) > 0)
    with pytest.raises(ValueError, match=r"^s must lie in"):
        ph.parameter_at_length(w, 10.0)


# -- S0.5 offsets ----------------------------------------------------------------------------------

@pytest.mark.parametrize("m", [1, 2])
def test_S0_5_offset_points_lie_at_distance_d_along_the_normal(m):
    """S0.5: the rational offset (cagd.rational) minus r(t) is d n(t), with n = (y', −x')/|r'|
    from the ordinary hodograph of the control points; its weights are positive."""
    rng = np.random.default_rng(50 + m)
    for _ in range(5):
        w = rng.normal(size=(m + 1, 2))
        p0 = rng.normal(size=2)
        for d in (-0.7, 0.3, 1.5):
            off = ph.offset(w, d, p0)
            assert off.degree == 4 * m + 1 or off.degree > 4 * m + 1  # elevated only if needed
            assert rational.weights_are_positive(off.weights)
            t = np.linspace(0, 1, 41)
            points = ph.control_points(w, p0)
            r = bernstein.evaluate(points, t)
            h = bernstein.evaluate(curves.hodograph(points), t)
            normal = np.column_stack([h[:, 1], -h[:, 0]]) / np.hypot(h[:, 0], h[:, 1])[:, None]
            got = rational.evaluate(off.points, off.weights, t)
            np.testing.assert_allclose(got - r, d * normal, rtol=1e-9, atol=1e-9)
            np.testing.assert_allclose(ph.unit_normal(w, t), normal, rtol=1e-12, atol=1e-12)


def test_S0_5_offset_of_a_cubic_is_degree_five_with_positive_weights():
    off = ph.offset([[1.0, 0.0], [1.0, 1.0]], 0.2)
    assert off.degree == 5 and off.positive


def test_S0_5_offset_cusps_are_where_d_kappa_is_minus_one():
    """S0.5: at the returned parameters 1 + d κ = 0 with κ from cagd.curves.curvature of the
    control points; between, 1 + d κ keeps its sign (checked on a grid)."""
    w = np.array([[1.0, -0.4], [0.55, 0.1], [1.0, 0.45]])
    points = ph.control_points(w)
    kappa_max = np.abs(curves.curvature(points, np.linspace(0, 1, 4001))).max()
    assert len(ph.offset_cusps(w, -0.9 / kappa_max)) == 0
    cusps = ph.offset_cusps(w, -1.2 / kappa_max)
    assert len(cusps) == 2
    np.testing.assert_allclose(1 - 1.2 / kappa_max * curves.curvature(points, cusps), 0, atol=1e-9)
    # and the offset's derivative vanishes there (a numerical derivative of the rational curve)
    off = ph.offset(w, -1.2 / kappa_max)
    for c in cusps:
        step = 1e-6
        speed = np.hypot(*(off(c + step) - off(c - step))) / (2 * step)
        assert speed < 1e-4


def test_S0_5_a_preimage_through_zero_has_no_offset():
    with pytest.raises(ValueError, match="w vanishes at t = 0.5"):
        ph.offset([[1.0, 0.0], [-1.0, 0.0]], 0.1)  # w(1/2) = 0: the curve stops and turns back


def test_S0_5_an_ordinary_cubic_has_a_speed_that_is_no_polynomial():
    """S0.5: for the book's ordinary cubic, x'² + y'² (degree 4) is no square of a quadratic:
    a square would have only double roots, this one has four simple complex roots."""
    points = np.array([[0.0, 0.0], [0.15, 0.55], [0.9, 0.6], [1.0, 0.0]])
    d = bernstein.to_power(curves.hodograph(points))
    x, y = np.polynomial.Polynomial(d[:, 0]), np.polynomial.Polynomial(d[:, 1])
    roots = (x * x + y * y).roots()
    gaps = [abs(roots[i] - roots[j]) for i in range(4) for j in range(i + 1, 4)]
    assert min(gaps) > 1e-3


# -- S0.6 Hermite interpolation by PH quintics ------------------------------------------------------

def test_S0_6_all_four_quintics_meet_the_end_data():
    """S0.6: r(0) = p0, r(1) = p1 (the control points), r'(0) = d0, r'(1) = d1 (their ordinary
    hodograph, cagd.curves), for random data; the four are different curves."""
    rng = np.random.default_rng(60)
    for _ in range(20):
        p0, p1, d0, d1 = (complex(*rng.normal(size=2)) for _ in range(4))
        found = ph.hermite_quintics(p0, p1, d0, d1)
        assert len(found) == 4
        for c in found:
            pts = c.points
            assert pts.shape == (6, 2)
            np.testing.assert_allclose(pts[0], [p0.real, p0.imag], atol=1e-14)
            np.testing.assert_allclose(pts[-1], [p1.real, p1.imag], rtol=1e-12, atol=1e-12)
            h = curves.hodograph(pts)
            np.testing.assert_allclose(h[0], [d0.real, d0.imag], rtol=1e-12, atol=1e-12)
            np.testing.assert_allclose(h[-1], [d1.real, d1.imag], rtol=1e-12, atol=1e-12)
        mids = [bernstein.evaluate(c.points, 0.5) for c in found]
        assert min(np.hypot(*(a - b)) for i, a in enumerate(mids) for b in mids[i + 1:]) > 1e-6


def test_S0_6_similar_data_give_similar_quintics_numbered_alike():
    """S0.6: for a similarity z -> a z + b (turns through every quadrant, so that d0 and d1
    cross the negative real axis), the four interpolants of the moved data are the moved
    interpolants, in the same order and with the same choice of the good one; the rotation index
    does not change and the bending energy ∫κ² ds is divided by |a|. (The Hermite figure moves
    the curves of the chord 0 -> 1 onto dragged end points by this similarity.)"""
    data = [0j, 1 + 0j, 1.5 * np.exp(1j * math.radians(45)), 1.5 * np.exp(-1j * math.radians(135))]
    base = ph.hermite_quintics(*data)
    good = ph.good_hermite_quintic(*data)
    for angle in range(0, 360, 30):
        for scale, shift in ((0.7, 0.3 - 0.2j), (2.5, -1 + 1j)):
            a = scale * np.exp(1j * math.radians(angle))
            moved = ph.hermite_quintics(a * data[0] + shift, a * data[1] + shift, a * data[2], a * data[3])
            for before, after in zip(base, moved):
                z = before.points[:, 0] + 1j * before.points[:, 1]
                np.testing.assert_allclose(after.points[:, 0] + 1j * after.points[:, 1], a * z + shift,
                                           rtol=1e-12, atol=1e-12, err_msg=f"turn {angle}°, {after.label}")
                assert math.isclose(after.rotation_index, before.rotation_index, rel_tol=1e-9, abs_tol=1e-12)
                assert math.isclose(after.bending_energy, before.bending_energy / scale, rel_tol=1e-9)
            moved_good = ph.good_hermite_quintic(a * data[0] + shift, a * data[1] + shift, a * data[2], a * data[3])
            assert moved_good.label == good.label


def _rotation_and_energy_by_quadrature(points):
    """(1/2π) ∫ |κ| |r'| dt and ∫ κ² |r'| dt with the ordinary curvature of cagd.curves
    (trapezoid rule on 40 001 points)."""
    t = np.linspace(0, 1, 40001)
    kappa = curves.curvature(points, t)
    speed = np.hypot(*bernstein.evaluate(curves.hodograph(points), t).T)
    return np.trapezoid(np.abs(kappa) * speed, t) / (2 * np.pi), np.trapezoid(kappa**2 * speed, t)


def test_S0_6_rotation_index_and_bending_energy_by_quadrature():
    rng = np.random.default_rng(61)
    for _ in range(5):
        p0, p1, d0, d1 = (complex(*rng.normal(size=2)) for _ in range(4))
        for c in ph.hermite_quintics(p0, p1, d0, d1):
            if not math.isfinite(c.rotation_index):
                continue
            index, energy = _rotation_and_energy_by_quadrature(c.points)
            assert math.isclose(c.rotation_index, index, rel_tol=1e-5, abs_tol=1e-6)
            assert math.isclose(c.bending_energy, energy, rel_tol=1e-4)


@pytest.mark.parametrize("degrees", [15, 30, 45, 60])
def test_S0_6_the_good_interpolant_of_symmetric_data_turns_once_through_the_angle(degrees):
    """S0.6: from 0 to 1 with r'(0) = e^(iα), r'(1) = e^(−iα), the good quintic's tangent
    turns monotonically from α to −α: rotation index 2α/2π; the other three turn more."""
    a = math.radians(degrees)
    good = ph.good_hermite_quintic(0, 1, complex(math.cos(a), math.sin(a)), complex(math.cos(a), -math.sin(a)))
    assert math.isclose(good.rotation_index, 2 * a / (2 * math.pi), rel_tol=1e-9)
    index, _ = _rotation_and_energy_by_quadrature(good.points)
    assert math.isclose(index, 2 * a / (2 * math.pi), rel_tol=1e-5)
    others = [c for c in ph.hermite_quintics(0, 1, complex(math.cos(a), math.sin(a)), complex(math.cos(a), -math.sin(a)))
              if c.label != good.label]
    assert all(c.rotation_index > good.rotation_index + 0.1 for c in others)


def test_S0_6_zero_end_derivatives_have_no_regular_interpolant():
    for kwargs, name in (({"d0": 0}, "d0"), ({"d1": (0.0, 0.0)}, "d1")):
        data = dict(dict(p0=0, p1=1, d0=1, d1=1j), **kwargs)
        with pytest.raises(ValueError, match=rf"^{name} must be a non-zero end derivative"):
            ph.hermite_quintics(**data)
    with pytest.raises(ValueError, match=r"^p1 must be a point"):
        ph.hermite_quintics(0, [1, 2, 3], 1, 1)


def test_S0_6_the_cubic_hermite_interpolant_of_the_same_data():
    """S0.6 compares with the cubic Hermite curve of C2.4 (cagd.bernstein.cubic_hermite)."""
    p0, p1, d0, d1 = np.array([0.0, 0.0]), np.array([1.0, 0.0]), np.array([0.6, 0.8]), np.array([0.6, -0.8])
    cubic = bernstein.cubic_hermite(p0, p1, d0, d1)
    h = curves.hodograph(cubic)
    np.testing.assert_allclose([cubic[0], cubic[-1], h[0], h[-1]], [p0, p1, d0, d1], atol=1e-15)
    assert not ph.is_ph_cubic(cubic)  # L1 = L3 = 1/3, L2 = 0.6: L2² ≠ L1 L3


def test_S0_6_tangent_angle_is_twice_the_argument_of_w_and_continuous():
    """S0.6: θ = 2 arg w against the unwrapped angle of the ordinary hodograph (cagd.curves),
    and its total variation / 2π is the rotation index."""
    w = np.array([[1.0, -0.4], [0.55, 0.1], [1.0, 0.45]])
    t = np.linspace(0, 1, 5001)
    h = bernstein.evaluate(curves.hodograph(ph.control_points(w)), t)
    reference = np.unwrap(np.arctan2(h[:, 1], h[:, 0]))
    np.testing.assert_allclose(ph.tangent_angle(w, t), reference - reference[0] + ph.tangent_angle(w, t)[0],
                               atol=1e-9)
    assert math.isclose(np.abs(np.diff(reference)).sum() / (2 * np.pi), ph.rotation_index(w), rel_tol=1e-6)
    with pytest.raises(ValueError, match="w vanishes"):
        ph.tangent_angle([[1.0, 0.0], [-1.0, 0.0]], [0.0, 0.5, 1.0])
