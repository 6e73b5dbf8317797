"""Figures of the chapter on Pythagorean-hodograph curves (S0, S0.1-S0.6).

A PH curve is quadratic in its complex preimage points w_k = a_k + i b_k: with
w(t) = sum w_k B_k^m(t), r(t) = p0 + sum_(j<=k) c_jk(t) w_j w_k with real polynomials c_jk,
and σ(t) = sum_(j<=k) c'_jk(t) Re(w_j conj w_k). So a drag of the preimage points is a
:class:`~cagd.plot.figure.LinearMap` of *products*: cagd computes the real matrices of the
c_jk (by polarization: the curve of the real preimage e_j + e_k minus those of e_j and e_k),
and the browser multiplies them by the products of the dragged points. Hermite
interpolation involves square roots: that figure chooses among curves precomputed for the
chord from 0 to 1 (frames of the two end angles) and places them on the dragged end points by
a similarity, a complex matrix times the end points.
"""

from __future__ import annotations

import functools

import numpy as np

from ... import bernstein, curves, ph, rational
from .. import parts, style
from ..figure import Figure, LinearMap, Slider, StopHandles, register

T = parts.T
#: fewer samples where a figure holds many frames of several curves (page weight)
T_FRAMES = np.linspace(0.0, 1.0, 61)
CUBIC_W = np.array([[1.5, 0.0], [0.6, 1.0]])  # w0 = 1.5, w1 = 0.6 + i: legs 0.75, 0.58, 0.45
QUINTIC_W = np.array([[1.5, -0.5], [1.3, 0.8], [0.4, 1.4]])
SPEED_W = 1.4 * np.array([[1.2, -0.3], [0.2, 0.3], [0.9, 0.6]])  # an uneven speed: s(t) far from L t
ORDINARY = np.array([[0.0, 0.0], [0.15, 0.55], [0.9, 0.6], [1.0, 0.0]])  # not a PH cubic


def _quadratic_matrix(f, m: int) -> np.ndarray:
    """The real matrix (values × pairs j <= k) of a quadratic form f of the preimage (m+1 points).

    f(w) = sum_(j<=k) M[:, jk] z_j z_k (or Re(z_j conj z_k)), f evaluated by cagd on real
    preimages: M[:, jj] = f(e_j), M[:, jk] = f(e_j + e_k) − f(e_j) − f(e_k) (polarization).
    """
    e = np.eye(m + 1)

    def at(vector):
        return np.asarray(f(np.column_stack([vector, np.zeros(m + 1)])), dtype=float)

    cols = []
    for j, k in zip(*np.triu_indices(m + 1)):
        cols.append(at(e[j]) if j == k else at(e[j] + e[k]) - at(e[j]) - at(e[k]))
    return np.column_stack(cols)


def _complex_maps(target: str, matrix) -> list:
    """x = M Re(products), y = M Im(products): r(t) − p0 for p0 = 0 (one matrix for both)."""
    return [LinearMap(target, "x", matrix, input=("x", "y"), products="real"),
            LinearMap(target, "y", matrix, input=("x", "y"), products="imag")]


def _preimage_plot(fig, title, limit=2.2):
    """The plane of the preimage: the draggable points w_k and the curve w(t) (linear in them)."""
    p = parts.xy_plot(title, (-limit, limit), (-limit, limit), equal_aspect=True, tools="reset,save")
    p.xaxis.axis_label, p.yaxis.axis_label = "Re w", "Im w"
    parts.guide(p, 0.0)
    parts.guide(p, 0.0, "height")
    p.line("x", "y", source=fig.source("w curve"), color=style.PALETTE["green"], line_width=2,
           legend_label="w(t)")
    handles = parts.control_polygon(p, fig.source("points"), legend_label="preimage points w_k", draggable=True)
    style.legend_below(p, ncols=2)
    return p, handles


def _curve_plot(fig, title, x_range, y_range):
    p = parts.xy_plot(title, x_range, y_range, equal_aspect=True)
    parts.control_polygon(p, fig.source("polygon"))
    p.line("x", "y", source=fig.source("curve"), color=style.CURVE, line_width=style.CURVE_WIDTH,
           legend_label="PH curve r(t)")
    style.legend_below(p, ncols=2)
    return p


def _w_maps(m: int) -> list:
    basis = bernstein.basis_matrix(m, T)
    return parts.xy_maps("w curve", basis)


@register("S0.2-ph-cubic")
def ph_cubic_figure():
    """S0.2: drag w0, w1; the PH cubic, its polygon, the legs as vectors and their lengths."""

    def compute(points=CUBIC_W):
        w = np.asarray(points, dtype=float)
        polygon = ph.control_points(w)
        h = ph.hodograph(w)
        L1, L2, L3, _, _ = ph.cubic_polygon_conditions(polygon)
        rays = np.zeros((6, 2))
        rays[1::2] = h / 3  # the legs p_(k+1) − p_k = h_k / 3, drawn from one point
        return {"points": parts.xy(w), "w curve": parts.curve(w), "curve": parts.xy(ph.evaluate(w, T)),
                "polygon": parts.xy(polygon), "legs": parts.xy(rays),
                "lengths": {"x": [0.0, 1.0, 2.0, 3.0], "y": [L1, L2, np.sqrt(L1 * L3), L3]}}

    fig = Figure("S0.2-ph-cubic", compute,
                 caption="A PH cubic from its preimage w(t) = w0(1 − t) + w1 t: drag w0 and w1 (first plot). "
                         "The control polygon has legs h_k/3 with h = (w0², w0 w1, w1²). Third plot: "
                         "the three legs drawn from one point — the middle one always halves the angle "
                         "between the others (θ1 = θ2). Fourth plot: the leg lengths, with L2 always "
                         "equal to √(L1 L3). Both conditions hold wherever the points go.",
                 alt="Four plots. The preimage plane with two draggable points and the segment between "
                     "them; the PH cubic with its control polygon; the three legs of the polygon as "
                     "arrows from the origin; a bar chart of the leg lengths L1, L2, the square root "
                     "of L1 L3, and L3, the second and third bars always equal.")
    p, handles = _preimage_plot(fig, "preimage: drag w0, w1")
    q = _curve_plot(fig, "the PH cubic r(t), r' = w²", (-0.6, 1.8), (-0.6, 1.8))
    legs = parts.xy_plot("the legs from one point: θ1 = θ2", (-1.2, 1.2), (-1.2, 1.2), equal_aspect=True)
    parts.guide(legs, 0.0)
    parts.guide(legs, 0.0, "height")
    legs.line("x", "y", source=fig.source("legs"), color=style.SECOND, line_width=2)
    legs.scatter("x", "y", source=fig.source("legs"), color=style.SECOND, size=7)
    bars = style.new_plot("leg lengths: L2 = √(L1 L3)", x_range=(-0.6, 3.6), x_label="",
                          y_label="length")
    bars.vbar(x="x", top="y", width=0.6, source=fig.source("lengths"), color=style.CURVE)
    bars.xaxis.ticker = [0, 1, 2, 3]
    bars.xaxis.major_label_overrides = {0: "L1", 1: "L2", 2: "√(L1 L3)", 3: "L3"}
    m = 1
    curve = _quadratic_matrix(lambda w: ph.evaluate(w, T)[:, 0], m)
    polygon = _quadratic_matrix(lambda w: ph.control_points(w)[:, 0], m)
    leg = _quadratic_matrix(lambda w: np.repeat(ph.hodograph(w)[:, 0] / 3, 2) * np.tile([0, 1], 3), m)
    # |w0|²/3, |w0||w1|/3, |w0||w1|/3, |w1|²/3 over the pairs (0,0), (0,1), (1,1)
    lengths = np.array([[1, 0, 0], [0, 1, 0], [0, 1, 0], [0, 0, 1]]) / 3.0
    maps = [*_w_maps(m), *_complex_maps("curve", curve), *_complex_maps("polygon", polygon),
            *_complex_maps("legs", leg), LinearMap("lengths", "y", lengths, input=("x", "y"), products="abs")]
    fig.draggable(p, "points", {"points": ("x", "y")}, maps=maps, pinned=(), renderer=handles)
    fig.layout = style.side_by_side(p, q, legs, bars)
    return fig


@register("S0.3-ph-quintic")
def ph_quintic_figure():
    """S0.3, S0.4: drag w0, w1, w2; the PH quintic, its polygon, σ(t) and s(t)."""

    def compute(points=QUINTIC_W):
        w = np.asarray(points, dtype=float)
        return {"points": parts.xy(w), "w curve": parts.curve(w), "curve": parts.xy(ph.evaluate(w, T)),
                "polygon": parts.xy(ph.control_points(w)),
                "speed": {"x": T, "y": bernstein.evaluate(ph.speed(w), T)},
                "length": {"x": T, "y": ph.arc_length(w, T)}}

    fig = Figure("S0.3-ph-quintic", compute,
                 caption="A PH quintic from a quadratic preimage w(t) = w0 B0²(t) + w1 B1²(t) + w2 B2²(t): "
                         "drag the three points. Its hodograph has the Bernstein coefficients "
                         "(w0², w0 w1, (2w1² + w0 w2)/3, w1 w2, w2²), and p_(k+1) = p_k + h_k/5. Third plot: "
                         "the parametric speed σ = |w|², a polynomial, and the arc length s(t), its "
                         "integral; where w(t) passes near 0 the curve slows down and bends sharply.",
                 alt="Three plots: the preimage plane with three draggable points and the parabolic arc "
                     "w(t); the PH quintic with its six control points; the speed sigma(t) and the arc "
                     "length s(t) against t.")
    p, handles = _preimage_plot(fig, "preimage: drag w0, w1, w2")
    q = _curve_plot(fig, "the PH quintic r(t)", (-0.6, 1.8), (-0.6, 1.8))
    g = style.new_plot("speed σ(t) = |w(t)|² and arc length s(t)", x_range=(-0.02, 1.02),
                       x_label="t")
    g.line("x", "y", source=fig.source("speed"), color=style.SECOND, line_width=2, legend_label="σ(t)")
    g.line("x", "y", source=fig.source("length"), color=style.CURVE, line_width=2, legend_label="s(t)")
    style.legend_below(g, ncols=2)
    m = 2
    curve = _quadratic_matrix(lambda w: ph.evaluate(w, T)[:, 0], m)
    polygon = _quadratic_matrix(lambda w: ph.control_points(w)[:, 0], m)
    speed = _quadratic_matrix(lambda w: bernstein.evaluate(ph.speed(w), T), m)
    length = _quadratic_matrix(lambda w: ph.arc_length(w, T), m)
    maps = [*_w_maps(m), *_complex_maps("curve", curve), *_complex_maps("polygon", polygon),
            LinearMap("speed", "y", speed, input=("x", "y"), products="real_conj"),
            LinearMap("length", "y", length, input=("x", "y"), products="real_conj")]
    fig.draggable(p, "points", {"points": ("x", "y")}, maps=maps, pinned=(), renderer=handles)
    fig.layout = style.side_by_side(p, q, g)
    return fig


@register("S0.4-arc-length")
def arc_length_figure(fraction: float = 0.5):
    """S0.4: a point walks along a PH quintic at exact arc length; σ(t) and s(t) beside it."""
    w = SPEED_W
    total = ph.length(w)
    curve = ph.evaluate(w, T)
    ten = ph.parameter_at_length(w, total * np.linspace(0, 1, 11))
    even = ph.evaluate(w, ten)
    uniform = ph.evaluate(w, np.linspace(0, 1, 11))
    sigma = ph.speed(w)

    def compute(fraction):
        t = float(ph.parameter_at_length(w, fraction * total))
        point = ph.evaluate(w, t)
        s = float(ph.arc_length(w, t))
        text = (f"s = {fraction:.2f} × L = {s:.6f} at t = {t:.4f};  L = (σ0 + … + σ4)/5 = {total:.6f} "
                f"exactly, σ = ({', '.join(f'{c:.3f}' for c in sigma)})")
        return {"point": parts.xy([point]), "graph point": {"x": [t], "y": [s]},
                "label": {"text": [text]}}

    fig = Figure("S0.4-arc-length", compute, [Slider("fraction", "s / L", 0, 1, 0.05, fraction)],
                 caption="Exact arc length on a PH quintic. The slider sets the arc length s as a "
                         "fraction of the total length L; cagd finds t with s(t) = s on the polynomial "
                         "s(t) = ∫σ, whose Bernstein coefficients are cumulative sums of σ's. Filled "
                         "dots divide the curve into ten arcs of equal length, hollow ones are at "
                         "t = 0, 0.1, …, 1: equal steps in t are not equal steps along the curve.",
                 alt="Left: a PH quintic with a moving point, ten filled dots at equal arc length and "
                     "eleven hollow dots at equal parameter steps. Right: the arc length s(t) and the "
                     "speed sigma(t) against t, with the current point marked on s(t).")
    p = parts.xy_plot("walking at exact arc length", (-0.1, 1.1), (-0.45, 0.75), equal_aspect=True)
    p.line(curve[:, 0], curve[:, 1], color=style.CURVE, line_width=style.CURVE_WIDTH, legend_label="r(t)")
    p.scatter(even[:, 0], even[:, 1], color=style.CURVE, size=8, legend_label="equal arc length")
    p.scatter(uniform[:, 0], uniform[:, 1], color=style.FADED_DARK, fill_color="white", size=8,
              legend_label="equal steps in t")
    p.scatter("x", "y", source=fig.source("point"), color=style.SECOND, size=14, marker="diamond",
              legend_label="r(t(s))")
    style.legend_below(p, ncols=2)
    top = 1.05 * max(total, float(bernstein.evaluate(sigma, T).max()))  # σ and s both in view
    g = style.new_plot("s(t) = ∫σ and σ(t)", x_range=(-0.02, 1.02), y_range=(0, top), x_label="t")
    g.line(T, ph.arc_length(w, T), color=style.CURVE, line_width=2, legend_label="s(t)")
    g.line(T, bernstein.evaluate(sigma, T), color=style.SECOND, line_width=2, line_dash="dashed",
           legend_label="σ(t)")
    g.scatter("x", "y", source=fig.source("graph point"), color=style.SECOND, size=12, marker="diamond")
    style.legend_below(g, ncols=2)
    fig.layout = fig.with_readout("label", style.side_by_side(p, g))
    return fig


OFFSET_W = 1.3 * np.array([[1.0, -0.4], [0.55, 0.1], [1.0, 0.45]])  # a quintic bending most in the middle


def _ordinary_offset(points, d, t):
    """r + d n for an ordinary Bézier curve, point by point (n = (y', −x')/|r'|)."""
    r = bernstein.evaluate(points, t)
    h = bernstein.evaluate(curves.hodograph(points), t)
    speed = np.hypot(h[:, 0], h[:, 1])
    return r + d * np.column_stack([h[:, 1], -h[:, 0]]) / speed[:, None]


def _ordinary_cusps(points, d, t):
    """Where 1 + d κ changes sign on the grid t: the offset of an ordinary curve has a cusp."""
    f = 1 + d * curves.curvature(points, t)
    k = np.flatnonzero(np.sign(f[:-1]) * np.sign(f[1:]) < 0)
    return (t[k] * f[k + 1] - t[k + 1] * f[k]) / (f[k + 1] - f[k])


@register("S0.5-offsets")
def offsets_figure(d: float = -0.2):
    """S0.5: offsets r + d n of a PH quintic (rational, degree 9) and of an ordinary cubic."""
    w = OFFSET_W
    curve = ph.evaluate(w, T_FRAMES)
    kappa = ph.curvature(w, np.linspace(0, 1, 2001))
    rho = 1 / np.abs(kappa).max()
    ordinary_curve = bernstein.evaluate(ORDINARY, T_FRAMES)

    def compute(d):
        off = ph.offset(w, d)
        cusps = ph.offset_cusps(w, d)
        marks = off(cusps) if len(cusps) else np.zeros((0, 2))
        ord_cusps = _ordinary_cusps(ORDINARY, d, np.linspace(0, 1, 2001))
        ord_marks = _ordinary_offset(ORDINARY, d, ord_cusps) if len(ord_cusps) else np.zeros((0, 2))
        weights = off.weights
        text = (f"d = {d:+.2f}: the PH offset is rational of degree {off.degree}, weights from "
                f"{weights.min():.3g} to {weights.max():.3g} (all > 0); smallest radius of curvature "
                f"{rho:.3f}; {len(cusps)} cusp{'s' if len(cusps) != 1 else ''}"
                + (" at t = " + ", ".join(f"{c:.3f}" for c in cusps) if len(cusps) else ""))
        return {"offset": parts.xy(off(T_FRAMES)), "cusps": parts.xy(marks),
                "ordinary offset": parts.xy(_ordinary_offset(ORDINARY, d, T_FRAMES)),
                "ordinary cusps": parts.xy(ord_marks), "label": {"text": [text]}}

    fig = Figure("S0.5-offsets", compute, [Slider("d", "d", -0.6, 0.6, 0.05, d)],
                 caption="Offsets r + d n at signed distance d (n = (y′, −x′)/σ points to the right of "
                         "the direction of travel). Left: a PH quintic, whose offset is a rational "
                         "Bézier curve of degree 9 with positive weights, drawn by cagd.rational. "
                         "Right: an ordinary cubic, whose offset involves √(x′² + y′²) and is not "
                         "rational; it is computed point by point. When |d| reaches the radius of "
                         "curvature on the inner side of a bend, the offset develops cusps (diamonds) "
                         "and a swallowtail.",
                 alt="Two plots. Left: a PH quintic in blue with its offset curve in orange and diamond "
                     "markers at the offset's cusps. Right: an ordinary cubic with its offset drawn the "
                     "same way. A slider changes the offset distance d from −0.6 to 0.6.")
    p = parts.xy_plot("PH quintic: rational offset", (-0.4, 1.6), (-0.6, 1.4), equal_aspect=True)
    p.line(curve[:, 0], curve[:, 1], color=style.CURVE, line_width=style.CURVE_WIDTH, legend_label="r(t)")
    p.line("x", "y", source=fig.source("offset"), color=style.PALETTE["orange"], line_width=2,
           legend_label="r + d n")
    # (no legend entry: an empty source draws none; the caption names the diamonds)
    p.scatter("x", "y", source=fig.source("cusps"), color=style.WARNING, size=11, marker="diamond")
    style.legend_below(p, ncols=2)
    q = parts.xy_plot("ordinary cubic: offset not rational", (-0.5, 1.5), (-0.6, 1.4), equal_aspect=True)
    q.line(ordinary_curve[:, 0], ordinary_curve[:, 1], color=style.FADED_DARK, line_width=style.CURVE_WIDTH,
           legend_label="cubic")
    q.line("x", "y", source=fig.source("ordinary offset"), color=style.PALETTE["orange"], line_width=2,
           line_dash="dashed", legend_label="its offset")
    q.scatter("x", "y", source=fig.source("ordinary cusps"), color=style.WARNING, size=11, marker="diamond")
    style.legend_below(q, ncols=2)
    fig.layout = fig.with_readout("label", style.side_by_side(p, q))
    return fig


HERMITE_COLORS = [style.PALETTE["blue"], style.PALETTE["orange"], style.PALETTE["green"], style.PALETTE["purple"]]
HERMITE_DASHES = ["solid", "dashed", "dotdash", "dotted"]


HERMITE_ENDS = np.array([[0.0, 0.0], [1.0, 0.0]])
TANGENT_LENGTH = 1.5  # |r'(0)| = |r'(1)| = 1.5 |p1 − p0|


def _end_derivatives(p0: complex, p1: complex, theta0, theta1) -> tuple[complex, complex]:
    """r′(0) and r′(1) of the figure: length 1.5 |p1 − p0|, at the angles θ0, θ1 (degrees) to
    the chord."""
    return tuple(TANGENT_LENGTH * (p1 - p0) * np.exp(1j * np.radians(theta)) for theta in (theta0, theta1))


def _in_chord_frame(theta0, theta1):
    """The Hermite data of the chord from 0 to 1."""
    return (0j, 1 + 0j, *_end_derivatives(0j, 1 + 0j, theta0, theta1))


def _tangent_handle(i: int, theta) -> list:
    """Tangent handle i at the angle θ: the cubic Hermite control point b1 = p0 + r′(0)/3 (i = 0)
    or b2 = p1 − r′(1)/3 (i = 1), given by cagd for the chord 0 -> 1 as s = b_(i+1), so as the
    complex coefficients of (p0, p1): p0 + (p1 − p0) s = (1 − s) p0 + s p1."""
    _, _, d0, d1 = _in_chord_frame(theta, theta)
    cubic = bernstein.cubic_hermite(np.array([0.0, 0.0]), np.array([1.0, 0.0]),
                                    np.array([d0.real, d0.imag]), np.array([d1.real, d1.imag]))
    s = complex(*cubic[1 + i])
    return [1 - s, s]


@functools.cache
def _hermite_in_chord_frame(theta0, theta1):
    """cagd's four quintics, the good one and the cubic for the chord 0 -> 1 (one frame)."""
    p0, p1, d0, d1 = _in_chord_frame(theta0, theta1)
    found = ph.hermite_quintics(p0, p1, d0, d1)
    good = ph.good_of(found)
    cubic = bernstein.cubic_hermite(np.array([0.0, 0.0]), np.array([1.0, 0.0]),
                                    np.array([d0.real, d0.imag]), np.array([d1.real, d1.imag]))
    return found, good, cubic


def _similarity(points) -> np.ndarray:
    """Control points s_k of the chord 0 -> 1 as rows [1 − s_k, s_k]: p0 + (p1 − p0) s_k."""
    s = np.asarray(points)[:, 0] + 1j * np.asarray(points)[:, 1]
    return np.column_stack([1 - s, s])


@register("S0.6-hermite")
def hermite_figure(theta0: float = 45.0, theta1: float = -45.0):
    """S0.6: the four PH quintic Hermite interpolants, the good one, and the cubic Hermite curve,
    with draggable end points and end tangents."""

    def compute(theta0, theta1, points=HERMITE_ENDS):
        ends = np.asarray(points, dtype=float)
        p0, p1 = complex(*ends[0]), complex(*ends[1])
        d0, d1 = _end_derivatives(p0, p1, theta0, theta1)
        found = ph.hermite_quintics(p0, p1, d0, d1)
        good = ph.good_of(found)
        cubic = bernstein.cubic_hermite(ends[0], ends[1], np.array([d0.real, d0.imag]),
                                        np.array([d1.real, d1.imag]))
        out = {"points": parts.xy(ends)}
        for i, c in enumerate(found):
            out[f"quintic {i} points"] = parts.xy(c.points)
            out[f"quintic {i}"] = parts.xy(bernstein.evaluate(c.points, T_FRAMES))
        out["good points"] = parts.xy(good.points)
        out["good"] = parts.xy(bernstein.evaluate(good.points, T_FRAMES))
        out["cubic points"] = parts.xy(cubic)
        out["cubic"] = parts.xy(bernstein.evaluate(cubic, T_FRAMES))
        out["tangents"] = parts.xy([cubic[0], cubic[1], [np.nan, np.nan], cubic[2], cubic[3]])
        out["tangent handles"] = parts.xy(cubic[1:3])
        # the turning of the tangent and the table do not change when the data are moved, turned
        # or scaled (bending energy aside, given for a chord of length 1): the chord 0 -> 1
        unit, unit_good, _ = _hermite_in_chord_frame(theta0, theta1)
        for i, c in enumerate(unit):
            turns = ph.tangent_angle(c.w, T_FRAMES) / (2 * np.pi) if np.isfinite(c.rotation_index) else \
                np.full(len(T_FRAMES), np.nan)
            out[f"angle {i}"] = {"x": T_FRAMES, "y": turns - turns[0]}
        lines = [f"{i}: {c.label}: R = {c.rotation_index:.3f}, E = {c.bending_energy:.3g}"
                 + ("  ← good" if c.label == unit_good.label else "") for i, c in enumerate(unit)]
        out["label"] = {"text": ["\n".join(lines)]}
        return out

    stops = dict(start=-135, end=135, step=45, live_step=5)
    fig = Figure("S0.6-hermite", compute,
                 [Slider("theta0", "angle of r′(0)", value=theta0, **stops),
                  Slider("theta1", "angle of r′(1)", value=theta1, **stops)],
                 caption="First-order Hermite interpolation: drag the end points (round) and the "
                         "tangent handles (square). The end derivatives have length 1.5 |p1 − p0| at the "
                         "angles to the chord that the sliders show; a tangent handle sits at p0 + r′(0)/3 "
                         "or p1 − r′(1)/3 and, dropped, picks the nearest angle (45° steps in this page). The "
                         "four PH quintics that meet the data (thin, numbered as in the table) come from "
                         "the two signs of w2 = ±√r′(1) and of the root for w1; the good one (thick, "
                         "pale) has the least absolute rotation index. Black dashes: the ordinary cubic "
                         "Hermite curve of the same data, whose control polygon the end points and "
                         "handles form. The table gives each quintic's absolute rotation index R and "
                         "bending energy E (for a chord of length 1: E scales as 1/|p1 − p0|). Right: how "
                         "far the tangent of each quintic has turned; the rotation index is the total "
                         "up-and-down travel of its graph. Moving or turning the data moves and turns "
                         "the four curves with them: PH Hermite interpolation is similarity-invariant.",
                 alt="Four thin curves of different colours and dash patterns between two round "
                     "draggable end points, some with loops; one of them traced again by a thick pale "
                     "line; a black dashed cubic; two square draggable handles on short black segments "
                     "showing the end tangents. Right: the tangent angle of each quintic against t, in "
                     "the same colours. Two sliders set the angles of the end derivatives to the chord.")
    p = parts.xy_plot("drag the ends and the tangent handles", (-0.45, 1.45), (-0.75, 0.75),
                      equal_aspect=True, tools="reset,save")
    p.line("x", "y", source=fig.source("good"), color=style.PALETTE["sky"], line_width=9, alpha=0.5,
           legend_label="good one")
    for i in range(4):
        p.line("x", "y", source=fig.source(f"quintic {i}"), color=HERMITE_COLORS[i], line_width=2,
               line_dash=HERMITE_DASHES[i], legend_label=f"quintic {i}")
    p.line("x", "y", source=fig.source("cubic"), color=style.POLYGON, line_width=2, line_dash="dashed",
           legend_label="cubic Hermite")
    p.line("x", "y", source=fig.source("tangents"), color=style.POLYGON, line_width=3)
    ends = p.scatter("x", "y", source=fig.source("points"), color=style.POLYGON, fill_color="white",
                     line_width=2, size=style.POINT_SIZE + 2, legend_label="end points")
    p.scatter("x", "y", source=fig.source("tangent handles"), marker="square", size=style.POINT_SIZE + 2,
              color=style.SECOND, fill_color="white", line_width=3, legend_label="tangent handles")
    style.legend_below(p, ncols=3)
    q = style.new_plot("tangent angle θ(t) − θ(0), in turns", x_range=(-0.02, 1.02), x_label="t",
                       y_label="turns")
    for i in range(4):
        q.line("x", "y", source=fig.source(f"angle {i}"), color=HERMITE_COLORS[i], line_width=2,
               line_dash=HERMITE_DASHES[i])
    parts.guide(q, 0.0)

    # The browser places every curve on the dragged end points by the similarity
    # z -> p0 + (p1 − p0) z of the curves cagd computed for the chord 0 -> 1 (frames of the
    # two angles), then draws each from its control points with one Bernstein matrix.
    def placed(name):  # the matrix of a curve's control points, as a function of the angles
        def matrix(theta0, theta1):
            found, good, cubic = _hermite_in_chord_frame(theta0, theta1)
            points = {"good": good.points, "cubic": cubic, **{f"quintic {i}": c.points for i, c in enumerate(found)}}
            return _similarity(points[name])
        return matrix

    maps = []
    for name in [*(f"quintic {i}" for i in range(4)), "good", "cubic"]:
        matrix = placed(name)  # one function for the x and y maps: their matrices are sent once
        maps += [LinearMap(f"{name} points", c, matrix, input=("x", "y"), complex_part=part)
                 for c, part in (("x", "real"), ("y", "imag"))]
    quintic_basis = bernstein.basis_matrix(5, T_FRAMES)  # one matrix for the five quintics
    for name in [*(f"quintic {i}" for i in range(4)), "good"]:
        maps += [LinearMap(name, c, quintic_basis, input=c, from_source=f"{name} points") for c in ("x", "y")]
    selections = {"cubic": bernstein.basis_matrix(3, T_FRAMES),
                  "tangents": np.array([[1, 0, 0, 0], [0, 1, 0, 0], [np.nan] * 4, [0, 0, 1, 0], [0, 0, 0, 1.0]]),
                  "tangent handles": np.array([[0, 1, 0, 0], [0, 0, 1, 0.0]])}
    for name, matrix in selections.items():
        maps += [LinearMap(name, c, matrix, input=c, from_source="cubic points") for c in ("x", "y")]
    fig.draggable(p, "points", {"points": ("x", "y")}, maps=maps, pinned=(), renderer=ends,
                  stop_handles=StopHandles("tangent handles", ("theta0", "theta1"), _tangent_handle))
    fig.layout = fig.with_readout("label", style.side_by_side(p, q), preformatted=True)
    return fig
