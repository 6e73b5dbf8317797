"""The generic browser code of the figure toolkit, one readable ``.js`` file per job.

Each file is the body of a Bokeh ``CustomJS`` (its header comment lists the ``args`` it
expects); :func:`code` returns it, with the helpers it calls prepended. In JupyterLab each
callback carries its code. The book's pages load the bodies once, in :data:`LIBRARY`
(:func:`library`, written by book/_ext/cagd_assets.py), and each callback of the static page
carries only a call of it (:func:`shared_call`): the code is no longer repeated in every figure
of a chapter (page weight), and it is the same code.
"""

from __future__ import annotations

import json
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


#: the file of the book's static pages that holds every callback's body (in ``_static/``)
LIBRARY = "cagd-figures.js"
#: the callbacks (every .js file but the helpers that are only prepended to others)
NAMES = tuple(sorted(p.stem for p in _HERE.glob("*.js") if p.stem not in {h for hs in _NEEDS.values() for h in hs}))


def library() -> str:
    """The JavaScript of :data:`LIBRARY`: ``cagdjs.<name>(args, cb_obj, cb_data, cb_context)`` runs
    the body of callback ``name`` exactly as Bokeh's ``CustomJS`` runs its code (a strict function
    of the args' names, ``cb_obj``, ``cb_data`` and ``cb_context``, called with ``this`` = cb_obj),
    compiled once per page for each set of argument names."""
    bodies = json.dumps({name: code(name) for name in NAMES}, ensure_ascii=False, indent=0)
    return f"""// The figures' callbacks, generated from cagd/plot/js/*.js (cagd.plot.js.library): each
// figure's CustomJS calls cagdjs.<name>(args, ...) instead of carrying the code itself.
window.cagdjs = (() => {{
  const bodies = {bodies};
  const compiled = new Map(), library = {{}};
  for (const name of Object.keys(bodies)) {{
    library[name] = function (args, cb_obj, cb_data, cb_context) {{
      const names = Object.keys(args), key = name + "(" + names.join(",") + ")";
      let f = compiled.get(key);
      if (f === undefined) {{
        f = new Function(...names, "cb_obj", "cb_data", "cb_context", `"use strict";\n${{bodies[name]}}`);
        compiled.set(key, f);
      }}
      return f.call(cb_obj, ...names.map(n => args[n]), cb_obj, cb_data, cb_context);
    }};
  }}
  return library;
}})();
"""


def shared_call(body: str, arg_names) -> str | None:
    """The code of a static page's callback whose code is ``body``: a call of the page's
    :data:`LIBRARY` with the same arguments, or None if ``body`` is no callback of this package."""
    name = _NAME_OF_BODY().get(body)
    if name is None:
        return None
    names = list(arg_names)
    bad = [n for n in names if not n.isidentifier() or n in ("cb_obj", "cb_data", "cb_context")]
    if bad:
        raise ValueError(f"callback {name!r}: argument names must be JavaScript identifiers; got {bad}")
    return f"return cagdjs.{name}({{{', '.join(names)}}}, cb_obj, cb_data, cb_context);"


@cache
def _NAME_OF_BODY() -> dict:
    return {code(name): name for name in NAMES}
