"""Polynomials in Bernstein form on [0, 1] (Chang, Chapter 2; Štampar, Section 2.1).

A polynomial of degree at most n is stored as its Bernstein coefficients
``a = (a_0, ..., a_n)``, so that ``p(t) = sum_i a_i B_i^n(t)`` with
``B_i^n(t) = C(n, i) t^i (1 - t)^(n - i)``. The same functions accept control points of a
curve in R^d, an array of shape ``(n + 1, d)``: every operation acts on each coordinate.

Every function is defined for all real ``t`` (evaluation outside [0, 1] is extrapolation).
Coefficients given as Python ``Fraction`` objects (an object array) are kept exact by the
functions that only add and multiply: :func:`de_casteljau`, :func:`differences`,
:func:`derivative`, :func:`elevate`, :func:`to_power`, :func:`from_power`, :func:`multiply`
(the last four compute in integers over a common denominator and return Fractions; a float
inside an object array counts with its exact value).

Sizes: a result holds at most 5e7 numbers, and the O(n^2) algorithms are capped at a few
seconds of work (about degree 20000 for :func:`to_power` and :func:`from_power`, m = n = 4000
for :func:`multiply` in floats; about degree 1500, and m = n = 1000 for products, in exact
arithmetic). Above a cap, a ``ValueError``
names the argument and gives the limit.

>>> import numpy as np
>>> from cagd import bernstein
>>> a = [1.0, 0.0, 1.0]                  # p(t) = (1-t)^2 + t^2
>>> float(bernstein.evaluate(a, 0.5))
0.5
>>> bernstein.elevate(a).tolist()        # the same polynomial, degree 3
[1.0, 0.3333333333333333, 0.3333333333333333, 1.0]
"""

from __future__ import annotations

import functools
import math
import numbers
from fractions import Fraction

import numpy as np

from . import _validate

__all__ = [
    "basis",
    "basis_matrix",
    "evaluate",
    "de_casteljau",
    "differences",
    "derivative",
    "elevate",
    "to_power",
    "from_power",
    "multiply",
    "control_polygon",
    "cubic_hermite",
    "HERMITE_BASIS",
]


def _is_exact(a: np.ndarray) -> bool:
    return a.dtype == object


def _ratio(i, m, exact: bool):
    """i / m, as a Fraction (exact) or a float array."""
    if exact:
        return np.array([Fraction(int(k), m) for k in np.ravel(i)], dtype=object).reshape(
            np.shape(i)
        )
    return np.asarray(i, dtype=float) / m


#: Above this degree the binomials C(n, k) (and the partial sums of the VS scheme, up to 2^n)
#: come close to the largest float (C(1030, 515) > 1.8e308), so :func:`evaluate` and
#: :func:`basis` switch to algorithms that never form C(n, k) as a float.
_FLOAT_BINOMIAL_MAX_DEGREE = 1000

#: Above degree 1000 a basis value costs some 40 array operations (Loader's form): at most
#: this many of them in one call (a few seconds).
_LOG_BASIS_MAX_VALUES = 10**7

#: :func:`basis` needs n - i as an exact float: n < 2^53.
_MAX_BASIS_DEGREE = 2**53

#: The work caps of the O(n^2) algorithms (:func:`to_power`, :func:`from_power`,
#: :func:`multiply`, :func:`elevate`) are :func:`cagd._validate.work`'s; an exact operation on
#: integers of d > 500 digits counts as d / 500 of them (see :func:`_digits`; measured: 4e6
#: such operations take 0.2 to 3 s).


def _digits(size: int) -> float:
    """The weight of one exact operation on integers of about ``size`` digits (>= 1)."""
    return max(1.0, size / 500)


def _column(w: np.ndarray, a: np.ndarray) -> np.ndarray:
    """Reshape a weight vector so it multiplies the first axis of ``a``."""
    return w.reshape(w.shape + (1,) * (a.ndim - 1))


def _column_exponents(a: np.ndarray) -> np.ndarray:
    """Per column of ``a`` (n+1, D): e with max |a / 2^e| in [0.5, 1) (0 for a zero column)."""
    return np.frexp(np.max(np.abs(a), axis=0))[1]


@functools.lru_cache(maxsize=4)
def _binomials(n: int) -> tuple[int, ...]:
    """The exact row C(n, 0), ..., C(n, n), built once by the recurrence C(n, k+1) = C(n, k)(n-k)/(k+1)."""
    row = [1]
    for k in range(n):
        row.append(row[-1] * (n - k) // (k + 1))
    return tuple(row)


def _split(k: int) -> tuple[float, int]:
    """A positive integer as mantissa * 2^exponent, mantissa in [1, 2] correctly rounded: no overflow."""
    exponent = k.bit_length() - 1
    return k / (1 << exponent), exponent  # int / int is correctly rounded


def _split_binomials(n: int) -> tuple[np.ndarray, np.ndarray]:
    """C(n, k) = mantissa_k * 2^exponent_k for k = 0..n (see :func:`_split`)."""
    parts = [_split(c) for c in _binomials(n)]
    return np.array([p[0] for p in parts]), np.array([p[1] for p in parts], dtype=np.int64)


def _log_binomials(n: int) -> np.ndarray:
    """log C(n, k), k = 0..n, as running sums of log((n - j) / (j + 1)), symmetric by construction."""
    j = np.arange((n + 1) // 2)
    half = np.concatenate([[0.0], np.cumsum(np.log((n - j) / (j + 1.0)))])  # k = 0 .. ceil(n/2)
    return np.concatenate([half, half[: n + 1 - half.size][::-1]])


def _numerators(a: np.ndarray) -> tuple[np.ndarray, int]:
    """Exact numbers as Python-int numerators over one common denominator q > 0: ``a = N / q``.

    A float inside an object array converts exactly (``Fraction(0.1)`` is the float's value).
    """
    exact = [Fraction(v) if isinstance(v, numbers.Rational) else Fraction(float(v)) for v in a.flat]
    q = math.lcm(*(f.denominator for f in exact)) if exact else 1
    N = np.empty(a.shape, dtype=object)
    N.flat[:] = [f.numerator * (q // f.denominator) for f in exact]
    return N, q


def _fractions(N: np.ndarray, q) -> np.ndarray:
    """The object array of Fractions N / q (q an int, or an int array that broadcasts)."""
    N, q = np.broadcast_arrays(N, np.asarray(q, dtype=object))
    out = np.empty(N.shape, dtype=object)
    out.flat[:] = [Fraction(int(x), int(d)) for x, d in zip(N.flat, q.flat)]
    return out


# ---------------------------------------------------------------------------------------------
# The basis
# ---------------------------------------------------------------------------------------------


def basis(n: int, i, t) -> np.ndarray:
    """Bernstein basis values ``B_i^n(t)``, broadcast over ``i`` and ``t``.

    ``B_i^n`` is zero for ``i < 0`` or ``i > n`` (so the recursion and the derivative formula
    hold at the ends). Valid for every real ``t`` (far outside [0, 1] a value beyond the float
    range is ``±inf``). Any degree ``n < 2^53`` works: above degree 1000, where C(n, i)
    overflows a float, the values come from Loader's saddle-point form, never from C(n, i)
    (at most 1e7 values a call there; 5e7 otherwise).

    >>> basis(3, [0, 1, 2, 3], 0.5).tolist()
    [0.125, 0.375, 0.375, 0.125]
    """
    n = _validate.nonnegative_int(n, "n")
    if n >= _MAX_BASIS_DEGREE:
        raise ValueError(f"n must be below 2^53 = {_MAX_BASIS_DEGREE} for floating-point basis values; got {n}")
    t = _validate.parameters(t, "t")
    i = np.asarray(i)
    if i.dtype.kind not in "iu":
        raise TypeError(f"i must be an integer index or array of indices, got dtype {i.dtype}")
    shape = np.broadcast_shapes(i.shape, t.shape)
    _validate.result_size(math.prod(shape), "i and t", limit=_basis_limit(n), what="basis values")
    i, t = np.broadcast_arrays(i.astype(np.int64), t)
    inside = (i >= 0) & (i <= n)
    safe_i = np.where(inside, i, 0)
    with np.errstate(over="ignore", invalid="ignore"):  # beyond the float range: inf, as it should
        if n > _FLOAT_BINOMIAL_MAX_DEGREE:
            values = _basis_by_logarithms(n, safe_i, t)
        else:
            binom = np.array(_binomials(n), dtype=float)[safe_i]
            values = binom * t**safe_i * (1.0 - t) ** (n - safe_i)
    return np.where(inside, values, 0.0)


# Loader (2000), "Fast and accurate computation of binomial probabilities": log(k!) =
# (k + 1/2) log k - k + log(2 pi)/2 + stirling_error(k); the error term from a table for
# small k and from its asymptotic series otherwise.
_HALF_LOG_2PI = 0.5 * math.log(2 * math.pi)
_STIRLING_TABLE = np.array(
    [0.0] + [math.lgamma(k + 1) - (k + 0.5) * math.log(k) + k - _HALF_LOG_2PI for k in range(1, 16)]
)


def _stirling_error(k: np.ndarray) -> np.ndarray:
    """log(k!) - (k + 1/2) log k + k - log(2 pi)/2 for integers k >= 1 (floats)."""
    small = k < 16
    k2 = np.where(small, 16.0, k) ** 2
    series = (1 / 12 - (1 / 360 - (1 / 1260 - (1 / 1680 - 1 / (1188 * k2)) / k2) / k2) / k2) / np.where(small, 16.0, k)
    return np.where(small, _STIRLING_TABLE[np.where(small, k, 0).astype(np.int64)], series)


def _deviance(x: np.ndarray, mean: np.ndarray) -> np.ndarray:
    """``x log(x / mean) + mean - x`` for x > 0, mean >= 0, accurate also when x is close to mean."""
    d, s = x - mean, x + mean
    with np.errstate(divide="ignore", invalid="ignore"):
        out = x * np.log(x / mean) + mean - x
    near = np.flatnonzero(np.abs(d) < 0.1 * s)  # the series in v = d / s, |v| < 1/10
    if near.size:
        dn, xn = d.flat[near], x.flat[near]
        v = dn / s.flat[near]
        v2, series, term = v * v, dn * v, 2 * xn * v
        for j in range(1, 10):  # v^2 < 1/100: nine terms are below a rounding error
            term = term * v2
            series = series + term / (2 * j + 1)
        out.flat[near] = series
    return out


def _basis_by_logarithms(n: int, i: np.ndarray, t: np.ndarray) -> np.ndarray:
    """``B_i^n(t)`` for 0 <= i <= n without C(n, i): sign times exp(log |B_i^n(t)|).

    ``log |B| = e(n) - e(i) - e(n-i) - D(i, n|t|) - D(n-i, n|1-t|) + n(|t| + |1-t| - 1)
    + log(n / (2 pi i (n-i))) / 2`` with e the Stirling error and D the deviance: no large
    terms cancel, so the value is accurate near its peak as well as in the tails.
    """
    nf = float(n)
    i, t = np.broadcast_arrays(i, t)
    k = i.astype(float).ravel()
    rest = nf - k
    tt = t.ravel()
    at, a1 = np.abs(tt), np.abs(1.0 - tt)
    log_b = np.empty(k.shape)
    with np.errstate(divide="ignore", invalid="ignore"):
        ends = (k == 0) | (k == nf)
        te = tt[ends]  # (1-t)^n with log1p: n up to 2^53 multiplies the rounding of 1 - t
        log_rest = np.where(te < 1, np.log1p(-np.minimum(te, 1.0)), np.log(np.abs(te - 1.0)))
        log_b[ends] = np.where(k[ends] == 0, nf * log_rest, nf * np.log(at[ends]))  # (1-t)^n, t^n
        mid = np.flatnonzero(~ends)
        km, rm, am, bm = k[mid], rest[mid], at[mid], a1[mid]
        log_b[mid] = (
            _stirling_error(np.array(nf)) - _stirling_error(km) - _stirling_error(rm)
            - _deviance(km, nf * am) - _deviance(rm, nf * bm)
            + nf * (am + bm - 1.0)
            + 0.5 * np.log(nf / (2 * math.pi * km * rm))
        )
        log_b[mid[(am == 0) | (bm == 0)]] = -np.inf
    odd_rest = (n % 2 + i.ravel() % 2) % 2 == 1
    negative = ((tt < 0) & (i.ravel() % 2 == 1)) ^ ((tt > 1) & odd_rest)
    return np.where(negative, -1.0, 1.0).reshape(i.shape) * np.exp(log_b).reshape(i.shape)


def _basis_limit(n: int) -> int:
    """The most basis values one call may compute at degree n."""
    return _LOG_BASIS_MAX_VALUES if n > _FLOAT_BINOMIAL_MAX_DEGREE else 50_000_000


def basis_matrix(n: int, t) -> np.ndarray:
    """The matrix ``M[k, i] = B_i^n(t_k)`` of shape ``(len(t), n + 1)``.

    ``basis_matrix(n, t) @ a`` evaluates the polynomial (or curve) with coefficients ``a`` at
    every ``t_k``: evaluation is linear in the coefficients, which is what lets a static page
    redraw a curve while its control points are dragged. At most 5e7 entries (1e7 above
    degree 1000).
    """
    n = _validate.nonnegative_int(n, "n")
    t = np.atleast_1d(_validate.parameters(t, "t"))
    if t.ndim != 1:
        raise ValueError(f"t must be a 1-D array of parameters, got shape {t.shape}")
    _validate.result_size(t.size * (n + 1), "n and t", limit=_basis_limit(n), what="matrix entries")
    return basis(n, np.arange(n + 1)[None, :], t[:, None])


# ---------------------------------------------------------------------------------------------
# Evaluation
# ---------------------------------------------------------------------------------------------


def evaluate(coefficients, t) -> np.ndarray:
    """Value of the polynomial or curve at ``t`` by the O(n) VS scheme (Horner in Bernstein form).

    ``p(t) = sum_k C(n,k) t^k (1-t)^(n-k) a_k`` is accumulated as a Horner scheme in ``1 - t``
    with running binomials and powers of ``t`` (Schumaker and Volk), the same scheme as the
    Fortran core of the ``bezier`` package. It divides by nothing, so it is safe at ``t = 0``,
    ``t = 1`` and outside [0, 1]. Costs O(n) array operations of the size of ``t``; above
    degree 1000, where the binomials overflow a float, it sums ``a_k B_k^n(t)`` with the basis
    values of :func:`basis`, O(n) per parameter (at most 1e7 basis values a call).

    Far outside [0, 1] (t < -1 or t > 2) the Bernstein terms are huge and cancel, so there the
    power form in ``t`` (or, for t > 2, in ``1 - t``) is evaluated by Horner's scheme in its
    inverse: ``bernstein.evaluate([1, 1, 1], 1e8)`` is exactly 1. A value beyond the float range
    is ``±inf``; a ``ValueError`` names ``t`` where the value cannot be computed at all.

    Returns an array of shape ``shape(t)`` for coefficients ``(n+1,)`` and
    ``shape(t) + (d,)`` for control points ``(n+1, d)``.
    """
    a = _validate.coefficients(coefficients, exact=True).astype(float)
    t = _validate.parameters(t, "t")
    _validate.result_size(t.size * math.prod(a.shape[1:]), "t", what="values")
    if a.shape[0] - 1 > _FLOAT_BINOMIAL_MAX_DEGREE:
        _validate.result_size(t.size * a.shape[0], "t", limit=_LOG_BASIS_MAX_VALUES, what="basis values (degree > 1000)")
    values = _combine(*_evaluate_parts(a, t))
    if np.any(np.isnan(values)):
        where = np.broadcast_to(t[..., None] if a.ndim == 2 else t, values.shape)[np.isnan(values)]
        raise ValueError(
            f"t = {float(where[0])!r} is too far outside [0, 1] for this polynomial of degree "
            f"{a.shape[0] - 1}: its Bernstein terms overflow the float range and cancel"
        )
    return values


def _evaluate_parts(a: np.ndarray, t: np.ndarray):
    """``(v, x, m, e)`` with ``p(t) = v * x^m * 2^e`` (see :func:`_combine`), without overflow.

    ``a`` holds float coefficients ``(n+1,)`` or ``(n+1, d)``; every part has the shape of
    the result, ``shape(t) + shape(a)[1:]``. Splitting off ``x^m 2^e`` lets a quotient of two
    such values (a rational curve) be formed where the values themselves would overflow.
    """
    n = a.shape[0] - 1
    rows = a.reshape(n + 1, -1)
    flat_t = t.reshape(-1)
    size = (flat_t.size, rows.shape[1])
    v, x = np.empty(size), np.ones((flat_t.size, 1))
    m, e = np.zeros(size, dtype=np.int64), np.zeros(size, dtype=np.int64)
    if n == 0:
        v[:] = rows[0]
    elif n > _FLOAT_BINOMIAL_MAX_DEGREE:
        step = max(1, 2**22 // (n + 1))  # blocks of parameters: a few million basis values at a time
        for start in range(0, flat_t.size, step):
            block = flat_t[start : start + step]
            with np.errstate(over="ignore", invalid="ignore"):
                v[start : start + block.size] = basis(n, np.arange(n + 1), block[:, None]) @ rows
    else:
        far = (flat_t < -1.0) | (flat_t > 2.0)
        if np.any(far) and not _far_parts(rows, flat_t, far, v, x, m, e):
            far[:] = False  # the power form overflows: the VS scheme everywhere
        near = np.flatnonzero(~far)
        # C(n, k) t^k a_k and the partial sums are at most 2^n max|a_k| for t in [0, 1]: if that
        # could overflow, scale the coordinate down by a power of 2 (exact) to max|a_k| <= 2^(1020-n)
        shift = np.maximum(_column_exponents(rows) - (1020 - n), 0)
        scaled = np.ldexp(rows, -shift)[:, :, None]  # (n+1, d, 1)
        e[near] = shift
        for start in range(0, near.size, _EVALUATE_BLOCK):
            index = near[start : start + _EVALUATE_BLOCK]
            with np.errstate(over="ignore", invalid="ignore"):
                v[index] = _vs_block(scaled, flat_t[index]).T
    shape = t.shape + a.shape[1:]
    return v.reshape(shape), x.reshape(t.shape + (1,) * (a.ndim - 1)), m.reshape(shape), e.reshape(shape)


def _combine(v, x, m, e) -> np.ndarray:
    """``v * x^m * 2^e`` (0 where v = 0), with x^m split as mantissa^m * 2^(m * exponent)."""
    return _quotient((v, x, m, e), None)


def _quotient(num, den) -> np.ndarray:
    """``num / den`` for values given in parts ``(v, x, m, e)`` (``v x^m 2^e``, m <= 1000), or
    ``num`` itself for ``den = None``: the powers x^m never form, so nothing overflows early."""
    v, x, m, e = num
    mantissa, exponent = np.frexp(x)
    with np.errstate(over="ignore", under="ignore", invalid="ignore", divide="ignore"):
        scaled, shift = v * mantissa**m, e + m * exponent
        if den is not None:
            v2, x2, m2, e2 = den
            mantissa2, exponent2 = np.frexp(x2)
            scaled, shift = scaled / (v2 * mantissa2**m2), shift - e2 - m2 * exponent2
        return np.where(v == 0, 0.0, np.ldexp(scaled, shift))


def _far_parts(rows, t, far, v, x, m, e) -> bool:
    """Fill the parts at the parameters ``far`` (t < -1 or t > 2) from the power form.

    For t < -1, ``p(t) = sum c_i t^i = t^m sum_(i<=m) c_i (1/t)^(m-i)`` (m the degree of the
    coordinate), Horner in 1/t, no overflow and no cancellation of huge terms; for t > 2 the
    same in ``1 - t`` with the coefficients reversed (p(t) = q(1 - t)). Returns False, filling
    nothing, if the power coefficients overflow (degree in the hundreds).
    """
    sides = []
    for side, variable, coefficients in ((t < -1.0, t, rows), (t > 2.0, 1.0 - t, rows[::-1])):
        index = np.flatnonzero(side & far)
        if index.size == 0:
            continue
        products, binomial_exponent, column_exponent = _power_parts(coefficients)
        with np.errstate(over="ignore", invalid="ignore"):
            c = np.ldexp(products, binomial_exponent[:, None])  # power coefficients / 2^column_exponent
        if not np.all(np.isfinite(c)):
            return False
        sides.append((index, variable[index], c, column_exponent))
    for index, variable, c, column_exponent in sides:
        nonzero = c != 0
        degree = np.where(nonzero.any(axis=0), c.shape[0] - 1 - np.argmax(nonzero[::-1], axis=0), 0)
        top = degree[None, :] - np.arange(c.shape[0])[:, None]  # Horner coefficient of u^k: c_(degree - k)
        aligned = np.where(top >= 0, np.take_along_axis(c, np.maximum(top, 0), axis=0), 0.0)
        u = 1.0 / variable[:, None]
        r = np.zeros((index.size, c.shape[1]))
        for row in aligned[::-1]:
            r = r * u + row
        v[index], x[index, 0], m[index], e[index] = r, variable, degree, column_exponent
    return True


_EVALUATE_BLOCK = 16384


def _vs_block(rows: np.ndarray, t: np.ndarray) -> np.ndarray:
    """The VS scheme for coefficient rows ``(n+1, d, 1)`` at parameters ``t``; returns ``(d, len(t))``."""
    n = rows.shape[0] - 1
    s = 1.0 - t
    result = s * rows[0]
    binom = 1.0
    t_power = np.ones_like(t)
    weight = np.empty_like(t)
    term = np.empty_like(result)
    for k in range(1, n):
        t_power *= t
        binom = binom * (n - k + 1) / k
        np.multiply(t_power, binom, out=weight)
        np.multiply(weight, rows[k], out=term)
        result += term
        result *= s
    np.multiply(t_power, t, out=weight)
    np.multiply(weight, rows[n], out=term)
    result += term
    return result


def de_casteljau(coefficients, t) -> list[np.ndarray]:
    """Every level of de Casteljau's algorithm at ``t`` (Chang C3.T3.1; Štampar S2.4).

    Level 0 is the coefficients themselves; level r holds ``n + 1 - r`` points
    ``b_i^(r) = (1 - t) b_i^(r-1) + t b_(i+1)^(r-1)``; the last level is ``[p(t)]``.
    Level r >= 1 has shape ``(n + 1 - r,) + shape(t) + shape of one coefficient``; level 0,
    the coefficients unchanged (a copy), has a length-1 axis in place of each axis of ``t``
    (it broadcasts against them). With Fraction coefficients and a Fraction ``t`` every level
    is exact. Costs O(n^2); use :func:`evaluate` for values only. A ``ValueError`` names ``t``
    if a level overflows into NaN (t far outside [0, 1]).

    >>> [level.shape for level in de_casteljau([[0.0, 0.0], [1.0, 2.0], [2.0, 0.0]], [0.25, 0.5, 0.75])]
    [(3, 1, 2), (2, 3, 2), (1, 3, 2)]
    """
    a = _validate.coefficients(coefficients, exact=True)
    if isinstance(t, Fraction):
        if not _is_exact(a):
            a = a.astype(object)
    else:
        t = _validate.parameters(t, "t")
        a = a.astype(float)
        _validate.result_size(a.size * t.size * a.shape[0] // 2, "t", what="numbers in the levels")
        # put the parameter axes between the index axis and the coordinate axis
        a = a.reshape((a.shape[0],) + (1,) * t.ndim + a.shape[1:])
        t = t.reshape(t.shape + (1,) * (a.ndim - 1 - t.ndim))
    levels = [a]
    with np.errstate(over="ignore", invalid="ignore"):
        for _ in range(a.shape[0] - 1):
            a = (1 - t) * a[:-1] + t * a[1:]
            levels.append(a)
    if not _is_exact(a) and np.any(np.isnan(a)):
        raise ValueError(
            "t is too far outside [0, 1] for de Casteljau's algorithm on these coefficients: "
            "its levels overflow the float range (NaN from inf - inf)"
        )
    return levels


def differences(coefficients, order: int = 1) -> np.ndarray:
    """Forward differences ``Δ^k a_i`` for ``i = 0, ..., n - k`` (Chang C2.3, Štampar S2.8)."""
    a = _validate.coefficients(coefficients, exact=True)
    order = _validate.nonnegative_int(order, "order")
    if order > a.shape[0] - 1:
        raise ValueError(
            f"order must be at most the degree n = {a.shape[0] - 1} for differences; got {order}"
        )
    return np.diff(a, n=order, axis=0) if order else a.copy()


def derivative(coefficients, order: int = 1) -> np.ndarray:
    """Bernstein coefficients of the ``order``-th derivative, of degree ``n - order``.

    ``p^(k) = n!/(n-k)! sum_i Δ^k a_i B_i^(n-k)`` (Chang formulas (4), (5); Štampar S2.8).
    A derivative of order greater than n is the zero polynomial, returned with one coefficient.
    In floats a derivative beyond the float range raises a ``ValueError`` (pass Fractions).
    """
    a = _validate.coefficients(coefficients, exact=True)
    order = _validate.nonnegative_int(order, "order")
    n = a.shape[0] - 1
    if order > n:
        return np.zeros((1,) + a.shape[1:], dtype=a.dtype)
    if _is_exact(a):
        return math.perm(n, order) * differences(a, order)  # n! / (n - k)!, an exact integer
    shift = _column_exponents(a.reshape(n + 1, -1)).reshape(a.shape[1:])  # no overflow in Δ^k
    with np.errstate(over="ignore", invalid="ignore"):
        scaled = differences(np.ldexp(a, -shift), order)
        mantissa, exponent = _split(math.perm(n, order))
        out = np.where(scaled == 0, 0.0, np.ldexp(scaled * mantissa, exponent + shift))
    if not np.all(np.isfinite(out)):
        raise ValueError(
            f"order: the derivative of order {order} of this polynomial of degree {n} overflows "
            "the float range (n!/(n-k)! times the differences); pass Fractions for exact values"
        )
    return out


def elevate(coefficients, times: int = 1) -> np.ndarray:
    """Degree elevation, ``times`` times (Chang formula (9); Štampar S2.7).

    One step from degree n to n + 1:
    ``a*_i = i/(n+1) a_(i-1) + (1 - i/(n+1)) a_i``, ``i = 0, ..., n + 1``.
    The polynomial is unchanged; only its control polygon gets closer to it (C2.T2.2).
    Exact coefficients are elevated in one go by the r-fold formula (:func:`multiply` by the
    constant 1 of degree r). Costs O(times (n + times)) in floats, O(n times) exactly; the
    result holds at most 5e7 numbers and the work is capped (a ``ValueError`` names ``times``):
    ``times (n + times) d <= 4e8`` in floats, ``(n + 2)(times + 1) d <= 4e6`` exactly (more
    work per product beyond degree 500, see :func:`_digits`).
    """
    a = _validate.coefficients(coefficients, exact=True)
    times = _validate.nonnegative_int(times, "times")
    width = math.prod(a.shape[1:])
    _validate.result_size((a.shape[0] + times) * width, "times", what="coefficients")
    if _is_exact(a):
        _validate.work((a.shape[0] + 1) * (times + 1) * _digits(a.shape[0] + times) * width, "times", "operations", True)
        return _multiply_exact(a, np.ones(times + 1, dtype=object))
    _validate.work(times * (a.shape[0] + times) * width, "times", "operations", False)
    for _ in range(times):
        m = a.shape[0]  # the new degree n + 1
        w = _column(_ratio(np.arange(m + 1), m, False), a)
        # (m - i)/m rather than 1 - i/m: correctly rounded, so elevation keeps symmetry exactly
        w_kept = _column(_ratio(m - np.arange(m + 1), m, False), a)
        zero = np.zeros((1,) + a.shape[1:])
        shifted_down = np.concatenate([zero, a])  # a_(i-1), with a_(-1) = 0
        kept = np.concatenate([a, zero])  # a_i, with a_(n+1) = 0
        a = w * shifted_down + w_kept * kept
    return a  # a new array (the checked input is a copy already)


# ---------------------------------------------------------------------------------------------
# Power basis and products
# ---------------------------------------------------------------------------------------------


def _difference_table(a: np.ndarray) -> np.ndarray:
    """``Δ^i a_0`` for i = 0..n (rows), by n sweeps of differences: O(n^2), exact for objects."""
    out = np.empty_like(a)
    current = a
    for i in range(a.shape[0]):
        out[i] = current[0]
        current = current[1:] - current[:-1]
    return out


def _power_parts(rows: np.ndarray):
    """Float power coefficients ``c_i = C(n, i) Δ^i a_0`` of ``rows`` (n+1, D), in parts.

    Returns ``(products, g, e)`` with ``c_ij = products_ij * 2^(g_i + e_j)``: each column is
    scaled by 2^-e_j to max |a| < 1 and C(n, i) is split as mantissa * 2^g_i, so nothing
    overflows before the final (exact) scaling by powers of two.
    """
    e = _column_exponents(rows)
    with np.errstate(over="ignore", invalid="ignore"):
        table = _difference_table(np.ldexp(rows, -e))
    mantissa, g = _split_binomials(rows.shape[0] - 1)
    with np.errstate(over="ignore", invalid="ignore"):
        return mantissa[:, None] * table, g, e


def to_power(coefficients) -> np.ndarray:
    """Power-basis coefficients ``c_i`` with ``p(t) = sum c_i t^i`` (Chang formula (21)).

    ``c_i = C(n, i) Δ^i a_0``, O(n^2). In floats, coefficients beyond the float range (degree
    in the hundreds: C(n, i) alone exceeds 1e308 above degree 1029) raise a ``ValueError``;
    Fractions are exact at any degree. Work is capped (about degree 20000 in floats, 1500
    exactly).
    """
    a = _validate.coefficients(coefficients, exact=True)
    n = a.shape[0] - 1
    width = math.prod(a.shape[1:])
    if _is_exact(a):
        _validate.work((n + 1) ** 2 * _digits(n + 1) * width // 2, "coefficients", "operations", True)
        N, q = _numerators(a)
        table = _difference_table(N)
        return _fractions(table * _column(np.array(_binomials(n), dtype=object), table), q)
    _validate.work((n + 1) ** 2 * width // 2, "coefficients", "differences", False)
    rows = a.reshape(n + 1, -1)
    products, g, e = _power_parts(rows)
    with np.errstate(over="ignore", invalid="ignore"):
        c = np.ldexp(products, g[:, None] + e[None, :])
    if not np.all(np.isfinite(c)):
        raise ValueError(
            f"coefficients: the power-basis coefficients of this polynomial of degree {n} "
            "overflow the float range (|c_i| > 1.8e308); pass Fractions for exact values"
        )
    return c.reshape(a.shape)


def from_power(power_coefficients) -> np.ndarray:
    """Bernstein coefficients of ``sum c_i t^i`` of degree n = len(c) - 1.

    ``a_j = sum_(i <= j) C(j, i) / C(n, i) c_i``, the inverse of :func:`to_power`, computed by
    Horner's scheme in Bernstein form: ``p = c_0 + t (c_1 + t (...))``, where multiplying by t
    maps ``b_i`` of degree m - 1 to ``i/m b_(i-1)`` of degree m. O(n^2); work is capped
    (about degree 20000 in floats, 1500 exactly).
    """
    c = _validate.coefficients(power_coefficients, "power_coefficients", exact=True)
    n = c.shape[0] - 1
    width = math.prod(c.shape[1:])
    exact = _is_exact(c)
    _validate.work((n + 1) ** 2 * (_digits(n + 1) if exact else 1) * width // 2, "power_coefficients", "operations", exact)
    rows = c.reshape(n + 1, -1)
    if exact:
        N, q = _numerators(rows)
        b, denominator = N[n : n + 1], 1  # b / (q * denominator) is the tail polynomial
        for k in range(n - 1, -1, -1):
            m = n - k
            head = N[k] * (m * denominator)
            b = np.concatenate([head[None, :], head + np.arange(1, m + 1, dtype=object)[:, None] * b])
            denominator *= m
        return _fractions(b, q * denominator).reshape(c.shape)
    e = _column_exponents(rows)  # partial sums are at most sum |c_i|: scale each column to max 1
    scaled = np.ldexp(rows, -e)
    b = scaled[n : n + 1]
    for k in range(n - 1, -1, -1):
        m = n - k
        b = np.concatenate([scaled[k : k + 1], scaled[k] + (np.arange(1, m + 1) / m)[:, None] * b])
    with np.errstate(over="ignore"):
        out = np.ldexp(b, e)
    if not np.all(np.isfinite(out)):
        raise ValueError("power_coefficients: the Bernstein coefficients overflow the float range")
    return out.reshape(c.shape)


def multiply(a, b) -> np.ndarray:
    """Bernstein coefficients (degree m + n) of the product of two polynomials (Štampar S2.1, Thm 2.6).

    ``(fg)_i = sum_j C(m, j) C(n, i - j) / C(m + n, i) a_j b_(i-j)``. Either factor may be
    a scalar polynomial ``(m+1,)``; curves ``(m+1, d)`` are multiplied coordinate-wise.
    Exact factors give exact products (integer convolution); float weights come from
    logarithms of the exact binomials, so no degree overflows. O(m n): the work is capped
    (about m = n = 4000 in floats, 1000 exactly); a product beyond the float range raises.
    """
    a = _validate.coefficients(a, "a", exact=True)
    b = _validate.coefficients(b, "b", exact=True)
    m, n = a.shape[0] - 1, b.shape[0] - 1
    exact = _is_exact(a) or _is_exact(b)
    if a.ndim == 2 and b.ndim == 2 and a.shape[1] != b.shape[1]:
        raise ValueError(f"a and b must have the same dimension d; got {a.shape[1]} and {b.shape[1]}")
    width = max(math.prod(a.shape[1:]), math.prod(b.shape[1:]))
    # a float product costs an exp and a few multiplications (20 operations), an exact one
    # acts on integers of about m + n digits
    _validate.work((m + 1) * (n + 1) * width * (_digits(m + n + 1) if exact else 20), "a and b", "operations", exact)
    if exact:
        return _multiply_exact(a.astype(object), b.astype(object))
    if m > n:
        a, b, m, n = b, a, n, m  # the inner sum runs over the shorter factor
    a2, b2 = a.reshape(m + 1, -1), b.reshape(n + 1, -1)
    ea, eb = _column_exponents(a2), _column_exponents(b2)
    a2, b2 = np.ldexp(a2, -ea), np.ldexp(b2, -eb)  # max 1 per column: no product overflows
    log_a, log_b, log_ab = _log_binomials(m), _log_binomials(n), _log_binomials(m + n)
    j = np.arange(m + 1)
    out = np.empty((m + n + 1, max(a2.shape[1], b2.shape[1])))
    step = max(1, 2**21 // ((m + 1) * out.shape[1]))
    for start in range(0, m + n + 1, step):
        i = np.arange(start, min(start + step, m + n + 1))[:, None]
        k = np.clip(i - j, 0, n)
        with np.errstate(over="ignore"):  # the entries outside 0 <= i - j <= n are discarded
            w = np.where((i - j >= 0) & (i - j <= n), np.exp(log_a[j] + log_b[k] - log_ab[i]), 0.0)
        out[i[:, 0]] = np.einsum("ij,ijd->id", w, a2[j][None] * b2[k])
    with np.errstate(over="ignore"):
        product = np.ldexp(out, ea + eb)
    if not np.all(np.isfinite(product)):
        raise ValueError("a and b: the coefficients of the product overflow the float range")
    return product if a.ndim == 2 or b.ndim == 2 else product[:, 0]


def _multiply_exact(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Exact product by an integer convolution: ``(C(m,j) A_j) * (C(n,k) B_k) / C(m+n, i)``."""
    m, n = a.shape[0] - 1, b.shape[0] - 1
    A, qa = _numerators(a)
    B, qb = _numerators(b)
    A = A * _column(np.array(_binomials(m), dtype=object), A)
    B = B * _column(np.array(_binomials(n), dtype=object), B)
    B = B.reshape(B.shape + (1,) * (A.ndim - B.ndim))  # a curve times a scalar polynomial
    out = np.zeros((m + n + 1,) + np.broadcast_shapes(A.shape[1:], B.shape[1:]), dtype=object)
    for j in range(m + 1):
        out[j : j + n + 1] = out[j : j + n + 1] + A[j] * B
    denominators = np.array(_binomials(m + n), dtype=object) * (qa * qb)
    return _fractions(out, _column(denominators, out))


def control_polygon(coefficients) -> np.ndarray:
    """Vertices ``(i/n, a_i)`` of the control polygon of a scalar polynomial (Chang C2.2).

    Returns an array of shape ``(n + 1, 2)``; for n = 0 the single vertex is ``(0, a_0)``.
    """
    a = _validate.coefficients(coefficients, exact=True)
    if a.ndim != 1:
        raise ValueError(
            "coefficients must be those of a scalar polynomial, shape (n+1,), for a control "
            f"polygon in the (t, y) plane; got shape {a.shape} (a curve is its own control polygon)"
        )
    n = a.shape[0] - 1
    x = np.arange(n + 1) / n if n else np.zeros(1)  # i/n correctly rounded (linspace is not)
    return np.column_stack([x, a.astype(float)])


def cubic_hermite(p0, p1, d0, d1) -> np.ndarray:
    """Bernstein coefficients of the cubic with p(0)=p0, p(1)=p1, p'(0)=d0, p'(1)=d1 (C2.4).

    The end tangents lie along the first and last edges of the control polygon, and
    ``p'(0) = 3 (a_1 - a_0)``, ``p'(1) = 3 (a_3 - a_2)``, so the polygon is
    ``(p0, p0 + d0/3, p1 - d1/3, p1)``. Fractions stay exact.
    """
    for name, value in (("p0", p0), ("p1", p1), ("d0", d0), ("d1", d1)):
        try:
            boolean = np.asarray(value).dtype.kind == "b"  # numpy would turn True into 1.0 silently
        except ValueError:  # ragged: refused by the check below, with its name
            boolean = False
        if boolean:
            raise TypeError(f"{name} must be a real number or a point, got a boolean {value!r}")
    values = _validate.coefficients([p0, p1, d0, d1], "Hermite data (p0, p1, d0, d1)", exact=True)
    p0, p1, d0, d1 = values
    third = Fraction(1, 3) if _is_exact(values) else 1.0 / 3.0
    return np.array([p0, p0 + third * d0, p1 - third * d1, p1], dtype=values.dtype)


#: The cubic Hermite basis F0, F1, G0, G1 of Chang (formula (7)) in Bernstein form, exact.
HERMITE_BASIS = {
    "F0": cubic_hermite(Fraction(1), Fraction(0), Fraction(0), Fraction(0)),
    "F1": cubic_hermite(Fraction(0), Fraction(1), Fraction(0), Fraction(0)),
    "G0": cubic_hermite(Fraction(0), Fraction(0), Fraction(1), Fraction(0)),
    "G1": cubic_hermite(Fraction(0), Fraction(0), Fraction(0), Fraction(1)),
}
