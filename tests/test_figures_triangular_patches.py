"""The figures of Chapter 5 (book/triangular-patches.md) show what cagd says, checked independently.

* C5.1: the readout's numbers are barycentric.coordinates of P, recomputed here from signed areas
  (shoelace formula); the sub-triangles are P T2 T3, T1 P T3, T1 T2 P and are hatched exactly when
  their signed area is negative; the 7 shaded regions carry the sign patterns of their points;
* C5.3: the surface is the cubic patch of the net (evaluated here by the explicit trinomial sum),
  its normals are (-p_x, -p_y, 1) (checked against finite differences of the patch), the net is
  drawn at the nodes with its three families of rows, and the drag maps follow dragged heights.
"""

from __future__ import annotations

import math
import re

import numpy as np
import pytest

from cagd import barycentric, triangular
from cagd.plot.figures import triangular_patches as tp

T = tp.AREA_TRIANGLE


def _signed_area(a, b, c) -> float:
    return 0.5 * ((b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]))


def _numbers(text: str) -> list[float]:
    return [float(v.replace("−", "-")) for v in re.findall(r"(?:= |sum )(−?\d+\.\d+)", text)]


@pytest.mark.parametrize("x, y", [(0.5, 0.3), (1.4, 0.9), (-0.5, -0.5), (0.2, 1.3), (1.6, -0.6), (0.5, 0.0)])
def test_C5_1_area_readout_is_the_ratio_of_signed_areas(x, y):
    fig = tp.area_coordinates_figure()
    shown = fig.compute(x=x, y=y)
    P = (x, y)
    whole = _signed_area(*T)
    expected = [_signed_area(P, T[1], T[2]) / whole, _signed_area(T[0], P, T[2]) / whole,
                _signed_area(T[0], T[1], P) / whole]
    np.testing.assert_allclose(barycentric.coordinates(T, np.array(P)), expected, atol=1e-12)
    text = shown["readout"]["text"][0]
    u1, u2, u3, total = _numbers(text)
    np.testing.assert_allclose([u1, u2, u3], expected, atol=5e-4)
    assert total == pytest.approx(1.0, abs=1e-9)
    region = barycentric.REGIONS[int(barycentric.region(np.array(expected), tol=1e-12))]
    assert text.endswith(region.replace("T1", "T₁").replace("T2", "T₂").replace("T3", "T₃"))
    # the three sub-triangles, hatched when clockwise
    sub = shown["sub-triangles"]
    tris = [[P, T[1], T[2]], [T[0], P, T[2]], [T[0], T[1], P]]
    for k, tri in enumerate(tris):
        np.testing.assert_allclose(np.column_stack([sub["xs"][k], sub["ys"][k]]), tri, atol=1e-15)
        assert (sub["hatch"][k] != " ") == (_signed_area(*tri) < -1e-12)
    assert shown["P"] == {"x": [x], "y": [y]}


def test_C5_1_the_slider_grid_reaches_every_one_of_the_seven_regions():
    fig = tp.area_coordinates_figure()
    seen = set()
    for values in fig.frame_values():
        u = barycentric.coordinates(T, np.array([values["x"], values["y"]]))
        seen.add(int(barycentric.region(u)))
    assert seen == set(range(7))


def test_C5_1_shaded_regions_have_the_sign_pattern_they_are_labelled_with():
    regions = tp.sign_regions()
    assert len(regions) == 7
    rng = np.random.default_rng(3)
    for r, pattern in zip(regions, barycentric.REGION_SIGNS):
        # random convex combinations of the polygon's vertices lie in the region
        w = rng.dirichlet(np.ones(len(r)), size=50)
        u = barycentric.coordinates(T, w @ r)
        inner = np.all(np.abs(u) > 1e-9, axis=1)
        assert np.all(np.sign(u[inner]) == np.array(pattern)), pattern
    # together they tile the plot's rectangle
    area = sum(abs(_shoelace(r)) for r in regions)
    assert area == pytest.approx((tp.AREA_X[1] - tp.AREA_X[0]) * (tp.AREA_Y[1] - tp.AREA_Y[0]), rel=1e-12)


def _shoelace(poly) -> float:
    x, y = poly[:, 0], poly[:, 1]
    return 0.5 * float(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1)))


def _trinomial_patch(net, u) -> np.ndarray:
    n = triangular.degree(net)
    out = np.zeros(len(u))
    for b, (i, j, k) in zip(net, triangular.indices(n)):
        c = math.factorial(n) // (math.factorial(i) * math.factorial(j) * math.factorial(k))
        out += b * c * u[:, 0] ** i * u[:, 1] ** j * u[:, 2] ** k
    return out


def test_C5_3_cubic_figure_shows_the_patch_its_normals_and_its_net():
    fig = tp.cubic_patch_figure()
    shown = fig.compute()
    u = triangular.nodes(tp.SAMPLES)
    surface = shown["surface"]
    np.testing.assert_allclose(surface["z"], _trinomial_patch(tp.CHANG_CUBIC, u), atol=1e-12)
    np.testing.assert_allclose(np.column_stack([surface["x"], surface["y"]]),
                               u @ tp.DOMAIN, atol=1e-15)
    # normals (-p_x, -p_y, 1) against central differences of the patch in x and y
    h = 1e-6
    xy = np.column_stack([surface["x"], surface["y"]])
    for column, step in (("nx", [h, 0]), ("ny", [0, h])):
        plus = barycentric.coordinates(tp.DOMAIN, xy + step)
        minus = barycentric.coordinates(tp.DOMAIN, xy - step)
        derivative = (_trinomial_patch(tp.CHANG_CUBIC, plus) - _trinomial_patch(tp.CHANG_CUBIC, minus)) / (2 * h)
        np.testing.assert_allclose(surface[column], -derivative, atol=1e-6)
    assert np.all(surface["nz"] == 1)
    # the net: heights at the nodes, corners interpolated
    net = shown["net"]
    np.testing.assert_allclose(net["z"], tp.CHANG_CUBIC)
    np.testing.assert_allclose(np.column_stack([net["x"], net["y"]]), triangular.nodes(3) @ tp.DOMAIN, atol=1e-15)
    for corner, index in zip(tp.DOMAIN, (0, 6, 9)):
        k = int(np.argmin(np.sum((xy - corner) ** 2, axis=1)))
        assert surface["z"][k] == pytest.approx(tp.CHANG_CUBIC[index], abs=1e-12)


def test_C5_3_net_lines_are_the_rows_in_the_three_directions():
    lines = tp.net_lines(3)
    ijk = triangular.indices(3)
    assert len(lines) == 9
    for c in range(3):
        for v, line in enumerate(lines[3 * c:3 * c + 3]):
            assert np.all(ijk[line, c] == v) and len(line) == 4 - v
            # consecutive points are neighbours of the net (an edge of S_3(T))
            assert np.all(np.abs(np.diff(ijk[line], axis=0)).sum(axis=1) == 2)
    edges = {tuple(sorted(e)) for line in lines for e in zip(line[:-1], line[1:])}
    assert len(edges) == 3 * 3 * 4 // 2  # every edge of the net, once


def test_C5_3_dragged_heights_move_the_surface_as_cagd_evaluates_it():
    fig = tp.cubic_patch_figure()
    rng = np.random.default_rng(11)
    heights = tp.CHANG_CUBIC + rng.uniform(-1, 1, 10)
    expected = fig.compute(heights=heights)
    u = triangular.nodes(tp.SAMPLES)
    np.testing.assert_allclose(expected["surface"]["z"], triangular.evaluate(heights, u), atol=1e-12)
    for m in fig.drag.maps:
        np.testing.assert_allclose(np.asarray(m.matrix) @ heights, expected[m.target][m.column], atol=1e-12)
    assert fig.drag.points == "net" and set(fig.drag.pinned) == {"x", "y"}
    assert getattr(fig, "view", None) is not None


def test_C5_3_boundary_curves_are_the_patch_along_the_edges_and_follow_a_drag():
    fig = tp.cubic_patch_figure()
    heights = tp.CHANG_CUBIC + np.random.default_rng(5).uniform(-1, 1, 10)
    shown = fig.compute(heights=heights)
    edge = shown["boundary"]
    xy = np.column_stack([edge["x"], edge["y"]])
    u = barycentric.coordinates(tp.DOMAIN, xy)
    assert np.all(np.min(np.abs(u), axis=1) < 1e-12)  # on the edges of the domain
    np.testing.assert_allclose(edge["z"], _trinomial_patch(heights, u), atol=1e-12)
    assert len(edge["z"]) == 3 * tp.EDGE_SAMPLES


def test_C5_3_corner_triangles_are_the_nets_corner_triangles():
    """Chang fig. 5.6: at T1 the points b300, b210, b201; at T2 b120, b030, b021; at T3 b102, b012, b003
    (in the order of de Casteljau's level 2 at the corner: e_a added to (n - 1) times the corner)."""
    fig = tp.cubic_patch_figure()
    heights = np.arange(10.0) ** 2
    shown = fig.compute(heights=heights)
    net_xy = triangular.nodes(3) @ tp.DOMAIN
    corners = {1: [(3, 0, 0), (2, 1, 0), (2, 0, 1)], 2: [(1, 2, 0), (0, 3, 0), (0, 2, 1)],
               3: [(1, 0, 2), (0, 1, 2), (0, 0, 3)]}
    for c, triples in corners.items():
        drawn = shown[f"tangent plane at T{c}"]
        flat = [triangular.index(i, j, k, 3) for i, j, k in triples]
        flat.append(flat[0])  # closed
        np.testing.assert_allclose(drawn["z"], heights[flat], atol=1e-12)
        np.testing.assert_allclose(np.column_stack([drawn["x"], drawn["y"]]), net_xy[flat], atol=1e-15)


def _piece_vertices(P):
    T = tp.DOMAIN
    p = np.asarray(P, dtype=float) @ T
    return [np.array([p, T[1], T[2]]), np.array([T[0], p, T[2]]), np.array([T[0], T[1], p])]


@pytest.mark.parametrize("u1, u2", [(0.4, 0.25), (0.1, 0.1), (0.7, 0.25), (0.55, 0.55)])
def test_C5_T5_2_subdivision_figure_draws_three_pieces_that_are_the_patch(u1, u2):
    fig = tp.subdivision_figure()
    shown = fig.compute(u1=u1, u2=u2)
    P = np.array([u1, u2, 1 - u1 - u2])
    m = triangular.count(tp.PIECE_SAMPLES)
    v = triangular.nodes(tp.PIECE_SAMPLES)
    surface, net = shown["surface"], shown["net"]
    assert len(surface["z"]) == 3 * m and len(net["z"]) == 30
    for k, T in enumerate(_piece_vertices(P)):
        part = slice(k * m, (k + 1) * m)
        xy = np.column_stack([surface["x"][part], surface["y"][part]])
        np.testing.assert_allclose(xy, v @ T, atol=1e-15)
        # each piece's points lie on the whole patch, evaluated here by the trinomial sum
        whole = _trinomial_patch(tp.CHANG_CUBIC, barycentric.coordinates(tp.DOMAIN, xy))
        np.testing.assert_allclose(surface["z"][part], whole, atol=1e-12)
        # the piece's net is the net of the same cubic over that triangle (Chang & Davis 1984)
        vertices = barycentric.coordinates(tp.DOMAIN, T)
        np.testing.assert_allclose(net["z"][10 * k:10 * (k + 1)], triangular.restrict(tp.CHANG_CUBIC, vertices),
                                   atol=1e-12)
        np.testing.assert_allclose(np.column_stack([net["x"], net["y"]])[10 * k:10 * (k + 1)],
                                   triangular.nodes(3) @ T, atol=1e-15)
    # the corner P of every piece is the point of the patch at P: 119/64 at (1/4, 1/4, 1/2)
    assert net["z"][0] == pytest.approx(_trinomial_patch(tp.CHANG_CUBIC, P[None])[0], abs=1e-12)
    gap = float(re.search(r"sample points: (\S+)$", shown["readout"]["text"][0]).group(1).replace("−", "-"))
    assert gap < 1e-13
    assert ("outside" in shown["readout"]["text"][0]) == (P[2] < 0)
    # the flat domain beside the view: P and the three triangles it cuts
    p = P @ tp.DOMAIN
    assert shown["P"]["x"][0] == pytest.approx(p[0], abs=1e-15) and shown["P"]["y"][0] == pytest.approx(p[1], abs=1e-15)
    for k, T in enumerate(_piece_vertices(P)):
        np.testing.assert_allclose(np.column_stack([shown["domain pieces"]["xs"][k], shown["domain pieces"]["ys"][k]]),
                                   T, atol=1e-15)


def test_C5_T5_2_no_slider_stop_puts_P_on_an_edge_and_the_pieces_have_their_colours():
    fig = tp.subdivision_figure()
    frames = list(fig.frame_values())
    assert len(frames) == 25
    assert all(abs(f["u1"] + f["u2"] - 1) > 0.01 for f in frames)  # no flat piece
    assert any(f["u1"] + f["u2"] > 1 for f in frames) and any(f["u1"] + f["u2"] < 1 for f in frames)
    spec = fig.view.spec
    per_piece = len(spec.triangles) // 3
    assert [spec.fronts[k * per_piece] for k in range(3)] == tp.PIECE_COLOURS
    assert len(set(spec.fronts)) == 3


@pytest.mark.parametrize("u1, u2", [(0.25, 0.25), (0.0, 0.5), (0.75, 0.75), (0.125, 0.0)])
def test_C5_T5_1_de_casteljau_figure_shows_the_levels_the_value_and_the_tangent_plane(u1, u2):
    fig = tp.de_casteljau_figure()
    shown = fig.compute(u1=u1, u2=u2)
    u = np.array([u1, u2, 1 - u1 - u2])
    xy = u @ tp.DOMAIN
    value = float(_trinomial_patch(tp.CHANG_CUBIC, u[None])[0])
    # the vertical line ends at the point of the patch: (P; B^3(P))
    top = [shown["height"][c][-1] for c in ("x", "y", "z")]
    np.testing.assert_allclose(top, [xy[0], xy[1], value], atol=1e-12)
    assert f"{value:.6g}".replace("-", "−") in shown["readout"]["text"][0]
    # the flat domain beside the view: P, joined to the three vertices
    assert [shown["P"]["x"][0], shown["P"]["y"][0]] == pytest.approx(list(xy), abs=1e-15)
    for line, vertex in zip(zip(shown["domain lines"]["xs"], shown["domain lines"]["ys"]), tp.DOMAIN):
        np.testing.assert_allclose(np.array(line).T, [xy, vertex], atol=1e-15)
    # level 2: three points whose plane is the tangent plane: it contains the point and its normal
    # is (-p_x, -p_y, 1) (from the gradient, by finite differences of the explicit patch)
    tri = np.column_stack([shown["level 2"][c][:3] for c in ("x", "y", "z")])
    normal = np.cross(tri[1] - tri[0], tri[2] - tri[0])
    h = 1e-6
    grad = [(_trinomial_patch(tp.CHANG_CUBIC, barycentric.coordinates(tp.DOMAIN, (xy + d)[None]))[0]
             - _trinomial_patch(tp.CHANG_CUBIC, barycentric.coordinates(tp.DOMAIN, (xy - d)[None]))[0]) / (2 * h)
            for d in (np.array([h, 0]), np.array([0, h]))]
    expected = np.array([-grad[0], -grad[1], 1.0])
    np.testing.assert_allclose(normal / normal[2], expected, atol=1e-5)
    assert abs(np.dot(normal, np.array(top) - tri[0])) < 1e-9
    # level 1: six points, each the u-combination of a small triangle of the net (16)
    points = np.column_stack([tp.net_columns(tp.CHANG_CUBIC)[c] for c in ("x", "y", "z")])
    level1 = np.column_stack([shown["level 1"][c] for c in ("x", "y", "z")])
    ijk = triangular.indices(3)
    for a, (i, j, k) in enumerate(triangular.indices(2)):
        corners = [int(np.flatnonzero((ijk == t).all(axis=1))[0]) for t in ([i + 1, j, k], [i, j + 1, k], [i, j, k + 1])]
        expected_point = u @ points[corners]
        assert np.min(np.abs(level1 - expected_point).sum(axis=1)) < 1e-12
    # the tangent plane drawn is the level-2 triangle scaled about the point
    plane = np.column_stack([shown["tangent plane"][c][:3] for c in ("x", "y", "z")])
    np.testing.assert_allclose(plane, np.array(top) + tp.TANGENT_SCALE * (tri - np.array(top)), atol=1e-12)


def test_C5_T5_1_the_figure_at_one_quarter_one_quarter_one_half_shows_119_over_64():
    shown = tp.de_casteljau_figure().compute(u1=0.25, u2=0.25)
    assert shown["height"]["z"][-1] == 119 / 64


def test_C5_T5_3_net_path_runs_along_every_edge_of_the_net_and_only_along_edges():
    for n in (1, 2, 4, 9, 30):
        path = tp.net_path(n)
        ijk = triangular.indices(n)
        assert np.all(np.abs(np.diff(ijk[path], axis=0)).sum(axis=1) == 2)  # each step is an edge of S_n(T)
        edges = {tuple(sorted(e)) for e in zip(path[:-1].tolist(), path[1:].tolist())}
        assert len(edges) == 3 * n * (n + 1) // 2


@pytest.mark.parametrize("degree", [4, 5, 10, 20, 30])
def test_C5_T5_3_elevation_figure_draws_the_elevated_net_of_the_same_patch(degree):
    shown = tp.elevation_figure().compute(degree=degree)
    curve = np.column_stack([shown["elevated net"][c] for c in ("x", "y", "z")])
    # every drawn point is a node of S_degree(T) with the coefficient of (24), the closed form
    closed = triangular.elevate_closed_form(tp.QUARTIC, degree - 4)
    nodes = triangular.nodes(degree) @ tp.DOMAIN
    for x, y, z in curve[:: max(1, len(curve) // 40)]:
        k = int(np.argmin((nodes[:, 0] - x) ** 2 + (nodes[:, 1] - y) ** 2))
        assert np.hypot(nodes[k, 0] - x, nodes[k, 1] - y) < 1e-12
        assert z == pytest.approx(closed[k], abs=1e-12)
    # the readout's gap is the largest distance between the net and the patch at the nodes
    gap = np.max(np.abs(closed - _trinomial_patch(tp.QUARTIC, triangular.nodes(degree))))
    assert f"{gap:.4f}" in shown["readout"]["text"][0]


def test_C5_T5_3_the_gap_shrinks_like_one_over_the_degree():
    fig = tp.elevation_figure()
    gaps = {d: float(re.search(r"is (\d+\.\d+)", fig.compute(degree=d)["readout"]["text"][0]).group(1))
            for d in (5, 10, 20, 30)}
    assert gaps[5] > gaps[10] > gaps[20] > gaps[30] > 0
    assert gaps[30] * 30 == pytest.approx(gaps[10] * 10, rel=0.35)
