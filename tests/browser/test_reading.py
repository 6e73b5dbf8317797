"""How the built pages read at laptop width, in headless Chromium: nothing runs out of the column."""

from __future__ import annotations

import pytest

from .test_site import TOC_PAGES, _open

pytestmark = pytest.mark.browser


def test_no_code_cell_or_output_is_wider_than_the_column_at_laptop_width(browser, server):
    """Issue 12: code a reader types stays within the column (short lines, comments above the
    line they explain); printed output wraps."""
    wide = []
    for page_path in TOC_PAGES:
        context, page, problems, _ = _open(browser, f"{server}/{page_path}")  # 1280 x 900: a laptop
        try:
            found = page.eval_on_selector_all(
                "div.highlight pre, .cell_output pre",  # code cells, code blocks, printed output
                """els => els.filter(e => e.scrollWidth > e.clientWidth + 1).map(e =>
                     e.textContent.split('\\n').reduce((a, l) => l.length > a.length ? l : a, ''))""")
            wide += [f"{page_path}: {line}" for line in found]
        finally:
            context.close()
    assert not wide, "wider than the column:\n" + "\n".join(wide)


PHONE_PROBE = """() => {
  const figureOf = (el) => { while (el) { const f = el.closest('figure.cagd-figure'); if (f) return f;
                                          el = el.getRootNode().host || null; } return null; };
  const problems = [];
  const stack = [...Bokeh.index.roots];
  while (stack.length) {
    const v = stack.pop();
    if (v.child_views) stack.push(...v.child_views);
    const figure = v.el && figureOf(v.el);
    if (!figure) continue;
    const box = figure.getBoundingClientRect(), r = v.el.getBoundingClientRect();
    const what = `${figure.id} ${v.model.type} ${v.model.title && v.model.title.text || v.model.title || ''}`;
    if (r.width > 0 && (r.left < box.left - 1 || r.right > box.right + 1))
      problems.push(`${what}: ${Math.round(r.left)}..${Math.round(r.right)} outside the figure ${Math.round(box.left)}..${Math.round(box.right)}`);
    if (v.renderer_views) for (const rv of v.renderer_views.values()) {
      if (rv.model.type !== 'Legend' || !rv.bbox) continue;
      if (rv.bbox.left < -0.5 || rv.bbox.right > v.bbox.width + 0.5)
        problems.push(`${what}: legend ${Math.round(rv.bbox.left)}..${Math.round(rv.bbox.right)} cut by the plot 0..${Math.round(v.bbox.width)}`);
    }
  }
  if (document.documentElement.scrollWidth > innerWidth + 1)
    problems.push(`the page scrolls sideways: ${document.documentElement.scrollWidth} px in ${innerWidth}`);
  return problems;
}"""


def test_every_figure_fits_a_phone(browser, server):
    """Issue 12: at 390 px every figure's plots, legends, controls and readouts stay inside the
    figure (no legend cut at the plot's edge), and no page scrolls sideways."""
    found = []
    for page_path in TOC_PAGES:
        context = browser.new_context(viewport={"width": 390, "height": 844}, device_scale_factor=2)
        try:
            page = context.new_page()
            page.goto(f"{server}/{page_path}", wait_until="load")
            figures = page.locator("figure.cagd-figure").count()
            if figures:
                page.wait_for_function("n => window.Bokeh && Bokeh.documents.length >= n", arg=figures,
                                       timeout=30000)
                page.wait_for_timeout(1500)  # the layout after the first render
            found += [f"{page_path}: {p}" for p in page.evaluate(PHONE_PROBE if figures else
                      "() => document.documentElement.scrollWidth > innerWidth + 1 ? ['scrolls sideways'] : []")]
        finally:
            context.close()
    assert not found, "at phone width:\n" + "\n".join(found)


def test_every_display_formula_can_be_read_whole_at_phone_width(browser, server):
    """A display formula wider than a phone's column (a 7 x 7 matrix) scrolls sideways: none of
    it may sit left of its box, where no scrolling reaches."""
    cut = []
    for page_path in TOC_PAGES:
        context = browser.new_context(viewport={"width": 390, "height": 900})
        try:
            page = context.new_page()
            page.goto(f"{server}/{page_path}", wait_until="load")
            page.wait_for_function("() => !window.MathJax || (MathJax.startup && MathJax.startup.promise)")
            page.evaluate("() => window.MathJax && MathJax.startup.promise")  # typesetting done
            found = page.eval_on_selector_all(
                "div.math",
                """els => els.filter(d => { const m = d.querySelector('mjx-container');
                     return m && m.getBoundingClientRect().left < d.getBoundingClientRect().left - 1; })
                   .map(d => d.textContent.slice(0, 60))""")
            cut += [f"{page_path}: {text}" for text in found]
        finally:
            context.close()
    assert not cut, "display formulas cut off on the left at phone width:\n" + "\n".join(cut)
