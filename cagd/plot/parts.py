"""Plot parts that figures of every page share: sample grids, data shapes, maps, polygons, guides.

Figures compute with :mod:`cagd` and draw with these; a part written twice belongs here.
"""

from __future__ import annotations

import numpy as np
from bokeh.models import Span

from .. import bernstein, curves
from . import style
from .figure import LinearMap

#: parameter samples for drawing a curve or a graph on [0, 1]
T = np.linspace(0.0, 1.0, 121)


def xy(points) -> dict:
    """A source's x and y columns from points of shape (m, 2)."""
    points = np.asarray(points, dtype=float)
    return {"x": points[:, 0], "y": points[:, 1]}


def curve(points, t=T) -> dict:
    """The Bézier curve of ``points`` sampled at ``t``, as x and y columns."""
    return xy(curves.evaluate(points, t))


def graph(coefficients, t=T) -> dict:
    """The graph of the polynomial with these Bernstein coefficients, as x and y columns."""
    return {"x": t, "y": bernstein.evaluate(coefficients, t)}


def polygon(coefficients) -> dict:
    """The control polygon (i/n, a_i) of a polynomial, as x and y columns."""
    return xy(bernstein.control_polygon(coefficients))


def text(line: str) -> dict:
    """A source with one line of text (see Figure.with_readout)."""
    return {"text": [line]}


def matrix_of(operation, n: int) -> np.ndarray:
    """The matrix of a linear operation on n + 1 control points: apply it to the identity.

    A curve operation on the "points" e_0, ..., e_n of R^(n+1) returns the matrix of that
    operation, so the browser can redo it on dragged points with one multiplication.
    """
    return np.asarray(operation(np.eye(n + 1)), dtype=float)


def xy_maps(target: str, matrix, weights: str | None = None, from_source: str | None = None) -> list:
    """The maps of a curve's x and y columns: one matrix for both (sent once), rational with
    ``weights``; of the points of ``from_source`` (an earlier map's target) if given."""
    return [LinearMap(target, c, matrix, input=c, weights=weights, from_source=from_source) for c in ("x", "y")]


def control_polygon(p, source, *, color=style.POLYGON, legend_label: str | None = "control polygon",
                    draggable: bool = False, dash: str = "solid"):
    """Draw a control polygon (source columns x, y): edges and hollow vertices, large enough
    to grab with a finger when ``draggable``. Returns the vertices' renderer."""
    kwargs = {"legend_label": legend_label} if legend_label else {}
    p.line("x", "y", source=source, color=color, line_width=style.POLYGON_WIDTH, line_dash=dash, **kwargs)
    return p.scatter("x", "y", source=source, color=color, fill_color="white", line_width=2,
                     size=style.POINT_SIZE if draggable else 8)


def guide(p, location: float = 0.0, dimension: str = "width", dash: str = "solid", color=style.GUIDE):
    """A guide line across the plot: the t-axis (default), or a vertical line at a knot."""
    p.add_layout(Span(location=location, dimension=dimension, line_color=color, line_width=1, line_dash=dash))


def xy_plot(title: str, x_range, y_range, *, equal_aspect: bool = False, **kwargs):
    """A plot of the plane (axes x and y), with equal units on both axes if asked."""
    p = style.new_plot(title, x_range=x_range, y_range=y_range, x_label="x", y_label="y", **kwargs)
    p.match_aspect = equal_aspect
    return p


def derived_polygon(p, source, color, *, dash: str = "solid", legend_label: str | None = None,
                    size: int = 7, line_width: float = 1.5):
    """Draw a polygon computed from the control points (an elevated or subdivided polygon, a
    hodograph): thinner than the control polygon, with small filled vertices. ``source`` is a
    Bokeh source or a dict of x and y columns."""
    kwargs = {"legend_label": legend_label} if legend_label else {}
    p.line("x", "y", source=source, color=color, line_width=line_width, line_dash=dash, **kwargs)
    return p.scatter("x", "y", source=source, color=color, size=size)


def homogeneous_matrix_of(operation, n: int) -> np.ndarray:
    """The matrix of an operation on a rational curve's homogeneous points (w_i b_i, w_i).

    ``operation(points, weights)`` returns a rational curve (``cagd.rational``); applied to the
    identity "points" with unit weights, its homogeneous coordinates are the matrix, which the
    browser applies to w_i b_i and to w_i alike (one division then projects).
    """
    return np.asarray(operation(np.eye(n + 1), np.ones(n + 1)).homogeneous[:, : n + 1], dtype=float)
