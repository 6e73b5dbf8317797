"""A fresh copy of a figure's Bokeh models, for one rendering.

Bokeh lets a model belong to one document only, and a renderer adds widgets and callbacks to
the models it shows. Copying the whole model graph before each rendering keeps the figure's
own models untouched, so one figure renders any number of times, static or live, in one
process (a reader re-running a cell does exactly this), with the same result each time.
"""

from __future__ import annotations

import numpy as np
from bokeh.core.property.validation import validate
from bokeh.model import Model

__all__ = ["FreshModels"]


class FreshModels:
    """Copies (with new ids) of every model reachable from a figure's layout and sources.

    ``layout`` and ``sources`` are the copies to render; ``models[original]`` gives the copy
    of any original model.
    """

    def __init__(self, fig):
        if fig.layout is None:
            raise ValueError(f"figure {fig.id!r} has no layout: set fig.layout before rendering it")
        originals: dict[str, Model] = {}
        for root in [fig.layout, *fig.sources.values()]:
            for model in root.references():
                originals[model.id] = model
        self._copies = {key: type(model)() for key, model in originals.items()}
        # The values are read before validation is switched off: inside ``validate(False)`` Bokeh
        # reads a data spec set to a column (fill_color="color") back as the constant
        # Value("color"), which draws nothing.
        values = {key: model.properties_with_values(include_defaults=False) for key, model in originals.items()}
        # The values were checked when they were set on the originals; checking them again here
        # would fail half-way (Bokeh checks that a drag tool's renderers already have a glyph).
        with validate(False):
            for key, model in originals.items():
                self._copies[key].update(**{name: self._copy(value) for name, value in values[key].items()
                                            if not model.lookup(name).readonly})  # (a source's selection)
        self.layout = self[fig.layout]
        self.sources = {name: self[src] for name, src in fig.sources.items()}

    def __getitem__(self, model: Model) -> Model:
        return self._copies[model.id]

    def _copy(self, value):
        """A property value with every model replaced by its copy (containers rebuilt)."""
        if isinstance(value, Model):
            return self[value]
        if isinstance(value, dict):
            return {key: self._copy(v) for key, v in value.items()}
        if isinstance(value, (list, tuple)):
            return type(value)(self._copy(v) for v in value)
        if isinstance(value, np.ndarray):
            return value.copy()  # source columns: a live update of one copy never reaches another
        return value

