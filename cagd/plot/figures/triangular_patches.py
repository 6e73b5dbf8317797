"""Figures of Chapter 5, Bézier triangular patches (Chang Ch. 5).

* C5.1: the area coordinates of a point P that two sliders move (anywhere in the plane), with
  the three sub-triangles whose signed areas they are and the 7 sign regions (frames: every
  number is cagd's);
* C5.T5.1: de Casteljau's algorithm at a point P that two sliders choose (frames): the levels
  and the tangent plane from the last level, in the 3-D view;
* C5.T5.2: the cubic cut at a point P that two sliders choose (frames) into three patches, each
  drawn from its own net in its own colour;
* C5.T5.3: a quartic patch with its B-net elevated to degree 5, ..., 30 (a slider, frames): the
  elevated net, drawn as one polyline over every edge, approaches the patch;
* C5.3: a cubic patch over a triangle in the 3-D view with its B-net, whose heights the reader
  drags. The patch is linear in the heights, and so is the normal (-p_x, -p_y, 1) of a scalar
  patch z = p: the page multiplies matrices that cagd computed from unit nets (the patch and
  its gradient of the net e_a are column a of the matrices).
"""

from __future__ import annotations

import math

import numpy as np
from bokeh.models import Label

from ... import barycentric, bernstein, triangular
from .. import style, view3d
from ..figure import Figure, LinearMap, Slider, register

_SUB = str.maketrans("0123456789", "₀₁₂₃₄₅₆₇₈₉")

# -- C5.1: area coordinates ---------------------------------------------------------------------

#: the coordinate triangle of the C5.1 figure, counter-clockwise
AREA_TRIANGLE = np.array([[0.0, 0.0], [1.0, 0.0], [0.4, 0.9]])
AREA_X = (-0.6, 1.6)  # the plot's ranges, also the sliders'
AREA_Y = (-0.6, 1.5)
#: one colour per coordinate u1, u2, u3 (the sub-triangle opposite T1, T2, T3)
COORDINATE_COLOURS = [style.PALETTE[c] for c in ("blue", "vermillion", "green")]
REGION_FILL = ["#ffffff", "#eef4fb", "#eef4fb", "#eef4fb", "#fbf3e6", "#fbf3e6", "#fbf3e6"]


def _sign(v: float) -> str:
    return "+" if v > 0 else "−" if v < 0 else "0"


def _number(v: float) -> str:
    return f"{v:.3f}".replace("-", "−")


def area_readout(u) -> str:
    """The line of text under the C5.1 figure, for area coordinates ``u`` (from cagd)."""
    u = [0.0 if abs(c) < 5e-13 else float(c) for c in u]
    region = barycentric.REGIONS[int(barycentric.region(np.array(u), tol=1e-12))]
    parts = ", ".join(f"u{str(k + 1).translate(_SUB)} = {_number(c)}" for k, c in enumerate(u))
    region = region.replace("T1", "T₁").replace("T2", "T₂").replace("T3", "T₃")
    return f"{parts}; sum {_number(sum(u))}; signs ({', '.join(_sign(c) for c in u)}): {region}"


def _affine_coefficients(T):
    """u_i = a_i x + b_i y + c_i for the triangle T, from cagd's coordinates at three points."""
    at = barycentric.coordinates(T, np.array([[0.0, 0.0], [1.0, 0.0], [0.0, 1.0]]))
    c = at[0]
    return at[1] - c, at[2] - c, c


def _clip(polygon, a, b, c):
    """The part of a convex polygon (list of (x, y)) where a x + b y + c >= 0 (Sutherland–Hodgman)."""
    out = []
    for k in range(len(polygon)):
        p, q = polygon[k], polygon[(k + 1) % len(polygon)]
        fp, fq = a * p[0] + b * p[1] + c, a * q[0] + b * q[1] + c
        if fp >= 0:
            out.append(p)
        if (fp >= 0) != (fq >= 0):
            s = fp / (fp - fq)
            out.append((p[0] + s * (q[0] - p[0]), p[1] + s * (q[1] - p[1])))
    return out


def sign_regions(T=AREA_TRIANGLE, x_range=AREA_X, y_range=AREA_Y) -> list:
    """The 7 sign regions of Chang fig. 5.3 inside the plot's rectangle, as polygons in the order
    of ``barycentric.REGIONS`` (each the rectangle cut by three half-planes u_i >= 0 or <= 0)."""
    a, b, c = _affine_coefficients(T)
    rect = [(x_range[0], y_range[0]), (x_range[1], y_range[0]), (x_range[1], y_range[1]), (x_range[0], y_range[1])]
    regions = []
    for signs in barycentric.REGION_SIGNS:
        poly = rect
        for i, s in enumerate(signs):
            poly = _clip(poly, s * a[i], s * b[i], s * c[i])
        regions.append(np.array(poly))
    return regions


@register("C5.1-area-coordinates")
def area_coordinates_figure(x: float = 0.5, y: float = 0.3):
    """C5.1, Chang figs 5.1–5.3: the area coordinates of P, inside or outside the triangle."""
    T = AREA_TRIANGLE

    def compute(x, y):
        P = np.array([x, y], dtype=float)
        u = barycentric.coordinates(T, P)
        tris = [np.array([P, T[1], T[2]]), np.array([T[0], P, T[2]]), np.array([T[0], T[1], P])]
        return {"P": {"x": [float(x)], "y": [float(y)]},
                "sub-triangles": {"xs": [t[:, 0] for t in tris], "ys": [t[:, 1] for t in tris],
                                  "color": COORDINATE_COLOURS,
                                  "hatch": ["/" if c < -1e-12 else " " for c in u]},
                "readout": {"text": [area_readout(u)]}}

    controls = [Slider("x", "x of P", AREA_X[0], AREA_X[1], 0.1, x),
                Slider("y", "y of P", AREA_Y[0], AREA_Y[1], 0.1, y)]
    fig = Figure("C5.1-area-coordinates", compute, controls,
                 caption="Area coordinates. The point P cuts the triangle T₁T₂T₃ into the three triangles "
                         "PT₂T₃ (blue), T₁PT₃ (vermilion) and T₁T₂P (green); u₁, u₂, u₃ are their signed "
                         "areas divided by the area of T₁T₂T₃. A hatched triangle turns clockwise: its "
                         "area, and its coordinate, is negative. The shading shows the 7 regions of the "
                         "sign patterns: the triangle, the three regions beyond an edge (one negative "
                         "coordinate, pale blue) and the three beyond a vertex (two negative, pale "
                         "orange). Move P with the sliders, also outside the triangle.",
                 alt="A triangle T1 T2 T3 in the plane with a point P joined to the three vertices, "
                     "making three coloured sub-triangles; the plane is shaded into seven regions "
                     "bounded by the lines of the edges, each labelled with its sign pattern; a line of "
                     "text above gives the three area coordinates of P, their sum and the region; two "
                     "sliders move P.")
    p = style.new_plot("area coordinates of P", x_range=AREA_X, y_range=AREA_Y, x_label="x", y_label="y",
                       tools="reset,save", height=420)
    p.match_aspect = True
    regions = sign_regions()
    p.patches([r[:, 0] for r in regions], [r[:, 1] for r in regions], fill_color=REGION_FILL,
              line_color=None)
    for r, signs in zip(regions[1:], barycentric.REGION_SIGNS[1:]):  # (inside, P would cover it)
        cx, cy = r.mean(axis=0)
        p.add_layout(Label(x=float(cx), y=float(cy), text="(" + ",".join("+" if s > 0 else "−" for s in signs) + ")",
                           text_font_size="12px", text_color=style.FADED_DARK, text_align="center",
                           text_baseline="middle"))
    a, b, c = _affine_coefficients(T)
    for k in range(3):  # the lines of the edges, across the plot
        i, j = (k + 1) % 3, (k + 2) % 3
        d = T[j] - T[i]
        s = np.array([-3.0, 4.0])
        p.line(T[i][0] + s * d[0], T[i][1] + s * d[1], color=style.GUIDE, line_width=1, line_dash="dashed")
    src = fig.source("sub-triangles")
    p.patches("xs", "ys", source=src, fill_color="color", fill_alpha=0.3, line_color="color", line_width=2,
              hatch_pattern="hatch", hatch_color="color", hatch_alpha=0.8)
    p.patch(np.append(T[:, 0], T[0, 0]), np.append(T[:, 1], T[0, 1]), fill_color=None,
            line_color=style.POLYGON, line_width=2.5)
    for k, (vx, vy) in enumerate(T):
        p.add_layout(Label(x=float(vx), y=float(vy), text=f"T{k + 1}".translate(_SUB), text_font_size="14px",
                           x_offset=-18 if k == 0 else 6, y_offset=-16 if k < 2 else 6))
    p.scatter("x", "y", source=fig.source("P"), size=12, color=style.POLYGON, fill_color="white", line_width=2)
    fig.layout = fig.with_readout("readout", p)
    return fig


# -- C5.3: a cubic patch and its B-net ------------------------------------------------------------

#: the domain triangle of the 3-D figures: equilateral, side 1
DOMAIN = np.array([[0.0, 0.0], [1.0, 0.0], [0.5, math.sqrt(3) / 2]])
#: Chang's cubic of C5.T5.1 (b300, b210, b201, b120, b111, b102, b030, b021, b012, b003)
CHANG_CUBIC = np.array([1.0, 0, 0, -1, 2, 3, 1, 4, 3, 0])
#: the camera of the figures of Chang's cubic: from the side of T1 T3, where its hump shows
CUBIC_CAMERA = dict(azimuth=-120, elevation=35)
SAMPLES = 12  # the surface is sampled at the nodes of S_12(T): 91 points, 144 triangles


DOMAIN_VIEW_WIDTH = 210  # px: the flat domain beside a 3-D view (leaves the view ~400 px of a laptop page)


def domain_plot(title: str, triangle=DOMAIN, margin: float = 0.12, below: float = 0.0):
    """A flat view of the domain triangle, with equal units on both axes, to go beside a 3-D view
    (:meth:`view3d.SurfaceView.beside`): the triangle and its vertex labels; the builder adds
    what moves (a point, sub-triangles). ``below``: extra room under the triangle, for points
    beyond its lower edge."""
    T = np.asarray(triangle, dtype=float)
    (x0, y0), (x1, y1) = T.min(axis=0) - margin, T.max(axis=0) + margin
    y0 -= below
    p = style.new_plot(title, x_range=(x0, x1), y_range=(y0, y1), tools="", height=1)
    p.sizing_mode = "fixed"
    p.width = DOMAIN_VIEW_WIDTH
    p.height = int(round(DOMAIN_VIEW_WIDTH * (y1 - y0) / (x1 - x0))) + 30  # + the title
    p.min_border = 0
    p.axis.visible = False
    p.grid.visible = False
    p.toolbar_location = None
    p.patch(np.append(T[:, 0], T[0, 0]), np.append(T[:, 1], T[0, 1]), fill_color=None,
            line_color=style.POLYGON, line_width=2)
    for k, (vx, vy) in enumerate(T):
        p.add_layout(Label(x=float(vx), y=float(vy), text=f"T{k + 1}".translate(_SUB), text_font_size="13px",
                           x_offset=-20 if k == 0 else 4 if k == 1 else -8, y_offset=-14 if k < 2 else 4))
    return p


def net_lines(n: int) -> list[np.ndarray]:
    """The lines of a B-net of degree n in the three directions: the rows u_1, u_2, u_3 = const
    (flat indices in storage order, each row with two or more points)."""
    ijk = triangular.indices(n)
    lines = []
    for c in range(3):
        along = (c + 1) % 3
        for v in range(n):
            row = np.flatnonzero(ijk[:, c] == v)
            lines.append(row[np.argsort(-ijk[row, along])])
    return lines


def patch_matrices(n: int, u, triangle=DOMAIN):
    """Matrices (samples x count(n)) of the patch and of its gradient's two components at the
    area coordinates ``u``: column a is cagd's value for the unit net e_a (the patch is linear
    in its net)."""
    Z = triangular.basis_matrix(n, u)
    G = np.stack([triangular.gradient(e, u, triangle) for e in np.eye(triangular.count(n))], axis=-1)
    return Z, G[:, 0, :], G[:, 1, :]


def surface_columns(net, u, triangle=DOMAIN) -> dict:
    """A surface source for the 3-D view, straight from cagd: x, y, z = p and the normal (-p_x, -p_y, 1)."""
    xy = barycentric.to_cartesian(triangle, u)
    g = triangular.gradient(np.asarray(net, dtype=float), u, triangle)
    return {"x": xy[:, 0], "y": xy[:, 1], "z": triangular.evaluate(np.asarray(net, dtype=float), u),
            "nx": -g[:, 0], "ny": -g[:, 1], "nz": np.ones(len(u))}


def net_columns(net, triangle=DOMAIN) -> dict:
    n = triangular.degree(net)
    xy = barycentric.to_cartesian(triangle, triangular.nodes(n))
    return {"x": xy[:, 0], "y": xy[:, 1], "z": np.asarray(net, dtype=float).copy()}


EDGE_SAMPLES = 41  # points per boundary curve
_CORNERS = np.eye(3)  # T1, T2, T3 in area coordinates


def boundary_matrix(n: int) -> np.ndarray:
    """Heights of the boundary curves T1 -> T2 -> T3 -> T1 (EDGE_SAMPLES points each) from the
    net's heights: column a is cagd's three boundary Bézier curves of the unit net e_a."""
    t = np.linspace(0.0, 1.0, EDGE_SAMPLES)
    return np.stack([np.concatenate([bernstein.evaluate(c, t) for c in triangular.boundary_curves(e)])
                     for e in np.eye(triangular.count(n))], axis=-1)


def boundary_xy(triangle=DOMAIN) -> np.ndarray:
    t = np.linspace(0.0, 1.0, EDGE_SAMPLES)[:, None]
    return np.vstack([(1 - t) * triangle[a] + t * triangle[(a + 1) % 3] for a in range(3)])


def corner_triangle_matrix(n: int, corner: int) -> np.ndarray:
    """Heights of the corner triangle at T_(corner+1), closed (4 points), from the net's heights:
    cagd's de Casteljau level n - 1 at the corner (the tangent plane's three points)."""
    M = np.stack([triangular.tangent_points(e, _CORNERS[corner]) for e in np.eye(triangular.count(n))], axis=-1)
    return M[[0, 1, 2, 0]]


def corner_triangle_xy(n: int, corner: int, triangle=DOMAIN) -> np.ndarray:
    """The domain points under the corner triangle at T_(corner+1): level n - 1 of the nodes."""
    nodes = barycentric.to_cartesian(triangle, triangular.nodes(n))
    return triangular.tangent_points(nodes, _CORNERS[corner])[[0, 1, 2, 0]]


@register("C5.3-cubic-patch")
def cubic_patch_figure():
    """C5.2, C5.3, Chang figs 5.5, 5.6: a cubic patch and its B-net; drag the net's heights. The
    boundary curves and the corner triangles (the tangent planes at the corners) are marked."""
    n = triangular.degree(CHANG_CUBIC)
    u = triangular.nodes(SAMPLES)
    Z, GX, GY = patch_matrices(n, u)
    EDGES, edges_xy = boundary_matrix(n), boundary_xy()
    CORNER = [corner_triangle_matrix(n, c) for c in range(3)]
    corner_xy = [corner_triangle_xy(n, c) for c in range(3)]
    corner_names = [f"tangent plane at T{c + 1}" for c in range(3)]

    def compute(heights=CHANG_CUBIC):
        h = np.asarray(heights, dtype=float)
        out = {"surface": surface_columns(h, u), "net": net_columns(h),
               "boundary": {"x": edges_xy[:, 0], "y": edges_xy[:, 1], "z": EDGES @ h}}
        for name, M, xy in zip(corner_names, CORNER, corner_xy):
            out[name] = {"x": xy[:, 0], "y": xy[:, 1], "z": M @ h}
        return out

    fig = Figure("C5.3-cubic-patch", compute,
                 caption="A cubic Bézier triangular patch (Chang's example of C5.T5.1) with its B-net in "
                         "black, dashed and grey where the surface hides it. The patch passes through the "
                         "three corner points; its edges (blue) are the cubic Bézier curves of the net's "
                         "boundary rows; and at each corner it is tangent to the corner triangle of the net "
                         "(green). Drag a net point up or down; drag elsewhere in the view, or use the "
                         "sliders, to turn it.",
                 alt="A shaded curved triangular surface, light blue from above and orange from below, "
                     "over an equilateral triangle, with its control net of ten points joined by lines in "
                     "three directions, its three boundary curves in blue and the three corner triangles of "
                     "the net in green; the points can be dragged vertically and two sliders turn the camera.")
    curves = {"boundary": style.CURVE, **{name: style.REFERENCE for name in corner_names}}
    view = view3d.surface_view(fig, surface="surface", triangles=triangular.subtriangles(SAMPLES).astype(np.int64),
                               net="net", net_lines=net_lines(n), curves=curves,
                               bounds=((0, 1), (0, 0.87), (-1.5, 4.5)),
                               z_scale=0.3, **CUBIC_CAMERA, title="a cubic patch and its B-net")
    view.drag_heights({"heights": "z"}, maps=[LinearMap("surface", "z", Z, input="z"),
                                              LinearMap("surface", "nx", -GX, input="z"),
                                              LinearMap("surface", "ny", -GY, input="z"),
                                              LinearMap("boundary", "z", EDGES, input="z"),
                                              *(LinearMap(name, "z", M, input="z")
                                                for name, M in zip(corner_names, CORNER))])
    fig.layout = view.layout
    fig.view = view
    return fig


# -- C5.T5.1: de Casteljau on the triangle --------------------------------------------------------

#: an Eulerian circuit of the edges of a net of degree 2 (flat indices): every edge once
_LEVEL1_PATH = [0, 1, 3, 4, 1, 2, 4, 5, 2, 0]
TANGENT_SCALE = 1.6  # the drawn piece of the tangent plane: the last triangle scaled about the point


def _points3(net, triangle=DOMAIN):
    """Control points (P_ijk; b_ijk) in R^3 of a scalar net at the nodes of its degree."""
    return triangular.control_points(np.asarray(net, dtype=float), triangle)


def _polyline(points) -> dict:
    p = np.asarray(points, dtype=float)
    return {"x": p[:, 0], "y": p[:, 1], "z": p[:, 2]}


def de_casteljau_readout(u, value) -> str:
    coords = ", ".join(f"{c:g}".replace("-", "−") for c in u)
    return f"P = ({coords}); the last level: B³(P) = {value:.6g}".replace("-", "−")


@register("C5.T5.1-de-casteljau")
def de_casteljau_figure(u1: float = 0.25, u2: float = 0.25):
    """C5.T5.1, Chang fig. 5.7: de Casteljau's levels at P on the cubic of the example; the last
    triangle spans the tangent plane."""
    n = triangular.degree(CHANG_CUBIC)
    u = triangular.nodes(SAMPLES)
    surface = surface_columns(CHANG_CUBIC, u)
    net = net_columns(CHANG_CUBIC)

    def compute(u1, u2):
        P = np.array([u1, u2, 1 - u1 - u2])
        # the levels as points of space: de Casteljau on the control points (P_ijk; b_ijk)
        levels = triangular.de_casteljau(_points3(CHANG_CUBIC), P)
        point = levels[n][0]
        plane = point + TANGENT_SCALE * (levels[n - 1] - point)
        foot = barycentric.to_cartesian(DOMAIN, P)
        return {"surface": surface, "net": net,
                "level 1": _polyline(levels[1][_LEVEL1_PATH]),
                "level 2": _polyline(levels[2][[0, 1, 2, 0]]),
                "tangent plane": _polyline(plane[[0, 1, 2, 0]]),
                "height": _polyline([[foot[0], foot[1], -1.5], point]),
                "P": {"x": [float(foot[0])], "y": [float(foot[1])]},
                "domain lines": {"xs": [[foot[0], v[0]] for v in DOMAIN], "ys": [[foot[1], v[1]] for v in DOMAIN]},
                "readout": {"text": [de_casteljau_readout(P, float(point[2]))]}}

    controls = [Slider("u1", "u₁", 0, 0.75, 0.125, u1), Slider("u2", "u₂", 0, 0.75, 0.125, u2)]
    fig = Figure("C5.T5.1-de-casteljau", compute, controls,
                 caption="De Casteljau's algorithm on the triangle, for Chang's cubic at P = (u₁, u₂, 1 − u₁ − u₂): "
                         "each point of a level is the point with coordinates (u₁, u₂, u₃) in a small triangle of "
                         "the level before. Level 1 (six points, green) is a net of degree 2, level 2 is one "
                         "triangle (orange), and the last level is the point of the patch, where the black "
                         "vertical line from the domain meets it. The plane of the orange triangle is the tangent "
                         "plane there (vermilion, the triangle enlarged). Beside the view, P in the flat domain. With u₁ + u₂ > 1 the point leaves the "
                         "triangle and the algorithm extrapolates.",
                 alt="The cubic patch and its B-net in the 3-D view, with a green net of six points, an orange "
                     "triangle, a larger vermilion triangle through the point of the surface, and a vertical black "
                     "line up to that point; beside it the flat domain triangle with P joined to its vertices; sliders set u1 and u2 and two more sliders turn the camera; a line "
                     "of text gives P and the value.")
    view = view3d.surface_view(fig, surface="surface", triangles=triangular.subtriangles(SAMPLES).astype(np.int64),
                               net="net", net_lines=net_lines(n), bounds=((0, 1), (-0.3, 0.87), (-2.5, 4.5)),
                               curves={"level 1": style.PALETTE["green"], "level 2": style.PALETTE["orange"],
                                       "tangent plane": style.PALETTE["vermillion"], "height": style.POLYGON},
                               z_scale=0.3, **CUBIC_CAMERA, title="de Casteljau at P")
    flat = domain_plot("P in the domain", below=0.45)  # u1 = u2 = 0.75 puts P at y = -0.43
    flat.multi_line("xs", "ys", source=fig.source("domain lines"), line_color=style.GUIDE, line_width=1.5,
                    line_dash="dashed")
    flat.scatter("x", "y", source=fig.source("P"), size=10, color=style.POLYGON, fill_color="white", line_width=2)
    fig.layout = fig.with_readout("readout", view.beside(flat))
    fig.view = view
    return fig


# -- C5.T5.2: subdivision at a point ----------------------------------------------------------------

#: the slider stops of P's coordinates: on this grid u1 + u2 is never 1, so no piece is flat
SUBDIVISION_STOPS = (0.1, 0.7, 0.15)
PIECE_SAMPLES = 8  # each piece sampled at the nodes of S_8 of its own triangle: 45 points, 64 triangles
#: the front colours of the pieces over P T2 T3, T1 P T3, T1 T2 P (light: the nets stay legible)
PIECE_COLOURS = [style.PALETTE[c] for c in ("sky", "yellow", "purple")]
_DOMAIN_Z = -1.5  # the height of the domain triangle drawn under the patch


def piece_triangles(P, triangle=DOMAIN) -> list[np.ndarray]:
    """The Cartesian vertices of P T2 T3, T1 P T3 and T1 T2 P (P in area coordinates)."""
    p = barycentric.to_cartesian(triangle, np.asarray(P, dtype=float))
    out = []
    for k in range(3):
        t = np.array(triangle, dtype=float)
        t[k] = p
        out.append(t)
    return out


def subdivision_readout(P, gap: float) -> str:
    coords = ", ".join(f"{c:.2f}" for c in P)
    clockwise = sum(1 for c in P if c < 0)  # a negative coordinate: the piece opposite turns over
    where = "inside the triangle" if clockwise == 0 else \
        f"outside the triangle: {clockwise} piece{'s' if clockwise > 1 else ''} over a clockwise triangle"
    return (f"P = ({coords}), {where}; the largest difference between a piece and the patch at its "
            f"{3 * triangular.count(PIECE_SAMPLES)} sample points: {gap:.1e}").replace("-", "−")


@register("C5.T5.2-subdivision")
def subdivision_figure(u1: float = 0.4, u2: float = 0.25):
    """C5.T5.2, Chang fig. 5.8: Chang's cubic cut at P into three patches, each drawn from its own
    net (cagd's subdivide), in its own colour."""
    n = triangular.degree(CHANG_CUBIC)
    v = triangular.nodes(PIECE_SAMPLES)
    m = triangular.count(PIECE_SAMPLES)
    tri = triangular.subtriangles(PIECE_SAMPLES).astype(np.int64)
    lines = net_lines(n)
    size = triangular.count(n)

    def compute(u1, u2):
        P = np.array([u1, u2, 1 - u1 - u2])
        columns, nets, gap = [], [], 0.0
        for piece, T in zip(triangular.subdivide(CHANG_CUBIC, P), piece_triangles(P)):
            columns.append(surface_columns(piece, v, T))
            nets.append(net_columns(piece, T))
            xy = barycentric.to_cartesian(T, v)
            whole = triangular.evaluate(CHANG_CUBIC, barycentric.coordinates(DOMAIN, xy))
            gap = max(gap, float(np.max(np.abs(columns[-1]["z"] - whole))))
        p = barycentric.to_cartesian(DOMAIN, P)
        floor = np.vstack([DOMAIN, DOMAIN[:1], p, DOMAIN[1:2], p, DOMAIN[2:]])  # T1 T2 T3 T1 P T2 P T3
        pieces = piece_triangles(P)
        return {"surface": {c: np.concatenate([col[c] for col in columns]) for c in columns[0]},
                "net": {c: np.concatenate([net[c] for net in nets]) for c in nets[0]},
                "domain": {"x": floor[:, 0], "y": floor[:, 1], "z": np.full(len(floor), _DOMAIN_Z)},
                "domain pieces": {"xs": [t[:, 0] for t in pieces], "ys": [t[:, 1] for t in pieces],
                                  "color": PIECE_COLOURS},
                "P": {"x": [float(p[0])], "y": [float(p[1])]},
                "readout": {"text": [subdivision_readout(P, gap)]}}

    start, end, step = SUBDIVISION_STOPS
    controls = [Slider("u1", "u₁ of P", start, end, step, u1), Slider("u2", "u₂ of P", start, end, step, u2)]
    fig = Figure("C5.T5.2-subdivision", compute, controls,
                 caption="Subdivision at a point: the point P = (u₁, u₂, 1 − u₁ − u₂) cuts the domain (drawn grey "
                         "underneath, and flat beside the view) into P T₂ T₃, T₁ P T₃ and T₁ T₂ P, and de Casteljau's algorithm at P gives "
                         "a B-net of degree 3 over each (black). Each piece is drawn from its own net, in its "
                         "own colour (sky blue, yellow, pink); together they are Chang's cubic patch again, as "
                         "the line below the view measures. Move P with the sliders; with u₁ + u₂ > 1 it leaves "
                         "the triangle and the pieces overlap, one of them over a clockwise triangle.",
                 alt="Three coloured pieces of a curved triangular surface, sky blue, yellow and pink, meeting "
                     "at a point above P, each with its own black control net of ten points; underneath, the "
                     "grey domain triangle cut at P into three triangles, drawn again flat beside the view in the "
                     "pieces' colours; sliders set the coordinates of P and "
                     "turn the camera; a line of text gives P and how closely the pieces match the patch.")
    view = view3d.surface_view(fig, surface="surface",
                               triangles=np.vstack([tri + k * m for k in range(3)]),
                               fronts=[c for c in PIECE_COLOURS for _ in range(len(tri))],
                               net="net", net_lines=[line + k * size for k in range(3) for line in lines],
                               points=False, curves={"domain": style.GUIDE},
                               bounds=((-0.1, 1.1), (-0.2, 0.9), (_DOMAIN_Z, 4.5)), z_scale=0.3,
                               **CUBIC_CAMERA, title="three pieces of one patch")
    flat = domain_plot("the domain cut at P")
    flat.patches("xs", "ys", source=fig.source("domain pieces"), fill_color="color", fill_alpha=0.8,
                 line_color=style.POLYGON, line_width=1)
    flat.scatter("x", "y", source=fig.source("P"), size=10, color=style.POLYGON, fill_color="white", line_width=2)
    fig.layout = fig.with_readout("readout", view.beside(flat))
    fig.view = view
    return fig


# -- C5.4, C5.T5.3: degree elevation ----------------------------------------------------------------

#: the quartic of the elevation figure (15 coefficients in Chang's order)
QUARTIC = np.array([0, 0.5, 0.2, -0.4, 1.5, 0.3, 0.2, 0.8, 1.2, 0.1, 1.0, 0.1, -0.2, 0.6, 0.4])
MAX_DEGREE = 30


def net_path(n: int) -> np.ndarray:
    """One closed path (flat indices) along every edge of a net of degree n: the rows of the
    three directions in turn, each direction back and forth (consecutive rows joined by an edge
    of the boundary), the directions joined at the corners T1 and T3."""
    ijk = triangular.indices(n)
    path = []
    for c in (0, 2, 1):  # direction c runs from the corner T_(c+1) to the corner T_c
        for v in range(n + 1):
            row = np.flatnonzero(ijk[:, c] == v)
            row = row[np.argsort(-ijk[row, (c + 1) % 3])]
            path.extend((row[::-1] if v % 2 else row).tolist())
    # drop the repeated corners where two directions meet
    return np.array([k for i, k in enumerate(path) if i == 0 or k != path[i - 1]], dtype=np.int64)


def elevation_readout(degree: int, gap: float) -> str:
    return f"degree {degree}: the largest gap between the elevated net and the patch at the nodes is {gap:.4f}"


@register("C5.T5.3-elevation")
def elevation_figure(degree: int = 10):
    """C5.4, C5.T5.3, Chang figs 5.9–5.12: a quartic patch and its B-net elevated up to degree 30."""
    n = triangular.degree(QUARTIC)
    u = triangular.nodes(SAMPLES)
    surface = surface_columns(QUARTIC, u)
    net = net_columns(QUARTIC)

    def compute(degree):
        elevated = triangular.elevate(QUARTIC, degree - n)
        points = triangular.control_points(elevated, DOMAIN)
        gap = float(np.max(np.abs(elevated - triangular.evaluate(QUARTIC, triangular.nodes(degree)))))
        return {"surface": surface, "net": net, "elevated net": _polyline(points[net_path(degree)]),
                "readout": {"text": [elevation_readout(degree, gap)]}}

    fig = Figure("C5.T5.3-elevation", compute, [Slider("degree", "degree of the elevated net", n, MAX_DEGREE, 1, degree)],
                 caption="Degree elevation: the quartic patch and its B-net (black), and the same patch's B-net "
                         "written with a higher degree (vermilion), by formula (19) applied again and again. Each "
                         "new coefficient is a convex combination of old ones, and as the degree grows the "
                         "elevated nets converge to the patch (Farin's theorem), slowly: the gap shrinks like "
                         "1/degree. Move the slider up to degree 30 and turn the view.",
                 alt="A shaded quartic triangular surface with its black control net of fifteen points and a "
                     "finer vermilion net of the chosen degree that lies closer to the surface; a slider sets the "
                     "degree from 4 to 30, two sliders turn the camera, and a line of text gives the largest gap "
                     "between the fine net and the surface.")
    view = view3d.surface_view(fig, surface="surface", triangles=triangular.subtriangles(SAMPLES).astype(np.int64),
                               net="net", net_lines=net_lines(n), points=False,
                               curves={"elevated net": style.PALETTE["vermillion"]},
                               bounds=((0, 1), (0, 0.87), (-0.5, 1.6)), z_scale=0.6, azimuth=-70, elevation=30,
                               title="an elevated B-net")
    fig.layout = fig.with_readout("readout", view.layout)
    fig.view = view
    return fig
