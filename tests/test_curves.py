"""Unit and property tests of :mod:`cagd.curves` and :mod:`cagd.planar`, and their input checks.

The claims of Chang's Chapter 3 and Štampar's Sections 2.3–2.8 are in
``test_chapter3_claims.py``; here are the remaining properties of the API: shapes, special
cases, curvature and torsion against closed forms, hulls against brute force, and the planar
cubic analysis (inflections, cusps, loops) against independent numerical computations. The
quarter-circle cubics ``P0 = (1, 0), P1 = (1, λ), P2 = (λ, 1), P3 = (0, 1)`` of Chang C4.1/C4.3
serve as known examples (λ = 4/3 inflections, λ = 2 a cusp at t = 1/2, λ > 2 a loop).
"""

from __future__ import annotations

import math
from fractions import Fraction

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from cagd import curves, planar
from exact import bernstein_from_power, exact_curve_derivative, exact_value, poly_eval

F = Fraction
EPS = np.finfo(float).eps
SETTINGS = settings(max_examples=40, deadline=None)
NAN, INF = float("nan"), float("inf")


def fracs(rows) -> np.ndarray:
    return np.array([[F(x) for x in row] for row in rows], dtype=object)


def quarter(lam) -> np.ndarray:
    """Chang's quarter-circle cubic with b1 = (1, λ), b2 = (λ, 1) (exact if λ is a Fraction)."""
    if isinstance(lam, Fraction):
        return fracs([[1, 0], [1, lam], [lam, 1], [0, 1]])
    return np.array([[1.0, 0.0], [1.0, lam], [lam, 1.0], [0.0, 1.0]])


def cross(u, v):
    return u[..., 0] * v[..., 1] - u[..., 1] * v[..., 0]


# ---------------------------------------------------------------------------------------------
# Evaluation, de Casteljau, derivatives: shapes and special cases
# ---------------------------------------------------------------------------------------------


def test_shapes_of_values_and_levels():
    b = np.arange(12.0).reshape(4, 3)
    assert curves.evaluate(b, 0.3).shape == (3,)
    assert curves.evaluate(b, np.zeros((2, 5))).shape == (2, 5, 3)
    levels = curves.de_casteljau(b, np.linspace(0, 1, 7))
    assert [level.shape for level in levels] == [(4, 1, 3), (3, 7, 3), (2, 7, 3), (1, 7, 3)]  # level 0 broadcasts
    assert curves.evaluate([[2.0]], [0.0, 5.0]).tolist() == [[2.0], [2.0]]  # degree 0, d = 1


def test_hodograph_and_derivative_special_cases():
    b = fracs([[1, 2], [3, 5], [4, 4]])
    assert curves.hodograph(b).tolist() == [[4, 6], [2, -2]]
    assert curves.derivative(b, 0).tolist() == b.tolist()
    assert curves.derivative(b, 3).tolist() == [[0, 0]]  # order > n: the zero curve
    assert curves.hodograph([[1.0, 2.0]]).tolist() == [[0.0, 0.0]]  # a constant curve


@SETTINGS
@given(st.integers(1, 6), st.fractions(min_value=-2, max_value=3, max_denominator=10))
def test_hodograph_is_the_derivative_curve(n, t):
    rng = np.random.default_rng(n)
    b = fracs(rng.integers(-5, 6, size=(n + 1, 3)).tolist())
    h = curves.hodograph(b)
    assert exact_value(h.tolist(), t) == exact_curve_derivative(b.tolist(), t)


# ---------------------------------------------------------------------------------------------
# Curvature and torsion
# ---------------------------------------------------------------------------------------------


def test_curvature_of_the_parabola_y_equals_x_squared():
    # (-1, 1), (0, -1), (1, 1) is x = 2t - 1, y = x^2: curvature 2 / (1 + 4x^2)^(3/2), turning left
    t = np.linspace(-1, 2, 61)
    x = 2 * t - 1
    np.testing.assert_allclose(curves.curvature([[-1, 1], [0, -1], [1, 1]], t), 2 / (1 + 4 * x**2) ** 1.5, rtol=1e-13)


def test_curvature_of_the_quarter_circle_cubic_is_close_to_one():
    # Chang C4.1: λ0 = 4(√2 - 1)/3 puts the midpoint on the unit circle; the curve is within
    # 2.7e-4 of the circle, and its curvature within a few percent of 1 (counter-clockwise: > 0)
    lam0 = 4 * (math.sqrt(2) - 1) / 3
    kappa = curves.curvature(quarter(lam0), np.linspace(0, 1, 101))
    assert np.all(np.abs(kappa - 1) < 0.03)
    assert abs(curves.curvature(quarter(lam0), 0.5) - 1) < 0.02


@pytest.mark.parametrize("seed", range(5))
def test_curvature_at_the_ends_from_the_control_points(seed):
    # P'(0) = n Δb_0, P''(0) = n(n-1) Δ^2 b_0, so κ(0) = (n-1)/n (Δb_0 × Δb_1)/|Δb_0|^3; likewise at 1
    rng = np.random.default_rng(seed)
    n = 2 + seed
    b = rng.normal(size=(n + 1, 2))
    d0, d1 = b[1] - b[0], b[2] - b[1]
    e1, e0 = b[-1] - b[-2], b[-2] - b[-3]
    expected = [(n - 1) / n * cross(d0, d1) / np.linalg.norm(d0) ** 3, (n - 1) / n * cross(e0, e1) / np.linalg.norm(e1) ** 3]
    np.testing.assert_allclose(curves.curvature(b, [0.0, 1.0]), expected, rtol=1e-12)


def test_curvature_sign_scale_and_dimension():
    rng = np.random.default_rng(7)
    b = rng.normal(size=(5, 2))
    t = np.linspace(-0.3, 1.3, 33)
    kappa = curves.curvature(b, t)
    np.testing.assert_allclose(curves.curvature(curves.reverse(b), 1 - t), -kappa, rtol=1e-12)  # reversed: sign flips
    np.testing.assert_allclose(curves.curvature(3 * b, t), kappa / 3, rtol=1e-12)
    # in R^3 and R^4 the unsigned curvature of the same (embedded, rotated) curve is |κ|
    q, _ = np.linalg.qr(rng.normal(size=(3, 3)))
    space = np.column_stack([b, np.zeros(5)]) @ q.T
    np.testing.assert_allclose(curves.curvature(space, t), np.abs(kappa), rtol=1e-10)
    np.testing.assert_allclose(curves.curvature(np.column_stack([space, np.ones(5)]), t), np.abs(kappa), rtol=1e-7)


def test_curvature_of_lines_and_at_a_cusp():
    assert curves.curvature([[0, 0], [1, 1], [3, 3]], [0.0, 0.4, 1.0]).tolist() == [0.0, 0.0, 0.0]
    kappa = curves.curvature(quarter(2.0), [0.25, 0.5])  # λ = 2: P'(1/2) = 0, a cusp
    assert np.isfinite(kappa[0]) and np.isnan(kappa[1])
    assert np.isnan(curves.curvature([[1.0, 2.0]], 0.5))  # a point has no tangent


def test_torsion_and_curvature_of_the_twisted_cubic():
    # (t, t^2, t^3): control points (0,0,0), (1/3,0,0), (2/3,1/3,0), (1,1,1) (exactly, by the
    # Bernstein forms of t, t^2, t^3); τ = 3/(1 + 9t^2 + 9t^4), κ = |(6t^2, -6t, 2)|/|(1, 2t, 3t^2)|^3
    b = fracs([[0, 0, 0], [F(1, 3), 0, 0], [F(2, 3), F(1, 3), 0], [1, 1, 1]])
    for t in (F(-1, 2), F(1, 3), F(2)):
        assert exact_value(b.tolist(), t) == [t, t**2, t**3]
    t = np.linspace(-1, 2, 31)
    np.testing.assert_allclose(curves.torsion(b, t), 3 / (1 + 9 * t**2 + 9 * t**4), rtol=1e-12)
    kappa = np.sqrt(36 * t**4 + 36 * t**2 + 4) / (1 + 4 * t**2 + 9 * t**4) ** 1.5
    np.testing.assert_allclose(curves.curvature(b, t), kappa, rtol=1e-12)


def test_torsion_of_planar_curves_vanishes_and_flips_in_a_mirror():
    rng = np.random.default_rng(3)
    q, _ = np.linalg.qr(rng.normal(size=(3, 3)))
    planar_in_space = np.column_stack([rng.normal(size=(6, 2)), np.zeros(6)]) @ q.T + rng.normal(size=3)
    t = np.linspace(0, 1, 21)
    assert np.max(np.abs(curves.torsion(planar_in_space, t))) < 1e-10
    b = rng.normal(size=(5, 3))
    tau = curves.torsion(b, t)
    np.testing.assert_allclose(curves.torsion(b * [1, 1, -1], t), -tau, rtol=1e-12)  # mirror
    np.testing.assert_allclose(curves.torsion(b @ q.T + 1.0, t), tau, rtol=1e-8)  # rigid motion (q may mirror)
    assert np.isnan(curves.torsion([[0, 0, 0], [1, 1, 1], [2, 2, 2]], 0.5))  # a line: no osculating plane


# ---------------------------------------------------------------------------------------------
# Reversal, subdivision, restriction, repeated subdivision, elevation
# ---------------------------------------------------------------------------------------------


def test_reverse_keeps_exact_points():
    b = fracs([[0, 1], [F(1, 3), 2], [5, 7]])
    assert curves.reverse(b).tolist() == b[::-1].tolist()
    assert curves.reverse(b).dtype == object


def test_subdivide_at_the_ends():
    b = fracs([[0, 0], [1, 3], [4, 3], [5, 0]])
    left, right = curves.subdivide(b, 0)
    assert left.tolist() == [b[0].tolist()] * 4 and right.tolist() == b.tolist()
    left, right = curves.subdivide(b, 1)
    assert left.tolist() == b.tolist() and right.tolist() == [b[-1].tolist()] * 4
    # floats at a rational t0: floats (the points are not exact)
    left, _ = curves.subdivide(b.astype(float), F(1, 2))
    assert left.dtype == float and left.tolist() == [[0.0, 0.0], [0.5, 1.5], [1.5, 2.25], [2.5, 2.25]]


def test_restrict_special_intervals():
    b = fracs([[0, 0], [1, 3], [4, 3], [5, 0]])
    assert curves.restrict(b, 0, 1).tolist() == b.tolist()
    assert curves.restrict(b, 1, 0).tolist() == b[::-1].tolist()
    for lo, hi in [(-1, 0), (1, 2), (-2, -1), (F(1, 3), F(1, 2)), (0, F(1, 7))]:
        piece = curves.restrict(b, lo, hi)
        for s in (F(0), F(1, 5), F(1)):
            assert exact_value(piece.tolist(), s) == exact_value(b.tolist(), lo + s * (hi - lo))
    assert curves.restrict(b.astype(float), 0.0, 1.0).tolist() == b.astype(float).tolist()


def test_restrict_is_stable_for_pieces_of_the_unit_interval():
    # the reversed piece on [0.99, 0.01] by subdivisions at 0.99 and 0.01/0.99, not at 0.01 and
    # 99 (an extrapolation that would magnify rounding errors by about 200^n)
    rng = np.random.default_rng(11)
    b = rng.uniform(-1, 1, size=(8, 2))
    piece = curves.restrict(b, 0.99, 0.01)
    s = np.linspace(0, 1, 11)
    exact = np.array([[float(x) for x in exact_value(b.tolist(), F(0.99) + F(x) * (F(0.01) - F(0.99)))] for x in s])
    assert np.max(np.abs(curves.evaluate(piece, s) - exact)) < 1e-14


def test_subdivide_repeatedly_gives_the_pieces_in_order():
    b = fracs([[0, 0], [1, 3], [4, 3], [5, 0]])
    assert curves.subdivide_repeatedly(b, 0).tolist() == [b.tolist()]
    pieces = curves.subdivide_repeatedly(b, 3)
    assert pieces.shape == (8, 4, 2) and pieces.dtype == object
    for k in range(8):
        assert pieces[k].tolist() == curves.restrict(b, F(k, 8), F(k + 1, 8)).tolist()
    floats = curves.subdivide_repeatedly(b.astype(float), 3)
    np.testing.assert_array_equal(floats, pieces.astype(float))  # dyadic: exact in floats too


def test_elevate_zero_times_and_exactness():
    b = fracs([[0, 0], [3, 3], [6, 0]])
    assert curves.elevate(b, 0).tolist() == b.tolist()
    assert curves.elevate(b).tolist() == [[0, 0], [2, 2], [4, 2], [6, 0]]


# ---------------------------------------------------------------------------------------------
# Convex hull and the hull test
# ---------------------------------------------------------------------------------------------


def _in_closed_triangle(p, a, b, c):
    area = cross(np.subtract(b, a), np.subtract(c, a))
    if area == 0:  # degenerate: on one of the segments
        return any(_on_segment(p, u, v) for u, v in ((a, b), (b, c), (a, c)))
    signs = [cross(np.subtract(v, u), np.subtract(p, u)) for u, v in ((a, b), (b, c), (c, a))]
    return all(s >= 0 for s in signs) or all(s <= 0 for s in signs)


def _on_segment(p, u, v):
    if cross(np.subtract(v, u), np.subtract(p, u)) != 0:
        return False
    return min(u[0], v[0]) <= p[0] <= max(u[0], v[0]) and min(u[1], v[1]) <= p[1] <= max(u[1], v[1])


def brute_force_vertices(points):
    """Extreme points: those not in a closed triangle (or segment) of the other points."""
    pts = sorted({tuple(p) for p in points})
    out = set()
    for i, p in enumerate(pts):
        others = pts[:i] + pts[i + 1 :]
        inside = any(
            _in_closed_triangle(p, a, b, c)
            for j, a in enumerate(others)
            for k, b in enumerate(others[j:], j)
            for c in others[k:]
        )
        if not inside:
            out.add(p)
    return out


@SETTINGS
@given(st.lists(st.tuples(st.integers(-4, 4), st.integers(-4, 4)), min_size=1, max_size=9))
def test_convex_hull_against_brute_force(points):
    # integer points: duplicates and collinear points are common
    hull = curves.convex_hull(points)
    assert {tuple(p) for p in hull.tolist()} == brute_force_vertices(points)
    assert len({tuple(p) for p in hull.tolist()}) == len(hull)
    if len(hull) >= 3:  # counter-clockwise: strictly left turns all round
        k = len(hull)
        assert all(cross(hull[(i + 1) % k] - hull[i], hull[(i + 2) % k] - hull[(i + 1) % k]) > 0 for i in range(k))
    assert tuple(hull[0]) == min(tuple(p) for p in hull.tolist())


def test_convex_hull_degenerate_and_exact():
    assert curves.convex_hull([[1, 2]]).tolist() == [[1.0, 2.0]]
    assert curves.convex_hull([[1, 2], [1, 2]]).tolist() == [[1.0, 2.0]]
    assert curves.convex_hull([[0, 0], [2, 2], [1, 1], [3, 3]]).tolist() == [[0.0, 0.0], [3.0, 3.0]]
    hull = curves.convex_hull(fracs([[0, 0], [1, 0], [F(1, 3), F(1, 3)], [0, 1]]))
    assert hull.dtype == object and hull.tolist() == [[0, 0], [1, 0], [0, 1]]


def test_hulls_may_intersect_special_cases():
    tri = [[0, 0], [2, 0], [0, 2]]
    assert curves.hulls_may_intersect(tri, [[2, 0], [3, 1], [4, 0]])  # touching at a vertex
    assert curves.hulls_may_intersect(tri, [[1, 1], [3, 3]])  # touching an edge at a point
    assert not curves.hulls_may_intersect(tri, [[1.001, 1.001], [3, 3]])
    assert curves.hulls_may_intersect(tri, [[0.5, 0.5]])  # a point inside
    assert not curves.hulls_may_intersect([[0, 0]], [[0, 1e-9]])  # two points
    assert curves.hulls_may_intersect([[0, 0]], [[0, 0]])
    assert curves.hulls_may_intersect([[0, 0], [2, 0]], [[1, 0], [3, 0]])  # collinear, overlapping
    assert not curves.hulls_may_intersect([[0, 0], [1, 0]], [[2, 0], [3, 0]])  # collinear, apart
    assert not curves.hulls_may_intersect([[0, 0], [1, 0]], [[2, -1], [2, 1]])
    # exactly touching in Fractions (a point 1/3 along an edge) is not separated
    assert curves.hulls_may_intersect(fracs(tri), fracs([[F(2, 3), F(4, 3)], [2, 2]]))
    assert not curves.hulls_may_intersect(fracs(tri), fracs([[F(2, 3), F(4, 3) + F(1, 10**12)], [2, 2]]))
    # rounding: the same touching configuration in floats, rotated, is still not rejected
    c, s = math.cos(0.3), math.sin(0.3)
    rot = np.array([[c, -s], [s, c]])
    assert curves.hulls_may_intersect(np.array(tri, float) @ rot.T, np.array([[2 / 3, 4 / 3], [2, 2]]) @ rot.T)


def test_bezier_basis_shapes():
    assert curves.bezier_basis(0, 0.3).tolist() == [1.0]
    assert curves.bezier_basis(3, 0.0).tolist() == [1.0, 0.0, 0.0, 0.0]
    assert curves.bezier_basis(3, np.zeros((2, 4))).shape == (2, 4, 4)


def test_edge_vectors_keep_exact_points():
    b = fracs([[1, 2], [F(3, 2), 0], [4, 4]])
    a = curves.to_edge_vectors(b)
    assert a.dtype == object and a.tolist() == [[1, 2], [F(1, 2), -2], [F(5, 2), 4]]
    assert curves.from_edge_vectors(a).tolist() == b.tolist()


# ---------------------------------------------------------------------------------------------
# Planar cubics: the quarter-circle family (Chang C4.3)
# ---------------------------------------------------------------------------------------------


@pytest.mark.parametrize("lam", [F(1, 2), F(1), F(4, 3), F(3, 2), F(2), F(3), F(7, 2)])
def test_quarter_circle_inflection_equation(lam):
    # Chang C4.3: P' x P'' = 0 is t^2 - t + (λ - 1)/(3λ - 2) = 0, times -λ(3λ - 2)
    A, B, C = planar.inflection_quadratic(quarter(lam))
    k = -lam * (3 * lam - 2)
    assert (A, B, C) == (k, -k, k * (lam - 1) / (3 * lam - 2))
    # and 18 (A t^2 + B t + C) is P'(t) x P''(t), exactly
    for t in (F(0), F(1, 3), F(2)):
        v, a = exact_curve_derivative(quarter(lam).tolist(), t, 1), exact_curve_derivative(quarter(lam).tolist(), t, 2)
        assert v[0] * a[1] - v[1] * a[0] == 18 * (A * t * t + B * t + C)


def test_quarter_circle_inflections_iff_lambda_between_1_and_2():
    # Chang C4.3: two inflections in (0, 1) iff 1 < λ < 2; at λ = 4/3 they are (1 ∓ 1/√3)/2
    for lam in np.linspace(0.7, 3.5, 57):
        inside = [t for t in planar.inflections(quarter(F(lam))) if 0 < t < 1]
        assert len(inside) == (2 if 1 < lam < 2 else 0), lam
    np.testing.assert_allclose(planar.inflections(quarter(F(4, 3))), [(1 - 1 / math.sqrt(3)) / 2, (1 + 1 / math.sqrt(3)) / 2], rtol=1e-15)
    assert planar.inflections(quarter(F(1))).tolist() == [0.0, 1.0]  # λ = 1: zero curvature at the ends only


def test_quarter_circle_cusp_and_loop():
    # Chang C4.3: λ = 2 is a cusp at t = 1/2 (no inflection, no loop); λ > 2 a loop with
    # s + t = 1, s, t = (1 ∓ sqrt((3λ - 6)/(3λ - 2)))/2 (by the method of self_intersection)
    for cubic in (quarter(F(2)), quarter(2.0)):
        assert planar.cusps(cubic).tolist() == [0.5]
        assert planar.inflections(cubic).tolist() == []
        assert planar.self_intersection(cubic) is None
    for lam in (2.2, 3.0, 5.0, F(9, 4)):
        s, t = planar.self_intersection(quarter(lam))
        r = math.sqrt((3 * float(lam) - 6) / (3 * float(lam) - 2))
        assert s == pytest.approx((1 - r) / 2, abs=1e-14) and t == pytest.approx((1 + r) / 2, abs=1e-14)
        np.testing.assert_allclose(curves.evaluate(quarter(float(lam)), s), curves.evaluate(quarter(float(lam)), t), atol=1e-14)
        assert planar.cusps(quarter(lam)).tolist() == []
    for lam in (0.5, 1.0, 1.5, 1.99):
        assert planar.self_intersection(quarter(lam)) is None and planar.cusps(quarter(lam)).tolist() == []


# ---------------------------------------------------------------------------------------------
# Planar cubics: random cases against independent computations
# ---------------------------------------------------------------------------------------------


def _curvature_numerator(b, t):
    v, a = curves.evaluate(curves.derivative(b, 1), t), curves.evaluate(curves.derivative(b, 2), t)
    return cross(v, a)


def _roots_by_bisection(g, lo, hi, m=4001):
    """Sign changes of g on a grid, refined by bisection (independent of the closed form)."""
    t = np.linspace(lo, hi, m)
    y = g(t)
    roots = []
    for i in np.nonzero(np.sign(y[:-1]) * np.sign(y[1:]) < 0)[0]:
        a, b = t[i], t[i + 1]
        for _ in range(60):
            mid = (a + b) / 2
            if np.sign(g(np.array([mid]))[0]) == np.sign(g(np.array([a]))[0]):
                a = mid
            else:
                b = mid
        roots.append((a + b) / 2)
    return roots


@pytest.mark.parametrize("seed", range(12))
def test_inflections_against_numerical_roots(seed):
    rng = np.random.default_rng(seed)
    b = rng.normal(size=(4, 2))
    numerical = _roots_by_bisection(lambda t: _curvature_numerator(b, t), -3.0, 4.0)
    formula = planar.inflections(b, all_real=True)
    formula = formula[(formula > -3) & (formula < 4)]
    np.testing.assert_allclose(formula, numerical, atol=1e-9)
    inside = planar.inflections(b)
    assert inside.tolist() == [t for t in formula.tolist() if 0 <= t <= 1]


@pytest.mark.parametrize("seed", range(12))
def test_curvature_sign_changes_of_cubics_are_their_inflections(seed):
    b = np.random.default_rng(seed).normal(size=(4, 2))
    np.testing.assert_allclose(planar.curvature_sign_changes(b), planar.inflections(b), atol=1e-9)


@pytest.mark.parametrize("seed", range(8))
def test_curvature_sign_changes_of_quintics_against_bisection(seed):
    b = np.random.default_rng(100 + seed).normal(size=(6, 2))
    numerical = _roots_by_bisection(lambda t: _curvature_numerator(b, t), 0.0, 1.0)
    np.testing.assert_allclose(planar.curvature_sign_changes(b), numerical, atol=1e-7)


def test_curvature_sign_changes_of_segments_and_lines_are_none():
    assert planar.curvature_sign_changes([[0, 0], [1, 1]]).size == 0
    assert planar.curvature_sign_changes([[0, 0], [1, 1], [3, 3], [4, 4]]).size == 0


@SETTINGS
@given(
    st.fractions(min_value=-1, max_value=2, max_denominator=12),
    st.lists(st.fractions(min_value=-4, max_value=4, max_denominator=6), min_size=6, max_size=6),
)
def test_cusps_of_constructed_cubics(t0, data):
    # P'(t) = (t - t0)(p + q t): P = P0 + p (t^2/2 - t0 t) + q (t^3/3 - t0 t^2/2) has a cusp at t0
    p0, p, q = data[0:2], data[2:4], data[4:6]
    if q[0] * p[1] - q[1] * p[0] == 0:
        return  # p, q parallel: the curve lies on a line (tested below)
    power = [[p0[k], -t0 * p[k], p[k] / 2 - t0 * q[k] / 2, q[k] / 3] for k in range(2)]
    b = np.array(list(zip(bernstein_from_power(power[0], 3), bernstein_from_power(power[1], 3))), dtype=object)
    for t in (F(0), F(1, 2), t0):  # the construction, checked on the exact derivative
        assert exact_curve_derivative(b.tolist(), t) == [(t - t0) * (p[k] + q[k] * t) for k in range(2)]
        assert exact_value(b.tolist(), t) == [poly_eval(power[k], t) for k in range(2)]
    assert planar.cusps(b, all_real=True).tolist() == [float(t0)]
    assert planar.cusps(b).tolist() == ([float(t0)] if 0 <= t0 <= 1 else [])
    assert planar.cusps(b.astype(float), all_real=True) == pytest.approx([float(t0)], abs=1e-12)
    # a cusp is a double root of the inflection quadratic, not an inflection
    assert all(abs(t - float(t0)) > 1e-6 for t in planar.inflections(b, all_real=True))


def test_cusps_of_curves_on_a_line_and_of_regular_cubics():
    # on a line the curve turns back where P' = 0: x(t) = 6t - 15t^2 + 10t^3 ... (from the points)
    b = np.array([[0.0, 0.0], [2.0, 1.0], [-1.0, -0.5], [1.0, 0.5]])
    turns = planar.cusps(b)
    assert len(turns) == 2
    assert np.allclose(curves.evaluate(curves.hodograph(b), turns), 0, atol=1e-12)
    assert planar.cusps([[0, 0], [1, 1], [2, 2], [3, 3]]).tolist() == []  # monotone on the line
    assert planar.cusps([[1, 1], [1, 1], [1, 1], [1, 1]]).tolist() == []  # a point
    rng = np.random.default_rng(0)
    for _ in range(20):  # generic cubics have no cusp
        assert planar.cusps(rng.normal(size=(4, 2)), all_real=True).tolist() == []


def _polyline_crossings(b, m=300):
    """Parameter pairs where the polyline through m+1 samples crosses itself (brute force)."""
    t = np.linspace(0, 1, m + 1)
    p = curves.evaluate(b, t)
    a0, a1 = p[:-1], p[1:]
    d = a1 - a0
    i, j = np.triu_indices(m, k=2)  # pairs of non-adjacent segments
    r, s = d[i], d[j]
    denom = cross(r, s)
    ok = denom != 0
    i, j, r, s, denom = i[ok], j[ok], r[ok], s[ok], denom[ok]
    w = a0[j] - a0[i]
    u, v = cross(w, s) / denom, cross(w, r) / denom
    hit = (u >= 0) & (u <= 1) & (v >= 0) & (v <= 1)
    return [((i[k] + u[k]) / m, (j[k] + v[k]) / m) for k in np.nonzero(hit)[0]]


def test_self_intersection_against_brute_force():
    rng = np.random.default_rng(2024)
    loops = plain = 0
    for _ in range(150):
        b = rng.normal(size=(4, 2))
        found = planar.self_intersection(b)
        crossings = _polyline_crossings(b)
        if found is None:
            every = planar.self_intersection(b, all_real=True)
            if every is not None and (min(abs(every[0]), abs(every[1] - 1)) < 0.02):
                continue  # the double point is at an end of [0, 1]: too close to call by sampling
            assert crossings == []
            plain += 1
        else:
            s, t = found
            assert 0 <= s < t <= 1
            np.testing.assert_allclose(curves.evaluate(b, s), curves.evaluate(b, t), atol=1e-9)
            if min(s, 1 - t) < 0.02 or t - s < 0.02:
                continue
            assert len(crossings) == 1
            assert abs(crossings[0][0] - s) < 0.01 and abs(crossings[0][1] - t) < 0.01
            loops += 1
    assert loops >= 5 and plain >= 50


def test_self_intersection_exact_input_and_all_real():
    b = fracs([[0, 0], [4, 4], [-2, 4], [2, 0]])  # u = s + t = 1, w = 9/10: s, t = (1 ∓ sqrt(0.6))/2
    s, t = planar.self_intersection(b)
    r = math.sqrt(0.6)
    assert (s, t) == pytest.approx(((1 - r) / 2, (1 + r) / 2), abs=1e-15)
    # the same double point outside [0, 1]: the piece on [0.5, 2] has it at s' < 0
    piece = curves.restrict(b, F(1, 2), 2)
    assert planar.self_intersection(piece) is None
    s2, t2 = planar.self_intersection(piece, all_real=True)
    assert (0.5 + 1.5 * s2, 0.5 + 1.5 * t2) == pytest.approx((s, t), abs=1e-14)
    # quadratics (elevated) and lines have no double point
    assert planar.self_intersection([[0, 0], [1, 2], [2, 0]]) is None
    assert planar.self_intersection([[0, 0], [2, 0], [-1, 0], [1, 0]]) is None


# ---------------------------------------------------------------------------------------------
# Convexity of polygons and curves
# ---------------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "points, expected",
    [
        ([[1, 1]], True),  # a point
        ([[0, 0], [1, 1]], True),  # a segment
        ([[0, 0], [1, 0], [2, 0], [5, 0]], True),  # collinear, monotone
        ([[0, 0], [2, 0], [1, 0], [3, 0]], False),  # collinear, folds back at b_1
        ([[0, 0], [1, 1], [0, 0]], False),  # there and back
        ([[0, 0], [1, 0], [1, 0], [1, 1], [0, 1]], True),  # a repeated point
        ([[0, 0], [1, 0], [1, 1], [0, 1], [0, 0]], True),  # closed: b_n = b_0
        ([[0, 0], [0, 1], [1, 1], [1, 0]], True),  # clockwise
        ([[0, 0], [2, 0], [1, 1], [2, 2], [0, 2]], False),  # a dent
        ([[1, 0], [-0.809, -0.588], [0.309, 0.951], [0.309, -0.951], [-0.809, 0.588]], False),  # pentagram
        ([[1, 0], [0, 1], [-1, 0], [0, -1], [1, 0], [0, 1], [-1, 0], [0, -1]], False),  # around twice
        ([[0, 0], [2, 0], [2, 1], [1, 0.5]], True),  # a triangle with an extra vertex b_3 on its edge
    ],
)
def test_polygon_is_convex_cases(points, expected):
    assert planar.polygon_is_convex(points) is expected
    assert planar.polygon_is_convex(fracs(points)) is expected  # exact arithmetic agrees


def test_polygon_convexity_tolerance_for_nearly_collinear_points():
    b = np.array([[0.1, 0.1], [0.2, 0.2], [0.3, 0.3], [0.7, 0.7]])  # collinear up to rounding
    assert planar.polygon_is_convex(b)
    assert not planar.polygon_is_convex([[0, 0], [1, 1e-6], [2, -1e-6], [3, 0]])


@pytest.mark.parametrize(
    "points, expected",
    [
        (quarter(4 * (math.sqrt(2) - 1) / 3), True),
        (quarter(1.0), True),  # a double control point
        (quarter(0.0), True),  # λ = 0: the chord, a segment
        (quarter(4 / 3), False),  # two inflections
        (quarter(2.0), False),  # a cusp
        (quarter(3.0), False),  # a loop
        ([[0, 0], [0, 0], [1, 1], [2, 0]], True),  # b_0 = b_1: P'(0) = 0
        ([[0, 0], [2, -1], [3, 2], [-1, 2], [0, 0]], True),  # a closed convex curve
        ([[0, 0], [2, 0], [-1, 0], [1, 0]], False),  # on a line, running back
        ([[0, 0], [1, 0], [2, 0], [5, 0]], True),  # on a line, monotone
    ],
)
def test_curve_is_convex_cases(points, expected):
    assert planar.curve_is_convex(points) is expected


def _off_hull_boundary(samples):
    """Largest distance of a sample from the boundary of the samples' convex hull: 0 for a
    convex arc (every point of a piece of a convex region's boundary is on its hull's boundary)."""
    h = curves.convex_hull(samples)
    p, e = h[None, :, :], (np.roll(h, -1, axis=0) - h)[None, :, :]  # edges of the hull
    x = samples[:, None, :]
    u = np.clip(np.sum((x - p) * e, axis=-1) / np.sum(e * e, axis=-1), 0, 1)
    dist = np.linalg.norm(x - (p + u[..., None] * e), axis=-1).min(axis=1)
    return float(dist.max())


def test_curve_convexity_needs_more_than_one_signed_curvature():
    # the arc of the loop cubic λ = 3 on [0, 0.8] turns 1.38π < 2π with curvature of one sign
    # and does not cross itself, but it spirals: P(0) lies inside the hull of the rest
    arc = curves.restrict(quarter(3.0), 0, 0.8)
    t = np.linspace(0, 1, 1001)
    kappa = curves.curvature(arc, t)
    v = curves.evaluate(curves.hodograph(arc), t)
    turning = np.unwrap(np.arctan2(v[:, 1], v[:, 0]))
    assert np.all(kappa < 0) and abs(turning[-1] - turning[0]) < 2 * math.pi
    assert planar.self_intersection(arc) is None
    assert _off_hull_boundary(curves.evaluate(arc, t)) > 0.1
    assert not planar.curve_is_convex(arc)
    shorter = curves.restrict(quarter(3.0), 0.2, 0.8)  # turns 1.25π and is convex
    assert _off_hull_boundary(curves.evaluate(shorter, t)) < 1e-9
    assert planar.curve_is_convex(shorter)


def test_curve_is_convex_against_the_hull_boundary():
    rng = np.random.default_rng(77)
    answers = []
    for _ in range(120):
        b = rng.normal(size=(rng.integers(3, 6), 2))
        off = _off_hull_boundary(curves.evaluate(b, np.linspace(0, 1, 301)))
        if 1e-9 < off < 1e-3:
            continue  # too close to call by sampling
        answers.append(planar.curve_is_convex(b))
        assert answers[-1] == (off <= 1e-9)
    assert 10 <= sum(answers) <= len(answers) - 10


def test_curve_is_convex_resolves_a_sharp_turn():
    # a convex polygon with a very sharp corner: the tangent turns by almost π in a tiny
    # parameter interval; refinement resolves it (no false cusp)
    b = np.array([[0.0, 0.0], [1.0, 0.0], [1.0, 1e-4], [0.0, 2e-4]])
    assert planar.polygon_is_convex(b) and planar.curve_is_convex(b, samples=4)


# ---------------------------------------------------------------------------------------------
# Bad input: a clear error naming the argument
# ---------------------------------------------------------------------------------------------

POINT_FUNCTIONS = {
    "evaluate": lambda b: curves.evaluate(b, 0.5),
    "de_casteljau": lambda b: curves.de_casteljau(b, 0.5),
    "hodograph": curves.hodograph,
    "derivative": lambda b: curves.derivative(b, 2),
    "curvature": lambda b: curves.curvature(b, 0.5),
    "reverse": curves.reverse,
    "subdivide": lambda b: curves.subdivide(b, 0.5),
    "restrict": lambda b: curves.restrict(b, 0.2, 0.4),
    "subdivide_repeatedly": lambda b: curves.subdivide_repeatedly(b, 2),
    "elevate": curves.elevate,
    "to_edge_vectors": curves.to_edge_vectors,
}
PLANAR_FUNCTIONS = {
    "convex_hull": curves.convex_hull,
    "hulls_may_intersect p": lambda b: curves.hulls_may_intersect(b, [[0, 0], [1, 1]]),
    "polygon_is_convex": planar.polygon_is_convex,
    "curve_is_convex": planar.curve_is_convex,
    "inflection_quadratic": planar.inflection_quadratic,
    "inflections": planar.inflections,
    "cusps": planar.cusps,
    "self_intersection": planar.self_intersection,
}
ALL_FUNCTIONS = {**POINT_FUNCTIONS, **PLANAR_FUNCTIONS, "torsion": lambda b: curves.torsion(b, 0.5)}


def _name(func):
    return "p" if func == "hulls_may_intersect p" else "points"


@pytest.mark.parametrize("func", sorted(ALL_FUNCTIONS))
@pytest.mark.parametrize(
    "value, message",
    [
        ([1.0, 2.0, 3.0], r"must be control points of shape \(n\+1, d\).*got an array of shape \(3,\).*\(n\+1, 1\)"),
        (np.zeros((2, 2, 2)), r"must be control points of shape \(n\+1, d\).*got an array of shape \(2, 2, 2\)"),
        (np.zeros((0, 2)), r"must hold at least one control point"),
        (np.zeros((3, 0)), r"must have at least one coordinate; got shape \(3, 0\)"),
        ([[0.0, 1.0], [NAN, 2.0]], r"must be finite \(it contains NaN or infinity\)"),
        ([[0.0, INF], [1.0, 2.0]], r"must be finite"),
        ([[0.0, 1.0], [2.0]], r"must be an array of numbers"),
    ],
)
def test_bad_control_points(func, value, message):
    with pytest.raises(ValueError, match=_name(func) + " " + message):
        ALL_FUNCTIONS[func](value)


@pytest.mark.parametrize("func", sorted(ALL_FUNCTIONS))
def test_non_numbers_as_control_points(func):
    with pytest.raises(TypeError, match=_name(func) + r" must contain real numbers"):
        ALL_FUNCTIONS[func]([["a", "b"], ["c", "d"]])
    with pytest.raises(TypeError, match=_name(func) + r" must contain real numbers, got complex"):
        ALL_FUNCTIONS[func](np.array([[F(1), 2j]], dtype=object))


@pytest.mark.parametrize("func", sorted(PLANAR_FUNCTIONS))
def test_planar_functions_reject_space_curves(func):
    with pytest.raises(ValueError, match=_name(func) + r" must be points in the plane, shape \(n\+1, 2\) for .*got shape \(4, 3\)"):
        PLANAR_FUNCTIONS[func](np.zeros((4, 3)))


def test_dimension_errors():
    with pytest.raises(ValueError, match=r"points must be points in R\^3, shape \(n\+1, 3\) for torsion; got shape \(4, 2\)"):
        curves.torsion(np.zeros((4, 2)), 0.5)
    with pytest.raises(ValueError, match=r"points must be in R\^d with d >= 2 for curvature; got shape \(3, 1\)"):
        curves.curvature(np.zeros((3, 1)), 0.5)
    with pytest.raises(ValueError, match=r"q must be points in the plane, shape \(n\+1, 2\).*got shape \(2, 3\)"):
        curves.hulls_may_intersect([[0, 0], [1, 1]], np.zeros((2, 3)))
    with pytest.raises(ValueError, match=r"q must be finite"):
        curves.hulls_may_intersect([[0, 0], [1, 1]], [[0, NAN]])


@pytest.mark.parametrize("func", ["inflection_quadratic", "inflections", "cusps", "self_intersection"])
def test_cubic_functions_reject_higher_degrees(func):
    with pytest.raises(ValueError, match=r"points must be those of a planar cubic \(degree at most 3\).*got degree 4"):
        PLANAR_FUNCTIONS[func](np.zeros((5, 2)))


def test_scalar_parameter_errors():
    b = [[0, 0], [1, 1], [2, 0]]
    with pytest.raises(ValueError, match=r"t0 must be a single real number; got an array of shape \(2,\)"):
        curves.subdivide(b, np.array([0.2, 0.4]))
    with pytest.raises(TypeError, match=r"t0 must be a single real number, got a list"):
        curves.subdivide(b, [0.5])
    with pytest.raises(ValueError, match=r"t0 must be finite, got nan"):
        curves.subdivide(b, NAN)
    with pytest.raises(TypeError, match=r"t0 must be a real number, got '0.5'"):
        curves.subdivide(b, "0.5")
    with pytest.raises(TypeError, match=r"t0 must be a real number, got True"):
        curves.subdivide(b, True)
    with pytest.raises(ValueError, match=r"b must be finite, got inf"):
        curves.restrict(b, 0.0, INF)
    with pytest.raises(TypeError, match=r"a must be a real number, got None"):
        curves.restrict(b, None, 1.0)
    assert curves.subdivide(b, np.float64(0.5))[0].tolist() == curves.subdivide(b, np.array(0.5))[0].tolist()


def test_restrict_needs_two_different_ends():
    with pytest.raises(ValueError, match=r"a and b must differ .* got a = b = 0.5"):
        curves.restrict([[0, 0], [1, 1]], 0.5, 0.5)
    with pytest.raises(ValueError, match=r"a and b must differ"):
        curves.restrict(fracs([[0, 0], [1, 1]]), F(1, 2), F(2, 4))


def test_integer_argument_errors():
    b = [[0, 0], [1, 1], [2, 0]]
    with pytest.raises(ValueError, match=r"depth must be a non-negative integer, got -1"):
        curves.subdivide_repeatedly(b, -1)
    with pytest.raises(TypeError, match=r"depth must be a non-negative integer, got 1.5"):
        curves.subdivide_repeatedly(b, 1.5)
    with pytest.raises(ValueError, match=r"depth must be at most 20 \(1048576 pieces\); got 21"):
        curves.subdivide_repeatedly(b, 21)
    with pytest.raises(ValueError, match=r"order must be a non-negative integer, got -2"):
        curves.derivative(b, -2)
    with pytest.raises(ValueError, match=r"times must be a non-negative integer, got -1"):
        curves.elevate(b, -1)
    with pytest.raises(ValueError, match=r"n must be a non-negative integer, got -1"):
        curves.bezier_basis(-1, 0.5)
    with pytest.raises(ValueError, match=r"samples must be at least 2, got 1"):
        planar.curve_is_convex(b, samples=1)
    with pytest.raises(ValueError, match=r"rtol must be >= 0 \(a tolerance\), got -1.0"):
        planar.polygon_is_convex(b, rtol=-1)


def test_parameter_array_errors():
    with pytest.raises(ValueError, match=r"t must be finite"):
        curves.evaluate([[0, 0], [1, 1]], [0.5, NAN])
    with pytest.raises(ValueError, match=r"t must be finite"):
        curves.curvature([[0, 0], [1, 1], [2, 0]], INF)
    with pytest.raises(TypeError, match=r"t must contain real numbers"):
        curves.bezier_basis(3, "x")
