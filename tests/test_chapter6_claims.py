"""Every claim of Chang's Chapter 6 (Bernstein polynomials on a triangle) that cagd supports, checked by computation.

Test names carry the IDs of ../shared/CONTENT.md (C6.1 ... C6.T6.8). The examples of the
chapter live on the triangle T1 = (1, 0), T2 = (0, 1), T3 = (0, 0), where the area
coordinates of (x, y) are (x, y, 1 - x - y). Exact claims are checked in Fractions against
values written out here (never cagd's output).
"""

from __future__ import annotations

import math
from fractions import Fraction

import numpy as np
import pytest

import triangle_reference as ref
from triangle_reference import fractions
from cagd import operator, triangular

F = Fraction
CHANG = [[1, 0], [0, 1], [0, 0]]  # T1, T2, T3 of Chang's examples (fig. 6.1)


def rng(offset: int = 0):
    return np.random.default_rng(6000 + offset)


def grid(m: int = 24) -> np.ndarray:
    """Area coordinates of the nodes of S_m(T) and of the centroids of its upward triangles: a grid on T."""
    nodes = [(i / m, j / m, (m - i - j) / m) for i in range(m + 1) for j in range(m + 1 - i)]
    centres = [((i + 1 / 3) / m, (j + 1 / 3) / m, (m - 1 - i - j + 1 / 3) / m) for i in range(m) for j in range(m - i)]
    return np.array(nodes + centres)


def xy_of(u: np.ndarray):
    return u[..., 0], u[..., 1]  # on Chang's triangle x = u1, y = u2


def B(f, n, u):
    """B^n(f) at area coordinates u (floats) for f(x, y) on Chang's triangle."""
    return triangular.bernstein_polynomial(f, n, u, CHANG)


#: Convex functions on the triangle (and one that is convex and piecewise linear)
CONVEX = {
    "x^2 + y^2": lambda x, y: x * x + y * y,
    "exp(x + 2y)": lambda x, y: np.exp(x + 2 * y),
    "|x - y|": lambda x, y: np.abs(x - y),
    "(x - 1/3)^4 + xy + x^2": lambda x, y: (x - 1 / 3) ** 4 + x * y + x * x,
    "max(x, y, 1/2)": lambda x, y: np.maximum(np.maximum(x, y), 0.5),
}


# ---------------------------------------------------------------------------------------------
# C6.1 definition, reduction to one variable, B^n of 1, u_i, u_i^2, positivity, vertices
# ---------------------------------------------------------------------------------------------


def test_C6_1_the_net_of_the_bernstein_polynomial_is_f_at_the_nodes():
    f = lambda x, y: F(1) / (1 + x + 2 * y)  # noqa: E731
    for n in (1, 2, 5):
        net = triangular.bernstein_net(f, n, fractions(CHANG), exact=True)
        assert net.tolist() == [f(F(i, n), F(j, n)) for i, j, _ in ref.triples(n)]  # f(i/n, j/n, k/n)
        u = (F(1, 5), F(2, 5), F(2, 5))
        assert triangular.evaluate(net, fractions(u)) == sum(f(F(i, n), F(j, n)) * ref.basis(n, i, j, k, u) for i, j, k in ref.triples(n))


def test_C6_1_a_function_of_one_coordinate_gives_the_one_variable_bernstein_polynomial():
    def g(t):
        return np.cos(3 * t) + t**3

    u = grid(12)
    for n in (1, 3, 8):
        two = triangular.bernstein_polynomial(lambda u1, u2, u3: g(u1), n, u)
        one = operator.bernstein_polynomial(g, n, u[:, 0])
        np.testing.assert_allclose(two, one, rtol=0, atol=1e-14)


def test_C6_1_moments_2():
    r = rng(1)
    for n in range(1, 8):
        for _ in range(5):
            u = ref.random_point(r, inside=False)
            ua = fractions(u)
            one = triangular.bernstein_net(lambda u1, u2, u3: F(1), n, exact=True)
            assert triangular.evaluate(one, ua) == 1
            for i in range(3):
                lin = triangular.bernstein_net(lambda *c, i=i: c[i], n, exact=True)
                sq = triangular.bernstein_net(lambda *c, i=i: c[i] ** 2, n, exact=True)
                assert triangular.evaluate(lin, ua) == u[i]
                assert triangular.evaluate(sq, ua) == (1 - F(1, n)) * u[i] ** 2 + u[i] / n  # (2)
                assert triangular.evaluate(sq, ua) == u[i] ** 2 + u[i] * (1 - u[i]) / n


def test_C6_1_positive_linear_operator_interpolating_at_the_vertices():
    u = grid(10)
    for n in (1, 4, 9):
        f = lambda x, y: np.sin(5 * x) + np.exp(y)  # noqa: E731
        g = lambda x, y: x * y - np.cos(x)  # noqa: E731
        a, b = 2.5, -1.75
        np.testing.assert_allclose(B(lambda x, y: a * f(x, y) + b * g(x, y), n, u), a * B(f, n, u) + b * B(g, n, u), atol=1e-13)
        positive = lambda x, y: (x - 0.3) ** 2 * (y - 0.6) ** 2  # noqa: E731  (>= 0)
        assert np.all(B(positive, n, u) >= 0)
        corners = np.eye(3)
        np.testing.assert_allclose(B(f, n, corners), f(np.array([1.0, 0, 0]), np.array([0.0, 1, 0])), atol=1e-15)
        # linear functions are fixed points
        lin = lambda x, y: 3 * x - 2 * y + 0.5  # noqa: E731
        np.testing.assert_allclose(B(lin, n, u), lin(*xy_of(u)), atol=1e-14)


def test_C6_T6_1_uniform_convergence():  # C6.T6.1
    u = grid(30)
    x, y = xy_of(u)
    f = lambda x, y: np.exp(x) * np.sin(3 * y) + np.abs(x - 0.4)  # noqa: E731
    errors = [np.max(np.abs(B(f, n, u) - f(x, y))) for n in (2, 4, 8, 16, 32, 64)]
    assert all(a > b for a, b in zip(errors, errors[1:]))
    assert errors[-1] < 0.05
    # for u1^2 the error is u1 (1 - u1) / n exactly, so its maximum is 1/(4n)
    for n in (3, 10, 40):
        error = B(lambda x, y: x * x, n, u) - x * x
        np.testing.assert_allclose(error, x * (1 - x) / n, atol=1e-14)


# ---------------------------------------------------------------------------------------------
# C6.2 |x - y| is convex, B^2 = x + y - 2xy is not
# ---------------------------------------------------------------------------------------------


def test_C6_2_abs_x_minus_y_has_B2_x_plus_y_minus_2xy_not_convex():
    f = lambda x, y: abs(x - y)  # noqa: E731
    net = triangular.bernstein_net(f, 2, fractions(CHANG), exact=True)
    h = F(1, 2)
    assert triangular.quadratic_form(net).tolist() == [[1, 0, h], [0, 1, h], [h, h, 0]]  # Chang's matrix
    r = rng(3)
    for _ in range(20):
        x, y = (F(int(v), 9) for v in r.integers(-9, 10, size=2))
        assert triangular.evaluate(net, fractions([x, y, 1 - x - y])) == x + y - 2 * x * y
    value = lambda x, y: triangular.evaluate(net, fractions([x, y, 1 - x - y]))  # noqa: E731
    assert value(0, 0) == 0 and value(h, h) == h and value(F(1, 4), F(1, 4)) == F(3, 8)
    assert (value(0, 0) + value(h, h)) / 2 == F(1, 4) < F(3, 8)  # the midpoint inequality (3) fails
    # while f itself is convex: |x - y| at the midpoint is at most the mean
    assert f(F(1, 4), F(1, 4)) <= (f(0, 0) + f(h, h)) / 2


# ---------------------------------------------------------------------------------------------
# C6.3, C6.T6.3: convex f gives B^n f >= B^(n+1) f >= f; downward sub-triangles
# ---------------------------------------------------------------------------------------------


@pytest.mark.parametrize("name", sorted(CONVEX))
def test_C6_3_convex_f_gives_decreasing_bernstein_polynomials_8(name):
    f = CONVEX[name]
    u = grid(24)
    values = [B(f, n, u) for n in range(1, 12)]
    for a, b in zip(values, values[1:]):
        assert np.all(a >= b - 1e-13), name  # (8)


def test_C6_3_the_elevated_coefficients_dominate_7():
    # (7): i/(n+1) f((i-1)/n, ...) + ... >= f(i/(n+1), ...), so B^n f - B^(n+1) f has a net >= 0
    f = lambda x, y: x * x + x * y + y * y + x  # noqa: E731  (convex: a positive definite form)
    for n in range(1, 8):
        a, b = triangular.common_degree(
            triangular.bernstein_net(f, n, fractions(CHANG), exact=True),
            triangular.bernstein_net(f, n + 1, fractions(CHANG), exact=True),
        )
        difference = a - b
        assert all(x >= 0 for x in difference)
        # and (6): the three nodes average to the node i/(n+1)
        for i, j, k in ref.triples(n + 1):
            combo = [F(i, n + 1) * F(i - 1, n) + F(j, n + 1) * F(i, n) + F(k, n + 1) * F(i, n),
                     F(i, n + 1) * F(j, n) + F(j, n + 1) * F(j - 1, n) + F(k, n + 1) * F(j, n)]
            assert combo == [F(i, n + 1), F(j, n + 1)]


def test_C6_3_downward_sub_triangles_and_their_count_fig_6_2():
    for n in range(1, 9):
        down = triangular.downward_triangles(n)
        assert len(down) == (n - 1) * n // 2 == triangular.downward_count(n)
        ijk = triangular.indices(n)
        # the vertices are ((i-1)/n, j/n, k/n), (i/n, (j-1)/n, k/n), (i/n, j/n, (k-1)/n), i, j, k >= 1, i+j+k = n+1
        expected = {
            (triangular.index(i - 1, j, k, n), triangular.index(i, j - 1, k, n), triangular.index(i, j, k - 1, n))
            for i, j, k in ref.triples(n + 1)
            if min(i, j, k) >= 1
        }
        assert {tuple(t) for t in down.tolist()} == expected
        # a downward triangle is a sub-triangle of S_n(T) turned by half a turn: its vertices
        # are v - e_a for a node v of degree n + 1, so (sum of the vertices) - 3 (vertex a) is
        # 3 e_a - 1 in index space (for an upward one, v' + e_a, it is 1 - 3 e_a)
        for tri in down:
            corners = ijk[tri]
            centre = corners.sum(axis=0)
            assert np.all(centre % 1 == 0) and centre.sum() == 3 * n
            assert sorted((centre - 3 * corners).tolist()) == sorted((3 * np.eye(3, dtype=int) - 1).tolist())
        # upward ones and downward ones tile S_n: n(n+1)/2 + (n-1)n/2 = n^2
        assert len(triangular.upward_triangles(n)) + len(down) == n * n
        # (6): the interior nodes of S_(n+1) fall into the downward triangles, one each
        nodes = triangular.nodes(n, exact=True)
        for a, (i, j, k) in enumerate(t for t in ref.triples(n + 1) if min(t) >= 1):
            v1, v2, v3 = nodes[down[a]]
            point = F(i, n + 1) * v1 + F(j, n + 1) * v2 + F(k, n + 1) * v3
            assert point.tolist() == [F(i, n + 1), F(j, n + 1), F(k, n + 1)]


def test_C6_T6_2_equality_iff_f_is_its_net_on_downward_triangles_and_boundary():  # C6.T6.2
    # f = max(0, u1 - 1/2) is linear on the one downward triangle of S_2 and on each half edge:
    # then B^2 f = B^3 f (equality in (8))
    f = lambda u1, u2, u3: max(F(0), u1 - F(1, 2))  # noqa: E731
    a, b = triangular.common_degree(triangular.bernstein_net(f, 2, exact=True), triangular.bernstein_net(f, 3, exact=True))
    assert a.tolist() == b.tolist()
    # |x - y| is not linear on the downward triangle of S_2: strict inequality inside
    g = lambda x, y: abs(x - y)  # noqa: E731
    a, b = triangular.common_degree(triangular.bernstein_net(g, 2, fractions(CHANG), exact=True),
                                    triangular.bernstein_net(g, 3, fractions(CHANG), exact=True))
    inside = fractions([F(1, 5), F(1, 5), F(3, 5)])
    assert triangular.evaluate(a, inside) > triangular.evaluate(b, inside)
    # and for n = 3 the same f = max(0, u1 - 1/2) is not linear on the downward triangles of S_3
    a, b = triangular.common_degree(triangular.bernstein_net(f, 3, exact=True), triangular.bernstein_net(f, 4, exact=True))
    assert a.tolist() != b.tolist()


@pytest.mark.parametrize("name", sorted(CONVEX))
def test_C6_T6_3_convex_f_lies_below_its_bernstein_polynomials(name):
    f = CONVEX[name]
    u = grid(24)
    exact_f = f(*xy_of(u))
    for n in range(1, 12):
        assert np.all(B(f, n, u) >= exact_f - 1e-13), (name, n)


# ---------------------------------------------------------------------------------------------
# C6.4 the converse fails: -xy
# ---------------------------------------------------------------------------------------------


def test_C6_4_minus_xy_has_decreasing_bernstein_polynomials_but_is_not_convex():
    f = lambda x, y: -x * y  # noqa: E731
    r = rng(4)
    points = [fractions(ref.random_point(r)) for _ in range(10)]
    for n in range(1, 9):
        net = triangular.bernstein_net(f, n, fractions(CHANG), exact=True)
        for u in points:
            assert triangular.evaluate(net, u) == -(1 - F(1, n)) * u[0] * u[1]
    u = grid(16)
    values = [B(f, n, u) for n in range(1, 10)]
    assert all(np.all(a >= b - 1e-15) for a, b in zip(values, values[1:]))
    h = F(1, 2)
    assert f(0, 0) == 0 and f(h, h) == -F(1, 4) and f(F(1, 4), F(1, 4)) == -F(1, 16)
    assert (f(0, 0) + f(h, h)) / 2 == -F(1, 8) < -F(1, 16)  # not convex


# ---------------------------------------------------------------------------------------------
# C6.T6.4 - C6.T6.7: the converse theorems, on examples
# ---------------------------------------------------------------------------------------------


def test_C6_T6_4_T6_5_T6_6_an_interior_strict_maximum_violates_the_hypotheses():  # C6.T6.4, C6.T6.5, C6.T6.6
    # f = u1 u2 u3 has a strict maximum at the centroid: B^n f >= f (9) must fail there
    f = lambda u1, u2, u3: u1 * u2 * u3  # noqa: E731
    centroid = fractions([F(1, 3)] * 3)
    for n in range(1, 12):
        net = triangular.bernstein_net(f, n, exact=True)
        assert triangular.evaluate(net, centroid) < f(*centroid)  # (9) fails
    # and then (10) fails too for some n: B^n f >= B^(n+1) f cannot hold for all n
    values = [triangular.evaluate(triangular.bernstein_net(f, n, exact=True), centroid) for n in range(1, 12)]
    assert any(a < b for a, b in zip(values, values[1:]))
    # -xy satisfies (9) and (10) (C6.4): its maximum 0 is taken on the boundary only (C6.T6.6)
    u = grid(20)
    x, y = xy_of(u)
    g = -x * y
    interior = np.all(u > 1e-12, axis=1)
    assert g[~interior].max() == 0 and g[interior].max() < 0


def test_C6_T6_7_ziegler_one_variable_via_the_reduction():
    # on f(u1) the triangle operator is the one-variable one; a non-convex f breaks (12) somewhere
    t = np.linspace(0, 1, 101)
    non_convex = lambda x: np.sin(np.pi * x)  # noqa: E731  (concave)
    for n in (2, 5, 10):
        below = operator.bernstein_polynomial(non_convex, n, t) - non_convex(t)
        assert below.min() < 0
        u = np.column_stack([t, (1 - t) / 2, (1 - t) / 2])
        tri = triangular.bernstein_polynomial(lambda u1, u2, u3: non_convex(u1), n, u)
        np.testing.assert_allclose(tri - non_convex(t), below, atol=1e-14)
    convex = lambda x: np.exp(2 * x)  # noqa: E731
    for n in (2, 5, 10):
        assert np.all(operator.bernstein_polynomial(convex, n, t) >= convex(t) - 1e-14)


# ---------------------------------------------------------------------------------------------
# C6.T6.8 the iterates flatten to the plane of the corners
# ---------------------------------------------------------------------------------------------


def test_C6_T6_8_iterates_of_u1_u2_shrink_by_1_minus_1_over_n():
    # the step of the proof: (B^n)^(m) (u1 u2) = (1 - 1/n)^m u1 u2
    f = lambda u1, u2, u3: u1 * u2  # noqa: E731
    r = rng(5)
    for n in (2, 3, 5):
        for m in (1, 2, 5):
            net = triangular.iterate(f, n, m, exact=True)
            for _ in range(3):
                u = ref.random_point(r)
                assert triangular.evaluate(net, fractions(u)) == (1 - F(1, n)) ** m * u[0] * u[1]


def test_C6_T6_8_iterates_converge_to_the_corner_plane():
    f = lambda x, y: np.exp(x) * np.cos(2 * y) + x * y * y  # noqa: E731
    u = grid(12)
    x, y = xy_of(u)
    corners = [f(1.0, 0.0), f(0.0, 1.0), f(0.0, 0.0)]
    plane = u @ np.array(corners)  # u1 f(T1) + u2 f(T2) + u3 f(T3)
    for n in (2, 3, 6):
        limit = triangular.limit_plane(f, n, CHANG)
        np.testing.assert_allclose(triangular.evaluate(limit, u), plane, atol=1e-14)
        np.testing.assert_allclose(triangular.apply_operator(limit, 7), limit, atol=1e-14)  # a fixed point
        distances = [np.max(np.abs(triangular.evaluate(triangular.iterate(f, n, m, CHANG), u) - plane)) for m in (1, 10, 100, 1000, 10000)]
        assert distances[0] > distances[1] > distances[2] >= distances[3] - 1e-15  # down to rounding errors
        assert max(distances[3:]) < 1e-14
        # at least as fast as (1 - 1/n)^m times the start (the proof's bound, up to a constant)
        assert distances[2] <= (1 - 1 / n) ** 99 * distances[0] * 10 + 1e-15


def test_C6_T6_8_exact_limit_of_a_polynomial_patch():
    r = rng(6)
    net = ref.flat(ref.random_net(3, r), 3)
    plane = triangular.corner_plane(net)
    assert triangular.corners(plane).tolist() == triangular.corners(net).tolist()
    assert triangular.apply_operator(plane, 3).tolist() == plane.tolist()  # exact fixed point
    gap = [max(abs(x) for x in triangular.apply_operator(net, m) - plane) for m in (0, 1, 2, 3, 4)]
    assert all(a > b for a, b in zip(gap, gap[1:]))
    # the corners never move (vertex interpolation of every iterate)
    assert triangular.corners(triangular.apply_operator(net, 4)).tolist() == triangular.corners(net).tolist()
    assert math.isclose(float(gap[-1] / gap[-2]), float(gap[-2] / gap[-3]), rel_tol=0.2)  # geometric decay


# ---------------------------------------------------------------------------------------------
# Claims of book/triangle-bernstein.md beyond the theorems above (the page's proofs, remarks and
# exercises), named by the item they belong to
# ---------------------------------------------------------------------------------------------


def test_C6_1_cross_moments_B_n_of_ui_uj_is_1_minus_1_over_n_times_ui_uj():
    r = rng(7)
    points = [ref.random_point(r, inside=False) for _ in range(4)]
    for n in range(1, 8):
        for a, b in ((0, 1), (0, 2), (1, 2)):
            net = triangular.bernstein_net(lambda *u, a=a, b=b: u[a] * u[b], n, exact=True)
            for u in points:
                assert triangular.evaluate(net, fractions(u)) == (1 - F(1, n)) * u[a] * u[b]


def test_C6_T6_1_second_moment_is_the_weighted_squared_distance_to_the_vertices():
    # the sketch of the proof: B^n(|. - Q|^2; Q) = (1/n) sum q_i |T_i - Q|^2 <= d^2 / n
    r = rng(8)
    for T in (CHANG, [[0, 0], [3, 1], [1, 2]]):
        Tf = [tuple(F(c) for c in v) for v in T]
        d2 = max((a[0] - b[0]) ** 2 + (a[1] - b[1]) ** 2 for a in Tf for b in Tf)
        for _ in range(4):
            q = ref.random_point(r)
            Q = [sum(q[i] * Tf[i][c] for i in range(3)) for c in range(2)]
            moment = sum(q[i] * ((Tf[i][0] - Q[0]) ** 2 + (Tf[i][1] - Q[1]) ** 2) for i in range(3))
            for n in (1, 2, 5):
                net = triangular.bernstein_net(lambda x, y: (x - Q[0]) ** 2 + (y - Q[1]) ** 2, n, fractions(T), exact=True)
                value = triangular.evaluate(net, fractions(q))
                assert value == moment / n
                assert value <= d2 / n


def test_C6_T6_1_for_the_hill_the_error_roughly_halves_when_n_doubles():
    hill = lambda x, y: np.exp(-5 * ((x - 0.35) ** 2 + (y - 0.3) ** 2))  # noqa: E731  (the page's f)
    u = triangular.nodes(40)
    x, y = xy_of(u)
    errors = {n: np.max(np.abs(B(hill, n, u) - hill(x, y))) for n in (16, 32, 64)}
    assert 1.7 < errors[16] / errors[32] < 2.1 and 1.7 < errors[32] / errors[64] < 2.1


def _B_exact(f, n, x, y):
    """B^n f at (x, y) on Chang's triangle from the definition (1), in Fractions."""
    return sum((f(F(i, n), F(j, n)) * ref.basis(n, i, j, k, (x, y, 1 - x - y)) for i, j, k in ref.triples(n)), F(0))


def test_C6_2_the_midpoint_test_fails_for_every_n_from_2_to_10():
    f = lambda x, y: abs(x - y)  # noqa: E731
    q, h = F(1, 4), F(1, 2)
    for n in range(1, 11):
        middle = _B_exact(f, n, q, q)
        mean = (_B_exact(f, n, F(0), F(0)) + _B_exact(f, n, h, h)) / 2
        assert (middle > mean) == (n >= 2), n
        net = triangular.bernstein_net(f, n, fractions(CHANG), exact=True)
        assert triangular.evaluate(net, fractions([q, q, h])) == middle
    # n = 1: B^1 f = x + y, the plane through the corners; n = 3 (Exercise 7.3): 5/16 > 1/4
    assert _B_exact(f, 1, q, q) == h
    assert _B_exact(f, 3, q, q) == F(5, 16) and _B_exact(f, 3, h, h) == h and _B_exact(f, 3, F(0), F(0)) == 0


def test_C6_2_along_the_diagonal_B2_is_2t_minus_2t2_and_the_net_is_a_roof():
    f = lambda x, y: abs(x - y)  # noqa: E731
    for t in (F(0), F(1, 8), F(1, 4), F(1, 3), F(1, 2)):
        assert _B_exact(f, 2, t, t) == 2 * t - 2 * t * t
    # Exercise 7.4: the net of degree 2 along x = y: (1/4, 1/4) is the midpoint of the edge between
    # the nodes (1/2, 0) and (0, 1/2), so the net is their mean there: 0, 1/2, 0 -- not convex
    net = {(i, j, k): f(F(i, 2), F(j, 2)) for i, j, k in ref.triples(2)}
    at_quarter = (net[(1, 0, 1)] + net[(0, 1, 1)]) / 2
    assert (net[(0, 0, 2)], at_quarter, net[(1, 1, 0)]) == (0, F(1, 2), 0)
    assert at_quarter > (net[(0, 0, 2)] + net[(1, 1, 0)]) / 2


def test_C6_3_nodes_of_S_n_plus_1_inside_the_downward_triangles_or_on_the_boundary():
    for n in range(1, 10):
        finer = ref.triples(n + 1)
        boundary = [t for t in finer if min(t) == 0]
        assert len(finer) == (n + 2) * (n + 3) // 2
        assert len(boundary) == 3 * (n + 1) and len(finer) - len(boundary) == (n - 1) * n // 2
        for i, j, k in boundary:
            # (6) with one weight 0: a combination of (at most) two neighbouring nodes of S_n on an edge
            terms = [(F(a, n + 1), v) for a, v in ((i, (i - 1, j, k)), (j, (i, j - 1, k)), (k, (i, j, k - 1))) if a]
            point = [sum(w * F(v[c], n) for w, v in terms) for c in range(3)]
            assert point == [F(i, n + 1), F(j, n + 1), F(k, n + 1)]
            assert len(terms) in (1, 2) and all(min(v) >= 0 and 0 in v for _, v in terms)
            if len(terms) == 2:  # neighbours: the two nodes differ by one step along the edge
                (_, a), (_, b) = terms
                assert sum(abs(x - y) for x, y in zip(a, b)) == 2
        # the nodes of S_n cut the boundary into 3n segments: the edges of S_n(T) on the boundary
        ijk = triangular.indices(n)
        edges = {tuple(sorted(e)) for t in triangular.upward_triangles(n).tolist() for e in zip(t, t[1:] + t[:1])}
        on_edge = [e for e in edges if any(ijk[e[0], c] == ijk[e[1], c] == 0 for c in range(3))]
        assert len(on_edge) == 3 * n


def test_C6_T6_2_abs_x_minus_y_difference_vanishes_on_the_boundary_exactly_for_even_n():
    # the page: for even n the kink of |x - y| on T1T2 is a node, f is linear on every boundary
    # segment and B^n f - B^(n+1) f vanishes on the boundary; inside it is positive for every n
    f = lambda x, y: abs(x - y)  # noqa: E731
    inside = [fractions(ref.random_point(rng(9 + s))) for s in range(6)]
    for n in range(1, 11):
        a, b = triangular.common_degree(triangular.bernstein_net(f, n, fractions(CHANG), exact=True),
                                        triangular.bernstein_net(f, n + 1, fractions(CHANG), exact=True))
        d = ref.unflat(list(a - b), n + 1)
        on_boundary = [d[t] for t in d if min(t) == 0]
        assert all(v >= 0 for v in d.values())
        assert all(v == 0 for v in on_boundary) == (n % 2 == 0), n
        for u in inside:
            assert triangular.evaluate(a - b, u) > 0


def test_C6_T6_2_exercise_7_5_max_0_u1_minus_half_strict_inside_for_n_3():
    f = lambda u1, u2, u3: max(F(0), u1 - F(1, 2))  # noqa: E731
    a, b = triangular.common_degree(triangular.bernstein_net(f, 3, exact=True), triangular.bernstein_net(f, 4, exact=True))
    r = rng(13)
    for _ in range(8):
        assert triangular.evaluate(a - b, fractions(ref.random_point(r))) > 0
    # a downward triangle of S_3 spans u1 from 1/3 to 2/3, across the crease u1 = 1/2 (that of (2, 1, 1))
    nodes = triangular.nodes(3, exact=True)
    spans = [sorted(nodes[t, 0].tolist()) for t in triangular.downward_triangles(3)]
    assert [F(1, 3), F(2, 3), F(2, 3)] in spans and all(s[0] < F(1, 2) < s[-1] for s in spans if s[-1] > F(1, 2))


def test_C6_4_exercise_7_6_minus_xy_satisfies_9_and_10_with_gaps_xy_over_n():
    f = lambda x, y: -x * y  # noqa: E731
    r = rng(10)
    for n in range(1, 9):
        for _ in range(3):
            x, y, _z = ref.random_point(r)
            assert _B_exact(f, n, x, y) - f(x, y) == x * y / n
            assert _B_exact(f, n, x, y) - _B_exact(f, n + 1, x, y) == x * y / (n * (n + 1))


def test_C6_T6_4_exercise_7_1_B_n_of_u1_u2_u3():
    r = rng(11)
    centroid = (F(1, 3),) * 3
    for n in range(1, 9):
        net = triangular.bernstein_net(lambda u1, u2, u3: u1 * u2 * u3, n, exact=True)
        for u in [centroid] + [ref.random_point(r, inside=False) for _ in range(3)]:
            assert triangular.evaluate(net, fractions(u)) == (1 - F(1, n)) * (1 - F(2, n)) * u[0] * u[1] * u[2]
        assert triangular.evaluate(net, fractions(centroid)) < F(1, 27)  # (9) fails at the maximum 1/27


def test_C6_T6_8_exercise_7_2_quadratic_forms_and_their_iterates():
    r = rng(12)
    for n in (1, 2, 3, 5):
        m = [[F(int(r.integers(-9, 10)), 4) for _ in range(3)] for _ in range(3)]
        m = [[(m[a][b] + m[b][a]) / 2 for b in range(3)] for a in range(3)]  # symmetric
        q = lambda *u: sum(m[a][b] * u[a] * u[b] for a in range(3) for b in range(3))  # noqa: E731
        plane = lambda *u: sum(m[a][a] * u[a] for a in range(3))  # noqa: E731
        for k in (1, 2, 4):
            net = triangular.iterate(q, n, k, exact=True)
            for _ in range(2):
                u = ref.random_point(r, inside=False)
                expected = plane(*u) + (1 - F(1, n)) ** k * (q(*u) - plane(*u))
                assert triangular.evaluate(net, fractions(u)) == expected
        assert [q(*v) for v in np.eye(3, dtype=int).tolist()] == [m[a][a] for a in range(3)]  # q(T_a) = m_aa


def test_C6_T6_8_the_iterates_of_u1_u2_by_B2_halve_the_coefficient_b110():
    # the page's code cell: (B^2)^(k) (u1 u2) has the one coefficient b_110 = 2^-(k+1)
    for k in (1, 2, 3, 10):
        net = ref.unflat(list(triangular.iterate(lambda u1, u2, u3: u1 * u2, 2, k, exact=True)), 2)
        assert net == {t: (F(1, 2 ** (k + 1)) if t == (1, 1, 0) else 0) for t in ref.triples(2)}


def test_C6_T6_7_proof_steps_on_a_function_that_is_not_convex():
    # Chang's proof of Ziegler's theorem: with the chord l through (x1, f(x1)), (x2, f(x2)), g = f - l
    # vanishes at x1, x2, is positive between, has its leftmost maximum x0 inside, and
    # B^n g - g = B^n f - f; so (12) for f would give (9) for g, which fails at x0
    f = lambda x: x + x * x - 2 * x**3  # noqa: E731  (f'' = 2 - 12x < 0 for x > 1/6)
    x1, x2 = 0.5, 1.0
    assert f((x1 + x2) / 2) > (f(x1) + f(x2)) / 2  # (13)
    l = lambda x: ((x2 - x) * f(x1) + (x - x1) * f(x2)) / (x2 - x1)  # noqa: E731  (14)
    g = lambda x: f(x) - l(x)  # noqa: E731
    t = np.linspace(x1, x2, 20001)
    assert abs(g(x1)) < 1e-15 and abs(g(x2)) < 1e-15 and g((x1 + x2) / 2) > 0  # (15)
    x0 = t[np.argmax(g(t))]
    assert x1 < x0 < x2
    s = np.linspace(0, 1, 101)
    for n in (2, 5, 20):
        np.testing.assert_allclose(operator.bernstein_polynomial(g, n, s) - g(s),
                                   operator.bernstein_polynomial(f, n, s) - f(s), atol=1e-13)
        assert operator.bernstein_polynomial(g, n, [x0])[0] < g(x0)  # (9) fails at x0, so (12) fails for f
