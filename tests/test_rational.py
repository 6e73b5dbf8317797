"""Rational Bézier curves: every claim of Chang C4.4 and Štampar S3, S3.1, S3.2, checked by computing it.

Each test carries the content ID (see ``CONTENT.md``) in its name and in a comment. The
references are computed here from the definitions — the quotient
``sum w_i b_i B_i^n / sum w_i B_i^n`` in Fractions (``exact.exact_basis``) — never from
:mod:`cagd.rational` itself. Bad input (weights <= 0, NaN, wrong lengths, points off their
edges, θ out of range) is tested at the end.
"""

from __future__ import annotations

import math
from fractions import Fraction

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from cagd import bernstein, rational
from exact import exact_basis

F = Fraction
SETTINGS = settings(max_examples=40, deadline=None)
TS = np.linspace(0.0, 1.0, 101)

# ---------------------------------------------------------------------------------------------
# Strategies and references from the definitions
# ---------------------------------------------------------------------------------------------

coordinate = st.floats(-10.0, 10.0, allow_nan=False, allow_infinity=False, allow_subnormal=False)
weight = st.floats(0.05, 20.0, allow_nan=False, allow_infinity=False)
rational_t = st.fractions(min_value=0, max_value=1, max_denominator=64)


@st.composite
def curves(draw, min_degree=1, max_degree=6, d=2):
    n = draw(st.integers(min_degree, max_degree))
    points = draw(st.lists(st.lists(coordinate, min_size=d, max_size=d), min_size=n + 1, max_size=n + 1))
    weights = draw(st.lists(weight, min_size=n + 1, max_size=n + 1))
    return np.array(points), np.array(weights)


def quotient(points, weights, t):
    """R(t) from the definition (Chang (10), Štampar Def. 3.1), in Fractions."""
    n = len(weights) - 1
    b = [exact_basis(n, i, t) for i in range(n + 1)]
    den = sum(F(w) * bi for w, bi in zip(weights, b))
    return [sum(F(w) * F(p[k]) * bi for w, p, bi in zip(weights, points, b)) / den for k in range(len(points[0]))]


def scale_of(points):
    return 1.0 + float(np.max(np.abs(points)))


def convex_hull(points):
    """Vertices of the convex hull of 2-D points, counterclockwise (Andrew's monotone chain)."""
    pts = sorted(map(tuple, np.asarray(points, dtype=float)))
    if len(pts) <= 2:
        return np.array(pts)

    def half(seq):
        out = []
        for p in seq:
            while len(out) >= 2 and (out[-1][0] - out[-2][0]) * (p[1] - out[-2][1]) - (out[-1][1] - out[-2][1]) * (p[0] - out[-2][0]) <= 0:
                out.pop()
            out.append(p)
        return out

    lower, upper = half(pts), half(reversed(pts))
    return np.array(lower[:-1] + upper[:-1])


def inside_hull(q, hull, tol):
    """q inside (or within tol of) the convex polygon ``hull`` (counterclockwise)."""
    if len(hull) < 3:  # a segment or a point
        a, b = hull[0], hull[-1]
        e = b - a
        ee = e @ e
        s = 0.0 if ee == 0 else np.clip((q - a) @ e / ee, 0, 1)
        return np.linalg.norm(q - a - s * e) <= tol
    for a, b in zip(hull, np.roll(hull, -1, axis=0)):
        e = b - a
        # math.hypot, not np.linalg.norm: the square of an edge of length 1e-272 underflows to 0
        if e[0] * (q[1] - a[1]) - e[1] * (q[0] - a[0]) < -tol * math.hypot(*e):
            return False
    return True


EXAMPLE_POINTS = np.array([[0.0, 0.0], [1.0, 2.0], [3.0, 2.5], [4.0, 0.5], [5.0, 1.5]])
EXAMPLE_WEIGHTS = np.array([1.0, 2.5, 0.4, 3.0, 0.7])

# ---------------------------------------------------------------------------------------------
# S3 / C4.4: the definition, homogeneous coordinates, the projection
# ---------------------------------------------------------------------------------------------


@SETTINGS
@given(curves(), rational_t)
def test_S3_C4_4_evaluate_is_the_defining_quotient(curve, t):
    # S3, C4.4 (10): one division of the homogeneous polynomial curve
    points, weights = curve
    got = rational.evaluate(points, weights, float(t))
    expected = np.array([float(v) for v in quotient(points, weights, t)])
    np.testing.assert_allclose(got, expected, rtol=0, atol=1e-12 * scale_of(points))


@SETTINGS
@given(curves())
def test_S3_homogeneous_round_trip_and_projection(curve):
    # S3: R is the projection of the polynomial curve with control points (w_i b_i, w_i)
    points, weights = curve
    h = rational.homogeneous(points, weights)
    assert h.shape == (len(weights), 3)
    np.testing.assert_allclose(h[:, -1], weights, rtol=0, atol=0)
    np.testing.assert_allclose(h[:, :-1], weights[:, None] * points, rtol=0, atol=0)
    back_points, back_weights = rational.from_homogeneous(h)
    np.testing.assert_allclose(back_points, points, rtol=1e-14, atol=1e-14 * scale_of(points))
    np.testing.assert_allclose(back_weights, weights, rtol=0, atol=0)
    poly = bernstein.evaluate(h, TS)  # the polynomial curve in R^3, then the projection
    np.testing.assert_allclose(rational.evaluate(points, weights, TS), poly[:, :2] / poly[:, 2:], rtol=1e-13, atol=1e-13 * scale_of(points))


def test_C4_4_equal_weights_give_the_polynomial_curve():
    # C4.4: all weights equal -> the ordinary Bézier curve with the same control points
    for c in (1.0, 0.3, 17.0):
        np.testing.assert_allclose(
            rational.evaluate(EXAMPLE_POINTS, np.full(5, c), TS), bernstein.evaluate(EXAMPLE_POINTS, TS), rtol=0, atol=1e-13
        )


# ---------------------------------------------------------------------------------------------
# S3.1: the rational de Casteljau algorithm (Algorithm 2, Theorem 3.5)
# ---------------------------------------------------------------------------------------------


@SETTINGS
@given(curves(), rational_t)
def test_S3_1_rational_de_casteljau_every_level_is_the_quotient_of_theorem_3_5(curve, t):
    # S3.1 Theorem 3.5: p_i^r(t) = sum_j w_(i+j) p_(i+j) B_j^r(t) / sum_j w_(i+j) B_j^r(t)
    points, weights = curve
    n = len(weights) - 1
    point_levels, weight_levels = rational.de_casteljau(points, weights, float(t))
    assert len(point_levels) == len(weight_levels) == n + 1
    for r in range(n + 1):
        assert point_levels[r].shape == (n + 1 - r, 2) and weight_levels[r].shape == (n + 1 - r,)
        for i in range(n + 1 - r):
            expected = quotient(points[i : i + r + 1], weights[i : i + r + 1], t)
            np.testing.assert_allclose(point_levels[r][i], [float(v) for v in expected], rtol=0, atol=1e-12 * scale_of(points))
            # the weights of level r are the Bernstein polynomial of the weights (Algorithm 2)
            w_expected = sum(F(weights[i + j]) * exact_basis(r, j, t) for j in range(r + 1))
            assert math.isclose(weight_levels[r][i], float(w_expected), rel_tol=1e-13)
    # and the last point is R(t)
    np.testing.assert_allclose(point_levels[-1][0], rational.evaluate(points, weights, float(t)), rtol=0, atol=1e-12 * scale_of(points))


def test_S3_1_rational_de_casteljau_vectorized_shapes():
    # S3.1: many parameters at once; level r has shape (n+1-r,) + shape(t) + (d,)
    t = np.linspace(0, 1, 12).reshape(3, 4)
    pts, ws = rational.de_casteljau(EXAMPLE_POINTS, EXAMPLE_WEIGHTS, t)
    assert pts[2].shape == (3, 3, 4, 2) and ws[2].shape == (3, 3, 4)
    np.testing.assert_allclose(pts[-1][0], rational.evaluate(EXAMPLE_POINTS, EXAMPLE_WEIGHTS, t), rtol=0, atol=1e-13)


def test_S3_1_rational_de_casteljau_steps_are_convex_combinations():
    # S3.1: for t in [0, 1] each new point lies on the segment of its two parents
    pts, ws = rational.de_casteljau(EXAMPLE_POINTS, EXAMPLE_WEIGHTS, 0.3)
    for r in range(1, len(pts)):
        for i in range(len(pts[r])):
            a, b, q = pts[r - 1][i], pts[r - 1][i + 1], pts[r][i]
            e = b - a
            s = (q - a) @ e / (e @ e)
            assert -1e-12 <= s <= 1 + 1e-12
            np.testing.assert_allclose(q, a + s * e, atol=1e-12)


# ---------------------------------------------------------------------------------------------
# C4.4: rational basis, convex hull, end points, end derivatives, the effect of a weight
# ---------------------------------------------------------------------------------------------


@SETTINGS
@given(curves(), st.lists(st.floats(0.0, 1.0), min_size=1, max_size=8))
def test_C4_4_rational_basis_is_nonnegative_and_a_partition_of_unity(curve, ts):
    # C4.4 (11) and properties 1), 2); (12): R(t) = sum R_i^n(t) b_i
    points, weights = curve
    n = len(weights) - 1
    R = rational.basis(n, weights, np.array(ts))
    assert R.shape == (len(ts), n + 1)
    assert np.all(R >= 0)
    np.testing.assert_allclose(R.sum(axis=1), 1.0, rtol=0, atol=1e-14)
    np.testing.assert_allclose(R @ points, rational.evaluate(points, weights, np.array(ts)), rtol=0, atol=1e-12 * scale_of(points))
    # against the definition w_i B_i^n / sum_k w_k B_k^n at a rational t
    t = F(ts[0]).limit_denominator(1000)
    b = [exact_basis(n, i, t) for i in range(n + 1)]
    den = sum(F(w) * bi for w, bi in zip(weights, b))
    np.testing.assert_allclose(rational.basis(n, weights, float(t)), [float(F(w) * bi / den) for w, bi in zip(weights, b)], rtol=0, atol=1e-14)


def test_C4_4_rational_basis_end_values():
    # C4.4: R_i^n(0) = 1 for i = 0 and 0 otherwise; R_i^n(1) = 1 for i = n and 0 otherwise
    R = rational.basis(4, EXAMPLE_WEIGHTS, [0.0, 1.0])
    assert R.tolist() == [[1.0, 0.0, 0.0, 0.0, 0.0], [0.0, 0.0, 0.0, 0.0, 1.0]]


@SETTINGS
@given(curves())
def test_C4_4_convex_hull_property(curve):
    # C4.4: the curve lies in the convex hull of its control points (positive weights)
    points, weights = curve
    hull = convex_hull(points)
    tol = 1e-9 * scale_of(points)
    for q in rational.evaluate(points, weights, np.linspace(0, 1, 41)):
        assert inside_hull(q, hull, tol)


@SETTINGS
@given(curves())
def test_C4_4_endpoint_interpolation(curve):
    # C4.4 (13): R(0) = b_0, R(1) = b_n
    points, weights = curve
    ends = rational.evaluate(points, weights, [0.0, 1.0])
    np.testing.assert_allclose(ends, points[[0, -1]], rtol=1e-14, atol=1e-14 * scale_of(points))


@SETTINGS
@given(curves())
def test_C4_4_end_derivatives_against_finite_differences(curve):
    # C4.4 (14), (15): R'(0) = n w1/w0 (b1 - b0), R'(1) = n w_(n-1)/w_n (b_n - b_(n-1))
    points, weights = curve
    n = len(weights) - 1
    d0, d1 = rational.end_derivatives(points, weights)
    np.testing.assert_allclose(d0, n * weights[1] / weights[0] * (points[1] - points[0]), rtol=1e-14, atol=1e-12)
    np.testing.assert_allclose(d1, n * weights[-2] / weights[-1] * (points[-1] - points[-2]), rtol=1e-14, atol=1e-12)
    # central differences of step h: the rational curve extrapolates a little past the ends
    h = 1e-5
    for t, d in ((0.0, d0), (1.0, d1)):
        fd = (rational.evaluate(points, weights, t + h) - rational.evaluate(points, weights, t - h)) / (2 * h)
        scale = 1.0 + np.max(np.abs(d))
        # error ~ h^2 |R'''| / 6; |R'''| grows with the weight ratios (up to 400 here)
        np.testing.assert_allclose(fd, d, rtol=0, atol=2e-2 * scale)
    np.testing.assert_allclose(rational.derivative(points, weights, [0.0, 1.0]), [d0, d1], rtol=1e-10, atol=1e-10 * (1 + np.max(np.abs([d0, d1]))))


def test_C4_4_derivative_against_finite_differences_inside():
    # C4.4: the quotient rule R' = (P' - w' R)/w at interior t
    t, h = np.linspace(0.05, 0.95, 19), 1e-6
    fd = (rational.evaluate(EXAMPLE_POINTS, EXAMPLE_WEIGHTS, t + h) - rational.evaluate(EXAMPLE_POINTS, EXAMPLE_WEIGHTS, t - h)) / (2 * h)
    np.testing.assert_allclose(rational.derivative(EXAMPLE_POINTS, EXAMPLE_WEIGHTS, t), fd, rtol=0, atol=1e-6)


def test_C4_4_chang_derivation_of_14():
    # C4.4: differentiating w(t) R(t) = sum w_i b_i B_i^n(t) at t = 0 gives
    # n(w1 - w0) b0 + w0 R'(0) = n (w1 b1 - w0 b0), Chang's step to (14)
    p, w, n = EXAMPLE_POINTS, EXAMPLE_WEIGHTS, 4
    d0, _ = rational.end_derivatives(p, w)
    np.testing.assert_allclose(n * (w[1] - w[0]) * p[0] + w[0] * d0, n * (w[1] * p[1] - w[0] * p[0]), atol=1e-13)


@pytest.mark.parametrize("i", [1, 2, 3])
def test_C4_4_S3_raising_a_weight_pulls_the_curve_toward_its_point(i):
    # C4.4 figs 4.11-4.12, S3 fig 15: raising w_i moves every R(t), 0 < t < 1, along the
    # segment toward b_i: R_new = (1 - a) R_old + a b_i with a = d B_i / (w(t) + d B_i) > 0
    t = np.linspace(0.02, 0.98, 49)
    old = rational.evaluate(EXAMPLE_POINTS, EXAMPLE_WEIGHTS, t)
    previous = np.linalg.norm(old - EXAMPLE_POINTS[i], axis=1)
    for factor in (1.5, 3.0, 10.0, 100.0):
        w = EXAMPLE_WEIGHTS.copy()
        w[i] *= factor
        new = rational.evaluate(EXAMPLE_POINTS, w, t)
        delta = w[i] - EXAMPLE_WEIGHTS[i]
        Bi = bernstein.basis(4, i, t)
        wt = bernstein.evaluate(EXAMPLE_WEIGHTS, t)
        a = (delta * Bi / (wt + delta * Bi))[:, None]
        np.testing.assert_allclose(new, (1 - a) * old + a * EXAMPLE_POINTS[i], atol=1e-12)
        distance = np.linalg.norm(new - EXAMPLE_POINTS[i], axis=1)
        assert np.all(distance < previous)  # strictly closer for every t, and more so for larger w_i
        previous = distance
    # lowering the weight pushes the curve away (S3 fig 15 (c))
    w = EXAMPLE_WEIGHTS.copy()
    w[i] /= 4
    away = np.linalg.norm(rational.evaluate(EXAMPLE_POINTS, w, t) - EXAMPLE_POINTS[i], axis=1)
    assert np.all(away > np.linalg.norm(old - EXAMPLE_POINTS[i], axis=1))


def test_S3_fig15_weight_one_is_polynomial_and_the_distance_to_p1_decreases():
    # S3 fig 15: w1 = 1 (others 1) is the polynomial curve; min_t |R(t) - p1| falls as w1 grows
    pts = EXAMPLE_POINTS[:4]
    np.testing.assert_allclose(rational.evaluate(pts, [1, 1, 1, 1], TS), bernstein.evaluate(pts, TS), atol=1e-14)
    distances = [np.min(np.linalg.norm(rational.evaluate(pts, [1, w1, 1, 1], TS) - pts[1], axis=1)) for w1 in (0.25, 1, 4, 16, 64)]
    assert all(a > b for a, b in zip(distances, distances[1:]))


# ---------------------------------------------------------------------------------------------
# S3: scaling all weights, the reparametrization to standard form (Theorem 3.2)
# ---------------------------------------------------------------------------------------------


@SETTINGS
@given(curves(), st.floats(1e-3, 1e3))
def test_S3_scaling_all_weights_changes_nothing(curve, c):
    # S3: multiplying every weight by c != 0 leaves R unchanged
    points, weights = curve
    scaled = rational.scale_weights(weights, c)
    np.testing.assert_allclose(scaled, c * weights, rtol=1e-15)
    np.testing.assert_allclose(rational.evaluate(points, scaled, TS), rational.evaluate(points, weights, TS), rtol=0, atol=1e-12 * scale_of(points))


def test_S3_scaling_by_a_negative_number_changes_nothing_either():
    # S3: "any nonzero number" — c = -1 gives all-negative weights; the quotient is the same
    # (computed in homogeneous coordinates, since rational.evaluate requires w > 0)
    h = rational.homogeneous(EXAMPLE_POINTS, EXAMPLE_WEIGHTS)
    v = bernstein.evaluate(-2.0 * h, TS)
    np.testing.assert_allclose(v[:, :2] / v[:, 2:], rational.evaluate(EXAMPLE_POINTS, EXAMPLE_WEIGHTS, TS), atol=1e-13)


def test_S3_theorem_3_2_bernstein_under_the_mobius_map_exactly():
    # S3 Theorem 3.2 proof: B_i^n(phi(t)) = rho^(n-i) B_i^n(t) / (rho(1-t) + t)^n, phi = t/(rho(1-t)+t);
    # the source prints rho^(n-1): that is wrong for every i != 1 (the listed slip)
    n = 5
    for rho in (F(1, 3), F(2), F(7, 4)):
        for t in (F(1, 7), F(1, 2), F(5, 6)):
            phi = t / (rho * (1 - t) + t)
            den = (rho * (1 - t) + t) ** n
            for i in range(n + 1):
                assert exact_basis(n, i, phi) == rho ** (n - i) * exact_basis(n, i, t) / den
                if i != 1 and rho != 1:
                    assert exact_basis(n, i, phi) != rho ** (n - 1) * exact_basis(n, i, t) / den


@SETTINGS
@given(curves(), st.floats(0.05, 20.0))
def test_S3_reparametrize_is_the_mobius_reparametrization(curve, rho):
    # S3 Theorem 3.2: weights rho^(n-i) w_i give R_new(t) = R(phi(t))
    points, weights = curve
    new = rational.reparametrize(weights, rho)
    n = len(weights) - 1
    np.testing.assert_allclose(new, weights * rho ** (n - np.arange(n + 1.0)), rtol=1e-14)
    np.testing.assert_allclose(
        rational.evaluate(points, new, TS), rational.evaluate(points, weights, rational.mobius(TS, rho)), rtol=0, atol=1e-11 * scale_of(points)
    )


@SETTINGS
@given(curves())
def test_S3_theorem_3_2_standard_form(curve):
    # S3 Theorem 3.2, Remark 3.3: w~_0 = w~_n = 1, w~_i = w_i / (w_0^((n-i)/n) w_n^(i/n)),
    # and R~(t) = R(phi(t)) with rho = (w_n/w_0)^(1/n): the same point set, exactly reparametrized
    points, weights = curve
    n = len(weights) - 1
    std = rational.standard_form(points, weights)
    assert std[0] == 1.0 and std[-1] == 1.0 and np.all(std > 0)
    i = np.arange(n + 1.0)
    np.testing.assert_allclose(std, weights / (weights[0] ** ((n - i) / n) * weights[-1] ** (i / n)), rtol=1e-12)
    rho = (weights[-1] / weights[0]) ** (1.0 / n)
    # the proof's route: reparametrize by rho, then divide by w_n
    np.testing.assert_allclose(std, rational.reparametrize(weights, rho) / weights[-1], rtol=1e-12)
    np.testing.assert_allclose(
        rational.evaluate(points, std, TS), rational.evaluate(points, weights, rational.mobius(TS, rho)), rtol=0, atol=1e-11 * scale_of(points)
    )


def test_S3_standard_form_same_point_set_by_nearest_points():
    # S3: the standard form traces the same curve (independent check: nearest-point distances)
    w = np.array([4.0, 0.5, 3.0, 1.0, 0.2])
    std = rational.standard_form(EXAMPLE_POINTS, w)
    dense = rational.evaluate(EXAMPLE_POINTS, w, np.linspace(0, 1, 20001))
    for q in rational.evaluate(EXAMPLE_POINTS, std, np.linspace(0, 1, 37)):
        assert np.min(np.linalg.norm(dense - q, axis=1)) < 2e-3
    # but not the same parametrization: the midpoints differ
    assert np.linalg.norm(rational.evaluate(EXAMPLE_POINTS, std, 0.5) - rational.evaluate(EXAMPLE_POINTS, w, 0.5)) > 0.1


def test_S3_remark_3_4_standard_form_is_unique_up_to_the_two_free_factors():
    # S3 Remark 3.4: of the n+1 weights, a common factor and a geometric progression change
    # only the parametrization, so standardizing c * r^i * w_i gives the same weights as w_i
    std = rational.standard_form(EXAMPLE_POINTS, EXAMPLE_WEIGHTS)
    for c, r in ((3.0, 0.5), (0.01, 4.0), (1.0, 1.7)):
        other = c * r ** np.arange(5.0) * EXAMPLE_WEIGHTS
        np.testing.assert_allclose(rational.standard_form(EXAMPLE_POINTS, other), std, rtol=1e-13)


# ---------------------------------------------------------------------------------------------
# S3.2: Farin points
# ---------------------------------------------------------------------------------------------


@SETTINGS
@given(curves())
def test_S3_2_farin_points_divide_each_edge_in_ratio_w_next_to_w(curve):
    # S3.2: |f_i - p_i| / |f_i - p_(i+1)| = w_(i+1) / w_i, f_i on the edge
    points, weights = curve
    f = rational.farin_points(points, weights)
    assert f.shape == (len(weights) - 1, 2)
    for i in range(len(f)):
        a, b = np.linalg.norm(f[i] - points[i]), np.linalg.norm(f[i] - points[i + 1])
        edge = np.linalg.norm(points[i + 1] - points[i])
        assert math.isclose(a + b, edge, rel_tol=1e-12, abs_tol=1e-12)  # on the segment
        if edge > 1e-6:
            assert math.isclose(a * weights[i], b * weights[i + 1], rel_tol=1e-9, abs_tol=1e-12 * edge * weights.max())


@SETTINGS
@given(curves())
def test_S3_2_farin_points_round_trip(curve):
    # S3.2: the weights are recovered edge by edge, w_(i+1) = w_i |f_i - p_i| / |f_i - p_(i+1)|
    points, weights = curve
    edges = np.linalg.norm(np.diff(points, axis=0), axis=1)
    if np.any(edges < 1e-3 * scale_of(points)):
        return  # a (nearly) degenerate edge carries no ratio; tested separately below
    f = rational.farin_points(points, weights)
    np.testing.assert_allclose(rational.weights_from_farin_points(points, f, w0=weights[0]), weights, rtol=1e-8)
    # with w0 = 1 the weights are those divided by w0 (the same curve), and standardizing
    # with S3.2's formula w~_i = w_i / (w_n^i)^(1/n) is Theorem 3.2's standard form
    w1 = rational.weights_from_farin_points(points, f)
    np.testing.assert_allclose(w1, weights / weights[0], rtol=1e-8)
    n = len(weights) - 1
    np.testing.assert_allclose(w1 / w1[-1] ** (np.arange(n + 1.0) / n), rational.standard_form(points, weights), rtol=1e-8)


def test_S3_2_fig17_moving_the_first_farin_point():
    # S3.2 fig 17: midpoints -> all weights 1; f_0 toward p_0 -> w_1 < 1 (and w_1 = w_2 = w_3,
    # the other points staying at midpoints); toward p_1 -> w_1 > 1, and the curve follows
    p = EXAMPLE_POINTS[:4]
    mid = (p[:-1] + p[1:]) / 2
    assert rational.weights_from_farin_points(p, mid).tolist() == [1.0, 1.0, 1.0, 1.0]
    near_p0, near_p1 = mid.copy(), mid.copy()
    near_p0[0] = p[0] + 0.2 * (p[1] - p[0])
    near_p1[0] = p[0] + 0.8 * (p[1] - p[0])
    w_b = rational.weights_from_farin_points(p, near_p0)
    w_c = rational.weights_from_farin_points(p, near_p1)
    assert w_b[1] < 1 < w_c[1]
    assert w_b[1] == w_b[2] == w_b[3] and w_c[1] == w_c[2] == w_c[3]
    np.testing.assert_allclose(w_b, [1, 0.25, 0.25, 0.25])
    np.testing.assert_allclose(w_c, [1, 4, 4, 4])
    # (b): the curve comes closer to p_0; (c): closer to p_1
    curve = {k: rational.evaluate(p, w, TS) for k, w in (("a", [1, 1, 1, 1]), ("b", w_b), ("c", w_c))}
    dist = lambda k, q: np.mean(np.linalg.norm(curve[k] - q, axis=1))  # noqa: E731  (mean distance over t)
    assert dist("b", p[0]) < dist("a", p[0]) and dist("c", p[1]) < dist("a", p[1])


def test_S3_2_fig18_equal_ratios_on_every_edge_give_the_same_curve():
    # S3.2 fig 18: every Farin point moved to divide its edge in the same ratio r : 1 gives
    # weights r^i — a geometric progression, i.e. the reparametrization with rho = 1/r:
    # the same curve; standardizing returns all weights to 1
    p = EXAMPLE_POINTS
    for r in (0.25, 3.0):
        s = r / (1 + r)
        f = p[:-1] + s * (p[1:] - p[:-1])
        w = rational.weights_from_farin_points(p, f)
        np.testing.assert_allclose(w, r ** np.arange(5.0), rtol=1e-12)
        np.testing.assert_allclose(rational.evaluate(p, w, TS), bernstein.evaluate(p, rational.mobius(TS, 1 / r)), atol=1e-12)
        np.testing.assert_allclose(rational.standard_form(p, w), np.ones(5), rtol=1e-12)
        # it is a different parametrization of the same point set, not the same parametrization
        assert np.linalg.norm(rational.evaluate(p, w, 0.5) - bernstein.evaluate(p, 0.5)) > 0.1


# ---------------------------------------------------------------------------------------------
# S3: subdivision, restriction (extrapolation), elevation through homogeneous coordinates
# ---------------------------------------------------------------------------------------------


@SETTINGS
@given(curves(), st.floats(0.05, 0.95))
def test_S3_subdivision_reproduces_the_curve(curve, t0):
    # S3 fig 16: left(u) = R(t0 u), right(u) = R(t0 + (1 - t0) u); weights stay positive
    points, weights = curve
    left, right = rational.subdivide(points, weights, t0)
    assert left.positive and right.positive
    u = np.linspace(0, 1, 21)
    tol = 1e-10 * scale_of(points)
    np.testing.assert_allclose(rational.evaluate(*left, u), rational.evaluate(points, weights, t0 * u), rtol=0, atol=tol)
    np.testing.assert_allclose(rational.evaluate(*right, u), rational.evaluate(points, weights, t0 + (1 - t0) * u), rtol=0, atol=tol)
    np.testing.assert_allclose(left.points[-1], right.points[0], rtol=0, atol=tol)


@SETTINGS
@given(curves(), st.floats(0.0, 1.0), st.floats(0.0, 1.0))
def test_S3_restriction_inside_reproduces_the_curve(curve, a, b):
    # S3: the piece on [a, b] in [0, 1] has positive weights and piece(u) = R(a + (b - a) u)
    points, weights = curve
    a, b = min(a, b), max(a, b)
    if b - a < 1e-3:
        return
    piece = rational.restrict(points, weights, a, b)
    assert piece.positive
    u = np.linspace(0, 1, 21)
    np.testing.assert_allclose(rational.evaluate(*piece, u), rational.evaluate(points, weights, a + (b - a) * u), rtol=0, atol=1e-9 * scale_of(points))


def test_S3_extrapolation_can_make_a_weight_nonpositive_and_says_so():
    # S3 fig 16: only extrapolation can lose positivity. Two concrete cases:
    p, w = [[0.0, 0.0], [1.0, 1.0], [2.0, 0.0]], [1.0, 3.0, 1.0]
    # (1) w(t) = 1 + 4t - 4t^2 vanishes at t = (1 + sqrt 2)/2 in [0, 2]: the curve runs through infinity
    piece = rational.restrict(p, w, 0.0, 2.0)
    assert piece.weights.tolist() == [1.0, 5.0, -7.0]  # blossoms w[0,0], w[0,2], w[2,2]
    assert not piece.positive and piece.nonpositive.tolist() == [2]
    report = rational.extrapolation_report(p, w, 0.0, 2.0)
    assert "w_2 = -7" in report and "vanishes at t = 1.207" in report and "infinity" in report
    assert math.isclose(1 + 4 * 1.2071067811865475 - 4 * 1.2071067811865475**2, 0, abs_tol=1e-14)
    u = np.array([0.1, 0.3, 0.55, 0.8, 1.0])  # away from the pole at u = 0.6036
    h = rational.homogeneous(p, w)
    v = bernstein.evaluate(h, 2 * u)
    np.testing.assert_allclose(piece(u), v[:, :2] / v[:, 2:], rtol=1e-12)
    with pytest.raises(ValueError, match="weights must be positive"):
        rational.evaluate(*piece, 0.5)
    # (2) w(t) = 1 - 1.8t + 1.8t^2 > 0 everywhere, but on [-0.5, 1.5] the middle weight is -1.25:
    # the curve is finite and still reproduced, but it leaves the hull of its control points
    p2, w2 = [[0.0, 0.0], [1.0, 1.0], [2.0, 0.0]], [1.0, 0.1, 1.0]
    piece2 = rational.restrict(p2, w2, -0.5, 1.5)
    np.testing.assert_allclose(piece2.weights, [2.35, -1.25, 2.35], rtol=1e-12)
    assert not piece2.positive
    report2 = rational.extrapolation_report(p2, w2, -0.5, 1.5)
    assert "w_1 = -1.25" in report2 and "stays positive" in report2 and "convex hull" in report2
    u = np.linspace(0, 1, 41)
    np.testing.assert_allclose(piece2(u), rational.evaluate(p2, w2, -0.5 + 2 * u), rtol=0, atol=1e-12)
    hull = convex_hull(piece2.points)
    assert not all(inside_hull(q, hull, 1e-9) for q in piece2(u))
    # inside [0, 1] the report says all is well
    assert "All weights are positive" in rational.extrapolation_report(p2, w2, 0.2, 0.9)


def test_S3_extrapolation_with_all_weights_negative_is_normalized():
    # S3: beyond the pole w(t) < 0 on all of [1.5, 2]; multiplying by -1 changes nothing, so
    # the piece is returned with positive weights and still reproduces the curve
    p, w = [[0.0, 0.0], [1.0, 1.0], [2.0, 0.0]], [1.0, 3.0, 1.0]
    piece = rational.restrict(p, w, 1.5, 2.0)
    assert piece.positive and piece.weights.tolist() == [2.0, 4.0, 7.0]
    u = np.linspace(0, 1, 11)
    np.testing.assert_allclose(rational.evaluate(*piece, u), rational.evaluate(p, w, 1.5 + 0.5 * u), rtol=1e-12)


def test_S3_subdivision_beyond_one_is_extrapolation():
    # S3: subdivide at t0 = 2: the left piece is the extrapolated curve on [0, 2]
    p, w = [[0.0, 0.0], [1.0, 1.0], [2.0, 0.0]], [1.0, 3.0, 1.0]
    left, right = rational.subdivide(p, w, 2.0)
    np.testing.assert_allclose(left.weights, rational.restrict(p, w, 0.0, 2.0).weights)
    assert not left.positive


@SETTINGS
@given(curves(max_degree=5), st.integers(1, 4))
def test_S3_elevation_reproduces_the_curve(curve, times):
    # S3: elevate (w_i b_i, w_i); same curve, same parametrization, positive weights
    points, weights = curve
    up = rational.elevate(points, weights, times)
    assert up.degree == len(weights) - 1 + times and up.positive
    np.testing.assert_allclose(rational.evaluate(*up, TS), rational.evaluate(points, weights, TS), rtol=0, atol=1e-10 * scale_of(points))
    hull = convex_hull(points)  # elevated control points are convex combinations of the old ones
    for q in up.points:
        assert inside_hull(q, hull, 1e-9 * scale_of(points))


def test_S3_rational_curve_object_unpacks_and_is_read_only():
    piece = rational.elevate(EXAMPLE_POINTS, EXAMPLE_WEIGHTS)
    pts, ws = piece
    assert pts.shape == (6, 2) and ws.shape == (6,)
    with pytest.raises(ValueError):
        piece.homogeneous[0, 0] = 1.0
    assert "RationalCurve(degree=5" in repr(piece)
    # a weight that is exactly 0 is a control point at infinity: NaN in .points
    zero = rational.RationalCurve([[1.0, 0.0, 1.0], [1.0, 1.0, 0.0], [0.0, 1.0, 1.0]])
    assert np.isnan(zero.points[1]).all() and zero.nonpositive.tolist() == [1]
    pts, ws = rational.from_homogeneous(zero.homogeneous, allow_nonpositive=True)
    assert np.isnan(pts[1]).all()


# ---------------------------------------------------------------------------------------------
# Bad input
# ---------------------------------------------------------------------------------------------

P3 = [[0.0, 0.0], [1.0, 1.0], [2.0, 0.0]]

WEIGHT_FUNCTIONS = {
    "evaluate": lambda w: rational.evaluate(P3, w, 0.5),
    "homogeneous": lambda w: rational.homogeneous(P3, w),
    "basis": lambda w: rational.basis(2, w, 0.5),
    "de_casteljau": lambda w: rational.de_casteljau(P3, w, 0.5),
    "derivative": lambda w: rational.derivative(P3, w, 0.5),
    "end_derivatives": lambda w: rational.end_derivatives(P3, w),
    "standard_form": lambda w: rational.standard_form(P3, w),
    "farin_points": lambda w: rational.farin_points(P3, w),
    "subdivide": lambda w: rational.subdivide(P3, w, 0.5),
    "restrict": lambda w: rational.restrict(P3, w, 0.0, 0.5),
    "elevate": lambda w: rational.elevate(P3, w),
    "extrapolation_report": lambda w: rational.extrapolation_report(P3, w, 0.0, 2.0),
    "is_degree_reducible": lambda w: rational.is_degree_reducible(P3, w),
    "is_conic": lambda w: rational.is_conic(P3, w),
}

BAD_WEIGHTS = {
    "zero": ([1.0, 0.0, 1.0], ValueError, r"weights must be positive \(every w_i > 0\); got w_1 = 0\.0"),
    "negative": ([1.0, 2.0, -0.5], ValueError, r"weights must be positive .*w_2 = -0\.5"),
    "nan": ([1.0, float("nan"), 1.0], ValueError, r"weights must be finite \(it contains NaN or infinity\)"),
    "inf": ([1.0, float("inf"), 1.0], ValueError, r"weights must be finite"),
    "too few": ([1.0, 1.0], ValueError, r"weights must have one weight per control point: 3 control points, got 2 weights"),
    "too many": ([1.0, 1.0, 1.0, 1.0], ValueError, r"weights must have one weight per control point: 3 control points, got 4"),
    "2-D": ([[1.0, 1.0, 1.0]], ValueError, r"weights must be a 1-D array"),
    "strings": (["1", "1", "1"], TypeError, r"weights must contain real numbers"),
}


@pytest.mark.parametrize("func", sorted(WEIGHT_FUNCTIONS))
@pytest.mark.parametrize("case", sorted(BAD_WEIGHTS))
def test_S3_bad_weights_are_refused_by_name(func, case):
    value, error, message = BAD_WEIGHTS[case]
    with pytest.raises(error, match=message):
        WEIGHT_FUNCTIONS[func](value)


def test_S3_bad_points_parameters_and_arguments():
    with pytest.raises(ValueError, match=r"points must be control points of shape \(n\+1, d\); got an array of shape \(3,\)"):
        rational.evaluate([0.0, 1.0, 2.0], [1, 1, 1], 0.5)
    with pytest.raises(ValueError, match=r"points must be finite"):
        rational.evaluate([[0.0, float("nan")], [1.0, 1.0]], [1, 1], 0.5)
    with pytest.raises(ValueError, match=r"t must be finite"):
        rational.evaluate(P3, [1, 1, 1], float("nan"))
    with pytest.raises(ValueError, match=r"the weight function w\(t\) .* vanishes at t = "):
        rational.RationalCurve([[0.0, 0.0, 1.0], [0.0, 0.0, -1.0]])(0.5)  # w(t) = 1 - 2t
    with pytest.raises(ValueError, match=r"a must be less than b"):
        rational.restrict(P3, [1, 1, 1], 0.5, 0.5)
    with pytest.raises(TypeError, match=r"a must be a single real number, got a list"):
        rational.restrict(P3, [1, 1, 1], [0.0, 0.1], 0.5)
    with pytest.raises(ValueError, match=r"a must be a single real number; got an array of shape \(2,\)"):
        rational.restrict(P3, [1, 1, 1], np.array([0.0, 0.1]), 0.5)
    with pytest.raises(ValueError, match=r"c must be > 0"):
        rational.scale_weights([1, 2, 3], 0.0)
    with pytest.raises(ValueError, match=r"c must be > 0"):
        rational.scale_weights([1, 2, 3], -1.0)
    with pytest.raises(ValueError, match=r"rho must be > 0"):
        rational.reparametrize([1, 2, 3], -2.0)
    with pytest.raises(ValueError, match=r"rho must be > 0"):
        rational.mobius(0.5, 0.0)
    with pytest.raises(ValueError, match=r"n must be a non-negative integer"):
        rational.basis(-1, [1.0], 0.5)
    with pytest.raises(TypeError, match=r"times must be a non-negative integer"):
        rational.elevate(P3, [1, 1, 1], 1.5)
    with pytest.raises(ValueError, match=r"h: the weights \(last column\) must be positive .*w_1 = -1\.0"):
        rational.from_homogeneous([[0.0, 0.0, 1.0], [1.0, 1.0, -1.0]])
    with pytest.raises(ValueError, match=r"h must have shape \(n\+1, d\+1\) with d >= 1"):
        rational.from_homogeneous([1.0, 2.0])
    with pytest.raises(ValueError, match=r"points must be planar"):
        rational.is_conic([[0, 0, 0], [1, 1, 1], [2, 0, 1], [3, 1, 0]], [1, 1, 1, 1])


def test_S3_2_bad_farin_points():
    p = [[0.0, 0.0], [2.0, 0.0], [2.0, 2.0]]
    with pytest.raises(ValueError, match=r"farin\[0\] must lie strictly inside edge 0, between points\[0\] and points\[1\]; it is at s = 1\.5"):
        rational.weights_from_farin_points(p, [[3.0, 0.0], [2.0, 1.0]])
    with pytest.raises(ValueError, match=r"farin\[1\] must lie strictly inside edge 1.*s = 0 "):
        rational.weights_from_farin_points(p, [[1.0, 0.0], [2.0, 0.0]])
    with pytest.raises(ValueError, match=r"farin\[1\] must lie strictly inside edge 1.*s = 1 "):
        rational.weights_from_farin_points(p, [[1.0, 0.0], [2.0, 2.0]])
    with pytest.raises(ValueError, match=r"farin\[0\] must lie on edge 0 .*distance 0\.5"):
        rational.weights_from_farin_points(p, [[1.0, 0.5], [2.0, 1.0]])
    with pytest.raises(ValueError, match=r"farin must hold one point per edge of the control polygon, shape \(2, 2\); got shape \(1, 2\)"):
        rational.weights_from_farin_points(p, [[1.0, 0.0]])
    with pytest.raises(ValueError, match=r"edge 1 of the control polygon has length 0"):
        rational.weights_from_farin_points([[0.0, 0.0], [1.0, 0.0], [1.0, 0.0]], [[0.5, 0.0], [1.0, 0.0]])
    with pytest.raises(ValueError, match=r"w0 must be positive"):
        rational.weights_from_farin_points(p, [[1.0, 0.0], [2.0, 1.0]], w0=0)
    with pytest.raises(ValueError, match=r"farin must be finite"):
        rational.weights_from_farin_points(p, [[float("nan"), 0.0], [2.0, 1.0]])


@pytest.mark.parametrize("theta", [-math.pi / 6, -math.pi / 2, -1.0, math.pi / 2, 2.0, 10.0])
def test_C4_5_theta_out_of_range_is_refused(theta):
    # C4.5: theta in (-pi/6, pi/2): less than 2/3 of the circle with positive weights
    with pytest.raises(ValueError, match=r"theta must lie in the open interval \(-pi/6, pi/2\)"):
        rational.circular_arc(theta)
    with pytest.raises(ValueError, match=r"theta must lie in the open interval"):
        rational.circular_arc_parameters(theta)


def test_C4_5_theta_must_be_a_finite_number():
    with pytest.raises(ValueError, match=r"theta must be finite"):
        rational.circular_arc(float("nan"))
    with pytest.raises(TypeError, match=r"theta must be a single real number, got a list"):
        rational.circular_arc([0.1, 0.2])
    with pytest.raises(TypeError, match=r"theta must be a real number, got '0.1'"):
        rational.circular_arc("0.1")


def test_S3_weights_are_positive_never_raises():
    assert rational.weights_are_positive([1.0, 2.0])
    for bad in ([1.0, 0.0], [1.0, -2.0], [], [[1.0]], [float("nan")], ["a"], None):
        assert not rational.weights_are_positive(bad)
