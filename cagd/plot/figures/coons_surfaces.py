"""Figures of Chapter 9, Coons surfaces (Chang Ch. 9), with tensor-product Bézier patches beside them.

Every point, normal and matrix comes from :mod:`cagd.coons` and :mod:`cagd.tensor`.

* C9.2: Coons' two-letter notation on a bicubic patch (fig. 9.1): a menu picks a name (a
  boundary curve, a boundary slope, the corners, the twist vectors), drawn on the patch and on
  the unit square beside it; frames;
* C9.3: the ruled surface (4) and the bilinearly blended patch (7) over four cubic boundary
  curves whose control heights the reader drags; a menu picks the surface. The patches are
  linear in the heights, and so is the normal (-z_u, -z_v, 1) of a height field: the page
  multiplies matrices that cagd computed (column k: the patch of the unit heights e_k);
* C9.4/C9.5: the cubic (18) and the quintic (20) blended patches of the same boundary curves,
  with sliders adding a bump to the boundary slopes and to the boundary "curvatures" (the data
  enter linearly: the sliders set entries of a hidden column, the page multiplies);
* C9.6: the bicubic patch (22) with four twist-vector sliders (fig. 9.2), beside the midlines of
  the patch without twists (linear, as above);
* C9.7: two bicubic patches joined along a common boundary, the cross-boundary column scaled by
  a λ slider, or broken; the tangent planes and normals along the seam (frames);
* C9.8: a bicubic patch beside its Bézier net, whose heights the reader drags.
"""

from __future__ import annotations

from fractions import Fraction

import numpy as np
from bokeh.models import Label

from ... import bernstein, coons, tensor
from .. import style, view3d
from ..figure import Choice, ColumnSlider, Figure, LinearMap, Slider, register

F = Fraction
SAMPLES = 11  # per side: 2 * 10 * 10 = 200 triangles
U = np.linspace(0.0, 1.0, SAMPLES)
TRIANGLES = view3d.grid_triangles(SAMPLES, SAMPLES)
EDGE = np.linspace(0.0, 1.0, 13)  # samples of a boundary curve
CAMERA = dict(azimuth=-55, elevation=28)
SIDE_COLOURS = {"u0": style.PALETTE["blue"], "u1": style.PALETTE["green"], "0v": style.PALETTE["orange"],
                "1v": style.PALETTE["purple"]}
MARK = style.PALETTE["vermillion"]
NOTATION_MARK = style.POLYGON  # black: the sides are coloured
DOMAIN_WIDTH = 250


def _minus(text: str) -> str:
    return text.replace("-", "−")


def surface_columns(points: np.ndarray, normals: np.ndarray) -> dict:
    """Grid points and normals (p, q, 3) as the view's surface source (vertex i * q + j)."""
    p = np.asarray(points, dtype=float).reshape(-1, 3)
    n = np.asarray(normals, dtype=float).reshape(-1, 3)
    return {"x": p[:, 0], "y": p[:, 1], "z": p[:, 2], "nx": n[:, 0], "ny": n[:, 1], "nz": n[:, 2]}


def polyline(points) -> dict:
    p = np.asarray(points, dtype=float).reshape(-1, 3)
    return {"x": p[:, 0], "y": p[:, 1], "z": p[:, 2]}


def domain_plot(title: str):
    """The unit square of the parameters (u to the right, v up), to go beside a 3-D view."""
    p = style.new_plot(title, x_range=(-0.3, 1.3), y_range=(-0.3, 1.3), tools="", height=1)
    p.sizing_mode = "fixed"
    p.width = DOMAIN_WIDTH
    p.height = DOMAIN_WIDTH + 30
    p.min_border = 0
    p.axis.visible = False
    p.grid.visible = False
    p.toolbar_location = None
    sides = {"u0": ([0, 1], [0, 0]), "u1": ([0, 1], [1, 1]), "0v": ([0, 0], [0, 1]), "1v": ([1, 1], [0, 1])}
    for name, (xs, ys) in sides.items():
        p.line(xs, ys, line_color=SIDE_COLOURS[name], line_width=3)
    where = {"u0": (0.5, 0, -4, -18, "center"), "u1": (0.5, 1, 0, 6, "center"), "0v": (0, 0.5, -6, -6, "right"),
             "1v": (1, 0.5, 6, -6, "left"), "00": (0, 0, -6, -18, "right"), "10": (1, 0, 6, -18, "left"),
             "01": (0, 1, -6, 4, "right"), "11": (1, 1, 6, 4, "left")}
    for text, (x, y, dx, dy, align) in where.items():
        p.add_layout(Label(x=x, y=y, text=text, x_offset=dx, y_offset=dy, text_align=align, text_font_size="13px",
                           text_font_style="bold" if len(text) == 2 and text[0] != "u" and text[1] != "v" else
                           "normal", text_color=SIDE_COLOURS.get(text, style.POLYGON)))
    return p


# -- C9.2: Coons' notation (fig. 9.1) ----------------------------------------------------------------

#: the corner-information matrix of the notation figure: a bicubic patch in R^3 (not a height field)
NOTATION_MATRIX = np.array([
    [[0, 0, 0], [0, 1, 0.3], [0, 1.1, 0.4], [0, 1.1, -0.4]],
    [[1, 0, 0.3], [1.1, 1.1, 0.6], [0.1, 1.2, 0.2], [-0.2, 1, -0.6]],
    [[1.2, -0.2, 0.6], [1, 0.2, 0.2], [0.4, 0, 1.2], [0, 0.4, -1.2]],
    [[0.8, 0.2, -0.8], [1.2, -0.1, -0.3], [0, -0.4, -1.2], [-0.4, 0, 1.2]],
])  # the twists (lower right block) are large enough to be seen as spikes
NOTATION_ITEMS = {
    "u0 (v = 0)": "u0 = r(u, 0): the boundary curve on the side v = 0 of the square, a function of u",
    "u1 (v = 1)": "u1 = r(u, 1): the boundary curve on the side v = 1",
    "0v (u = 0)": "0v = r(0, v): the boundary curve on the side u = 0, a function of v",
    "1v (u = 1)": "1v = r(1, v): the boundary curve on the side u = 1",
    "corners 00, 01, 10, 11": "00, 01, 10, 11 = r(0, 0), r(0, 1), r(1, 0), r(1, 1): the corner points (circles)",
    "slopes u0_v, u1_v": "u0_v, u1_v = ∂r/∂v on v = 0 and v = 1: the boundary slopes across u0 and u1 (spikes)",
    "slopes 0v_u, 1v_u": "0v_u, 1v_u = ∂r/∂u on u = 0 and u = 1: the boundary slopes across 0v and 1v (spikes)",
    "tangents 00_u, 00_v at 00": "00_u, 00_v: the tangents of the boundary curves u0 and 0v at the corner 00 (spikes)",
    "twists 00_uv ... 11_uv": "00_uv, 01_uv, 10_uv, 11_uv = ∂²r/∂u∂v at the corners: the twist vectors (spikes)",
}
ARROW_SCALE = 0.25
#: the corners marked on the unit square: a small L at each, along its two sides
CORNER_MARKS = [([0.15, 0, 0], [0, 0, 0.15]), ([0.85, 1, 1], [0, 0, 0.15]), ([0.15, 0, 0], [1, 1, 0.85]),
                ([0.85, 1, 1], [1, 1, 0.85])]


def _comb(base: np.ndarray, vectors: np.ndarray, scale: float = ARROW_SCALE) -> np.ndarray:
    """One polyline along the points ``base`` with a spike from each to ``base + scale * vector``."""
    out = []
    for p, d in zip(base, vectors):
        out += [p, p + scale * d, p]
    return np.array(out)


def notation_marks(item: str) -> dict:
    """What the notation figure marks for one item: a polyline on the patch, points, a piece
    of the unit square (all from cagd's bicubic patch and its derivatives)."""
    M = NOTATION_MATRIX
    ends = np.array([0.0, 1.0])
    curve = {s: coons.bicubic(M, *uv)[..., :].reshape(-1, 3) for s, uv in
             {"u0": (EDGE, [0.0]), "u1": (EDGE, [1.0]), "0v": ([0.0], EDGE), "1v": ([1.0], EDGE)}.items()}
    corners = coons.bicubic(M, ends, ends).reshape(-1, 3)  # 00, 01, 10, 11
    spikes = EDGE[::2]
    square = {"u0": ([0, 1], [0, 0]), "u1": ([0, 1], [1, 1]), "0v": ([0, 0], [0, 1]), "1v": ([1, 1], [0, 1])}
    key = item.split()[0]
    if key in curve:
        line, dom = curve[key], [square[key]]
    elif key == "corners":
        line, dom = corners[[0, 2, 3, 1, 0]], CORNER_MARKS
    elif item.startswith("slopes u0"):
        a = _comb(coons.bicubic(M, spikes, [0.0])[:, 0], coons.bicubic(M, spikes, [0.0], dv=1)[:, 0])
        b = _comb(coons.bicubic(M, spikes, [1.0])[:, 0], coons.bicubic(M, spikes, [1.0], dv=1)[:, 0])
        line, dom = np.vstack([a, b[::-1]]), [square["u0"], square["u1"]]
    elif item.startswith("slopes 0v"):
        a = _comb(coons.bicubic(M, [0.0], spikes)[0], coons.bicubic(M, [0.0], spikes, du=1)[0])
        b = _comb(coons.bicubic(M, [1.0], spikes)[0], coons.bicubic(M, [1.0], spikes, du=1)[0])
        line, dom = np.vstack([a, b[::-1]]), [square["0v"], square["1v"]]
    elif key == "tangents":
        p = corners[0]
        line = np.array([p + ARROW_SCALE * coons.bicubic(M, [0.0], [0.0], du=1)[0, 0], p,
                         p + ARROW_SCALE * coons.bicubic(M, [0.0], [0.0], dv=1)[0, 0]])
        dom = [([0.25, 0, 0], [0, 0, 0.25])]
    else:  # the twists, one spike per corner, joined along the boundary (00 -> 10 -> 11 -> 01)
        twist = coons.bicubic(M, ends, ends, du=1, dv=1).reshape(-1, 3)
        parts = []
        for k, side in ((0, curve["u0"]), (2, curve["1v"]), (3, curve["u1"][::-1]), (1, curve["0v"][::-1])):
            parts += [[corners[k], corners[k] + ARROW_SCALE * twist[k], corners[k]], side]
        line, dom = np.vstack(parts), CORNER_MARKS
    return {"mark": polyline(line), "points": polyline(corners),
            "domain mark": {"xs": [np.asarray(x, float) for x, _ in dom], "ys": [np.asarray(y, float) for _, y in dom]},
            "readout": {"text": [NOTATION_ITEMS[item]]}}


@register("C9.2-notation")
def notation_figure(item: str = "slopes 0v_u, 1v_u"):
    """C9.1, C9.2, Chang fig. 9.1: the unit square mapped onto a patch; Coons' names on both."""
    M = NOTATION_MATRIX
    pts, nrm = coons.bicubic(M, U, U), coons.bicubic_normal(M, U, U)
    curves = {s: polyline(coons.bicubic(M, *uv).reshape(-1, 3)) for s, uv in
              {"u0": (EDGE, [0.0]), "u1": (EDGE, [1.0]), "0v": ([0.0], EDGE), "1v": ([1.0], EDGE)}.items()}
    surface = surface_columns(pts, nrm)

    def compute(item):
        return {"surface": surface, **curves, **notation_marks(item)}

    fig = Figure("C9.2-notation", compute, [Choice("item", "Coons' name", list(NOTATION_ITEMS), item)],
                 caption="Coons' two-letter notation (Chang's fig. 9.1). The unit square of the parameters (right) "
                         "is mapped onto the patch r(u, v) (left); each side of the square and its image have one "
                         "colour: u0 blue, u1 green, 0v orange, 1v purple. Choose a name from the menu: it is "
                         "drawn in black on the patch and on the square, and the line above says what it "
                         "means. Slopes and twists are vectors, drawn as spikes of a quarter of their length. "
                         "Drag in the view, or use the sliders, to turn it.",
                 alt="A curved surface patch, shaded, with its four boundary curves in blue, green, orange and "
                     "purple; beside it a square with its sides in the same colours and labelled u0, u1, 0v, 1v "
                     "and corners 00, 01, 10, 11; a menu selects one of the names, which is then drawn in "
                     "black on both, for slopes and twists as spikes out of the surface; a line of text "
                     "explains the name.")
    view = view3d.surface_view(fig, surface="surface", triangles=TRIANGLES, net="points", net_lines=[],
                               curves={**SIDE_COLOURS, "mark": NOTATION_MARK},
                               bounds=((-0.1, 1.3), (-0.1, 1.3), (-0.4, 0.9)),
                               **CAMERA, title="a patch uv and its boundary")
    flat = domain_plot("the unit square of (u, v)")
    flat.multi_line("xs", "ys", source=fig.source("domain mark"), line_color=NOTATION_MARK, line_width=6,
                    line_alpha=0.8)
    flat.scatter([0, 0, 1, 1], [0, 1, 0, 1], size=8, fill_color="white", line_color=style.POLYGON)
    fig.layout = fig.with_readout("readout", view.beside(flat))
    fig.view = view
    return fig


# -- C9.3: the ruled surface and the bilinear Coons patch ------------------------------------------------

#: the 12 control points of the four cubic boundaries, around the square: (x, y) and their heights
RING_XY = np.array([[0, 0], [1 / 3, 0], [2 / 3, 0], [1, 0], [1, 1 / 3], [1, 2 / 3], [1, 1], [2 / 3, 1], [1 / 3, 1],
                    [0, 1], [0, 2 / 3], [0, 1 / 3]])
RING_HEIGHTS = np.array([0.0, 0.7, -0.3, 0.2, 0.6, -0.4, 0.5, 0.9, 0.1, -0.2, 0.4, 0.8])
#: ring index of the control points of each side, in the direction of its parameter
SIDE_INDEX = {"u0": [0, 1, 2, 3], "u1": [9, 8, 7, 6], "0v": [0, 11, 10, 9], "1v": [3, 4, 5, 6]}
SURFACES = ["bilinear Coons patch (7)", "ruled surface (4) between u0 and u1"]


def ring_data(heights, order: int = 0, slopes=None, curvatures=None) -> coons.CoonsData:
    """Coons data of a height field over the square: the four cubic boundaries of the ring's
    heights (x = u, y = v along them), and cross derivatives ``slopes[side]``, ``curvatures[side]``
    given as Bézier curves of heights (the x, y parts of a slope across u0 are (0, 1), ...)."""
    h = np.asarray(heights, dtype=float)
    sides = {}
    for side, idx in SIDE_INDEX.items():
        members = [np.column_stack([RING_XY[idx], h[idx]])]
        across = np.array([0.0, 1.0]) if side[0] == "u" else np.array([1.0, 0.0])
        for k, extra in ((1, slopes), (2, curvatures)):
            if order >= k:
                z = np.asarray(extra[side], dtype=float)
                xy = np.tile(across if k == 1 else np.zeros(2), (len(z), 1))
                members.append(np.column_stack([xy, z]))
        sides[side] = members
    return coons.CoonsData(sides["u0"], sides["u1"], sides["0v"], sides["1v"])


def ring_boundary(data: coons.CoonsData) -> np.ndarray:
    """The closed boundary u0, 1v, u1 reversed, 0v reversed, sampled (from cagd)."""
    return np.vstack([data.curve("u0", EDGE), data.curve("1v", EDGE)[1:], data.curve("u1", EDGE)[::-1][1:],
                      data.curve("0v", EDGE)[::-1][1:]])


def ruled_patch(data: coons.CoonsData, du: int = 0, dv: int = 0) -> np.ndarray:
    """The ruled surface (4) between u0 and u1 on the grid, or its first partial derivative in
    u (the ruled surface of the derivatives) or in v (u1(u) - u0(u), the same on every v)."""
    if dv:
        ends = coons.ruled(data["u0"], data["u1"], U, [0.0, 1.0])
        return np.repeat((ends[:, 1] - ends[:, 0])[:, None, :], len(U), axis=1)
    if du:
        return coons.ruled(bernstein.derivative(data["u0"]), bernstein.derivative(data["u1"]), U, U)
    return coons.ruled(data["u0"], data["u1"], U, U)


def ring_surface(data: coons.CoonsData, which: str) -> dict:
    if which == SURFACES[0]:
        pts = coons.bilinear(data, U, U)
        ru, rv = coons.blended(data, U, U, 0, du=1), coons.blended(data, U, U, 0, dv=1)
    else:
        pts, ru, rv = ruled_patch(data), ruled_patch(data, du=1), ruled_patch(data, dv=1)
    return surface_columns(pts, coons.normal(ru, rv))


def _unit_columns(build, size: int) -> list[np.ndarray]:
    """Matrices of a map linear in ``size`` numbers: column k is ``build(e_k)`` (arrays)."""
    cols = [build(np.eye(size)[k]) for k in range(size)]
    return [np.column_stack([c[m] for c in cols]) for m in range(len(cols[0]))]


@register("C9.3-ruled-and-bilinear")
def ruled_bilinear_figure(surface: str = SURFACES[0]):
    """C9.3: the ruled surface (4) and the bilinearly blended Coons patch (7); drag the heights of
    the boundary curves' control points."""
    def columns(h, which):
        s = ring_surface(ring_data(h), which)
        return s["z"], s["nx"], s["ny"]

    maps_by = {w: _unit_columns(lambda e, w=w: columns(e, w), 12) for w in SURFACES}
    BOUND = _unit_columns(lambda e: (ring_boundary(ring_data(e))[:, 2],), 12)[0]

    def compute(heights=RING_HEIGHTS, surface=SURFACES[0]):
        h = np.asarray(heights, dtype=float)
        data = ring_data(h)
        return {"surface": ring_surface(data, surface), "ring": polyline(np.column_stack([RING_XY, h])),
                "boundary": polyline(ring_boundary(data))}

    fig = Figure("C9.3-ruled-and-bilinear", compute, [Choice("surface", "surface", SURFACES, surface)],
                 caption="Four cubic boundary curves (blue) whose control points (black; their control polygons "
                         "join them around the square) the reader drags up and down. The bilinearly blended "
                         "Coons patch (7) takes all four curves; the ruled surface (4) takes only u0 and u1 "
                         "(the sides v = 0 and v = 1) and joins them by straight segments, so over the other two "
                         "sides it leaves the curves 0v and 1v. Choose the surface from the menu; drag a point; "
                         "drag elsewhere in the view, or use the sliders, to turn it.",
                 alt="A shaded surface over a square whose four edges are blue cubic curves; twelve black control "
                     "points around the square, joined by a black polygon, can be dragged vertically; a menu "
                     "switches between the bilinear Coons patch, which meets all four curves, and the ruled "
                     "surface, which meets only two opposite ones.")
    view = view3d.surface_view(fig, surface="surface", triangles=TRIANGLES, net="ring",
                               net_lines=[np.r_[np.arange(12), 0]], curves={"boundary": style.CURVE},
                               bounds=((0, 1), (0, 1), (-0.8, 1.2)), **CAMERA, title="four boundaries, two surfaces")

    def matrix(k):
        return lambda surface: maps_by[surface][k]

    view.drag_heights({"heights": "z"}, maps=[
        LinearMap("surface", "z", matrix(0), input="z"), LinearMap("surface", "nx", matrix(1), input="z"),
        LinearMap("surface", "ny", matrix(2), input="z"), LinearMap("boundary", "z", BOUND, input="z")])
    fig.layout = view.layout
    fig.view = view
    return fig


# -- C9.4, C9.5: cubic and quintic blending with slopes and curvatures -------------------------------------

#: a bump of heights with value, slope and second derivative 0 at both ends, 1 at t = 1/2: 64 t^3 (1 - t)^3
BUMP = np.array([0, 0, 0, F(16, 5), 0, 0, 0], dtype=object).astype(float)
#: the boundary slopes of the blending figure: s times the bump, pointing into the square
SLOPE_SIGNS = {"u0": 1.0, "u1": -1.0, "0v": 1.0, "1v": -1.0}
BLENDINGS = ["cubic blending (18): curves and slopes", "quintic blending (20): curves, slopes, curvatures"]


def _cross_curves(data: coons.CoonsData, side: str, order: int) -> np.ndarray:
    """The cross derivative of this order of the bilinear Coons patch of ``data`` along a side,
    as a cubic Bézier curve (the patch is bicubic: interpolation at four nodes)."""
    nodes = np.arange(4) / 3
    e = [float(side[1]) if side[0] == "u" else float(side[0])]
    if side[0] == "u":
        values = coons.blended(data, nodes, e, 0, dv=order)[:, 0]
    else:
        values = coons.blended(data, e, nodes, 0, du=order)[0]
    return np.linalg.solve(bernstein.basis_matrix(3, nodes), values)


#: the slopes and curvatures that the ring's boundaries fit together with at the corners: those of
#: their bilinear Coons patch (one smooth surface gives compatible corner data)
_BASE = ring_data(RING_HEIGHTS)
BASE_SLOPES = {side: _cross_curves(_BASE, side, 1)[:, 2] for side in SIDE_INDEX}
BASE_CURVATURES = {side: _cross_curves(_BASE, side, 2)[:, 2] for side in SIDE_INDEX}


def blending_data(s: float, c: float) -> coons.CoonsData:
    """The ring's boundary curves (RING_HEIGHTS), with the slopes and curvatures of their
    bilinear patch plus ``s`` x bump on the slopes (pointing into the square) and ``c`` x bump
    on the curvatures."""
    slopes = {side: bernstein.elevate(BASE_SLOPES[side], 3) + s * SLOPE_SIGNS[side] * BUMP for side in SIDE_INDEX}
    curvatures = {side: bernstein.elevate(BASE_CURVATURES[side], 3) + c * BUMP for side in SIDE_INDEX}
    return ring_data(RING_HEIGHTS, 2, slopes, curvatures)


def blending_surface(s: float, c: float, blending: str) -> dict:
    data = blending_data(s, c)
    k = BLENDINGS.index(blending) + 1
    pts = coons.blended(data, U, U, k)
    n = coons.normal(coons.blended(data, U, U, k, du=1), coons.blended(data, U, U, k, dv=1))
    return surface_columns(pts, n)


def slope_spikes(data: coons.CoonsData) -> np.ndarray:
    """Spikes along the four sides: at samples of each boundary curve, its slope across the side."""
    t = EDGE[1:-1:2]
    parts = []
    for side, sign in SLOPE_SIGNS.items():
        slope = data.curve(side + ("_v" if side[0] == "u" else "_u"), t)
        parts.append(_comb(data.curve(side, t), slope * sign, 0.2))
    return np.vstack(parts)


@register("C9.4-C9.5-blending")
def blending_figure(blending: str = BLENDINGS[0]):
    """C9.4, C9.5: patches with given boundaries, slopes (cubic blending) and curvatures (quintic)."""
    # the patch without bumps (of each blending), to which the bumps add what is linear in (s, c)
    bases = {b: blending_surface(0.0, 0.0, b) for b in BLENDINGS}

    def build(amounts, blending):
        a = np.asarray(amounts, dtype=float)
        base = bases[blending]
        out = [np.zeros(len(base[col])) for col in ("z", "nx", "ny")]
        for k, (s, c) in enumerate(((1.0, 0.0), (0.0, 1.0))):
            moved = blending_surface(s, c, blending)
            out = [o + a[k] * (moved[col] - base[col]) for o, col in zip(out, ("z", "nx", "ny"))]
        return out

    maps_by = {b: _unit_columns(lambda e, b=b: build(e, b), 2) for b in BLENDINGS}
    spikes = [slope_spikes(blending_data(*sc)) for sc in ((0.0, 0.0), (1.0, 0.0))]
    SPIKES = np.column_stack([spikes[1][:, 2] - spikes[0][:, 2], np.zeros(len(spikes[0]))])
    boundary = polyline(ring_boundary(blending_data(0.0, 0.0)))

    def compute(amounts=(0.0, 0.0), blending=BLENDINGS[0]):
        s, c = (float(x) for x in amounts)
        data = blending_data(s, c)
        return {"surface": blending_surface(s, c, blending), "boundary": boundary,
                "slopes": polyline(slope_spikes(data)), "data": {"z": np.array([s, c])}}

    controls = [Choice("blending", "blending", BLENDINGS, blending),
                ColumnSlider("s", "slope bump s", -2, 2, 0.5, 0.0, column="z", index=0),
                ColumnSlider("c", "curvature bump c", -16, 16, 4, 0.0, column="z", index=1)]
    fig = Figure("C9.4-C9.5-blending", compute, controls,
                 caption="The boundary curves of the previous figure (blue) with boundary slopes and curvatures "
                         "given across them. The slider s adds a bump to the four boundary slopes (the vermilion "
                         "spikes show the slope across each side, pointing into the square); the slider c adds a "
                         "bump to the four boundary curvatures u0_vv, u1_vv, 0v_uu, 1v_uu. The cubic blending (18) "
                         "takes the curves and the slopes, and ignores c; the quintic blending (20) takes the "
                         "curvatures as well. Both bumps vanish at the corners, so the data stay compatible there. "
                         "Drag in the view, or use the sliders, to turn it.",
                 alt="A shaded surface over a square bounded by blue curves, with vermilion spikes along the edges "
                     "showing the slopes across them; a menu chooses cubic or quintic blending, a slider adds a "
                     "bump to the slopes and another to the boundary curvatures, which only the quintic patch "
                     "follows.")
    view = view3d.surface_view(fig, surface="surface", triangles=TRIANGLES,
                               curves={"boundary": style.CURVE, "slopes": MARK},
                               bounds=((0, 1), (0, 1), (-0.5, 1.1)), **CAMERA, title="blended patches")

    def matrix(k):
        return lambda blending: maps_by[blending][k]

    fig.draggable(None, "data", {"amounts": "z"}, pinned=(), maps=[
        LinearMap("surface", col, matrix(k), input="z", offset=lambda blending, col=col: bases[blending][col])
        for k, col in enumerate(("z", "nx", "ny"))] + [LinearMap("slopes", "z", SPIKES, input="z", offset=spikes[0][:, 2])])
    fig.layout = view.layout
    fig.layout.tags = [fig.source("data")]  # keeps the hidden data source in the document
    fig.view = view
    return fig


# -- C9.6: the bicubic patch and its twist vectors (fig. 9.2) ------------------------------------------------

#: heights of the corner-information matrix of the twist figure: positions, tangents; twists set by sliders
TWIST_HEIGHTS = np.array([[0.0, 0.4, 0.8, -0.6], [0.3, 0.0, 0.5, 0.9], [0.9, -0.7, 0, 0], [0.6, 0.2, 0, 0]])
TWISTS = [(2, 2, "00"), (2, 3, "01"), (3, 2, "10"), (3, 3, "11")]
MIDLINES = np.array([0.5])


def plane_matrix() -> np.ndarray:
    """The x, y parts of a corner matrix whose patch is x = u, y = v."""
    M = np.zeros((4, 4, 2))
    M[1, 0, 0] = M[1, 1, 0] = 1.0  # 10, 11 have x = 1
    M[0, 1, 1] = M[1, 1, 1] = 1.0  # 01, 11 have y = 1
    M[2, :2, 0] = M[3, :2, 0] = 1.0  # x_u = 1 along u
    M[:2, 2, 1] = M[:2, 3, 1] = 1.0  # y_v = 1
    return M


def twist_matrix(twists) -> np.ndarray:
    z = TWIST_HEIGHTS.copy()
    for (r, s, _), t in zip(TWISTS, twists):
        z[r, s] = t
    return np.concatenate([plane_matrix(), z[:, :, None]], axis=2)


def midlines(M) -> np.ndarray:
    """The lines u = 1/2 and v = 1/2 on the patch, as one polyline."""
    return np.vstack([coons.bicubic(M, MIDLINES, EDGE)[0], coons.bicubic(M, EDGE, MIDLINES)[:, 0]])


@register("C9.6-twist")
def twist_figure():
    """C9.6, Chang fig. 9.2: the bicubic patch of the corner-information matrix; four twist sliders."""
    def parts(twists):
        M = twist_matrix(twists)
        return surface_columns(coons.bicubic(M, U, U), coons.bicubic_normal(M, U, U)), M

    s0, M0 = parts([0, 0, 0, 0])
    base = (s0["z"], s0["nx"], s0["ny"], midlines(M0)[:, 2])  # the patch without twists

    def build(twists):  # what the twists add: linear in them
        out = [np.zeros(len(b)) for b in base]
        for k in range(4):
            s1, M1 = parts(np.eye(4)[k])
            out = [o + twists[k] * (n - b) for o, n, b in zip(out, (s1["z"], s1["nx"], s1["ny"], midlines(M1)[:, 2]),
                                                               base)]
        return out

    Z, NX, NY, MID = _unit_columns(build, 4)
    flat = twist_matrix([0, 0, 0, 0])
    boundary = np.vstack([coons.bicubic(flat, EDGE, [0.0])[:, 0], coons.bicubic(flat, [1.0], EDGE)[0],
                          coons.bicubic(flat, EDGE, [1.0])[::-1, 0], coons.bicubic(flat, [0.0], EDGE)[0, ::-1]])
    reference = polyline(midlines(flat))

    def compute(amounts=(0.0, 0.0, 0.0, 0.0)):
        twists = [float(x) for x in amounts]
        surface, M = parts(twists)
        return {"surface": surface, "boundary": polyline(boundary), "midlines": polyline(midlines(M)),
                "midlines without twist": reference, "data": {"z": np.array(twists)}}

    controls = [ColumnSlider(f"t{name}", f"twist {name}_uv (height)", -6, 6, 2, 0.0, column="z", index=k)
                for k, (_, _, name) in enumerate(TWISTS)]
    fig = Figure("C9.6-twist", compute, controls,
                 caption="The bicubic patch (22) of a corner-information matrix (Chang's fig. 9.2): the corner "
                         "points and the tangents of the boundary curves (blue) are fixed; the four sliders set "
                         "the height component of the twist vectors 00_uv, 01_uv, 10_uv, 11_uv. The boundary "
                         "curves do not move at all, and the inside moves little: the vermilion lines u = 1/2 "
                         "and v = 1/2 stay close to the grey ones of the patch without twists (a twist of height "
                         "t moves no point by more than 16t/729). Drag in the view, or use the sliders, to turn it.",
                 alt="A shaded surface over a square with blue boundary curves and two vermilion lines across it, "
                     "grey lines beside them; four sliders set the twist vectors at the corners, which change the "
                     "surface only slightly inside and not at all on its boundary.")
    view = view3d.surface_view(fig, surface="surface", triangles=TRIANGLES,
                               curves={"boundary": style.CURVE, "midlines without twist": style.FADED,
                                       "midlines": MARK},
                               bounds=((0, 1), (0, 1), (-0.6, 1.0)), **CAMERA, title="a bicubic patch and its twists")
    fig.draggable(None, "data", {"amounts": "z"}, pinned=(), maps=[
        LinearMap(target, col, matrix, input="z", offset=offset) for (target, col), matrix, offset in zip(
            (("surface", "z"), ("surface", "nx"), ("surface", "ny"), ("midlines", "z")), (Z, NX, NY, MID), base)])
    fig.layout = view.layout
    fig.layout.tags = [fig.source("data")]
    fig.view = view
    return fig


# -- C9.7: the G1 join of two bicubic patches ------------------------------------------------------------

JOIN_SAMPLES = 8
JOIN_U = np.linspace(0.0, 1.0, JOIN_SAMPLES)
JOIN_HEIGHTS = np.array([[0.0, 0.3, 0.6, 0.4], [0.2, 0.5, -0.4, 0.7], [0.5, -0.3, 0.4, 0.2], [-0.2, 0.6, 0.3, -0.5]])
JOINS = ["G1: column 3 of A = λ × column 4 of C", "broken: a₁₃ tilted"]
SEAM = np.array([0.15, 0.5, 0.85])
PLANE_SIZE = 0.12
NORMAL_SIZE = 0.3
JOIN_CAMERA = dict(azimuth=-75, elevation=35)  # the seam runs across the view


def join_matrices(lam: float, join: str) -> tuple[np.ndarray, np.ndarray]:
    """C (a height field over [0, 1]^2) and A = coons.g1_join(C, λ), or A with a₁₃ tilted."""
    C = np.concatenate([plane_matrix(), JOIN_HEIGHTS[:, :, None]], axis=2)
    A = coons.g1_join(C, lam)
    if join == JOINS[1]:
        A[0, 2] = A[0, 2] + np.array([0.0, 0.0, 1.5])  # the slope across the seam at 01 no longer λ 01_v
    return C, A


def _unit(v: np.ndarray) -> np.ndarray:
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


def tangent_squares(M: np.ndarray, v: float) -> np.ndarray:
    """Small squares in the tangent planes at the seam points (u in SEAM, v), joined along the seam."""
    p = coons.bicubic(M, SEAM, [v])[:, 0]
    a = _unit(coons.bicubic(M, SEAM, [v], du=1)[:, 0]) * PLANE_SIZE
    n = _unit(coons.bicubic_normal(M, SEAM, [v])[:, 0])
    b = np.cross(n, a)
    out = []
    for q, x, y in zip(p, a, b):
        out += [q, q + x + y, q + x - y, q - x - y, q - x + y, q + x + y, q]
    return np.array(out)


def seam_normals(M: np.ndarray, v: float) -> np.ndarray:
    p = coons.bicubic(M, SEAM, [v])[:, 0]
    return _comb(p, _unit(coons.bicubic_normal(M, SEAM, [v])[:, 0]), NORMAL_SIZE)


def join_readout(C, A) -> str:
    u = np.linspace(0, 1, 21)
    nc, na = _unit(coons.bicubic_normal(C, u, [1.0])[:, 0]), _unit(coons.bicubic_normal(A, u, [0.0])[:, 0])
    gap = np.abs(coons.bicubic(C, u, [1.0]) - coons.bicubic(A, u, [0.0])).max()
    angle = float(np.degrees(np.arccos(np.clip(np.sum(nc * na, axis=1), -1, 1))).max())
    angle = 0.0 if angle < 5e-4 else angle
    return (f"along the seam: largest gap between the patches {gap:.1e}; largest angle between their normals "
            f"{angle:.1f}°: " + ("one tangent plane (G1)" if angle == 0 else "the tangent planes differ")
            ).replace("0.0e+00", "0")


@register("C9.7-g1-join")
def g1_join_figure(lam: float = 1.0, join: str = JOINS[0]):
    """C9.7: two bicubic patches joined along C(u1) = A(u0), the column a_i3 = λ (01_v, 11_v, 01_uv, 11_uv)."""
    tri = np.vstack([TRIANGLES_J := view3d.grid_triangles(JOIN_SAMPLES, JOIN_SAMPLES),
                     TRIANGLES_J + JOIN_SAMPLES ** 2])
    fronts = [style.PALETTE["sky"]] * len(TRIANGLES_J) + [style.PALETTE["yellow"]] * len(TRIANGLES_J)

    def compute(lam=1.0, join=JOINS[0]):
        C, A = join_matrices(lam, join)
        sc = surface_columns(coons.bicubic(C, JOIN_U, JOIN_U), coons.bicubic_normal(C, JOIN_U, JOIN_U))
        sa = surface_columns(coons.bicubic(A, JOIN_U, JOIN_U), coons.bicubic_normal(A, JOIN_U, JOIN_U))
        return {"surface": {k: np.concatenate([sc[k], sa[k]]) for k in sc},
                "seam": polyline(coons.bicubic(C, EDGE, [1.0])[:, 0]),
                "tangent planes of C": polyline(tangent_squares(C, 1.0)),
                "tangent planes of A": polyline(tangent_squares(A, 0.0)),
                "normals of C": polyline(seam_normals(C, 1.0)), "normals of A": polyline(seam_normals(A, 0.0)),
                "readout": {"text": [join_readout(C, A)]}}

    controls = [Slider("lam", "λ", 0.25, 2.0, 0.25, lam), Choice("join", "the column a₁₃ … a₄₃ of A", JOINS, join)]
    fig = Figure("C9.7-g1-join", compute, controls,
                 caption="Two bicubic patches, C (sky blue) and A (yellow), with a common boundary: A's first column "
                         "of the corner matrix is C's second, so A(u0) = C(u1) (the black seam). With A's third "
                         "column λ times C's fourth, A's slope across the seam is λ times C's: at the three seam "
                         "points the small tangent squares of C (blue) and of A (vermilion) lie in one plane and the "
                         "normals coincide, for every λ > 0 (the slider changes how A leaves the seam, not the "
                         "plane). Choose the broken column from the menu: the planes part. The line above gives "
                         "the gap and the angle between the normals along the seam. Drag in the view, or use the "
                         "sliders, to turn it.",
                 alt="Two shaded surface patches, sky blue and yellow, meeting along a black curve; at three points "
                     "of it small squares in blue and vermilion show the tangent planes of both patches and short "
                     "lines their normals; a slider sets lambda and a menu breaks the join, which makes the squares "
                     "and normals of the two patches differ.")
    view = view3d.surface_view(fig, surface="surface", triangles=tri, fronts=fronts,
                               curves={"seam": style.POLYGON, "tangent planes of C": style.CURVE,
                                       "tangent planes of A": MARK, "normals of C": style.CURVE,
                                       "normals of A": MARK},
                               bounds=((0, 1), (0, 2.2), (-0.8, 1.2)), **JOIN_CAMERA, title="a G1 join")
    fig.layout = fig.with_readout("readout", view.layout)
    fig.view = view
    return fig


# -- C9.8: a bicubic patch beside its Bézier net ------------------------------------------------------------

BEZIER_HEIGHTS = np.array([[0.0, 0.3, 0.2, -0.1], [0.4, 1.0, 0.7, 0.1], [0.1, 0.9, -0.5, 0.3],
                           [-0.2, 0.2, 0.4, 0.6]])


def bezier_net(heights) -> np.ndarray:
    """The net in R^3 at the points (i/3, j/3) with these heights (4 x 4, or 16 row by row)."""
    h = np.asarray(heights, dtype=float).reshape(4, 4)
    g = np.arange(4) / 3
    X, Y = np.meshgrid(g, g, indexing="ij")
    return np.stack([X, Y, h], axis=-1)


def corner_arrows(M) -> np.ndarray:
    """The Coons data of a bicubic patch as one polyline: its boundary curves, and at each corner
    the two tangents drawn at a third of their length (so that they end at net points)."""
    corners = ((0, 0), (1, 0), (1, 1), (0, 1))
    sides = [coons.bicubic(M, EDGE, [0.0])[:, 0], coons.bicubic(M, [1.0], EDGE)[0],
             coons.bicubic(M, EDGE, [1.0])[::-1, 0], coons.bicubic(M, [0.0], EDGE)[0, ::-1]]
    out = []
    for (r, s), side in zip(corners, sides):
        p = M[r, s]
        out += [p, p + (1 if r == 0 else -1) * M[2 + r, s] / 3, p, p + (1 if s == 0 else -1) * M[r, 2 + s] / 3,
                *side]
    return np.array(out)


@register("C9.8-bezier-net")
def bezier_net_figure():
    """C9.8: the bicubic Coons patch of a corner matrix is a Bézier patch: its net (tensor.from_hermite)."""
    def columns(h):
        net = bezier_net(h)
        M = tensor.to_hermite(net)
        s = surface_columns(coons.bicubic(M, U, U), coons.bicubic_normal(M, U, U))
        return s["z"], s["nx"], s["ny"], corner_arrows(M)[:, 2]

    Z, NX, NY, ARROWS = _unit_columns(columns, 16)

    def compute(heights=BEZIER_HEIGHTS.ravel()):
        net = bezier_net(heights)
        M = tensor.to_hermite(net)  # the Coons data of the patch: positions, tangents, twists
        pts, n = tensor.evaluate(net, U, U), tensor.normal(net, U, U)
        return {"surface": surface_columns(pts, n), "net": polyline(net), "coons data": polyline(corner_arrows(M))}

    fig = Figure("C9.8-bezier-net", compute,
                 caption="A bicubic Coons patch is a bicubic Bézier patch. Its Coons data (vermilion): the boundary "
                         "curves, and at the corners the tangents, drawn at a third of their length, which end "
                         "exactly at the boundary points of "
                         "its Bézier net (black): b₁₀ = 00 + 00_u/3 and so on; the twist 00_uv is "
                         "9 (b₀₀ − b₁₀ − b₀₁ + b₁₁), how far the corner cell of the net is from a parallelogram. "
                         "The net gives what Coons' data lack: points to drag (the patch follows), and a convex "
                         "hull that contains the patch. Drag a net point up or down; drag elsewhere in the view, "
                         "or use the sliders, to turn it.",
                 alt="A shaded surface over a square with its four-by-four Bézier control net in black, dashed where "
                     "the surface hides it; the boundary curves in vermilion, with vermilion spikes at the corners "
                     "along the boundary of the net for the tangent vectors of the Coons data; the net points can be dragged vertically.")
    view = view3d.surface_view(fig, surface="surface", triangles=TRIANGLES, net="net",
                               net_lines=view3d.grid_lines(4, 4), curves={"coons data": MARK},
                               bounds=((0, 1), (0, 1), (-0.8, 1.2)), **CAMERA, title="a bicubic patch and its net")
    view.drag_heights({"heights": "z"}, maps=[
        LinearMap("surface", "z", Z, input="z"), LinearMap("surface", "nx", NX, input="z"),
        LinearMap("surface", "ny", NY, input="z"), LinearMap("coons data", "z", ARROWS, input="z")])
    fig.layout = view.layout
    fig.view = view
    return fig

