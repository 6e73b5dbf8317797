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
