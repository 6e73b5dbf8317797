"""Figures of Chapter 6, Bernstein polynomials on a triangle (Chang Ch. 6).

Every figure lives on Chang's triangle T1 = (1, 0), T2 = (0, 1), T3 = (0, 0) (fig. 6.1), where
the area coordinates of (x, y) are (x, y, 1 - x - y), and every slider chooses frames:

* C6.T6.1: B^n f in the 3-D view for n = 1..12, with its B-net f(P_ijk) (drawn as one polyline
  along every edge, so its vertices sit on the graph of f) and the graph of f along the lines
  of S_4(T); the readout gives max |f - B^n f| on a grid;
* C6.2: B^n |x - y|, which is not convex for n >= 2: the surface, and its section along the
  diagonal x = y with the midpoint test of (3) at (1/4, 1/4) in exact fractions;
* C6.3 (fig. 6.2): the downward sub-triangles of S_n(T) and the nodes of S_(n+1)(T), one inside
  each downward triangle, the others on the boundary;
* C6.3 (8), C6.4: f, B^n f and B^(n+1) f along the diagonal, and their difference, for two
  convex functions and for -xy, which is not convex although its B^n f decrease too;
* C6.T6.8: the iterates (B^n)^k f, k = 1, 2, 4, ..., 64, flatten onto the plane through the
  three corner points.
"""

from __future__ import annotations

from fractions import Fraction

import numpy as np
from bokeh.layouts import column
from bokeh.models import DataRange1d, Label

from ... import barycentric, triangular
from .. import parts, style, view3d
from ..figure import Choice, Figure, Slider, register
from .triangular_patches import net_lines, net_path, surface_columns

#: Chang's triangle of fig. 6.1: T1, T2, T3 (counter-clockwise)
CHANG = np.array([[1.0, 0.0], [0.0, 1.0], [0.0, 0.0]])
_CHANG_EXACT = [[Fraction(1), Fraction(0)], [Fraction(0), Fraction(1)], [Fraction(0), Fraction(0)]]
SAMPLES = 16  # surfaces are sampled at the nodes of S_16(T): 153 points, 256 triangles
GRID = triangular.nodes(40)  # where the readouts measure errors and gaps
PIECES = 8  # samples per segment of a curve drawn on a graph
BOUNDS = ((0.0, 1.0), (0.0, 1.0))  # x and y of every 3-D view


def _view(fig, title: str, curves: dict, heights, camera, z_scale: float = 0.8, **net):
    """The 3-D view of a figure's "surface" (sampled at the nodes of S_16(T)) over Chang's
    triangle, with ``curves`` and optionally a net; ``camera`` is (azimuth, elevation)."""
    return view3d.surface_view(fig, surface="surface", triangles=triangular.subtriangles(SAMPLES).astype(np.int64),
                               curves=curves, bounds=(*BOUNDS, heights), z_scale=z_scale, azimuth=camera[0],
                               elevation=camera[1], title=title, **net)


def _columns3(points) -> dict:
    p = np.asarray(points, dtype=float)
    return {"x": p[:, 0], "y": p[:, 1], "z": p[:, 2]}


def graph_along(f, corners, pieces: int = PIECES) -> dict:
    """The graph of f(x, y) over the polyline through ``corners`` (area coordinates on
    Chang's triangle), each segment cut into ``pieces``: x, y, z columns."""
    c = np.asarray(corners, dtype=float)
    s = np.arange(pieces)[None, :, None] / pieces
    u = (c[:-1, None, :] * (1 - s) + c[1:, None, :] * s).reshape(-1, 3)
    xy = barycentric.to_cartesian(CHANG, np.vstack([u, c[-1:]]))
    return {"x": xy[:, 0], "y": xy[:, 1], "z": np.asarray(f(xy[:, 0], xy[:, 1]), dtype=float)}


def graph_lines(f, m: int = 4) -> dict:
    """The graph of f along every line of S_m(T) (boundary included), as one polyline."""
    return graph_along(f, triangular.nodes(m)[net_path(m)])


def bnet_polyline(net) -> dict:
    """The B-net of a scalar net on Chang's triangle as one polyline along all its edges."""
    return _columns3(triangular.control_points(net, CHANG)[net_path(triangular.degree(net))])


def _number(v: float, digits: int = 4) -> str:
    """A readout number: rounding noise shown as 0, a minus sign for negatives."""
    return f"{0.0 if abs(v) < 1e-12 else v:.{digits}f}".replace("-", "−")


# -- C6.1, C6.T6.1: B^n f approximates f --------------------------------------------------------

def hill(x, y):
    """The function of the approximation figure: a Gaussian hill."""
    return np.exp(-5 * ((x - 0.35) ** 2 + (y - 0.3) ** 2))


MAX_N = 12


def approximation_readout(n: int, error: float) -> str:
    return f"n = {n}: max |f − Bⁿf| on the triangle = {_number(error, 3)}"


@register("C6.T6.1-approximation")
def approximation_figure(n: int = 3):
    """C6.1, C6.T6.1: B^n f over Chang's triangle with its B-net f(P_ijk), n = 1..12."""
    u = triangular.nodes(SAMPLES)
    grid_xy = barycentric.to_cartesian(CHANG, GRID)
    exact = hill(grid_xy[:, 0], grid_xy[:, 1])
    graph = graph_lines(hill)

    def compute(n):
        net = triangular.bernstein_net(hill, n, CHANG)
        error = float(np.max(np.abs(triangular.evaluate(net, GRID) - exact)))
        return {"surface": surface_columns(net, u, CHANG), "net": bnet_polyline(net), "f": graph,
                "readout": parts.text(approximation_readout(n, error))}

    fig = Figure("C6.T6.1-approximation", compute, [Slider("n", "degree n", 1, MAX_N, 1, n)],
                 caption="The Bernstein polynomial Bⁿf on a triangle (the shaded surface) for f(x, y) = "
                         "exp(−5((x − 0.35)² + (y − 0.3)²)), whose graph is drawn in green along the lines of S₄(T). "
                         "The grey polyline is the B-net of Bⁿf: its vertices are the points (P_ijk, "
                         "f(P_ijk)) of the graph of f over the nodes of S_n(T). The surface passes through "
                         "the three corner points, and as n grows it approaches the graph of f uniformly "
                         "(Chang's Theorem 6.1), slowly. Parts hidden behind the surface are dashed.",
                 alt="A shaded curved surface over a right triangle, with a grey control net whose "
                     "points lie on a green wireframe of the graph of a hill-shaped function; a slider sets the "
                     "degree n from 1 to 12 and the surface moves toward the green graph; two sliders "
                     "turn the camera; a line of text gives the largest error.")
    view = _view(fig, "Bⁿf and f", {"f": style.REFERENCE, "net": style.FADED_DARK}, (0.0, 1.0), (-110, 30))
    fig.layout = fig.with_readout("readout", view.layout)
    fig.view = view
    return fig


# -- C6.2: B^2 |x - y| is not convex -------------------------------------------------------------

def abs_difference(x, y):
    return abs(x - y)


#: the diagonal x = y from T3 = (0, 0) to the midpoint (1/2, 1/2) of T1T2, where (3) fails
DIAGONAL_T = np.linspace(0.0, 0.5, 61)


def diagonal(t=DIAGONAL_T) -> np.ndarray:
    """Area coordinates (t, t, 1 - 2t) of the points (t, t) on Chang's triangle."""
    t = np.asarray(t, dtype=float)
    return np.column_stack([t, t, 1 - 2 * t])


def _fraction(q: Fraction) -> str:
    return str(q).replace("-", "−")


def midpoint_test(n: int) -> tuple[Fraction, Fraction, Fraction]:
    """Exact B^n|x - y| at (0, 0), (1/2, 1/2) and (1/4, 1/4) (Chang's three points of C6.2)."""
    net = triangular.bernstein_net(abs_difference, n, _CHANG_EXACT, exact=True)
    points = [(Fraction(0), Fraction(0)), (Fraction(1, 2), Fraction(1, 2)), (Fraction(1, 4), Fraction(1, 4))]
    a, b, m = (triangular.evaluate(net, [x, y, 1 - x - y]) for x, y in points)
    return a, b, m


def midpoint_readout(n: int, ends, middle) -> str:
    mean = (ends[0] + ends[1]) / 2
    head = f"n = {n}: Bⁿf(¼, ¼) = {_fraction(middle)}"
    if middle > mean:
        return f"{head} > {_fraction(mean)} = ½[Bⁿf(0, 0) + Bⁿf(½, ½)]: Bⁿf is not convex"
    return f"{head} ≤ {_fraction(mean)} = ½[Bⁿf(0, 0) + Bⁿf(½, ½)]: the midpoint test passes"


#: the graph of |x - y| is two planes: its boundary and its valley x = y, each segment once
_ABS_PATH = [[0, 0, 1], [0.5, 0.5, 0], [1, 0, 0], [0, 0, 1], [0, 1, 0], [0.5, 0.5, 0]]


@register("C6.2-abs-counterexample")
def abs_counterexample_figure(n: int = 2):
    """C6.2, Chang fig. 6.1: f = |x - y| is convex, B^n f is not (n >= 2)."""
    u = triangular.nodes(SAMPLES)
    d = diagonal()
    graph = graph_along(abs_difference, _ABS_PATH)
    ends = diagonal([0.0, 0.5])

    def compute(n):
        net = triangular.bernstein_net(abs_difference, n, CHANG)
        section = triangular.evaluate(net, d)
        a, b, m = midpoint_test(n)
        chord = triangular.evaluate(net, ends)
        return {"surface": surface_columns(net, u, CHANG), "f": graph,
                "section 3d": {"x": d[:, 0], "y": d[:, 1], "z": section},
                "chord 3d": {"x": ends[:, 0], "y": ends[:, 1], "z": chord},
                "section": {"x": DIAGONAL_T, "y": section},
                "chord": {"x": [0.0, 0.5], "y": chord},
                "midpoints": {"x": [0.25, 0.25], "y": [float(m), float((a + b) / 2)]},
                "readout": parts.text(midpoint_readout(n, (a, b), m))}

    fig = Figure("C6.2-abs-counterexample", compute, [Slider("n", "degree n", 1, 10, 1, n)],
                 caption="Convexity is lost on a triangle. f(x, y) = |x − y| is convex (its graph, green, is "
                         "two planes meeting in the valley x = y), yet its Bernstein polynomial Bⁿf (the "
                         "shaded surface; B²f = x + y − 2xy) is not: along the diagonal x = y (vermilion, "
                         "and in the lower plot) its value at (¼, ¼) lies above the chord (black) between "
                         "(0, 0) and (½, ½), which breaks the inequality (3). The readout does the test in "
                         "exact fractions; it fails for every n ≥ 2 shown.",
                 alt="Above, a shaded surface over a right triangle with a green wireframe of two planes "
                     "forming a valley, a vermilion curve along the valley on the surface and a black chord; "
                     "below, a plot of that curve against t on [0, ½] with the chord and two dots at t = ¼, "
                     "the curve's dot above the chord's; a slider sets n from 1 to 10.")
    view = _view(fig, "Bⁿ|x − y| over the triangle",
                 {"f": style.REFERENCE, "section 3d": style.SECOND, "chord 3d": style.POLYGON}, (0.0, 1.0), (-100, 35))
    p = style.new_plot("along the diagonal: Bⁿf(t, t)", x_range=(-0.02, 0.52), y_range=(-0.05, 0.6),
                       x_label="t", y_label="z")
    p.line(DIAGONAL_T, np.zeros_like(DIAGONAL_T), color=style.REFERENCE, line_width=2, legend_label="f(t, t) = 0")
    p.line("x", "y", source=fig.source("section"), color=style.SECOND, line_width=style.CURVE_WIDTH,
           legend_label="Bⁿf(t, t)")
    p.line("x", "y", source=fig.source("chord"), color=style.POLYGON, line_width=style.POLYGON_WIDTH,
           line_dash="dashed", legend_label="chord")
    p.scatter("x", "y", source=fig.source("midpoints"), size=9, color=style.POLYGON, fill_color="white",
              line_width=2)
    style.legend_below(p)
    fig.layout = fig.with_readout("readout", column(view.layout, p, sizing_mode="stretch_width"))
    fig.view = view
    return fig


# -- C6.3, fig. 6.2: downward sub-triangles --------------------------------------------------------

def _separated(polylines) -> dict:
    """Polylines (point arrays) as one x, y source with NaN between them: one array per frame
    keeps the page light (Bokeh's line and patch break at NaN)."""
    gap = np.full((1, 2), np.nan)
    return parts.xy(np.vstack([q for p in polylines for q in (p, gap)][:-1]))


def downward_readout(n: int, down: int, nodes: int, boundary: int) -> str:
    return (f"n = {n}: {down} downward triangles, (n − 1)n/2 = {(n - 1) * n // 2}; of the {nodes} nodes of "
            f"S_{n + 1}(T), {nodes - boundary} lie in them, one in each, and {boundary} = 3(n + 1) on the boundary")


@register("C6.3-downward-triangles")
def downward_triangles_figure(n: int = 4):
    """C6.3, Chang fig. 6.2: the downward sub-triangles of S_n(T) and the nodes of S_(n+1)(T)."""

    def compute(n):
        xy = triangular.nodes(n, CHANG)
        down = triangular.downward_triangles(n)
        finer = triangular.nodes(n + 1, CHANG)
        on_boundary = np.any(triangular.indices(n + 1) == 0, axis=1)
        boundary = int(np.count_nonzero(on_boundary))
        # (every inner edge of S_n(T) is an edge of a downward triangle: their outlines draw S_n(T))
        return {"downward": _separated([xy[t] for t in down]) if len(down) else parts.xy(np.zeros((0, 2))),
                "inner nodes": parts.xy(finer[~on_boundary]), "boundary nodes": parts.xy(finer[on_boundary]),
                "readout": parts.text(downward_readout(n, len(down), len(finer), boundary))}

    fig = Figure("C6.3-downward-triangles", compute, controls=[Slider("n", "n", 1, 10, 1, n)],
                 caption="The subdivision S_n(T) of the triangle and its downward sub-triangles (shaded), "
                         "those that point the other way from T: their vertices are ((i−1)/n, j/n, k/n), "
                         "(i/n, (j−1)/n, k/n), (i/n, j/n, (k−1)/n) with i, j, k ≥ 1 and i + j + k = n + 1, and "
                         "there are (n − 1)n/2 of them (Chang's fig. 6.2). The dots are the nodes of the next "
                         "subdivision S_(n+1)(T): by (6) each interior one (filled) is a convex combination "
                         "of the vertices of one downward triangle, and the others (hollow) lie on the "
                         "boundary, between two nodes of S_n(T).",
                 alt="A right triangle divided by three families of parallel lines into n² small triangles, "
                     "the ones pointing opposite to the big triangle shaded blue, each with a black dot "
                     "inside; hollow dots along the edges; a slider sets n from 1 to 10 and a line of text "
                     "gives the counts.")
    # equal units on both axes: Bokeh matches the aspect only with data ranges
    p = parts.xy_plot("downward sub-triangles of Sₙ(T)", DataRange1d(), DataRange1d(), equal_aspect=True,
                      tools="reset,save", height=420)
    p.patch("x", "y", source=fig.source("downward"), fill_color=style.HULL_FILL, line_color=style.CURVE,
            line_width=1.5, legend_label="downward triangles")
    p.patch(np.append(CHANG[:, 0], CHANG[0, 0]), np.append(CHANG[:, 1], CHANG[0, 1]), fill_color=None,
            line_color=style.POLYGON, line_width=2.5)
    p.scatter("x", "y", source=fig.source("inner nodes"), size=8, color=style.POLYGON,
              legend_label="nodes of Sₙ₊₁(T) inside")
    p.scatter("x", "y", source=fig.source("boundary nodes"), size=8, color=style.POLYGON, fill_color="white",
              line_width=1.5, legend_label="on the boundary")
    for k, (vx, vy) in enumerate(CHANG):
        p.add_layout(Label(x=float(vx), y=float(vy), text=f"T{'₁₂₃'[k]}", text_font_size="14px",
                           x_offset=-22 if k == 2 else 8, y_offset=-18 if k != 1 else -10))
    p.legend.location = "top_right"
    fig.layout = fig.with_readout("readout", p)
    return fig


# -- C6.3 (8), C6.T6.3, C6.4: B^n f decreases in n -----------------------------------------------

DECREASING = {
    "|x − y| (convex)": abs_difference,
    "e^(x + 2y) / 4 (convex)": lambda x, y: np.exp(x + 2 * y) / 4,
    "−xy (not convex)": lambda x, y: -x * y,
}


def _span(values) -> str:
    return f"from {_number(float(np.min(values)), 5)} to {_number(float(np.max(values)), 5)}"


def decreasing_readout(n: int, gap, above, gap_net) -> str:
    """min and max over the triangle of B^n f - B^(n+1) f and of B^n f - f, and over the net."""
    return (f"n = {n}, over the triangle: Bⁿf − Bⁿ⁺¹f goes {_span(gap)}, Bⁿf − f {_span(above)}; "
            f"the net of Bⁿf − Bⁿ⁺¹f {_span(gap_net)}")


@register("C6.3-decreasing")
def decreasing_figure(n: int = 2):
    """C6.3 (8), C6.T6.3, C6.4: f, B^n f and B^(n+1) f along the diagonal; their difference."""
    d = diagonal()
    grid_xy = barycentric.to_cartesian(CHANG, GRID)

    def compute(f, n):
        g = DECREASING[f]
        now, after = (triangular.bernstein_net(g, m, CHANG) for m in (n, n + 1))
        elevated, _ = triangular.common_degree(now, after)
        gap_net = elevated - after  # the left side of (7) minus the right side, i + j + k = n + 1
        gap = triangular.evaluate(gap_net, GRID)
        above = triangular.evaluate(now, GRID) - g(grid_xy[:, 0], grid_xy[:, 1])
        text = decreasing_readout(n, gap, above, gap_net)
        return {"f": {"x": DIAGONAL_T, "y": g(DIAGONAL_T, DIAGONAL_T)},
                "bn": {"x": DIAGONAL_T, "y": triangular.evaluate(now, d)},
                "bnext": {"x": DIAGONAL_T, "y": triangular.evaluate(after, d)},
                "gap": {"x": DIAGONAL_T, "y": triangular.evaluate(gap_net, d)},
                "readout": parts.text(text)}

    controls = [Choice("f", "function f", list(DECREASING)), Slider("n", "degree n", 1, MAX_N, 1, n)]
    fig = Figure("C6.3-decreasing", compute, controls,
                 caption="For a convex f the Bernstein polynomials on the triangle decrease with n, Bⁿf ≥ "
                         "Bⁿ⁺¹f ≥ f (formula (8) and Chang's Theorem 6.3), even though they need not be convex. The "
                         "plots show the section along the diagonal x = y, from (0, 0) to (½, ½); the readout "
                         "measures the whole triangle, and the net of Bⁿf − Bⁿ⁺¹f (degree n + 1, the "
                         "differences of (7)) has no negative coefficient. The last function, −xy, is not "
                         "convex (along the diagonal it is −t², concave), and still Bⁿf = −(1 − 1/n)xy "
                         "decreases: the converse fails on a triangle (C6.4).",
                 alt="Left: three curves against t on [0, ½]: a function in green, its Bernstein polynomial of "
                     "degree n in blue and of degree n + 1 dashed in vermilion, the blue above the vermilion; "
                     "right: their difference, above the zero line. A menu chooses one of three functions, a "
                     "slider sets n from 1 to 12, and a line of text gives the minima over the triangle.")
    p = style.new_plot("f, Bⁿf, Bⁿ⁺¹f along the diagonal", x_range=(-0.02, 0.52), y_range=DataRange1d(),
                       x_label="t (the point (t, t))", y_label="z")
    p.line("x", "y", source=fig.source("f"), color=style.REFERENCE, line_width=2, legend_label="f")
    p.line("x", "y", source=fig.source("bn"), color=style.CURVE, line_width=style.CURVE_WIDTH, legend_label="Bⁿf")
    p.line("x", "y", source=fig.source("bnext"), color=style.SECOND, line_width=2, line_dash="dashed",
           legend_label="Bⁿ⁺¹f")
    style.legend_below(p)
    q = style.new_plot("Bⁿf − Bⁿ⁺¹f along the diagonal", x_range=(-0.02, 0.52), y_range=DataRange1d(),
                       x_label="t", y_label="difference")
    q.line("x", "y", source=fig.source("gap"), color=style.CURVE, line_width=style.CURVE_WIDTH)
    parts.guide(q)
    fig.layout = fig.with_readout("readout", style.side_by_side(p, q))
    return fig


# -- C6.T6.8: the iterates flatten to the corner plane ---------------------------------------------

def tilted_hill(x, y):
    """The function of the iterates figure: three different corner values and a hill inside."""
    return 0.4 * x + 0.9 * y + 1.6 * x * y + 10 * x * y * (1 - x - y) * (1 + x)


ITERATES_N = 4
K_STOPS = (1, 2, 4, 8, 16, 32, 64)


_SUPERSCRIPT = str.maketrans("-0123456789", "⁻⁰¹²³⁴⁵⁶⁷⁸⁹")


def _scientific(v: float) -> str:
    """4 significant digits, as m × 10ᵉ when small."""
    if v == 0 or abs(v) >= 1e-3:
        return f"{v:.4g}"
    mantissa, exponent = f"{v:.3e}".split("e")
    return f"{mantissa} × 10{str(int(exponent)).translate(_SUPERSCRIPT)}"


def iterates_readout(n: int, k: int, gap: float) -> str:
    ratio = gap / (1 - 1 / n) ** k
    return (f"k = {k}: the largest gap between the net of (Bⁿ)ᵏf and the corner plane is {_scientific(gap)} "
            f"= {ratio:.4f} × (1 − 1/n)ᵏ, n = {n}")


@register("C6.T6.8-iterates")
def iterates_figure(k: int = 1):
    """C6.T6.8 (Chang & Feng 1986): (B^n)^k f tends to u1 f(T1) + u2 f(T2) + u3 f(T3)."""
    n = ITERATES_N
    u = triangular.nodes(SAMPLES)
    plane = triangular.limit_plane(tilted_hill, n, CHANG)
    corners = triangular.control_points(plane, CHANG)[[triangular.index(*c, n) for c in np.eye(3, dtype=int) * n]]
    graph = graph_lines(tilted_hill)

    def compute(k):
        k = int(round(k))  # a slider with extra stops gives floats
        net = triangular.iterate(tilted_hill, n, k, CHANG)
        gap = float(np.max(np.abs(net - plane)))
        return {"surface": surface_columns(net, u, CHANG),
                "net": _columns3(triangular.control_points(net, CHANG)),
                "f": graph, "corner plane": _columns3(corners[[0, 1, 2, 0]]),
                "readout": parts.text(iterates_readout(n, k, gap))}

    stops = Slider("k", "iterations k", K_STOPS[0], K_STOPS[-1], K_STOPS[-1] - K_STOPS[0], k, extra=K_STOPS[1:-1])
    fig = Figure("C6.T6.8-iterates", compute, [stops],
                 caption=f"Smoothing by iteration: the operator Bⁿ (n = {n}) applied k times to f (its graph "
                         "in grey). The surface (Bⁿ)ᵏf and its B-net (black) keep the three corner points "
                         "and flatten onto the plane through them (the vermilion triangle), u₁f(T₁) + "
                         "u₂f(T₂) + u₃f(T₃) (Chang's Theorem 6.8). The slowest part of the surface shrinks by the "
                         "factor 1 − 1/n at each step. The slider takes k = 1, 2, 4, …, 64.",
                 alt="A shaded surface over a right triangle with its black control net of fifteen points, "
                     "a grey wireframe of the original hill-shaped function and a vermilion triangle through "
                     "the three corner points; as the slider raises k from 1 to 64 the surface and the net "
                     "flatten onto the vermilion triangle; a line of text gives the gap.")
    view = _view(fig, "(Bⁿ)ᵏf and the corner plane", {"f": style.FADED, "corner plane": style.SECOND},
                 (0.0, 1.3), (-130, 20), z_scale=1.0, net="net", net_lines=net_lines(n))
    fig.layout = fig.with_readout("readout", view.layout)
    fig.view = view
    return fig
