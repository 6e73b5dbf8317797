"""Figures of Chapter 2, the Bernstein representation of polynomials.

Each builder returns a :class:`~cagd.plot.figure.Figure`; every number it draws comes from
:mod:`cagd` inside its ``compute``. Builders take no required arguments, so the tests can
rebuild any figure from its id through :data:`~cagd.plot.figure.REGISTRY`.
"""

from __future__ import annotations

import numpy as np
from bokeh.layouts import gridplot

from ... import bernstein, curves, operator, positivity
from .. import parts, style
from ..figure import Choice, Figure, LinearMap, Slider, register

T = parts.T


# -- S2.1 / C2.1 -------------------------------------------------------------------------

@register("S2.1-basis")
def basis_figure(n: int = 3):
    """S2.1, C2.1: the n + 1 Bernstein basis polynomials of degree n."""

    def compute(n):
        return {"basis": {
            "xs": [T] * (n + 1),
            "ys": [bernstein.basis(n, i, T) for i in range(n + 1)],
            "color": [style.series_color(i) for i in range(n + 1)],
        }}

    fig = Figure("S2.1-basis", compute, [Slider("n", "degree n", 0, 12, 1, n)],
                 caption="The Bernstein basis polynomials B_i^n on [0, 1]. Each is nonnegative, "
                         "B_i^n peaks at t = i/n, and B_i^n(1 − t) = B_(n−i)^n(t).",
                 alt="Line chart of the n + 1 Bernstein basis polynomials of degree n on [0, 1]; a "
                     "slider chooses n from 0 to 12. The curves are hump-shaped, the outer two "
                     "equal 1 at the ends.")
    p = style.new_plot("Bernstein basis of degree n", y_range=(-0.05, 1.05), y_label="B_i^n(t)")
    p.multi_line("xs", "ys", color="color", source=fig.source("basis"), line_width=style.CURVE_WIDTH)
    fig.layout = p
    return fig


@register("S2.1-partition")
def partition_figure(n: int = 3):
    """S2.1 fig. 2, C2.1: partition of unity as a stacked area chart."""

    def compute(n):
        values = np.array([bernstein.basis(n, i, T) for i in range(n + 1)])
        top = np.cumsum(values, axis=0)
        bottom = np.vstack([np.zeros_like(T), top[:-1]])
        return {
            "bands": {
                "xs": [np.concatenate([T, T[::-1]]) for _ in range(n + 1)],
                "ys": [np.concatenate([top[i], bottom[i][::-1]]) for i in range(n + 1)],
                "color": [style.series_color(i) for i in range(n + 1)],
            },
            "total": {"x": T, "y": top[-1]},
        }

    fig = Figure("S2.1-partition", compute, [Slider("n", "degree n", 0, 12, 1, n)],
                 caption="Partition of unity: stacked on top of each other, the basis polynomials "
                         "of any degree fill the unit square exactly, since their sum is 1 for every t.",
                 alt="Stacked area chart: n + 1 coloured bands, one per Bernstein polynomial, whose "
                     "upper edge is the constant line at height 1.")
    p = style.new_plot("Stacked B_0^n, ..., B_n^n", y_range=(0, 1.1), y_label="cumulative sum")
    p.patches("xs", "ys", color="color", source=fig.source("bands"), alpha=0.75, line_color="white")
    p.line("x", "y", source=fig.source("total"), color=style.POLYGON, line_width=2, legend_label="sum = 1")
    p.legend.location = "top_right"
    fig.layout = p
    return fig


# -- C2.2, C2.3: a quartic and its control polygon, draggable ----------------------------

QUARTIC = np.array([0.1, 0.9, -0.4, 0.8, 0.3])


@register("C2.2-quartic")
def quartic_figure(a=QUARTIC):
    """C2.2 fig. 2.1, C2.3: drag the coefficients; the quartic and its derivative follow."""
    a0 = np.asarray(a, dtype=float)
    n = len(a0) - 1

    def compute(a=a0):
        d = bernstein.derivative(a)
        return {
            "points": {"x": np.linspace(0, 1, n + 1), "y": np.asarray(a, dtype=float)},
            "curve": parts.graph(a),
            "dpoints": parts.polygon(d),
            "dcurve": parts.graph(d),
        }

    fig = Figure("C2.2-quartic", compute,
                 caption="A quartic polynomial and its control polygon (i/4, a_i). Drag the "
                         "coefficients up or down: the curve starts and ends with the polygon, is "
                         "tangent to its first and last edges, and its derivative p′ = 4 Σ Δa_i "
                         "B_i^3 has the scaled differences as its own control polygon.",
                 alt="Left: a quartic curve with its five-vertex control polygon, whose vertices "
                     "can be dragged vertically. Right: the cubic derivative with its polygon.")
    p = style.new_plot("p = (a_0, ..., a_4) — drag the points", y_range=(-1.5, 1.5), y_label="p(t)",
                       tools="reset,save")
    p.line("x", "y", source=fig.source("curve"), color=style.CURVE, line_width=style.CURVE_WIDTH, legend_label="p")
    handles = parts.control_polygon(p, fig.source("points"), draggable=True)
    style.legend_below(p)
    parts.guide(p)
    q = style.new_plot("p′ and its control polygon", y_range=(-8, 8), y_label="p′(t)", tools="reset,save")
    q.line("x", "y", source=fig.source("dcurve"), color=style.SECOND, line_width=style.CURVE_WIDTH)
    parts.control_polygon(q, fig.source("dpoints"), color=style.SECOND, legend_label=None)
    parts.guide(q)
    diff = parts.matrix_of(bernstein.derivative, n)  # (n, n+1): a -> the coefficients of p'
    fig.draggable(p, "points", {"a": "y"}, renderer=handles, maps=[
        LinearMap("curve", "y", bernstein.basis_matrix(n, T)),
        LinearMap("dpoints", "y", diff),
        LinearMap("dcurve", "y", bernstein.basis_matrix(n - 1, T) @ diff),
    ])
    fig.layout = style.side_by_side(p, q)
    return fig


# -- C2.4: cubic Hermite basis -------------------------------------------------------------

@register("C2.4-hermite-basis")
def hermite_basis_figure():
    """C2.4 fig. 2.3: F0, F1, G0, G1 with the control polygons that define them."""
    names = ["F0", "F1", "G0", "G1"]

    def compute():
        out = {}
        for name in names:
            a = bernstein.HERMITE_BASIS[name].astype(float)
            out[name] = parts.graph(a)
            out[name + " polygon"] = parts.polygon(a)
        return out

    fig = Figure("C2.4-hermite-basis", compute,
                 caption="The cubic Hermite basis read off control polygons: F0 = (1, 1, 0, 0), "
                         "F1 = (0, 0, 1, 1), G0 = (0, 1/3, 0, 0), G1 = (0, 0, −1/3, 0). Horizontal "
                         "end edges give zero end slopes; an edge of height 1/3 over a run of 1/3 "
                         "gives slope 1.",
                 alt="Four small plots of the cubic Hermite basis functions F0, F1, G0 and G1, "
                     "each drawn with its four-vertex control polygon.")
    plots = []
    for i, name in enumerate(names):
        p = style.new_plot(name, y_range=(-0.45, 1.15) if name[0] == "G" else (-0.1, 1.15), height=220,
                           tools="save")
        p.line("x", "y", source=fig.source(name), color=style.series_color(i), line_width=style.CURVE_WIDTH)
        parts.control_polygon(p, fig.source(name + " polygon"), legend_label=None)
        parts.guide(p)
        plots.append(p)
    fig.layout = gridplot(plots, ncols=2, sizing_mode="stretch_width", toolbar_location=None)
    return fig


HERMITE_CUBIC = np.array([0.2, 0.9, 0.1, 0.6])


@register("C2.4-hermite")
def hermite_figure(a=HERMITE_CUBIC):
    """C2.4: a cubic is p(0) F0 + p(1) F1 + p'(0) G0 + p'(1) G1; drag its polygon."""
    a0 = np.asarray(a, dtype=float)
    basis_values = {k: bernstein.evaluate(v.astype(float), T) for k, v in bernstein.HERMITE_BASIS.items()}
    # Hermite data as linear functions of the coefficients: p0 = a0, p1 = a3,
    # d0 = p'(0) = 3 (a1 - a0), d1 = p'(1) = 3 (a3 - a2)   (C2.3)
    data_rows = {"F0": [1, 0, 0, 0], "F1": [0, 0, 0, 1], "G0": [-3, 3, 0, 0], "G1": [0, 0, -3, 3]}

    def compute(a=a0):
        a = np.asarray(a, dtype=float)
        d = bernstein.derivative(a)
        hermite = {"F0": a[0], "F1": a[3], "G0": d[0], "G1": d[-1]}
        out = {"points": {"x": np.linspace(0, 1, 4), "y": a}, "curve": parts.graph(a)}
        for k, weight in hermite.items():
            out[k] = {"x": T, "y": weight * basis_values[k]}
        return out

    fig = Figure("C2.4-hermite", compute,
                 caption="Drag the control polygon of a cubic: the curve (thick) is always the sum "
                         "of the four thin curves p(0)·F0, p(1)·F1, p′(0)·G0 and p′(1)·G1, with "
                         "p′(0) = 3(a_1 − a_0) and p′(1) = 3(a_3 − a_2).",
                 alt="A cubic curve with a draggable four-vertex control polygon, and four thin "
                     "coloured curves, the Hermite basis functions scaled by the end values and "
                     "end slopes, which add up to the cubic.")
    p = style.new_plot("p = p(0)F0 + p(1)F1 + p′(0)G0 + p′(1)G1", y_range=(-1.2, 1.6), y_label="p(t)",
                       tools="reset,save")
    terms = {"F0": "p(0)·F0", "F1": "p(1)·F1", "G0": "p′(0)·G0", "G1": "p′(1)·G1"}
    for i, (k, term) in enumerate(terms.items()):
        p.line("x", "y", source=fig.source(k), color=style.series_color(i + 1), line_width=1.5,
               line_dash="dashed", legend_label=term)
    p.line("x", "y", source=fig.source("curve"), color=style.CURVE, line_width=style.CURVE_WIDTH, legend_label="p")
    handles = parts.control_polygon(p, fig.source("points"), legend_label=None, draggable=True)
    style.legend_below(p)
    maps = [LinearMap("curve", "y", bernstein.basis_matrix(3, T))]
    maps += [LinearMap(k, "y", np.outer(basis_values[k], data_rows[k])) for k in data_rows]
    fig.draggable(p, "points", {"a": "y"}, renderer=handles, maps=maps)
    fig.layout = p
    return fig


# -- C2.E1: convexity of (1, 0, eps, 0, 1) -------------------------------------------------

@register("C2.E1-convexity")
def convexity_figure(eps: float = 1.0):
    """C2.E1 fig. 2.4: p = (1, 0, ε, 0, 1) is convex iff |ε| <= 1, even with a W-shaped polygon."""

    def compute(eps):
        a = np.array([1.0, 0.0, eps, 0.0, 1.0])
        second = bernstein.derivative(a, 2)
        convex = positivity.quadratic_is_positive(second, strict=False)
        polygon_convex = bool(np.all(bernstein.differences(a, 2) >= 0))
        verdict = (f"ε = {eps:g}: p is {'convex' if convex else 'NOT convex'}; "
                   f"polygon {'convex' if polygon_convex else 'not convex'}")
        return {"curve": parts.graph(a), "polygon": parts.polygon(a), "second": parts.graph(second),
                "second polygon": parts.polygon(second), "verdict": parts.text(verdict)}

    fig = Figure("C2.E1-convexity", compute, [Slider("eps", "ε", -2, 2, 0.05, eps)],
                 caption="The quartic p = (1, 0, ε, 0, 1) and its second derivative "
                         "p″ = 12(1 + ε, −2ε, 1 + ε). By Theorem 2.1, p″ ≥ 0 exactly when |ε| ≤ 1; for "
                         "0 < ε ≤ 1 the control polygon is W-shaped, not convex, yet p is convex.",
                 alt="Left: a quartic and its W-shaped control polygon; right: the quadratic second "
                     "derivative with its polygon. A slider moves ε between −2 and 2 and a line of "
                     "text says whether p and its polygon are convex.")
    p = style.new_plot("p = (1, 0, ε, 0, 1)", y_range=(-2.2, 3.0), y_label="p(t)")
    p.line("x", "y", source=fig.source("curve"), color=style.CURVE, line_width=style.CURVE_WIDTH)
    parts.control_polygon(p, fig.source("polygon"), legend_label=None)
    parts.guide(p)
    q = style.new_plot("p″ = 12 (1 + ε, −2ε, 1 + ε)", y_range=(-60, 60), y_label="p″(t)")
    q.line("x", "y", source=fig.source("second"), color=style.SECOND, line_width=style.CURVE_WIDTH)
    parts.control_polygon(q, fig.source("second polygon"), color=style.SECOND, legend_label=None)
    parts.guide(q)
    fig.layout = fig.with_readout("verdict", style.side_by_side(p, q))
    return fig


# -- C2.5, C2.T2.2: degree elevation -------------------------------------------------------

ELEVATION_CUBIC = np.array([0.0, 1.0, -0.6, 0.8])


def _polygon_distance(a) -> float:
    """Largest vertical distance between the control polygon and the polynomial on [0, 1]."""
    fine = np.linspace(0, 1, 2001)
    vertices = bernstein.control_polygon(a)
    return float(np.max(np.abs(np.interp(fine, vertices[:, 0], vertices[:, 1]) - bernstein.evaluate(a, fine))))


@register("C2.5-elevation")
def elevation_figure(r: int = 1):
    """C2.5 fig. 2.5, C2.T2.2: polygons elevated r times converge to the polynomial."""

    def compute(r):
        elevated = bernstein.elevate(ELEVATION_CUBIC, r)
        text = (f"degree {3 + r}: distance polygon–curve = {_polygon_distance(elevated):.4f} "
                f"(degree 3: {_polygon_distance(ELEVATION_CUBIC):.4f})")
        return {"elevated": parts.polygon(elevated), "label": parts.text(text)}

    fig = Figure("C2.5-elevation", compute, [Slider("r", "elevations r", 0, 40, 1, r)],
                 caption="Degree elevation: the cubic (0, 1, −0.6, 0.8) written with degree 3 + r. "
                         "Each new coefficient is a convex combination of two old ones, the "
                         "polynomial never changes, and the polygons close in on it (Farin's theorem).",
                 alt="A cubic curve with its original control polygon in grey and an elevated "
                     "polygon with more vertices; a slider increases the number of elevations and "
                     "the elevated polygon approaches the curve.")
    p = style.new_plot("Elevated control polygons", y_range=(-0.5, 1.2), y_label="p(t)")
    p.line("x", "y", source=fig.source("elevated"), color=style.SECOND, line_width=style.POLYGON_WIDTH,
           legend_label="elevated polygon")
    p.scatter("x", "y", source=fig.source("elevated"), color=style.SECOND, size=6)
    original = parts.polygon(ELEVATION_CUBIC)
    p.line(original["x"], original["y"], color=style.FADED, line_dash="dashed", legend_label="degree 3 polygon")
    curve = parts.graph(ELEVATION_CUBIC)
    p.line(curve["x"], curve["y"], color=style.CURVE, line_width=style.CURVE_WIDTH, legend_label="p")
    p.legend.location = "bottom_right"
    fig.layout = fig.with_readout("label", p)
    return fig


# -- C2.T2.1, C2.T2.3: positivity by elevation ---------------------------------------------

POSITIVITY_EXAMPLES = {
    "(1, −0.9, 1): strictly positive": [1.0, -0.9, 1.0],
    "(4, −1, −1, 4): strictly positive": [4.0, -1.0, -1.0, 4.0],
    "(1, −1, 1) = (1 − 2t)²: touches zero": [1.0, -1.0, 1.0],
}


@register("C2.T2.3-positivity")
def positivity_figure(r: int = 0):
    """C2.T2.3: a strictly positive p has an all-positive elevated polygon; (1, -1, 1) never does."""

    def compute(example, r):
        a = np.array(POSITIVITY_EXAMPLES[example])
        elevated = bernstein.elevate(a, r)
        low = float(elevated.min())
        text = (f"degree {len(a) - 1 + r}: smallest coefficient {low:+.4f} — "
                + ("all > 0: p > 0 is certified" if low > 0 else "some ≤ 0: no certificate yet"))
        return {"curve": parts.graph(a), "elevated": parts.polygon(elevated), "label": parts.text(text)}

    controls = [Choice("example", "polynomial", list(POSITIVITY_EXAMPLES)),
                Slider("r", "elevations r", 0, 60, 1, r)]
    fig = Figure("C2.T2.3-positivity", compute, controls,
                 caption="Positivity by degree elevation. A polynomial that is strictly positive on "
                         "[0, 1] has, after enough elevations, only positive coefficients; (1, −1, 1) "
                         "is ≥ 0 but vanishes at t = 1/2, and every elevated polygon keeps a negative "
                         "coefficient.",
                 alt="A polynomial curve above the horizontal axis with an elevated control polygon "
                     "that dips below zero for few elevations; choosing the polynomial and the number "
                     "of elevations shows when all coefficients become positive.")
    p = style.new_plot("Elevated polygon and the zero line", y_range=(-1.2, 1.6), y_label="p(t)")
    p.line("x", "y", source=fig.source("curve"), color=style.CURVE, line_width=style.CURVE_WIDTH, legend_label="p")
    p.line("x", "y", source=fig.source("elevated"), color=style.SECOND, line_width=style.POLYGON_WIDTH,
           legend_label="elevated polygon")
    p.scatter("x", "y", source=fig.source("elevated"), color=style.SECOND, size=6)
    parts.guide(p)
    p.legend.location = "bottom_right"
    fig.layout = fig.with_readout("label", p)
    return fig


# -- C2.6, C2.7: the Bernstein polynomial of a function ------------------------------------

APPROXIMATED = {
    "x²": lambda x: x**2,
    "|x − 1/2|": lambda x: np.abs(x - 0.5),
    "sin 2πx": lambda x: np.sin(2 * np.pi * x),
    "1/(1 + 25(x − 1/2)²)": lambda x: 1.0 / (1.0 + 25.0 * (x - 0.5) ** 2),
}


@register("C2.6-approximation")
def approximation_figure(n: int = 5):
    """C2.6, C2.7: B^n f with its control polygon (i/n, f(i/n)) and the error f - B^n f."""

    def compute(f, n):
        g = APPROXIMATED[f]
        a = operator.coefficients(g, n)
        error = g(T) - bernstein.evaluate(a, T)
        text = f"n = {n}: max |f − Bⁿf| = {np.max(np.abs(error)):.4f}"
        return {"f": {"x": T, "y": g(T)}, "approx": parts.graph(a), "polygon": parts.polygon(a),
                "error": {"x": T, "y": error}, "label": parts.text(text)}

    controls = [Choice("f", "function f", list(APPROXIMATED)), Slider("n", "degree n", 1, 40, 1, n)]
    fig = Figure("C2.6-approximation", compute, controls,
                 caption="The Bernstein polynomial Bⁿf = Σ f(i/n) B_i^n interpolates f at 0 and 1 "
                         "and converges to it uniformly, but slowly: for f = x² the error is "
                         "x(1 − x)/n, so 1% accuracy needs n ≥ 25.",
                 alt="Left: a function in green, its Bernstein polynomial in blue and the control "
                     "polygon through the samples f(i/n); right: the error curve. A menu chooses f "
                     "and a slider the degree n.")
    p = style.new_plot("f and Bⁿf", y_range=(-1.3, 1.5), y_label="y", x_label="x")
    p.line("x", "y", source=fig.source("f"), color=style.REFERENCE, line_width=2, legend_label="f")
    p.line("x", "y", source=fig.source("approx"), color=style.CURVE, line_width=style.CURVE_WIDTH, legend_label="Bⁿf")
    parts.control_polygon(p, fig.source("polygon"), legend_label="(i/n, f(i/n))")
    p.legend.location = "bottom_right"
    q = style.new_plot("error f − Bⁿf", y_label="error", x_label="x", y_range=(-0.6, 0.6))
    q.line("x", "y", source=fig.source("error"), color=style.SECOND, line_width=2)
    parts.guide(q)
    # the page draws the error itself, f(x) − Bⁿf(x) from each frame's Bⁿf (the offset: f, per menu entry)
    fig.draw_from_frames([LinearMap("error", "y", -np.eye(len(T)), from_source="approx",
                                    offset=lambda f, n: APPROXIMATED[f](T))])
    fig.layout = fig.with_readout("label", style.side_by_side(p, q))
    return fig


# -- C2.T2.4, C2.T2.5: shape preservation, monotone decrease for convex f -----------------

SHAPED = {
    "eˣ (convex)": lambda x: np.exp(x) - 1.0,
    "|x − 1/2| (convex)": lambda x: np.abs(x - 0.5),
    "x³ − x² + x/2 (increasing, not convex)": lambda x: x**3 - x**2 + 0.5 * x,
}


@register("C2.T2.5-convex")
def convex_function_figure(n: int = 3):
    """C2.T2.4, C2.T2.5: B^n f >= B^(n+1) f >= f for convex f; monotone f gives monotone B^n f."""

    def compute(f, n):
        g = APPROXIMATED.get(f) or SHAPED[f]
        a_n, a_next = operator.coefficients(g, n), operator.coefficients(g, n + 1)
        gap = bernstein.elevate(a_n) - a_next  # Bernstein coefficients of B^n f - B^(n+1) f, (14)
        gap_values = bernstein.evaluate(gap, T)
        slope_min = float(np.min(bernstein.evaluate(bernstein.derivative(a_n), T)))
        text = (f"min (Bⁿf − Bⁿ⁺¹f) = {gap_values.min():+.5f};  min (Bⁿf)′ = {slope_min:+.3f}")
        return {"f": {"x": T, "y": g(T)}, "bn": parts.graph(a_n), "bnext": parts.graph(a_next),
                "gap": {"x": T, "y": gap_values}, "gap polygon": parts.polygon(gap),
                "label": parts.text(text)}

    controls = [Choice("f", "function f", list(SHAPED)), Slider("n", "degree n", 1, 30, 1, n)]
    fig = Figure("C2.T2.5-convex", compute, controls,
                 caption="Shape preservation. For a convex f the Bernstein polynomials are convex, "
                         "lie above f and decrease with n: Bⁿf − Bⁿ⁺¹f ≥ 0, with the Bernstein "
                         "coefficients of formula (14) as its polygon. An increasing f gives "
                         "increasing Bⁿf, but without convexity the decrease in n can fail.",
                 alt="Left: a function with its Bernstein polynomials of degree n and n + 1; right: "
                     "their difference with its control polygon, which stays above zero for convex "
                     "functions. A menu chooses f and a slider n.")
    p = style.new_plot("f, Bⁿf and Bⁿ⁺¹f", y_range=(-0.3, 2.0), y_label="y", x_label="x")
    p.line("x", "y", source=fig.source("f"), color=style.REFERENCE, line_width=2, legend_label="f")
    p.line("x", "y", source=fig.source("bn"), color=style.CURVE, line_width=style.CURVE_WIDTH, legend_label="Bⁿf")
    p.line("x", "y", source=fig.source("bnext"), color=style.SECOND, line_width=2, line_dash="dashed",
           legend_label="Bⁿ⁺¹f")
    p.legend.location = "top_center"
    q = style.new_plot("Bⁿf − Bⁿ⁺¹f", y_label="difference", x_label="x", y_range=(-0.03, 0.06))
    q.line("x", "y", source=fig.source("gap"), color=style.CURVE, line_width=style.CURVE_WIDTH)
    parts.control_polygon(q, fig.source("gap polygon"), legend_label=None)
    parts.guide(q)
    fig.layout = fig.with_readout("label", style.side_by_side(p, q))
    return fig


# -- C2.T2.6: Kosmak's limit ---------------------------------------------------------------

KOSMAK = {  # f and x(1 - x) f''(x)
    "eˣ": (np.exp, lambda x: x * (1 - x) * np.exp(x)),
    "sin πx": (lambda x: np.sin(np.pi * x), lambda x: -x * (1 - x) * np.pi**2 * np.sin(np.pi * x)),
    "x⁴": (lambda x: x**4, lambda x: 12 * x**3 * (1 - x)),
}


@register("C2.T2.6-kosmak")
def kosmak_figure(n: int = 2):
    """C2.T2.6: 2n^2 (B^n - B^(n+1)) f tends to x(1 - x) f''."""

    def compute(f, n):
        g, limit = KOSMAK[f]
        k = operator.kosmak_coefficients(g, n)
        values = bernstein.evaluate(k, T)
        text = f"n = {n}: max distance to the limit = {np.max(np.abs(values - limit(T))):.4f}"
        return {"kosmak": {"x": T, "y": values}, "limit": {"x": T, "y": limit(T)},
                "label": parts.text(text)}

    controls = [Choice("f", "function f", list(KOSMAK)), Slider("n", "degree n", 1, 40, 1, n)]
    fig = Figure("C2.T2.6-kosmak", compute, controls,
                 caption="Kosmak's limit: 2n²(Bⁿ − Bⁿ⁺¹)f approaches x(1 − x)f″(x) as n grows. If "
                         "Bⁿf ≥ Bⁿ⁺¹f for every n, the limit is ≥ 0, so f″ ≥ 0: f is convex.",
                 alt="Two curves on [0, 1]: the scaled difference of consecutive Bernstein "
                     "polynomials in blue and its limit x(1 − x)f″ in green; as the slider raises "
                     "n the blue curve approaches the green one.")
    p = style.new_plot("2n²(Bⁿ − Bⁿ⁺¹)f  →  x(1 − x)f″", y_range=(-2.8, 1.6), y_label="y", x_label="x")
    p.line("x", "y", source=fig.source("limit"), color=style.REFERENCE, line_width=2, legend_label="x(1 − x)f″")
    p.line("x", "y", source=fig.source("kosmak"), color=style.CURVE, line_width=style.CURVE_WIDTH,
           legend_label="2n²(Bⁿ − Bⁿ⁺¹)f")
    parts.guide(p)
    p.legend.location = "bottom_right"
    fig.layout = fig.with_readout("label", p)
    return fig


# -- C2.T2.7: Kelisky–Rivlin iterates ------------------------------------------------------

def _wiggle(x):
    return 0.3 + 0.4 * x + 0.35 * np.sin(3 * np.pi * x)


@register("C2.T2.7-iterates")
def kelisky_rivlin_figure(k: int = 1):
    """C2.T2.7: (B^n)^k f tends to the chord f(0) + (f(1) - f(0)) x as k grows."""

    def compute(n, k):
        n = int(n)
        a = operator.iterate(_wiggle, n, k)
        limit = operator.kelisky_rivlin_limit(_wiggle, n)
        return {"iterate": parts.graph(a), "polygon": parts.polygon(a), "limit": parts.graph(limit),
                "label": parts.text(f"n = {n}, k = {k}: max distance to the chord = "
                                f"{np.max(np.abs(bernstein.evaluate(a - limit, T))):.4f}")}

    controls = [Choice("n", "degree n", ["3", "6", "12"], "6"), Slider("k", "iterations k", 1, 60, 1, k)]
    fig = Figure("C2.T2.7-iterates", compute, controls,
                 caption="Kelisky–Rivlin: applying Bⁿ again and again smooths f = 0.3 + 0.4x + "
                         "0.35 sin 3πx until only the chord through its end points remains; linear "
                         "functions are the only fixed points.",
                 alt="A wavy function's iterated Bernstein polynomial with its control polygon, and "
                     "the straight chord between the end points; as the iteration slider increases, "
                     "the curve flattens onto the chord.")
    p = style.new_plot("(Bⁿ)ᵏf and the chord", y_range=(-0.2, 1.2), y_label="y", x_label="x")
    x = np.linspace(0, 1, 241)
    p.line(x, _wiggle(x), color=style.FADED, line_dash="dashed", legend_label="f")
    p.line("x", "y", source=fig.source("limit"), color=style.REFERENCE, line_width=2, legend_label="chord")
    p.line("x", "y", source=fig.source("iterate"), color=style.CURVE, line_width=style.CURVE_WIDTH,
           legend_label="(Bⁿ)ᵏf")
    parts.control_polygon(p, fig.source("polygon"), legend_label=None)
    p.legend.location = "bottom_right"
    fig.layout = fig.with_readout("label", p)
    return fig


# -- C2.3: a convex function lies below its chords (Chang fig. 2.2) --------------------------

#: A convex quartic: its control polygon is convex (Δ²a = 0.6, 0.4, 0.3 ≥ 0), so is the quartic.
CHORD_QUARTIC = np.array([0.8, 0.1, 0.0, 0.3, 0.9])
_CHORD_SAMPLES = np.linspace(0.0, 1.0, 31)  # the shaded gap between x₁ and x₂


@register("C2.3-chord")
def chord_figure(x1: float = 0.15, x2: float = 0.8):
    """C2.3 (Chang fig. 2.2), definition (6): the chord between two points of a convex graph lies above it."""
    a = CHORD_QUARTIC

    def compute(x1, x2):
        ends = np.array([x1, x2])
        f_ends = bernstein.evaluate(a, ends)
        x = x1 + (x2 - x1) * _CHORD_SAMPLES  # the points (1 − λ)x₁ + λx₂
        chord = (1 - _CHORD_SAMPLES) * f_ends[0] + _CHORD_SAMPLES * f_ends[1]
        graph = bernstein.evaluate(a, x)
        gap = chord - graph
        text = (f"x₁ = {x1:.2f}, x₂ = {x2:.2f}: between them, chord − graph ≥ {round(gap.min(), 12) + 0.0:.4f}, "
                f"at most {gap.max() + 0.0:.4f}")
        # the graph between x₁ and x₂ as a Bézier curve of its own (cagd's restriction), from
        # which the page draws the shaded gap (the curve's points are not sent for every frame)
        graph_points = np.column_stack([np.linspace(0, 1, len(a)), a])
        piece = curves.restrict(graph_points, x1, x2) if x1 != x2 else np.tile([x1, f_ends[0]], (len(a), 1))
        return {"ends": {"x": ends, "y": f_ends}, "gap": {"x": x, "graph": graph, "chord": chord},
                "piece": parts.xy(piece), "label": parts.text(text)}

    controls = [Slider("x1", "x₁", 0, 1, 0.05, x1), Slider("x2", "x₂", 0, 1, 0.05, x2)]
    fig = Figure("C2.3-chord", compute, controls,
                 caption="A convex function lies below its chords: for any two points x₁, x₂ the "
                         "segment (red) from (x₁, f(x₁)) to (x₂, f(x₂)) is on or above the graph "
                         "(blue) between them, which is inequality (6); the shaded gap never closes "
                         "below zero. Here f is the quartic with the convex control polygon "
                         "(0.8, 0.1, 0, 0.3, 0.9). Move x₁ and x₂.",
                 alt="The graph of a convex quartic on [0, 1] and a chord between two of its points, "
                     "which lies above the graph; the region between the chord and the graph is "
                     "shaded. Two sliders move the ends x1 and x2 of the chord.")
    p = style.new_plot("a chord of a convex graph", y_range=(-0.1, 1.0), x_label="x", y_label="y")
    p.varea(x="x", y1="graph", y2="chord", source=fig.source("gap"), fill_color=style.PALETTE["sky"],
            fill_alpha=0.35, legend_label="gap: chord − graph ≥ 0")
    g = parts.graph(a)
    p.line(g["x"], g["y"], color=style.CURVE, line_width=style.CURVE_WIDTH, legend_label="f (convex)")
    p.line("x", "chord", source=fig.source("gap"), color=style.SECOND, line_width=2, legend_label="chord")
    p.scatter("x", "y", source=fig.source("ends"), color=style.SECOND, size=10)
    style.legend_below(p)
    basis = bernstein.basis_matrix(len(a) - 1, _CHORD_SAMPLES)
    fig.draw_from_frames([LinearMap("gap", "x", basis, input="x", from_source="piece"),
                          LinearMap("gap", "graph", basis, input="y", from_source="piece"),
                          LinearMap("gap", "chord", np.column_stack([1 - _CHORD_SAMPLES, _CHORD_SAMPLES]),
                                    input="y", from_source="ends")])
    fig.layout = fig.with_readout("label", p)
    return fig
