"""Tensor-product Bézier patches over the unit square (beside Chang's Chapter 9, C9.8).

A patch of degree (m, n) is ``r(u, v) = Σ_i Σ_j b_ij B_i^m(u) B_j^n(v)`` with its *control net*
``b`` of shape ``(m + 1, n + 1, d)``: row i belongs to ``B_i^m(u)``, column j to ``B_j^n(v)``
(a scalar patch may be given as ``(m + 1, n + 1)``). The weights ``B_i^m(u) B_j^n(v)`` are >= 0
and sum to 1 on the square, so the patch lies in the convex hull of its net; its boundary
curves are the Bézier curves of the net's boundary rows and columns.

Surfaces are evaluated on grids as in :mod:`cagd.coons`: ``u`` of shape ``(p,)``, ``v`` of shape
``(q,)``, points of shape ``(p, q, d)``. Fractions stay exact in :func:`de_casteljau`,
:func:`elevate`, :func:`derivative`, :func:`from_hermite` and :func:`to_hermite`.

>>> import numpy as np
>>> from cagd import tensor
>>> net = np.array([[0, 0], [0, 1]], dtype=float)     # z = uv, a bilinear patch
>>> tensor.evaluate(net, 0.5, 0.5)[0, 0].tolist()
[0.25]
"""

from __future__ import annotations

import math
from fractions import Fraction

import numpy as np

from . import _validate, bernstein
from .coons import _common, _finite, _grid, _is_exact, _poly_values

__all__ = ["evaluate", "de_casteljau", "elevate", "derivative", "normal", "weights", "from_hermite", "to_hermite"]

#: Hermite data (p(0), p(1), p'(0), p'(1)) -> the Bézier points of the cubic
_TO_BEZIER = np.array([[1, 0, 0, 0], [1, 0, Fraction(1, 3), 0], [0, 1, 0, Fraction(-1, 3)], [0, 1, 0, 0]],
                      dtype=object)
#: ... and back: p(0) = b0, p(1) = b3, p'(0) = 3 (b1 - b0), p'(1) = 3 (b3 - b2)
_TO_HERMITE = np.array([[1, 0, 0, 0], [0, 0, 0, 1], [-3, 3, 0, 0], [0, 0, -3, 3]], dtype=object)


def _net(value, name: str = "net") -> np.ndarray:
    arr = _validate.finite_array(value, name, allow_object=True)
    if arr.ndim == 2:
        arr = arr[:, :, None]
    if arr.ndim != 3 or 0 in arr.shape:
        raise ValueError(f"{name} must be a control net of shape (m+1, n+1, d) (or (m+1, n+1) for a scalar "
                         f"patch); got an array of shape {np.shape(value)}")
    return arr


def _apply(matrix: np.ndarray, net: np.ndarray, axis: int) -> np.ndarray:
    """``matrix`` (new, old) applied along ``axis`` (0: u, 1: v) of the net."""
    matrix, net = _common(matrix, net)
    out = np.tensordot(matrix, net, axes=(1, axis))  # new axis first
    return out if axis == 0 else np.moveaxis(out, 0, 1)


def evaluate(net, u, v) -> np.ndarray:
    """Points of the patch on the grid ``u x v``: shape ``(len(u), len(v), d)``."""
    b = _net(net)
    u, v = _grid(u, v, d=b.shape[2])
    m, n = b.shape[0] - 1, b.shape[1] - 1

    def compute():
        rows = _poly_values(b.reshape(m + 1, -1), u).reshape(len(u), n + 1, -1)  # curves in v, one per u
        return _apply_values(rows, v)

    return _finite("net, u and v", compute)


def _apply_values(rows: np.ndarray, v: np.ndarray) -> np.ndarray:
    """``rows`` (p, n+1, d): the Bézier curves in v at the parameters v -> (p, q, d)."""
    return np.stack([_poly_values(r, v) for r in rows])


def de_casteljau(net, u, v) -> tuple[np.ndarray, list[np.ndarray], list[np.ndarray]]:
    """The point at (u, v) by de Casteljau's algorithm in u, then in v.

    Returns ``(point, u_levels, v_levels)``: ``u_levels[r]`` is the net after r steps in u
    (shape ``(m + 1 - r, n + 1, d)``; the last is one row, a Bézier curve in v: the v-line
    through the point), and ``v_levels`` the levels of that curve at v. Exact for Fractions.
    """
    b = _net(net)
    u = _validate.real_number(u, "u", exact=True)
    v = _validate.real_number(v, "v", exact=True)
    if not _is_exact(b):
        u, v = float(u), float(v)
    elif not (isinstance(u, Fraction) and isinstance(v, Fraction)):
        b = b.astype(float)
    _validate.result_size(b.size * b.shape[0] // 2, "net", what="numbers in the levels")

    def compute():
        levels = [b.copy()]
        while levels[-1].shape[0] > 1:
            a = levels[-1]
            levels.append((1 - u) * a[:-1] + u * a[1:])
        v_levels = [levels[-1][0].copy()]
        while v_levels[-1].shape[0] > 1:
            a = v_levels[-1]
            v_levels.append((1 - v) * a[:-1] + v * a[1:])
        return [v_levels[-1][0], *levels, *v_levels]

    parts = _finite("net, u and v", compute)
    count = b.shape[0]
    return parts[0], parts[1:1 + count], parts[1 + count:]


def elevate(net, times_u: int = 1, times_v: int = 0) -> np.ndarray:
    """The same patch with degree (m + times_u, n + times_v): elevation of every column (in u)
    and of every row (in v) (:func:`cagd.bernstein.elevate`)."""
    b = _net(net)
    ru = _validate.nonnegative_int(times_u, "times_u")
    rv = _validate.nonnegative_int(times_v, "times_v")
    m, n, d = b.shape
    _validate.result_size((m + ru) * (n + rv) * d, "times_u and times_v", what="coefficients")

    def compute():
        c = b
        if ru:
            c = bernstein.elevate(c.reshape(m, n * d), ru).reshape(-1, n, d)
        if rv:
            k = c.shape[0]
            c = np.moveaxis(bernstein.elevate(np.moveaxis(c, 1, 0).reshape(n, k * d), rv).reshape(-1, k, d), 0, 1)
        return c

    return _finite("net", compute)


def derivative(net, du: int = 0, dv: int = 0) -> np.ndarray:
    """The net of the partial derivative ``∂u^du ∂v^dv``, of degree (m - du, n - dv):
    ``m!/(m - du)! n!/(n - dv)!`` times the mixed differences of the net (one zero point
    where a degree is exceeded)."""
    b = _net(net)
    du = _validate.nonnegative_int(du, "du")
    dv = _validate.nonnegative_int(dv, "dv")
    m, n, d = b.shape

    def compute():
        c = b
        if du:
            c = _differentiate(c.reshape(m, n * d), du).reshape(-1, n, d)
        if dv:
            k = c.shape[0]
            c = np.moveaxis(_differentiate(np.moveaxis(c, 1, 0).reshape(n, k * d), dv).reshape(-1, k, d), 0, 1)
        return c

    return _finite("net", compute)


def _differentiate(a: np.ndarray, k: int) -> np.ndarray:
    """:func:`cagd.bernstein.derivative`, with inf for an overflow (refused by the caller, by name)."""
    try:
        return bernstein.derivative(a, k)
    except ValueError as exc:
        if "overflows the float range" not in str(exc):
            raise
        return np.full((max(a.shape[0] - k, 1),) + a.shape[1:], np.inf)


def normal(net, u, v) -> np.ndarray:
    """The normal ``r_u x r_v`` of a patch in R^3 on the grid (not unit): shape ``(len(u), len(v), 3)``."""
    from .coons import _cross

    b = _net(net)
    if b.shape[2] != 3:
        raise ValueError(f"net must be a control net in R^3 for a normal, shape (m+1, n+1, 3); got shape {b.shape}")
    ru, rv = evaluate(derivative(b, 1, 0), u, v), evaluate(derivative(b, 0, 1), u, v)
    return _finite("net, u and v", lambda: _cross(ru, rv))


def weights(m: int, n: int, u, v) -> np.ndarray:
    """The weights ``B_i^m(u_k) B_j^n(v_l)`` of the net's points, shape ``(len(u), len(v), m+1, n+1)``:
    every one >= 0 on the square and each ``[k, l]`` block sums to 1 (the convex hull property)."""
    m = _validate.nonnegative_int(m, "m")
    n = _validate.nonnegative_int(n, "n")
    u, v = _grid(u, v)
    _validate.result_size(len(u) * len(v) * (m + 1) * (n + 1), "m, n, u and v", what="weights")

    def compute():
        Bu = _poly_values(np.eye(m + 1, dtype=object if _is_exact(u) else float), u)
        Bv = _poly_values(np.eye(n + 1, dtype=object if _is_exact(v) else float), v)
        Bu, Bv = _common(Bu, Bv)
        return Bu[:, None, :, None] * Bv[None, :, None, :]

    return _finite("u and v", compute)


def from_hermite(M) -> np.ndarray:
    """The Bézier net (4, 4, d) of the bicubic patch with Chang's 4 x 4 corner-information
    matrix ``M`` (:func:`cagd.coons.bicubic`, (22)): ``H M H^T``, each Hermite cubic
    ``(p0, p1, d0, d1)`` turned into its Bézier points ``(p0, p0 + d0/3, p1 - d1/3, p1)``."""
    from .coons import _corner4

    M = _corner4(M)
    H = _TO_BEZIER if _is_exact(M) else _TO_BEZIER.astype(float)
    return _finite("M", lambda: _apply(H, _apply(H, M, 0), 1))


def to_hermite(net) -> np.ndarray:
    """The corner-information matrix (4, 4, d) of a bicubic Bézier net: the inverse of
    :func:`from_hermite` (the twist ``00_uv = 9 (b00 - b10 - b01 + b11)``, and so on)."""
    b = _net(net)
    if b.shape[:2] != (4, 4):
        raise ValueError(f"net must be a bicubic net, shape (4, 4, d) (or (4, 4)); got shape {np.shape(net)}")
    K = _TO_HERMITE if _is_exact(b) else _TO_HERMITE.astype(float)
    return _finite("net", lambda: _apply(K, _apply(K, b, 0), 1))
