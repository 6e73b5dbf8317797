"""The generic browser code of the figure toolkit, one readable ``.js`` file per job.

Each file is the body of a Bokeh ``CustomJS`` (its header comment lists the ``args`` it
expects); :func:`code` returns it, with the helpers it calls prepended.
"""

from __future__ import annotations

from functools import cache
from pathlib import Path

_HERE = Path(__file__).parent
#: helpers a callback calls, prepended to its body
_NEEDS = {"frames": ("frame_index",), "drag": ("frame_index",), "readout_table": ("frame_index",)}


@cache
def code(name: str) -> str:
    """The JavaScript of callback ``name`` (``frames``, ``drag``, ``handles``, ...), without its
    whole-line comments: every figure of a page carries its callbacks' code, and a third of it
    was comments (they are read here, in the .js files)."""
    parts = [*_NEEDS.get(name, ()), name]
    text = "\n".join((_HERE / f"{part}.js").read_text(encoding="utf-8") for part in parts)
    return "\n".join(line for line in text.splitlines() if not line.lstrip().startswith("//"))
