"""Every claim of Chang's Chapter 8 (convexity of Bézier triangular patches), checked by computation.

Test names carry the IDs of ../shared/CONTENT.md (C8.1, C8.T8.1 ... C8.T8.8, C8.2 ... C8.7).
The references here are written from the definitions and never call cagd: a patch is the
trinomial sum (``triangle_reference``), a directional derivative comes from expanding
``p(u + t xi)`` as a polynomial in t, the D's of (9) from mixed derivatives, the net of a
polynomial over another triangle from exact interpolation at its nodes (a linear solve), the
second differences from their formulas written out. Where the source is exact the check is exact,
in Fractions.

The numbers of Chang's worked example of C8.T8.8 (figs. 8.9 - 8.11) are printed in the figures,
which the OCR of the source has lost; the example is reproduced with T* = (-2, 3/2, 3/2) as in
the text and, as the cubic, the one cubic net that the text of the book does print (C5.3,
b300 = 1, ..., b003 = 0), with the numbers worked out by hand below. The source gives no
concrete net for the split of C8.6 either: x^2 + y^2 on an equilateral triangle (in area
coordinates u1^2 + u2^2 + u3^2, up to a plane) stands in.
"""

from __future__ import annotations

import itertools
import math
from fractions import Fraction

import numpy as np
import pytest

import triangle_reference as ref
from exact import exact_value, poly_mul
from triangle_reference import fractions
from cagd import convexity, triangular

F = Fraction


def rng(offset: int = 0):
    return np.random.default_rng(8000 + offset)


# ---------------------------------------------------------------------------------------------
# References (from the definitions; no cagd)
# ---------------------------------------------------------------------------------------------


def degree_of(net: dict) -> int:
    return sum(next(iter(net)))


def along(net: dict, u, xi) -> list[Fraction]:
    """The coefficients in t of p(u + t xi), by expanding every monomial (u_c + t xi_c)^e exactly."""
    n = degree_of(net)
    u = [F(x) for x in u]
    xi = [F(x) for x in xi]
    total = [F(0)] * (n + 1)
    for t, b in net.items():
        term = [F(b) * ref.trinomial(n, *t)]
        for c, e in enumerate(t):
            for _ in range(e):
                term = poly_mul(term, [u[c], xi[c]])
        for power, x in enumerate(term):
            total[power] += x
    return total


def d_along(net: dict, u, xi, order: int) -> Fraction:
    """d^order/dt^order p(u + t xi) at t = 0."""
    coefficients = along(net, u, xi)
    return coefficients[order] * math.factorial(order) if order < len(coefficients) else F(0)


def d_mixed(net: dict, u, xi, eta) -> Fraction:
    """The mixed second derivative along xi and eta, by polarization of pure ones."""
    plus = [a + b for a, b in zip(xi, eta)]
    minus = [a - b for a, b in zip(xi, eta)]
    return (d_along(net, u, plus, 2) - d_along(net, u, minus, 2)) / 4


E = [(1, 0, 0), (0, 1, 0), (0, 0, 1)]


def sub(a, b):
    return tuple(F(x) - F(y) for x, y in zip(a, b))


def ref_d(net: dict, u) -> tuple[Fraction, Fraction, Fraction]:
    """Chang's (9): D1 = (d1 - d2)(d1 - d3) p, i.e. the mixed derivative along e1 - e2 and e1 - e3; cyclically."""
    return (
        d_mixed(net, u, sub(E[0], E[1]), sub(E[0], E[2])),
        d_mixed(net, u, sub(E[1], E[2]), sub(E[1], E[0])),
        d_mixed(net, u, sub(E[2], E[0]), sub(E[2], E[1])),
    )


def ref_partial(net: dict, u, a: int, b: int) -> Fraction:
    """d^2/du_a du_b of the homogeneous form sum b_ijk n!/(i!j!k!) u1^i u2^j u3^k."""
    n = degree_of(net)
    total = F(0)
    for t, coefficient in net.items():
        e = list(t)
        factor = F(coefficient) * ref.trinomial(n, *t)
        for axis in (a, b):
            factor *= e[axis]
            e[axis] -= 1
        if factor == 0:
            continue
        for c in range(3):
            factor *= F(u[c]) ** e[c]
        total += factor
    return total


def ref_delta(net: dict, a: int, i: int, j: int, k: int) -> Fraction:
    """Delta_a b_ijk of (15), (17) written out: (E_a - E_b)(E_a - E_c) b_ijk."""
    b = lambda di, dj, dk: F(net[(i + di, j + dj, k + dk)])  # noqa: E731
    if a == 1:
        return b(2, 0, 0) - b(1, 1, 0) - b(1, 0, 1) + b(0, 1, 1)
    if a == 2:
        return b(0, 2, 0) - b(0, 1, 1) - b(1, 1, 0) + b(1, 0, 1)
    return b(0, 0, 2) - b(1, 0, 1) - b(0, 1, 1) + b(1, 1, 0)


def ref_deltas(net: dict) -> dict:
    """{(i, j, k): (Delta_1, Delta_2, Delta_3) b_ijk} for i + j + k = n - 2."""
    n = degree_of(net)
    return {t: tuple(ref_delta(net, a, *t) for a in (1, 2, 3)) for t in ref.triples(n - 2)}


def cone(t) -> bool:
    """The three inequalities (11) of C8.T8.3 (restored: they are missing from the printed text)."""
    d1, d2, d3 = t
    return d1 + d3 >= 0 and d2 + d3 >= 0 and d1 * d2 + d2 * d3 + d3 * d1 >= 0


def ref_convex_net(net: dict) -> bool:
    return all(x >= 0 for triple in ref_deltas(net).values() for x in triple)


def ref_weakly_convex_net(net: dict) -> bool:
    return all(cone(triple) for triple in ref_deltas(net).values())


def solve(matrix: list[list[Fraction]], rhs: list[Fraction]) -> list[Fraction]:
    """Gauss-Jordan elimination in Fractions."""
    m = [list(row) + [r] for row, r in zip(matrix, rhs)]
    size = len(m)
    for col in range(size):
        pivot = next(r for r in range(col, size) if m[r][col] != 0)
        m[col], m[pivot] = m[pivot], m[col]
        for r in range(size):
            if r != col and m[r][col] != 0:
                f = m[r][col] / m[col][col]
                m[r] = [x - f * y for x, y in zip(m[r], m[col])]
    return [m[r][size] / m[r][r] for r in range(size)]


def net_over(value, n: int, q) -> dict:
    """The net of degree n over the triangle with vertices q (rows: area coordinates w.r.t. T)
    of the polynomial ``value(u)``, by interpolation at the nodes of S_n of that triangle."""
    q = [[F(x) for x in row] for row in q]
    ts = ref.triples(n)
    nodes = [tuple(F(c, n) for c in t) for t in ts]
    matrix = [[ref.basis(n, *t, v) for t in ts] for v in nodes]
    rhs = [value(tuple(sum(v[r] * q[r][c] for r in range(3)) for c in range(3))) for v in nodes]
    return dict(zip(ts, solve(matrix, rhs)))


def net_of(f, n: int) -> dict:
    """The net of degree n of a polynomial f(u1, u2, u3) of degree <= n (interpolation on T itself)."""
    return net_over(lambda u: F(f(*u)), n, E)


def array(net: dict) -> np.ndarray:
    return ref.flat(net, degree_of(net))


def sum_of_squares_net(n: int) -> dict:
    """u1^2 + u2^2 + u3^2 = sum (i(i-1) + j(j-1) + k(k-1)) / (n(n-1)) B_ijk^n (u1^2 = sum i(i-1)/(n(n-1)) B)."""
    return {t: F(sum(x * (x - 1) for x in t), n * (n - 1)) for t in ref.triples(n)}


def convexified(net: dict, extra=F(0)) -> dict:
    """net + lam S, S = sum_of_squares_net (every Delta of S is 2/(n(n-1)) > 0), lam the least
    making the net convex, plus ``extra``."""
    n = degree_of(net)
    step = F(2, n * (n - 1))
    lam = max([F(0)] + [-x / step for triple in ref_deltas(net).values() for x in triple]) + extra
    s = sum_of_squares_net(n)
    return {t: net[t] + lam * s[t] for t in net}


def weakly_convexified(net: dict) -> dict:
    """net + lam S with lam (a dyadic Fraction) just large enough for (19)."""
    n = degree_of(net)
    s = sum_of_squares_net(n)
    shifted = lambda lam: {t: net[t] + lam * s[t] for t in net}  # noqa: E731
    lo, hi = F(0), F(1)
    if ref_weakly_convex_net(net):
        return net
    while not ref_weakly_convex_net(shifted(hi)):
        hi *= 2
    for _ in range(12):
        mid = (lo + hi) / 2
        lo, hi = (lo, mid) if ref_weakly_convex_net(shifted(mid)) else (mid, hi)
    return shifted(hi)


def grid(m: int = 6) -> list[tuple[Fraction, Fraction, Fraction]]:
    """Exact points of T: the nodes of S_m and the centroids of its upward triangles."""
    nodes = [(F(i, m), F(j, m), F(m - i - j, m)) for i in range(m + 1) for j in range(m + 1 - i)]
    centres = [(F(3 * i + 1, 3 * m), F(3 * j + 1, 3 * m), 1 - F(3 * i + 1, 3 * m) - F(3 * j + 1, 3 * m)) for i in range(m) for j in range(m - i)]
    return nodes + centres


def coords(tri, x) -> tuple[Fraction, Fraction, Fraction]:
    """Exact area coordinates of the point x w.r.t. tri, as ratios of twice-areas."""
    def twice(a, b, c):
        return (b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])

    whole = twice(*tri)
    return twice(x, tri[1], tri[2]) / whole, twice(tri[0], x, tri[2]) / whole, twice(tri[0], tri[1], x) / whole


def random_direction(r) -> tuple[Fraction, Fraction, Fraction]:
    a, b = (F(int(x), int(y)) for x, y in zip(r.integers(-9, 10, size=2), r.integers(1, 5, size=2)))
    if a == 0 and b == 0:
        a = F(1)
    return a, b, -a - b


#: Chang's cubic of C5.3 (b300 = 1, b210 = 0, b201 = 0, b120 = -1, b111 = 2, b102 = 3, b030 = 1, b021 = 4, b012 = 3, b003 = 0)
CUBIC = {(3, 0, 0): 1, (2, 1, 0): 0, (2, 0, 1): 0, (1, 2, 0): -1, (1, 1, 1): 2, (1, 0, 2): 3,
         (0, 3, 0): 1, (0, 2, 1): 4, (0, 1, 2): 3, (0, 0, 3): 0}
U_STAR = (F(-2), F(3, 2), F(3, 2))  # T* of the worked example of C8.T8.8


# ---------------------------------------------------------------------------------------------
# C8.1 directional derivatives, (3) and (5)
# ---------------------------------------------------------------------------------------------


def test_C8_1_directional_derivatives_are_derivatives_along_the_segment():
    r = rng(1)
    for n in (2, 3, 4):
        for _ in range(4):
            net = ref.random_net(n, r)
            b = array(net)
            u = ref.random_point(r, inside=False)
            xi, eta = random_direction(r), random_direction(r)
            xia, etaa = fractions(xi), fractions(eta)
            ua = fractions(u)
            assert convexity.derivative(b, ua, xia) == d_along(net, u, xi, 1)  # (3)
            assert convexity.derivative(b, ua, xia, xia) == d_along(net, u, xi, 2)  # (5)
            assert convexity.derivative(b, ua, xia, etaa) == d_mixed(net, u, xi, eta)
            # the derivative net has degree n - r and is n (xi.E) b written out
            first = convexity.derivative_net(b, xia)
            for (i, j, k) in ref.triples(n - 1):
                expected = n * (xi[0] * net[(i + 1, j, k)] + xi[1] * net[(i, j + 1, k)] + xi[2] * net[(i, j, k + 1)])
                assert first[triangular.index(i, j, k, n - 1)] == expected


def test_C8_1_hessian_form_5_gives_every_second_derivative():
    r = rng(2)
    for n in (2, 3, 5):
        net = ref.random_net(n, r)
        b = array(net)
        u = ref.random_point(r)
        h = convexity.hessian(b, fractions(u))
        for a_, c_ in itertools.product(range(3), repeat=2):
            assert h[a_, c_] == ref_partial(net, u, a_, c_)
        for _ in range(3):
            xi, eta = random_direction(r), random_direction(r)
            form = sum(xi[a_] * h[a_, c_] * eta[c_] for a_ in range(3) for c_ in range(3))
            assert form == d_mixed(net, u, xi, eta)


def test_C8_1_parallel_segments_give_proportional_direction_triples():
    tri = fractions([[0, 0], [5, 1], [2, 4]])
    r = rng(3)
    for _ in range(10):
        p0, q0 = (fractions(r.integers(-9, 10, size=2).tolist()) / 3 for _ in range(2))
        v = fractions(r.integers(-9, 10, size=2).tolist()) / 2
        lam = F(int(r.integers(1, 7)), int(r.integers(1, 5)))
        xi = sub(coords(tri, p0 + v), coords(tri, p0))
        eta = sub(coords(tri, q0 + lam * v), coords(tri, q0))
        assert sum(xi) == 0 and sum(eta) == 0  # (6)
        assert all(e == lam * x for x, e in zip(xi, eta))
        assert tuple(convexity.cartesian_direction(tri, v)) == xi


def test_C8_1_a_cartesian_direction_gives_the_cartesian_derivative():
    tri = fractions([[0, 0], [5, 1], [2, 4]])
    net = ref.random_net(3, rng(4))
    b = array(net)
    x = fractions([F(3, 2), F(7, 5)])
    v = fractions([F(1), F(-2)])
    xi = convexity.cartesian_direction(tri, v)
    u = coords(tri, x)
    # d/ds p(x + s v): the polynomial in s from the points x + s v, exactly
    values = [ref.patch(net, coords(tri, x + s * v)) for s in range(4)]
    # derivative at 0 of the cubic through (s, values[s]), s = 0..3: (-11 f0 + 18 f1 - 9 f2 + 2 f3) / 6
    expected = (-11 * values[0] + 18 * values[1] - 9 * values[2] + 2 * values[3]) / 6
    assert convexity.derivative(b, fractions(u), xi) == expected


# ---------------------------------------------------------------------------------------------
# C8.T8.1 the lemma; C8.T8.2 sum D_i xi_i^2; C8.T8.3 the inequalities (11)
# ---------------------------------------------------------------------------------------------


def test_C8_T8_1_lemma_the_bilinear_form_on_directions_is_diagonal():
    r = rng(5)
    for _ in range(20):
        A, B, C, a, b, c = (F(int(x), 3) for x in r.integers(-20, 21, size=6))
        m = [[A, c, b], [c, B, a], [b, a, C]]
        d = (A + a - b - c, B + b - c - a, C + c - a - b)
        assert tuple(convexity.diagonal_form(fractions(m))) == d
        # (8): the rest M is v 1^T + 1 v^T with v = (b + c - a, c + a - b, a + b - c) / 2 ...
        rest = [[b + c - a, c, b], [c, c + a - b, a], [b, a, a + b - c]]
        for i in range(3):
            for j in range(3):
                assert m[i][j] == (d[i] if i == j else 0) + rest[i][j]
        for _ in range(3):
            xi, eta = random_direction(r), random_direction(r)
            bilinear = sum(xi[i] * m[i][j] * eta[j] for i in range(3) for j in range(3))
            assert bilinear == sum(d[i] * xi[i] * eta[i] for i in range(3))
            # ... which vanishes on directions
            assert sum(xi[i] * rest[i][j] * eta[j] for i in range(3) for j in range(3)) == 0


def test_C8_T8_1_convex_iff_every_second_derivative_is_nonnegative():
    """A quadratic restricted to a segment is convex iff its (constant) second derivative is >= 0."""
    r = rng(6)
    for _ in range(20):
        net = ref.random_net(2, r)
        b = array(net)
        for _ in range(3):
            u0, u1 = ref.random_point(r, inside=False), ref.random_point(r, inside=False)
            if u0 == u1:
                continue
            xi = sub(u1, u0)
            coefficients = convexity.segment(b, fractions(u0), fractions(u1))
            second = 2 * (coefficients[0] - 2 * coefficients[1] + coefficients[2])  # p'' of the restriction
            assert second == d_along(net, u0, xi, 2)
            assert second == convexity.derivative(b, fractions(u0), fractions(xi), fractions(xi))
        everywhere = all(d_along(net, (F(1, 3),) * 3, random_direction(r), 2) >= 0 for _ in range(40))
        # a negative second derivative in one direction is a witness of non-convexity, found by decide
        decision = convexity.decide(b)
        if decision.status == "not convex":
            assert d_along(net, tuple(decision.point), tuple(decision.direction), 2) < 0
        else:
            assert decision.status == "convex" and everywhere


def test_C8_T8_2_second_derivative_is_sum_of_D_xi_squared():
    r = rng(7)
    for n in (2, 3, 4, 5):
        net = ref.random_net(n, r)
        b = array(net)
        for _ in range(3):
            u = ref.random_point(r, inside=False)
            d = convexity.d_values(b, fractions(u))
            assert tuple(d) == ref_d(net, u)  # (9)
            xi = random_direction(r)
            assert d_along(net, u, xi, 2) == sum(d[a] * xi[a] ** 2 for a in range(3))  # (10)
            eta = random_direction(r)
            assert d_mixed(net, u, xi, eta) == sum(d[a] * xi[a] * eta[a] for a in range(3))  # (32)


def test_C8_T8_2_example_1_the_squares_u_i_squared_are_convex():
    for a in range(3):
        e = [0, 0, 0]
        e[a] = 2
        net = {t: F(1 if t == tuple(e) else 0) for t in ref.triples(2)}  # u_a^2: b_200 = 1 (or b_020, b_002)
        expected = [0, 0, 0]
        expected[a] = 2  # D_a = 2, the others 0
        assert convexity.d_nets(array(net)).tolist() == [expected]
        assert convexity.decide(array(net)).status == "convex"
        # sum D xi^2 = 2 xi_a^2 >= 0
        r = rng(8 + a)
        for _ in range(5):
            xi = random_direction(r)
            assert d_along(net, (F(1, 3),) * 3, xi, 2) == 2 * xi[a] ** 2


def test_C8_T8_3_the_three_inequalities_are_nonnegativity_in_every_direction():
    r = rng(9)
    # directions on a fine net of the circle of (xi1, xi2): the form is a binary quadratic
    angles = np.linspace(0, np.pi, 721)
    dirs = np.column_stack([np.cos(angles), np.sin(angles)])
    for _ in range(300):
        t = [F(int(x), 4) for x in r.integers(-12, 13, size=3)]
        tf = [float(x) for x in t]
        values = (tf[0] + tf[2]) * dirs[:, 0] ** 2 + 2 * tf[2] * dirs[:, 0] * dirs[:, 1] + (tf[1] + tf[2]) * dirs[:, 1] ** 2
        # sum D xi^2 = D1 xi1^2 + D2 xi2^2 + D3 (xi1 + xi2)^2, written out
        assert np.allclose(values, tf[0] * dirs[:, 0] ** 2 + tf[1] * dirs[:, 1] ** 2 + tf[2] * (dirs[:, 0] + dirs[:, 1]) ** 2)
        lowest = float(values.min())
        claimed = bool(convexity.in_cone(fractions(t)))
        assert claimed == cone(t)
        if lowest < -1e-9:
            assert not claimed
        elif lowest > 1e-9:
            assert claimed
        else:  # on the boundary of the cone: a perfect square, the determinant (11) vanishes
            assert (t[0] + t[2]) * (t[1] + t[2]) - t[2] ** 2 == t[0] * t[1] + t[1] * t[2] + t[2] * t[0]
    assert convexity.conditions(fractions([-2, 4, 4])).tolist() == [2, 8, 0]


def test_C8_T8_3_decided_exactly_for_quadratics_with_witnesses():
    r = rng(10)
    seen = set()
    for _ in range(60):
        net = ref.random_net(2, r)
        d = convexity.decide(array(net))
        constant = ref_d(net, (F(1, 3),) * 3)
        assert d.status == ("convex" if cone(constant) else "not convex")
        seen.add(d.status)
        if d.status == "not convex":
            assert d_along(net, tuple(d.point), tuple(d.direction), 2) == d.value < 0
    assert seen == {"convex", "not convex"}


def test_C8_T8_3_decided_for_higher_degree_by_the_D_nets():
    r = rng(11)
    statuses = set()
    for n in (3, 4):
        for _ in range(8):
            net = ref.random_net(n, r)
            if r.random() < 0.6:  # make some convex
                net = convexified(net, extra=F(1, 10))
            d = convexity.decide(array(net), budget=200)
            statuses.add(d.status)
            if d.status == "not convex":
                assert sum(d.point) == 1 and min(d.point) >= 0 and sum(d.direction) == 0
                assert d_along(net, tuple(d.point), tuple(d.direction), 2) == d.value < 0
            elif d.status == "convex":
                assert all(cone(ref_d(net, u)) for u in grid(4))
    assert {"convex", "not convex"} <= statuses


# ---------------------------------------------------------------------------------------------
# C8.2 convex B-nets: quadratics (12)-(14), figs. 8.2-8.4; degree n (15)
# ---------------------------------------------------------------------------------------------


def test_C8_2_a_quadratic_is_a_sum_of_squares_plus_a_plane_13():
    r = rng(12)
    for _ in range(20):
        net = ref.random_net(2, r)
        A, c, b, B, a, C = (net[t] for t in ref.triples(2))  # fig. 8.2: (12)
        delta, plane = convexity.quadratic_decomposition(array(net))
        assert delta.tolist() == [A + a - b - c, B + b - c - a, C + c - a - b]
        assert plane.tolist() == [b + c - a, c, b, c + a - b, a, a + b - c]
        p = dict(zip(ref.triples(2), plane))
        # fig. 8.3: every mid-edge number is the mean of the two corner numbers: a plane
        assert p[(1, 1, 0)] == (p[(2, 0, 0)] + p[(0, 2, 0)]) / 2
        assert p[(1, 0, 1)] == (p[(2, 0, 0)] + p[(0, 0, 2)]) / 2
        assert p[(0, 1, 1)] == (p[(0, 2, 0)] + p[(0, 0, 2)]) / 2
        for u in (ref.random_point(r, inside=False) for _ in range(3)):
            linear = p[(2, 0, 0)] * u[0] + p[(0, 2, 0)] * u[1] + p[(0, 0, 2)] * u[2]
            assert ref.patch(net, u) == sum(delta[i] * u[i] ** 2 for i in range(3)) + linear  # (13)


def test_C8_2_a_quadratic_net_is_convex_iff_14():
    r = rng(13)
    seen = set()
    for _ in range(60):
        net = ref.random_net(2, r, denominator=1)
        A, c, b, B, a, C = (net[t] for t in ref.triples(2))
        expected = A + a - b - c >= 0 and B + b - c - a >= 0 and C + c - a - b >= 0  # (14)
        assert convexity.is_convex_net(array(net)) == expected
        seen.add(expected)
        if expected:  # then the quadratic is a sum of four convex functions
            assert convexity.decide(array(net)).status == "convex"
    assert seen == {True, False}


@pytest.mark.parametrize("n", range(0, 8))
def test_C8_2_there_are_3_n_minus_1_n_over_2_inequalities_15_one_per_interior_edge(n):
    ineq = convexity.convex_net_inequalities(np.zeros(triangular.count(n)))
    assert ineq.values.shape == (3 * (n - 1) * n // 2,)
    if n < 2:
        return
    nodes = triangular.indices(n)
    up = {frozenset(t) for t in triangular.upward_triangles(n).tolist()}
    down = {frozenset(t) for t in triangular.downward_triangles(n).tolist()}
    interior_edges = set()
    for tri in up | down:
        for e in itertools.combinations(sorted(tri), 2):
            if sum(1 for s in up | down if set(e) <= s) == 2:
                interior_edges.add(frozenset(e))
    assert len(interior_edges) == 3 * (n - 1) * n // 2
    assert {frozenset(e) for e in ineq.edge.tolist()} == interior_edges  # each interior edge once
    for t in range(ineq.values.shape[0]):
        e0, e1 = nodes[ineq.edge[t]]
        o0, o1 = nodes[ineq.opposite[t]]
        assert (o0 + o1 == e0 + e1).all()  # the two small triangles make a parallelogram
        pair = [frozenset(tri) for tri in ineq.triangles[t].tolist()]
        assert (pair[0] in up and pair[1] in down) or (pair[0] in down and pair[1] in up)
        # kind a: the common edge is parallel to the edge opposite T_a (its a-th index is fixed)
        assert e0[ineq.kind[t] - 1] == e1[ineq.kind[t] - 1]


def test_C8_2_each_inequality_says_that_two_adjacent_facets_fold_convexly():
    tri = fractions([[0, 0], [5, 1], [2, 4]])
    r = rng(14)
    for n in (2, 3, 4):
        net = ref.random_net(n, r)
        b = array(net)
        ineq = convexity.convex_net_inequalities(b)
        points = {t: sum((F(t[c], n) * tri[c] for c in range(3)), np.zeros(2, dtype=object)) for t in ref.triples(n)}
        for t in range(ineq.values.shape[0]):
            i = triangular.indices(n)
            o0, o1 = (tuple(int(x) for x in i[s]) for s in ineq.opposite[t])
            e0, e1 = (tuple(int(x) for x in i[s]) for s in ineq.edge[t])
            # the plane through the facet (o0, e0, e1), evaluated above o1: the net folds up at the edge
            # iff the height at o1 is above that plane; o1 = e0 + e1 - o0 on the parallelogram
            plane_at_o1 = net[e0] + net[e1] - net[o0]
            assert all(points[o1] == points[e0] + points[e1] - points[o0])
            assert ineq.values[t] == net[o1] - plane_at_o1  # Delta_a b >= 0 iff convex fold
            assert ineq.values[t] == ref_delta(net, ineq.kind[t], *(int(x) for x in ineq.ijk[t]))
        assert convexity.is_convex_net(b) == ref_convex_net(net)
        assert ineq.failing.tolist() == [t for t in range(ineq.values.shape[0]) if ineq.values[t] < 0]


# ---------------------------------------------------------------------------------------------
# C8.T8.4 convex net => convex patch; convexity kept under elevation
# ---------------------------------------------------------------------------------------------


def test_C8_T8_4_a_convex_net_gives_a_convex_patch():
    r = rng(15)
    for n in (2, 3, 4, 5):
        for _ in range(3):
            net = convexified(ref.random_net(n, r))  # convex, with some Delta = 0 (on the boundary)
            b = array(net)
            assert convexity.is_convex_net(b)
            # D_a = n(n-1) sum Delta_a b B >= 0 everywhere, so (10) holds (the proof of C8.T8.4)
            for u in grid(4):
                d = ref_d(net, u)
                assert min(d) >= 0 and cone(d)
            assert convexity.decide(b).status == "convex"
            # finite differences in floats along random chords of T
            bf = b.astype(float)
            for _ in range(5):
                u0, u1 = (np.array(ref.random_point(r), dtype=float) for _ in range(2))
                t = np.linspace(0, 1, 41)[:, None]
                values = triangular.evaluate(bf, (1 - t) * u0 + t * u1)
                assert np.all(values[:-2] - 2 * values[1:-1] + values[2:] >= -1e-9)


def test_C8_T8_4_second_proof_elevation_keeps_the_convexity_of_a_net():
    r = rng(16)
    for n in (2, 3, 4):
        net = convexified(ref.random_net(n, r))
        up = triangular.elevate(array(net), 1)
        star = ref.unflat(up, n + 1)
        # the identity of the second proof: Delta_a b*_ijk = (i Delta_a b_(i-1)jk + j ... + k ...)/(n + 1)
        for (i, j, k) in ref.triples(n - 1):
            for a in (1, 2, 3):
                terms = [(i, (i - 1, j, k)), (j, (i, j - 1, k)), (k, (i, j, k - 1))]
                expected = sum((w * ref_delta(net, a, *t) for w, t in terms if w > 0), F(0)) / (n + 1)
                assert ref_delta(star, a, i, j, k) == expected
        many = triangular.elevate(array(net), 6)
        assert convexity.is_convex_net(up) and convexity.is_convex_net(many)


# ---------------------------------------------------------------------------------------------
# C8.3 a non-convex net with a convex patch (fig. 8.5)
# ---------------------------------------------------------------------------------------------


def test_C8_3_minus_u1_squared_plus_2_u2_squared_plus_2_u3_squared():
    net = {(2, 0, 0): F(-1), (1, 1, 0): F(0), (1, 0, 1): F(0), (0, 2, 0): F(2), (0, 1, 1): F(0), (0, 0, 2): F(2)}
    b = array(net)
    r = rng(17)
    for u in (ref.random_point(r, inside=False) for _ in range(5)):
        assert ref.patch(net, u) == -u[0] ** 2 + 2 * u[1] ** 2 + 2 * u[2] ** 2
    # (-1) + 0 - (0 + 0) = -1 < 0: the net is not convex
    assert ref_delta(net, 1, 0, 0, 0) == -1
    ineq = convexity.convex_net_inequalities(b)
    assert ineq.values.tolist() == [-1, 2, 2] and ineq.failing.tolist() == [0]
    assert not convexity.is_convex_net(b)
    # D1 = -2, D2 = D3 = 4 (formula (9)); all of (11) hold
    assert ref_d(net, (F(1, 3),) * 3) == (-2, 4, 4)
    assert convexity.d_nets(b).tolist() == [[-2, 4, 4]]
    assert convexity.conditions(convexity.d_nets(b)).tolist() == [[2, 8, 0]]
    # the second derivative is -2 xi1^2 + 4 xi2^2 + 4 (xi1 + xi2)^2 = 2 (xi1 + 2 xi2)^2 >= 0
    for _ in range(10):
        xi = random_direction(r)
        assert d_along(net, ref.random_point(r), xi, 2) == 2 * (xi[0] + 2 * xi[1]) ** 2
    decision = convexity.decide(b)
    assert decision.status == "convex" and decision.pieces == 1  # exact: the D's are constants
    assert convexity.is_weakly_convex_net(b)  # "the reader can check that fig. 8.5 satisfies (19)"


# ---------------------------------------------------------------------------------------------
# C8.T8.5 weakly convex nets (19)
# ---------------------------------------------------------------------------------------------


def test_C8_T8_5_a_weakly_convex_net_gives_a_convex_patch():
    r = rng(18)
    found = 0
    for n in (3, 4, 5):
        for _ in range(4):
            net = weakly_convexified(ref.random_net(n, r))
            b = array(net)
            assert convexity.is_weakly_convex_net(b) and ref_weakly_convex_net(net)
            found += not ref_convex_net(net)
            # (20): sum D xi^2 = n(n-1) sum (xi1^2 Delta_1 + xi2^2 Delta_2 + xi3^2 Delta_3) b_ijk B_ijk^(n-2)
            deltas = ref_deltas(net)
            for u in grid(3):
                xi = random_direction(r)
                right = n * (n - 1) * sum(
                    (sum(xi[a] ** 2 * deltas[t][a] for a in range(3)) * ref.basis(n - 2, *t, u) for t in deltas), F(0)
                )
                assert d_along(net, u, xi, 2) == right
                assert right >= 0
                assert cone(ref_d(net, u))
            assert convexity.decide(b).status == "convex"
            bf = b.astype(float)  # second differences in floats along random chords of T
            for _ in range(5):
                u0, u1 = (np.array(ref.random_point(r), dtype=float) for _ in range(2))
                t = np.linspace(0, 1, 41)[:, None]
                values = triangular.evaluate(bf, (1 - t) * u0 + t * u1)
                assert np.all(values[:-2] - 2 * values[1:-1] + values[2:] >= -1e-9)
    assert found >= 6  # most of these nets are weakly convex without being convex


def test_C8_T8_5_for_n_2_and_3_weak_convexity_is_also_necessary():
    r = rng(19)
    outcomes = set()
    for n in (2, 3):
        for _ in range(40):
            net = ref.random_net(n, r)
            if r.random() < 0.5:
                net = weakly_convexified(net)
            # for n = 3 the D's are linear and their net holds their values at the vertices (22), (23):
            vertex_ok = all(cone(ref_d(net, v)) for v in E)
            weak = convexity.is_weakly_convex_net(array(net))
            assert weak == ref_weakly_convex_net(net) == vertex_ok
            d = convexity.decide(array(net))
            assert (d.status == "convex") == weak  # convex patch <=> weakly convex net
            outcomes.add(weak)
            if d.status == "not convex":
                assert d_along(net, tuple(d.point), tuple(d.direction), 2) < 0
    assert outcomes == {True, False}


def test_C8_T8_5_for_n_4_weak_convexity_is_not_necessary():
    # (u1 - u2)^4 + (u1^2 + u2^2 + u3^2)/10 is convex: t^4 and the squares are convex, and so are
    # their compositions with linear maps and their sums
    net = net_of(lambda a, b, c: (a - b) ** 4 + F(1, 10) * (a * a + b * b + c * c), 4)
    b = array(net)
    assert not ref_weakly_convex_net(net) and not convexity.is_weakly_convex_net(b)
    d = convexity.decide(b)
    assert d.status == "convex" and d.level >= 1  # certified only after subdivision
    assert all(cone(ref_d(net, u)) for u in grid(4))


def test_C8_T8_5_convex_nets_are_weakly_convex():
    r = rng(20)
    for n in (2, 3, 4):
        for _ in range(5):
            net = convexified(ref.random_net(n, r))
            assert convexity.is_convex_net(array(net)) and convexity.is_weakly_convex_net(array(net))


# ---------------------------------------------------------------------------------------------
# C8.4 net lines; C8.T8.6 monotone / convex net lines
# ---------------------------------------------------------------------------------------------


def test_C8_4_the_net_lines_of_the_three_directions():
    n = 3
    net = {t: 100 * t[0] + 10 * t[1] + t[2] for t in ref.triples(n)}  # b_ijk = "ijk" as digits
    b = array(net)
    third = [row.tolist() for row in convexity.net_lines(b, 3)]
    # (25): k fixed, i = 0..n-k; line n-k over u3 = k/n; the 0th is the corner T3, the nth the edge u3 = 0
    assert third == [[3], [12, 102], [21, 111, 201], [30, 120, 210, 300]]
    assert [row.tolist() for row in convexity.net_lines(b, 1)] == [[300], [201, 210], [102, 111, 120], [3, 12, 21, 30]]
    assert [row.tolist() for row in convexity.net_lines(b, 2)] == [[30], [120, 21], [210, 111, 12], [300, 201, 102, 3]]
    for d in (1, 2, 3):
        for m, row in enumerate(convexity.net_lines(b, d)):
            digits = [[(x // 100) % 10, (x // 10) % 10, x % 10] for x in row.tolist()]
            assert all(t[d - 1] == n - m for t in digits)  # the line lies over u_d = (n - m)/n
            assert len(row) == m + 1  # m segments... of m + 1 points


def test_C8_4_weakly_convex_nets_have_convex_net_lines_24():
    r = rng(21)
    for n in (2, 3, 4, 5):
        for _ in range(4):
            net = weakly_convexified(ref.random_net(n, r))
            b = array(net)
            for d in (1, 2, 3):
                assert convexity.net_lines_convex(b, d)
                for row in convexity.net_lines(b, d):
                    rowl = row.tolist()
                    assert all(rowl[s] - 2 * rowl[s + 1] + rowl[s + 2] >= 0 for s in range(len(rowl) - 2))
            # (23): (Delta_1 + Delta_2) b = (E1 - E2)^2 b = b_(i+2)jk - 2 b_(i+1)(j+1)k + b_i(j+2)k (24)
            second = convexity.net_line_differences(b, 3, 2)
            for (i, j, k) in ref.triples(n - 2):
                expected = net[(i + 2, j, k)] - 2 * net[(i + 1, j + 1, k)] + net[(i, j + 2, k)]
                assert second[triangular.index(i, j, k, n - 2)] == expected
                assert expected == ref_delta(net, 1, i, j, k) + ref_delta(net, 2, i, j, k) >= 0


def monotone_third_lines_net(n, r) -> dict:
    """A net whose third-direction lines all increase (b_(i+1)jk >= b_i(j+1)k), random otherwise."""
    net = {}
    for k in range(n + 1):
        value = F(int(r.integers(-9, 10)), 3)
        for i in range(n - k + 1):
            net[(i, n - k - i, k)] = value
            value += F(int(r.integers(0, 5)), 4)
    return net


def test_C8_T8_6_monotone_net_lines_give_monotone_restrictions():
    r = rng(22)
    for n in (2, 3, 4):
        net = monotone_third_lines_net(n, r)
        b = array(net)
        assert convexity.net_lines_monotone(b, 3) == 1
        assert convexity.net_lines_monotone(-b, 3) == -1
        for c in [F(s, 7) for s in range(7)]:
            # the patch on u3 = c from T2T3 to T3T1, exactly at rational t: nondecreasing
            u0, u1 = (F(0), 1 - c, c), (1 - c, F(0), c)
            xi = sub(u1, u0)
            for t in [F(s, 9) for s in range(10)]:
                point = tuple(a + t * x for a, x in zip(u0, xi))
                assert d_along(net, point, xi, 1) >= 0
            coefficients = convexity.line_restriction(b, 3, c)
            assert [ref.patch(net, tuple(a + t * x for a, x in zip(u0, xi))) for t in (F(0), F(1, 2), F(1))] == [
                exact_value(list(coefficients), t) for t in (F(0), F(1, 2), F(1))
            ]


def test_C8_T8_6_convex_net_lines_give_convex_restrictions():
    r = rng(23)
    for n in (2, 3, 4):
        # third-direction lines convex: b_(i+2)jk - 2 b_(i+1)(j+1)k + b_i(j+2)k >= 0, other differences random
        net = {}
        for k in range(n + 1):
            value, slope = F(int(r.integers(-9, 10))), F(int(r.integers(-9, 10)), 2)
            for i in range(n - k + 1):
                net[(i, n - k - i, k)] = value
                value += slope
                slope += F(int(r.integers(0, 4)), 3)
        b = array(net)
        assert convexity.net_lines_convex(b, 3)
        for c in [F(s, 5) for s in range(5)]:
            u0, u1 = (F(0), 1 - c, c), (1 - c, F(0), c)
            xi = sub(u1, u0)
            for t in [F(s, 8) for s in range(9)]:
                point = tuple(a + t * x for a, x in zip(u0, xi))
                assert d_along(net, point, xi, 2) >= 0


# ---------------------------------------------------------------------------------------------
# C8.5 / C8.T8.7 equal rows at an edge <=> equal derivatives along it
# ---------------------------------------------------------------------------------------------


def rotated(net: dict, times: int) -> dict:
    """The same net with the roles of the vertices turned: (i, j, k) -> (k, i, j), ``times`` times."""
    out = net
    for _ in range(times):
        out = {(t[2], t[0], t[1]): v for t, v in out.items()}
    return out


@pytest.mark.parametrize("r_order", [0, 1, 2])
def test_C8_T8_7_equal_first_rows_iff_equal_derivatives_on_the_edge(r_order):
    r = rng(24 + r_order)
    n = 4
    b = ref.random_net(n, r)
    c = dict(b)
    for t in ref.triples(n):  # change every row i > r, and row r + 1 surely
        if t[0] > r_order:
            c[t] = b[t] + F(int(r.integers(1, 5))) * (1 if t[0] == r_order + 1 else int(r.integers(-1, 2)))
    edge_points = [(F(0), F(s, 5), 1 - F(s, 5)) for s in range(6)]
    for s in range(r_order + 1):
        for _ in range(4):
            xi = random_direction(r)
            assert all(d_along(b, u, xi, s) == d_along(c, u, xi, s) for u in edge_points)
    transversal = (F(1), F(-1, 2), F(-1, 2))
    assert any(d_along(b, u, transversal, r_order + 1) != d_along(c, u, transversal, r_order + 1) for u in edge_points)
    assert convexity.contact_order(array(b), array(c), 1) == r_order
    # the same at the other two edges (u2 = 0, u3 = 0), by turning the nets
    for turns, edge in ((1, 2), (2, 3)):
        assert convexity.contact_order(array(rotated(b, turns)), array(rotated(c, turns)), edge) == r_order
    # "the r + 1 first-direction net lines nearest to the edge are equal"
    rows_b, rows_c = convexity.edge_rows(array(b), 1), convexity.edge_rows(array(c), 1)
    assert [x.tolist() for x in rows_b[: r_order + 1]] == [x.tolist() for x in rows_c[: r_order + 1]]
    assert rows_b[r_order + 1].tolist() != rows_c[r_order + 1].tolist()


def test_C8_5_conditions_28_31_34_written_out():
    r = rng(27)
    n = 3
    b = ref.random_net(n, r)
    c = dict(b)
    c[(3, 0, 0)] += 1  # only row 3 differs: C2 agreement at u1 = 0
    for j in range(n + 1):  # (28)
        assert b[(0, j, n - j)] == c[(0, j, n - j)]
    u = (F(0), F(2, 5), F(3, 5))
    # D1, D2, D3 at u1 = 0 agree (with (28), (31), (34))
    assert ref_d(b, u) == ref_d(c, u)
    # the restrictions of D1, D2, D3 to u1 = 0, with four terms each (the printed D2 and D3 have a
    # fifth, a repeated -b_1(j+1)k resp. -b_1j(k+1): a slip)
    terms = {
        0: lambda j, k: b[(2, j, k)] + b[(0, j + 1, k + 1)] - b[(1, j + 1, k)] - b[(1, j, k + 1)],
        1: lambda j, k: b[(0, j + 2, k)] - b[(0, j + 1, k + 1)] - b[(1, j + 1, k)] + b[(1, j, k + 1)],
        2: lambda j, k: b[(0, j, k + 2)] - b[(0, j + 1, k + 1)] - b[(1, j, k + 1)] + b[(1, j + 1, k)],
    }
    for a_, term in terms.items():
        on_edge = n * (n - 1) * sum(
            term(j, n - 2 - j) * math.comb(n - 2, j) * u[1] ** j * u[2] ** (n - 2 - j) for j in range(n - 1)
        )
        assert on_edge == ref_d(b, u)[a_]
        assert on_edge == convexity.d_values(array(b), fractions(u))[a_]


# ---------------------------------------------------------------------------------------------
# C8.T8.8 Farin's C^r join across T2T3 (figs. 8.6 - 8.11)
# ---------------------------------------------------------------------------------------------


T_CART = fractions([[0, 0], [4, 0], [1, 3]])


def star_point(u_star):
    return sum((F(u_star[c]) * T_CART[c] for c in range(3)), np.zeros(2, dtype=object))


def test_C8_T8_8_the_extension_is_the_same_polynomial_over_T_star_T2_T3():
    r = rng(28)
    for n in (1, 2, 3, 4):
        net = ref.random_net(n, r)
        ext = convexity.extension(array(net), fractions(U_STAR))
        # the net of p over T* T2 T3 by interpolation: (36) names de Casteljau's values b_0jk^(i)(u*)
        expected = net_over(lambda u: ref.patch(net, u), n, [U_STAR, E[1], E[2]])
        assert ext.tolist() == array(expected).tolist()


@pytest.mark.parametrize("r_order", [0, 1, 2, 3])
def test_C8_T8_8_the_join_37_is_C_r_exactly(r_order):
    r = rng(30 + r_order)
    n = 3
    b = ref.random_net(n, r)
    free = ref.random_net(n, r)
    c_arr = convexity.join(array(b), fractions(U_STAR), r_order, array(free))
    c = ref.unflat(c_arr, n)
    ts = star_point(U_STAR)
    star_tri = [ts, T_CART[1], T_CART[2]]
    assert convexity.continuity_order(array(b), c_arr, fractions(U_STAR)) == (r_order if r_order < n else n)
    residuals = convexity.join_residuals(array(b), c_arr, fractions(U_STAR))
    assert all(x == 0 for s in range(r_order + 1) for x in residuals[s])
    # Cartesian derivatives of every order <= r along several vectors agree on the edge T2T3
    edge = [T_CART[1] + F(s, 4) * (T_CART[2] - T_CART[1]) for s in range(5)]
    vectors = [fractions(v) for v in ([1, 0], [0, 1], [2, -3], [-1, 1])]
    for order in range(r_order + 2):
        equal = True
        for x in edge:
            for v in vectors:
                xi_b = sub(coords(T_CART, x + v), coords(T_CART, x))
                xi_c = sub(coords(star_tri, x + v), coords(star_tri, x))
                left = d_along(b, coords(T_CART, x), xi_b, order)
                right = d_along(c, coords(star_tri, x), xi_c, order)
                equal &= left == right
        if order <= r_order:
            assert equal, order
        elif r_order < n:
            assert not equal  # the free row r + 1 breaks order r + 1


@pytest.mark.parametrize("r_order", [0, 1, 2])
def test_C8_T8_8_the_join_near_the_edge_numerically(r_order):
    r = rng(40 + r_order)
    n = 4
    b = ref.random_net(n, r)
    c = convexity.join(array(b), fractions(U_STAR), r_order, array(ref.random_net(n, r))).astype(float)
    bf = array(b).astype(float)
    tri = T_CART.astype(float)
    star = np.array([star_point(U_STAR), T_CART[1], T_CART[2]], dtype=float)

    def bary(t, x):
        m = np.array([[t[0, 0], t[1, 0], t[2, 0]], [t[0, 1], t[1, 1], t[2, 1]], [1.0, 1.0, 1.0]])
        return np.linalg.solve(m, np.array([x[0], x[1], 1.0]))

    normal = np.array([3.0, 3.0]) / np.hypot(3.0, 3.0)  # from T into T*: T2T3 runs along (-3, 3)
    for s in (0.2, 0.5, 0.7):
        x = tri[1] + s * (tri[2] - tri[1])
        gaps = []
        for h in (0.02, 0.01, 0.005):
            y = x + h * normal
            inner = triangular.evaluate(bf, bary(tri, y))  # the extension of b beyond the edge
            outer = triangular.evaluate(c, bary(star, y))
            gaps.append(outer - inner)
        # the gap is O(h^(r+1)) and, for a generic free part, exactly of that order: halving h
        # divides it by about 2^(r+1)
        ratios = [gaps[0] / gaps[1], gaps[1] / gaps[2]]
        assert all(abs(q - 2 ** (r_order + 1)) < 0.35 * 2 ** (r_order + 1) for q in ratios), ratios
        assert abs(gaps[2]) < 50 * 0.005 ** (r_order + 1)


def test_C8_T8_8_C0_means_a_common_boundary_curve():
    b = ref.random_net(3, rng(43))
    c = convexity.join(array(b), fractions(U_STAR), 0, array(ref.random_net(3, rng(44))))
    assert triangular.boundary_curves(c)[1].tolist() == triangular.boundary_curves(array(b))[1].tolist()


def test_C8_T8_8_C1_means_coplanar_pairs_of_small_triangles_fig_8_7():
    n = 4
    r = rng(45)
    b = ref.random_net(n, r)
    c = convexity.join(array(b), fractions(U_STAR), 1, array(ref.random_net(n, r)))
    ts = fractions(star_point(U_STAR))
    volumes = convexity.coplanar_pairs(array(b), c, T_CART, ts)
    assert volumes.shape == (4,) and all(v == 0 for v in volumes)  # n = 4: 4 shaded pairs
    # (39) written out: c_1jk = u1* b_1jk + u2* b_0(j+1)k + u3* b_0j(k+1)
    cc = ref.unflat(c, n)
    for j in range(n):
        k = n - 1 - j
        assert cc[(1, j, k)] == U_STAR[0] * b[(1, j, k)] + U_STAR[1] * b[(0, j + 1, k)] + U_STAR[2] * b[(0, j, k + 1)]
    # moving one row-1 point of the neighbour tilts exactly that pair
    bent = c.copy()
    bent[triangular.index(1, 2, 1, n)] += 1
    v = convexity.coplanar_pairs(array(b), bent, T_CART, ts)
    assert [x != 0 for x in v] == [False, True, False, False]
    assert convexity.continuity_order(array(b), bent, fractions(U_STAR)) == 0


def test_C8_T8_8_C2_means_row_2_on_the_extension_of_quadratic_sub_nets_fig_8_8():
    n = 4
    r = rng(46)
    b = ref.random_net(n, r)
    c = ref.unflat(convexity.join(array(b), fractions(U_STAR), 2, array(ref.random_net(n, r))), n)
    u1, u2, u3 = U_STAR
    for j in range(n - 1):
        k = n - 2 - j
        # the quadratic net of the four small triangles with two edges on T2T3, evaluated at u*
        quad = (u1 * u1 * b[(2, j, k)] + 2 * u1 * u2 * b[(1, j + 1, k)] + 2 * u1 * u3 * b[(1, j, k + 1)]
                + u2 * u2 * b[(0, j + 2, k)] + 2 * u2 * u3 * b[(0, j + 1, k + 1)] + u3 * u3 * b[(0, j, k + 2)])
        assert c[(2, j, k)] == quad  # (40)


def test_C8_T8_8_worked_example_T_star_minus_2_three_halves_three_halves():
    """T* = (-2, 3/2, 3/2), a C2 join of a cubic (figs. 8.9 - 8.11); the cubic is Chang's of C5.3.

    By hand, with (36) and u* = (-2, 3/2, 3/2):
    row 0 (the edge): c_0jk = b_0jk = 1, 4, 3, 0;
    row 1: c_1jk = -2 b_1jk + 3/2 b_0(j+1)k + 3/2 b_0j(k+1):
      c_120 = 2 + 3/2 + 6 = 19/2,  c_111 = -4 + 6 + 9/2 = 13/2,  c_102 = -6 + 9/2 + 0 = -3/2;
    row 2: weights u1^2 = 4, 2 u1 u2 = 2 u1 u3 = -6, u2^2 = u3^2 = 9/4, 2 u2 u3 = 9/2 (sum 1):
      c_210 = 4(0) - 6(-1) - 6(2) + 9/4(1) + 9/2(4) + 9/4(3) = 21,
      c_201 = 4(0) - 6(2) - 6(3) + 9/4(4) + 9/2(3) + 9/4(0) = -15/2;
    the top c_300 is free: any value keeps the join C2.
    """
    b = array({t: F(v) for t, v in CUBIC.items()})
    for top in (F(0), F(-7, 3), F(100)):
        free = np.array([top] + [F(0)] * 9, dtype=object)
        c = convexity.join(b, fractions(U_STAR), 2, free)
        assert c.tolist() == [top, F(21), F(-15, 2), F(19, 2), F(13, 2), F(-3, 2), 1, 4, 3, 0]
        assert convexity.continuity_order(b, c, fractions(U_STAR)) >= 2
    # only the value of the extension at T* makes it C3 (the same cubic): B^3(u*) from the definition
    top = ref.patch(CUBIC, U_STAR)
    c3 = convexity.join(b, fractions(U_STAR), 3)
    assert c3[0] == top and convexity.continuity_order(b, c3, fractions(U_STAR)) == 3


def test_C8_T8_8_T_star_must_be_beyond_the_edge_and_not_on_its_line():
    b = array(CUBIC)
    with pytest.raises(ValueError, match=r"^u_star must not lie on the line of the edge T2T3"):
        convexity.join(b, fractions([0, F(1, 2), F(1, 2)]), 1)
    with pytest.raises(ValueError, match=r"^u_star must be beyond the edge T2T3 \(u1\* < 0\)"):
        convexity.extension(b, fractions([F(1, 2), F(1, 4), F(1, 4)]))
    with pytest.raises(ValueError, match=r"^u_star is so close to the line of the edge T2T3"):
        convexity.extension(b.astype(float), [-1e-15, 0.5, 0.5 + 1e-15])


# ---------------------------------------------------------------------------------------------
# C8.6 Grandine's obstruction (figs. 8.12, 8.13); the split at the centroid (figs. 8.14, 8.15)
# ---------------------------------------------------------------------------------------------


def test_C8_6_grandine_a_C1_neighbour_of_a_convex_net_cannot_be_convex_across_a_nonconvex_quadrilateral():
    r = rng(47)
    # T1 T2 T* T3 not convex at T3: u1* < 0 and u2* < 0 (the source's case)
    for u_star in [(F(-1), F(-1, 2), F(5, 2)), (F(-2), F(-1), F(4)), (F(-1, 3), F(-1, 3), F(5, 3))]:
        assert sum(u_star) == 1 and u_star[0] < 0 and u_star[1] < 0
        for n in (2, 3, 4):
            net = convexified(ref.random_net(n, r), extra=F(1, 5))  # convex, not planar near the edge
            o = convexity.c1_obstruction(array(net), fractions(u_star))
            assert not o.quadrilateral_convex and not o.coplanar and not o.neighbour_can_be_convex
            # the seven points of fig. 8.13, for each three adjacent edge nodes a, b, c
            for t, j in enumerate(range(n - 2, -1, -1)):
                k = n - 2 - j
                a, bb, c = net[(0, j + 2, k)], net[(0, j + 1, k + 1)], net[(0, j, k + 2)]
                x, y = net[(1, j + 1, k)], net[(1, j, k + 1)]
                xs = x * u_star[0] + a * u_star[1] + bb * u_star[2]  # (42)
                ys = y * u_star[0] + bb * u_star[1] + c * u_star[2]
                assert a + c >= 2 * bb  # (41)
                assert x + c - y - bb >= 0  # the first net is convex
                # (43): the second net convex needs x* + c >= y* + b; but
                # x* + c - y* - b = (x + c - y - b) u1* + (a + c - 2b) u2* <= 0
                assert o.forced[t, 1] == xs + c - ys - bb == (x + c - y - bb) * u_star[0] + (a + c - 2 * bb) * u_star[1]
                assert o.forced[t, 1] < 0
            # so whatever the free rows, the neighbour's net is not convex
            for _ in range(3):
                c = convexity.join(array(net), fractions(u_star), 1, array(ref.random_net(n, r)))
                assert not convexity.is_convex_net(c)


def test_C8_6_grandine_example_data_for_the_figure():
    for n in (2, 3, 5):
        net, u_star, o = convexity.grandine_example(n)
        b = ref.unflat(net, n)
        assert b == sum_of_squares_net(n) and ref_convex_net(b)
        assert tuple(u_star) == (-1, F(-1, 2), F(5, 2)) and not o.quadrilateral_convex
        nodes = triangular.indices(n)
        for t, j in enumerate(range(n - 2, -1, -1)):
            k = n - 2 - j
            named = [tuple(int(x) for x in nodes[s]) for s in o.points[t]]
            assert named == [(0, j + 2, k), (0, j + 1, k + 1), (0, j, k + 2), (1, j + 1, k), (1, j, k + 1)]  # a, b, c, x, y
            # every second difference of the net is 2/(n(n-1)): x* + c - y* - b = (2 u1* + 4 u2*)/(n(n-1))
            assert o.forced[t, 1] == F(2 * u_star[0] + 4 * u_star[1], n * (n - 1)) == F(-4, n * (n - 1))
        assert not o.neighbour_can_be_convex


def test_C8_T8_8_C1_in_space_is_C1():
    r = rng(50)
    ts = fractions(star_point(U_STAR))
    for n in (1, 2, 3):
        b = array(ref.random_net(n, r))
        for order in (0, 1, 2):
            if order > n:
                continue
            c = convexity.join(b, fractions(U_STAR), order, array(ref.random_net(n, r)))
            expected = convexity.continuity_order(b, c, fractions(U_STAR)) >= 1
            assert convexity.is_c1_in_space(b, c, T_CART, ts) == expected == (order >= 1 or n == 0)
            assert convexity.is_c1_in_space(b.astype(float), c.astype(float), T_CART.astype(float), ts.astype(float)) == expected


def test_C8_6_grandine_only_coplanar_nets_near_the_edge_escape():
    # b = u1^n: rows 0 and 1 are all 0 (coplanar); the neighbour v1^n over T* T2 T3 is C1 with it and convex
    u_star = (F(-1), F(-1, 2), F(5, 2))
    for n in (2, 3):
        net = {t: F(1 if t == (n, 0, 0) else 0) for t in ref.triples(n)}
        o = convexity.c1_obstruction(array(net), fractions(u_star))
        assert o.coplanar and o.neighbour_can_be_convex and all(x == 0 for x in o.forced.ravel())
        c = convexity.join(array(net), fractions(u_star), 1, array(net))
        assert convexity.is_convex_net(c) and convexity.continuity_order(array(net), c, fractions(u_star)) >= 1


def test_C8_6_subdivision_does_not_keep_net_convexity_but_keeps_weak_convexity():
    # x^2 + y^2 on an equilateral triangle is u1^2 + u2^2 + u3^2 plus a plane (area coordinates)
    s2 = sum_of_squares_net(2)
    cubic = {t: F(sum(x * (x - 1) for x in t), 6) for t in ref.triples(3)}  # its elevation to degree 3
    assert all(ref.patch(cubic, u) == ref.patch(s2, u) for u in grid(2))
    assert ref_convex_net(cubic)
    pieces = convexity.split_convexity(array(cubic))
    third = F(1, 3)
    vertices = [[(third,) * 3, E[1], E[2]], [E[0], (third,) * 3, E[2]], [E[0], E[1], (third,) * 3]]
    # by hand: over P T2 T3 (coordinates v), u = (v1/3, v1/3 + v2, v1/3 + v3) and
    # u1^2 + u2^2 + u3^2 = v1^2/3 + v2^2 + v3^2 + 2/3 v1 v2 + 2/3 v1 v3, whose quadratic net
    # (1/3, 1/3, 1/3, 1, 0, 1) elevates to this cubic one:
    assert pieces[0].net.tolist() == [F(1, 3), F(1, 3), F(1, 3), F(5, 9), F(2, 9), F(5, 9), 1, F(1, 3), F(1, 3), 1]
    for piece, q in zip(pieces, vertices):
        expected = net_over(lambda u: ref.patch(cubic, u), 3, q)
        assert piece.net.tolist() == array(expected).tolist()
        assert not piece.convex and not ref_convex_net(expected)  # Delta = -1/9 at the sub-triangles touching P
        assert piece.weakly_convex and ref_weakly_convex_net(expected)
        assert sorted(piece.inequalities.values.tolist()).count(F(-1, 9)) == 3


def test_C8_6_any_convex_nonplanar_cubic_net_split_at_the_centroid_has_a_nonconvex_piece():
    r = rng(48)
    third = (F(1, 3),) * 3
    for _ in range(10):
        net = convexified(ref.random_net(3, r))
        if all(x == 0 for triple in ref_deltas(net).values() for x in triple):
            continue  # a plane: no contradiction
        pieces = convexity.split_convexity(array(net), fractions(third))
        assert not all(p.convex for p in pieces)  # Grandine across the three edges at P (fig. 8.15)
        assert all(p.weakly_convex for p in pieces)  # Feng et al. 1994


def test_C8_6_weak_convexity_kept_by_splitting_higher_degree_nets():
    r = rng(49)
    for n in (4, 5):
        for _ in range(4):
            net = weakly_convexified(ref.random_net(n, r))
            point = ref.random_point(r)
            for piece in convexity.split_convexity(array(net), fractions(point)):
                assert piece.weakly_convex


# ---------------------------------------------------------------------------------------------
# C8.7 parametric patches are not covered
# ---------------------------------------------------------------------------------------------


def test_C8_7_convexity_tests_are_for_scalar_patches_only():
    with pytest.raises(ValueError, match=r"^net must be a scalar net, shape \(N,\)"):
        convexity.decide(np.zeros((6, 3)))
    with pytest.raises(ValueError, match=r"^net must be a scalar net"):
        convexity.is_convex_net(np.zeros((10, 3)))
    # derivatives do apply to parametric nets, coordinate by coordinate
    net = np.arange(18.0).reshape(6, 3)
    d = convexity.derivative_net(net, [1, -1, 0])
    assert np.array_equal(d, np.column_stack([convexity.derivative_net(net[:, c], [1, -1, 0]) for c in range(3)]))
