"""Polynomials in Bernstein form on [0, 1] (Chang, Chapter 2; Štampar, Section 2.1).

A polynomial of degree at most n is stored as its Bernstein coefficients
``a = (a_0, ..., a_n)``, so that ``p(t) = sum_i a_i B_i^n(t)`` with
``B_i^n(t) = C(n, i) t^i (1 - t)^(n - i)``. The same functions accept control points of a
curve in R^d, an array of shape ``(n + 1, d)``: every operation acts on each coordinate.

Every function is defined for all real ``t`` (evaluation outside [0, 1] is extrapolation).
Coefficients given as Python ``Fraction`` objects (an object array) are kept exact by the
functions that only add and multiply: :func:`de_casteljau`, :func:`differences`,
:func:`derivative`, :func:`elevate`, :func:`to_power`, :func:`from_power`, :func:`multiply`.

>>> import numpy as np
>>> from cagd import bernstein
>>> a = [1.0, 0.0, 1.0]                  # p(t) = (1-t)^2 + t^2
>>> float(bernstein.evaluate(a, 0.5))
0.5
>>> bernstein.elevate(a).tolist()        # the same polynomial, degree 3
[1.0, 0.3333333333333333, 0.3333333333333333, 1.0]
"""

from __future__ import annotations

import math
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


def _column(w: np.ndarray, a: np.ndarray) -> np.ndarray:
    """Reshape a weight vector so it multiplies the first axis of ``a``."""
    return w.reshape(w.shape + (1,) * (a.ndim - 1))


def basis(n: int, i, t) -> np.ndarray:
    """Bernstein basis values ``B_i^n(t)``, broadcast over ``i`` and ``t``.

    ``B_i^n`` is zero for ``i < 0`` or ``i > n`` (so the recursion and the derivative formula
    hold at the ends). Valid for every real ``t``.

    >>> basis(3, [0, 1, 2, 3], 0.5).tolist()
    [0.125, 0.375, 0.375, 0.125]
    """
    n = _validate.nonnegative_int(n, "n")
    t = _validate.parameters(t, "t")
    i = np.asarray(i)
    if i.dtype.kind not in "iu":
        raise TypeError(f"i must be an integer index or array of indices, got dtype {i.dtype}")
    i, t = np.broadcast_arrays(i, t)
    inside = (i >= 0) & (i <= n)
    safe_i = np.where(inside, i, 0)
    if n > _FLOAT_BINOMIAL_MAX_DEGREE:
        values = _basis_by_logarithms(n, safe_i, t)
    else:
        binom = np.array([math.comb(n, int(k)) for k in safe_i.ravel()], dtype=float).reshape(
            safe_i.shape
        )
        values = binom * t**safe_i * (1.0 - t) ** (n - safe_i)
    return np.where(inside, values, 0.0)


def _basis_by_logarithms(n: int, i: np.ndarray, t: np.ndarray) -> np.ndarray:
    """``B_i^n(t)`` for 0 <= i <= n when C(n, i) overflows a float: sign times exp(log |B_i^n(t)|)."""
    log_binom = np.array([math.log(math.comb(n, int(k))) for k in i.ravel()]).reshape(i.shape)
    s = 1.0 - t
    with np.errstate(divide="ignore", invalid="ignore"):  # log 0 = -inf gives exp(-inf) = 0
        log_t = np.where(i == 0, 0.0, i * np.log(np.abs(t)))
        log_s = np.where(i == n, 0.0, (n - i) * np.log(np.abs(s)))
    sign = np.where((t < 0) & (i % 2 == 1), -1.0, 1.0) * np.where((s < 0) & ((n - i) % 2 == 1), -1.0, 1.0)
    return sign * np.exp(log_binom + log_t + log_s)


def basis_matrix(n: int, t) -> np.ndarray:
    """The matrix ``M[k, i] = B_i^n(t_k)`` of shape ``(len(t), n + 1)``.

    ``basis_matrix(n, t) @ a`` evaluates the polynomial (or curve) with coefficients ``a`` at
    every ``t_k``: evaluation is linear in the coefficients, which is what lets a static page
    redraw a curve while its control points are dragged.
    """
    n = _validate.nonnegative_int(n, "n")
    t = np.atleast_1d(_validate.parameters(t, "t"))
    if t.ndim != 1:
        raise ValueError(f"t must be a 1-D array of parameters, got shape {t.shape}")
    return basis(n, np.arange(n + 1)[None, :], t[:, None])


def evaluate(coefficients, t) -> np.ndarray:
    """Value of the polynomial or curve at ``t`` by the O(n) VS scheme (Horner in Bernstein form).

    ``p(t) = sum_k C(n,k) t^k (1-t)^(n-k) a_k`` is accumulated as a Horner scheme in ``1 - t``
    with running binomials and powers of ``t`` (Schumaker and Volk), the same scheme as the
    Fortran core of the ``bezier`` package. It divides by nothing, so it is safe at ``t = 0``,
    ``t = 1`` and outside [0, 1]. Costs O(n) array operations of the size of ``t``; above
    degree 1000, where the binomials overflow a float, it falls back to de Casteljau, O(n^2).

    Returns an array of shape ``shape(t)`` for coefficients ``(n+1,)`` and
    ``shape(t) + (d,)`` for control points ``(n+1, d)``.
    """
    a = _validate.coefficients(coefficients, exact=True).astype(float)
    t = _validate.parameters(t, "t")
    n = a.shape[0] - 1
    tt = t[..., None] if a.ndim == 2 else t
    s = 1.0 - tt
    if n > _FLOAT_BINOMIAL_MAX_DEGREE:  # the running binomial would overflow: de Casteljau, O(n^2)
        b = a.reshape((n + 1,) + (1,) * t.ndim + a.shape[1:])
        for _ in range(n):
            b = s * b[:-1] + tt * b[1:]
        return b[0]
    if n == 0:
        return np.broadcast_to(a[0], np.broadcast_shapes(tt.shape, a[0].shape)).copy()
    # C(n, k) t^k a_k and the partial sums are at most 2^n max|a_k| for t in [0, 1]: if that
    # could overflow, scale the coordinate down by a power of 2 (exact) to max|a_k| <= 2^(1020-n)
    exponent = np.maximum(np.frexp(np.max(np.abs(a), axis=0))[1] - (1020 - n), 0)
    a = np.ldexp(a, -exponent)
    # one row per coordinate, parameters in cache-sized blocks, updated in place: the same
    # operations in the same order as the plain loop, only without temporaries
    rows = a.reshape(n + 1, -1)[:, :, None]  # (n+1, d, 1)
    flat_t = t.reshape(-1)
    out = np.empty((flat_t.size, rows.shape[1]))
    for start in range(0, flat_t.size, _EVALUATE_BLOCK):
        block = flat_t[start : start + _EVALUATE_BLOCK]
        out[start : start + block.size] = _vs_block(rows, block).T
    return np.ldexp(out.reshape(t.shape + a.shape[1:]), exponent)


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
    the coefficients unchanged, has a length-1 axis in place of each axis of ``t`` (it
    broadcasts against them). With Fraction coefficients and a Fraction ``t`` every level is
    exact. Costs O(n^2); use :func:`evaluate` for values only.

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
        # put the parameter axes between the index axis and the coordinate axis
        a = a.reshape((a.shape[0],) + (1,) * t.ndim + a.shape[1:])
        t = t.reshape(t.shape + (1,) * (a.ndim - 1 - t.ndim))
    levels = [a]
    for _ in range(a.shape[0] - 1):
        a = (1 - t) * a[:-1] + t * a[1:]
        levels.append(a)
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
    """
    a = _validate.coefficients(coefficients, exact=True)
    order = _validate.nonnegative_int(order, "order")
    n = a.shape[0] - 1
    if order > n:
        return np.zeros((1,) + a.shape[1:], dtype=a.dtype)
    factor = math.perm(n, order)  # n! / (n - k)!, an integer, exact in both modes
    return factor * differences(a, order)


def elevate(coefficients, times: int = 1) -> np.ndarray:
    """Degree elevation, ``times`` times (Chang formula (9); Štampar S2.7).

    One step from degree n to n + 1:
    ``a*_i = i/(n+1) a_(i-1) + (1 - i/(n+1)) a_i``, ``i = 0, ..., n + 1``.
    The polynomial is unchanged; only its control polygon gets closer to it (C2.T2.2).
    """
    a = _validate.coefficients(coefficients, exact=True)
    times = _validate.nonnegative_int(times, "times")
    exact = _is_exact(a)
    for _ in range(times):
        m = a.shape[0]  # the new degree n + 1
        w = _column(_ratio(np.arange(m + 1), m, exact), a)
        # (m - i)/m rather than 1 - i/m: correctly rounded, so elevation keeps symmetry exactly
        w_kept = _column(_ratio(m - np.arange(m + 1), m, exact), a)
        zero = np.zeros((1,) + a.shape[1:], dtype=a.dtype)  # int 0 objects when exact
        shifted_down = np.concatenate([zero, a])  # a_(i-1), with a_(-1) = 0
        kept = np.concatenate([a, zero])  # a_i, with a_(n+1) = 0
        a = w * shifted_down + w_kept * kept
    return a


def to_power(coefficients) -> np.ndarray:
    """Power-basis coefficients ``c_i`` with ``p(t) = sum c_i t^i`` (Chang formula (21)).

    ``c_i = C(n, i) Δ^i a_0``.
    """
    a = _validate.coefficients(coefficients, exact=True)
    n = a.shape[0] - 1
    return np.stack([math.comb(n, i) * np.diff(a, n=i, axis=0)[0] for i in range(n + 1)])


def from_power(power_coefficients) -> np.ndarray:
    """Bernstein coefficients of ``sum c_i t^i`` of degree n = len(c) - 1.

    ``a_j = sum_(i <= j) C(j, i) / C(n, i) c_i``, the inverse of :func:`to_power`.
    """
    c = _validate.coefficients(power_coefficients, "power_coefficients", exact=True)
    n = c.shape[0] - 1
    exact = _is_exact(c)
    rows = []
    for j in range(n + 1):
        w = [
            Fraction(math.comb(j, i), math.comb(n, i)) if exact else math.comb(j, i) / math.comb(n, i)
            for i in range(j + 1)
        ]
        w = _column(np.array(w, dtype=object if exact else float), c)
        rows.append((w * c[: j + 1]).sum(axis=0))
    return np.stack(rows)


def multiply(a, b) -> np.ndarray:
    """Bernstein coefficients (degree m + n) of the product of two polynomials (Štampar S2.1, Thm 2.6).

    ``(fg)_i = sum_j C(m, j) C(n, i - j) / C(m + n, i) a_j b_(i-j)``. Either factor may be
    a scalar polynomial ``(m+1,)``; curves ``(m+1, d)`` are multiplied coordinate-wise.
    """
    a = _validate.coefficients(a, "a", exact=True)
    b = _validate.coefficients(b, "b", exact=True)
    m, n = a.shape[0] - 1, b.shape[0] - 1
    exact = _is_exact(a) or _is_exact(b)
    if a.ndim == 2 and b.ndim == 2 and a.shape[1] != b.shape[1]:
        raise ValueError(f"a and b must have the same dimension d; got {a.shape[1]} and {b.shape[1]}")
    out = []
    for i in range(m + n + 1):
        total = 0
        for j in range(max(0, i - n), min(m, i) + 1):
            num, den = math.comb(m, j) * math.comb(n, i - j), math.comb(m + n, i)
            w = Fraction(num, den) if exact else num / den
            total = total + w * a[j] * b[i - j]
        out.append(total)
    return np.array(out, dtype=object if exact else float)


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
