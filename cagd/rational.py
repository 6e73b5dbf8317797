"""Rational Bézier curves (Chang C4.4-C4.6; Štampar S3, S3.1, S3.2).

A rational Bézier curve of degree n in R^d has control points ``b_0, ..., b_n`` (an array of
shape ``(n+1, d)``) and weights ``w_0, ..., w_n > 0`` (shape ``(n+1,)``)::

    R(t) = sum_i w_i b_i B_i^n(t) / sum_i w_i B_i^n(t)

It is the central projection of the polynomial Bézier curve in R^(d+1) with the
*homogeneous* control points ``(w_i b_i, w_i)`` onto the hyperplane "last coordinate = 1":
every operation here (evaluation, subdivision, restriction, degree elevation) is done on
that polynomial curve with :mod:`cagd.bernstein` and followed by one division. Unlike
Štampar, who writes the weight first, ``(w_i, w_i b_i)``, the weight is the *last*
homogeneous coordinate here.

Weights must be positive (a ``ValueError`` naming ``weights`` otherwise). Multiplying all
weights by the same number c != 0 changes nothing (S3); see :func:`scale_weights`.

>>> import numpy as np
>>> from cagd import rational
>>> arc = rational.circular_arc(0.0)          # the upper half of the unit circle (C4.5)
>>> arc.points.tolist(), arc.weights.round(6).tolist()
([[1.0, 0.0], [1.0, 2.0], [-1.0, 2.0], [-1.0, 0.0]], [1.0, 0.333333, 0.333333, 1.0])
>>> x, y = rational.evaluate(arc.points, arc.weights, 0.25)
>>> round(float(x * x + y * y), 12)
1.0
"""

from __future__ import annotations

import math

import numpy as np

from . import _validate, bernstein, curves
from ._validate import positive_weights, weights_are_positive

__all__ = [
    "RationalCurve",
    "evaluate",
    "homogeneous",
    "from_homogeneous",
    "basis",
    "de_casteljau",
    "derivative",
    "end_derivatives",
    "scale_weights",
    "reparametrize",
    "mobius",
    "standard_form",
    "farin_points",
    "weights_from_farin_points",
    "subdivide",
    "restrict",
    "elevate",
    "weights_are_positive",
    "extrapolation_report",
    "circular_arc_parameters",
    "circular_arc",
    "is_degree_reducible",
    "is_conic",
    "implicit_conic",
]


# ---------------------------------------------------------------------------------------------
# Input checks
# ---------------------------------------------------------------------------------------------


_SMALLEST_NORMAL = np.finfo(float).tiny


def _curve(points, weights) -> tuple[np.ndarray, np.ndarray]:
    p = _validate.control_points(points, "points")
    return p, positive_weights(weights, p.shape[0])


def _homogeneous(p: np.ndarray, w: np.ndarray) -> np.ndarray:
    """``(w_i b_i, w_i)``. If some ``w_i b_i`` would overflow or underflow, all weights are first
    multiplied by one power of two (to max |w_i b_i| near 1): the same curve (weights count
    only up to a common factor)."""
    with np.errstate(over="ignore", under="ignore"):
        h = np.column_stack([w[:, None] * p, w])
    lost = (p != 0) & (h[:, :-1] == 0)  # underflowed to 0 (a subnormal product is kept)
    if np.all(np.isfinite(h)) and not np.any(lost):
        return h
    shift = math.frexp(float(np.max(np.abs(p))))[1] + math.frexp(float(np.max(w)))[1]
    scaled = np.ldexp(w, -shift)
    if np.any(scaled == 0) or not np.all(np.isfinite(scaled)):
        raise ValueError(
            "points and weights: the products w_i b_i leave the float range, and scaling the "
            "weights by a common factor to avoid that makes a weight 0 or infinite (the weights "
            f"span 2^{math.frexp(float(np.max(w)))[1] - math.frexp(float(np.min(w)))[1]}, too wide a "
            "range for these points)"
        )
    return np.column_stack([scaled[:, None] * p, scaled])


def _point_frame(points, weights) -> tuple[np.ndarray, float]:
    """``(h, scale)``: homogeneous points of the same curve in a frame where nothing overflows.

    The points are divided by a power of two ``scale`` (to max < 1) and the weights by another
    (which changes nothing), centring their exponents on 0 so that weights from 1e-300 to
    1e300 both survive; the curve's points are ``scale`` times those of ``h``.
    """
    p, w = _curve(points, weights)
    scale = _validate.power_of_two_scale(p)
    low, high = math.frexp(float(np.min(w)))[1], math.frexp(float(np.max(w)))[1]
    if high - low > 1900:
        raise ValueError(
            f"weights: their ratio max/min = 2^{high - low} exceeds what one float scale holds "
            f"(min {float(np.min(w)):.3g}, max {float(np.max(w)):.3g})"
        )
    w = np.ldexp(w, -((low + high) // 2))
    return np.column_stack([w[:, None] * (p / scale), w]), scale


def _fitted(h: np.ndarray, reach: float, names: str) -> np.ndarray:
    """``h`` divided by a power of two so that extrapolating it to parameters of size ``reach``
    cannot overflow: the values of a degree-n Bézier curve there are at most
    ``max|h| (1 + 2 reach)^n``. ``names`` (the arguments that set ``reach``) are named if even
    that is impossible."""
    n = h.shape[0] - 1
    shift = math.ceil(n * math.log2(1.0 + 2.0 * reach)) + math.frexp(float(np.max(np.abs(h))))[1] - 1020
    if shift <= 0:
        return h
    if shift > 1000:  # the scaled control points would underflow to 0
        raise ValueError(
            f"{names}: the parameters are too far from [0, 1] (|t| up to {reach:.3g}) for a curve of "
            f"degree {n} in floating point: its homogeneous control points there exceed the float range"
        )
    return np.ldexp(h, -shift)


def _curve_from(h: np.ndarray, names: str) -> RationalCurve:
    """A :class:`RationalCurve` from computed homogeneous points, naming ``names`` if they overflowed."""
    if not np.all(np.isfinite(h)):
        raise ValueError(
            f"{names}: the homogeneous control points of the result overflow the float range "
            "(the parameters are too far from [0, 1] for these points and weights)"
        )
    return RationalCurve(h)


def _project(h: np.ndarray, t: np.ndarray) -> np.ndarray:
    """The points ``R(t)`` of the curve with homogeneous control points ``h``: divide by the weight.

    The homogeneous values come in parts (``v x^m 2^e``, see :func:`cagd.bernstein.evaluate`),
    so the quotient is formed without overflow far outside [0, 1], and without the
    cancellation of huge Bernstein terms: w(t) = 1 stays 1 at t = 1e8.
    """
    v, x, m, e = bernstein._evaluate_parts(h, t)
    den = v[..., -1]
    if np.any(den == 0):
        where = np.broadcast_to(t, den.shape)[den == 0]
        raise ValueError(
            "the weight function w(t) = sum w_i B_i^n(t) vanishes at t = "
            f"{float(np.ravel(where)[0])!r}: the curve point is at infinity there"
        )
    return bernstein._quotient((v[..., :-1], x, m[..., :-1], e[..., :-1]), _last((v, x, m, e)))


def _last(parts):
    """The parts of the last coordinate (the weight function), keeping the coordinate axis."""
    v, x, m, e = parts
    return v[..., -1:], x, m[..., -1:], e[..., -1:]


# ---------------------------------------------------------------------------------------------
# The result of subdivision, restriction, elevation: homogeneous control points
# ---------------------------------------------------------------------------------------------


class RationalCurve:
    """A rational Bézier curve held by its homogeneous control points ``(w_i b_i, w_i)``.

    Returned by :func:`subdivide`, :func:`restrict`, :func:`elevate` and :func:`circular_arc`.
    It unpacks as ``points, weights = curve``. Extrapolation (:func:`restrict` beyond [0, 1])
    may produce weights that are not positive; then ``curve.positive`` is False and
    ``curve.nonpositive`` lists the indices. A weight that is exactly 0 belongs to a control
    point at infinity: its row of ``points`` is NaN (the direction is in ``homogeneous``).
    Calling the object evaluates the curve whatever the signs of the weights.

    >>> curve = restrict([[0.0, 0.0], [1.0, 1.0], [2.0, 0.0]], [1.0, 3.0, 1.0], 0.0, 2.0)
    >>> curve.positive, curve.nonpositive.tolist()
    (False, [2])
    """

    __slots__ = ("_h",)

    def __init__(self, homogeneous) -> None:
        h = _validate.coefficients(homogeneous, "homogeneous")
        if h.ndim != 2 or h.shape[1] < 2:
            raise ValueError(
                f"homogeneous must have shape (n+1, d+1) with d >= 1; got shape {h.shape}"
            )
        h = h.copy()
        h.setflags(write=False)
        self._h = h

    @property
    def homogeneous(self) -> np.ndarray:
        """The homogeneous control points, shape ``(n+1, d+1)``, weight last (read-only)."""
        return self._h

    @property
    def degree(self) -> int:
        return self._h.shape[0] - 1

    @property
    def weights(self) -> np.ndarray:
        return self._h[:, -1].copy()

    @property
    def points(self) -> np.ndarray:
        w = self._h[:, -1]
        with np.errstate(divide="ignore", invalid="ignore"):
            p = self._h[:, :-1] / w[:, None]
        p[w == 0] = np.nan
        return p

    @property
    def positive(self) -> bool:
        """True iff every weight is > 0 (a rational Bézier curve in the usual sense)."""
        return bool(np.all(self._h[:, -1] > 0))

    @property
    def nonpositive(self) -> np.ndarray:
        """Indices i with w_i <= 0."""
        return np.flatnonzero(self._h[:, -1] <= 0)

    def __iter__(self):
        yield self.points
        yield self.weights

    def __call__(self, t) -> np.ndarray:
        t = _validate.parameters(t, "t")
        return _project(self._h, t)

    def __repr__(self) -> str:
        return (
            f"RationalCurve(degree={self.degree}, points={self.points.tolist()!r}, "
            f"weights={self.weights.tolist()!r})"
        )


# ---------------------------------------------------------------------------------------------
# Homogeneous coordinates, evaluation, basis, de Casteljau
# ---------------------------------------------------------------------------------------------


def homogeneous(points, weights) -> np.ndarray:
    """The homogeneous control points ``(w_i b_i, w_i)``, an array of shape ``(n+1, d+1)`` (S3).

    If some ``w_i b_i`` would overflow a float, all weights are first divided by the same
    power of two (the same curve); a ``ValueError`` names points and weights if even that fails.

    >>> homogeneous([[1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], [1.0, 2.0, 1.0]).tolist()
    [[1.0, 0.0, 1.0], [2.0, 2.0, 2.0], [0.0, 1.0, 1.0]]
    """
    p, w = _curve(points, weights)
    return _homogeneous(p, w)


def from_homogeneous(h, *, allow_nonpositive: bool = False) -> tuple[np.ndarray, np.ndarray]:
    """``(points, weights)`` from homogeneous control points ``h`` of shape ``(n+1, d+1)``.

    The weights are the last column; the points are the other columns divided by them. A
    weight <= 0 raises a ``ValueError`` that lists the offending weights, unless
    ``allow_nonpositive=True`` (then a zero weight gives a row of NaN: a point at infinity).

    >>> from_homogeneous([[1.0, 0.0, 1.0], [2.0, 2.0, 2.0], [0.0, 1.0, 1.0]])[0].tolist()
    [[1.0, 0.0], [1.0, 1.0], [0.0, 1.0]]
    """
    h = _validate.coefficients(h, "h")
    if h.ndim != 2 or h.shape[1] < 2:
        raise ValueError(
            "h must have shape (n+1, d+1) with d >= 1, rows (w_i b_i, w_i); "
            f"got shape {h.shape}"
        )
    allow_nonpositive = _validate.flag(allow_nonpositive, "allow_nonpositive")
    w = h[:, -1]
    bad = np.flatnonzero(w <= 0)
    if bad.size and not allow_nonpositive:
        listed = ", ".join(f"w_{i} = {float(w[i])!r}" for i in bad[:5]) + (", ..." if bad.size > 5 else "")
        raise ValueError(
            "h: the weights (last column) must be positive for a rational Bézier curve with "
            f"positive weights; got {listed} (pass allow_nonpositive=True to divide anyway)"
        )
    curve = RationalCurve(h)
    return curve.points, curve.weights


def evaluate(points, weights, t) -> np.ndarray:
    """Points ``R(t)`` of the rational Bézier curve, shape ``shape(t) + (d,)`` (C4.4 (10)).

    The homogeneous curve is evaluated by :func:`cagd.bernstein.evaluate` and divided once by
    its last coordinate, the weight function ``w(t) = sum w_i B_i^n(t)`` (positive on [0, 1];
    outside [0, 1] it may vanish, which raises a ``ValueError``).

    >>> evaluate([[1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], [1.0, 1.0, 2.0], 0.5).tolist()
    [0.6, 0.8]
    """
    h, scale = _point_frame(points, weights)
    t = _validate.parameters(t, "t")
    return _project(h, t) * scale


def basis(n: int, weights, t) -> np.ndarray:
    """The rational basis ``R_i^n(t) = w_i B_i^n(t) / sum_k w_k B_k^n(t)`` (C4.4 (11)).

    Returns an array of shape ``shape(t) + (n+1,)``, the last axis indexing i. On [0, 1] the
    values are nonnegative and sum to 1, so ``R(t) = sum_i R_i^n(t) b_i`` is a convex
    combination of the control points (the convex hull property). Computed as the points of
    the curve with the unit vectors as control points: O(n^2) per t, valid for every real t.

    >>> basis(2, [1.0, 2.0, 1.0], 0.5).tolist()
    [0.16666666666666666, 0.6666666666666666, 0.16666666666666666]
    """
    n = _validate.nonnegative_int(n, "n")
    _validate.result_size((n + 1) ** 2, "n", what="homogeneous coordinates")
    w = positive_weights(weights, n + 1)
    t = _validate.parameters(t, "t")
    _validate.result_size(t.size * (n + 1), "n and t", what="basis values")
    # R_i^n(t) is coordinate i of the rational curve whose control points are the unit vectors
    return _project(_homogeneous(np.eye(n + 1), w), t)


def de_casteljau(points, weights, t) -> tuple[list[np.ndarray], list[np.ndarray]]:
    """The rational de Casteljau algorithm (Štampar Algorithm 2, Theorem 3.5; S3.1).

    Returns ``(point_levels, weight_levels)``. Level r holds ``n + 1 - r`` weights and points::

        w_i^r = (1 - t) w_i^(r-1) + t w_(i+1)^(r-1)
        b_i^r = ((1 - t) w_i^(r-1) b_i^(r-1) + t w_(i+1)^(r-1) b_(i+1)^(r-1)) / w_i^r

    so ``b_i^r`` is the point at t of the rational curve of degree r with the control points
    ``b_i..b_(i+r)`` and weights ``w_i..w_(i+r)`` (Theorem 3.5), and the last level is
    ``[R(t)]``. For t in [0, 1] every step is a convex combination. Point levels have shape
    ``(n + 1 - r,) + shape(t) + (d,)``, weight levels ``(n + 1 - r,) + shape(t)``.

    >>> pts, ws = de_casteljau([[1.0, 0.0], [1.0, 1.0], [0.0, 1.0]], [1.0, 1.0, 2.0], 0.5)
    >>> pts[-1][0].tolist(), float(ws[-1][0])
    ([0.6, 0.8], 1.25)
    """
    p, w = _curve(points, weights)
    scale = _validate.power_of_two_scale(p)  # w b products of points near 1e308 must not overflow
    p = p / scale
    t = _validate.parameters(t, "t")
    n, d = p.shape[0] - 1, p.shape[1]
    _validate.result_size((n + 1) * (n + 2) // 2 * t.size * (d + 1), "t", what="numbers in the levels")
    P = np.broadcast_to(p.reshape((n + 1,) + (1,) * t.ndim + (d,)), (n + 1,) + t.shape + (d,)).copy()
    W = np.broadcast_to(w.reshape((n + 1,) + (1,) * t.ndim), (n + 1,) + t.shape).copy()
    s = 1.0 - t
    point_levels, weight_levels = [P], [W]
    for _ in range(n):
        with np.errstate(over="ignore", invalid="ignore"):
            left, right = s * W[:-1], t * W[1:]
            W_new = left + right
        if not np.all(np.isfinite(W_new)):
            raise ValueError(
                "t is too far outside [0, 1] for the rational de Casteljau scheme: its weights "
                "overflow the float range (use evaluate, which does not form them)"
            )
        if np.any(W_new == 0):
            where = np.broadcast_to(t, W_new.shape)[W_new == 0]
            raise ValueError(
                f"a weight of the rational de Casteljau scheme is 0 at t = {float(np.ravel(where)[0])!r}: "
                "the weight function vanishes there, or (far outside [0, 1]) its terms cancel in "
                "floating point; evaluate() computes R(t) there without this cancellation"
            )
        P = (left[..., None] * P[:-1] + right[..., None] * P[1:]) / W_new[..., None]
        W = W_new
        point_levels.append(P)
        weight_levels.append(W)
    return [level * scale for level in point_levels], weight_levels


def derivative(points, weights, t) -> np.ndarray:
    """The tangent vector ``R'(t) = (P'(t) - w'(t) R(t)) / w(t)``, shape ``shape(t) + (d,)``.

    ``P = sum w_i b_i B_i^n`` and ``w = sum w_i B_i^n`` are the parts of the homogeneous
    curve; the quotient rule is Chang's derivation of (14), (15) at every t. Far outside
    [0, 1] its two terms (of size 1/|t|) cancel to a tangent of size 1/t^2: the relative
    accuracy there is about |t| times the machine epsilon.
    """
    h, scale = _point_frame(points, weights)  # |h| < 2^950: n Δh cannot overflow
    t = _validate.parameters(t, "t")
    R = _project(h, t)  # (raises where w(t) = 0)
    w_parts = _last(bernstein._evaluate_parts(h, t))
    v, x, m, e = bernstein._evaluate_parts(bernstein.derivative(h), t)
    dP = bernstein._quotient((v[..., :-1], x, m[..., :-1], e[..., :-1]), w_parts)  # P'(t) / w(t)
    dw = bernstein._quotient(_last((v, x, m, e)), w_parts)  # w'(t) / w(t)
    return (dP - dw * R) * scale


def end_derivatives(points, weights) -> tuple[np.ndarray, np.ndarray]:
    """``(R'(0), R'(1))`` by Chang's formulas (14), (15) (C4.4)::

        R'(0) = n w_1 / w_0 (b_1 - b_0),    R'(1) = n w_(n-1) / w_n (b_n - b_(n-1))

    The curve is tangent to the first and the last edge of its control polygon. A tangent
    beyond the float range is ``inf`` (a zero edge gives a zero vector, never NaN).

    >>> [v.tolist() for v in end_derivatives([[0.0, 0.0], [1.0, 1.0], [2.0, 0.0]], [1.0, 3.0, 1.0])]
    [[6.0, 6.0], [6.0, -6.0]]
    """
    p, w = _curve(points, weights)
    n = p.shape[0] - 1
    if n == 0:
        return np.zeros(p.shape[1]), np.zeros(p.shape[1])

    def tangent(ratio, edge):
        with np.errstate(over="ignore"):
            return np.where(edge == 0, 0.0, n * ratio * edge)

    return tangent(w[1] / w[0], p[1] - p[0]), tangent(w[n - 1] / w[n], p[n] - p[n - 1])


# ---------------------------------------------------------------------------------------------
# Weights: scaling, reparametrization, standard form, Farin points
# ---------------------------------------------------------------------------------------------


def scale_weights(weights, c) -> np.ndarray:
    """The weights multiplied by ``c > 0``: **the curve does not change** (S3).

    In ``R(t) = sum w_i b_i B_i^n / sum w_i B_i^n`` the factor c cancels between numerator
    and denominator; any c != 0 would do, but only c > 0 keeps the weights positive, so
    c <= 0 is refused. One weight can therefore always be set to 1; with
    :func:`standard_form` two can. A ``ValueError`` names ``c`` if a product ``c w_i`` leaves
    the float range (inf, or 0 / subnormal).

    >>> scale_weights([1.0, 2.0, 4.0], 0.5).tolist()
    [0.5, 1.0, 2.0]
    """
    w = positive_weights(weights)
    c = _validate.positive_number(c, "c", what=" (c > 0 keeps the weights positive)")
    with np.errstate(over="ignore", under="ignore"):
        out = c * w
    _in_range(out, "c", f"c * weights for c = {c!r}")
    return out


def _in_range(w: np.ndarray, name: str, what: str) -> None:
    """Refuse computed weights that overflowed or underflowed (to 0 or below the normal floats)."""
    bad = np.flatnonzero(~np.isfinite(w) | (np.abs(w) < _SMALLEST_NORMAL))
    if bad.size:
        listed = ", ".join(f"w_{i} = {float(w[i])!r}" for i in bad[:3]) + (", ..." if bad.size > 3 else "")
        raise ValueError(f"{name}: {what} leaves the float range ({listed}); the weights must stay finite and positive")


def mobius(t, rho):
    """The reparametrization ``phi(t) = t / (rho (1 - t) + t)`` of [0, 1] onto itself (rho > 0).

    It fixes 0 and 1 and is increasing; ``phi(1/2) = 1 / (1 + rho)``.

    For t outside [0, 1] the map has a pole at ``t = rho / (rho - 1)``: a ``ValueError`` there.

    >>> float(mobius(0.5, 3.0))
    0.25
    """
    t = _validate.parameters(t, "t")
    rho = _validate.positive_number(rho, "rho")
    scale = max(rho, 1.0)  # phi(t) = (t / s) / ((rho / s)(1 - t) + t / s): no overflow for huge rho
    with np.errstate(over="ignore"):
        den = (rho / scale) * (1.0 - t) + t / scale
    if np.any(den == 0):
        where = np.broadcast_to(t, den.shape)[den == 0]
        raise ValueError(
            f"t = {float(np.ravel(where)[0])!r} is the pole of the Möbius map for rho = {rho!r} "
            "(rho (1 - t) + t = 0 there; only t outside [0, 1] can be)"
        )
    return (t / scale) / den


def reparametrize(weights, rho) -> np.ndarray:
    """The weights ``rho^(n-i) w_i``: the same curve, reparametrized (proof of Štampar Thm 3.2).

    Substituting ``phi(t) = t / (rho (1-t) + t)`` into the Bernstein polynomials gives
    ``B_i^n(phi(t)) = rho^(n-i) B_i^n(t) / (rho (1-t) + t)^n`` (the source prints
    ``rho^(n-1)`` here: a slip), so with the new weights ``R_new(t) = R(phi(t))``.
    Multiplying the weights by a geometric progression ``c^i`` is the case ``rho = 1/c``
    (up to the factor ``c^n``, which changes nothing): it moves every Farin point but not the
    curve (Štampar fig. 18). Where some ``rho^(n-i) w_i`` would overflow or underflow, all the
    weights are divided by one power of two instead (the same curve again); a ``ValueError``
    names ``rho`` if even that cannot keep them in the float range.

    >>> reparametrize([1.0, 1.0, 1.0], 2.0).tolist()
    [4.0, 2.0, 1.0]
    """
    w = positive_weights(weights)
    rho = _validate.positive_number(rho, "rho")
    n = w.shape[0] - 1
    with np.errstate(over="ignore", under="ignore"):
        out = w * rho ** (n - np.arange(n + 1.0))
    if np.all(np.isfinite(out) & (out >= _SMALLEST_NORMAL)):
        return out
    # renormalise: divide every weight by one power of two (the same curve), in logarithms
    logs = np.log2(w) + (n - np.arange(n + 1.0)) * math.log2(rho)
    if np.max(logs) - np.min(logs) > 2000:
        raise ValueError(
            f"rho = {rho!r}: the weights rho^(n-i) w_i span 2^{np.max(logs) - np.min(logs):.0f}, more "
            "than the float range holds, even up to a common factor; choose rho closer to 1"
        )
    return np.exp2(logs - math.floor((np.max(logs) + np.min(logs)) / 2))


def standard_form(points, weights) -> np.ndarray:
    """Weights with ``w_0 = w_n = 1`` for the same curve (Štampar Theorem 3.2, Remark 3.3; S3).

    ``w~_i = w_i / (w_0^((n-i)/n) w_n^(i/n))``: :func:`reparametrize` with
    ``rho = (w_n / w_0)^(1/n)`` (which makes ``rho^n w_0 = w_n``), then division by ``w_n``.
    The standard-form curve is ``R~(t) = R(phi(t))`` with ``phi = mobius(., rho)``; the point
    set is the same. ``points`` only fix n + 1 (they do not change). A ``ValueError`` names
    ``weights`` if a standard-form weight is beyond the float range.

    >>> standard_form([[0.0, 0.0], [1.0, 1.0], [2.0, 0.0]], [4.0, 2.0, 1.0]).tolist()
    [1.0, 1.0, 1.0]
    """
    p, w = _curve(points, weights)
    n = p.shape[0] - 1
    if n == 0:
        return np.ones(1)
    i = np.arange(n + 1.0)
    logs = np.log(w) - (n - i) / n * math.log(w[0]) - i / n * math.log(w[n])
    with np.errstate(over="ignore", under="ignore"):
        out = np.exp(logs)
    out[0] = out[n] = 1.0
    _in_range(out, "weights", "the standard form of these weights")
    return out


def farin_points(points, weights) -> np.ndarray:
    """Farin points ``f_i = (w_i b_i + w_(i+1) b_(i+1)) / (w_i + w_(i+1))``, shape ``(n, d)`` (S3.2).

    ``f_i`` lies on edge i and divides it in the ratio ``|f_i - b_i| : |f_i - b_(i+1)| =
    w_(i+1) : w_i``; equal weights put every Farin point at the midpoint of its edge.

    >>> farin_points([[0.0, 0.0], [1.0, 1.0], [2.0, 0.0]], [1.0, 3.0, 1.0]).tolist()
    [[0.75, 0.75], [1.25, 0.75]]
    """
    p, w = _curve(points, weights)
    w = w / _validate.power_of_two_scale(w)  # the same Farin points; w_i b_i cannot overflow
    scale = _validate.power_of_two_scale(p)  # nor can they for points near 1e308
    q = p / scale
    return (w[:-1, None] * q[:-1] + w[1:, None] * q[1:]) / (w[:-1] + w[1:])[:, None] * scale


def weights_from_farin_points(points, farin, w0=1.0, *, tol: float = 1e-9) -> np.ndarray:
    """The weights that give the Farin points ``farin`` (shape ``(n, d)``), with ``w_0 = w0`` (S3.2).

    Edge by edge, ``w_(i+1) = w_i |f_i - b_i| / |f_i - b_(i+1)|``. Each ``f_i`` must lie on
    its edge (within ``tol`` times the edge length) and strictly between ``b_i`` and
    ``b_(i+1)``; otherwise a ``ValueError`` names the Farin point. Follow with
    :func:`standard_form` to get ``w_0 = w_n = 1``. A ``ValueError`` names ``w0`` and
    ``farin`` if a weight leaves the float range (Farin points very close to the ends of their
    edges, or a huge or tiny w0).

    >>> weights_from_farin_points([[0.0, 0.0], [1.0, 1.0], [2.0, 0.0]], [[0.75, 0.75], [1.25, 0.75]]).tolist()
    [1.0, 3.0, 1.0]
    """
    p = _validate.control_points(points, "points")
    tol = _validate.tolerance(tol, "tol")
    n = p.shape[0] - 1
    if n == 0:
        f = np.zeros((0, p.shape[1]))
    else:
        f = _validate.finite_array(farin, "farin")
    if f.shape != (n, p.shape[1]):
        raise ValueError(
            f"farin must hold one point per edge of the control polygon, shape ({n}, {p.shape[1]}); "
            f"got shape {f.shape}"
        )
    w0 = _validate.real_number(w0, "w0")
    if w0 <= 0:
        raise ValueError(f"w0 must be positive; got {w0!r}")
    scale = _validate.power_of_two_scale(np.concatenate([p, f]))  # ratios are scale-invariant
    p, f = p / scale, f / scale
    ratios = []
    for i in range(n):
        edge = p[i + 1] - p[i]
        length2 = float(edge @ edge)
        if length2 == 0:
            raise ValueError(
                f"edge {i} of the control polygon has length 0 (points[{i}] == points[{i + 1}]): "
                f"its Farin point cannot fix the ratio w_{i + 1} : w_{i}"
            )
        s = float((f[i] - p[i]) @ edge) / length2
        off = float(np.linalg.norm(f[i] - p[i] - s * edge))
        if off > tol * math.sqrt(length2):
            raise ValueError(
                f"farin[{i}] must lie on edge {i} (the segment points[{i}]-points[{i + 1}]); "
                f"it is at distance {off * scale:.3g} from that line"
            )
        if not 0.0 < s < 1.0:
            raise ValueError(
                f"farin[{i}] must lie strictly inside edge {i}, between points[{i}] and "
                f"points[{i + 1}]; it is at s = {s:.6g} along the edge (s must be in (0, 1))"
            )
        ratios.append(s / (1.0 - s))
    with np.errstate(over="ignore", under="ignore"):
        w = w0 * np.cumprod([1.0] + ratios)
    _in_range(w, "w0 and farin", f"the weights these Farin points give from w0 = {w0!r}")
    return w


# ---------------------------------------------------------------------------------------------
# Subdivision, restriction (extrapolation), elevation: through homogeneous coordinates
# ---------------------------------------------------------------------------------------------


def _normalized_sign(h: np.ndarray) -> np.ndarray:
    # weights are defined up to a factor c != 0: if all are negative, c = -1 makes them positive
    if np.all(h[:, -1] < 0):
        return -h + 0.0  # + 0.0: no negative zeros
    return h


def subdivide(points, weights, t0) -> tuple[RationalCurve, RationalCurve]:
    """The pieces of the curve on [0, t0] and on [t0, 1], each on its own [0, 1] (S3).

    The homogeneous curve is subdivided by de Casteljau's algorithm at t0 (Chang
    C3.T3.2): ``left(u) = R(t0 u)``, ``right(u) = R(t0 + (1 - t0) u)``. For 0 < t0 < 1
    every new weight is a convex combination of positive weights, hence positive; for t0
    outside [0, 1] this is extrapolation, and ``.positive`` tells (see :func:`restrict`).
    For t0 far outside [0, 1] the homogeneous points may be divided by one power of two to
    stay in the float range (the same curves); a ``ValueError`` names ``t0`` if they cannot.

    >>> left, right = subdivide([[0.0, 0.0], [1.0, 1.0], [2.0, 0.0]], [1.0, 3.0, 1.0], 0.5)
    >>> left.weights.tolist(), right.points[0].tolist()
    ([1.0, 2.0, 2.0], [1.0, 0.75])
    """
    p, w = _curve(points, weights)
    t0 = _validate.real_number(t0, "t0")
    h = _fitted(_homogeneous(p, w), abs(t0), "t0")
    with np.errstate(over="ignore", invalid="ignore"):
        x, levels = h, [h]
        for _ in range(h.shape[0] - 1):  # de Casteljau at t0
            x = (1.0 - t0) * x[:-1] + t0 * x[1:]
            levels.append(x)
    left = np.array([level[0] for level in levels])
    right = np.array([level[-1] for level in reversed(levels)])
    return _curve_from(_normalized_sign(left), "t0"), _curve_from(_normalized_sign(right), "t0")


def _blossom(h: np.ndarray, args) -> np.ndarray:
    x = h
    for u in args:
        x = (1.0 - u) * x[:-1] + u * x[1:]
    return x[0]


def restrict(points, weights, a, b) -> RationalCurve:
    """The curve on [a, b] (any reals a < b) as a rational Bézier curve on [0, 1] (S3, fig. 16).

    ``piece(u) = R(a + (b - a) u)``. The homogeneous control points of the piece are the
    blossom values ``h[a, ..., a, b, ..., b]`` (n - i times a, i times b). Inside [0, 1]
    the weights stay positive; **extrapolation** (a < 0 or b > 1) can make some of them
    <= 0, which ``piece.positive`` / ``piece.nonpositive`` report (and
    :func:`extrapolation_report` explains). If all new weights are negative they are all
    multiplied by -1, which changes nothing. Far from [0, 1] the homogeneous points may be
    divided by one power of two to stay in the float range (the same curve); a ``ValueError``
    names ``a and b`` if they cannot.

    >>> piece = restrict([[0.0, 0.0], [1.0, 1.0], [2.0, 0.0]], [1.0, 3.0, 1.0], 0.0, 2.0)
    >>> piece.weights.tolist(), piece.positive
    ([1.0, 5.0, -7.0], False)
    """
    p, w = _curve(points, weights)
    a, b = _interval(a, b)
    h = _fitted(_homogeneous(p, w), max(abs(a), abs(b)), "a and b")
    n = h.shape[0] - 1
    with np.errstate(over="ignore", invalid="ignore"):
        rows = [_blossom(h, [a] * (n - i) + [b] * i) for i in range(n + 1)]
    return _curve_from(_normalized_sign(np.array(rows)), "a and b")


def _interval(a, b) -> tuple[float, float]:
    a, b = _validate.real_number(a, "a"), _validate.real_number(b, "b")
    if not a < b:
        raise ValueError(f"a must be less than b for the interval [a, b]; got a = {a!r}, b = {b!r}")
    return a, b


def elevate(points, weights, times: int = 1) -> RationalCurve:
    """Degree elevation of the rational curve, ``times`` times (S3): elevate ``(w_i b_i, w_i)``.

    New weights are convex combinations of the old ones, so they stay positive; the curve
    and its parametrization do not change.

    >>> elevate([[0.0, 0.0], [1.0, 1.0], [2.0, 0.0]], [1.0, 3.0, 1.0]).weights.round(6).tolist()
    [1.0, 2.333333, 2.333333, 1.0]
    """
    p, w = _curve(points, weights)
    times = _validate.nonnegative_int(times, "times")
    return RationalCurve(bernstein.elevate(_homogeneous(p, w), times))


def _weight_zeros(w: np.ndarray, a: float, b: float) -> list[float]:
    """Real zeros in [a, b] of the weight function sum w_i B_i^n(t)."""
    try:
        c = bernstein.to_power(w / np.max(w))  # the same zeros
    except ValueError as exc:  # power coefficients beyond the float range: a degree in the hundreds
        raise ValueError(
            f"weights: the zeros of the weight function of degree {w.size - 1} cannot be located "
            "in floating point (its power-basis coefficients overflow)"
        ) from exc
    c = np.trim_zeros(c, "b")
    if c.size <= 1:
        return []
    roots = np.roots(c[::-1])
    scale = max(1.0, abs(a), abs(b))
    real = roots[np.abs(roots.imag) <= 1e-9 * scale].real
    return sorted(float(r) for r in real if a - 1e-12 * scale <= r <= b + 1e-12 * scale)


def extrapolation_report(points, weights, a, b) -> str:
    """A sentence or two on the weights of the piece on [a, b] (:func:`restrict`), for figures.

    It says whether all weights are positive; if not, which are not, and whether the weight
    function ``w(t) = sum w_i B_i^n(t)`` vanishes in [a, b] (the curve runs through
    infinity) or stays positive (the curve is finite but its control polygon no longer
    bounds it: the convex hull property is lost).

    >>> print(extrapolation_report([[0.0, 0.0], [1.0, 1.0], [2.0, 0.0]], [1.0, 3.0, 1.0], 0.0, 1.0))
    Piece on [0, 1]: weights [1, 3, 1]. All weights are positive: a rational Bézier curve with positive weights.
    """
    p, w = _curve(points, weights)
    piece = restrict(p, w, a, b)
    a, b = _interval(a, b)
    nw = piece.weights
    text = f"Piece on [{a:g}, {b:g}]: weights [{', '.join(f'{x:.4g}' for x in nw)}]."
    if piece.positive:
        return text + " All weights are positive: a rational Bézier curve with positive weights."
    bad = ", ".join(f"w_{i} = {nw[i]:.4g}" for i in piece.nonpositive)
    text += f" Not all weights are positive ({bad})"
    zeros = _weight_zeros(w, a, b)
    if zeros:
        where = ", ".join(f"{z:.4g}" for z in zeros)
        return text + (
            f": the weight function w(t) vanishes at t = {where} in [{a:g}, {b:g}], "
            "so the curve passes through infinity there."
        )
    return text + (
        f": the weight function w(t) stays positive on [{a:g}, {b:g}], so the curve is finite, "
        "but its control points no longer bound it (no convex hull property)."
    )


# ---------------------------------------------------------------------------------------------
# Exact circular arcs (C4.5) and conics (C4.6)
# ---------------------------------------------------------------------------------------------


def _theta(theta) -> float:
    theta = _validate.real_number(theta, "theta")
    if not -math.pi / 6 < theta < math.pi / 2:
        raise ValueError(
            "theta must lie in the open interval (-pi/6, pi/2) for an exact arc with positive "
            f"weights (at most 2/3 of the circle); got theta = {theta!r}. At theta = -pi/6 the "
            "middle weight (1 + 2 sin theta)/3 is 0 and lambda is infinite, below it the weight is "
            "negative; at theta = pi/2 the arc shrinks to the point (0, 1)"
        )
    return theta


def circular_arc_parameters(theta) -> tuple[float, float]:
    """``(lambda, omega)`` of Chang's exact arc (C4.5, (26) and (27))::

        lambda = 2 cos(theta) / (1 + 2 sin(theta)),    omega = (1 + 2 sin(theta)) / 3

    >>> [round(v, 12) for v in circular_arc_parameters(0.0)]
    [2.0, 0.333333333333]
    """
    theta = _theta(theta)
    c, s = math.cos(theta), math.sin(theta)
    return 2.0 * c / (1.0 + 2.0 * s), (1.0 + 2.0 * s) / 3.0


def circular_arc(theta) -> RationalCurve:
    """The arc of the unit circle from ``(cos θ, sin θ)`` to ``(-cos θ, sin θ)`` through (0, 1) (C4.5).

    A rational cubic with weights ``1, ω, ω, 1`` and control points::

        b_0 = (cos θ, sin θ),                b_1 = (cos θ - λ sin θ, sin θ + λ cos θ),
        b_2 = (-cos θ + λ sin θ, sin θ + λ cos θ),   b_3 = (-cos θ, sin θ)

    with λ and ω from :func:`circular_arc_parameters`; λ is the length of the first and the
    last edge, which are tangent to the circle. The arc spans the angle π - 2θ, runs
    counterclockwise and is symmetric about the y-axis; ``θ`` must lie in (-π/6, π/2), so
    the arc is less than 2/3 of the circle (the middle weights must stay positive). θ = 0 is
    the upper semicircle with control points (1,0), (1,2), (-1,2), (-1,0) and ω = 1/3.

    >>> arc = circular_arc(math.pi / 4)        # a quarter circle
    >>> [round(float(v), 12) + 0.0 for v in arc(0.5)]
    [0.0, 1.0]
    """
    lam, omega = circular_arc_parameters(theta)
    c, s = math.cos(theta), math.sin(theta)
    p = np.array(
        [
            [c, s],
            [c - lam * s, s + lam * c],
            [-c + lam * s, s + lam * c],
            [-c, s],
        ]
    )
    w = np.array([1.0, omega, omega, 1.0])
    return RationalCurve(_homogeneous(p, w))


def is_degree_reducible(points, weights, *, tol: float = 1e-12) -> bool:
    """True iff the homogeneous curve has degree < n: ``Δ^n (w_i b_i, w_i) = 0`` (C4.6).

    For a cubic: ``w_0 b_0 - 3 w_1 b_1 + 3 w_2 b_2 - w_3 b_3 = 0`` **and**
    ``w_0 - 3 w_1 + 3 w_2 - w_3 = 0``; then the rational cubic is a rational quadratic, i.e.
    a conic arc. (Chang states the condition as ``b_0 - 3 b_1 + 3 b_2 - b_3 = 0``, which is
    the right one only when all weights are equal: then the curve is a parabola.) The test
    is relative: ``|Δ^n h| <= tol * sum_i C(n, i) |h_i|``.

    >>> arc = circular_arc(0.3)
    >>> is_degree_reducible(arc.points, arc.weights)
    True
    """
    h, _ = _point_frame(points, weights)  # the same curve
    h = h / _validate.power_of_two_scale(h)  # max |h| < 1 (a tiny weight may underflow: it counts for nothing)
    tol = _validate.tolerance(tol, "tol")
    n = h.shape[0] - 1
    if n == 0:
        return False
    # both sides divided by 2^n: Δ^n h / 2^n by halved differences, C(n, i) / 2^n from logarithms
    top = h
    for _ in range(n):
        top = (top[1:] - top[:-1]) / 2
    weights = np.exp(bernstein._log_binomials(n) - n * math.log(2.0))
    scale = weights @ np.abs(h)
    return bool(np.all(np.abs(top[0]) <= tol * np.max(scale)))


def _conic_system(points, weights):
    p, w = _curve(points, weights)
    _validate.result_size(6 * (2 * p.shape[0] - 1), "points", what="coefficients of the conic system")
    if p.shape[1] != 2:
        raise ValueError(f"points must be planar, shape (n+1, 2), to test for a conic; got shape {p.shape}")
    center = p.mean(axis=0)
    size = _validate.power_of_two_scale(p - center)  # exact: implicit_conic maps back by it
    q = (p - center) / size
    w = w / np.max(w)
    X, Y, W = w * q[:, 0], w * q[:, 1], w
    M = np.array([bernstein.multiply(u, v) for u, v in ((X, X), (X, Y), (Y, Y), (X, W), (Y, W), (W, W))])
    return M, center, size


def is_conic(points, weights, *, tol: float = 1e-9) -> bool:
    """True iff the planar rational curve lies on a conic (possibly degenerate) (C4.6).

    The curve lies on ``a x² + b xy + c y² + d x + e y + f = 0`` iff the six polynomials
    ``X², XY, Y², XW, YW, W²`` (``X = sum w_i x_i B_i^n``, ``Y``, ``W`` the homogeneous
    components) are linearly dependent; the test is that the smallest singular value of
    their Bernstein coefficients (degree 2n, after moving the points to unit size) is at
    most ``tol`` times the largest. Every curve of degree <= 2 is a conic.

    A degree-reducible cubic (:func:`is_degree_reducible`) is a conic, but not conversely:
    a rational cubic is a conic iff X, Y, W have a common (real, possibly infinite) zero,
    i.e. a quadratic homogeneous curve times a linear factor that is positive on [0, 1];
    the degree-reducible case is the common zero at t = infinity.

    >>> arc = circular_arc(0.3)
    >>> is_conic(arc.points, arc.weights), is_conic([[0, 0], [1, 2], [2, -2], [3, 0]], [1, 1, 1, 1])
    (True, False)
    """
    tol = _validate.tolerance(tol, "tol")
    M, _, _ = _conic_system(points, weights)
    if M.shape[1] < 6:
        return True
    sv = np.linalg.svd(M, compute_uv=False)
    return bool(sv[-1] <= tol * sv[0])


def implicit_conic(points, weights) -> np.ndarray:
    """Coefficients ``(a, b, c, d, e, f)`` of the conic ``a x² + b xy + c y² + d x + e y + f = 0``
    that fits the planar rational curve best (exactly, if :func:`is_conic`), scaled to
    max |coefficient| = 1 with the first nonzero coefficient positive.

    >>> arc = circular_arc(0.0)
    >>> implicit_conic(arc.points, arc.weights).round(12).tolist()   # x² + y² - 1 = 0
    [1.0, 0.0, 1.0, 0.0, 0.0, -1.0]
    """
    M, center, size = _conic_system(points, weights)
    _, _, vt = np.linalg.svd(M.T, full_matrices=True)
    v = vt[-1]
    v = np.where(np.abs(v) < 1e-15 * np.max(np.abs(v)), 0.0, v)  # clean zeros, in the unit frame
    A, B, C, D, E, F = v
    # the conic in the normalized coordinates q = (x - center) / size, as a symmetric matrix
    K = np.array([[A, B / 2, D / 2], [B / 2, C, E / 2], [D / 2, E / 2, F]])
    T = np.array([[1 / size, 0, -center[0] / size], [0, 1 / size, -center[1] / size], [0, 0, 1]])
    with np.errstate(over="ignore", under="ignore", invalid="ignore"):
        K = T.T @ K @ T
        coef = np.array([K[0, 0], 2 * K[0, 1], K[1, 1], 2 * K[0, 2], 2 * K[1, 2], K[2, 2]])
        coef = coef / np.max(np.abs(coef))
    # size is a power of two: the quadratic terms are A / size^2 exactly, unless out of range
    lost = np.array([A, B, C]) != 0
    if not np.all(np.isfinite(coef)) or np.any(lost & (np.abs(coef[:3]) < _SMALLEST_NORMAL)):
        raise ValueError(
            f"points: the equation of this conic (size {size:.3g}, centre {np.round(center, 3).tolist()}) has "
            "coefficients whose ratios exceed the float range; move and scale the points nearer to unit size"
        )
    first = coef[np.flatnonzero(coef)[0]]
    coef = coef * np.sign(first)
    return coef
