"""The figure toolkit: one definition per figure, two ways to render it.

A figure is

* ``compute(**values) -> {source: {column: array}}`` — a function that calls :mod:`cagd`
  and returns everything the plots draw, for one value of each control;
* named Bokeh ``ColumnDataSource``s filled from ``compute`` and the plots that draw them;
* its controls: :class:`Slider` (a uniform grid of numbers, plus special stops if needed),
  :class:`Choice` (a few labelled options), or one draggable set of points
  (:meth:`Figure.draggable`), possibly moved through :class:`Handles` that slide along tracks.

**Static** mode (the HTML book, no kernel): ``compute`` is run in Python for every
combination of control values and the results ("frames") are embedded in the page; a small
``CustomJS`` only *selects* the frame of the current values. For dragging, the figure's data
are linear in the dragged coordinates; ``cagd`` supplies the matrices and the browser
multiplies them by the dragged values. Handles (Farin points) snap to the nearest of their
cagd-computed stops and multiply the stops' factors into a column of the points. All the
JavaScript is generic and lives in this file, and the browser tests compare its results with
``compute``.

**Live** mode (JupyterLab): ipywidgets replace the Bokeh controls and their observers call
``compute`` in Python, so any value (not only the grid) can be chosen; the Bokeh layout is
shown through ``jupyter_bokeh.BokehModel``. Dragging uses the same matrices as the static page.

Model names carry the figure's ID so the tests can find every control and source on a page:
``"<figure id>/<source>"``, ``"<figure id>/control/<name>"``.
"""

from __future__ import annotations

import html
import itertools
import math
import os
from dataclasses import dataclass, field
from typing import Callable

import numpy as np
from bokeh.layouts import column, row
from bokeh.models import ColumnDataSource, CustomJS, CustomJSTickFormatter, Div, PointDrawTool, Select
from bokeh.models import Slider as BokehSlider

__all__ = ["Slider", "Choice", "LinearMap", "Handles", "Figure", "show", "setup", "mode", "REGISTRY", "register"]

#: figure id -> builder (a function with defaults for every argument); filled by @register.
REGISTRY: dict[str, Callable[[], "Figure"]] = {}


def register(builder):
    """Record a figure builder under the id of the figure it builds."""
    REGISTRY[builder().id] = builder
    return builder


@dataclass
class Slider:
    """A numeric control on the uniform grid ``start, start + step, ..., end``, plus ``extra`` stops.

    ``extra`` adds special values between the grid's stops (λ0 = 4(√2 − 1)/3 on a λ slider, say);
    such a slider moves over the index of its stops and shows the value through a formatter.
    """

    name: str  # the keyword of ``compute``
    label: str  # the symbol shown to the reader: "t", "ε", "n", "k" ...
    start: float
    end: float
    step: float
    value: float
    #: ``(column, index)``: the slider sets one entry of the dragged points' source (a weight
    #: w_i, say) instead of selecting frames; see :meth:`Figure.draggable`.
    bind: tuple | None = None
    extra: tuple = ()

    def __post_init__(self):
        if not self.step > 0 or not self.end > self.start:
            raise ValueError(f"slider {self.name!r} needs start < end and step > 0")
        count = round((self.end - self.start) / self.step)
        if not math.isclose(self.start + count * self.step, self.end, rel_tol=1e-9, abs_tol=1e-12):
            raise ValueError(f"slider {self.name!r}: (end - start) must be a multiple of step")
        self.extra = tuple(float(v) for v in self.extra)
        if not all(self.start < v < self.end for v in self.extra):
            raise ValueError(f"slider {self.name!r}: extra stops must lie strictly between start and end")
        if self.extra and self.bind is not None:
            raise ValueError(f"slider {self.name!r}: a slider bound to a column takes no extra stops")
        self.value = self.nearest(self.value)

    @property
    def integer(self) -> bool:
        return not self.extra and all(float(v).is_integer() for v in (self.start, self.step))

    @property
    def grid(self) -> list:
        count = round((self.end - self.start) / self.step)
        values = [round(self.start + k * self.step, 12) for k in range(count + 1)]
        if self.extra:
            return sorted(set(values) | set(self.extra))
        return [int(v) for v in values] if self.integer else values

    @property
    def widget_grid(self) -> list:
        """The values the page's slider takes: the grid, or the index of each stop with ``extra``."""
        return list(range(len(self.grid))) if self.extra else self.grid

    def from_widget(self, value):
        """The value meant by the page's slider position (the stop's value for an index slider)."""
        return self.grid[int(round(value))] if self.extra else value

    def nearest(self, value):
        """The grid value closest to ``value`` (what the static page shows for it)."""
        return min(self.grid, key=lambda g: abs(g - value))


@dataclass
class Choice:
    """A control with a few named options; ``compute`` receives the option's label."""

    name: str
    label: str
    options: list[str]
    value: str = None

    def __post_init__(self):
        if not self.options:
            raise ValueError(f"choice {self.name!r} needs at least one option")
        if self.value is None:
            self.value = self.options[0]
        if self.value not in self.options:
            raise ValueError(f"choice {self.name!r}: {self.value!r} is not among {self.options}")

    @property
    def grid(self) -> list:
        return list(self.options)

    def nearest(self, value):
        return value


@dataclass
class LinearMap:
    """How one plotted column follows the dragged points, computed by the browser.

    ``target[column] = matrix @ points[input]``, or with ``weights`` the rational form
    ``(matrix @ (w * points[input])) / (matrix @ w)``, ``w = points[weights]`` (a rational
    curve is linear in homogeneous coordinates: one division). ``matrix`` is an array from
    ``cagd``, or a function of the figure's (non-bound) control values returning one, when the
    map depends on a slider (the de Casteljau levels at t, say).
    """

    target: str
    column: str
    matrix: object
    input: str = "y"
    weights: str | None = None
    offset: object = None  # a constant vector added (polynomial maps only)


@dataclass
class Handles:
    """Points that slide along tracks computed by ``cagd`` and set one column of the dragged points.

    Handle i (a row of source ``source``) stops only at ``tracks[i][k]`` (``tracks`` has shape
    ``(n, K, 2)``). After a drag the browser *selects* the stop nearest to the handle and sets
    ``points[column]`` to the running product ``1, f_0, f_0 f_1, ..., f_0 ... f_(n-1)`` of the
    factors ``f_i = factors[i][k_i]`` of the chosen stops (a multiplication); then the maps of
    :meth:`Figure.draggable` follow as after any drag. With the Farin points of a rational curve
    as handles and the weight ratios ``w_(i+1) / w_i`` of each stop as factors, this is how
    dragging a Farin point sets the weights (S3.2). ``compute`` must put the handles where the
    resulting column says (the browser tests check that it does).
    """

    source: str
    tracks: object  # (n, K, 2): the stops of each handle
    factors: object  # (n, K): the factor each stop contributes to the running product
    column: str = "w"

    def __post_init__(self):
        self.tracks = np.asarray(self.tracks, dtype=float)
        self.factors = np.asarray(self.factors, dtype=float)
        if self.tracks.ndim != 3 or self.tracks.shape[2] != 2 or self.factors.shape != self.tracks.shape[:2]:
            raise ValueError(f"handles {self.source!r}: tracks must have shape (n, K, 2) and factors (n, K); "
                             f"got {self.tracks.shape} and {self.factors.shape}")


@dataclass
class _Drag:
    points: str  # the source of the dragged points
    parameters: dict  # compute keyword -> columns of the points source, e.g. {"a": ("y",)}
    pinned: dict  # columns that stay put, e.g. {"x": i/n}
    maps: list  # LinearMap
    handles: Handles | None = None  # when the reader drags these instead of the points


_FRAME_INDEX_JS = """
// The row-major index of the current control values in the grid of frames.
function frame_index(controls, grids) {
  let index = 0;
  for (let c = 0; c < controls.length; c++) {
    const w = controls[c], grid = grids[c];
    let k = 0;
    if (w.options !== undefined) {
      k = grid.indexOf(w.value);
    } else {
      let best = Infinity;
      for (let j = 0; j < grid.length; j++) {
        const d = Math.abs(grid[j] - w.value);
        if (d < best) { best = d; k = j; }
      }
    }
    index = index * grid.length + k;
  }
  return index;
}
"""

_FRAMES_JS = _FRAME_INDEX_JS + """
// Select the precomputed frame for the current control values (no arithmetic): a column of
// equal-length numbers is one array holding every frame (row k = frame k), others a list.
const get = (m, k) => (m instanceof Map ? m.get(k) : m[k]);
const k = frame_index(controls, grids);
const updates = new Map();
const put = (name, column, values) => {
  if (!updates.has(name)) updates.set(name, {});
  updates.get(name)[column] = values;
};
for (const [name, column, stacked, length] of packed)  // a view of row k (float32, see _pack_frames)
  put(name, column, new Float32Array(stacked.buffer, stacked.byteOffset + 4 * k * length, length));
for (const [name, column, values] of listed) put(name, column, values[k]);
for (const [name, data] of updates) {
  const source = get(sources, name);
  source.data = Object.assign({}, source.data, data);
}
"""

_DRAG_JS = _FRAME_INDEX_JS + """
// After a drag (or a control): keep pinned columns fixed, then for every map
// target[column] = M v, or (M (w v)) / (M w) with weights, M = the matrix of the current frame.
const data = points.data;
let moved = false;
for (const [col, fixed] of (pinned instanceof Map ? pinned : Object.entries(pinned))) {
  const current = data[col];
  for (let i = 0; i < fixed.length; i++) {
    if (current[i] !== fixed[i]) { current[i] = fixed[i]; moved = true; }
  }
}
const k = frame_index(controls, grids);
const updates = new Map();
for (const [target, column, set, input, weights] of maps) {
  const matrices = matrix_sets[set];
  const [matrix, rows, cols, offset] = matrices[matrices.length > 1 ? k : 0];
  const v = data[input], w = weights === null ? null : data[weights];
  const out = new Float64Array(rows);
  for (let r = 0; r < rows; r++) {
    let num = 0, den = 0;
    for (let c = 0; c < cols; c++) {
      const m = matrix[r * cols + c];
      if (w === null) { num += m * v[c]; } else { num += m * w[c] * v[c]; den += m * w[c]; }
    }
    out[r] = w === null ? num + offset[r] : num / den;
  }
  if (!updates.has(target)) updates.set(target, Object.assign({}, target.data));
  updates.get(target)[column] = out;
}
for (const [target, newdata] of updates) target.data = newdata;
if (moved) points.change.emit();
"""

_BIND_JS = """
// A slider that sets one entry of the dragged points (e.g. a weight); the drag callback follows.
const values = Array.from(points.data[column]);
values[index] = slider.value;
points.data = Object.assign({}, points.data, {[column]: values});
"""


_HANDLES_JS = """
// A handle moved: put every handle on the nearest stop of its track (a selection), then set the
// points' column to the running product of the factors of those stops (a multiplication).
const hx = handles.data.x, hy = handles.data.y;
const x = [], y = [], product = [1];
let snapped = false;
for (let i = 0; i < hx.length; i++) {
  const tx = tracks_x[i], ty = tracks_y[i];
  let best = Infinity, k = 0;
  for (let j = 0; j < tx.length; j++) {
    const d = (tx[j] - hx[i]) ** 2 + (ty[j] - hy[i]) ** 2;
    if (d < best) { best = d; k = j; }
  }
  x.push(tx[k]); y.push(ty[k]);
  snapped = snapped || tx[k] !== hx[i] || ty[k] !== hy[i];
  product.push(product[i] * factors[i][k]);
}
if (snapped) handles.data = Object.assign({}, handles.data, {x, y});
const old = points.data[column];
if (product.some((v, i) => v !== old[i])) points.data = Object.assign({}, points.data, {[column]: product});
"""


_STOP_LABEL_JS = """
// the value of the stop at this index, as _stop_label() writes it in Python
const v = values[Math.round(tick)];
return Number(v.toPrecision(4)).toString();
"""


def _stop_label(value: float) -> str:
    return f"{float(f'{value:.4g}'):g}"


def _widget_grid(control) -> list:
    return control.widget_grid if isinstance(control, Slider) else control.grid


_READOUT_JS = """
const text = String(source.data.text[0]);
div.text = text.replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;');
"""


def mode() -> str:
    """``'static'`` when building the HTML book (``CAGD_FIGURES=static``), else ``'live'``."""
    value = os.environ.get("CAGD_FIGURES", "live")
    if value not in ("static", "live"):
        raise ValueError(f"CAGD_FIGURES must be 'static' or 'live', got {value!r}")
    return value


class Figure:
    """An interactive figure: ``compute``, named sources, plots, controls, caption, alt text."""

    def __init__(self, id: str, compute: Callable[..., dict], controls=(), *, caption: str, alt: str):
        if not caption or not alt:
            raise ValueError(f"figure {id!r} needs a caption and an alt text")
        self.id = id
        self.compute = compute
        self.controls = list(controls)
        self.caption = caption
        self.alt = alt
        self.sources: dict[str, ColumnDataSource] = {}
        self.layout = None
        self.drag: _Drag | None = None
        self._initial = compute(**self.initial_values())

    # -- building -------------------------------------------------------------------------
    @property
    def frame_controls(self) -> list:
        """The controls that select frames (or matrices): all but the sliders bound to points."""
        return [c for c in self.controls if getattr(c, "bind", None) is None]

    def initial_values(self) -> dict:
        values = {c.name: c.value for c in self.frame_controls}
        if self.drag is not None:
            values.update(self.drag_values(self.sources[self.drag.points].data))
        return values

    def drag_values(self, points_data) -> dict:
        """The ``compute`` keywords that the dragged points' columns give (1-D, or stacked)."""
        out = {}
        for keyword, columns in self.drag.parameters.items():
            arrays = [np.asarray(points_data[c], dtype=float) for c in columns]
            out[keyword] = arrays[0] if len(arrays) == 1 else np.column_stack(arrays)
        return out

    def source(self, name: str) -> ColumnDataSource:
        """The named source, created from ``compute`` at the initial control values."""
        if name not in self.sources:
            if name not in self._initial:
                raise KeyError(f"compute() of figure {self.id!r} returns no source {name!r}")
            self.sources[name] = ColumnDataSource(dict(self._initial[name]), name=f"{self.id}/{name}")
        return self.sources[name]

    def draggable(self, plot, points: str, parameters, *, maps, pinned=("x",), renderer=None, handles=None):
        """Let the reader drag the glyphs of source ``points`` in ``plot``.

        ``parameters`` maps ``compute`` keywords to columns of ``points``: ``{"a": "y"}`` (a
        coefficient per point, moved vertically), ``{"points": ("x", "y")}`` (free control
        points, given to compute as an (n+1, 2) array), ``{"weights": "w"}`` (a column set by a
        :class:`Slider` with ``bind=("w", i)``). ``maps`` (:class:`LinearMap`) say how the other
        sources follow, computed by the browser from matrices that ``cagd`` supplies; compute
        with the dragged values must give the same numbers (the tests check it). Columns in
        ``pinned`` snap back after a drag. The figure's other controls may only choose the
        matrices of the maps (``LinearMap.matrix`` as a function of them). With ``handles``
        (:class:`Handles`) the reader drags those instead, and they set a column of the points.
        """
        src = self.source(points)
        plot.name = f"{self.id}/drag-plot"  # lets the browser tests find where to drag
        params = {k: (v,) if isinstance(v, str) else tuple(v) for k, v in parameters.items()}
        self.drag = _Drag(points, params, {c: np.asarray(src.data[c], dtype=float) for c in pinned},
                          list(maps), handles)
        for m in self.drag.maps:
            self.source(m.target)  # create it, or fail early with a clear message
        dragged = src
        if handles is not None:
            dragged = self.source(handles.source)
            if handles.column not in src.data or len(dragged.data["x"]) + 1 != len(src.data[handles.column]):
                raise ValueError(f"figure {self.id!r}: {len(dragged.data['x'])} handles set the column "
                                 f"{handles.column!r} of {points!r}, which needs one more entry")
        tool = PointDrawTool(renderers=[renderer] if renderer else [r for r in plot.renderers
                                                                     if r.data_source is dragged],
                             add=False, drag=True)
        plot.add_tools(tool)
        plot.toolbar.active_tap = tool
        plot.toolbar.active_drag = tool

    def map_matrices(self, m: LinearMap) -> list[np.ndarray]:
        """The matrices of one map, one per frame of the (non-bound) controls, row-major."""
        if not callable(m.matrix):
            return [np.asarray(m.matrix, dtype=float)]
        names = [c.name for c in self.frame_controls]
        return [np.asarray(m.matrix(**dict(zip(names, combo))), dtype=float)
                for combo in itertools.product(*[c.grid for c in self.frame_controls])]

    @staticmethod
    def map_offset(m: LinearMap, matrix: np.ndarray) -> np.ndarray:
        if m.offset is None:
            return np.zeros(matrix.shape[0])
        if m.weights is not None:
            raise ValueError("a rational LinearMap takes no offset")
        return np.broadcast_to(np.asarray(m.offset, dtype=float), (matrix.shape[0],)).copy()

    def _drag_callback(self, widgets) -> CustomJS:
        # the x and y maps of a curve share their matrices: send each set once (page weight)
        matrix_sets, index_of, maps = [], {}, []
        for m in self.drag.maps:
            key = (id(m.matrix), None if m.offset is None else id(m.offset))
            if key not in index_of:
                index_of[key] = len(matrix_sets)
                matrix_sets.append([[a.ravel(), a.shape[0], a.shape[1], self.map_offset(m, a)]
                                    for a in self.map_matrices(m)])
            maps.append([self.sources[m.target], m.column, index_of[key], m.input, m.weights])
        return CustomJS(args=dict(points=self.sources[self.drag.points], pinned=self.drag.pinned,
                                  maps=maps, matrix_sets=matrix_sets, controls=widgets,
                                  grids=[_widget_grid(c) for c in self.frame_controls]),
                        code=_DRAG_JS)

    def _handles_callback(self) -> CustomJS:
        h = self.drag.handles
        return CustomJS(args=dict(handles=self.sources[h.source], points=self.sources[self.drag.points],
                                  column=h.column, tracks_x=list(h.tracks[:, :, 0]),
                                  tracks_y=list(h.tracks[:, :, 1]), factors=list(h.factors)),
                        code=_HANDLES_JS)

    def with_readout(self, source: str, layout):
        """``layout`` under a line of text that shows ``source``'s ``text`` column.

        The text is a DOM element (readable by screen readers, never clipped by a plot), kept
        in step with the source by a BokehJS link, so frames, live updates and drags all move it.
        """
        src = self.source(source)
        div = Div(text=html.escape(src.data["text"][0], quote=False), name=f"{self.id}/readout/{source}",
                  styles={"font-size": "0.95em", "font-variant-numeric": "tabular-nums"},
                  tags=[src])  # keeps the source in the document even where no glyph draws it
        src.js_on_change("data", CustomJS(args=dict(div=div, source=src), code=_READOUT_JS))
        return column(div, layout, sizing_mode="stretch_width")

    # -- rendering ------------------------------------------------------------------------
    def frames(self) -> list[dict]:
        """``compute`` at every combination of control values, in row-major order."""
        controls = self.frame_controls
        return [self.compute(**dict(zip([c.name for c in controls], combo)))
                for combo in itertools.product(*[c.grid for c in controls])]

    def _bokeh_controls(self):
        widgets, bound = [], []
        for c in self.controls:
            name = f"{self.id}/control/{c.name}"
            if isinstance(c, Slider) and c.extra:  # moves over the stops' indices, shows their values
                widgets.append(BokehSlider(title=c.label, start=0, end=len(c.grid) - 1, step=1,
                                           value=c.grid.index(c.value), name=name, sizing_mode="stretch_width",
                                           max_width=420, format=CustomJSTickFormatter(
                                               args=dict(values=c.grid), code=_STOP_LABEL_JS)))
            elif isinstance(c, Slider):
                widgets.append(BokehSlider(title=c.label, start=c.start, end=c.end, step=c.step,
                                           value=c.value, name=name, sizing_mode="stretch_width",
                                           max_width=420))
            else:
                widgets.append(Select(title=c.label, options=c.options, value=c.value, name=name,
                                      max_width=420))
            if getattr(c, "bind", None) is not None:
                bound.append((c, widgets.pop()))
        if bound and self.drag is None:
            raise ValueError(f"figure {self.id!r}: a slider bound to a column needs draggable() points")
        if self.drag is not None:
            callback = self._drag_callback(widgets)
            self.sources[self.drag.points].js_on_change("data", callback)
            if self.drag.handles is not None:
                self.sources[self.drag.handles.source].js_on_change("data", self._handles_callback())
            for c, w in bound:
                column, index = c.bind
                w.js_on_change("value", CustomJS(args=dict(points=self.sources[self.drag.points], slider=w,
                                                           column=column, index=index), code=_BIND_JS))
        elif widgets:
            packed, listed = _pack_frames(_changing_columns(self.frames(), list(self.sources)))
            callback = CustomJS(args=dict(controls=widgets, grids=[_widget_grid(c) for c in self.controls],
                                          packed=packed, listed=listed, sources=dict(self.sources)),
                                code=_FRAMES_JS)
        for w in widgets:
            w.js_on_change("value", callback)
        return widgets + [w for _, w in bound]

    def static_html(self) -> str:
        """The figure as HTML for the book: BokehJS is loaded once per page by the book."""
        from bokeh.embed import components

        widgets = self._bokeh_controls()
        controls = row(*widgets, sizing_mode="stretch_width",
                       stylesheets=[":host { flex-wrap: wrap; column-gap: 24px; }"])
        body = column(*([controls] if widgets else []), self.layout, sizing_mode="stretch_width")
        script, div = components(body)
        return _wrap(self, div + script)

    def live(self):
        """The figure for JupyterLab: ipywidgets controls calling ``compute`` in Python."""
        import ipywidgets as widgets
        from jupyter_bokeh import BokehModel

        # dragging stays with BokehJS and the cagd matrices of draggable(); after a control moves,
        # Python recomputes every source with compute (bound sliders first set their point)
        if self.drag is not None and self.drag.handles is not None:  # selections and products only
            self.sources[self.drag.handles.source].js_on_change("data", self._handles_callback())
        if self.drag is not None and not self.frame_controls:
            self.sources[self.drag.points].js_on_change("data", self._drag_callback([]))
        elif self.drag is not None:  # the matrices depend on a control only Python knows here
            self.sources[self.drag.points].on_change("data", lambda attr, old, new: redraw())
        controls = []
        for c in self.controls:
            if isinstance(c, Slider) and c.extra:
                w = widgets.SelectionSlider(options=[(_stop_label(v), v) for v in c.grid], value=c.value,
                                            description=c.label, continuous_update=True,
                                            layout=widgets.Layout(width="min(100%, 420px)"))
            elif isinstance(c, Slider):
                cls = widgets.IntSlider if c.integer else widgets.FloatSlider
                w = cls(value=c.value, min=c.start, max=c.end, step=c.step, description=c.label,
                        continuous_update=True, layout=widgets.Layout(width="min(100%, 420px)"))
            else:
                w = widgets.Dropdown(options=c.options, value=c.value, description=c.label)
            controls.append(w)

        errors = widgets.Output()  # an exception in compute is shown under the figure

        def redraw(_change=None):
            with errors:
                errors.clear_output()
                for c, w in zip(self.controls, controls):
                    if getattr(c, "bind", None) is not None:
                        column, index = c.bind
                        points = self.sources[self.drag.points]
                        if points.data[column][index] != w.value:
                            values = list(points.data[column])
                            values[index] = w.value
                            points.data = dict(points.data, **{column: values})
                if self.drag is not None:  # snap pinned columns back, as the static page does
                    points = self.sources[self.drag.points]
                    for column, fixed in self.drag.pinned.items():
                        if not np.array_equal(np.asarray(points.data[column], float), fixed):
                            points.data = dict(points.data, **{column: fixed})
                values = self.initial_values()  # includes the dragged coordinates, if any
                values.update({c.name: w.value for c, w in zip(self.controls, controls)
                               if getattr(c, "bind", None) is None})
                data = self.compute(**values)
                for name, src in self.sources.items():
                    if not _same_data(src.data, data[name]):  # send only what changed
                        src.data = dict(data[name])

        for w in controls:
            w.observe(redraw, names="value")
        caption = widgets.HTML(f"<p><b>{html.escape(self.id)}</b> {html.escape(self.caption)}</p>")
        box = widgets.VBox(controls + [BokehModel(self.layout), errors, caption])
        box.cagd_controls = dict(zip([c.name for c in self.controls], controls))
        box.cagd_figure = self
        return box


def _same(a, b) -> bool:
    if isinstance(a, list) or isinstance(b, list):
        return len(a) == len(b) and all(_same(x, y) for x, y in zip(a, b))
    a, b = np.asarray(a), np.asarray(b)
    return a.shape == b.shape and bool(np.all(a == b))


def _same_data(old, new) -> bool:
    return set(old) == set(new) and all(_same(old[c], new[c]) for c in new)


def _changing_columns(frames: list[dict], names: list[str]) -> list[dict]:
    """Frames reduced to the columns that change from frame to frame (the rest stays in the
    sources), in float32: the page only draws them, so this keeps pages light."""
    keep = {(s, c) for s in names for c in frames[0][s]
            if not all(_same(f[s][c], frames[0][s][c]) for f in frames[1:])}
    return [{s: {c: _compact(v) for c, v in f[s].items() if (s, c) in keep} for s in names} for f in frames]


def _pack_frames(frames: list[dict]) -> tuple[list, list]:
    """The frames by column: ``[source, column, stacked, length]`` when every frame holds
    ``length`` numbers (one float32 array, frame k at ``[k * length, (k + 1) * length)``: one
    array instead of one per frame keeps pages light), else ``[source, column, per-frame list]``."""
    packed, listed = [], []
    for name, columns in frames[0].items():
        for column in columns:
            values = [f[name][column] for f in frames]
            if all(isinstance(v, np.ndarray) and v.ndim == 1 and v.dtype.kind == "f" for v in values) \
                    and len({len(v) for v in values}) == 1:
                packed.append([name, column, np.concatenate(values).astype(np.float32), len(values[0])])
            else:
                listed.append([name, column, values])
    return packed, listed


def _compact(values):
    """Frames are drawn, not computed with: float32 halves the page weight."""
    if isinstance(values, np.ndarray) and values.dtype.kind == "f":
        return values.astype(np.float32)
    if isinstance(values, list) and values and isinstance(values[0], np.ndarray):
        return [_compact(v) for v in values]
    return values


def _wrap(fig: Figure, inner: str) -> str:
    alt_id = "alt-" + fig.id.replace(".", "-").replace("/", "-")
    return (
        f'<figure class="cagd-figure" id="fig-{html.escape(fig.id)}" aria-describedby="{alt_id}">'
        f"{inner}"
        f'<p class="cagd-alt" id="{alt_id}">{html.escape(fig.alt)}</p>'
        f'<figcaption><span class="cagd-figure-id">{html.escape(fig.id)}</span> '
        f"{html.escape(fig.caption)}</figcaption></figure>"
    )


_setup_done = False


def setup():
    """Prepare the page: in live mode load BokehJS from the local bokeh package (offline).

    Call it in the first cell: it loads BokehJS every time it runs, so the figures also come
    back after the browser tab is reloaded while the kernel keeps running.
    """
    global _setup_done
    if mode() == "live":
        from bokeh.io import output_notebook
        from bokeh.resources import INLINE

        output_notebook(INLINE, hide_banner=True)
    _setup_done = True


def show(fig: Figure):
    """Display ``fig`` in the current mode (see :func:`mode`)."""
    from IPython.display import HTML, display

    if not _setup_done:  # a page that forgot setup(): load BokehJS once
        setup()
    if mode() == "static":
        display(HTML(fig.static_html()))
    else:
        display(fig.live())
