"""Unit and property tests of :mod:`cagd.triangular` and :mod:`cagd.barycentric`, and their input checks.

The claims of Chang's Chapters 5 and 6 are in ``test_chapter5_claims.py`` and
``test_chapter6_claims.py``; here are the rest of the API: the storage order, shapes, exact
mode, subdivision / restriction / elevation reproducing the patch on random floats, a
differential test against the ``bezier`` package (its ``Triangle`` stores the nodes in another
order: mapped explicitly below), and hostile inputs.
"""

from __future__ import annotations

from fractions import Fraction

import bezier
import numpy as np
import pytest
from bezier.hazmat import triangle_helpers

import triangle_reference as ref
from triangle_reference import fractions
from cagd import barycentric, bernstein, triangular

F = Fraction
EPS = np.finfo(float).eps
RNG_SEED = 20240620


def rng(offset: int = 0):
    return np.random.default_rng(RNG_SEED + offset)


def random_float_net(n: int, r, d: int | None = 3) -> np.ndarray:
    shape = (triangular.count(n),) if d is None else (triangular.count(n), d)
    return r.uniform(-1, 1, shape)


def random_points(m: int, r, *, outside: float = 0.0) -> np.ndarray:
    """m area coordinates, in the triangle (or up to ``outside`` beyond it)."""
    u = r.dirichlet([1, 1, 1], size=m)
    if outside:
        u = (1 + 3 * outside) * u - outside
    return u


# ---------------------------------------------------------------------------------------------
# The storage order
# ---------------------------------------------------------------------------------------------


def test_storage_order_is_changs_listing():
    # Chang C5.T5.1 lists b300, b210, b201, b120, b111, b102, b030, b021, b012, b003
    assert [tuple(t) for t in triangular.indices(3)] == [
        (3, 0, 0), (2, 1, 0), (2, 0, 1), (1, 2, 0), (1, 1, 1), (1, 0, 2), (0, 3, 0), (0, 2, 1), (0, 1, 2), (0, 0, 3)
    ]
    for n in range(9):
        ijk = triangular.indices(n)
        assert ijk.shape == (triangular.count(n), 3) == ((n + 1) * (n + 2) // 2, 3)
        assert [tuple(t) for t in ijk] == ref.triples(n)
        assert [triangular.index(*map(int, t), n) for t in ijk] == list(range(len(ijk)))
    assert triangular.indices(0).tolist() == [[0, 0, 0]]


def test_indices_is_a_fresh_array():
    a = triangular.indices(2)
    a[0, 0] = 99
    assert triangular.indices(2)[0, 0] == 2


def test_bezier_order_matches_bezier_documentation():
    # bezier's docs: the cubic is ordered v300 v210 v120 v030 v201 v111 v021 v102 v012 v003
    labels = np.array([100 * i + 10 * j + k for i, j, k in triangular.indices(3)])
    assert triangular.to_bezier_order(labels).tolist() == [300, 210, 120, 30, 201, 111, 21, 102, 12, 3]
    for n in range(7):
        b = random_float_net(n, rng(n))
        assert np.array_equal(triangular.from_bezier_order(triangular.to_bezier_order(b)), b)


def test_degree_of_a_net():
    for n in range(6):
        assert triangular.degree(np.zeros(triangular.count(n))) == n
        assert triangular.degree(np.zeros((triangular.count(n), 2))) == n


# ---------------------------------------------------------------------------------------------
# Basis and evaluation
# ---------------------------------------------------------------------------------------------


def test_basis_against_the_definition_exactly():
    r = rng(1)
    for n in range(6):
        u = ref.random_point(r, inside=False)
        ua = fractions(u)
        row = triangular.basis_matrix(n, ua)
        assert row.tolist() == [ref.basis(n, *t, u) for t in ref.triples(n)]
        assert sum(row) == 1
        for a, t in enumerate(ref.triples(n)):
            assert triangular.basis(n, *t, ua) == row[a]


def test_basis_matrix_times_net_is_evaluation():
    r = rng(2)
    for n in (0, 1, 4, 9):
        b = random_float_net(n, r)
        u = random_points(50, r)
        m = triangular.basis_matrix(n, u)
        assert m.shape == (50, triangular.count(n))
        assert np.all(m >= 0)
        np.testing.assert_allclose(m.sum(axis=1), 1.0, rtol=0, atol=8 * EPS)
        np.testing.assert_allclose(m @ b, triangular.evaluate(b, u), rtol=0, atol=32 * EPS)


def test_evaluation_against_exact_reference_on_random_floats():
    r = rng(3)
    for n in (1, 2, 5, 10, 17):
        for d in (None, 3):
            b = random_float_net(n, r, d)
            u = random_points(40, r)
            values = triangular.evaluate(b, u)
            net = ref.unflat([F(x) if d is None else tuple(F(c) for c in x) for x in b.tolist()], n)
            for row, point in zip(np.atleast_2d(values.T).T if d is None else values, u.tolist()):
                exact = ref.patch(net, [F(x) for x in point])
                # the basis is positive inside: the error is a few rounding errors of max |b|
                np.testing.assert_allclose(np.asarray(row, dtype=float), np.asarray(exact, dtype=float), rtol=0, atol=8 * n * EPS)


def test_evaluation_outside_the_triangle_extrapolates():
    r = rng(4)
    b = random_float_net(4, r)
    u = random_points(30, r, outside=1.0)
    net = ref.unflat([tuple(F(c) for c in x) for x in b.tolist()], 4)
    exact = np.array([[float(c) for c in ref.patch(net, [F(x) for x in p])] for p in u.tolist()])
    np.testing.assert_allclose(triangular.evaluate(b, u), exact, rtol=0, atol=1e-12)
    np.testing.assert_allclose(triangular.de_casteljau(b, u)[-1][0], exact, rtol=0, atol=1e-12)


def test_shapes_of_values_and_levels():
    b = np.arange(30.0).reshape(10, 3)
    assert triangular.evaluate(b, [1, 0, 0]).tolist() == [0.0, 1.0, 2.0]
    assert triangular.evaluate(b, np.full((2, 5, 3), 1 / 3)).shape == (2, 5, 3)
    assert triangular.evaluate(b[:, 0], np.full((4, 3), 1 / 3)).shape == (4,)
    levels = triangular.de_casteljau(b, np.full((7, 3), 1 / 3))
    assert [level.shape for level in levels] == [(10, 1, 3), (6, 7, 3), (3, 7, 3), (1, 7, 3)]
    assert [level.shape for level in triangular.de_casteljau(b[:, 0], [0.2, 0.3, 0.5])] == [(10,), (6,), (3,), (1,)]
    assert triangular.evaluate([5.0], [[0.2, 0.3, 0.5], [1, 0, 0]]).tolist() == [5.0, 5.0]  # degree 0


def test_de_casteljau_last_level_is_the_value_and_exact():
    r = rng(5)
    net = ref.random_net(5, r)
    u = ref.random_point(r, inside=False)
    levels = triangular.de_casteljau(ref.flat(net, 5), fractions(u))
    assert levels[-1][0] == ref.patch(net, u)
    assert all(isinstance(x, Fraction) for level in levels for x in level.flat)
    assert levels[0].tolist() == ref.flat(net, 5).tolist()


def test_evaluate_in_floats_for_mixed_input():
    b = ref.flat(ref.random_net(3, rng(6)), 3)
    assert triangular.evaluate(b, [0.25, 0.25, 0.5]).dtype == float
    assert triangular.evaluate(b.astype(float), fractions([F(1, 4), F(1, 4), F(1, 2)])).dtype == float


def test_evaluate_is_scale_safe():
    b = random_float_net(6, rng(7)) * 1e300
    u = random_points(20, rng(8))
    np.testing.assert_allclose(triangular.evaluate(b, u) / 1e300, triangular.evaluate(b / 1e300, u), rtol=1e-13)
    tiny = random_float_net(6, rng(7)) * 1e-300
    np.testing.assert_allclose(triangular.evaluate(tiny, u) * 1e300, triangular.evaluate(tiny * 1e300, u), rtol=1e-13)


def test_high_degree_takes_the_logarithmic_basis():
    # above degree 300 the trinomials overflow-prone: the basis comes from logarithms
    n = 320
    u = np.array([[0.2, 0.3, 0.5], [1.0, 0.0, 0.0], [0.0, 0.25, 0.75]])
    ones = np.ones(triangular.count(n))
    np.testing.assert_allclose(triangular.evaluate(ones, u), 1.0, rtol=1e-10)
    u1 = triangular.indices(n)[:, 0] / n  # the net of the plane u1
    np.testing.assert_allclose(triangular.evaluate(u1, u), u[:, 0], rtol=1e-10, atol=1e-14)  # linear precision
    np.testing.assert_allclose(triangular.basis_matrix(n, u).sum(axis=1), 1.0, rtol=1e-10)


# ---------------------------------------------------------------------------------------------
# Subdivision, restriction, elevation reproduce the patch (random floats; exact ones in C5 tests)
# ---------------------------------------------------------------------------------------------


def test_subdivision_reproduces_the_patch_on_random_floats():
    r = rng(9)
    for n in (1, 3, 6):
        b = random_float_net(n, r)
        p = random_points(1, r)[0]
        pieces = triangular.subdivide(b, p)
        triangles = ([p, [0, 1, 0], [0, 0, 1]], [[1, 0, 0], p, [0, 0, 1]], [[1, 0, 0], [0, 1, 0], p])
        v = random_points(25, r)
        for piece, q in zip(pieces, triangles):
            np.testing.assert_allclose(
                triangular.evaluate(piece, v), triangular.evaluate(b, barycentric.change_triangle(v, q)), rtol=0, atol=1e-14
            )


def test_restriction_reproduces_the_patch_and_is_invertible():
    r = rng(10)
    for n in (1, 2, 5, 8):
        b = random_float_net(n, r)
        q = random_points(3, r, outside=0.5)
        c = triangular.restrict(b, q)
        v = random_points(25, r)
        np.testing.assert_allclose(triangular.evaluate(c, v), triangular.evaluate(b, barycentric.change_triangle(v, q)), atol=1e-12)
        back = triangular.restrict(c, barycentric.relative_coordinates(np.eye(3), q))
        np.testing.assert_allclose(back, b, atol=1e-10)
    assert np.array_equal(triangular.restrict(b, np.eye(3)), b)


def test_restriction_with_cartesian_vertices():
    T = np.array([[0.0, 0.0], [4.0, 1.0], [1.0, 3.0]])
    Q = np.array([[1.0, 1.0], [2.0, 1.0], [1.5, 2.0]])
    b = random_float_net(4, rng(11))
    q = barycentric.coordinates(T, Q)
    np.testing.assert_allclose(triangular.restrict(b, Q, T), triangular.restrict(b, q), atol=1e-15)


def test_restriction_onto_sub_triangle_is_the_subdivision_piece_exactly():
    r = rng(12)
    net = ref.flat(ref.random_net(4, r, d=2), 4)
    p = fractions(ref.random_point(r))
    e1, e2, e3 = fractions(np.eye(3, dtype=int).tolist())
    pieces = triangular.subdivide(net, p)
    for piece, q in zip(pieces, ([p, e2, e3], [e1, p, e3], [e1, e2, p])):
        assert triangular.restrict(net, np.array(q)).tolist() == piece.tolist()


def test_elevation_reproduces_the_patch_on_random_floats():
    r = rng(13)
    for n in (0, 1, 4, 7):
        b = random_float_net(n, r)
        u = random_points(30, r)
        for times in (1, 3):
            e = triangular.elevate(b, times)
            assert e.shape == (triangular.count(n + times), 3)
            np.testing.assert_allclose(triangular.evaluate(e, u), triangular.evaluate(b, u), atol=1e-14)
            np.testing.assert_allclose(triangular.elevate_closed_form(b, times), e, atol=1e-14)
    assert np.array_equal(triangular.elevate(b, 0), b)
    assert triangular.elevate(b, 0) is not b


def test_common_degree():
    a, b = triangular.common_degree([1.0, 2.0, 3.0], [1.0, 2.0, 3.0, 4.0, 5.0, 6.0])
    assert a.shape == b.shape == (6,)
    assert np.allclose(triangular.evaluate(a, [0.2, 0.3, 0.5]), 0.2 + 0.6 + 1.5)


# ---------------------------------------------------------------------------------------------
# Tangent planes, gradients, boundary curves
# ---------------------------------------------------------------------------------------------


def test_gradient_against_exact_directional_derivatives():
    r = rng(14)
    T = fractions([[0, 0], [3, 1], [1, 2]])
    for n in (1, 2, 5):
        net = ref.random_net(n, r)
        u = ref.random_point(r, inside=False)
        g = triangular.gradient(ref.flat(net, n), fractions(u), T)
        for a, b in ((0, 2), (1, 2), (0, 1)):
            # moving u by s (e_a - e_b) moves the point by s (T_a - T_b)
            direction = T[a] - T[b]
            assert g[0] * direction[0] + g[1] * direction[1] == ref.directional_derivative(net, u, a, b)


def test_tangent_plane_of_a_parametric_patch_is_normal_to_the_partials():
    r = rng(15)
    b = random_float_net(4, r)
    u = random_points(10, r)
    point, normal = triangular.tangent_plane(b, u)
    np.testing.assert_allclose(point, triangular.evaluate(b, u), atol=1e-15)
    np.testing.assert_allclose(np.linalg.norm(normal, axis=1), 1.0)
    h = 1e-6
    for a, c in ((0, 2), (1, 2)):
        step = np.zeros(3)
        step[a], step[c] = h, -h
        partial = (triangular.evaluate(b, u + step) - triangular.evaluate(b, u - step)) / (2 * h)
        assert np.max(np.abs(np.sum(partial * normal, axis=1))) < 1e-8


def test_tangent_plane_of_a_scalar_patch():
    T = [[0.0, 0.0], [2.0, 0.0], [0.0, 2.0]]
    net = triangular.bernstein_net(lambda x, y: x * x + x * y, 2, T)  # some quadratic z = p(x, y)
    point, normal = triangular.tangent_plane(net, [0.25, 0.5, 0.25], T)
    g = triangular.gradient(net, [0.25, 0.5, 0.25], T)
    np.testing.assert_allclose(normal, np.array([-g[0], -g[1], 1.0]) / np.sqrt(1 + g @ g))
    np.testing.assert_allclose(point[:2], [1.0, 0.5])
    assert normal[2] > 0  # upward for a counter-clockwise triangle


def test_singular_point_has_nan_normal():
    b = np.zeros((6, 3))  # a constant patch of degree 2 in R^3: every tangent point coincides
    point, normal = triangular.tangent_plane(b, [0.2, 0.3, 0.5])
    assert np.all(np.isnan(normal)) and point.tolist() == [0.0, 0.0, 0.0]


def test_boundary_curves_go_round_the_triangle():
    r = rng(16)
    b = random_float_net(5, r)
    t = np.linspace(0, 1, 11)
    edges = ((0, 1), (1, 2), (2, 0))
    for curve, (a, c) in zip(triangular.boundary_curves(b), edges):
        u = np.zeros((t.size, 3))
        u[:, a], u[:, c] = 1 - t, t
        np.testing.assert_allclose(bernstein.evaluate(curve, t), triangular.evaluate(b, u), atol=1e-15)
    assert np.array_equal(triangular.corners(b), b[[0, 15, 20]])


# ---------------------------------------------------------------------------------------------
# The sub-triangles of S_n(T)
# ---------------------------------------------------------------------------------------------


def test_subtriangles_tile_the_triangle():
    T = np.array([[0.0, 0.0], [1.0, 0.0], [0.3, 0.8]])
    area = barycentric.signed_area(*T)
    for n in range(1, 7):
        xy = triangular.nodes(n, T)
        tiles = triangular.subtriangles(n)
        assert tiles.shape == (n * n, 3)
        areas = barycentric.signed_area(xy[tiles[:, 0]], xy[tiles[:, 1]], xy[tiles[:, 2]])
        np.testing.assert_allclose(areas, area / n**2)  # congruent, all counter-clockwise like T
        assert len({tuple(sorted(t)) for t in tiles.tolist()}) == n * n
        # every edge of S_n inside T is shared by two tiles, every boundary edge is on one
        edges = {}
        for tile in tiles.tolist():
            for e in ((tile[0], tile[1]), (tile[1], tile[2]), (tile[2], tile[0])):
                edges[tuple(sorted(e))] = edges.get(tuple(sorted(e)), 0) + 1
        assert sum(1 for v in edges.values() if v == 1) == 3 * n


# ---------------------------------------------------------------------------------------------
# Barycentric coordinates
# ---------------------------------------------------------------------------------------------


def test_coordinates_round_trip_and_vertices_are_exact():
    r = rng(17)
    T = r.uniform(-3, 3, (3, 2))
    pts = r.uniform(-10, 10, (100, 2))
    u = barycentric.coordinates(T, pts)
    np.testing.assert_allclose(u.sum(axis=1), 1.0, atol=1e-13)
    np.testing.assert_allclose(barycentric.to_cartesian(T, u), pts, atol=1e-12)
    assert barycentric.coordinates(T, T).tolist() == np.eye(3).tolist()


def test_coordinates_keep_shapes_and_fractions():
    T = fractions([[0, 0], [3, 0], [0, 3]])
    u = barycentric.coordinates(T, fractions([[1, 1]]))
    assert u.tolist() == [[F(1, 3), F(1, 3), F(1, 3)]]
    assert barycentric.coordinates(T.astype(float), np.zeros((2, 4, 2))).shape == (2, 4, 3)
    assert barycentric.coordinates(T.astype(float), [0.0, 0.0]).shape == (3,)


def test_coordinates_are_scale_invariant():
    T = np.array([[0.0, 0.0], [4.0, 1.0], [1.0, 3.0]])
    P = np.array([[1.0, 1.0], [7.0, -2.0]])
    for s in (1e-200, 1e200):
        np.testing.assert_allclose(barycentric.coordinates(T * s, P * s), barycentric.coordinates(T, P), rtol=1e-14)


def test_coordinates_do_not_depend_on_the_orientation():
    T = np.array([[0.0, 0.0], [4.0, 1.0], [1.0, 3.0]])
    P = np.array([[1.0, 1.0], [7.0, -2.0]])
    np.testing.assert_allclose(barycentric.coordinates(T[[0, 2, 1]], P), barycentric.coordinates(T, P)[:, [0, 2, 1]])


def test_change_of_triangle_round_trip():
    r = rng(18)
    q = random_points(3, r, outside=0.5)
    v = random_points(20, r, outside=1.0)
    u = barycentric.change_triangle(v, q)
    np.testing.assert_allclose(barycentric.relative_coordinates(u, q), v, atol=1e-12)


def test_signs_and_regions_with_a_tolerance():
    assert barycentric.signs([1e-17, 0.5, 0.5 - 1e-17], tol=1e-12).tolist() == [0, 1, 1]
    assert barycentric.region([[-1e-17, 0.5, 0.5]]).tolist() == [1]
    assert barycentric.region([[-1e-17, 0.5, 0.5]], tol=1e-12).tolist() == [0]


# ---------------------------------------------------------------------------------------------
# The Bernstein operator
# ---------------------------------------------------------------------------------------------


def test_operator_matrix():
    for n in (1, 2, 5):
        m = triangular.operator_matrix(n, exact=True)
        assert all(sum(row) == 1 for row in m)
        assert np.allclose(m.astype(float), triangular.operator_matrix(n))
        net = ref.flat(ref.random_net(n, rng(n)), n)
        values = [triangular.evaluate(net, p) for p in triangular.nodes(n, exact=True)]
        assert m.dot(net).tolist() == values


def test_apply_operator_powers_agree():
    b = random_float_net(3, rng(19), d=None)
    slow = b.copy()
    m = triangular.operator_matrix(3)
    for _ in range(100):
        slow = m @ slow
    np.testing.assert_allclose(triangular.apply_operator(b, 100), slow, atol=1e-12)  # by matrix_power


def test_bernstein_net_accepts_scalar_functions():
    import math

    def bumpy(x, y):  # not vectorized: an `if` on the point
        return math.exp(x) if x > y else math.cos(y)

    T = [[1, 0], [0, 1], [0, 0]]
    net = triangular.bernstein_net(bumpy, 3, T)
    xy = triangular.nodes(3, T)
    assert net.tolist() == [bumpy(x, y) for x, y in xy.tolist()]
    exact = triangular.bernstein_net(lambda u1, u2, u3: u1 * u2, 2, exact=True)
    assert exact.tolist() == [0, F(1, 4), 0, 0, 0, 0]


# ---------------------------------------------------------------------------------------------
# Differential test against bezier.Triangle (nodes in bezier's order, shape (d, N))
# ---------------------------------------------------------------------------------------------


def bezier_triangle(b: np.ndarray) -> bezier.Triangle:
    n = triangular.degree(b)
    return bezier.Triangle(np.asfortranarray(triangular.to_bezier_order(b).T), degree=n)


def cagd_net(nodes: np.ndarray) -> np.ndarray:
    """bezier's (d, N) nodes as a cagd net (N, d), mapping the order by its index formula."""
    n = triangular.degree(nodes.T)
    out = np.empty((nodes.shape[1], nodes.shape[0]))
    for a, (i, j, k) in enumerate(triangular.indices(n).tolist()):
        out[a] = nodes[:, j + k * (2 * (i + j) + k + 3) // 2]  # bezier's documented index formula
    return out


#: bezier.Triangle.subdivide's four pieces, as the area coordinates of their vertices
BEZIER_QUARTERS = (
    [[1, 0, 0], [0.5, 0.5, 0], [0.5, 0, 0.5]],
    [[0, 0.5, 0.5], [0.5, 0, 0.5], [0.5, 0.5, 0]],
    [[0.5, 0.5, 0], [0, 1, 0], [0, 0.5, 0.5]],
    [[0.5, 0, 0.5], [0, 0.5, 0.5], [0, 0, 1]],
)


@pytest.mark.parametrize("n", range(1, 7))
@pytest.mark.parametrize("d", (1, 3))
def test_against_bezier_evaluation(n, d):
    r = rng(100 + n * d)
    b = random_float_net(n, r, d)
    u = random_points(200, r)
    theirs = bezier_triangle(b).evaluate_barycentric_multi(np.asfortranarray(u)).T
    np.testing.assert_allclose(triangular.evaluate(b, u), theirs, rtol=0, atol=16 * EPS)
    st = np.asfortranarray(u[:, 1:])  # bezier's (s, t) = (lambda2, lambda3)
    np.testing.assert_allclose(triangular.evaluate(b, u), bezier_triangle(b).evaluate_cartesian_multi(st).T, atol=16 * EPS)


@pytest.mark.parametrize("n", range(1, 7))
def test_against_bezier_subdivision_and_specialization(n):
    r = rng(200 + n)
    b = random_float_net(n, r)
    for piece, q in zip(bezier_triangle(b).subdivide(), BEZIER_QUARTERS):
        np.testing.assert_allclose(triangular.restrict(b, q), cagd_net(piece.nodes), rtol=0, atol=16 * EPS)
    q = random_points(3, r)
    theirs = triangle_helpers.specialize_triangle(np.asfortranarray(triangular.to_bezier_order(b).T), n, *q)
    np.testing.assert_allclose(triangular.restrict(b, q), cagd_net(theirs), rtol=0, atol=32 * EPS)


@pytest.mark.parametrize("n", range(1, 7))
def test_against_bezier_elevation(n):
    b = random_float_net(n, rng(300 + n))
    theirs = bezier_triangle(b).elevate()
    np.testing.assert_allclose(triangular.elevate(b), cagd_net(theirs.nodes), rtol=0, atol=4 * EPS)
    twice = theirs.elevate()
    np.testing.assert_allclose(triangular.elevate_closed_form(b, 2), cagd_net(twice.nodes), rtol=0, atol=8 * EPS)


# ---------------------------------------------------------------------------------------------
# Hostile inputs: every message names the argument
# ---------------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "net, message",
    [
        (np.zeros(7), r"net must hold \(n\+1\)\(n\+2\)/2 coefficients for some degree n .*got 7, which fits no degree \(n = 2 needs 6, n = 3 needs 10\)"),
        (np.zeros((4, 3)), r"net must hold .*got 4, which fits no degree"),
        (np.zeros(0), r"net must hold at least one coefficient"),
        (np.zeros((3, 0)), r"net must have at least one coordinate"),
        (np.zeros((3, 2, 2)), r"net must be a B-net of shape \(N,\) .* or \(N, d\).*got an array of shape \(3, 2, 2\)"),
        ([1.0, float("nan"), 2.0], r"net must be finite"),
        ([1.0, float("inf"), 2.0], r"net must be finite"),
    ],
)
def test_bad_nets(net, message):
    with pytest.raises(ValueError, match=message):
        triangular.evaluate(net, [1, 0, 0])


def test_bad_net_types():
    with pytest.raises(TypeError, match=r"net must contain real numbers, got booleans"):
        triangular.evaluate([True, False, True], [1, 0, 0])
    with pytest.raises(TypeError, match=r"net must contain real numbers"):
        triangular.elevate(["a", "b", "c"])
    with pytest.raises(ValueError, match=r"net must be an array of numbers"):
        triangular.corners([[1, 2], [3]])


@pytest.mark.parametrize(
    "u, message",
    [
        ([0.5, 0.5], r"u must be area coordinates \(u1, u2, u3\), shape \(3,\) .*got an array of shape \(2,\)"),
        ([[0.2, 0.3, 0.4]], r"u must be area coordinates with u1 \+ u2 \+ u3 = 1; got \[0.2, 0.3, 0.4\] \(point \(0,\)\), which sums to 0.9"),
        ([0.333, 0.333, 0.333], r"u must be area coordinates with u1 \+ u2 \+ u3 = 1"),
        ([0.5, float("nan"), 0.5], r"u must be finite"),
        (5.0, r"u must be area coordinates .*got an array of shape \(\)"),
    ],
)
def test_bad_coordinates(u, message):
    with pytest.raises(ValueError, match=message):
        triangular.evaluate(np.zeros(3), u)


def test_exact_coordinates_must_sum_to_one_exactly():
    with pytest.raises(ValueError, match=r"u must be area coordinates with u1 \+ u2 \+ u3 = 1; got \['1/3', '1/3', '1/4'\]"):
        triangular.evaluate(fractions([1, 2, 3]), fractions([F(1, 3), F(1, 3), F(1, 4)]))


@pytest.mark.parametrize(
    "triangle, message",
    [
        ([[0, 0], [1, 1], [2, 2]], r"triangle is degenerate: its area is 0 times"),
        ([[0, 0], [1, 0], [0.5, 1e-13]], r"triangle is degenerate: its area is 5e-14 times the square of its longest edge"),
        ([[1, 1], [1, 1], [1, 1]], r"triangle is degenerate"),
        ([[0, 0], [1, 0]], r"triangle must be the three vertices T1, T2, T3 of a triangle in the plane, shape \(3, 2\); got an array of shape \(2, 2\)"),
        ([[0, 0, 0], [1, 0, 0], [0, 1, 0]], r"triangle must be the three vertices .*got an array of shape \(3, 3\)"),
        ([[0, 0], [1, float("nan")], [0, 1]], r"triangle must be finite"),
    ],
)
def test_bad_triangles(triangle, message):
    with pytest.raises(ValueError, match=message):
        barycentric.coordinates(triangle, [0.2, 0.2])
    with pytest.raises(ValueError, match=message):
        triangular.nodes(2, triangle)


def test_a_tiny_but_well_shaped_triangle_is_fine():
    s = 2.0**-500
    T = np.array([[0.0, 0.0], [s, 0.0], [0.0, s]])
    assert barycentric.coordinates(T, [s / 4, s / 4]).tolist() == [0.5, 0.25, 0.25]
    np.testing.assert_allclose(barycentric.coordinates(T * 1e-150, [[1e-150 * s / 4, 1e-150 * s / 4]]), [[0.5, 0.25, 0.25]])


def test_exactly_collinear_fraction_triangle():
    with pytest.raises(ValueError, match=r"triangle is degenerate: its vertices are collinear \(zero area\)"):
        barycentric.coordinates(fractions([[0, 0], [1, 3], [2, 6]]), fractions([1, 1]))


def test_bad_points_and_new_triangles():
    T = [[0, 0], [1, 0], [0, 1]]
    with pytest.raises(ValueError, match=r"points must be points of the plane, shape \(2,\) .*got an array of shape \(4, 3\)"):
        barycentric.coordinates(T, np.zeros((4, 3)))
    with pytest.raises(ValueError, match=r"q \(the new triangle\) is degenerate"):
        barycentric.change_triangle([1, 0, 0], [[1, 0, 0], [0, 1, 0], [0.5, 0.5, 0]])
    with pytest.raises(ValueError, match=r"q must hold the area coordinates of the three vertices Q1, Q2, Q3 .*shape \(3, 3\); got shape \(2, 3\)"):
        barycentric.relative_coordinates([1, 0, 0], [[1, 0, 0], [0, 1, 0]])
    with pytest.raises(ValueError, match=r"vertices \(the new triangle\) is degenerate"):
        triangular.restrict(np.zeros(6), [[1, 0, 0], [0, 1, 0], [0.5, 0.5, 0]])
    with pytest.raises(ValueError, match=r"vertices is degenerate"):
        triangular.restrict(np.zeros(6), [[0, 0], [1, 1], [2, 2]], T)
    with pytest.raises(ValueError, match=r"v must be area coordinates with u1 \+ u2 \+ u3 = 1"):
        barycentric.change_triangle([1, 1, 0], np.eye(3))
    with pytest.raises(ValueError, match=r"tol must be >= 0"):
        barycentric.region([1, 0, 0], tol=-1)


def test_bad_indices_and_degrees():
    with pytest.raises(ValueError, match=r"i \+ j \+ k must equal the degree n = 3; got i \+ j \+ k = 4 \(2, 1, 1\)"):
        triangular.index(2, 1, 1, 3)
    with pytest.raises(ValueError, match=r"i \+ j \+ k must equal the degree n = 2"):
        triangular.basis(2, 1, 1, 1, [1, 0, 0])
    with pytest.raises(ValueError, match=r"j must be a non-negative integer, got -1"):
        triangular.index(4, -1, 0, 3)
    with pytest.raises(TypeError, match=r"n must be a non-negative integer, got True"):
        triangular.indices(True)
    with pytest.raises(TypeError, match=r"n must be a non-negative integer, got 2.0"):
        triangular.count(2.0)
    with pytest.raises(ValueError, match=r"n must be at least 1 for the nodes P_ijk"):
        triangular.nodes(0)
    with pytest.raises(ValueError, match=r"n must be at least 1 for the Bernstein polynomial B\^n f"):
        triangular.bernstein_net(lambda u1, u2, u3: u1, 0)
    with pytest.raises(ValueError, match=r"n must be at least 1 for the sub-triangles"):
        triangular.downward_triangles(0)


def test_degree_too_low_and_mismatched_nets():
    with pytest.raises(ValueError, match=r"net must have degree n >= 1 for a tangent plane \(a constant patch has none\); got degree 0"):
        triangular.tangent_points([1.0], [1, 0, 0])
    with pytest.raises(ValueError, match=r"net must have degree n >= 1 for the Bernstein operator; got degree 0"):
        triangular.apply_operator([1.0])
    with pytest.raises(ValueError, match=r"net must be quadratic, degree n = 2 \(6 coefficients\), for the matrix form \(14\); got degree 3"):
        triangular.quadratic_form(np.zeros(10))
    with pytest.raises(ValueError, match=r"a and b must be nets of the same kind .*got shapes \(3,\) and \(3, 2\)"):
        triangular.common_degree(np.zeros(3), np.zeros((3, 2)))
    with pytest.raises(ValueError, match=r"b must hold"):
        triangular.common_degree(np.zeros(3), np.zeros(5))


def test_wrong_kind_of_patch():
    T = [[0, 0], [1, 0], [0, 1]]
    with pytest.raises(ValueError, match=r"triangle \(the domain triangle, shape \(3, 2\)\) is needed .* scalar patch"):
        triangular.tangent_plane(np.zeros(3), [1, 0, 0])
    with pytest.raises(ValueError, match=r"net must be a patch in R\^3, shape \(N, 3\).*got shape \(3, 2\)"):
        triangular.tangent_plane(np.zeros((3, 2)), [1, 0, 0])
    with pytest.raises(ValueError, match=r"net must be a scalar net, shape \(N,\), for the gradient"):
        triangular.gradient(np.zeros((3, 3)), [1, 0, 0], T)
    with pytest.raises(ValueError, match=r"net must be a scalar net, shape \(N,\), for control points"):
        triangular.control_points(np.zeros((3, 3)), T)
    with pytest.raises(ValueError, match=r"u must be one point, area coordinates of shape \(3,\); got shape \(2, 3\)"):
        triangular.subdivide(np.zeros(3), [[1, 0, 0], [0, 1, 0]])


def test_bad_functions_for_the_operator():
    with pytest.raises(TypeError, match=r"f must be a function on the triangle, got list"):
        triangular.bernstein_net([1, 2, 3], 2)
    with pytest.raises(ValueError, match=r"f must return one real number at each node; got values of shape \(6, 2\)"):
        triangular.bernstein_net(lambda u1, u2, u3: np.stack([u1, u2], axis=-1), 2)
    with pytest.raises(ValueError, match=r"f\(P_ijk\) must be finite"):
        triangular.bernstein_net(lambda u1, u2, u3: np.full(u1.shape, np.inf), 2)
    with pytest.raises(ValueError, match=r"k must be at least 1: \(B\^n\)\^\(0\) f is f itself"):
        triangular.iterate(lambda u1, u2, u3: u1, 2, 0)


def test_huge_requests_are_refused_before_work():
    with pytest.raises(ValueError, match=r"n asks for a result of .* above the limit"):
        triangular.indices(10**5)
    with pytest.raises(ValueError, match=r"times asks for a result of .* above the limit"):
        triangular.elevate(np.zeros(3), 10**5)
    with pytest.raises(ValueError, match=r"times asks for about .* above the limit .* floating-point"):
        triangular.elevate(np.zeros(3), 3000)
    with pytest.raises(ValueError, match=r"m asks for .* above the limit"):
        triangular.elevate_closed_form(np.zeros(15), 3000)
    with pytest.raises(ValueError, match=r"basis_matrix\(n, u\) asks for a result of .* above the limit"):
        triangular.basis_matrix(100, np.full((20000, 3), 1 / 3))
    with pytest.raises(ValueError, match=r"u asks for a result of .* numbers in the levels, above the limit"):
        triangular.de_casteljau(np.zeros(triangular.count(30)), np.full((20000, 3), 1 / 3))
    with pytest.raises(ValueError, match=r"times asks for about .* exact \(Fraction\)"):
        triangular.apply_operator(fractions([1, 2, 3, 4, 5, 6]), 10**6)
    with pytest.raises(ValueError, match=r"net asks for about .* operations, above the limit"):
        triangular.restrict(np.zeros(triangular.count(200)), np.eye(3))


def test_far_outside_overflows_with_a_message():
    with pytest.raises(ValueError, match=r"u is too far outside the triangle for this patch of degree 200"):
        triangular.evaluate(np.ones(triangular.count(200)), [1e300, -1e300, 1.0])
    with pytest.raises(ValueError, match=r"u is too far outside the triangle for de Casteljau"):
        triangular.de_casteljau(np.arange(float(triangular.count(60))), [1e300, -1e300, 1.0])


def test_no_result_aliases_the_input():
    b = random_float_net(2, rng(20))
    keep = b.copy()
    for out in (triangular.elevate(b, 0), triangular.restrict(b, np.eye(3)), triangular.de_casteljau(b, [1, 0, 0])[0],
                triangular.corners(b), triangular.boundary_curves(b)[0], triangular.apply_operator(b, 0)):
        out[...] = 7
    assert np.array_equal(b, keep)
