"""An accessibility audit of every page of the built book, as issue 12 asks: axe-core (the
engine of the PyPI package ``axe-playwright-python``) runs the WCAG 2 A and AA rules in headless
Chromium, in the theme's light and dark modes, and no serious or critical violation may remain.

Also checked directly: every slider of every figure has an accessible name, its title (BokehJS
leaves the handle unnamed; ``book/assets/cagd-a11y.js`` names it), so that a screen reader says
"degree n, 3" rather than "slider, 3".
"""

from __future__ import annotations

import pytest

from tests.browser.test_site import TOC_PAGES, _open

pytestmark = pytest.mark.browser

MODES = ("light", "dark")
SERIOUS = ("serious", "critical")

# every slider handle of the page's Bokeh views, with its slider's title and its aria-label
SLIDER_NAMES = """() => {
  const out = [], stack = [...Bokeh.index.roots];
  while (stack.length) {
    const v = stack.pop();
    stack.push(...(v.child_views || []));
    if (!v.slider_el) continue;
    for (const h of v.slider_el.querySelectorAll('[role="slider"]'))
      out.push([v.model.name, v.model.title, h.getAttribute('aria-label')]);
  }
  return out;
}"""


def _mode_script(mode: str) -> str:
    # the theme (pydata-sphinx-theme) reads the reader's choice from localStorage
    return f"localStorage.setItem('mode', '{mode}'); localStorage.setItem('theme', '{mode}');"


@pytest.mark.parametrize("mode", MODES)
@pytest.mark.parametrize("page_path", TOC_PAGES)
def test_page_has_no_serious_accessibility_violation(browser, server, page_path, mode):
    from axe_playwright_python.sync_playwright import Axe

    context, page, problems, figures = _open(browser, f"{server}/{page_path}", init_script=_mode_script(mode))
    try:
        assert page.evaluate("document.documentElement.dataset.theme") == mode
        if figures:
            # the names are set once BokehJS has drawn the sliders: wait for them, then compare
            page.wait_for_function(f"() => ({SLIDER_NAMES})().every(([, , label]) => label !== null)",
                                   timeout=15000)
            names = page.evaluate(SLIDER_NAMES)
            assert all(label == title and title for _, title, label in names), \
                [n for n in names if n[1] != n[2] or not n[1]]
        # the modes differ only in colours: the dark pass runs the contrast rule alone (it is slow)
        rules = {"type": "tag", "values": ["wcag2a", "wcag2aa"]} if mode == "light" else \
            {"type": "rule", "values": ["color-contrast"]}
        result = Axe().run(page, options={"runOnly": rules})
        bad = [v for v in result.response["violations"] if v["impact"] in SERIOUS]
        report = "\n".join(f"{v['impact']} {v['id']}: {v['help']} ({len(v['nodes'])}), e.g. "
                           f"{v['nodes'][0]['target']}: {v['nodes'][0].get('failureSummary', '')[:300]}"
                           for v in bad)
        assert not bad, f"{page_path} in {mode} mode:\n{report}"
    finally:
        context.close()
