"""The description of a figure: what it computes, what it draws, and what the reader can move.

A figure is

* ``compute(**values) -> {source: {column: array}}`` — a function that calls :mod:`cagd`
  and returns everything the plots draw, for one value of each control;
* named Bokeh ``ColumnDataSource``s filled from ``compute`` and the plots that draw them
  (``Figure.layout``);
* its controls: :class:`Slider` (a uniform grid of numbers, plus special stops if needed),
  :class:`Choice` (a few labelled options), :class:`ColumnSlider` (sets one entry of the
  dragged points, a weight say), and one draggable set of points (:meth:`Figure.draggable`),
  possibly moved through :class:`Handles` that slide along tracks.

This module only *describes*; it imports neither renderer. :mod:`cagd.plot.static` renders a
figure for the HTML book (frames, matrices, the JavaScript of :mod:`cagd.plot.js`) and
:mod:`cagd.plot.live` for JupyterLab (ipywidgets calling ``compute``). Rendering never changes
a figure: each rendering works on a fresh copy of its Bokeh models
(:mod:`cagd.plot.fresh`), so a figure renders any number of times, in either mode.

Captions and alt texts are written in the builder, beside the code that draws: they name
colours, markers and dashes ("the dashed curve", "red dots"), which change together with the
drawing code and are reviewed with it. A test checks that every figure has both.

Model names carry the figure's ID so the tests can find every control and source on a page:
``"<figure id>/<source>"``, ``"<figure id>/control/<name>"``.
"""

from __future__ import annotations

import html
import itertools
import math
from dataclasses import dataclass
from typing import Callable

import numpy as np
from bokeh.layouts import column
from bokeh.models import ColumnDataSource, CustomJS, Div, PointDrawTool

from .js import code

__all__ = ["Slider", "ColumnSlider", "Choice", "LinearMap", "Handles", "StopHandles", "Drag", "ReadoutTable", "Figure", "REGISTRY",
           "register", "stop_label", "same_values", "same_data"]

#: figure id -> builder (a function with defaults for every argument); filled by @register.
REGISTRY: dict[str, Callable[[], "Figure"]] = {}


def register(figure_id: str):
    """Record a figure builder under the id of the figure it builds (tests check they agree).

    The id is given here, so that importing a module of figures builds none of them.
    """
    def record(builder):
        if figure_id in REGISTRY:
            raise ValueError(f"two figures are registered as {figure_id!r}")
        REGISTRY[figure_id] = builder
        return builder
    return record


WIDGET_WIDTH = 420  # px: a slider long enough to aim at a stop, short enough for a phone


def stop_label(value: float) -> str:
    """How a slider stop is shown (4 significant digits); js/stop_label.js writes the same."""
    return f"{float(f'{value:.4g}'):g}"


@dataclass
class Slider:
    """A numeric control on the uniform grid ``start, start + step, ..., end``, plus ``extra`` stops.

    ``extra`` adds special values between the grid's stops (λ0 = 4(√2 − 1)/3 on a λ slider, say);
    such a slider moves over the index of its stops and shows the value through a formatter.
    ``live_step``: a finer step for the notebook's slider (live mode computes at any value; the
    static page keeps the grid, over which it precomputes).
    """

    name: str  # the keyword of ``compute``
    label: str  # the symbol shown to the reader: "t", "ε", "n", "k" ...
    start: float
    end: float
    step: float
    value: float
    extra: tuple = ()
    live_step: float | None = None

    def __post_init__(self):
        if self.live_step is not None and (self.extra or not 0 < self.live_step <= self.step):
            raise ValueError(f"slider {self.name!r}: live_step must lie in (0, step] and takes no extra stops")
        if not self.step > 0 or not self.end > self.start:
            raise ValueError(f"slider {self.name!r} needs start < end and step > 0")
        count = round((self.end - self.start) / self.step)
        if not math.isclose(self.start + count * self.step, self.end, rel_tol=1e-9, abs_tol=1e-12):
            raise ValueError(f"slider {self.name!r}: (end - start) must be a multiple of step")
        self.extra = tuple(float(v) for v in self.extra)
        if not all(self.start < v < self.end for v in self.extra):
            raise ValueError(f"slider {self.name!r}: extra stops must lie strictly between start and end")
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

    @property
    def decimals(self) -> int:
        """Digits after the point that show every stop exactly (0.125 needs 3), at least 2."""
        digits = [len(f"{v:.6f}".rstrip("0").split(".")[1]) for v in (self.start, self.step)]
        return max(2, *digits)

    def bokeh_widget(self, name: str):
        """The page's slider (static mode): over the stops' indices when there are extra stops."""
        from bokeh.models import CustomJSTickFormatter, Slider as BokehSlider

        common = dict(title=self.label, name=name, sizing_mode="stretch_width", max_width=WIDGET_WIDTH)
        if self.extra:
            return BokehSlider(start=0, end=len(self.grid) - 1, step=1, value=self.grid.index(self.value),
                               format=CustomJSTickFormatter(args=dict(values=self.grid), code=code("stop_label")),
                               **common)
        if self.integer:
            return BokehSlider(start=self.start, end=self.end, step=self.step, value=self.value, **common)
        return BokehSlider(start=self.start, end=self.end, step=self.step, value=self.value,
                           format="0[.]" + "0" * self.decimals, **common)

    def ipywidget(self):
        """The notebook's slider (live mode): any value of the range, or a selection of the stops."""
        import ipywidgets as widgets

        layout = widgets.Layout(width=f"min(100%, {WIDGET_WIDTH}px)")
        if self.extra:
            return widgets.SelectionSlider(options=[(stop_label(v), v) for v in self.grid], value=self.value,
                                           description=self.label, continuous_update=True, layout=layout)
        if self.integer and self.live_step is None:
            return widgets.IntSlider(value=self.value, min=self.start, max=self.end, step=self.step,
                                     description=self.label, continuous_update=True, layout=layout)
        step = self.step if self.live_step is None else self.live_step
        decimals = max(self.decimals, len(f"{step:.6f}".rstrip("0").split(".")[1]))
        return widgets.FloatSlider(value=self.value, min=self.start, max=self.end, step=step,
                                   description=self.label, continuous_update=True, layout=layout,
                                   readout_format=f".{decimals}f")


@dataclass
class ColumnSlider(Slider):
    """A slider that sets entry ``index`` of column ``column`` of the dragged points (a weight
    w_i, say) instead of choosing frames; the figure must have :meth:`Figure.draggable` points,
    and ``compute`` receives the column through the drag's ``parameters``."""

    column: str = ""
    index: int = -1

    def __post_init__(self):
        if self.extra:
            raise ValueError(f"slider {self.name!r}: a slider that sets a column takes no extra stops")
        if not self.column or self.index < 0:
            raise ValueError(f"slider {self.name!r} needs the column and the index of the entry it sets")
        super().__post_init__()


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

    widget_grid = grid

    def from_widget(self, value):
        return value

    def nearest(self, value):
        return value

    def bokeh_widget(self, name: str):
        from bokeh.models import Select

        return Select(title=self.label, options=self.options, value=self.value, name=name, max_width=WIDGET_WIDTH)

    def ipywidget(self):
        import ipywidgets as widgets

        return widgets.Dropdown(options=self.options, value=self.value, description=self.label)


@dataclass
class LinearMap:
    """How one plotted column follows the dragged points, computed by the browser.

    ``target[column] = matrix @ points[input] + offset``, or with ``weights`` the rational form
    ``(matrix @ (w * points[input])) / (matrix @ w)``, ``w = points[weights]`` (a rational
    curve is linear in homogeneous coordinates: one division). ``matrix`` is an array from
    ``cagd``, or a function of the figure's frame-control values returning one, when the map
    depends on a slider (the de Casteljau levels at t, say); so is ``offset`` (a surface that
    a menu chooses, to which the dragged values add).

    With ``products`` the map is quadratic in the points, which the browser reads as complex
    numbers ``z_j = x_j + i y_j`` from the two columns ``input = (x column, y column)``: it
    multiplies them in pairs, ``j <= k`` in the order (0,0), (0,1), ..., (0,n), (1,1), ...,
    (n,n), and applies ``matrix`` (with ``(n+1)(n+2)/2`` columns) and ``offset`` to the vector
    of ``Re(z_j z_k)`` (``products="real"``), ``Im(z_j z_k)`` (``"imag"``),
    ``Re(z_j conj(z_k))`` (``"real_conj"``) or ``|z_j| |z_k|`` (``"abs"``). A PH curve and its
    parametric speed are of this form in their complex preimage points (S0.2-S0.4).
    :meth:`vector` computes that vector in Python, as js/drag.js does in the browser.

    With ``complex_part`` ("real" or "imag") the points are complex numbers (``input`` the pair
    of columns, as with products) and ``matrix`` is complex: the column is that part of
    ``matrix @ z + offset``. A similarity z -> p0 + (p1 - p0) s, which places a figure computed
    for the chord from 0 to 1 on the dragged end points p0, p1, is the row ``[1 - s, s]`` (S0.6).

    ``from_source`` names the source whose columns ``input`` reads: the dragged points (None),
    or the target of an earlier map, whose new values are used (maps are applied in order). A
    curve drawn from control points that a map places is one small matrix per frame and one
    Bernstein matrix, not a matrix per frame for each drawn point (page weight).
    :meth:`apply` computes the column in Python, as js/drag.js does in the browser.
    """

    target: str
    column: str
    matrix: object
    input: object = "y"  # a column; with products, the pair (real part column, imaginary part column)
    weights: str | None = None
    offset: object = None  # a vector added, or a function of the frame values (polynomial maps only)
    products: str | None = None  # None, "real", "imag", "real_conj" or "abs"
    complex_part: str | None = None  # None, "real" or "imag": a complex matrix times complex points
    from_source: str | None = None  # None: the dragged points; else an earlier map's target

    PRODUCTS = ("real", "imag", "real_conj", "abs")
    PARTS = ("real", "imag")

    def __post_init__(self):
        if self.offset is not None and self.weights is not None:
            raise ValueError(f"map of {self.target!r}.{self.column}: a rational LinearMap takes no offset")
        if self.complex_part is not None:
            if self.complex_part not in self.PARTS:
                raise ValueError(f"map of {self.target!r}.{self.column}: complex_part must be one of "
                                 f"{self.PARTS}, got {self.complex_part!r}")
            if self.products is not None or self.weights is not None:
                raise ValueError(f"map of {self.target!r}.{self.column}: a complex map takes no products "
                                 "and no weights")
        if self.products is not None or self.complex_part is not None:
            if self.products is not None and self.products not in self.PRODUCTS:
                raise ValueError(f"map of {self.target!r}.{self.column}: products must be one of "
                                 f"{self.PRODUCTS}, got {self.products!r}")
            if self.weights is not None:
                raise ValueError(f"map of {self.target!r}.{self.column}: a map of products takes no weights")
            if isinstance(self.input, str) or len(tuple(self.input)) != 2:
                raise ValueError(f"map of {self.target!r}.{self.column}: with complex points, input must be the "
                                 f"pair (real part column, imaginary part column); got {self.input!r}")
            self.input = tuple(self.input)
        elif not isinstance(self.input, str):
            raise ValueError(f"map of {self.target!r}.{self.column}: input must be a column name, "
                             f"got {self.input!r}")

    def vector(self, data) -> np.ndarray:
        """The vector the matrix multiplies, from the points' columns ``data`` (no weights):
        the input column, the complex points, or their products in pairs j <= k."""
        if self.products is None and self.complex_part is None:
            return np.asarray(data[self.input], dtype=float)
        z = np.asarray(data[self.input[0]], dtype=float) + 1j * np.asarray(data[self.input[1]], dtype=float)
        if self.complex_part is not None:
            return z
        j, k = np.triu_indices(len(z))
        if self.products == "real":
            return (z[j] * z[k]).real
        if self.products == "imag":
            return (z[j] * z[k]).imag
        if self.products == "real_conj":
            return (z[j] * np.conj(z[k])).real
        return np.abs(z[j]) * np.abs(z[k])

    def apply(self, matrix, offset, data) -> np.ndarray:
        """The column as js/drag.js computes it, from ``data`` (the columns of the points, or of
        ``from_source``), one frame's ``matrix`` and ``offset``."""
        v = self.vector(data)
        if self.weights is not None:
            w = np.asarray(data[self.weights], dtype=float)
            return (matrix @ (w * v)) / (matrix @ w)
        out = matrix @ v + offset
        if self.complex_part is None:
            return out
        return out.real if self.complex_part == "real" else out.imag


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
    resulting column says (the tests check that it does).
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
class StopHandles:
    """Points the reader drags to choose the stop of frame sliders (an angle, say), on tracks
    that follow the dragged points.

    Handle i (row i of source ``source``, which a drag map places) belongs to the frame slider
    ``sliders[i]``. Its stop for the slider value v is ``sum_j c_j z_j``, a complex combination of
    the dragged points z_j = x_j + i y_j with coefficients ``c = coefficients(i, v)`` from cagd (a
    tangent handle of the chord p0 -> p1: ``[1 - s, s]``, the point p0 + (p1 - p0) s). When a handle
    moves, the browser *selects* its nearest stop and moves the slider there (js/stop_handles.js);
    the slider chooses the frame, and the maps redraw. In JupyterLab the kernel does the same
    with the slider's finer live steps (:mod:`cagd.plot.live`). ``compute`` must put the handles
    on the stops of the sliders' values (the tests check that it does).
    """

    source: str
    sliders: tuple  # the frame sliders' names, one per handle
    coefficients: Callable  # (handle index, slider value) -> complex coefficients, one per point

    def __post_init__(self):
        self.sliders = tuple(self.sliders)

    def track(self, i: int, values) -> np.ndarray:
        """The complex coefficients of handle i's stops for the slider values ``values``: (K, n)."""
        return np.array([np.asarray(self.coefficients(i, v), dtype=complex) for v in values])

    def nearest(self, i: int, values, points_data, handle_xy) -> int:
        """The index of the stop of handle i nearest to ``handle_xy`` (as js/stop_handles.js)."""
        z = np.asarray(points_data["x"], dtype=float) + 1j * np.asarray(points_data["y"], dtype=float)
        stops = self.track(i, values) @ z
        return int(np.argmin(np.abs(stops - complex(*handle_xy))))


@dataclass
class Drag:
    """The draggable points of a figure (see :meth:`Figure.draggable`)."""

    points: str  # the source of the dragged points
    parameters: dict  # compute keyword -> columns of the points source, e.g. {"a": ("y",)}
    pinned: dict  # columns that stay put, e.g. {"x": i/n}
    maps: list  # LinearMap
    handles: Handles | None = None  # when the reader drags these instead of the points
    stop_handles: StopHandles | None = None  # dragged besides the points; they choose frames
    tool: bool = True  # False: no drag tool, the points move only through ColumnSliders


@dataclass
class ReadoutTable:
    """A readout that column sliders select from a table (see :meth:`Figure.readout_table`).

    ``text(**values)`` gives the line for the sliders' values (by slider name); the static page
    holds it for every combination of their stops, as ``codes`` (one small integer per
    combination, row-major over ``sliders`` in order, as js/frame_index.js counts) into the list
    of distinct ``texts`` (:meth:`Figure.table_entries`).
    """

    source: str
    sliders: list  # the ColumnSliders, in the order that keys the table
    text: Callable[..., str]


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
        self.drag: Drag | None = None
        self.frame_maps: list[LinearMap] = []
        self.table: ReadoutTable | None = None
        self._table_entries = None
        self._initial = compute(**self.initial_values())

    # -- the controls -------------------------------------------------------------------------
    @property
    def frame_controls(self) -> list:
        """The controls that select frames (or matrices): all but the column sliders."""
        return [c for c in self.controls if not isinstance(c, ColumnSlider)]

    @property
    def column_sliders(self) -> list:
        return [c for c in self.controls if isinstance(c, ColumnSlider)]

    def frame_values(self) -> list[dict]:
        """Every combination of frame-control values, in row-major order (as js/frame_index.js)."""
        controls = self.frame_controls
        return [dict(zip([c.name for c in controls], combo))
                for combo in itertools.product(*[c.grid for c in controls])]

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

    def frames(self) -> list[dict]:
        """``compute`` at every combination of frame-control values, in row-major order."""
        return [self.compute(**values) for values in self.frame_values()]

    # -- building ------------------------------------------------------------------------------
    def source(self, name: str) -> ColumnDataSource:
        """The named source, created from ``compute`` at the initial control values."""
        if name not in self.sources:
            if name not in self._initial:
                raise KeyError(f"compute() of figure {self.id!r} returns no source {name!r}")
            self.sources[name] = ColumnDataSource(dict(self._initial[name]), name=f"{self.id}/{name}")
        return self.sources[name]

    def draggable(self, plot, points: str, parameters, *, maps, pinned=("x",), renderer=None, handles=None,
                  stop_handles=None):
        """Let the reader drag the glyphs of source ``points`` in ``plot``.

        ``parameters`` maps ``compute`` keywords to columns of ``points``: ``{"a": "y"}`` (a
        coefficient per point, moved vertically), ``{"points": ("x", "y")}`` (free control
        points, given to compute as an (n+1, 2) array), ``{"weights": "w"}`` (a column set by a
        :class:`ColumnSlider`). ``maps`` (:class:`LinearMap`) say how the other sources follow,
        computed by the browser from matrices that ``cagd`` supplies; compute with the dragged
        values must give the same numbers (the tests check it). Columns in ``pinned`` snap back
        after a drag. The figure's frame controls may only choose the matrices of the maps
        (``LinearMap.matrix`` as a function of them). With ``handles`` (:class:`Handles`) the
        reader drags those instead, and they set a column of the points. With ``stop_handles``
        (:class:`StopHandles`) the reader drags those too, and they move frame sliders.

        With ``plot=None`` nothing is dragged: the points move only through the figure's
        column sliders (:class:`ColumnSlider`; the maps follow them), so that a :meth:`readout_table`
        keyed by those sliders always describes what is drawn.
        """
        src = self.source(points)
        params = {k: (v,) if isinstance(v, str) else tuple(v) for k, v in parameters.items()}
        self.drag = Drag(points, params, {c: np.asarray(src.data[c], dtype=float) for c in pinned},
                         list(maps), handles, stop_handles, tool=plot is not None)
        if stop_handles is not None:
            self._check_stop_handles(stop_handles)
        if plot is None:
            if handles is not None:
                raise ValueError(f"figure {self.id!r}: handles need a plot to be dragged in")
            for m in self.drag.maps:
                self.source(m.target)
            return
        plot.name = f"{self.id}/drag-plot"  # lets the browser tests find where to drag
        for m in self.drag.maps:
            self.source(m.target)  # create it, or fail early with a clear message
        dragged = src
        if handles is not None:
            dragged = self.source(handles.source)
            if handles.column not in src.data or len(dragged.data["x"]) + 1 != len(src.data[handles.column]):
                raise ValueError(f"figure {self.id!r}: {len(dragged.data['x'])} handles set the column "
                                 f"{handles.column!r} of {points!r}, which needs one more entry")
        renderers = [renderer] if renderer else [r for r in plot.renderers if r.data_source is dragged]
        if stop_handles is not None:
            renderers += [r for r in plot.renderers if r.data_source is self.sources[stop_handles.source]
                          and hasattr(r.glyph, "size")][-1:]  # the markers, not a line through them
        tool = PointDrawTool(renderers=renderers, add=False, drag=True)
        plot.add_tools(tool)
        plot.toolbar.active_tap = tool
        plot.toolbar.active_drag = tool

    def draw_from_frames(self, maps) -> None:
        """Let the browser draw sources from others that the frames carry, as a drag does from
        the dragged points: a curve from its control points, with one ``cagd`` matrix, instead
        of a copy of the curve in every frame (page weight). Each map (:class:`LinearMap`) reads
        ``from_source``, a source of the frames (not another map's target); its matrix is fixed
        or a function of the frame controls. ``compute`` must give the same numbers (the tests
        check it). In JupyterLab ``compute`` sends every source, these too. A figure with
        draggable points draws with its drag maps instead."""
        if self.drag is not None:
            raise ValueError(f"figure {self.id!r}: a figure with draggable points draws with its drag maps")
        maps = list(maps)
        targets = {m.target for m in maps}
        for m in maps:
            if m.from_source is None or m.from_source in targets:
                raise ValueError(f"figure {self.id!r}: the map of {m.target!r}.{m.column} must read from_source, "
                                 f"a source of the frames (not another map's target); got {m.from_source!r}")
            self.source(m.from_source)
            self.source(m.target)
        self.frame_maps = maps

    def _check_stop_handles(self, h: StopHandles) -> None:
        sliders = {c.name: c for c in self.frame_controls if isinstance(c, Slider)}
        if any(name not in sliders for name in h.sliders):
            raise ValueError(f"figure {self.id!r}: stop handles move frame sliders of the figure; got {h.sliders}")
        if h.source not in {m.target for m in self.drag.maps}:
            raise ValueError(f"figure {self.id!r}: the stop handles {h.source!r} must be placed by a drag map "
                             "(they follow the points)")
        if len(self.source(h.source).data["x"]) != len(h.sliders):
            raise ValueError(f"figure {self.id!r}: one stop handle per slider, got "
                             f"{len(self.source(h.source).data['x'])} handles for {len(h.sliders)} sliders")
        if any(sliders[name].extra for name in h.sliders):
            raise ValueError(f"figure {self.id!r}: a slider moved by a stop handle takes no extra stops")

    def readout_table(self, source: str, sliders, text: Callable[..., str]):
        """Let the column sliders ``sliders`` (names) select the text of ``source`` in the static page.

        A drag figure's readout is not linear in the points, so the static page cannot compute
        it: ``text(**values)`` (which must be what ``compute`` puts in ``source`` for the points
        those slider values give) is evaluated in Python for every combination of the sliders'
        stops, and the page only *selects* the entry of the current positions
        (js/readout_table.js). Live mode needs no table: ``compute`` gives the text for any value.
        Keep the grid small (the table has the product of the sliders' stop counts) and the
        distinct texts few (one small integer per combination is sent, and each text once).
        """
        by_name = {c.name: c for c in self.column_sliders}
        missing = [name for name in sliders if name not in by_name]
        if missing or not sliders:
            raise ValueError(f"figure {self.id!r}: a readout table is keyed by column sliders of the figure; "
                             f"got {list(sliders)} (not column sliders: {missing})")
        if "text" not in self.source(source).data:
            raise ValueError(f"figure {self.id!r}: the readout table's source {source!r} needs a text column")
        self.table = ReadoutTable(source, [by_name[name] for name in sliders], text)
        self._table_entries = None

    def table_entries(self) -> tuple[np.ndarray, list[str]]:
        """The readout table as the page holds it: ``(codes, texts)``, with the text of the k-th
        combination of stops (row-major) ``texts[codes[k]]``. Computed once per figure."""
        if self._table_entries is None:
            t = self.table
            names = [c.name for c in t.sliders]
            texts, index, codes = [], {}, []
            for combo in itertools.product(*[c.grid for c in t.sliders]):
                line = t.text(**dict(zip(names, combo)))
                if line not in index:
                    index[line] = len(texts)
                    texts.append(line)
                codes.append(index[line])
            dtype = np.uint8 if len(texts) <= 256 else np.uint16 if len(texts) <= 65536 else np.uint32
            self._table_entries = (np.array(codes, dtype=dtype), texts)
        return self._table_entries

    def with_readout(self, source: str, layout, *, preformatted: bool = False):
        """``layout`` under a line of text that shows ``source``'s ``text`` column.

        The text is a DOM element (readable by screen readers, never clipped by a plot), kept
        in step with the source by a BokehJS link, so frames, live updates and drags all move it.
        With ``preformatted`` the text keeps its line breaks and spaces, in a monospaced font
        (matrices written in rows).
        """
        src = self.source(source)
        styles = {"font-size": "0.95em", "font-variant-numeric": "tabular-nums"}
        if preformatted:
            styles.update({"white-space": "pre", "font-family": "monospace", "font-size": "0.85em",
                           "overflow-x": "auto", "max-width": "100%"})
        div = Div(text=html.escape(src.data["text"][0], quote=False), name=f"{self.id}/readout/{source}",
                  styles=styles,
                  tags=[src])  # keeps the source in the document even where no glyph draws it
        src.js_on_change("data", CustomJS(args=dict(div=div, source=src), code=code("readout")))
        return column(div, layout, sizing_mode="stretch_width")

    # -- what both renderers send to the browser -------------------------------------------------
    def map_frames(self, m: LinearMap, values: dict | None = None) -> list[dict]:
        """The frame values a map's matrix and offset depend on: one dict per frame of the frame
        controls (row-major), or ``values`` alone (live mode, where a control may take any
        value); ``[{}]`` for a map that does not depend on them."""
        if not (callable(m.matrix) or callable(m.offset)):
            return [{}]
        return [values] if values is not None else list(self.frame_values())

    def map_matrices(self, m: LinearMap, values: dict | None = None) -> list[np.ndarray]:
        """The matrices of one map, one per entry of :meth:`map_frames`."""
        dtype = complex if m.complex_part else float
        return [np.asarray(m.matrix(**v) if callable(m.matrix) else m.matrix, dtype=dtype)
                for v in self.map_frames(m, values)]

    @staticmethod
    def map_offset(m: LinearMap, matrix: np.ndarray, values: dict | None = None) -> np.ndarray:
        """The offset of a map for a matrix (a function of the frame ``values`` if callable)."""
        if m.offset is None:
            return np.zeros(matrix.shape[0], dtype=matrix.dtype)
        offset = m.offset(**values) if callable(m.offset) else m.offset
        return np.broadcast_to(np.asarray(offset, dtype=matrix.dtype), (matrix.shape[0],)).copy()

    def matrix_sets(self, values: dict | None = None, maps: list | None = None) -> tuple[list, list[int]]:
        """The drag maps' matrices as the browser reads them, and for each map its set.

        The x and y maps of a curve share their matrix: each distinct (matrix, offset) is one
        set, sent once (page weight). A set is ``[matrices, offsets, shapes, parts, shared]``:
        every frame's flat matrix one after the other in one float64 array (only the first when
        ``shared``: a fixed matrix whose offset changes with the frame), their offsets likewise,
        ``shapes`` the rows and columns of each frame in turn, and ``parts`` 2 for a complex
        matrix (sent as its real parts followed by its imaginary parts), else 1. One frame per
        frame of the controls, or the single one for ``values``. ``maps``: the drag's maps, or
        others (:meth:`draw_from_frames`). One array for all frames,
        not one per frame: gzip then finds what neighbouring frames share, and the page
        carries no per-array overhead (a tenth of the bytes, with no rounding).
        """
        sets, index_of, which = [], {}, []
        for m in (self.drag.maps if maps is None else maps):
            key = (id(m.matrix), None if m.offset is None else id(m.offset))
            if key not in index_of:
                index_of[key] = len(sets)
                frames = list(zip(self.map_matrices(m, values), self.map_frames(m, values)))
                shared = not callable(m.matrix)  # only the offset changes: the matrix is sent once
                sets.append([np.concatenate([_flat(a) for a, _ in frames[:1 if shared else None]]),
                             np.concatenate([_flat(self.map_offset(m, a, v)) for a, v in frames]),
                             np.array([n for a, _ in frames for n in a.shape], dtype=np.int32),
                             2 if m.complex_part else 1, shared])
            which.append(index_of[key])
        return sets, which

    @staticmethod
    def set_frame(matrix_set: list, k: int) -> tuple[np.ndarray, int, int, np.ndarray]:
        """``(flat matrix, rows, cols, flat offset)`` of frame ``k`` of a set of
        :meth:`matrix_sets`, as js/drag.js reads it (frame 0 of a single-frame set)."""
        matrices, offsets, shapes, parts, shared = matrix_set
        frames = len(shapes) // 2
        k = k if frames > 1 else 0
        sizes = [(shapes[2 * f] * shapes[2 * f + 1] * parts, shapes[2 * f] * parts) for f in range(frames)]
        at = 0 if shared else sum(n for n, _ in sizes[:k])
        off = sum(r for _, r in sizes[:k])
        n, r = sizes[k]
        return matrices[at:at + n], int(shapes[2 * k]), int(shapes[2 * k + 1]), offsets[off:off + r]


def _flat(a: np.ndarray) -> np.ndarray:
    """A matrix or vector as the browser reads it: row-major, a complex one as real parts then
    imaginary parts."""
    if np.iscomplexobj(a):
        return np.concatenate([a.real.ravel(), a.imag.ravel()])
    return a.ravel()


def same_values(a, b) -> bool:
    """True when two columns hold the same values (lists element by element)."""
    if isinstance(a, list) or isinstance(b, list):
        return len(a) == len(b) and all(same_values(x, y) for x, y in zip(a, b))
    a, b = np.asarray(a), np.asarray(b)
    return a.shape == b.shape and bool(np.all(a == b))


def same_data(old, new) -> bool:
    """True when two sources' data are equal, column by column."""
    return set(old) == set(new) and all(same_values(old[c], new[c]) for c in new)
