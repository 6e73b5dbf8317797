"""Shape of planar Bézier curves: convexity, inflections, cusps, loops (Chang C3.T3.3, C4.3).

Every function here wants planar control points, an array of shape ``(n + 1, 2)``.

*Convexity* (Chang C3.T3.3, Liu 1984). A curve arc is **convex** if it is a piece of the
boundary of a convex region; a control polygon ``b_0 ... b_n`` is convex if, closed by the
edge ``b_n b_0``, it is the boundary of a convex polygon. Liu's theorem: a convex control
polygon gives a convex curve. :func:`polygon_is_convex` decides the first exactly (for
Fraction input) from the turning angles of the closed polygon; :func:`curve_is_convex`
decides the second numerically, from the turning of sampled tangents.

*Singular points of a cubic.* With the forward differences ``a = Δb_0``, ``b = Δ²b_0``,
``c = Δ³b_0`` a cubic is ``P(t) = b_0 + 3a t + 3b t^2 + c t^3`` (the power form, Chang C2.7),
so ``P'(t) = 3 (a + 2b t + c t^2)`` and, writing ``x × y = x_1 y_2 - x_2 y_1``::

    P'(t) × P''(t) = 18 [ (b × c) t^2 + (a × c) t + (a × b) ]         (the cubic terms cancel)

This quadratic (:func:`inflection_quadratic`) gives the inflections (its simple roots), the
cusps (``P'(t) = 0`` forces a double root ``t = -(a × c) / (2 b × c)``) and, by the same
cross products, the double point of a loop (:func:`self_intersection`). For the quarter-circle
cubics of Chang C4.1, ``P0 = (1, 0), P1 = (1, λ), P2 = (λ, 1), P3 = (0, 1)``, it is
``-λ(3λ - 2) [t^2 - t + (λ - 1)/(3λ - 2)]``: inflections for 1 < λ < 2, a cusp at t = 1/2
for λ = 2 and a loop for λ > 2 (Chang C4.3).

Float control points are divided by a power of two (exactly) before any sign test, so every
verdict is the same for a copy scaled to coordinates near 1e+-200. Flags (``all_real``)
must be ``True`` or ``False`` and tolerances (``rtol``, ``atol``) finite reals >= 0.

>>> from cagd import planar
>>> planar.inflections([[1, 0], [1, 4/3], [4/3, 1], [0, 1]]).round(12).tolist()
[0.211324865405, 0.788675134595]
>>> planar.cusps([[1, 0], [1, 2], [2, 1], [0, 1]]).tolist()
[0.5]
>>> [round(v, 12) for v in planar.self_intersection([[1, 0], [1, 3], [3, 1], [0, 1]])]
[0.172673164646, 0.827326835354]
"""

from __future__ import annotations

import math
from fractions import Fraction

import numpy as np

from . import _validate, bernstein

__all__ = [
    "polygon_is_convex",
    "curve_is_convex",
    "inflection_quadratic",
    "inflections",
    "curvature_sign_changes",
    "cusps",
    "self_intersection",
]

_EPS = np.finfo(float).eps

#: The most samples :func:`curve_is_convex` takes (about a second of work).
MAX_SAMPLES = 1_000_000

#: The highest degree :func:`curvature_sign_changes` accepts: it finds the roots of a power
#: form of degree 2n - 3, ill-conditioned long before its coefficients leave the float range.
MAX_SIGN_CHANGE_DEGREE = 200


def _planar(points, purpose: str, exact: bool = True) -> tuple[np.ndarray, float]:
    """Planar control points divided by a power of two s (exactly), and s; Fractions are kept (s = 1).

    Every question asked here is scale-invariant, and the scaled coordinates have products
    that neither overflow nor underflow.
    """
    pts = _validate.control_points(points, "points", exact=True, dimension=2, purpose=purpose)
    if exact and pts.dtype == object:
        return pts, 1.0
    pts = pts.astype(float)
    s = _validate.power_of_two_scale(pts)
    return pts / s, s


def _cross2(u, v):
    return u[0] * v[1] - u[1] * v[0]


def _dot2(u, v):
    return u[0] * v[0] + u[1] * v[1]


def _norm(u) -> float:
    return math.hypot(float(u[0]), float(u[1]))


def _is_zero_vector(u) -> bool:
    return u[0] == 0 and u[1] == 0


def _turns(u: np.ndarray, v: np.ndarray, exact: bool, rtol: float):
    """How each row of u (shape (k, 2), nonzero) turns into the same row of v.

    Returns ``sign`` (+1 left, -1 right, 0 parallel), ``angle`` = |θ| in [0, π] and ``back``
    (parallel and opposite: θ = π). Parallel means a zero cross product: exactly (Fractions)
    or within ``rtol |u| |v|``. The signs of exact input are exact.
    """
    c = u[:, 0] * v[:, 1] - u[:, 1] * v[:, 0]
    d = u[:, 0] * v[:, 0] + u[:, 1] * v[:, 1]
    if exact:
        parallel = c == 0
        # atan2 only needs the ratio c : d; dividing by max(|c|, |d|) keeps both in float range
        big = [max(abs(x), abs(y)) for x, y in zip(c, d)]
        c = np.array([float(x / m) for x, m in zip(c, big)])
        d = np.array([float(y / m) for y, m in zip(d, big)])
    else:
        parallel = np.abs(c) <= rtol * np.hypot(u[:, 0], u[:, 1]) * np.hypot(v[:, 0], v[:, 1])
    sign = np.where(parallel, 0, np.sign(c))
    back = parallel & (d < 0)
    angle = np.where(parallel, np.where(back, math.pi, 0.0), np.abs(np.arctan2(c, d)))
    return sign, angle, back


def _turns_are_convex(sign, angle, back, back_allowed) -> bool:
    """One orientation for every turn (0 and π count for both), turning straight back only
    where allowed, and total turning 2π (once around)."""
    if np.any(sign > 0) and np.any(sign < 0):
        return False
    if np.any(back & ~back_allowed):
        return False
    return float(np.sum(angle)) < 3 * math.pi  # a closed polygon turning one way turns 2π k; convex iff k = 1


# ---------------------------------------------------------------------------------------------
# Convexity (C3.T3.3)
# ---------------------------------------------------------------------------------------------


def polygon_is_convex(points, *, rtol: float = 1e-12) -> bool:
    """Is the control polygon convex in the sense of Chang C3.T3.3?

    **Definition.** The polygon ``b_0 b_1 ... b_n`` is convex if, closed by the edge
    ``b_n b_0``, it is the boundary of a convex set traversed once. Computed on the closed
    polygon with its zero-length edges (repeated points) removed, from the turning angle
    ``θ_k`` in [-π, π] between each edge and the next; the polygon is convex iff

    1. all ``θ_k`` have one sign: it always turns the same way (0 is either sign, and so is
       π, where the next edge runs straight back);
    2. ``sum |θ_k| = 2π``: it goes around once (a polygon turning one way turns 2πk; k >= 2
       means it overlaps itself, like a pentagram);
    3. no edge folds back over the previous one at an inner vertex ``b_1 ... b_(n-1)``
       (``θ_k = π`` is allowed only at ``b_0`` and ``b_n``).

    Degenerate cases follow: a single point and a segment ``b_0 b_1`` are convex; collinear
    points are convex iff they are in monotone order along their line (the curve is then a
    segment traversed once). Two edges count as parallel when their cross product is at most
    ``rtol |e| |f|`` (exact comparison for Fraction input); ``rtol`` is a tolerance >= 0.

    >>> polygon_is_convex([[0, 0], [1, 2], [3, 2], [4, 0]])
    True
    >>> polygon_is_convex([[0, 0], [1, 2], [3, -2], [4, 0]])   # a zig-zag
    False
    """
    pts, _ = _planar(points, "for polygon convexity")
    rtol = _validate.tolerance(rtol, "rtol")
    n = pts.shape[0] - 1
    edges = np.roll(pts, -1, axis=0) - pts  # edge i runs from b_i to b_(i+1), b_(n+1) = b_0
    first = np.flatnonzero((edges[:, 0] != 0) | (edges[:, 1] != 0))  # first vertex of each real edge
    if first.size == 0:  # a single point
        return True
    e = edges[first]
    following = np.roll(first, -1)  # the turn from edge e to the next happens at its first vertex
    sign, angle, back = _turns(e, edges[following], pts.dtype == object, rtol)
    return _turns_are_convex(sign, angle, back, (following == 0) | (following == n))


def _end_tangents(pts: np.ndarray):
    """Directions of the curve at t = 0 and t = 1 (None for a constant curve).

    If ``b_0 = ... = b_(k-1) != b_k`` the first k - 1 derivatives vanish at 0 and
    ``P^(k)(0)`` is parallel to ``b_k - b_0``; likewise at t = 1.
    """
    start = next((p - pts[0] for p in pts[1:] if not _is_zero_vector(p - pts[0])), None)
    end = next((pts[-1] - p for p in pts[-2::-1] if not _is_zero_vector(pts[-1] - p)), None)
    return start, end


def _direction_angles(v: np.ndarray) -> np.ndarray:
    """Turning angles between consecutive rows of v (shape (m, 2))."""
    c = v[:-1, 0] * v[1:, 1] - v[:-1, 1] * v[1:, 0]
    d = np.sum(v[:-1] * v[1:], axis=1)
    return np.arctan2(c, d)


def curve_is_convex(points, samples: int = 256, *, atol: float = 1e-12) -> bool:
    """Is the planar curve ``P([0, 1])`` convex (a piece of the boundary of a convex region)?

    Decided numerically from tangent directions at ``samples + 1`` equally spaced parameters,
    refined by bisection wherever the tangent turns by more than π/2 between two of them. The
    arc is convex iff, closed by its chord ``P(1) P(0)``, it turns one way and once around:

    1. the signed curvature does not change sign: every turn of the tangent between two
       samples, and the two corner turns where the chord meets the arc, have one sign (turns
       below ``atol`` radians count as 0, a straight-back corner π as either sign);
    2. the curve has no cusp: the tangent never flips by π at one parameter (a flip that
       survives refinement down to an interval of 1e-12);
    3. the total turning of the closed curve is 2π (not 4π, 6π, ...).

    ``2 <= samples <=`` :data:`MAX_SAMPLES` (``ValueError`` above); ``atol`` is a tolerance >= 0.

    Curvature of one sign with total turning of the arc at most 2π alone is not enough: a
    spiral with turning 1.9π is locally convex, but its end lies inside the convex hull of
    the rest; the corner turns of condition 1 catch it. Like any sampling it may miss a pair
    of inflections closer together than the sample spacing; for cubics :func:`inflections`
    is exact.

    >>> curve_is_convex([[0, 0], [1, 2], [3, 2], [4, 0]])
    True
    >>> curve_is_convex([[0, 0], [1, 2], [3, -2], [4, 0]])   # an S-curve: it has an inflection
    False
    """
    pts, _ = _planar(points, "for curve convexity", exact=False)
    samples = _validate.nonnegative_int(samples, "samples")
    if samples < 2:
        raise ValueError(f"samples must be at least 2, got {samples}")
    _validate.result_size(samples, "samples", limit=MAX_SAMPLES, what="samples")
    atol = _validate.tolerance(atol, "atol")
    t0_dir, t1_dir = _end_tangents(pts)
    if t0_dir is None:  # a constant curve: a point
        return True
    h = bernstein.derivative(pts, 1)
    ts = np.linspace(0.0, 1.0, samples + 1)
    v = bernstein.evaluate(h, ts)
    v[0], v[-1] = t0_dir, t1_dir
    keep = np.any(v != 0, axis=1)
    ts, v = ts[keep], v[keep]
    for _ in range(80):
        delta = _direction_angles(v)
        bad = np.abs(delta) > math.pi / 2
        if not bad.any():
            break
        widths = np.diff(ts)[bad]
        if np.any(widths < 1e-12):
            return False  # the tangent flips at one parameter: a cusp
        lo = ts[:-1][bad]
        new_t = np.concatenate([lo + 0.381966 * widths, lo + 0.618034 * widths])
        new_v = bernstein.evaluate(h, new_t)
        nonzero = np.any(new_v != 0, axis=1)
        ts = np.concatenate([ts, new_t[nonzero]])
        v = np.concatenate([v, new_v[nonzero]])
        order = np.argsort(ts, kind="stable")
        ts, v = ts[order], v[order]
    else:  # pragma: no cover - refinement did not settle
        return False
    chord = pts[0] - pts[-1]
    if _is_zero_vector(chord):  # a closed curve: one corner where the ends meet
        sign, angle, back = _turns(np.array([t1_dir]), np.array([t0_dir]), False, 1e-12)
    else:
        sign, angle, back = _turns(np.array([t1_dir, chord]), np.array([chord, t0_dir]), False, 1e-12)
    sign = np.concatenate([np.sign(delta), sign])
    angle = np.concatenate([np.abs(delta), angle])
    back = np.concatenate([np.zeros(delta.shape, dtype=bool), back])  # the arc never turns back by π
    small = angle <= atol  # turns below atol count as 0
    sign, angle, back = np.where(small, 0, sign), np.where(small, 0.0, angle), back & ~small
    return _turns_are_convex(sign, angle, back, np.arange(sign.size) >= delta.size)


# ---------------------------------------------------------------------------------------------
# Singular points of planar cubics (C4.3)
# ---------------------------------------------------------------------------------------------


def _cubic_points(points, what: str) -> tuple[np.ndarray, float]:
    """Control points of a planar curve of degree <= 3 elevated to a cubic, shape (4, 2), and s.

    Fractions are kept (s = 1); floats are divided by a power of two s (see :func:`_planar`).
    """
    pts, s = _planar(points, f"for {what}")
    n = pts.shape[0] - 1
    if n > 3:
        raise ValueError(f"points must be those of a planar cubic (degree at most 3) for {what}; got degree {n}")
    return bernstein.elevate(pts, 3 - n), s


def _cubic_differences(points, what: str):
    """a = Δb_0, b = Δ²b_0, c = Δ³b_0 of :func:`_cubic_points`, whether they are exact, and s."""
    (b0, b1, b2, b3), s = _cubic_points(points, what)
    return b1 - b0, b2 - 2 * b1 + b0, b3 - 3 * b2 + 3 * b1 - b0, b0.dtype == object, s


def _negligible(x, u, v, exact: bool) -> bool:
    """Is the cross product x = u × v zero (exactly, or up to its rounding error)?"""
    if exact:
        return x == 0
    return abs(x) <= 8 * _EPS * _norm(u) * _norm(v)


def _coefficients(a, b, c, exact):
    A, B, C = _cross2(b, c), _cross2(a, c), _cross2(a, b)
    A = 0 if _negligible(A, b, c, exact) else A
    B = 0 if _negligible(B, a, c, exact) else B
    C = 0 if _negligible(C, a, b, exact) else C
    return A, B, C


def inflection_quadratic(points) -> np.ndarray:
    """Coefficients ``(A, B, C)`` with ``P'(t) × P''(t) = 18 (A t^2 + B t + C)`` for a planar cubic.

    ``A = b × c``, ``B = a × c``, ``C = a × b`` with ``a = Δb_0``, ``b = Δ²b_0``, ``c = Δ³b_0``
    (see the module docstring); a curve of lower degree is elevated to degree 3 first.
    Exact (Fractions) for Fraction input. The coefficients scale as the square of the
    coordinates: above the float range a ``ValueError`` says so (below it they round to 0;
    :func:`inflections` and the others decide on a scaled copy and are not affected).

    >>> inflection_quadratic([[1, 0], [1, 2], [2, 1], [0, 1]]).tolist()   # -2 (2t - 1)^2
    [-8.0, 8.0, -2.0]
    """
    a, b, c, exact, s = _cubic_differences(points, "the inflection quadratic")
    coefficients = np.array([_cross2(b, c), _cross2(a, c), _cross2(a, b)], dtype=object if exact else float)
    return coefficients if exact else _validate.finite_result("points", lambda: coefficients * s * s)  # those of points / s


def _in_domain(values, all_real: bool) -> np.ndarray:
    out = sorted(float(v) for v in values if all_real or 0 <= v <= 1)
    return np.array(out, dtype=float)


def inflections(points, *, all_real: bool = False) -> np.ndarray:
    """Parameters of the inflection points of a planar cubic: in [0, 1], or all real ones.

    The inflections are the simple real roots of ``A t^2 + B t + C`` (:func:`inflection_quadratic`),
    where the signed curvature changes sign. They are computed from the closed form, with
    the cancellation-free formula ``q = -(B + sign(B) sqrt(D))/2``, roots ``q/A`` and ``C/q``,
    ``D = B^2 - 4AC``. A double root (``D = 0``) is no inflection: the curvature touches 0
    without changing sign there, or the curve has a cusp (see :func:`cusps`). With floats, a
    ``D`` within rounding of 0 counts as 0, and so do coefficients within rounding of 0. A
    curve on a straight line (the quadratic vanishes identically) has no inflections: the
    result is empty. Sorted, as floats; the sign decisions are exact for Fraction input.

    >>> inflections([[0, 0], [1, 1], [2, -1], [3, 0]]).tolist()     # an S-curve
    [0.5]
    """
    all_real = _validate.flag(all_real, "all_real")
    a, b, c, exact, _ = _cubic_differences(points, "inflections")
    A, B, C = _coefficients(a, b, c, exact)
    if A == 0:
        return _in_domain([] if B == 0 else [Fraction(-C) / B if exact else -C / B], all_real)
    D = B * B - 4 * A * C
    if D <= 0 or (not exact and D <= 16 * _EPS * (B * B + 4 * abs(A * C))):
        return np.zeros(0)
    sq = math.sqrt(D) if not exact else math.sqrt(float(D))
    Bf, Af, Cf = float(B), float(A), float(C)
    q = -(Bf + math.copysign(sq, Bf)) / 2
    roots = [q / Af, Cf / q]
    return _in_domain(roots, all_real)


def curvature_sign_changes(points) -> np.ndarray:
    """Parameters in [0, 1] where the signed curvature of a planar Bézier curve of any degree
    changes sign (its inflections; :func:`inflections` gives them in closed form for cubics).

    They are the real roots of ``x'y'' - y'x''``, whose Bernstein coefficients are products of
    those of the derivatives (:func:`cagd.bernstein.multiply`), found as roots of the power form
    and kept where the sign really changes: a double root is a touch, not an inflection.
    Floats, sorted. The degree n is at most :data:`MAX_SIGN_CHANGE_DEGREE` (``ValueError`` above).

    >>> curvature_sign_changes([[0, 0], [1, 1], [2, -1], [3, 0]]).tolist()   # an S-curve
    [0.5]
    """
    b, _ = _planar(points, "curvature_sign_changes", exact=False)
    if b.shape[0] - 1 > MAX_SIGN_CHANGE_DEGREE:
        raise ValueError(
            f"points must be those of a curve of degree at most {MAX_SIGN_CHANGE_DEGREE} for "
            f"curvature_sign_changes (its power form has degree 2n - 3); got degree {b.shape[0] - 1}"
        )
    if b.shape[0] < 3:
        return np.zeros(0)  # a point or a segment has no curvature to change sign
    d1, d2 = bernstein.derivative(b, 1), bernstein.derivative(b, 2)
    cross = bernstein.multiply(d1[:, 0], d2[:, 1]) - bernstein.multiply(d1[:, 1], d2[:, 0])
    power = bernstein.to_power(cross)
    scale = np.abs(power).max()
    if scale == 0:
        return np.zeros(0)  # on a straight line
    power = np.polynomial.polynomial.polytrim(power, 1e-12 * scale)
    roots = np.polynomial.polynomial.polyroots(power) if len(power) > 1 else np.zeros(0)
    t = np.sort(roots.real[(np.abs(roots.imag) < 1e-9) & (roots.real >= 0) & (roots.real <= 1)])
    sides = bernstein.evaluate(cross, np.clip(np.stack([t - 1e-6, t + 1e-6]), 0, 1))
    return t[sides[0] * sides[1] < 0]


def cusps(points, *, all_real: bool = False, rtol: float = 1e-9) -> np.ndarray:
    """Parameters where ``P'(t) = 0`` for a planar cubic: in [0, 1], or all real ones.

    Crossing ``a + 2b t + c t^2 = 0`` (that is ``P'(t)/3 = 0``) with ``c`` gives
    ``a × c + 2t (b × c) = 0``: if ``b × c != 0`` the only candidate is
    ``t = -(a × c) / (2 b × c)``, kept if ``|P'(t)| <= rtol`` times the size of its terms
    (exactly 0 for Fraction input; ``rtol`` is a tolerance >= 0). If ``b × c = 0`` there is a
    cusp only when all the cross products vanish, i.e. the curve lies on a line; then the
    cusps are the real roots of the scalar quadratic ``P'(t) · u`` (u along the line), where
    the curve turns back. A constant curve (all points equal) has none. Sorted, as floats.

    >>> cusps([[0, 0], [1, 1], [0, 1], [1, 0]]).tolist()   # a cusp at t = 1/2
    [0.5]
    """
    a, b, c, exact, _ = _cubic_differences(points, "cusps")
    all_real = _validate.flag(all_real, "all_real")
    rtol = _validate.tolerance(rtol, "rtol")
    A, B, C = _coefficients(a, b, c, exact)
    if A != 0:
        t = Fraction(-B) / (2 * A) if exact else -B / (2 * A)
        residual = a + 2 * b * t + c * t * t
        if exact:
            ok = _is_zero_vector(residual)
        else:
            size = _norm(a) + 2 * _norm(b) * abs(t) + _norm(c) * t * t
            ok = _norm(residual) <= rtol * size
        return _in_domain([t] if ok else [], all_real)
    if B != 0 or C != 0:
        return np.zeros(0)
    # on a line: P'(t)/3 = (alpha + beta t + gamma t^2) u
    u = max((a, b, c), key=_norm)
    if _norm(u) == 0:
        return np.zeros(0)
    alpha, beta, gamma = _dot2(a, u), 2 * _dot2(b, u), _dot2(c, u)
    alpha, beta, gamma = float(alpha), float(beta), float(gamma)
    if gamma == 0 or abs(gamma) <= 8 * _EPS * _norm(c) * _norm(u):
        return _in_domain([] if beta == 0 else [-alpha / beta], all_real)
    D = beta * beta - 4 * alpha * gamma
    if D < 0:
        return np.zeros(0)
    q = -(beta + math.copysign(math.sqrt(D), beta)) / 2
    roots = {q / gamma} | ({alpha / q} if q != 0 else set())
    return _in_domain(roots, all_real)


def _double_point(points, what: str, tol: float = 0.0):
    """``(kind, u, disc)`` for the double point ``P(s) = P(t)`` of a planar cubic.

    The method of :func:`self_intersection`: ``u = s + t = -(a × c)/(b × c)`` and
    ``disc = (t - s)^2 = 4w - 3u^2``. ``kind`` is ``"none"`` (``b × c = 0``; u, disc None),
    ``"cusp"`` (disc = 0), ``"crunode"`` (disc > 0, a real double point) or ``"acnode"``
    (disc < 0). Zero is exact for Fractions; for floats a quantity counts as zero within its
    rounding error, and also within ``tol``: ``|3 b × c| <= tol (3|a| + 3|b| + |c|)^2`` (the
    cross product of the power coefficients 3b and c against their size) and
    ``|disc| <= tol (1 + u^2)``. u and disc are floats.
    """
    a, b, c, exact, _ = _cubic_differences(points, what)
    A, B, C = _coefficients(a, b, c, exact)
    if not exact and abs(3 * A) <= tol * (3 * _norm(a) + 3 * _norm(b) + _norm(c)) ** 2:
        A = 0
    if A == 0:
        return "none", None, None
    if exact:
        u, w = Fraction(-B) / A, 3 * Fraction(C) / A
    else:
        u, w = -B / A, 3 * C / A
    disc = 4 * w - 3 * u * u
    if exact:
        zero = disc == 0
    else:
        zero = abs(disc) <= 16 * _EPS * (4 * abs(w) + 3 * u * u) + tol * (1 + u * u)
    kind = "cusp" if zero else "crunode" if disc > 0 else "acnode"
    return kind, float(u), float(disc)


def self_intersection(points, *, all_real: bool = False):
    """The double point of a planar cubic: ``(s, t)`` with ``s < t`` and ``P(s) = P(t)``, or None.

    **Method.** In the power form ``P(t) = b_0 + 3a t + 3b t^2 + c t^3``,
    ``P(s) - P(t) = (s - t) [3a + 3b (s + t) + c (s^2 + st + t^2)]``. For ``s != t`` the
    bracket must vanish; with the symmetric functions ``u = s + t``, ``v = st`` and
    ``w = s^2 + st + t^2 = u^2 - v`` it is the *linear* system ``3b u + c w = -3a`` in
    (u, w). By Cramer's rule (cross products are the 2x2 determinants)::

        u = -(a × c) / (b × c),        w = 3 (a × b) / (b × c)

    and s, t are the roots of ``z^2 - u z + v``, ``v = u^2 - w``, real and distinct iff
    ``4w - 3u^2 > 0``. So a cubic with ``b × c != 0`` has at most one double point;
    ``4w - 3u^2 = 0`` is a cusp (s = t) and ``< 0`` no real double point. If ``b × c = 0``
    there is none, except on a line (all cross products 0), where the curve may run back over
    itself along whole intervals: no isolated double point, None as well.

    By default the pair is returned only if both parameters lie in [0, 1] (the curve
    *segment* has a loop); ``all_real=True`` returns it wherever it is. Floats; the decisions
    are exact for Fraction input.

    >>> s, t = self_intersection([[0, 0], [4, 4], [-2, 4], [2, 0]])   # u = 1, w = 0.9
    >>> round(s, 12), round(t, 12)                                    # (1 -+ sqrt(0.6)) / 2
    (0.112701665379, 0.887298334621)
    """
    all_real = _validate.flag(all_real, "all_real")
    kind, u, disc = _double_point(points, "self-intersection")
    if kind != "crunode":
        return None
    r = math.sqrt(disc)
    s, t = (u - r) / 2, (u + r) / 2
    if not all_real and not (0 <= s and t <= 1):
        return None
    return (s, t)
