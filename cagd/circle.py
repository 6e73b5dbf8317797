"""Chang's quarter-circle study (C4.1-C4.3) and the shape classification of planar cubics (C4.6).

**The quarter circle.** The cubic Bézier curve with control points
``(1, 0), (1, λ), (λ, 1), (0, 1)`` starts and ends on the unit circle, tangent to it; λ is
the length of the first and the last edge. Its components are ``x = (1, 1, λ, 0)`` and
``y = (0, λ, 1, 1)`` in Bernstein form, and ``y(t) = x(1 - t)``. As λ grows:

* λ = 0: the chord from (1, 0) to (0, 1);
* λ = λ0 = 4(√2 - 1)/3 ≈ 0.5523: the midpoint P(1/2) is on the circle and the radial error
  ``ε(t) = x² + y² - 1 = A t² (t - 1/2)² (t - 1)²``, ``A = 2(3λ0 - 2)² ≈ 0.2355``;
* λ = 2/3: the cubic is an elevated quadratic, the parabola with control points
  (1, 0), (1, 1), (0, 1);
* λ = 1: b1 = b2 = (1, 1);
* 1 < λ < 2: two inflection points, ``t² - t + (λ - 1)/(3λ - 2) = 0``;
* λ = 2: a cusp at t = 1/2;  λ > 2: a loop (a double point ``P(s) = P(1 - s)``).

**The classification.** With the end points and end tangent directions kept and the two
tangent lengths free, ``b1 = (1, λ)``, ``b2 = (μ, 1)`` (:func:`tangent_cubic`), the (λ, μ)
quadrant splits into regions of ordinary curves, curves with one or two inflections, cusps
and loops (Wang 1981, Su & Liu; Chang C4.6). :func:`classify` decides by the region
boundaries, :func:`classify_curve` by computing on the curve itself.

>>> from cagd import circle
>>> round(circle.LAMBDA0, 8)
0.55228475
>>> circle.inflection_parameters(4 / 3).round(6).tolist()
[0.211325, 0.788675]
>>> circle.classify(2.5, 2.5), circle.classify(1.5, 0.5)
('loop', 'one inflection')
"""

from __future__ import annotations

import math
from fractions import Fraction

import numpy as np

from . import _validate, bernstein, planar

__all__ = [
    "LAMBDA0",
    "ERROR_CONSTANT",
    "ERROR_BOUND",
    "ERROR_MAX",
    "ERROR_ARGMAX",
    "CUSP_LAMBDA",
    "SHAPES",
    "quarter_circle_cubic",
    "radial_error",
    "radial_error_coefficients",
    "radial_error_closed_form",
    "max_radial_error",
    "inflection_parameters",
    "double_point",
    "gc1_circle",
    "tangent_cubic",
    "singular_point",
    "classify",
    "classify_curve",
    "cusp_curve",
    "classification_grid",
]

_SQRT2 = math.sqrt(2.0)

#: λ0 = 4(√2 - 1)/3 = 0.55228475..., the λ that puts P(1/2) on the circle (Chang (3)).
#: Written as 4 / (3 (√2 + 1)) to avoid the cancellation in √2 - 1.
LAMBDA0 = 4.0 / (3.0 * (_SQRT2 + 1.0))

#: A = 2(3λ0 - 2)² = 8(3 - 2√2)² = 0.235498012... in ε(t) = A t²(t - 1/2)²(t - 1)² (Chang (6)).
#: Written as 8 / (3 + 2√2)², since 3 - 2√2 = 1 / (3 + 2√2).
ERROR_CONSTANT = 8.0 / (3.0 + 2.0 * _SQRT2) ** 2

#: A/64 = 0.003679656...: Chang's bound for ε on [0, 1], from t(1-t) <= 1/4, |t - 1/2| <= 1/2.
#: It is a bound, not the maximum (a slip of the source, C4.2): see ERROR_MAX.
ERROR_BOUND = ERROR_CONSTANT / 64.0

#: A/432 = 0.000545134...: the true maximum of ε on [0, 1]. With u = t(1 - t),
#: ε = A u² (1/4 - u), largest at u = 1/6, where u²(1/4 - u) = 1/432.
ERROR_MAX = ERROR_CONSTANT / 432.0

#: The two parameters where ε is largest, t = 1/2 ∓ 1/(2√3) (the roots of t(1 - t) = 1/6).
ERROR_ARGMAX = (0.5 - 0.5 / math.sqrt(3.0), 0.5 + 0.5 / math.sqrt(3.0))

#: The λ of the cusp (Chang fig. 4.8): P'(1/2) = 0.
CUSP_LAMBDA = 2.0

#: The shapes of :func:`classify`, in the order of the codes of :func:`classification_grid`.
SHAPES = ("ordinary", "one inflection", "two inflections", "cusp", "loop")

#: :func:`classification_grid` decides at most this many grid cells with ``method="curve"``
#: (each one a computation on a curve); ``method="regions"`` is vectorised and is limited
#: only by the size of its result (:data:`MAX_GRID_CELLS`).
MAX_CURVE_CELLS = 4_000
MAX_GRID_CELLS = 10_000_000


def _number(value, name: str):
    """A finite real number: a Fraction stays exact (an int does not: it becomes a float)."""
    return _validate.real_number(value, name, exact=isinstance(value, Fraction))


# ---------------------------------------------------------------------------------------------
# The quarter circle (C4.1-C4.3)
# ---------------------------------------------------------------------------------------------


def quarter_circle_cubic(lam) -> np.ndarray:
    """Control points ``(1, 0), (1, λ), (λ, 1), (0, 1)``, shape (4, 2) (C4.1).

    Exact (an object array of Fractions) when ``lam`` is a Fraction. Chang takes λ >= 0;
    any real λ is accepted.

    >>> quarter_circle_cubic(0.5).tolist()
    [[1.0, 0.0], [1.0, 0.5], [0.5, 1.0], [0.0, 1.0]]
    """
    lam = _number(lam, "lam")
    one, zero = (Fraction(1), Fraction(0)) if isinstance(lam, Fraction) else (1.0, 0.0)
    return np.array(
        [[one, zero], [one, lam], [lam, one], [zero, one]],
        dtype=object if isinstance(lam, Fraction) else float,
    )


def radial_error(lam, t) -> np.ndarray:
    """``ε(t) = x(t)² + y(t)² - 1``, the error measure of Chang (4) (C4.2), shape ``shape(t)``.

    ε > 0 means the curve point lies outside the circle. The distance error is
    ``sqrt(1 + ε) - 1 ≈ ε/2``.

    >>> float(radial_error(LAMBDA0, 0.5)) == 0.0 or abs(float(radial_error(LAMBDA0, 0.5))) < 1e-15
    True
    """
    b = quarter_circle_cubic(float(_number(lam, "lam")))
    p = bernstein.evaluate(b, t)
    return _validate.finite_result("lam and t", lambda: p[..., 0] * p[..., 0] + p[..., 1] * p[..., 1] - 1.0)


def radial_error_coefficients(lam) -> np.ndarray:
    """Power coefficients ``c_0..c_6`` of ``ε(t) = sum c_k t^k`` (degree 6), exact for a Fraction λ.

    >>> [str(c) for c in radial_error_coefficients(Fraction(2, 3))]
    ['0', '0', '2', '-4', '2', '0', '0']
    """
    b = quarter_circle_cubic(_number(lam, "lam"))
    # square the power forms x = 1 + 3(λ-1)t² + (2-3λ)t³ and y = 3λt + 3(1-2λ)t² + (3λ-2)t³:
    # fewer cancellations than converting the degree-6 Bernstein form of ε
    x, y = bernstein.to_power(b[:, 0]), bernstein.to_power(b[:, 1])
    eps = _validate.finite_result("lam", lambda: np.convolve(x, x) + np.convolve(y, y))
    eps[0] = eps[0] - 1
    return eps


def radial_error_closed_form(lam):
    """``(α, β)`` with ``ε(t) = u² (α + β u)``, ``u = t(1 - t)``, for every λ (C4.2)::

        α = 9λ² + 6λ - 6,    β = -2 (3λ - 2)²

    ε is symmetric (``y(t) = x(1 - t)``) and has double zeros at 0 and 1, so it is ``u²``
    times a linear polynomial in u; β comes from the leading coefficient ``2(3λ - 2)²`` of
    ε, α from its ``t²`` coefficient. ε(1/2) = 0 iff ``α = -β/4`` iff ``9λ² + 24λ - 16 = 0``,
    whose positive root is λ0; then ``α = A/4``, ``β = -A`` and
    ``ε = A u² (1/4 - u) = A t² (t - 1/2)² (t - 1)²``. Exact for a Fraction λ.

    >>> radial_error_closed_form(Fraction(2, 3))
    (Fraction(2, 1), Fraction(0, 1))
    """
    lam = _number(lam, "lam")
    return _validate.finite_result("lam", lambda: (9 * lam * lam + 6 * lam - 6, -2 * (3 * lam - 2) * (3 * lam - 2)))


def max_radial_error(lam) -> tuple[float, float]:
    """``(t, ε(t))`` where ``|ε|`` is largest on [0, 1/2] (ε is symmetric about 1/2) (C4.2).

    From the closed form, the extremes over ``u = t(1 - t) ∈ [0, 1/4]`` are at ``u = 1/4``
    (t = 1/2) or at ``u = -2α/(3β)``. For λ0: ``t = 1/2 - 1/(2√3)`` and ``ε = A/432``.

    >>> t, e = max_radial_error(LAMBDA0)
    >>> round(t, 6), round(e / ERROR_CONSTANT * 432, 9)
    (0.211325, 1.0)
    """
    alpha, beta = (float(v) for v in radial_error_closed_form(float(_number(lam, "lam"))))
    candidates = [0.25]
    if beta != 0:
        u = -2.0 * alpha / (3.0 * beta)
        if 0.0 < u < 0.25:
            candidates.append(u)
    values = [u * u * (alpha + beta * u) for u in candidates]
    k = int(np.argmax(np.abs(values)))
    u = candidates[k]
    return 0.5 - math.sqrt(max(0.25 - u, 0.0)), values[k]


def inflection_parameters(lam) -> np.ndarray:
    """Parameters in (0, 1) of the inflection points of the quarter-circle cubic (C4.3).

    The roots of ``t² - t + (λ - 1)/(3λ - 2) = 0`` (Chang (8)),
    ``t = (1 ∓ sqrt((2 - λ)/(3λ - 2))) / 2`` (9); they lie in (0, 1) and are distinct, hence
    inflections, iff 1 < λ < 2. Otherwise the result is empty (at λ = 2 the double root
    t = 1/2 is the cusp, not an inflection; at λ = 2/3 the curve is a parabola).

    >>> inflection_parameters(1.0).tolist(), inflection_parameters(2.0).tolist()
    ([], [])
    """
    lam = float(_number(lam, "lam"))
    if not 1.0 < lam < 2.0:
        return np.empty(0)
    r = math.sqrt((2.0 - lam) / (3.0 * lam - 2.0))
    return np.array([(1.0 - r) / 2.0, (1.0 + r) / 2.0])


def double_point(lam) -> tuple[float, float]:
    """Parameters ``s < t`` with ``P(s) = P(t)`` for the quarter-circle cubic (C4.3, fig. 4.9).

    By the symmetry ``P(1 - t) = (y(t), x(t))``, a double point with ``s + t = 1`` is a point
    of the diagonal x = y: at the parameter ``1/2 + v``, ``x - y = v ((3/2)λ - 3 + (4 - 6λ) v²)``, so
    ``v² = 3(λ - 2) / (4(3λ - 2))``. A planar cubic has only one double point, so this is it.
    Both parameters lie in (0, 1) — a loop on the arc — iff λ > 2; for λ < 2/3 the double
    point is real but outside the arc (s < 0, t > 1). For 2/3 <= λ <= 2 there is no real
    double point (λ = 2 is the cusp) and a ``ValueError`` is raised.

    >>> [round(v, 6) for v in double_point(2.5)]
    [0.238884, 0.761116]
    """
    lam = float(_number(lam, "lam"))
    if 2.0 / 3.0 <= lam <= 2.0:
        raise ValueError(
            f"lam = {lam!r}: the quarter-circle cubic has no real double point for 2/3 <= lam <= 2 "
            "(lam = 2 is the cusp at t = 1/2); a loop needs lam > 2"
        )
    v = 0.5 * math.sqrt(3.0 * (lam - 2.0) / (3.0 * lam - 2.0))
    return 0.5 - v, 0.5 + v


def gc1_circle(lam=LAMBDA0) -> list[np.ndarray]:
    """The four quarter arcs of the unit circle, counterclockwise from (1, 0) (C4.3, fig. 4.10).

    Arc k is :func:`quarter_circle_cubic` rotated by k·90° (exactly: the rotation only swaps
    coordinates and signs). Consecutive arcs share an end point and the end edges are
    collinear with the same direction and length: the closed curve is GC1 (even C1).

    >>> [arc[0].tolist() for arc in gc1_circle()]
    [[1.0, 0.0], [0.0, 1.0], [-1.0, 0.0], [0.0, -1.0]]
    """
    b = quarter_circle_cubic(float(_number(lam, "lam")))
    arcs = []
    for _ in range(4):
        arcs.append(b.copy())
        b = np.column_stack([-b[:, 1], b[:, 0]])  # rotation by 90°
        b[b == 0] = 0.0  # no negative zeros
    return arcs


# ---------------------------------------------------------------------------------------------
# The (λ, μ) classification (C4.6)
# ---------------------------------------------------------------------------------------------


def tangent_cubic(lam, mu) -> np.ndarray:
    """Control points ``(1, 0), (1, λ), (μ, 1), (0, 1)`` (C4.6), exact for Fractions.

    The end points (1, 0), (0, 1) and end tangent directions (0, 1), (-1, 0) of the quarter
    circle are kept; λ and μ are the lengths of the end edges, i.e. ``b1 = b0 + λ (C - b0)``
    and ``b2 = b3 + μ (C - b3)`` with C = (1, 1) where the end tangents meet. Every planar
    cubic whose end tangent lines meet at a point C ahead of b0 and behind b3 is an affine
    image of one of these, with the same λ, μ, and has the same shape. λ = μ is
    :func:`quarter_circle_cubic`.

    >>> tangent_cubic(0.5, 2.0).tolist()
    [[1.0, 0.0], [1.0, 0.5], [2.0, 1.0], [0.0, 1.0]]
    """
    lam, mu = _number(lam, "lam"), _number(mu, "mu")
    exact = isinstance(lam, Fraction) or isinstance(mu, Fraction)
    one, zero = (Fraction(1), Fraction(0)) if exact else (1.0, 0.0)
    return np.array([[one, zero], [one, lam], [mu, one], [zero, one]], dtype=object if exact else float)


def singular_point(points, *, tol: float = 1e-9):
    """``(kind, s, t)``: the singular point of a planar polynomial cubic (C4.3, C4.6).

    A double point ``P(s) = P(t)``, s != t, solves ``(P(t) - P(s))/(t - s) = 0``, i.e. with
    the power coefficients ``P = p0 + p1 t + p2 t² + p3 t³`` and σ = s + t, π = st:
    ``p1 + p2 σ + p3 (σ² - π) = 0``. Crossing with p3 and with p2 gives
    ``σ = -(p1 × p3)/(p2 × p3)`` and ``π = σ² - (p1 × p2)/(p2 × p3)``; s, t are the roots of
    ``z² - σ z + π``. ``kind`` is ``"crunode"`` (real s < t: a double point, a loop if both are
    in [0, 1]), ``"cusp"`` (s = t, P'(s) = 0), ``"acnode"`` (complex conjugate s, t: an
    isolated real point off the curve) or ``"none"`` (p2 × p3 = 0: a parabola, a line, or
    a singular point at infinity); s, t are then NaN. The parameters may lie outside [0, 1].
    This is the method of :func:`cagd.planar.self_intersection` (σ = u, σ² - 4π = 4w - 3u²),
    and the computation is the same. A curve of degree < 3 is elevated first. For floats
    ``p2 × p3`` counts as 0 when ``|p2 × p3| <= tol (|p1| + |p2| + |p3|)²`` and ``σ² - 4π`` when
    ``|σ² - 4π| <= tol (1 + σ²)`` (or when within rounding); Fractions are decided exactly.

    >>> singular_point(tangent_cubic(2.0, 2.0))
    ('cusp', 0.5, 0.5)
    """
    tol = _validate.tolerance(tol)
    kind, sigma, disc = planar._double_point(points, "the singular point", tol)
    if kind == "none":
        return "none", math.nan, math.nan
    if kind == "cusp":
        return "cusp", sigma / 2.0, sigma / 2.0
    r = math.sqrt(abs(disc))
    if kind == "crunode":
        return "crunode", (sigma - r) / 2.0, (sigma + r) / 2.0
    return "acnode", complex(sigma / 2.0, -r / 2.0), complex(sigma / 2.0, r / 2.0)


def classify(lam, mu, *, tol: float = 1e-12) -> str:
    """The shape of :func:`tangent_cubic` ``(λ, μ)`` on [0, 1], from the region boundaries (C4.6).

    ``P' × P'' = 18 D(t)`` with ``D = λ(1 - μ)(1 - t)² + λμ t(1 - t) + μ(1 - λ) t²``, so:

    * λ <= 1 and μ <= 1: ``"ordinary"`` (D > 0 on (0, 1): no inflection, no singularity);
    * one of λ, μ > 1, the other <= 1: ``"one inflection"`` (D changes sign once);
    * λ > 1 and μ > 1: with ``g = λμ - 4(λ - 1)(μ - 1)``, ``"two inflections"`` if g > 0,
      ``"cusp"`` if g = 0 (the curve ``μ = 4(λ - 1)/(3λ - 4)``, λ > 4/3), ``"loop"`` if g < 0.

    The double point's parameters satisfy ``σ² - 4π = 3λμ (-g) / (3λμ - λ - μ)²``; on the
    diagonal λ = μ this is Chang's C4.3 (inflections iff 1 < λ < 2, cusp at 2, loop beyond).
    λ and μ must be positive. Fractions are decided exactly; for floats the cusp is
    ``|g| <= tol λμ`` (computed as ``g / (λμ) = 1 - 4 (1 - 1/λ)(1 - 1/μ)``, which does not
    overflow for large λ, μ); ``tol`` is a tolerance >= 0.

    >>> classify(0.5, 0.5), classify(1.5, 1.5), classify(2, 2), classify(3, 3)
    ('ordinary', 'two inflections', 'cusp', 'loop')
    """
    lam = _validate.positive_number(lam, "lam", exact=isinstance(lam, Fraction), what=" (a tangent length)")
    mu = _validate.positive_number(mu, "mu", exact=isinstance(mu, Fraction), what=" (a tangent length)")
    tol = _validate.tolerance(tol)
    exact = isinstance(lam, Fraction) and isinstance(mu, Fraction)
    lams, mus = (np.array([v], dtype=object if exact else float) for v in (lam, mu))
    return SHAPES[int(_region_codes(lams, mus, 0 if exact else tol)[0])]


def _region_codes(lam: np.ndarray, mu: np.ndarray, tol: float) -> np.ndarray:
    """The :func:`classify` code of each pair (lam[k], mu[k]) of positive tangent lengths.

    Vectorised; object arrays of Fractions give exact codes (with ``tol = 0``).
    """
    lam_big, mu_big = lam > 1, mu > 1
    # g / (λμ) = 1 - 4 (1 - 1/λ)(1 - 1/μ): the sign of g, without overflow for large λ, μ
    g = 1 - 4 * (1 - 1 / np.where(lam_big, lam, 2)) * (1 - 1 / np.where(mu_big, mu, 2))
    cusp = np.array([abs(x) <= tol for x in g]) if g.dtype == object else np.abs(g) <= tol
    both = np.where(cusp, 3, np.where(g > 0, 2, 4))  # cusp, two inflections, loop
    return np.where(lam_big & mu_big, both, np.where(lam_big | mu_big, 1, 0)).astype(int)


def _real_roots(c, lo: float, hi: float) -> list[float]:
    """Real roots in [lo, hi] of the polynomial with power coefficients c (c[k] of t^k)."""
    c = np.trim_zeros(np.asarray(c, dtype=float), "b")
    if c.size <= 1:
        return []
    roots = np.roots(c[::-1])
    real = roots[np.abs(roots.imag) <= 1e-9].real
    return [float(r) for r in real if lo <= r <= hi]


def classify_curve(points, *, tol: float = 1e-9) -> str:
    """The shape of a planar cubic on [0, 1], computed on the curve (C4.6).

    Independent of :func:`classify`: a cusp is a t in [0, 1] with ``P'(t) = 0`` (a common
    root of the two components of P'); a loop is a double point of :func:`singular_point`
    with both parameters in [0, 1]; otherwise the inflections are the sign changes in
    (0, 1) of ``P' × P''``, a quadratic. Returns one of :data:`SHAPES`, or ``"degenerate"``
    when the control points are collinear (``P' × P'' = 0``: a straight line).

    >>> classify_curve(tangent_cubic(2.5, 2.5)), classify_curve(tangent_cubic(0.3, 1.7))
    ('loop', 'one inflection')
    """
    p = planar._cubic_points(points, "classify_curve")[0].astype(float)
    tol = _validate.tolerance(tol)
    size = float(np.max(np.abs(p - p[0])))
    if size == 0:
        return "degenerate"
    q = (p - p[0]) / size
    a, b, c = np.diff(q, axis=0)
    e0, e1, e2 = planar._cross2(a, b), planar._cross2(a, c) / 2.0, planar._cross2(b, c)
    if max(abs(e0), abs(e1), abs(e2)) <= tol:
        return "degenerate"
    # cusp: P'(t)/3 = a (1-t)^2 + 2 b t (1-t) + c t^2 = 0 for some t in [0, 1]
    dq = np.array([a, b, c])
    dpow = bernstein.to_power(dq)  # power coefficients of P'/3, per coordinate
    span = float(np.abs(dq).sum())
    for k in range(2):
        for t in _real_roots(dpow[:, k], -tol, 1.0 + tol):
            if np.linalg.norm(bernstein.evaluate(dq, t)) <= tol * span:
                return "cusp"
    kind, s, t = singular_point(q, tol=tol)
    if kind == "crunode" and -tol <= s and t <= 1.0 + tol:
        return "loop"
    # inflections: sign changes of D = e0 (1-t)^2 + 2 e1 t (1-t) + e2 t^2 in (0, 1)
    d0, d1, d2 = e0, 2.0 * (e1 - e0), e0 - 2.0 * e1 + e2
    if abs(d2) > tol:
        disc = d1 * d1 - 4.0 * d2 * d0
        if disc <= tol * (d1 * d1 + abs(4.0 * d2 * d0)):
            count = 0  # no real roots, or a double root (no sign change)
        else:
            r = math.sqrt(disc)
            roots = [(-d1 - r) / (2.0 * d2), (-d1 + r) / (2.0 * d2)]
            count = sum(tol < x < 1.0 - tol for x in roots)
    elif abs(d1) > tol:
        count = int(tol < -d0 / d1 < 1.0 - tol)
    else:
        count = 0
    return SHAPES[count]


def cusp_curve(lam) -> np.ndarray:
    """μ on the cusp boundary of the (λ, μ) classification: ``μ = 4(λ - 1)/(3λ - 4)``, λ > 4/3 (C4.6).

    It is the branch with λ, μ > 1 of ``λμ = 4(λ - 1)(μ - 1)``; it passes through (2, 2) and
    has the asymptotes λ = 4/3 and μ = 4/3. The other boundaries are the lines λ = 1, μ = 1.

    >>> cusp_curve([2.0, 3.0]).tolist()
    [2.0, 1.6]
    """
    lam = _validate.parameters(lam, "lam")
    if np.any(lam <= 4.0 / 3.0):
        raise ValueError("lam must be greater than 4/3 on the cusp curve (its asymptote is lam = 4/3)")
    return (lam - 1.0) / (0.75 * lam - 1.0)  # = 4(λ - 1)/(3λ - 4), rounded alike, no overflow


def classification_grid(lams, mus, *, method: str = "regions") -> np.ndarray:
    """Shape codes (indices into :data:`SHAPES`) on a grid, shape ``(len(mus), len(lams))``.

    Row j, column i is the shape of ``tangent_cubic(lams[i], mus[j])``: the layout of an
    image with λ along x and μ along y. ``method="regions"`` uses :func:`classify`,
    ``method="curve"`` uses :func:`classify_curve` (slower; the two agree off the
    boundaries). The grid has at most :data:`MAX_GRID_CELLS` cells, and at most
    :data:`MAX_CURVE_CELLS` with ``method="curve"`` (``ValueError`` above).

    >>> classification_grid([0.5, 1.5, 3.0], [0.5, 3.0]).tolist()
    [[0, 1, 1], [1, 2, 4]]
    """
    lams = np.atleast_1d(_validate.parameters(lams, "lams"))
    mus = np.atleast_1d(_validate.parameters(mus, "mus"))
    if lams.ndim != 1 or mus.ndim != 1:
        raise ValueError("lams and mus must be 1-D arrays of tangent lengths")
    if method not in ("regions", "curve"):
        raise ValueError(f"method must be 'regions' or 'curve'; got {method!r}")
    cells = lams.size * mus.size
    limit = MAX_GRID_CELLS if method == "regions" else MAX_CURVE_CELLS
    _validate.result_size(cells, "lams and mus", limit=limit, what="grid cells")
    if np.any(lams <= 0) or np.any(mus <= 0):
        raise ValueError("lams and mus must be positive (tangent lengths)")
    lam_grid, mu_grid = np.meshgrid(lams, mus)  # row j: mus[j]; column i: lams[i]
    if method == "regions":
        return _region_codes(lam_grid, mu_grid, 1e-12)  # the default tol of classify
    index = {name: k for k, name in enumerate(SHAPES)}
    shapes = [classify_curve(tangent_cubic(lam, mu)) for lam, mu in zip(lam_grid.flat, mu_grid.flat)]
    return np.array([index[shape] for shape in shapes], dtype=int).reshape(lam_grid.shape)
