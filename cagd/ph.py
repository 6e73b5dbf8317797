"""Planar Pythagorean-hodograph (PH) curves (S0, S0.1-S0.6).

A polynomial curve r(t) = (x(t), y(t)) is a *PH curve* when x'² + y'² = σ(t)² for a polynomial
σ, its *parametric speed* (Farouki & Sakkalis 1990). In the plane every such curve comes from
a complex *preimage* polynomial w(t) = u(t) + i v(t)::

    r'(t) = w(t)²,  i.e.  x' = u² − v²,  y' = 2uv,  σ = |w|² = u² + v²,

so that arc length, unit tangent and normal and the offsets r + d n are polynomial or rational
in t. Here w is a Bézier polynomial of degree m with complex control points
``w_k = a_k + i b_k``, given either as a complex array of shape ``(m+1,)`` or as real pairs,
an array of shape ``(m+1, 2)`` whose rows are ``(a_k, b_k)``; results are real pairs or real
arrays. The curve has odd degree n = 2m + 1 (cubics for m = 1, quintics for m = 2).
Fractions (pairs of Fractions: Gaussian rationals) stay exact in :func:`hodograph`,
:func:`control_points`, :func:`speed`, :func:`arc_length_polynomial` and :func:`length`.

The normal is the unit tangent turned clockwise, n = (y', −x')/σ, as in Farouki's book; the
curvature κ = (x'y'' − y'x'')/σ³ is positive where the curve turns left, and the offset
r + d n has a cusp where d κ = −1.

>>> import numpy as np
>>> from cagd import ph
>>> w = np.array([1 + 0j, 1 + 1j])               # a PH cubic
>>> ph.control_points(w).round(6).tolist()
[[0.0, 0.0], [0.333333, 0.0], [0.666667, 0.333333], [0.666667, 1.0]]
>>> ph.length(w)                                  # (σ0 + σ1 + σ2) / 3, exactly
1.3333333333333333
"""

from __future__ import annotations

import math
import numbers
from dataclasses import dataclass
from fractions import Fraction

import numpy as np

from . import _validate, bernstein, rational

__all__ = [
    "preimage_pairs",
    "hodograph",
    "control_points",
    "evaluate",
    "speed",
    "arc_length_polynomial",
    "arc_length",
    "length",
    "parameter_at_length",
    "quadrature_length",
    "unit_tangent",
    "unit_normal",
    "curvature",
    "tangent_angle",
    "offset",
    "offset_cusps",
    "cubic_polygon_conditions",
    "is_ph_cubic",
    "cubic_preimage",
    "tschirnhausen",
    "tschirnhausen_form",
    "TschirnhausenForm",
    "rotation_index",
    "bending_energy",
    "HermiteQuintic",
    "hermite_quintics",
    "good_hermite_quintic",
    "good_of",
]


# ---------------------------------------------------------------------------------------------
# Input: the preimage and points, complex or as real pairs
# ---------------------------------------------------------------------------------------------


def preimage_pairs(w, name: str = "w") -> np.ndarray:
    """The preimage's control points ``w_k = a_k + i b_k`` as real pairs, shape ``(m+1, 2)``.

    ``w`` is a complex array ``(m+1,)`` or real pairs ``(m+1, 2)`` (Fractions kept exactly).
    """
    if isinstance(w, (list, tuple)) and any(isinstance(z, (complex, np.complexfloating)) for z in w):
        if _validate._has_bool(w):  # complex() would read True as 1
            raise TypeError(f"{name} must contain numbers, got booleans")
        w = np.asarray(w, dtype=complex)
    if isinstance(w, np.ndarray) and w.dtype.kind == "c":
        if w.ndim != 1:
            raise ValueError(f"{name} must be complex control points of shape (m+1,); got shape {w.shape}")
        w = np.column_stack([w.real, w.imag])
    return _validate.control_points(w, name, exact=True, dimension=2,
                                    purpose="(the preimage w_k = a_k + i b_k as rows (a_k, b_k), "
                                            "or a complex array of shape (m+1,))")


def _point(value, name: str) -> np.ndarray:
    """A point of the plane: a pair (x, y) or a complex number (a real number x is x + 0i)."""
    if isinstance(value, (complex, np.complexfloating)):
        value = [value.real, value.imag]
    elif isinstance(value, numbers.Real) and not isinstance(value, (bool, np.bool_)):
        value = [value, 0 * value]
    arr = _validate.finite_array(value, name, allow_object=True)
    if arr.shape != (2,):
        raise ValueError(f"{name} must be a point (x, y) of the plane or a complex number; got shape {arr.shape}")
    return arr


def _complex(value, name: str) -> complex:
    """A point of the plane as a float complex number."""
    p = _point(value, name).astype(float)
    return complex(p[0], p[1])


def _is_exact(a: np.ndarray) -> bool:
    return a.dtype == object


def _parts(w: np.ndarray):
    return w[:, 0], w[:, 1]


def _in_range(names: str, compute):
    """``compute()``, its float overflow refused by the names of *this* function's inputs.

    Overflow inside a helper (a Bernstein product, say) would name the helper's arguments;
    the reader called with ``names``, so the message names those.
    """
    try:
        return _validate.finite_result(names, compute)
    except ValueError as error:
        if "overflow" in str(error) and not str(error).startswith(names + ":"):
            raise ValueError(f"{names}: the result overflows the float range "
                             "(values beyond about 1.8e308)") from None
        raise


def _scaled(w: np.ndarray):
    """``(w / s, s)`` with s a power of two and max |w / s| in [1, 2): exact, no overflow in squares."""
    s = _validate.power_of_two_scale(w.astype(float))
    return w.astype(float) / s, s


# ---------------------------------------------------------------------------------------------
# S0.1-S0.3: hodograph, control points, speed
# ---------------------------------------------------------------------------------------------


def hodograph(w) -> np.ndarray:
    """Bernstein coefficients ``(2m+1, 2)`` of the hodograph r' = w² (S0.1).

    For m = 1 they are ``(w0², w0 w1, w1²)`` (S0.2), for m = 2
    ``(w0², w0 w1, (2 w1² + w0 w2)/3, w1 w2, w2²)`` (S0.3), as real pairs.
    """
    w = preimage_pairs(w)
    u, v = _parts(w)

    def compute():
        uu, vv, uv = bernstein.multiply(u, u), bernstein.multiply(v, v), bernstein.multiply(u, v)
        return np.column_stack([uu - vv, uv + uv])

    return _in_range("w", compute)


def control_points(w, p0=None) -> np.ndarray:
    """The PH curve's Bézier control points ``(2m+2, 2)``: p_(k+1) = p_k + h_k / (2m+1) (S0.2, S0.3).

    ``h_k`` are the hodograph's coefficients (:func:`hodograph`) and ``p0`` the start point
    (default the origin, exact when w is).
    """
    h = hodograph(w)
    start = np.array([0 * h[0, 0]] * 2, dtype=h.dtype) if p0 is None else _point(p0, "p0")
    n = h.shape[0]  # the curve's degree 2m + 1
    step = Fraction(1, n) if _is_exact(h) or _is_exact(start) else 1.0 / n
    points = np.empty((n + 1, 2), dtype=object if _is_exact(h) or _is_exact(start) else float)

    def compute():
        points[0] = start
        for k in range(n):
            points[k + 1] = points[k] + step * h[k]
        return points

    return _in_range("w" if p0 is None else "w and p0", compute)


def evaluate(w, t, p0=None) -> np.ndarray:
    """Points r(t) of the PH curve, shape ``t.shape + (2,)``."""
    points, t = control_points(w, p0), _validate.parameters(t, "t")
    return _in_range("w, t and p0", lambda: bernstein.evaluate(points, t))


def speed(w) -> np.ndarray:
    """Bernstein coefficients ``(2m+1,)`` of the parametric speed σ = |w|² = u² + v² (S0.4)."""
    u, v = _parts(preimage_pairs(w))
    return _in_range("w", lambda: bernstein.multiply(u, u) + bernstein.multiply(v, v))


def arc_length_polynomial(w) -> np.ndarray:
    """Bernstein coefficients ``(2m+2,)`` of the arc length s(t) = ∫_0^t σ (S0.4).

    ``s_0 = 0`` and ``s_(k+1) = s_k + σ_k / (2m+1)``: cumulative sums of σ's coefficients.
    """
    sigma = speed(w)
    n = sigma.shape[0]
    step = Fraction(1, n) if _is_exact(sigma) else 1.0 / n
    out = np.empty(n + 1, dtype=sigma.dtype)
    out[0] = 0 * sigma[0]

    def compute():
        for k in range(n):
            out[k + 1] = out[k] + step * sigma[k]
        return out

    return _in_range("w", compute)


def arc_length(w, t) -> np.ndarray:
    """The exact arc length s(t) from r(0) to r(t) (negative for t < 0)."""
    coef, t = arc_length_polynomial(w), _validate.parameters(t, "t")
    return _in_range("w and t", lambda: bernstein.evaluate(coef, t))


def length(w):
    """The total length ``(σ_0 + ... + σ_(n-1)) / n`` of the curve on [0, 1], n = 2m + 1 (S0.4)."""
    s = arc_length_polynomial(w)
    return s[-1] if _is_exact(s) else float(s[-1])


def parameter_at_length(w, s) -> np.ndarray:
    """The parameters t in [0, 1] with s(t) = s, for arc lengths 0 <= s <= :func:`length`.

    s(t) increases (σ >= 0), so bisection on the exact polynomial converges; 60 halvings
    reach the float resolution of t.
    """
    coef = arc_length_polynomial(w).astype(float)
    total = float(coef[-1])
    s = _validate.parameters(s, "s")
    if np.any(s < 0) or np.any(s > total * (1 + 1e-12)):
        raise ValueError(f"s must lie in [0, length] = [0, {total!r}]; got values from {s.min()!r} to {s.max()!r}")
    lo, hi = np.zeros_like(s), np.ones_like(s)
    for _ in range(60):
        mid = (lo + hi) / 2
        below = bernstein.evaluate(coef, mid) < s
        lo, hi = np.where(below, mid, lo), np.where(below, hi, mid)
    return (lo + hi) / 2


def quadrature_length(points, nodes: int = 20) -> float:
    """The length of an *ordinary* Bézier curve by Gauss–Legendre quadrature of |r'| on [0, 1].

    For comparison with :func:`length` (S0.4): |r'| is the square root of a polynomial, so no
    finite rule is exact unless the curve is PH; a rule with ``nodes`` nodes integrates
    polynomials of degree 2 nodes − 1 exactly, so it is exact for σ of a PH curve once
    2 nodes − 1 >= 2m.
    """
    pts = _validate.control_points(points, "points")
    nodes = _validate.nonnegative_int(nodes, "nodes")
    if nodes == 0:
        raise ValueError("nodes must be at least 1")
    _validate.result_size(nodes * pts.size, "nodes")
    x, weights = np.polynomial.legendre.leggauss(nodes)
    derivative = bernstein.evaluate(np.diff(pts, axis=0) * (pts.shape[0] - 1), (x + 1) / 2) \
        if pts.shape[0] > 1 else np.zeros((nodes, pts.shape[1]))
    return float(np.sum(weights * np.linalg.norm(derivative, axis=-1)) / 2)


def _w_values(w: np.ndarray, t: np.ndarray):
    """u, v, u', v' at t (float)."""
    wf = w.astype(float)
    value = bernstein.evaluate(wf, t)
    d = bernstein.derivative(wf) if wf.shape[0] > 1 else np.zeros((1, 2))
    dvalue = bernstein.evaluate(d, t)
    return value[..., 0], value[..., 1], dvalue[..., 0], dvalue[..., 1]


def _nonzero_speed(sigma, t, what: str):
    if np.any(sigma == 0):
        bad = np.ravel(t)[np.flatnonzero(np.ravel(sigma) == 0)[0]] if np.ndim(t) else t
        raise ValueError(f"w vanishes at t = {float(bad)!r}: the curve stops there and has no {what}")


def unit_tangent(w, t) -> np.ndarray:
    """The unit tangent r'/σ = (u² − v², 2uv)/(u² + v²), shape ``t.shape + (2,)``."""
    w, _ = _scaled(preimage_pairs(w))  # the tangent does not change when w is scaled
    t = _validate.parameters(t, "t")
    u, v, _, _ = _in_range("w and t", lambda: _w_values(w, t))
    sigma = u * u + v * v
    _nonzero_speed(sigma, t, "tangent")
    return _in_range("w and t", lambda: np.stack([(u * u - v * v) / sigma, 2 * u * v / sigma], axis=-1))


def unit_normal(w, t) -> np.ndarray:
    """The unit normal n = (y', −x')/σ (the tangent turned clockwise), shape ``t.shape + (2,)`` (S0.5)."""
    tangent = unit_tangent(w, t)
    return np.stack([tangent[..., 1], -tangent[..., 0]], axis=-1)


def curvature(w, t) -> np.ndarray:
    """Signed curvature κ = (x'y'' − y'x'')/σ³ = 2(u v' − v u')/σ² (r'' = 2 w w')."""
    w, scale = _scaled(preimage_pairs(w))  # κ of w is κ of w / s divided by s²
    t = _validate.parameters(t, "t")
    u, v, du, dv = _in_range("w and t", lambda: _w_values(w, t))
    sigma = u * u + v * v
    _nonzero_speed(sigma, t, "curvature")
    return _in_range("w and t", lambda: 2 * (u * dv - v * du) / sigma**2 / scale / scale)


def tangent_angle(w, t) -> np.ndarray:
    """The angle θ(t) = 2 arg w(t) of the tangent, continuous in t (S0.6), for 1-D ``t``.

    The branch starts at the principal argument at min(t) and follows θ continuously: it is
    unwrapped on the given t together with a grid of 4001 points over [min t, max t], fine
    enough that consecutive samples never differ by π. ``ValueError`` if w vanishes there.
    """
    w, _ = _scaled(preimage_pairs(w))
    t = _validate.parameters(t, "t")
    if t.ndim != 1 or t.size == 0:
        raise ValueError(f"t must be a 1-D array of parameters; got shape {t.shape}")
    grid = np.union1d(t, np.linspace(t.min(), t.max(), 4001))
    z = _in_range("w and t", lambda: bernstein.evaluate(w, grid))
    _nonzero_speed(z[:, 0] ** 2 + z[:, 1] ** 2, grid, "tangent angle")
    theta = 2 * np.unwrap(np.arctan2(z[:, 1], z[:, 0]))
    return theta[np.searchsorted(grid, t)]


# ---------------------------------------------------------------------------------------------
# S0.5: offsets
# ---------------------------------------------------------------------------------------------


def _sigma_zeros(w: np.ndarray) -> list[float]:
    """Parameters in [0, 1] where w (so σ) vanishes: common real roots of u and v."""
    u, v = (bernstein.to_power(c.astype(float)) for c in _parts(w))
    zeros = []
    for root in np.roots(u[::-1]) if np.any(u[1:]) else ([] if u[0] else [0.5]):
        if abs(root.imag) < 1e-9 and -1e-12 <= root.real <= 1 + 1e-12:
            t = float(root.real)
            if abs(np.polyval(v[::-1], t)) <= 1e-9 * max(1.0, np.abs(v).max()):
                zeros.append(t)
    return zeros


def offset(w, d, p0=(0.0, 0.0)) -> rational.RationalCurve:
    """The offset r + d n at distance ``d`` as a rational Bézier curve of degree 4m + 1 (S0.5).

    r + d n = (σ r + d (y', −x')) / σ: numerator and denominator are polynomials, so the
    homogeneous control points are ``(σ r + d (y', −x'), σ)`` in Bernstein form (products by
    :func:`cagd.bernstein.multiply`, degrees matched by elevation). The weights are σ's
    coefficients elevated to degree 4m + 1; when some are not positive (σ > 0 on [0, 1] but
    a coefficient is negative), the curve is elevated further until every weight is positive,
    so :mod:`cagd.rational` can evaluate and subdivide it. A preimage that vanishes on
    [0, 1] (a cusp of r) has no offset there: ``ValueError``.
    """
    w = preimage_pairs(w).astype(float)
    d = _validate.real_number(d, "d")
    start = _point(p0, "p0").astype(float)
    zeros = _sigma_zeros(_scaled(w)[0])
    if zeros:
        raise ValueError(f"w vanishes at t = {zeros[0]!r}: the curve has a cusp there and its offset "
                         "is not defined (the normal jumps)")
    m = w.shape[0] - 1

    def homogeneous():
        r = control_points(w, start)  # degree 2m + 1
        sigma = speed(w)  # degree 2m
        h = hodograph(w)  # degree 2m
        normal = np.column_stack([h[:, 1], -h[:, 0]])
        numerator = bernstein.multiply(sigma, r) + d * bernstein.elevate(normal, 2 * m + 1)
        denominator = bernstein.elevate(sigma, 2 * m + 1)
        return np.column_stack([numerator, denominator])

    hom = _in_range("w, d and p0", homogeneous)
    for _ in range(400):
        if np.all(hom[:, -1] > 0):
            return rational.RationalCurve(hom)
        hom = bernstein.elevate(hom, max(1, hom.shape[0] // 2))
    raise ValueError("w: σ is too close to zero on [0, 1] for positive weights of the offset")


def offset_cusps(w, d) -> np.ndarray:
    """Parameters t in [0, 1] where the offset r + d n has a cusp: d κ(t) = −1 (S0.5).

    There the offset's derivative σ (1 + d κ) r'/σ vanishes: the distance d reaches the radius
    of curvature 1/|κ| on the side toward the centre of curvature. With κ = 2q/σ²,
    q = u v' − v u', the cusps are the roots in [0, 1] of σ² + 2 d q (a polynomial).
    """
    w = preimage_pairs(w).astype(float)
    d = _validate.real_number(d, "d")
    if d == 0:
        return np.zeros(0)
    u, v = _parts(w)
    if w.shape[0] == 1:
        return np.zeros(0)  # a straight line: κ = 0
    def polynomial():
        du, dv = bernstein.derivative(u), bernstein.derivative(v)
        q = bernstein.multiply(u, dv) - bernstein.multiply(v, du)  # degree 2m - 1
        sigma = speed(w)
        s2 = bernstein.multiply(sigma, sigma)  # degree 4m
        return s2 + 2 * d * bernstein.elevate(q, s2.shape[0] - q.shape[0])

    f = _in_range("w and d", polynomial)
    power = bernstein.to_power(f)
    roots = np.roots(np.trim_zeros(power[::-1], "f"))
    scale = np.abs(power).max()
    out = sorted({round(float(r.real), 12) for r in roots
                  if abs(r.imag) < 1e-7 and -1e-9 <= r.real <= 1 + 1e-9})
    return np.clip(np.array([t for t in out if abs(bernstein.evaluate(f, t)) <= 1e-7 * scale]), 0, 1)


# ---------------------------------------------------------------------------------------------
# S0.2: PH cubics from their control polygon, Tschirnhausen's cubic
# ---------------------------------------------------------------------------------------------


def _cubic(points) -> np.ndarray:
    p = _validate.control_points(points, "points", dimension=2, purpose="for a planar cubic")
    if p.shape[0] != 4:
        raise ValueError(f"points must be the 4 control points of a cubic, shape (4, 2); got shape {p.shape}")
    return p


def cubic_polygon_conditions(points) -> tuple[float, float, float, float, float]:
    """The leg lengths L1, L2, L3 of a cubic's control polygon and its turning angles θ1, θ2.

    θ1 is the signed angle from the first leg to the second, θ2 from the second to the third
    (in (−π, π]; 0 where a leg is zero). A cubic is PH iff L2 = √(L1 L3) and θ1 = θ2 (S0.2).
    """
    p = _cubic(points)
    legs = np.diff(p, axis=0)
    L1, L2, L3 = (float(math.hypot(*e)) for e in legs)

    def turn(a, b):
        if not (np.any(a) and np.any(b)):
            return 0.0
        return float(math.atan2(a[0] * b[1] - a[1] * b[0], a[0] * b[0] + a[1] * b[1]))

    return L1, L2, L3, turn(legs[0], legs[1]), turn(legs[1], legs[2])


def is_ph_cubic(points, *, rtol: float = 1e-9) -> bool:
    """True iff the cubic of these control points is a PH curve (S0.2).

    The test: L2² = L1 L3 and, unless a leg is zero, equal turning angles θ1 = θ2 (with a zero
    middle leg the first or the last must be zero too), each within ``rtol`` relative to the
    polygon's size.
    """
    rtol = _validate.tolerance(rtol, "rtol")
    L1, L2, L3, t1, t2 = cubic_polygon_conditions(points)
    size = max(L1, L2, L3)
    if size == 0:
        return True  # a point: r' = 0 = 0²
    if abs(L2 * L2 - L1 * L3) > rtol * size * size:
        return False
    if min(L1, L2, L3) <= rtol * size:
        return L2 <= rtol * size  # then L1 or L3 is zero too: w = w1 t or w0 (1 - t)
    diff = (t1 - t2 + math.pi) % (2 * math.pi) - math.pi
    return abs(diff) <= rtol * 10


def cubic_preimage(points, *, rtol: float = 1e-9) -> np.ndarray:
    """The preimage (w0, w1) as real pairs ``(2, 2)`` of a PH cubic given by its control points.

    w0 = √(3 Δp0) (the principal root; −w gives the same curve), and w1 = 3 Δp1 / w0, or
    w1 = √(3 Δp2) when w0 = 0. ``ValueError`` when the polygon fails :func:`is_ph_cubic`.
    """
    p = _cubic(points)
    if not is_ph_cubic(p, rtol=rtol):
        L1, L2, L3, t1, t2 = cubic_polygon_conditions(p)
        raise ValueError(f"points are not the control polygon of a PH cubic: L2 = {L2!r}, √(L1 L3) = "
                         f"{math.sqrt(L1 * L3)!r}, θ1 = {t1!r}, θ2 = {t2!r}")
    h = [3 * complex(*e) for e in np.diff(p, axis=0)]
    w0 = np.sqrt(h[0])
    w1 = h[1] / w0 if w0 != 0 else np.sqrt(h[2])
    return np.array([[w0.real, w0.imag], [w1.real, w1.imag]])


def tschirnhausen(s) -> np.ndarray:
    """Tschirnhausen's cubic T(s) = (s³/3 − s, s²), shape ``s.shape + (2,)``.

    Its hodograph (s² − 1, 2s) = (s + i)²: it is the PH cubic of the preimage s + i.
    """
    s = _validate.parameters(s, "s")
    return _in_range("s", lambda: np.stack([s**3 / 3 - s, s * s], axis=-1))


@dataclass(frozen=True)
class TschirnhausenForm:
    """r(t) = q + c T((t + α)/β) in complex arithmetic, T of :func:`tschirnhausen` (S0.2)."""

    q: complex  # a translation
    c: complex  # a rotation and scaling
    alpha: float
    beta: float

    def __call__(self, t) -> np.ndarray:
        t = _validate.parameters(t, "t")
        T = tschirnhausen((t + self.alpha) / self.beta)
        z = self.q + self.c * (T[..., 0] + 1j * T[..., 1])
        return np.stack([z.real, z.imag], axis=-1)


def tschirnhausen_form(w, p0=(0.0, 0.0)) -> TschirnhausenForm:
    """Every PH cubic that is not a straight line is similar to Tschirnhausen's cubic (S0.2).

    Write w(t) = a + b t (power form, b = w1 − w0) and a/b = α + iβ. Then w = bβ(s + i) with
    s = (t + α)/β, so r' = dr/dt = b²β² (s + i)² and r = q + b²β³ T(s). β = 0 (w0, w1 real
    multiples of each other, or w0 = w1) is a straight line: ``ValueError``.
    """
    wp = preimage_pairs(w, "w").astype(float)
    if wp.shape[0] != 2:
        raise ValueError(f"w must be the preimage of a cubic (2 control points); got {wp.shape[0]}")
    w0, w1 = complex(*wp[0]), complex(*wp[1])
    a, b = w0, w1 - w0
    if b == 0 or abs((a / b).imag) <= 1e-12 * max(1.0, abs(a / b)):
        raise ValueError("w: w0 and w1 are real multiples of each other (or equal): the PH cubic is "
                         "a straight line, not similar to Tschirnhausen's cubic")
    ratio = a / b
    alpha, beta = ratio.real, ratio.imag
    start = _complex(p0, "p0")

    def form():
        c = b * b * beta**3
        T0 = np.stack([(alpha / beta) ** 3 / 3 - alpha / beta, (alpha / beta) ** 2])
        q = start - c * complex(T0[0], T0[1])
        return np.array([q.real, q.imag, c.real, c.imag])

    q_re, q_im, c_re, c_im = _in_range("w and p0", form)
    return TschirnhausenForm(complex(q_re, q_im), complex(c_re, c_im), float(alpha), float(beta))


# ---------------------------------------------------------------------------------------------
# S0.6: rotation index, bending energy, Hermite interpolation by PH quintics
# ---------------------------------------------------------------------------------------------


def _turning_breaks(w: np.ndarray) -> np.ndarray:
    """0, the zeros of q = u v' − v u' in (0, 1) (where the tangent angle turns back), 1."""
    u, v = _parts(w.astype(float))
    if w.shape[0] == 1:
        return np.array([0.0, 1.0])
    q = bernstein.multiply(u, bernstein.derivative(v)) - bernstein.multiply(v, bernstein.derivative(u))
    power = bernstein.to_power(q)
    scale = np.abs(power).max()
    roots = []
    if scale > 0:
        trimmed = power.copy()
        trimmed[np.abs(trimmed) <= 1e-14 * scale] = 0.0
        poly = np.trim_zeros(trimmed[::-1], "f")
        if len(poly) > 1:
            roots = [float(r.real) for r in np.roots(poly) if abs(r.imag) < 1e-9 and 0 < r.real < 1]
    return np.array([0.0, *sorted(roots), 1.0])


def rotation_index(w) -> float:
    """The absolute rotation index (1/2π) ∫ |κ| ds = (1/2π) ∫_0^1 |θ'(t)| dt of the curve (S0.6).

    θ = arg r' = 2 arg w. Between consecutive zeros of θ' = 2(u v' − v u')/σ the angle is
    monotone, so the integral is the sum of |θ(b) − θ(a)| over those pieces (θ unwrapped on
    a fine grid inside each piece). ``ValueError`` if w vanishes on [0, 1].
    """
    w, _ = _scaled(preimage_pairs(w))  # the tangent angle does not change when w is scaled
    if _sigma_zeros(w):
        raise ValueError("w vanishes on [0, 1]: the curve has a cusp, its tangent angle jumps")
    breaks = _turning_breaks(w)
    total = 0.0
    for a, b in zip(breaks[:-1], breaks[1:]):
        t = np.linspace(a, b, 257)
        z = bernstein.evaluate(w, t)
        theta = 2 * np.unwrap(np.arctan2(z[:, 1], z[:, 0]))
        total += abs(theta[-1] - theta[0])
    return total / (2 * math.pi)


_GAUSS_NODES, _GAUSS_WEIGHTS = np.polynomial.legendre.leggauss(48)


def bending_energy(w) -> float:
    """The bending energy ∫ κ² ds = ∫_0^1 4 (u v' − v u')² / σ³ dt (Gauss–Legendre, S0.6)."""
    w, scale = _scaled(preimage_pairs(w))  # E of w is E of w / s divided by s²
    if _sigma_zeros(w):
        raise ValueError("w vanishes on [0, 1]: the curvature is unbounded and the energy infinite")
    # 48 Gauss nodes on each of 16 pieces of [0, 1], evaluated at once (one call, not 16)
    pieces = np.linspace(0, 1, 17)
    half = (pieces[1:] - pieces[:-1])[:, None] / 2
    t = (pieces[1:] + pieces[:-1])[:, None] / 2 + half * _GAUSS_NODES
    u, v, du, dv = _w_values(w, t.ravel())
    integrand = (4 * (u * dv - v * du) ** 2 / (u * u + v * v) ** 3).reshape(t.shape)
    total = float(np.sum(half * _GAUSS_WEIGHTS * integrand))
    return _in_range("w", lambda: np.float64(total / scale / scale)).item()


@dataclass(frozen=True)
class HermiteQuintic:
    """One PH quintic Hermite interpolant (S0.6): its preimage and control points, how it was
    chosen (``w2_sign`` of w2 = ±√d1, ``root_sign`` of the root for w1), its absolute rotation
    index and bending energy."""

    w: np.ndarray  # (3, 2) real pairs
    points: np.ndarray  # (6, 2)
    w2_sign: int
    root_sign: int
    rotation_index: float
    bending_energy: float

    @property
    def label(self) -> str:
        return f"w2 {'+' if self.w2_sign > 0 else '−'}√d1, root {'+' if self.root_sign > 0 else '−'}"


def _hermite_data(p0, p1, d0, d1):
    values = [_complex(v, n) for v, n in ((p0, "p0"), (p1, "p1"), (d0, "d0"), (d1, "d1"))]
    for value, name, end in ((values[2], "d0", "r'(0)"), (values[3], "d1", "r'(1)")):
        if value == 0:
            raise ValueError(f"{name} must be a non-zero end derivative: {end} = w² = 0 makes w vanish at the end, "
                             "the curve has a cusp there and no regular PH quintic interpolates the data")
    return values


def hermite_quintics(p0, p1, d0, d1) -> list[HermiteQuintic]:
    """The four PH quintics r with r(0) = p0, r(1) = p1, r'(0) = d0, r'(1) = d1 (Farouki & Neff 1995).

    Points and derivatives are pairs or complex numbers. With w = (w0, w1, w2): r'(0) = w0²
    and r'(1) = w2² fix w0 = √d0 (−w gives the same curve) and w2 = ±√d1; the end point
    condition ∫_0^1 w² = p1 − p0 is the quadratic
    ``2 w1² + 3 (w0 + w2) w1 + 3 w0² + w0 w2 + 3 w2² − 15 (p1 − p0) = 0``, so
    ``w1 = −3 (w0 + w2)/4 ± √(120 (p1 − p0) − 15 (w0² + w2²) + 10 w0 w2) / 4``.
    Order: (w2 sign, root sign) = (+, +), (+, −), (−, +), (−, −), the square roots taken in the
    chord's frame (√z = √q √(z/q) with q = p1 − p0, when q ≠ 0), so that data moved, turned or
    scaled give the same four curves moved, turned or scaled, numbered alike (the interpolants
    of similar data are similar; the principal root alone would renumber them when a turn
    carries d0 or d1 across the negative real axis). An interpolant whose w
    passes through 0 on [0, 1] has a cusp: its rotation index and energy are ``inf``. Zero end
    derivatives: ``ValueError``.
    """
    p0, p1, d0, d1 = _hermite_data(p0, p1, d0, d1)
    out = []
    names = "p0, p1, d0 and d1"
    chord = p1 - p0
    frame = np.sqrt(np.complex128(chord)) if chord != 0 else np.complex128(1)

    def sqrt(z):  # in the chord's frame: the numbering does not depend on where the data lie
        return _in_range(names, lambda: frame * np.sqrt(np.complex128(z) / chord)) if chord != 0 \
            else np.sqrt(np.complex128(z))

    w0 = sqrt(d0)
    for w2_sign in (1, -1):
        w2 = w2_sign * sqrt(d1)
        root = sqrt(_in_range(names, lambda: np.complex128(120 * chord - 15 * (w0 * w0 + w2 * w2)
                                                           + 10 * w0 * w2)))
        for root_sign in (1, -1):
            w1 = -0.75 * (w0 + w2) + root_sign * root / 4
            pairs = np.array([[z.real, z.imag] for z in (w0, w1, w2)])
            points = _in_range(names, lambda: control_points(pairs, (p0.real, p0.imag)))
            if _sigma_zeros(pairs):  # w passes through 0: a cusp, unbounded curvature
                index, energy = math.inf, math.inf
            else:
                index, energy = rotation_index(pairs), bending_energy(pairs)
            out.append(HermiteQuintic(pairs, points, w2_sign, root_sign, index, energy))
    return out


def good_hermite_quintic(p0, p1, d0, d1) -> HermiteQuintic:
    """The "good" interpolant: the least absolute rotation index, then the least bending energy
    (Farouki & Neff 1995: the other three typically have loops or extra turns)."""
    return good_of(hermite_quintics(p0, p1, d0, d1))


def good_of(quintics: list[HermiteQuintic]) -> HermiteQuintic:
    """The good one of the interpolants :func:`hermite_quintics` found (as :func:`good_hermite_quintic`)."""
    if not isinstance(quintics, (list, tuple)) or not all(isinstance(c, HermiteQuintic) for c in quintics):
        raise TypeError(f"quintics must be a list of HermiteQuintic (from hermite_quintics), got {quintics!r:.80}")
    if not quintics:
        raise ValueError("quintics must hold at least one HermiteQuintic")
    return min(quintics, key=lambda c: (round(c.rotation_index, 9), c.bending_energy))
