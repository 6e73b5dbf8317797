"""What a page of the book calls: :func:`setup` in its first cell, :func:`show` for a figure.

:func:`show` picks the renderer by :func:`mode`; it is the only module that knows both.
"""

from __future__ import annotations

import os

__all__ = ["mode", "setup", "show"]


def mode() -> str:
    """``'static'`` when building the HTML book (``CAGD_FIGURES=static``), else ``'live'``."""
    value = os.environ.get("CAGD_FIGURES", "live")
    if value not in ("static", "live"):
        raise ValueError(f"CAGD_FIGURES must be 'static' or 'live', got {value!r}")
    return value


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


def show(fig):
    """Display the figure ``fig`` in the current mode (see :func:`mode`)."""
    from IPython.display import HTML, display

    if not _setup_done:  # a page that forgot setup(): load BokehJS once
        setup()
    if mode() == "static":
        from .static import html

        display(HTML(html(fig)))
    else:
        from .live import widget

        display(widget(fig))
