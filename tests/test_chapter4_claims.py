"""Every claim of Chang's Chapter 4 (C4.1-C4.6), checked by computing it.

Each test carries the content ID (see ``CONTENT.md``) in its name and in a comment. Where the
source is exact the check is exact: in Fractions, and for λ0 = 4(√2 - 1)/3 in the field Q(√2)
(``exact.QSqrt2``). The references are computed here from the definitions (power forms
expanded by hand, cross products, polyline intersections), never taken from the code under
test. The rational-curve claims of C4.4 are in ``test_rational.py``; what the figures of
Štampar's Section 3 show (standard form, elevation, equal Farin ratios; S3, S3.2) is checked
in ``test_chapter4_figures.py``.

Slips of the source checked here: C4.2 — A/64 bounds ε but the maximum is A/432; C4.6 — the
conic condition ``b0 - 3b1 + 3b2 - b3 = 0`` must be read in homogeneous coordinates
(``w0 b0 - 3 w1 b1 + 3 w2 b2 - w3 b3 = 0`` and ``w0 - 3w1 + 3w2 - w3 = 0``), and it is
sufficient, not necessary.
"""

from __future__ import annotations

import math
from fractions import Fraction

import numpy as np
import pytest

from cagd import bernstein, circle, rational
from exact import (
    QSqrt2,
    poly_eval,
    poly_mul,
    power_from_definition,
    ring_poly_add,
    ring_poly_mul,
    ring_power_from_bernstein,
    trimmed,
)

F = Fraction
SQRT2 = QSqrt2(0, 1)
LAMBDA0_EXACT = F(4, 3) * (SQRT2 - 1)  # Chang (3)
A_EXACT = 2 * (3 * LAMBDA0_EXACT - 2) ** 2  # Chang (6)
TS = np.linspace(0.0, 1.0, 2001)
RATIONAL_LAMBDAS = [F(0), F(1, 3), F(1, 2), F(2, 3), F(1), F(4, 3), F(3, 2), F(2), F(5, 2), F(7)]

# ---------------------------------------------------------------------------------------------
# Helpers from the definitions
# ---------------------------------------------------------------------------------------------


def components(lam):
    """Bernstein coefficients of x and y, Chang (2): x = (1, 1, λ, 0), y = (0, λ, 1, 1)."""
    return [1, 1, lam, 0], [0, lam, 1, 1]


def epsilon_power(lam):
    """Power coefficients of ε = x² + y² - 1 for λ in any ring (Fraction or QSqrt2)."""
    x, y = (ring_power_from_bernstein(c) for c in components(lam))
    return ring_poly_add(ring_poly_add(ring_poly_mul(x, x), ring_poly_mul(y, y)), [-1])


def expand(factors):
    """Power coefficients of a product of power-coefficient lists."""
    out = [1]
    for f in factors:
        out = ring_poly_mul(out, f)
    return out


def cross_product_power(points):
    """Power coefficients of x'y'' - y'x'' of a planar cubic, exact, from the definitions."""
    x = power_from_definition([p[0] for p in points])
    y = power_from_definition([p[1] for p in points])
    dx, dy = [k * c for k, c in enumerate(x)][1:], [k * c for k, c in enumerate(y)][1:]
    ddx, ddy = [k * c for k, c in enumerate(dx)][1:], [k * c for k, c in enumerate(dy)][1:]
    return trimmed(ring_poly_add(poly_mul(dx, ddy), [-c for c in poly_mul(dy, ddx)]))


def sign_changes(values):
    s = np.sign(values)
    s = s[s != 0]
    return int(np.count_nonzero(s[1:] != s[:-1]))


def float_cross(points, t):
    """x'y'' - y'x'' in floats, from cagd.bernstein.derivative (not from cagd.circle)."""
    d1 = bernstein.evaluate(bernstein.derivative(points, 1), t)
    d2 = bernstein.evaluate(bernstein.derivative(points, 2), t)
    return d1[..., 0] * d2[..., 1] - d1[..., 1] * d2[..., 0]


def polyline_crossings(pts):
    """Pairs (i, j), j > i + 1, of segments of the polyline that cross properly."""
    a, b = pts[:-1], pts[1:]

    def orient(p, q, r):
        return (q[..., 0] - p[..., 0]) * (r[..., 1] - p[..., 1]) - (q[..., 1] - p[..., 1]) * (r[..., 0] - p[..., 0])

    A, B = a[:, None], b[:, None]
    C, D = a[None, :], b[None, :]
    hit = (orient(A, B, C) * orient(A, B, D) < 0) & (orient(C, D, A) * orient(C, D, B) < 0)
    i, j = np.nonzero(np.triu(hit, k=2))
    return list(zip(i.tolist(), j.tolist()))


def brute_force_shape(points, samples=1201):
    """The shape of a planar cubic from sampled geometry only: a loop is a crossing of the
    sampled polyline, a cusp is |P'| ~ 0, inflections are sign changes of P' × P''."""
    t = np.linspace(0, 1, samples)
    speed = np.linalg.norm(bernstein.evaluate(bernstein.derivative(points), t), axis=1)
    if speed.min() < 1e-3 * speed.max():
        return "cusp"
    if polyline_crossings(bernstein.evaluate(points, t)):
        return "loop"
    return circle.SHAPES[sign_changes(float_cross(points, t[1:-1]))]


# ---------------------------------------------------------------------------------------------
# C4.1: the quarter circle, λ = 0, λ0
# ---------------------------------------------------------------------------------------------


@pytest.mark.parametrize("lam", RATIONAL_LAMBDAS)
def test_C4_1_control_points_and_components(lam):
    # C4.1 (1), (2): b0 = (1,0), b1 = (1,λ), b2 = (λ,1), b3 = (0,1); x = (1,1,λ,0), y = (0,λ,1,1)
    b = circle.quarter_circle_cubic(lam)
    assert b.dtype == object and b.shape == (4, 2)
    x, y = components(lam)
    assert b[:, 0].tolist() == x and b[:, 1].tolist() == y
    # the symmetry y(t) = x(1 - t) that the whole chapter uses
    assert b[::-1, 0].tolist() == y


def test_C4_1_lambda_zero_is_the_chord():
    # C4.1 fig 4.3: λ = 0 gives x(t) + y(t) = 1, the segment from (1,0) to (0,1)
    b = circle.quarter_circle_cubic(F(0))
    assert bernstein.to_power(b[:, 0] + b[:, 1]).tolist() == [1, 0, 0, 0]
    p = bernstein.evaluate(circle.quarter_circle_cubic(0.0), TS)
    np.testing.assert_allclose(p.sum(axis=1), 1.0, atol=1e-15)
    assert np.max(circle.radial_error(0.0, TS[1:-1])) < 0 and math.isclose(np.min(circle.radial_error(0.0, TS)), -0.5)


def test_C4_1_lambda0_puts_the_midpoint_on_the_circle_exactly():
    # C4.1 (3): B0(1/2) + B1(1/2) + λ B2(1/2) = √2/2 gives λ0 = 4(√2 - 1)/3 = 0.55228475...
    x_half = F(1, 8) + F(3, 8) + LAMBDA0_EXACT * F(3, 8)
    assert x_half == SQRT2 / 2  # exact in Q(√2)
    assert x_half * x_half + x_half * x_half == 1  # P(1/2) = (√2/2, √2/2) is on the circle
    assert math.isclose(circle.LAMBDA0, float(LAMBDA0_EXACT), rel_tol=2e-16)
    assert f"{circle.LAMBDA0:.8f}" == "0.55228475"  # the printed value
    p = bernstein.evaluate(circle.quarter_circle_cubic(circle.LAMBDA0), 0.5)
    np.testing.assert_allclose(p, [math.sqrt(0.5)] * 2, rtol=0, atol=2e-16)
    # λ0 is the positive root of 9λ² + 24λ - 16 = 0 (the closed form: ε(1/2) = 0)
    assert 9 * LAMBDA0_EXACT**2 + 24 * LAMBDA0_EXACT - 16 == 0


# ---------------------------------------------------------------------------------------------
# C4.2: the error ε(t) = x² + y² - 1
# ---------------------------------------------------------------------------------------------


def test_C4_2_the_five_conditions_5_and_the_double_zeros():
    # C4.2 (5): x(0) = y(1) = 1, x(1) = y(0) = 0, x'(0) = y'(1) = 0, x(1/2) = y(1/2) = √2/2,
    # x'(1/2) + y'(1/2) = 0; so 0, 1/2, 1 are double zeros of ε
    x, y = (ring_power_from_bernstein(c) for c in components(LAMBDA0_EXACT))

    def value(c, t):
        return sum((ck * t**k for k, ck in enumerate(c)), QSqrt2(0))

    def deriv(c):
        return [k * ck for k, ck in enumerate(c)][1:]

    half = F(1, 2)
    assert value(x, 0) == 1 and value(y, 1) == 1 and value(x, 1) == 0 and value(y, 0) == 0
    assert value(deriv(x), 0) == 0 and value(deriv(y), 1) == 0
    assert value(x, half) == SQRT2 / 2 and value(y, half) == SQRT2 / 2
    assert value(deriv(x), half) + value(deriv(y), half) == 0
    eps = epsilon_power(LAMBDA0_EXACT)
    for t in (0, half, 1):
        assert value(eps, t) == 0 and value(deriv(eps), t) == 0


def test_C4_2_epsilon_is_A_t2_t_half2_t_minus_1_2_exactly_in_Q_sqrt2():
    # C4.2 (6): ε(t) = A t²(t - 1/2)²(t - 1)², A = 2(3λ0 - 2)² = 8(3 - 2√2)² = 0.235498012...
    assert A_EXACT == 8 * (3 - 2 * SQRT2) ** 2 == QSqrt2(136, -96)
    eps = epsilon_power(LAMBDA0_EXACT)
    product = expand([[0, 1], [0, 1], [F(-1, 2), 1], [F(-1, 2), 1], [-1, 1], [-1, 1]])
    assert len(eps) == 7
    assert eps == [A_EXACT * c for c in product]
    assert eps[6] == A_EXACT  # "the coefficient of the highest power of t"
    assert f"{float(A_EXACT):.9f}" == "0.235498012"
    assert math.isclose(circle.ERROR_CONSTANT, float(A_EXACT), rel_tol=4e-16)


def test_C4_2_cagd_coefficients_match_the_exact_polynomial():
    # C4.2: the float coefficients of cagd for λ0, and the values, to rounding
    exact = [float(c) for c in epsilon_power(LAMBDA0_EXACT)]
    np.testing.assert_allclose(circle.radial_error_coefficients(circle.LAMBDA0), exact, rtol=0, atol=4e-15)
    A = circle.ERROR_CONSTANT
    np.testing.assert_allclose(circle.radial_error(circle.LAMBDA0, TS), A * TS**2 * (TS - 0.5) ** 2 * (TS - 1) ** 2, rtol=0, atol=1e-15)


@pytest.mark.parametrize("lam", RATIONAL_LAMBDAS)
def test_C4_2_epsilon_closed_form_for_every_lambda(lam):
    # C4.2 (generalized): ε = u²(α + βu), u = t(1-t), α = 9λ² + 6λ - 6, β = -2(3λ - 2)²
    eps = epsilon_power(lam)
    assert circle.radial_error_coefficients(lam).tolist() == eps  # exact Fractions
    alpha, beta = circle.radial_error_closed_form(lam)
    assert (alpha, beta) == (9 * lam**2 + 6 * lam - 6, -2 * (3 * lam - 2) ** 2)
    u = [0, 1, -1]
    closed = ring_poly_add(ring_poly_mul(ring_poly_mul(u, u), [alpha]), ring_poly_mul(expand([u, u, u]), [beta]))
    assert trimmed(eps) == trimmed(closed)


def test_C4_2_bound_A_over_64_is_not_the_maximum_A_over_432():
    # C4.2 (the slip): 0 <= ε <= A/64 = 0.003679656..., but the maximum of ε is A/432,
    # at u = t(1-t) = 1/6, i.e. t = 1/2 ∓ 1/(2√3)
    A = circle.ERROR_CONSTANT
    assert f"{A / 64:.9f}" == "0.003679656" and circle.ERROR_BOUND == A / 64
    # exact: g(u) = u²(1/4 - u) on [0, 1/4] has g'(u) = u(1/2 - 3u) = 0 at u = 1/6, g(1/6) = 1/432
    g = lambda u: u * u * (F(1, 4) - u)  # noqa: E731
    assert g(F(1, 6)) == F(1, 432) and F(1, 6) * (F(1, 2) - 3 * F(1, 6)) == 0
    assert all(g(F(k, 4000)) <= F(1, 432) for k in range(1001))
    assert g(F(1, 4)) == 0 and max(F(1, 4) ** 2, 0) * F(1, 4) == F(1, 64)  # Chang's two bounds
    # numerically, on the curve itself
    dense = np.linspace(0, 1, 200001)
    eps = circle.radial_error(circle.LAMBDA0, dense)
    assert eps.min() >= -1e-16  # every point on or outside the circle
    assert eps.max() <= A / 64
    assert math.isclose(eps.max(), A / 432, rel_tol=1e-9) and math.isclose(circle.ERROR_MAX, A / 432)
    assert A / 64 > 6.7 * eps.max()  # the bound is 6.75 times too large
    t_max = dense[np.argmax(eps[: len(dense) // 2])]
    assert abs(t_max - (0.5 - 0.5 / math.sqrt(3))) < 1e-5 and abs(circle.ERROR_ARGMAX[0] - t_max) < 1e-5
    t, e = circle.max_radial_error(circle.LAMBDA0)
    assert math.isclose(t, 0.5 - 0.5 / math.sqrt(3), rel_tol=1e-12) and math.isclose(e, A / 432, rel_tol=1e-12)
    # the distance to the circle, sqrt(1 + ε) - 1, is at most 2.73e-4
    assert 2.72e-4 < math.sqrt(1 + A / 432) - 1 < 2.73e-4


@pytest.mark.parametrize("lam", [0.3, 0.5, 0.6, 2 / 3, 0.8, 1.0])
def test_C4_2_max_radial_error_for_other_lambdas(lam):
    # C4.2: max_radial_error agrees with a dense search, for any λ (λ0 is not the only case)
    dense = np.linspace(0, 0.5, 100001)
    eps = circle.radial_error(lam, dense)
    k = np.argmax(np.abs(eps))
    t, e = circle.max_radial_error(lam)
    assert math.isclose(abs(e), abs(eps[k]), rel_tol=1e-8) and abs(t - dense[k]) < 1e-4


# ---------------------------------------------------------------------------------------------
# C4.3: λ = 2/3, 1, 4/3; inflections; the cusp; the loop; the GC1 circle
# ---------------------------------------------------------------------------------------------


def test_C4_3_lambda_two_thirds_is_an_elevated_quadratic():
    # C4.3 fig 4.5: x = 1 - t² = (1,1,0), y = 2t - t² = (0,1,1): the parabola with control
    # points (1,0), (1,1), (0,1), elevated to degree 3
    b = circle.quarter_circle_cubic(F(2, 3))
    quadratic = np.array([[F(1), F(0)], [F(1), F(1)], [F(0), F(1)]], dtype=object)
    assert bernstein.elevate(quadratic).tolist() == b.tolist()
    assert bernstein.to_power(b[:, 0]).tolist() == [1, 0, -1, 0]
    assert bernstein.to_power(b[:, 1]).tolist() == [0, 2, -1, 0]
    assert np.diff(b, 3, axis=0).tolist() == [[0, 0]]  # b0 - 3b1 + 3b2 - b3 = 0 (C4.6, equal weights)
    assert rational.is_degree_reducible(b.astype(float), [1, 1, 1, 1])
    # among the quarter-circle cubics only λ = 2/3 is degree-reducible: Δ³b = (2 - 3λ)(1, -1)
    for lam in RATIONAL_LAMBDAS:
        assert np.diff(circle.quarter_circle_cubic(lam), 3, axis=0).tolist() == [[2 - 3 * lam, 3 * lam - 2]]


def test_C4_3_lambda_one_double_control_point_inside_the_triangle():
    # C4.3 fig 4.6: b1 = b2 = (1,1); the curve lies inside the triangle (1,0), (1,1), (0,1)
    b = circle.quarter_circle_cubic(1.0)
    assert b[1].tolist() == b[2].tolist() == [1.0, 1.0]
    p = bernstein.evaluate(b, TS[1:-1])
    assert np.all(p[:, 0] < 1) and np.all(p[:, 1] < 1) and np.all(p.sum(axis=1) > 1)


def test_C4_3_lambda_four_thirds_self_intersecting_polygon():
    # C4.3 fig 4.7: λ = 4/3: the polygon's first and last edges cross at (1,1), and P(1/2) = (1,1)
    b = circle.quarter_circle_cubic(F(4, 3))
    assert bernstein.de_casteljau(b, F(1, 2))[-1][0].tolist() == [1, 1]
    assert polyline_crossings(b.astype(float)) == [(0, 2)]
    assert polyline_crossings(circle.quarter_circle_cubic(0.9)) == []


@pytest.mark.parametrize("lam", RATIONAL_LAMBDAS)
def test_C4_3_derivatives_in_bernstein_form(lam):
    # C4.3: x' = 3(0, λ-1, -λ), x'' = 6(λ-1, 1-2λ), y' = 3(λ, 1-λ, 0), y'' = 6(1-2λ, λ-1)
    b = circle.quarter_circle_cubic(lam)
    d1, d2 = bernstein.derivative(b, 1), bernstein.derivative(b, 2)
    assert d1[:, 0].tolist() == [0, 3 * (lam - 1), -3 * lam]
    assert d2[:, 0].tolist() == [6 * (lam - 1), 6 * (1 - 2 * lam)]
    assert d1[:, 1].tolist() == [3 * lam, 3 * (1 - lam), 0]
    assert d2[:, 1].tolist() == [6 * (1 - 2 * lam), 6 * (lam - 1)]


@pytest.mark.parametrize("lam", RATIONAL_LAMBDAS)
def test_C4_3_inflection_equation_8_is_the_cross_product(lam):
    # C4.3 (7), (8): x'y'' - y'x'' = -18 λ [(3λ - 2) t² - (3λ - 2) t + (λ - 1)], i.e.
    # -18 λ (3λ - 2) (t² - t + (λ-1)/(3λ-2)) when 3λ != 2
    D = cross_product_power(circle.quarter_circle_cubic(lam).tolist())
    expected = trimmed([-18 * lam * (lam - 1), 18 * lam * (3 * lam - 2), -18 * lam * (3 * lam - 2)])
    assert D == expected
    # and the general D of the (λ, μ) classification: 18 [λ(1-μ)(1-t)² + λμ t(1-t) + μ(1-λ) t²]
    for mu in (F(1, 2), F(3), lam):
        general = ring_poly_add(
            ring_poly_add(ring_poly_mul([lam * (1 - mu)], [1, -2, 1]), ring_poly_mul([lam * mu], [0, 1, -1])),
            [0, 0, mu * (1 - lam)],
        )
        assert cross_product_power(circle.tangent_cubic(lam, mu).tolist()) == trimmed([18 * c for c in general])


@pytest.mark.parametrize("lam", np.linspace(0.05, 4.0, 80).tolist() + [1.0, 2.0, 2 / 3])
def test_C4_3_inflections_iff_1_lt_lambda_lt_2(lam):
    # C4.3 (9): the roots (1 ∓ sqrt((2-λ)/(3λ-2)))/2 are inflections in (0,1) iff 1 < λ < 2
    b = circle.quarter_circle_cubic(lam)
    t = np.linspace(0, 1, 4001)[1:-1]
    changes = sign_changes(float_cross(b, t))
    roots = circle.inflection_parameters(lam)
    assert changes == len(roots) == (2 if 1 < lam < 2 else 0)
    for r in roots:
        assert abs(r * r - r + (lam - 1) / (3 * lam - 2)) < 1e-14
        cross = float_cross(b, np.array([r - 1e-6, r + 1e-6]))
        assert cross[0] * cross[1] < 0  # the cross product changes sign at the root
        assert abs(float_cross(b, r)) < 1e-12 * (1 + lam) ** 2


def test_C4_3_cusp_at_lambda_two():
    # C4.3 fig 4.8: λ = 2: P'(1/2) = 0 exactly; the tangent direction reverses there
    b = circle.quarter_circle_cubic(F(2))
    assert bernstein.de_casteljau(bernstein.derivative(b), F(1, 2))[-1][0].tolist() == [0, 0]
    assert circle.CUSP_LAMBDA == 2
    before, after = bernstein.evaluate(bernstein.derivative(circle.quarter_circle_cubic(2.0)), [0.49, 0.51])
    assert before @ after / (np.linalg.norm(before) * np.linalg.norm(after)) < -0.99
    # for λ != 2 the speed never vanishes on [0, 1]
    for lam in (0.3, 1.0, 1.5, 1.9, 2.1, 3.0):
        speed = np.linalg.norm(bernstein.evaluate(bernstein.derivative(circle.quarter_circle_cubic(lam)), TS), axis=1)
        assert speed.min() > 1e-2
    # the double root of (8) at λ = 2 is the cusp, not an inflection
    assert circle.inflection_parameters(2.0).size == 0


@pytest.mark.parametrize("lam", [2.05, 2.5, 3.0, 5.0, 20.0])
def test_C4_3_loop_for_lambda_gt_2(lam):
    # C4.3 fig 4.9: λ > 2: a double point P(s) = P(t), s != t in (0,1), with s + t = 1
    s, t = circle.double_point(lam)
    assert 0 < s < t < 1 and math.isclose(s + t, 1.0)
    b = circle.quarter_circle_cubic(lam)
    Ps, Pt = bernstein.evaluate(b, [s, t])
    np.testing.assert_allclose(Ps, Pt, rtol=0, atol=1e-12 * lam)
    assert math.isclose(Ps[0], Ps[1], abs_tol=1e-12 * lam)  # on the diagonal x = y
    # independently: the sampled polyline crosses itself exactly once, near P(s)
    samples = np.linspace(0, 1, 1201)
    crossings = polyline_crossings(bernstein.evaluate(b, samples))
    assert len(crossings) == 1
    i, j = crossings[0]
    assert abs(samples[i] - s) < 2e-3 and abs(samples[j] - t) < 2e-3


@pytest.mark.parametrize("lam", [0.0, 0.3, circle.LAMBDA0, 0.9, 1.0, 4 / 3, 1.9])
def test_C4_3_no_loop_for_lambda_le_2(lam):
    # C4.3: no self-intersection on [0, 1] for λ <= 2 (λ = 2 is the cusp); below 2/3 the double
    # point exists but lies outside the arc (s < 0, t > 1)
    b = circle.quarter_circle_cubic(lam)
    assert polyline_crossings(bernstein.evaluate(b, np.linspace(0, 1, 1201))) == []
    if lam < 2 / 3:
        s, t = circle.double_point(lam)
        assert s < 0 and t > 1 and math.isclose(s + t, 1.0)
        np.testing.assert_allclose(*bernstein.evaluate(b, [s, t]), rtol=0, atol=1e-12)
    else:
        with pytest.raises(ValueError, match="no real double point"):
            circle.double_point(lam)


def test_C4_3_gc1_circle_of_four_quarter_arcs():
    # C4.3 fig 4.10: four rotated quarter arcs close up into a GC1 (here even C1) curve
    arcs = circle.gc1_circle()
    assert len(arcs) == 4
    for k, arc in enumerate(arcs):
        nxt = arcs[(k + 1) % 4]
        np.testing.assert_array_equal(arc[3], nxt[0])  # GC0
        np.testing.assert_allclose(arc[3] - arc[2], nxt[1] - nxt[0], atol=1e-16)  # GC1 with α = 1
        angle = k * math.pi / 2
        np.testing.assert_allclose(arc[0], [math.cos(angle), math.sin(angle)], atol=2e-16)
        r2 = np.sum(bernstein.evaluate(arc, TS) ** 2, axis=1) - 1
        assert r2.min() >= -1e-15 and math.isclose(r2.max(), circle.ERROR_MAX, rel_tol=1e-5)  # grid step 5e-4


# ---------------------------------------------------------------------------------------------
# C4.5: the exact circular arc
# ---------------------------------------------------------------------------------------------

PYTHAGOREAN = [(F(1), F(0)), (F(3, 5), F(4, 5)), (F(4, 5), F(3, 5)), (F(12, 13), F(-5, 13)), (F(24, 25), F(-7, 25))]


def arc_from_the_source(c, s):
    """Control points and weights of C4.5 from Chang's formulas (26), (27), in Fractions."""
    lam, omega = 2 * c / (1 + 2 * s), (1 + 2 * s) / 3
    points = [(c, s), (c - lam * s, s + lam * c), (-c + lam * s, s + lam * c), (-c, s)]
    return lam, omega, points, [F(1), omega, omega, F(1)]


@pytest.mark.parametrize("c, s", PYTHAGOREAN)
def test_C4_5_the_arc_is_exactly_on_the_circle_as_a_polynomial_identity(c, s):
    # C4.5 (17): ξ² + η² = ω² with ξ = x ω, η = y ω — exact for rational (cos θ, sin θ)
    lam, omega, points, weights = arc_from_the_source(c, s)
    xi = power_from_definition([w * p[0] for w, p in zip(weights, points)])
    eta = power_from_definition([w * p[1] for w, p in zip(weights, points)])
    om = power_from_definition(weights)
    assert trimmed(ring_poly_add(ring_poly_add(poly_mul(xi, xi), poly_mul(eta, eta)), [-v for v in poly_mul(om, om)])) == [0]
    # (16): ω(t) = 1 + 3(ω - 1) t(1 - t) is a quadratic; so are ξ (by (18)) and η
    assert trimmed(om) == trimmed([1, 3 * (omega - 1), -3 * (omega - 1)])
    assert len(trimmed(xi)) <= 3 and len(trimmed(eta)) <= 3
    # (18), (24), (25)
    assert 3 * omega * (c - lam * s) == c
    assert 3 * lam**2 * omega + 4 * c * (lam * s - c) == 0
    assert 3 * lam * omega == 2 * c
    # (21), (23): the derivatives at 0 of ξ, η, ω
    d1 = [poly_eval(poly_diff_list(p), 0) for p in (xi, eta, om)]
    d2 = [poly_eval(poly_diff_list(poly_diff_list(p)), 0) for p in (xi, eta, om)]
    assert d1 == [3 * ((omega - 1) * c - lam * omega * s), 3 * ((omega - 1) * s + lam * omega * c), 3 * (omega - 1)]
    assert d2 == [6 * ((1 - 3 * omega) * c + 3 * lam * omega * s), 6 * (-lam * omega * c + (1 - omega) * s), 6 * (1 - omega)]
    # and cagd gives the same arc in floats
    arc = rational.circular_arc(math.atan2(s, c))
    np.testing.assert_allclose(arc.points, np.array(points, dtype=float), rtol=0, atol=1e-14)
    np.testing.assert_allclose(arc.weights, np.array(weights, dtype=float), rtol=1e-14)
    np.testing.assert_allclose(rational.circular_arc_parameters(math.atan2(s, c)), [float(lam), float(omega)], rtol=1e-14)


def poly_diff_list(c):
    return [k * ck for k, ck in enumerate(c)][1:] or [0]


def test_C4_5_semicircle_exact_numbers():
    # C4.5 fig 4.14: θ = 0: λ = 2, ω = 1/3, control points (1,0), (1,2), (-1,2), (-1,0)
    lam, omega, points, weights = arc_from_the_source(F(1), F(0))
    assert (lam, omega) == (2, F(1, 3)) and points == [(1, 0), (1, 2), (-1, 2), (-1, 0)]
    arc = rational.circular_arc(0.0)
    assert arc.points.tolist() == [[1.0, 0.0], [1.0, 2.0], [-1.0, 2.0], [-1.0, 0.0]]
    assert arc.weights.tolist() == [1.0, 1 / 3, 1 / 3, 1.0]
    q = arc(TS)
    np.testing.assert_allclose(np.hypot(q[:, 0], q[:, 1]), 1.0, rtol=0, atol=4e-16)
    assert q[:, 1].min() >= 0  # the upper half


@pytest.mark.parametrize("theta", np.linspace(-math.pi / 6, math.pi / 2, 26)[1:-1].tolist() + [-math.pi / 6 + 1e-3, math.pi / 2 - 1e-3])
def test_C4_5_exact_arcs_have_radius_one(theta):
    # C4.5: for every θ in (-π/6, π/2) the arc from (cos θ, sin θ) to (-cos θ, sin θ) through (0, 1)
    arc = rational.circular_arc(theta)
    q = arc(TS)
    scale = 1 + max(1.0, float(np.max(np.abs(arc.points))))
    np.testing.assert_allclose(np.hypot(q[:, 0], q[:, 1]), 1.0, rtol=0, atol=1e-15 * scale)
    np.testing.assert_allclose(q[0], [math.cos(theta), math.sin(theta)], atol=1e-15)
    np.testing.assert_allclose(q[-1], [-math.cos(theta), math.sin(theta)], atol=1e-15)
    np.testing.assert_allclose(arc(0.5), [0.0, 1.0], atol=1e-15 * scale)
    np.testing.assert_allclose(q[::-1, 0], -q[:, 0], atol=1e-15 * scale)  # symmetric about the y-axis
    angle = np.unwrap(np.arctan2(q[:, 1], q[:, 0]))
    assert np.all(np.diff(angle) > 0)  # counterclockwise
    assert math.isclose(angle[-1] - angle[0], math.pi - 2 * theta, rel_tol=1e-12)
    assert math.pi - 2 * theta < 4 * math.pi / 3  # at most 2/3 of the circle
    lam, omega = rational.circular_arc_parameters(theta)
    assert lam > 0 and omega > 0 and arc.positive
    assert math.isclose(np.linalg.norm(arc.points[1] - arc.points[0]), lam, rel_tol=1e-12)  # λ = edge length
    d0, d1 = rational.end_derivatives(*arc)
    assert abs(d0 @ arc.points[0]) < 1e-12 * scale * np.linalg.norm(d0)  # tangent to the circle at b0


def test_C4_5_the_two_thirds_limit_is_the_positivity_of_the_weights():
    # C4.5: the formulas (26), (27) still give the circle for θ in (-π/2, -π/6), with ω < 0 and
    # λ < 0 (the weight function 1 + 3(ω-1)t(1-t) >= (1 + 3ω)/4 > 0 stays positive); the limit
    # θ > -π/6 (arc < 2/3 of the circle) is the demand ω > 0. At θ -> -π/6, λ -> ∞, ω -> 0.
    for theta in (-1.0, -0.7, -math.pi / 4):
        c, s = math.cos(theta), math.sin(theta)
        lam, omega = 2 * c / (1 + 2 * s), (1 + 2 * s) / 3
        assert omega < 0 and lam < 0
        h = np.array([[c, s, 1.0], [omega * (c - lam * s), omega * (s + lam * c), omega], [omega * (-c + lam * s), omega * (s + lam * c), omega], [-c, s, 1.0]])
        v = bernstein.evaluate(h, TS)
        assert v[:, 2].min() > 0
        q = v[:, :2] / v[:, 2:]
        np.testing.assert_allclose(np.hypot(q[:, 0], q[:, 1]), 1.0, atol=1e-14)
        angle = np.unwrap(np.arctan2(q[:, 1], q[:, 0]))
        assert math.isclose(angle[-1] - angle[0], math.pi - 2 * theta) and angle[-1] - angle[0] > 4 * math.pi / 3
    lam, omega = rational.circular_arc_parameters(-math.pi / 6 + 1e-9)
    assert lam > 1e8 and 0 < omega < 1e-8


# ---------------------------------------------------------------------------------------------
# C4.6: conics among rational cubics
# ---------------------------------------------------------------------------------------------


def test_C4_6_exact_arcs_are_conics_and_degree_reducible():
    # C4.6: the rational cubic of C4.5 is a conic: it satisfies the homogeneous condition
    for theta in (-0.4, 0.0, 0.3, 1.2):
        arc = rational.circular_arc(theta)
        assert rational.is_degree_reducible(*arc) and rational.is_conic(*arc)
        np.testing.assert_allclose(rational.implicit_conic(*arc), [1, 0, 1, 0, 0, -1], atol=1e-10)


def test_C4_6_the_printed_condition_on_control_points_alone_is_not_the_right_one():
    # C4.6 (a slip of the source): "b0 - 3b1 + 3b2 - b3 = 0" on the control points alone.
    # (1) the semicircle is a conic, but its points violate it:
    arc = rational.circular_arc(0.0)
    assert np.diff(arc.points, 3, axis=0).tolist() == [[4.0, 0.0]]
    # (2) points satisfying it, with unequal weights, give a rational cubic that is no conic:
    pts = np.array([[0.0, 0.0], [1.0, 2.0], [2.0, 2.0], [3.0, 0.0]])
    assert np.diff(pts, 3, axis=0).tolist() == [[0.0, 0.0]]
    assert not rational.is_conic(pts, [1.0, 2.0, 1.0, 1.0])
    assert not rational.is_degree_reducible(pts, [1.0, 2.0, 1.0, 1.0])
    # independent of the SVD test: the conic through five sampled points misses a sixth
    samples = rational.evaluate(pts, [1.0, 2.0, 1.0, 1.0], [0.0, 0.2, 0.4, 0.6, 0.8, 1.0])
    M = np.column_stack([samples[:, 0] ** 2, samples[:, 0] * samples[:, 1], samples[:, 1] ** 2, samples[:, 0], samples[:, 1], np.ones(6)])
    assert abs(np.linalg.det(M)) > 1e-3
    # (3) with equal weights it is right: a polynomial cubic with Δ³b = 0 is a parabola
    assert rational.is_conic(pts, [1, 1, 1, 1]) and rational.is_degree_reducible(pts, [1, 1, 1, 1])
    a, b, c, *_ = rational.implicit_conic(pts, [1, 1, 1, 1])
    assert abs(b * b - 4 * a * c) < 1e-10  # parabolic
    # the homogeneous form w0 b0 - 3 w1 b1 + 3 w2 b2 - w3 b3 = 0, w0 - 3 w1 + 3 w2 - w3 = 0 is the test
    h = rational.homogeneous(*arc)
    np.testing.assert_allclose(h[0] - 3 * h[1] + 3 * h[2] - h[3], 0, atol=1e-15)


def test_C4_6_degree_reduction_is_sufficient_not_necessary():
    # C4.6: a rational quadratic (a conic) times the factor (1 - t) + 2t = 1 + t, positive on
    # [0, 1], is a rational cubic with positive weights on the same conic, not degree-reducible;
    # the common zero t = -1 of X, Y, W goes to infinity under the reparametrization rho = 2
    quad_points, quad_weights = np.array([[1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]), np.array([1.0, 1.0, 2.0])
    h2 = rational.homogeneous(quad_points, quad_weights)
    h3 = np.column_stack([bernstein.multiply([1.0, 2.0], h2[:, k]) for k in range(3)])
    points, weights = rational.from_homogeneous(h3)
    assert np.all(weights > 0)
    np.testing.assert_allclose(rational.evaluate(points, weights, TS), rational.evaluate(quad_points, quad_weights, TS), atol=1e-14)
    assert rational.is_conic(points, weights) and not rational.is_degree_reducible(points, weights)
    assert rational.is_degree_reducible(points, rational.reparametrize(weights, 2.0))


def test_C4_6_polynomial_cubics_are_rational_cubics_and_generally_no_conics():
    # C4.6: equal weights give the polynomial cubics; a generic one is not a conic
    pts = np.array([[0.0, 0.0], [1.0, 3.0], [3.0, -1.0], [4.0, 1.0]])
    np.testing.assert_allclose(rational.evaluate(pts, [2, 2, 2, 2], TS), bernstein.evaluate(pts, TS), atol=1e-14)
    assert not rational.is_conic(pts, [1, 1, 1, 1])
    assert rational.is_conic(pts[:3], [1, 5, 1])  # every rational quadratic is a conic


# ---------------------------------------------------------------------------------------------
# C4.6: the (λ, μ) shape classification
# ---------------------------------------------------------------------------------------------


@pytest.mark.parametrize("lam", [0.1, 0.5, circle.LAMBDA0, 2 / 3, 1.0, 1.2, 1.5, 1.99, 2.0, 2.01, 3.0, 10.0])
def test_C4_6_diagonal_is_changs_quarter_circle_family(lam):
    # C4.6 vs C4.3: λ = μ: ordinary up to 1, two inflections in (1, 2), cusp at 2, loop beyond
    expected = "ordinary" if lam <= 1 else "two inflections" if lam < 2 else "cusp" if lam == 2 else "loop"
    assert circle.classify(lam, lam) == expected
    assert circle.classify_curve(circle.quarter_circle_cubic(lam)) == expected
    np.testing.assert_array_equal(circle.tangent_cubic(lam, lam), circle.quarter_circle_cubic(lam))


def test_C4_6_regions_agree_with_the_computed_shape_on_a_grid():
    # C4.6: the region boundaries (classify) against the curve computation (classify_curve)
    lams = np.linspace(0.03, 5.0, 45) + 1.3e-3  # off the boundaries λ = 1, μ = 1 and the cusp curve
    mus = np.linspace(0.03, 5.0, 43) + 1.7e-3
    regions = circle.classification_grid(lams, mus)
    computed = circle.classification_grid(lams, mus, method="curve")
    assert regions.shape == (43, 45)
    np.testing.assert_array_equal(regions, computed)
    assert set(np.unique(regions)) == {0, 1, 2, 4}  # every open region is met (the cusp is a curve)


@pytest.mark.parametrize(
    "lam, mu",
    [(0.5, 0.7), (0.9, 0.2), (0.5, 1.8), (3.0, 0.6), (1.3, 1.2), (1.8, 1.5), (2.5, 2.5), (4.0, 1.5), (1.5, 4.5), (0.2, 4.9), (0.05, 0.05)],
)
def test_C4_6_regions_agree_with_brute_force_geometry(lam, mu):
    # C4.6: a third, independent check from sampled geometry only (polyline crossings, speed,
    # sign changes of P' x P'')
    assert circle.classify(lam, mu) == brute_force_shape(circle.tangent_cubic(lam, mu))


@pytest.mark.parametrize("lam", [F(5, 3), F(7, 4), F(2), F(3), F(5), F(10)])
def test_C4_6_cusp_curve(lam):
    # C4.6: the cusps are λμ = 4(λ - 1)(μ - 1), μ = 4(λ - 1)/(3λ - 4), λ > 4/3; (2, 2) is Chang's cusp
    mu = 4 * (lam - 1) / (3 * lam - 4)
    assert circle.classify(lam, mu) == "cusp"  # exact
    assert circle.classify(lam, mu * F(101, 100)) == "loop" and circle.classify(lam, mu * F(99, 100)) == "two inflections"
    assert math.isclose(float(circle.cusp_curve(float(lam))), float(mu), rel_tol=1e-15)
    b = circle.tangent_cubic(float(lam), float(mu))
    assert circle.classify_curve(b) == "cusp"
    kind, s, t = circle.singular_point(b)
    assert kind == "cusp" and 0 < s < 1
    speed = np.linalg.norm(bernstein.evaluate(bernstein.derivative(b), s))
    assert speed < 1e-12  # P'(s) = 0


def test_C4_6_double_point_formula_and_the_small_crunode_component():
    # C4.6: (t - s)² = σ² - 4π = 3λμ (4(λ-1)(μ-1) - λμ) / (3λμ - λ - μ)²: real double points for
    # 4(λ-1)(μ-1) > λμ — a loop on [0,1] when λ, μ > 1, but outside [0,1] when λ, μ < 1
    for lam, mu in ((2.5, 2.5), (3.0, 2.0), (5.0, 1.5), (0.2, 0.3), (0.5, 0.6), (0.9, 0.1)):
        kind, s, t = circle.singular_point(circle.tangent_cubic(lam, mu))
        disc = 3 * lam * mu * (4 * (lam - 1) * (mu - 1) - lam * mu) / (3 * lam * mu - lam - mu) ** 2
        assert kind == "crunode" and math.isclose((t - s) ** 2, disc, rel_tol=1e-9)
        np.testing.assert_allclose(*bernstein.evaluate(circle.tangent_cubic(lam, mu), [s, t]), atol=1e-9 * (1 + abs(s) + abs(t)) ** 3)
        inside = 0 <= s and t <= 1
        assert inside == (lam > 1 and mu > 1)
        assert circle.classify(lam, mu) == ("loop" if inside else "ordinary")
    kind, s, t = circle.singular_point(circle.tangent_cubic(1.5, 1.5))
    assert kind == "acnode" and isinstance(s, complex)
    assert circle.singular_point(circle.tangent_cubic(F(2, 3), F(2, 3)))[0] == "none"  # the parabola


def test_C4_6_classification_is_affine_invariant():
    # C4.6: any cubic with end tangents meeting ahead of b0 and behind b3 is an affine image
    # of tangent_cubic(λ, μ) and has the same shape
    rng = np.random.default_rng(4)
    for lam, mu in ((0.5, 0.5), (1.5, 0.5), (1.5, 1.6), (3.0, 3.0)):
        for _ in range(3):
            M = rng.normal(size=(2, 2)) + 2 * np.eye(2)
            b = circle.tangent_cubic(lam, mu) @ M.T + rng.normal(size=2)
            assert circle.classify_curve(b) == circle.classify(lam, mu)


def test_C4_6_boundaries_lambda_one_and_mu_one():
    # C4.6: on the line λ = 1 (b1 = C, so b1, b2, b3 are collinear) the curvature vanishes at t = 1,
    # which is no inflection: ordinary for μ <= 1, one (interior) inflection for μ > 1
    assert circle.classify(1.0, 0.5) == "ordinary" and circle.classify(1.0, 3.0) == "one inflection"
    assert circle.classify(1.0, 1.0) == "ordinary" and circle.classify(F(1), F(1)) == "ordinary"
    assert circle.classify_curve(circle.tangent_cubic(1.0, 0.5)) == "ordinary"
    assert circle.classify_curve(circle.tangent_cubic(1.0, 3.0)) == "one inflection"
    assert circle.classify_curve([[0, 0], [1, 1], [2, 2], [3, 3]]) == "degenerate"


def test_C4_6_grid_codes_follow_SHAPES():
    codes = circle.classification_grid([0.5, 1.5, 2.0, 3.0], [0.5, 2.0])
    assert [[circle.SHAPES[k] for k in row] for row in codes.tolist()] == [
        ["ordinary", "one inflection", "one inflection", "one inflection"],
        ["one inflection", "two inflections", "cusp", "loop"],
    ]


# ---------------------------------------------------------------------------------------------
# Bad input
# ---------------------------------------------------------------------------------------------


def test_C4_bad_input_is_refused_by_name():
    with pytest.raises(ValueError, match=r"lam must be > 0 \(a tangent length\), got 0"):
        circle.classify(0.0, 1.0)
    with pytest.raises(ValueError, match=r"mu must be > 0"):
        circle.classify(1.0, -2.0)
    with pytest.raises(ValueError, match=r"lam must be finite"):
        circle.classify(float("nan"), 1.0)
    with pytest.raises(ValueError, match=r"mu must be finite"):
        circle.tangent_cubic(1.0, float("inf"))
    with pytest.raises(TypeError, match=r"lam must be a real number, got '0.5'"):
        circle.quarter_circle_cubic("0.5")
    with pytest.raises(TypeError, match=r"lam must be a single real number, got a list"):
        circle.quarter_circle_cubic([0.5, 0.6])
    with pytest.raises(ValueError, match=r"lam must be finite"):
        circle.radial_error(float("nan"), 0.5)
    with pytest.raises(ValueError, match=r"t must be finite"):
        circle.radial_error(0.5, float("nan"))
    with pytest.raises(ValueError, match=r"no real double point for 2/3 <= lam <= 2"):
        circle.double_point(2.0)
    with pytest.raises(ValueError, match=r"lam must be greater than 4/3 on the cusp curve"):
        circle.cusp_curve(1.2)
    with pytest.raises(ValueError, match=r"method must be 'regions' or 'curve'"):
        circle.classification_grid([1.0], [1.0], method="guess")
    with pytest.raises(ValueError, match=r"lams and mus must be positive"):
        circle.classification_grid([0.0, 1.0], [1.0], method="curve")
    with pytest.raises(ValueError, match=r"lams and mus must be positive"):
        circle.classification_grid([0.0, 1.0], [1.0])
    with pytest.raises(ValueError, match=r"points must be those of a planar cubic \(degree at most 3\) for classify_curve; got degree 4"):
        circle.classify_curve(np.zeros((5, 2)))
    with pytest.raises(ValueError, match=r"points must be points in the plane, shape \(n\+1, 2\) for the singular point; got shape \(4, 3\)"):
        circle.singular_point(np.zeros((4, 3)))
    # a curve of lower degree is elevated, as in cagd.planar: a parabola is an ordinary arc
    assert circle.classify_curve([[0, 0], [1, 1], [2, 0]]) == "ordinary"
    assert circle.singular_point([[0, 0], [1, 1], [2, 0]])[0] == "none"


def test_C4_1_one_slider_step_from_lambda0_costs_thirty_times_the_error():
    # the page: at 16/30 and 17/30 max |ε| is about 0.02 and 0.015, some thirty times that at λ0
    t = np.linspace(0, 1, 200001)
    worst = {lam: np.abs(circle.radial_error(lam, t)).max() for lam in (16 / 30, 17 / 30, circle.LAMBDA0)}
    assert math.isclose(worst[16 / 30], 0.02, rel_tol=1e-9)  # at t = 1/2: (4 + 3λ)²/32 − 1 = −1/50
    assert math.isclose(worst[17 / 30], 0.015, rel_tol=0.03)
    assert 25 < worst[17 / 30] / worst[circle.LAMBDA0] < worst[16 / 30] / worst[circle.LAMBDA0] < 40
