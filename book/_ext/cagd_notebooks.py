"""Sphinx extension: every chapter with code offers itself as a notebook to run live.

At the end of the build each MyST page with code cells is written to ``_notebooks/`` twice:
as an ``.ipynb`` (converted by jupytext, without outputs, so it runs fresh) and as the MyST
``.md`` itself. Below the chapter's title a short note links to both and says how to open them
in JupyterLab, where the figures run on Python (the page's first cell calls ``setup()``, which
is live outside the static build).
"""

from __future__ import annotations

import html
from pathlib import Path

FOLDER = "_notebooks"
NOTE = (
    '<aside class="cagd-live-note" aria-label="Run this chapter live">'
    "<strong>Run this chapter live.</strong> Download it as a notebook "
    '(<a href="{rel}{name}.ipynb" download>{name}.ipynb</a>) or as MyST markdown '
    '(<a href="{rel}{name}.md" download>{name}.md</a>) and open it in JupyterLab in a copy of '
    "the book's repository, where <code>cagd</code> is installed: <code>make install</code>, then "
    "<code>.venv/bin/jupyter lab book/</code>. There every slider and point calls <code>cagd</code> "
    "from Python, and you can change the code.</aside>"
)


def _is_notebook(path: Path) -> bool:
    return path.suffix == ".md" and "```{code-cell}" in path.read_text(encoding="utf-8")


def _note(app, pagename, templatename, context, doctree):
    source = Path(app.srcdir) / (pagename + ".md")
    body = context.get("body", "")
    if not source.exists() or not _is_notebook(source) or "</h1>" not in body:
        return
    rel = "../" * pagename.count("/") + FOLDER + "/"
    note = NOTE.format(rel=rel, name=html.escape(Path(pagename).name))
    context["body"] = body.replace("</h1>", "</h1>" + note, 1)


def _write_notebooks(app, exception):
    if exception is not None or app.builder.format != "html":
        return
    import jupytext

    out = Path(app.outdir) / FOLDER
    out.mkdir(exist_ok=True)
    for docname in sorted(app.env.found_docs):
        source = Path(app.srcdir) / (docname + ".md")
        if source.exists() and _is_notebook(source):
            name = Path(docname).name
            (out / f"{name}.md").write_text(source.read_text(encoding="utf-8"), encoding="utf-8")
            jupytext.write(jupytext.read(source), out / f"{name}.ipynb", fmt="ipynb")


def setup(app):
    app.connect("html-page-context", _note)
    app.connect("build-finished", _write_notebooks)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
