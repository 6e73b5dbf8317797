"""Figures of Chapter 8, convexity of Bézier triangular patches (Chang Ch. 8).

Every number, verdict and net comes from :mod:`cagd.convexity`; the browser only selects frames.

* C8.T8.3: a convexity explorer. A menu chooses a quadratic net (a convex one, Chang's example
  C8.3 of fig. 8.5, two saddles, a concave one); the 3-D view shows the patch and its B-net, the
  flat net beside it marks the pairs of small triangles whose inequality (15) fails, and the
  readout gives D1, D2, D3 of (9), the three quantities of (11), cagd's verdict, and whether the
  net is convex (15) and weakly convex (18);
* C8.T8.8: Farin's C^r join of Chang's cubic (C5.T5.1) over T1 T2 T3 with a cubic over
  T* T2 T3 (figs. 8.6 - 8.11): two menus choose T* (among them Chang's T* = (-2, 3/2, 3/2))
  and the order r; the rows 0..r of the neighbour's net, forced by (34), are drawn in
  vermilion, the free rows come from the extension plus a bump, and the readout gives the
  order of continuity that cagd measures;
* C8.6: the split of a convex cubic net (u1^2 + u2^2 + u3^2 elevated to degree 3) at a point
  (the centroid of figs. 8.14, 8.15, or two others): the three pieces in their colours, their
  nets, the failing inequalities (15) of each piece marked, and per piece whether its net is
  convex and weakly convex.
"""

from __future__ import annotations

from fractions import Fraction

import numpy as np
from bokeh.models import ColumnDataSource, Label

from ... import barycentric, bernstein, convexity, triangular
from .. import style, view3d
from ..figure import Choice, Figure, register
from .triangular_patches import (CHANG_CUBIC, CUBIC_CAMERA, DOMAIN, DOMAIN_VIEW_WIDTH, PIECE_COLOURS, SAMPLES,
                                 domain_plot, net_columns, net_lines, piece_triangles, surface_columns)

F = Fraction
_SUB = str.maketrans("0123456789", "₀₁₂₃₄₅₆₇₈₉")
FAIL = style.PALETTE["vermillion"]


def fmt(x) -> str:
    """A number as the page writes it: an exact fraction (with a true minus sign), or 3 decimals."""
    if isinstance(x, Fraction) or (isinstance(x, (int, np.integer))):
        x = Fraction(x)
        text = str(x.numerator) if x.denominator == 1 else f"{x.numerator}/{x.denominator}"
    else:
        text = f"{float(x):.3f}"
    return text.replace("-", "−")


def _exact(values) -> np.ndarray:
    return np.array([F(v) for v in values], dtype=object)


def _float(net) -> np.ndarray:
    return np.array([float(v) for v in net])


def failing_patches(net, triangle=DOMAIN) -> dict:
    """The pairs of small triangles of the flat net whose inequality (15) fails (cagd's
    :func:`convexity.convex_net_inequalities`), as patches ``xs, ys`` (two per failing entry)."""
    ineq = convexity.convex_net_inequalities(net)
    n = triangular.degree(net)
    xy = barycentric.to_cartesian(triangle, triangular.nodes(n))
    xs, ys = [], []
    for t in ineq.failing:
        for tri in ineq.triangles[t]:
            xs.append(xy[tri, 0])
            ys.append(xy[tri, 1])
    return {"xs": xs, "ys": ys}


def inequality_labels(net, triangle=DOMAIN) -> dict:
    """The value of each inequality (15), written at the midpoint of its shared edge."""
    ineq = convexity.convex_net_inequalities(net)
    n = triangular.degree(net)
    xy = barycentric.to_cartesian(triangle, triangular.nodes(n))
    mid = xy[ineq.edge].mean(axis=1)
    return {"x": mid[:, 0], "y": mid[:, 1], "text": [fmt(v) for v in ineq.values],
            "color": [FAIL if v < 0 else style.FADED_DARK for v in ineq.values]}


def _flat_net(p, n: int, triangle=DOMAIN, width: float = 1.0):
    """The small triangles of S_n(triangle) drawn flat in ``p``."""
    xy = barycentric.to_cartesian(triangle, triangular.nodes(n))
    for line in net_lines(n):
        p.line(xy[line, 0], xy[line, 1], line_color=style.GUIDE, line_width=width)


# -- C8.T8.3: the convexity explorer -----------------------------------------------------------------

#: quadratic nets (b200, b110, b101, b020, b011, b002), exact
EXPLORER_NETS = {
    "u₁² + u₂² + u₃²: a convex net": _exact([1, 0, 0, 1, 0, 1]),
    "−u₁² + 2u₂² + 2u₃² (C8.3, fig. 8.5)": _exact([-1, 0, 0, 2, 0, 2]),
    "2u₁u₂: a saddle": _exact([0, 1, 0, 0, 0, 0]),
    "u₁² − u₂²: a saddle": _exact([1, 0, 0, -1, 0, 0]),
    "−u₁² + u₂² + u₃²": _exact([-1, 0, 0, 1, 0, 1]),
    "−(u₁² + u₂² + u₃²): concave": _exact([-1, 0, 0, -1, 0, -1]),
}
EXPLORER_BOUNDS = ((0, 1), (0, 0.87), (-1.2, 2.2))


def explorer_readout(net) -> str:
    """D1, D2, D3, the conditions (11), the verdict, the net's convexity (15) and weak convexity (18)."""
    d = convexity.d_nets(net)[0]
    c = convexity.conditions(d)
    verdict = convexity.decide(net).status
    ineq = convexity.convex_net_inequalities(net)
    signs = ["≥ 0" if v >= 0 else "< 0" for v in c]
    failing = [f"Δ{str(int(ineq.kind[t])).translate(_SUB)}b₀₀₀ = {fmt(ineq.values[t])}" for t in ineq.failing]
    net_text = "convex" if not failing else f"not convex ({', '.join(failing)})"
    weak = "weakly convex" if convexity.is_weakly_convex_net(net) else "not weakly convex"
    return (f"D₁ = {fmt(d[0])}, D₂ = {fmt(d[1])}, D₃ = {fmt(d[2])};  (11): D₁ + D₃ = {fmt(c[0])} {signs[0]}, "
            f"D₂ + D₃ = {fmt(c[1])} {signs[1]}, D₁D₂ + D₂D₃ + D₃D₁ = {fmt(c[2])} {signs[2]};  "
            f"the patch is {verdict};  the net is {net_text}, {weak}")


@register("C8.T8.3-convexity-explorer")
def convexity_explorer_figure(net: str = "−u₁² + 2u₂² + 2u₃² (C8.3, fig. 8.5)"):
    """C8.T8.3, C8.2, C8.3, C8.T8.5: a quadratic patch, its D's, conditions (11) and the inequalities (15)."""
    u = triangular.nodes(SAMPLES)

    def compute(net):
        b = EXPLORER_NETS[net]
        return {"surface": surface_columns(_float(b), u), "net": net_columns(_float(b)),
                "failing": failing_patches(b), "inequalities": inequality_labels(b),
                "readout": {"text": [explorer_readout(b)]}}

    fig = Figure("C8.T8.3-convexity-explorer", compute, [Choice("net", "quadratic patch", list(EXPLORER_NETS), net)],
                 caption="Is the patch convex, is its net? Choose a quadratic patch from the menu. The 3-D view shows "
                         "the patch and its B-net; beside it, the net seen from above, with the value Δₐb of each "
                         "inequality (15) written on the edge that its two small triangles share, and the pairs "
                         "where it fails shaded vermilion: there the net folds the wrong way. The line above gives "
                         "D₁, D₂, D₃ of (9), the three quantities of (11) and cagd's verdict. Chang's example "
                         "−u₁² + 2u₂² + 2u₃² has a net that is not convex, yet a convex patch: its net is weakly "
                         "convex. Drag in the view, or use the sliders, to turn it.",
                 alt="A menu of six quadratic patches; a shaded curved triangular surface with its control net of "
                     "six points in a 3-D view; beside it the flat triangle of the net cut into four small "
                     "triangles with a number on each of the three inner edges, pairs of small triangles shaded "
                     "vermilion where that number is negative; a line of text gives D1, D2, D3, the three "
                     "inequalities, and whether the patch and its net are convex.")
    view = view3d.surface_view(fig, surface="surface", triangles=triangular.subtriangles(SAMPLES).astype(np.int64),
                               net="net", net_lines=net_lines(2), bounds=EXPLORER_BOUNDS, z_scale=0.5,
                               azimuth=-60, elevation=25, title="the patch and its B-net")
    flat = domain_plot("the net from above: (15)")
    flat.patches("xs", "ys", source=fig.source("failing"), fill_color=FAIL, fill_alpha=0.35, line_color=FAIL,
                 line_width=1.5)
    _flat_net(flat, 2)
    flat.text("x", "y", text="text", source=fig.source("inequalities"), text_color="color", text_font_size="12px",
              text_align="center", text_baseline="middle", background_fill_color="white",
              background_fill_alpha=0.8)
    fig.layout = fig.with_readout("readout", view.beside(flat))
    fig.view = view
    return fig


# -- C8.T8.8: C^r joins across T2T3 ------------------------------------------------------------------

#: the cubic over T1 T2 T3 of the join figure: Chang's of C5.T5.1, exact (a stand-in for fig. 8.9)
JOIN_CUBIC = _exact([1, 0, 0, -1, 2, 3, 1, 4, 3, 0])
#: where T* may be (area coordinates w.r.t. T1 T2 T3): Chang's example first
STARS = {
    "T* = (−2, 3/2, 3/2) (Chang's example)": _exact([-2, F(3, 2), F(3, 2)]),
    "T* = (−1, 1, 1) (a parallelogram)": _exact([-1, 1, 1]),
    "T* = (−1, 3/2, 1/2)": _exact([-1, F(3, 2), F(1, 2)]),
}
ORDERS = ["C0", "C1", "C2", "C3"]
JOIN_SAMPLES = 8
JOIN_COLOURS = [style.PALETTE["sky"], style.PALETTE["yellow"]]
JOIN_FLOOR = -16.0


def join_bump(n: int) -> np.ndarray:
    """What the neighbour's free rows add to the extension: i/2 on row i (so the free row r + 1
    breaks the order r + 1)."""
    return np.array([F(int(i), 2) for i in triangular.indices(n)[:, 0]], dtype=object)


def join_net(u_star, r: int) -> np.ndarray:
    """The neighbour's net over T* T2 T3: rows 0..r forced by (34), the others the extension plus the bump."""
    ext = convexity.extension(JOIN_CUBIC, u_star)
    return convexity.join(JOIN_CUBIC, u_star, r, ext + join_bump(triangular.degree(JOIN_CUBIC)))


def row_path(n: int, r: int) -> np.ndarray:
    """The rows i = 0..r of a net (flat indices), joined back and forth along edges of the net."""
    ijk = triangular.indices(n)
    path = []
    for i in range(r + 1):
        row = np.flatnonzero(ijk[:, 0] == i)
        row = row[np.argsort(-ijk[row, 1])]  # j descending: from the T2 side to the T3 side
        path.extend((row[::-1] if i % 2 else row).tolist())
    return np.array(path, dtype=np.int64)


def join_readout(u_star, r: int, c) -> str:
    order = convexity.continuity_order(JOIN_CUBIC, c, u_star)
    rows = convexity.edge_rows(c, 1)
    forced = "; ".join(f"row {i}: " + ", ".join(fmt(x) for x in rows[i]) for i in range(r + 1))
    free = "; ".join(f"row {i}: " + ", ".join(fmt(x) for x in rows[i]) for i in range(r + 1, len(rows)))
    star = ", ".join(fmt(x) for x in u_star)
    text = f"T* = ({star}); forced by (34): {forced}"
    if free:
        text += f"; free: {free}"
    return text + f";  cagd measures the join: C{order}" + (" (the same cubic)" if order == len(rows) - 1 else "")


def star_triangle(u_star) -> np.ndarray:
    """T* T2 T3 in Cartesian coordinates (T* from its area coordinates w.r.t. DOMAIN)."""
    t = DOMAIN.copy()
    t[0] = barycentric.to_cartesian(DOMAIN, _float(u_star))
    return t


@register("C8.T8.8-join")
def join_figure(star: str = "T* = (−2, 3/2, 3/2) (Chang's example)", r: str = "C2"):
    """C8.T8.7, C8.T8.8, Chang figs 8.6 - 8.11: a C^r join of two cubic patches across T2T3."""
    n = triangular.degree(JOIN_CUBIC)
    v = triangular.nodes(JOIN_SAMPLES)
    m = triangular.count(JOIN_SAMPLES)
    size = triangular.count(n)
    tri = triangular.subtriangles(JOIN_SAMPLES).astype(np.int64)
    lines = net_lines(n)
    own = surface_columns(_float(JOIN_CUBIC), v)
    own_net = net_columns(_float(JOIN_CUBIC))

    def compute(star, r):
        u_star, order = STARS[star], ORDERS.index(r)
        c = join_net(u_star, order)
        T = star_triangle(u_star)
        theirs, their_net = surface_columns(_float(c), v, T), net_columns(_float(c), T)
        path = row_path(n, order)
        floor = np.array([DOMAIN[1], DOMAIN[0], DOMAIN[2], T[0], DOMAIN[1], DOMAIN[2]])  # T2 T1 T3 T* T2 T3
        return {"surface": {k: np.concatenate([own[k], theirs[k]]) for k in own},
                "net": {k: np.concatenate([own_net[k], their_net[k]]) for k in own_net},
                "forced rows": {k: their_net[k][path] for k in their_net},
                "domain": {"x": floor[:, 0], "y": floor[:, 1], "z": np.full(len(floor), JOIN_FLOOR)},
                "readout": {"text": [join_readout(u_star, order, c)]}}

    controls = [Choice("star", "T*", list(STARS), star), Choice("r", "continuity asked for", ORDERS, r)]
    fig = Figure("C8.T8.8-join", compute, controls,
                 caption="Joining two cubic patches across the edge T₂T₃ (Farin's theorem C8.T8.8). Chang's cubic "
                         "(sky blue) lives over T₁T₂T₃; a second cubic (yellow) over T*T₂T₃, with T* beyond the "
                         "edge (the domain is drawn grey underneath). For a join of order r, the rows 0, …, r of "
                         "the second net (counted from the edge; vermilion) are forced by (34): they are de "
                         "Casteljau's values of the first net at T*. The other rows are free; here they are "
                         "those of the natural extension plus a bump, so the join is exactly C^r, as cagd "
                         "measures in the line above. Choose T* and r from the menus; C3 gives the same cubic "
                         "continued. Drag in the view to turn it.",
                 alt="Two curved triangular surfaces, sky blue and yellow, meeting along a common edge above a grey "
                     "quadrilateral domain, each with its black control net of ten points; the rows of the yellow "
                     "net nearest the edge are traced in vermilion; two menus choose the point T* and the order "
                     "of continuity; a line of text lists the forced and free rows and the measured order.")
    view = view3d.surface_view(fig, surface="surface", triangles=np.vstack([tri, tri + m]),
                               fronts=[JOIN_COLOURS[0]] * len(tri) + [JOIN_COLOURS[1]] * len(tri),
                               net="net", net_lines=[line + k * size for k in range(2) for line in lines],
                               points=False, curves={"forced rows": FAIL, "domain": style.GUIDE},
                               bounds=((0, 2.3), (0, 1.35), (JOIN_FLOOR, 23)),
                               z_scale=0.06, azimuth=-60, elevation=20,  # heights up to 23: squashed
                               title="a C^r join across T₂T₃")
    fig.layout = fig.with_readout("readout", view.layout)
    fig.view = view
    return fig


# -- C8.6: the split of a convex net ----------------------------------------------------------------

#: u1^2 + u2^2 + u3^2 (x^2 + y^2 on the equilateral triangle, up to a plane) elevated to degree 3
SPLIT_CUBIC = triangular.elevate(_exact([1, 0, 0, 1, 0, 1]))
SPLIT_POINTS = {
    "the centroid (1/3, 1/3, 1/3) (figs. 8.14, 8.15)": _exact([F(1, 3)] * 3),
    "P = (1/2, 1/4, 1/4)": _exact([F(1, 2), F(1, 4), F(1, 4)]),
    "P = (1/5, 2/5, 2/5)": _exact([F(1, 5), F(2, 5), F(2, 5)]),
}
PIECE_NAMES = ["PT₂T₃", "T₁PT₃", "T₁T₂P"]


def split_readout(pieces) -> str:
    parts = []
    for name, piece in zip(PIECE_NAMES, pieces):
        failing = piece.inequalities.failing
        values = ", ".join(fmt(piece.inequalities.values[t]) for t in failing)
        net = "convex net" if piece.convex else f"net not convex ({len(failing)} of 9 fail: {values})"
        parts.append(f"{name}: {net}, {'weakly convex' if piece.weakly_convex else 'not weakly convex'}")
    return ";  ".join(parts)


@register("C8.6-centroid-split")
def split_figure(point: str = "the centroid (1/3, 1/3, 1/3) (figs. 8.14, 8.15)"):
    """C8.6, Chang figs 8.14, 8.15: a convex cubic net split at a point; which pieces' nets stay convex."""
    n = 3
    v = triangular.nodes(JOIN_SAMPLES)
    m = triangular.count(JOIN_SAMPLES)
    tri = triangular.subtriangles(JOIN_SAMPLES).astype(np.int64)
    size = triangular.count(n)

    def compute(point):
        P = SPLIT_POINTS[point]
        pieces = convexity.split_convexity(SPLIT_CUBIC, P)
        triangles = piece_triangles(_float(P))
        surf = [surface_columns(_float(p.net), v, T) for p, T in zip(pieces, triangles)]
        nets = [net_columns(_float(p.net), T) for p, T in zip(pieces, triangles)]
        fails = [failing_patches(p.net, T) for p, T in zip(pieces, triangles)]
        return {"surface": {k: np.concatenate([s[k] for s in surf]) for k in surf[0]},
                "net": {k: np.concatenate([s[k] for s in nets]) for k in nets[0]},
                "pieces": {"xs": [T[:, 0] for T in triangles], "ys": [T[:, 1] for T in triangles],
                           "color": PIECE_COLOURS},
                "failing": {k: sum((f[k] for f in fails), []) for k in ("xs", "ys")},
                "readout": {"text": [split_readout(pieces)]}}

    fig = Figure("C8.6-centroid-split", compute, [Choice("point", "split at", list(SPLIT_POINTS), point)],
                 caption="Subdivision does not keep the convexity of a B-net. The cubic net of u₁² + u₂² + u₃² "
                         "(x² + y² on this triangle, up to a plane) is convex. Split at the centroid (Chang's "
                         "figs. 8.14, 8.15), the patch is three convex pieces (sky blue, yellow, pink), each with "
                         "its own net; beside the view, the pairs of small triangles of the pieces' nets where "
                         "an inequality (15) fails are shaded vermilion: every piece's net fails at the three "
                         "inner edges parallel to its outer edge. Every piece's net stays weakly convex (Feng, Chen and Zhou), as "
                         "the line above says. The menu moves P.",
                 alt="Three coloured pieces of a bowl-shaped triangular surface meeting above a point P, each with "
                     "its black control net of ten points; beside it the flat triangle cut at P into three "
                     "triangles in the pieces' colours, with the small triangles where a piece's net is not "
                     "convex shaded vermilion; a menu chooses P; a line of text says for each piece whether its "
                     "net is convex and weakly convex.")
    view = view3d.surface_view(fig, surface="surface", triangles=np.vstack([tri + k * m for k in range(3)]),
                               fronts=[c for c in PIECE_COLOURS for _ in range(len(tri))],
                               net="net", net_lines=[line + k * size for k in range(3) for line in net_lines(n)],
                               points=False, bounds=((0, 1), (0, 0.87), (0, 1.1)), z_scale=0.6, azimuth=-60,
                               elevation=30, title="three pieces of a convex patch")
    flat = domain_plot("the pieces' nets: (15)")
    flat.patches("xs", "ys", source=fig.source("pieces"), fill_color="color", fill_alpha=0.6,
                 line_color=style.POLYGON, line_width=1.5)
    flat.patches("xs", "ys", source=fig.source("failing"), fill_color=FAIL, fill_alpha=0.55, line_color=FAIL,
                 line_width=1)
    fig.layout = fig.with_readout("readout", view.beside(flat))
    fig.view = view
    return fig


# -- C8.4: net lines ----------------------------------------------------------------------------------

#: cubic nets (b300, b210, b201, b120, b111, b102, b030, b021, b012, b003), exact
NET_LINE_NETS = {
    "u₁² + u₂² + u₃²: a convex net": SPLIT_CUBIC,
    "−u₁² + 2u₂² + 2u₃² (C8.3): weakly convex": triangular.elevate(_exact([-1, 0, 0, 2, 0, 2])),
    "2u₁u₂: a saddle": triangular.elevate(_exact([0, 1, 0, 0, 0, 0])),
    "Chang's cubic (C5.T5.1)": _exact(CHANG_CUBIC.astype(int)),
}
DIRECTIONS = ["1", "2", "3"]
LINE_COLOURS = style.SERIES[:4]  # line m = 0..3 of the chosen direction
OTHER_LINES = 2 * 3  # the lines 1..3 of the two other directions (line 0 is a point)
NET_LINE_BOUNDS = ((0, 1), (0, 0.87), (-1.2, 4.2))
LINE_SAMPLES = 41


def _points3d(net) -> np.ndarray:
    """The net's control points (x, y, z) as a net of 3-vectors, for :func:`convexity.net_lines`."""
    cols = net_columns(_float(net))
    return np.column_stack([cols["x"], cols["y"], cols["z"]])


def _polyline(points) -> dict:
    return {"x": points[:, 0], "y": points[:, 1], "z": points[:, 2]}


def net_line_readout(net, direction: int) -> str:
    lines = convexity.net_lines(net, direction)
    bad = []
    for m, row in enumerate(lines):
        second = [row[l] - 2 * row[l + 1] + row[l + 2] for l in range(len(row) - 2)]
        if any(x < 0 for x in second):
            bad.append(f"line {m}: second differences {', '.join(fmt(x) for x in second)}")
    sub = str(direction).translate(_SUB)
    if convexity.net_lines_convex(net, direction):
        text = (f"all net lines of direction {direction} are convex, so the patch is convex along every "
                f"line u{sub} = const")
    else:
        text = f"not all net lines of direction {direction} are convex ({'; '.join(bad)})"
    weak = "weakly convex" if convexity.is_weakly_convex_net(net) else "not weakly convex"
    own = "convex" if convexity.is_convex_net(net) else "not convex"
    return f"{text};  the net is {own}, {weak}"


@register("C8.4-net-lines")
def net_lines_figure(net: str = "−u₁² + 2u₂² + 2u₃² (C8.3): weakly convex", direction: str = "3"):
    """C8.4, C8.T8.6, Chang fig. 8.4: the net lines of one direction, as polylines and as Bernstein polygons."""
    n = 3
    u = triangular.nodes(SAMPLES)
    t = np.linspace(0.0, 1.0, LINE_SAMPLES)

    def compute(net, direction):
        b, d = NET_LINE_NETS[net], int(direction)
        rows = convexity.net_lines(b, d)
        points = _points3d(b)
        shown = convexity.net_lines(points, d)
        others = [convexity.net_lines(points, e)[1:] for e in (1, 2, 3) if e != d]
        out = {"surface": surface_columns(_float(b), u), "net": net_columns(_float(b))}
        for m in range(1, n + 1):
            out[f"line {m}"] = _polyline(shown[m])
        for k, p in enumerate(line for group in others for line in group):
            out[f"other {k}"] = _polyline(p)
        out["polygons"] = {"xs": [np.linspace(0.0, 1.0, len(r)) for r in rows], "ys": [_float(r) for r in rows],
                           "color": LINE_COLOURS}
        out["polygon points"] = {"x": np.concatenate([np.linspace(0.0, 1.0, len(r)) for r in rows]),
                                 "y": np.concatenate([_float(r) for r in rows]),
                                 "color": [LINE_COLOURS[m] for m, r in enumerate(rows) for _ in r]}
        out["line curves"] = {"xs": [t] * len(rows), "ys": [bernstein.evaluate(_float(r), t) for r in rows],
                              "color": LINE_COLOURS}
        out["readout"] = {"text": [net_line_readout(b, d)]}
        return out

    controls = [Choice("net", "cubic patch", list(NET_LINE_NETS), net),
                Choice("direction", "direction", DIRECTIONS, direction)]
    fig = Figure("C8.4-net-lines", compute, controls,
                 caption="The net lines of a cubic B-net (Chang's fig. 8.4). Choose a patch and a direction: the "
                         "net lines of that direction, the polylines of the net over the lines u_d = k/3, are drawn "
                         "in colour in the 3-D view (line m has m + 1 points: lines 1, 2, 3 in vermilion, green and "
                         "orange; line 0 is a corner point, blue beside; the other net lines are black). Beside "
                         "the view, each "
                         "line's coefficients are drawn as a Bernstein control polygon over [0, 1], in the same "
                         "colour, with its polynomial. A net line is convex when its polygon has no downward "
                         "kink, inequality (22); by Theorem 8.6 the patch is then convex along every line "
                         "u_d = const. The weakly convex net of C8.3 has convex lines in all three directions "
                         "although its net is not convex; the saddle and Chang's cubic have a direction whose "
                         "lines are not. The line "
                         "above says what cagd finds. Drag in the view, or use the sliders, to turn it.",
                 alt="Two menus choose one of four cubic patches and a direction 1, 2 or 3; a shaded curved "
                     "triangular surface with its ten control points in a 3-D view, the net lines of the chosen "
                     "direction traced in blue, vermilion, green and orange and the other net lines in black; "
                     "beside it a small plot of the same lines as control polygons with their polynomial "
                     "curves in the same colours; a line of text says whether all lines of that direction "
                     "are convex and whether the net is convex and weakly convex.")
    curves = {f"line {m}": LINE_COLOURS[m] for m in range(1, n + 1)}
    curves.update({f"other {k}": view3d.NET for k in range(OTHER_LINES)})
    view = view3d.surface_view(fig, surface="surface", triangles=triangular.subtriangles(SAMPLES).astype(np.int64),
                               net="net", net_lines=[], curves=curves, bounds=NET_LINE_BOUNDS, z_scale=0.35,
                               azimuth=-120, elevation=35, title="the net lines of one direction")
    flat = style.new_plot("as Bernstein polygons", x_range=(-0.05, 1.05), y_range=(-1.2, 4.2),
                          tools="", height=1, x_label="t")
    flat.sizing_mode = "fixed"
    flat.width, flat.height = DOMAIN_VIEW_WIDTH, 260
    flat.multi_line("xs", "ys", source=fig.source("line curves"), line_color="color", line_width=style.CURVE_WIDTH)
    flat.multi_line("xs", "ys", source=fig.source("polygons"), line_color="color", line_width=style.POLYGON_WIDTH,
                    line_dash="dashed")
    flat.scatter("x", "y", source=fig.source("polygon points"), line_color="color", fill_color="white",
                 line_width=2, size=style.POINT_SIZE)
    fig.layout = fig.with_readout("readout", view.beside(flat))
    fig.view = view
    return fig


# -- C8.6: Grandine's example ---------------------------------------------------------------------------

GRANDINE_NET, GRANDINE_STAR, _ = convexity.grandine_example(3)
GRANDINE_STARS = {
    "T* = (−1, −1/2, 5/2) (Grandine's example)": GRANDINE_STAR,
    "T* = (−1, 5/2, −1/2)": _exact([-1, F(5, 2), F(-1, 2)]),
    "T* = (−1, 1, 1): a convex quadrilateral": _exact([-1, 1, 1]),
}
GRANDINE_FLOOR = 0.0


def grandine_readout(o) -> str:
    star = ", ".join(fmt(x) for x in o.u_star)
    quad = "convex" if o.quadrilateral_convex else "not convex"
    own = "; ".join(f"({fmt(a)}, {fmt(b)}, {fmt(c)})" for a, b, c in o.own)
    forced = "; ".join(f"({fmt(a)}, {fmt(b)})" for a, b in o.forced)
    text = (f"T* = ({star}): T₁T₂T*T₃ is {quad};  at the edge, b's Δ₂b, Δ₃b, (Δ₂ + Δ₃)b = {own};  "
            f"forced by C1: Δ₂c, Δ₃c = {forced};  ")
    if o.neighbour_can_be_convex:
        return text + "no forced difference is negative: the neighbour's net can be convex"
    planar = "" if o.coplanar else " (the seven points of fig. 8.13 are not coplanar)"
    return text + "a forced difference is negative: no C1 neighbour's net can be convex" + planar


@register("C8.6-grandine")
def grandine_figure(star: str = "T* = (−1, −1/2, 5/2) (Grandine's example)"):
    """C8.6, Chang figs 8.12, 8.13: Grandine's obstruction to convex nets joined C1."""
    n = triangular.degree(GRANDINE_NET)
    v = triangular.nodes(JOIN_SAMPLES)
    m = triangular.count(JOIN_SAMPLES)
    size = triangular.count(n)
    tri = triangular.subtriangles(JOIN_SAMPLES).astype(np.int64)
    lines = net_lines(n)
    own = surface_columns(_float(GRANDINE_NET), v)
    own_net = net_columns(_float(GRANDINE_NET))

    def compute(star):
        u_star = GRANDINE_STARS[star]
        o = convexity.c1_obstruction(GRANDINE_NET, u_star)
        c = convexity.join(GRANDINE_NET, u_star, 1)  # rows 0, 1 forced; the others from the extension
        T = star_triangle(u_star)
        theirs, their_net = surface_columns(_float(c), v, T), net_columns(_float(c), T)
        path = row_path(n, 1)
        floor = np.array([DOMAIN[1], DOMAIN[0], DOMAIN[2], T[0], DOMAIN[1], DOMAIN[2]])  # T2 T1 T3 T* T2 T3
        return {"surface": {k: np.concatenate([own[k], theirs[k]]) for k in own},
                "net": {k: np.concatenate([own_net[k], their_net[k]]) for k in own_net},
                "forced rows": {k: their_net[k][path] for k in their_net},
                "domain": {"x": floor[:, 0], "y": floor[:, 1], "z": np.full(len(floor), GRANDINE_FLOOR)},
                "readout": {"text": [grandine_readout(o)]}}

    fig = Figure("C8.6-grandine", compute, [Choice("star", "T*", list(GRANDINE_STARS), star)],
                 caption="Grandine's example (Chang's figs. 8.12, 8.13). The convex, nowhere flat cubic net of "
                         "u₁² + u₂² + u₃² (sky blue) lives over T₁T₂T₃; a neighbour (yellow) over T*T₂T₃ joins "
                         "it C1 across T₂T₃, so its rows 0 and 1 (vermilion) are forced; its top rows are those "
                         "of the natural extension. The domain is drawn grey underneath. With Grandine's "
                         "T* = (−1, −1/2, 5/2) the quadrilateral T₁T₂T*T₃ is not convex, and the forced second "
                         "differences Δ₃c of the neighbour's net are −2/3 < 0: no C1 neighbour can have a convex "
                         "net, whatever its free rows. The second T* is the mirror case; the third makes the "
                         "quadrilateral convex, and then nothing forbids a convex neighbour. The line above gives "
                         "cagd's numbers. Drag in the view to turn it.",
                 alt="Two curved triangular surfaces, sky blue and yellow, meeting along a common edge above a "
                     "grey quadrilateral domain, each with its black control net of ten points; the two rows of "
                     "the yellow net nearest the edge are traced in vermilion; a menu chooses the point T*; a "
                     "line of text gives the second differences of both nets at the edge and says whether the "
                     "neighbour's net can be convex.")
    view = view3d.surface_view(fig, surface="surface", triangles=np.vstack([tri, tri + m]),
                               fronts=[JOIN_COLOURS[0]] * len(tri) + [JOIN_COLOURS[1]] * len(tri),
                               net="net", net_lines=[line + k * size for k in range(2) for line in lines],
                               points=False, curves={"forced rows": FAIL, "domain": style.GUIDE},
                               bounds=((0, 2.3), (-0.45, 2.2), (GRANDINE_FLOOR, 7.6)),
                               z_scale=0.15, azimuth=-60, elevation=20, title="a C1 neighbour of a convex net")
    fig.layout = fig.with_readout("readout", view.layout)
    fig.view = view
    return fig
