"""Every claim of Chang's Chapter 5 (Bézier triangular patches) that cagd supports, checked by computation.

Test names carry the IDs of ../shared/CONTENT.md (C5.1 ... C5.T5.3). Where the source is
exact the check is exact, in Fractions, against references computed here from the definitions
(``triangle_reference``: the trinomial sum, never cagd's own evaluation).
"""

from __future__ import annotations

import math
from fractions import Fraction

import numpy as np
import pytest

import triangle_reference as ref
from triangle_reference import fractions
from cagd import barycentric, bernstein, triangular

F = Fraction


def rng(offset: int = 0):
    return np.random.default_rng(5000 + offset)


def twice_area(a, b, c) -> Fraction:
    """Twice the signed area of abc, from the cross product of two edges."""
    return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])


#: A triangle with exact vertices, counter-clockwise, not right-angled or symmetric.
T = fractions([[0, 0], [5, 1], [2, 4]])


# ---------------------------------------------------------------------------------------------
# C5.1 area coordinates
# ---------------------------------------------------------------------------------------------


def test_C5_1_area_coordinates_are_ratios_of_signed_areas():
    r = rng(1)
    points = fractions(r.integers(-30, 31, size=(40, 2)).tolist()) / 3
    u = barycentric.coordinates(T, points)
    whole = twice_area(*T)
    for p, row in zip(points, u):
        expected = [twice_area(p, T[1], T[2]) / whole, twice_area(T[0], p, T[2]) / whole, twice_area(T[0], T[1], p) / whole]
        assert row.tolist() == expected  # (1)
        assert sum(row) == 1  # (2): true for every point of the plane
        inside = all(x >= 0 for x in row)
        # inside the closed triangle iff the three small areas add up without sign changes
        assert inside == (abs(twice_area(p, T[1], T[2])) + abs(twice_area(T[0], p, T[2])) + abs(twice_area(T[0], T[1], p)) == whole)
    assert barycentric.coordinates(T, T).tolist() == np.eye(3, dtype=int).tolist()
    # on the edge T2T3, u1 = 0, etc.
    assert barycentric.coordinates(T, (T[1] + T[2]) / 2)[0] == 0


def test_C5_1_parallelogram_point_has_coordinates_minus1_1_1():
    # fig. 5.2: T1 T2 P T3 a parallelogram, P = T2 + T3 - T1
    p = T[1] + T[2] - T[0]
    assert barycentric.coordinates(T, p).tolist() == [-1, 1, 1]


def test_C5_1_seven_sign_regions():
    # fig. 5.3: the signs of (u1, u2, u3) take exactly 7 patterns over the plane
    xs = np.linspace(-12, 16, 113)
    grid = np.stack(np.meshgrid(xs, xs), axis=-1).reshape(-1, 2)
    u = barycentric.coordinates(T.astype(float), grid)
    keep = np.all(np.abs(u) > 1e-9, axis=1)  # off the three lines
    patterns = {tuple(s) for s in np.sign(u[keep]).astype(int).tolist()}
    assert patterns == set(barycentric.REGION_SIGNS)
    assert (-1, -1, -1) not in patterns
    regions = barycentric.region(u[keep])
    for r, pattern in enumerate(barycentric.REGION_SIGNS):
        assert np.all(np.sign(u[keep][regions == r]) == pattern)
        assert np.any(regions == r)
    # the names: beyond vertex T_a is the cone opposite the triangle at T_a (only u_a > 0),
    # beyond edge T_b T_c the region across that edge (only u_a < 0)
    for a in range(3):
        b, c = (a + 1) % 3, (a + 2) % 3
        beyond_vertex = 2 * T[a] - (T[b] + T[c]) / 2
        across_edge = T[b] + T[c] - T[a]
        edge = f"beyond edge T{b + 1}T{c + 1}"  # T2T3, T3T1, T1T2
        assert barycentric.REGIONS[int(barycentric.region(barycentric.coordinates(T, beyond_vertex)))] == f"beyond vertex T{a + 1}"
        assert barycentric.REGIONS[int(barycentric.region(barycentric.coordinates(T, across_edge)))] == edge
        assert barycentric.REGION_SIGNS[barycentric.REGIONS.index(f"beyond vertex T{a + 1}")] == tuple(1 if x == a else -1 for x in range(3))
        assert barycentric.REGION_SIGNS[barycentric.REGIONS.index(edge)] == tuple(-1 if x == a else 1 for x in range(3))
    assert barycentric.REGIONS[int(barycentric.region(barycentric.coordinates(T, T.sum(axis=0) / 3)))] == "inside"


def test_C5_1_cartesian_to_area_coordinates_formula_3_and_back_4():
    # (3), missing from the OCR text, restored: u1 = ((x2 - x)(y3 - y) - (x3 - x)(y2 - y)) / D, ...
    (x1, y1), (x2, y2), (x3, y3) = T
    D = (x2 - x1) * (y3 - y1) - (x3 - x1) * (y2 - y1)
    r = rng(2)
    for x, y in (fractions(r.integers(-20, 21, size=2).tolist()) / 7 for _ in range(20)):
        u1 = ((x2 - x) * (y3 - y) - (x3 - x) * (y2 - y)) / D
        u2 = ((x3 - x) * (y1 - y) - (x1 - x) * (y3 - y)) / D
        u3 = ((x1 - x) * (y2 - y) - (x2 - x) * (y1 - y)) / D
        assert barycentric.coordinates(T, fractions([x, y])).tolist() == [u1, u2, u3]
        # (4): x = sum u_i x_i, y = sum u_i y_i
        assert barycentric.to_cartesian(T, fractions([u1, u2, u3])).tolist() == [x, y]
        assert [u1 * x1 + u2 * x2 + u3 * x3, u1 * y1 + u2 * y2 + u3 * y3] == [x, y]


def test_C5_1_proof_of_4_cross_products_with_the_corrected_sign():
    # the proof of (4) crosses (6) with PT1: PT2 x PT1 = -2 [T1 T2 P] k, and PT3 x PT1 = +2 [T1 P T3] k
    # (Chang prints -2 for the second, which would give -l2 u3 - l3 u2 = 0 instead of his (correct)
    # conclusion -l2 u3 + l3 u2 = 0)
    r = rng(30)
    for _ in range(20):
        p = fractions(r.integers(-9, 10, size=2).tolist()) / 2
        pt1, pt2, pt3 = T[0] - p, T[1] - p, T[2] - p
        cross = lambda a, b: a[0] * b[1] - a[1] * b[0]  # noqa: E731  (the k-component)
        assert cross(pt2, pt1) == -twice_area(T[0], T[1], p)
        assert cross(pt3, pt1) == +twice_area(T[0], p, T[2])
        u = barycentric.coordinates(T, p)
        lam = u  # the weights of (5) are the area coordinates
        assert lam[1] * cross(pt2, pt1) + lam[2] * cross(pt3, pt1) == 0  # (7)
        assert -lam[1] * u[2] + lam[2] * u[1] == 0


def test_C5_1_change_of_coordinate_triangle_8_9():
    Q = fractions([[1, 1], [4, 0], [3, 3]])  # another triangle, overlapping T
    q = barycentric.coordinates(T, Q)  # row i: the coordinates u^i of Q_i w.r.t. T
    r = rng(3)
    for _ in range(20):
        v = fractions(ref.random_point(r, inside=False))
        p = barycentric.to_cartesian(Q, v)  # the point with coordinates v w.r.t. Q
        u = barycentric.coordinates(T, p)
        assert barycentric.change_triangle(v, q).tolist() == u.tolist()
        assert [sum(q[i][j] * v[i] for i in range(3)) for j in range(3)] == u.tolist()  # (8)
        assert (v @ q).tolist() == u.tolist()  # (9), the matrix form
        assert barycentric.relative_coordinates(u, q).tolist() == v.tolist()


# ---------------------------------------------------------------------------------------------
# C5.2 the trinomial basis, the patch, S_n(T), nodes, B-net
# ---------------------------------------------------------------------------------------------


def test_C5_2_trinomial_theorem_10():
    a, b, c = F(2, 3), F(-5, 7), F(3, 11)
    for n in range(9):
        terms = [ref.trinomial(n, *t) * a**t[0] * b**t[1] * c**t[2] for t in ref.triples(n)]
        assert sum(terms) == (a + b + c) ** n
        assert len(terms) == (n + 1) * (n + 2) // 2 == triangular.count(n)


def test_C5_2_basis_is_nonnegative_and_a_partition_of_unity():
    r = rng(4)
    for n in range(7):
        for _ in range(5):
            u = ref.random_point(r)
            row = triangular.basis_matrix(n, fractions(u))
            assert all(x >= 0 for x in row) and sum(row) == 1
            assert row.tolist() == [ref.basis(n, *t, u) for t in ref.triples(n)]
        outside = ref.random_point(r, inside=False)
        assert sum(triangular.basis_matrix(n, fractions(outside))) == 1  # the sum is 1 everywhere


def test_C5_2_basis_is_a_basis_of_the_polynomials_of_degree_n():
    # the (n+1)(n+2)/2 basis functions are linearly independent: their matrix at the nodes is invertible
    for n in range(1, 9):
        m = triangular.basis_matrix(n, triangular.nodes(n))
        assert np.linalg.matrix_rank(m) == triangular.count(n)


def test_C5_2_nodes_and_the_subdivision_S_n():
    for n in range(1, 7):
        nodes = triangular.nodes(n, exact=True)
        assert [tuple(p) for p in nodes.tolist()] == [(F(i, n), F(j, n), F(k, n)) for i, j, k in ref.triples(n)]
        xy = triangular.nodes(n, T, exact=True)
        # n^2 congruent sub-triangles of area [T]/n^2 (fig. 5.4)
        tiles = triangular.subtriangles(n)
        assert len(tiles) == n * n
        assert {twice_area(*xy[t]) for t in tiles} == {twice_area(*T) / n**2}
        # the B-net's control points sit over the nodes
        net = ref.flat(ref.random_net(n, rng(n)), n)
        points = triangular.control_points(net, T)
        assert points[:, :2].tolist() == xy.tolist() and points[:, 2].tolist() == net.tolist()


# ---------------------------------------------------------------------------------------------
# C5.3 shift operators, corners, boundary curves, tangent planes at corners, hull, examples
# ---------------------------------------------------------------------------------------------


def shift_step(net: dict, u) -> dict:
    """(u1 E1 + u2 E2 + u3 E3) applied to a net of degree m: a net of degree m - 1."""
    m = sum(next(iter(net)))
    return {
        (i, j, k): u[0] * net[(i + 1, j, k)] + u[1] * net[(i, j + 1, k)] + u[2] * net[(i, j, k + 1)]
        for i, j, k in ref.triples(m - 1)
    }


def test_C5_3_shift_operator_form_12():
    r = rng(5)
    for n in range(1, 6):
        net = ref.random_net(n, r)
        u = ref.random_point(r, inside=False)
        level = net
        for _ in range(n):
            level = shift_step(level, u)
        assert level[(0, 0, 0)] == ref.patch(net, u)  # (u1E1 + u2E2 + u3E3)^n b_000 = B^n(u)
        assert triangular.evaluate(ref.flat(net, n), fractions(u)) == ref.patch(net, u)


def test_C5_3_corner_interpolation_13():
    r = rng(6)
    for n in range(0, 7):
        net = ref.random_net(n, r, d=3)
        b = ref.flat(net, n)
        values = triangular.evaluate(b, fractions(np.eye(3, dtype=int).tolist()))
        assert values.tolist() == [list(net[(n, 0, 0)]), list(net[(0, n, 0)]), list(net[(0, 0, n)])]
        assert triangular.corners(b).tolist() == values.tolist()


def test_C5_3_boundary_curves_are_the_bezier_curves_of_the_boundary_rows():
    r = rng(7)
    for n in range(1, 7):
        net = ref.random_net(n, r)
        b = ref.flat(net, n)
        for u2 in (F(0), F(1, 3), F(5, 8), F(1), F(3, 2)):
            # Chang: B^n(0, u2, 1 - u2) = sum_i b_0,i,n-i B_i^n(u2)
            chang = sum(net[(0, i, n - i)] * math.comb(n, i) * u2**i * (1 - u2) ** (n - i) for i in range(n + 1))
            assert triangular.evaluate(b, fractions([0, u2, 1 - u2])) == chang
        t12, t23, t31 = triangular.boundary_curves(b)
        assert t23[::-1].tolist() == [net[(0, i, n - i)] for i in range(n + 1)]
        assert t12.tolist() == [net[(n - m, m, 0)] for m in range(n + 1)]
        assert t31.tolist() == [net[(m, 0, n - m)] for m in range(n + 1)]
        t = F(2, 7)
        assert bernstein.de_casteljau(t12, t)[-1][0] == ref.patch(net, (1 - t, t, 0))


def test_C5_3_tangent_planes_at_the_corners_fig_5_6():
    # the corner triangle of the B-net spans the tangent plane at the corner
    r = rng(8)
    for n in range(1, 6):
        net = ref.random_net(n, r)
        b = ref.flat(net, n)
        xy = triangular.nodes(n, T, exact=True)
        for corner, (a, c, e) in enumerate(((n, 0, 0), (0, n, 0), (0, 0, n))):
            others = [t for t in ref.triples(n) if sum(abs(x - y) for x, y in zip(t, (a, c, e))) == 2]
            assert len(others) == 2
            pts = [(xy[triangular.index(*t, n)], net[t]) for t in [(a, c, e)] + others]
            # the plane z = g . X + h through the three control points
            (p0, z0), (p1, z1), (p2, z2) = pts
            det = twice_area(p0, p1, p2)
            gx = ((z1 - z0) * (p2[1] - p0[1]) - (z2 - z0) * (p1[1] - p0[1])) / det
            gy = ((p1[0] - p0[0]) * (z2 - z0) - (p2[0] - p0[0]) * (z1 - z0)) / det
            u = fractions(np.eye(3, dtype=int)[corner].tolist())
            assert triangular.gradient(b, u, T).tolist() == [gx, gy]
            assert triangular.tangent_points(b, u).tolist() == [net[t] for t in sorted([(a, c, e)] + others, reverse=True)]


def test_C5_3_convex_hull_property_and_positivity():
    r = rng(9)
    u = np.random.default_rng(1).dirichlet([1, 1, 1], size=400)
    for n in (2, 4, 7):
        b = r.uniform(-1, 1, (triangular.count(n), 3))
        values = triangular.evaluate(b, u)
        for w in r.normal(size=(50, 3)):  # every supporting half-space of the hull contains the patch
            assert np.max(values @ w) <= np.max(b @ w) + 1e-12
        positive = r.uniform(0.1, 1, triangular.count(n))
        assert np.all(triangular.evaluate(positive, u) > 0)  # a positive B-net gives a positive patch


def test_C5_3_example_n1_is_the_plane_of_the_corners():
    b = fractions([3, -2, 5])
    r = rng(10)
    for _ in range(10):
        u = ref.random_point(r, inside=False)
        assert triangular.evaluate(b, fractions(u)) == u[0] * 3 - 2 * u[1] + 5 * u[2]
        assert triangular.net_deviation(b) == 0  # the patch and its B-net coincide


def test_C5_3_example_n2_matrix_form_14():
    r = rng(11)
    net = ref.random_net(2, r)
    A = triangular.quadratic_form(ref.flat(net, 2))
    assert A.tolist() == [
        [net[(2, 0, 0)], net[(1, 1, 0)], net[(1, 0, 1)]],
        [net[(1, 1, 0)], net[(0, 2, 0)], net[(0, 1, 1)]],
        [net[(1, 0, 1)], net[(0, 1, 1)], net[(0, 0, 2)]],
    ]
    for _ in range(10):
        u = fractions(ref.random_point(r, inside=False))
        assert u @ A @ u == ref.patch(net, u)


# ---------------------------------------------------------------------------------------------
# C5.T5.1 de Casteljau on the triangle, the tangent plane from the last level, 119/64
# ---------------------------------------------------------------------------------------------

CHANG_EXAMPLE = {
    (3, 0, 0): 1, (2, 1, 0): 0, (2, 0, 1): 0, (1, 2, 0): -1, (1, 1, 1): 2,
    (1, 0, 2): 3, (0, 3, 0): 1, (0, 2, 1): 4, (0, 1, 2): 3, (0, 0, 3): 0,
}


def test_C5_T5_1_de_casteljau_119_over_64():
    p = (F(1, 4), F(1, 4), F(1, 2))
    expected = ref.patch({t: F(b) for t, b in CHANG_EXAMPLE.items()}, p)  # the trinomial sum
    assert expected == F(119, 64)
    b = fractions(ref.flat(CHANG_EXAMPLE, 3).tolist())
    levels = triangular.de_casteljau(b, fractions(p))
    assert levels[-1].tolist() == [F(119, 64)]
    assert triangular.evaluate(b, fractions(p)) == F(119, 64)
    assert triangular.evaluate(b.astype(float), [0.25, 0.25, 0.5]) == 119 / 64  # exact in binary
    # every level is (16) applied to the one before, written out here from the definition
    level = dict(CHANG_EXAMPLE)
    for computed in levels[1:]:
        level = shift_step(level, p)
        assert computed.tolist() == ref.flat(level, sum(next(iter(level)))).tolist()


def test_C5_T5_1_tangent_plane_from_the_last_level_fig_5_7():
    # the three points of level n - 1 span the tangent plane: n (q_a - q_b) is the derivative along T_a - T_b
    r = rng(12)
    for n in range(1, 7):
        net = ref.random_net(n, r)
        u = ref.random_point(r, inside=False)
        q = triangular.tangent_points(ref.flat(net, n), fractions(u))
        for a, b in ((0, 1), (1, 2), (0, 2)):
            assert n * (q[a] - q[b]) == ref.directional_derivative(net, u, a, b)
    # in R^3: the normal from the last level is normal to both partial derivatives
    b = rng(13).uniform(-1, 1, (triangular.count(5), 3))
    u = np.array([0.2, 0.5, 0.3])
    point, normal = triangular.tangent_plane(b, u)
    h = 1e-6
    for step in ([h, 0, -h], [0, h, -h]):
        partial = (triangular.evaluate(b, u + step) - triangular.evaluate(b, u - np.array(step))) / (2 * h)
        assert abs(partial @ normal) < 1e-8


def test_C5_T5_1_tangent_plane_matches_the_chang_example_gradient():
    # B^3 of the example over the triangle (1,0), (0,1), (0,0): the gradient at P is the exact derivative
    chang = fractions([[1, 0], [0, 1], [0, 0]])
    b = fractions(ref.flat(CHANG_EXAMPLE, 3).tolist())
    p = (F(1, 4), F(1, 4), F(1, 2))
    net = {t: F(v) for t, v in CHANG_EXAMPLE.items()}
    g = triangular.gradient(b, fractions(p), chang)
    # x = u1, y = u2 (u3 = 1 - x - y): d/dx = d/du1 - d/du3, d/dy = d/du2 - d/du3
    assert g.tolist() == [ref.directional_derivative(net, p, 0, 2), ref.directional_derivative(net, p, 1, 2)]


# ---------------------------------------------------------------------------------------------
# C5.T5.2 subdivision at a point, and onto any triangle
# ---------------------------------------------------------------------------------------------


def test_C5_T5_2_subdivision_into_three_patches_fig_5_8():
    r = rng(14)
    e = fractions(np.eye(3, dtype=int).tolist())
    for n in range(1, 6):
        net = ref.random_net(n, r, d=2)
        b = ref.flat(net, n)
        p = fractions(ref.random_point(r))
        pieces = triangular.subdivide(b, p)
        for piece, q in zip(pieces, ([p, e[1], e[2]], [e[0], p, e[2]], [e[0], e[1], p])):
            for _ in range(4):
                v = ref.random_point(r, inside=False)
                # the piece at v (coordinates w.r.t. its triangle) is the patch at the same point
                u = [sum(q[i][j] * v[i] for i in range(3)) for j in range(3)]
                assert ref.patch(ref.unflat([tuple(x) for x in piece.tolist()], n), v) == ref.patch(net, u)
        # (19): the pieces are by-products of de Casteljau at P
        levels = triangular.de_casteljau(b, p)
        for t, row in zip(ref.triples(n), pieces[0].tolist()):
            i, j, k = t
            assert row == levels[i][triangular.index(0, j, k, n - i)].tolist()
        # all three meet at P with the value B^n(P)
        value = levels[-1][0].tolist()
        assert pieces[0][0].tolist() == pieces[1][triangular.index(0, n, 0, n)].tolist() == pieces[2][-1].tolist() == value


def test_C5_T5_2_subdivision_at_a_point_outside_is_still_the_same_polynomial():
    r = rng(15)
    net = ref.random_net(3, r)
    p = fractions(ref.random_point(r, inside=False))
    piece = triangular.subdivide(ref.flat(net, 3), p)[0]
    v = ref.random_point(r)
    u = [p[j] * v[0] + (v[1] if j == 1 else 0) + (v[2] if j == 2 else 0) for j in range(3)]
    assert ref.patch(ref.unflat(piece.tolist(), 3), v) == ref.patch(net, u)


def test_C5_T5_2_general_subdivision_onto_any_triangle_chang_davis_1984():
    r = rng(16)
    for n in range(1, 6):
        net = ref.random_net(n, r)
        b = ref.flat(net, n)
        Q = fractions(r.integers(-6, 12, size=(3, 2)).tolist()) / 2
        if twice_area(*Q) == 0:
            continue
        c = triangular.restrict(b, Q, T)  # the net over Q of the same polynomial
        for _ in range(5):
            v = ref.random_point(r, inside=False)
            xy = [sum(v[i] * Q[i][a] for i in range(3)) for a in range(2)]
            assert ref.patch(ref.unflat(c.tolist(), n), v) == ref.patch(net, barycentric.coordinates(T, fractions(xy)).tolist())


# ---------------------------------------------------------------------------------------------
# C5.4 degree elevation (23), m-fold (24)
# ---------------------------------------------------------------------------------------------


def elevate_reference(net: dict) -> dict:
    """(23) written out: b*_ijk = (i b_(i-1)jk + j b_i(j-1)k + k b_ij(k-1)) / (n + 1), zero for negative indices."""
    n = sum(next(iter(net)))
    get = lambda i, j, k: net.get((i, j, k), 0)  # noqa: E731
    return {(i, j, k): (i * get(i - 1, j, k) + j * get(i, j - 1, k) + k * get(i, j, k - 1)) / F(n + 1) for i, j, k in ref.triples(n + 1)}


def test_C5_4_degree_elevation_23():
    r = rng(17)
    for n in range(0, 7):
        net = ref.random_net(n, r)
        e = triangular.elevate(ref.flat(net, n))
        expected = elevate_reference(net)
        assert e.tolist() == ref.flat(expected, n + 1).tolist()
        for _ in range(5):
            u = ref.random_point(r, inside=False)
            assert ref.patch(expected, u) == ref.patch(net, u)  # (21)-(22): the same patch


def test_C5_4_m_fold_closed_form_24():
    r = rng(18)
    for n, m in ((1, 4), (2, 3), (3, 5), (4, 6)):
        net = ref.random_net(n, r)
        # (24) written out from the binomials
        expected = {
            (a, b, c): F(math.factorial(m) * math.factorial(n), math.factorial(m + n))
            * sum(net[(i, j, k)] * math.comb(a, i) * math.comb(b, j) * math.comb(c, k) for i, j, k in ref.triples(n))
            for a, b, c in ref.triples(n + m)
        }
        repeated = net
        for _ in range(m):
            repeated = elevate_reference(repeated)
        assert expected == repeated
        assert triangular.elevate_closed_form(ref.flat(net, n), m).tolist() == ref.flat(expected, n + m).tolist()
        assert triangular.elevate(ref.flat(net, n), m).tolist() == ref.flat(expected, n + m).tolist()


def test_C5_4_elevation_bounds_of_proof_25():
    # 1/(m+n)^n <= m!/(m+n)! < 1/m^n, the inequalities of the proof of C5.T5.3
    for n in range(1, 6):
        for m in range(1, 30):
            assert F(1, (m + n) ** n) <= F(math.factorial(m), math.factorial(m + n)) < F(1, m**n)


# ---------------------------------------------------------------------------------------------
# C5.T5.3 (Farin 1979) elevated B-nets converge to the patch
# ---------------------------------------------------------------------------------------------


def test_C5_T5_3_elevated_nets_converge_like_C_over_r_figs_5_9_to_5_12():
    # a degree-4 patch, nets elevated to degree 10, 20, 30 (the figures) and further
    r = rng(19)
    net = ref.flat(ref.random_net(4, r, denominator=5), 4)
    base = float(triangular.net_deviation(net))
    deviations = {}
    for target in (10, 20, 30, 40):
        e = triangular.elevate(net, target - 4)
        dev = triangular.net_deviation(e)
        assert isinstance(dev, Fraction)  # exact
        deviations[target] = float(dev)
    assert base > deviations[10] > deviations[20] > deviations[30] > deviations[40] > 0
    # distance ~ C / r: doubling the degree about halves the distance, ever more closely
    assert 0.35 < deviations[20] / deviations[10] < 0.5
    assert 0.42 < deviations[40] / deviations[20] < 0.5
    c = [deviations[k] * k for k in (10, 20, 30, 40)]
    assert all(x > y for x, y in zip(c, c[1:]))  # r * distance decreases to C
    assert max(c[1:]) / min(c[1:]) < 1.1


def test_C5_T5_3_limit_of_the_elevated_coefficients_is_the_patch():
    # b_rst^(m) -> B^n(u) when (r, s, t)/(m + n) -> u: follow the node nearest u = (1/5, 3/10, 1/2)
    r = rng(20)
    net = ref.random_net(3, r)
    b = ref.flat(net, 3)
    u = (F(1, 5), F(3, 10), F(1, 2))
    value = ref.patch(net, u)
    errors = []
    for total in (10, 40, 160):
        e = triangular.elevate_closed_form(b, total - 3)
        node = (int(u[0] * total), int(u[1] * total), total - int(u[0] * total) - int(u[1] * total))
        errors.append(abs(float(e[triangular.index(*node, total)] - value)))
    assert errors[0] > errors[1] > errors[2]
    assert errors[2] < errors[0] / 8


@pytest.mark.parametrize("n", [2, 5])
def test_C5_T5_3_elevation_on_floats_converges_too(n):
    b = rng(21 + n).uniform(-1, 1, triangular.count(n))
    devs = [triangular.net_deviation(triangular.elevate(b, k)) for k in (5, 10, 20, 40)]
    assert all(x > y for x, y in zip(devs, devs[1:]))
