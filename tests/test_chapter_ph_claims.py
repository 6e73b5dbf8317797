"""Every claim of the chapter on PH curves (book/ph-curves.md, S0-S0.6), checked by computing.

Each test carries the content ID in its name. References are computed here: exact Bernstein
sums (``exact.exact_value``), hand-expanded complex arithmetic, mpmath quadrature, numpy's
polynomial roots; the code under test is only asked for what the page says it gives.
"""

from __future__ import annotations

import math
from fractions import Fraction

import mpmath
import numpy as np
import pytest

from cagd import bernstein, curves, ph
from exact import exact_basis, exact_value

F = Fraction
ORDINARY = np.array([[0.0, 0.0], [0.15, 0.55], [0.9, 0.6], [1.0, 0.0]])  # the page's ordinary cubic
QUINTIC = np.array([[1.2, -0.3], [0.2, 0.3], [0.9, 0.6]])  # the page's quintic preimage


def test_S0_intro_the_arc_length_of_the_ordinary_cubic_needs_quadrature():
    """S0: the page's ordinary cubic is not PH (so its length has no closed form here), and
    Gauss–Legendre quadrature converges to mpmath's value without being exact at 2 or 3 nodes."""
    assert not ph.is_ph_cubic(ORDINARY)
    mpmath.mp.dps = 30
    d = curves.hodograph(ORDINARY)

    def speed(t):
        x = (1 - t) ** 2 * d[0, 0] + 2 * t * (1 - t) * d[1, 0] + t * t * d[2, 0]
        y = (1 - t) ** 2 * d[0, 1] + 2 * t * (1 - t) * d[1, 1] + t * t * d[2, 1]
        return mpmath.sqrt(x * x + y * y)

    exact = float(mpmath.quad(speed, [0, 1]))
    assert abs(ph.quadrature_length(ORDINARY, 2) - exact) > 1e-3
    assert abs(ph.quadrature_length(ORDINARY, 3) - exact) > 1e-4
    assert abs(ph.quadrature_length(ORDINARY, 20) - exact) < 1e-12


def test_S0_1_code_cell_identity_holds_exactly():
    """S0.1: the page's cell prints True for w0 = 1, w1 = 1/2 + 3i/2, and its control points are
    p0 = 0, then h/3 with h = (1, w1, w1²) = (1, 1/2 + 3i/2, −2 + 3i/2)."""
    w = np.array([[F(1), F(0)], [F(1, 2), F(3, 2)]], dtype=object)
    h = ph.hodograph(w)
    x1, y1, sigma = h[:, 0], h[:, 1], ph.speed(w)
    assert (bernstein.multiply(x1, x1) + bernstein.multiply(y1, y1) == bernstein.multiply(sigma, sigma)).all()
    legs = [(F(1), F(0)), (F(1, 2), F(3, 2)), (F(-2), F(3, 2))]  # w0², w0 w1, w1² by hand
    expected = [(F(0), F(0))]
    for a, b in legs:
        expected.append((expected[-1][0] + a / 3, expected[-1][1] + b / 3))
    assert [tuple(p) for p in ph.control_points(w)] == expected


def test_S0_1_triples_theorem_the_if_part_for_random_polynomials():
    """S0.1 (theorem of Pythagorean triples): x' = h(u² − v²), y' = 2huv, σ = h(u² + v²)
    satisfy x'² + y'² = σ², checked exactly at rational points for random integer polynomials."""
    rng = np.random.default_rng(1)
    for _ in range(10):
        h, u, v = ([int(c) for c in rng.integers(-5, 6, 3)] for _ in range(3))
        for t in (F(k, 7) for k in range(-3, 10)):
            H, U, V = (sum(c * t**k for k, c in enumerate(poly)) for poly in (h, u, v))
            assert (H * (U * U - V * V)) ** 2 + (2 * H * U * V) ** 2 == (H * (U * U + V * V)) ** 2


def test_S0_2_exercise_1_the_cubic_of_w0_1_and_w1_1_plus_i():
    """S0.2, Exercise PH.1: control points (0,0), (1/3,0), (2/3,1/3), (2/3,1); σ = (1,1,2);
    L = 4/3; legs 1/3, √2/3, 2/3 with √(L1 L3) = √2/3; turns of 45° at p1 and p2."""
    w = np.array([[F(1), F(0)], [F(1), F(1)]], dtype=object)
    assert [tuple(p) for p in ph.control_points(w)] == [(0, 0), (F(1, 3), 0), (F(2, 3), F(1, 3)), (F(2, 3), 1)]
    assert list(ph.speed(w)) == [1, 1, 2]
    assert ph.length(w) == F(4, 3)
    L1, L2, L3, t1, t2 = ph.cubic_polygon_conditions(np.array([[0, 0], [1 / 3, 0], [2 / 3, 1 / 3], [2 / 3, 1]]))
    assert math.isclose(L2, math.sqrt(2) / 3) and math.isclose(math.sqrt(L1 * L3), math.sqrt(2) / 3)
    assert math.isclose(t1, math.pi / 4) and math.isclose(t2, math.pi / 4)
    assert ph.length(np.array([1, 1 + 1j])) == pytest.approx(4 / 3, rel=1e-15)


def test_S0_2_exercise_2_a_cusp_iff_w1_is_a_negative_multiple_of_w0():
    """S0.2, Exercise PH.2: w1 = −c w0 puts 0 on the segment w(t) (a cusp at t = 1/(1 + c)) and
    makes the legs parallel with the middle one reversed; otherwise the speed stays positive."""
    w0 = 0.8 + 0.6j
    for c in (0.5, 1.0, 3.0):
        w = np.array([w0, -c * w0])
        t = 1 / (1 + c)
        assert abs(ph.evaluate(w, t + 1e-7) - ph.evaluate(w, t - 1e-7)).max() < 1e-12  # the curve stops
        legs = np.diff(ph.control_points(w), axis=0)
        z = legs[:, 0] + 1j * legs[:, 1]
        np.testing.assert_allclose(z / (w0 * w0), [1 / 3, -c / 3, c * c / 3], atol=1e-15)
    t = np.linspace(0, 1, 1001)
    assert bernstein.evaluate(ph.speed(np.array([w0, 1j * w0])), t).min() > 0.4


def test_S0_2_tschirnhausen_curvature_numerator():
    """S0.2: for T(s) = (s³/3 − s, s²), x'y'' − y'x'' = −2(s² + 1), by finite differences."""
    s = np.linspace(-2, 2, 21)
    e = 1e-4
    d1 = (ph.tschirnhausen(s + e) - ph.tschirnhausen(s - e)) / (2 * e)
    d2 = (ph.tschirnhausen(s + e) - 2 * ph.tschirnhausen(s) + ph.tschirnhausen(s - e)) / e**2
    np.testing.assert_allclose(d1[:, 0] * d2[:, 1] - d1[:, 1] * d2[:, 0], -2 * (s * s + 1), rtol=1e-5)


def test_S0_3_middle_coefficient_of_the_quintic_hodograph():
    """S0.3: B_1² B_1² = (2/3) B_2⁴ and B_0² B_2² = (1/6) B_2⁴ (exact, at rational points)."""
    for t in (F(k, 9) for k in range(10)):
        assert exact_basis(2, 1, t) ** 2 == F(2, 3) * exact_basis(4, 2, t)
        assert exact_basis(2, 0, t) * exact_basis(2, 2, t) == F(1, 6) * exact_basis(4, 2, t)


def test_S0_4_three_gauss_nodes_are_exact_for_the_quintic():
    """S0.4: the page's table: for the PH quintic, 3 and more nodes give the exact length
    (σ has degree 4 ≤ 2·3 − 1), 2 nodes do not; the exact length is mean(σ_0..σ_4)."""
    points = ph.control_points(QUINTIC)
    exact = ph.length(QUINTIC)
    assert abs(ph.quadrature_length(points, 2) - exact) > 1e-3
    for nodes in (3, 5, 10, 20):
        assert math.isclose(ph.quadrature_length(points, nodes), exact, rel_tol=1e-14)
    sigma = ph.speed(QUINTIC)
    assert math.isclose(exact, sigma.sum() / 5, rel_tol=1e-15)
    # and σ is |w|² with w evaluated by hand
    t = np.linspace(0, 1, 11)
    w = QUINTIC[:, 0] + 1j * QUINTIC[:, 1]
    wt = w[0] * (1 - t) ** 2 + 2 * w[1] * t * (1 - t) + w[2] * t * t
    np.testing.assert_allclose(bernstein.evaluate(sigma, t), np.abs(wt) ** 2, rtol=1e-14)


def test_S0_5_offset_degrees_five_and_nine_and_the_derivative_factor():
    """S0.5: degree 4m + 1 (5 and 9) and r_d' = (1 + dκ) r', by central differences."""
    for w, degree in ((np.array([1, 1 + 1j]), 5), (QUINTIC, 9)):
        d = 0.15
        off = ph.offset(w, d)
        assert off.degree == degree  # (these weights are positive without further elevation)
        t = np.linspace(0.05, 0.95, 10)
        e = 1e-6
        derivative = (off(t + e) - off(t - e)) / (2 * e)
        points = ph.control_points(w)
        r1 = bernstein.evaluate(curves.hodograph(points), t)
        kappa = curves.curvature(points, t)
        np.testing.assert_allclose(derivative, (1 + d * kappa)[:, None] * r1, rtol=1e-6, atol=1e-6)


def test_S0_5_exercise_4_weights_of_the_cubic_offset():
    """S0.5, Exercise PH.4: the weights are σ = (1, 1, 2) elevated three times:
    1, 1, 11/10, 13/10, 8/5, 2 (elevation by hand: the degree-5 coefficients of
    (1−t)² + 2t(1−t) + 2t², computed exactly at 6 points and solved)."""
    weights = ph.offset([1, 1 + 1j], 0.2).weights
    expected = [1, 1, 1.1, 1.3, 1.6, 2]
    np.testing.assert_allclose(weights, expected, rtol=1e-14)
    for t in (F(k, 5) for k in range(6)):
        assert sum(F(e).limit_denominator(10) * exact_basis(5, i, t) for i, e in enumerate(expected)) == \
            (1 - t) ** 2 + 2 * t * (1 - t) + 2 * t * t


def test_S0_5_normal_is_rational_only_for_ph_curves():
    """S0.5: for the ordinary cubic, |r'|² is not the square of a polynomial (so its normal and
    offsets are not rational in t): its four roots are simple. For a PH cubic they pair up."""
    def roots(points):
        d = bernstein.to_power(curves.hodograph(points))
        x, y = np.polynomial.Polynomial(d[:, 0]), np.polynomial.Polynomial(d[:, 1])
        r = (x * x + y * y).roots()
        return sorted(abs(r[i] - r[j]) for i in range(4) for j in range(i + 1, 4))

    assert roots(ORDINARY)[0] > 1e-3
    assert roots(ph.control_points(np.array([1, 1 + 1j])))[0] < 1e-6


def test_S0_6_the_quadratic_for_w1_and_its_closed_form():
    """S0.6: the two roots of 2w1² + 3(w0 + w2)w1 + 3w0² + w0w2 + 3w2² − 15Δp (numpy.roots)
    are the w1 of the interpolants with the same w2."""
    rng = np.random.default_rng(6)
    for _ in range(10):
        p0, p1, d0, d1 = (complex(*rng.normal(size=2)) for _ in range(4))
        found = ph.hermite_quintics(p0, p1, d0, d1)
        for pair in (found[:2], found[2:]):
            w0, w2 = complex(*pair[0].w[0]), complex(*pair[0].w[2])
            assert np.isclose(w0 * w0, d0) and np.isclose(w2 * w2, d1)
            roots = np.roots([2, 3 * (w0 + w2), 3 * w0**2 + w0 * w2 + 3 * w2**2 - 15 * (p1 - p0)])
            got = sorted((complex(*c.w[1]) for c in pair), key=lambda z: (z.real, z.imag))
            np.testing.assert_allclose(got, sorted(roots, key=lambda z: (z.real, z.imag)), rtol=1e-10, atol=1e-12)


def test_S0_6_code_cell_symmetric_data_good_one_turns_one_radian():
    """S0.6: tangents at ±0.5 rad: the good quintic has R = 1/(2π) ≈ 0.159 (its tangent angle,
    from the control points' hodograph, decreases monotonically from 0.5 to −0.5)."""
    good = ph.good_hermite_quintic(0, 1, np.exp(0.5j), np.exp(-0.5j))
    assert math.isclose(good.rotation_index, 1 / (2 * math.pi), rel_tol=1e-9)
    t = np.linspace(0, 1, 2001)
    h = bernstein.evaluate(curves.hodograph(good.points), t)
    angle = np.unwrap(np.arctan2(h[:, 1], h[:, 0]))
    assert np.all(np.diff(angle) < 0) and math.isclose(angle[0], 0.5) and math.isclose(angle[-1], -0.5)
    others = [c for c in ph.hermite_quintics(0, 1, np.exp(0.5j), np.exp(-0.5j)) if c.label != good.label]
    assert len(others) == 3 and min(c.rotation_index for c in others) > 0.5


def test_S0_6_zero_derivative_is_refused():
    with pytest.raises(ValueError, match="d0 must be a non-zero end derivative"):
        ph.hermite_quintics(0, 1, 0, 1)


def test_S0_1_exercise_3_a_degree_four_ph_curve_with_h():
    """S0.1, Exercise PH.3: r' = (1 + t)(1 + it)² has |r'| = (1 + t)(1 + t²), a polynomial."""
    t = np.linspace(-1, 2, 31)
    r1 = (1 + t) * (1 + 1j * t) ** 2
    np.testing.assert_allclose(np.abs(r1), np.abs((1 + t) * (1 + t * t)), rtol=1e-14)
    assert np.all((1 + t[(t >= 0) & (t <= 1)]) * (1 + t[(t >= 0) & (t <= 1)] ** 2) > 0)
    assert exact_value([0, 1], F(1, 2)) == F(1, 2)  # (the exact helper agrees: a sanity check)
