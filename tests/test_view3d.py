"""The 3-D view's Python camera (the reference the browser is tested against) and its part.

Expected values are derived by hand from the documented convention (eye at azimuth a,
elevation e; screen right r, up u, depth d toward the viewer), not from the code under test.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from cagd import bernstein
from cagd.plot import live, static, view3d
from cagd.plot.js import code
from test_figure_toolkit import _canonical

ANGLES = [(0, 0), (90, 0), (-60, 25), (135, -40), (30, 90), (-180, -90), (17.3, 61.2)]


# -- the camera ----------------------------------------------------------------------------------

@pytest.mark.parametrize("azimuth, elevation", ANGLES)
def test_the_rotation_is_a_proper_rotation(azimuth, elevation):
    R = view3d.rotation(azimuth, elevation)
    np.testing.assert_allclose(R @ R.T, np.eye(3), atol=1e-15)
    assert np.linalg.det(R) == pytest.approx(1.0, abs=1e-15)
    np.testing.assert_allclose(np.cross(R[0], R[1]), R[2], atol=1e-15)  # right x up = toward the viewer
    a, e = math.radians(azimuth), math.radians(elevation)
    eye = [math.cos(e) * math.cos(a), math.cos(e) * math.sin(a), math.sin(e)]
    np.testing.assert_allclose(R[2], eye, atol=1e-15)  # depth points at the eye
    assert R[0][2] == 0 and R[1][2] == pytest.approx(math.cos(e), abs=1e-15)  # z never tilts sideways


@pytest.mark.parametrize("azimuth, elevation, point, screen", [
    (0, 0, (0, 0, 1), (0, 1, 0)),  # from +x: z is up
    (0, 0, (0, 1, 0), (1, 0, 0)),  # ... and y to the right
    (0, 0, (1, 0, 0), (0, 0, 1)),  # ... and x toward the viewer
    (90, 0, (1, 0, 0), (-1, 0, 0)),  # from +y: x to the left
    (0, 90, (1, 0, 0), (0, -1, 0)),  # from above: x points down the screen, y right
    (0, 90, (0, 0, 1), (0, 0, 1)),
    (45, 0, (1, 1, 0), (0, 0, math.sqrt(2))),
    (-90, 30, (1, 0, 2), (1, 2 * math.cos(math.pi / 6), 2 * math.sin(math.pi / 6))),
])
def test_known_angles_give_known_projections(azimuth, elevation, point, screen):
    got = view3d.project([point], azimuth, elevation)
    np.testing.assert_allclose(np.ravel(got), screen, atol=1e-15)


def test_the_box_centres_and_scales_equally_so_every_angle_fits_the_unit_disc():
    box = view3d.Box.from_bounds(((0, 2), (-1, 1), (3, 4)))
    assert box.centre == (1.0, 0.0, 3.5)
    assert box.scale == (1 / 1.5,) * 3  # half-diagonal sqrt(1 + 1 + 1/4) = 1.5
    corners = np.array([[x, y, z] for x in (0, 2) for y in (-1, 1) for z in (3, 4)], float)
    rng = np.random.default_rng(1)
    for azimuth, elevation in rng.uniform([-180, -90], [180, 90], size=(50, 2)):
        X, Y, D = view3d.project(corners, azimuth, elevation, box)
        np.testing.assert_allclose(X ** 2 + Y ** 2 + D ** 2, 1.0)  # rotation keeps the half-diagonal
        assert np.all(X ** 2 + Y ** 2 <= 1 + 1e-12) and view3d.RANGE > 1
    tall = view3d.Box.from_bounds(((0, 1), (0, 1), (0, 1)), z_scale=2)
    assert tall.scale[2] == 2 * tall.scale[0]
    with pytest.raises(ValueError, match="bounds"):
        view3d.Box.from_bounds(((0, 1), (1, 1), (0, 1)))


def test_depth_order_is_back_to_front():
    # three flat triangles at heights 1, -1, 0 seen from above: the lowest is drawn first
    tri = np.array([[0, 1, 2], [3, 4, 5], [6, 7, 8]])
    base = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0]], float)
    points = np.vstack([base + [0, 0, 1], base + [0, 0, -1], base])
    assert view3d.depth_order(tri, points, 0, 90).tolist() == [1, 2, 0]
    assert view3d.depth_order(tri, points, 0, -90).tolist() == [0, 2, 1]  # from below: the reverse
    assert view3d.depth_order(tri, points, 0, 0).tolist() == [0, 1, 2]  # edge on: equal depths keep index order
    rng = np.random.default_rng(2)
    pts, tris = rng.normal(size=(60, 3)), rng.integers(0, 60, size=(100, 3))
    order = view3d.depth_order(tris, pts, 40, 20)
    depth = view3d.project(pts, 40, 20)[2][tris].mean(axis=1)[order]
    assert sorted(order.tolist()) == list(range(100)) and np.all(np.diff(depth) >= -1e-15)


def test_shading_is_two_sided_within_ambient_and_one():
    light = np.array(view3d.LIGHT)
    assert np.linalg.norm(light) == pytest.approx(1.0)
    rng = np.random.default_rng(3)
    normals = rng.normal(size=(200, 3))
    normals /= np.linalg.norm(normals, axis=1)[:, None]
    for azimuth, elevation in ANGLES:
        k, front = view3d.shade(normals, azimuth, elevation)
        k_back, front_back = view3d.shade(-normals, azimuth, elevation)
        assert np.all((k >= view3d.AMBIENT) & (k <= 1 + 1e-15))
        np.testing.assert_allclose(k, k_back, atol=1e-15)  # the other side is lit alike ...
        assert np.all(front != front_back)  # ... but is the back
        R = view3d.rotation(azimuth, elevation)
        np.testing.assert_array_equal(front, normals @ R[2] >= 0)
    # a face that looks at the light is fully lit; one edge-on to it gets the ambient term
    R = view3d.rotation(-60, 25)
    k, front = view3d.shade([R.T @ light, R.T @ np.cross(light, [0, 0, 1])], -60, 25)
    np.testing.assert_allclose(k, [1, view3d.AMBIENT], atol=1e-12)
    assert view3d.colours([1, 1], [True, False]) == [view3d.FRONT.lower(), view3d.BACK.lower()]
    assert view3d.colours([0.5], [True]) == ["#2b5a75"]  # (86, 180, 233) / 2, halves rounded up
    assert view3d.FRONT != view3d.BACK
    # a triangle's own front colour replaces FRONT; the back stays BACK
    assert view3d.colours([1, 1, 0.5], [True, False, True], ["#102030", "#102030", "#fefefe"]) == \
        ["#102030", view3d.BACK.lower(), "#7f7f7f"]


def test_triangle_normals_average_unit_normals_and_follow_the_box():
    tri = np.array([[0, 1, 2]])
    n = view3d.triangle_normals(tri, [[0, 0, 5], [0, 0, 1], [0, 0, 0.1]])
    np.testing.assert_allclose(n, [[0, 0, 1]])
    # a plane z = x: normal (-1, 0, 1); heights doubled by the box: z' = 2x', normal (-2, 0, 1)
    box = view3d.Box((0, 0, 0), (1, 1, 2))
    n = view3d.triangle_normals(tri, [[-1, 0, 1]] * 3, box)
    np.testing.assert_allclose(n, [np.array([-2, 0, 1]) / math.sqrt(5)])


def test_hidden_points_are_those_the_surface_covers_from_in_front():
    corners = np.array([[[-1, -1, 0.5], [1, -1, 0.5], [0, 1, 0.5]]], float)  # a triangle at depth 0.5
    samples = [[0, 0, 0], [0, 0, 0.495], [0, 0, 0.9], [0.9, 0.9, 0], [1, -1, 0.2]]
    assert view3d.hidden(samples, corners).tolist() == [True, False, False, False, True]
    assert view3d.hidden(samples, corners[:0]).tolist() == [False] * 5


@pytest.mark.parametrize("azimuth, elevation", [(-60, 25), (100, -35), (0, 80)])
def test_lift_moves_heights_along_the_projected_z_axis(azimuth, elevation):
    box = view3d.Box.from_bounds(((0, 1), (0, 1), (-1, 1)))
    rng = np.random.default_rng(4)
    points = rng.uniform(0, 1, size=(10, 3))
    X, Y, _ = view3d.project(points, azimuth, elevation, box)
    target = Y + rng.uniform(-0.2, 0.2, size=10)
    z = view3d.lift(points, target, azimuth, elevation, box)
    moved = np.column_stack([points[:, :2], z])
    X2, Y2, _ = view3d.project(moved, azimuth, elevation, box)
    np.testing.assert_allclose(Y2, target, atol=1e-14)  # the point lands where it was dropped ...
    np.testing.assert_allclose(X2, X, atol=1e-14)  # ... straight above or below on screen
    np.testing.assert_array_equal(view3d.lift(points, target, azimuth, 89), points[:, 2])  # from above: no lift


def test_grid_meshes():
    tri = view3d.grid_triangles(3, 4)
    assert tri.shape == (12, 3) and set(tri.ravel()) == set(range(12))
    u, v = np.meshgrid(np.arange(3.0), np.arange(4.0), indexing="ij")
    p = np.column_stack([u.ravel(), v.ravel()])
    a, b, c = p[tri[:, 0]], p[tri[:, 1]], p[tri[:, 2]]
    area = (b - a)[:, 0] * (c - a)[:, 1] - (b - a)[:, 1] * (c - a)[:, 0]
    np.testing.assert_allclose(area, 1.0)  # counter-clockwise halves of unit cells: normals +z for z(x, y)
    lines = view3d.grid_lines(2, 3)
    assert [line.tolist() for line in lines] == [[0, 1, 2], [3, 4, 5], [0, 3], [1, 4], [2, 5]]


# -- the part --------------------------------------------------------------------------------------

def test_the_example_builds_the_view_with_its_camera_controls():
    fig = view3d.example(9)
    view = fig.view
    assert view.azimuth.name == f"{fig.id}/camera/azimuth" and view.elevation.name == f"{fig.id}/camera/elevation"
    assert (view.azimuth.value, view.elevation.value) == (-60, 25)
    assert fig.controls == []  # the camera chooses no frames and calls no Python
    p = view.plot
    assert p.lod_threshold is None and p.x_range.start == -view3d.RANGE and p.y_range.end == view3d.RANGE
    assert p.width == p.height and not any(type(t).__name__ == "PanTool" for t in p.tools)
    assert set(p.js_event_callbacks) == {"panstart", "pan", "panend"}
    for source in (fig.sources["surface"], fig.sources["net"], fig.sources["curve"]):
        assert view.callback in source.js_property_callbacks["change:data"]
    assert view.callback in view.screen["points"].js_property_callbacks["change"]  # every move of a drag
    assert view.callback.code == code("view3d")
    assert fig.drag.points == "net" and fig.drag.parameters == {"heights": ("z",)}


def test_initial_screen_data_are_the_reference_projection():
    fig = view3d.example(9)
    spec = fig.view.spec
    expected = view3d.paint(spec, {n: fig.sources[n].data for n in spec.world_names}, -60, 25)
    for name in spec.screen_names:
        shown = fig.view.screen[name].data
        assert set(shown) == set(expected[name]), name
        for column, values in expected[name].items():
            if column in ("xs", "ys"):
                assert len(shown[column]) == len(values)
                for got, want in zip(shown[column], values):
                    np.testing.assert_allclose(got, want, atol=5e-7, rtol=0)
            elif column == "color":
                assert list(shown[column]) == list(values)
            else:
                np.testing.assert_array_equal(shown[column], values)
    assert len(expected["surface"]["xs"]) == 2 * 8 * 8
    assert len(expected["net hidden"]["xs"]) > 0 and len(expected["net"]["xs"]) > 0  # both kinds at this angle


def test_the_example_surface_is_cagds_patch_and_its_maps_agree_with_compute():
    fig = view3d.example(7)
    rng = np.random.default_rng(5)
    heights = rng.uniform(-1, 1, size=16)
    data = fig.compute(heights=heights)
    u = np.linspace(0, 1, 7)
    a = heights.reshape(4, 4)
    for k, (ui, vj) in enumerate(zip(data["surface"]["x"], data["surface"]["y"])):
        bu, bv = bernstein.basis_matrix(3, [ui])[0], bernstein.basis_matrix(3, [vj])[0]
        assert data["surface"]["z"][k] == pytest.approx(bu @ a @ bv, abs=1e-14)
        du = bernstein.evaluate(bernstein.derivative(a @ bv), [ui])[0]  # dz/du from cagd's derivative
        assert -data["surface"]["nx"][k] == pytest.approx(du, abs=1e-12)
    for m in fig.drag.maps:
        np.testing.assert_allclose(m.matrix @ heights, data[m.target][m.column], atol=1e-13)
    np.testing.assert_allclose(data["curve"]["y"], u)


def test_the_view_renders_static_twice_alike_and_live():
    for fig in (view3d.example(5), view3d.example(5, draggable=False)):
        before = {name: dict(src.data) for name, src in fig.sources.items()}
        first = static.html(fig)
        box = live.widget(fig)
        assert "camera/azimuth" in first and "view3d" in first
        again = static.html(fig)
        assert _canonical(first) == _canonical(again)
        assert set(box.cagd_sources) == set(fig.sources)
        for name, src in fig.sources.items():
            for column, values in before[name].items():
                np.testing.assert_array_equal(src.data[column], values)
    fig = view3d.example(5, draggable=False)
    box = live.widget(fig)
    box.cagd_controls["c"].value = 0.5  # live: Python computes the world data, the page repaints them
    np.testing.assert_allclose(box.cagd_sources["net"].data["z"], 0.5 * view3d.EXAMPLE_HEIGHTS.ravel())


def test_surface_view_checks_its_arguments():
    fig = view3d.example(5)
    with pytest.raises(ValueError, match="bounds"):
        view3d.surface_view(fig, surface="surface", triangles=view3d.grid_triangles(5, 5))
    with pytest.raises(ValueError, match=r"\(m, 3\)"):
        view3d.surface_view(fig, surface="surface", triangles=np.zeros((4, 2), int), bounds=((0, 1),) * 3)


def test_surface_view_checks_its_front_colours():
    fig = view3d.example(5)
    tri = view3d.grid_triangles(5, 5)
    with pytest.raises(ValueError, match="one colour '#rrggbb' per triangle"):
        view3d.surface_view(fig, surface="surface", triangles=tri, bounds=((0, 1),) * 3, fronts=["#ffffff"])
    with pytest.raises(ValueError, match="one colour '#rrggbb' per triangle"):
        view3d.surface_view(fig, surface="surface", triangles=tri, bounds=((0, 1),) * 3,
                            fronts=["red"] * len(tri))


def test_front_colours_reach_the_painter_per_triangle():
    """The reference paint gives each drawn triangle the front colour of its own index, and the
    page receives the same colours as r, g, b bytes, three per triangle."""
    fig = view3d.example(5)
    tri = view3d.grid_triangles(5, 5)
    fronts = ["#56b4e9" if k % 2 else "#f0e442" for k in range(len(tri))]
    view = view3d.surface_view(fig, surface="surface", triangles=tri, bounds=((0, 1), (0, 1), (-0.8, 1)),
                               fronts=fronts, elevation=80)
    world = {name: fig.source(name).data for name in view.spec.world_names}
    painted = view3d.paint(view.spec, world, -60, 80)["surface"]
    intensity, front = view3d.shade(view3d.triangle_normals(tri, np.column_stack(
        [world["surface"][c] for c in ("nx", "ny", "nz")]), view.spec.box), -60, 80)
    for colour, t in zip(painted["color"], painted["order"]):
        expected = view3d.colours([intensity[t]], [front[t]], [fronts[t]])[0]
        assert colour == view3d.rgba([expected])[0]
    sent = view.spec.js_args()["fronts"]
    assert sent.dtype == np.uint8 and len(sent) == 3 * len(tri)
    assert sent[:6].tolist() == [0xf0, 0xe4, 0x42, 0x56, 0xb4, 0xe9]
