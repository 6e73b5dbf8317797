"""The figure toolkit of the book and its figures.

===================  =====================================================================
``figure``           the description of a figure: Figure, the controls, LinearMap, Handles
``static``           the static renderer (HTML book: frames, matrices, CustomJS)
``live``             the live renderer (JupyterLab: ipywidgets, BokehModel)
``callbacks``, ``js``  the browser code both renderers wire onto a figure (one .js per job)
``fresh``            a fresh copy of a figure's Bokeh models for each rendering
``page``             what a page calls: ``setup()`` and ``show()``
``style``, ``parts``   the look of every figure, and the plot parts figures share
``figures``          one module of figures per page of the book, named after the page
===================  =====================================================================

Importing :mod:`cagd.plot` registers every figure in :data:`REGISTRY` (id -> builder)
without building any.
"""

from .figure import REGISTRY, Choice, ColumnSlider, Figure, Handles, LinearMap, Slider, StopHandles, register
from .page import mode, setup, show
from . import figures  # noqa: E402  (importing the figure modules registers their figures)

__all__ = ["REGISTRY", "Choice", "ColumnSlider", "Figure", "Handles", "LinearMap", "Slider", "StopHandles", "register",
           "mode", "setup", "show", "figures"]
