"""The live renderer: a figure in JupyterLab, driven by ipywidgets and Python.

Each control is an ipywidget whose observer calls ``compute`` in Python, so any value (not
only the static page's grid) can be chosen; the Bokeh layout is shown through
``jupyter_bokeh.BokehModel``. Dragging stays in the browser, with the same JavaScript and
``cagd`` matrices as the static page: Python sends the matrices of the current control values
and sends new ones whenever a control moves. A dragged point reaches Python through
BokehModel, so the next control change computes with the points where the reader left them.
Stop handles (an end tangent that chooses an angle) are handled by the same JavaScript, which
moves a hidden Bokeh slider that the kernel follows with the ipywidget slider.
"""

from __future__ import annotations

import contextlib
import functools
import html

from . import callbacks
from .figure import Figure, same_values
from .fresh import FreshModels

__all__ = ["widget"]


def widget(fig: Figure):
    """The figure as an ipywidgets box: controls, the Bokeh plots, errors, the caption.

    The box carries ``cagd_controls`` (control name -> ipywidget), ``cagd_sources`` (source
    name -> the Bokeh source shown) and ``cagd_figure`` for tests and curious readers.
    """
    import ipywidgets as widgets
    from bokeh.models import ColumnDataSource

    models = FreshModels(fig)
    sources = models.sources
    controls = {c.name: c.ipywidget() for c in fig.controls}
    errors = widgets.Output()  # an exception in compute is shown under the figure

    def frame_values() -> dict:
        return {c.name: controls[c.name].value for c in fig.frame_controls}

    drag, hidden, written = None, {}, set()
    if fig.drag is not None:
        drag = callbacks.drag(fig, models, [], [], fig.matrix_sets(frame_values()))
        # The matrices of the current control values, in a source the kernel refills: a new
        # value of the callback's args (which hold models) made Bokeh walk the whole document
        # again on every redraw, 20-50 ms of a drag figure's redraw in the kernel
        matrices = ColumnDataSource(data={"sets": [drag.args["matrix_sets"]]}, name=f"{fig.id}/drag matrices")
        drag.args = dict(drag.args, matrix_sets=matrices)
        if fig.drag.stop_handles is not None:
            hidden = _follow_stop_handles(fig, models, controls)
        written = _written_in_the_page(fig)
    elif fig.column_sliders:
        raise ValueError(f"figure {fig.id!r}: a ColumnSlider needs draggable() points")

    def recompute():
        values = frame_values()
        if drag is not None:
            points = sources[fig.drag.points]
            for c in fig.column_sliders:  # a weight slider sets its entry of the points
                entries = list(points.data[c.column])
                if entries[c.index] != controls[c.name].value:
                    entries[c.index] = controls[c.name].value
                    points.data = dict(points.data, **{c.column: entries})
            if fig.frame_controls:  # the drag's matrices for the new control values
                matrices.data = {"sets": [fig.matrix_sets(values)[0]]}
            for name, slider in hidden.items():  # what the stop handles compare with
                slider.value = controls[name].value
            values.update(fig.drag_values(points.data))
        data = fig.compute(**values)
        for name, src in sources.items():
            _send_changes(src, data[name], whole=name in written)

    showing = []  # whether an error is shown under the figure

    shown = _batched_bokeh_model()(models.layout)

    def redraw(_change=None):
        # The error box is touched only when an error comes or goes: entering it, and clearing
        # it, are messages to the page on every step (speed in JupyterLab, benchmarks/live_speed.py)
        try:
            with shown.one_patch():
                recompute()
        except Exception:
            errors.clear_output()
            showing[:] = [True]
            with errors:  # in a kernel the box shows the traceback (and keeps it); else it is raised
                raise
            return
        if showing:
            errors.clear_output()
            showing.clear()

    for w in controls.values():
        w.observe(redraw, names="value")
    caption = widgets.HTML(f"<p><b>{html.escape(fig.id)}</b> {html.escape(fig.caption)}</p>")
    box = widgets.VBox([*controls.values(), shown, errors, caption])
    box.cagd_controls = controls
    box.cagd_sources = sources
    box.cagd_figure = fig
    return box


@functools.cache
def _batched_bokeh_model():
    """jupyter_bokeh's BokehModel, sending all the changes of one redraw as one Bokeh patch.

    BokehModel sends each change of the document as its own PATCH-DOC, in 3 comm messages plus 2
    per array: a redraw that moves five curves was 20-30 messages, most of a JupyterLab
    redraw's time (benchmarks/live_speed.py). Inside ``one_patch()`` the changes are collected
    and sent on leaving it as one PATCH-DOC, arrays inline: 3 messages."""
    from bokeh.core.serialization import Serializer
    from bokeh.protocol.messages.patch_doc import PatchJson, patch_doc
    from jupyter_bokeh import BokehModel

    class BatchedBokehModel(BokehModel):
        _cagd_pending = None  # the changes of the redraw under way, or None

        def _document_patched(self, event) -> None:
            if self._cagd_pending is not None and event.setter is not self:
                self._cagd_pending.append(event)
            else:
                super()._document_patched(event)

        @contextlib.contextmanager
        def one_patch(self):
            self._cagd_pending = []
            try:
                yield
            finally:
                events, self._cagd_pending = self._cagd_pending, None
                if events:
                    self._send_patch(events)

        def _send_patch(self, events) -> None:
            doc = events[0].document  # as patch_doc.create, but with the arrays in the JSON
            serializer = Serializer(references=doc.models.synced_references, deferred=False)
            content = PatchJson(events=serializer.encode(events))
            doc.models.flush_synced(lambda m: not serializer.has_ref(m))
            msg = patch_doc(patch_doc.create_header(), {}, content)
            for part in (msg.header_json, msg.metadata_json, msg.content_json):
                self.send({"msg": "patch", "payload": part})

    return BatchedBokehModel


def _written_in_the_page(fig: Figure) -> set[str]:
    """The sources the page's js/drag.js draws from the dragged points (every drag map's target).
    The kernel's copy of them can lag behind the page: a stop handle let go redraws them with the
    matrices the page holds before the kernel's answer for the new stop arrives, and that change
    reaches the kernel later. Comparing with the copy could then skip what the page needs, so they
    are always sent whole. (The points themselves are the page's: the kernel never sends them
    back unchanged, which would pull a point back while it is being dragged.)"""
    return {m.target for m in fig.drag.maps} - {fig.drag.points}


def _send_changes(src, new: dict, whole: bool = False) -> None:
    """Give the Bokeh source ``src`` the columns ``new``, sending only the columns that changed
    (a curve's x stays while its y moves): less for Bokeh to encode and the page to decode and
    redraw. All columns at once when the columns or a length
    change, so the page never sees columns of different lengths. ``whole``: send every column
    even if the kernel's copy holds the same values (``data.update`` sends what it is given;
    assigning ``data`` sends nothing when the values match)."""
    old = src.data
    changed = dict(new) if whole else {c: v for c, v in new.items() if c not in old or not same_values(old[c], v)}
    if not changed:
        return
    if set(old) != set(new) or any(len(old[c]) != len(v) for c, v in changed.items()):
        src.data = dict(new)
    else:
        src.data.update(changed)


def _follow_stop_handles(fig: Figure, models, controls: dict) -> dict:
    """Stop handles in JupyterLab: the browser's js/stop_handles.js moves a hidden Bokeh slider
    per handle (on the notebook's finer steps) to the nearest stop; its value reaches the kernel,
    which moves the ipywidget slider, whose observer recomputes. Returns the hidden sliders, which
    the redraw keeps at the ipywidgets' values."""
    from bokeh.models import Slider as BokehSlider

    h = fig.drag.stop_handles
    by_name = {c.name: c for c in fig.frame_controls}
    hidden, grids = {}, []
    for name in h.sliders:
        c = by_name[name]
        step = c.live_step or c.step
        grids.append([c.start + k * step for k in range(round((c.end - c.start) / step) + 1)])
        hidden[name] = BokehSlider(start=c.start, end=c.end, step=step, value=controls[name].value, visible=False,
                                   title=c.label, name=f"{fig.id}/stop-handle/{name}")
        hidden[name].on_change("value", lambda _attr, _old, new, name=name: setattr(controls[name], "value", new))
    callbacks.stop_handles(fig, models, [hidden[n] for n in h.sliders], grids)
    return hidden
