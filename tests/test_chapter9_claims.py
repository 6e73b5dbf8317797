"""Every claim of Chang's Chapter 9 (Coons surfaces), checked by computation.

Test names carry the IDs of ../shared/CONTENT.md (C9.1 ... C9.8). The references are written
here from the definitions and never reuse what they check: a polynomial surface is the double
Bernstein sum written out (``surface``), its partial derivatives come from the differences of
its net written out, boundary data are read off such a surface, the Hermite bases are the
closed forms in the power basis, and the 16 corner quantities of a bicubic patch are the Hermite
data of its boundary curves. Where the source is exact the check is exact, in Fractions, at
random rational parameters.
"""

from __future__ import annotations

import math
from fractions import Fraction

import numpy as np
import pytest

from cagd import coons, tensor

F = Fraction


def rng(offset: int = 0):
    return np.random.default_rng(9000 + offset)


# ---------------------------------------------------------------------------------------------
# References (from the definitions)
# ---------------------------------------------------------------------------------------------


def bern(n: int, i: int, t):
    return math.comb(n, i) * t ** i * (1 - t) ** (n - i)


def random_net(m: int, n: int, d: int = 3, offset: int = 0) -> np.ndarray:
    """A random exact net of degree (m, n) in R^d: small integers over 4."""
    values = rng(offset).integers(-8, 9, size=(m + 1, n + 1, d))
    return np.array([[[F(int(x), 4) for x in p] for p in row] for row in values], dtype=object)


def diff_net(b: np.ndarray, i: int, j: int) -> np.ndarray:
    """The net of ∂u^i ∂v^j written out: m!/(m-i)! n!/(n-j)! times the mixed differences."""
    m, n = b.shape[0] - 1, b.shape[1] - 1
    out = b
    for _ in range(i):
        out = out[1:] - out[:-1]
    for _ in range(j):
        out = out[:, 1:] - out[:, :-1]
    return out * (math.perm(m, i) * math.perm(n, j))


def surface(b: np.ndarray, u, v, i: int = 0, j: int = 0) -> np.ndarray:
    """∂u^i ∂v^j of the tensor-product polynomial surface of net b at one point: the double sum."""
    c = diff_net(b, i, j)
    p, q = c.shape[0] - 1, c.shape[1] - 1
    total = 0 * c[0, 0]
    for a in range(p + 1):
        for e in range(q + 1):
            total = total + bern(p, a, u) * bern(q, e, v) * c[a, e]
    return total


def curve_points(values_at_nodes, degree: int) -> np.ndarray:
    """Bézier control points of the polynomial curve of this degree through values at the
    nodes k/degree (an exact linear solve), so boundary data can be read off a surface."""
    nodes = [F(k, degree) for k in range(degree + 1)]
    A = [[bern(degree, i, t) for i in range(degree + 1)] for t in nodes]
    return solve(A, values_at_nodes)


def solve(A, B) -> np.ndarray:
    """Gauss-Jordan elimination in Fractions: A x = B, B of shape (n, d)."""
    n = len(A)
    M = [list(A[r]) + list(B[r]) for r in range(n)]
    for c in range(n):
        p = next(r for r in range(c, n) if M[r][c] != 0)
        M[c], M[p] = M[p], M[c]
        M[c] = [x / M[c][c] for x in M[c]]
        for r in range(n):
            if r != c and M[r][c] != 0:
                M[r] = [x - M[r][c] * y for x, y in zip(M[r], M[c])]
    return np.array([row[n:] for row in M], dtype=object)


def data_of(b: np.ndarray, order: int) -> coons.CoonsData:
    """Coons' boundary data of order k of the polynomial surface with net b: the curves
    r(u, 0), r(u, 1), r(0, v), r(1, v) and their cross derivatives up to order k."""
    m, n = b.shape[0] - 1, b.shape[1] - 1
    sides = {}
    for side in ("u0", "u1", "0v", "1v"):
        members = []
        for j in range(order + 1):
            if side[0] == "u":
                e = F(int(side[1]))
                members.append(curve_points([surface(b, F(k, m), e, 0, j) for k in range(m + 1)], m))
            else:
                e = F(int(side[0]))
                members.append(curve_points([surface(b, e, F(k, n), j, 0) for k in range(n + 1)], n))
        sides[side] = members
    return coons.CoonsData(sides["u0"], sides["u1"], sides["0v"], sides["1v"])


def bezier(points: np.ndarray, t):
    n = points.shape[0] - 1
    return sum(bern(n, i, t) * points[i] for i in range(n + 1))


def random_fractions(k: int, offset: int = 0) -> list[Fraction]:
    return [F(int(a), 97) for a in rng(offset).integers(0, 98, size=k)]


def power(coefficients, t):
    return sum(c * t ** i for i, c in enumerate(coefficients))


# ---------------------------------------------------------------------------------------------
# C9.1 parametric surfaces: the plane and the unit sphere
# ---------------------------------------------------------------------------------------------


def test_C9_1_plane_has_the_normal_a_cross_b_everywhere():
    a, b, c = [F(1), F(2), F(-1)], [F(0), F(1), F(3)], [F(5), F(-2), F(1, 2)]
    u, v = random_fractions(4, 1), random_fractions(3, 2)
    r = coons.plane(a, b, c, u, v)
    for i, x in enumerate(u):
        for j, y in enumerate(v):
            assert list(r[i, j]) == [a[k] * x + b[k] * y + c[k] for k in range(3)]
    # r_u = a and r_v = b (differences of the affine map, exact), so the normal is a x b
    ru = coons.plane(a, b, c, [1], [0])[0, 0] - coons.plane(a, b, c, [0], [0])[0, 0]
    rv = coons.plane(a, b, c, [0], [1])[0, 0] - coons.plane(a, b, c, [0], [0])[0, 0]
    axb = [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
    assert list(coons.normal(ru, rv)) == axb == [7, -3, 1]
    assert list(r[0, 0]) != list(c) or (u[0], v[0]) == (0, 0)


def test_C9_1_unit_sphere_points_partials_normal_and_its_u_and_v_lines():
    u, v = np.linspace(0.1, math.pi - 0.1, 7), np.linspace(0, 2 * math.pi, 9)
    r = coons.sphere(u, v)
    np.testing.assert_allclose(np.linalg.norm(r, axis=-1), 1, atol=1e-15)
    ru, rv = coons.sphere_partials(u, v)
    h = 1e-6
    np.testing.assert_allclose(ru, (coons.sphere(u + h, v) - coons.sphere(u - h, v)) / (2 * h), atol=1e-8)
    np.testing.assert_allclose(rv, (coons.sphere(u, v + h) - coons.sphere(u, v - h)) / (2 * h), atol=1e-8)
    # the normal r_u x r_v is sin(u) r: outward, and zero at the poles
    n = coons.normal(ru, rv)
    np.testing.assert_allclose(n, np.sin(u)[:, None, None] * r, atol=1e-14)
    assert np.allclose(coons.normal(*coons.sphere_partials([0.0, math.pi], v)), 0)
    # a u-line (v fixed) lies in a plane through the z-axis (a meridian, "经线"); a v-line
    # (u fixed) at constant height z = cos u (a circle of latitude, "纬线"): the source has the
    # two names the other way round (a footnote of the page)
    for j, y in enumerate(v):
        np.testing.assert_allclose(r[:, j, 0] * math.sin(y) - r[:, j, 1] * math.cos(y), 0, atol=1e-15)
    for i, x in enumerate(u):
        np.testing.assert_allclose(r[i, :, 2], math.cos(x), atol=1e-15)
    # on the unit square: u' = u/π, v' = v/(2π), as Chang rescales the example
    np.testing.assert_allclose(coons.sphere([math.pi * 0.5], [2 * math.pi * 0.25])[0, 0], [0, 1, 0], atol=1e-15)


# ---------------------------------------------------------------------------------------------
# C9.2 Coons' notation
# ---------------------------------------------------------------------------------------------


def test_C9_2_two_letter_names_are_the_boundary_curves_corners_slopes_curvatures_and_twists():
    b = random_net(4, 3, offset=3)
    data = data_of(b, 2)
    t = random_fractions(3, 4)
    for x in t:
        assert list(bezier(data["u0"], x)) == list(surface(b, x, F(0)))
        assert list(bezier(data["1v"], x)) == list(surface(b, F(1), x))
        assert list(bezier(data["u1_v"], x)) == list(surface(b, x, F(1), 0, 1))  # a boundary slope
        assert list(bezier(data["0v_u"], x)) == list(surface(b, F(0), x, 1, 0))
        assert list(bezier(data["u0_vv"], x)) == list(surface(b, x, F(0), 0, 2))  # a boundary "curvature"
        assert list(bezier(data["1v_uu"], x)) == list(surface(b, F(1), x, 2, 0))
        assert list(data.curve("u1_v", [x])[0]) == list(surface(b, x, F(1), 0, 1))
    m, n = 4, 3
    for a in (0, 1):
        for e in (0, 1):
            corner = f"{a}{e}"
            assert list(data[corner]) == list(b[a * m, e * n])  # the corner points 00, 01, 10, 11
            for name, (i, j) in (("_u", (1, 0)), ("_v", (0, 1)), ("_uv", (1, 1)), ("_uuv", (2, 1)),
                                 ("_uuvv", (2, 2))):
                assert list(data[corner + name]) == list(surface(b, F(a), F(e), i, j)), corner + name
    # the twist at 00 from the net: m n (b00 - b10 - b01 + b11)
    assert list(data["00_uv"]) == list(m * n * (b[0, 0] - b[1, 0] - b[0, 1] + b[1, 1]))


def test_C9_2_sides_that_do_not_meet_at_a_corner_are_refused_by_name():
    b = random_net(3, 3, offset=5)
    good = data_of(b, 1)
    sides = {s: [good[s], good[s + ("_v" if s[0] == "u" else "_u")]] for s in ("u0", "u1", "0v", "1v")}
    broken = [p.copy() for p in sides["1v"]]
    broken[0][3] = broken[0][3] + 1  # 1v no longer ends at the corner 11
    with pytest.raises(ValueError, match="corner 11"):
        coons.CoonsData(sides["u0"], sides["u1"], sides["0v"], broken)
    twisted = [p.copy() for p in sides["0v"]]
    twisted[1][1] = twisted[1][1] + 1  # 0v_u has another derivative at 00: the twist 00_uv disagrees
    with pytest.raises(ValueError, match="00_uv"):
        coons.CoonsData(sides["u0"], sides["u1"], twisted, sides["1v"])


# ---------------------------------------------------------------------------------------------
# C9.3 the ruled surface, the bilinearly blended patch (7) and its matrix form (8)
# ---------------------------------------------------------------------------------------------


def test_C9_3_ruled_surface_takes_two_curves_and_its_v_lines_are_straight():
    b = random_net(3, 3, offset=6)
    u0 = np.array([b[i, 0] for i in range(4)], dtype=object)
    u1 = np.array([b[i, 3] for i in range(4)], dtype=object)
    u, v = random_fractions(4, 7), random_fractions(5, 8)
    r = coons.ruled(u0, u1, u, [F(0), F(1)] + v)
    for i, x in enumerate(u):
        assert list(r[i, 0]) == list(bezier(u0, x)) and list(r[i, 1]) == list(bezier(u1, x))
        for j, y in enumerate(v):  # on the segment from u0(u) to u1(u)
            assert list(r[i, j + 2]) == list((1 - y) * bezier(u0, x) + y * bezier(u1, x))
    # its other pair of boundaries are the straight segments (1 - v) 00 + v 01, (1 - v) 10 + v 11
    r = coons.ruled(u0, u1, [F(0), F(1)], v)
    for j, y in enumerate(v):
        assert list(r[0, j]) == list((1 - y) * u0[0] + y * u1[0])
        assert list(r[1, j]) == list((1 - y) * u0[3] + y * u1[3])


def test_C9_3_bilinear_coons_patch_interpolates_four_random_curves_transfinitely():
    for offset in range(3):
        b = random_net(5, 4, offset=10 + offset)  # the boundaries of a random quintic-by-quartic surface
        data = data_of(b, 0)
        t = random_fractions(6, 20 + offset)  # at arbitrary points of the curves, not at nodes
        edges = coons.bilinear(data, [F(0), F(1)] + t, [F(0), F(1)] + t)
        for k, x in enumerate(t):
            assert list(edges[k + 2, 0]) == list(surface(b, x, F(0)))  # u0
            assert list(edges[k + 2, 1]) == list(surface(b, x, F(1)))  # u1
            assert list(edges[0, k + 2]) == list(surface(b, F(0), x))  # 0v
            assert list(edges[1, k + 2]) == list(surface(b, F(1), x))  # 1v


def test_C9_3_the_sum_of_the_two_ruled_surfaces_minus_the_bilinear_surface_6():
    b = random_net(3, 4, offset=13)
    data = data_of(b, 0)
    u, v = random_fractions(3, 14), random_fractions(3, 15)
    S = coons.bilinear(data, u, v)
    for i, x in enumerate(u):
        for j, y in enumerate(v):
            four = (1 - y) * bezier(data["u0"], x) + y * bezier(data["u1"], x)  # (4)
            five = (1 - x) * bezier(data["0v"], y) + x * bezier(data["1v"], y)  # (5)
            six = ((1 - x) * (1 - y) * data["00"] + (1 - x) * y * data["01"] + x * (1 - y) * data["10"]
                   + x * y * data["11"])  # (6)
            assert list(S[i, j]) == list(four + five - six)
    # without the correction (6) each boundary carries a surplus straight segment
    plain = coons.ruled(data["u0"], data["u1"], u, [F(0)])[:, 0] + np.array(
        [(1 - x) * data["00"] + x * data["10"] for x in u])
    assert any(list(p) != list(bezier(data["u0"], x)) for p, x in zip(plain, u))


def test_C9_3_matrix_form_8_equals_the_blended_form_7():
    for offset in range(2):
        data = data_of(random_net(4, 4, offset=16 + offset), 0)
        u, v = random_fractions(4, 18 + offset), random_fractions(3, 30 + offset)
        assert (coons.bilinear_matrix(data, u, v) == coons.bilinear(data, u, v)).all()
        M = coons.boundary_matrix(data, [u[0]], [v[0]])
        # Chang's 3 x 3 matrix: row 0 (0, u0, u1), column 0 (0, 0v, 1v), the corners below right
        assert list(M[0, 1]) == list(bezier(data["u0"], u[0])) and list(M[2, 0]) == list(bezier(data["1v"], v[0]))
        assert list(M[1, 2]) == list(data["01"]) and list(M[0, 0]) == [0, 0, 0]
        a = [-1, 1 - u[0], u[0]]
        c = [-1, 1 - v[0], v[0]]
        value = -sum(a[p] * M[p, q] * c[q] for p in range(3) for q in range(3))
        assert list(value) == list(coons.bilinear(data, [u[0]], [v[0]])[0, 0])


# ---------------------------------------------------------------------------------------------
# C9.4 cubic Hermite blending (10) - (19)
# ---------------------------------------------------------------------------------------------

CUBIC = {"F0": [1, 0, -3, 2], "F1": [0, 0, 3, -2], "G0": [0, 1, -2, 1], "G1": [0, 0, -1, 1]}  # Chang Ch. 2 (7)


def test_C9_4_cubic_hermite_basis_is_chang_s_and_has_the_basis_property_9():
    t = random_fractions(5, 40)
    values = coons.hermite_basis(1, t)
    for k, x in enumerate(t):
        assert list(values[k]) == [power(CUBIC[name], x) for name in ("F0", "F1", "G0", "G1")]
    ends = [F(0), F(1)]
    table = np.vstack([coons.hermite_basis(1, ends, 0), coons.hermite_basis(1, ends, 1)])
    assert (table == np.eye(4, dtype=int)).all()


def test_C9_4_cubic_blended_patch_takes_random_boundaries_and_slopes_exactly():
    for offset in range(3):
        b = random_net(5, 6, offset=41 + offset)  # degree > 3: not reproduced, only interpolated
        data = data_of(b, 1)
        t = random_fractions(5, 50 + offset)
        ends = [F(0), F(1)]
        T = coons.cubic_blended(data, t, ends)
        Tv = coons.blended(data, t, ends, 1, dv=1)
        Tu = coons.blended(data, ends, t, 1, du=1)
        Tt = coons.blended(data, ends, t, 1)
        for k, x in enumerate(t):
            for e in (0, 1):
                assert list(T[k, e]) == list(surface(b, x, F(e)))  # u0, u1
                assert list(Tv[k, e]) == list(surface(b, x, F(e), 0, 1))  # u0_v, u1_v
                assert list(Tt[e, k]) == list(surface(b, F(e), x))  # 0v, 1v
                assert list(Tu[e, k]) == list(surface(b, F(e), x, 1, 0))  # 0v_u, 1v_u
        # ... but not the interior of a surface of degree 6 in v
        inner = coons.cubic_blended(data, t[:2], t[2:4])
        assert any(list(inner[i, j]) != list(surface(b, t[i], t[2 + j])) for i in range(2) for j in range(2))


def test_C9_4_the_5x5_matrix_form_19_equals_the_blended_form_18():
    data = data_of(random_net(4, 5, offset=60), 1)
    u, v = random_fractions(3, 61), random_fractions(4, 62)
    assert (coons.cubic_matrix(data, u, v) == coons.cubic_blended(data, u, v)).all()
    M = coons.boundary_matrix(data, [u[0]], [v[0]])
    assert M.shape == (5, 5, 3)
    # the subscripts of each entry come from its row's and column's first entries
    assert list(M[3, 4]) == list(data["01_uv"]) and list(M[4, 2]) == list(data["11_u"])
    assert list(M[0, 3]) == list(bezier(data["u0_v"], u[0])) and list(M[4, 0]) == list(bezier(data["1v_u"], v[0]))


def test_C9_4_boolean_sum_reproduces_every_surface_of_degree_three_in_one_variable():
    b = random_net(3, 6, offset=63)  # cubic in u, degree 6 in v
    data = data_of(b, 1)
    u, v = random_fractions(3, 64), random_fractions(3, 65)
    T = coons.cubic_blended(data, u, v)
    for i, x in enumerate(u):
        for j, y in enumerate(v):
            assert list(T[i, j]) == list(surface(b, x, y))


# ---------------------------------------------------------------------------------------------
# C9.5 quintic Hermite blending: six basis functions, the 7 x 7 matrix (20), (21)
# ---------------------------------------------------------------------------------------------

QUINTIC = {"F0": [1, 0, 0, -10, 15, -6], "F1": [0, 0, 0, 10, -15, 6], "G0": [0, 1, 0, -6, 8, -3],
           "G1": [0, 0, 0, -4, 7, -3], "H0": [0, 0, F(1, 2), F(-3, 2), F(3, 2), F(-1, 2)],
           "H1": [0, 0, 0, F(1, 2), -1, F(1, 2)]}


def test_C9_5_quintic_hermite_basis_closed_forms_and_the_identity_I6():
    t = random_fractions(5, 70)
    values = coons.hermite_basis(2, t)
    for k, x in enumerate(t):
        assert list(values[k]) == [power(QUINTIC[name], x) for name in ("F0", "F1", "G0", "G1", "H0", "H1")]
    ends = [F(0), F(1)]
    table = np.vstack([coons.hermite_basis(2, ends, d) for d in range(3)])
    assert (table == np.eye(6, dtype=int)).all()
    # the exercise: the quintic basis by control polygons, e.g. H0 = (0, 0, 1/20, 0, 0, 0)
    assert [str(c) for c in coons.hermite_coefficients(2)[4]] == ["0", "0", "1/20", "0", "0", "0"]


def test_C9_5_quintic_patch_takes_boundaries_slopes_and_curvatures_exactly():
    for offset in range(2):
        b = random_net(6, 7, offset=71 + offset)
        data = data_of(b, 2)
        t = random_fractions(4, 80 + offset)
        ends = [F(0), F(1)]
        for d in range(3):
            along_u = coons.blended(data, t, ends, 2, dv=d)
            along_v = coons.blended(data, ends, t, 2, du=d)
            for k, x in enumerate(t):
                for e in (0, 1):
                    assert list(along_u[k, e]) == list(surface(b, x, F(e), 0, d)), (d, e)
                    assert list(along_v[e, k]) == list(surface(b, F(e), x, d, 0)), (d, e)
        assert (coons.quintic_blended(data, t, t) == coons.blended(data, t, t, 2)).all()


def test_C9_5_the_7x7_matrix_form_20_21_equals_the_blended_form():
    data = data_of(random_net(5, 5, offset=90), 2)
    u, v = random_fractions(2, 91), random_fractions(3, 92)
    assert (coons.quintic_matrix(data, u, v) == coons.quintic_blended(data, u, v)).all()
    M = coons.boundary_matrix(data, [u[0]], [v[0]])
    assert M.shape == (7, 7, 3)
    assert list(M[6, 4]) == list(data["11_uuv"])  # row 1v_uu, column u1_v (the source prints 11_uvv)
    assert list(M[5, 6]) == list(data["01_uuvv"]) and list(M[3, 5]) == list(data["00_uvv"])


# ---------------------------------------------------------------------------------------------
# C9.6 the bicubic patch (22)
# ---------------------------------------------------------------------------------------------


def random_corner_matrix(offset: int) -> np.ndarray:
    values = rng(offset).integers(-6, 7, size=(4, 4, 3))
    return np.array([[[F(int(x), 3) for x in p] for p in row] for row in values], dtype=object)


def test_C9_6_bicubic_patch_interpolates_its_16_corner_quantities():
    M = random_corner_matrix(100)
    for a in (0, 1):
        for e in (0, 1):
            for i in (0, 1):
                for j in (0, 1):
                    value = coons.bicubic(M, [F(a)], [F(e)], du=i, dv=j)[0, 0]
                    assert list(value) == list(M[2 * i + a, 2 * j + e])


def test_C9_6_bicubic_is_cubic_in_each_variable_and_is_the_correction_term_16():
    M = random_corner_matrix(101)
    u, v = random_fractions(3, 102), random_fractions(3, 103)
    C = coons.bicubic(M, u, v)
    for i, x in enumerate(u):
        for j, y in enumerate(v):
            f = [power(CUBIC[n], x) for n in ("F0", "F1", "G0", "G1")]
            g = [power(CUBIC[n], y) for n in ("F0", "F1", "G0", "G1")]
            assert list(C[i, j]) == list(sum(f[r] * M[r, s] * g[s] for r in range(4) for s in range(4)))
    # its boundary data rebuild it through the cubic blending (18): T = C for a bicubic
    data = coons.bicubic_data(M)
    assert (coons.cubic_blended(data, u, v) == C).all()
    assert (coons.corner_matrix(data) == M).all()


# ---------------------------------------------------------------------------------------------
# C9.7 the G1 join of two bicubic patches
# ---------------------------------------------------------------------------------------------


def _cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


@pytest.mark.parametrize("lam", [F(1, 4), F(1), F(5, 2), F(7)])
def test_C9_7_g1_join_has_a_common_boundary_and_tangent_plane_for_every_lambda(lam):
    M = random_corner_matrix(110)
    free = rng(111).integers(-5, 6, size=(4, 2, 3)).astype(object)
    A = coons.g1_join(M, lam, free)
    u = random_fractions(6, 112)
    Cs = coons.bicubic(M, u, [F(1)])
    As = coons.bicubic(A, u, [F(0)])
    assert (Cs == As).all()  # A(u0) = C(u1)
    for k, x in enumerate(u):
        cu = coons.bicubic(M, [x], [F(1)], du=1)[0, 0]
        cv = coons.bicubic(M, [x], [F(1)], dv=1)[0, 0]
        au = coons.bicubic(A, [x], [F(0)], du=1)[0, 0]
        av = coons.bicubic(A, [x], [F(0)], dv=1)[0, 0]
        assert list(au) == list(cu) and list(av) == list(lam * cv)  # ∂A(u0)/∂v = λ ∂C(u1)/∂v
        nc, na = _cross(cu, cv), _cross(au, av)
        assert _cross(nc, na) == [0, 0, 0]  # parallel normals: one tangent plane
        assert sum(p * q for p, q in zip(nc, na)) > 0  # and the same side up (λ > 0)
    # columns 2 and 4 of A are free: another choice changes A but not the seam
    other = coons.g1_join(M, lam)
    assert (coons.bicubic(other, u, [F(0)], dv=1) == coons.bicubic(A, u, [F(0)], dv=1)).all()
    assert not (other == A).all()


def test_C9_7_a_broken_cross_boundary_column_loses_the_common_tangent_plane():
    M = random_corner_matrix(113)
    A = coons.g1_join(M, F(2))
    A[0, 2] = A[0, 2] + np.array([F(1), F(0), F(0)], dtype=object)  # a_13 is no longer λ 01_v
    u = random_fractions(6, 114)
    bad = 0
    for x in u:
        cu = coons.bicubic(M, [x], [F(1)], du=1)[0, 0]
        cv = coons.bicubic(M, [x], [F(1)], dv=1)[0, 0]
        av = coons.bicubic(A, [x], [F(0)], dv=1)[0, 0]
        au = coons.bicubic(A, [x], [F(0)], du=1)[0, 0]
        assert list(au) == list(cu)  # still the common boundary
        bad += _cross(_cross(cu, cv), _cross(au, av)) != [0, 0, 0]
    assert bad == len(u)
    with pytest.raises(ValueError, match="lam"):
        coons.g1_join(M, 0)
    with pytest.raises(ValueError, match="lam"):
        coons.g1_join(M, -1)


def test_C9_7_exercise_lambda_negative_folds_back_and_lambda_zero_has_no_tangent_plane():
    # Exercise 10.3: A's third column λ times C's fourth, by hand (g1_join refuses λ <= 0)
    M = random_corner_matrix(115)
    u = random_fractions(5, 116)
    for lam in (F(-3, 2), F(0)):
        A = coons.g1_join(M, 1)
        A[:, 2] = lam * M[:, 3]
        for x in u:
            cu, cv = coons.bicubic(M, [x], [F(1)], du=1)[0, 0], coons.bicubic(M, [x], [F(1)], dv=1)[0, 0]
            au, av = coons.bicubic(A, [x], [F(0)], du=1)[0, 0], coons.bicubic(A, [x], [F(0)], dv=1)[0, 0]
            nc, na = _cross(cu, cv), _cross(au, av)
            assert _cross(nc, na) == [0, 0, 0]  # parallel (or zero) normals
            if lam < 0:
                assert sum(p * q for p, q in zip(nc, na)) < 0  # pointing to opposite sides: A folds back
            else:
                assert na == [0, 0, 0] and nc != [0, 0, 0]  # A_u x A_v = 0 on the seam


def test_C9_3_exercise_straight_sides_give_the_bilinear_surface_a_hyperbolic_paraboloid():
    # Exercise 10.1: corners 00 = 0, 10 = (1, 0, 0), 01 = (0, 1, 0), 11 = (1, 1, h), straight sides
    for h in (F(1), F(-5, 3)):
        c00, c10, c01, c11 = ([F(0)] * 3, [F(1), F(0), F(0)], [F(0), F(1), F(0)], [F(1), F(1), h])
        seg = lambda a, b: np.array([a, b], dtype=object)  # noqa: E731 (a straight side, degree 1)
        data = coons.CoonsData([seg(c00, c10)], [seg(c01, c11)], [seg(c00, c01)], [seg(c10, c11)])
        u, v = random_fractions(5, 117), random_fractions(5, 118)
        S = coons.bilinear(data, u, v)
        for i, x in enumerate(u):
            for j, y in enumerate(v):
                assert list(S[i, j]) == [x, y, h * x * y]  # z = h x y
        assert list(coons.bilinear(data, [F(1, 2)], [F(1, 2)])[0, 0]) == [F(1, 2), F(1, 2), h / 4]


# ---------------------------------------------------------------------------------------------
# C9.8 Coons versus Bézier
# ---------------------------------------------------------------------------------------------


def test_C9_8_the_cubic_hermite_basis_in_bernstein_form():
    # F0 = B0 + B1, F1 = B2 + B3, G0 = B1/3, G1 = -B2/3 (the rows of H), at random rational t
    for x in random_fractions(6, 119):
        b = [bern(3, i, x) for i in range(4)]
        assert [power(CUBIC[name], x) for name in ("F0", "F1", "G0", "G1")] == [b[0] + b[1], b[2] + b[3], b[1] / 3,
                                                                             -b[2] / 3]


def test_C9_8_the_bezier_form_of_a_bicubic_patch_reproduces_it_and_has_a_net():
    M = random_corner_matrix(120)
    net = tensor.from_hermite(M)
    # the net written out: b00 = 00, b10 = 00 + 00_u/3, b01 = 00 + 00_v/3, b11 = 00 + (00_u + 00_v)/3 + 00_uv/9
    assert list(net[0, 0]) == list(M[0, 0])
    assert list(net[1, 0]) == list(M[0, 0] + M[2, 0] / 3)
    assert list(net[0, 1]) == list(M[0, 0] + M[0, 2] / 3)
    assert list(net[1, 1]) == list(M[0, 0] + M[2, 0] / 3 + M[0, 2] / 3 + M[2, 2] / 9)
    u, v = random_fractions(4, 121), random_fractions(4, 122)
    C = coons.bicubic(M, u, v)
    for i, x in enumerate(u):
        for j, y in enumerate(v):
            assert list(surface(net, x, y)) == list(C[i, j])
    assert (tensor.to_hermite(net) == M).all()


def test_C9_8_bezier_patch_lies_in_the_convex_hull_of_its_net():
    net = tensor.from_hermite(random_corner_matrix(123)).astype(float)
    u = np.linspace(0, 1, 41)
    W = tensor.weights(3, 3, u, u)
    assert W.min() >= 0 and np.allclose(W.sum(axis=(2, 3)), 1)
    pts = tensor.evaluate(net, u, u)
    assert np.all(pts.min(axis=(0, 1)) >= net.min(axis=(0, 1)) - 1e-12)
    assert np.all(pts.max(axis=(0, 1)) <= net.max(axis=(0, 1)) + 1e-12)


def test_C9_8_coons_data_have_no_convex_hull_and_the_hermite_weights_change_sign():
    # the Hermite weights G1 are negative inside: a point is no convex combination of the data
    t = [F(k, 10) for k in range(1, 10)]
    values = coons.hermite_basis(1, t)
    assert all(values[k, 3] < 0 < values[k, 2] for k in range(len(t)))
    # four corner points in the plane z = 0 with upward tangents: the patch leaves their hull
    M = np.zeros((4, 4, 3), dtype=object) + F(0)
    M[0, 0], M[1, 0], M[0, 1], M[1, 1] = ([F(0), F(0), F(0)], [F(1), F(0), F(0)], [F(0), F(1), F(0)],
                                          [F(1), F(1), F(0)])
    M[2, :2] = [F(1), F(0), F(1)]  # 00_u, 01_u rise
    M[3, :2] = [F(1), F(0), F(-1)]  # 10_u, 11_u come down
    C = coons.bicubic(M, [F(1, 2)], [F(1, 2)])[0, 0]
    assert C[2] == F(1, 4) > 0  # z = 2 G0(1/2) ... = 1/4 above the plane of every corner point


def test_C9_8_twist_vectors_change_only_the_inside_and_by_at_most_16_729_of_their_size():
    M = random_corner_matrix(130).astype(float)
    u = np.linspace(0, 1, 61)
    base = coons.bicubic(M, u, u)
    for r, s in ((2, 2), (2, 3), (3, 2), (3, 3)):
        T = M.copy()
        T[r, s] = T[r, s] + [0.0, 0.0, 1.0]  # a unit change of one twist vector
        moved = coons.bicubic(T, u, u) - base
        for edge in (moved[0], moved[-1], moved[:, 0], moved[:, -1]):
            assert np.abs(edge).max() < 1e-14  # the boundary curves and corners do not see it
        # G(u) G(v) with max |G0| = max u (1 - u)^2 = 4/27 at u = 1/3: at most (4/27)^2 = 16/729
        assert abs(np.abs(moved[..., 2]).max() - 16 / 729) < 1e-12
        # ... taken where |G| is largest in each variable: 1/3 next to a corner at 0, 2/3 next to one at 1
        i, j = np.unravel_index(np.abs(moved[..., 2]).argmax(), moved.shape[:2])
        assert (u[i], u[j]) == (u[20 if r == 2 else 40], u[20 if s == 2 else 40])
        # while the Bézier net shows it: b11 (or its neighbour) moves by 1/9
        dnet = tensor.from_hermite(T) - tensor.from_hermite(M)
        assert abs(np.abs(dnet).max() - 1 / 9) < 1e-15
