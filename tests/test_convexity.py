"""Unit and property tests of cagd.convexity (Chang's Chapter 8 claims are in test_chapter8_claims.py).

Float results are compared with exact Fraction ones and with finite differences; exact results
with references written from the definitions (``triangle_reference``). Hostile inputs must be
refused by a ValueError or TypeError whose message starts with the argument's name.
"""

from __future__ import annotations

from fractions import Fraction

import numpy as np
import pytest

import triangle_reference as ref
from exact import exact_value
from triangle_reference import fractions
from cagd import convexity, triangular

F = Fraction
NAN = float("nan")


def rng(offset: int = 0):
    return np.random.default_rng(8800 + offset)


def random_float_net(n, r, d=None):
    shape = (triangular.count(n),) if d is None else (triangular.count(n), d)
    return r.uniform(-2, 2, size=shape)


def random_direction(r):
    a, b = r.uniform(-1, 1, size=2)
    return np.array([a, b, -a - b])


def random_points(r, m, inside=True):
    if inside:
        return r.dirichlet([1, 1, 1], size=m)
    u = r.uniform(-1, 2, size=(m, 2))
    return np.column_stack([u, 1 - u.sum(axis=1)])


def power_net(f, n):
    """The exact net of degree n of a polynomial f(u1, u2, u3), by interpolation at the nodes (a linear solve)."""
    ts = ref.triples(n)
    nodes = [tuple(F(c, n) for c in t) for t in ts]
    m = [[ref.basis(n, *t, v) for t in ts] + [F(f(*v))] for v in nodes]
    size = len(ts)
    for col in range(size):
        pivot = next(r for r in range(col, size) if m[r][col] != 0)
        m[col], m[pivot] = m[pivot], m[col]
        for r in range(size):
            if r != col and m[r][col] != 0:
                factor = m[r][col] / m[col][col]
                m[r] = [x - factor * y for x, y in zip(m[r], m[col])]
    return np.array([m[r][size] / m[r][r] for r in range(size)], dtype=object)


# ---------------------------------------------------------------------------------------------
# Derivatives
# ---------------------------------------------------------------------------------------------


def test_derivative_nets_match_finite_differences():
    r = rng(1)
    for n in (1, 2, 3, 5, 8):
        b = random_float_net(n, r)
        u = random_points(r, 20, inside=False)
        xi, eta = random_direction(r), random_direction(r)
        h = 1e-4
        fd1 = (triangular.evaluate(b, u + h * xi) - triangular.evaluate(b, u - h * xi)) / (2 * h)
        assert np.allclose(convexity.derivative(b, u, xi), fd1, atol=1e-6 * max(1, n**2))
        if n >= 2:
            fd2 = (
                triangular.evaluate(b, u + h * (xi + eta)) - triangular.evaluate(b, u + h * (xi - eta))
                - triangular.evaluate(b, u - h * (xi - eta)) + triangular.evaluate(b, u - h * (xi + eta))
            ) / (4 * h * h)
            assert np.allclose(convexity.derivative(b, u, xi, eta), fd2, atol=1e-4 * n**4)


def test_derivative_nets_are_exact_symmetric_and_linear():
    r = rng(2)
    net = fractions(ref.flat(ref.random_net(4, r), 4))
    xi, eta = fractions([1, F(-1, 3), F(-2, 3)]), fractions([F(1, 2), F(1, 2), -1])
    a = convexity.derivative_net(net, xi, eta)
    assert a.dtype == object and a.tolist() == convexity.derivative_net(net, eta, xi).tolist()
    assert (convexity.derivative_net(net, 2 * xi) == 2 * convexity.derivative_net(net, xi)).all()
    assert np.allclose(convexity.derivative_net(net.astype(float), xi.astype(float), eta.astype(float)), a.astype(float))
    # order n: a constant, n! (xi.E)^n b; order 4 of a quartic along xi four times
    top = convexity.derivative_net(net, xi, xi, xi, xi)
    assert top.shape == (1,)
    # mixed exact/float input gives floats
    assert convexity.derivative_net(net, xi.astype(float)).dtype == float


def test_derivatives_of_parametric_nets_work_coordinatewise():
    r = rng(3)
    b = random_float_net(3, r, d=3)
    xi = random_direction(r)
    d = convexity.derivative_net(b, xi, xi)
    assert d.shape == (3, 3)
    for c in range(3):
        assert np.allclose(d[:, c], convexity.derivative_net(b[:, c], xi, xi))


def test_cartesian_direction_recovers_the_cartesian_gradient():
    r = rng(4)
    tri = np.array([[0.0, 0.0], [3.0, 1.0], [1.0, 2.5]])
    b = random_float_net(4, r)
    u = random_points(r, 6)
    g = triangular.gradient(b, u, tri)
    for v in ([1.0, 0.0], [0.0, 1.0], [0.3, -2.0]):
        xi = convexity.cartesian_direction(tri, v)
        assert abs(xi.sum()) < 1e-14
        assert np.allclose(convexity.derivative(b, u, xi), g @ np.array(v))


def test_hessian_and_the_diagonal_form_give_the_D_values():
    r = rng(5)
    for n in (2, 3, 6):
        b = random_float_net(n, r)
        u = random_points(r, 7, inside=False)
        h = convexity.hessian(b, u)
        assert h.shape == (7, 3, 3) and np.allclose(h, np.swapaxes(h, -1, -2))
        assert np.allclose(convexity.diagonal_form(h), convexity.d_values(b, u))
        for _ in range(3):
            xi = random_direction(r)
            assert np.allclose(np.einsum("i,mij,j->m", xi, h, xi), convexity.derivative(b, u, xi, xi))


def test_D_values_are_those_of_the_polynomial_not_of_its_net():
    r = rng(6)
    net = fractions(ref.flat(ref.random_net(3, r), 3))
    for times in (1, 3):
        up = triangular.elevate(net, times)
        for _ in range(4):
            u = fractions(ref.random_point(r, inside=False))
            assert convexity.d_values(up, u).tolist() == convexity.d_values(net, u).tolist()
    # a plane added changes nothing
    plane = triangular.corner_plane(fractions(ref.flat(ref.random_net(3, r), 3)))
    assert convexity.d_nets(net + plane).tolist() == convexity.d_nets(net).tolist()
    assert convexity.d_nets(net).tolist() == (6 * convexity.second_differences(net)).tolist()


# ---------------------------------------------------------------------------------------------
# The cone and decide
# ---------------------------------------------------------------------------------------------


def test_in_cone_and_its_tolerance():
    assert convexity.in_cone([[1, 1, 1], [0, 0, 0], [-1, 0, 0], [1, 1, -0.5], [1, 1, -0.6]]).tolist() == [
        True, True, False, True, False,
    ]
    near = [-2, 4, 4 - 1e-12]  # just outside (q3 < 0)
    assert not convexity.in_cone(near) and convexity.in_cone(near, tol=1e-10)
    assert convexity.conditions(fractions([[1, 2, 3]])).tolist() == [[4, 5, 11]]


def test_decide_planes_and_constants_are_convex():
    for net in ([3.0], [1.0, -2.0, 5.0], fractions([1, 2, 3])):
        d = convexity.decide(net)
        assert d.status == "convex" and d.point is None and len(d.certified) == 1


def test_decide_touching_the_boundary_stays_undecided_on_the_right_pieces():
    # (u1 - u2)^4: convex, but its D's lie on the boundary of the cone, and no coefficient test
    # certifies a piece that the line u1 = u2 crosses
    net = power_net(lambda a, b, c: (a - b) ** 4, 4)
    for budget in (1, 21, 85):
        d = convexity.decide(net, budget=budget)
        assert d.status == "undecided" and d.pieces == budget and d.point is None
        pieces = d.certified + d.undecided
        area = sum(abs(F(np.linalg.det(np.array(q, dtype=float))).limit_denominator(10**6)) for q in pieces)
        assert area == 1  # the pieces tile the triangle
        for q in d.undecided:  # left in the queue: split further, or certified on their own
            side = [v[0] - v[1] for v in q]
            if not min(side) < 0 < max(side):
                assert convexity.decide(triangular.restrict(net, q), budget=1).status == "convex"
        for q in d.certified:
            side = [v[0] - v[1] for v in q]
            assert min(side) >= 0 or max(side) <= 0
    assert convexity.decide(net, method="elevate", budget=4).status == "undecided"


def test_decide_strictly_convex_needs_refinement_and_gets_it():
    net = power_net(lambda a, b, c: (a - b) ** 4 + F(1, 10) * (a * a + b * b + c * c), 4)
    d = convexity.decide(net)
    assert d.status == "convex" and d.level >= 2 and not d.undecided
    assert convexity.decide(net, budget=5).status == "undecided"
    f = convexity.decide(net.astype(float))
    assert f.status == "convex" and f.pieces == d.pieces


def test_decide_finds_an_interior_witness():
    # u1^2 + u2^2 + u3^2 + 100 (u1 u2 u3)^2: the second derivative is
    # (2 - 200/81 |xi|^2 ...) < 0 near the centroid, positive near the boundary
    net = power_net(lambda a, b, c: a * a + b * b + c * c + 100 * (a * b * c) ** 2, 6)
    for arithmetic in ("exact", "float"):
        b = net if arithmetic == "exact" else net.astype(float)
        d = convexity.decide(b)
        assert d.status == "not convex" and d.level >= 1
        assert min(d.point) > 0  # inside the triangle
        value = convexity.derivative(b, d.point, d.direction, d.direction)
        assert value < 0 and np.isclose(float(value), float(d.value))
        if arithmetic == "exact":
            assert value == d.value and isinstance(d.value, Fraction)
    e = convexity.decide(net, method="elevate")
    assert e.status == "not convex" and convexity.derivative(net, e.point, e.direction, e.direction) == e.value < 0


def test_decide_float_and_exact_agree_on_random_nets():
    r = rng(7)
    for n in (2, 3, 4):
        for _ in range(6):
            net = ref.flat(ref.random_net(n, r), n)
            net = net + 3 * triangular.elevate(fractions([1, 0, 0, 1, 0, 1]), n - 2) * int(r.integers(0, 3))
            exact = convexity.decide(net, budget=64)
            flt = convexity.decide(net.astype(float), budget=64)
            assert exact.status == flt.status
            if exact.status == "not convex":
                assert flt.value < 0


def test_decide_witnesses_in_floats_are_normalised():
    d = convexity.decide([0.0, 0.5, 0.0, 0.0, 0.0, 0.0])  # u1 u2: D = (1, 1, -1)
    assert d.status == "not convex"
    assert np.isclose(np.max(np.abs(d.direction)), 1) and abs(d.direction.sum()) < 1e-15
    assert np.isclose(d.value, convexity.derivative([0.0, 0.5, 0.0, 0.0, 0.0, 0.0], d.point, d.direction, d.direction))


# ---------------------------------------------------------------------------------------------
# Nets, net lines, restrictions
# ---------------------------------------------------------------------------------------------


def test_convex_net_inequalities_in_floats_and_exact_agree():
    r = rng(8)
    net = ref.flat(ref.random_net(5, r), 5)
    a, b = convexity.convex_net_inequalities(net), convexity.convex_net_inequalities(net.astype(float))
    assert np.allclose(a.values.astype(float), b.values)
    assert (a.kind == b.kind).all() and (a.edge == b.edge).all() and (a.opposite == b.opposite).all()
    assert list(np.bincount(a.kind)) == [0, 10, 10, 10]  # count(n - 2) of each kind
    assert convexity.is_convex_net(net) == (min(a.values) >= 0)


def test_is_convex_net_tolerance():
    net = np.array([1.0, 0, 0, 0, 0, 0]) - np.array([0, 1e-14, 0, 0, 0, 0])
    # Delta_1 = 1 + 2e-14 ... Delta_2 = b020 - b011 - b110 + b101 = 1e-14, Delta_3 = -1e-14
    assert not convexity.is_convex_net(net)
    assert convexity.is_convex_net(net, tol=1e-12)


def test_segment_is_the_patch_on_the_segment():
    r = rng(9)
    for n in (0, 1, 3, 6):
        b = random_float_net(n, r, d=2)
        u0, u1 = random_points(r, 2, inside=False)
        c = convexity.segment(b, u0, u1)
        assert c.shape == (n + 1, 2)
        for t in (0.0, 0.3, 1.0, 1.7):
            assert np.allclose(exact_value([tuple(row) for row in c.tolist()], F(t)), triangular.evaluate(b, (1 - t) * u0 + t * u1))
        assert np.allclose(convexity.segment(b, u1, u0), c[::-1])
    p = fractions([1, 2, 3, 4, 5, 6])
    same = convexity.segment(p, fractions([F(1, 2), F(1, 4), F(1, 4)]), fractions([F(1, 2), F(1, 4), F(1, 4)]))
    assert len(set(same.tolist())) == 1


def test_line_restriction_ends_on_the_edges_and_degenerates_at_the_corner():
    r = rng(10)
    b = random_float_net(4, r)
    for d in (1, 2, 3):
        c = convexity.line_restriction(b, d, 0.25)
        ends = {3: ([0, 0.75, 0.25], [0.75, 0, 0.25]), 1: ([0.25, 0, 0.75], [0.25, 0.75, 0]), 2: ([0.75, 0.25, 0], [0, 0.25, 0.75])}[d]
        assert np.allclose([c[0], c[-1]], triangular.evaluate(b, np.array(ends)))
        corner = convexity.line_restriction(b, d, 1)
        assert np.allclose(corner, triangular.corners(b)[d - 1])
    exact = convexity.line_restriction(fractions([1, 2, 3, 4, 5, 6]), 3, F(1, 3))
    assert exact.dtype == object


def test_net_lines_and_edge_rows_against_boundary_curves():
    r = rng(11)
    b = random_float_net(5, r, d=3)
    top = [convexity.net_lines(b, d)[-1] for d in (1, 2, 3)]
    bc = triangular.boundary_curves(b)  # T1T2 (u3 = 0), T2T3 (u1 = 0), T3T1 (u2 = 0)
    assert np.array_equal(top[2], bc[0][::-1])  # direction 3 runs T2 -> T1
    assert np.array_equal(top[0], bc[1][::-1])  # direction 1 runs T3 -> T2
    assert np.array_equal(top[1], bc[2][::-1])  # direction 2 runs T1 -> T3
    for edge, curve in ((1, bc[1]), (2, bc[2]), (3, bc[0])):
        rows = convexity.edge_rows(b, edge)
        assert np.array_equal(rows[0], curve) and [len(x) for x in rows] == [6, 5, 4, 3, 2, 1]
    assert len(convexity.edge_rows(b, 1, 2)) == 3


def test_monotone_and_convex_net_lines_in_each_direction():
    # u1^2 is convex along every line; along u3 = const it increases towards T1 (direction 3)
    net = [1, 0, 0, 0, 0, 0]
    assert [convexity.net_lines_convex(net, d) for d in (1, 2, 3)] == [True, True, True]
    assert convexity.net_lines_monotone(net, 3) == 1 and convexity.net_lines_monotone(net, 2) == -1
    assert convexity.net_lines_monotone(net, 1) == 0  # u1 fixed: constant lines
    assert convexity.net_lines_monotone([0, 1, 0, 0, 0, 0], 3) is None
    assert convexity.net_lines_monotone([0, 0, 0, 1, 0, 0], 1) == 1  # u2^2 grows along j with u1 fixed
    assert convexity.net_lines_monotone([0, 0, 0, 0, 0, 1], 2) == 1  # u3^2 grows along k with u2 fixed


def test_net_line_differences_are_the_differences_of_the_net_lines():
    r = rng(14)
    net = fractions(ref.flat(ref.random_net(4, r), 4))
    for d in (1, 2, 3):
        for order in (1, 2, 3):
            diff = convexity.net_line_differences(net, d, order)
            lines = convexity.net_lines(net, d)
            # the differences of each line, line by line, are the lines of the difference net
            for m, row in enumerate(convexity.net_lines(diff, d)):
                line = lines[m + order].tolist()
                for _ in range(order):
                    line = [b - a for a, b in zip(line, line[1:])]
                assert row.tolist() == line


# ---------------------------------------------------------------------------------------------
# Joins
# ---------------------------------------------------------------------------------------------


def test_join_in_floats_matches_exact_and_the_other_net_is_untouched():
    r = rng(12)
    net = fractions(ref.flat(ref.random_net(4, r), 4))
    other = fractions(ref.flat(ref.random_net(4, r), 4))
    before = other.copy()
    u = fractions([-2, F(3, 2), F(3, 2)])
    exact = convexity.join(net, u, 2, other)
    flt = convexity.join(net.astype(float), u.astype(float), 2, other.astype(float))
    assert np.allclose(exact.astype(float), flt)
    assert (other == before).all()
    assert convexity.continuity_order(net.astype(float), flt, u.astype(float)) == 2
    assert convexity.join(net, u, 4).tolist() == convexity.extension(net, u).tolist()
    assert np.allclose(convexity.coplanar_pairs(net.astype(float), flt, [[0, 0], [4, 0], [1, 3]], [7.5, 4.5]), 0, atol=1e-9)
    residuals = convexity.join_residuals(net.astype(float), flt, u.astype(float))
    assert all(np.allclose(residuals[s], 0, atol=1e-9) for s in range(3)) and not np.allclose(residuals[3], 0)


def test_contact_order_extremes():
    a = [1.0, 2, 3, 4, 5, 6]
    assert convexity.contact_order(a, a, 2) == 2
    assert convexity.contact_order(a, [1.0, 2, 3, 9, 5, 6], 1) == -1  # b020 is on the edge u1 = 0
    assert convexity.contact_order(a, [1.0, 2, 3, 9, 5, 6], 2) == 1  # b020 is the far corner of u2 = 0


def test_obstruction_identities_hold_in_floats():
    r = rng(13)
    b = random_float_net(4, r)
    u = np.array([-0.7, -0.4, 2.1])
    o = convexity.c1_obstruction(b, u)
    assert np.allclose(o.forced[:, 1], u[0] * o.own[:, 1] + u[1] * o.own[:, 2])
    assert np.allclose(o.forced[:, 0], u[0] * o.own[:, 0] + u[2] * o.own[:, 2])
    assert not o.quadrilateral_convex and len(o.rows) == 2 and o.rows[1].shape == (4,)


def test_no_result_shares_memory_with_its_input():
    b = np.array([1.0, 2, 3, 4, 5, 6, 7, 8, 9, 10])
    exact = fractions(b.astype(int).tolist())
    results = [
        *convexity.net_lines(b, 3), *convexity.edge_rows(b, 1), convexity.extension(b, [-1, 1, 1]),
        convexity.join(b, [-1, 1, 1], 3), convexity.segment(b, [1, 0, 0], [1, 0, 0]),
        *convexity.net_lines(exact, 1), *convexity.edge_rows(exact, 2), convexity.join(exact, fractions([-1, 1, 1]), 1, exact),
        convexity.second_differences(b), convexity.d_nets(exact), *convexity.quadratic_decomposition(b[:6]),
    ]
    for out in results:
        assert not np.shares_memory(out, b) and not np.shares_memory(out, exact)


# ---------------------------------------------------------------------------------------------
# Hostile inputs
# ---------------------------------------------------------------------------------------------

Q = [1.0, 0, 0, 0, 0, 0]  # a good quadratic net
C = [1.0] * 10  # a good cubic net
XI = [1, -1, 0]
STAR = [-1, 1, 1]
TRI = [[0, 0], [1, 0], [0, 1]]

HOSTILE = [
    # (call, exception, the message's start)
    (lambda: convexity.derivative_net([1.0] * 5, XI), ValueError, r"net must hold \(n\+1\)\(n\+2\)/2 coefficients"),
    (lambda: convexity.derivative_net([1.0, NAN, 0], XI), ValueError, r"net must be finite"),
    (lambda: convexity.derivative_net(Q), ValueError, r"directions must hold at least one direction"),
    (lambda: convexity.derivative_net(Q, [1, 1, 0]), ValueError, r"directions\[0\] must be a direction in area coordinates, xi1 \+ xi2 \+ xi3 = 0"),
    (lambda: convexity.derivative_net(Q, XI, [0, 0, 0]), ValueError, r"directions\[1\] must be a direction, not the zero vector"),
    (lambda: convexity.derivative_net(Q, [1, -1]), ValueError, r"directions\[0\] must be a direction in area coordinates \(xi1, xi2, xi3\), shape \(3,\)"),
    (lambda: convexity.derivative_net(Q, [NAN, 0, 0]), ValueError, r"directions\[0\] must be finite"),
    (lambda: convexity.derivative_net(Q, [True, False, False]), TypeError, r"directions\[0\] must contain real numbers"),
    (lambda: convexity.derivative_net([1.0, 2, 3], XI, XI), ValueError, r"net must have degree n >= 2 for a derivative of order r = 2"),
    (lambda: convexity.derivative(Q, [0.5, 0.5, 0.5], XI), ValueError, r"u must be area coordinates with u1 \+ u2 \+ u3 = 1"),
    (lambda: convexity.hessian([1.0, 2, 3], [1, 0, 0]), ValueError, r"net must have degree n >= 2 for a Hessian"),
    (lambda: convexity.hessian(np.zeros((6, 2)), [1, 0, 0]), ValueError, r"net must be a scalar net, shape \(N,\)"),
    (lambda: convexity.diagonal_form(np.zeros((2, 2))), ValueError, r"matrix must be a 3 x 3 matrix"),
    (lambda: convexity.diagonal_form([[0, 1, 0], [0, 0, 0], [0, 0, 0]]), ValueError, r"matrix must be symmetric"),
    (lambda: convexity.second_differences([1.0, 2, 3]), ValueError, r"net must have degree n >= 2 for second differences"),
    (lambda: convexity.d_nets([1.0]), ValueError, r"net must have degree n >= 2 for D1, D2, D3"),
    (lambda: convexity.d_nets([1.0, 2, 3, 4, 5, float("inf")]), ValueError, r"net must be finite"),
    (lambda: convexity.d_values(Q, [1, 0]), ValueError, r"u must be area coordinates"),
    (lambda: convexity.conditions([1, 2]), ValueError, r"d must be triples \(D1, D2, D3\)"),
    (lambda: convexity.in_cone([1, 2, 3], tol=-1), ValueError, r"tol must be >= 0"),
    (lambda: convexity.decide(Q, method="guess"), ValueError, r"method must be 'subdivide' or 'elevate'"),
    (lambda: convexity.decide(Q, budget=0), ValueError, r"budget must be at least 1"),
    (lambda: convexity.decide(Q, budget=-3), ValueError, r"budget must be a non-negative integer"),
    (lambda: convexity.decide(Q, budget=True), TypeError, r"budget must be a non-negative integer"),
    (lambda: convexity.decide(Q, tol=NAN), ValueError, r"tol must be finite"),
    (lambda: convexity.decide([1.0, NAN, 0, 0, 0, 0]), ValueError, r"net must be finite"),
    (lambda: convexity.decide([1.0] * 7), ValueError, r"net must hold \(n\+1\)\(n\+2\)/2 coefficients .*got 7"),
    (lambda: convexity.convex_net_inequalities([1.0] * 4), ValueError, r"net must hold"),
    (lambda: convexity.is_convex_net(Q, tol=-1e-3), ValueError, r"tol must be >= 0"),
    (lambda: convexity.weak_convexity([1.0, 2, 3]), ValueError, r"net must have degree n >= 2"),
    (lambda: convexity.is_weakly_convex_net(np.zeros((3, 3))), ValueError, r"net must be a scalar net"),
    (lambda: convexity.quadratic_decomposition(C), ValueError, r"net must be quadratic"),
    (lambda: convexity.net_lines(Q, 4), ValueError, r"direction must be 1, 2 or 3"),
    (lambda: convexity.net_lines(Q, 1.0), TypeError, r"direction must be a non-negative integer"),
    (lambda: convexity.net_line_differences(Q, 3, 0), ValueError, r"order must be at least 1"),
    (lambda: convexity.net_line_differences(Q, 3, 3), ValueError, r"net must have degree n >= 3"),
    (lambda: convexity.net_lines_monotone([1.0], 3), ValueError, r"net must have degree n >= 1"),
    (lambda: convexity.net_lines_convex(Q, 0), ValueError, r"direction must be 1, 2 or 3"),
    (lambda: convexity.segment(Q, [[1, 0, 0]], [0, 1, 0]), ValueError, r"u0 must be one point"),
    (lambda: convexity.segment(Q, [1, 0, 0], [0, 1, 1]), ValueError, r"u1 must be area coordinates"),
    (lambda: convexity.line_restriction(Q, 3, 2), ValueError, r"c must be in \[0, 1\]"),
    (lambda: convexity.line_restriction(Q, 3, NAN), ValueError, r"c must be finite"),
    (lambda: convexity.edge_rows(Q, 0), ValueError, r"edge must be 1, 2 or 3"),
    (lambda: convexity.edge_rows(Q, 1, 3), ValueError, r"r must be at most the degree n = 2"),
    (lambda: convexity.contact_order(Q, C), ValueError, r"b and c must be nets of the same degree"),
    (lambda: convexity.contact_order(Q, Q, 1, tol=-1), ValueError, r"tol must be >= 0"),
    (lambda: convexity.extension(Q, [-1, 1]), ValueError, r"u_star must be area coordinates"),
    (lambda: convexity.extension(Q, [-1, 1, 2]), ValueError, r"u_star must be area coordinates with u1 \+ u2 \+ u3 = 1"),
    (lambda: convexity.extension(Q, [0, 0.5, 0.5]), ValueError, r"u_star must not lie on the line of the edge T2T3"),
    (lambda: convexity.extension(Q, [0.5, 0.25, 0.25]), ValueError, r"u_star must be beyond the edge T2T3"),
    (lambda: convexity.extension(Q, [NAN, 1, 0]), ValueError, r"u_star must be finite"),
    (lambda: convexity.join(Q, STAR, 3), ValueError, r"r must be at most the degree n = 2"),
    (lambda: convexity.join(Q, STAR, 1, C), ValueError, r"net and other must be nets of the same degree"),
    (lambda: convexity.join(Q, STAR, -1), ValueError, r"r must be a non-negative integer"),
    (lambda: convexity.continuity_order(Q, C, STAR), ValueError, r"b and c must be nets of the same degree"),
    (lambda: convexity.join_residuals(Q, Q, [0, 1, 0]), ValueError, r"u_star must not lie on the line"),
    (lambda: convexity.coplanar_pairs(Q, Q, TRI, [0.5, 0.5]), ValueError, r"t_star is degenerate"),
    (lambda: convexity.coplanar_pairs([1.0], [1.0], TRI, [1, 1]), ValueError, r"b must have degree n >= 1"),
    (lambda: convexity.coplanar_pairs(Q, Q, [[0, 0], [1, 1], [2, 2]], [1, 1]), ValueError, r"triangle is degenerate"),
    (lambda: convexity.coplanar_pairs(Q, Q, TRI, [1, 1, 1]), ValueError, r"t_star must be points of the plane"),
    (lambda: convexity.c1_obstruction([1.0, 2, 3], STAR), ValueError, r"net must have degree n >= 2 for Grandine's obstruction"),
    (lambda: convexity.c1_obstruction(Q, [-1e-16, 0.5, 0.5 + 1e-16]), ValueError, r"u_star is so close to the line"),
    (lambda: convexity.split_convexity(Q, [1 / 3, 1 / 3]), ValueError, r"u must be area coordinates"),
    (lambda: convexity.is_c1_in_space(Q, C, TRI, [1, 1]), ValueError, r"b and c must be nets of the same degree"),
    (lambda: convexity.is_c1_in_space(Q, Q, TRI, [1, 1], tol=-1), ValueError, r"tol must be >= 0"),
    (lambda: convexity.grandine_example(1), ValueError, r"n must be at least 2"),
    (lambda: convexity.grandine_example(2.0), TypeError, r"n must be a non-negative integer"),
    (lambda: convexity.split_convexity(np.zeros((6, 3))), ValueError, r"net must be a scalar net"),
    (lambda: convexity.cartesian_direction(TRI, [1, 0, 0]), ValueError, r"vector must be points of the plane"),
    (lambda: convexity.cartesian_direction([[0, 0], [1, 1], [2, 2]], [1, 0]), ValueError, r"triangle is degenerate"),
]


@pytest.mark.parametrize("call, error, message", HOSTILE, ids=[f"hostile-{i}" for i in range(len(HOSTILE))])
def test_hostile_inputs_are_refused_by_name(call, error, message):
    with pytest.raises(error, match="^" + message):
        call()


def test_every_public_function_is_exercised_by_the_hostile_table():
    import inspect

    source = inspect.getsource(inspect.getmodule(test_hostile_inputs_are_refused_by_name))
    table = source[source.index("HOSTILE = ["): source.index("@pytest.mark.parametrize(\"call, error, message\"")]
    functions = {name for name in convexity.__all__ if inspect.isfunction(getattr(convexity, name))}
    assert {name for name in functions if f"convexity.{name}(" not in table} == set()
