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


def _planar(points, purpose: str, exact: bool = True) -> np.ndarray:
    return _validate.control_points(points, "points", exact=exact, dimension=2, purpose=purpose)


def _cross2(u, v):
    return u[0] * v[1] - u[1] * v[0]


def _dot2(u, v):
    return u[0] * v[0] + u[1] * v[1]


def _norm(u) -> float:
    return math.hypot(float(u[0]), float(u[1]))


def _is_zero_vector(u) -> bool:
    return u[0] == 0 and u[1] == 0


def _turn(u, v, exact: bool, rtol: float) -> float:
    """Signed angle in [-π, π] turning direction u into direction v (both nonzero).

    Exactly 0 or π when u and v are parallel: exactly (Fractions) or within ``rtol |u| |v|``.
    """
    c, d = _cross2(u, v), _dot2(u, v)
    if c == 0 or (not exact and abs(c) <= rtol * _norm(u) * _norm(v)):
        return 0.0 if d > 0 else math.pi
    return math.atan2(float(c), float(d))


def _turns_are_convex(turns, reversal_allowed) -> bool:
    """One orientation for every turn (π counts for both) and total turning 2π (once around)."""
    positive = any(0 < t < math.pi for t in turns)
    negative = any(t < 0 and t > -math.pi for t in turns)
    if positive and negative:
        return False
    if any(abs(t) == math.pi and not ok for t, ok in zip(turns, reversal_allowed)):
        return False
    total = sum(abs(t) for t in turns)
    return total < 3 * math.pi  # a closed polygon turning one way turns 2π k; convex iff k = 1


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
    ``rtol |e| |f|`` (exact comparison for Fraction input).

    >>> polygon_is_convex([[0, 0], [1, 2], [3, 2], [4, 0]])
    True
    >>> polygon_is_convex([[0, 0], [1, 2], [3, -2], [4, 0]])   # a zig-zag
    False
    """
    pts = _planar(points, "for polygon convexity")
    exact = pts.dtype == object
    if not exact:
        pts = pts.astype(float)
    n = pts.shape[0] - 1
    rtol = float(_validate.real_number(rtol, "rtol"))
    if rtol < 0:
        raise ValueError(f"rtol must be >= 0, got {rtol}")
    vertices = list(pts)
    edges = []  # (edge vector, index of its first vertex)
    for i in range(n + 1):
        e = vertices[(i + 1) % (n + 1)] - vertices[i]
        if not _is_zero_vector(e):
            edges.append((e, i))
    if len(edges) == 0:  # a single point
        return True
    turns, allowed = [], []
    for k, (e, _) in enumerate(edges):
        f, start = edges[(k + 1) % len(edges)]
        turns.append(_turn(e, f, exact, rtol))
        allowed.append(start == 0 or start == n)  # the turn happens at the first vertex of f
    return _turns_are_convex(turns, allowed)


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
    pts = _planar(points, "for curve convexity").astype(float)
    samples = _validate.nonnegative_int(samples, "samples")
    if samples < 2:
        raise ValueError(f"samples must be at least 2, got {samples}")
    atol = float(_validate.real_number(atol, "atol"))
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
        corners = [_turn(t1_dir, t0_dir, False, 1e-12)]
    else:
        corners = [_turn(t1_dir, chord, False, 1e-12), _turn(chord, t0_dir, False, 1e-12)]
    arc = [0.0 if abs(x) <= atol else float(x) for x in delta]
    corners = [0.0 if abs(x) <= atol else x for x in corners]
    return _turns_are_convex(arc + corners, [False] * len(arc) + [True] * len(corners))


# ---------------------------------------------------------------------------------------------
# Singular points of planar cubics (C4.3)
# ---------------------------------------------------------------------------------------------


def _cubic_differences(points, what: str):
    """a = Δb_0, b = Δ²b_0, c = Δ³b_0 of a planar curve of degree <= 3 (elevated to 3)."""
    pts = _planar(points, f"for {what}")
    n = pts.shape[0] - 1
    if n > 3:
        raise ValueError(f"points must be those of a planar cubic (degree at most 3) for {what}; got degree {n}")
    exact = pts.dtype == object
    if not exact:
        pts = pts.astype(float)
    pts = bernstein.elevate(pts, 3 - n)
    b0, b1, b2, b3 = pts
    return b1 - b0, b2 - 2 * b1 + b0, b3 - 3 * b2 + 3 * b1 - b0, exact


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
    Exact (Fractions) for Fraction input.

    >>> inflection_quadratic([[1, 0], [1, 2], [2, 1], [0, 1]]).tolist()   # -2 (2t - 1)^2
    [-8.0, 8.0, -2.0]
    """
    a, b, c, exact = _cubic_differences(points, "the inflection quadratic")
    return np.array([_cross2(b, c), _cross2(a, c), _cross2(a, b)], dtype=object if exact else float)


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
    a, b, c, exact = _cubic_differences(points, "inflections")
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
    Floats, sorted.

    >>> curvature_sign_changes([[0, 0], [1, 1], [2, -1], [3, 0]]).tolist()   # an S-curve
    [0.5]
    """
    b = _planar(points, "curvature_sign_changes", exact=False).astype(float)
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
    (exactly 0 for Fraction input). If ``b × c = 0`` there is a cusp only when all the cross
    products vanish, i.e. the curve lies on a line; then the cusps are the real roots of the
    scalar quadratic ``P'(t) · u`` (u along the line), where the curve turns back. A constant
    curve (all points equal) has none. Sorted, as floats.

    >>> cusps([[0, 0], [1, 1], [0, 1], [1, 0]]).tolist()   # a cusp at t = 1/2
    [0.5]
    """
    a, b, c, exact = _cubic_differences(points, "cusps")
    rtol = float(_validate.real_number(rtol, "rtol"))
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
    a, b, c, exact = _cubic_differences(points, "self-intersection")
    A, B, C = _coefficients(a, b, c, exact)
    if A == 0:
        return None
    if exact:
        u = Fraction(-B) / A
        w = 3 * Fraction(C) / A
    else:
        u, w = -B / A, 3 * C / A
    disc = 4 * w - 3 * u * u
    if disc <= 0 or (not exact and disc <= 16 * _EPS * (4 * abs(w) + 3 * u * u)):
        return None
    r = math.sqrt(float(disc))
    uf = float(u)
    s, t = (uf - r) / 2, (uf + r) / 2
    if not all_real and not (0 <= s and t <= 1):
        return None
    return (s, t)
