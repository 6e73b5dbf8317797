"""Joining Bézier curves: geometric continuity (Chang C3.5) and Bézier splines (Štampar S4).

Two ways of asking that a curve ``P`` (control points ``p_0, ..., p_n``) continues smoothly
into a curve ``Q`` (control points ``q_0, ..., q_m``), both on ``0 <= t <= 1``:

**Geometric continuity** (Chang, Chapter 3 §5) asks only about the *shape* at the join.
Write ``a_n = p_n - p_(n-1)``, ``a_(n-1) = p_(n-1) - p_(n-2)`` for the last edges of P and
``a*_1 = q_1 - q_0``, ``a*_2 = q_2 - q_1`` for the first edges of Q.

* GC0, Chang (19): ``q_0 = p_n`` (the curves meet).
* GC1, Chang (20), (21): GC0 and a common tangent *direction*,
  ``Q'(0) = alpha P'(1)`` with ``alpha > 0``. With equal degrees this is Chang's
  ``a*_1 = alpha a_n``; for degrees n and m (``P'(1) = n a_n``, ``Q'(0) = m a*_1``)
  it reads ``q_1 = q_0 + alpha (n/m) (p_n - p_(n-1))``.
* GC2, Chang (22)-(24): GC1, the same osculating plane with the same binormal, and the same
  curvature. For equal degrees Chang finds ``a*_2 = -beta a_(n-1) + eta a_n`` with
  ``beta = alpha^2`` (23) and ``eta`` free. Equivalently ``Q''(0) = alpha^2 P''(1) + mu P'(1)``
  with ``mu`` free, which for degrees n and m gives

      q_2 = q_1 - alpha^2 n(n-1)/(m(m-1)) a_(n-1) + eta a_n,
      eta = alpha n/m + alpha^2 n(n-1)/(m(m-1)) + mu n/(m(m-1))   (any real number),

  which is (24) when m = n. Then ``Q' x Q'' = alpha^3 P' x P''``: the binormal keeps its
  direction and the curvature ``|P' x P''| / |P'|^3`` its value.

GC1 with ``alpha != 1`` is not C1: the direction of the tangent continues, its length does not.
C2 (with unit parameter intervals) is GC2 with ``alpha = 1`` and ``eta = 2`` (m = n).

**Splines** (Štampar, Section 4) are piecewise Bézier curves over knots
``u_0 < u_1 < ... < u_m``: segment ``i`` has control points ``p^(i)`` and lives on
``[u_i, u_(i+1)]`` with the local parameter ``t = (u - u_i) / Δu_i``, ``Δu_i = u_(i+1) - u_i``.
By the chain rule its k-th u-derivative is ``(Δu_i)^(-k) n!/(n-k)! sum_j Δ^k p^(i)_j B_j^(n-k)(t)``,
so the spline is C^r at ``u_(i+1)`` iff for k = 0, ..., r

    (Δu_i)^(-k) Δ^k p^(i)_(n-k) = (Δu_(i+1))^(-k) Δ^k p^(i+1)_0,

Štampar (4.1) for k = 0 (``p^(i+1)_0 = p^(i)_n``) and (4.2) for k = 1
(``(p_n - p_(n-1)) / Δu_0 = (q_1 - q_0) / Δu_1``: the joint divides ``p_(n-1) q_1`` in the
ratio ``Δu_0 : Δu_1``).

The C^r conditions fix the first r + 1 control points of the next segment, one new point per
order. They are *the first r + 1 control points of the previous polynomial piece itself,
restricted to the next interval*: the extended piece agrees with itself to every order, so its
restriction satisfies all the conditions, and they have only one solution. With
``rho = Δu_1 / Δu_0`` the next interval is ``1 <= t <= 1 + rho`` in the old local parameter,
and de Casteljau's algorithm run at ``t = 1 + rho`` (extrapolation, valid for every real t,
C3.T3.2, S2.6) delivers these points as the last point of each level:
``q_k = b^(k)_(n-k)(1 + rho) = (I + rho ∇)^k p_n = sum_j C(k, j) rho^j ∇^j p_n``, with the
backward differences ``∇ p_n = p_n - p_(n-1)``. For instance
``q_1 = p_n + rho (p_n - p_(n-1))`` and ``q_2 = p_n + 2 rho ∇p_n + rho^2 ∇^2 p_n``.

Fraction control points (with Fraction or integer parameters) stay exact in
:func:`gc0_join`, :func:`gc1_join`, :func:`gc2_join`, :func:`c1_next_point`,
:func:`cr_next_points` and :func:`parametric_continuity` (pass ``tol=0`` for an exact verdict).
The checks of :func:`join_continuity` and :func:`parametric_continuity` are made in a frame
scaled by a power of two (exact): their verdicts are the same for copies scaled to coordinates
near 1e+-200, and the lengths and curvatures they report scale with the curves.

>>> import numpy as np
>>> from cagd import splines
>>> p = np.array([[0.0, 0.0], [1.0, 1.0], [2.0, 1.0]])
>>> splines.gc1_join(p, alpha=2.0).tolist()          # q0 = p2, q1 = p2 + 2 (p2 - p1)
[[2.0, 1.0], [4.0, 1.0]]
>>> q = np.vstack([splines.gc2_join(p, alpha=2.0, eta=1.0, m=3), [[7.0, 3.0]]])
>>> report = splines.join_continuity(p, q)
>>> report.GC2, report.C1, round(report.alpha, 12), round(report.eta, 12)
(True, False, 2.0, 1.0)
"""

from __future__ import annotations

import math
import numbers
from dataclasses import dataclass
from fractions import Fraction

import numpy as np

from . import _validate, bernstein

__all__ = [
    "gc0_join",
    "gc1_join",
    "gc2_join",
    "join_continuity",
    "JoinReport",
    "c1_next_point",
    "cr_next_points",
    "parametric_continuity",
    "SplineContinuity",
    "evaluate_spline",
]


#: The most numbers :func:`parametric_continuity` reports: ``jumps`` has (joins) x (r + 1).
MAX_JUMPS = 10_000_000


# ---------------------------------------------------------------------------------------------
# Private checkers (the general ones are in cagd._validate)
# ---------------------------------------------------------------------------------------------


def _curve(value, name: str) -> np.ndarray:
    """Control points of a curve in R^d, d >= 2: shape (n+1, d); Fractions are kept."""
    arr = _validate.coefficients(value, name, exact=True)
    if arr.ndim != 2 or arr.shape[1] < 2:  # the only check beyond coefficients: d >= 2
        raise ValueError(
            f"{name} must be the control points of a curve, shape (n+1, d) with d >= 2 "
            f"(tangent, curvature and GC joins need a plane or space); got shape {arr.shape}"
        )
    return arr


def _exact_mode(points: np.ndarray, *numbers_) -> bool:
    """Exact arithmetic iff the points are Fractions/ints and so is every parameter."""
    return points.dtype == object and all(isinstance(v, numbers.Rational) for v in numbers_)


def _next_degree(m, n: int, minimum: int, what: str) -> int:
    m = n if m is None else _validate.nonnegative_int(m, "m")
    if m < minimum:
        raise ValueError(
            f"m (the degree of the next segment) must be at least {minimum} for a {what} join "
            f"(q_0, ..., q_{minimum} are constructed); got {m}"
        )
    return m


def _last_edge(p: np.ndarray, what: str) -> np.ndarray:
    if p.shape[0] < 2:
        raise ValueError(
            f"p must have degree n >= 1 (at least two control points) for a {what} join: "
            "a single point has no tangent"
        )
    edge = p[-1] - p[-2]
    if all(c == 0 for c in edge):
        raise ValueError(
            "p ends with a zero edge p_n - p_(n-1), so its end tangent n (p_n - p_(n-1)) is zero "
            f"and there is no direction for a {what} join to continue"
        )
    return edge


def _knots(knots) -> np.ndarray:
    """Knots u_0 < u_1 < ... < u_m (m >= 1), floats or exact numbers."""
    u = _validate.finite_array(knots, "knots", allow_object=True)
    if u.ndim != 1 or u.shape[0] < 2:
        raise ValueError(
            "knots must be a 1-D sequence u_0 < u_1 < ... < u_m with at least two knots; "
            f"got an array of shape {u.shape}"
        )
    bad = np.flatnonzero(~(u[1:] > u[:-1]))
    if bad.size:
        i = int(bad[0]) + 1
        raise ValueError(
            "knots must be strictly increasing (u_0 < u_1 < ... < u_m); "
            f"knots[{i}] = {u[i]} is not greater than knots[{i - 1}] = {u[i - 1]}"
        )
    with np.errstate(over="ignore"):
        overflow = u.dtype != object and not np.all(np.isfinite(np.diff(u)))
    if overflow:
        raise ValueError(
            "knots must have interval lengths u_(i+1) - u_i within the float range (about 1.8e308); "
            f"got knots from {u[0]} to {u[-1]}"
        )
    return u


def _segment_list(segments) -> list[np.ndarray]:
    if isinstance(segments, (str, bytes)):
        raise TypeError("segments must be a sequence of control-point arrays, got a string")
    try:
        items = list(segments)
    except TypeError:
        raise TypeError(
            f"segments must be a sequence of control-point arrays, got {type(segments).__name__}"
        ) from None
    if not items:
        raise ValueError("segments must hold at least one segment; got none")
    segs = [_validate.coefficients(s, f"segments[{i}]", exact=True) for i, s in enumerate(items)]
    first = segs[0]

    def describe(a: np.ndarray) -> str:
        return f"d = {a.shape[1]}" if a.ndim == 2 else "a scalar polynomial"

    for i, s in enumerate(segs[1:], start=1):
        if s.ndim != first.ndim or s.shape[1:] != first.shape[1:]:
            raise ValueError(
                f"all segments must have the same dimension: segments[{i}] has {describe(s)} "
                f"(shape {s.shape}) but segments[0] has {describe(first)} (shape {first.shape})"
            )
        if s.shape[0] != first.shape[0]:
            raise ValueError(
                f"all segments must have the same degree n: segments[{i}] has degree "
                f"{s.shape[0] - 1} but segments[0] has degree {first.shape[0] - 1}"
            )
    return segs


def _spline(segments, knots) -> tuple[list[np.ndarray], np.ndarray]:
    segs = _segment_list(segments)
    u = _knots(knots)
    if len(segs) != u.shape[0] - 1:
        raise ValueError(
            "a spline over the knots u_0 < ... < u_m has m = len(knots) - 1 segments; got "
            f"{u.shape[0]} knots (m = {u.shape[0] - 1}) and {len(segs)} segments"
        )
    return segs, u


def _norm(v: np.ndarray) -> float:
    return float(np.linalg.norm(v))


def _agree(a: np.ndarray, b: np.ndarray, tol: float, unit: float) -> bool:
    """|a - b| <= tol max(unit, |a|, |b|): relative, with ``unit`` the typical size."""
    return _norm(a - b) <= tol * max(unit, _norm(a), _norm(b))


# ---------------------------------------------------------------------------------------------
# Geometric joins (Chang C3.5)
# ---------------------------------------------------------------------------------------------


def gc0_join(p) -> np.ndarray:
    """The first control point ``q_0`` of a next segment joined GC0 to ``p``: Chang (19).

    ``q_0 = p_n``: the curves meet. Returns a point, shape ``(d,)``.

    >>> gc0_join([[0, 0], [1, 2], [3, 1]]).tolist()
    [3.0, 1.0]
    """
    p = _curve(p, "p")
    return p[-1].copy() if p.dtype == object else p[-1].astype(float)


def gc1_join(p, alpha, *, m: int | None = None) -> np.ndarray:
    """The first two control points ``(q_0, q_1)`` of a segment of degree m joined GC1 to ``p``.

    Chang (21) for m = n: ``q_0 = p_n``, ``q_1 = q_0 + alpha (p_n - p_(n-1))``. For any degree m
    of the next segment (default m = n) the condition is ``Q'(0) = alpha P'(1)``, that is

        q_1 = q_0 + alpha (n/m) (p_n - p_(n-1)),    alpha > 0.

    ``alpha`` scales the speed: the tangent *direction* continues (GC1) for every
    ``alpha > 0``; the derivative itself (C1) only for ``alpha = 1``. Returns shape ``(2, d)``.

    >>> gc1_join([[0, 0], [1, 0], [2, 1]], alpha=0.5).tolist()
    [[2.0, 1.0], [2.5, 1.5]]
    >>> gc1_join([[0, 0], [1, 0], [2, 1]], alpha=1, m=4).tolist()   # q_1 - q_0 = (2/4) a_n
    [[2.0, 1.0], [2.5, 1.5]]
    """
    p = _curve(p, "p")
    alpha = _validate.positive_number(alpha, "alpha", exact=True)
    n = p.shape[0] - 1
    a_n = _last_edge(p, "GC1")
    m = _next_degree(m, n, 1, "GC1")
    if _exact_mode(p, alpha):
        scale = alpha * Fraction(n, m)
    else:
        p, a_n, scale = p.astype(float), a_n.astype(float), float(alpha) * n / m
    q0 = p[-1]
    return _validate.finite_result("p and alpha", lambda: np.stack([q0, q0 + scale * a_n]))


def gc2_join(p, alpha, eta, *, m: int | None = None) -> np.ndarray:
    """The first three control points ``(q_0, q_1, q_2)`` of a segment joined GC2 to ``p``.

    Chang (24) for m = n: ``a*_1 = alpha a_n``, ``a*_2 = -alpha^2 a_(n-1) + eta a_n``, that is
    ``beta = alpha^2`` (23) with ``alpha > 0`` and a free real ``eta``, the component of the new
    edge along the tangent. For a next segment of any degree m >= 2 (default m = n), from
    ``Q'(0) = alpha P'(1)`` and ``Q''(0) = alpha^2 P''(1) + mu P'(1)``:

        q_0 = p_n,
        q_1 = q_0 + alpha (n/m) a_n,
        q_2 = q_1 - alpha^2 n(n-1)/(m(m-1)) a_(n-1) + eta a_n,

    with ``eta = alpha n/m + alpha^2 n(n-1)/(m(m-1)) + mu n/(m(m-1))``. Then
    ``Q'(0) x Q''(0) = alpha^3 P'(1) x P''(1)``: same binormal direction, same curvature.
    For n = 1 (P a segment, curvature 0) the ``a_(n-1)`` term is absent. The C2 join of two
    curves of equal degree is ``alpha = 1``, ``eta = 2``. Returns shape ``(3, d)``.

    >>> p = [[0, 0], [1, 1], [2, 1]]
    >>> gc2_join(p, alpha=1, eta=2).tolist()              # the C2 continuation
    [[2.0, 1.0], [3.0, 1.0], [4.0, 0.0]]
    """
    p = _curve(p, "p")
    alpha = _validate.positive_number(alpha, "alpha", exact=True)
    eta = _validate.real_number(eta, "eta", exact=True)
    n = p.shape[0] - 1
    a_n = _last_edge(p, "GC2")
    m = _next_degree(m, n, 2, "GC2")
    a_prev = p[-2] - p[-3] if n >= 2 else np.zeros_like(a_n)
    if _exact_mode(p, alpha, eta):
        first = alpha * Fraction(n, m)
        beta = alpha**2 * Fraction(n * (n - 1), m * (m - 1))
    else:
        p, a_n, a_prev = p.astype(float), a_n.astype(float), a_prev.astype(float)
        alpha, eta = float(alpha), float(eta)
        first = alpha * n / m
        beta = alpha * alpha * (n * (n - 1)) / (m * (m - 1))  # alpha**2 raises OverflowError for floats
    q0 = p[-1]

    def points():
        q1 = q0 + first * a_n
        return np.stack([q0, q1, q1 - beta * a_prev + eta * a_n])

    return _validate.finite_result("p, alpha and eta", points)


@dataclass(frozen=True)
class JoinReport:
    """What :func:`join_continuity` found at the join ``P(1) = Q(0)``.

    ``C0, C1, C2``: parametric continuity (derivatives with respect to the global parameter,
    ``P^(k)(1)/du0^k = Q^(k)(0)/du1^k``); ``GC1``: C0 and equal unit tangents (both
    nonzero); ``GC2``: GC1 and equal curvature vectors ``kappa N`` -- in the plane the same
    signed curvature, in space the same curvature and binormal (Chang's conditions (1), (2)).
    ``gap = |Q(0) - P(1)|``. ``tangent_*`` are unit tangents (None where the derivative is
    zero); ``curvature_*`` is signed in the plane (``det(P', P'')/|P'|^3``) and
    ``|P' x P''|/|P'|^3`` otherwise; ``binormal_*`` is the unit ``P' x P''`` in 3-D (None in
    other dimensions or where the curvature is zero). ``alpha = |Q'(0)|/|P'(1)|`` (the GC1
    parameter of (21) when GC1 holds); ``eta`` the free GC2 parameter of (24) in the form of
    :func:`gc2_join` (None unless GC2 holds and Q has degree >= 2).
    """

    C0: bool
    C1: bool
    C2: bool
    GC1: bool
    GC2: bool
    gap: float
    tangent_p: np.ndarray | None
    tangent_q: np.ndarray | None
    curvature_p: float | None
    curvature_q: float | None
    binormal_p: np.ndarray | None
    binormal_q: np.ndarray | None
    alpha: float | None
    eta: float | None


def _frame(d1: np.ndarray, d2: np.ndarray, tol: float):
    """Unit tangent, curvature, curvature vector and binormal from P' and P'' (floats)."""
    speed = _norm(d1)
    tangent = d1 / speed
    normal_part = d2 - np.dot(d2, tangent) * tangent
    kvector = normal_part / speed**2
    if d1.shape[0] == 2:
        curvature = float(d1[0] * d2[1] - d1[1] * d2[0]) / speed**3
    else:
        curvature = _norm(kvector)
    binormal = None
    if d1.shape[0] == 3:
        cross = np.cross(d1, d2)
        if _norm(cross) > tol * speed * _norm(d2):
            binormal = cross / _norm(cross)
    return tangent, curvature, kvector, binormal


def join_continuity(p, q, *, tol: float = 1e-9, du0=1.0, du1=1.0) -> JoinReport:
    """Which of C0, C1, C2, GC1, GC2 hold where ``P`` (control points p) ends and ``Q`` begins.

    ``P`` and ``Q`` may have different degrees; any dimension d >= 2. From
    ``P'(1) = n a_n``, ``P''(1) = n(n-1)(a_n - a_(n-1))``, ``Q'(0) = m a*_1``,
    ``Q''(0) = m(m-1)(a*_2 - a*_1)`` it computes the unit tangents, the curvatures
    (Chang's ``k = |P'(1) x P''(1)| / |P'(1)|^3``, signed in the plane) and in 3-D the
    binormals ``P'(1) x P''(1)`` on both sides. ``du0``, ``du1`` are the lengths of the
    parameter intervals of the two segments (they matter for C1, C2 only).

    Quantities are compared relatively: ``|a - b| <= tol max(s, |a|, |b|)``, with ``s`` the
    spread of the control points around the join (scaled to the quantity's units), and the
    unit tangents with ``|T_p - T_q| <= tol``. Computed for ``p / s``, ``q / s`` (s a power
    of two) with the intervals divided by the shorter one: ``gap`` and the curvatures are
    scaled back (by s and 1/s), the verdicts, tangents, binormals, alpha and eta need not be.

    >>> r = join_continuity([[0, 0], [1, 1], [2, 1]], [[2, 1], [3, 1], [4, 0]])
    >>> r.C2, r.GC2, r.curvature_p == r.curvature_q
    (True, True, True)
    >>> join_continuity([[0, 0], [1, 1], [2, 1]], [[2, 1], [4, 1], [5, 2]]).GC2   # GC1 only
    False
    """
    p = _curve(p, "p").astype(float)
    q = _curve(q, "q").astype(float)
    if p.shape[1] != q.shape[1]:
        raise ValueError(f"p and q must have the same dimension d; got {p.shape[1]} and {q.shape[1]}")
    tol = _validate.tolerance(tol)
    du0 = float(_validate.positive_number(du0, "du0"))
    du1 = float(_validate.positive_number(du1, "du1"))
    scale = _validate.power_of_two_scale(np.vstack([p, q]))
    p, q = p / scale, q / scale  # exact; products of coordinates stay in range
    n, m = p.shape[0] - 1, q.shape[0] - 1
    dp = [bernstein.derivative(p, k)[-1] for k in range(3)]
    dq = [bernstein.derivative(q, k)[0] for k in range(3)]
    spread = float(np.max(np.linalg.norm(np.vstack([p, q]) - p[-1], axis=1)))
    s = spread if spread > 0 else 1.0
    # P^(k)(1)/du0^k = Q^(k)(0)/du1^k, both sides times short^k: factors <= 1, no overflow
    w0, w1 = min(du0, du1) / du0, min(du0, du1) / du1

    gap = _norm(dq[0] - dp[0]) * scale
    c0 = _agree(dp[0], dq[0], tol, s)
    c1 = c0 and _agree(dp[1] * w0, dq[1] * w1, tol, s)
    c2 = c1 and _agree(dp[2] * w0**2, dq[2] * w1**2, tol, s)

    regular_p, regular_q = _norm(dp[1]) > tol * s, _norm(dq[1]) > tol * s
    tangent_p = tangent_q = curvature_p = curvature_q = binormal_p = binormal_q = None
    kvec_p = kvec_q = None
    if regular_p:
        tangent_p, curvature_p, kvec_p, binormal_p = _frame(dp[1], dp[2], tol)
        curvature_p /= scale
    if regular_q:
        tangent_q, curvature_q, kvec_q, binormal_q = _frame(dq[1], dq[2], tol)
        curvature_q /= scale
    gc1 = bool(c0 and regular_p and regular_q and _norm(tangent_p - tangent_q) <= tol)
    gc2 = bool(gc1 and _agree(kvec_p, kvec_q, tol, 1.0 / s))
    alpha = _norm(dq[1]) / _norm(dp[1]) if regular_p and regular_q else None
    eta = None
    if gc2 and m >= 2:
        a_n = p[-1] - p[-2]
        a_prev = p[-2] - p[-3] if n >= 2 else np.zeros_like(a_n)
        beta = alpha * alpha * (n * (n - 1)) / (m * (m - 1))
        eta = float(np.dot(q[2] - q[1] + beta * a_prev, a_n) / np.dot(a_n, a_n))
    return JoinReport(
        C0=bool(c0), C1=bool(c1), C2=bool(c2), GC1=gc1, GC2=gc2, gap=gap,
        tangent_p=tangent_p, tangent_q=tangent_q, curvature_p=curvature_p, curvature_q=curvature_q,
        binormal_p=binormal_p, binormal_q=binormal_q, alpha=alpha, eta=eta,
    )


# ---------------------------------------------------------------------------------------------
# Splines over knots (Štampar S4)
# ---------------------------------------------------------------------------------------------


def _ratio(p: np.ndarray, du0, du1):
    """rho = du1/du0 and the points in the arithmetic they call for (exact or float)."""
    du0 = _validate.positive_number(du0, "du0", exact=True)
    du1 = _validate.positive_number(du1, "du1", exact=True)
    if _exact_mode(p, du0, du1):
        return p, du1 / du0
    rho = float(du1) / float(du0)
    if not math.isfinite(rho) or rho == 0:
        raise ValueError(
            f"du1/du0 must be a ratio within the float range; got du0 = {du0!r}, du1 = {du1!r}"
        )
    return p.astype(float), rho


def c1_next_point(p, du0, du1) -> np.ndarray:
    """The point ``q_1`` that makes the next segment C1 over parameter intervals du0, du1.

    Štampar (4.2) with (4.1) ``q_0 = p_n``: ``(p_n - p_(n-1))/Δu_0 = (q_1 - q_0)/Δu_1``, so

        q_1 = p_n + (Δu_1/Δu_0) (p_n - p_(n-1)),

    and ``p_n`` divides the segment ``p_(n-1) q_1`` in the ratio ``Δu_0 : Δu_1``.
    Works for a scalar polynomial ``(n+1,)`` (returns a number in an array of shape ``()``)
    and for control points ``(n+1, d)`` (returns shape ``(d,)``).

    >>> c1_next_point([[0, 0], [1, 0], [2, 1]], du0=1, du1=2).tolist()
    [4.0, 3.0]
    """
    a = _validate.coefficients(p, "p", exact=True)
    if a.shape[0] < 2:
        raise ValueError("p must have degree n >= 1 (at least two control points) for a C1 join")
    a, rho = _ratio(a, du0, du1)
    return _validate.finite_result("p, du0 and du1", lambda: a[-1] + rho * (a[-1] - a[-2]))


def cr_next_points(p, du0, du1, r: int) -> np.ndarray:
    """The first ``r + 1`` control points ``q_0, ..., q_r`` of a next segment joined C^r to ``p``.

    ``p`` is the segment on an interval of length ``du0``; the next one has length ``du1`` and the
    same degree n, and ``0 <= r <= n``. The C^r conditions of Štampar S4,
    ``(Δu_0)^(-k) Δ^k p_(n-k) = (Δu_1)^(-k) Δ^k q_0`` for k <= r, are solved by restricting
    the polynomial of ``p`` to the next interval, ``1 <= t <= 1 + Δu_1/Δu_0``: de Casteljau
    at ``t = 1 + Δu_1/Δu_0`` (an extrapolation) gives ``q_k`` as the last point of level k,

        q_k = sum_(j <= k) C(k, j) rho^j ∇^j p_n,   rho = Δu_1/Δu_0,

    e.g. ``q_1 = p_n + rho ∇p_n`` (4.2) and ``q_2 = p_n + 2 rho ∇p_n + rho^2 ∇^2 p_n``.
    The points ``q_(r+1), ..., q_n`` remain free. With r = n the next segment is the same
    polynomial continued. Returns shape ``(r + 1,) + shape of a point``.

    >>> p = [[0, 0], [1, 2], [3, 2], [4, 0]]
    >>> cr_next_points(p, 1, 1, 2).tolist()                # uniform knots: q2 = p1 + 4 (p3 - p2)
    [[4.0, 0.0], [5.0, -2.0], [5.0, -6.0]]
    """
    a = _validate.coefficients(p, "p", exact=True)
    r = _validate.nonnegative_int(r, "r")
    n = a.shape[0] - 1
    if r > n:
        raise ValueError(
            f"r must be at most the degree n = {n} of p: the C^r conditions fix q_0, ..., q_r "
            f"and the next segment has only n + 1 = {n + 1} control points; got r = {r}"
        )
    a, rho = _ratio(a, du0, du1)
    # q_k = b^(k)_(n-k) depends on p_(n-k), ..., p_n only: de Casteljau on the last r + 1 points
    levels = _validate.finite_result("p, du0 and du1", lambda: bernstein.de_casteljau(a[n - r :], 1 + rho))
    return np.stack([levels[k][-1] for k in range(r + 1)])


def _float_or_inf(k: int) -> float:
    """A positive integer as a float, inf beyond the float range."""
    return float(k) if k.bit_length() <= 1023 else math.inf


def _largest(x: np.ndarray) -> np.ndarray:
    """Per join (the first axis), the largest |x| over the rest (exact for Fractions)."""
    return np.max(np.abs(x.reshape(x.shape[0], -1)), axis=1)


def _points_axes(w: np.ndarray, points: np.ndarray) -> np.ndarray:
    """One number per join, shaped to multiply the points of that join (axes 2 and beyond)."""
    return w.reshape(w.shape + (1,) * (points.ndim - 2))


def _unscaled_jumps(jump, factor, short, k: int, exact: bool):
    """``jump * factor / short**k``: back in the caller's units (inf beyond the float range)."""
    if exact:
        return jump * factor / short**k
    with np.errstate(over="ignore", under="ignore", divide="ignore", invalid="ignore"):
        return np.where(jump == 0, 0.0, jump * factor / short**k)


@dataclass(frozen=True)
class SplineContinuity:
    """The answer of :func:`parametric_continuity`.

    ``orders[j]`` is the largest k <= r such that the derivatives of orders 0, ..., k agree
    at the interior knot ``u_(j+1)`` (-1 if the spline is not even continuous there);
    ``jumps[j, k]`` is the largest coordinate of ``|S^(k)(u_(j+1)+) - S^(k)(u_(j+1)-)|``
    (exact numbers for exact input). ``holds`` says whether the spline is C^r everywhere.
    """

    r: int
    orders: np.ndarray
    jumps: np.ndarray

    @property
    def holds(self) -> bool:
        return bool(np.all(self.orders >= self.r))


def parametric_continuity(segments, knots, r: int, *, tol: float = 1e-9) -> SplineContinuity:
    """Check C^0, ..., C^r of a spline at each interior knot (Štampar S4).

    Segment i (control points ``segments[i]``, degree n) lives on ``[u_i, u_(i+1)]``; at
    ``u_(i+1)`` the k-th derivatives from the left and the right are
    ``(Δu_i)^(-k) n!/(n-k)! Δ^k p^(i)_(n-k)`` and ``(Δu_(i+1))^(-k) n!/(n-k)! Δ^k p^(i+1)_0``.
    They agree when their difference (largest coordinate) is at most
    ``tol max(s/Δu^k, |left|, |right|)``, ``s`` the spread of the two segments' control points
    around the joint and ``Δu`` the shorter interval. Fraction segments with Fraction (or
    integer) knots are compared exactly; ``tol=0`` asks for exact equality. Float segments
    are compared in a frame scaled by a power of two, so the verdicts hold for coordinates
    and knots near 1e+-200; a jump beyond the float range is reported as inf. ``jumps`` has
    one entry per interior knot and order: at most :data:`MAX_JUMPS` (``ValueError`` above).

    >>> p = [[0, 0], [1, 2], [3, 2], [4, 0]]
    >>> q = np.vstack([cr_next_points(p, 1, 2, 2), [[9.0, 1.0]]])
    >>> result = parametric_continuity([p, q], [0, 1, 3], r=3)
    >>> result.orders.tolist(), result.holds
    ([2], False)
    """
    segs, u = _spline(segments, knots)
    r = _validate.nonnegative_int(r, "r")
    tol = _validate.tolerance(tol)
    joins, n = len(segs) - 1, segs[0].shape[0] - 1
    _validate.result_size(joins * (r + 1), "r", limit=MAX_JUMPS, what="jumps (joins times r + 1)")
    exact = u.dtype == object and all(sg.dtype == object for sg in segs)
    segs = np.stack(segs)  # (segments, n + 1) + shape of a point: every join at once
    scale = 1
    if not exact:
        segs, u = segs.astype(float), u.astype(float)
        scale = _validate.power_of_two_scale(segs)
        segs = segs / scale  # exact; the verdicts are scale-invariant
    du = u[1:] - u[:-1]
    jumps = np.zeros((joins, r + 1), dtype=object if exact else float)
    orders = np.full(joins, r, dtype=int)
    broken = np.zeros(joins, dtype=bool)
    left, right = segs[:-1], segs[1:]
    spread = _largest(np.concatenate([left, right], axis=1) - left[:, -1:])
    # both sides times short^k / (n!/(n-k)!): the factors short/du are <= 1 (no overflow)
    short = np.minimum(du[:-1], du[1:])
    w_left, w_right = _points_axes(short / du[:-1], left), _points_axes(short / du[1:], right)
    for k in range(min(r, n) + 1):  # derivatives of order > n vanish on both sides: no jump
        factor = math.perm(n, k) if exact else _float_or_inf(math.perm(n, k))  # n!/(n-k)!, shared
        a, b = left[:, -1] * w_left**k, right[:, 0] * w_right**k  # left holds the k-th differences
        jump = _largest(a - b)
        size = np.maximum(np.maximum(spread / factor, _largest(a)), _largest(b))
        jumps[:, k] = _unscaled_jumps(jump, factor * scale, short, k, exact)
        fails = ~broken & (jump > tol * size)  # the first order that fails settles it
        orders[fails], broken = k - 1, broken | fails
        left, right = np.diff(left, axis=1), np.diff(right, axis=1)
    return SplineContinuity(r=r, orders=orders, jumps=jumps)


def evaluate_spline(segments, knots, u) -> np.ndarray:
    """Values of the spline at ``u``, vectorized: shape ``shape(u) + shape of a point``.

    ``u`` in ``[u_i, u_(i+1))`` is evaluated on segment i at ``t = (u - u_i)/Δu_i`` (an interior
    knot belongs to the segment on its right, ``u_m`` to the last one). Values outside
    ``[u_0, u_m]`` raise ``ValueError``: the spline is not defined there.

    >>> segs = [[[0, 0], [1, 1]], [[1, 1], [3, 1]]]
    >>> evaluate_spline(segs, [0, 1, 3], [0.5, 1.0, 2.0, 3.0]).tolist()
    [[0.5, 0.5], [1.0, 1.0], [2.0, 1.0], [3.0, 1.0]]
    """
    segs, knots = _spline(segments, knots)
    segs, knots = [s.astype(float) for s in segs], knots.astype(float)
    u = _validate.parameters(u, "u")
    outside = (u < knots[0]) | (u > knots[-1])
    if np.any(outside):
        bad = u[outside]
        more = f" (and {bad.size - 1} more)" if bad.size > 1 else ""
        raise ValueError(
            f"u must lie in [u_0, u_m] = [{knots[0]}, {knots[-1]}], where the spline is defined; "
            f"got u = {bad.flat[0]}{more} outside"
        )
    flat = u.reshape(-1)
    index = np.clip(np.searchsorted(knots, flat, side="right") - 1, 0, len(segs) - 1)
    t = (flat - knots[index]) / (knots[index + 1] - knots[index])
    # sum_j p^(i)_j B_j^n(t) for every u at once (t is in [0, 1]: a convex combination, stable),
    # in blocks of about a million numbers
    stacked, n = np.stack(segs), segs[0].shape[0] - 1
    out = np.empty(flat.shape + segs[0].shape[1:])
    block = max(1, 2**20 // stacked[0].size)
    for lo in range(0, flat.size, block):
        at = slice(lo, lo + block)
        weights = bernstein.basis(n, np.arange(n + 1), t[at, None])
        out[at] = np.einsum("kj,kj...->k...", weights, stacked[index[at]])
    return out.reshape(u.shape + segs[0].shape[1:])
