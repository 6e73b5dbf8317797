"""Hostile input for every public function of cagd.bernstein, cagd.operator, cagd.positivity, cagd.rational.

The table :data:`CALLS` holds a good call of every public function and the kind of each of
its arguments; every bad value of that kind (NaN, inf, empty, wrong shape, str, None, dict,
bool, negative or fractional counts, bad tolerances) must raise the stated exception with a
message that names the argument. Then: copies scaled by 1e+-200 give the unscaled verdicts
and values that scale; huge requests meet a ``ValueError`` before any allocation; no result
shares memory with an input; and the cases of the issue (overflow, cancellation far outside
[0, 1], weights leaving the float range, slow sizes) give correct values or clear errors.

References never come from the code under test: closed forms written out here, exact
Fraction arithmetic from the definitions, or the unscaled call (the scaled one must agree).
"""

from __future__ import annotations

import inspect
import math
import re
from fractions import Fraction

import numpy as np
import pytest

from cagd import bernstein, operator, positivity, rational

F = Fraction
NAN, INF = float("nan"), float("inf")

CUBIC = np.array([1.0, -2.0, 3.0, 0.5])
CURVE = np.array([[0.0, 0.0], [1.0, 2.0], [3.0, 2.0], [4.0, 0.0]])
PARABOLA = np.array([[0.0, 0.0], [1.0, 1.0], [2.0, 0.0]])
W3 = np.array([1.0, 3.0, 1.0])
ARC = rational.circular_arc(0.3)
FARIN = np.array([[0.75, 0.75], [1.25, 0.75]])  # the Farin points of PARABOLA with W3


def exact_basis(n, i, t) -> Fraction:
    t = F(t)
    return math.comb(n, i) * t**i * (1 - t) ** (n - i)


def exact_value(a, t) -> Fraction:
    n = len(a) - 1
    return sum((F(c) * exact_basis(n, i, t) for i, c in enumerate(a)), F(0))


def fracs(values) -> np.ndarray:
    arr = np.empty(np.shape(values), dtype=object)
    arr.flat[:] = [F(v) for v in np.ravel(values)]
    return arr


# ---------------------------------------------------------------------------------------------
# The table: a good call of every public function, and the kind of each of its arguments
# ---------------------------------------------------------------------------------------------

CALLS = {
    bernstein: {
        "basis": (lambda n=3, i=1, t=0.3: bernstein.basis(n, i, t)),
        "basis_matrix": (lambda n=3, t=(0.2, 0.4): bernstein.basis_matrix(n, t)),
        "evaluate": (lambda coefficients=CUBIC, t=0.3: bernstein.evaluate(coefficients, t)),
        "de_casteljau": (lambda coefficients=CUBIC, t=0.3: bernstein.de_casteljau(coefficients, t)),
        "differences": (lambda coefficients=CUBIC, order=2: bernstein.differences(coefficients, order)),
        "derivative": (lambda coefficients=CUBIC, order=2: bernstein.derivative(coefficients, order)),
        "elevate": (lambda coefficients=CUBIC, times=2: bernstein.elevate(coefficients, times)),
        "to_power": (lambda coefficients=CUBIC: bernstein.to_power(coefficients)),
        "from_power": (lambda power_coefficients=CUBIC: bernstein.from_power(power_coefficients)),
        "multiply": (lambda a=CUBIC, b=CURVE: bernstein.multiply(a, b)),
        "control_polygon": (lambda coefficients=CUBIC: bernstein.control_polygon(coefficients)),
        "cubic_hermite": (lambda p0=0.0, p1=1.0, d0=2.0, d1=-1.0: bernstein.cubic_hermite(p0, p1, d0, d1)),
    },
    operator: {
        "coefficients": (lambda f=np.exp, n=4, exact=False: operator.coefficients(f, n, exact=exact)),
        "bernstein_polynomial": (lambda f=np.exp, n=4, x=0.3: operator.bernstein_polynomial(f, n, x)),
        "operator_matrix": (lambda n=4, exact=False: operator.operator_matrix(n, exact=exact)),
        "iterate": (lambda f=np.exp, n=4, k=3, exact=False: operator.iterate(f, n, k, exact=exact)),
        "kelisky_rivlin_limit": (lambda f=np.exp, n=4, exact=False: operator.kelisky_rivlin_limit(f, n, exact=exact)),
        "kosmak_coefficients": (lambda f=np.exp, n=4, exact=False: operator.kosmak_coefficients(f, n, exact=exact)),
    },
    positivity: {
        "quadratic_is_positive": (lambda coefficients=(1.0, -0.9, 1.0), strict=True: positivity.quadratic_is_positive(
            coefficients, strict=strict
        )),
        "certify_positive": (lambda coefficients=(1.0, -0.9, 1.0), max_elevations=30: positivity.certify_positive(
            coefficients, max_elevations
        )),
        "PositivityResult": (lambda status="positive": positivity.PositivityResult(status, 0, np.ones(1))),
    },
    rational: {
        "RationalCurve": (lambda homogeneous=((0.0, 0.0, 1.0), (3.0, 3.0, 3.0)): rational.RationalCurve(homogeneous)),
        "evaluate": (lambda points=PARABOLA, weights=W3, t=0.3: rational.evaluate(points, weights, t)),
        "homogeneous": (lambda points=PARABOLA, weights=W3: rational.homogeneous(points, weights)),
        "from_homogeneous": (lambda h=((0.0, 0.0, 1.0), (3.0, 3.0, 3.0)), allow_nonpositive=False: rational.from_homogeneous(
            h, allow_nonpositive=allow_nonpositive
        )),
        "basis": (lambda n=2, weights=W3, t=0.3: rational.basis(n, weights, t)),
        "de_casteljau": (lambda points=PARABOLA, weights=W3, t=0.3: rational.de_casteljau(points, weights, t)),
        "derivative": (lambda points=PARABOLA, weights=W3, t=0.3: rational.derivative(points, weights, t)),
        "end_derivatives": (lambda points=PARABOLA, weights=W3: rational.end_derivatives(points, weights)),
        "scale_weights": (lambda weights=W3, c=2.0: rational.scale_weights(weights, c)),
        "reparametrize": (lambda weights=W3, rho=2.0: rational.reparametrize(weights, rho)),
        "mobius": (lambda t=0.3, rho=2.0: rational.mobius(t, rho)),
        "standard_form": (lambda points=PARABOLA, weights=W3: rational.standard_form(points, weights)),
        "farin_points": (lambda points=PARABOLA, weights=W3: rational.farin_points(points, weights)),
        "weights_from_farin_points": (lambda points=PARABOLA, farin=FARIN, w0=1.0, tol=1e-9: rational.weights_from_farin_points(
            points, farin, w0, tol=tol
        )),
        "subdivide": (lambda points=PARABOLA, weights=W3, t0=0.3: rational.subdivide(points, weights, t0)),
        "restrict": (lambda points=PARABOLA, weights=W3, a=0.2, b=1.5: rational.restrict(points, weights, a, b)),
        "elevate": (lambda points=PARABOLA, weights=W3, times=2: rational.elevate(points, weights, times)),
        "weights_are_positive": (lambda value=W3: rational.weights_are_positive(value)),
        "extrapolation_report": (lambda points=PARABOLA, weights=W3, a=0.0, b=2.0: rational.extrapolation_report(
            points, weights, a, b
        )),
        "circular_arc_parameters": (lambda theta=0.3: rational.circular_arc_parameters(theta)),
        "circular_arc": (lambda theta=0.3: rational.circular_arc(theta)),
        "is_degree_reducible": (lambda points=ARC.points, weights=ARC.weights, tol=1e-12: rational.is_degree_reducible(
            points, weights, tol=tol
        )),
        "is_conic": (lambda points=ARC.points, weights=ARC.weights, tol=1e-9: rational.is_conic(points, weights, tol=tol)),
        "implicit_conic": (lambda points=ARC.points, weights=ARC.weights: rational.implicit_conic(points, weights)),
    },
}

#: public names that are not functions
NOT_FUNCTIONS = {bernstein: {"HERMITE_BASIS"}}

#: the kind of each argument, by name ...
KIND = {
    "coefficients": "coefficients", "power_coefficients": "coefficients", "a": "coefficients", "b": "coefficients",
    "points": "points", "farin": "points", "homogeneous": "homogeneous", "h": "homogeneous",
    "t": "parameters", "x": "parameters",
    "n": "count", "order": "count", "times": "count", "k": "count", "max_elevations": "count",
    "i": "index", "weights": "weights", "tol": "tolerance",
    "c": "positive", "rho": "positive", "w0": "positive", "t0": "real", "theta": "real",
    "p0": "real", "p1": "real", "d0": "real", "d1": "real",
    "exact": "flag", "strict": "flag", "allow_nonpositive": "flag", "f": "function",
}
#: ... but for these (function, argument) pairs; None: no bad value of a simple kind
KIND_HERE = {
    ("restrict", "a"): "real", ("restrict", "b"): "real",
    ("extrapolation_report", "a"): "real", ("extrapolation_report", "b"): "real",
    ("basis_matrix", "t"): "parameters 1-D", ("mobius", "t"): "parameters",
    ("weights_are_positive", "value"): None, ("PositivityResult", "status"): None,
    ("quadratic_is_positive", "coefficients"): "three numbers", ("certify_positive", "coefficients"): "scalar coefficients",
    ("control_polygon", "coefficients"): "scalar coefficients",
    ("scale_weights", "weights"): "weights of any number", ("reparametrize", "weights"): "weights of any number",
}

BAD_VALUES = {
    "coefficients": [
        ([1.0, NAN], ValueError), ([1.0, INF], ValueError), ([[0.0, -INF]], ValueError), ([], ValueError),
        (np.zeros((2, 2, 2)), ValueError), (np.zeros((3, 0)), ValueError), ([[1.0], [2.0, 3.0]], ValueError),
        ("abc", TypeError), (None, TypeError), ({}, TypeError), ([True, False], TypeError),
        (np.array([F(1), True], dtype=object), TypeError), ([1.0, 2j], TypeError),
    ],
    "points": [
        ([[0.0, 1.0], [NAN, 2.0]], ValueError), ([[0.0, INF], [1.0, 2.0]], ValueError), ([], ValueError),
        (np.zeros((2, 2, 2)), ValueError), ([1.0, 2.0, 3.0], ValueError), ([[0.0, 1.0], [2.0]], ValueError),
        ("abc", TypeError), (None, TypeError), ({}, TypeError), ([[True, False], [False, True]], TypeError),
    ],
    "homogeneous": [
        ([[0.0, NAN, 1.0]], ValueError), ([1.0, 2.0], ValueError), ([[1.0]], ValueError), ([], ValueError),
        ("abc", TypeError), (None, TypeError), ({}, TypeError), ([[True, False, True]], TypeError),
    ],
    "weights": [
        ([1.0, NAN, 1.0], ValueError), ([1.0, INF, 1.0], ValueError), ([1.0, 0.0, 1.0], ValueError),
        ([1.0, -1.0, 1.0], ValueError), ([1.0, 1.0], ValueError), ([[1.0, 1.0, 1.0]], ValueError), ([], ValueError),
        ("abc", TypeError), (None, TypeError), ({}, TypeError), ([True, True, True], TypeError),
    ],
    "parameters": [
        (NAN, ValueError), ([0.5, INF], ValueError), ("x", TypeError), (None, TypeError), (True, TypeError),
        ({}, TypeError), ([[0.5], [0.1, 0.2]], ValueError), (1j, TypeError),
    ],
    "real": [
        (NAN, ValueError), (INF, ValueError), (-INF, ValueError), (None, TypeError), ("0.5", TypeError),
        ({}, TypeError), (True, TypeError), (np.bool_(False), TypeError), (1 + 2j, TypeError),
    ],
    "tolerance": [
        (None, TypeError), (-1.0, ValueError), (-1e-300, ValueError), (NAN, ValueError), (INF, ValueError),
        (True, TypeError), ("1e-9", TypeError), ([1e-9], TypeError),
    ],
    "count": [(-1, ValueError), (1.5, TypeError), (True, TypeError), (None, TypeError), ("3", TypeError), (2.0, TypeError)],
    "index": [(1.0, TypeError), (True, TypeError), ([True, False], TypeError), ("1", TypeError)],
    "flag": [("yes", TypeError), (1, TypeError), (0, TypeError), (None, TypeError), ([True], TypeError)],
    "function": [(3.0, TypeError), ("sin", TypeError), (None, TypeError), ([1, 2], TypeError)],
}
BAD_VALUES["weights of any number"] = [(v, e) for v, e in BAD_VALUES["weights"] if v != [1.0, 1.0]]
BAD_VALUES["positive"] = BAD_VALUES["real"] + [(0.0, ValueError), (-1.0, ValueError), (F(-1, 2), ValueError)]
BAD_VALUES["parameters 1-D"] = BAD_VALUES["parameters"] + [(np.zeros((2, 2)), ValueError)]
BAD_VALUES["scalar coefficients"] = BAD_VALUES["coefficients"] + [(np.ones((3, 2)), ValueError)]
BAD_VALUES["three numbers"] = BAD_VALUES["scalar coefficients"] + [([1.0, 2.0], ValueError)]


def _arguments(module, name) -> list[str]:
    return list(inspect.signature(CALLS[module][name]).parameters)


ARGUMENTS = [
    (module, name, arg, KIND_HERE.get((name, arg), KIND.get(arg)))
    for module, calls in CALLS.items()
    for name in calls
    for arg in _arguments(module, name)
]

CASES = [
    pytest.param(module, name, arg, value, error, id=f"{module.__name__.split('.')[-1]}.{name}-{arg}-{k}")
    for module, name, arg, kind in ARGUMENTS
    if kind is not None
    for k, (value, error) in enumerate(BAD_VALUES[kind])
]


@pytest.mark.parametrize("module", list(CALLS), ids=lambda m: m.__name__)
def test_every_public_function_is_in_the_table(module):
    public = {name for name in module.__all__ if callable(getattr(module, name))} - NOT_FUNCTIONS.get(module, set())
    assert public == set(CALLS[module]), public ^ set(CALLS[module])
    assert set(module.__all__) - public <= NOT_FUNCTIONS.get(module, set())


@pytest.mark.parametrize("module, name, arg, kind", [pytest.param(*a, id=f"{a[1]}-{a[2]}") for a in ARGUMENTS])
def test_every_argument_has_a_kind_and_the_good_call_works(module, name, arg, kind):
    assert arg in KIND or (name, arg) in KIND_HERE, f"{name}({arg}): no kind"
    if not inspect.isclass(getattr(module, name)):  # the table's names are the function's own
        assert arg in inspect.signature(getattr(module, name)).parameters, (name, arg)
    CALLS[module][name]()  # the good call raises nothing


@pytest.mark.parametrize("module, name, arg, value, error", CASES)
def test_bad_argument_is_refused_by_name(module, name, arg, value, error):
    with pytest.raises(error) as info:
        CALLS[module][name](**{arg: value})
    assert type(info.value) is error  # not a subclass from deep inside numpy
    assert re.search(rf"(^|\W){re.escape(arg)}\W", str(info.value) + " "), (arg, str(info.value))


def test_functions_of_one_argument_name_the_argument_not_an_internal_one():
    # the arguments are the user's: never "coefficients" or "homogeneous" for points and weights
    huge = PARABOLA * 1e300
    with pytest.raises(ValueError, match=r"^points and weights: the products w_i b_i leave the float range"):
        rational.homogeneous(huge, [1e-300, 1.0, 1e300])
    assert np.all(np.isfinite(rational.homogeneous(huge, [1.0, 1e10, 1.0])))  # weights / 2^k: the same curve
    with pytest.raises(ValueError, match=r"^weights: their ratio max/min = 2\^1993 exceeds"):
        rational.evaluate(PARABOLA, [1e-300, 1.0, 1e300], 0.5)
    # weights from 1e-200 to 1e200 are fine: R(1/2) = (2 * 1e200 * b_1 + ...) / ... = b_1
    np.testing.assert_allclose(rational.evaluate(PARABOLA, [1e-200, 1e200, 1e-200], 0.5), [1.0, 1.0], rtol=1e-15)
    with pytest.raises(ValueError, match=r"^a and b: the parameters are too far from \[0, 1\]"):
        rational.restrict(PARABOLA, W3, -1e305, 1e305)
    with pytest.raises(ValueError, match=r"^t0: the parameters are too far from \[0, 1\]"):
        rational.subdivide(np.eye(30), np.ones(30), 1e305)


# ---------------------------------------------------------------------------------------------
# weights_are_positive never raises
# ---------------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "value",
    [None, "abc", {}, {"a": 1}, [], [[1.0]], [NAN], [1.0, INF], [1.0, 0.0], [1.0, -2.0], object(), [[1.0], [1.0, 2.0]],
     [1j], np.array([F(1), None], dtype=object), 3.0],
)
def test_weights_are_positive_answers_false_for_junk(value):
    assert rational.weights_are_positive(value) is False


def test_weights_are_positive_answers_true_for_weights():
    assert rational.weights_are_positive([1.0, 2.0]) is True
    assert rational.weights_are_positive(fracs([1, F(1, 3)])) is True


# ---------------------------------------------------------------------------------------------
# Scale: 1e+-200 copies give the same verdicts and values that scale
# ---------------------------------------------------------------------------------------------

SCALES = [1e200, 1e-200, 2.0**-700 * 3, 2.0**664]


@pytest.mark.parametrize("s", SCALES)
def test_bernstein_values_scale(s):
    t = np.array([-3.0, -0.5, 0.0, 0.3, 1.0, 1.7, 5.0])
    np.testing.assert_allclose(bernstein.evaluate(CUBIC * s, t), bernstein.evaluate(CUBIC, t) * s, rtol=1e-13)
    np.testing.assert_allclose(bernstein.de_casteljau(CUBIC * s, 0.3)[-1], bernstein.de_casteljau(CUBIC, 0.3)[-1] * s, rtol=1e-13)
    # p'' = 6 (Δ^2 a_0, Δ^2 a_1) = 6 (8, -7.5)
    np.testing.assert_allclose(bernstein.derivative(CUBIC * s, 2), np.array([48.0, -45.0]) * s, rtol=1e-14)
    np.testing.assert_allclose(bernstein.elevate(CURVE * s, 3), bernstein.elevate(CURVE, 3) * s, rtol=1e-14)
    np.testing.assert_allclose(bernstein.to_power(CUBIC * s), np.array([1.0, -9.0, 24.0, -15.5]) * s, rtol=1e-14)
    np.testing.assert_allclose(bernstein.from_power(np.array([1.0, -9.0, 24.0, -15.5]) * s), CUBIC * s, rtol=1e-13)
    np.testing.assert_allclose(bernstein.control_polygon(CUBIC * s)[:, 1], CUBIC * s, rtol=0)
    np.testing.assert_allclose(bernstein.cubic_hermite(0.0, s, 3 * s, 0.0), [0.0, s, s, s], rtol=1e-15)


@pytest.mark.parametrize("s", [1e150, 1e-150])
def test_multiply_scales_as_the_product(s):
    # (1 - t)(1 + t) = 1 - t^2: Bernstein coefficients (1, 1, 0) of degree 2, from (1, 0) and (1, 2)
    np.testing.assert_allclose(bernstein.multiply([s, 0.0], [1.0, 2.0]), [s, s, 0.0], rtol=1e-15)
    np.testing.assert_allclose(bernstein.multiply([s, 0.0], [s, 2 * s]), [s * s, s * s, 0.0], rtol=1e-15)


@pytest.mark.parametrize("s", SCALES)
def test_positivity_verdicts_are_scale_invariant(s):
    # (1, -0.9, 1) and (1, -1, 1) have a coefficient that is exactly 0 in exact arithmetic at some
    # step: only a power of two scales them without changing the data's rounding
    knife_edges = ([1.0, -0.9, 1.0], [1.0, -1.0, 1.0]) if math.frexp(s)[0] == 0.5 else ()
    for a in knife_edges + ([1.0, -0.8, 1.0], [1.0, -1.1, 1.0], [4.0, -1.0, -1.0, 4.0], [1.0, -0.9999, 1.0]):
        a = np.array(a)
        if a.size == 3:
            for strict in (True, False):
                assert positivity.quadratic_is_positive(a * s, strict=strict) == positivity.quadratic_is_positive(a, strict=strict)
        scaled, plain = positivity.certify_positive(a * s), positivity.certify_positive(a)
        assert (scaled.status, scaled.elevations, scaled.witness) == (plain.status, plain.elevations, plain.witness)


@pytest.mark.parametrize("s", SCALES)
def test_rational_points_scale_and_weights_do_not_matter(s):
    t = np.array([-40.0, -0.5, 0.0, 0.3, 1.0, 2.5, 1e8])
    base = rational.evaluate(PARABOLA, W3, t)
    for w in (W3, W3 * s):
        np.testing.assert_allclose(rational.evaluate(PARABOLA * s, w, t), base * s, rtol=1e-12)
        near = t[np.abs(t) < 100]  # (far out the quotient rule cancels: accuracy about |t| eps)
        np.testing.assert_allclose(rational.derivative(PARABOLA * s, w, near), rational.derivative(PARABOLA, W3, near) * s, rtol=1e-10)
        np.testing.assert_allclose(rational.farin_points(PARABOLA * s, w), FARIN * s, rtol=1e-15)
        np.testing.assert_allclose(rational.basis(2, w, t), rational.basis(2, W3, t), rtol=1e-12)
        np.testing.assert_allclose(rational.standard_form(PARABOLA * s, w), rational.standard_form(PARABOLA, W3), rtol=1e-14)
        for got, want in zip(rational.end_derivatives(PARABOLA * s, w), rational.end_derivatives(PARABOLA, W3)):
            np.testing.assert_allclose(got, want * s, rtol=1e-15)
        for got, want in zip(rational.subdivide(PARABOLA * s, w, 0.3), rational.subdivide(PARABOLA, W3, 0.3)):
            np.testing.assert_allclose(got.points, want.points * s, rtol=1e-14)
        piece = rational.restrict(PARABOLA * s, w, 0.0, 2.0)
        assert piece.nonpositive.tolist() == [2]
        np.testing.assert_allclose(piece.points, rational.restrict(PARABOLA, W3, 0.0, 2.0).points * s, rtol=1e-14)
        report = rational.extrapolation_report(PARABOLA * s, w, 0.0, 2.0)
        assert "Not all weights are positive (w_2 = " in report and "vanishes at t = " in report
    np.testing.assert_allclose(rational.weights_from_farin_points(PARABOLA * s, FARIN * s), W3, rtol=1e-14)
    assert rational.is_degree_reducible(ARC.points * s, ARC.weights * s)
    assert rational.is_conic(ARC.points * s, ARC.weights)
    assert not rational.is_conic(CURVE * s, [1.0, 1.0, 1.0, 1.0])
    # the circle of radius s: x^2 + y^2 - s^2 = 0 has coefficients of ratio s^2, beyond the
    # float range for these s: refused by name (a silent (0, 0, 0, 0, 0, -1) was the old answer)
    with pytest.raises(ValueError, match=r"^points: the equation of this conic .* exceed the float range"):
        rational.implicit_conic(ARC.points * s, ARC.weights)


@pytest.mark.parametrize("s", [1e100, 1e-100, 2.0**400])
def test_implicit_conic_of_a_scaled_circle(s):
    A, B, C, D, E, G = rational.implicit_conic(ARC.points * s, ARC.weights)
    # x^2 + y^2 - s^2 = 0: in units of s, (A s^2, B s^2, C s^2, D s, E s) / -G = (1, 0, 1, 0, 0)
    np.testing.assert_allclose(np.array([A * s * s, B * s * s, C * s * s, D * s, E * s]) / -G, [1.0, 0.0, 1.0, 0.0, 0.0], atol=1e-9)


@pytest.mark.parametrize("s", [1e200, 1e-200])
def test_operator_coefficients_scale_with_f(s):
    np.testing.assert_allclose(operator.coefficients(lambda x: s * x * x, 4), s * (np.arange(5) / 4) ** 2, rtol=1e-15)
    np.testing.assert_allclose(operator.kelisky_rivlin_limit(lambda x: s * (1 + x * x), 4), s * (1 + np.arange(5) / 4), rtol=1e-15)
    np.testing.assert_allclose(operator.iterate(lambda x: s * x, 4, 50), s * np.arange(5) / 4, rtol=1e-13)


# ---------------------------------------------------------------------------------------------
# Huge requests: a ValueError naming the argument before anything is allocated
# ---------------------------------------------------------------------------------------------

HUGE = [
    ("n", lambda: bernstein.basis(10**20, 0, 0.5)),
    ("n", lambda: bernstein.basis(2**53, 0, 0.5)),
    ("i and t", lambda: bernstein.basis(3, np.arange(10**4)[:, None], np.zeros(10**4))),
    ("i and t", lambda: bernstein.basis(2000, np.arange(10**4)[:, None], np.zeros(2000))),
    ("n and t", lambda: bernstein.basis_matrix(10**6, np.zeros(100))),
    ("t", lambda: bernstein.evaluate(np.ones(5000), np.zeros(5000))),
    ("times", lambda: bernstein.elevate([1.0, 2.0], 10**9)),
    ("times", lambda: bernstein.elevate([1.0, 2.0], 10**5)),
    ("times", lambda: bernstein.elevate(fracs([1, 2]), 10**5)),
    ("coefficients", lambda: bernstein.to_power(np.zeros(10**5))),
    ("coefficients", lambda: bernstein.to_power(fracs(np.zeros(3000)))),
    ("power_coefficients", lambda: bernstein.from_power(np.zeros(10**5))),
    ("a and b", lambda: bernstein.multiply(np.zeros(10**5), np.zeros(10**4))),
    ("a and b", lambda: bernstein.multiply(fracs(np.zeros(2000)), fracs(np.zeros(2000)))),
    ("t", lambda: bernstein.de_casteljau(np.zeros(10**4), np.zeros(10**3))),
    ("n", lambda: operator.coefficients(np.exp, 10**10)),
    ("n", lambda: operator.operator_matrix(10**5)),
    ("n", lambda: operator.operator_matrix(1000, exact=True)),
    ("k", lambda: operator.iterate(lambda x: x, 10, 10**6, exact=True)),
    ("max_elevations", lambda: positivity.certify_positive([1.0, -0.9999, 1.0], 10**6)),
    ("max_elevations", lambda: positivity.certify_positive(fracs([1, F(-9999, 10000), 1]), 10**6)),
    ("n", lambda: rational.basis(10**5, np.ones(10**5 + 1), 0.5)),
    ("times", lambda: rational.elevate(PARABOLA, W3, 10**9)),
    ("t", lambda: rational.de_casteljau(np.zeros((2000, 2)), np.ones(2000), np.zeros(1000))),
]


@pytest.mark.parametrize("name, call", HUGE, ids=[f"{k}-{name}" for k, (name, _) in enumerate(HUGE)])
def test_huge_requests_are_refused_before_allocation(name, call):
    with pytest.raises(ValueError) as info:
        call()
    assert str(info.value).startswith(name), str(info.value)
    assert re.search(r"limit|must be (below|at most)", str(info.value))


def test_iterate_with_huge_k_in_floats_is_computed_by_squaring():
    # (B^n)^k of x^2 tends to the chord x: after 10^9 iterations, the coefficients of x are left
    np.testing.assert_allclose(operator.iterate(lambda x: x * x, 5, 10**9), np.arange(6) / 5, atol=1e-14)


# ---------------------------------------------------------------------------------------------
# No result shares memory with an input
# ---------------------------------------------------------------------------------------------


def _arrays(result) -> list[np.ndarray]:
    """Every array in a result: nested lists and tuples, curves, positivity results."""
    pending, found = [result], []
    while pending:
        item = pending.pop()
        if isinstance(item, rational.RationalCurve):
            pending += [item.homogeneous, item.points, item.weights]
        elif isinstance(item, positivity.PositivityResult):
            pending.append(item.coefficients)
        elif isinstance(item, (list, tuple)):
            pending += list(item)
        elif isinstance(item, np.ndarray):
            found.append(item)
    return found


ALIASING = {
    "de_casteljau": lambda a: bernstein.de_casteljau(a, F(1, 3)),
    "de_casteljau float t": lambda a: bernstein.de_casteljau(a, 0.5),
    "differences 0": lambda a: bernstein.differences(a, 0),
    "derivative 0": lambda a: bernstein.derivative(a, 0),
    "elevate 0": lambda a: bernstein.elevate(a, 0),
    "elevate 1": lambda a: bernstein.elevate(a, 1),
    "to_power": lambda a: bernstein.to_power(a),
    "from_power": lambda a: bernstein.from_power(a),
    "multiply by 1": lambda a: bernstein.multiply(a, np.ones(1, dtype=a.dtype)),
    "control_polygon": lambda a: bernstein.control_polygon(a),
    "certify_positive 0": lambda a: positivity.certify_positive(a, 0),
    "certify_positive": lambda a: positivity.certify_positive(a),
    "quadratic": lambda a: positivity.quadratic_is_positive(a),
}


@pytest.mark.parametrize("exact", [False, True])
@pytest.mark.parametrize("case", sorted(ALIASING))
@pytest.mark.parametrize("degree", [0, 2])
def test_bernstein_results_never_alias_the_input(case, exact, degree):
    a = np.array([3.0, -1.0, 2.0][: degree + 1])
    a = fracs(a) if exact else a
    if case == "quadratic" and degree != 2:
        return
    before = a.copy()
    for out in _arrays(ALIASING[case](a)):
        assert not np.shares_memory(out, a), case
        out[...] = 0  # writing to a result leaves the input alone
    assert list(a) == list(before)


RATIONAL_ALIASING = {
    "homogeneous": lambda p, w: rational.homogeneous(p, w),
    "de_casteljau": lambda p, w: rational.de_casteljau(p, w, 0.0),
    "evaluate": lambda p, w: rational.evaluate(p, w, 0.0),
    "end_derivatives": lambda p, w: rational.end_derivatives(p, w),
    "scale_weights 1": lambda p, w: rational.scale_weights(w, 1.0),
    "reparametrize 1": lambda p, w: rational.reparametrize(w, 1.0),
    "standard_form": lambda p, w: rational.standard_form(p, w),
    "farin_points": lambda p, w: rational.farin_points(p, w),
    "subdivide": lambda p, w: rational.subdivide(p, w, 1.0),
    "restrict": lambda p, w: rational.restrict(p, w, 0.0, 1.0),
    "elevate 0": lambda p, w: rational.elevate(p, w, 0),
    "from_homogeneous": lambda p, w: rational.from_homogeneous(np.column_stack([p * w[:, None], w])),
    "RationalCurve": lambda p, w: rational.RationalCurve(p),
}


@pytest.mark.parametrize("case", sorted(RATIONAL_ALIASING))
def test_rational_results_never_alias_the_input(case):
    p, w = np.array([[1.0, 2.0, 1.0], [3.0, 0.5, 1.0]]), np.array([1.0, 1.0])
    for out in _arrays(RATIONAL_ALIASING[case](p, w)):
        assert not np.shares_memory(out, p) and not np.shares_memory(out, w), case
    assert rational.weights_from_farin_points(p[:1], np.zeros((0, 3))).tolist() == [1.0]


def test_operator_results_never_alias_what_f_returns():
    nodes = []

    def f(x):
        nodes.append(x)
        return x

    out = operator.coefficients(f, 4)
    assert not any(np.shares_memory(out, x) for x in nodes if isinstance(x, np.ndarray))
    limit = operator.kelisky_rivlin_limit(f, 1)
    assert not np.shares_memory(limit, out)


# ---------------------------------------------------------------------------------------------
# The cases of the issue
# ---------------------------------------------------------------------------------------------


def test_basis_for_huge_degrees_is_a_value_not_an_overflow():
    # B_0^n(t) = (1 - t)^n: for n = 10^15, t = 10^-16 that is exp(-0.1) to 1e-15
    n = 10**15
    assert bernstein.basis(n, 0, 1e-16) == pytest.approx(math.exp(n * math.log1p(-1e-16)), rel=1e-12)
    # the central value B_(n/2)^n(1/2) ~ sqrt(2 / (pi n)) (1 - 1/(4n)) by Stirling
    assert bernstein.basis(n, n // 2, 0.5) == pytest.approx(math.sqrt(2 / (math.pi * n)), rel=1e-12)
    # B_1^n(t) = n t (1 - t)^(n-1) for n = 10^12, t = 1e-12: (1 - 1e-12)^(10^12 - 1) ~ e^-1
    assert bernstein.basis(10**12, 1, 1e-12) == pytest.approx(math.exp((10**12 - 1) * math.log1p(-1e-12)), rel=1e-10)
    assert bernstein.basis(n, [n + 1, -1], 0.5).tolist() == [0.0, 0.0]


@pytest.mark.parametrize("n", [1200, 3000])
def test_basis_above_degree_1000_matches_the_exact_values(n):
    for t in (0.3, 0.5, -0.0005, 1.0004):
        for i in (0, 1, 7, int(n * 0.3), n // 2, n - 3, n):
            exact = exact_basis(n, i, t)
            got = float(bernstein.basis(n, i, t))
            assert abs(F(got) - exact) <= 1e-11 * abs(exact) + F(1, 10**300), (n, i, t)


def test_to_power_above_degree_1030_is_exact_where_it_can_be_and_names_its_argument_otherwise():
    n = 1100
    constant = bernstein.to_power(np.full(n + 1, 2.5))
    assert constant[0] == 2.5 and not np.any(constant[1:])
    line = bernstein.to_power(np.arange(n + 1.0))  # p(t) = n t
    assert line[:2].tolist() == [0.0, float(n)] and not np.any(line[2:])
    with pytest.raises(ValueError, match=r"^coefficients: the power-basis coefficients .* degree 1100 overflow"):
        bernstein.to_power((-1.0) ** np.arange(n + 1))  # c_n = 2^n C(n, n)... beyond 1e308
    exact = bernstein.to_power(fracs((-1) ** np.arange(41)))
    assert exact[40] == 2**40 and exact[1] == -2 * 40


def test_far_outside_the_unit_interval_the_bernstein_terms_do_not_cancel():
    # sum_i B_i^n(t) = 1 for every t; (0, 1/2, 1) is the polynomial t; both for t up to 1e300
    for t in (1e8, -1e8, 3.5, -2.5, 1e300, -1e300):
        assert bernstein.evaluate([1.0, 1.0, 1.0], t) == 1.0
        assert bernstein.evaluate(np.ones(7), t) == 1.0
        assert bernstein.evaluate([0.0, 0.5, 1.0], t) == t
        assert bernstein.evaluate([[1.0, 0.0], [1.0, 0.5], [1.0, 1.0]], t).tolist() == [1.0, t]
    # p = (1 - t)^3: beyond the float range it is -inf, not NaN
    assert bernstein.evaluate([1.0, 0.0, 0.0, 0.0], 1e200) == -INF
    assert float(bernstein.evaluate(CUBIC, 10.0)) == float(exact_value(CUBIC, 10.0))


def test_rational_evaluate_far_outside_the_unit_interval():
    # w = (1, 1, 1) is identically 1: R(t) = (2t, 2t(1 - t)) for every t
    for t in (1e8, -1e8, 1e100):
        x, y = rational.evaluate(PARABOLA, [1.0, 1.0, 1.0], t)
        assert x == 2 * t and y == pytest.approx(2 * t * (1 - t), rel=1e-15)
    # with weights (1, 3, 1), w(t) = 1 + 4t - 4t^2: R(t) -> (1, 3/2) as t -> infinity
    np.testing.assert_allclose(rational.evaluate(PARABOLA, W3, [1e200, -1e200]), [[1.0, 1.5], [1.0, 1.5]], rtol=1e-12)
    basis = rational.basis(2, [1.0, 1.0, 1.0], 1e8)
    np.testing.assert_allclose(basis, [float(exact_basis(2, i, 1e8)) for i in range(3)], rtol=1e-15)


def test_rational_weight_function_vanishing_is_still_reported():
    # w(t) = 1 + 4t - 4t^2 vanishes at t = (1 + sqrt 2)/2: the curve point is at infinity
    root = (1 + math.sqrt(2)) / 2
    with pytest.raises(ValueError, match=r"the weight function w\(t\) = sum w_i B_i\^n\(t\) vanishes at t = "):
        rational.RationalCurve([[0.0, 0.0, 1.0], [1.0, 1.0, -1.0]])(0.5)
    value = rational.evaluate(PARABOLA, W3, root)
    assert np.all(np.abs(value) > 1e14)  # close to the pole: huge, finite


def test_scale_weights_refuses_to_leave_the_float_range():
    assert rational.scale_weights([1.0, 2.0], 1e300).tolist() == [1e300, 2e300]
    with pytest.raises(ValueError, match=r"^c: c \* weights for c = 1e\+300 leaves the float range \(w_1 = inf\)"):
        rational.scale_weights([1.0, 1e10], 1e300)
    with pytest.raises(ValueError, match=r"^c: .* leaves the float range \(w_0 = 0\.0"):
        rational.scale_weights([1e-200, 1.0], 1e-200)


def test_reparametrize_renormalises_out_of_range_weights_to_the_same_curve():
    w = rational.reparametrize([1.0, 1.0, 1.0], 1e200)  # rho^2 = 1e400 would overflow
    assert np.all(np.isfinite(w)) and np.all(w > 0)
    np.testing.assert_allclose(w / w[1], [1e200, 1.0, 1e-200], rtol=1e-12)
    t = np.array([0.1, 0.5, 0.9])
    np.testing.assert_allclose(
        rational.evaluate(PARABOLA, w, t), rational.evaluate(PARABOLA, [1.0, 1.0, 1.0], rational.mobius(t, 1e200)), rtol=1e-9
    )
    with pytest.raises(ValueError, match=r"^rho = 1e\+300: the weights rho\^\(n-i\) w_i span"):
        rational.reparametrize(np.ones(21), 1e300)


def test_weights_from_farin_points_refuses_weights_out_of_range():
    with pytest.raises(ValueError, match=r"^w0 and farin: the weights these Farin points give from w0 = 1e\+308 leaves the float range \(w_1 = inf\)"):
        rational.weights_from_farin_points(PARABOLA, FARIN, w0=1e308)
    points = np.column_stack([np.arange(200.0), np.zeros(200)])
    farin = points[:-1] + [1 - 1e-9, 0.0]  # each ratio w_(i+1)/w_i is about 1e9: 1e9^199 overflows
    with pytest.raises(ValueError, match=r"^w0 and farin: .* leaves the float range"):
        rational.weights_from_farin_points(points, farin)


def test_standard_form_refuses_weights_out_of_range():
    with pytest.raises(ValueError, match=r"^weights: the standard form of these weights leaves the float range"):
        rational.standard_form(PARABOLA, [1e-300, 1e300, 1e-300])


def test_mobius_names_its_pole():
    with pytest.raises(ValueError, match=r"^t = 2\.0 is the pole of the Möbius map for rho = 2\.0"):
        rational.mobius([0.5, 2.0], 2.0)
    assert rational.mobius(0.5, 1e300) == pytest.approx(1e-300, rel=1e-15)


def test_de_casteljau_far_outside_says_why():
    with pytest.raises(ValueError, match=r"^t is too far outside \[0, 1\] for de Casteljau's algorithm"):
        bernstein.de_casteljau([1.0, 2.0, 1e300], 1e300)
    with pytest.raises(ValueError, match=r"or \(far outside \[0, 1\]\) its terms cancel in floating point"):
        rational.de_casteljau(PARABOLA, [1.0, 1.0, 1.0], 1e300)


def test_restrict_far_from_the_unit_interval_stays_finite():
    piece = rational.restrict(PARABOLA, W3, -1e100, 1e100)
    assert np.all(np.isfinite(piece.homogeneous))
    # the end points of the piece are R(a) and R(b), both next to (1, 3/2), the point at infinity
    np.testing.assert_allclose(piece.points[[0, -1]], [[1.0, 1.5], [1.0, 1.5]], rtol=1e-12)


def test_slow_cases_are_right():
    n = 1000
    # from_power of t^n and of 1 + t at degree 1000
    assert bernstein.from_power(np.eye(n + 1)[n]).tolist() == [0.0] * n + [1.0]
    c = np.zeros(n + 1)
    c[:2] = 1.0
    np.testing.assert_allclose(bernstein.from_power(c), 1 + np.arange(n + 1) / n, rtol=1e-14)
    # multiply at degree 600: 1 * 1 = 1, and t * 1 = t (coefficients j / 1200)
    # (the float weights come from logarithms of the binomials: relative error about (m + n) eps)
    np.testing.assert_allclose(bernstein.multiply(np.ones(601), np.ones(601)), np.ones(1201), rtol=1e-11)
    np.testing.assert_allclose(bernstein.multiply(np.arange(601) / 600, np.ones(601)), np.arange(1201) / 1200, rtol=1e-11, atol=1e-15)
    # operator_matrix(700): partition of unity, and entries against the definition
    m = operator.operator_matrix(700)
    np.testing.assert_allclose(m.sum(axis=1), 1.0, rtol=1e-12)
    for i, j in ((0, 0), (350, 350), (100, 90), (700, 700), (3, 500)):
        exact = exact_basis(700, j, F(i, 700))
        assert abs(F(float(m[i, j])) - exact) <= 1e-12 * exact + F(1, 10**300)
    # (1, -0.9999, 1) > 0 needs about 20000 elevations: undecided after 1000, as floats and exactly
    for a in ([1.0, -0.9999, 1.0], fracs([1, F(-9999, 10000), 1])):
        result = positivity.certify_positive(a)
        assert result.status == "undecided" and result.elevations == 1000 and result.min_coefficient < 0
    exact = positivity.certify_positive(fracs([1, F(-9999, 10000), 1]), 3)
    assert list(exact.coefficients) == list(bernstein.elevate(fracs([1, F(-9999, 10000), 1]), 3))


def test_exact_mode_stays_exact_at_higher_degrees():
    a = fracs([F(k, 7) - 1 for k in range(60)])
    c = bernstein.to_power(a)
    assert all(isinstance(v, F) for v in c)
    assert list(bernstein.from_power(c)) == list(a)
    prod = bernstein.multiply(a, a)
    t = F(2, 5)
    assert exact_value(list(prod), t) == exact_value(list(a), t) ** 2
    assert [exact_value(list(bernstein.elevate(a, 40)), s) for s in (t, F(-3))] == [exact_value(list(a), s) for s in (t, F(-3))]
    m = operator.operator_matrix(12, exact=True)
    assert all(m[i, j] == exact_basis(12, j, F(i, 12)) for i in range(13) for j in range(13))
    it = operator.iterate(lambda x: x * x, 4, 30, exact=True)
    # (B^n)^k x^2 = x - (1 - 1/n)^k x(1 - x); x(1 - x) has Bernstein coefficients i(n - i)/(n(n - 1))
    assert list(it) == [F(i, 4) - (1 - F(1, 4)) ** 30 * F(i * (4 - i), 12) for i in range(5)]


def test_tolerances_are_checked():
    for bad, error in ((None, TypeError), (-1.0, ValueError), (NAN, ValueError), (True, TypeError)):
        with pytest.raises(error, match=r"^tol must"):
            rational.is_degree_reducible(ARC.points, ARC.weights, tol=bad)
        with pytest.raises(error, match=r"^tol must"):
            rational.is_conic(ARC.points, ARC.weights, tol=bad)
        with pytest.raises(error, match=r"^tol must"):
            rational.weights_from_farin_points(PARABOLA, FARIN, tol=bad)
    # tol = 0 is a tolerance too: an exact test
    assert rational.weights_from_farin_points(PARABOLA, FARIN, tol=0.0).tolist() == [1.0, 3.0, 1.0]
