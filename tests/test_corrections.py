"""Checks of the corrections of issue 12 ("Corrections"): every new numeric claim of the pages.

Each test names the inventory item of ../shared/CONTENT.md that its claim belongs to. The
expected values are derived here, by exact arithmetic (fractions) or by a direct formula,
independently of the library code that the pages also use.
"""

from __future__ import annotations

import math
import re
from fractions import Fraction as Fr
from pathlib import Path

import numpy as np
import pytest

from cagd import bernstein, curves, operator, rational

BOOK = Path(__file__).resolve().parents[1] / "book"


# --------------------------------------------------------------------------- exact helpers

def bernstein_value(coefficients, t):
    """sum_i a_i B_i^n(t), term by term from the definition (exact for Fractions)."""
    n = len(coefficients) - 1
    return sum(math.comb(n, i) * t**i * (1 - t) ** (n - i) * a for i, a in enumerate(coefficients))


def to_power(coefficients):
    """Power coefficients c_k = C(n,k) Δ^k a_0 (formula (21) of C2.7), exact."""
    n = len(coefficients) - 1
    out = []
    for k in range(n + 1):
        delta = sum((-1) ** (k - j) * math.comb(k, j) * coefficients[j] for j in range(k + 1))
        out.append(math.comb(n, k) * delta)
    return out


def poly_mul(p, q):
    out = [Fr(0)] * (len(p) + len(q) - 1)
    for i, a in enumerate(p):
        for j, b in enumerate(q):
            out[i + j] += a * b
    return out


def poly_value(p, t):
    return sum(c * t**k for k, c in enumerate(p))


def exact_rank(rows):
    """Rank of a matrix of Fractions by Gaussian elimination."""
    m = [list(r) for r in rows]
    rank, cols = 0, len(m[0])
    for c in range(cols):
        pivot = next((r for r in range(rank, len(m)) if m[r][c] != 0), None)
        if pivot is None:
            continue
        m[rank], m[pivot] = m[pivot], m[rank]
        for r in range(len(m)):
            if r != rank and m[r][c] != 0:
                f = m[r][c] / m[rank][c]
                m[r] = [x - f * y for x, y in zip(m[r], m[rank])]
        rank += 1
    return rank


def rational_point(points, weights, t):
    """R(t) by (10), exactly for Fractions."""
    n = len(points) - 1
    basis = [math.comb(n, i) * t**i * (1 - t) ** (n - i) for i in range(n + 1)]
    w = sum(b * wi for b, wi in zip(basis, weights))
    return tuple(sum(b * wi * p[k] for b, wi, p in zip(basis, weights, points)) / w
                 for k in range(len(points[0])))


def sign_changes(values, tol=0.0):
    signs = [1 if v > tol else -1 for v in values if abs(v) > tol]
    return sum(1 for a, b in zip(signs, signs[1:]) if a != b)


# --------------------------------------------------------------------------- C4.6 conic condition

B_CE = [(Fr(0), Fr(0)), (Fr(2, 3), Fr(4, 3)), (Fr(4, 3), Fr(4, 3)), (Fr(2), Fr(0))]
W_CE = [Fr(1), Fr(2), Fr(1), Fr(1)]


def homogeneous_components(points, weights):
    """Power forms of X, Y, W of the homogeneous curve (exact)."""
    X = to_power([w * p[0] for p, w in zip(points, weights)])
    Y = to_power([w * p[1] for p, w in zip(points, weights)])
    W = to_power(list(weights))
    return X, Y, W


def test_C4_6_not_sufficient_the_printed_condition_holds_but_the_weighted_one_fails():
    """C4.6-not-sufficient: Δ³ b_0 = 0 for the points, Δ³ of the homogeneous points = (2, 4, 3)."""
    b, w = B_CE, W_CE
    d3 = [b[3][k] - 3 * b[2][k] + 3 * b[1][k] - b[0][k] for k in range(2)]
    assert d3 == [0, 0]
    h = [(wi * p[0], wi * p[1], wi) for p, wi in zip(b, w)]
    assert h == [(0, 0, 1), (Fr(4, 3), Fr(8, 3), 2), (Fr(4, 3), Fr(4, 3), 1), (2, 0, 1)]
    d3h = tuple(h[3][k] - 3 * h[2][k] + 3 * h[1][k] - h[0][k] for k in range(3))
    assert d3h == (2, 4, 3)
    # the power forms printed in the proof
    X, Y, W = homogeneous_components(b, w)
    assert X == [0, 4, -4, 2] and Y == [0, 8, -12, 4] and W == [1, 3, -6, 3]
    assert Y == poly_mul(poly_mul([0, 4], [1, -1]), [2, -1])        # 4t(1-t)(2-t)
    # the three points on the x-axis, at t = 0, 1, 2
    assert [poly_value(W, t) for t in (0, 1, 2)] == [1, 1, 7]
    assert [rational_point(b, w, Fr(t)) for t in (0, 1, 2)] == [(0, 0), (2, 0), (Fr(8, 7), 0)]
    # and Y > 0, W > 0 inside (0, 1)
    for k in range(1, 20):
        t = Fr(k, 20)
        assert poly_value(Y, t) > 0 and poly_value(W, t) > 0


def test_C4_6_not_sufficient_the_cubic_lies_on_no_conic():
    """C4.6-not-sufficient: X², XY, Y², XW, YW, W² are linearly independent (rank 6)."""
    X, Y, W = homogeneous_components(B_CE, W_CE)
    products = [poly_mul(X, X), poly_mul(X, Y), poly_mul(Y, Y), poly_mul(X, W), poly_mul(Y, W),
                poly_mul(W, W)]
    assert exact_rank(products) == 6             # no nontrivial conic a x² + ... + f = 0
    # the same with equal weights: a parabola, the products are dependent
    Xe, Ye, We = homogeneous_components(B_CE, [Fr(1)] * 4)
    equal = [poly_mul(Xe, Xe), poly_mul(Xe, Ye), poly_mul(Ye, Ye), poly_mul(Xe, We),
             poly_mul(Ye, We), poly_mul(We, We)]
    assert exact_rank(equal) < 6


def test_C4_6_not_sufficient_five_point_conic_misses_a_sixth_point():
    """C4.6-not-sufficient, independently in floats: the conic through five curve points
    misses the curve elsewhere, and the library agrees that the curve is no conic."""
    b = np.array(B_CE, dtype=float)
    w = np.array(W_CE, dtype=float)
    pts = np.array([[float(c) for c in rational_point(B_CE, W_CE, Fr(k, 5))] for k in range(5)])
    M = np.column_stack([pts[:, 0] ** 2, pts[:, 0] * pts[:, 1], pts[:, 1] ** 2, pts[:, 0], pts[:, 1],
                         np.ones(5)])
    coef = np.linalg.svd(M)[2][-1]
    for t in (Fr(1, 2), Fr(9, 10), Fr(1, 3)):
        x, y = (float(c) for c in rational_point(B_CE, W_CE, t))
        residual = coef @ [x * x, x * y, y * y, x, y, 1.0]
        assert abs(residual) > 1e-5 * np.abs(coef).max()   # rounding errors are ~1e-16
    assert not rational.is_conic(b, w)
    assert not rational.is_degree_reducible(b, w)
    assert rational.is_conic(b, np.ones(4)) and rational.is_degree_reducible(b, np.ones(4))
    assert np.allclose(rational.evaluate(b, w, [0.0, 1.0, 2.0]), [[0, 0], [2, 0], [8 / 7, 0]])


def test_C4_6_conic_condition_is_sufficient_for_an_elevated_quadratic():
    """C4.6-conic-condition: a rational quadratic elevated to degree three has Δ³ ĥ = 0."""
    q = [(Fr(1), Fr(0), Fr(1)), (Fr(1), Fr(1), Fr(1)), (Fr(0), Fr(2), Fr(2))]   # homogeneous
    h = [q[0]] + [tuple(Fr(i, 3) * q[i - 1][k] + (1 - Fr(i, 3)) * q[i][k] for k in range(3))
                  for i in (1, 2)] + [q[2]]
    assert tuple(h[3][k] - 3 * h[2][k] + 3 * h[1][k] - h[0][k] for k in range(3)) == (0, 0, 0)


# --------------------------------------------------------------------------- C4.6 conic arcs

def barycentric(p0, p1, p2, x):
    """(τ0, τ1, τ2) with x = Σ τ_k p_k and Σ τ_k = 1, by Cramer's rule (exact for Fractions)."""
    def det(a, b, c):
        return (b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1])
    total = det(p0, p1, p2)
    return det(x, p1, p2) / total, det(p0, x, p2) / total, det(p0, p1, x) / total


def test_C4_6_conic_arcs_hyperbola_arc_is_a_rational_quadratic_with_w_5_4():
    """C4.6-conic-arcs: xy = 1 from (1/2, 2) to (2, 1/2): p1 = (4/5, 4/5), τ(1,1) = (2/9, 5/9, 2/9),
    w = 5/4, and the curve lies on xy = 1 exactly; no other positive w does."""
    p0, p2 = (Fr(1, 2), Fr(2)), (Fr(2), Fr(1, 2))
    # the tangent of xy = 1 at (a, 1/a) is x/a + a y = 2; intersect the two tangents
    (a0, b0), (a2, b2) = (1 / p0[0], p0[0]), (1 / p2[0], p2[0])
    d = a0 * b2 - a2 * b0
    p1 = ((2 * b2 - 2 * b0) / d, (2 * a0 - 2 * a2) / d)
    assert p1 == (Fr(4, 5), Fr(4, 5))
    assert (4 - 4 * p1[0], 1 - p1[0] / 4) == (p1[1], p1[1])     # y = 4 - 4x and y = 1 - x/4
    tau = barycentric(p0, p1, p2, (Fr(1), Fr(1)))
    assert tau == (Fr(2, 9), Fr(5, 9), Fr(2, 9))
    w2 = tau[1] ** 2 / (4 * tau[0] * tau[2])                   # w² = τ1² / (4 τ0 τ2)
    assert w2 == Fr(25, 16)
    w = Fr(5, 4)
    for k in range(11):
        x, y = rational_point([p0, p1, p2], [1, w, 1], Fr(k, 10))
        assert x * y == 1
        assert min(barycentric(p0, p1, p2, (x, y))) >= 0       # inside the closed triangle
    assert rational_point([p0, p1, p2], [1, w, 1], Fr(1, 2)) == (1, 1)
    for other in (Fr(1), Fr(3, 2), Fr(1, 2)):
        x, y = rational_point([p0, p1, p2], [1, other, 1], Fr(1, 2))
        assert x * y != 1
    coef = rational.implicit_conic(np.array([p0, p1, p2], dtype=float), [1.0, 1.25, 1.0])
    assert np.allclose(coef, [0, 1, 0, 0, 0, -1], atol=1e-9)     # the library finds xy - 1 = 0


def test_C4_6_conic_arcs_circle_and_ellipse_quarters_have_w_sqrt2_over_2():
    """C4.6-conic-arcs: the quarter circle (τ = (1-√2/2, √2-1, 1-√2/2), w = √2/2) and its affine
    image, the quarter of x²/4 + y² = 1 from (2, 0) to (0, 1) with p1 = (2, 1)."""
    r = math.sqrt(2) / 2
    tau = barycentric((1.0, 0.0), (1.0, 1.0), (0.0, 1.0), (r, r))
    assert np.allclose(tau, [1 - r, math.sqrt(2) - 1, 1 - r])
    w = tau[1] / (2 * math.sqrt(tau[0] * tau[2]))
    assert w == pytest.approx(r, abs=1e-15)
    t = np.linspace(0, 1, 201)
    circle = rational.evaluate([[1, 0], [1, 1], [0, 1]], [1, w, 1], t)
    assert np.abs(np.hypot(circle[:, 0], circle[:, 1]) - 1).max() < 1e-14
    ellipse = rational.evaluate([[2, 0], [2, 1], [0, 1]], [1, w, 1], t)
    assert np.abs(ellipse[:, 0] ** 2 / 4 + ellipse[:, 1] ** 2 - 1).max() < 1e-14
    assert np.all(ellipse >= -1e-15)                             # the quarter in the first quadrant
    # w < 1 for the ellipse, w > 1 for the hyperbola above (Exercise 4.5)
    assert w < 1 < 1.25


# --------------------------------------------------------------------------- S3 projective maps

def test_S3_projective_invariance_on_a_cubic():
    """S3-projective: T(R(t)) is the rational curve of T(b_i) with weights ω_i (c·b_i + δ); the
    polynomial curve of the mapped points is a different curve."""
    A = np.array([[1.0, 0.3], [-0.2, 0.9]])
    a = np.array([0.5, -1.0])
    c = np.array([0.25, 0.1])
    delta = 1.0
    M = np.block([[A, a[:, None]], [c[None, :], np.array([[delta]])]])
    assert abs(np.linalg.det(M)) > 0.1

    def T(x):
        x = np.asarray(x, dtype=float)
        return (x @ A.T + a) / (x @ c + delta)[..., None]

    b = np.array([[0.0, 0.0], [1.0, 2.0], [3.0, 2.0], [4.0, 0.0]])
    for w in (np.ones(4), np.array([1.0, 2.0, 0.5, 1.5])):
        denominators = b @ c + delta
        assert np.all(denominators > 0)
        t = np.linspace(0, 1, 101)
        image = T(rational.evaluate(b, w, t))
        mapped = rational.evaluate(T(b), w * denominators, t)
        assert np.abs(image - mapped).max() < 1e-13
    naive = curves.evaluate(T(b), t)            # the polynomial curve of the mapped points
    assert np.abs(T(curves.evaluate(b, t)) - naive).max() > 1e-2
    # the weights of the image of a polynomial curve are not all equal
    assert np.ptp(b @ c + delta) > 0.5


# --------------------------------------------------------------------------- C4.5 arcs, (18)

def test_C4_5_arc_spans_less_than_two_thirds_of_the_circle():
    """C4.5-arc: for -π/6 < θ < π/2 the weights are positive and the span π - 2θ < 4π/3; the
    bound is not attained, since ω = 0 at θ = -π/6."""
    for theta in np.linspace(-math.pi / 6, math.pi / 2, 400)[1:-1]:
        lam, omega = rational.circular_arc_parameters(theta)
        assert omega > 0 and lam > 0
        assert math.pi - 2 * theta < 4 * math.pi / 3
        arc = rational.circular_arc(theta)
        q = rational.evaluate(arc.points, arc.weights, np.linspace(0, 1, 101))
        assert np.abs(np.hypot(q[:, 0], q[:, 1]) - 1).max() < 1e-9
    assert (1 + 2 * math.sin(-math.pi / 6)) / 3 == pytest.approx(0.0, abs=1e-15)


def test_C4_5_condition_18_the_t3_coefficient_and_its_sign():
    """C4.5 (18): the t³ coefficient of ξ is Δ³a_0 = 6ω(cos θ - λ sin θ) - 2 cos θ, and it
    vanishes for the λ, ω of (26), (27)."""
    rng = np.random.default_rng(12)
    for theta, lam, omega in rng.uniform([-0.5, 0.1, 0.1], [1.5, 3.0, 2.0], size=(20, 3)):
        c, s = math.cos(theta), math.sin(theta)
        xi = [c, omega * (c - lam * s), omega * (-c + lam * s), -c]
        top = to_power(xi)[3]
        assert top == pytest.approx(6 * omega * (c - lam * s) - 2 * c, abs=1e-12)
        assert top == pytest.approx(bernstein.to_power(xi)[3], abs=1e-12)
    for theta in (-0.4, 0.0, 0.3, 1.2):
        lam, omega = rational.circular_arc_parameters(theta)
        c, s = math.cos(theta), math.sin(theta)
        assert 3 * omega * (c - lam * s) == pytest.approx(c, abs=1e-12)      # (18)


# --------------------------------------------------------------------------- C2.T2.7 smoothing

@pytest.mark.parametrize("n", [2, 3, 5, 8])
def test_C2_T2_7_smoothing_exception_x_plus_sin(n):
    """C2.T2.7-smoothing: f(x) = x + sin(nπx) has B^n f = x; the line y = x meets the graph of
    f at n - 1 points of (0, 1), and S^-(f - x) = n - 1 while S^-(B^n f - x) = 0."""
    f = lambda x: x + np.sin(n * np.pi * x)
    samples = operator.coefficients(f, n)
    assert np.abs(samples - np.arange(n + 1) / n).max() < 1e-14
    x = np.linspace(0, 1, 20001)
    assert np.abs(operator.bernstein_polynomial(f, n, x) - x).max() < 1e-13
    assert np.allclose(bernstein.to_power(samples)[:2], [0, 1], atol=1e-13)
    # the meeting points of f with y = x in (0, 1): the zeros k/n, 0 < k < n
    zeros = [k / n for k in range(1, n)]
    assert all(abs(f(z) - z) < 1e-13 for z in zeros)
    grid = np.linspace(0, 1, 20 * n + 1)[1:-1] + 0.5 / (20 * n)   # avoids the nodes k/n
    assert sign_changes(f(grid) - grid) == n - 1


def _check_variation_diminishing(f, n, alpha, beta):
    x = np.linspace(0, 1, 4001)
    nodes = np.arange(n + 1) / n
    c = f(nodes) - (alpha * nodes + beta)
    g = operator.bernstein_polynomial(f, n, x) - (alpha * x + beta)
    grid = np.union1d(x, nodes)
    s_c = sign_changes(c, 1e-12)
    assert sign_changes(g, 1e-12) <= s_c <= sign_changes(f(grid) - (alpha * grid + beta), 1e-12)
    return s_c


def test_C2_T2_7_sign_changes_are_diminished_on_examples():
    """C2.T2.7-smoothing: S^-(B^n f - ℓ) <= S^-(c) <= S^-(f - ℓ) for several f, n and lines."""
    fs = [lambda x: np.sin(7 * x) + x, lambda x: np.abs(x - 0.4), lambda x: np.cos(13 * x) * x,
          lambda x: np.where(x < 0.55, -1.0, 1.0), lambda x: x ** 3 - x / 2]
    rng = np.random.default_rng(3)
    for f in fs:
        for n in (3, 6, 11, 20):
            for alpha, beta in rng.uniform(-1, 1, size=(4, 2)):
                _check_variation_diminishing(f, n, alpha, beta)


def test_C2_T2_7_zeros_with_multiplicity_are_bounded_by_sign_changes():
    """C2.T2.7-smoothing (Descartes): a nonzero Σ c_i B_i^n has at most S^-(c) zeros in (0, 1),
    counted with multiplicity; (1 - 2x)^n, with c_i = (-1)^i, attains it with one n-fold zero."""
    rng = np.random.default_rng(5)
    for _ in range(200):
        n = int(rng.integers(2, 9))
        c = rng.integers(-3, 4, size=n + 1).astype(float)
        if not c.any():
            continue
        y_poly = [math.comb(n, i) * c[i] for i in range(n + 1)]      # Σ C(n,i) c_i y^i
        roots = np.roots(y_poly[::-1]) if np.any(y_poly[1:]) else np.array([])
        positive = [r for r in roots if abs(r.imag) < 1e-7 and r.real > 1e-9]
        assert len(positive) <= sign_changes(c)
    n = 6
    alt = [(-1) ** i for i in range(n + 1)]
    assert sign_changes(alt) == n
    x = np.linspace(0, 1, 11)
    assert np.allclose(bernstein.evaluate(np.array(alt, dtype=float), x), (1 - 2 * x) ** n)


def test_C2_T2_7_smoothing_needs_continuity_for_meeting_points():
    """C2.T2.7-smoothing: a step function crosses y = 0 without meeting it, B^n f meets it."""
    f = lambda x: np.where(x < 0.5, -1.0, 1.0)
    x = np.linspace(0, 1, 2001)
    assert not np.any(f(x) == 0)
    g = operator.bernstein_polynomial(f, 5, x)
    assert sign_changes(g) == 1                 # so B^5 f has a zero in (0, 1)


# --------------------------------------------------------------------------- C2.T2.2 Farin

def hypergeometric_elevation(a, r):
    """a_i^{(N)} = Σ_j C(i,j) C(N-i,n-j) / C(N,n) a_j (the second form of the lemma)."""
    n, N = len(a) - 1, len(a) - 1 + r
    return [sum(Fr(math.comb(i, j) * math.comb(N - i, n - j), math.comb(N, n)) * a[j]
                for j in range(n + 1)) for i in range(N + 1)]


def test_C2_T2_2_repeated_elevation_lemma():
    """C2.T2.2-repeated: the two forms of the weights agree, and equal r single elevations."""
    for n in range(0, 6):
        for r in range(0, 7):
            N = n + r
            for i in range(N + 1):
                for j in range(max(0, i - r), min(n, i) + 1):
                    assert Fr(math.comb(n, j) * math.comb(r, i - j), math.comb(N, i)) == \
                        Fr(math.comb(i, j) * math.comb(N - i, n - j), math.comb(N, n))
    a = [Fr(3), Fr(-1, 2), Fr(2), Fr(0), Fr(5, 3)]
    for r in (1, 3, 10):
        stepwise = list(a)
        for _ in range(r):                       # formula (9), one degree at a time
            m = len(stepwise)
            stepwise = [Fr(i, m) * (stepwise[i - 1] if i > 0 else 0)
                        + (1 - Fr(i, m)) * (stepwise[i] if i < m else 0) for i in range(m + 1)]
        assert hypergeometric_elevation(a, r) == stepwise
        assert list(bernstein.elevate(a, r)) == stepwise


def test_C2_T2_2_rate_for_x_squared_is_exactly_one_over_N_minus_1():
    """C2.T2.2-rate: for x² = (0,0,1), a_i - (i/N)² = -(i/N)(1-i/N)/(N-1), and the largest
    error is about 1/(4(N-1)): the rate 1/r cannot be improved."""
    a = [Fr(0), Fr(0), Fr(1)]
    for r in (1, 2, 7, 30, 101):
        N = 2 + r
        el = hypergeometric_elevation(a, r)
        assert el == [Fr(i * (i - 1), N * (N - 1)) for i in range(N + 1)]
        errors = [el[i] - Fr(i, N) ** 2 for i in range(N + 1)]
        assert errors == [-Fr(i, N) * (1 - Fr(i, N)) / (N - 1) for i in range(N + 1)]
        assert all(e < 0 for e in errors[1:-1])
        worst = max(abs(e) for e in errors)
        assert worst <= Fr(2 * 1, 2 * N)                              # n(n-1)/(2N) osc, osc = 1
        assert Fr(1, 4 * (N - 1)) - Fr(1, 4 * N * N * (N - 1)) <= worst <= Fr(1, 4 * (N - 1))


def test_C2_T2_2_rate_bounds_hold_exactly_on_a_quartic():
    """C2.T2.2-rate: |a_i^{(N)} - p(i/N)| <= n(n-1)/(2N) osc(a) at the vertices and
    |p̂_N - p| <= n(n+1)/(2N) osc(a) between them; N times the vertex error settles."""
    a = [Fr(1), Fr(-2), Fr(3, 2), Fr(-1, 3), Fr(2)]
    n = len(a) - 1
    osc = max(a) - min(a)
    scaled = []
    for r in (1, 4, 16, 64, 128):
        N = n + r
        el = hypergeometric_elevation(a, r)
        node_errors = [abs(el[i] - bernstein_value(a, Fr(i, N))) for i in range(N + 1)]
        assert max(node_errors) <= Fr(n * (n - 1), 2 * N) * osc
        for i in range(N):                                            # between the vertices
            for lam in (Fr(1, 4), Fr(1, 2), Fr(5, 7)):
                x = (i + lam) / N
                polygon = (1 - lam) * el[i] + lam * el[i + 1]
                assert abs(polygon - bernstein_value(a, x)) <= Fr(n * (n + 1), 2 * N) * osc
        scaled.append(N * max(node_errors))
    assert scaled[-1] > 0.1                                           # not faster than 1/N
    assert abs(scaled[-1] - scaled[-2]) < 0.05 * scaled[-1]            # N · error settles


def test_C3_4_farin_curves_bound_with_the_diameter():
    """C3.4-farin-curves: |b_i^{(N)} - P(i/N)| <= n(n-1)/(2N) δ and the polygon is within
    n(n+1)/(2N) δ of the curve, δ the diameter of the control points."""
    b = np.array([[0.0, 0.0], [1.0, 3.0], [2.5, -1.0], [4.0, 2.0], [5.0, 0.0]])
    n = len(b) - 1
    delta = max(np.linalg.norm(p - q) for p in b for q in b)
    for r in (1, 5, 25, 100):
        N = n + r
        el = curves.elevate(b, r)
        nodes = np.arange(N + 1) / N
        assert np.linalg.norm(el - curves.evaluate(b, nodes), axis=1).max() <= n * (n - 1) / (2 * N) * delta
        t = np.linspace(0, 1, 50 * N + 1)
        polygon = np.column_stack([np.interp(t, nodes, el[:, k]) for k in range(2)])
        assert np.linalg.norm(polygon - curves.evaluate(b, t), axis=1).max() <= n * (n + 1) / (2 * N) * delta


# --------------------------------------------------------------------------- S2.4, S2.5 slips

def test_S2_4_direct_bernstein_sum_is_accurate_the_power_form_is_not():
    """S2.4 footnote: the Bernstein sum from the definition is as accurate as de Casteljau's
    algorithm; the power form of the same degree-30 curve loses many digits."""
    rng = np.random.default_rng(1)
    c = rng.random((31, 2))
    exact = [float(bernstein_value([Fr(float(v)) for v in c[:, k]], Fr(3, 4))) for k in range(2)]
    direct = np.array([sum(math.comb(30, i) * 0.75**i * 0.25 ** (30 - i) * c[i, k]
                           for i in range(31)) for k in range(2)])
    casteljau = curves.de_casteljau(c, 0.75)[-1][0]
    power = bernstein.to_power(c)
    horner = np.polyval(power[::-1], 0.75)
    assert np.abs(direct - exact).max() < 1e-13
    assert np.abs(casteljau - exact).max() < 1e-13
    assert np.abs(horner - exact).max() > 1e-8


def test_S2_5_right_piece_has_the_points_p_i_to_the_n_minus_i():
    """S2.5 footnote: the right piece's control points are p_i^{n-i}(t0), not p_i^i(t0)."""
    b = np.array([[0.0, 0.0], [1.0, 2.0], [3.0, 2.0], [4.0, 0.0], [5.0, 1.0]])
    n, t0 = len(b) - 1, 0.3
    levels = curves.de_casteljau(b, t0)              # levels[r][i] = p_i^r(t0)
    right = np.array([levels[n - i][i] for i in range(n + 1)])
    s = np.linspace(0, 1, 11)
    assert np.allclose(curves.evaluate(right, s), curves.evaluate(b, t0 + (1 - t0) * s))
    assert np.allclose(right, curves.subdivide(b, t0)[1])
    assert all(len(levels[i]) <= i for i in range(n // 2 + 1, n + 1))   # p_i^i does not exist


def test_C3_1_de_casteljau_was_published_later_and_no_dangling_chapters():
    """C3.1 / C1.1: 'not published at the time' with Formes à pôles (1985) cited; no promise of
    chapters that this edition does not have."""
    bib = (BOOK / "references.bib").read_text()
    assert re.search(r"@book\{decasteljau1985,", bib) and "Formes à pôles" in bib
    for page in ("history", "bezier-curves"):
        text = (BOOK / f"{page}.md").read_text()
        assert "decasteljau1985" in text
        assert re.search(r"not\s+published\s+at\s+the\s+time", text)
    text = "\n".join(p.read_text() for p in BOOK.glob("*.md"))
    assert "chapter on Coons surfaces" not in text
    assert "planned for a later edition" not in text
