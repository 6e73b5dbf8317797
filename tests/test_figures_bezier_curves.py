"""What the Chapter 3 figures show, checked independently of the figure code with cagd.

* C3.T3.3: the convexity figure's verdicts at every slider stop, against a fine sampling of
  the signed curvature and a supporting-line test of the arc closed by its chord; the three
  kinds of stops (convex polygon and curve; dented polygon, convex curve; inflections) occur.
* S2.3, C3.3: the shaded hull of the degree 2-4 figures is a union of triangles; in the plane
  that union is the convex hull (Carathéodory), checked on random points.
"""

from __future__ import annotations

import itertools

import numpy as np
import pytest

from cagd import curves
from cagd.plot.figures import bezier_curves

FINE = np.linspace(0.0, 1.0, 20001)


def _curvature_sign_changes(points) -> int:
    kappa = curves.curvature(points, FINE)
    signs = np.sign(kappa[np.abs(kappa) > 1e-9])
    return int(np.count_nonzero(np.diff(signs)))


def _arc_is_convex_by_supporting_lines(points, samples: int = 400) -> bool:
    """The arc closed by its chord bounds a convex region iff every tangent line of the arc
    and the chord's line leave all of the arc on one side (sampled; tolerance for rounding)."""
    t = np.linspace(0.0, 1.0, samples + 1)
    p = curves.evaluate(points, t)
    v = curves.evaluate(curves.derivative(points, 1), t)
    # z-component of v_k x (p_j - p_k) for every k, j
    side = v[:, None, 0] * (p[None, :, 1] - p[:, None, 1]) - v[:, None, 1] * (p[None, :, 0] - p[:, None, 0])
    chord = p[-1] - p[0]
    chord_side = chord[0] * (p[:, 1] - p[0, 1]) - chord[1] * (p[:, 0] - p[0, 0])
    tol = 1e-9
    left = np.all(side >= -tol) and np.all(chord_side <= tol)
    right = np.all(side <= tol) and np.all(chord_side >= -tol)
    return bool(left or right)


def _polygon_is_convex_by_hull(points) -> bool:
    """Closed polygon convex iff every vertex is a hull vertex, met in the polygon's cyclic order."""
    hull = [tuple(v) for v in curves.convex_hull(points)]
    order = [tuple(p) for p in points]
    if sorted(hull) != sorted(order):
        return False
    k = hull.index(order[0])
    ccw = hull[k:] + hull[:k]
    cw = [ccw[0]] + ccw[1:][::-1]
    return order in (ccw, cw)


def _quartic(h):
    points = bezier_curves.CONVEX_QUARTIC.copy()
    points[2, 1] = h
    return points


@pytest.mark.parametrize("h", bezier_curves.curve_convexity_figure().controls[0].grid)
def test_C3_T3_3_convexity_figure_verdicts_at_every_stop(h):
    # C3.T3.3 (Liu): the figure's text and red dots agree with cagd's curvature, computed here
    data = bezier_curves.curve_convexity_figure().compute(h=h)
    text = data["verdict"]["text"][0]
    points = _quartic(h)
    polygon = _polygon_is_convex_by_hull(points)
    changes = _curvature_sign_changes(points)
    curve = _arc_is_convex_by_supporting_lines(points)
    assert curve == (changes == 0)
    assert ("convex polygon ✓" in text) == polygon
    assert ("curve is convex ✓" in text or "convex curve ✓" in text) == curve
    assert not (polygon and not curve)  # the theorem
    assert len(data["inflections"]["x"]) == len(data["inflection t"]["x"]) == changes
    for t in data["inflection t"]["x"]:  # the marked parameters are where κ changes sign
        kappa = curves.curvature(points, [max(t - 1e-4, 0), min(t + 1e-4, 1)])
        assert kappa[0] * kappa[1] < 0
    np.testing.assert_allclose(np.column_stack([data["inflections"]["x"], data["inflections"]["y"]]),
                               curves.evaluate(points, data["inflection t"]["x"]).reshape(-1, 2), atol=1e-14)


def test_C3_T3_3_convexity_figure_reaches_the_three_cases():
    # C3.T3.3: the slider shows the theorem (convex polygon => convex curve) and that the converse
    # fails (dented polygon, convex curve), and non-convex curves with inflections
    cases = {}
    for h in bezier_curves.curve_convexity_figure().controls[0].grid:
        points = _quartic(h)
        cases.setdefault((_polygon_is_convex_by_hull(points), _curvature_sign_changes(points)), []).append(h)
    assert set(cases) == {(True, 0), (False, 0), (False, 2), (False, 1)}
    assert min(cases[(True, 0)]) == 0.95 and max(cases[(True, 0)]) == 1.5
    assert min(cases[(False, 0)]) == 0.15 and max(cases[(False, 0)]) == 0.9
    assert bezier_curves.curve_convexity_figure().controls[0].value in cases[(True, 0)]  # it opens on the theorem


def _in_triangle(q, a, b, c, tol=1e-12):
    def cross(o, u, v):
        return (u[..., 0] - o[0]) * (v[..., 1] - o[1]) - (u[..., 1] - o[1]) * (v[..., 0] - o[0])
    d1, d2, d3 = cross(a, b, q), cross(b, c, q), cross(c, a, q)
    return ((d1 >= -tol) & (d2 >= -tol) & (d3 >= -tol)) | ((d1 <= tol) & (d2 <= tol) & (d3 <= tol))


def _in_convex_polygon(q, hull, tol=1e-12):
    """q inside the counter-clockwise convex polygon hull (cagd's hull vertices)."""
    inside = np.ones(len(q), dtype=bool)
    for a, b in zip(hull, np.roll(hull, -1, axis=0)):
        inside &= (b[0] - a[0]) * (q[:, 1] - a[1]) - (b[1] - a[1]) * (q[:, 0] - a[0]) >= -tol
    return inside


@pytest.mark.parametrize("count", [3, 4, 5, 7])
def test_S2_3_union_of_triangles_is_the_convex_hull(count):
    # S2.3, C3.3: the degree figures shade all triangles b_i b_j b_k; their union is the hull
    rng = np.random.default_rng(count)
    for _ in range(20):
        points = rng.normal(size=(count, 2))
        test = rng.uniform(points.min(0) - 0.3, points.max(0) + 0.3, size=(4000, 2))
        union = np.zeros(len(test), dtype=bool)
        for i, j, k in bezier_curves._triangles(count - 1):
            union |= _in_triangle(test, points[i], points[j], points[k])
        hull = _in_convex_polygon(test, curves.convex_hull(points))
        assert np.array_equal(union, hull)
        assert 0 < hull.sum() < len(test)


@pytest.mark.parametrize("n", [1, 2, 3, 4])
def test_S2_3_degree_figures_shade_every_triangle_of_the_points(n):
    # S2.3: "control polygon and convex hull shown": one source per triangle, its vertices the
    # control points i < j < k, also after the points are moved
    builder = getattr(bezier_curves, f"degree{n}_figure")
    fig = builder()
    moved = bezier_curves.LOW_DEGREE_POINTS[n] + np.random.default_rng(n).uniform(-0.4, 0.4, (n + 1, 2))
    data = fig.compute(points=moved)
    triangles = list(itertools.combinations(range(n + 1), 3))
    assert sorted(k for k in data if k.startswith("hull")) == sorted(f"hull {m}" for m in range(len(triangles)))
    for m, ijk in enumerate(triangles):
        np.testing.assert_array_equal(np.column_stack([data[f"hull {m}"]["x"], data[f"hull {m}"]["y"]]),
                                      moved[list(ijk)])


@pytest.mark.parametrize("t", [0.0, 0.26, 0.4, 0.74, 1.0])
def test_S2_4_two_cubics_figure_is_de_casteljau_level_three(t):
    # S2.4 (Štampar fig. 6, Theorem 2.11): the points Q(t), R(t) of the two sub-cubics are the
    # last-but-one level of de Casteljau's algorithm on the quartic, P(t) divides their segment
    # in the ratio t : (1 - t), and the segment is tangent to the quartic; also for moved points
    fig = bezier_curves.two_cubics_figure()
    rng = np.random.default_rng(24)
    for points in (bezier_curves.LOW_DEGREE_POINTS[4], rng.normal(size=(5, 2))):
        data = fig.compute(t=t, points=points)
        levels = curves.de_casteljau(points, t)
        q, r = levels[3][0], levels[3][1]
        np.testing.assert_allclose([data["Q"]["x"][0], data["Q"]["y"][0]], q, atol=1e-14)
        np.testing.assert_allclose([data["R"]["x"][0], data["R"]["y"][0]], r, atol=1e-14)
        np.testing.assert_allclose([data["P"]["x"][0], data["P"]["y"][0]], levels[4][0], atol=1e-14)
        np.testing.assert_allclose(np.column_stack([data["QR"]["x"], data["QR"]["y"]]), [q, r], atol=1e-14)
        tangent = curves.evaluate(curves.derivative(points, 1), t)
        np.testing.assert_allclose(4 * (r - q), tangent, atol=1e-13)
        np.testing.assert_allclose(np.column_stack([data["Q curve"]["x"], data["Q curve"]["y"]]),
                                   curves.evaluate(points[:4], bezier_curves.T), atol=1e-14)
        np.testing.assert_allclose(np.column_stack([data["R curve"]["x"], data["R curve"]["y"]]),
                                   curves.evaluate(points[1:], bezier_curves.T), atol=1e-14)


def _inside_closed_polygon(point, xs, ys, tol=1e-12):
    """The point is in the convex counter-clockwise polygon with vertices (xs, ys)."""
    v = np.column_stack([xs, ys])
    if len(v) < 3:  # a segment or a point
        return curves.hulls_may_intersect(v, [point])
    e = np.roll(v, -1, axis=0) - v
    return bool(np.all(e[:, 0] * (point[1] - v[:, 1]) - e[:, 1] * (point[0] - v[:, 0]) >= -tol))


@pytest.mark.parametrize("pair", list(bezier_curves.INTERSECTION_PAIRS))
def test_C3_T3_2_intersection_figure_hulls_hold_the_crossings(pair):
    # C3.T3.2 remark 5: at every depth the shaded hulls of the first curve and those of the second
    # both contain every crossing of the two curves (found from polylines and Newton's method, not
    # from hulls); their number stays small; the pair that does not meet loses all its hulls
    from test_chapter3_claims import intersections_by_polylines

    fig = bezier_curves.intersection_figure()
    p, q = bezier_curves.INTERSECTION_PAIRS[pair]
    roots = intersections_by_polylines(p, q)
    assert len(roots) == {"two cubics, three crossings": 3, "a parabola and a cubic": 2,
                          "two arches that do not meet": 0}[pair]
    depths = fig.controls[1].grid
    assert depths == list(range(8))
    for k in depths:
        data = fig.compute(pair=pair, depth=k)
        np.testing.assert_allclose(np.column_stack([data["p curve"]["x"], data["p curve"]["y"]]),
                                   curves.evaluate(p, bezier_curves.T), atol=1e-14)
        for name in ("p hulls", "q hulls"):
            hulls = data[name]
            for s, _ in roots:
                point = curves.evaluate(p, s)
                assert any(_inside_closed_polygon(point, xs, ys) for xs, ys in zip(hulls["xs"], hulls["ys"])), (k, name)
            assert len(hulls["xs"]) == 1 if k == 0 else len(hulls["xs"]) <= 2 * max(1, len(roots))
            # the piece on an interval of length h = 2^-k has edges h Δb_i (in the hull of the
            # scaled edges), so its hull is at most n h max |Δb_i| across: the hulls shrink
            curve = p if name == "p hulls" else q
            bound = (len(curve) - 1) * np.linalg.norm(np.diff(curve, axis=0), axis=1).max() * 2.0**-k
            assert all(max(np.ptp(xs), np.ptp(ys)) <= bound + 1e-12 for xs, ys in zip(hulls["xs"], hulls["ys"]))
        if not len(roots):
            assert ("no pair" in data["label"]["text"][0]) == (k >= 2)


def test_C3_5_heart_spline_keeps_its_side_joins_gc1_while_dragged():
    # C3.5 (Chang fig. 3.8), Bézier splines: the four cubics of the heart join end to end in a
    # closed outline; at the side joins the tangent directions agree (checked here from the
    # derivatives, not with the GC1 formula) for the starting points and for moved ones, while
    # the tip and the dip are corners at the start
    fig = bezier_curves.spline_heart_figure()
    rng = np.random.default_rng(35)
    for moved in (np.zeros((10, 2)), rng.uniform(-0.2, 0.2, (10, 2)), rng.uniform(-0.2, 0.2, (10, 2))):
        points = bezier_curves.HEART_POINTS + moved
        data = fig.compute(points=points)
        pieces = [np.column_stack([data[f"polygon {k}"]["x"], data[f"polygon {k}"]["y"]]) for k in range(4)]
        assert all(len(piece) == 4 for piece in pieces)
        for k in range(4):  # C0 everywhere, the outline closes
            np.testing.assert_array_equal(pieces[k][-1], pieces[(k + 1) % 4][0])
        outline = np.column_stack([data["outline"]["x"], data["outline"]["y"]])
        np.testing.assert_allclose(outline, np.vstack([curves.evaluate(piece, bezier_curves.T) for piece in pieces]),
                                   atol=1e-14)
        for k in range(4):  # the reader's points are the pieces' points, except the two computed ones
            reader = {0: [0, 1, 2, 3], 1: [3, None, 4, 5], 2: [5, 6, None, 7], 3: [7, 8, 9, 0]}[k]
            for j, i in enumerate(reader):
                if i is not None:
                    np.testing.assert_array_equal(pieces[k][j], points[i])
        np.testing.assert_allclose(np.column_stack([data["computed"]["x"], data["computed"]["y"]]),
                                   [pieces[1][1], pieces[2][2]], atol=1e-15)

        def turn(k):  # angle between the tangent leaving piece k and the one entering piece k + 1
            out = curves.evaluate(curves.derivative(pieces[k], 1), 1.0)
            into = curves.evaluate(curves.derivative(pieces[(k + 1) % 4], 1), 0.0)
            return np.arctan2(out[0] * into[1] - out[1] * into[0], out @ into)

        assert abs(turn(0)) < 1e-12 and abs(turn(2)) < 1e-12  # the side joins: GC1
        if not moved.any():
            assert abs(turn(1)) > 0.5 and abs(turn(3)) > 0.5  # the dip and the tip: corners


def _inside_polygon(point, polygon) -> bool:
    """Even-odd rule for a closed polygon (any shape)."""
    x, y = point
    inside = False
    for (x1, y1), (x2, y2) in zip(polygon, np.roll(polygon, -1, axis=0)):
        if (y1 > y) != (y2 > y) and x < x1 + (y - y1) * (x2 - x1) / (y2 - y1):
            inside = not inside
    return inside


def test_C3_3_convex_sets_figure_ellipse_is_convex_crescent_is_not():
    # C3.3 (Chang fig. 3.2): the segments are the segments of the dragged points; the left set is
    # convex (segments between its points stay in it); the crescent holds both of its starting
    # points but not the middle of their segment
    fig = bezier_curves.convex_sets_figure()
    data = fig.compute()
    points = bezier_curves.SET_POINTS
    for k in range(2):
        np.testing.assert_array_equal(np.column_stack([data[f"segment {k}"]["x"], data[f"segment {k}"]["y"]]),
                                      points[2 * k: 2 * k + 2])
    ellipse, crescent = bezier_curves.ellipse_boundary(), bezier_curves.crescent_boundary()
    # the crescent's vertices lie on its two circles, inside/outside the other one
    centre, big, small, shift = (bezier_curves.CRESCENT_CENTRE, bezier_curves.CRESCENT_R,
                                 bezier_curves.CRESCENT_r, bezier_curves.CRESCENT_SHIFT)
    d_big = np.linalg.norm(crescent - centre, axis=1)
    d_small = np.linalg.norm(crescent - centre - [shift, 0], axis=1)
    on_big, on_small = np.isclose(d_big, big), np.isclose(d_small, small)
    assert np.all(on_big | on_small) and np.all(d_small[on_big] >= small - 1e-9) and np.all(d_big[on_small] <= big + 1e-9)
    a, b, c, d = points
    for p in (a, b):
        assert _inside_polygon(p, ellipse)
    for p in (c, d):
        assert _inside_polygon(p, crescent) and np.linalg.norm(p - centre) < big and np.linalg.norm(p - centre - [shift, 0]) > small
    assert not _inside_polygon((c + d) / 2, crescent)  # the crescent's segment leaves it
    rng = np.random.default_rng(33)
    lam = np.linspace(0, 1, 41)
    for _ in range(200):  # random pairs in the ellipse: their segments stay inside
        u = rng.uniform(-1, 1, (2, 2))
        u = u[np.sum(u**2, axis=1) < 0.95]
        q = bezier_curves.CONVEX_SET_CENTRE + u * bezier_curves.CONVEX_SET_RADII
        if len(q) == 2:
            assert all(_inside_polygon((1 - s) * q[0] + s * q[1], ellipse) for s in lam)


@pytest.mark.parametrize("join", ["GC2", "GC1"])
def test_C3_5_space_join_figure_planes_and_binormals(join):
    # C3.5 (Chang figs. 3.5-3.7): the shaded rectangles lie in the osculating planes of the two
    # curves at the join and the binormal segments are the binormals, all computed here from
    # P' x P'' (not from the figure's code); at the GC2 join they agree, with equal curvature, for
    # every η; at the GC1 join the tangents agree but the binormals do not
    fig = bezier_curves.space_join_figure()
    p = bezier_curves.SPACE_FIRST
    for eta in fig.controls[1].grid:
        data = fig.compute(join=join, eta=eta)
        q = np.column_stack([data["q polygon"]["x"], data["q polygon"]["y"], data["q polygon"]["z"]])
        np.testing.assert_array_equal(q[0], p[-1])
        np.testing.assert_allclose(np.column_stack([data["q curve"]["x"], data["q curve"]["y"], data["q curve"]["z"]]),
                                   curves.evaluate(q, np.linspace(0, 1, 61)), atol=1e-14)
        d1p, d2p = 3 * (p[3] - p[2]), 6 * (p[3] - 2 * p[2] + p[1])
        d1q, d2q = 3 * (q[1] - q[0]), 6 * (q[2] - 2 * q[1] + q[0])
        bp, bq = np.cross(d1p, d2p), np.cross(d1q, d2q)
        bp, bq = bp / np.linalg.norm(bp), bq / np.linalg.norm(bq)
        assert np.cross(d1p, d1q) == pytest.approx(np.zeros(3), abs=1e-12) and d1p @ d1q > 0  # GC1 always
        planes = np.column_stack([data["planes"]["x"], data["planes"]["y"], data["planes"]["z"]])
        for corners, b, d1 in ((planes[:4], bp, d1p), (planes[4:], bq, d1q)):
            np.testing.assert_allclose((corners - p[-1]) @ b, 0, atol=1e-14)  # in the osculating plane
            assert np.linalg.matrix_rank(corners - corners[0], tol=1e-9) == 2
        normals = np.column_stack([data["planes"]["nx"], data["planes"]["ny"], data["planes"]["nz"]])
        np.testing.assert_allclose(normals, np.vstack([np.tile(bp, (4, 1)), np.tile(bq, (4, 1))]), atol=1e-14)
        for name, b in (("p binormal", bp), ("q binormal", bq)):
            seg = np.column_stack([data[name]["x"], data[name]["y"], data[name]["z"]])
            np.testing.assert_allclose(np.cross(seg[1] - seg[0], b), 0, atol=1e-14)
            assert (seg[1] - seg[0]) @ b > 0
        kp = np.linalg.norm(np.cross(d1p, d2p)) / np.linalg.norm(d1p) ** 3
        kq = np.linalg.norm(np.cross(d1q, d2q)) / np.linalg.norm(d1q) ** 3
        if join == "GC2":
            np.testing.assert_allclose(bq, bp, atol=1e-12)
            assert kq == pytest.approx(kp, rel=1e-12)
            assert "angle between the binormals 0.0°" in data["label"]["text"][0]
        else:
            assert np.degrees(np.arccos(bp @ bq)) > 10 and abs(kq - kp) > 0.1
