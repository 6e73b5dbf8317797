"""Positivity of polynomials in Bernstein form on [0, 1] (Chang C2.T2.1, C2.T2.3).

>>> from cagd import positivity
>>> positivity.quadratic_is_positive([1, -0.9, 1])
True
>>> positivity.certify_positive([1, -0.9, 1]).status
'positive'
>>> positivity.certify_positive([1, -1, 1]).status     # p = (1 - 2x)^2 vanishes at 1/2
'not strictly positive'
"""

from __future__ import annotations

from dataclasses import dataclass
from fractions import Fraction

import numpy as np

from . import _validate, bernstein, curves

__all__ = ["quadratic_is_positive", "certify_positive", "PositivityResult"]

#: Cap on ``max_elevations * (n + max_elevations) * (n + 1)``, the work of :func:`certify_positive`
#: (a few seconds: the default 1000 elevations up to degree 600).
_WORK_LIMIT = 10**9


def quadratic_is_positive(coefficients, *, strict: bool = True) -> bool:
    """Chang's Theorem 2.1 (C2.T2.1) for ``p = (a0, a1, a2)``.

    Strictly positive on [0, 1] iff ``a0 > 0, a2 > 0, a1 + sqrt(a0 a2) > 0``;
    nonnegative (``strict=False``) iff the same holds with ``>=``.
    The square root is avoided (``a1 + sqrt(a0 a2) > 0`` iff ``a1 >= 0`` or
    ``a1^2 < a0 a2``), so Fraction input is decided exactly.
    """
    a = _validate.coefficients(coefficients, exact=True)
    if a.shape != (3,):
        raise ValueError(f"coefficients must be three numbers (a0, a1, a2); got shape {a.shape}")
    strict = _validate.flag(strict, "strict")
    if a.dtype != object:  # scale to max |a_i| in [0.5, 1): a1^2 and a0 a2 must not overflow or underflow
        a = a / _validate.power_of_two_scale(a)
    a0, a1, a2 = a
    if strict:
        return bool(a0 > 0 and a2 > 0 and (a1 >= 0 or a1 * a1 < a0 * a2))
    return bool(a0 >= 0 and a2 >= 0 and (a1 >= 0 or a1 * a1 <= a0 * a2))


@dataclass(frozen=True)
class PositivityResult:
    """The answer of :func:`certify_positive`.

    ``status`` is one of
    ``'positive'`` (certificate: after ``elevations`` steps every coefficient is > 0),
    ``'not strictly positive'`` (a witness: ``p(witness) <= 0``), or
    ``'undecided'`` (no answer after ``elevations`` steps; the minimum coefficient is given).
    """

    status: str
    elevations: int
    coefficients: np.ndarray
    witness: object = None

    @property
    def min_coefficient(self):
        return min(self.coefficients)


def certify_positive(coefficients, max_elevations: int = 1000) -> PositivityResult:
    """Decide strict positivity on [0, 1] by repeated degree elevation (C2.T2.3).

    p > 0 on [0, 1] iff some elevated control polygon has all coefficients > 0. At each step
    the vertices of the current polygon are also checked as points of the curve: if
    ``p(i/m) <= 0`` for some vertex abscissa, p is not strictly positive and that point is the
    witness. Fractions are handled exactly (in integers over one common denominator), so
    ``(1, -1, 1)`` is answered exactly. The work grows as ``max_elevations (n + max_elevations) n``:
    it is capped at 1e9 (a few seconds; a ``ValueError`` names ``max_elevations``), which
    allows the default 1000 elevations up to degree 600.
    """
    a = _validate.coefficients(coefficients, exact=True)
    if a.ndim != 1:
        raise ValueError(f"coefficients must be a scalar polynomial, shape (n+1,); got {a.shape}")
    max_elevations = _validate.nonnegative_int(max_elevations, "max_elevations")
    n = a.shape[0] - 1
    work = max_elevations * (n + max_elevations) * (n + 1)
    if work > _WORK_LIMIT:
        raise ValueError(
            f"max_elevations = {max_elevations} asks for about {work:.3g} operations at degree {n}, "
            f"above the limit of {_WORK_LIMIT:.3g} (a few seconds); ask for fewer elevations"
        )
    if a.dtype == object:
        return _certify_exact(a, max_elevations)
    original = a
    for r in range(max_elevations + 1):
        if np.all(a > 0):
            return PositivityResult("positive", r, a)
        m = a.shape[0] - 1
        x = np.arange(m + 1) / m if m else np.zeros(1)  # i/m correctly rounded
        bad = np.flatnonzero(bernstein.evaluate(original, x) <= 0)
        if bad.size:
            return PositivityResult("not strictly positive", r, a, witness=float(x[bad[0]]))
        if r < max_elevations:
            a = bernstein.elevate(a)
    return PositivityResult("undecided", max_elevations, a)


def _certify_exact(a: np.ndarray, max_elevations: int) -> PositivityResult:
    """:func:`certify_positive` in integers: the coefficients are ``N / (q * den)`` with q, den > 0.

    The witness search evaluates p at the vertices in floats first and decides exactly only
    where the float value is within a rounding-error bound of 0 (or below): the answer is
    the exact one, at the cost of a float evaluation.
    """
    N, q = bernstein._numerators(a)
    n = N.shape[0] - 1
    shift = max(0, max(abs(int(v)).bit_length() for v in N) - 1000)
    floats = np.array([int(v) / 2**shift for v in N])  # N / 2^shift, correctly rounded, no overflow
    slack = 32 * (n + 1) * np.finfo(float).eps * float(np.max(np.abs(floats))) + 1e-300
    # p(i/m) has the sign of sum_k C(n, k) N_k i^k (m - i)^(n - k): homogeneous Horner in integers
    weighted = N * np.array(bernstein._binomials(n), dtype=object)
    current, den = N, 1
    for r in range(max_elevations + 1):
        if all(c > 0 for c in current):
            return PositivityResult("positive", r, bernstein._fractions(current, q * den))
        m = current.shape[0] - 1
        x = np.arange(m + 1) / m if m else np.zeros(1)
        i = np.flatnonzero(bernstein.evaluate(floats, x) <= slack).astype(object)  # candidates
        rest, rest_power, value = m - i, np.ones(i.size, dtype=object), np.full(i.size, weighted[n], dtype=object)
        for k in range(n - 1, -1, -1):
            rest_power = rest_power * rest
            value = value * i + weighted[k] * rest_power
        bad = np.flatnonzero(value <= 0)
        if bad.size:
            witness = Fraction(int(i[bad[0]]), m) if m else Fraction(0)
            return PositivityResult("not strictly positive", r, bernstein._fractions(current, q * den), witness)
        if r < max_elevations:
            # one elevation step, m -> m + 1: (j N_(j-1) + (m + 1 - j) N_j) / (m + 1)
            zero = np.zeros(1, dtype=object)
            j = np.arange(m + 2, dtype=object)
            current = j * np.concatenate([zero, current]) + (m + 1 - j) * np.concatenate([current, zero])
            den *= m + 1
    return PositivityResult("undecided", max_elevations, bernstein._fractions(current, q * den))
