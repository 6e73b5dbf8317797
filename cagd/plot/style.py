"""One place for the look of every figure: palette, sizes, axes, fonts."""

from __future__ import annotations

from bokeh.plotting import figure as _bokeh_figure

#: Okabe–Ito palette, distinguishable with the common forms of colour blindness.
PALETTE = {
    "black": "#000000",
    "orange": "#E69F00",
    "sky": "#56B4E9",
    "green": "#009E73",
    "yellow": "#F0E442",
    "blue": "#0072B2",
    "vermillion": "#D55E00",
    "purple": "#CC79A7",
}
#: Order used for families of curves (basis functions, iterates ...): strong colours first.
SERIES = [PALETTE[k] for k in ("blue", "vermillion", "green", "orange", "purple", "sky", "black", "yellow")]

CURVE = PALETTE["blue"]  # the polynomial / curve itself
POLYGON = PALETTE["black"]  # control polygons and points
SECOND = PALETTE["vermillion"]  # a second object: elevated polygon, B^(n+1), derivative
REFERENCE = PALETTE["green"]  # the function being approximated, limits
WARNING = PALETTE["vermillion"]
GUIDE = "#888888"  # axes drawn in the plot, marker lines at a knot or a join
FADED = "#999999"  # a reference drawn behind: the original curve, the unit circle
FADED_DARK = "#666666"  # small reference dots, where FADED would be too pale
HULL_FILL = "#dcebf7"  # a pale, opaque sky blue: overlapping triangles look like one region

CURVE_WIDTH = 3
POLYGON_WIDTH = 1.5
POINT_SIZE = 11  # large enough to grab with a finger
HEIGHT = 340
MAX_WIDTH = 760


def series_color(i: int) -> str:
    return SERIES[i % len(SERIES)]


def new_plot(title: str = "", *, x_range=(-0.05, 1.05), y_range=None, height: int = HEIGHT,
             x_label: str = "t", y_label: str = "", tools: str = "pan,wheel_zoom,reset,save",
             y_axis_type: str = "linear"):
    """A Bokeh figure in the book's style, stretching to the page width (laptop or phone)."""
    kwargs = {"y_range": y_range} if y_range is not None else {}
    p = _bokeh_figure(
        title=title,
        x_range=x_range,
        height=height,
        sizing_mode="stretch_width",
        max_width=MAX_WIDTH,
        tools=tools,
        toolbar_location="above",
        y_axis_type=y_axis_type,
        **kwargs,
    )
    p.toolbar.logo = None
    p.toolbar.active_drag = None  # a finger on a phone scrolls the page, not the plot
    p.xaxis.axis_label = x_label
    p.yaxis.axis_label = y_label
    p.title.text_font_size = "14px"
    p.axis.axis_label_text_font_style = "italic"
    p.axis.major_label_text_font_size = "12px"
    p.grid.grid_line_alpha = 0.35
    p.background_fill_color = "#ffffff"
    return p


# On a phone (390 px) a plot is about 340 px wide: a legend below it must stay narrower, or
# BokehJS centres it and cuts its first items off at the left edge.
PHONE_LEGEND_WIDTH = 300
LEGEND_CHAR, LEGEND_ITEM, LEGEND_PADDING = 6.8, 30, 20  # px at 12 px: per character, glyph + gaps


def _label_text(item) -> str:
    label = item.label
    return str(label.get("value", "") if isinstance(label, dict) else getattr(label, "value", label) or "")


def legend_columns(labels: list[str], ncols: int) -> int:
    """The most columns, up to ``ncols``, for which a legend of these labels fits a phone."""
    widths = [LEGEND_ITEM + LEGEND_CHAR * len(text) for text in labels]
    for n in range(max(1, ncols), 1, -1):
        columns = [max(widths[c::n]) for c in range(min(n, len(widths)))]
        if sum(columns) + LEGEND_PADDING <= PHONE_LEGEND_WIDTH:
            return n
    return 1


def legend_below(p, ncols: int = 3):
    """Move the legend under the plot area, where it cannot cover a point to be dragged; as
    many columns as fit on a phone, at most ``ncols``."""
    legend = p.legend[0]
    p.center = [r for r in p.center if r is not legend]
    legend.orientation = "horizontal"
    legend.ncols = legend_columns([_label_text(item) for item in legend.items], ncols)
    legend.label_text_font_size = "12px"
    p.add_layout(legend, "below")


def side_by_side(*plots):
    """Plots in a row that wraps into a column on a narrow (phone) screen."""
    from bokeh.layouts import row

    for p in plots:
        p.min_width = 280
        p.frame_align = False  # stacked on a phone, a plot without a legend keeps its own height
    return row(*plots, sizing_mode="stretch_width", stylesheets=[":host { flex-wrap: wrap; gap: 8px; }"])
