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

from . import callbacks
from .figure import Figure, same_values
from .fresh import FreshModels
from .js import code

__all__ = ["html", "changing_columns", "pack_frames"]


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
            packed, listed = pack_frames(changing_columns(fig.frames(), chosen))
            if packed or listed:
                frames = CustomJS(args=dict(controls=frame_widgets, grids=grids, packed=packed, listed=listed,
                                            sources={name: models.sources[name] for name in chosen}),
                                  code=code("frames"))
                for w in frame_widgets:
                    w.js_on_change("value", frames)
    elif fig.column_sliders:
        raise ValueError(f"figure {fig.id!r}: a ColumnSlider needs draggable() points")
    elif frame_widgets:
        packed, listed = pack_frames(changing_columns(fig.frames(), list(fig.sources)))
        callback = CustomJS(args=dict(controls=frame_widgets, grids=grids, packed=packed, listed=listed,
                                      sources=dict(models.sources)),
                            code=code("frames"))
    for w in frame_widgets:
        w.js_on_change("value", callback)
    parts = [models.layout]
    if widgets:
        parts.insert(0, row(*widgets.values(), sizing_mode="stretch_width",
                            stylesheets=[":host { flex-wrap: wrap; column-gap: 24px; }"]))
    script, div = components(column(*parts, sizing_mode="stretch_width"))
    return figure_element(fig, div + script)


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
    sources), in float32: the page only draws them, so this keeps pages light."""
    keep = {(s, c) for s in names for c in frames[0][s]
            if not all(same_values(f[s][c], frames[0][s][c]) for f in frames[1:])}
    return [{s: {c: _compact(v) for c, v in f[s].items() if (s, c) in keep} for s in names} for f in frames]


def pack_frames(frames: list[dict]) -> tuple[list, list]:
    """The frames by column: ``[source, column, stacked, length]`` when every frame holds
    ``length`` numbers (one float32 array, frame k at ``[k * length, (k + 1) * length)``: one
    array instead of one per frame keeps pages light), else ``[source, column, per-frame list]``."""
    packed, listed = [], []
    for name, columns in frames[0].items():
        for col in columns:
            values = [f[name][col] for f in frames]
            if all(isinstance(v, np.ndarray) and v.ndim == 1 and v.dtype.kind == "f" for v in values) \
                    and len({len(v) for v in values}) == 1:
                packed.append([name, col, np.concatenate(values).astype(np.float32), len(values[0])])
            else:
                listed.append([name, col, values])
    return packed, listed


def _compact(values):
    """Frames are drawn, not computed with: float32 halves the page weight."""
    if isinstance(values, np.ndarray) and values.dtype.kind == "f":
        return values.astype(np.float32)
    if isinstance(values, list) and values and isinstance(values[0], np.ndarray):
        return [_compact(v) for v in values]
    return values
