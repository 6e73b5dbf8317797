"""Bokeh figures of the book, built on one small toolkit (:mod:`cagd.plot.figure`).

The figure builders of each chapter live in their own module (``chapter2`` ...); every
builder is registered in :data:`REGISTRY` under its figure id so that tests can rebuild it.
"""

from .figure import REGISTRY, Choice, Figure, Handles, LinearMap, Slider, mode, setup, show
from . import chapter2, chapter3, chapter4  # noqa: E402  (importing a chapter registers its figures)

__all__ = ["REGISTRY", "Choice", "Figure", "Handles", "LinearMap", "Slider", "mode", "setup", "show", "chapter2", "chapter3", "chapter4"]
