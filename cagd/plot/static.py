"""The static renderer: a figure as HTML for the book, interactive without a kernel.

``compute`` is run in Python for every combination of control values and the results
("frames") are embedded in the page; js/frames.js only *selects* the frame of the current
values. For dragging, the figure's data are linear in the dragged coordinates: ``cagd``
supplies the matrices and js/drag.js multiplies them by the dragged values. Handles (Farin
points) snap to the nearest of their cagd-computed stops and multiply the stops' factors into
a column of the points (js/handles.js). The browser tests compare what the page shows with
``compute``.
"""

from __future__ import annotations

import html as _html

import numpy as np
from bokeh.embed import components
from bokeh.layouts import column, row
from bokeh.models import CustomJS
from bokeh.settings import settings

from . import callbacks
from .figure import Figure, same_values
from .fresh import FreshModels
from .js import code, shared_call

__all__ = ["html", "changing_columns", "pack_frames", "pack_column", "unpack_column", "pack_ragged", "unpack_ragged"]


def html(fig: Figure) -> str:
    """The figure as an HTML fragment; BokehJS is loaded once per page by the book."""
    models = FreshModels(fig)
    widgets = {c.name: c.bokeh_widget(f"{fig.id}/control/{c.name}") for c in fig.controls}
    frame_widgets = [widgets[c.name] for c in fig.frame_controls]
    grids = [c.widget_grid for c in fig.frame_controls]
    if fig.drag is not None:
        callback = callbacks.drag(fig, models, frame_widgets, grids, fig.matrix_sets())
        for c in fig.column_sliders:
            callbacks.column_slider(fig, models, c, widgets[c.name])
        if fig.table is not None:
            callbacks.readout_table(fig, models, widgets)
        if fig.drag.stop_handles is not None:
            names = fig.drag.stop_handles.sliders
            callbacks.stop_handles(fig, models, [widgets[n] for n in names],
                                   [next(c for c in fig.frame_controls if c.name == n).widget_grid for n in names])
        # sources no map draws (a readout, graphs that depend on the controls only) are frames
        drawn = {m.target for m in fig.drag.maps} | {fig.drag.points}
        chosen = [name for name in fig.sources if name not in drawn]
        if frame_widgets and chosen:
            frames = _frames_callback(fig, models, frame_widgets, grids, chosen)
            for w in frame_widgets:
                w.js_on_change("value", frames)
    elif fig.column_sliders:
        raise ValueError(f"figure {fig.id!r}: a ColumnSlider needs draggable() points")
    elif frame_widgets:
        drawn = {m.target for m in fig.frame_maps}  # drawn by the browser from other sources
        callback = _frames_callback(fig, models, frame_widgets, grids, [n for n in fig.sources if n not in drawn])
        callbacks.frame_maps(fig, models, frame_widgets, grids)
    for w in frame_widgets:
        w.js_on_change("value", callback)
    parts = [models.layout]
    if widgets:
        parts.insert(0, row(*widgets.values(), sizing_mode="stretch_width",
                            stylesheets=[":host { flex-wrap: wrap; column-gap: 24px; }"]))
    layout = column(*parts, sizing_mode="stretch_width")
    _call_the_library(layout)
    # BokehJS's arrays go into the page gzip-compressed (at level 2 by default; level 9 makes
    # the figures of a chapter 2-4 % lighter, at no cost in the browser)
    before = settings.compression_level() if settings.compression_level.is_set else None
    settings.compression_level.set_value(9)
    try:
        script, div = components(layout)
    finally:
        if before is None:
            settings.compression_level.unset_value()
        else:  # a level the user had set stays
            settings.compression_level.set_value(before)
    return figure_element(fig, div + script)


def _call_the_library(layout) -> None:
    """Each callback of the figure calls the page's copy of its code (js.LIBRARY, loaded once by
    the book) instead of carrying it: 110 kB less on a chapter of 22 figures."""
    for model in layout.references():
        if isinstance(model, CustomJS):
            call = shared_call(model.code, model.args.keys())
            if call is not None:
                model.code = call


def _frames_callback(fig: Figure, models: FreshModels, widgets: list, grids: list, names: list) -> CustomJS:
    """The callback that selects the frame of the controls' values for the sources ``names``
    (js/frames.js), with every frame of their changing columns packed (:func:`pack_frames`)."""
    packed, listed, ragged = pack_frames(changing_columns(fig.frames(), names))
    return CustomJS(args=dict(controls=widgets, grids=grids, packed=packed, listed=listed, ragged=ragged,
                              sources={name: models.sources[name] for name in names}),
                    code=code("frames"))


def figure_element(fig: Figure, inner: str) -> str:
    """``inner`` in a ``<figure>`` with the alt text (for screen readers) and the caption."""
    alt_id = "alt-" + fig.id.replace(".", "-").replace("/", "-")
    return (
        f'<figure class="cagd-figure" id="fig-{_html.escape(fig.id)}" aria-describedby="{alt_id}">'
        f"{inner}"
        f'<p class="cagd-alt" id="{alt_id}">{_html.escape(fig.alt)}</p>'
        f'<figcaption><span class="cagd-figure-id">{_html.escape(fig.id)}</span> '
        f"{_html.escape(fig.caption)}</figcaption></figure>"
    )


def changing_columns(frames: list[dict], names: list[str]) -> list[dict]:
    """Frames reduced to the columns that change from frame to frame (the rest stays in the
    sources); :func:`pack_frames` then makes them light."""
    keep = {(s, c) for s in names for c in frames[0][s]
            if not all(same_values(f[s][c], frames[0][s][c]) for f in frames[1:])}
    return [{s: {c: v for c, v in f[s].items() if (s, c) in keep} for s in names} for f in frames]


#: A frame column is sent as 16-bit codes: every value rounded to the nearest of the levels
#: lo + m * step, m = 0 ... LEVELS, between the column's least and greatest value over all
#: frames (one code more for NaN, a gap in a line). The error is at most step / 2, 1/131 068 of
#: the column's range, far below a pixel: the page only draws frames. Each frame is sent as its
#: difference from the frame before: neighbouring frames are close, their differences small,
#: and gzip packs small numbers well (half the bytes of float32, a third after gzip).
LEVELS = 65534
NAN_CODE = -32768


def _levels(values: np.ndarray):
    """``(levels, lo, step)``: each value's level m - LEVELS // 2 (NaN: NAN_CODE), or None when
    a value is infinite."""
    values = np.asarray(values, dtype=float)
    if np.isinf(values).any():
        return None
    finite = values[np.isfinite(values)]
    lo = float(finite.min()) if finite.size else 0.0
    hi = float(finite.max()) if finite.size else 0.0
    step = (hi - lo) / LEVELS if hi > lo else 1.0
    levels = np.where(np.isnan(values), NAN_CODE,
                      np.clip(np.round((np.nan_to_num(values, nan=lo) - lo) / step), 0, LEVELS) - LEVELS // 2)
    return levels.astype(np.int64), lo, step


def _values(levels, lo: float, step: float) -> np.ndarray:
    return np.where(levels == NAN_CODE, np.nan, lo + (levels + LEVELS // 2) * step)


def pack_column(values: np.ndarray):
    """``(codes, lo, step)`` for the frames ``values`` of one column, shape (frames, length), or
    None when a value is infinite (the column is then sent as it is)."""
    found = _levels(values)
    if found is None:
        return None
    levels, lo, step = found
    differences = np.diff(levels, axis=0, prepend=np.zeros((1, levels.shape[1]), dtype=np.int64))
    codes = ((differences + 32768) % 65536 - 32768).astype(np.int16)  # added up modulo 2**16
    return codes.ravel(), lo, step


def unpack_column(codes, length: int, lo: float, step: float) -> np.ndarray:
    """The frames of a packed column, shape (frames, length), as js/frames.js computes them."""
    levels = (np.cumsum(np.asarray(codes, dtype=np.int64).reshape(-1, length), axis=0) + 32768) % 65536 - 32768
    return _values(levels, lo, step)


def pack_ragged(values: list):
    """``(codes, lo, step, lengths, counts)`` for a column whose frames have different lengths:
    each frame an array (``counts[k] = -1``) or a list of ``counts[k]`` arrays (the lines of a
    multi_line, say), their ``lengths`` in order; the codes are the levels of all the values in
    order (no differences: frames of different lengths do not line up). None when a value is
    infinite or a frame is neither."""
    pieces, counts = [], []
    for v in values:
        if isinstance(v, np.ndarray) and v.ndim == 1 and v.dtype.kind == "f":
            pieces.append(v)
            counts.append(-1)
        elif isinstance(v, list) and all(isinstance(a, np.ndarray) and a.ndim == 1 and a.dtype.kind == "f"
                                         for a in v):
            pieces += v
            counts.append(len(v))
        else:
            return None
    flat = np.concatenate(pieces) if pieces else np.zeros(0)
    found = _levels(flat)
    if found is None or not flat.size:
        return None
    levels, lo, step = found
    return (levels.astype(np.int16), lo, step, np.array([len(a) for a in pieces], dtype=np.int32),
            np.array(counts, dtype=np.int32))


def unpack_ragged(codes, lo: float, step: float, lengths, counts) -> list:
    """The frames of a ragged column, as js/frames.js computes them."""
    values = _values(np.asarray(codes, dtype=np.int64), lo, step)
    ends = np.cumsum(lengths)
    arrays = [values[e - n:e] for e, n in zip(ends, lengths)]
    out, i = [], 0
    for c in counts:
        out.append(arrays[i] if c < 0 else arrays[i:i + c])
        i += 1 if c < 0 else c
    return out


def pack_frames(frames: list[dict]) -> tuple[list, list, list]:
    """The frames by column, as three lists: ``packed`` ``[source, column, codes, length, lo,
    step]`` when every frame holds ``length`` finite or NaN numbers (:func:`pack_column`; frame k
    at ``[k * length, (k + 1) * length)`` of the codes: one array for all frames keeps pages
    light); ``ragged`` ``[source, column, codes, lo, step, lengths, counts]`` when the frames are
    arrays (or lists of arrays) of different lengths (:func:`pack_ragged`); else ``listed``
    ``[source, column, per-frame list]`` (text, say)."""
    packed, listed, ragged = [], [], []
    for name, columns in frames[0].items():
        for col in columns:
            values = [f[name][col] for f in frames]
            if all(isinstance(v, np.ndarray) and v.ndim == 1 and v.dtype.kind == "f" for v in values) \
                    and len({len(v) for v in values}) == 1 and len(values[0]):
                column = pack_column(np.stack(values))
                if column is not None:
                    codes, lo, step = column
                    packed.append([name, col, codes, len(values[0]), lo, step])
                    continue
            column = pack_ragged(values)
            if column is not None:
                ragged.append([name, col, *column])
                continue
            listed.append([name, col, [_compact(v) for v in values]])
    return packed, listed, ragged


def _compact(values):
    """Frames are drawn, not computed with: float32 halves the page weight."""
    if isinstance(values, np.ndarray) and values.dtype.kind == "f":
        return values.astype(np.float32)
    if isinstance(values, list) and values and isinstance(values[0], np.ndarray):
        return [_compact(v) for v in values]
    return values
