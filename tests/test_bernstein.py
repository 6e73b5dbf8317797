"""Unit and property tests of :mod:`cagd.bernstein` (Chang C2.1–C2.5, Štampar S2.1, S2.7, S2.8).

Every expected value is computed independently of the code under test: from the definition
``p(t) = sum_i C(n, i) t^i (1 - t)^(n - i) a_i`` in exact rational arithmetic
(:class:`fractions.Fraction`; a float converts to a Fraction exactly), from a power-basis
expansion written out here, or from numbers printed in the sources.

Floating-point results are compared with the exact value within a bound of the usual
backward-error form ``c (n + 1) eps sum_i |a_i| |B_i^n(t)|``: a few ulps of the sum of the
absolute values of the terms, which is what both de Casteljau and the VS (Horner) scheme
guarantee, also for t outside [0, 1] where the terms no longer form a convex combination.
"""

from __future__ import annotations

import math
from fractions import Fraction

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from cagd import bernstein
from exact import abs_bound, exact_basis, exact_value, poly_diff, poly_eval, poly_mul, power_from_definition, trimmed

EPS = np.finfo(float).eps
TINY = Fraction(2) ** -1000  # absolute slack for results that underflow (|value| < 1e-300)
SETTINGS = settings(max_examples=60, deadline=None)

# ---------------------------------------------------------------------------------------------
# Exact helpers, written from the definitions (they do not call cagd)
# ---------------------------------------------------------------------------------------------


def fractions_array(values) -> np.ndarray:
    return np.array([Fraction(v) for v in values], dtype=object)


# ---------------------------------------------------------------------------------------------
# Strategies
# ---------------------------------------------------------------------------------------------

coefficient = st.floats(min_value=-100, max_value=100, allow_nan=False, allow_infinity=False)
param_inside = st.floats(min_value=0.0, max_value=1.0, allow_nan=False)
param_anywhere = st.floats(min_value=-2.0, max_value=3.0, allow_nan=False)
small_fraction = st.fractions(min_value=-10, max_value=10, max_denominator=12)


@st.composite
def scalar_polys(draw, max_degree=12):
    n = draw(st.integers(0, max_degree))
    return np.array(draw(st.lists(coefficient, min_size=n + 1, max_size=n + 1)))


@st.composite
def curves(draw, max_degree=10):
    n = draw(st.integers(0, max_degree))
    d = draw(st.integers(1, 3))
    rows = draw(st.lists(st.lists(coefficient, min_size=d, max_size=d), min_size=n + 1, max_size=n + 1))
    return np.array(rows)


@st.composite
def exact_polys(draw, max_degree=8, min_degree=0):
    n = draw(st.integers(min_degree, max_degree))
    return fractions_array(draw(st.lists(small_fraction, min_size=n + 1, max_size=n + 1)))


# ---------------------------------------------------------------------------------------------
# The basis (C2.1, S2.1)
# ---------------------------------------------------------------------------------------------


@SETTINGS
@given(st.integers(0, 15), param_anywhere)
def test_basis_partition_of_unity_for_every_real_t(n, t):
    # sum_i B_i^n(t) = ((1-t) + t)^n = 1 for every real t; the rounding error is bounded by the
    # sum of |B_i^n(t)| = (|t| + |1-t|)^n, which is 1 on [0, 1] and grows outside.
    values = bernstein.basis(n, np.arange(n + 1), t)
    bound = (abs(t) + abs(1 - t)) ** n
    assert abs(values.sum() - 1.0) <= 4 * (n + 2) * EPS * bound


@SETTINGS
@given(st.integers(0, 15), param_anywhere)
def test_basis_matches_definition(n, t):
    values = bernstein.basis(n, np.arange(n + 1), t)
    for i in range(n + 1):
        exact = exact_basis(n, i, t)
        assert abs(Fraction(float(values[i])) - exact) <= 4 * (n + 2) * EPS * abs(exact) + TINY


@SETTINGS
@given(st.integers(0, 15), st.integers(-1024, 2048))
def test_basis_symmetry(n, k):
    # B_i^n(1 - t) = B_{n-i}^n(t) for every real t; t = k/1024 makes 1 - t exact in floats
    t = k / 1024
    i = np.arange(n + 1)
    left = bernstein.basis(n, i, 1.0 - t)
    right = bernstein.basis(n, n - i, t)
    np.testing.assert_allclose(left, right, rtol=8 * (n + 1) * EPS, atol=0)


@SETTINGS
@given(st.integers(0, 20), param_inside)
def test_basis_nonnegative_on_unit_interval(n, t):
    assert np.all(bernstein.basis(n, np.arange(n + 1), t) >= 0)


@pytest.mark.parametrize("n", [0, 1, 2, 5])
def test_basis_vanishes_outside_index_range(n):
    t = np.array([-1.5, 0.0, 0.3, 1.0, 2.5])
    for i in (-3, -1, n + 1, n + 4):
        assert np.array_equal(bernstein.basis(n, i, t), np.zeros_like(t))


def test_basis_broadcasts_and_has_documented_values():
    # Chang (1): B_i^3(1/2) = C(3, i)/8
    assert bernstein.basis(3, [0, 1, 2, 3], 0.5).tolist() == [0.125, 0.375, 0.375, 0.125]
    m = bernstein.basis(4, np.arange(5)[None, :], np.array([0.0, 0.25, 1.0])[:, None])
    assert m.shape == (3, 5)
    assert m[0].tolist() == [1, 0, 0, 0, 0] and m[2].tolist() == [0, 0, 0, 0, 1]


@SETTINGS
@given(st.integers(1, 15), st.integers(-1, 16), param_anywhere)
def test_basis_recursion(n, i, t):
    # B_i^n = (1-t) B_i^{n-1} + t B_{i-1}^{n-1}, with B_j^m = 0 for j outside 0..m.
    # Štampar's Theorem 2.4 prints the first term as (1-t) B_{i-1}^{n-1} too: a slip (see
    # test_S2_1_recursion_and_the_printed_slip in test_chapter2_claims.py).
    lhs = float(bernstein.basis(n, i, t))
    rhs = (1 - t) * float(bernstein.basis(n - 1, i, t)) + t * float(bernstein.basis(n - 1, i - 1, t))
    scale = (abs(t) + abs(1 - t)) ** n
    assert abs(lhs - rhs) <= 8 * (n + 2) * EPS * scale
    exact = exact_basis(n, i, t)
    assert exact == (1 - Fraction(t)) * exact_basis(n - 1, i, t) + Fraction(t) * exact_basis(n - 1, i - 1, t)


@SETTINGS
@given(st.integers(1, 12), st.integers(-1, 13), param_anywhere)
def test_basis_derivative_formula(n, i, t):
    # (B_i^n)' = n (B_{i-1}^{n-1} - B_i^{n-1}); exact derivative from the power expansion
    e = [Fraction(int(j == i)) for j in range(n + 1)]
    exact_derivative = poly_eval(poly_diff(power_from_definition(e)), t)
    formula = n * (float(bernstein.basis(n - 1, i - 1, t)) - float(bernstein.basis(n - 1, i, t)))
    scale = n * (abs(t) + abs(1 - t)) ** n
    assert abs(Fraction(formula) - exact_derivative) <= 16 * (n + 2) * EPS * scale + TINY


def test_basis_matrix_is_the_evaluation_matrix():
    t = np.linspace(-0.5, 1.5, 9)
    a = np.array([2.0, -1.0, 0.5, 3.0])
    m = bernstein.basis_matrix(3, t)
    assert m.shape == (9, 4)
    for k, tk in enumerate(t):
        assert abs(m[k] @ a - float(exact_value(list(a), tk))) <= 64 * EPS * abs_bound(a, tk)


@pytest.mark.parametrize("n", [1030, 1500])
def test_basis_at_degrees_whose_binomials_overflow_a_float(n):
    # C(n, n/2) > 1.8e308 for n >= 1030: the values must still be right
    t = np.array([0.0, 0.25, 0.5, 0.875, 1.0])
    m = bernstein.basis_matrix(n, t)
    assert np.all(np.isfinite(m))
    np.testing.assert_allclose(m.sum(axis=1), 1.0, rtol=1e-10)
    for tk in (0.5, 0.875, -0.001, 1.002):
        for i in (0, 3, n // 2, n - 5, n):
            exact = exact_basis(n, i, tk)
            got = float(bernstein.basis(n, i, tk))
            assert abs(Fraction(got) - exact) <= 1e-11 * abs(exact) + Fraction(1, 10**300)


# ---------------------------------------------------------------------------------------------
# Evaluation: VS scheme, de Casteljau, exact definition
# ---------------------------------------------------------------------------------------------


def assert_close_to_exact(value, exact, a, t, factor=4):
    n = len(a) - 1
    tol = factor * (n + 1) * EPS * abs_bound(a, t)
    exact = np.atleast_1d(np.asarray(exact, dtype=object))
    value = np.atleast_1d(np.asarray(value, dtype=float))
    assert value.shape == exact.shape
    for v, e in zip(value, exact):
        assert abs(Fraction(float(v)) - e) <= Fraction(tol) + TINY, (v, float(e), tol)


@SETTINGS
@given(scalar_polys(), param_inside)
def test_evaluate_matches_exact_definition_inside(a, t):
    assert_close_to_exact(bernstein.evaluate(a, t), exact_value(list(a), t), a, t)


@SETTINGS
@given(scalar_polys(), param_anywhere)
def test_evaluate_and_de_casteljau_match_exact_definition_anywhere(a, t):
    exact = exact_value(list(a), t)
    vs = bernstein.evaluate(a, t)
    dc = bernstein.de_casteljau(a, t)[-1][0]
    assert_close_to_exact(vs, exact, a, t)
    assert_close_to_exact(dc, exact, a, t)
    assert abs(float(vs) - float(dc)) <= 8 * len(a) * EPS * abs_bound(a, t) + float(TINY)


@SETTINGS
@given(curves(), param_anywhere)
def test_evaluate_and_de_casteljau_on_curves(pts, t):
    exact = exact_value([tuple(row) for row in pts], t)
    vs = bernstein.evaluate(pts, t)
    dc = bernstein.de_casteljau(pts, t)[-1][0]
    assert vs.shape == (pts.shape[1],) and dc.shape == (pts.shape[1],)
    for k in range(pts.shape[1]):
        assert_close_to_exact(vs[k], exact[k], pts[:, k], t)
        assert_close_to_exact(dc[k], exact[k], pts[:, k], t)


@SETTINGS
@given(curves(max_degree=6), st.lists(param_anywhere, min_size=1, max_size=6))
def test_evaluate_vectorized_over_t(pts, ts):
    t = np.array(ts)
    values = bernstein.evaluate(pts, t)
    assert values.shape == (len(ts), pts.shape[1])
    for j, tj in enumerate(ts):
        np.testing.assert_array_equal(values[j], bernstein.evaluate(pts, tj))
    grid = t.reshape(1, -1)
    assert bernstein.evaluate(pts, grid).shape == (1, len(ts), pts.shape[1])
    assert bernstein.evaluate(pts[:, 0], grid).shape == (1, len(ts))


def test_evaluate_degree_zero_and_shapes():
    assert bernstein.evaluate([3.5], [0.0, 2.0, -7.0]).tolist() == [3.5, 3.5, 3.5]
    assert bernstein.evaluate([[1.0, 2.0]], 0.3).tolist() == [1.0, 2.0]
    assert bernstein.evaluate([[1.0, 2.0]], [0.3, 0.4]).tolist() == [[1.0, 2.0], [1.0, 2.0]]
    assert np.shape(bernstein.evaluate([1.0, 2.0, 4.0], 0.5)) == ()


@SETTINGS
@given(st.one_of(scalar_polys(), curves()))
def test_evaluate_interpolates_end_points_exactly(a):
    np.testing.assert_array_equal(bernstein.evaluate(a, 0.0), a[0])
    np.testing.assert_array_equal(bernstein.evaluate(a, 1.0), a[-1])
    np.testing.assert_array_equal(bernstein.de_casteljau(a, 0.0)[-1][0], a[0])
    np.testing.assert_array_equal(bernstein.de_casteljau(a, 1.0)[-1][0], a[-1])


def test_evaluate_accepts_fraction_coefficients():
    a = fractions_array([1, Fraction(1, 3), Fraction(-2, 7)])
    assert_close_to_exact(bernstein.evaluate(a, 0.3), exact_value(list(a), 0.3), a.astype(float), 0.3)


@pytest.mark.parametrize("n", [1000, 1001, 1100])
def test_evaluate_at_degrees_whose_binomials_overflow_a_float(n):
    # the VS scheme's running binomial C(n, k) overflows for n >= 1030; the value must not be NaN
    rng = np.random.default_rng(n)
    a = rng.integers(-3, 4, n + 1).astype(float)
    for t in (0.0, 0.25, 0.5, 0.875, 1.0):
        value = bernstein.evaluate(a, t)
        assert np.isfinite(value)
        assert_close_to_exact(value, exact_value(list(a), t), a, t)
    curve = np.column_stack([a, np.ones(n + 1)])
    values = bernstein.evaluate(curve, [0.5, 0.25])
    assert values.shape == (2, 2)
    np.testing.assert_allclose(values[:, 1], 1.0, rtol=1e-12)


@pytest.mark.parametrize("n, size", [(40, 1e290), (500, 1e200), (1000, 1e10), (1100, 1e300)])
def test_evaluate_large_coefficients_at_high_degree_do_not_overflow(n, size):
    # C(n, k) * a_k alone exceeds the float range here although every value of p is finite
    a = np.full(n + 1, size)
    a[1::2] *= 0.5
    for t in (0.0, 0.5, 0.75, 1.0):
        value = bernstein.evaluate(a, t)
        assert np.isfinite(value)
        exact = exact_value([Fraction(float(x)) for x in a], t)
        assert abs(Fraction(float(value)) - exact) <= 4 * (n + 1) * EPS * abs(exact)


@SETTINGS
@given(exact_polys(), st.fractions(min_value=-2, max_value=3, max_denominator=16))
def test_de_casteljau_levels_exact(a, t):
    # level r, point j, is the polynomial of degree r with coefficients a_j..a_{j+r} at t
    levels = bernstein.de_casteljau(a, t)
    n = len(a) - 1
    assert len(levels) == n + 1
    for r, level in enumerate(levels):
        assert level.shape == (n + 1 - r,)
        for j in range(n + 1 - r):
            assert level[j] == exact_value(list(a[j : j + r + 1]), t)
            assert isinstance(level[j], (Fraction, int))


def test_de_casteljau_level_shapes_for_curves_and_parameter_arrays():
    pts = np.arange(8.0).reshape(4, 2)
    t = np.array([[0.1, 0.2, 0.3], [0.4, 0.5, 0.6]])
    levels = bernstein.de_casteljau(pts, t)
    assert [lv.shape for lv in levels] == [(4, 1, 1, 2), (3, 2, 3, 2), (2, 2, 3, 2), (1, 2, 3, 2)]
    np.testing.assert_allclose(levels[-1][0], bernstein.evaluate(pts, t), rtol=1e-14)


# ---------------------------------------------------------------------------------------------
# Differences and derivatives (C2.3 formulas (4), (5); S2.8)
# ---------------------------------------------------------------------------------------------


@SETTINGS
@given(exact_polys(max_degree=9), st.integers(0, 9))
def test_differences_exact(a, k):
    n = len(a) - 1
    if k > n:
        return
    expected = [sum((-1) ** (k - j) * math.comb(k, j) * a[i + j] for j in range(k + 1)) for i in range(n - k + 1)]
    assert list(bernstein.differences(a, k)) == expected


@SETTINGS
@given(exact_polys(max_degree=9), st.integers(0, 11))
def test_derivative_exact_against_power_basis_differentiation(a, k):
    n = len(a) - 1
    expected = power_from_definition(list(a))
    for _ in range(k):
        expected = poly_diff(expected)
    got = bernstein.derivative(a, k)
    assert len(got) == max(n - k, 0) + 1
    assert trimmed(power_from_definition(list(got))) == trimmed(expected)


@SETTINGS
@given(scalar_polys(max_degree=9), param_anywhere, st.integers(1, 3))
def test_derivative_numerically(a, t, k):
    n = len(a) - 1
    exact = power_from_definition([Fraction(float(x)) for x in a])
    for _ in range(k):
        exact = poly_diff(exact)
    value = bernstein.evaluate(bernstein.derivative(a, k), t)
    # the coefficients n!/(n-k)! Δ^k a_i are formed in floats: bound by 2^k n^k max|a|
    scale = math.perm(n, k) * 2**k * (float(np.max(np.abs(a))) + 1e-300) * (abs(t) + abs(1 - t)) ** n
    assert abs(Fraction(float(value)) - poly_eval(exact, t)) <= 16 * (n + 2) * EPS * scale + TINY


def test_derivative_of_curve_and_edge_cases():
    pts = np.array([[0.0, 0.0], [1.0, 2.0], [3.0, 3.0], [4.0, 0.0]])
    # P'(t) coefficients are 3 (b_{i+1} - b_i) (S2.8, C3.2)
    assert bernstein.derivative(pts).tolist() == [[3.0, 6.0], [6.0, 3.0], [3.0, -9.0]]
    assert bernstein.derivative(pts, 0).tolist() == pts.tolist()
    assert bernstein.derivative(pts, 4).tolist() == [[0.0, 0.0]]
    assert bernstein.derivative([5.0]).tolist() == [0.0]
    assert bernstein.derivative([1.0, 2.0], 7).tolist() == [0.0]


# ---------------------------------------------------------------------------------------------
# Degree elevation (C2.5, S2.7)
# ---------------------------------------------------------------------------------------------


def elevated_closed_form(a, r):
    """r-fold elevation: a_i^(r) = sum_j C(n,j) C(r,i-j) / C(n+r,i) a_j (independent of cagd)."""
    n = len(a) - 1
    return [
        sum(
            (Fraction(math.comb(n, j) * math.comb(r, i - j), math.comb(n + r, i)) * a[j]
             for j in range(max(0, i - r), min(n, i) + 1)),
            Fraction(0),
        )
        for i in range(n + r + 1)
    ]


@SETTINGS
@given(exact_polys(), st.integers(0, 6))
def test_elevate_exact_keeps_polynomial(a, r):
    e = bernstein.elevate(a, r)
    assert len(e) == len(a) + r
    assert list(e) == elevated_closed_form(list(a), r)
    assert trimmed(power_from_definition(list(e))) == trimmed(power_from_definition(list(a)))


@SETTINGS
@given(scalar_polys(max_degree=10), st.integers(1, 8), param_anywhere)
def test_elevate_numerically_keeps_polynomial(a, r, t):
    e = bernstein.elevate(a, r)
    assert e.shape == (len(a) + r,)
    exact = exact_value(list(a), t)
    # elevation forms convex combinations, so |e_i| <= max |a|; bound by the elevated terms
    tol = 8 * (len(e) + r) * EPS * abs_bound(e, t) + 8 * (len(a) + 1) * EPS * abs_bound(a, t)
    assert abs(Fraction(float(bernstein.evaluate(e, t))) - exact) <= Fraction(tol) + TINY
    # the elevated coefficients are convex combinations of the old ones
    assert np.all(e >= a.min() - 1e-12 * abs(a).max()) and np.all(e <= a.max() + 1e-12 * abs(a).max())
    assert e[0] == a[0] and e[-1] == a[-1]


@SETTINGS
@given(curves(max_degree=6), st.integers(1, 4))
def test_elevate_curve_coordinatewise(pts, r):
    e = bernstein.elevate(pts, r)
    assert e.shape == (pts.shape[0] + r, pts.shape[1])
    for k in range(pts.shape[1]):
        expected = elevated_closed_form([Fraction(float(x)) for x in pts[:, k]], r)
        np.testing.assert_allclose(e[:, k], [float(x) for x in expected], rtol=1e-12, atol=1e-12 * (abs(pts).max() + 1))


@SETTINGS
@given(scalar_polys(max_degree=10), st.integers(1, 6))
def test_elevate_keeps_symmetry_exactly(half, r):
    # a palindromic coefficient vector is a polynomial symmetric about t = 1/2; the elevated
    # vector must be palindromic too, bit for bit (the weights i/m and (m-i)/m are both
    # correctly rounded)
    a = np.concatenate([half, half[::-1]])
    e = bernstein.elevate(a, r)
    assert e.tolist() == e[::-1].tolist()


def test_elevate_documented_example_and_r_fold():
    assert bernstein.elevate([1.0, 0.0, 1.0]).tolist() == [1.0, 1 / 3, 1 / 3, 1.0]
    a = fractions_array([1, -2, 5])
    twice = bernstein.elevate(bernstein.elevate(a))
    assert list(bernstein.elevate(a, 2)) == list(twice) == elevated_closed_form(list(a), 2)
    assert list(bernstein.elevate(a, 0)) == list(a)


# ---------------------------------------------------------------------------------------------
# Power basis (C2.7 formulas (21), (22))
# ---------------------------------------------------------------------------------------------


@SETTINGS
@given(exact_polys(max_degree=10))
def test_to_power_exact(a):
    assert list(bernstein.to_power(a)) == power_from_definition(list(a))


@SETTINGS
@given(st.lists(small_fraction, min_size=1, max_size=11))
def test_from_power_exact_and_round_trips(c):
    c = fractions_array(c)
    a = bernstein.from_power(c)
    assert len(a) == len(c)
    assert power_from_definition(list(a)) == list(c)
    assert list(bernstein.to_power(a)) == list(c)
    assert list(bernstein.from_power(bernstein.to_power(a))) == list(a)


@SETTINGS
@given(scalar_polys(max_degree=6))
def test_power_round_trip_numerically(a):
    back = bernstein.from_power(bernstein.to_power(a))
    # the conditioning of the power basis on [0, 1] grows like 2^n C(n, n/2): tolerance to match
    n = len(a) - 1
    np.testing.assert_allclose(back, a, rtol=0, atol=(4**n) * 64 * EPS * (abs(a).max() + 1e-300))


def test_power_conversion_of_curves():
    pts = np.array([[0.0, 1.0], [1.0, 3.0], [2.0, -1.0]])
    c = bernstein.to_power(pts)
    # x(t) = 2t, y(t) = 1 + 4t - 6t^2
    assert c.tolist() == [[0.0, 1.0], [2.0, 4.0], [0.0, -6.0]]
    np.testing.assert_allclose(bernstein.from_power(c), pts, atol=1e-14)


# ---------------------------------------------------------------------------------------------
# Products (S2.1, Theorem 2.6)
# ---------------------------------------------------------------------------------------------


@SETTINGS
@given(exact_polys(max_degree=6), exact_polys(max_degree=6))
def test_multiply_exact(a, b):
    prod = bernstein.multiply(a, b)
    assert len(prod) == len(a) + len(b) - 1
    expected = poly_mul(power_from_definition(list(a)), power_from_definition(list(b)))
    assert power_from_definition(list(prod)) == expected


@SETTINGS
@given(scalar_polys(max_degree=7), scalar_polys(max_degree=7), param_anywhere)
def test_multiply_matches_product_of_values(a, b, t):
    prod = bernstein.multiply(a, b)
    expected = exact_value(list(a), t) * exact_value(list(b), t)
    tol = 64 * (len(prod) + 1) * EPS * abs_bound(a, t) * abs_bound(b, t)
    assert abs(Fraction(float(bernstein.evaluate(prod, t))) - expected) <= Fraction(tol) + TINY


def test_multiply_scalar_by_curve_and_curve_by_curve():
    f = np.array([1.0, 3.0])  # 1 + 2t
    pts = np.array([[0.0, 1.0], [2.0, 1.0], [4.0, 0.0]])
    prod = bernstein.multiply(f, pts)
    assert prod.shape == (4, 2)
    t = np.linspace(-1, 2, 7)
    np.testing.assert_allclose(bernstein.evaluate(prod, t), bernstein.evaluate(f, t)[:, None] * bernstein.evaluate(pts, t), atol=1e-12)
    both = bernstein.multiply(pts, pts)
    np.testing.assert_allclose(bernstein.evaluate(both, t), bernstein.evaluate(pts, t) ** 2, atol=1e-11)


# ---------------------------------------------------------------------------------------------
# Control polygon (C2.2) and cubic Hermite interpolation (C2.4)
# ---------------------------------------------------------------------------------------------


@SETTINGS
@given(scalar_polys(max_degree=60))
def test_control_polygon_vertices(a):
    n = len(a) - 1
    poly = bernstein.control_polygon(a)
    assert poly.shape == (n + 1, 2)
    expected_x = [float(Fraction(i, n)) for i in range(n + 1)] if n else [0.0]
    assert poly[:, 0].tolist() == expected_x  # i/n, correctly rounded
    assert poly[:, 1].tolist() == a.tolist()


def test_control_polygon_as_piecewise_linear_function():
    a = np.array([0.0, 2.0, -1.0, 1.0])
    poly = bernstein.control_polygon(a)
    # the edge from ((i-1)/n, a_{i-1}) to (i/n, a_i): its midpoint
    assert np.interp(1 / 6, poly[:, 0], poly[:, 1]) == pytest.approx(1.0)
    assert np.interp(5 / 6, poly[:, 0], poly[:, 1]) == pytest.approx(0.0)


def hermite_power_forms():
    # Chang formula (7)
    return {
        "F0": [1, 0, -3, 2],
        "F1": [0, 0, 3, -2],
        "G0": [0, 1, -2, 1],
        "G1": [0, 0, -1, 1],
    }


def test_hermite_basis_is_formula_7_exactly():
    for name, power in hermite_power_forms().items():
        coeffs = bernstein.HERMITE_BASIS[name]
        assert all(isinstance(c, (Fraction, int)) for c in coeffs)
        assert list(bernstein.to_power(coeffs)) == [Fraction(c) for c in power], name
        assert power_from_definition(list(coeffs)) == [Fraction(c) for c in power], name


def test_hermite_basis_end_conditions():
    # value at 0, value at 1, derivative at 0, derivative at 1
    table = {"F0": (1, 0, 0, 0), "F1": (0, 1, 0, 0), "G0": (0, 0, 1, 0), "G1": (0, 0, 0, 1)}
    for name, expected in table.items():
        c = [Fraction(x) for x in hermite_power_forms()[name]]
        got = (poly_eval(c, 0), poly_eval(c, 1), poly_eval(poly_diff(c), 0), poly_eval(poly_diff(c), 1))
        assert got == expected, name
        coeffs = bernstein.HERMITE_BASIS[name]
        d = bernstein.derivative(coeffs)
        assert (coeffs[0], coeffs[-1], d[0], d[-1]) == expected, name


@SETTINGS
@given(small_fraction, small_fraction, small_fraction, small_fraction)
def test_cubic_hermite_exact_end_conditions(p0, p1, d0, d1):
    c = bernstein.cubic_hermite(p0, p1, d0, d1)
    power = power_from_definition(list(c))
    assert poly_eval(power, 0) == p0 and poly_eval(power, 1) == p1
    assert poly_eval(poly_diff(power), 0) == d0 and poly_eval(poly_diff(power), 1) == d1
    # and it is p0 F0 + p1 F1 + d0 G0 + d1 G1
    forms = hermite_power_forms()
    combo = [p0 * f0 + p1 * f1 + d0 * g0 + d1 * g1 for f0, f1, g0, g1 in zip(forms["F0"], forms["F1"], forms["G0"], forms["G1"])]
    assert power == combo


@SETTINGS
@given(curves(max_degree=0).filter(lambda p: p.shape[1] == 2), st.lists(coefficient, min_size=6, max_size=6))
def test_cubic_hermite_for_points(p0_row, rest):
    p0 = p0_row[0]
    p1, d0, d1 = np.array(rest).reshape(3, 2)
    c = bernstein.cubic_hermite(p0, p1, d0, d1)
    assert c.shape == (4, 2)
    np.testing.assert_array_equal(bernstein.evaluate(c, 0.0), p0)
    np.testing.assert_array_equal(bernstein.evaluate(c, 1.0), p1)
    d = bernstein.derivative(c)
    scale = 1 + np.abs(np.concatenate([p0, p1, d0, d1])).max()
    np.testing.assert_allclose(d[0], d0, atol=16 * EPS * scale)
    np.testing.assert_allclose(d[-1], d1, atol=16 * EPS * scale)


@SETTINGS
@given(scalar_polys(max_degree=10), st.one_of(st.floats(2.0, 1e6), st.floats(-1e6, -1.0)))
def test_evaluate_far_outside_meets_the_backward_error_bound(a, t):
    # far outside [0, 1] evaluate switches to the power form in t (or in 1 - t): the error
    # stays within the bound of the Bernstein sum, and a degree-deficient p loses nothing
    assert_close_to_exact(bernstein.evaluate(a, t), exact_value(list(a), t), a, t, factor=8)
    n = len(a) - 1
    line = np.arange(n + 1.0)  # p(t) = n t to a few ulps, although its terms are near (2|t|)^n
    assert float(bernstein.evaluate(line, t)) == pytest.approx(n * t, rel=4 * EPS, abs=0)
