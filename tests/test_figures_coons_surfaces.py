"""The figures of Chapter 9 (book/coons-surfaces.md), checked against references written here.

* every figure: id with its CONTENT ID, caption, alt text, shown on the page, in the 3-D view
  within the triangle budget; the static page stays light;
* the maps the browser multiplies (drags and column sliders) give what ``compute`` gives, at
  random heights and every value of the menus: what the browser shows is cagd's;
* C9.2: the marks are the patch's boundary curves, slopes and twists (the bicubic written out);
* C9.3: the bilinear patch meets the four boundary cubics (Bernstein sums written out), the
  ruled surface only two of them and has straight v-lines;
* C9.4/C9.5: the curvature slider moves the quintic patch only; the bumps keep the corners;
* C9.6: twists leave the boundary alone and move the inside by at most 16|t|/729;
* C9.7: the patches share the seam; the readout says G1 for every λ of the slider, and not for
  the broken column;
* C9.8: the surface is the Bernstein sum of the dragged net; the Coons tangents end at net points.
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest

from cagd.plot import Choice, ColumnSlider, Slider
from cagd.plot.figures import coons_surfaces as cs
from cagd.plot.static import html

PAGE = (Path(__file__).resolve().parents[1] / "book" / "coons-surfaces.md").read_text()
BUILDERS = [cs.notation_figure, cs.ruled_bilinear_figure, cs.blending_figure, cs.twist_figure, cs.g1_join_figure,
            cs.bezier_net_figure]
IDS = ["C9.2-notation", "C9.3-ruled-and-bilinear", "C9.4-C9.5-blending", "C9.6-twist", "C9.7-g1-join",
       "C9.8-bezier-net"]


def bern(n, i, t):
    return math.comb(n, i) * t ** i * (1 - t) ** (n - i)


def cubic(heights, t):
    return sum(bern(3, i, t) * heights[i] for i in range(4))


def grid(column):
    return np.asarray(column, dtype=float).reshape(cs.SAMPLES, cs.SAMPLES)


@pytest.mark.parametrize("builder, fid", list(zip(BUILDERS, IDS)))
def test_figures_have_ids_captions_alt_texts_are_on_the_page_and_in_budget(builder, fid):
    fig = builder()
    assert fig.id == fid
    assert len(fig.caption) > 200 and len(fig.alt) > 150
    assert f"show(figures.{builder.__name__}())" in PAGE
    assert fig.view is not None and len(fig.view.spec.triangles) <= 250


def test_the_static_page_is_light():
    sizes = [len(html(b())) for b in BUILDERS]
    assert max(sizes) < 120_000 and sum(sizes) < 500_000, sizes


def _frame_values(fig):
    return fig.frame_values()


@pytest.mark.parametrize("builder", [cs.ruled_bilinear_figure, cs.blending_figure, cs.twist_figure,
                                     cs.bezier_net_figure])
def test_the_maps_the_browser_multiplies_give_computes_values(builder):
    fig = builder()
    points = fig.sources[fig.drag.points].data
    rng = np.random.default_rng(9)
    for values in _frame_values(fig):
        for trial in range(3):
            z = np.asarray(points["z"], dtype=float).copy()
            if fig.drag.tool:
                z = z + rng.normal(scale=0.3, size=len(z))
            else:  # column sliders: entries on their grids
                for c in fig.column_sliders:
                    z[c.index] = rng.choice(c.grid)
            data = dict(points, z=z)
            expected = fig.compute(**values, **fig.drag_values(data))
            for m in fig.drag.maps:
                matrix = fig.map_matrices(m, values)[0]
                got = matrix @ np.asarray(data[m.input], dtype=float) + fig.map_offset(m, matrix, values)
                np.testing.assert_allclose(got, expected[m.target][m.column], atol=1e-12,
                                           err_msg=f"{fig.id} {m.target}.{m.column} at {values}")


def test_C9_2_marks_are_the_boundary_curves_slopes_and_twists_of_the_patch():
    M = cs.NOTATION_MATRIX
    H = lambda t: np.array([1 - 3 * t ** 2 + 2 * t ** 3, 3 * t ** 2 - 2 * t ** 3, t - 2 * t ** 2 + t ** 3,
                            -t ** 2 + t ** 3])  # F0, F1, G0, G1 (Chang Ch. 2)
    dH = lambda t: np.array([-6 * t + 6 * t ** 2, 6 * t - 6 * t ** 2, 1 - 4 * t + 3 * t ** 2, -2 * t + 3 * t ** 2])
    r = lambda u, v, f=H, g=H: np.einsum("r,rsd,s->d", f(u), M, g(v))
    fig = cs.notation_figure()
    for item in cs.NOTATION_ITEMS:
        data = fig.compute(item=item)
        mark = np.column_stack([data["mark"][c] for c in "xyz"])
        if item.startswith("u0"):
            np.testing.assert_allclose(mark, [r(t, 0) for t in cs.EDGE], atol=1e-14)
        if item.startswith("1v"):
            np.testing.assert_allclose(mark, [r(1, t) for t in cs.EDGE], atol=1e-14)
        if item.startswith("slopes 0v"):  # the first spike: 0v(0) + ARROW_SCALE * 0v_u(0)
            np.testing.assert_allclose(mark[1], r(0, 0) + cs.ARROW_SCALE * r(0, 0, dH, H), atol=1e-14)
        if item.startswith("twists"):
            np.testing.assert_allclose(mark[1], r(0, 0) + cs.ARROW_SCALE * r(0, 0, dH, dH), atol=1e-14)
            assert np.allclose(r(0, 0, dH, dH), M[2, 2])
        corners = np.column_stack([data["points"][c] for c in "xyz"])
        np.testing.assert_allclose(corners, [M[0, 0], M[0, 1], M[1, 0], M[1, 1]], atol=1e-14)
        assert data["readout"]["text"][0] == cs.NOTATION_ITEMS[item]


def test_C9_3_bilinear_patch_meets_all_four_cubics_and_the_ruled_surface_two():
    fig = cs.ruled_bilinear_figure()
    h = np.random.default_rng(3).normal(size=12)
    sides = {s: h[idx] for s, idx in cs.SIDE_INDEX.items()}
    for surface in cs.SURFACES:
        z = grid(fig.compute(heights=h, surface=surface)["surface"]["z"])
        np.testing.assert_allclose(z[:, 0], [cubic(sides["u0"], t) for t in cs.U], atol=1e-13)
        np.testing.assert_allclose(z[:, -1], [cubic(sides["u1"], t) for t in cs.U], atol=1e-13)
        left = [cubic(sides["0v"], t) for t in cs.U]
        if surface == cs.SURFACES[0]:
            np.testing.assert_allclose(z[0, :], left, atol=1e-13)
            np.testing.assert_allclose(z[-1, :], [cubic(sides["1v"], t) for t in cs.U], atol=1e-13)
        else:  # straight v-lines, which leave 0v
            np.testing.assert_allclose(z[0, :], (1 - cs.U) * h[0] + cs.U * h[9], atol=1e-13)
            assert np.abs(z[0, :] - left).max() > 1e-3
            np.testing.assert_allclose(np.diff(z, 2, axis=1), 0, atol=1e-13)


def test_C9_4_C9_5_curvature_slider_moves_only_the_quintic_patch_and_the_bumps_keep_the_corners():
    fig = cs.blending_figure()
    for blending in cs.BLENDINGS:
        base = fig.compute(amounts=(0, 0), blending=blending)["surface"]["z"]
        curved = fig.compute(amounts=(0, 8), blending=blending)["surface"]["z"]
        sloped = fig.compute(amounts=(1.5, 0), blending=blending)["surface"]["z"]
        moved = np.abs(np.asarray(curved) - base).max()
        assert (moved > 1e-2) == (blending == cs.BLENDINGS[1])
        assert np.abs(np.asarray(sloped) - base).max() > 1e-2
        for z in (curved, sloped):  # the boundary stays: the ring's cubics
            np.testing.assert_allclose(grid(z)[:, 0], [cubic(cs.RING_HEIGHTS[cs.SIDE_INDEX["u0"]], t) for t in cs.U],
                                       atol=1e-13)
    # 64 t^3 (1 - t)^3: its value, slope and second derivative vanish at 0 and 1; it is 1 at 1/2
    b = cs.BUMP
    assert b[:3].tolist() == [0, 0, 0] and b[4:].tolist() == [0, 0, 0]
    assert math.isclose(sum(bern(6, i, 0.5) * b[i] for i in range(7)), 1.0)


def test_C9_6_twists_keep_the_boundary_and_move_the_inside_by_at_most_16_t_over_729():
    fig = cs.twist_figure()
    base = grid(fig.compute()["surface"]["z"])
    for k in range(4):
        amounts = [0.0, 0, 0, 0]
        amounts[k] = 6.0
        z = grid(fig.compute(amounts=amounts)["surface"]["z"])
        d = z - base
        for edge in (d[0], d[-1], d[:, 0], d[:, -1]):
            assert np.abs(edge).max() < 1e-14
        assert 0 < np.abs(d).max() <= 6 * 16 / 729 + 1e-12


def test_C9_7_seam_is_common_and_the_readout_says_g1_for_every_lambda_only_when_not_broken():
    fig = cs.g1_join_figure()
    lam = next(c for c in fig.controls if c.name == "lam")
    n = cs.JOIN_SAMPLES
    for value in lam.grid:
        for join in cs.JOINS:
            data = fig.compute(lam=value, join=join)
            pts = np.column_stack([data["surface"][c] for c in "xyz"])
            C, A = pts[:n * n].reshape(n, n, 3), pts[n * n:].reshape(n, n, 3)
            np.testing.assert_allclose(C[:, -1], A[:, 0], atol=1e-14)
            text = data["readout"]["text"][0]
            assert ("(G1)" in text) == (join == cs.JOINS[0]), (value, join, text)
            if join == cs.JOINS[0]:  # the tangent squares of both patches coincide
                sq_c = np.column_stack([data["tangent planes of C"][c] for c in "xyz"])
                sq_a = np.column_stack([data["tangent planes of A"][c] for c in "xyz"])
                np.testing.assert_allclose(sq_c, sq_a, atol=1e-12)
    assert all(v > 0 for v in lam.grid)


def test_C9_8_surface_is_the_bernstein_sum_of_the_net_and_the_tangents_end_at_net_points():
    fig = cs.bezier_net_figure()
    h = np.random.default_rng(4).normal(size=(4, 4))
    data = fig.compute(heights=h.ravel())
    z = grid(data["surface"]["z"])
    for i in (0, 3, 7):
        for j in (1, 5, 10):
            u, v = cs.U[i], cs.U[j]
            want = sum(bern(3, a, u) * bern(3, b, v) * h[a, b] for a in range(4) for b in range(4))
            assert math.isclose(z[i, j], want, abs_tol=1e-13)
    arrows = np.column_stack([data["coons data"][c] for c in "xyz"])
    net = cs.bezier_net(h)
    # from the corner 00: the spike along u ends at b10, along v at b01
    np.testing.assert_allclose(arrows[1], net[1, 0], atol=1e-13)
    np.testing.assert_allclose(arrows[3], net[0, 1], atol=1e-13)


def test_controls_are_the_kinds_the_page_describes():
    kinds = {fid: [type(c) for c in b().controls] for b, fid in zip(BUILDERS, IDS)}
    assert kinds["C9.2-notation"] == [Choice] and kinds["C9.3-ruled-and-bilinear"] == [Choice]
    assert kinds["C9.4-C9.5-blending"] == [Choice, ColumnSlider, ColumnSlider]
    assert kinds["C9.6-twist"] == [ColumnSlider] * 4
    assert kinds["C9.7-g1-join"] == [Slider, Choice] and kinds["C9.8-bezier-net"] == []
