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

from cagd.plot import REGISTRY, Choice, ColumnSlider, Figure, Handles, LinearMap, Slider, live, static
from figure_data import assert_same_columns

FIGURE_IDS = sorted(REGISTRY)


def assert_data_equal(actual: dict, expected: dict):
    assert set(actual) == set(expected)
    assert_same_columns(actual, expected)


def test_figures_of_bernstein_page_are_registered():
    assert {"S2.1-basis", "S2.1-partition", "C2.2-quartic", "C2.4-hermite-basis", "C2.4-hermite",
            "C2.E1-convexity", "C2.5-elevation", "C2.T2.3-positivity", "C2.6-approximation",
            "C2.T2.5-convex", "C2.T2.6-kosmak", "C2.T2.7-iterates"} <= set(REGISTRY)


@pytest.mark.parametrize("fid", FIGURE_IDS)
def test_static_html_is_self_contained(fid, monkeypatch):
    fig = REGISTRY[fid]()
    html = static.html(fig)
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
                frame = combo_index if callable(m.matrix) or callable(m.offset) else 0
                matrix = fig.map_matrices(m)[frame]
                offset = fig.map_offset(m, matrix, dict(zip(names, combo)))
                # the points' columns, or (a map drawing from what an earlier map placed) those
                # of its source, which the earlier map's check has just compared with compute
                given = data if m.from_source is None else expected[m.from_source]
                got = m.apply(matrix, offset, given)
                np.testing.assert_allclose(got, expected[m.target][m.column], rtol=1e-12, atol=1e-12,
                                           err_msg=f"{fid}: {m.target}.{m.column} at {combo}")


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
        ColumnSlider("w", "w", 0.1, 5, 0.1, 1, extra=(0.55,), column="w", index=1)
    with pytest.raises(ValueError, match="needs the column and the index"):
        ColumnSlider("w", "w", 0.1, 5, 0.1, 1)


def test_slider_with_extra_stops_in_both_modes():
    """The static page moves over the stops' indices and labels them by value; live mode is a
    selection slider over the values themselves; compute gets the value either way."""
    s = Slider("lam", "λ", 0, 1, 0.5, 0.3, extra=(0.3,))
    fig = Figure("x", lambda lam: {"label": {"text": [f"{lam}"]}}, [s], caption="c", alt="a")
    bokeh_slider = s.bokeh_widget("x/control/lam")
    assert (bokeh_slider.start, bokeh_slider.end, bokeh_slider.step, bokeh_slider.value) == (0, 3, 1, 1)
    assert list(bokeh_slider.format.args["values"]) == [0.0, 0.3, 0.5, 1.0]
    fig.layout = fig.with_readout("label", Div())
    box = live.widget(fig)
    widget = box.cagd_controls["lam"]
    assert widget.value == 0.3 and [v for _, v in widget.options] == [0.0, 0.3, 0.5, 1.0]
    widget.value = 0.5
    assert box.cagd_sources["label"].data["text"] == ["0.5"]


# -- live mode ----------------------------------------------------------------------------

@pytest.mark.parametrize("fid", [f for f in FIGURE_IDS if REGISTRY[f]().controls])
def test_live_widgets_put_cagd_values_into_the_sources(fid):
    fig = REGISTRY[fid]()
    box = live.widget(fig)
    shown = box.cagd_sources
    for control in fig.controls:
        widget = box.cagd_controls[control.name]
        other = control.grid[-1] if widget.value != control.grid[-1] else control.grid[0]
        widget.value = other  # as the reader would, but from Python
        values = {c.name: box.cagd_controls[c.name].value for c in fig.frame_controls}
        if fig.drag is not None:  # column sliders (weights) act through the points' column
            values.update(fig.drag_values(shown[fig.drag.points].data))
            for c in fig.column_sliders:
                assert shown[fig.drag.points].data[c.column][c.index] == box.cagd_controls[c.name].value
        expected = fig.compute(**values)
        for name, source in shown.items():
            assert_data_equal(dict(source.data), expected[name])
    # the figure itself is untouched: its own sources still hold the initial values
    initial = fig.compute(**fig.initial_values())
    for name, source in fig.sources.items():
        assert_data_equal(dict(source.data), initial[name])


@pytest.mark.parametrize("fid", [f for f in FIGURE_IDS if REGISTRY[f]().controls and REGISTRY[f]().drag is None])
def test_packed_frames_hold_every_frame(fid):
    """The page keeps equal-length numeric columns of all frames as one array of 16-bit codes
    (differences of levels from frame to frame) and the rest in float32 lists: unpacking row k
    gives frame k's data within half a level of the column's range, NaN where it is NaN."""
    fig = REGISTRY[fid]()
    frames = fig.frames()
    packed, listed, ragged = static.pack_frames(static.changing_columns(frames, list(fig.sources)))
    assert all(codes.dtype == np.int16 and codes.size == len(frames) * n for _, _, codes, n, _, _ in packed)
    for name, column, codes, lo, step, lengths, counts in ragged:  # arrays of different lengths
        assert codes.dtype == np.int16 and len(counts) == len(frames)
        for k, got in enumerate(static.unpack_ragged(codes, lo, step, lengths, counts)):
            want = frames[k][name][column]
            assert_same_columns({column: got}, {column: want}, rtol=0, atol=step / 2 * (1 + 1e-9) + 1e-15)
    for name, column, codes, n, lo, step in packed:
        values = static.unpack_column(codes, n, lo, step)
        want = np.stack([np.asarray(f[name][column], float) for f in frames])
        finite = want[np.isfinite(want)]
        span = finite.max() - finite.min() if finite.size else 0.0
        assert step * static.LEVELS == pytest.approx(span, rel=1e-12) or span == 0
        np.testing.assert_array_equal(np.isnan(values), np.isnan(want))
        np.testing.assert_allclose(values, want, rtol=0, atol=span / static.LEVELS / 2 * (1 + 1e-9) + 1e-15)
    for k in sorted({0, len(frames) // 2, len(frames) - 1}):
        for name, column, values in listed:
            assert_same_columns({column: values[k]}, {column: frames[k][name][column]}, rtol=1e-6, atol=1e-6)


def test_packed_columns_survive_wide_jumps_nan_and_constant_columns():
    """Levels are differences modulo 2**16 from frame to frame: a jump across the whole range,
    NaN codes and a constant column come back as they were."""
    values = np.array([[0.0, 1.0, np.nan, 5.0], [1.0, 0.0, 2.0, 5.0], [0.0, np.nan, -3.0, 5.0]])
    codes, lo, step = static.pack_column(values)
    got = static.unpack_column(codes, 4, lo, step)
    np.testing.assert_array_equal(np.isnan(got), np.isnan(values))
    np.testing.assert_allclose(got, values, rtol=0, atol=step / 2 * (1 + 1e-9))
    assert static.pack_column(np.array([[1.0, np.inf]])) is None  # sent as it is
    ragged = [np.array([0.0, 2.0]), [np.array([1.0]), np.array([np.nan, 3.0, 0.5])], np.array([4.0, 1.0, 0.0])]
    codes, lo, step, lengths, counts = static.pack_ragged(ragged)
    got = static.unpack_ragged(codes, lo, step, lengths, counts)
    assert list(lengths) == [2, 1, 3, 3] and list(counts) == [-1, 2, -1]
    np.testing.assert_allclose(got[0], ragged[0], atol=step / 2)
    np.testing.assert_allclose(got[1][1], ragged[1][1], atol=step / 2)
    assert np.isnan(got[1][1][0]) and static.pack_ragged([np.array([1.0]), ["a"]]) is None


def test_frames_js_unpacks_as_the_python_reference(tmp_path):
    """js/frames.js adds the codes up (modulo 2**16) and scales them as static.unpack_column."""
    import json

    from cagd.plot.js import code

    rng = np.random.default_rng(4)
    values = np.cumsum(rng.normal(size=(6, 5)), axis=0)
    values[2, 3] = np.nan
    codes, lo, step = static.pack_column(values)
    lines = [[rng.normal(size=k + 1), rng.normal(size=2)] for k in range(6)]  # a multi_line per frame
    lines[4][0][1] = np.nan
    r_codes, r_lo, r_step, lengths, counts = static.pack_ragged(lines)
    plain = lambda a: [None if np.isnan(v) else v for v in a.tolist()]  # noqa: E731
    script = f"""
const target = {{data: {{}}}};
const controls = [{{value: 3}}], grids = [[0, 1, 2, 3, 4, 5]];
const packed = [["t", "y", new Int16Array({json.dumps(codes.tolist())}), 5, {lo!r}, {step!r}]];
const ragged = [["t", "ys", new Int16Array({json.dumps(r_codes.tolist())}), {r_lo!r}, {r_step!r},
                 {json.dumps(lengths.tolist())}, {json.dumps(counts.tolist())}]];
const listed = [], sources = {{t: target}};
const rows = [];
const plain = (a) => Array.from(a, v => (Number.isNaN(v) ? null : v));
for (const k of [3, 2, 0, 5, 4]) {{
  controls[0].value = k;
  (function () {{
{code("frames")}
  }})();
  rows.push([plain(target.data.y), target.data.ys.map(plain)]);
}}
console.log(JSON.stringify(rows));
"""
    rows = _run_node(tmp_path, script)
    want = static.unpack_column(codes, 5, lo, step)
    want_lines = static.unpack_ragged(r_codes, r_lo, r_step, lengths, counts)
    for k, (row, line) in zip([3, 2, 0, 5, 4], rows):
        assert row == plain(want[k])  # the same arithmetic
        assert line == [plain(a) for a in want_lines[k]]


# -- registration and repeatable rendering ------------------------------------------------

@pytest.mark.parametrize("fid", FIGURE_IDS)
def test_registered_id_is_the_id_the_builder_builds(fid):
    assert REGISTRY[fid]().id == fid


def _canonical(page: str) -> str:
    """A page with Bokeh's generated ids (model ids p1234, document and element uuids)
    renamed in order of first appearance, so two renderings can be compared."""
    names: dict[str, str] = {}
    pattern = r"\bp\d{4,}\b|[0-9a-f]{8}-[0-9a-f]{4}-[0-9a-f]{4}-[0-9a-f]{4}-[0-9a-f]{12}"
    return re.sub(pattern, lambda m: names.setdefault(m.group(0), f"id{len(names)}"), page)


def test_live_sends_only_the_columns_that_changed():
    """Moving ε changes the curves' y, not their x: the kernel sends Bokeh only the y columns
    (each column is messages to the page), and the whole source when a length changes."""
    fig = REGISTRY["C2.E1-convexity"]()
    box = live.widget(fig)
    events = []
    box.cagd_sources["curve"].document.on_change(events.append)
    control = box.cagd_controls["eps"] if "eps" in box.cagd_controls else next(iter(box.cagd_controls.values()))
    control.value = control.value + control.step
    sent = {e.model.name.split("/")[-1]: e.cols for e in events if type(e).__name__ == "ColumnDataChangedEvent"}
    assert sent["curve"] == ["y"] and sent["polygon"] == ["y"], sent
    fig = REGISTRY["S2.1-basis"]()  # the degree changes the number of curves: whole sources
    box = live.widget(fig)
    (control,) = fig.controls
    widget = box.cagd_controls[control.name]
    widget.value = control.grid[-1] if widget.value != control.grid[-1] else control.grid[0]
    for name, source in box.cagd_sources.items():  # the page holds cagd's data, lengths and all
        assert_data_equal(dict(source.data), fig.compute(**{control.name: widget.value})[name])


def test_live_sends_the_drag_targets_whole_even_when_the_kernel_holds_the_same_values():
    """The page's js/drag.js writes the drag maps' targets (a released stop handle redraws them
    with the matrices the page holds, before the kernel's answer arrives), and that write reaches
    the kernel after its answer: the kernel's copy can then hold an older state than the page. So
    the kernel sends every column of those sources on each redraw, even what its copy holds;
    the dragged points it never sends back unchanged."""
    fig = REGISTRY["S0.6-hermite"]()
    box = live.widget(fig)
    sources, widget = box.cagd_sources, box.cagd_controls["theta0"]
    older = fig.compute(theta0=widget.value, theta1=box.cagd_controls["theta1"].value)
    widget.value = widget.value + 5  # the page shows this answer ...
    targets = {m.target for m in fig.drag.maps}
    assert {"good", "tangent handles"} <= targets and fig.drag.points not in targets
    for name in targets:  # ... and the page's older redraw comes back to the kernel's copy
        sources[name].data = dict(older[name])
    events = []
    sources["good"].document.on_change(events.append)
    widget.value = widget.value - 5  # compute gives what the kernel's copy holds: sent all the same
    figure_sources = set(sources.values())  # (not the drag's matrices, which the kernel refills)
    sent = {e.model.name.split("/")[-1]: sorted(e.cols) for e in events
            if type(e).__name__ == "ColumnDataChangedEvent" and e.model in figure_sources}
    for name in targets:
        assert sent.get(name) == sorted(older[name]), (name, sent.get(name))
    assert fig.drag.points not in sent  # the points did not move


def test_live_sends_each_redraw_as_one_bokeh_patch():
    """BokehModel sends every change as its own PATCH-DOC (3 comm messages, plus 2 per array):
    live.py sends one redraw's changes as one patch with the arrays inline, 3 messages, one
    event per source that changed."""
    import json

    from cagd.plot.figure import same_data

    fig = REGISTRY["C2.E1-convexity"]()
    box = live.widget(fig)
    model = [c for c in box.children if hasattr(c, "_model")][0]
    sent = []
    model.send = lambda content, buffers=None: sent.append((content, buffers))
    control = next(iter(box.cagd_controls.values()))
    before = {name: dict(src.data) for name, src in box.cagd_sources.items()}
    control.value = control.value + control.step
    assert len(sent) == 3 and all(b is None for _, b in sent)  # header, metadata, content
    events = json.loads(sent[2][0]["payload"])["events"]
    changed = {src.id for name, src in box.cagd_sources.items() if not same_data(before[name], src.data)}
    assert len(changed) >= 4 and {e["model"]["id"] for e in events} == changed


def test_live_errors_appear_and_go_without_touching_the_box_otherwise():
    """An exception in compute goes to the box under the figure (in a kernel it shows there;
    here it is raised); the next good value clears the box, and later steps leave it alone."""
    fig = REGISTRY["C2.E1-convexity"]()
    good = fig.compute
    box = live.widget(fig)
    control = next(iter(box.cagd_controls.values()))
    errors = [c for c in box.children if type(c).__name__ == "Output"][0]
    cleared = []
    original_clear = errors.clear_output
    errors.clear_output = lambda *a, **k: (cleared.append(1), original_clear(*a, **k))

    def failing(**values):
        raise ValueError("eps must be positive (a test)")

    fig.compute = failing
    with pytest.raises(ValueError, match="a test"):
        control.value = control.value + control.step
    assert len(cleared) == 1
    fig.compute = good
    control.value = control.value + control.step  # clears the error
    control.value = control.value - control.step  # nothing to clear
    assert len(cleared) == 2


@pytest.mark.parametrize("fid", ["C2.2-quartic", "C2.E1-convexity", "C3.T3.1-de-casteljau", "C4.4-weights",
                                 "S3.2-farin-points", "C4.1-quarter-circle"])
def test_a_figure_renders_static_live_static_with_the_same_page(fid):
    """A reader re-running a cell renders one figure again: it must work every time, in
    either mode, and give the same page; the figure's own models are never changed."""
    fig = REGISTRY[fid]()
    before = {name: dict(src.data) for name, src in fig.sources.items()}
    first = static.html(fig)
    box = live.widget(fig)
    for control in fig.controls:  # move every live control: only the rendering's copies change
        widget = box.cagd_controls[control.name]
        widget.value = control.grid[-1] if widget.value != control.grid[-1] else control.grid[0]
    again = static.html(fig)
    assert _canonical(first) == _canonical(again)
    assert live.widget(fig) is not box  # a second live rendering works too
    for name, src in fig.sources.items():
        assert_data_equal(dict(src.data), before[name])


def test_rendering_never_adds_callbacks_to_the_figure():
    fig = REGISTRY["C3.T3.1-de-casteljau"]()
    callbacks = {name: dict(src.js_property_callbacks) for name, src in fig.sources.items()}
    static.html(fig)
    live.widget(fig)
    assert {name: dict(src.js_property_callbacks) for name, src in fig.sources.items()} == callbacks
    assert fig.sources["points"].js_property_callbacks == {}  # the drag is wired on a copy


def _drag_callback(box, fig):
    (callback,) = [cb for cb in box.cagd_sources[fig.drag.points].js_property_callbacks["change"]
                   if "matrix_sets" in cb.args]
    return callback


def test_live_drag_uses_the_matrices_of_the_current_control_values():
    """In JupyterLab a drag runs the page's own JavaScript; the matrices it multiplies are those
    of the current t, sent again by Python whenever t moves (any t, not only the page's grid),
    in a source of their own: a new value of the callback's args (which hold models) made Bokeh
    walk the whole document on every redraw."""
    fig = REGISTRY["C3.T3.1-de-casteljau"]()
    box = live.widget(fig)
    callback = _drag_callback(box, fig)
    assert callback.args["controls"] == [] and callback.args["grids"] == []
    holder = callback.args["matrix_sets"]
    args_before = callback.args
    box.cagd_controls["t"].value = 0.4137  # off the static grid
    expected, _ = fig.matrix_sets({"t": 0.4137})
    assert callback.args is args_before and callback.args["matrix_sets"] is holder  # only its data
    (got,) = holder.data["sets"]
    assert len(got) == len(expected)
    for got_set, expected_set in zip(got, expected):
        assert len(got_set[2]) == len(expected_set[2]) == 2  # one frame (rows, cols): the current t
        np.testing.assert_array_equal(got_set[0], expected_set[0])
    # and the matrix is de Casteljau's at that t: level 3 is P(t) = B(t) b
    from cagd import curves
    level3 = [m for m in fig.drag.maps if m.target == "level 3"][0]
    (matrix,) = fig.map_matrices(level3, {"t": 0.4137})
    np.testing.assert_allclose(matrix @ bezier_points(fig), curves.evaluate(bezier_points(fig), 0.4137)[None, :],
                               rtol=0, atol=1e-15)


def bezier_points(fig):
    data = fig.sources[fig.drag.points].data
    return np.column_stack([data["x"], data["y"]])


def test_the_browser_code_lives_in_js_files():
    from cagd.plot import js

    from pathlib import Path

    for name in ("frames", "drag", "handles", "column_slider", "readout", "stop_label"):
        text = (Path(js.__file__).parent / f"{name}.js").read_text(encoding="utf-8")
        assert "// args:" in text  # each file says what the callback receives
        # the page gets the code without the comment lines, and nothing else is dropped
        kept = [line for line in text.splitlines() if not line.lstrip().startswith("//")]
        assert js.code(name).endswith("\n".join(kept)) and "// args:" not in js.code(name)
    assert "function frame_index" in js.code("drag") and "function frame_index" in js.code("frames")


def test_fresh_copies_models_that_refer_to_each_other():
    """A callback whose args hold the plot, whose drag tool holds a renderer: a cycle of
    references, copied whatever the order (values are not re-checked while copying)."""
    from bokeh.models import CustomJS
    from bokeh.plotting import figure as bokeh_figure

    from cagd.plot.fresh import FreshModels

    fig = Figure("x", lambda points=np.zeros((2, 2)): {"points": {"x": points[:, 0], "y": points[:, 1]}},
                 caption="c", alt="a")
    p = bokeh_figure()
    renderer = p.scatter("x", "y", source=fig.source("points"))
    fig.draggable(p, "points", {"points": ("x", "y")}, maps=[], pinned=(), renderer=renderer)
    fig.sources["points"].js_on_change("data", CustomJS(args=dict(plot=p, renderer=renderer), code=""))
    fig.layout = p
    for _ in range(3):
        models = FreshModels(fig)
        copy = models.layout
        assert copy is not p and copy.id != p.id
        (tool,) = [t for t in copy.toolbar.tools if t.__class__.__name__ == "PointDrawTool"]
        assert tool.renderers == [models[renderer]] and models[renderer].glyph is not renderer.glyph
        (callback,) = models.sources["points"].js_property_callbacks["change:data"]
        assert callback.args["plot"] is copy and callback.args["renderer"] is models[renderer]


@pytest.mark.parametrize("fid", FIGURE_IDS)
def test_fresh_copies_draw_what_the_figure_draws(fid):
    """Every glyph of the rendered copy has the original's properties: a colour read from a
    column (fill_color="color") stays a column, not the constant string "color"."""
    from bokeh.model import Model
    from bokeh.models.glyph import Glyph

    from cagd.plot.fresh import FreshModels

    fig = REGISTRY[fid]()
    models = FreshModels(fig)
    glyphs = [m for m in fig.layout.references() if isinstance(m, Glyph)]
    assert glyphs
    for glyph in glyphs:
        copy = models[glyph].properties_with_values(include_defaults=True)
        for name, value in glyph.properties_with_values(include_defaults=True).items():
            if isinstance(value, Model):  # a colour mapper, say: its copy
                assert copy[name] is models[value], f"{fid}: {type(glyph).__name__}.{name}"
            elif not isinstance(value, (list, tuple)) or value:  # (decorations: copied models)
                assert copy[name] == value, f"{fid}: {type(glyph).__name__}.{name}"


def test_sliders_show_as_many_decimals_as_their_stops_need_static_and_live():
    """A slider over 0, 0.125, ..., 0.75 must read 0.375, not 0.38, on the page and in JupyterLab."""
    eighths = Slider("u", "u", 0, 0.75, 0.125, 0.25)
    assert eighths.bokeh_widget("u").format == "0[.]000"
    assert eighths.ipywidget().readout_format == ".3f"
    tenths = Slider("x", "x", -0.6, 1.6, 0.1, 0.5)
    assert tenths.bokeh_widget("x").format == "0[.]00" and tenths.ipywidget().readout_format == ".2f"
    assert Slider("n", "n", 1, 30, 1, 4).ipywidget().__class__.__name__ == "IntSlider"


# -- column sliders without dragging, and a readout table keyed by them ----------------------

def _table_figure(fid: str = "table-example"):
    """Two column sliders set the heights of a 'line' y = h0 (1 - x) + h1 x; the readout says
    whether the line stays >= 0 on [0, 1] (not linear in h: the page selects it from a table)."""

    x = np.linspace(0, 1, 5)
    M = np.column_stack([1 - x, x])

    def verdict(h0, h1):
        return f"min {min(h0, h1):g}: " + ("positive" if min(h0, h1) >= 0 else "negative somewhere")

    def compute(heights=np.array([1.0, -1.0])):
        h = np.asarray(heights, dtype=float)
        return {"points": {"x": np.array([0.0, 1.0]), "y": h}, "line": {"x": x, "y": M @ h},
                "readout": {"text": [verdict(h[0], h[1])]}}

    controls = [ColumnSlider("h0", "h₀", -2, 2, 1, 1, live_step=0.1, column="y", index=0),
                ColumnSlider("h1", "h₁", -1, 1, 0.5, -1, column="y", index=1)]
    fig = Figure(fid, compute, controls, caption="c", alt="a line whose two end heights two sliders set, and a verdict")
    from bokeh.plotting import figure as bokeh_figure

    p = bokeh_figure()
    p.line("x", "y", source=fig.source("line"))
    fig.draggable(None, "points", {"heights": "y"}, maps=[LinearMap("line", "y", M)], pinned=("x",))
    fig.readout_table("readout", ["h0", "h1"], verdict)
    fig.layout = fig.with_readout("readout", p, preformatted=True)
    return fig, verdict


def test_readout_table_holds_every_combination_row_major_with_each_text_once():
    fig, verdict = _table_figure()
    codes, texts = fig.table_entries()
    combos = list(itertools.product([-2, -1, 0, 1, 2], [-1, -0.5, 0, 0.5, 1]))
    assert len(codes) == 25 and codes.dtype == np.uint8 and len(set(texts)) == len(texts)
    for k, (h0, h1) in enumerate(combos):
        assert texts[codes[k]] == verdict(h0, h1) == fig.compute(heights=[h0, h1])["readout"]["text"][0]
    assert fig.table_entries() is fig.table_entries()  # computed once


def test_column_sliders_without_a_drag_tool_and_the_table_in_the_page():
    from bokeh.models import CustomJS, PointDrawTool

    fig, _ = _table_figure()
    assert fig.drag is not None and not fig.drag.tool
    assert not [m for m in fig.layout.references() if isinstance(m, PointDrawTool)]
    assert 'id="fig-table-example"' in static.html(fig)
    from cagd.plot.fresh import FreshModels
    from cagd.plot import callbacks

    models = FreshModels(fig)
    widgets = {c.name: c.bokeh_widget(f"{fig.id}/control/{c.name}") for c in fig.controls}
    callbacks.readout_table(fig, models, widgets)
    (cb,) = [c for c in widgets["h1"].js_property_callbacks["change:value"] if isinstance(c, CustomJS)]
    assert cb.args["texts"] == fig.table_entries()[1] and cb.args["grids"] == [[-2, -1, 0, 1, 2], [-1, -0.5, 0, 0.5, 1]]
    assert cb.args["source"] is models.sources["readout"] and "frame_index" in cb.code
    assert widgets["h0"].js_property_callbacks["change:value"][0] is cb


def test_readout_table_needs_column_sliders_and_a_text_source():
    fig, verdict = _table_figure()
    with pytest.raises(ValueError, match="keyed by column sliders"):
        fig.readout_table("readout", ["nope"], verdict)
    with pytest.raises(ValueError, match="needs a text column"):
        fig.readout_table("line", ["h0"], verdict)


def test_live_step_gives_the_notebook_a_finer_slider_than_the_page():
    fig, verdict = _table_figure()
    s = fig.controls[0]
    assert s.grid == [-2, -1, 0, 1, 2] and s.bokeh_widget("x").step == 1
    w = s.ipywidget()
    assert w.__class__.__name__ == "FloatSlider" and w.step == 0.1 and w.readout_format == ".2f"
    with pytest.raises(ValueError, match="live_step"):
        Slider("x", "x", 0, 1, 0.5, 0, live_step=0.75)
    box = live.widget(fig)
    box.cagd_controls["h0"].value = -0.3  # off the page's grid: compute decides
    assert box.cagd_sources["readout"].data["text"] == [verdict(-0.3, -1.0)]
    np.testing.assert_allclose(box.cagd_sources["line"].data["y"], np.linspace(-0.3, -1.0, 5))


def test_preformatted_readout_keeps_its_rows():
    fig, _ = _table_figure()
    (div,) = [m for m in fig.layout.references() if isinstance(m, Div)]
    assert div.styles["white-space"] == "pre" and div.styles["font-family"] == "monospace"


@pytest.mark.parametrize("fid", [f for f in FIGURE_IDS if REGISTRY[f]().table is not None])
def test_readout_tables_of_the_book_are_compute(fid):
    fig = REGISTRY[fid]()
    codes, texts = fig.table_entries()
    sliders = fig.table.sliders
    rng = np.random.default_rng(5)
    combos = list(itertools.product(*[c.grid for c in sliders]))
    assert len(codes) == len(combos)
    for k in rng.integers(0, len(combos), 25):
        data = dict(fig.sources[fig.drag.points].data)
        for c, v in zip(sliders, combos[k]):
            column = np.array(data[c.column], dtype=float)
            column[c.index] = v
            data[c.column] = column
        expected = fig.compute(**fig.drag_values(data))[fig.table.source]["text"][0]
        assert texts[codes[k]] == expected, combos[k]


# -- LinearMap of products (PH curves are quadratic in their complex preimage points, S0.2) --

def test_map_of_products_multiplies_the_complex_points_in_pairs():

    data = {"x": [1.0, 2.0, -0.5], "y": [0.5, -1.0, 3.0]}
    z = [complex(x, y) for x, y in zip(data["x"], data["y"])]
    pairs = [(0, 0), (0, 1), (0, 2), (1, 1), (1, 2), (2, 2)]  # j <= k, row by row
    kinds = {"real": lambda a, b: (a * b).real, "imag": lambda a, b: (a * b).imag,
             "real_conj": lambda a, b: (a * b.conjugate()).real, "abs": lambda a, b: abs(a) * abs(b)}
    for kind, f in kinds.items():
        m = LinearMap("t", "x", np.eye(6), input=("x", "y"), products=kind)
        np.testing.assert_allclose(m.vector(data), [f(z[j], z[k]) for j, k in pairs], rtol=1e-15)


def test_map_of_products_needs_a_pair_of_columns_and_a_known_kind():

    with pytest.raises(ValueError, match="input must be the pair"):
        LinearMap("t", "x", np.eye(3), input="x", products="real")
    with pytest.raises(ValueError, match="products must be one of"):
        LinearMap("t", "x", np.eye(3), input=("x", "y"), products="complex")
    with pytest.raises(ValueError, match="takes no weights"):
        LinearMap("t", "x", np.eye(3), input=("x", "y"), products="real", weights="w")
    with pytest.raises(ValueError, match="input must be a column name"):
        LinearMap("t", "x", np.eye(3), input=("x", "y"))


def _frame_map_figures():
    return [f for f in FIGURE_IDS if REGISTRY[f]().frame_maps]


def test_some_figures_draw_curves_from_their_frames():
    assert {"S2.3-affine", "C3.5-joins", "C4.1-quarter-circle", "C4.3-gc1-circle", "C4.5-arc",
            "S3-standard-form", "C2.6-approximation", "C2.3-chord"} <= set(_frame_map_figures())


@pytest.mark.parametrize("fid", _frame_map_figures())
def test_frame_maps_agree_with_compute(fid):
    """What the page draws from a frame's sources (Figure.draw_from_frames: cagd's matrix times
    the frame's control points) is compute's source, in every frame."""
    fig = REGISTRY[fid]()
    for k, (values, frame) in enumerate(zip(fig.frame_values(), fig.frames())):
        for m in fig.frame_maps:
            matrices = fig.map_matrices(m)
            matrix = matrices[k if len(matrices) > 1 else 0]
            got = m.apply(matrix, fig.map_offset(m, matrix, values), frame[m.from_source])
            np.testing.assert_allclose(got, frame[m.target][m.column], rtol=1e-12, atol=1e-12,
                                       err_msg=f"{fid}: {m.target}.{m.column} at {values}")


@pytest.mark.parametrize("fid", _frame_map_figures())
def test_sources_drawn_from_frames_are_not_in_the_frames(fid):
    """The page carries the control points in its frames and draws the curve with drag.js when
    they change (or the frame does): the curve's own frames are not sent."""
    from cagd.plot.fresh import FreshModels

    fig = REGISTRY[fid]()
    html = static.html(fig)
    models = FreshModels(fig)
    callbacks_before = {n: len(s.js_property_callbacks.get("change", [])) for n, s in models.sources.items()}
    from cagd.plot import callbacks
    callbacks.frame_maps(fig, models, [], [])
    for m in fig.frame_maps:
        wired = models.sources[m.from_source].js_property_callbacks["change"]
        assert len(wired) == callbacks_before[m.from_source] + 1
        (callback,) = wired[-1:]
        assert callback.code == code_of("drag") and callback.args["points"] is models.sources[m.from_source]
        assert f'"name":"{fid}/{m.target}"' in html
    # a frames row is [source name, column, codes, ...]: the control points (or weights) that
    # change have one, the curve none
    frames = fig.frames()
    for m in fig.frame_maps:
        for column in (m.input, m.weights):
            if column is not None and any(not np.array_equal(f[m.from_source][column], frames[0][m.from_source][column])
                                          for f in frames):
                assert f'["{m.from_source}","{column}",{{"type":"ndarray"' in html, (m.from_source, column)
        assert f'["{m.target}","{m.column}",' not in html, (m.target, m.column)


def test_draw_from_frames_needs_a_frame_source_and_no_drag():
    fig = REGISTRY["S2.3-affine"]()
    with pytest.raises(ValueError, match="must read from_source, a source of the frames"):
        fig.draw_from_frames([LinearMap("curve", "x", np.eye(4)[[0]])])
    with pytest.raises(ValueError, match="not another map's target"):
        fig.draw_from_frames([LinearMap("curve", "x", np.eye(4)[[0]], input="x", from_source="curve")])
    drag = REGISTRY["C3.T3.1-de-casteljau"]()
    with pytest.raises(ValueError, match="draws with its drag maps"):
        drag.draw_from_frames([LinearMap("curve", "x", np.eye(4), input="x", from_source="points")])


def code_of(name):
    from cagd.plot.js import code
    return code(name)


def _drag_figures():
    return [f for f in FIGURE_IDS if REGISTRY[f]().drag is not None]


@pytest.mark.parametrize("fid", _drag_figures() + _frame_map_figures())
def test_matrix_sets_hold_every_frames_matrix_and_offset(fid):
    """The page's matrix sets (one array of every frame's matrices per set, Figure.matrix_sets)
    give back each map's matrix and offset of every frame (Figure.set_frame, as js/drag.js cuts
    them); a complex matrix as its real parts, then its imaginary parts."""
    from cagd.plot.figure import _flat

    fig = REGISTRY[fid]()
    maps = fig.drag.maps if fig.drag is not None else fig.frame_maps
    sets, which = fig.matrix_sets(maps=maps)
    values = fig.frame_values()
    for m, k in zip(maps, which):
        matrices = fig.map_matrices(m)
        for frame, matrix in enumerate(matrices):
            flat, rows, cols, offset = Figure.set_frame(sets[k], frame)
            assert (rows, cols) == matrix.shape, (fid, m.target, frame)
            np.testing.assert_array_equal(flat, _flat(matrix))
            v = values[frame] if len(matrices) > 1 else {}
            np.testing.assert_array_equal(offset, _flat(fig.map_offset(m, matrix, v)))


def test_drag_js_selects_the_frame_of_the_controls_from_a_matrix_set(tmp_path):
    """js/drag.js reads frame k of a set of many frames (of different shapes here: the degree
    elevation of S2.7, r = 0 ... 20) where Figure.set_frame does."""
    import json

    from cagd.plot.js import code

    fig = REGISTRY["S2.7-elevation"]()
    (control,) = fig.frame_controls
    sets, which = fig.matrix_sets()
    points = {c: list(map(float, v)) for c, v in fig.sources[fig.drag.points].data.items()
              if np.asarray(v).dtype.kind == "f"}
    maps = [m for m in fig.drag.maps if m.target == "elevated"]
    results = []
    for k, value in list(enumerate(control.widget_grid))[::4]:
        # the arrays as BokehJS gives them: its Float64Array subclass, whose constructor takes
        # (values, shape), so that subarray() would return the whole array (a view is needed)
        sets_js = "[" + ",".join(
            f"[new NDArray({json.dumps(s[0].tolist())}), new NDArray({json.dumps(s[1].tolist())}), "
            f"{json.dumps(s[2].tolist())}, {s[3]}, {json.dumps(s[4])}]" for s in sets) + "]"
        maps_js = json.dumps([["elevated", m.column, which[fig.drag.maps.index(m)], m.input] for m in maps])
        script = f"""
const points = {{data: {json.dumps(points)}, change: {{emit() {{}}}}}};
const pinned = {{}}, controls = [{{value: {json.dumps(value)}}}], grids = [{json.dumps(list(control.widget_grid))}];
const elevated = {{data: {{}}}};
class NDArray extends Float64Array {{ constructor(init, shape) {{ super(init); this.shape = shape ?? [this.length]; }} }}
const maps = {maps_js}.map(([t, c, set, input]) => [elevated, c, set, input, null, null, null, null]);
const matrix_sets = {sets_js};
(function () {{  // the body of a CustomJS: a function
{code("drag")}
}})();
console.log(JSON.stringify([Array.from(elevated.data.x), Array.from(elevated.data.y)]));
"""
        got = _run_node(tmp_path, script)
        for m, column in zip(maps, got):
            flat, rows, cols, offset = Figure.set_frame(sets[which[fig.drag.maps.index(m)]], k)
            expected = m.apply(flat.reshape(rows, cols), offset, points)
            np.testing.assert_allclose(column, expected, rtol=1e-13, atol=1e-13)
            results.append(rows)
    assert len(set(results)) > 1  # the frames differ in shape: the cut follows each frame's size


def test_drag_js_computes_the_products_as_the_python_reference(tmp_path):
    """js/drag.js, run by node on a stub of the Bokeh objects, gives M v + offset with v the
    products of LinearMap.vector."""
    import json
    import shutil
    import subprocess

    from cagd.plot.js import code

    node = shutil.which("node")
    if node is None:
        pytest.skip("node is not installed")
    rng = np.random.default_rng(11)
    data = {"x": list(rng.normal(size=3)), "y": list(rng.normal(size=3))}
    matrix = rng.normal(size=(5, 6))
    offset = rng.normal(size=5)
    script = f"""
const points = {{data: {json.dumps(data)}, change: {{emit() {{}}}}}};
const pinned = {{}};
const controls = [], grids = [];
const targets = {{}};
const kinds = ["real", "imag", "real_conj", "abs"];
const maps = kinds.map(k => {{ targets[k] = {{data: {{}}}}; return [targets[k], "v", 0, ["x", "y"], null, k]; }});
const matrix_sets = [[{json.dumps(matrix.ravel().tolist())}, {json.dumps(offset.tolist())}, [5, 6], 1, false]];
(function () {{  // the body of a CustomJS: a function
{code("drag")}
}})();
console.log(JSON.stringify(kinds.map(k => Array.from(targets[k].data.v))));
"""
    path = tmp_path / "drag_test.js"
    path.write_text(script)
    out = json.loads(subprocess.run([node, str(path)], capture_output=True, text=True, check=True).stdout)
    for kind, got in zip(["real", "imag", "real_conj", "abs"], out):
        m = LinearMap("t", "v", matrix, input=("x", "y"), products=kind, offset=offset)
        np.testing.assert_allclose(got, matrix @ m.vector(data) + offset, rtol=1e-13, atol=1e-13)


# -- complex maps, maps drawing from an earlier map, stop handles (the Hermite figure, S0.6) --

def _run_node(tmp_path, script: str):
    import json
    import shutil
    import subprocess

    node = shutil.which("node")
    if node is None:
        pytest.skip("node is not installed")
    path = tmp_path / "script.js"
    path.write_text(script)
    return json.loads(subprocess.run([node, str(path)], capture_output=True, text=True, check=True).stdout)


@pytest.mark.parametrize("fid", ["C2.E1-convexity", "S2.4-two-cubics", "S0.6-hermite", "C5.3-cubic-patch", "C4.4-weights"])
def test_static_callbacks_call_the_pages_library_and_live_ones_carry_their_code(fid):
    """The static page's callbacks carry a call of js.LIBRARY (loaded once per page), not their
    bodies; rendering static changes neither the figure's own models nor what JupyterLab gets,
    whose callbacks carry their code (there is no page library in JupyterLab)."""
    import ast
    import json

    from bokeh.models import CustomJS

    from cagd.plot import js

    fig = REGISTRY[fid]()

    def codes(models):
        return sorted(m.code for m in models if isinstance(m, CustomJS))

    own = codes(fig.layout.references())
    page = static.html(fig)
    # every CustomJS of the page's Bokeh document (a JS string literal of JSON) is a call
    literal = page[page.index("const docs_json = '") + len("const docs_json = '"):]
    docs = json.loads(ast.literal_eval("'" + literal[:literal.index("';")] + "'"))
    found = []

    def walk(value):
        if isinstance(value, dict):
            if value.get("name") == "CustomJS":
                found.append(value["attributes"]["code"])
            for v in value.values():
                walk(v)
        elif isinstance(value, list):
            for v in value:
                walk(v)

    walk(docs)
    call = re.compile(r"return cagdjs\.([a-z_0-9]+)\(\{[a-z_, ]+\}, cb_obj, cb_data, cb_context\);")
    assert found and all(call.fullmatch(c) and call.fullmatch(c).group(1) in js.NAMES for c in found), found
    assert "function frame_index" not in page
    assert codes(fig.layout.references()) == own
    box = live.widget(fig)
    layout = [c for c in box.children if hasattr(c, "_model")][0]._model
    shown = codes(layout.references())
    assert shown and all(c in {js.code(n) for n in js.NAMES} for c in shown)


def test_static_html_leaves_bokehs_compression_level_as_it_found_it():
    """The static renderer compresses its arrays at level 9, then restores the level: one a user
    had set stays, an unset one is unset again."""
    from bokeh.settings import settings

    fig = REGISTRY["C2.E1-convexity"]()
    static.html(fig)
    assert not settings.compression_level.is_set
    settings.compression_level.set_value(5)
    try:
        static.html(fig)
        assert settings.compression_level() == 5
    finally:
        settings.compression_level.unset_value()


def test_the_library_runs_a_callback_as_bokeh_runs_its_code(tmp_path):
    """cagdjs.<name>(args, cb_obj, ...) runs the body of js/<name>.js with the args as variables
    (as Bokeh's CustomJS does); there is one function per callback."""
    from cagd.plot import js

    script = f"""
const window = globalThis;
{js.library()}
const points = {{data: {{x: [1, 2, 3], w: [1, 1, 1]}}}};
const slider = {{value: 2.5}};
cagdjs.column_slider({{points, slider, column: "w", index: 1}}, slider, {{}}, {{}});
const div = {{text: ""}};
cagdjs.readout({{div, source: {{data: {{text: ["a < b & c"]}}}}}}, null, {{}}, {{}});
console.log(JSON.stringify([points.data.w, points.data.x, div.text, Object.keys(cagdjs).sort()]));
"""
    w, x, text, names = _run_node(tmp_path, script)
    assert w == [1, 2.5, 1] and x == [1, 2, 3]
    assert text == "a &lt; b &amp; c"
    assert names == list(js.NAMES)


def test_drag_js_applies_complex_maps_and_draws_from_the_targets_of_earlier_maps(tmp_path):
    """js/drag.js: a complex matrix times the points read as complex numbers (real and imaginary
    part of M z + offset, as LinearMap.apply), then a real map reading the target just computed."""
    import json

    from cagd.plot.figure import _flat
    from cagd.plot.js import code

    rng = np.random.default_rng(12)
    data = {"x": list(rng.normal(size=2)), "y": list(rng.normal(size=2))}
    complex_matrix = rng.normal(size=(4, 2)) + 1j * rng.normal(size=(4, 2))
    offset = rng.normal(size=4) + 1j * rng.normal(size=4)
    basis = rng.normal(size=(3, 4))
    script = f"""
const points = {{data: {json.dumps(data)}, change: {{emit() {{}}}}}};
const pinned = {{}}, controls = [], grids = [];
const placed = {{data: {{x: [0, 0, 0, 0], y: [0, 0, 0, 0]}}}}, drawn = {{data: {{}}}};
const held = {{data: {{x: [7]}}, cagd_held: true}};
const maps = [[placed, "x", 0, ["x", "y"], null, null, "real", null],
              [placed, "y", 0, ["x", "y"], null, null, "imag", null],
              [drawn, "x", 1, "x", null, null, null, placed],
              [drawn, "y", 1, "y", null, null, null, placed],
              [held, "x", 1, "x", null, null, null, placed]];
const matrix_sets = [[{json.dumps(_flat(complex_matrix).tolist())}, {json.dumps(_flat(offset).tolist())}, [4, 2], 2, false],
                     [{json.dumps(basis.ravel().tolist())}, [0, 0, 0], [3, 4], 1, false]];
(function () {{  // the body of a CustomJS: a function
{code("drag")}
}})();
console.log(JSON.stringify([placed.data.x, placed.data.y, drawn.data.x, drawn.data.y, held.data.x].map(a => Array.from(a))));
"""
    px, py, dx, dy, held = _run_node(tmp_path, script)
    maps = {part: LinearMap("placed", c, complex_matrix, input=("x", "y"), complex_part=part)
            for c, part in (("x", "real"), ("y", "imag"))}
    np.testing.assert_allclose(px, maps["real"].apply(complex_matrix, offset, data), rtol=1e-13, atol=1e-13)
    np.testing.assert_allclose(py, maps["imag"].apply(complex_matrix, offset, data), rtol=1e-13, atol=1e-13)
    z = complex_matrix @ (np.array(data["x"]) + 1j * np.array(data["y"])) + offset
    np.testing.assert_allclose(dx, basis @ z.real, rtol=1e-13, atol=1e-13)  # from the new values
    np.testing.assert_allclose(dy, basis @ z.imag, rtol=1e-13, atol=1e-13)
    assert held == [7]  # a source the reader holds is left where the pointer puts it


def test_complex_maps_take_a_pair_of_columns_and_no_weights():
    with pytest.raises(ValueError, match="complex_part must be one of"):
        LinearMap("t", "x", np.eye(2), input=("x", "y"), complex_part="both")
    with pytest.raises(ValueError, match="input must be the pair"):
        LinearMap("t", "x", np.eye(2), input="x", complex_part="real")
    with pytest.raises(ValueError, match="takes no products and no weights"):
        LinearMap("t", "x", np.eye(2), input=("x", "y"), complex_part="real", weights="w")


def _stop_handle_figures():
    return [f for f in FIGURE_IDS if REGISTRY[f]().drag is not None and REGISTRY[f]().drag.stop_handles is not None]


def test_the_hermite_figure_has_draggable_tangent_handles():  # S0.6
    assert "S0.6-hermite" in _stop_handle_figures()


@pytest.mark.parametrize("fid", _stop_handle_figures())
def test_stop_handles_sit_on_the_stops_of_their_sliders(fid):
    """For moved points and every frame, compute puts stop handle i on the stop of its slider's
    value (the complex combination of the points), and the nearest stop to it is that one."""
    fig = REGISTRY[fid]()
    h = fig.drag.stop_handles
    sliders = {c.name: c for c in fig.frame_controls}
    rng = np.random.default_rng(5)
    points = fig.sources[fig.drag.points].data
    for values in fig.frame_values()[::3]:
        data = dict(points, **{c: np.asarray(points[c], float) + rng.uniform(-0.5, 0.5, len(points[c]))
                               for c in ("x", "y")})
        shown = fig.compute(**values, **fig.drag_values(data))[h.source]
        z = np.asarray(data["x"]) + 1j * np.asarray(data["y"])
        for i, name in enumerate(h.sliders):
            grid = sliders[name].grid
            stop = h.track(i, [values[name]])[0] @ z
            np.testing.assert_allclose([shown["x"][i], shown["y"][i]], [stop.real, stop.imag], atol=1e-12)
            assert grid[h.nearest(i, grid, data, (stop.real, stop.imag))] == values[name]


def test_stop_handles_js_moves_each_slider_to_the_nearest_stop(tmp_path):
    """js/stop_handles.js selects the stop nearest to each handle (as StopHandles.nearest) and
    moves its slider there; while the pointer moves, a handle off its stop is held. Nothing is
    chosen while the points are dragged (no handle held) or before drag.js has drawn them, nor
    when data arrive that the reader did not move (drag.js, the kernel); a held handle stays under
    the pointer when they do."""
    import json

    from cagd.plot.js import code

    fig = REGISTRY["S0.6-hermite"]()
    h = fig.drag.stop_handles
    grid = fig.frame_controls[0].grid
    rng = np.random.default_rng(9)
    points = {"x": [0.2, 1.4], "y": [-0.1, 0.5]}
    dropped = {"x": list(rng.uniform(-0.5, 1.5, 2)), "y": list(rng.uniform(-0.8, 0.8, 2))}
    tracks = [h.track(i, grid) for i in range(2)]
    z = np.array(points["x"]) + 1j * np.array(points["y"])
    chosen = [h.nearest(i, grid, points, (dropped["x"][i], dropped["y"][i])) for i in range(2)]
    others = [tracks[i][0 if k != 0 else len(grid) - 1] @ z for i, k in enumerate(chosen)]  # other stops
    elsewhere = {"x": [float(o.real) for o in others], "y": [float(o.imag) for o in others]}
    script = f"""
const points = {{data: {json.dumps(points)}, change: {{emit() {{ emitted += 1; }}}}}};
const drawn = JSON.stringify([points.data.x, points.data.y]);
let emitted = 0;
const handles = {{data: {json.dumps(dropped)}, selected: {{indices: [0]}}}};  // the drag tool holds handle 0
const sliders = [{{value: {grid[0]}}}, {{value: {grid[0]}}}];
const grids = [{json.dumps(grid)}, {json.dumps(grid)}];
const re = {json.dumps([t.real.ravel().tolist() for t in tracks])}, im = {json.dumps([t.imag.ravel().tolist() for t in tracks])};
function run(snap) {{
{code("stop_handles")}
}}
handles.selected.indices = [];
points.cagd_columns = drawn;
run(false);  // a drag of the points signals "change" on the handles: nothing is chosen
const ignored = [sliders[0].value, sliders[1].value, handles.cagd_held, emitted];
handles.selected.indices = [0];
points.cagd_columns = "[[0, 0], [0, 0]]";
run(true);  // released while drag.js is yet to draw the points' new positions: nothing either
const pending = [sliders[0].value, sliders[1].value, handles.cagd_held, emitted];
points.cagd_columns = drawn;
run(false);
const moving = [sliders[0].value, sliders[1].value, handles.cagd_held, emitted];
handles.data = {json.dumps(elsewhere)};  // data arrive while handle 0 is held: it stays under the pointer
run(true);
const patched = [handles.data.x[0], handles.data.y[0], sliders[0].value, sliders[1].value, emitted];
handles.data = {json.dumps(dropped)};
handles.selected.indices = [];  // released: the drag tool clears the selection
run(true);
const released = [sliders[0].value, sliders[1].value, handles.cagd_held, emitted];
// new data from elsewhere (drag.js, or the kernel answering an earlier stop): nothing is chosen
handles.data = {json.dumps(elsewhere)};
run(true);
const arrived = [sliders[0].value, sliders[1].value, handles.cagd_held, emitted];
handles.cagd_moved = true;  // the keyboard panel moved a handle and set the data
run(true);
console.log(JSON.stringify([ignored, pending, moving, patched, released, arrived, [sliders[0].value, sliders[1].value, emitted]]));
"""
    ignored, pending, moving, patched, released, arrived, keyed = _run_node(tmp_path, script)
    assert ignored[:2] == [grid[0], grid[0]] and ignored[3] == 0
    assert pending[:2] == [grid[0], grid[0]] and pending[3] == 0
    expected = [grid[h.nearest(i, grid, points, (dropped["x"][i], dropped["y"][i]))] for i in range(2)]
    assert moving[:2] == expected and moving[2] is True and moving[3] == 0
    assert patched == [dropped["x"][0], dropped["y"][0], *expected, 0]
    assert released[:2] == expected and released[2] is False and released[3] == 1  # redrawn onto the stops
    assert arrived == released  # data the reader did not move choose no stop
    assert keyed[:2] == [grid[h.nearest(i, grid, points, (elsewhere["x"][i], elsewhere["y"][i]))] for i in range(2)]
    assert keyed[:2] != expected and keyed[2] == released[3]  # on their stops: no redraw
