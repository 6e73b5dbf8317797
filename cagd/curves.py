"""Bézier curves in R^d (Chang, Chapter 3; Štampar, Sections 2.3–2.8).

A Bézier curve of degree n is given by its control points ``b_0, ..., b_n``, an array of
shape ``(n + 1, d)`` (one row per point), and is ``P(t) = sum_i b_i B_i^n(t)``. Every
function works for any dimension d >= 1 unless it says otherwise (curvature needs d >= 2,
torsion d = 3, the convex hull d = 2), and for every real ``t``: outside [0, 1] the same
polynomial is extrapolated (Chang C3.T3.2, remark 2; Štampar S2.6).

The algorithms are those of :mod:`cagd.bernstein` applied to each coordinate; this module
adds the geometry (tangents, curvature, subdivision and restriction, hulls, Bézier's original
basis). Control points given as ``Fraction`` objects (an object array) stay exact in
:func:`de_casteljau`, :func:`hodograph`, :func:`derivative`, :func:`reverse`,
:func:`subdivide`, :func:`restrict`, :func:`subdivide_repeatedly`, :func:`elevate`,
:func:`convex_hull`, :func:`to_edge_vectors` and :func:`from_edge_vectors` (with a rational
``t0``, ``a``, ``b``); values (:func:`evaluate`, :func:`curvature`, ...) are floats.

Curvature, torsion, the convex hull and the hull test are computed in a frame scaled by a
power of two (exact), so they stay right for coordinates near 1e+-200. No result shares
memory with an input.

>>> import numpy as np
>>> from cagd import curves
>>> b = np.array([[0.0, 0.0], [1.0, 2.0], [3.0, 2.0], [4.0, 0.0]])
>>> curves.evaluate(b, 0.5).tolist()
[2.0, 1.5]
>>> left, right = curves.subdivide(b, 0.5)
>>> left.tolist()
[[0.0, 0.0], [0.5, 1.0], [1.25, 1.5], [2.0, 1.5]]
"""

from __future__ import annotations

import math
from fractions import Fraction
from typing import NamedTuple

import numpy as np

from . import _validate, bernstein

__all__ = [
    "evaluate",
    "de_casteljau",
    "hodograph",
    "derivative",
    "curvature",
    "torsion",
    "reverse",
    "subdivide",
    "restrict",
    "subdivide_repeatedly",
    "elevate",
    "convex_hull",
    "hulls_may_intersect",
    "hull_intersection_pairs",
    "bezier_basis",
    "to_edge_vectors",
    "from_edge_vectors",
]

#: 2**MAX_SUBDIVISION_DEPTH pieces is the most :func:`subdivide_repeatedly` will make.
MAX_SUBDIVISION_DEPTH = 20

#: :func:`subdivide_repeatedly` runs de Casteljau's algorithm on every piece: its work and
#: memory grow as ``2**depth * (n + 1)**2 * d``, kept at most this (for Fractions, which are
#: slower, at most ``MAX_EXACT_SUBDIVISION_WORK``).
MAX_SUBDIVISION_WORK = 100_000_000
MAX_EXACT_SUBDIVISION_WORK = 1_000_000

#: The most values :func:`bezier_basis` returns, ``(n + 1) * size(t)``.
MAX_BASIS_VALUES = 4_000_000

#: :func:`hulls_may_intersect` projects every hull vertex on every edge direction and normal:
#: the two hulls have at most this many vertices together (fewer for Fractions, slower).
MAX_HULL_VERTICES = 5_000
MAX_EXACT_HULL_VERTICES = 1_000


# ---------------------------------------------------------------------------------------------
def _points(value, name: str = "points", **kwargs) -> np.ndarray:
    return _validate.control_points(value, name, exact=True, **kwargs)


def _float_or_exact(points: np.ndarray, value, name: str):
    """A scalar parameter: a Fraction when the points are exact and the value rational, else a float."""
    value = _validate.real_number(value, name, exact=True)
    if isinstance(value, Fraction) and points.dtype != object:
        return float(value)
    return value


def _as_working(points: np.ndarray, value) -> np.ndarray:
    """Points in the arithmetic of the computation: exact iff the parameter is a Fraction."""
    if isinstance(value, Fraction):
        return points  # an object array of exact numbers
    return points.astype(float)


# ---------------------------------------------------------------------------------------------
# Evaluation and derivatives (C3.2, C3.T3.1; S2.3, S2.4, S2.8)
# ---------------------------------------------------------------------------------------------


def evaluate(points, t) -> np.ndarray:
    """Points ``P(t)`` of the curve, shape ``shape(t) + (d,)``, for every real ``t``.

    Uses :func:`cagd.bernstein.evaluate` (the O(n) VS scheme).

    >>> evaluate([[0, 0], [1, 1], [2, 0]], [0.0, 0.5, 1.0]).tolist()
    [[0.0, 0.0], [1.0, 0.5], [2.0, 0.0]]
    """
    pts = _points(points)
    return _validate.finite_result("points and t", lambda: bernstein.evaluate(pts, t))


def de_casteljau(points, t) -> list[np.ndarray]:
    """Every level ``b_i^(r)`` of de Casteljau's algorithm at ``t`` (Chang C3.T3.1, Štampar S2.4).

    Level r >= 1 has shape ``(n + 1 - r,) + shape(t) + (d,)`` (level 0, the control points, is
    kept broadcastable: ``(n + 1,) + (1,) * t.ndim + (d,)``); the last level is ``[P(t)]`` and
    ``P'(t) = n (b_1^(n-1) - b_0^(n-1))``: the last two points span the tangent. Fraction
    points with a Fraction ``t`` give exact levels. See :func:`cagd.bernstein.de_casteljau`.

    >>> levels = de_casteljau([[0, 0], [2, 2], [4, 0]], 0.5)
    >>> [level.tolist() for level in levels]
    [[[0.0, 0.0], [2.0, 2.0], [4.0, 0.0]], [[1.0, 1.0], [3.0, 1.0]], [[2.0, 1.0]]]
    """
    pts = _points(points)
    return _validate.finite_result("points and t", lambda: bernstein.de_casteljau(pts, t))


def hodograph(points) -> np.ndarray:
    """Control points ``n (b_(i+1) - b_i)`` of the derivative curve ``P'`` (degree n - 1).

    For a constant curve (n = 0) the hodograph is the single point 0.

    >>> hodograph([[0, 0], [1, 2], [3, 3]]).tolist()
    [[2.0, 4.0], [4.0, 2.0]]
    """
    return bernstein.derivative(_points(points), 1)


def derivative(points, order: int = 1) -> np.ndarray:
    """Control points of the ``order``-th derivative ``P^(k)``, degree ``n - k`` (Štampar S2.8).

    ``P^(k)(t) = n!/(n-k)! sum_i Δ^k b_i B_i^(n-k)(t)``; for k > n the zero curve (one point).

    >>> derivative([[0, 0], [1, 2], [3, 3]], 2).tolist()
    [[2.0, -2.0]]
    """
    return bernstein.derivative(_points(points), order)


def _derivative_values(points: np.ndarray, t, orders) -> tuple[np.ndarray, list[np.ndarray]]:
    """``scale`` (shape(t)) and the derivatives of the given orders (the first is 1) divided by it.

    ``scale`` is a power of two, per t, with ``max |P'(t)| / scale`` in [0.5, 1) (or 1 where
    P'(t) = 0): products of the scaled derivatives neither overflow nor underflow, for
    coordinates near 1e+-200 or far from [0, 1], and curvature and torsion scale as 1/scale.
    """
    pts = points.astype(float)
    s = _validate.power_of_two_scale(pts)
    derivatives = [bernstein.derivative(pts / s, k) for k in orders]
    values = _validate.finite_result("points and t", lambda: [bernstein.evaluate(d, t) for d in derivatives])
    m = np.ldexp(1.0, np.frexp(np.max(np.abs(values[0]), axis=-1))[1])  # frexp(0) = (0, 0): m = 1
    return s * m, [v / m[..., None] for v in values]


def curvature(points, t) -> np.ndarray:
    """Curvature at ``t``; shape ``shape(t)``.

    In the plane (d = 2) the signed curvature ``(x'y'' - y'x'') / |P'|^3``: positive where the
    curve turns to the left (counter-clockwise). In R^d, d >= 3, the unsigned curvature
    ``|P' x P''| / |P'|^3`` (for d > 3 with ``|P' x P''|^2 = |P'|^2 |P''|^2 - (P'.P'')^2``).
    Where the curve is not regular (``P'(t) = 0``) the curvature is undefined: ``nan``.
    Computed from ``P'/s``, ``P''/s`` (s a power of two, per t) and divided by s: the
    curvature of a scaled copy ``s P`` is ``1/s`` times that of P, and coordinates near
    1e+-200 (or t far outside [0, 1]) neither overflow nor underflow in between.

    >>> parabola = [[-1, 1], [0, -1], [1, 1]]       # y = x^2, x = 2t - 1
    >>> curvature(parabola, [0.5, 1.0]).round(12).tolist()   # 2/(1 + 4x^2)^(3/2)
    [2.0, 0.1788854382]
    """
    pts = _points(points)
    d = pts.shape[1]
    if d < 2:
        raise ValueError(f"points must be in R^d with d >= 2 for curvature; got shape {pts.shape}")
    t = _validate.parameters(t, "t")
    scale, (v, a) = _derivative_values(pts, t, (1, 2))
    speed = np.sqrt(np.sum(v * v, axis=-1))
    if d == 2:
        cross = v[..., 0] * a[..., 1] - v[..., 1] * a[..., 0]
    elif d == 3:
        cross = np.sqrt(np.sum(np.cross(v, a) ** 2, axis=-1))
    else:
        gram = np.sum(v * v, axis=-1) * np.sum(a * a, axis=-1) - np.sum(v * a, axis=-1) ** 2
        cross = np.sqrt(np.maximum(gram, 0.0))
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(speed > 0, cross / np.where(speed > 0, speed, 1.0) ** 3, np.nan) / scale


def torsion(points, t) -> np.ndarray:
    """Torsion ``det(P', P'', P''') / |P' x P''|^2`` of a space curve (d = 3) at ``t``.

    Zero for a planar curve; undefined (``nan``) where ``P' x P'' = 0`` (straight pieces,
    cusps, inflection points). Like the curvature it scales as ``1/s`` for a copy ``s P``
    (and is computed that way).

    >>> twisted = [[0, 0, 0], [1, 0, 0], [2, 1, 0], [3, 3, 3]]   # 3 (t, t^2, t^3)
    >>> torsion(twisted, [0.0]).round(12).tolist()               # 1 / (1 + 9t^2 + 9t^4) at t = 0
    [1.0]
    """
    pts = _points(points, dimension=3, purpose="for torsion")
    t = _validate.parameters(t, "t")
    scale, (v, a, j) = _derivative_values(pts, t, (1, 2, 3))
    binormal = np.cross(v, a)
    norm2 = np.sum(binormal**2, axis=-1)
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(norm2 > 0, np.sum(binormal * j, axis=-1) / np.where(norm2 > 0, norm2, 1.0), np.nan) / scale


# ---------------------------------------------------------------------------------------------
# Reversal, subdivision, restriction (C3.T3.2; S2.5, S2.6)
# ---------------------------------------------------------------------------------------------


def reverse(points) -> np.ndarray:
    """The same curve traversed backwards: ``P(b_n, ..., b_0; t) = P(b_0, ..., b_n; 1 - t)`` (Chang (18)).

    >>> reverse([[0, 0], [1, 2], [3, 3]]).tolist()
    [[3.0, 3.0], [1.0, 2.0], [0.0, 0.0]]
    """
    pts = _points(points)
    return pts[::-1].copy()


def _split(pts: np.ndarray, t0) -> tuple[np.ndarray, np.ndarray]:
    """The de Casteljau diagonals at a scalar ``t0`` (no validation)."""
    levels = bernstein.de_casteljau(pts, t0)
    n = pts.shape[0] - 1
    left = np.stack([levels[r][0] for r in range(n + 1)])
    right = np.stack([levels[n - i][i] for i in range(n + 1)])
    return left, right


def subdivide(points, t0) -> tuple[np.ndarray, np.ndarray]:
    """Split the curve at ``t0`` into the control points of its two pieces (Chang C3.T3.2).

    ``left = (b_0, b_0^(1), ..., b_0^(n))`` and ``right = (b_0^(n), b_1^(n-1), ..., b_n)``, the
    two diagonals of de Casteljau's scheme at ``t0``, satisfy, for every real ``s``,
    Chang (16) and (17)::

        P(left; s)  = P(b; s t0)                       the curve on [0, t0]
        P(right; s) = P(b; 1 - (1 - s)(1 - t0))        the curve on [t0, 1]

    This holds for every real ``t0``, not only in [0, 1]: for ``t0 > 1`` ``left`` is the
    curve on [0, t0], the original extended beyond b_n (extrapolation, Štampar S2.6), and
    ``right`` the curve on [t0, 1] (traversed backwards). Fraction points with a rational
    ``t0`` stay exact.

    >>> left, right = subdivide([[0, 0], [1, 1], [2, 0]], 2)      # extrapolation to [0, 2]
    >>> left.tolist(), right.tolist()
    ([[0.0, 0.0], [2.0, 2.0], [4.0, -4.0]], [[4.0, -4.0], [3.0, -1.0], [2.0, 0.0]])
    """
    pts = _points(points)
    t0 = _float_or_exact(pts, t0, "t0")
    return _validate.finite_result("points and t0", lambda: _split(_as_working(pts, t0), t0))


def _growth(t) -> float:
    """How much de Casteljau at t can magnify errors per level: |t| + |1 - t| (1 on [0, 1])."""
    return abs(float(t)) + abs(1 - float(t))


def restrict(points, a, b) -> np.ndarray:
    """Control points of the piece of the curve on [a, b]: ``Q(s) = P(a + s (b - a))``.

    Any reals ``a != b`` (Chang C3.T3.2, remark 3): inside or outside [0, 1], and ``a > b``
    gives the piece traversed backwards. Computed by two subdivisions for the interval
    [lo, hi] = [min(a, b), max(a, b)], then reversed if a > b: at ``hi`` (the curve on
    [0, hi]) and then at ``lo/hi`` on that piece, or at ``lo`` (the curve on [lo, 1]) and then
    at ``(hi - lo)/(1 - lo)``, whichever extrapolates less; for [a, b] inside [0, 1] both
    parameters lie in [0, 1], so no error is magnified. Exact for Fraction points with
    rational ``a``, ``b``.

    >>> restrict([[0, 0], [1, 1], [2, 0]], 0.25, 0.75).tolist()
    [[0.5, 0.375], [1.0, 0.625], [1.5, 0.375]]
    >>> restrict([[0, 0], [1, 1], [2, 0]], 1, 0).tolist()    # the reversed curve
    [[2.0, 0.0], [1.0, 1.0], [0.0, 0.0]]
    """
    pts = _points(points)
    a = _float_or_exact(pts, a, "a")
    b = _float_or_exact(pts, b, "b")
    if a == b:
        raise ValueError(f"a and b must differ (the piece on [a, b] would be a single point); got a = b = {a}")
    if isinstance(a, Fraction) != isinstance(b, Fraction):  # one rational, one float: floats
        a, b = float(a), float(b)
    work = _as_working(pts, a)
    lo, hi = min(a, b), max(a, b)
    # route 1 divides by hi, route 2 by 1 - lo; they cannot both vanish since lo < hi
    route1 = _growth(hi) * _growth(lo / hi) if hi != 0 else math.inf
    route2 = _growth(lo) * _growth((hi - lo) / (1 - lo)) if lo != 1 else math.inf
    if route1 <= route2:  # P(hi (lo/hi + s (1 - lo/hi)))
        first = _validate.finite_result("points, a and b", lambda: _split(work, hi)[0])
        piece = _validate.finite_result("points, a and b", lambda: _split(first, lo / hi)[1])
    else:  # P(lo + (hi - lo) s)
        first = _validate.finite_result("points, a and b", lambda: _split(work, lo)[1])
        piece = _validate.finite_result("points, a and b", lambda: _split(first, (hi - lo) / (1 - lo))[0])
    return piece if a < b else piece[::-1].copy()


def subdivide_repeatedly(points, depth: int) -> np.ndarray:
    """Subdivide at 1/2, ``depth`` times: the ``2**depth`` pieces, shape ``(2**depth, n+1, d)``.

    Piece k is the curve on ``[k / 2**depth, (k + 1) / 2**depth]`` (Štampar S2.5, fig. 12).
    The control polygons converge to the curve quadratically: the second differences of the
    pieces shrink by at least a factor 4 per step (Chang C3.T3.2, remarks 4 and 5).
    ``depth`` is at most :data:`MAX_SUBDIVISION_DEPTH`, and ``2**depth * (n + 1)**2 * d`` (the
    work, and the memory de Casteljau's levels take) at most :data:`MAX_SUBDIVISION_WORK`
    (:data:`MAX_EXACT_SUBDIVISION_WORK` for Fraction points); a larger request raises
    ``ValueError`` before anything is computed.

    >>> subdivide_repeatedly([[0, 0], [1, 1], [2, 0]], 1).tolist()
    [[[0.0, 0.0], [0.5, 0.5], [1.0, 0.5]], [[1.0, 0.5], [1.5, 0.5], [2.0, 0.0]]]
    """
    pts = _points(points)
    depth = _validate.nonnegative_int(depth, "depth")
    if depth > MAX_SUBDIVISION_DEPTH:
        raise ValueError(
            f"depth must be at most {MAX_SUBDIVISION_DEPTH} ({2**MAX_SUBDIVISION_DEPTH} pieces); got {depth}"
        )
    exact = pts.dtype == object
    n1, d = pts.shape
    _validate.result_size(
        2**depth * n1 * n1 * d, "depth", limit=MAX_EXACT_SUBDIVISION_WORK if exact else MAX_SUBDIVISION_WORK,
        what="de Casteljau values (2**depth (n+1)^2 d)",
    )
    half = Fraction(1, 2) if exact else 0.5
    if not exact:
        pts = pts.astype(float)
    pieces = pts[None]  # (pieces, n+1, d)
    for _ in range(depth):
        # all pieces at once: their coordinates side by side as one curve in R^(pieces * d)
        stacked = pieces.transpose(1, 0, 2).reshape(n1, -1)
        left, right = _split(stacked, half)
        m = pieces.shape[0]
        left = left.reshape(n1, m, d).transpose(1, 0, 2)
        right = right.reshape(n1, m, d).transpose(1, 0, 2)
        pieces = np.stack([left, right], axis=1).reshape(2 * m, n1, d)
    return pieces


def elevate(points, times: int = 1) -> np.ndarray:
    """Control points of the same curve written with degree ``n + times`` (Chang C3.4, Štampar S2.7).

    ``b*_i = i/(n+1) b_(i-1) + (1 - i/(n+1)) b_i``: each new point lies on an edge of the old
    polygon, so the new convex hull lies inside the old one. See :func:`cagd.bernstein.elevate`.

    >>> elevate([[0, 0], [3, 3], [6, 0]]).tolist()
    [[0.0, 0.0], [2.0, 2.0], [4.0, 2.0], [6.0, 0.0]]
    """
    return bernstein.elevate(_points(points), times)


# ---------------------------------------------------------------------------------------------
# Convex hulls and the intersection test (C3.3, C3.4, C3.T3.2 remark 5)
# ---------------------------------------------------------------------------------------------


def _cross(o, a, b):
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])


#: :func:`convex_hull` takes at most this many points (its monotone chain is a Python loop:
#: about two seconds for a million points that all lie on the hull).
MAX_HULL_POINTS = 1_000_000


def _drop_interior(pts: np.ndarray) -> np.ndarray:
    """Without the points strictly inside the quadrilateral of the extreme points (Akl-Toussaint).

    They are no hull vertices; dropping them at once leaves the monotone chain, a Python
    loop, only the points near the hull. ``pts`` are floats below 1 in size (scaled).
    """
    x, y = pts[:, 0], pts[:, 1]
    quad = pts[[np.argmin(x), np.argmin(y), np.argmax(x), np.argmax(y)]]  # counter-clockwise
    edge = np.roll(quad, -1, axis=0) - quad
    cross = edge[:, 0] * (y[:, None] - quad[:, 1]) - edge[:, 1] * (x[:, None] - quad[:, 0])
    return pts[~np.all(cross > 16 * np.finfo(float).eps, axis=1)]  # a margin for rounding


def convex_hull(points) -> np.ndarray:
    """Vertices of the convex hull of planar points, counter-clockwise, shape ``(k, 2)``.

    Andrew's monotone chain: sort the points by (x, y), build the lower and the upper chain,
    dropping every point that does not make a strict left turn. Starts at the point with the
    smallest x (then the smallest y); repeated and collinear points are not vertices. Two
    vertices when the points are collinear (the hull is a segment), one when they coincide.
    Fraction input gives an exact hull (of Fraction rows); float input is scaled by a power
    of two for the turn tests, so coordinates near 1e+-200 lose no vertex. At most
    :data:`MAX_HULL_POINTS` points (``ValueError`` above).

    >>> convex_hull([[0, 0], [2, 0], [1, 1], [2, 2], [0, 2], [1, 0]]).tolist()
    [[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]]
    """
    pts = _points(points, dimension=2, purpose="for a planar convex hull")
    _validate.result_size(pts.shape[0], "points", limit=MAX_HULL_POINTS, what="points")
    s = 1.0
    if pts.dtype == object:
        rows = sorted({(p[0], p[1]) for p in pts.tolist()})
    else:
        pts = pts.astype(float)
        s = _validate.power_of_two_scale(pts)
        pts = pts / s + 0.0  # exact; the cross products below neither overflow nor underflow (+ 0.0: no -0.0)
        pts = _drop_interior(pts)
        pts = pts[np.lexsort((pts[:, 1], pts[:, 0]))]  # sorted by (x, y)
        rows = pts[np.r_[True, np.any(pts[1:] != pts[:-1], axis=1)]].tolist()  # no repeats
    if len(rows) <= 2:
        return np.array(rows, dtype=pts.dtype).reshape(len(rows), 2) * s

    def chain(seq):
        out: list = []
        for p in seq:
            while len(out) >= 2 and _cross(out[-2], out[-1], p) <= 0:
                out.pop()
            out.append(p)
        return out

    lower, upper = chain(rows), chain(reversed(rows))
    hull = lower[:-1] + upper[:-1]
    return np.array(hull, dtype=pts.dtype) * s


def _axes(hull: np.ndarray) -> np.ndarray:
    """Edge directions and edge normals of a hull polygon, shape (m, 2) (a segment has one edge)."""
    k = hull.shape[0]
    if k < 2:
        return hull[:0]
    edges = np.roll(hull, -1, axis=0) - hull if k > 2 else hull[1:] - hull[:1]
    return np.concatenate([edges, np.stack([-edges[:, 1], edges[:, 0]], axis=1)])


def hulls_may_intersect(p, q) -> bool:
    """False only if the convex hulls of the two planar control polygons are disjoint.

    By the convex hull property (Chang C3.3) each curve lies in the hull of its control
    points, so ``False`` proves that the curves do not meet; ``True`` decides nothing
    (subdivide and test the pieces, Chang C3.T3.2 remark 5). Separating axis test: two
    convex polygons are disjoint iff their projections on the normal of some edge of one
    of them are disjoint intervals (the edge directions are tried too, for hulls that are
    segments or points). With floats, projections that are apart by no more than a few
    rounding errors count as touching, so touching hulls are never reported disjoint. Both
    polygons are scaled by one power of two first: the verdict holds near 1e+-200 too.
    The work grows as the square of the number of hull vertices: together at most
    :data:`MAX_HULL_VERTICES` (:data:`MAX_EXACT_HULL_VERTICES` for Fractions), ``ValueError``
    above.

    >>> hulls_may_intersect([[0, 0], [1, 1], [2, 0]], [[0, 2], [1, 1.5], [2, 2]])
    False
    >>> hulls_may_intersect([[0, 0], [1, 1], [2, 0]], [[0, 1], [1, 0], [2, 1]])
    True
    """
    p = _points(p, "p", dimension=2, purpose="for the planar hull test")
    q = _points(q, "q", dimension=2, purpose="for the planar hull test")
    exact = p.dtype == object and q.dtype == object
    if not exact:
        p, q = p.astype(float), q.astype(float)
        s = _validate.power_of_two_scale(np.vstack([p, q]))
        p, q = p / s, q / s  # the projections (products of coordinates) stay in range
    hp, hq = convex_hull(p), convex_hull(q)
    _validate.result_size(
        hp.shape[0] + hq.shape[0], "p and q", limit=MAX_EXACT_HULL_VERTICES if exact else MAX_HULL_VERTICES,
        what="hull vertices",
    )
    axes = np.concatenate([_axes(hp), _axes(hq)])
    if axes.shape[0] == 0:  # two single points
        axes = hq[:1] - hp[:1]
        if all(c == 0 for c in axes[0]):
            return True
    scale = 0.0 if exact else float(max(np.max(np.abs(hp)), np.max(np.abs(hq))))
    block = max(1, 2**20 // (hp.shape[0] + hq.shape[0]))  # axes at a time: about a million projections
    for lo in range(0, axes.shape[0], block):
        axis = axes[lo : lo + block].T
        sp, sq = hp @ axis, hq @ axis
        margin = 0 if exact else 16 * np.finfo(float).eps * scale * np.sum(np.abs(axis), axis=0)
        if np.any((sp.max(axis=0) + margin < sq.min(axis=0)) | (sq.max(axis=0) + margin < sp.min(axis=0))):
            return False
    return True


# ---------------------------------------------------------------------------------------------
# Intersecting two curves by shrinking hulls (C3.T3.2 remark 5)
# ---------------------------------------------------------------------------------------------

#: :func:`hull_intersection_pairs` keeps at most this many pairs of pieces at any depth.
MAX_HULL_PAIRS = 20_000


class HullPairs(NamedTuple):
    """The pairs of pieces that survive at one depth of :func:`hull_intersection_pairs`.

    Pair k is the piece ``p[k]`` of the first curve, on the parameter interval ``s[k]``, and
    the piece ``q[k]`` of the second, on ``t[k]``; their convex hulls may intersect.
    """

    p: np.ndarray  # (m, n + 1, 2)
    q: np.ndarray  # (m, n' + 1, 2)
    s: np.ndarray  # (m, 2): [start, end] of each piece of the first curve
    t: np.ndarray  # (m, 2)


def hull_intersection_pairs(p, q, depth: int) -> list[HullPairs]:
    """Locate the intersections of two planar curves by halving them and comparing hulls.

    Level 0 is the pair of whole curves if their hulls may intersect (:func:`hulls_may_intersect`),
    else nothing. Level k + 1 halves both pieces of every surviving pair of level k at the
    parameter 1/2 (:func:`subdivide`) and keeps those of the four new pairs whose hulls may
    intersect. By the convex hull property every intersection point P(s) = Q(t) lies in both
    hulls of a surviving pair with s and t in its intervals, at every level; the pieces have
    length ``2**-k`` in the parameter, so the surviving pairs close in on the intersections
    (Chang C3.T3.2, remark 5). Returns the levels 0, ..., ``depth``. Curves that overlap along
    an arc keep ever more pairs (they double with each halving): more than
    :data:`MAX_HULL_PAIRS` at a level raises ``ValueError``.

    >>> levels = hull_intersection_pairs([[0, 0], [1, 2], [2, 0]], [[0, 0.5], [2, 0.5]], 6)
    >>> [len(level.s) for level in levels]
    [1, 2, 2, 2, 2, 2, 2]
    >>> levels[6].s.mean(axis=1).round(2).tolist()   # the parabola meets y = 1/2 at s = 1/2 ± √2/4
    [0.15, 0.85]
    """
    p = _points(p, "p", dimension=2, purpose="for intersecting by hulls").astype(float)
    q = _points(q, "q", dimension=2, purpose="for intersecting by hulls").astype(float)
    depth = _validate.nonnegative_int(depth, "depth")
    if depth > MAX_SUBDIVISION_DEPTH:
        raise ValueError(f"depth must be at most {MAX_SUBDIVISION_DEPTH}; got {depth}")
    unit = np.array([0.0, 1.0])
    pairs = [(p, unit, q, unit)] if hulls_may_intersect(p, q) else []
    levels = []
    for k in range(depth + 1):
        if k:
            halved = []
            for a, s, b, t in pairs:
                sa, tb = s.mean(), t.mean()
                for pa, sp in zip(subdivide(a, 0.5), ([s[0], sa], [sa, s[1]])):
                    for qb, tq in zip(subdivide(b, 0.5), ([t[0], tb], [tb, t[1]])):
                        if hulls_may_intersect(pa, qb):
                            halved.append((pa, np.array(sp), qb, np.array(tq)))
            pairs = halved
        if len(pairs) > MAX_HULL_PAIRS:
            raise ValueError(f"more than {MAX_HULL_PAIRS} pairs of pieces survive at depth {k}: "
                             "do the curves overlap along an arc?")
        levels.append(HullPairs(
            np.array([a for a, _, _, _ in pairs]).reshape(len(pairs), *p.shape),
            np.array([b for _, _, b, _ in pairs]).reshape(len(pairs), *q.shape),
            np.array([s for _, s, _, _ in pairs]).reshape(len(pairs), 2),
            np.array([t for _, _, _, t in pairs]).reshape(len(pairs), 2)))
    return levels


# ---------------------------------------------------------------------------------------------
# Bézier's original form (C3.1)
# ---------------------------------------------------------------------------------------------


def bezier_basis(n: int, t) -> np.ndarray:
    """Bézier's basis ``f_i^n(t)``, i = 0..n, in the last axis: shape ``shape(t) + (n+1,)`` (Chang C3.1).

    ``f_0^n = 1`` and ``f_i^n = B_i^n + B_(i+1)^n + ... + B_n^n`` (Forrest 1972), so that
    ``sum_i a_i f_i^n(t) = sum_i b_i B_i^n(t)`` with the edge vectors ``a`` of
    :func:`to_edge_vectors`. Each ``f_i^n`` (i >= 1) rises from 0 at t = 0 to 1 at t = 1.
    The result holds at most :data:`MAX_BASIS_VALUES` numbers (``(n + 1) * size(t)``); a ``t``
    so far outside [0, 1] that the values overflow raises ``ValueError``.

    >>> bezier_basis(2, 0.5).tolist()        # 1, B_1 + B_2, B_2
    [1.0, 0.75, 0.25]
    """
    n = _validate.nonnegative_int(n, "n")
    t = _validate.parameters(t, "t")
    _validate.result_size((n + 1) * t.size, "n", limit=MAX_BASIS_VALUES, what="basis values ((n+1) size(t))")
    def tails():  # f_i = B_i + ... + B_n: sums from the right
        return np.cumsum(bernstein.basis(n, np.arange(n + 1), t[..., None])[..., ::-1], axis=-1)[..., ::-1]

    f = _validate.finite_result("n and t", tails)
    f[..., 0] = 1.0  # exactly, not the rounded sum of the B_i^n
    return f


def to_edge_vectors(points) -> np.ndarray:
    """Bézier's vectors ``a_0 = b_0``, ``a_i = b_i - b_(i-1)`` (the edges of the polygon), Chang C3.1.

    >>> to_edge_vectors([[0, 0], [1, 2], [3, 3]]).tolist()
    [[0.0, 0.0], [1.0, 2.0], [2.0, 1.0]]
    """
    pts = _points(points)
    if pts.dtype != object:
        pts = pts.astype(float)
    return _validate.finite_result("points", lambda: np.concatenate([pts[:1], np.diff(pts, axis=0)]))


def from_edge_vectors(a) -> np.ndarray:
    """Control points ``b_i = a_0 + a_1 + ... + a_i`` from Bézier's vectors (Forrest 1972), Chang C3.1.

    >>> from_edge_vectors([[0, 0], [1, 2], [2, 1]]).tolist()
    [[0.0, 0.0], [1.0, 2.0], [3.0, 3.0]]
    """
    vec = _points(a, "a")
    if vec.dtype != object:
        vec = vec.astype(float)
    return _validate.finite_result("a", lambda: np.cumsum(vec, axis=0))
