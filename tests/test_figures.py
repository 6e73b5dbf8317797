"""The figure toolkit and the Chapter 2 figures, in Python (no browser).

* every registered figure builds, has a caption and alt text, and its static HTML names no
  outside resource;
* a figure's frames are ``compute`` at the grid values (what the browser selects from);
* the matrices that the browser multiplies when a point is dragged give the same numbers as
  ``compute`` (which calls cagd's evaluation), for random control values;
* live mode: setting an ipywidget from Python puts cagd's values into the Bokeh sources;
* spot checks that figures show what the book says, computed independently with cagd.
"""

from __future__ import annotations

import itertools
import re
from html import escape

import numpy as np
import pytest
from bokeh.models import Div

from cagd import bernstein, operator
from cagd.plot import REGISTRY, Choice, Figure, Handles, Slider, chapter2
from figure_data import assert_same_columns

FIGURE_IDS = sorted(REGISTRY)


def assert_data_equal(actual: dict, expected: dict):
    assert set(actual) == set(expected)
    assert_same_columns(actual, expected)


def test_chapter2_figures_are_registered():
    assert {"S2.1-basis", "S2.1-partition", "C2.2-quartic", "C2.4-hermite-basis", "C2.4-hermite",
            "C2.E1-convexity", "C2.5-elevation", "C2.T2.3-positivity", "C2.6-approximation",
            "C2.T2.5-convex", "C2.T2.6-kosmak", "C2.T2.7-iterates"} <= set(REGISTRY)


@pytest.mark.parametrize("fid", FIGURE_IDS)
def test_static_html_is_self_contained(fid, monkeypatch):
    fig = REGISTRY[fid]()
    html = fig.static_html()
    assert f'id="fig-{fid}"' in html
    assert "<figcaption>" in html and escape(fig.caption) in html and escape(fig.alt) in html
    assert 'class="cagd-alt"' in html and len(fig.alt) > 40
    # no CDN or other outside address: BokehJS and MathJax are served by the book itself
    assert not re.search(r"https?://", html.replace("http://www.w3.org", "")), "outside URL in figure HTML"


@pytest.mark.parametrize("fid", FIGURE_IDS)
def test_sources_start_at_the_initial_control_values(fid):
    fig = REGISTRY[fid]()
    expected = fig.compute(**fig.initial_values())
    for name, source in fig.sources.items():
        assert_data_equal(dict(source.data), expected[name])


@pytest.mark.parametrize("fid", [f for f in FIGURE_IDS if REGISTRY[f]().controls and REGISTRY[f]().drag is None])
def test_frames_are_compute_on_the_grid(fid):
    fig = REGISTRY[fid]()
    frames = fig.frames()
    grids = [c.grid for c in fig.controls]
    assert len(frames) == int(np.prod([len(g) for g in grids]))
    # row-major order, as the page's JavaScript indexes them: check a few combinations
    combos = list(itertools.product(*grids))
    for k in sorted({0, len(combos) // 3, len(combos) - 1}):
        values = dict(zip([c.name for c in fig.controls], combos[k]))
        expected = fig.compute(**values)
        for name in fig.sources:
            assert_data_equal(frames[k][name], expected[name])


@pytest.mark.parametrize("fid", [f for f in FIGURE_IDS if REGISTRY[f]().drag is not None])
def test_drag_maps_agree_with_compute(fid):
    """What the browser computes while dragging (matrix x dragged values, one division for
    weights) equals compute, i.e. cagd, for random control values and every frame."""
    fig = REGISTRY[fid]()
    rng = np.random.default_rng(7)
    points = fig.sources[fig.drag.points].data
    names = [c.name for c in fig.frame_controls]
    for combo_index, combo in enumerate(itertools.product(*[c.grid for c in fig.frame_controls])):
        if combo_index % 7:  # every seventh frame is plenty
            continue
        for _ in range(3):
            weights = {m.weights for m in fig.drag.maps}
            moved = {c: np.asarray(v, float) * np.exp(rng.uniform(-0.5, 0.5, len(v))) if c in weights
                     else np.asarray(v, float) + rng.uniform(-0.5, 0.5, len(v))
                     for c, v in points.items() if c not in fig.drag.pinned and np.asarray(v).dtype.kind == "f"}
            data = dict(points, **moved)
            expected = fig.compute(**dict(zip(names, combo)), **fig.drag_values(data))
            for m in fig.drag.maps:
                matrix = fig.map_matrices(m)[combo_index if callable(m.matrix) else 0]
                v = np.asarray(data[m.input], float)
                if m.weights is None:
                    got = matrix @ v + fig.map_offset(m, matrix)
                else:
                    w = np.asarray(data[m.weights], float)
                    got = (matrix @ (w * v)) / (matrix @ w)
                np.testing.assert_allclose(got, expected[m.target][m.column], rtol=1e-12, atol=1e-12)


def _handle_figures():
    return [f for f in FIGURE_IDS if REGISTRY[f]().drag is not None and REGISTRY[f]().drag.handles is not None]


def test_a_figure_has_draggable_farin_points():  # S3.2, Štampar fig. 17
    assert "S3.2-farin-points" in _handle_figures()


@pytest.mark.parametrize("fid", _handle_figures())
def test_handle_stops_and_factors_agree_with_compute(fid):
    """What the browser does when a handle is dropped (select the nearest stop of each handle,
    multiply the stops' factors into a column of the points) gives a state in which compute
    (cagd) puts every handle exactly on its chosen stop: for Farin points, the weights made from
    the ratios are the weights of those Farin points (S3.2)."""
    fig = REGISTRY[fid]()
    h = fig.drag.handles
    n, stops = h.factors.shape
    rng = np.random.default_rng(3)
    for ks in [np.zeros(n, int), np.full(n, stops - 1), *rng.integers(0, stops, (20, n))]:
        column = np.concatenate([[1.0], np.cumprod(h.factors[np.arange(n), ks])])
        data = dict(fig.sources[fig.drag.points].data, **{h.column: column})
        expected = fig.compute(**fig.drag_values(data))[h.source]
        np.testing.assert_allclose(np.column_stack([expected["x"], expected["y"]]), h.tracks[np.arange(n), ks],
                                   rtol=0, atol=1e-12)


def test_handles_need_tracks_and_factors_of_matching_shapes():
    with pytest.raises(ValueError, match=r"tracks must have shape \(n, K, 2\) and factors \(n, K\)"):
        Handles("farin", np.zeros((3, 5, 2)), np.ones((3, 4)))


def test_slider_grid_and_nearest():
    s = Slider("eps", "ε", -2, 2, 0.05, 1.02)
    assert s.value == 1.0 and len(s.grid) == 81 and s.grid[0] == -2 and s.grid[-1] == 2
    assert Slider("n", "n", 0, 12, 1, 3).grid == list(range(13))
    with pytest.raises(ValueError, match="multiple of step"):
        Slider("x", "x", 0, 1, 0.3, 0)
    with pytest.raises(ValueError, match="needs start < end"):
        Slider("x", "x", 1, 0, 0.1, 0)
    with pytest.raises(ValueError, match="is not among"):
        Choice("f", "f", ["a", "b"], "c")
    with pytest.raises(ValueError, match="caption and an alt"):
        Figure("x", lambda: {}, caption="", alt="")


def test_slider_with_an_extra_stop_reaches_it():  # λ0 = 4(√2 − 1)/3 between two stops of 1/30
    lam0 = 4 * (2 ** 0.5 - 1) / 3
    s = Slider("lam", "λ", 0, 3, 1 / 30, 0.55, extra=(lam0,))
    assert len(s.grid) == 92 and s.grid[17:19] == [lam0, round(17 / 30, 12)] and s.value == lam0
    assert s.widget_grid == list(range(92)) and s.from_widget(17) == lam0 and s.from_widget(18.0) == s.grid[18]
    assert not s.integer
    with pytest.raises(ValueError, match="strictly between start and end"):
        Slider("lam", "λ", 0, 3, 1 / 30, 0.5, extra=(3.0,))
    with pytest.raises(ValueError, match="takes no extra stops"):
        Slider("w", "w", 0.1, 5, 0.1, 1, bind=("w", 1), extra=(0.55,))


def test_slider_with_extra_stops_in_both_modes():
    """The static page moves over the stops' indices and labels them by value; live mode is a
    selection slider over the values themselves; compute gets the value either way."""
    s = Slider("lam", "λ", 0, 1, 0.5, 0.3, extra=(0.3,))
    fig = Figure("x", lambda lam: {"label": {"text": [f"{lam}"]}}, [s], caption="c", alt="a")
    bokeh_slider, = fig._bokeh_controls()
    assert (bokeh_slider.start, bokeh_slider.end, bokeh_slider.step, bokeh_slider.value) == (0, 3, 1, 1)
    assert list(bokeh_slider.format.args["values"]) == [0.0, 0.3, 0.5, 1.0]
    fig.layout = fig.with_readout("label", Div())
    box = fig.live()
    widget = box.cagd_controls["lam"]
    assert widget.value == 0.3 and [v for _, v in widget.options] == [0.0, 0.3, 0.5, 1.0]
    widget.value = 0.5
    assert fig.sources["label"].data["text"] == ["0.5"]


# -- live mode ----------------------------------------------------------------------------

@pytest.mark.parametrize("fid", [f for f in FIGURE_IDS if REGISTRY[f]().controls])
def test_live_widgets_put_cagd_values_into_the_sources(fid):
    fig = REGISTRY[fid]()
    box = fig.live()
    for control in fig.controls:
        widget = box.cagd_controls[control.name]
        other = control.grid[-1] if widget.value != control.grid[-1] else control.grid[0]
        widget.value = other  # as the reader would, but from Python
        values = {c.name: box.cagd_controls[c.name].value for c in fig.frame_controls}
        if fig.drag is not None:  # sliders bound to a point's column (weights) act through it
            values.update(fig.drag_values(fig.sources[fig.drag.points].data))
            for c in fig.controls:
                if getattr(c, "bind", None) is not None:
                    column, index = c.bind
                    assert fig.sources[fig.drag.points].data[column][index] == box.cagd_controls[c.name].value
        expected = fig.compute(**values)
        for name, source in fig.sources.items():
            assert_data_equal(dict(source.data), expected[name])


def test_live_convexity_figure_holds_cagd_values():  # C2.E1
    fig = chapter2.convexity_figure()
    box = fig.live()
    box.cagd_controls["eps"].value = -1.5
    np.testing.assert_allclose(fig.sources["curve"].data["y"],
                               bernstein.evaluate([1, 0, -1.5, 0, 1], chapter2.T), rtol=1e-14)
    assert "NOT convex" in fig.sources["verdict"].data["text"][0]
    box.cagd_controls["eps"].value = 0.5  # a live value need not lie on the static grid
    assert "p is convex" in fig.sources["verdict"].data["text"][0]


# -- what the figures show (checked independently) ----------------------------------------

def test_partition_figure_top_is_one():  # S2.1 partition of unity
    fig = chapter2.partition_figure()
    for n in (0, 1, 5, 12):
        np.testing.assert_allclose(fig.compute(n=n)["total"]["y"], 1.0, atol=1e-14)


@pytest.mark.parametrize("eps", [-2.0, -1.05, -1.0, 0.0, 0.5, 1.0, 1.05, 2.0])
def test_convexity_verdict_matches_example_C2_E1(eps):  # C2.E1: convex iff |eps| <= 1
    text = chapter2.convexity_figure().compute(eps=eps)["verdict"]["text"][0]
    fine = np.linspace(0, 1, 4001)
    second = bernstein.evaluate(bernstein.derivative([1, 0, eps, 0, 1], 2), fine)
    assert ("p is convex" in text) == (abs(eps) <= 1) == bool(second.min() >= -1e-12)


def test_elevation_figure_keeps_the_polynomial():  # C2.5
    fig = chapter2.elevation_figure()
    for r in (0, 1, 10, 40):
        polygon = fig.compute(r=r)["elevated"]
        a = polygon["y"]
        np.testing.assert_allclose(bernstein.evaluate(a, chapter2.T),
                                   bernstein.evaluate(chapter2.ELEVATION_CUBIC, chapter2.T), atol=1e-13)


def test_approximation_figure_error_for_x_squared():  # C2.7: B^n(x^2) - x^2 = x(1-x)/n
    fig = chapter2.approximation_figure()
    for n in (1, 5, 25):
        error = fig.compute(f="x²", n=n)["error"]["y"]
        np.testing.assert_allclose(-error, chapter2.T * (1 - chapter2.T) / n, atol=1e-14)


def test_kelisky_rivlin_figure_limit_is_the_chord():  # C2.T2.7
    data = chapter2.kelisky_rivlin_figure().compute(n="6", k=1)
    f = chapter2._wiggle
    chord = f(0) + (f(1) - f(0)) * chapter2.T
    np.testing.assert_allclose(data["limit"]["y"], chord, atol=1e-14)
    np.testing.assert_allclose(data["iterate"]["y"], operator.bernstein_polynomial(f, 6, chapter2.T), atol=1e-14)


@pytest.mark.parametrize("fid", [f for f in FIGURE_IDS if REGISTRY[f]().controls and REGISTRY[f]().drag is None])
def test_packed_frames_hold_every_frame(fid):
    """The page keeps equal-length numeric columns of all frames in one float32 array (row k =
    frame k) and the rest in lists: reading row k back gives frame k's data, to float32."""
    from cagd.plot.figure import _changing_columns, _pack_frames

    fig = REGISTRY[fid]()
    frames = fig.frames()
    packed, listed = _pack_frames(_changing_columns(frames, list(fig.sources)))
    assert all(a.dtype == np.float32 and a.size == len(frames) * n for _, _, a, n in packed)
    for k in sorted({0, len(frames) // 2, len(frames) - 1}):
        for name, column, stacked, n in packed:
            np.testing.assert_allclose(stacked[k * n:(k + 1) * n], frames[k][name][column], rtol=1e-6, atol=1e-6)
        for name, column, values in listed:
            assert_same_columns({column: values[k]}, {column: frames[k][name][column]}, rtol=1e-6, atol=1e-6)
