"""Figures of Chapter 4, rational Bézier curves (Chang Ch. 4; Štampar Section 3)."""

from __future__ import annotations

import numpy as np
from bokeh.models import ColorBar, FixedTicker, LinearColorMapper

from ... import bernstein, circle, rational
from .. import parts, style
from ..figure import ColumnSlider, Figure, Handles, LinearMap, Slider, register

T = parts.T
ARC = np.linspace(0.0, np.pi / 2, 91)


def _plot(title, x_range, y_range, **kwargs):
    return parts.xy_plot(title, x_range, y_range, equal_aspect=True, **kwargs)


def _draggable_points(p, fig, legend_label=None):
    """The control polygon of source "points", whose vertices the reader drags."""
    return parts.control_polygon(p, fig.source("points"), legend_label=legend_label, draggable=True)


def _against_the_circle(fig, title, x_range, y_range, curve_label):
    """A plot of the unit circle with the figure's sources "polygon" and "curve" on it."""
    p = _plot(title, x_range, y_range)
    t = np.linspace(0, 2 * np.pi, 241)
    p.line(np.cos(t), np.sin(t), color=style.FADED, line_width=2, legend_label="unit circle")
    parts.control_polygon(p, fig.source("polygon"))
    p.line("x", "y", source=fig.source("curve"), color=style.CURVE, line_width=style.CURVE_WIDTH,
           legend_label=curve_label)
    style.legend_below(p)
    return p


def _describe_lambda(lam: float) -> str:
    """What the quarter-circle cubic of parameter λ does (Chang C4.1–C4.3)."""
    if lam == 0:
        return "λ = 0: the control points coincide in pairs, the curve is the chord"
    if lam == circle.LAMBDA0:
        return f"λ = λ0 = 4(√2 − 1)/3 = {circle.LAMBDA0:.5f}: the midpoint P(1/2) is on the circle and max |ε| is A/432"
    if np.isclose(lam, 2 / 3):
        return "λ = 2/3: a quadratic parabola written as a cubic"
    if np.isclose(lam, 1.0):
        return "λ = 1: a double control point"
    if np.isclose(lam, circle.CUSP_LAMBDA):
        return "λ = 2: a cusp at t = 1/2"
    if lam > 2:
        s, t = circle.double_point(lam)
        return f"λ > 2: a loop, P({s:.3f}) = P({t:.3f})"
    roots = circle.inflection_parameters(lam)
    if len(roots):
        return "1 < λ < 2: inflections at t = " + ", ".join(f"{r:.3f}" for r in roots)
    return "no inflection, no cusp, no loop"


@register("C4.1-quarter-circle")
def quarter_circle_figure(lam: float = circle.LAMBDA0):
    """C4.1–C4.3: the cubic (1,0), (1,λ), (λ,1), (0,1) against the quarter circle, and ε(t)."""

    def compute(lam):
        points = circle.quarter_circle_cubic(lam)
        curve = bernstein.evaluate(points, T)
        marks = [bernstein.evaluate(points, t) for t in circle.inflection_parameters(lam)]
        if lam > 2:
            marks.append(bernstein.evaluate(points, circle.double_point(lam)[0]))
        elif np.isclose(lam, 2.0):
            marks.append(bernstein.evaluate(points, 0.5))
        marks = np.array(marks).reshape(-1, 2)
        return {"curve": parts.xy(curve), "polygon": parts.xy(points), "marks": parts.xy(marks),
                "error": {"x": T, "y": circle.radial_error(lam, T)},
                "label": {"text": [_describe_lambda(lam) + f";  max |ε| = {np.abs(circle.radial_error(lam, T)).max():.5f}"]}}

    # steps of 1/30 hit 2/3, 1, 4/3, 2 and 2.5 exactly; the irrational λ0 is a stop of its own
    fig = Figure("C4.1-quarter-circle", compute,
                 [Slider("lam", "λ", 0, 3, 1 / 30, lam, extra=(circle.LAMBDA0,))],
                 caption="A cubic with control points (1, 0), (1, λ), (λ, 1), (0, 1) against the "
                         "quarter of the unit circle, and its radial error ε(t) = x² + y² − 1. At "
                         "λ0 = 4(√2 − 1)/3 ≈ 0.5523 (where the slider starts) ε is at most "
                         "A/432 ≈ 5.45 · 10⁻⁴; λ = 2/3 gives a parabola, 1 < λ < 2 two inflections, "
                         "λ = 2 a cusp, λ > 2 a loop.",
                 alt="Left: the unit quarter circle in grey, a cubic Bézier curve and its control "
                     "polygon; marked points show inflections, the cusp or the double point. Right: "
                     "the radial error as a function of t. A slider moves λ from 0 to 3.")
    p = _plot("the cubic and the quarter circle", (-0.6, 1.9), (-0.6, 1.9))
    p.line(np.cos(ARC), np.sin(ARC), color=style.FADED, line_width=2, legend_label="unit circle")
    parts.control_polygon(p, fig.source("polygon"))
    p.line("x", "y", source=fig.source("curve"), color=style.CURVE, line_width=style.CURVE_WIDTH, legend_label="P")
    p.scatter("x", "y", source=fig.source("marks"), color=style.WARNING, size=11, marker="diamond",
              legend_label="inflection / cusp / double point")
    style.legend_below(p, ncols=2)
    q = style.new_plot("radial error ε(t) (axis follows the data)", x_range=(-0.02, 1.02), x_label="t",
                       y_label="ε")
    q.line("x", "y", source=fig.source("error"), color=style.SECOND, line_width=2)
    # the page draws the cubic itself, from each frame's control points
    fig.draw_from_frames(parts.xy_maps("curve", bernstein.basis_matrix(3, T), from_source="polygon"))
    fig.layout = fig.with_readout("label", style.side_by_side(p, q))
    return fig


def _inner_weight_sliders(weights, top: float = 4):
    """Sliders for w₁ and w₂ of a rational cubic, setting the draggable points' w column."""
    return [ColumnSlider(f"w{i}", f"weight w{'₁₂'[i - 1]}", 0.1, top, 0.1, float(weights[i]), column="w", index=i)
            for i in (1, 2)]


RATIONAL_CUBIC = np.array([[0.0, 0.0], [0.2, 1.0], [0.9, 1.1], [1.0, 0.0]])


@register("C4.4-weights")
def weights_figure():
    """C4.4, S3: drag the control points and change the inner weights of a rational cubic."""
    n = len(RATIONAL_CUBIC) - 1
    w0 = np.ones(n + 1)

    def compute(points=RATIONAL_CUBIC, weights=w0):
        points = np.asarray(points, dtype=float)
        return {"points": {"x": points[:, 0], "y": points[:, 1], "w": np.asarray(weights, dtype=float)},
                "curve": parts.xy(rational.evaluate(points, weights, T)),
                "polynomial": parts.xy(bernstein.evaluate(points, T))}

    controls = _inner_weight_sliders(w0, top=5)
    fig = Figure("C4.4-weights", compute, controls,
                 caption="A rational cubic: raising a weight pulls the curve toward its control "
                         "point, lowering it pushes the curve away; with all weights equal it is the "
                         "polynomial curve (dashed). The curve always stays in the convex hull of the "
                         "control points and interpolates the end points.",
                 alt="A rational cubic Bézier curve with a draggable control polygon and, dashed, the "
                     "polynomial curve with the same control points; two sliders change the weights "
                     "of the inner control points.")
    p = _plot("rational cubic — drag the points", (-0.3, 1.3), (-0.3, 1.3), tools="reset,save")
    p.line("x", "y", source=fig.source("polynomial"), color=style.FADED, line_dash="dashed", line_width=2,
           legend_label="all weights 1")
    p.line("x", "y", source=fig.source("curve"), color=style.CURVE, line_width=style.CURVE_WIDTH,
           legend_label="rational curve")
    handles = _draggable_points(p, fig, None)
    style.legend_below(p, ncols=2)
    basis = bernstein.basis_matrix(n, T)
    maps = parts.xy_maps("curve", basis, weights="w")
    maps += parts.xy_maps("polynomial", basis)
    fig.draggable(p, "points", {"points": ("x", "y"), "weights": "w"}, maps=maps, pinned=(), renderer=handles)
    fig.layout = p
    return fig


@register("C4.5-arc")
def circular_arc_figure(theta: float = 0.0):
    """C4.5: the exact circular arc from (cos θ, sin θ) to (−cos θ, sin θ) as a rational cubic."""

    def compute(theta):
        arc = rational.circular_arc(theta)
        lam, omega = rational.circular_arc_parameters(theta)
        curve = rational.evaluate(arc.points, arc.weights, T)
        radius_error = np.max(np.abs(np.hypot(curve[:, 0], curve[:, 1]) - 1))
        text = (f"θ = {theta:.2f}: λ = {lam:.4f}, ω = {omega:.4f}; "
                f"max | |P(t)| − 1 | = {radius_error:.1e}")
        return {"curve": parts.xy(curve), "polygon": {**parts.xy(arc.points), "w": np.asarray(arc.weights, float)},
                "label": {"text": [text]}}

    fig = Figure("C4.5-arc", compute, [Slider("theta", "θ", -0.5, 1.5, 0.02, theta)],
                 caption="An exact circular arc, symmetric about the y-axis, from (cos θ, sin θ) "
                         "through (0, 1): a rational cubic with weights 1, ω, ω, 1, where "
                         "λ = 2cos θ/(1 + 2 sin θ) and ω = (1 + 2 sin θ)/3. θ = 0 gives the "
                         "semicircle with control points (1,0), (1,2), (−1,2), (−1,0) and ω = 1/3.",
                 alt="The unit circle in grey, a rational cubic arc on it in blue and its control "
                     "polygon; a slider changes the angle θ of the arc's end points.")
    p = _against_the_circle(fig, "exact arc", (-2.2, 2.2), (-1.3, 2.6), "rational cubic")
    # the page draws the arc itself, from each frame's control points and weights
    fig.draw_from_frames(parts.xy_maps("curve", bernstein.basis_matrix(3, T), weights="w", from_source="polygon"))
    fig.layout = fig.with_readout("label", p)
    return fig


SHAPE_COLORS = [style.PALETTE["sky"], style.PALETTE["green"], style.PALETTE["orange"],
                style.PALETTE["black"], style.PALETTE["purple"]]


@register("C4.6-classification")
def classification_figure():
    """C4.6: the (λ, μ) plane of cubics (1,0), (1,λ), (μ,1), (0,1); drag the point, see the curve."""
    lams = np.linspace(0.01, 4.0, 160)
    codes = circle.classification_grid(lams, lams)  # rows: μ, columns: λ
    start = np.array([2.6, 2.2])

    def compute(choice=start):
        lam, mu = np.asarray(choice, dtype=float).reshape(2)
        return {"choice": {"x": [lam], "y": [mu]},
                "curve": parts.xy(bernstein.evaluate(circle.tangent_cubic(lam, mu), T)),
                "polygon": parts.xy(circle.tangent_cubic(lam, mu))}

    fig = Figure("C4.6-classification", compute,
                 caption="Shapes of planar cubics with control points (1, 0), (1, λ), (μ, 1), (0, 1): "
                         "ordinary for λ, μ ≤ 1; one inflection when one of them exceeds 1; with both "
                         "above 1, two inflections, a cusp or a loop as λμ is >, = or < 4(λ − 1)(μ − 1). "
                         "Drag the point in the (λ, μ) plane.",
                 alt="Left: a map of the λ–μ plane coloured by the shape of the cubic, with a draggable "
                     "marker; right: the cubic and its control polygon for the marked λ and μ.")
    mapper = LinearColorMapper(palette=SHAPE_COLORS, low=-0.5, high=len(circle.SHAPES) - 0.5)
    p = style.new_plot("shape regions — drag the point", x_range=(0, 4), y_range=(0, 4), x_label="λ",
                       y_label="μ", tools="reset,save")
    p.image(image=[codes.astype(float)], x=0, y=0, dw=4, dh=4, color_mapper=mapper)
    cusp_lams = np.linspace(4 / 3 + 1e-3, 4, 200)
    cusp_mus = circle.cusp_curve(cusp_lams)
    keep = (cusp_mus > 0) & (cusp_mus <= 4)
    p.line(cusp_lams[keep], cusp_mus[keep], color="white", line_width=2)
    handle = p.scatter("x", "y", source=fig.source("choice"), size=16, color="white", line_color="black",
                       line_width=3)
    bar = ColorBar(color_mapper=mapper, major_label_overrides={i: s for i, s in enumerate(circle.SHAPES)},
                   ticker=FixedTicker(ticks=list(range(len(circle.SHAPES)))),
                   label_standoff=6, width=12)
    p.add_layout(bar, "right")
    q = _plot("the cubic", (-0.8, 4.2), (-0.8, 4.2), tools="reset,save")
    parts.control_polygon(q, fig.source("polygon"), legend_label=None)
    q.line("x", "y", source=fig.source("curve"), color=style.CURVE, line_width=style.CURVE_WIDTH)
    # the curve is affine in (λ, μ): x = B0 + B1 + μ B2, y = λ B1 + B2 + B3
    b = bernstein.basis_matrix(3, T)
    maps = [LinearMap("curve", "x", b[:, [2]], input="y", offset=b[:, 0] + b[:, 1]),
            LinearMap("curve", "y", b[:, [1]], input="x", offset=b[:, 2] + b[:, 3]),
            LinearMap("polygon", "x", np.array([[0.0], [0.0], [1.0], [0.0]]), input="y", offset=[1, 1, 0, 0]),
            LinearMap("polygon", "y", np.array([[0.0], [1.0], [0.0], [0.0]]), input="x", offset=[0, 0, 1, 1])]
    fig.draggable(p, "choice", {"choice": ("x", "y")}, maps=maps, pinned=(), renderer=handle)
    fig.layout = style.side_by_side(p, q)
    return fig


@register("S3-subdivision")
def rational_subdivision_figure(t0: float = 0.5):
    """S3: subdivision and extrapolation of a rational cubic through homogeneous coordinates."""
    n = len(RATIONAL_CUBIC) - 1
    w_start = np.array([1.0, 2.0, 0.5, 1.0])

    def compute(t0, points=RATIONAL_CUBIC, weights=w_start):
        points = np.asarray(points, dtype=float)
        left, right = rational.subdivide(points, weights, t0)
        out = {"points": {"x": points[:, 0], "y": points[:, 1], "w": np.asarray(weights, dtype=float)},
               "curve": parts.xy(rational.evaluate(points, weights, T))}
        for name, piece in (("left", left), ("right", right)):
            h = piece.homogeneous  # (w_i b_i, w_i): its points are defined even where w_i <= 0
            out[name] = {"x": h[:, 0] / h[:, 2], "y": h[:, 1] / h[:, 2]}
            out[name + " weights"] = {"x": np.arange(n + 1) + (0.0 if name == "left" else 0.4),
                                      "y": h[:, 2]}
        return out

    controls = [Slider("t0", "t₀", -1, 2, 0.05, t0), *_inner_weight_sliders(w_start)]
    fig = Figure("S3-subdivision", compute, controls,
                 caption="Subdividing a rational cubic at t₀: the de Casteljau algorithm runs on the "
                         "homogeneous points (w_i b_i, w_i), then each piece is projected back. Inside "
                         "[0, 1] all new weights are positive; extrapolating (t₀ < 0 or t₀ > 1) can make "
                         "some weight zero or negative, as the bar chart shows — the piece then loses "
                         "its convex hull property and may pass through infinity.",
                 alt="Left: a rational cubic split at t0 into two pieces whose control polygons are "
                     "drawn in blue and orange; right: a bar chart of the weights of both pieces, with "
                     "the zero line. A slider moves t0 from −1 to 2, two sliders set the inner weights, "
                     "and the control points can be dragged.")
    p = _plot("subdivision at t₀ — drag the points", (-0.6, 1.6), (-0.6, 1.6), tools="reset,save")
    p.line("x", "y", source=fig.source("curve"), color=style.FADED, line_width=4, legend_label="curve on [0, 1]")
    for name, color in (("left", style.PALETTE["blue"]), ("right", style.PALETTE["orange"])):
        p.line("x", "y", source=fig.source(name), color=color, line_dash="dashed", line_width=1.5,
               legend_label=f"{name} polygon")
        p.scatter("x", "y", source=fig.source(name), color=color, size=7)
    handles = _draggable_points(p, fig, None)
    style.legend_below(p, ncols=1)
    q = style.new_plot("weights of the two pieces", x_range=(-0.6, 4.0), y_range=(-6, 6), x_label="index i",
                       y_label="w_i")
    q.vbar(x="x", top="y", width=0.35, source=fig.source("left weights"), color=style.PALETTE["blue"],
           legend_label="left piece")
    q.vbar(x="x", top="y", width=0.35, source=fig.source("right weights"), color=style.PALETTE["orange"],
           legend_label="right piece")
    parts.guide(q, color=style.POLYGON)
    q.legend.location = "top_left"
    basis = bernstein.basis_matrix(n, T)

    def piece(k):
        return lambda t0: parts.homogeneous_matrix_of(lambda b, w: rational.subdivide(b, w, t0)[k], n)

    maps = parts.xy_maps("curve", basis, weights="w")
    for k, name in enumerate(("left", "right")):
        maps += parts.xy_maps(name, piece(k), weights="w")
        maps.append(LinearMap(name + " weights", "y", piece(k), input="w"))
    fig.draggable(p, "points", {"points": ("x", "y"), "weights": "w"}, maps=maps, pinned=(), renderer=handles)
    fig.layout = style.side_by_side(p, q)
    return fig


#: fewer samples for curves stored in every frame (page weight); dots at t = 0, 0.1, ..., 1
T_FRAMES = np.linspace(0.0, 1.0, 61)
T_DOTS = np.linspace(0.0, 1.0, 11)


def _numbers(values, digits: int = 3) -> str:
    return ", ".join(f"{v:.{digits}f}" for v in values)


def _parameter_dots(p, fig, source: str, label: str, color, marker: str, size: int = 9):
    return p.scatter("x", "y", source=fig.source(source), marker=marker, size=size, color=color,
                     fill_color=color if marker == "circle" else "white", line_width=2, legend_label=label)


@register("S3-standard-form")
def standard_form_figure(w0: float = 2.5, w3: float = 0.5):
    """S3, Štampar Theorem 3.2: any rational cubic and its standard form w̃_0 = w̃_3 = 1."""
    points = RATIONAL_CUBIC
    phi_t = np.linspace(0.0, 1.0, 41)

    def compute(w0, w3):
        w = np.array([w0, 1.0, 1.0, w3])
        w_std = rational.standard_form(points, w)
        rho = (w3 / w0) ** (1 / 3)  # the ρ of the proof: R̃(t) = R(φ(t)), φ = mobius(., ρ)
        text = f"w = ({_numbers(w, 2)})  →  standard form w̃ = ({_numbers(w_std)});  ρ = (w₃/w₀)^(1/3) = {rho:.3f}"
        return {"polygon": {**parts.xy(points), "w": w}, "curve": parts.xy(rational.evaluate(points, w, T_FRAMES)),
                "original": parts.xy(rational.evaluate(points, w, T_DOTS)),
                "standard": parts.xy(rational.evaluate(points, w_std, T_DOTS)),
                "phi": {"x": phi_t, "y": rational.mobius(phi_t, rho)},
                "phi dots": {"x": T_DOTS, "y": rational.mobius(T_DOTS, rho)},
                "label": {"text": [text]}}

    controls = [Slider("w0", "end weight w₀", 0.25, 2.5, 0.25, w0),
                Slider("w3", "end weight w₃", 0.25, 2.5, 0.25, w3)]
    fig = Figure("S3-standard-form", compute, controls,
                 caption="Standard form (Štampar, Theorem 3.2). A rational cubic with weights w₀, 1, 1, "
                         "w₃ and its standard form w̃ with w̃₀ = w̃₃ = 1 trace the same curve with the "
                         "same control points, but pass it at different speeds: the dots at t = 0, "
                         "0.1, …, 1 of one do not match those of the other. The standard form at t is "
                         "the original curve at φ(t) = t / (ρ(1 − t) + t), ρ = (w₃/w₀)^(1/3) (second plot).",
                 alt="Left: a rational cubic, its control polygon, filled circles at the parameters 0, "
                     "0.1, up to 1 for the given weights, and hollow diamonds at the same parameters "
                     "for the standard-form weights; both sets of dots lie on the same curve. Right: "
                     "the graph of the reparametrization φ with the eleven parameters marked. Two "
                     "sliders set the end weights w0 and w3; a line of text gives both weight vectors "
                     "and ρ.")
    p = _plot("one curve, two parametrizations", (-0.15, 1.15), (-0.15, 1.25))
    parts.control_polygon(p, fig.source("polygon"))
    p.line("x", "y", source=fig.source("curve"), color=style.CURVE, line_width=style.CURVE_WIDTH, legend_label="curve")
    _parameter_dots(p, fig, "original", "R(t), weights w", style.SECOND, "circle")
    _parameter_dots(p, fig, "standard", "R̃(t), weights w̃", style.REFERENCE, "diamond", size=12)
    style.legend_below(p, ncols=2)
    q = style.new_plot("the reparametrization φ", x_range=(-0.03, 1.03), y_range=(-0.03, 1.03),
                       x_label="t (standard form)", y_label="φ(t) (original)")
    q.line([0, 1], [0, 1], color=style.FADED, line_dash="dashed")
    q.line("x", "y", source=fig.source("phi"), color=style.REFERENCE, line_width=2)
    q.scatter("x", "y", source=fig.source("phi dots"), marker="diamond", size=10, color=style.REFERENCE,
              fill_color="white", line_width=2)
    # the page draws the curve itself, from the control points and each frame's weights
    fig.draw_from_frames(parts.xy_maps("curve", bernstein.basis_matrix(len(points) - 1, T_FRAMES), weights="w",
                                       from_source="polygon"))
    fig.layout = fig.with_readout("label", style.side_by_side(p, q))
    return fig


@register("S3-elevation")
def rational_elevation_figure(r: int = 2):
    """S3: degree elevation of a rational cubic through its homogeneous control points."""
    n = len(RATIONAL_CUBIC) - 1
    w_start = np.array([1.0, 2.0, 0.5, 1.0])
    stations = np.arange(n + 1) / n  # where the weights w_i are drawn: the Greville abscissae i/n
    t_check = T_FRAMES

    def compute(r, points=RATIONAL_CUBIC, weights=w_start):
        points, weights = np.asarray(points, dtype=float), np.asarray(weights, dtype=float)
        elevated = rational.elevate(points, weights, r)
        h = elevated.homogeneous  # rows (w_i b_i, w_i) of degree n + r
        return {"points": {"x": points[:, 0], "y": points[:, 1], "w": weights, "s": stations},
                "curve": parts.xy(rational.evaluate(points, weights, T)),
                "elevated": {"x": h[:, 0] / h[:, 2], "y": h[:, 1] / h[:, 2]},
                "elevated curve": parts.xy(elevated(t_check)),
                "elevated weights": {"x": np.arange(n + r + 1) / (n + r), "y": h[:, 2]},
                "weight function": {"x": T, "y": bernstein.evaluate(weights, T)}}

    controls = [Slider("r", "elevations r", 0, 10, 1, r), *_inner_weight_sliders(w_start)]
    fig = Figure("S3-elevation", compute, controls,
                 caption="Degree elevation of a rational cubic, r times: the homogeneous points "
                         "(w_i b_i, w_i) are elevated like the control points of a polynomial curve, "
                         "then projected back. The new weights (second plot) are convex combinations of the "
                         "old ones, so they stay positive; they are the Bernstein coefficients of the "
                         "weight function ω(t) in degree 3 + r and approach its graph. The curve does "
                         "not change (the dashed curve is evaluated from the elevated data).",
                 alt="Left: a rational cubic with a draggable control polygon of four points and an "
                     "elevated control polygon with more, smaller points closer to the curve, with a "
                     "dashed curve from the elevated data on top of the original. Right: the original "
                     "weights as hollow circles, the elevated weights as stems and the weight function "
                     "as a line. A slider sets the number r of elevations from 0 to 10, two sliders "
                     "set the inner weights.")
    p = _plot("elevated polygon — drag the points", (-0.3, 1.3), (-0.3, 1.3), tools="reset,save")
    p.line("x", "y", source=fig.source("curve"), color=style.PALETTE["sky"], line_width=7, legend_label="curve")
    p.line("x", "y", source=fig.source("elevated curve"), color=style.CURVE, line_width=2, line_dash="dashed",
           legend_label="from the elevated data")
    p.line("x", "y", source=fig.source("elevated"), color=style.SECOND, line_width=1.5,
           legend_label="elevated polygon")
    p.scatter("x", "y", source=fig.source("elevated"), color=style.SECOND, size=6)
    handles = _draggable_points(p, fig, "control polygon")
    style.legend_below(p, ncols=2)
    q = style.new_plot("weights, drawn at i/(3 + r)", x_range=(-0.05, 1.05), y_range=(0, 4.2), x_label="i/(3 + r)",
                       y_label="weight")
    q.line("x", "y", source=fig.source("weight function"), color=style.FADED, line_width=2,
           legend_label="ω(t) = Σ w_i B_i³(t)")
    q.segment(x0="x", y0=0, x1="x", y1="y", source=fig.source("elevated weights"), color=style.SECOND, line_width=2)
    q.scatter("x", "y", source=fig.source("elevated weights"), color=style.SECOND, size=7, legend_label="elevated")
    q.scatter("s", "w", source=fig.source("points"), color=style.POLYGON, fill_color="white", size=10, line_width=2,
              legend_label="w_i")
    style.legend_below(q, ncols=2)

    def elevation(r):
        return parts.homogeneous_matrix_of(lambda b, w: rational.elevate(b, w, r), n)

    def elevated_curve(r):
        return bernstein.basis_matrix(n + r, t_check) @ elevation(r)

    basis = bernstein.basis_matrix(n, T)
    maps = parts.xy_maps("curve", basis, weights="w")
    maps += parts.xy_maps("elevated", elevation, weights="w")
    maps += parts.xy_maps("elevated curve", elevated_curve, weights="w")
    # the stations i/(3 + r) are the elevation of the stations i/3 (linear precision)
    maps += [LinearMap("elevated weights", "x", elevation, input="s"),
             LinearMap("elevated weights", "y", elevation, input="w"),
             LinearMap("weight function", "y", basis, input="w")]
    fig.draggable(p, "points", {"points": ("x", "y"), "weights": "w"}, maps=maps, pinned=("s",), renderer=handles)
    fig.layout = style.side_by_side(p, q)
    return fig


@register("S3.2-equal-ratios")
def equal_ratios_figure(k: float = 1.0):
    """S3.2, Štampar fig. 18: every Farin ratio times ρ (weights w_i ρ^i): the same curve."""
    points = RATIONAL_CUBIC
    n = len(points) - 1
    w = np.ones(n + 1)  # Štampar's figure 18 starts from equal weights: every f_i a midpoint

    def compute(k):
        rho = 2.0 ** k
        # w_i ρ^i = ρ^n · (ρ^-(n-i) w_i): the reparametrization of Theorem 3.2 with 1/ρ, rescaled
        w_rho = rational.scale_weights(rational.reparametrize(w, 1 / rho), rho ** n)
        text = (f"ρ = {rho:.3f}: weights w_i ρ^i = ({_numbers(w_rho)}), ratios w_(i+1) : w_i = "
                f"({_numbers(w_rho[1:] / w_rho[:-1])});   standard form ({_numbers(rational.standard_form(points, w_rho))})")
        return {"polygon": parts.xy(points), "start curve": parts.xy(rational.evaluate(points, w, T)),
                "curve": parts.xy(rational.evaluate(points, w_rho, T_FRAMES)),
                "start farin": parts.xy(rational.farin_points(points, w)),
                "farin": parts.xy(rational.farin_points(points, w_rho)),
                "start dots": parts.xy(rational.evaluate(points, w, T_DOTS)),
                "dots": parts.xy(rational.evaluate(points, w_rho, T_DOTS)),
                "weights": {"x": np.arange(n + 1), "y": w_rho},
                "label": {"text": [text]}}

    controls = [Slider("k", "log₂ ρ", -2, 2, 0.1, k)]
    fig = Figure("S3.2-equal-ratios", compute, controls,
                 caption="Equal ratios give the same curve (Štampar, figure 18). Start from equal "
                         "weights, every Farin point at the midpoint of its edge (hollow squares), and "
                         "multiply every ratio w_(i+1) : w_i by the same ρ, that is, the weights by ρ^i. "
                         "Every Farin point moves (filled squares), but the curve computed from the new "
                         "weights (dashed) stays on the old one (grey): only its parametrization changes, "
                         "as the dots at t = 0, 0.1, …, 1 show. The standard form of the weights stays "
                         "1, 1, 1, 1. The second plot shows the weights ρ^i: on a logarithmic axis, a "
                         "straight line.",
                 alt="A rational cubic in grey with its control polygon; a dashed curve from the new "
                     "weights lies exactly on it. Filled squares mark the Farin points for the current "
                     "ρ and hollow squares those for ρ = 1; filled circles mark the curve points at "
                     "t = 0, 0.1, up to 1 and small grey dots the same parameters for ρ = 1. Right: the "
                     "four weights on a logarithmic axis, on a straight line. A slider "
                     "sets log2 of ρ from −2 to 2 (ρ from 1/4 to 4), and a line of text lists the "
                     "weights, their ratios and their standard form.")
    p = _plot("equal ratios on every edge", (-0.15, 1.15), (-0.15, 1.25))
    parts.control_polygon(p, fig.source("polygon"))
    p.line("x", "y", source=fig.source("start curve"), color=style.FADED, line_width=7, legend_label="curve, ρ = 1")
    p.line("x", "y", source=fig.source("curve"), color=style.CURVE, line_width=2, line_dash="dashed",
           legend_label="curve, weights w_i ρ^i")
    p.scatter("x", "y", source=fig.source("start dots"), color=style.FADED_DARK, size=5)
    _parameter_dots(p, fig, "dots", "R(t), t = 0, 0.1, …, 1", style.CURVE, "circle", size=8)
    p.scatter("x", "y", source=fig.source("start farin"), marker="square", size=11, color=style.SECOND,
              fill_color="white", line_width=2, legend_label="Farin points, ρ = 1")
    p.scatter("x", "y", source=fig.source("farin"), marker="square", size=11, color=style.SECOND,
              legend_label="Farin points")
    style.legend_below(p, ncols=2)
    q = style.new_plot("weights w_i ρ^i (logarithmic axis)", x_range=(-0.4, n + 0.4), y_range=(1e-2, 1e2),
                       x_label="i", y_label="weight", y_axis_type="log")
    q.line([0, n], [1, 1], color=style.FADED, line_width=2, line_dash="dashed")
    q.line("x", "y", source=fig.source("weights"), color=style.SECOND, line_width=1.5)
    q.scatter("x", "y", source=fig.source("weights"), color=style.SECOND, size=9)
    q.xaxis.ticker = list(range(n + 1))
    fig.layout = fig.with_readout("label", style.side_by_side(p, q))
    return fig


@register("C4.3-gc1-circle")
def gc1_circle_figure(lam: float = 0.55):
    """C4.3 fig. 4.10: a GC1 'circle' of four cubic quarter arcs, and its radial error."""

    def distance_error(lam):
        curve = np.vstack([bernstein.evaluate(a, T) for a in circle.gc1_circle(lam)])
        return curve, np.abs(np.hypot(curve[:, 0], curve[:, 1]) - 1).max()

    best = distance_error(circle.LAMBDA0)[1]

    def compute(lam):
        arcs = circle.gc1_circle(lam)
        polygon = np.vstack(arcs)  # consecutive arcs share an end point: one closed chain
        curve, error = distance_error(lam)
        return {"curve": parts.xy(curve), "polygon": parts.xy(polygon),
                "label": {"text": [f"λ = {lam:.2f}: max | |P(t)| − 1 | = {error:.5f} "
                                   f"(at λ0 = {circle.LAMBDA0:.5f} it is {best:.5f})"]}}

    fig = Figure("C4.3-gc1-circle", compute, [Slider("lam", "λ", 0.3, 1, 0.02, lam)],
                 caption="Four cubic quarter arcs joined with GC1 continuity make a closed curve close "
                         "to the unit circle; λ sets the inner control points (1, ±λ), (±λ, 1). No "
                         "polynomial curve is exactly a circle, whatever λ.",
                 alt="A closed curve of four cubic Bézier arcs around the unit circle, with the twelve-"
                     "edge control polygon; a slider changes λ.")
    p = _against_the_circle(fig, "four quarter arcs", (-1.6, 1.6), (-1.6, 1.6), "GC1 curve")
    # the page draws the four arcs itself, each from its four control points in the polygon
    fig.draw_from_frames(parts.xy_maps("curve", np.kron(np.eye(4), bernstein.basis_matrix(3, T)),
                                       from_source="polygon"))
    fig.layout = fig.with_readout("label", p)
    return fig


FARIN_CUBIC = np.array([[0.0, 0.0], [0.3, 1.1], [1.2, 1.5], [1.6, 0.3]])
#: where a Farin point may stop on its edge: f_i = (1 - s) b_i + s b_(i+1), s = k/240
FARIN_STOPS = np.arange(1, 240) / 240


@register("S3.2-farin-points")
def farin_points_figure():
    """S3.2 (Štampar fig. 17): drag the Farin points along the edges; the weights follow."""
    n = len(FARIN_CUBIC) - 1
    w_start = np.array([1.0, 2.0, 2.0, 1.0])  # ratios 2, 1, 1/2: stops s = 2/3, 1/2, 1/3

    def compute(points=FARIN_CUBIC, weights=w_start):
        points, weights = np.asarray(points, dtype=float), np.asarray(weights, dtype=float)
        return {"points": {"x": points[:, 0], "y": points[:, 1], "w": weights},
                "farin": parts.xy(rational.farin_points(points, weights)),
                "curve": parts.xy(rational.evaluate(points, weights, T)),
                "weights": {"x": np.arange(n + 1), "y": weights}}

    # every stop of every edge, and the ratio w_(i+1) / w_i it stands for, both from cagd
    edges = [FARIN_CUBIC[i:i + 2] for i in range(n)]
    tracks = np.array([[rational.farin_points(e, [1 - s, s])[0] for s in FARIN_STOPS] for e in edges])
    factors = np.array([[rational.weights_from_farin_points(e, [f])[1] for f in track]
                        for e, track in zip(edges, tracks)])
    fig = Figure("S3.2-farin-points", compute,
                 caption="The Farin points (squares) of a rational cubic, one on each edge of the "
                         "control polygon, dividing it in the ratio w_(i+1) : w_i. Drag one along its "
                         "edge: the weights change (right, with w₀ = 1 kept), and the curve follows. "
                         "Toward b_(i+1) raises w_(i+1) relative to w_i and pulls the curve to b_(i+1).",
                 alt="Left: a fixed control polygon of four points with a rational cubic curve and "
                     "three square handles on the edges, which can be dragged along their edges; right: "
                     "a bar chart of the four weights on a logarithmic axis.")
    p = _plot("drag the Farin points along the edges", (-0.3, 1.9), (-0.3, 1.8), tools="reset,save")
    parts.derived_polygon(p, fig.source("points"), style.POLYGON, legend_label="control polygon",
                          line_width=style.POLYGON_WIDTH)
    p.line("x", "y", source=fig.source("curve"), color=style.CURVE, line_width=style.CURVE_WIDTH,
           legend_label="rational curve")
    handles = p.scatter("x", "y", source=fig.source("farin"), marker="square", size=style.POINT_SIZE + 2,
                        color=style.SECOND, fill_color="white", line_width=3, legend_label="Farin points")
    style.legend_below(p, ncols=3)
    q = style.new_plot("weights wᵢ, w₀ = 1 (logarithmic axis)", x_range=(-0.6, n + 0.6), y_range=(1e-3, 1e3),
                       x_label="i", y_label="wᵢ", y_axis_type="log")
    q.vbar(x="x", top="y", bottom=1e-3, width=0.5, source=fig.source("weights"), color=style.SECOND)
    q.xaxis.ticker = list(range(n + 1))
    basis = bernstein.basis_matrix(n, T)
    maps = parts.xy_maps("curve", basis, weights="w")
    maps.append(LinearMap("weights", "y", np.eye(n + 1), input="w"))
    fig.draggable(p, "points", {"points": ("x", "y"), "weights": "w"}, maps=maps, pinned=("x", "y"),
                  renderer=handles, handles=Handles("farin", tracks, factors, column="w"))
    fig.layout = style.side_by_side(p, q)
    return fig
