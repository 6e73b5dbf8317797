"""Bad input to :mod:`cagd` raises a ``ValueError`` / ``TypeError`` naming the argument.

A student must never meet a silent wrong answer or a numpy traceback from deep inside an
algorithm (see :mod:`cagd._validate`). Each case checks the exception type and that the
message names the offending argument and what was expected.
"""

from __future__ import annotations

import math
import re
from fractions import Fraction

import numpy as np
import pytest

from cagd import bernstein, operator, positivity

NAN, INF = float("nan"), float("inf")

# ---------------------------------------------------------------------------------------------
# Coefficient arrays
# ---------------------------------------------------------------------------------------------

COEFFICIENT_FUNCTIONS = {
    "evaluate": lambda a: bernstein.evaluate(a, 0.5),
    "de_casteljau": lambda a: bernstein.de_casteljau(a, 0.5),
    "de_casteljau_exact_t": lambda a: bernstein.de_casteljau(a, Fraction(1, 2)),
    "differences": lambda a: bernstein.differences(a, 0),
    "derivative": lambda a: bernstein.derivative(a),
    "elevate": lambda a: bernstein.elevate(a),
    "to_power": lambda a: bernstein.to_power(a),
    "control_polygon": lambda a: bernstein.control_polygon(a),
    "certify_positive": lambda a: positivity.certify_positive(a),
}

BAD_SHAPES = {
    "3-D": (np.zeros((2, 2, 2)), r"coefficients must have shape \(n\+1,\) or \(n\+1, d\); got an array of shape \(2, 2, 2\)"),
    "scalar": (3.0, r"coefficients must have shape \(n\+1,\) or \(n\+1, d\); got an array of shape \(\)"),
    "empty": ([], r"coefficients must hold at least one coefficient"),
    "empty 2-D": (np.zeros((0, 2)), r"coefficients must hold at least one coefficient"),
    "no coordinates": (np.zeros((3, 0)), r"coefficients must have at least one coordinate; got shape \(3, 0\)"),
}


@pytest.mark.parametrize("func", sorted(COEFFICIENT_FUNCTIONS))
@pytest.mark.parametrize("case", sorted(BAD_SHAPES))
def test_bad_coefficient_shapes(func, case):
    value, message = BAD_SHAPES[case]
    if func in ("control_polygon", "certify_positive") and case == "no coordinates":
        message = r"coefficients must .*(at least one coordinate|scalar polynomial)"
    with pytest.raises(ValueError, match=message):
        COEFFICIENT_FUNCTIONS[func](value)


BAD_VALUES = {
    "nan": ([1.0, NAN, 2.0], ValueError, r"coefficients must be finite \(it contains NaN or infinity\)"),
    "inf": ([1.0, 2.0, INF], ValueError, r"coefficients must be finite"),
    "-inf in a curve": ([[0.0, 1.0], [-INF, 2.0]], ValueError, r"coefficients must be finite"),
    "nan among Fractions": (np.array([Fraction(1), NAN], dtype=object), ValueError, r"coefficients must be finite"),
    "inf among Fractions": (np.array([Fraction(1), np.float64(INF)], dtype=object), ValueError, r"coefficients must be finite"),
    "complex": ([1.0, 2j], TypeError, r"coefficients must contain real numbers"),
    "complex among Fractions": (np.array([Fraction(1), 2j], dtype=object), TypeError, r"coefficients must contain real numbers, got complex"),
    "bool among Fractions": (np.array([Fraction(1), True], dtype=object), TypeError, r"coefficients must contain real numbers, got bool"),
    "None": ([1.0, None], TypeError, r"coefficients must contain real numbers, got NoneType"),
    "strings": (["1", "2"], TypeError, r"coefficients must contain real numbers, got dtype <U1"),
    "ragged": ([[1.0, 2.0], [3.0]], ValueError, r"coefficients must be an array of numbers"),
}


@pytest.mark.parametrize("func", sorted(COEFFICIENT_FUNCTIONS))
@pytest.mark.parametrize("case", sorted(BAD_VALUES))
def test_bad_coefficient_values(func, case):
    value, error, message = BAD_VALUES[case]
    if func in ("control_polygon", "certify_positive") and case in ("-inf in a curve",):
        message = r"coefficients must be finite"
    with pytest.raises(error, match=message):
        COEFFICIENT_FUNCTIONS[func](value)


def test_fraction_coefficients_with_nan_are_not_a_silent_nan():
    # an object array mixing Fractions and a float NaN used to give evaluate(...) = nan
    with pytest.raises(ValueError, match="coefficients must be finite"):
        bernstein.evaluate(np.array([Fraction(1, 3), NAN, Fraction(2)], dtype=object), 0.25)


def test_multiply_names_each_factor():
    with pytest.raises(ValueError, match=r"a must hold at least one coefficient"):
        bernstein.multiply([], [1.0])
    with pytest.raises(ValueError, match=r"b must be finite"):
        bernstein.multiply([1.0], [[NAN, 1.0]])
    with pytest.raises(ValueError, match=r"b must have shape \(n\+1,\) or \(n\+1, d\)"):
        bernstein.multiply([1.0], np.zeros((1, 1, 1)))
    with pytest.raises(ValueError, match=r"a and b must have the same dimension d; got 2 and 3"):
        bernstein.multiply(np.zeros((2, 2)), np.zeros((3, 3)))


def test_from_power_names_its_argument():
    with pytest.raises(ValueError, match=r"power_coefficients must hold at least one coefficient"):
        bernstein.from_power([])
    with pytest.raises(ValueError, match=r"power_coefficients must be finite"):
        bernstein.from_power([1.0, INF])
    with pytest.raises(ValueError, match=r"power_coefficients must have shape"):
        bernstein.from_power(np.ones((2, 2, 2)))


def test_control_polygon_of_a_curve():
    with pytest.raises(ValueError, match=r"coefficients must be those of a scalar polynomial, shape \(n\+1,\).*got shape \(3, 2\)"):
        bernstein.control_polygon(np.zeros((3, 2)))


def test_cubic_hermite_bad_data():
    name = r"Hermite data \(p0, p1, d0, d1\)"
    with pytest.raises(ValueError, match=name + " must be finite"):
        bernstein.cubic_hermite(0.0, 1.0, NAN, 0.0)
    with pytest.raises(ValueError, match=name + " must be an array of numbers"):
        bernstein.cubic_hermite(0.0, [1.0, 2.0], 0.0, 0.0)  # a number and a point
    with pytest.raises(TypeError, match=name + " must contain real numbers"):
        bernstein.cubic_hermite(0.0, 1.0, "a", 0.0)


# ---------------------------------------------------------------------------------------------
# Parameters t
# ---------------------------------------------------------------------------------------------

PARAMETER_FUNCTIONS = {
    "evaluate": lambda t: bernstein.evaluate([1.0, 2.0, 3.0], t),
    "evaluate curve": lambda t: bernstein.evaluate([[1.0, 2.0], [3.0, 4.0]], t),
    "de_casteljau": lambda t: bernstein.de_casteljau([1.0, 2.0], t),
    "basis": lambda t: bernstein.basis(3, 1, t),
    "basis_matrix": lambda t: bernstein.basis_matrix(3, t),
}


@pytest.mark.parametrize("func", sorted(PARAMETER_FUNCTIONS))
@pytest.mark.parametrize(
    "t, error, message",
    [
        (NAN, ValueError, r"t must be finite"),
        ([0.5, INF], ValueError, r"t must be finite"),
        ([-INF], ValueError, r"t must be finite"),
        ([0.5, "x"], TypeError, r"t must contain real numbers"),
        (1j, TypeError, r"t must contain real numbers"),
        ([Fraction(1, 2), None], TypeError, r"t must contain real numbers, got NoneType"),
    ],
)
def test_bad_parameters(func, t, error, message):
    with pytest.raises(error, match=message):
        PARAMETER_FUNCTIONS[func](t)


def test_fraction_parameters_are_accepted_and_rounded():
    # a Fraction t is a real number: evaluation in floats rounds it (de Casteljau keeps it exact)
    assert bernstein.evaluate([1.0, 2.0, 4.0], Fraction(1, 2)) == 2.25
    assert bernstein.basis(2, 1, [Fraction(1, 2)]).tolist() == [0.5]
    assert bernstein.de_casteljau(np.array([Fraction(1), Fraction(2)], dtype=object), Fraction(1, 3))[-1][0] == Fraction(4, 3)


def test_basis_matrix_wants_a_1d_parameter_array():
    with pytest.raises(ValueError, match=r"t must be a 1-D array of parameters, got shape \(2, 2\)"):
        bernstein.basis_matrix(2, np.zeros((2, 2)))


def test_bernstein_polynomial_names_x():
    with pytest.raises(ValueError, match=r"x must be finite"):
        operator.bernstein_polynomial(np.exp, 3, [0.0, NAN])
    with pytest.raises(TypeError, match=r"x must contain real numbers"):
        operator.bernstein_polynomial(np.exp, 3, "0.5")


# ---------------------------------------------------------------------------------------------
# Integers: degree n, index i, order, times, k, max_elevations
# ---------------------------------------------------------------------------------------------

INTEGER_ARGUMENTS = {
    "basis n": ("n", lambda v: bernstein.basis(v, 0, 0.5)),
    "basis_matrix n": ("n", lambda v: bernstein.basis_matrix(v, [0.5])),
    "differences order": ("order", lambda v: bernstein.differences([1.0, 2.0, 3.0], v)),
    "derivative order": ("order", lambda v: bernstein.derivative([1.0, 2.0, 3.0], v)),
    "elevate times": ("times", lambda v: bernstein.elevate([1.0, 2.0], v)),
    "operator coefficients n": ("n", lambda v: operator.coefficients(np.exp, v)),
    "operator_matrix n": ("n", lambda v: operator.operator_matrix(v)),
    "bernstein_polynomial n": ("n", lambda v: operator.bernstein_polynomial(np.exp, v, 0.5)),
    "kosmak n": ("n", lambda v: operator.kosmak_coefficients(np.exp, v)),
    "kelisky_rivlin_limit n": ("n", lambda v: operator.kelisky_rivlin_limit(np.exp, v)),
    "iterate n": ("n", lambda v: operator.iterate(np.exp, v, 2)),
    "iterate k": ("k", lambda v: operator.iterate(np.exp, 3, v)),
    "certify max_elevations": ("max_elevations", lambda v: positivity.certify_positive([1.0, -0.5, 1.0], v)),
}


@pytest.mark.parametrize("case", sorted(INTEGER_ARGUMENTS))
@pytest.mark.parametrize("value", [-1, -7])
def test_negative_integers(case, value):
    name, func = INTEGER_ARGUMENTS[case]
    with pytest.raises(ValueError, match=rf"{name} must be a non-negative integer, got {value}"):
        func(value)


@pytest.mark.parametrize("case", sorted(INTEGER_ARGUMENTS))
@pytest.mark.parametrize("value", [2.0, 1.5, True, False, np.bool_(True), "3", None, Fraction(2), np.float64(2)])
def test_non_integers_and_bools(case, value):
    name, func = INTEGER_ARGUMENTS[case]
    with pytest.raises(TypeError, match=rf"{name} must be a non-negative integer, got "):
        func(value)


@pytest.mark.parametrize("case", sorted(INTEGER_ARGUMENTS))
def test_numpy_integers_are_integers(case):
    _, func = INTEGER_ARGUMENTS[case]
    func(np.int64(2))  # no error


def test_basis_index_must_be_integer():
    with pytest.raises(TypeError, match=r"i must be an integer index or array of indices, got dtype float64"):
        bernstein.basis(3, 1.0, 0.5)
    with pytest.raises(TypeError, match=r"i must be an integer index"):
        bernstein.basis(3, [True, False], 0.5)


def test_order_greater_than_degree_in_differences():
    with pytest.raises(ValueError, match=r"order must be at most the degree n = 2 for differences; got 3"):
        bernstein.differences([1.0, 2.0, 3.0], 3)
    # the derivative of order > n is the zero polynomial, not an error (documented)
    assert bernstein.derivative([1.0, 2.0, 3.0], 3).tolist() == [0.0]


@pytest.mark.parametrize(
    "func",
    [
        lambda: operator.coefficients(np.exp, 0),
        lambda: operator.bernstein_polynomial(np.exp, 0, 0.5),
        lambda: operator.operator_matrix(0),
        lambda: operator.operator_matrix(0, exact=True),
        lambda: operator.iterate(np.exp, 0, 3),
        lambda: operator.kosmak_coefficients(np.exp, 0),
        lambda: operator.kelisky_rivlin_limit(np.exp, 0),
    ],
)
def test_operator_degree_zero(func):
    with pytest.raises(ValueError, match=r"n must be at least 1"):
        func()


def test_iterate_k_zero():
    with pytest.raises(ValueError, match=r"k must be at least 1: \(B\^n\)\^0 f is f itself"):
        operator.iterate(np.exp, 3, 0)


# ---------------------------------------------------------------------------------------------
# Functions f of the Bernstein operator
# ---------------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "func",
    [
        lambda f: operator.coefficients(f, 3),
        lambda f: operator.coefficients(f, 3, exact=True),
        lambda f: operator.bernstein_polynomial(f, 3, 0.5),
        lambda f: operator.iterate(f, 3, 2),
        lambda f: operator.kelisky_rivlin_limit(f, 3),
        lambda f: operator.kosmak_coefficients(f, 3),
    ],
)
@pytest.mark.parametrize("f", [3.0, [1, 2, 3], None, "sin"])
def test_f_must_be_callable(func, f):
    with pytest.raises(TypeError, match=r"f must be a function of one variable, got "):
        func(f)


@pytest.mark.parametrize("exact", [False, True])
def test_f_with_non_finite_values(exact):
    with pytest.raises(ValueError, match=r"f\(i/n\) must be finite"):
        operator.coefficients(lambda x: 1 / x if x else NAN, 4, exact=exact)
    with pytest.raises(ValueError, match=r"f\(i/n\) must be finite"):
        operator.coefficients(lambda x: INF if x == 1 else 0.0, 4, exact=exact)  # not vectorized


def test_f_with_non_real_values():
    with pytest.raises(TypeError, match=r"f\(i/n\) must contain real numbers"):
        operator.coefficients(lambda x: np.exp(1j * x), 4)
    with pytest.raises(TypeError, match=r"f\(i/n\) must contain real numbers, got complex"):
        operator.coefficients(lambda x: 1j * x, 4, exact=True)


def test_f_with_several_values_per_point():
    with pytest.raises(ValueError, match=r"f must return one real number for each x; got values of shape \(5, 2\)"):
        operator.coefficients(lambda x: [x, x] if np.ndim(x) == 0 else np.stack([x, x], axis=-1), 4)
    with pytest.raises(TypeError, match=r"f\(i/n\) must contain real numbers, got ndarray"):
        operator.coefficients(lambda x: np.array([x, x]), 4, exact=True)


def test_f_not_vectorized_is_applied_point_by_point():
    # math functions and Python branches fail on arrays; they must work point by point
    assert operator.coefficients(math.sqrt, 4).tolist() == [math.sqrt(i / 4) for i in range(5)]
    assert operator.coefficients(lambda x: x if x < 0.5 else 1 - x, 4).tolist() == [0, 0.25, 0.5, 0.25, 0]
    assert operator.coefficients(lambda x: max(x, 0.3), 2).tolist() == [0.3, 0.5, 1.0]


def test_f_raising_for_every_input_is_not_swallowed():
    def broken(x):
        raise ZeroDivisionError("broken f")

    with pytest.raises(ZeroDivisionError, match="broken f"):
        operator.coefficients(broken, 3)

    def bad_domain(x):
        return math.log(x - 2)  # math domain error for every x in [0, 1]

    with pytest.raises(ValueError, match="math domain error"):
        operator.coefficients(bad_domain, 3)


# ---------------------------------------------------------------------------------------------
# Positivity
# ---------------------------------------------------------------------------------------------


@pytest.mark.parametrize("coefficients", [[1.0, 2.0], [1.0, 2.0, 3.0, 4.0], [[1.0], [2.0], [3.0]], np.ones((3, 2))])
@pytest.mark.parametrize("strict", [True, False])
def test_quadratic_test_wants_three_numbers(coefficients, strict):
    shape = re.escape(str(np.shape(coefficients)))
    with pytest.raises(ValueError, match=rf"coefficients must be three numbers \(a0, a1, a2\); got shape {shape}"):
        positivity.quadratic_is_positive(coefficients, strict=strict)


def test_quadratic_test_bad_values():
    with pytest.raises(ValueError, match=r"coefficients must be finite"):
        positivity.quadratic_is_positive([1.0, NAN, 1.0])
    with pytest.raises(ValueError, match=r"coefficients must hold at least one coefficient"):
        positivity.quadratic_is_positive([])
    with pytest.raises(TypeError, match=r"coefficients must contain real numbers"):
        positivity.quadratic_is_positive([1.0, "a", 1.0])


def test_certify_positive_wants_a_scalar_polynomial():
    with pytest.raises(ValueError, match=r"coefficients must be a scalar polynomial, shape \(n\+1,\); got \(3, 2\)"):
        positivity.certify_positive(np.ones((3, 2)))



# ---------------------------------------------------------------------------------------------
# Flags and Hermite data: bool is refused as a number, and only bool is a flag
# ---------------------------------------------------------------------------------------------


@pytest.mark.parametrize("name", ["p0", "p1", "d0", "d1"])
def test_cubic_hermite_refuses_booleans_by_name(name):
    data = {"p0": 0.0, "p1": 1.0, "d0": 0.0, "d1": 0.0, name: True}
    with pytest.raises(TypeError, match=rf"^{name} must be a real number or a point, got a boolean True"):
        bernstein.cubic_hermite(**data)


@pytest.mark.parametrize(
    "func",
    [
        lambda v: operator.coefficients(np.exp, 3, exact=v),
        lambda v: operator.operator_matrix(3, exact=v),
        lambda v: operator.iterate(np.exp, 3, 2, exact=v),
        lambda v: operator.kelisky_rivlin_limit(np.exp, 3, exact=v),
        lambda v: operator.kosmak_coefficients(np.exp, 3, exact=v),
    ],
)
@pytest.mark.parametrize("value", ["yes", 1, 0, None])
def test_exact_must_be_a_flag(func, value):
    with pytest.raises(TypeError, match=r"^exact must be True or False, got "):
        func(value)


@pytest.mark.parametrize("value", ["yes", 1, None])
def test_strict_must_be_a_flag(value):
    with pytest.raises(TypeError, match=r"^strict must be True or False, got "):
        positivity.quadratic_is_positive([1.0, 0.0, 1.0], strict=value)


def test_certify_positive_caps_its_work():
    with pytest.raises(ValueError, match=r"^max_elevations = 100000 asks for about .* operations at degree 2, above the limit"):
        positivity.certify_positive([1.0, -0.5, 1.0], 100_000)


def test_basis_degree_must_be_below_2_to_the_53():
    with pytest.raises(ValueError, match=r"^n must be below 2\^53 = 9007199254740992 .* got 9007199254740992"):
        bernstein.basis(2**53, 0, 0.5)


# -- the shared layer itself (cagd._validate) ----------------------------------------------

def test_power_of_two_scale_never_overflows_and_is_exact():
    from cagd import _validate

    for biggest in (1.7976931348623157e308, 4e307, 3.0, 1.0, 5e-324, 1e-310):
        s = _validate.power_of_two_scale(np.array([biggest, -biggest / 3]))
        assert math.isfinite(s) and math.frexp(s)[0] == 0.5  # a power of two
        assert 1 <= biggest / s < 2
    assert _validate.power_of_two_scale(np.zeros(3)) == 1.0


def test_scaled_verdicts_hold_at_the_top_of_the_float_range():
    from cagd import planar

    arch = np.array([[0.0, 0.0], [0.2, 1.0], [0.8, 1.0], [1.0, 0.0]])
    assert planar.polygon_is_convex(arch * 4e307) == planar.polygon_is_convex(arch) is True


def test_exact_numbers_beyond_the_float_range_are_named():
    from fractions import Fraction

    from cagd import _validate, bernstein

    with pytest.raises(ValueError, match=r"^t must be within the float range"):
        _validate.parameters([Fraction(10**400)], "t")
    with pytest.raises(ValueError, match=r"^weights must be within the float range"):
        _validate.positive_weights([Fraction(10**400), 1])
    with pytest.raises(ValueError, match=r"^t must be within the float range"):
        bernstein.evaluate([1.0, 2.0], Fraction(10**400))


@pytest.mark.parametrize("value", [[True, 1.0], [[1.0, 2.0], [False, 3.0]], (1, True)])
def test_booleans_mixed_into_lists_are_refused(value):
    from cagd import _validate

    with pytest.raises(TypeError, match=r"^x must contain real numbers, got booleans"):
        _validate.finite_array(value, "x")


def test_weights_are_positive_says_no_to_booleans_and_never_raises():
    from cagd import _validate

    assert _validate.weights_are_positive([1.0, 2.0]) is True
    for junk in ([True, True], np.array([True, True]), [1.0, True], None, {"w": 1}, [[1, 2], [3]], "12", [1, np.nan]):
        assert _validate.weights_are_positive(junk) is False


def test_work_caps_name_the_argument():
    from cagd import _validate

    _validate.work(_validate.FLOAT_WORK_LIMIT, "n", "operations", False)  # at the cap: allowed
    with pytest.raises(ValueError, match=r"^n asks for about .* above the limit .* floating-point"):
        _validate.work(_validate.FLOAT_WORK_LIMIT + 1, "n", "operations", False)
    with pytest.raises(ValueError, match=r"exact \(Fraction\)"):
        _validate.work(_validate.EXACT_WORK_LIMIT + 1, "n", "operations", True)


def test_flag_and_positive_number():
    from cagd import _validate

    assert _validate.flag(np.bool_(True), "exact") is True
    for bad in (1, "yes", None):
        with pytest.raises(TypeError, match=r"^exact must be True or False"):
            _validate.flag(bad, "exact")
    assert _validate.positive_number(2, "lam") == 2.0
    with pytest.raises(ValueError, match=r"^lam must be > 0 \(a length\), got 0"):
        _validate.positive_number(0, "lam", what=" (a length)")
