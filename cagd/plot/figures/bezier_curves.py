"""Figures of Chapter 3, Bézier curves (Chang Ch. 3; Štampar Sections 2.3–2.8).

Every figure lets the reader drag the control points. What follows them is linear in the
points (evaluation, de Casteljau levels, subdivision, elevation, the hodograph), so the page
multiplies matrices that cagd computed by applying the same functions to the identity
matrix: a curve operation on the n + 1 "points" e_0, ..., e_n of R^(n+1) returns the matrix
of that operation.
"""

from __future__ import annotations

import itertools

import numpy as np

from ... import bernstein, curves, planar, splines
from .. import parts, style
from ..figure import Choice, Figure, LinearMap, Slider, register

T = parts.T
CUBIC = np.array([[0.0, 0.0], [0.25, 0.9], [0.8, 1.0], [1.0, 0.1]])
_SUB = str.maketrans("0123456789", "₀₁₂₃₄₅₆₇₈₉")


def _control_points(p, fig):
    """The draggable control polygon of source "points"."""
    return parts.control_polygon(p, fig.source("points"), draggable=True)


def _plot(title: str):
    return parts.xy_plot(title, (-0.25, 1.25), (-0.35, 1.25), tools="reset,save")


def _de_casteljau_figure(start_points, t: float, fid: str):
    n = len(start_points) - 1

    def compute(t, points=start_points):
        levels = curves.de_casteljau(points, t)
        out = {"points": parts.xy(points), "curve": parts.curve(points)}
        for r in range(1, n + 1):
            out[f"level {r}"] = parts.xy(levels[r])
        return out

    fig = Figure(fid, compute, [Slider("t", "t", 0, 1, 0.02, t)],
                 caption=f"De Casteljau's algorithm for degree {n}: each level divides the edges of "
                         "the one before in the ratio t : (1 − t); the last point is P(t)"
                         + (", and the last segment is tangent to the curve there" if n > 1 else "")
                         + ". Drag the control points, move t.",
                 alt=f"A Bézier curve of degree {n} with its control polygon, the intermediate de "
                     "Casteljau polygons for the current t and the point P(t) on the curve; the "
                     "control points can be dragged and a slider moves t.")
    p = _plot(f"de Casteljau at t, degree {n}")
    p.line("x", "y", source=fig.source("curve"), color=style.CURVE, line_width=style.CURVE_WIDTH, legend_label="P")
    handles = _control_points(p, fig)
    level_colors = [style.PALETTE[c] for c in ("green", "orange", "purple")][: n - 1] + [style.PALETTE["vermillion"]]
    for r in range(1, n + 1):
        src = fig.source(f"level {r}")
        if r < n:
            label = f"level {r}" + (" (tangent at P(t))" if r == n - 1 else "")
            p.line("x", "y", source=src, color=level_colors[r - 1], line_width=2, legend_label=label)
        p.scatter("x", "y", source=src, size=8 if r < n else 12, color=level_colors[r - 1])
    style.legend_below(p, ncols=3)
    basis = bernstein.basis_matrix(n, T)

    def level_matrix(r):
        return lambda t: parts.matrix_of(lambda e: curves.de_casteljau(e, t)[r], n)

    maps = parts.xy_maps("curve", basis)
    for r in range(1, n + 1):
        maps += parts.xy_maps(f"level {r}", level_matrix(r))
    fig.draggable(p, "points", {"points": ("x", "y")}, maps=maps, pinned=(), renderer=handles)
    fig.layout = p
    return fig


@register("C3.T3.1-de-casteljau")
def de_casteljau_figure(t: float = 0.4):
    """C3.T3.1, S2.4: the de Casteljau construction of a cubic at t; drag the points."""
    return _de_casteljau_figure(CUBIC, t, "C3.T3.1-de-casteljau")


@register("S2.5-subdivision")
def subdivision_figure(t0: float = 0.5):
    """S2.5, S2.6, C3.T3.2: subdivision at t0 into two curves; t0 > 1 extrapolates."""
    n = len(CUBIC) - 1

    def compute(t0, points=CUBIC):
        left, right = curves.subdivide(points, t0)
        return {"points": parts.xy(points), "left": parts.xy(left), "right": parts.xy(right),
                "left curve": parts.curve(left), "right curve": parts.curve(right)}

    fig = Figure("S2.5-subdivision", compute, [Slider("t0", "t₀", -0.5, 1.5, 0.05, t0)],
                 caption="Subdivision: the de Casteljau points at t₀ are the control points of the "
                         "two pieces of the curve, on [0, t₀] and on [t₀, 1]. For t₀ outside [0, 1] the "
                         "pieces reach beyond the ends of the curve (past b₃ for t₀ > 1, back past b₀ "
                         "for t₀ < 0): extrapolation.",
                 alt="A cubic Bézier curve split at t0 into two coloured pieces, each with its own "
                     "control polygon; a slider moves t0 from −0.5 to 1.5 and the control points "
                     "can be dragged.")
    p = _plot("subdivision at t₀")
    p.x_range.start, p.x_range.end, p.y_range.start, p.y_range.end = -1.2, 2.2, -1.5, 1.6
    for name, color in (("left", style.PALETTE["blue"]), ("right", style.PALETTE["vermillion"])):
        p.line("x", "y", source=fig.source(f"{name} curve"), color=color, line_width=style.CURVE_WIDTH,
               legend_label=f"{name} piece")
        parts.derived_polygon(p, fig.source(name), color, dash="dashed")
    handles = _control_points(p, fig)
    style.legend_below(p)
    basis = bernstein.basis_matrix(n, T)

    def piece(k):
        return lambda t0: parts.matrix_of(lambda e: curves.subdivide(e, t0)[k], n)

    maps = parts.xy_maps("left", piece(0)) + parts.xy_maps("right", piece(1))
    # each piece's curve from the control points just placed: one Bernstein matrix for both
    # pieces and every t0, not a matrix per frame (page weight)
    maps += parts.xy_maps("left curve", basis, from_source="left")
    maps += parts.xy_maps("right curve", basis, from_source="right")
    # (each xy_maps call shares one matrix between x and y, so it is sent once)
    fig.draggable(p, "points", {"points": ("x", "y")}, maps=maps, pinned=(), renderer=handles)
    fig.layout = p
    return fig


@register("S2.7-elevation")
def curve_elevation_figure(r: int = 1):
    """S2.7, C3.4: a cubic elevated r times; the polygons approach the curve, inside its hull."""
    n = len(CUBIC) - 1

    def compute(r, points=CUBIC):
        return {"points": parts.xy(points), "curve": parts.curve(points), "elevated": parts.xy(curves.elevate(points, r))}

    fig = Figure("S2.7-elevation", compute, [Slider("r", "elevations r", 0, 20, 1, r)],
                 caption="Degree elevation of a curve: the same cubic written with degree 3 + r. "
                         "Every new control point lies on an edge of the old polygon, so the new hull "
                         "is inside the old one, and the polygons converge to the curve.",
                 alt="A cubic Bézier curve, its control polygon and an elevated polygon with more "
                     "vertices closer to the curve; a slider sets the number of elevations and the "
                     "control points can be dragged.")
    p = _plot("elevated control polygon")
    p.line("x", "y", source=fig.source("curve"), color=style.CURVE, line_width=style.CURVE_WIDTH, legend_label="P")
    parts.derived_polygon(p, fig.source("elevated"), style.SECOND, legend_label="elevated", size=6)
    handles = _control_points(p, fig)
    style.legend_below(p)
    maps = parts.xy_maps("curve", bernstein.basis_matrix(n, T))
    maps += parts.xy_maps("elevated", lambda r: parts.matrix_of(lambda e: curves.elevate(e, r), n))
    fig.draggable(p, "points", {"points": ("x", "y")}, maps=maps, pinned=(), renderer=handles)
    fig.layout = p
    return fig


@register("S2.8-hodograph")
def hodograph_figure():
    """S2.8, C3.2: the hodograph P' = n Σ Δb_i B_i^(n-1) beside its curve."""
    n = len(CUBIC) - 1

    def compute(points=CUBIC):
        h = curves.hodograph(points)
        return {"points": parts.xy(points), "curve": parts.curve(points), "hodograph": parts.xy(h),
                "hodograph curve": parts.curve(h)}

    fig = Figure("S2.8-hodograph", compute,
                 caption="The hodograph: the derivative P′ is a Bézier curve of degree n − 1 with "
                         "control points n(b_(i+1) − b_i). Its end points are the end tangents "
                         "P′(0) = n(b_1 − b_0) and P′(1) = n(b_n − b_(n−1)). Drag the control points.",
                 alt="Left: a cubic Bézier curve with draggable control points; right: its quadratic "
                     "hodograph with three control points, drawn from the origin.")
    p = _plot("the curve P")
    p.line("x", "y", source=fig.source("curve"), color=style.CURVE, line_width=style.CURVE_WIDTH, legend_label="P")
    handles = _control_points(p, fig)
    style.legend_below(p)
    q = style.new_plot("the hodograph P′", x_range=(-4, 4), y_range=(-4, 4), x_label="x′", y_label="y′",
                       tools="reset,save")
    parts.guide(q)
    parts.guide(q, dimension="height")
    q.line("x", "y", source=fig.source("hodograph curve"), color=style.SECOND, line_width=style.CURVE_WIDTH)
    parts.derived_polygon(q, fig.source("hodograph"), style.POLYGON)
    h_matrix = parts.matrix_of(curves.hodograph, n)
    maps = parts.xy_maps("curve", bernstein.basis_matrix(n, T)) + parts.xy_maps("hodograph", h_matrix)
    maps += parts.xy_maps("hodograph curve", bernstein.basis_matrix(n - 1, T) @ h_matrix)
    fig.draggable(p, "points", {"points": ("x", "y")}, maps=maps, pinned=(), renderer=handles)
    fig.layout = style.side_by_side(p, q)
    return fig


# -- C3.5: geometric joins ------------------------------------------------------------------

JOIN_FIRST = np.array([[0.0, 0.0], [0.3, 0.8], [0.8, 1.0], [1.2, 0.6]])
JOIN_FREE = np.array([[1.7, 0.3], [1.9, -0.4], [2.4, -0.2]])  # q1, q2, q3 where the join leaves them free


def _join_report_text(p, q) -> str:
    report = splines.join_continuity(p, q)
    marks = [f"{name} {'✓' if getattr(report, name) else '✗'}" for name in ("C0", "GC1", "GC2", "C1", "C2")]
    return "at the join: " + "  ".join(marks)


@register("C3.5-joins")
def joins_figure(alpha: float = 1.5, eta: float = 1.0):
    """C3.5: a second cubic joined with GC0, GC1 or GC2; α scales the tangent, η is free."""

    def compute(join, alpha, eta):
        p = JOIN_FIRST
        if join == "GC0":
            head = splines.gc0_join(p)[None, :]
        elif join == "GC1":
            head = splines.gc1_join(p, alpha)
        else:
            head = splines.gc2_join(p, alpha, eta)
        q = np.vstack([head, JOIN_FREE[len(head) - 1:]])
        return {"q": parts.xy(q), "q curve": parts.curve(q),
                "q curvature": {"x": 1 + T, "y": curves.curvature(q, T)},
                "label": {"text": [_join_report_text(p, q)]}}

    controls = [Choice("join", "join", ["GC2", "GC1", "GC0"], "GC2"),
                Slider("alpha", "α", 0.5, 3, 0.5, alpha), Slider("eta", "η", -2, 4, 1, eta)]
    fig = Figure("C3.5-joins", compute, controls,
                 caption="Joining a second cubic (orange) to the first (blue). GC0 shares the end "
                         "point; GC1 also continues the tangent direction, q₁ − q₀ = α(p₃ − p₂) with "
                         "α > 0; GC2 also continues the curvature, with β = α² and a free η. The "
                         "curvature plot on the right jumps at the join unless the join is GC2.",
                 alt="Left: two cubic Bézier curves meeting at a point, with their control polygons; "
                     "right: the signed curvature along both, against the parameter. A menu chooses "
                     "the kind of join and sliders set α and η.")
    p = parts.xy_plot("two joined cubics", (-0.2, 2.8), (-1.4, 1.4))
    parts.derived_polygon(p, parts.xy(JOIN_FIRST), style.CURVE, dash="dashed")
    c = parts.curve(JOIN_FIRST)
    p.line(c["x"], c["y"], color=style.CURVE, line_width=style.CURVE_WIDTH, legend_label="first cubic P")
    parts.derived_polygon(p, fig.source("q"), style.PALETTE["orange"], dash="dashed")
    p.line("x", "y", source=fig.source("q curve"), color=style.PALETTE["orange"], line_width=style.CURVE_WIDTH,
           legend_label="second cubic Q")
    style.legend_below(p, ncols=2)
    k = style.new_plot("signed curvature", x_range=(-0.05, 2.05), y_range=(-12, 12), x_label="t (P on [0,1], Q on [1,2])",
                       y_label="κ")
    k.line(T, curves.curvature(JOIN_FIRST, T), color=style.CURVE, line_width=2)
    k.line("x", "y", source=fig.source("q curvature"), color=style.PALETTE["orange"], line_width=2)
    parts.guide(k, 1, "height", dash="dotted")
    # the page draws Q itself, from each frame's control points
    fig.draw_from_frames(parts.xy_maps("q curve", bernstein.basis_matrix(3, T), from_source="q"))
    fig.layout = fig.with_readout("label", style.side_by_side(p, k))
    return fig


# -- S4: splines over knots -----------------------------------------------------------------

SPLINE_FIRST = np.array([[0.0, 0.0], [0.4, 0.9], [1.0, 1.0], [1.4, 0.4]])
SPLINE_FREE = np.array([[1.8, -0.1], [2.4, -0.2], [3.0, 0.5]])


@register("S4-splines")
def spline_figure(rho: float = 1.0):
    """S4: the second segment's first r + 1 points from the C^r conditions and the knot ratio."""

    def compute(r, rho):
        r = int(r[1])
        head = splines.cr_next_points(SPLINE_FIRST, 1.0, rho, r)
        q = np.vstack([head, SPLINE_FREE[r:]])
        knots = [0.0, 1.0, 1.0 + rho]
        report = splines.parametric_continuity([SPLINE_FIRST, q], knots, 3)
        out = {"q": parts.xy(q), "q curve": parts.curve(q),
               "label": {"text": [f"Δu₁ : Δu₀ = {rho:g}; the spline is C{report.orders[0]} at the knot"]}}
        # x'(u) and x''(u) on the second segment [1, 1 + Δu₁]: the chain rule brings the factors
        # 1/Δu of the C^r conditions. They are polynomials of degree 2 and 1 in the local t, with
        # Bernstein coefficients over the points u = 1 + Δu₁ i/k: the page draws them from these.
        for k, name in ((1, "d1"), (2, "d2")):
            coefficients = curves.derivative(q, k)[:, 0] / rho**k
            out[f"{name} points"] = {"x": 1 + rho * np.linspace(0, 1, 4 - k), "y": coefficients}
            out[name] = parts.graph(coefficients) | {"x": 1 + rho * T}
        return out

    controls = [Choice("r", "continuity", ["C0", "C1", "C2", "C3"], "C2"),
                Slider("rho", "Δu₁ : Δu₀", 0.25, 3, 0.25, rho)]
    fig = Figure("S4-splines", compute, controls,
                 caption="A spline of two cubic segments over the knots 0, 1, 1 + Δu₁. For C^r "
                         "continuity the first r + 1 control points of the second segment are fixed by "
                         "the first one and the knot ratio (for C1: q₁ = p₃ + (Δu₁/Δu₀)(p₃ − p₂)); the "
                         "rest are free. On the right, x′(u) and x″(u) against the global parameter u.",
                 alt="Left: a curve made of two cubic segments with their control polygons; right: "
                     "the first and second derivatives of its x coordinate against u, continuous or "
                     "jumping at the knot. A menu sets the continuity order, a slider the knot ratio.")
    p = parts.xy_plot("spline of two cubics", (-0.3, 4.5), (-2.5, 2.0))
    parts.derived_polygon(p, parts.xy(SPLINE_FIRST), style.CURVE, dash="dashed")
    parts.derived_polygon(p, fig.source("q"), style.PALETTE["orange"], dash="dashed")
    first = parts.curve(SPLINE_FIRST)  # the first segment, on [0, 1], does not move
    p.line(first["x"], first["y"], color=style.POLYGON, line_width=style.CURVE_WIDTH)
    p.line("x", "y", source=fig.source("q curve"), color=style.POLYGON, line_width=style.CURVE_WIDTH)
    d = style.new_plot("x′(u) and x″(u)", x_range=(-0.1, 4.1), y_range=(-12, 12), x_label="u", y_label="")
    for k, name, color, label in ((1, "d1", style.PALETTE["green"], "x′(u)"), (2, "d2", style.PALETTE["purple"], "x″(u)")):
        d.line(T, curves.evaluate(curves.derivative(SPLINE_FIRST, k), T)[:, 0], color=color, line_width=2)
        d.line("x", "y", source=fig.source(name), color=color, line_width=2, legend_label=label)
    parts.guide(d, 1, "height", dash="dotted")
    d.legend.location = "bottom_left"
    # the page draws the second segment and its derivatives from each frame's control points
    fig.draw_from_frames([*parts.xy_maps("q curve", bernstein.basis_matrix(3, T), from_source="q"),
                          *parts.xy_maps("d1", bernstein.basis_matrix(2, T), from_source="d1 points"),
                          *parts.xy_maps("d2", bernstein.basis_matrix(1, T), from_source="d2 points")])
    fig.layout = fig.with_readout("label", style.side_by_side(p, d))
    return fig


# -- C3.3, C3.4: convex hulls -------------------------------------------------------------

HULL_QUARTIC = np.array([[0.0, 0.0], [0.1, 1.0], [0.6, -0.2], [1.1, 1.1], [1.2, 0.1]])


@register("C3.3-hull")
def hull_figure(r: int = 0):
    """C3.3, C3.4: the curve lies in the hull of its control points; elevation shrinks the hull."""

    def compute(r):
        elevated = curves.elevate(HULL_QUARTIC, r)
        hull = curves.convex_hull(elevated)
        return {"elevated": parts.xy(elevated), "hull": parts.xy(np.vstack([hull, hull[:1]])),
                "label": {"text": [f"degree {4 + r}: the hull of {len(elevated)} control points"]}}

    fig = Figure("C3.3-hull", compute, [Slider("r", "elevations r", 0, 12, 1, r)],
                 caption="The convex hull property: a Bézier curve lies in the convex hull of its "
                         "control points (shaded). After degree elevation the new hull lies inside the "
                         "old one (dashed), so hulls can be made as tight as one wishes — which is what "
                         "makes them useful to rule out intersections quickly.",
                 alt="A quartic Bézier curve inside the shaded convex hull of its control points; the "
                     "dashed outline is the hull of the original points and a slider elevates the "
                     "degree, shrinking the shaded hull toward the curve.")
    p = parts.xy_plot("convex hull of the control points", (-0.2, 1.4), (-0.4, 1.3))
    p.patch("x", "y", source=fig.source("hull"), color=style.PALETTE["sky"], alpha=0.3, line_color=style.PALETTE["sky"])
    original = curves.convex_hull(HULL_QUARTIC)
    p.line(np.append(original[:, 0], original[0, 0]), np.append(original[:, 1], original[0, 1]),
           color=style.FADED, line_dash="dashed", legend_label="hull of the degree 4 points")
    parts.derived_polygon(p, fig.source("elevated"), style.POLYGON, size=6, line_width=1.2)
    c = parts.curve(HULL_QUARTIC)
    p.line(c["x"], c["y"], color=style.CURVE, line_width=style.CURVE_WIDTH, legend_label="P")
    style.legend_below(p, ncols=2)
    fig.layout = fig.with_readout("label", p)
    return fig


# -- S2.3: affine invariance ----------------------------------------------------------------

@register("S2.3-affine")
def affine_figure(angle: float = 30.0, shear: float = 0.5):
    """S2.3, C3.T3.1: mapping the control points maps the curve (affine invariance)."""
    samples = np.linspace(0, 1, 13)

    def compute(angle, shear):
        a = np.radians(angle)
        matrix = np.array([[np.cos(a), -np.sin(a)], [np.sin(a), np.cos(a)]]) @ np.array([[1.0, shear], [0.0, 1.0]])
        shift = np.array([1.2, 0.2])
        mapped_points = CUBIC @ matrix.T + shift
        mapped_samples = curves.evaluate(CUBIC, samples) @ matrix.T + shift
        return {"points": parts.xy(mapped_points), "curve": parts.curve(mapped_points), "samples": parts.xy(mapped_samples)}

    controls = [Slider("angle", "rotation (degrees)", -180, 180, 30, angle), Slider("shear", "shear", -1, 1, 0.5, shear)]
    fig = Figure("S2.3-affine", compute, controls,
                 caption="Affine invariance: rotate and shear the control points (black) and draw the "
                         "Bézier curve of the new points (blue); the images of points of the original "
                         "curve (orange dots) lie exactly on it.",
                 alt="A grey cubic Bézier curve and its image under an affine map: the curve of the "
                     "mapped control points passes through the mapped sample points. Sliders set the "
                     "rotation angle and the shear.")
    p = style.new_plot("map the points, or map the curve", x_range=(-1.5, 3.0), y_range=(-1.5, 2.5),
                       x_label="x", y_label="y")
    p.match_aspect = True
    original = parts.curve(CUBIC)
    p.line(original["x"], original["y"], color=style.FADED, line_width=2, legend_label="original curve")
    parts.control_polygon(p, fig.source("points"), legend_label=None)
    p.line("x", "y", source=fig.source("curve"), color=style.CURVE, line_width=style.CURVE_WIDTH,
           legend_label="curve of the mapped points")
    p.scatter("x", "y", source=fig.source("samples"), color=style.PALETTE["orange"], size=7,
              legend_label="mapped points of the curve")
    style.legend_below(p, ncols=2)
    # the page draws the curve of the mapped points itself, from the frames' control points
    fig.draw_from_frames(parts.xy_maps("curve", bernstein.basis_matrix(len(CUBIC) - 1, T), from_source="points"))
    fig.layout = p
    return fig


# -- S2.3, C3.3: curves of degree 1 to 4 -------------------------------------------------------

LOW_DEGREE_POINTS = {
    1: np.array([[0.0, 0.1], [1.0, 0.8]]),
    2: np.array([[0.0, 0.0], [0.5, 1.1], [1.0, 0.1]]),
    3: CUBIC,
    4: np.array([[0.0, 0.0], [0.1, 0.9], [0.5, -0.2], [0.9, 1.0], [1.0, 0.2]]),
}


def _triangles(n: int) -> list:
    """Every triangle (i, j, k), i < j < k, of the points b_0, ..., b_n.

    In the plane the convex hull of points is the union of these triangles (Carathéodory),
    and each triangle's vertices are a selection of the points, so, unlike the hull's vertex
    list, they follow a drag linearly (a 0/1 matrix times the points).
    """
    return list(itertools.combinations(range(n + 1), 3))


def _degree_figure(n: int):
    triangles = _triangles(n)

    def compute(points=LOW_DEGREE_POINTS[n]):
        points = np.asarray(points, dtype=float)
        out = {"points": parts.xy(points), "curve": parts.curve(points)}
        out.update({f"hull {m}": parts.xy(points[list(ijk)]) for m, ijk in enumerate(triangles)})
        return out

    if n == 1:
        caption = ("A Bézier curve of degree 1 is the segment from b₀ to b₁: here the curve, the control "
                   "polygon and the convex hull of the control points coincide. Drag the points.")
    else:
        shape = {2: "an arc of a parabola", 3: "a cubic", 4: "a quartic"}[n]
        caption = (f"A Bézier curve of degree {n}: {shape}. It starts at b₀, ends at b{str(n).translate(_SUB)}, "
                   "is tangent there to the first and last edges, and stays in the convex hull of its "
                   "control points (shaded). Drag the control points: the hull follows them.")
    fig = Figure(f"S2.3-degree-{n}", compute, caption=caption,
                 alt=f"A Bézier curve of degree {n} with its {n + 1} draggable control points and the "
                     f"control polygon" + ("." if n == 1 else ", over the shaded convex hull of the points."))
    p = parts.xy_plot(f"degree {n}", (-0.3, 1.3), (-0.45, 1.3),
                       height=290, tools="reset,save")
    maps = parts.xy_maps("curve", bernstein.basis_matrix(n, T))
    for m, ijk in enumerate(triangles):  # under everything else: drawn first
        p.patch("x", "y", source=fig.source(f"hull {m}"), fill_color=style.HULL_FILL, fill_alpha=1, line_alpha=0,
                **({"legend_label": "convex hull"} if m == 0 else {}))
        maps += parts.xy_maps(f"hull {m}", np.eye(n + 1)[list(ijk)])
    p.line("x", "y", source=fig.source("curve"), color=style.CURVE, line_width=style.CURVE_WIDTH, legend_label="P")
    handles = _control_points(p, fig)
    style.legend_below(p)
    fig.draggable(p, "points", {"points": ("x", "y")}, maps=maps, pinned=(), renderer=handles)
    fig.layout = p
    return fig


@register("S2.3-degree-1")
def degree1_figure():
    """S2.3: degree 1, a segment (C3.3)."""
    return _degree_figure(1)


@register("S2.3-degree-2")
def degree2_figure():
    """S2.3: degree 2, a parabola (C3.3)."""
    return _degree_figure(2)


@register("S2.3-degree-3")
def degree3_figure():
    """S2.3: degree 3."""
    return _degree_figure(3)


@register("S2.3-degree-4")
def degree4_figure():
    """S2.3: degree 4."""
    return _degree_figure(4)


# -- S2.5, C3.T3.2: repeated subdivision ------------------------------------------------------

@register("S2.5-repeated")
def repeated_subdivision_figure(depth: int = 1):
    """S2.5 fig. 12: 2^k pieces after k halvings; their polygons close in on the curve fast."""
    n = len(CUBIC) - 1

    def compute(depth, points=CUBIC):
        pieces = curves.subdivide_repeatedly(points, depth)  # (2^k, n + 1, 2)
        # consecutive pieces share an end point, so their polygons chain into one polyline
        return {"points": parts.xy(points), "pieces": parts.xy(pieces.reshape(-1, 2)), "curve": parts.curve(points)}

    fig = Figure("S2.5-repeated", compute, [Slider("depth", "halvings k", 0, 5, 1, depth)],
                 caption="Repeated subdivision at t = 1/2: after k steps the curve is cut into 2^k "
                         "pieces, and the chain of their control polygons approaches the curve quickly "
                         "(the distance falls by about a factor of 4 each step).",
                 alt="A cubic Bézier curve with draggable control points and the chained control "
                     "polygons of its pieces after k halvings; a slider sets k from 0 to 5.")
    p = _plot("control polygons of the 2^k pieces")
    p.line("x", "y", source=fig.source("curve"), color=style.CURVE, line_width=style.CURVE_WIDTH, legend_label="P")
    parts.derived_polygon(p, fig.source("pieces"), style.SECOND, legend_label="pieces", size=5)
    handles = _control_points(p, fig)
    style.legend_below(p)
    maps = parts.xy_maps("curve", bernstein.basis_matrix(n, T))
    maps += parts.xy_maps("pieces", lambda depth: parts.matrix_of(
        lambda e: curves.subdivide_repeatedly(e, depth).reshape(-1, n + 1), n))
    fig.draggable(p, "points", {"points": ("x", "y")}, maps=maps, pinned=(), renderer=handles)
    fig.layout = p
    return fig


@register("S2.4-de-casteljau-1")
def de_casteljau1_figure(t: float = 0.4):
    """S2.4 fig. 6: de Casteljau for degree 1 is linear interpolation."""
    return _de_casteljau_figure(LOW_DEGREE_POINTS[1], t, "S2.4-de-casteljau-1")


@register("S2.4-de-casteljau-2")
def de_casteljau2_figure(t: float = 0.4):
    """S2.4 fig. 8: de Casteljau for degree 2."""
    return _de_casteljau_figure(LOW_DEGREE_POINTS[2], t, "S2.4-de-casteljau-2")


@register("S2.4-de-casteljau-4")
def de_casteljau4_figure(t: float = 0.4):
    """S2.4: de Casteljau for degree 4."""
    return _de_casteljau_figure(LOW_DEGREE_POINTS[4], t, "S2.4-de-casteljau-4")


# -- C3.T3.3: convexity preservation ----------------------------------------------------------

#: A quartic arch; its middle point b_2 = (0.5, h) moves along a vertical line.
CONVEX_QUARTIC = np.array([[0.0, 0.0], [0.05, 0.8], [0.5, 1.2], [0.75, 1.0], [1.1, 0.27]])


def _convexity_verdict(points, inflections) -> str:
    polygon, curve = planar.polygon_is_convex(points), planar.curve_is_convex(points)
    if polygon and curve:
        return "convex polygon ✓, so a convex curve ✓ (Liu's theorem)"
    if curve:
        return "polygon NOT convex ✗, yet the curve is convex ✓: the converse fails"
    where = ", ".join(f"{t:.2f}" for t in inflections)
    count = f"{len(inflections)} inflection{'s' if len(inflections) != 1 else ''}"
    return (f"polygon NOT convex ✗, curve NOT convex ✗: {count} at t = {where}" if inflections.size
            else "polygon NOT convex ✗, curve NOT convex ✗")


@register("C3.T3.3-convexity")
def curve_convexity_figure(h: float = 1.2):
    """C3.T3.3: a convex polygon gives a convex curve, but a convex curve may have a dented polygon."""

    def compute(h):
        points = CONVEX_QUARTIC.copy()
        points[2, 1] = h
        inflections = planar.curvature_sign_changes(points)
        return {"points": parts.xy(points), "b2": parts.xy(points[2:3]), "curve": parts.curve(points),
                "curvature": {"x": T, "y": curves.curvature(points, T)},
                "inflections": parts.xy(curves.evaluate(points, inflections).reshape(-1, 2)),
                "inflection t": {"x": inflections, "y": np.zeros_like(inflections)},
                "verdict": {"text": [f"h = {h:.2f}: " + _convexity_verdict(points, inflections)]}}

    fig = Figure("C3.T3.3-convexity", compute, [Slider("h", "height h of b₂", -0.4, 1.9, 0.05, h)],
                 caption="Convexity preservation. The control point b₂ = (0.5, h) moves up and down. "
                         "For 0.95 ≤ h ≤ 1.5 the polygon, closed by the dashed chord b₄b₀, is convex, and "
                         "so is the curve. For 0.15 ≤ h ≤ 0.9 the polygon is dented at b₂ but the curve "
                         "stays convex: the converse of the theorem fails. Further down, or higher up, "
                         "the signed curvature (second plot) changes sign at inflection points (red dots).",
                 alt="Left: a quartic Bézier curve with its control polygon, closed by a dashed chord, "
                     "and a green middle control point that a slider moves along a dotted vertical line; "
                     "red dots mark inflection points. Right: the signed curvature of the curve "
                     "against t. A line of text says whether the polygon and the curve are convex.")
    p = style.new_plot("convex polygon, convex curve?", x_range=(-0.15, 1.25), y_range=(-0.55, 2.0),
                       x_label="x", y_label="y", tools="reset,save")
    p.line([0.5, 0.5], [-0.4, 1.9], color=style.PALETTE["green"], line_dash="dotted", legend_label="path of b₂")
    ends = CONVEX_QUARTIC[[-1, 0]]
    p.line(ends[:, 0], ends[:, 1], color=style.POLYGON, line_dash="dashed", line_width=1.2,
           legend_label="closing chord")
    p.line("x", "y", source=fig.source("curve"), color=style.CURVE, line_width=style.CURVE_WIDTH, legend_label="P")
    _control_points(p, fig)
    p.scatter("x", "y", source=fig.source("b2"), size=style.POINT_SIZE, color=style.PALETTE["green"])
    p.scatter("x", "y", source=fig.source("inflections"), size=10, color=style.WARNING)
    # the legend's swatch, drawn from a point that is never on screen (the inflections may be none)
    p.scatter([np.nan], [np.nan], size=10, color=style.WARNING, legend_label="inflection")
    style.legend_below(p, ncols=3)
    k = style.new_plot("signed curvature κ(t)", x_range=(-0.02, 1.02), y_range=(-10, 3), x_label="t",
                       y_label="κ", tools="reset,save")
    parts.guide(k)
    k.line("x", "y", source=fig.source("curvature"), color=style.CURVE, line_width=2)
    k.scatter("x", "y", source=fig.source("inflection t"), size=10, color=style.WARNING)
    fig.layout = fig.with_readout("verdict", style.side_by_side(p, k))
    return fig


# -- S2.4: the recursion, a quartic from its two sub-cubics (Štampar fig. 6) ---------------------

def _two_cubics(points, t):
    """Q(t), R(t) (the cubics of b_0..b_3 and b_1..b_4) and P(t) = (1 - t) Q(t) + t R(t)."""
    points = np.asarray(points, dtype=float)
    q, r = curves.evaluate(points[:-1], t), curves.evaluate(points[1:], t)
    return q, r, (1 - t) * q + t * r


@register("S2.4-two-cubics")
def two_cubics_figure(t: float = 0.4):
    """S2.4 (Štampar fig. 6), Theorem 2.11: a point of the quartic from its two sub-cubics."""
    start = LOW_DEGREE_POINTS[4]
    n = len(start) - 1

    def compute(t, points=start):
        q, r, p = _two_cubics(points, t)
        return {"points": parts.xy(points), "curve": parts.curve(points),
                "Q curve": parts.curve(points[:-1]), "R curve": parts.curve(points[1:]),
                "QR": parts.xy(np.vstack([q, r])), "Q": parts.xy(q[None, :]), "R": parts.xy(r[None, :]),
                "P": parts.xy(p[None, :])}

    fig = Figure("S2.4-two-cubics", compute, [Slider("t", "t", 0, 1, 0.02, t)],
                 caption="The recursion for Bézier curves (Štampar's Theorem 2.11) for a quartic: Q is the cubic of b₀, …, b₃ "
                         "(green, dashed) and R the cubic of b₁, …, b₄ (orange, dashed). The point "
                         "P(t) of the quartic (blue) divides the segment (red) from Q(t) to R(t) in the ratio "
                         "t : (1 − t), and that segment is tangent to the quartic at P(t). Move t, drag "
                         "the control points.",
                 alt="A quartic Bézier curve with five draggable control points, and the two cubic "
                     "curves of its first four and its last four control points, dashed. A segment "
                     "joins the points Q(t) and R(t) of the two cubics and touches the quartic at "
                     "its point P(t); a slider moves t.")
    p = parts.xy_plot("P(t) = (1 − t) Q(t) + t R(t)", (-0.25, 1.25), (-0.35, 1.25), height=420, tools="reset,save")
    green, orange = style.PALETTE["green"], style.PALETTE["orange"]
    p.line("x", "y", source=fig.source("Q curve"), color=green, line_width=2, line_dash="dashed",
           legend_label="Q (b₀…b₃)")
    p.line("x", "y", source=fig.source("R curve"), color=orange, line_width=2, line_dash="dashed",
           legend_label="R (b₁…b₄)")
    p.line("x", "y", source=fig.source("curve"), color=style.CURVE, line_width=style.CURVE_WIDTH,
           legend_label="quartic P")
    handles = _control_points(p, fig)
    p.line("x", "y", source=fig.source("QR"), color=style.PALETTE["vermillion"], line_width=2,
           legend_label="Q(t)R(t)")
    p.scatter("x", "y", source=fig.source("Q"), color=green, size=10)
    p.scatter("x", "y", source=fig.source("R"), color=orange, size=10)
    p.scatter("x", "y", source=fig.source("P"), color=style.PALETTE["vermillion"], size=12)
    style.legend_below(p, ncols=3)
    maps = parts.xy_maps("curve", bernstein.basis_matrix(n, T))
    maps += parts.xy_maps("Q curve", parts.matrix_of(lambda e: curves.evaluate(e[:-1], T), n))
    maps += parts.xy_maps("R curve", parts.matrix_of(lambda e: curves.evaluate(e[1:], T), n))
    maps += parts.xy_maps("QR", lambda t: parts.matrix_of(lambda e: np.vstack(_two_cubics(e, t)[:2]), n))
    for k, name in enumerate(("Q", "R", "P")):
        maps += parts.xy_maps(name, lambda t, k=k: parts.matrix_of(lambda e: _two_cubics(e, t)[k][None, :], n))
    fig.draggable(p, "points", {"points": ("x", "y")}, maps=maps, pinned=(), renderer=handles)
    fig.layout = p
    return fig


# -- C3.T3.2 remark 5: intersecting two curves by shrinking hulls ---------------------------

_ARCH = np.array([[0.0, 0.0], [0.25, 0.9], [0.8, 1.0], [1.0, 0.1]])
#: menu label -> the two curves (the first, blue; the second, orange)
INTERSECTION_PAIRS = {
    "two cubics, three crossings": (np.array([[0.0, 0.0], [0.35, 1.6], [0.65, -0.6], [1.0, 1.0]]),
                                    np.array([[0.0, 0.8], [0.4, 0.2], [0.7, 0.7], [1.0, 0.1]])),
    "a parabola and a cubic": (np.array([[0.0, 0.0], [0.5, 1.6], [1.0, 0.0]]),
                               np.array([[0.05, 0.9], [0.3, -0.2], [0.8, 1.2], [1.0, 0.2]])),
    "two arches that do not meet": (_ARCH, _ARCH + [0.0, 0.25]),
}


def _hull_patches(pieces, intervals) -> dict:
    """The closed hulls of the distinct pieces (a piece may survive in several pairs)."""
    xs, ys, seen = [], [], set()
    for piece, interval in zip(pieces, intervals):
        key = tuple(interval)
        if key in seen:
            continue
        seen.add(key)
        hull = curves.convex_hull(piece)
        xs.append(hull[:, 0])
        ys.append(hull[:, 1])
    return {"xs": xs, "ys": ys}


@register("C3.T3.2-intersection")
def intersection_figure(depth: int = 2):
    """C3.T3.2 remark 5, C3.3: the pairs of sub-curve hulls that survive k halvings close in on
    the intersection points."""

    def compute(pair, depth):
        p, q = INTERSECTION_PAIRS[pair]
        level = curves.hull_intersection_pairs(p, q, depth)[depth]
        m = len(level.s)
        if m:
            pieces = "the whole curves" if depth == 0 else f"pieces of parameter length 1/{2**depth}"
            text = f"k = {depth}: {m} pair{'s' if m != 1 else ''} with overlapping hulls ({pieces})"
        else:
            text = f"k = {depth}: no pair of hulls overlaps, so the curves do not meet"
        return {"p curve": parts.curve(p), "q curve": parts.curve(q),
                "p hulls": _hull_patches(level.p, level.s), "q hulls": _hull_patches(level.q, level.t),
                "label": parts.text(text)}

    controls = [Choice("pair", "curves", list(INTERSECTION_PAIRS)), Slider("depth", "halvings k", 0, 7, 1, depth)]
    fig = Figure("C3.T3.2-intersection", compute, controls,
                 caption="Intersecting two curves by shrinking hulls. Both curves are halved k times; a "
                         "pair of pieces, one of each curve, is kept only while the convex hulls of "
                         "their control points (shaded, blue for the first curve, orange for the "
                         "second) overlap, and every kept pair is halved again. Pieces whose hulls are "
                         "disjoint cannot meet (the convex hull property), so each intersection point "
                         "stays inside a kept pair of hulls, and the hulls close in on it; for curves "
                         "that do not meet, no pair is left after a few steps.",
                 alt="Two Bézier curves in blue and orange with the shaded convex hulls of the "
                     "pieces that survive k halvings; the hulls shrink around the points where the "
                     "curves cross. A menu chooses the pair of curves and a slider sets k from 0 to 7.")
    p = parts.xy_plot("hulls of the surviving pieces", (-0.1, 1.1), (-0.3, 1.3), height=440)
    p.patches("xs", "ys", source=fig.source("p hulls"), fill_color=style.PALETTE["sky"], fill_alpha=0.35,
              line_color=style.PALETTE["blue"], line_width=1, legend_label="first curve's hulls")
    p.patches("xs", "ys", source=fig.source("q hulls"), fill_color=style.PALETTE["orange"], fill_alpha=0.3,
              line_color=style.PALETTE["orange"], line_width=1, legend_label="second curve's hulls")
    p.line("x", "y", source=fig.source("p curve"), color=style.CURVE, line_width=2.5, legend_label="first curve")
    p.line("x", "y", source=fig.source("q curve"), color=style.PALETTE["orange"], line_width=2.5,
           legend_label="second curve")
    style.legend_below(p, ncols=2)
    fig.layout = fig.with_readout("label", p)
    return fig


# -- C3.5: a Bézier spline drawing a heart (Chang fig. 3.8) ---------------------------------

#: The reader's points of the heart, counter-clockwise from the tip: the tip, the two points
#: of the lower right piece, the right join J_R, a point of the upper right piece, the dip,
#: a point of the upper left piece, the left join J_L and the two points of the lower left piece.
HEART_POINTS = np.array([[0.0, -1.0], [0.35, -0.6], [1.0, -0.15], [1.0, 0.35], [0.25, 1.15], [0.0, 0.6],
                         [-0.25, 1.15], [-1.0, 0.35], [-1.0, -0.15], [-0.35, -0.6]])
HEART_ALPHA = 1.5  # q1 − J = α (J − p2) at both side joins


def heart_pieces(points, alpha: float = HEART_ALPHA) -> list:
    """The four cubic pieces of the heart from the reader's ten points: at the side joins the
    point after the join comes from cagd's GC1 condition (splines.gc1_join), so they stay GC1."""
    b = np.asarray(points, dtype=float)
    lower_right = b[[0, 1, 2, 3]]
    lower_left = b[[7, 8, 9, 0]]
    after_right = splines.gc1_join(lower_right, alpha)[1]
    after_left = splines.gc1_join(curves.reverse(lower_left), alpha)[1]  # the left join, seen from below
    upper_right = np.vstack([b[3], after_right, b[4], b[5]])
    upper_left = np.vstack([b[5], b[6], after_left, b[7]])
    return [lower_right, upper_right, upper_left, lower_left]


@register("C3.5-spline")
def spline_heart_figure():
    """C3.5 (Chang fig. 3.8): a heart drawn as a spline of four cubics, GC1 at the side joins."""
    n = len(HEART_POINTS) - 1
    basis = bernstein.basis_matrix(3, T)

    def compute(points=HEART_POINTS):
        pieces = heart_pieces(points)
        out = {"points": parts.xy(points),
               "computed": parts.xy(np.vstack([pieces[1][1], pieces[2][2]])),
               "outline": parts.xy(np.vstack([curves.evaluate(piece, T) for piece in pieces]))}
        out.update({f"polygon {k}": parts.xy(piece) for k, piece in enumerate(pieces)})
        return out

    fig = Figure("C3.5-spline", compute,
                 caption="A Bézier spline: a heart made of four cubic pieces (blue), each with its "
                         "control polygon (dashed). At the two side joins the pieces meet GC1: the "
                         "point after the join (filled, orange) is not yours to drag but is computed "
                         "from the GC1 condition q₁ − J = α(J − p₂), α = 3/2, so when you drag a join "
                         "or its neighbour below it, the outline stays smooth there. The tip and the dip "
                         "are joins too, GC0 only: corners, on purpose. Drag the hollow points.",
                 alt="A heart-shaped closed curve made of four cubic Bézier pieces with their dashed "
                     "control polygons; ten hollow control points can be dragged, and two filled "
                     "points next to the side joins move with them so that the joins stay smooth.")
    p = parts.xy_plot("a heart of four cubics", (-1.6, 1.6), (-1.3, 1.5), equal_aspect=True, tools="reset,save")
    colors = [style.PALETTE[c] for c in ("green", "purple", "green", "purple")]
    for k in range(4):
        legend = {"legend_label": "control polygons"} if k == 0 else {}
        p.line("x", "y", source=fig.source(f"polygon {k}"), color=colors[k], line_width=1.2, line_dash="dashed",
               **legend)
    p.line("x", "y", source=fig.source("outline"), color=style.CURVE, line_width=style.CURVE_WIDTH,
           legend_label="the spline")
    handles = p.scatter("x", "y", source=fig.source("points"), color=style.POLYGON, fill_color="white",
                        line_width=2, size=style.POINT_SIZE, legend_label="drag these")
    p.scatter("x", "y", source=fig.source("computed"), color=style.PALETTE["orange"], size=10,
              legend_label="computed (GC1)")
    style.legend_below(p, ncols=2)

    def piece_matrix(k):
        return parts.matrix_of(lambda e: heart_pieces(e)[k], n)

    maps = parts.xy_maps("computed", parts.matrix_of(lambda e: np.vstack([heart_pieces(e)[1][1],
                                                                          heart_pieces(e)[2][2]]), n))
    maps += parts.xy_maps("outline", np.vstack([basis @ piece_matrix(k) for k in range(4)]))
    for k in range(4):
        maps += parts.xy_maps(f"polygon {k}", piece_matrix(k))
    fig.draggable(p, "points", {"points": ("x", "y")}, maps=maps, pinned=(), renderer=handles)
    fig.layout = p
    return fig


# -- C3.3: convex and non-convex sets (Chang fig. 3.2) --------------------------------------

_ANGLES = np.linspace(0.0, 2 * np.pi, 97)
CONVEX_SET_CENTRE, CONVEX_SET_RADII = np.array([-1.1, 0.0]), np.array([0.8, 0.65])
#: the crescent: the disc of radius R about its centre minus the disc of radius r shifted by s
CRESCENT_CENTRE, CRESCENT_R, CRESCENT_r, CRESCENT_SHIFT = np.array([1.0, 0.0]), 0.8, 0.65, 0.45
#: two points in each set: the ellipse's, then the crescent's (its two horns)
SET_POINTS = np.array([[-1.6, -0.25], [-0.6, 0.35], [1.15, 0.7], [1.15, -0.7]])


def ellipse_boundary() -> np.ndarray:
    """The boundary of the convex set: an ellipse, as a closed polygon (97 vertices)."""
    return CONVEX_SET_CENTRE + CONVEX_SET_RADII * np.column_stack([np.cos(_ANGLES), np.sin(_ANGLES)])


def crescent_boundary(samples: int = 97) -> np.ndarray:
    """The boundary of the crescent: the big circle's arc outside the small disc, then the small
    circle's arc inside the big disc, backwards (a closed polygon)."""
    big, small, s = CRESCENT_R, CRESCENT_r, CRESCENT_SHIFT
    # the circles |z| = R and |z - (s, 0)| = r meet where x = (R² − r² + s²) / (2s)
    x = (big**2 - small**2 + s**2) / (2 * s)
    a, b = np.arccos(x / big), np.arccos((x - s) / small)
    outer = np.linspace(a, 2 * np.pi - a, samples)
    inner = np.linspace(2 * np.pi - b, b, samples)
    pts = np.vstack([big * np.column_stack([np.cos(outer), np.sin(outer)]),
                     [s, 0.0] + small * np.column_stack([np.cos(inner), np.sin(inner)])])
    return CRESCENT_CENTRE + pts


@register("C3.3-convex-sets")
def convex_sets_figure():
    """C3.3 (Chang fig. 3.2): a segment between two points of a convex set stays in it; in a
    crescent it can leave."""
    n = len(SET_POINTS) - 1

    def compute(points=SET_POINTS):
        points = np.asarray(points, dtype=float)
        return {"points": parts.xy(points), "segment 0": parts.xy(points[:2]), "segment 1": parts.xy(points[2:])}

    fig = Figure("C3.3-convex-sets", compute,
                 caption="Convex or not. A set is convex when the segment between any two of its "
                         "points lies in it. Drag the two points in the ellipse (left): wherever they "
                         "are, their segment stays inside. In the crescent (right) it need not: parts of "
                         "the segment outside the set are drawn with a wide red band, as for the two "
                         "horns of the crescent at the start.",
                 alt="Left: a shaded ellipse with two draggable points joined by a segment; right: a "
                     "shaded crescent with two draggable points whose segment crosses the hollow of "
                     "the crescent, where it is underlined in red.")
    p = parts.xy_plot("a convex set and a non-convex one", (-2.1, 2.1), (-1.1, 1.1), equal_aspect=True,
                      tools="reset,save")
    # the segments first in wide red, the sets over them (opaque): only the parts outside stay red
    for k in range(2):
        p.line("x", "y", source=fig.source(f"segment {k}"), color=style.WARNING, line_width=9, line_alpha=0.8,
               **({"legend_label": "outside the set"} if k == 0 else {}))
    for boundary, label in ((ellipse_boundary(), "convex"), (crescent_boundary(), "not convex")):
        p.patch(boundary[:, 0], boundary[:, 1], fill_color=style.HULL_FILL, fill_alpha=1,
                line_color=style.PALETTE["blue"], line_width=2)
    for k in range(2):
        p.line("x", "y", source=fig.source(f"segment {k}"), color=style.POLYGON, line_width=2,
               **({"legend_label": "segment"} if k == 0 else {}))
    handles = p.scatter("x", "y", source=fig.source("points"), color=style.POLYGON, fill_color="white",
                        line_width=2, size=style.POINT_SIZE)
    style.legend_below(p, ncols=2)
    maps = parts.xy_maps("segment 0", np.eye(n + 1)[:2]) + parts.xy_maps("segment 1", np.eye(n + 1)[2:])
    fig.draggable(p, "points", {"points": ("x", "y")}, maps=maps, pinned=(), renderer=handles)
    fig.layout = p
    return fig


# -- C3.5: a GC2 join of two space curves, in the 3-D view (Chang figs. 3.5-3.7) -------------

SPACE_FIRST = np.array([[0.0, 0.0, 0.0], [0.6, -0.9, 0.05], [1.4, -1.0, 0.2], [2.0, -0.6, 0.35]])
SPACE_LAST = np.array([2.9, 0.9, 1.3])  # q3, free: it lifts the second curve out of the plane
SPACE_TILT = 0.5  # the GC1 join moves q2 this far along the binormal: off the osculating plane


def _frame(points, end: bool):
    """Unit tangent, principal normal and binormal of a curve at t = 1 (end) or t = 0."""
    t = 1.0 if end else 0.0
    d1 = curves.evaluate(curves.derivative(points, 1), t)
    d2 = curves.evaluate(curves.derivative(points, 2), t)
    tangent = d1 / np.linalg.norm(d1)
    binormal = np.cross(d1, d2) / np.linalg.norm(np.cross(d1, d2))
    return tangent, np.cross(binormal, tangent), binormal


def space_join(join: str, eta: float, alpha: float = 1.0) -> np.ndarray:
    """The second cubic: q0, q1, q2 from cagd's GC2 condition (24), tilted off the osculating
    plane for the GC1 join, and the free q3."""
    head = splines.gc2_join(SPACE_FIRST, alpha, eta)
    if join != "GC2":
        head[2] = head[2] + SPACE_TILT * _frame(SPACE_FIRST, True)[2]
    return np.vstack([head, SPACE_LAST])


def _plane_piece(centre, tangent, normal, ahead: bool) -> np.ndarray:
    """A rectangle of the osculating plane at the join, behind it (first curve) or ahead."""
    a = (0.0, 0.6) if ahead else (-0.6, 0.0)
    return np.array([centre + s * tangent + r * normal for s, r in ((a[0], -0.4), (a[1], -0.4), (a[1], 0.4), (a[0], 0.4))])


@register("C3.5-space-join")
def space_join_figure(eta: float = 2.0):
    """C3.5 (Chang figs. 3.5-3.7): at a GC2 join of space curves the osculating planes and
    binormals agree; at a GC1 join they need not."""
    from .. import view3d

    s = np.linspace(0.0, 1.0, 61)
    p_frame = _frame(SPACE_FIRST, True)
    join_point = SPACE_FIRST[-1]
    p_plane = _plane_piece(join_point, p_frame[0], p_frame[1], ahead=False)

    def compute(join, eta):
        q = space_join(join, eta)
        q_frame = _frame(q, False)
        q_plane = _plane_piece(join_point, q_frame[0], q_frame[1], ahead=True)
        normals = np.vstack([np.tile(p_frame[2], (4, 1)), np.tile(q_frame[2], (4, 1))])
        planes = np.vstack([p_plane, q_plane])
        report = splines.join_continuity(SPACE_FIRST, q)
        angle = np.degrees(np.arccos(np.clip(p_frame[2] @ q_frame[2], -1.0, 1.0)))
        text = (f"{join}: curvature {report.curvature_p:.3f} | {report.curvature_q:.3f}; "
                f"angle between the binormals {angle:.1f}°")
        line = lambda pts: {"x": pts[:, 0], "y": pts[:, 1], "z": pts[:, 2]}  # noqa: E731
        return {"planes": {"x": planes[:, 0], "y": planes[:, 1], "z": planes[:, 2],
                           "nx": normals[:, 0], "ny": normals[:, 1], "nz": normals[:, 2]},
                "p curve": line(curves.evaluate(SPACE_FIRST, s)), "q curve": line(curves.evaluate(q, s)),
                "p polygon": line(SPACE_FIRST), "q polygon": line(q),
                "p binormal": line(np.vstack([join_point, join_point + 0.6 * p_frame[2]])),
                "q binormal": line(np.vstack([join_point, join_point + 0.6 * q_frame[2]])),
                "label": parts.text(text)}

    controls = [Choice("join", "join", ["GC2", "GC1"], "GC2"), Slider("eta", "η", 0, 3, 1, eta)]
    fig = Figure("C3.5-space-join", compute, controls,
                 caption="Two cubics in space joined at a point: the first (blue) and the second "
                         "(orange), with their control polygons (thin). At the join each curve has "
                         "its osculating plane (a rectangle, light blue behind the join for the first curve, "
                         "yellow ahead of it for the second) and its binormal (the short segments, blue and "
                         "orange). With the GC2 join of (22) the two rectangles lie in one plane and "
                         "the binormals coincide, whatever η; the GC1 join lifts c₂ off that plane, the "
                         "planes fold and the binormals part. Turn the view with its sliders or by "
                         "dragging it.",
                 alt="A 3-D view of two cubic space curves meeting at a point, with their control "
                     "polygons, two small shaded rectangles of their osculating planes at the join and "
                     "their binormal segments. A menu chooses a GC2 or GC1 join, a slider sets η, "
                     "and two sliders turn the camera.")
    frames = [compute(**v) for v in ({"join": j, "eta": e} for j in ("GC2", "GC1") for e in range(0, 4))]
    everything = np.vstack([np.column_stack([f[n]["x"], f[n]["y"], f[n]["z"]]) for f in frames
                            for n in ("planes", "p curve", "q curve", "p polygon", "q polygon", "p binormal", "q binormal")])
    bounds = tuple((float(lo), float(hi)) for lo, hi in zip(everything.min(axis=0), everything.max(axis=0)))
    blue, orange = style.PALETTE["blue"], style.PALETTE["orange"]
    view = view3d.surface_view(fig, surface="planes", triangles=np.array([[0, 1, 2], [0, 2, 3], [4, 5, 6], [4, 6, 7]]),
                               curves={"p curve": blue, "q curve": orange, "p polygon": style.FADED_DARK,
                                       "q polygon": style.FADED_DARK, "p binormal": blue, "q binormal": orange},
                               fronts=[style.PALETTE["sky"]] * 2 + [style.PALETTE["yellow"]] * 2,
                               bounds=bounds, azimuth=-60, elevation=35, title="a join of two space curves")
    fig.layout = fig.with_readout("label", view.layout)
    fig.view = view
    return fig
