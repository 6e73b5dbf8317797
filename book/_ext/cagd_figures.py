"""Sphinx extension: number the book's interactive figures per chapter, and refer to them.

A figure of ``cagd.plot`` arrives in a page as the HTML output of a code cell,
``<figure class="cagd-figure" id="fig-C3.3-hull">`` with a caption that starts with its inventory
ID. When a page is read, its figures are listed in order; when it is written, each caption's ID
becomes "Figure 3.2" (chapter 3, second figure; the ID stays in the ``id`` and in a
``data-figure-id`` for the tests and for ``grep``). In the prose, ``{fig}`C3.3-hull``` is a link
to the figure that reads "Figure 3.2", on any page; an unknown ID is a build warning.
"""

from __future__ import annotations

import html
import re

from docutils import nodes
from sphinx.util import logging

logger = logging.getLogger(__name__)

FIGURE = re.compile(r'<figure class="cagd-figure" id="fig-([^"]+)"')
CAPTION_ID = re.compile(r'<span class="cagd-figure-id">([^<]+)</span>')


class figure_ref(nodes.Inline, nodes.TextElement):
    """A reference to a cagd figure by its inventory ID, resolved when the page is written."""


def fig_role(name, rawtext, text, lineno, inliner, options=None, content=None):
    return [figure_ref(rawtext, "", target=html.unescape(text.strip()))], []


def _collect(app, doctree):
    env = app.env
    if not hasattr(env, "cagd_figures"):
        env.cagd_figures = {}
    found = []
    for raw in doctree.findall(nodes.raw):
        found += [html.unescape(m) for m in FIGURE.findall(raw.astext())]
    env.cagd_figures[env.docname] = found


def _purge(app, env, docname):
    getattr(env, "cagd_figures", {}).pop(docname, None)


def _merge(app, env, docnames, other):
    env.cagd_figures = getattr(env, "cagd_figures", {})
    env.cagd_figures.update({d: other.cagd_figures[d] for d in docnames if d in getattr(other, "cagd_figures", {})})


def figure_numbers(env) -> dict[str, tuple[str, str]]:
    """Every figure's inventory ID → (its page, "3.2"): the chapter's number, then its place."""
    numbers = {}
    for docname, ids in getattr(env, "cagd_figures", {}).items():
        chapter = env.toc_secnumbers.get(docname, {}).get("", ())
        prefix = ".".join(map(str, chapter)) + "." if chapter else ""
        for k, fig_id in enumerate(ids, start=1):
            numbers[fig_id] = (docname, f"{prefix}{k}")
    return numbers


def _resolve(app, doctree, docname):
    numbers = figure_numbers(app.env)

    def number_caption(m):
        fig_id = html.unescape(m.group(1))
        if fig_id not in numbers:
            return m.group(0)
        return (f'<span class="cagd-figure-number" data-figure-id="{html.escape(fig_id)}">'
                f"Figure {numbers[fig_id][1]}</span>")

    for raw in list(doctree.findall(nodes.raw)):
        text = raw.astext()
        if "cagd-figure-id" in text:
            raw.replace_self(nodes.raw("", CAPTION_ID.sub(number_caption, text), format=raw.get("format", "html")))
    for ref in list(doctree.findall(figure_ref)):
        target = ref["target"]
        if target not in numbers:
            logger.warning(f"{{fig}} refers to {target!r}, which is no figure of the book",
                           location=ref, type="cagd", subtype="figref")
            ref.replace_self(nodes.Text(target))
            continue
        page, number = numbers[target]
        uri = (app.builder.get_relative_uri(docname, page) if page != docname else "") + f"#fig-{target}"
        link = nodes.reference("", "", nodes.Text(f"Figure {number}"), internal=True, refuri=uri,
                               classes=["cagd-figref"])
        ref.replace_self(link)


def setup(app):
    app.add_node(figure_ref)
    app.add_role("fig", fig_role)
    app.connect("doctree-read", _collect)
    app.connect("env-purge-doc", _purge)
    app.connect("env-merge-info", _merge)
    app.connect("doctree-resolved", _resolve)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
