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
