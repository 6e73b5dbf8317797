"""The 3-D view of the surface chapters: a camera, a painter, and the part a figure builder calls.

Bokeh has no 3-D plot, so the toolkit draws one. Every point, normal and height still comes
from :mod:`cagd` (the figure's ``compute`` returns *world* sources); the browser applies only
the camera, the depth order and the shading, in ``js/view3d.js``. This module holds the
*reference* of that camera, in Python, which the tests compare with what the page shows, and
which gives the screen sources their initial data (so the page needs no first draw).

The camera (z up, orthographic)
-------------------------------
World points are first normalised by a :class:`Box`, fixed per figure: ``q = (p - centre) * scale``.
The default box is the figure's world bounds, centred and scaled equally on every axis so that
its half-diagonal is 1 (a ``z_scale`` can exaggerate heights), so every rotation of it projects
inside the unit disc and the plot keeps the same fixed, equal ranges at every angle.

The eye sits in the direction ``d = (cos e cos a, cos e sin a, sin e)`` (azimuth ``a`` measured
in the xy-plane from the x-axis toward the y-axis, elevation ``e`` above the xy-plane, both in
degrees) and looks at the origin. :func:`rotation` returns the matrix with rows

* ``r = (-sin a, cos a, 0)``                      the screen's x direction (to the right),
* ``u = (-sin e cos a, -sin e sin a, cos e)``     the screen's y direction (up; z projects upward),
* ``d``                                           the depth, toward the viewer,

a proper rotation (``r x u = d``). :func:`project` gives screen x, y and depth; a larger depth is
nearer the viewer, so the painter (:func:`depth_order`) draws triangles in increasing order of
the depth of their centroids, back to front.

Shading (:func:`shade`) is Lambert's with a fixed light in camera space plus an ambient term.
It is two-sided: a triangle whose normal points away from the viewer is seen from behind and
shaded with its normal turned around, in :data:`BACK` rather than :data:`FRONT`, so the two
sides of a surface can be told apart.

Lines (the B-net, curves on the surface) and the control points are drawn above the surface;
the parts of them the surface covers (:func:`hidden`) are drawn dashed and faded.

The part
--------
:func:`surface_view` draws world sources through the camera into a square plot with two camera
sliders (and rotation by dragging in the view); see its docstring for an example.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np
from bokeh.layouts import column, row
from bokeh.models import ColumnDataSource, CustomJS, Range1d, Slider as BokehSlider
from bokeh.plotting import figure as _bokeh_figure

from . import style
from .figure import WIDGET_WIDTH, Figure
from .js import code

__all__ = ["Box", "rotation", "project", "depth_order", "triangle_normals", "shade", "colours", "rgba", "hidden",
           "lift", "paint", "grid_triangles", "grid_lines", "SurfaceView", "surface_view",
           "FRONT", "BACK", "NET", "HIDDEN", "LIGHT", "AMBIENT"]

# -- the look of the view (colours from the style palette) ----------------------------------------
FRONT = style.PALETTE["sky"]  # the surface seen from the side its normals point to
BACK = style.PALETTE["orange"]  # ... and from behind
NET = style.POLYGON  # the B-net and the control points
HIDDEN = style.FADED  # what the surface covers: dashed and faded
#: the light's direction in camera space (x right, y up, z toward the viewer): from the upper left
LIGHT = tuple(float(c) for c in np.array([-0.3, 0.35, 0.89]) / np.linalg.norm([-0.3, 0.35, 0.89]))
AMBIENT = 0.5  # the intensity of a face lit edge-on; 1 for a face that looks at the light
SIZE = WIDGET_WIDTH  # px: the square view
MIN_VIEW_WIDTH = 280  # px: narrower than this, the flat plots beside the view wrap under it
RANGE = 1.04  # the plot shows [-RANGE, RANGE]^2: the unit disc with a margin
SUBDIVISIONS = 8  # pieces per net edge when telling its visible parts from its hidden ones
EPSILON = 0.01  # a line point is hidden only when the surface lies this much nearer (unit box)
DEGREES_PER_PIXEL = 0.5  # rotation by dragging in the view
LIFT_MIN_COS = 0.05  # below this cos(elevation) (looking almost straight down) heights are not dragged


@dataclass
class Box:
    """The fixed normalisation of a figure's world points: ``q = (p - centre) * scale``."""

    centre: tuple
    scale: tuple

    @classmethod
    def from_bounds(cls, bounds, z_scale: float = 1.0) -> "Box":
        """The box ``((xmin, xmax), (ymin, ymax), (zmin, zmax))`` centred, with equal units on
        every axis (heights times ``z_scale``) and a half-diagonal of 1.

        >>> Box.from_bounds(((0, 2), (0, 2), (0, 2))).scale == (1 / math.sqrt(3),) * 3
        True
        """
        b = np.asarray(bounds, dtype=float)
        if b.shape != (3, 2) or not np.all(b[:, 1] > b[:, 0]):
            raise ValueError(f"bounds must be ((xmin, xmax), (ymin, ymax), (zmin, zmax)) with min < max; got {bounds}")
        half = (b[:, 1] - b[:, 0]) / 2 * np.array([1.0, 1.0, z_scale])
        s = 1.0 / math.sqrt(float(half @ half))
        return cls(tuple(float(c) for c in b.mean(axis=1)), (s, s, s * z_scale))

    def normalise(self, points) -> np.ndarray:
        p = np.asarray(points, dtype=float).reshape(-1, 3)
        return np.column_stack([(p[:, k] - self.centre[k]) * self.scale[k] for k in range(3)])


UNIT = Box((0.0, 0.0, 0.0), (1.0, 1.0, 1.0))


def _radians(degrees: float) -> float:
    return float(degrees) * math.pi / 180  # as js/view3d.js writes it


def rotation(azimuth: float, elevation: float) -> np.ndarray:
    """The camera's rotation (rows: screen right, screen up, toward the viewer); degrees.

    >>> rotation(0, 0)  # looking along -x: y is to the right, z up
    array([[-0.,  1.,  0.],
           [-0., -0.,  1.],
           [ 1.,  0.,  0.]])
    """
    a, e = _radians(azimuth), _radians(elevation)
    ca, sa, ce, se = math.cos(a), math.sin(a), math.cos(e), math.sin(e)
    return np.array([[-sa, ca, 0.0], [-se * ca, -se * sa, ce], [ce * ca, ce * sa, se]])


def project(points, azimuth: float, elevation: float, box: Box = UNIT) -> tuple:
    """Screen x, y and depth (toward the viewer) of world points of shape (m, 3).

    Written coordinate by coordinate, in the order js/view3d.js adds them, so that both give
    the same floating-point numbers.
    """
    q = box.normalise(points)
    R = rotation(azimuth, elevation)
    x, y, z = q[:, 0], q[:, 1], q[:, 2]
    return tuple(R[k, 0] * x + R[k, 1] * y + R[k, 2] * z for k in range(3))


def depth_order(triangles, points, azimuth: float, elevation: float, box: Box = UNIT) -> np.ndarray:
    """The painter's order: triangle indices sorted by the depth of their centroids, back
    (farthest from the viewer) to front; equal depths in index order."""
    tri = np.asarray(triangles, dtype=np.int64).reshape(-1, 3)
    depth = project(points, azimuth, elevation, box)[2]
    centroid = (depth[tri[:, 0]] + depth[tri[:, 1]] + depth[tri[:, 2]]) / 3
    return np.lexsort((np.arange(len(tri)), centroid))


def _unit(v: np.ndarray) -> np.ndarray:
    length = np.sqrt(v[:, 0] * v[:, 0] + v[:, 1] * v[:, 1] + v[:, 2] * v[:, 2])
    return v / np.where(length > 0, length, 1.0)[:, None]


def triangle_normals(triangles, normals, box: Box = UNIT) -> np.ndarray:
    """One normal per triangle: the sum of its vertices' unit normals (after the box, which
    scales normals by ``1 / scale``), made a unit vector. ``normals`` come from cagd, of any length."""
    tri = np.asarray(triangles, dtype=np.int64).reshape(-1, 3)
    n = np.asarray(normals, dtype=float).reshape(-1, 3) / np.asarray(box.scale)
    n = _unit(n)
    return _unit(n[tri[:, 0]] + n[tri[:, 1]] + n[tri[:, 2]])


def shade(normals, azimuth: float, elevation: float) -> tuple:
    """Two-sided Lambert shading of unit normals (normalised world space) of shape (m, 3).

    Returns ``(intensity, front)``: ``AMBIENT + (1 - AMBIENT) max(0, n . LIGHT)`` with ``n`` the
    normal in camera space, turned toward the viewer when it points away (then ``front`` is
    False: the face is seen from behind). Intensities lie in ``[AMBIENT, 1]``.

    >>> shade([[0, 0, 1]], 0, 90)[1], shade([[0, 0, -1]], 0, 90)[1]  # from above: up faces the eye
    (array([ True]), array([False]))
    """
    n = np.asarray(normals, dtype=float).reshape(-1, 3)
    R = rotation(azimuth, elevation)
    cam = [R[k, 0] * n[:, 0] + R[k, 1] * n[:, 1] + R[k, 2] * n[:, 2] for k in range(3)]
    front = cam[2] >= 0
    sign = np.where(front, 1.0, -1.0)
    lit = sign * (cam[0] * LIGHT[0] + cam[1] * LIGHT[1] + cam[2] * LIGHT[2])
    return AMBIENT + (1 - AMBIENT) * np.maximum(lit, 0.0), front


def _rgb(colour: str) -> tuple:
    return tuple(int(colour[k:k + 2], 16) for k in (1, 3, 5))


def colours(intensity, front, fronts=None) -> list[str]:
    """``FRONT`` (or each triangle's own colour of ``fronts``) or ``BACK`` times the intensity,
    as ``#rrggbb`` (each channel rounded half up)."""
    out = []
    intensity = np.asarray(intensity, dtype=float)
    fronts = [FRONT] * len(intensity) if fronts is None else fronts
    for k, f, colour in zip(intensity, np.asarray(front, dtype=bool), fronts):
        base = _rgb(colour if f else BACK)
        out.append("#" + "".join(f"{min(255, math.floor(c * k + 0.5)):02x}" for c in base))
    return out


def rgba(hex_colours) -> np.ndarray:
    """``#rrggbb`` colours as the numbers ``0xRRGGBBAA`` (opaque) that the screen sources hold:
    Bokeh draws them without parsing a string per triangle.

    >>> hex(rgba(["#56b4e9"])[0])
    '0x56b4e9ff'
    """
    return np.array([(int(c[1:7], 16) << 8) | 0xFF for c in hex_colours], dtype=np.uint32)


def hidden(samples, corners, epsilon: float = EPSILON) -> np.ndarray:
    """Which screen points ``samples`` (x, y, depth; shape (k, 3)) the surface covers: some
    triangle (``corners``: screen x, y, depth of its vertices, shape (m, 3, 3)) contains the
    point's (x, y) with its own depth there more than ``epsilon`` nearer the viewer."""
    s = np.asarray(samples, dtype=float).reshape(-1, 3)
    out = np.zeros(len(s), dtype=bool)
    if len(corners) == 0:
        return out
    c = np.asarray(corners, dtype=float)
    xa, ya, da = c[:, 0, 0], c[:, 0, 1], c[:, 0, 2]
    xb, yb, db = c[:, 1, 0], c[:, 1, 1], c[:, 1, 2]
    xc, yc, dc = c[:, 2, 0], c[:, 2, 1], c[:, 2, 2]
    den = (yb - yc) * (xa - xc) + (xc - xb) * (ya - yc)
    ok = np.abs(den) > 1e-14
    den = np.where(ok, den, 1.0)
    for k, (x, y, d) in enumerate(s):
        l1 = ((yb - yc) * (x - xc) + (xc - xb) * (y - yc)) / den
        l2 = ((yc - ya) * (x - xc) + (xa - xc) * (y - yc)) / den
        l3 = 1 - l1 - l2
        inside = ok & (l1 >= -1e-9) & (l2 >= -1e-9) & (l3 >= -1e-9)
        out[k] = bool(np.any(inside & (l1 * da + l2 * db + l3 * dc > d + epsilon)))
    return out


def lift(points, screen_y, azimuth: float, elevation: float, box: Box = UNIT) -> np.ndarray:
    """The heights (z) that put world points at the screen heights ``screen_y``, moving each
    along the projected z axis only: ``z + (screen_y - y) / (cos e * scale_z)``. Looking almost
    straight down (``cos e < LIFT_MIN_COS``) the heights stay as they are."""
    p = np.asarray(points, dtype=float).reshape(-1, 3)
    ce = math.cos(_radians(elevation))
    if ce < LIFT_MIN_COS:
        return p[:, 2].copy()
    y = project(p, azimuth, elevation, box)[1]
    return p[:, 2] + (np.asarray(screen_y, dtype=float) - y) / (ce * box.scale[2])


def _pieces(x, y, d, corners, epsilon):
    """A polyline's screen vertices split into runs of visible and of hidden segments (a
    segment is judged by its midpoint): two lists of (xs, ys)."""
    runs = ([], [])
    if len(x) < 2:
        return runs
    mids = np.column_stack([(x[:-1] + x[1:]) / 2, (y[:-1] + y[1:]) / 2, (d[:-1] + d[1:]) / 2])
    cover = hidden(mids, corners, epsilon)
    start = 0
    for j in range(1, len(cover) + 1):
        if j == len(cover) or cover[j] != cover[start]:
            runs[int(cover[start])].append((x[start:j + 1], y[start:j + 1]))
            start = j
    return runs


def _subdivide(values, path, pieces: int) -> np.ndarray:
    """The screen coordinate ``values`` along a net path, each edge cut into ``pieces``."""
    a, b = values[path[:-1]], values[path[1:]]
    out = [a + (b - a) * (k / pieces) for k in range(pieces)]
    return np.append(np.stack(out, axis=1).ravel(), values[path[-1]])


def _columns(runs, colour=None) -> dict:
    data = {"xs": [np.asarray(xs, dtype=float) for xs, _ in runs], "ys": [np.asarray(ys, dtype=float) for _, ys in runs]}
    if colour is not None:
        data["color"] = [c for c, _ in colour]
    return data


def paint(spec: "ViewSpec", world: dict, azimuth: float, elevation: float) -> dict:
    """The screen sources at these angles, as js/view3d.js paints them: the reference.

    ``world`` maps source names to columns (``spec`` says which are the surface, the net and the
    curves). Returns ``{screen name: columns}`` with the names of :attr:`ViewSpec.screen_names`.
    """
    box, tri = spec.box, spec.triangles
    surf = world[spec.surface]
    xyz = np.column_stack([np.asarray(surf[c], dtype=float) for c in ("x", "y", "z")])
    X, Y, D = project(xyz, azimuth, elevation, box)
    order = depth_order(tri, xyz, azimuth, elevation, box)
    normals = np.column_stack([np.asarray(surf[c], dtype=float) for c in ("nx", "ny", "nz")])
    intensity, front = shade(triangle_normals(tri, normals, box), azimuth, elevation)
    t = tri[order]
    fronts = None if spec.fronts is None else [spec.fronts[k] for k in order]
    out = {"surface": {"xs": [X[k] for k in t], "ys": [Y[k] for k in t],
                       "color": rgba(colours(intensity[order], front[order], fronts)), "order": order.astype(np.int32)}}
    corners = np.stack([np.stack([X[tri[:, v]], Y[tri[:, v]], D[tri[:, v]]], axis=1) for v in range(3)], axis=1)
    if spec.net is not None:
        net = world[spec.net]
        P = np.column_stack([np.asarray(net[c], dtype=float) for c in ("x", "y", "z")])
        NX, NY, ND = project(P, azimuth, elevation, box)
        front_runs, back_runs = [], []
        for path in spec.net_lines:
            f, b = _pieces(*(_subdivide(v, path, SUBDIVISIONS) for v in (NX, NY, ND)), corners, spec.epsilon)
            front_runs += f
            back_runs += b
        out["net"], out["net hidden"] = _columns(front_runs), _columns(back_runs)
        if spec.points:
            cover = hidden(np.column_stack([NX, NY, ND]), corners, spec.epsilon)
            out["points"] = {"x": NX, "y": NY, "color": [HIDDEN if c else NET for c in cover],
                             "hidden": cover.astype(np.int8)}
    if spec.curves:
        runs = ([], [])
        for name, colour in spec.curves.items():
            cx, cy, cd = project(np.column_stack([np.asarray(world[name][c], dtype=float) for c in ("x", "y", "z")]),
                                 azimuth, elevation, box)
            for side, found in enumerate(_pieces(cx, cy, cd, corners, spec.epsilon)):
                runs[side].extend((colour, r) for r in found)
        out["curves"] = _columns([r for _, r in runs[0]], runs[0])
        out["curves hidden"] = _columns([r for _, r in runs[1]], runs[1])
    return out


# -- meshes (topology only: which samples form a triangle, which net points a line) -------------

def grid_triangles(rows: int, cols: int) -> np.ndarray:
    """The triangles of a grid of ``rows x cols`` samples numbered row by row (index
    ``i * cols + j``): two per cell, split along the diagonal from (i, j) to (i+1, j+1),
    counter-clockwise in (i, j).

    >>> grid_triangles(2, 2).tolist()
    [[0, 2, 3], [0, 3, 1]]
    """
    i, j = np.meshgrid(np.arange(rows - 1), np.arange(cols - 1), indexing="ij")
    a = (i * cols + j).ravel()
    b, c, d = a + cols, a + cols + 1, a + 1
    return np.stack([np.column_stack([a, b, c]), np.column_stack([a, c, d])], axis=1).reshape(-1, 3)


def grid_lines(rows: int, cols: int) -> list[np.ndarray]:
    """The lines of a tensor-product net of ``rows x cols`` points numbered row by row: every
    row, then every column."""
    index = np.arange(rows * cols).reshape(rows, cols)
    return [index[i] for i in range(rows)] + [index[:, j] for j in range(cols)]


# -- the part --------------------------------------------------------------------------------------

@dataclass
class ViewSpec:
    """What the painter draws (the Python and the browser painter read the same spec)."""

    box: Box
    triangles: np.ndarray
    surface: str
    net: str | None = None
    net_lines: list = field(default_factory=list)
    points: bool = True
    curves: dict = field(default_factory=dict)
    epsilon: float = EPSILON
    fronts: list | None = None  # one front colour per triangle (#rrggbb), or FRONT for all

    @property
    def screen_names(self) -> list[str]:
        names = ["surface"]
        if self.net is not None:
            names += ["net", "net hidden"] + (["points"] if self.points else [])
        if self.curves:
            names += ["curves", "curves hidden"]
        return names

    @property
    def world_names(self) -> list[str]:
        return [self.surface] + ([self.net] if self.net is not None else []) + list(self.curves)

    def js_args(self) -> dict:
        """The spec as the browser painter reads it (flat arrays: light pages)."""
        lines = [np.asarray(p, dtype=np.int32) for p in self.net_lines]
        return dict(centre=list(self.box.centre), scale=list(self.box.scale),
                    triangles=self.triangles.astype(np.int32).ravel(),
                    net_lines=np.concatenate(lines) if lines else np.zeros(0, np.int32),
                    net_line_lengths=np.array([len(p) for p in lines], dtype=np.int32),
                    curve_colours=list(self.curves.values()), epsilon=self.epsilon,
                    fronts=np.array([_rgb(c) for c in self.fronts], dtype=np.uint8).ravel() if self.fronts is not None
                    else np.zeros(0, np.uint8),
                    constants=dict(front=list(_rgb(FRONT)), back=list(_rgb(BACK)), light=list(LIGHT),
                                   ambient=AMBIENT, net=NET, hidden=HIDDEN, subdivisions=SUBDIVISIONS,
                                   degrees_per_pixel=DEGREES_PER_PIXEL, lift_min_cos=LIFT_MIN_COS))


class SurfaceView:
    """The 3-D view of one figure (made by :func:`surface_view`).

    ``plot`` is the square Bokeh plot, ``azimuth`` and ``elevation`` the camera sliders,
    ``layout`` the plot above the sliders, ``screen`` the screen sources by name (``"surface"``,
    ``"net"``, ``"net hidden"``, ``"points"``, ``"curves"``, ``"curves hidden"``), ``points`` the
    renderer of the projected net points, ``spec`` what the painter draws.
    """

    def __init__(self, fig: Figure, spec: ViewSpec, azimuth: float, elevation: float, title: str):
        self.fig, self.spec = fig, spec
        world = {name: fig.source(name) for name in spec.world_names}
        initial = paint(spec, {n: s.data for n, s in world.items()}, azimuth, elevation)
        self.screen = {name: ColumnDataSource(_light(initial[name]), name=f"{fig.id}/screen/{name}")
                       for name in spec.screen_names}
        # square, at most SIZE px, and narrower on a phone (the ranges stay equal: aspect kept)
        self.plot = p = _bokeh_figure(width=SIZE, height=SIZE, sizing_mode="scale_width", max_width=SIZE,
                                      x_range=Range1d(-RANGE, RANGE),
                                      y_range=Range1d(-RANGE, RANGE), tools="", toolbar_location=None,
                                      min_border=0, lod_threshold=None, name=f"{fig.id}/view")
        p.axis.visible = False
        p.grid.visible = False
        p.outline_line_color = None
        p.background_fill_color = "#ffffff"
        p.patches("xs", "ys", source=self.screen["surface"], fill_color="color", line_color="color", line_width=1)
        if spec.curves:
            p.multi_line("xs", "ys", source=self.screen["curves hidden"], line_color="color", line_width=2,
                         line_dash="dashed", line_alpha=0.6)
            p.multi_line("xs", "ys", source=self.screen["curves"], line_color="color", line_width=style.CURVE_WIDTH)
        self.points = None
        if spec.net is not None:
            p.multi_line("xs", "ys", source=self.screen["net hidden"], line_color=HIDDEN,
                         line_width=style.POLYGON_WIDTH, line_dash="dashed")
            p.multi_line("xs", "ys", source=self.screen["net"], line_color=NET, line_width=style.POLYGON_WIDTH)
            if spec.points:
                self.points = p.scatter("x", "y", source=self.screen["points"], line_color="color",
                                        fill_color="white", line_width=2, size=style.POINT_SIZE)
        slider = dict(step=5, sizing_mode="stretch_width", min_width=150, max_width=SIZE // 2 - 12)
        self.azimuth = BokehSlider(start=-180, end=180, value=azimuth, title="azimuth",
                                   name=f"{fig.id}/camera/azimuth", **slider)
        self.elevation = BokehSlider(start=-90, end=90, value=elevation, title="elevation",
                                     name=f"{fig.id}/camera/elevation", **slider)
        # (the camera's state lives on the azimuth slider: the plot is not needed in the args)
        args = dict(spec.js_args(), world={n: world[n] for n in spec.world_names}, surface=world[spec.surface],
                    net=world[spec.net] if spec.net is not None else None, curves=list(spec.curves),
                    screen=self.screen, azimuth=self.azimuth, elevation=self.elevation)
        self.callback = CustomJS(args=args, code=code("view3d"))
        for s in world.values():
            s.js_on_change("data", self.callback)
        self.azimuth.js_on_change("value", self.callback)
        self.elevation.js_on_change("value", self.callback)
        for event in ("panstart", "pan", "panend"):
            p.js_on_event(event, self.callback)
        if self.points is not None:
            # a dragged point lifts its height while it moves: the drag tool signals "change"
            # on every move, and a new "data" only when the point is let go
            self.screen["points"].js_on_change("change", self.callback)
        sliders = row(self.azimuth, self.elevation, sizing_mode="stretch_width", max_width=SIZE,
                      stylesheets=[":host { flex-wrap: wrap; column-gap: 24px; }"])  # stacked on a phone
        self.layout = column(*([] if not title else [_title(title)]), p, sliders, sizing_mode="stretch_width")

    def beside(self, *plots):
        """The view with flat plots beside it (the domain, say), wrapping under it on a phone:
        the view keeps at least MIN_VIEW_WIDTH pixels, so on a narrow page the plots go below."""
        self.layout.min_width = MIN_VIEW_WIDTH
        return row(self.layout, *plots, sizing_mode="stretch_width",
                   stylesheets=[":host { flex-wrap: wrap; column-gap: 16px; align-items: flex-start; }"])

    def drag_heights(self, parameters, *, maps):
        """Let the reader drag the projected net points up and down; the screen motion becomes
        a height change along the projected z axis (:func:`lift`), written into column ``z`` of
        the world net source, which :meth:`Figure.draggable` maps (``maps``) to the surface.

        ``parameters`` as for :meth:`Figure.draggable`, e.g. ``{"heights": "z"}``.
        """
        if self.points is None:
            raise ValueError(f"figure {self.fig.id!r}: drag_heights needs a net drawn with its points")
        self.fig.draggable(self.plot, self.spec.net, parameters, maps=maps, pinned=("x", "y"), renderer=self.points)


def _light(data: dict) -> dict:
    """Initial screen data as the page carries them: the polygons' and lines' coordinates as
    lists rounded to 1e-6 (a 2e-4 px step; one small array per triangle would weigh 2.5 times
    more). The first repaint in the browser replaces them with full doubles."""
    return {c: [[round(float(v), 6) for v in a] for a in values] if c in ("xs", "ys") else values
            for c, values in data.items()}


def _title(text: str):
    from bokeh.models import Div

    return Div(text=f"<b>{text}</b>", styles={"font-size": "14px"})


def surface_view(fig: Figure, *, surface: str, triangles, bounds=None, box: Box | None = None, net: str | None = None,
                 net_lines=(), points: bool = True, curves=None, fronts=None, azimuth: float = -60,
                 elevation: float = 25, z_scale: float = 1.0, epsilon: float = EPSILON, title: str = "") -> SurfaceView:
    """A 3-D view of world sources of ``fig``, through a camera the reader turns.

    * ``surface``: a source of ``compute`` with vertex columns ``x, y, z`` and normals
      ``nx, ny, nz`` (from cagd, of any length and orientation); ``triangles``: an (m, 3) array
      of vertex indices, fixed for the figure (:func:`grid_triangles`);
    * ``net`` (optional): a source with columns ``x, y, z`` (the B-net), drawn along ``net_lines``
      (index paths, :func:`grid_lines`), with its points unless ``points=False``;
    * ``curves`` (optional): ``{source: colour}``, polylines with columns ``x, y, z``;
    * ``fronts`` (optional): one ``#rrggbb`` colour per triangle for its front side (pieces of
      a surface told apart), instead of :data:`FRONT`; the back side stays :data:`BACK`;
    * ``bounds`` ``((xmin, xmax), (ymin, ymax), (zmin, zmax))``: everything the figure ever
      shows, for the fixed normalisation (:meth:`Box.from_bounds`); or give the ``box``.

    The view repaints in the browser whenever the camera moves or a world source changes (a
    frame of a slider, a drag). Example, a tensor-product Bézier patch over [0, 1]^2 whose
    heights the reader drags::

        view = view3d.surface_view(fig, surface="surface", triangles=view3d.grid_triangles(21, 21),
                                   net="net", net_lines=view3d.grid_lines(4, 4),
                                   bounds=((0, 1), (0, 1), (-1, 1)))
        view.drag_heights({"heights": "z"}, maps=[LinearMap("surface", "z", B, input="z"), ...])
        fig.layout = view.layout
    """
    if box is None:
        if bounds is None:
            raise ValueError(f"figure {fig.id!r}: surface_view needs the bounds of what it shows (or a box)")
        box = Box.from_bounds(bounds, z_scale)
    tri = np.asarray(triangles)
    if tri.ndim != 2 or tri.shape[1] != 3 or tri.dtype.kind not in "iu":
        raise ValueError(f"triangles must be an (m, 3) array of vertex indices; got shape {tri.shape}, dtype {tri.dtype}")
    if fronts is not None:
        fronts = [str(c) for c in fronts]
        if len(fronts) != len(tri) or not all(len(c) == 7 and c[0] == "#" for c in fronts):
            raise ValueError(f"fronts must give one colour '#rrggbb' per triangle ({len(tri)}); got {len(fronts)}")
    spec = ViewSpec(box, tri.astype(np.int64), surface, net, [np.asarray(p, dtype=np.int64) for p in net_lines],
                    points, dict(curves or {}), epsilon, fronts)
    return SurfaceView(fig, spec, azimuth, elevation, title)


# -- the example of surface_view's docstring (used by its tests and its benchmark) ----------------

EXAMPLE_HEIGHTS = np.array([[0.0, 0.2, 0.1, -0.1], [0.3, 0.9, 0.6, 0.0], [0.1, 0.8, -0.6, 0.2], [-0.2, 0.1, 0.3, 0.5]])


def example(samples: int = 21, *, draggable: bool = True, fid: str = "view3d-example") -> Figure:
    """A bicubic tensor-product Bézier patch ``z(u, v) = Σ a_ij B_i(u) B_j(v)`` over [0, 1]^2
    in the 3-D view, with its B-net and the curve u = 1/2 on it; ``samples`` per side, so
    ``2 (samples - 1)^2`` triangles. With ``draggable`` the reader drags the net's heights,
    else a slider (frames) scales the heights. Not a figure of the book: how a builder writes one.
    """
    from .. import bernstein
    from .figure import LinearMap, Slider

    n = EXAMPLE_HEIGHTS.shape[0] - 1
    u = np.linspace(0.0, 1.0, samples)
    B, D = bernstein.basis_matrix(n, u), bernstein.basis_matrix(n - 1, u) @ bernstein.derivative(np.eye(n + 1))
    half = bernstein.basis_matrix(n, [0.5])
    # vertex i * samples + j is (u_i, u_j); heights are the net's z, row by row (a_ij at i * (n+1) + j)
    Z, ZU, ZV, CURVE = np.kron(B, B), np.kron(D, B), np.kron(B, D), np.kron(half, B)
    uu, vv = (g.ravel() for g in np.meshgrid(u, u, indexing="ij"))
    ni, nj = (g.ravel() / n for g in np.meshgrid(np.arange(n + 1), np.arange(n + 1), indexing="ij"))

    def compute(heights=EXAMPLE_HEIGHTS.ravel(), c: float = 1.0):
        a = np.asarray(heights, dtype=float).ravel() * c
        return {"surface": {"x": uu, "y": vv, "z": Z @ a, "nx": -(ZU @ a), "ny": -(ZV @ a), "nz": np.ones(len(uu))},
                "net": {"x": ni, "y": nj, "z": a},
                "curve": {"x": np.full(samples, 0.5), "y": u, "z": CURVE @ a}}

    controls = [] if draggable else [Slider("c", "height scale c", -1, 1, 0.25, 1.0)]
    fig = Figure(fid, compute, controls,
                 caption="A bicubic Bézier patch with its B-net" + (": drag the net's points up and down, "
                         "drag the view to turn it." if draggable else ": the slider scales every height."),
                 alt="A shaded surface over the unit square, light blue from above and orange from below, "
                     "with its four-by-four control net in black (dashed grey where the surface hides it) "
                     "and a vermilion curve across it; sliders turn the camera.")
    view = surface_view(fig, surface="surface", triangles=grid_triangles(samples, samples), net="net",
                        net_lines=grid_lines(n + 1, n + 1), curves={"curve": style.SECOND},
                        bounds=((0, 1), (0, 1), (-0.8, 1)), title="a bicubic patch")
    if draggable:
        view.drag_heights({"heights": "z"}, maps=[LinearMap("surface", "z", Z, input="z"),
                                                  LinearMap("surface", "nx", -ZU, input="z"),
                                                  LinearMap("surface", "ny", -ZV, input="z"),
                                                  LinearMap("curve", "z", CURVE, input="z")])
    fig.layout = view.layout
    fig.view = view
    return fig
