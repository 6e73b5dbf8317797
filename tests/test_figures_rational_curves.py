"""What the Štampar Section 3 figures of Chapter 4 claim, checked independently with cagd.

* ``S3-standard-form`` (S3, Štampar Theorem 3.2): the standard form has w̃_0 = w̃_n = 1, and it
  is the same point set as the original curve, passed at other parameters: the standard form
  at t is the original curve at φ(t) = t / (ρ(1 - t) + t), ρ = (w_n / w_0)^(1/n).
* ``S3-elevation`` (S3, elevation through homogeneous coordinates): the elevated curve is the
  original one at every t, and the new weights are positive convex combinations of the old.
* ``S3.2-equal-ratios`` (S3.2, Štampar fig. 18): the weights w_i ρ^i move every Farin point but
  not the curve, which is the old one reparametrized by φ with 1/ρ.

The references are the defining quotient (10) written out here with binomials, in Fractions
where the numbers allow it, never the code under test. The generic checks (frames equal
compute, drag matrices equal compute, live widgets, static HTML) are in ``test_figures.py``.
"""

from __future__ import annotations

import math
from fractions import Fraction

import numpy as np
import pytest

from cagd import rational
from cagd.plot.figures import rational_curves

F = Fraction
CUBIC = rational_curves.RATIONAL_CUBIC
FINE = np.linspace(0.0, 1.0, 4001)


def quotient(points, weights, t):
    """R(t) = Σ w_i b_i B_i^n(t) / Σ w_i B_i^n(t), from the definition (exact for Fractions)."""
    n = len(points) - 1
    basis = [math.comb(n, i) * t**i * (1 - t) ** (n - i) for i in range(n + 1)]
    den = sum(w * b for w, b in zip(weights, basis))
    return tuple(sum(w * b * p[k] for w, b, p in zip(weights, basis, points)) / den for k in range(len(points[0])))


def mobius(t, rho):
    return t / (rho * (1 - t) + t)


def distance_to_curve(samples, points, weights):
    """Largest distance of the sample points from the curve (sampled finely, from the definition)."""
    dense = np.array([quotient(points, weights, float(t)) for t in FINE])
    return max(np.min(np.hypot(*(dense - s).T)) for s in np.asarray(samples))


# ---------------------------------------------------------------------------------------------
# S3, Theorem 3.2: the standard form
# ---------------------------------------------------------------------------------------------

@pytest.mark.parametrize("w0, w3", [(2.5, 0.5), (0.25, 2.5), (1.0, 1.0), (2.0, 0.25), (0.75, 1.5)])
def test_S3_standard_form_figure_same_point_set_other_parameters(w0, w3):
    # S3, Theorem 3.2: what the figure draws, for some stops of its sliders
    data = rational_curves.standard_form_figure().compute(w0=w0, w3=w3)
    w = [w0, 1.0, 1.0, w3]
    rho = (w3 / w0) ** (1 / 3)
    w_std = [wi / (w0 ** ((3 - i) / 3) * w3 ** (i / 3)) for i, wi in enumerate(w)]  # the theorem's formula
    assert w_std[0] == pytest.approx(1.0, abs=1e-15) and w_std[3] == pytest.approx(1.0, rel=1e-14)
    original = np.column_stack([data["original"]["x"], data["original"]["y"]])
    standard = np.column_stack([data["standard"]["x"], data["standard"]["y"]])
    dots = rational_curves.T_DOTS
    for t, a, b in zip(dots, original, standard):
        np.testing.assert_allclose(a, quotient(CUBIC, w, t), rtol=0, atol=1e-14)
        # the standard form at t is the original curve at φ(t)
        np.testing.assert_allclose(b, quotient(CUBIC, w, mobius(t, rho)), rtol=0, atol=1e-14)
        np.testing.assert_allclose(b, quotient(CUBIC, w_std, t), rtol=0, atol=1e-14)
    # the standard-form dots lie on the drawn curve (the original weights) ...
    assert distance_to_curve(standard, CUBIC, w) < 1e-3
    # ... and at other places, unless ρ = 1 (w0 = w3): the parametrizations differ
    moved = np.hypot(*(standard - original).T).max()
    assert (moved > 1e-2) == (w0 != w3) and (moved < 1e-14) == (w0 == w3)
    np.testing.assert_allclose(data["phi dots"]["y"], mobius(dots, rho), rtol=0, atol=1e-15)
    assert "standard form w̃ = (1.000, " in data["label"]["text"][0] and data["label"]["text"][0].count("1.000)") == 1


def test_S3_standard_form_exact_when_the_ratio_is_a_cube():
    # S3, Theorem 3.2 with w3/w0 = 1/8: ρ = 1/2, and the standard form is rational
    w = [F(2), F(1), F(1), F(1, 4)]
    rho = F(1, 2)
    exact = [rho ** (3 - i) * wi / w[3] for i, wi in enumerate(w)]
    assert exact == [F(1), F(1), F(2), F(1)]
    np.testing.assert_allclose(rational.standard_form(CUBIC, [float(x) for x in w]), [float(x) for x in exact],
                               rtol=1e-15)
    b = [tuple(F(c).limit_denominator(10) for c in p) for p in CUBIC]
    for t in (F(0), F(1, 7), F(1, 3), F(1, 2), F(5, 6), F(1)):  # R̃(t) = R(φ(t)), exactly
        assert quotient(b, exact, t) == quotient(b, w, mobius(t, rho))


# ---------------------------------------------------------------------------------------------
# S3: degree elevation through homogeneous coordinates
# ---------------------------------------------------------------------------------------------

@pytest.mark.parametrize("r", [0, 1, 2, 5, 10])
@pytest.mark.parametrize("weights", [[1.0, 2.0, 0.5, 1.0], [0.3, 4.0, 0.1, 2.5], [1.0, 1.0, 1.0, 1.0]])
def test_S3_elevated_curve_is_the_original(r, weights):
    # S3: the elevated rational curve is the original at every t (and the figure draws it)
    fig = rational_curves.rational_elevation_figure()
    data = fig.compute(r=r, points=CUBIC, weights=weights)
    n = len(CUBIC) - 1
    ex, ey = data["elevated"]["x"], data["elevated"]["y"]
    new_w = data["elevated weights"]["y"]
    assert len(ex) == len(new_w) == n + r + 1
    elevated_points = np.column_stack([ex, ey])
    for t in np.linspace(0, 1, 41):
        np.testing.assert_allclose(quotient(elevated_points, new_w, t), quotient(CUBIC, weights, t), rtol=0,
                                   atol=1e-13)
    drawn = np.column_stack([data["elevated curve"]["x"], data["elevated curve"]["y"]])
    expected = np.array([quotient(CUBIC, weights, t) for t in rational_curves.T_FRAMES])
    np.testing.assert_allclose(drawn, expected, rtol=0, atol=1e-13)
    # the new weights are convex combinations of the old: positive, between min and max
    assert np.all(new_w > 0) and min(weights) - 1e-14 <= new_w.min() and new_w.max() <= max(weights) + 1e-14
    assert new_w[0] == pytest.approx(weights[0]) and new_w[-1] == pytest.approx(weights[-1])
    np.testing.assert_allclose(data["elevated weights"]["x"], np.arange(n + r + 1) / (n + r), atol=1e-15)


def test_S3_elevated_weights_approach_the_weight_function():
    # S3: the weights of degree n + r are the Bernstein coefficients of ω(t) = Σ w_i B_i^n(t),
    # so they approach ω(i / (n + r)) (the error is O(1/r)), as the figure's right plot shows
    weights = [1.0, 2.0, 0.5, 1.0]
    errors = []
    for r in (1, 10, 100):
        new_w = rational.elevate(CUBIC, weights, r).weights
        stations = np.arange(len(new_w)) / (len(new_w) - 1)
        omega = [sum(math.comb(3, i) * s**i * (1 - s) ** (3 - i) * wi for i, wi in enumerate(weights))
                 for s in stations]  # ω(i / (n + r)), from the definition
        errors.append(np.abs(new_w - omega).max())
    assert errors[0] > errors[1] > errors[2] and errors[2] < 0.02


# ---------------------------------------------------------------------------------------------
# S3.2, Štampar fig. 18: equal ratios on every edge
# ---------------------------------------------------------------------------------------------

@pytest.mark.parametrize("k", [-2.0, -1.0, -0.3, 0.0, 0.5, 1.0, 2.0])
def test_S3_2_equal_ratios_move_the_farin_points_but_not_the_curve(k):
    # S3.2, fig. 18: weights ρ^i (every ratio w_(i+1) : w_i equal to ρ), as the figure draws them
    data = rational_curves.equal_ratios_figure().compute(k=k)
    rho = 2.0**k
    w = [rho**i for i in range(4)]
    np.testing.assert_allclose(data["weights"]["y"], w, rtol=1e-14)
    farin = np.column_stack([data["farin"]["x"], data["farin"]["y"]])
    midpoints = (CUBIC[:-1] + CUBIC[1:]) / 2
    for i in range(3):  # f_i divides edge i in the ratio ρ : 1, measured from b_i
        expected = (CUBIC[i] + rho * CUBIC[i + 1]) / (1 + rho)
        np.testing.assert_allclose(farin[i], expected, rtol=0, atol=1e-14)
    moved = np.hypot(*(farin - midpoints).T)
    assert np.all(moved > 1e-2) if k != 0 else np.all(moved < 1e-15)
    # the curve: every point is the equal-weight curve at φ(t) with 1/ρ, so the point set is the same
    drawn = np.column_stack([data["curve"]["x"], data["curve"]["y"]])
    for t, point in zip(rational_curves.T_FRAMES, drawn):
        np.testing.assert_allclose(point, quotient(CUBIC, w, t), rtol=0, atol=1e-13)
        np.testing.assert_allclose(point, quotient(CUBIC, [1.0] * 4, mobius(t, 1 / rho)), rtol=0, atol=1e-13)
    dots = np.column_stack([data["dots"]["x"], data["dots"]["y"]])
    assert distance_to_curve(dots, CUBIC, [1.0] * 4) < 1e-3
    start = np.column_stack([data["start dots"]["x"], data["start dots"]["y"]])
    assert (np.hypot(*(dots - start).T).max() > 1e-2) == (k != 0)
    np.testing.assert_allclose(rational.standard_form(CUBIC, w), 1.0, rtol=1e-13)
    assert "standard form (1.000, 1.000, 1.000, 1.000)" in data["label"]["text"][0]


def test_S3_2_equal_ratios_exact_in_fractions():
    # S3.2, fig. 18: for any start weights and rational ρ, R with weights w_i ρ^i at t is R at
    # φ(t) = t / ((1-t)/ρ + t), exactly; the Farin ratios are all multiplied by ρ
    b = [(F(0), F(0)), (F(1, 5), F(1)), (F(9, 10), F(11, 10)), (F(1), F(0))]
    w = [F(1), F(2), F(1, 2), F(1)]
    for rho in (F(1, 4), F(2, 3), F(3)):
        w_rho = [wi * rho**i for i, wi in enumerate(w)]
        assert [w_rho[i + 1] / w_rho[i] for i in range(3)] == [rho * w[i + 1] / w[i] for i in range(3)]
        for t in (F(0), F(1, 9), F(1, 2), F(4, 5), F(1)):
            assert quotient(b, w_rho, t) == quotient(b, w, mobius(t, 1 / rho))
            # the proposition S3.2-equal-ratios as the page states it: R_ρ(φ(t)) = R(t)
            assert quotient(b, w_rho, mobius(t, rho)) == quotient(b, w, t)
        # and every Farin point moves, f_i = (w_i b_i + w_(i+1) b_(i+1)) / (w_i + w_(i+1))
        for i in range(3):
            old = [(w[i] * p + w[i + 1] * q) / (w[i] + w[i + 1]) for p, q in zip(b[i], b[i + 1])]
            new = [(w_rho[i] * p + w_rho[i + 1] * q) / (w_rho[i] + w_rho[i + 1]) for p, q in zip(b[i], b[i + 1])]
            assert old != new
