"""The browser side of dragging, wired onto a fresh copy of a figure's models.

Both renderers use these: a drag is handled by the same JavaScript (:mod:`cagd.plot.js`) and
the same ``cagd`` matrices in the static page and in JupyterLab. The static page sends the
matrices of every frame of the controls; live mode sends those of the current control values
and replaces them when a control moves (:mod:`cagd.plot.live`).
"""

from __future__ import annotations

from bokeh.models import CustomJS

from .figure import Figure
from .fresh import FreshModels
from .js import code

__all__ = ["drag", "frame_maps", "handles", "stop_handles", "column_slider", "readout_table"]


def drag(fig: Figure, models: FreshModels, controls: list, grids: list, matrix_sets: list) -> CustomJS:
    """Wire the drag: the callback that recomputes every map's target from the points
    (js/drag.js), and the handles' snapping if the figure has handles. Returns the callback,
    which the frame controls' widgets call too (their values pick the matrices).

    ``controls`` are the page's frame-control widgets and ``grids`` their values, which pick
    the frame of ``matrix_sets`` (:meth:`Figure.matrix_sets`); with one frame, pass none.
    """
    sets, which = matrix_sets
    callback = CustomJS(args=dict(points=models.sources[fig.drag.points], pinned=fig.drag.pinned,
                                  maps=_map_rows(fig.drag.maps, which, models), matrix_sets=sets,
                                  controls=controls, grids=grids),
                        code=code("drag"))
    # "change", not "data": Bokeh's PointDrawTool edits the data in place while the pointer
    # moves and signals only "change" until it is released; the curve must follow the pointer
    models.sources[fig.drag.points].js_on_change("change", callback)
    if fig.drag.handles is not None:
        handles(fig, models)
    return callback


def _map_rows(maps: list, which: list[int], models: FreshModels, points: str | None = None) -> list:
    """The maps as js/drag.js reads them; a map reading ``points`` (the source the callback is
    given) reads it as the points."""
    return [[models.sources[m.target], m.column, k, m.input if isinstance(m.input, str) else list(m.input),
             m.weights, m.products, m.complex_part,
             models.sources[m.from_source] if m.from_source not in (None, points) else None]
            for m, k in zip(maps, which)]


def frame_maps(fig: Figure, models: FreshModels, controls: list, grids: list) -> None:
    """Sources drawn from sources of the frames (:meth:`Figure.draw_from_frames`): when the
    frames callback sets a source, js/drag.js draws from it, with the matrices of the frame of
    ``controls`` (one callback per source read)."""
    reading: dict[str, list] = {}
    for m in fig.frame_maps:
        reading.setdefault(m.from_source, []).append(m)
    for name, maps in reading.items():
        sets, which = fig.matrix_sets(maps=maps)
        callback = CustomJS(args=dict(points=models.sources[name], pinned={}, maps=_map_rows(maps, which, models, name),
                                      matrix_sets=sets, controls=controls, grids=grids),
                            code=code("drag"))
        models.sources[name].js_on_change("change", callback)
        for w in controls:  # a matrix may change with the frame while the source does not
            w.js_on_change("value", callback)


def handles(fig: Figure, models: FreshModels) -> None:
    """Handles set a column of the points from their nearest stops while they move, and snap
    to those stops when released (js/handles.js)."""
    h = fig.drag.handles
    source = models.sources[h.source]
    args = dict(handles=source, points=models.sources[fig.drag.points], column=h.column,
                tracks_x=list(h.tracks[:, :, 0]), tracks_y=list(h.tracks[:, :, 1]), factors=list(h.factors))
    # the drag tool edits the handles in place while the pointer moves ("change") and sets
    # their data when it is released ("data")
    source.js_on_change("change", CustomJS(args=dict(args, snap=False), code=code("handles")))
    source.js_on_change("data", CustomJS(args=dict(args, snap=True), code=code("handles")))


def stop_handles(fig: Figure, models: FreshModels, sliders: list, grids: list) -> None:
    """Stop handles move the Bokeh ``sliders`` (one per handle) to the value of ``grids`` whose
    stop is nearest to them (js/stop_handles.js): while they move ("change"), and when released
    ("data"), when they go onto their stops. The static page passes its sliders and their
    grids; live mode hidden sliders on the notebook's finer steps, which the kernel follows."""
    h = fig.drag.stop_handles
    tracks = [h.track(i, grid) for i, grid in enumerate(grids)]
    args = dict(handles=models.sources[h.source], points=models.sources[fig.drag.points], sliders=sliders,
                grids=[list(g) for g in grids], re=[t.real.ravel() for t in tracks],
                im=[t.imag.ravel() for t in tracks])
    source = models.sources[h.source]
    source.js_on_change("change", CustomJS(args=dict(args, snap=False), code=code("stop_handles")))
    source.js_on_change("data", CustomJS(args=dict(args, snap=True), code=code("stop_handles")))


def column_slider(fig: Figure, models: FreshModels, control, widget) -> None:
    """A page slider that sets one entry of the points' column (js/column_slider.js)."""
    widget.js_on_change("value", CustomJS(
        args=dict(points=models.sources[fig.drag.points], slider=widget, column=control.column,
                  index=control.index),
        code=code("column_slider")))


def readout_table(fig: Figure, models: FreshModels, widgets: dict) -> None:
    """The column sliders of the figure's readout table select its text (js/readout_table.js):
    ``widgets`` are the page's sliders by control name."""
    t = fig.table
    codes, texts = fig.table_entries()
    controls = [widgets[c.name] for c in t.sliders]
    callback = CustomJS(args=dict(controls=controls, grids=[c.widget_grid for c in t.sliders], codes=codes,
                                  texts=texts, source=models.sources[t.source]),
                        code=code("readout_table"))
    for w in controls:
        w.js_on_change("value", callback)
