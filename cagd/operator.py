"""The Bernstein operator B^n and the quantities Chang's Chapter 2 studies (C2.6–C2.T2.7).

``B^n(f; x) = sum_i f(i/n) B_i^n(x)``: the Bernstein coefficients of ``B^n f`` are simply
the samples ``f(i/n)``. Everything here reduces to that remark and to :mod:`cagd.bernstein`.

>>> from cagd import operator
>>> operator.coefficients(lambda x: x**2, 2).tolist()
[0.0, 0.25, 1.0]
"""

from __future__ import annotations

import math
from fractions import Fraction

import numpy as np

from . import _validate, bernstein, curves

__all__ = [
    "coefficients",
    "bernstein_polynomial",
    "operator_matrix",
    "iterate",
    "kelisky_rivlin_limit",
    "kosmak_coefficients",
]


def _samples(f, n: int, *, exact: bool = False) -> np.ndarray:
    if not callable(f):
        raise TypeError(f"f must be a function of one variable, got {type(f).__name__}")
    _validate.result_size(n + 1, "n", what="samples f(i/n)")
    if exact:
        nodes = [Fraction(i, n) if n else Fraction(0) for i in range(n + 1)]
        values = np.empty(len(nodes), dtype=object)
        for k, x in enumerate(nodes):  # one object per node, whatever f returns
            values[k] = f(x)
        return _validate.finite_array(values, "f(i/n)", allow_object=True)
    nodes = np.arange(n + 1) / n if n else np.zeros(1)  # i/n correctly rounded (linspace is not)
    try:
        values = np.asarray(f(nodes))
    except (TypeError, ValueError):  # f is not vectorized (math.sin, an `if` on x, ...)
        values = None
    if values is None or values.shape != nodes.shape:  # apply f point by point
        values = [f(x) for x in nodes]
    values = _validate.finite_array(values, "f(i/n)")
    if values.shape != nodes.shape:
        raise ValueError(
            f"f must return one real number for each x; got values of shape {values.shape} "
            f"at the {nodes.size} nodes i/n"
        )
    return values


def coefficients(f, n: int, *, exact: bool = False) -> np.ndarray:
    """Bernstein coefficients ``(f(0), f(1/n), ..., f(1))`` of ``B^n f`` (Chang formula (10)).

    With ``exact=True``, ``f`` is called on Fractions and its results are kept as they are.
    """
    n = _validate.nonnegative_int(n, "n")
    if n == 0:
        raise ValueError("n must be at least 1 for the Bernstein polynomial B^n f; got 0")
    return _samples(f, n, exact=_validate.flag(exact, "exact"))


def bernstein_polynomial(f, n: int, x) -> np.ndarray:
    """Values ``B^n(f; x)`` of the n-th Bernstein polynomial of ``f`` at ``x``."""
    x = _validate.parameters(x, "x")
    return bernstein.evaluate(coefficients(f, n), x)


def operator_matrix(n: int, *, exact: bool = False) -> np.ndarray:
    """The matrix of B^n restricted to polynomials of degree <= n, in Bernstein coefficients.

    ``M[i, j] = B_j^n(i/n)``: if ``a`` are the coefficients of p, then ``M @ a`` are those of
    ``B^n p`` (its samples at i/n). Rows sum to 1 (partition of unity). At most 5e7 entries
    in floats (1e7 above n = 1000, so n <= 3161); exactly, ``M[i, j] = C(n, j) i^j (n - i)^(n - j) / n^n`` for
    n <= 300 (a few seconds: every entry is a Fraction of about n log2(n) bits).
    """
    n = _validate.nonnegative_int(n, "n")
    if n == 0:
        raise ValueError("n must be at least 1 for the Bernstein operator; got 0")
    if not _validate.flag(exact, "exact"):
        _validate.result_size((n + 1) ** 2, "n", limit=bernstein._basis_limit(n), what="matrix entries")
        return bernstein.basis_matrix(n, np.arange(n + 1) / n)
    if n > _EXACT_MATRIX_MAX_DEGREE:
        raise ValueError(
            f"n must be at most {_EXACT_MATRIX_MAX_DEGREE} for the exact operator matrix (its "
            f"(n+1)^2 Fractions have about n log2(n) bits each); got {n}"
        )
    return bernstein._fractions(_exact_numerators(n), n**n)


def _exact_numerators(n: int) -> np.ndarray:
    """The integers ``n^n M[i, j] = C(n, j) i^j (n - i)^(n - j)``."""
    binomials = np.array(bernstein._binomials(n), dtype=object)
    numerators = np.empty((n + 1, n + 1), dtype=object)
    for i in range(n + 1):
        powers_i = np.multiply.accumulate(np.array([1] + [i] * n, dtype=object))  # i^j
        powers_rest = np.multiply.accumulate(np.array([1] + [n - i] * n, dtype=object))  # (n-i)^j
        numerators[i] = binomials * powers_i * powers_rest[::-1]
    return numerators


_EXACT_MATRIX_MAX_DEGREE = 300


def iterate(f, n: int, k: int, *, exact: bool = False) -> np.ndarray:
    """Bernstein coefficients of the k-th iterate ``(B^n)^k f``, k >= 1 (Kelisky–Rivlin, C2.T2.7).

    In floats a large k costs O(n^3 log k) (the matrix power by repeated squaring), so any k
    works. Exactly, the k - 1 products are done in integers (``n^n M`` times the numerators);
    their size grows by about n log2(n) bits a step, so the work
    ``(k - 1)^2 (n + 1)^2 n log2(n + 1)`` is capped at 1e11 (a few seconds, e.g. k = 5000 at n = 10).
    """
    k = _validate.nonnegative_int(k, "k")
    if k == 0:
        raise ValueError("k must be at least 1: (B^n)^0 f is f itself, not a polynomial")
    a = coefficients(f, n, exact=exact)
    if not exact:
        m = operator_matrix(n)
        if k - 1 > 4 * n:  # fewer operations by repeated squaring
            return np.linalg.matrix_power(m, k - 1) @ a
        for _ in range(k - 1):
            a = m @ a
        return a
    work = (k - 1) ** 2 * (n + 1) ** 2 * n * math.log2(n + 1)
    if work > _EXACT_ITERATE_WORK_LIMIT:
        raise ValueError(
            f"k = {k} asks for about {work:.3g} bit operations at n = {n} in exact arithmetic, above "
            f"the limit of {_EXACT_ITERATE_WORK_LIMIT:.3g} (a few seconds); ask for fewer iterations"
        )
    numerators, q = bernstein._numerators(a)
    matrix = _exact_numerators(n)
    for _ in range(k - 1):
        numerators = matrix.dot(numerators)
    return bernstein._fractions(numerators, q * (n**n) ** (k - 1))


_EXACT_ITERATE_WORK_LIMIT = 10**11


def kelisky_rivlin_limit(f, n: int, *, exact: bool = False) -> np.ndarray:
    """Bernstein coefficients (degree n) of the limit line ``f(0) + (f(1) - f(0)) x``.

    The line's coefficients are its samples ``((n - i) f(0) + i f(1)) / n`` (it is its own
    Bernstein polynomial).
    """
    a = coefficients(f, n, exact=exact)
    n = a.shape[0] - 1
    i = np.arange(n + 1)
    if exact:
        return np.array([((n - j) * a[0] + j * a[-1]) / Fraction(n) for j in range(n + 1)], dtype=object)
    scale = _validate.power_of_two_scale(a[[0, -1]])  # (n - i) f(0) must not overflow
    return ((n - i) * (a[0] / scale) + i * (a[-1] / scale)) / n * scale


def kosmak_coefficients(f, n: int, *, exact: bool = False) -> np.ndarray:
    """Bernstein coefficients (degree n + 1) of ``2 n^2 (B^n f - B^(n+1) f)`` (Kosmak, C2.T2.6).

    As n grows this tends to ``x (1 - x) f''(x)``; it is >= 0 for a convex f (C2.T2.5).
    """
    n = _validate.nonnegative_int(n, "n")
    elevated = bernstein.elevate(coefficients(f, n, exact=exact))
    return 2 * n * n * (elevated - coefficients(f, n + 1, exact=exact))
