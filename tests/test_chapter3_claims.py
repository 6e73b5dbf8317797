"""Every claim of Chang's Chapter 3 (C3.1–C3.4, C3.T3.1–C3.T3.3) and of Štampar's Sections
2.3–2.8 (S2.3–S2.8), checked by computing it.

Each test carries the content ID (see ``CONTENT.md``) in its name and in a comment, so that
``grep -r C3.T3.2 tests`` finds it. Where the source is exact the check is exact, in
:class:`fractions.Fraction` arithmetic: the expected values come from the definition
``P(t) = sum_i C(n, i) t^i (1 - t)^(n - i) b_i`` (``exact.exact_value``) or from a power-basis
expansion (``exact.exact_curve_derivative``), never from the code under test. The smooth
joins of C3.5 and the splines of S4 are tested elsewhere.
"""

from __future__ import annotations

import math
from fractions import Fraction

import numpy as np
import pytest
from hypothesis import assume, given, settings
from hypothesis import strategies as st

from cagd import bernstein, curves, planar
from exact import (
    bezier_basis_formula_1,
    exact_basis,
    exact_curve_derivative,
    exact_value,
    hull_excess,
    poly_eval,
    trimmed,
)

F = Fraction
SETTINGS = settings(max_examples=40, deadline=None)
EPS = np.finfo(float).eps
GRID = [F(k, 16) for k in range(-8, 25)]  # rational parameters in [-1/2, 3/2]

small_fraction = st.fractions(min_value=-6, max_value=6, max_denominator=8)
any_real_fraction = st.fractions(min_value=-3, max_value=4, max_denominator=12)
coordinate = st.floats(min_value=-10, max_value=10, allow_nan=False, allow_infinity=False)


def fracs(rows) -> np.ndarray:
    """An object array of Fractions, shape (n+1, d)."""
    return np.array([[F(x) for x in row] for row in rows], dtype=object)


def rows(points) -> list[list[Fraction]]:
    return [[F(x) for x in row] for row in np.asarray(points, dtype=object).tolist()]


def exact_point(points, t) -> list[Fraction]:
    return exact_value(rows(points), F(t))


@st.composite
def exact_curves(draw, min_degree=0, max_degree=6, dims=(1, 2, 3)):
    n = draw(st.integers(min_degree, max_degree))
    d = draw(st.sampled_from(dims))
    return fracs(draw(st.lists(st.lists(small_fraction, min_size=d, max_size=d), min_size=n + 1, max_size=n + 1)))


@st.composite
def float_curves(draw, min_degree=1, max_degree=7, d=2):
    n = draw(st.integers(min_degree, max_degree))
    return np.array(draw(st.lists(st.lists(coordinate, min_size=d, max_size=d), min_size=n + 1, max_size=n + 1)))


def random_planar(rng, n, scale=1.0):
    return rng.uniform(-scale, scale, size=(n + 1, 2))


# ---------------------------------------------------------------------------------------------
# C3.1 Bézier's original basis f_i^n and the edge vectors a_i (Forrest 1972)
# ---------------------------------------------------------------------------------------------


@pytest.mark.parametrize("n", range(0, 9))
def test_C3_1_formula_1_is_a_tail_sum_of_bernstein_polynomials(n):
    # C3.1: Chang's formula (1), f_i^n(t) = (-t)^i/(i-1)! d^(i-1)/dt^(i-1) [((1-t)^n - 1)/t],
    # equals B_i^n + ... + B_n^n (Forrest 1972): compared exactly as polynomials, at 33 points
    for i in range(n + 1):
        formula = bezier_basis_formula_1(n, i)
        assert len(trimmed(formula)) - 1 == (0 if i == 0 else n)  # f_i^n has degree n for i >= 1
        for t in GRID:
            tail = sum((exact_basis(n, j, t) for j in range(i, n + 1)), F(0))
            assert poly_eval(formula, t) == tail


@pytest.mark.parametrize("n", range(0, 9))
def test_C3_1_bezier_basis_values(n):
    # C3.1: cagd's f_i^n against formula (1); f_0 = 1, and f_i^n rises from 0 to 1 for i >= 1
    t = np.array([float(x) for x in GRID])
    f = curves.bezier_basis(n, t)
    assert f.shape == (len(t), n + 1)
    for i in range(n + 1):
        expected = np.array([float(poly_eval(bezier_basis_formula_1(n, i), x)) for x in GRID])
        np.testing.assert_allclose(f[:, i], expected, rtol=0, atol=64 * (n + 1) * EPS * 2.0**n)
    assert np.all(f[:, 0] == 1.0)
    ends = curves.bezier_basis(n, [0.0, 1.0])
    assert ends[0].tolist() == [1.0] + [0.0] * n and ends[1].tolist() == [1.0] * (n + 1)


@SETTINGS
@given(exact_curves(), st.fractions(min_value=-2, max_value=3, max_denominator=10))
def test_C3_1_bezier_form_equals_bernstein_form(b, t):
    # C3.1: sum_i f_i^n(t) a_i = sum_i B_i^n(t) b_i with a_0 = b_0, a_i = b_i - b_(i-1), exactly
    n = b.shape[0] - 1
    a = curves.to_edge_vectors(b)
    assert a[0].tolist() == b[0].tolist()
    for i in range(1, n + 1):
        assert (a[i] - (b[i] - b[i - 1])).tolist() == [0] * b.shape[1]
    f = [poly_eval(bezier_basis_formula_1(n, i), t) for i in range(n + 1)]
    bezier_form = [sum((f[i] * a[i][k] for i in range(n + 1)), F(0)) for k in range(b.shape[1])]
    assert bezier_form == exact_point(b, t)
    # b_i = a_0 + ... + a_i: the round trip is the identity, exactly
    assert curves.from_edge_vectors(a).tolist() == b.tolist()


def test_C3_1_bezier_form_in_floats():
    # C3.1: the same identity with cagd's bezier_basis, in floats
    rng = np.random.default_rng(31)
    b = rng.normal(size=(6, 3))
    t = np.linspace(-0.5, 1.5, 41)
    np.testing.assert_allclose(curves.bezier_basis(5, t) @ curves.to_edge_vectors(b), curves.evaluate(b, t), atol=1e-12)


# ---------------------------------------------------------------------------------------------
# C3.2 endpoint interpolation and end tangents
# ---------------------------------------------------------------------------------------------


@SETTINGS
@given(exact_curves(min_degree=1))
def test_C3_2_endpoints_and_end_tangents(b):
    # C3.2 (5), (7): P(0) = b_0, P(1) = b_n, P'(0) = n (b_1 - b_0) = n a_1, P'(1) = n (b_n - b_(n-1))
    n = b.shape[0] - 1
    assert exact_point(b, 0) == b[0].tolist() and exact_point(b, 1) == b[-1].tolist()
    assert exact_curve_derivative(rows(b), F(0)) == (n * (b[1] - b[0])).tolist()
    assert exact_curve_derivative(rows(b), F(1)) == (n * (b[-1] - b[-2])).tolist()
    a = curves.to_edge_vectors(b)
    assert (n * a[1]).tolist() == exact_curve_derivative(rows(b), F(0))
    # the hodograph's end points are the end tangents; float evaluation hits the ends exactly
    h = curves.hodograph(b)
    assert h[0].tolist() == (n * (b[1] - b[0])).tolist() and h[-1].tolist() == (n * (b[-1] - b[-2])).tolist()
    bf = b.astype(float)
    assert curves.evaluate(bf, 0.0).tolist() == bf[0].tolist()
    assert curves.evaluate(bf, 1.0).tolist() == bf[-1].tolist()


# ---------------------------------------------------------------------------------------------
# C3.3 convex hull property, intersection test; degree 1 is a segment, degree 2 a parabola
# ---------------------------------------------------------------------------------------------


@SETTINGS
@given(float_curves(min_degree=0, max_degree=8))
def test_C3_3_curve_lies_in_the_convex_hull_of_its_control_points(b):
    # C3.3 (fig 3.2): P(t), 0 <= t <= 1, is a convex combination of the b_i
    samples = curves.evaluate(b, np.linspace(0.0, 1.0, 101))
    assert hull_excess(b, samples) <= 64 * EPS * (1 + np.max(np.abs(b)))


def test_C3_3_curve_leaves_the_hull_outside_the_unit_interval():
    # C3.3: the property is about t in [0, 1]; extrapolated points leave the hull
    b = np.array([[0.0, 0.0], [1.0, 2.0], [3.0, 2.0], [4.0, 0.0]])
    assert hull_excess(b, curves.evaluate(b, [-0.2, 1.2])) > 0.1


@SETTINGS
@given(exact_curves(min_degree=1, max_degree=1), st.fractions(min_value=-2, max_value=3, max_denominator=12))
def test_C3_3_degree_one_is_the_segment(b, t):
    # C3.3: P(t) = (1 - t) b_0 + t b_1, the segment b_0 b_1 for t in [0, 1]
    assert exact_point(b, t) == ((1 - t) * b[0] + t * b[1]).tolist()


@SETTINGS
@given(exact_curves(min_degree=2, max_degree=2, dims=(2,)), st.fractions(min_value=-3, max_value=4, max_denominator=12))
def test_C3_3_degree_two_is_a_parabola(b, t):
    # C3.3 (fig 3.3): with u = b_1 - b_0 and c = b_2 - 2 b_1 + b_0, P(t) = b_0 + 2u t + c t^2.
    # The second derivative 2c is constant, and X = P(t) - b_0 satisfies the implicit equation
    # (X x c)^2 + 4 (u x c)(X x u) = 0 whose quadratic part is a perfect square: a parabola
    # (when u x c != 0; otherwise the curve lies on a line: a degenerate segment).
    second = curves.derivative(b, 2)
    assert second.shape == (1, 2)
    assert exact_curve_derivative(rows(b), t, 2) == second[0].tolist()
    u, c = b[1] - b[0], b[2] - 2 * b[1] + b[0]
    cross = lambda p, q: p[0] * q[1] - p[1] * q[0]  # noqa: E731
    x = np.array(exact_point(b, t), dtype=object) - b[0]
    assert cross(x, c) ** 2 + 4 * cross(u, c) * cross(x, u) == 0
    if cross(u, c) == 0:
        assert cross(x, u) == 0 and cross(x, c) == 0  # collinear: the curve is on a line


@SETTINGS
@given(exact_curves(min_degree=2, max_degree=2, dims=(3,)), small_fraction)
def test_C3_3_quadratic_space_curve_is_planar(b, t):
    # C3.3: a quadratic curve lies in the plane of its three control points (in their triangle)
    x = np.array(exact_point(b, t), dtype=object) - b[0]
    u, v = b[1] - b[0], b[2] - b[0]
    normal = np.array([u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]], dtype=object)
    assert np.dot(normal, x) == 0


@SETTINGS
@given(
    float_curves(max_degree=5),
    float_curves(max_degree=5),
    st.floats(0, 1),
    st.floats(0, 1),
)
def test_C3_3_hull_test_never_rejects_intersecting_curves(p, q, s, t):
    # C3.3: move q so that q(s) = p(t); the curves meet, so their hulls must not be disjoint
    q = q + (curves.evaluate(p, t) - curves.evaluate(q, s))
    assert curves.hulls_may_intersect(p, q)
    assert curves.hulls_may_intersect(q, p)


@SETTINGS
@given(float_curves(max_degree=5), float_curves(max_degree=5), st.floats(0, 2 * math.pi))
def test_C3_3_disjoint_hulls_mean_disjoint_curves(p, q, angle):
    # C3.3: if the hull test rejects, dense samples of the curves (and the chords between them,
    # which lie in the hulls) stay apart; shifting q far along any direction makes it reject
    far = q + 100 * np.array([math.cos(angle), math.sin(angle)])
    assert not curves.hulls_may_intersect(p, far)
    if not curves.hulls_may_intersect(p, q):
        sp, sq = curves.evaluate(p, np.linspace(0, 1, 200)), curves.evaluate(q, np.linspace(0, 1, 200))
        gap = np.min(np.linalg.norm(sp[:, None, :] - sq[None, :, :], axis=-1))
        assert gap > 0


# ---------------------------------------------------------------------------------------------
# C3.4 degree elevation of curves
# ---------------------------------------------------------------------------------------------


@SETTINGS
@given(exact_curves(), st.integers(1, 4), st.fractions(min_value=-2, max_value=3, max_denominator=10))
def test_C3_4_elevation_keeps_the_curve(b, times, t):
    # C3.4 (8), (9): the elevated polygon defines the same curve, for every real t, exactly
    e = curves.elevate(b, times)
    assert e.shape == (b.shape[0] + times, b.shape[1])
    assert exact_point(e, t) == exact_point(b, t)
    assert e[0].tolist() == b[0].tolist() and e[-1].tolist() == b[-1].tolist()  # b*_0 = b_0, b*_(n+1) = b_n


@SETTINGS
@given(exact_curves(min_degree=1, dims=(2, 3)))
def test_C3_4_elevated_points_lie_on_the_edges(b):
    # C3.4: b*_i = i/(n+1) b_(i-1) + (1 - i/(n+1)) b_i lies on the segment b_(i-1) b_i
    n = b.shape[0] - 1
    e = curves.elevate(b)
    for i in range(1, n + 1):
        w = F(i, n + 1)
        assert (e[i] - (w * b[i - 1] + (1 - w) * b[i])).tolist() == [0] * b.shape[1]
        assert 0 <= w <= 1


@SETTINGS
@given(float_curves(min_degree=1, max_degree=8), st.integers(1, 6))
def test_C3_4_elevated_hull_lies_in_the_original_hull(b, times):
    # C3.4: hence conv(b*) is inside conv(b), and each elevation gives a nested, tighter hull
    previous = b
    for _ in range(times):
        e = curves.elevate(previous)
        assert hull_excess(previous, e) <= 64 * EPS * (1 + np.max(np.abs(b)))
        previous = e
    assert hull_excess(b, previous) <= 64 * EPS * (1 + np.max(np.abs(b)))


def test_C3_4_elevated_hulls_separate_curves_that_the_first_hulls_cannot():
    # C3.4: "elevate both curves and intersect their elevated hulls": a parabola with top
    # y = 1 and one with bottom y = 1.35 have overlapping hulls, but elevated ones are disjoint
    p = np.array([[0.0, 0.0], [1.0, 2.0], [2.0, 0.0]])
    q = np.array([[0.0, 1.6], [1.0, 1.1], [2.0, 1.6]])
    assert curves.hulls_may_intersect(p, q)
    needed = next(k for k in range(1, 50) if not curves.hulls_may_intersect(curves.elevate(p, k), curves.elevate(q, k)))
    assert needed <= 10


# ---------------------------------------------------------------------------------------------
# C3.T3.1 de Casteljau's algorithm; tangent from the last level; affine invariance
# ---------------------------------------------------------------------------------------------


@SETTINGS
@given(exact_curves(), any_real_fraction)
def test_C3_T3_1_de_casteljau_is_the_curve_and_gives_the_tangent(b, t):
    # C3.T3.1 (10)-(13): b_0^(n) = P(t), and b_1^(n-1) - b_0^(n-1) = P'(t)/n; for every real t
    levels = curves.de_casteljau(b, t)
    n = b.shape[0] - 1
    assert [len(level) for level in levels] == list(range(n + 1, 0, -1))
    assert levels[-1][0].tolist() == exact_point(b, t)
    if n >= 1:
        tangent = n * (levels[-2][1] - levels[-2][0])
        assert tangent.tolist() == exact_curve_derivative(rows(b), t)
    # each point of level r is the (1 - t, t) combination of its two "shoulders"
    for r in range(1, n + 1):
        assert (levels[r] - ((1 - t) * levels[r - 1][:-1] + t * levels[r - 1][1:])).tolist() == [[0] * b.shape[1]] * (n + 1 - r)


@SETTINGS
@given(
    exact_curves(dims=(2,)),
    st.lists(small_fraction, min_size=4, max_size=4),
    st.lists(small_fraction, min_size=2, max_size=2),
    any_real_fraction,
)
def test_C3_T3_1_affine_invariance_exact(b, m, shift, t):
    # C3.T3.1, S2.3: the curve of the mapped control points is the mapped curve (any affine map)
    matrix = np.array([[m[0], m[1]], [m[2], m[3]]], dtype=object)
    shift = np.array(shift, dtype=object)
    mapped = b.dot(matrix.T) + shift
    image = matrix.dot(np.array(exact_point(b, t), dtype=object)) + shift
    assert exact_point(mapped, t) == image.tolist()
    assert curves.de_casteljau(mapped, t)[-1][0].tolist() == image.tolist()


def test_C3_T3_1_rigid_motion_fig_3_4():
    # C3.T3.1 (fig 3.4): moving the polygon by a rigid motion moves the curve with it
    rng = np.random.default_rng(314)
    b = rng.normal(size=(6, 3))
    q, _ = np.linalg.qr(rng.normal(size=(3, 3)))
    shift = rng.normal(size=3)
    t = np.linspace(-0.5, 1.5, 21)
    np.testing.assert_allclose(curves.evaluate(b @ q.T + shift, t), curves.evaluate(b, t) @ q.T + shift, atol=1e-12)
    # and the curvature, a geometric quantity, does not change
    np.testing.assert_allclose(curves.curvature(b @ q.T + shift, t), curves.curvature(b, t), rtol=1e-9)


# ---------------------------------------------------------------------------------------------
# C3.T3.2 subdivision (16), (17) for every real t; reversal (18); sub-segments; convergence
# ---------------------------------------------------------------------------------------------


@SETTINGS
@given(exact_curves(), any_real_fraction, st.fractions(min_value=-2, max_value=3, max_denominator=10))
def test_C3_T3_2_subdivision_16_17_for_every_real_t(b, t, s):
    # C3.T3.2 (16): P(b_0, b_0^(1), ..., b_0^(n); s) = P(b; s t)
    #          (17): P(b_0^(n), b_1^(n-1), ..., b_n; s) = P(b; 1 - (1 - s)(1 - t))
    # remark 2: the proof never uses t in [0, 1], so both hold for every real t (and s)
    left, right = curves.subdivide(b, t)
    assert exact_point(left, s) == exact_point(b, s * t)
    assert exact_point(right, s) == exact_point(b, 1 - (1 - s) * (1 - t))
    # the two diagonals of the scheme, read as in (14) and (15)
    levels = curves.de_casteljau(b, t)
    n = b.shape[0] - 1
    assert left.tolist() == [levels[r][0].tolist() for r in range(n + 1)]
    assert right.tolist() == [levels[n - i][i].tolist() for i in range(n + 1)]


@SETTINGS
@given(exact_curves(), any_real_fraction)
def test_C3_T3_2_reversal_18(b, t):
    # C3.T3.2 (18): P(b_n, ..., b_0; 1 - t) = P(b_0, ..., b_n; t): the same curve, opposite orientation
    assert exact_point(curves.reverse(b), 1 - t) == exact_point(b, t)
    assert curves.reverse(curves.reverse(b)).tolist() == b.tolist()


@SETTINGS
@given(exact_curves(min_degree=1, dims=(2,)), st.fractions(min_value=F(1, 20), max_value=F(19, 20), max_denominator=20))
def test_C3_T3_2_remark_1_subdivision_gives_the_construction_theorem(b, t):
    # C3.T3.2 remark 1: the common point of the two pieces is P(t), and the edges at it,
    # b_0^(n-1) b_0^(n) and b_0^(n) b_1^(n-1), are collinear: the tangent of C3.T3.1
    left, right = curves.subdivide(b, t)
    assert left[-1].tolist() == right[0].tolist() == exact_point(b, t)
    e1, e2 = left[-1] - left[-2], right[1] - right[0]
    assert e1[0] * e2[1] - e1[1] * e2[0] == 0


@SETTINGS
@given(exact_curves(), any_real_fraction, any_real_fraction, st.fractions(min_value=-1, max_value=2, max_denominator=10))
def test_C3_T3_2_remark_3_any_piece_by_two_subdivisions(b, a, c, s):
    # C3.T3.2 remark 3: the piece on [a, c] as a curve of its own, Q(s) = P(a + s (c - a)),
    # for any reals a != c (c < a gives the piece with the opposite orientation)
    assume(a != c)
    piece = curves.restrict(b, a, c)
    assert exact_point(piece, s) == exact_point(b, a + s * (c - a))
    assert curves.restrict(b, c, a).tolist() == curves.reverse(piece).tolist()


@SETTINGS
@given(float_curves(max_degree=6, d=2), st.floats(-1.5, 2.5), st.floats(-1.5, 2.5), st.floats(-0.5, 1.5))
def test_C3_T3_2_pieces_in_floats_inside_and_outside(b, a, c, s):
    # C3.T3.2: subdivision and restriction in floats reproduce the curve inside and outside [0, 1].
    # De Casteljau at x magnifies errors by at most g(x)^n, g(x) = |x| + |1 - x| (1 on [0, 1]);
    # restrict subdivides at hi and lo/hi, or at lo and (hi - lo)/(1 - lo), whichever is smaller
    assume(abs(a - c) > 1e-3)
    n = b.shape[0] - 1
    g = lambda x: abs(x) + abs(1 - x)  # noqa: E731
    unit = 256 * (n + 1) ** 2 * EPS * (1 + np.max(np.abs(b)))
    left, right = curves.subdivide(b, a)
    x_left, x_right = s * a, 1 - (1 - s) * (1 - a)
    np.testing.assert_allclose(curves.evaluate(left, s), curves.evaluate(b, x_left), rtol=0, atol=unit * ((g(a) * g(s)) ** n + g(x_left) ** n))
    np.testing.assert_allclose(curves.evaluate(right, s), curves.evaluate(b, x_right), rtol=0, atol=unit * ((g(a) * g(s)) ** n + g(x_right) ** n))
    piece = curves.restrict(b, a, c)
    lo, hi = min(a, c), max(a, c)
    routes = [g(hi) * g(lo / hi) if hi else math.inf, g(lo) * g((hi - lo) / (1 - lo)) if lo != 1 else math.inf]
    x = a + s * (c - a)
    np.testing.assert_allclose(curves.evaluate(piece, s), curves.evaluate(b, x), rtol=0, atol=unit * ((min(routes) * g(s)) ** n + g(x) ** n))
    assert min(routes) == 1 or not (0 <= lo and hi <= 1)  # no magnification for pieces of [0, 1]


@SETTINGS
@given(exact_curves(min_degree=1), st.fractions(min_value=F(11, 10), max_value=4, max_denominator=10))
def test_C3_T3_2_extrapolation_beyond_b_n(b, t0):
    # C3.T3.2 remark 2, S2.6: for t0 > 1 the "left" control points give the curve on [0, t0],
    # the original extended beyond b_n, as a Bézier curve on [0, 1]; the original is its piece
    # on [0, 1/t0]
    extended, _ = curves.subdivide(b, t0)
    assert extended[0].tolist() == b[0].tolist() and extended[-1].tolist() == exact_point(b, t0)
    for s in (F(0), F(1, 3), F(1, 2), F(1)):
        assert exact_point(extended, s) == exact_point(b, s * t0)
    assert curves.restrict(extended, 0, 1 / t0).tolist() == b.tolist()


def _second_difference_size(pieces):
    return max(float(np.max(np.linalg.norm(np.diff(p, 2, axis=0), axis=1))) for p in pieces)


def _flatness(pieces):
    """Largest distance of a control point from the line through its piece's end points."""
    worst = 0.0
    for p in pieces:
        e = p[-1] - p[0]
        worst = max(worst, float(np.max(np.abs(e[0] * (p[:, 1] - p[0, 1]) - e[1] * (p[:, 0] - p[0, 0])))) / np.hypot(*e))
    return worst


@pytest.mark.parametrize("seed", range(4))
def test_C3_T3_2_remark_4_repeated_subdivision_converges_fast(seed):
    # C3.T3.2 remark 4: halving the parameter interval divides the second differences of the
    # pieces by at least 4 (they are h^2 times convex combinations of the Δ^2 b_i), so the
    # polygons approach the curve quadratically: after k steps, |Δ^2| <= 4^-k max |Δ^2 b_i| and
    # every control point is within n^2/8 of that of its piece's chord
    rng = np.random.default_rng(seed)
    n = 3 + seed
    b = random_planar(rng, n)
    delta0 = _second_difference_size([b])
    flat = []
    for k in range(0, 8):
        pieces = curves.subdivide_repeatedly(b, k)
        assert pieces.shape == (2**k, n + 1, 2)
        assert _second_difference_size(pieces) <= 4.0**-k * delta0 * (1 + 1e-9) + 1e-15
        flat.append(_flatness(pieces))
        assert flat[-1] <= n * n / 8 * 4.0**-k * delta0 * (1 + 1e-9) + 1e-15
    assert flat[7] < flat[2] * 4.0**-4  # geometric: a factor of about 4 per step


def _hull_area(points):
    h = curves.convex_hull(points)
    if len(h) < 3:
        return 0.0
    x, y = h[:, 0], h[:, 1]
    return 0.5 * float(np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y))


def test_C3_T3_2_remark_5_hulls_shrink_and_nest():
    # C3.T3.2 remark 5: the hulls of the two halves lie in the hull of the whole and are much
    # smaller; their total area falls by a factor of about 4 per subdivision step
    rng = np.random.default_rng(5)
    b = random_planar(rng, 4)
    areas = []
    for k in range(0, 8):
        pieces = curves.subdivide_repeatedly(b, k)
        areas.append(sum(_hull_area(p) for p in pieces))
        if k:
            parents = curves.subdivide_repeatedly(b, k - 1)
            for j, parent in enumerate(parents):
                for child in pieces[2 * j : 2 * j + 2]:
                    assert hull_excess(parent, child) <= 1e-13
    ratios = np.array(areas[3:]) / np.array(areas[2:-1])
    assert np.all(ratios < 0.3) and np.all(ratios > 0.2)


def _intersect(p, q, depth=0, span_p=(0.0, 1.0), span_q=(0.0, 1.0), found=None, visits=None):
    """Intersection parameters by recursive subdivision and the hull test (C3.T3.2 remark 5)."""
    found = [] if found is None else found
    visits = [0] if visits is None else visits
    visits[0] += 1
    if not curves.hulls_may_intersect(p, q):
        return found, visits[0]
    if depth == 24:
        found.append((sum(span_p) / 2, sum(span_q) / 2))
        return found, visits[0]
    for pp, sp in zip(curves.subdivide(p, 0.5), ((span_p[0], sum(span_p) / 2), (sum(span_p) / 2, span_p[1]))):
        for qq, sq in zip(curves.subdivide(q, 0.5), ((span_q[0], sum(span_q) / 2), (sum(span_q) / 2, span_q[1]))):
            _intersect(pp, qq, depth + 1, sp, sq, found, visits)
    return found, visits[0]


def test_C3_T3_2_remark_5_intersection_by_subdivision():
    # C3.T3.2 remark 5 / C3.3: the parabola (2t, 4t(1-t)) meets the line y = 3/4, (2s, 3/4),
    # at t = s = 1/4 and t = s = 3/4; subdividing and discarding pairs with disjoint hulls
    # finds both while visiting only a few hundred of the 4^24 pairs of pieces
    p = np.array([[0.0, 0.0], [1.0, 2.0], [2.0, 0.0]])
    q = np.array([[0.0, 0.75], [2.0, 0.75]])
    found, visits = _intersect(p, q)
    clusters = sorted({(round(t, 5), round(s, 5)) for t, s in found})
    assert clusters == [(0.25, 0.25), (0.75, 0.75)]
    assert visits < 2000


# ---------------------------------------------------------------------------------------------
# C3.T3.3 (Liu 1984) a convex planar control polygon gives a convex curve
# ---------------------------------------------------------------------------------------------


@st.composite
def convex_polygons(draw):
    """Points in angular order on an ellipse, spanning less than a full turn: the polygon closed
    by b_n b_0 is convex (an inscribed polygon of a convex curve)."""
    n = draw(st.integers(1, 8))
    steps = np.array(draw(st.lists(st.floats(0.2, 1.0), min_size=n, max_size=n)))
    span = draw(st.floats(0.3, 2 * math.pi - 0.3))
    angles = draw(st.floats(0, 2 * math.pi)) + np.concatenate([[0.0], np.cumsum(steps)]) * span / steps.sum()
    circle = np.column_stack([np.cos(angles), np.sin(angles)])
    m = np.array(draw(st.lists(st.floats(-3, 3), min_size=4, max_size=4))).reshape(2, 2)
    assume(abs(m[0, 0] * m[1, 1] - m[0, 1] * m[1, 0]) > 0.3)
    shift = np.array(draw(st.lists(st.floats(-5, 5), min_size=2, max_size=2)))
    return circle @ m.T + shift


@SETTINGS
@given(convex_polygons())
def test_C3_T3_3_convex_polygon_gives_convex_curve(b):
    # C3.T3.3 (Liu 1984): convex control polygon => convex Bézier curve
    assert planar.polygon_is_convex(b)
    assert planar.curve_is_convex(b)
    if b.shape[0] == 4:  # a cubic: no inflection inside, by the exact formula too
        assert all(not 1e-9 < t < 1 - 1e-9 for t in planar.inflections(b))


@SETTINGS
@given(convex_polygons(), st.integers(1, 5))
def test_C3_T3_3_proof_elevation_cuts_corners_and_keeps_convexity(b, times):
    # C3.T3.3, proof: each elevation cuts corners off the convex region, which stays convex
    # (and the elevated polygons converge to the curve, C2.T2.2), so the curve bounds a convex region
    e = curves.elevate(b, times)
    assert planar.polygon_is_convex(e)
    assert hull_excess(b, e) <= 1e-12


def _convex_by_definition(b):
    """Reference for generic points (no three collinear): the closed polygon is convex iff for
    every edge all other vertices lie strictly on one side, the same side for every edge."""
    m = len(b)
    sides = set()
    for i in range(m):
        p, q = b[i], b[(i + 1) % m]
        for k in range(m):
            if k in (i, (i + 1) % m):
                continue
            c = (q[0] - p[0]) * (b[k][1] - p[1]) - (q[1] - p[1]) * (b[k][0] - p[0])
            sides.add(c > 0)
    return len(sides) <= 1


@pytest.mark.parametrize("n", [2, 3, 4, 5, 6])
def test_C3_T3_3_polygon_convexity_matches_the_definition(n):
    # C3.T3.3: "the polygon b_0 ... b_n closed by b_n b_0 bounds a convex region", on random
    # polygons (perturbed convex ones, so that both answers occur)
    rng = np.random.default_rng(n)
    answers = set()
    for _ in range(300):
        angles = np.sort(rng.uniform(0, 2 * math.pi, n + 1))
        b = np.column_stack([np.cos(angles), np.sin(angles)]) + rng.normal(scale=0.25, size=(n + 1, 2))
        if rng.random() < 0.3:
            rng.shuffle(b)
        expected = _convex_by_definition(b)
        assert planar.polygon_is_convex(b) == expected
        answers.add(expected)
    assert answers == ({True} if n == 2 else {True, False})  # a generic triangle is convex


def test_C3_T3_3_the_converse_fails():
    # C3.T3.3 is one-way: the W-shaped polygon (i/4, (1, 0, ε, 0, 1)) of C2.E1 is not convex for
    # 0 < ε <= 1, but its curve, the graph of a convex quartic, is a convex curve
    for eps in (0.25, 0.5, 1.0):
        b = np.column_stack([np.arange(5) / 4, [1.0, 0.0, eps, 0.0, 1.0]])
        assert not planar.polygon_is_convex(b)
        assert planar.curve_is_convex(b)
    b = np.column_stack([np.arange(5) / 4, [1.0, 0.0, 1.5, 0.0, 1.0]])  # ε > 1: not convex
    assert not planar.curve_is_convex(b)


def test_C3_T3_3_curves_with_inflections_are_not_convex():
    # C3.T3.3: an S-shaped polygon; its cubic has an inflection, the curve is not convex
    b = np.array([[0.0, 0.0], [1.0, 1.0], [2.0, -1.0], [3.0, 0.0]])
    assert not planar.polygon_is_convex(b)
    assert planar.inflections(b).tolist() == [0.5]
    assert not planar.curve_is_convex(b)


# ---------------------------------------------------------------------------------------------
# Štampar S2.3 Bézier curves; S2.4 de Casteljau; S2.5 subdivision; S2.6 extrapolation;
# S2.7 degree elevation; S2.8 derivatives
# ---------------------------------------------------------------------------------------------


@pytest.mark.parametrize("n", [1, 2, 3, 4])
def test_S2_3_curves_of_degree_1_to_4_fig_3(n):
    # S2.3 (fig 3, Theorem 2.10): endpoint interpolation and the convex hull, degrees 1-4
    rng = np.random.default_rng(23 + n)
    b = random_planar(rng, n, scale=5)
    assert curves.evaluate(b, 0.0).tolist() == b[0].tolist()
    assert curves.evaluate(b, 1.0).tolist() == b[-1].tolist()
    assert hull_excess(b, curves.evaluate(b, np.linspace(0, 1, 201))) <= 1e-13


def test_S2_3_affine_transformations_fig_4():
    # S2.3 (fig 4, Theorem 2.10 (2)): A(sum p_i B_i^n) = sum A(p_i) B_i^n for rotation, scaling,
    # shear and translation
    rng = np.random.default_rng(4)
    b = random_planar(rng, 4, scale=3)
    t = np.linspace(0, 1, 51)
    c, s = math.cos(0.7), math.sin(0.7)
    maps = {
        "rotation": np.array([[c, -s], [s, c]]),
        "scaling": np.diag([2.0, 0.5]),
        "shear": np.array([[1.0, 0.8], [0.0, 1.0]]),
        "identity (translation only)": np.eye(2),
    }
    shift = np.array([1.5, -2.0])
    for m in maps.values():
        np.testing.assert_allclose(curves.evaluate(b @ m.T + shift, t), curves.evaluate(b, t) @ m.T + shift, atol=1e-12)


def test_S2_3_convex_hulls_fig_5():
    # S2.3 (fig 5, Theorem 2.10 (3)): two curves lie in the convex hulls of their control points
    rng = np.random.default_rng(5)
    for n in (3, 5):
        b = random_planar(rng, n, scale=2)
        hull = curves.convex_hull(b)
        assert hull_excess(hull, curves.evaluate(b, np.linspace(0, 1, 301))) <= 1e-13


@SETTINGS
@given(exact_curves(min_degree=1), any_real_fraction)
def test_S2_4_theorem_2_11_recursion(b, t):
    # S2.4 Theorem 2.11: B_[p0..pn](t) = (1 - t) B_[p0..p(n-1)](t) + t B_[p1..pn](t), any real t
    lhs = np.array(exact_point(b, t), dtype=object)
    rhs = (1 - t) * np.array(exact_point(b[:-1], t), dtype=object) + t * np.array(exact_point(b[1:], t), dtype=object)
    assert lhs.tolist() == rhs.tolist()
    # the intermediate points p_i^r(t) = B_[p_i..p_(i+r)](t) are the levels of the scheme (fig 7)
    levels = curves.de_casteljau(b, t)
    n = b.shape[0] - 1
    for r in range(n + 1):
        for i in range(n - r + 1):
            assert levels[r][i].tolist() == exact_point(b[i : i + r + 1], t)


def test_S2_4_slip_in_the_proof_of_theorem_2_11():
    # S2.4: the base case n = 1 of the proof prints B_[p0,p1](t) = (1 - t) p_2 + t p_1; it is
    # (1 - t) p_0 + t p_1 (p_2 is not even a point of that curve)
    p = fracs([[0, 0], [2, 1], [5, 7]])
    t = F(1, 3)
    assert exact_point(p[:2], t) == ((1 - t) * p[0] + t * p[1]).tolist()
    assert exact_point(p[:2], t) != ((1 - t) * p[2] + t * p[1]).tolist()


def test_S2_4_stability_of_de_casteljau():
    # S2.4: de Casteljau's algorithm is stable: for t in [0, 1] it forms only convex
    # combinations, and its error stays within a few ulps of sum |p_i| B_i^n(t). The unstable
    # way is the expanded power form sum c_k t^k (c_k = C(n, k) Δ^k p_0), whose huge
    # alternating coefficients cancel; a direct sum of p_i C(n, i) t^i (1-t)^(n-i) is as good
    # as de Casteljau here (its terms are all nonnegative combinations too).
    rng = np.random.default_rng(24)
    n = 24
    p = rng.uniform(0, 1, size=(n + 1, 2))
    ts = [F(k, 64) for k in range(65)]
    exact = np.array([[float(x) for x in exact_value(rows(p), t)] for t in ts])
    tf = np.array([float(t) for t in ts])
    casteljau = np.array([curves.de_casteljau(p, x)[-1][0] for x in tf])
    direct = np.array([sum(math.comb(n, i) * x**i * (1 - x) ** (n - i) * p[i] for i in range(n + 1)) for x in tf])
    power = bernstein.to_power(p)
    monomial = np.array([sum(power[k] * x**k for k in range(n + 1)) for x in tf])
    err = lambda y: float(np.max(np.abs(y - exact)))  # noqa: E731
    assert err(casteljau) <= 4 * (n + 1) * EPS
    assert err(direct) <= 4 * (n + 1) * EPS
    assert err(monomial) > 1e4 * err(casteljau)


@SETTINGS
@given(exact_curves(min_degree=1, max_degree=6, dims=(2,)), st.fractions(min_value=F(1, 10), max_value=F(9, 10), max_denominator=10))
def test_S2_5_subdivision_into_two_pieces_fig_11(b, t0):
    # S2.5 (fig 11): B_t0- (the curve on [0, t0]) has control points p_0^i(t0), i = 0..n, and
    # B_t0+ (the curve on [t0, 1]) has p_i^(n-i)(t0), read off the de Casteljau scheme at t0
    left, right = curves.subdivide(b, t0)
    n = b.shape[0] - 1
    for i in range(n + 1):
        assert left[i].tolist() == exact_point(b[: i + 1], t0)  # p_0^i(t0)
        assert right[i].tolist() == exact_point(b[i:], t0)  # p_i^(n-i)(t0)
    for s in (F(0), F(1, 4), F(2, 3), F(1)):
        assert exact_point(left, s) == exact_point(b, s * t0)
        assert exact_point(right, s) == exact_point(b, t0 + s * (1 - t0))


def test_S2_5_slip_right_piece_indices():
    # S2.5: the text names the control points of B_t0+ "p_i^i(t0)"; they are p_i^(n-i)(t0).
    # p_i^i = B_[p_i..p_2i] does not even exist for 2i > n, and differs where it exists
    b = fracs([[0, 0], [1, 3], [4, 3], [5, 0]])
    t0 = F(1, 3)
    _, right = curves.subdivide(b, t0)
    assert right[1].tolist() == exact_point(b[1:4], t0)  # p_1^2
    assert right[1].tolist() != exact_point(b[1:3], t0)  # the printed p_1^1


@pytest.mark.parametrize("steps", [1, 2, 3])
def test_S2_5_repeated_subdivision_fig_12(steps):
    # S2.5 (fig 12): k subdivisions at 1/2 give 2^k curves that together are the curve, and
    # their polygons come closer to it with each step
    b = np.array([[0.0, 0.0], [1.0, 3.0], [3.0, 3.0], [5.0, -1.0], [6.0, 1.0]])
    pieces = curves.subdivide_repeatedly(b, steps)
    assert len(pieces) == 2**steps
    s = np.linspace(0, 1, 9)
    for k, piece in enumerate(pieces):
        np.testing.assert_allclose(curves.evaluate(piece, s), curves.evaluate(b, (k + s) / 2**steps), atol=1e-13)
    for left, right in zip(pieces[:-1], pieces[1:]):
        assert left[-1].tolist() == right[0].tolist()

    def polygon_distance(pieces):
        """Largest distance from a control point to the curve (sampled densely)."""
        dense = curves.evaluate(b, np.linspace(0, 1, 20001))
        pts = pieces.reshape(-1, 2)
        return float(np.max(np.min(np.linalg.norm(pts[:, None] - dense[None], axis=-1), axis=1)))

    assert polygon_distance(pieces) < 0.4 ** steps * polygon_distance(b[None])


@SETTINGS
@given(exact_curves(min_degree=1), st.fractions(min_value=F(11, 10), max_value=3, max_denominator=10), st.fractions(0, 1, max_denominator=12))
def test_S2_6_extrapolation_fig_13(b, t0, s):
    # S2.6 (fig 13): the curve on [0, t0], t0 > 1, written as a Bézier curve on [0, 1] with the
    # points read off the scheme as for B_t0-
    extended, _ = curves.subdivide(b, t0)
    assert exact_point(extended, s) == exact_point(b, s * t0)


@pytest.mark.parametrize("times", [1, 10, 20])
def test_S2_7_degree_elevation_fig_14(times):
    # S2.7 (fig 14): elevating a cubic once, 10 and 20 times keeps the curve, and the control
    # points come closer to it
    b = np.array([[0.0, 0.0], [1.0, 3.0], [4.0, 3.0], [5.0, 0.0]])
    e = curves.elevate(b, times)
    assert e.shape == (4 + times, 2)
    t = np.linspace(0, 1, 101)
    np.testing.assert_allclose(curves.evaluate(e, t), curves.evaluate(b, t), atol=1e-12)
    # the formula c_i = p_i (n+1-i)/(n+1) + p_(i-1) i/(n+1) for one step, exactly
    once = curves.elevate(fracs(b.tolist()), 1)
    expected = [b[0].tolist()] + [(F(4 - i, 4) * fracs(b.tolist())[i] + F(i, 4) * fracs(b.tolist())[i - 1]).tolist() for i in range(1, 4)] + [b[-1].tolist()]
    assert once.tolist() == expected

    def distance(points):
        dense = curves.evaluate(b, np.linspace(0, 1, 20001))
        return float(np.max(np.min(np.linalg.norm(points[:, None] - dense[None], axis=-1), axis=1)))

    assert distance(e) < distance(b)
    if times > 1:
        assert distance(e) < distance(curves.elevate(b, times // 2))


@SETTINGS
@given(exact_curves(min_degree=1), st.integers(0, 7), any_real_fraction)
def test_S2_8_derivatives_by_forward_differences(b, k, t):
    # S2.8 Theorem 2.13: B^(k)(t) = n!/(n-k)! sum_(i <= n-k) Δ^k p_i B_i^(n-k)(t), with the
    # closed form Δ^k p_i = sum_j C(k, j) (-1)^(k-j) p_(i+j) (defined for i <= n - k, Remark 2.12)
    n = b.shape[0] - 1
    assume(k <= n)
    dk = curves.derivative(b, k)
    assert dk.shape == (n - k + 1, b.shape[1])
    factor = math.perm(n, k)
    for i in range(n - k + 1):
        closed_form = sum((math.comb(k, j) * (-1) ** (k - j) * b[i + j] for j in range(k + 1)), np.zeros(b.shape[1], dtype=object) * 0)
        assert dk[i].tolist() == (factor * closed_form).tolist()
    assert exact_point(dk, t) == exact_curve_derivative(rows(b), t, k)
    if k == 1:
        assert curves.hodograph(b).tolist() == dk.tolist()


# C3.T3.2 remark 5: intersecting two curves by shrinking hulls (curves.hull_intersection_pairs)

def intersections_by_polylines(p, q, samples: int = 2000):
    """The points where two planar Bézier curves cross, found without hulls: the crossings of
    two fine polylines of the curves, refined by Newton's method on P(s) - Q(t) = 0.
    Returns (s, t) pairs, shape (m, 2). For transversal crossings only (the test curves')."""
    u = np.linspace(0.0, 1.0, samples + 1)
    a, b = curves.evaluate(p, u), curves.evaluate(q, u)
    d1, d2 = np.diff(a, axis=0), np.diff(b, axis=0)
    # segments a_i + x d1_i and b_j + y d2_j, 0 <= x, y <= 1
    den = d1[:, None, 0] * d2[None, :, 1] - d1[:, None, 1] * d2[None, :, 0]
    w = b[None, :-1] - a[:-1, None]
    with np.errstate(divide="ignore", invalid="ignore"):
        x = (w[..., 0] * d2[None, :, 1] - w[..., 1] * d2[None, :, 0]) / den
        y = (w[..., 0] * d1[:, None, 1] - w[..., 1] * d1[:, None, 0]) / den
    i, j = np.nonzero((x >= 0) & (x <= 1) & (y >= 0) & (y <= 1))
    roots = []
    dp, dq = curves.derivative(p, 1), curves.derivative(q, 1)
    for s, t in zip(u[i] + x[i, j] / samples, u[j] + y[i, j] / samples):
        for _ in range(20):
            jac = np.column_stack([curves.evaluate(dp, s), -curves.evaluate(dq, t)])
            s, t = np.array([s, t]) - np.linalg.solve(jac, curves.evaluate(p, s) - curves.evaluate(q, t))
        if not any(abs(s - r[0]) < 1e-9 and abs(t - r[1]) < 1e-9 for r in roots):
            roots.append((s, t))
    return np.array(roots).reshape(-1, 2)


HULL_TEST_PAIRS = [
    (np.array([[0.0, 0.0], [0.35, 1.6], [0.65, -0.6], [1.0, 1.0]]), np.array([[0.0, 0.8], [0.4, 0.2], [0.7, 0.7], [1.0, 0.1]]), 3),
    (np.array([[0.0, 0.0], [1.0, 2.0], [2.0, 0.0]]), np.array([[0.0, 0.5], [2.0, 0.5]]), 2),
    (np.array([[0.0, 0.0], [1.0, 3.0], [2.0, -2.0], [3.0, 1.0], [4.0, 0.0]]), np.array([[0.0, 0.4], [2.0, -0.6], [4.0, 0.6]]), 2),
    (np.array([[0.0, 0.0], [0.25, 0.9], [0.8, 1.0], [1.0, 0.1]]), np.array([[0.0, 0.25], [0.25, 1.15], [0.8, 1.25], [1.0, 0.35]]), 0),
]


@pytest.mark.parametrize("p, q, crossings", HULL_TEST_PAIRS)
def test_C3_T3_2_remark_5_surviving_hulls_hold_every_intersection(p, q, crossings):
    # C3.T3.2 remark 5: halving both curves and keeping the pairs of pieces whose hulls overlap
    # never loses an intersection point (convex hull property): at every depth each crossing
    # P(s) = Q(t), found here from polylines and Newton's method, has a surviving pair with s and
    # t in its intervals and the point in both hulls; the pairs stay few (about one per
    # crossing, at most 4 each) and their parameter intervals have length 2^-k
    roots = intersections_by_polylines(p, q)
    assert len(roots) == crossings
    levels = curves.hull_intersection_pairs(p, q, 10)
    for k, level in enumerate(levels):
        np.testing.assert_allclose(level.s[:, 1] - level.s[:, 0], 2.0**-k)
        np.testing.assert_allclose(level.t[:, 1] - level.t[:, 0], 2.0**-k)
        for piece, (lo, hi) in zip(level.p, level.s):  # each piece is the curve on its interval
            np.testing.assert_allclose(piece, curves.restrict(p, lo, hi), atol=1e-12)
        for s, t in roots:
            point = curves.evaluate(p, s)
            found = [m for m in range(len(level.s)) if level.s[m, 0] - 1e-12 <= s <= level.s[m, 1] + 1e-12
                     and level.t[m, 0] - 1e-12 <= t <= level.t[m, 1] + 1e-12]
            assert found, (k, s, t)
            assert any(curves.hulls_may_intersect(level.p[m], [point]) and curves.hulls_may_intersect(level.q[m], [point])
                       for m in found)
        if k >= 4:
            assert len(level.s) <= 4 * crossings
    if crossings == 0:
        assert len(levels[-1].s) == 0
    else:  # the deepest pairs locate the crossings to 2^-10 in the parameters
        mid = levels[-1].s.mean(axis=1)
        assert all(np.min(np.abs(mid - s)) <= 2.0**-10 for s, _ in roots)


def test_C3_T3_2_remark_5_overlapping_curves_are_refused(monkeypatch):
    # a curve and itself share every point: the pairs double with every halving (each piece
    # meets itself and its neighbours), and the search stops before they are too many
    b = np.array([[0.0, 0.0], [1.0, 2.0], [2.0, 0.0]])
    counts = [len(level.s) for level in curves.hull_intersection_pairs(b, b, 8)]
    assert counts[-1] > 2**8 and all(c2 >= 2 * c1 for c1, c2 in zip(counts, counts[1:]))
    monkeypatch.setattr(curves, "MAX_HULL_PAIRS", 500)  # (the limit itself is reached at depth 13)
    with pytest.raises(ValueError, match="more than 500 pairs"):
        curves.hull_intersection_pairs(b, b, 16)
