"""The built book as a reader meets it, in headless Chromium.

For every page: no request leaves 127.0.0.1, no console error or warning, no page error, every
figure renders. For every interactive figure: each slider is moved with the keyboard and each
menu changed, each draggable point dragged with the mouse, and the plotted data must then be
what ``cagd`` computes (through the figure's ``compute``) for the new values.
"""

from __future__ import annotations

import html
import re
from pathlib import Path

import numpy as np
import pytest
import yaml

from cagd.plot import REGISTRY, Slider
from figure_data import assert_same_sources, frame_map_tolerances, frame_tolerances

pytestmark = pytest.mark.browser

ROOT = Path(__file__).resolve().parents[2]


def _toc_pages() -> list[str]:
    toc = yaml.safe_load((ROOT / "_toc.yml").read_text())
    pages = [toc["root"]]
    for part in toc.get("parts", []):
        pages += [chapter["file"] for chapter in part.get("chapters", [])]
    return [p + ".html" for p in pages]


TOC_PAGES = _toc_pages()

# JavaScript run in the page -------------------------------------------------------------
FIND_VIEW = """
window.cagdFindView = (name) => {
  for (const doc of Bokeh.documents) {
    const model = doc.get_model_by_name(name);
    if (!model) continue;
    let found = null;
    const walk = (v) => { if (!v || found) return; if (v.model === model) { found = v; return; }
                          for (const c of (v.child_views || [])) walk(c); };
    for (const root of Bokeh.index.roots) walk(root);
    return found;
  }
  return null;
};
window.cagdRead = (prefix) => {   // every source and control of one figure, as plain JSON
  const out = {sources: {}, controls: {}, readouts: {}};
  const plain = (v) => (ArrayBuffer.isView(v) ? Array.from(v) : Array.isArray(v) ? v.map(plain) : v);
  for (const doc of Bokeh.documents) {
    for (const m of doc.all_models) {
      if (!m.name || !m.name.startsWith(prefix + '/')) continue;
      const rest = m.name.slice(prefix.length + 1);
      if (rest.startsWith('control/')) out.controls[rest.slice(8)] = m.value;
      else if (rest.startsWith('readout/')) out.readouts[rest.slice(8)] = m.text;
      else if (m.data !== undefined) {
        const d = {}; for (const [k, v] of Object.entries(m.data)) d[k] = plain(v); out.sources[rest] = d;
      }
    }
  }
  return out;
};
"""


def _figure_ids(page) -> list[str]:
    return page.eval_on_selector_all("figure.cagd-figure", "els => els.map(e => e.id.slice(4))")


def _open(browser, url, *, init_script: str | None = None):
    """Open ``url`` in a fresh context; return the page and the problems it reports.
    ``init_script`` runs before the page's own scripts (to choose the theme's mode, say)."""
    context = browser.new_context(viewport={"width": 1280, "height": 900})
    if init_script:
        context.add_init_script(init_script)
    page = context.new_page()
    problems = []
    base = re.match(r"https?://[^/]+", url).group(0)

    def on_request(request):
        if not (request.url.startswith(base) or request.url.startswith(("data:", "blob:"))):
            problems.append(f"request outside the site: {request.url}")

    page.on("request", on_request)
    page.on("console", lambda m: problems.append(f"console {m.type}: {m.text}")
            if m.type in ("error", "warning") else None)
    page.on("pageerror", lambda e: problems.append(f"page error: {e}"))
    page.on("response", lambda r: problems.append(f"HTTP {r.status}: {r.url}") if r.status >= 400 else None)
    page.goto(url, wait_until="load")
    figures = _figure_ids(page)
    if figures:
        page.wait_for_function("n => window.Bokeh && Bokeh.documents.length >= n", arg=len(figures),
                               timeout=30000)
        page.evaluate(FIND_VIEW)
        page.wait_for_timeout(300)  # let the documents finish their first render
    return context, page, problems, figures


def _meant(control, widget_value):
    """The value a control's widget stands for (a slider with extra stops shows an index)."""
    return control.from_widget(widget_value) if isinstance(control, Slider) else widget_value


def _expected(fig, shown: dict) -> dict:
    """compute at what the page shows: its frame controls (on the grid) and dragged points."""
    values = {c.name: c.nearest(_meant(c, shown["controls"][c.name])) for c in fig.frame_controls}
    if fig.drag is not None:
        values.update(fig.drag_values(shown["sources"][fig.drag.points]))
    return fig.compute(**values)


def _assert_shows(fig, shown: dict, expected: dict, where: str) -> None:
    """The page shows compute's data: what the browser computes from cagd matrices (a drag) to
    float64 rounding, frames (16-bit levels in the page, cagd.plot.static.pack_column) to one
    level of each column's range. A drag figure's sources that no map draws (a readout, graphs
    of the controls only) are frames too."""
    if fig.drag is None:  # frames, and what the page draws from them (Figure.draw_from_frames)
        assert_same_sources(shown, expected, where, rtol=2e-6, atol=2e-6,
                            column_atol={**frame_tolerances(fig), **frame_map_tolerances(fig)})
        return
    drawn = {m.target for m in fig.drag.maps} | {fig.drag.points}
    assert_same_sources(shown, {k: v for k, v in expected.items() if k in drawn}, where, rtol=1e-9, atol=1e-12)
    framed = sorted(k for k in expected if k not in drawn)
    assert_same_sources(shown, {k: expected[k] for k in framed}, where, rtol=2e-6, atol=2e-6,
                        column_atol=frame_tolerances(fig, framed))


def _same_expectation(a: dict, b: dict) -> bool:
    """True when cagd gives the same data for both states (a control without effect there,
    such as η for a GC1 join)."""
    try:
        assert_same_sources(a, b, "", rtol=0, atol=0)
        return True
    except AssertionError:
        return False


# -- the tests ----------------------------------------------------------------------------

def test_book_builds_with_warnings_as_errors(book_build):
    log = book_build.stdout + book_build.stderr
    assert book_build.returncode == 0, log[-6000:]
    assert "build succeeded" in log
    # Sphinx's own warnings ("file: WARNING: ...") already fail a -W build; check the log too.
    # (ipykernel's "[IPKernelApp] WARNING | Kernel is running over TCP" is not about the book.)
    assert ": WARNING:" not in log and "Traceback" not in log


def test_every_toc_page_was_built(site):
    missing = [p for p in TOC_PAGES if not (site / p).exists()]
    assert not missing


def test_index_redirects_to_the_preface(browser, server):
    context = browser.new_context()
    try:
        page = context.new_page()
        page.goto(f"{server}/index.html")
        page.wait_for_url(f"{server}/{TOC_PAGES[0]}", timeout=10000)
    finally:
        context.close()


@pytest.mark.parametrize("page_path", TOC_PAGES + ["genindex.html", "search.html"])
def test_page_is_offline_and_clean(browser, server, page_path):
    context, page, problems, figures = _open(browser, f"{server}/{page_path}")
    try:
        if figures:
            rendered = page.evaluate("() => Bokeh.documents.length")
            assert rendered == len(figures)
            canvases = page.eval_on_selector_all("figure.cagd-figure", "els => els.map(e => "
                                                 "e.querySelector('[data-root-id]') !== null)")
            assert all(canvases)
        page.wait_for_timeout(500)
        assert not problems, "\n".join(problems)
        source = ROOT / (page_path[:-5] + ".md")
        if source.exists() and "$" in source.read_text():
            page.wait_for_function("() => document.querySelectorAll('mjx-container').length > 0", timeout=20000)
            page.evaluate("() => MathJax.startup.promise")  # every formula typeset
            # MathJax shows a formula it cannot typeset as red text, without a console error
            # (\tag inside the split environment that Sphinx wraps around a display with \\, say)
            errors = page.eval_on_selector_all("mjx-merror", "els => els.map(e => e.getAttribute('data-mjx-error'))")
            assert not errors, f"{page_path}: MathJax errors {errors}"
    finally:
        context.close()


def test_theme_icons_are_drawn_by_the_web_font_without_the_big_script(browser, server, site):
    """The 1.5 MB fontawesome.js is stubbed (book/_ext/cagd_assets.py); every icon the theme
    shows must still be drawn: a glyph of the Font Awesome font, of non-zero size."""
    assert (site / "_static" / "scripts" / "fontawesome.js").stat().st_size < 200
    context, page, problems, _ = _open(browser, f"{server}/{TOC_PAGES[1]}")
    try:
        page.evaluate("() => document.fonts.ready")
        icons = page.eval_on_selector_all(
            "i.fa-solid, span.fa-solid, i.fas",
            """els => els.filter(e => e.getClientRects().length > 0).map(e => {
                 const s = getComputedStyle(e, '::before');
                 return [e.className, s.fontFamily, s.content, e.getBoundingClientRect().width];
               })""")
        assert len(icons) >= 5, icons
        for name, family, content, width in icons:
            assert "Font Awesome" in family and content not in ("none", "normal", '""') and width > 0, name
        loaded = page.evaluate("() => [...document.fonts].filter(f => f.family.includes('Font Awesome') "
                               "&& f.status === 'loaded').map(f => f.weight)")
        assert "900" in loaded  # the solid face was fetched and is in use
        assert not problems, "\n".join(problems)
    finally:
        context.close()


SEARCH_FILES = ("searchindex.js", "searchtools.js", "language_data.js")


def test_only_the_search_page_loads_the_search_index(browser, server, site):
    """The theme loads Sphinx's search scripts and the search index on every page for a
    "search as you type" the book leaves off; book/_ext/cagd_assets.py keeps them on search.html."""
    tags = re.compile(r'<script src="[^"]*(?:searchindex|searchtools|language_data)\.js"')
    pages = [p for p in site.rglob("*.html") if site / "_static" not in p.parents]
    with_tags = [str(p.relative_to(site)) for p in pages if tags.search(p.read_text(encoding="utf-8"))]
    assert with_tags == ["search.html"]
    for page_path in (TOC_PAGES[2], "search.html"):
        context, page, problems, _ = _open(browser, f"{server}/{page_path}")
        try:
            requested = page.evaluate("() => performance.getEntriesByType('resource').map(e => e.name)")
            loaded = {name for name in SEARCH_FILES if any(url.split("?")[0].endswith("/" + name) for url in requested)}
            assert loaded == (set(SEARCH_FILES) if page_path == "search.html" else set()), page_path
            assert not problems, "\n".join(problems)
        finally:
            context.close()


def test_search_finds_pages_from_the_search_box_and_marks_the_words(browser, server):
    """Type a word in a chapter's search box (Ctrl+K): search.html lists results; a result
    opens its page with the word marked (sphinx_highlight.js) and no console error."""
    context, page, problems, _ = _open(browser, f"{server}/{TOC_PAGES[1]}")
    try:
        page.keyboard.press("Control+k")
        box = page.locator("#pst-search-dialog input[name=q]")
        box.wait_for(state="visible")
        box.fill("bernstein")
        box.press("Enter")
        page.wait_for_url("**/search.html?q=bernstein*")
        # searchtools.js adds the results one at a time (5 ms apart), then writes its summary
        summary = page.locator("#search-results p.search-summary", has_text="Search finished")
        summary.wait_for(timeout=15000)
        found = int(re.search(r"found (\d+) page", summary.inner_text()).group(1))
        results = page.locator("#search-results ul.search li")
        assert results.count() == found >= 5, (results.count(), found)
        titles = page.eval_on_selector_all("#search-results ul.search li a", "els => els.map(e => e.textContent)")
        assert any("Bernstein" in t for t in titles), titles
        results.first.locator("a").first.click()
        page.wait_for_load_state("load")
        assert "search.html" not in page.url
        page.wait_for_selector("span.highlighted", timeout=5000)
        page.wait_for_timeout(500)
        assert not problems, "\n".join(problems)
    finally:
        context.close()
    context, page, problems, _ = _open(browser, f"{server}/search.html?q=polygon")
    try:
        page.locator("#search-results ul.search li").first.wait_for(timeout=15000)
        assert not problems, "\n".join(problems)
    finally:
        context.close()


def _css_strings(text: str) -> list[str]:
    r"""The characters of each quoted string in a stylesheet ("\f185" is one)."""
    out = []
    for s in re.findall(r'"(?:[^"\\]|\\.)*"|\'(?:[^\'\\]|\\.)*\'', text):
        out.append(re.sub(r"\\([0-9a-fA-F]{1,6})\s?|\\(.)",
                          lambda m: chr(int(m.group(1), 16)) if m.group(1) else m.group(2), s[1:-1]))
    return out


def _icon_rules(css: str) -> dict[str, str]:
    """{class: content} of the stylesheet's Font Awesome icon rules, .fa-NAME:before{content:"..."}."""
    rules = {}
    for selectors, content in re.findall(r'((?:\.fa-[a-z0-9-]+::?before,?)+)\{content:("(?:[^"\\]|\\.)*")\}', css):
        for name in re.findall(r"\.(fa-[a-z0-9-]+)", selectors):
            rules[name] = _css_strings(content)[0]
    return rules


def test_every_icon_the_site_uses_is_in_the_subset_font(site):
    """cagd_assets cuts the Font Awesome fonts down to the icons the built site uses and drops
    the other icons' CSS rules. Found here on their own: the fa-* classes of every built page
    and script, looked up in the theme's original stylesheet, must keep their rule in the built
    one and their glyph in the font the class draws with (solid, regular or brands); every other
    icon codepoint left in the built stylesheets (admonition titles, breadcrumbs, the book
    theme's arrow) must be in one of the fonts."""
    from fontTools.ttLib import TTFont
    import pydata_sphinx_theme

    static = site / "_static"
    fonts = {style: set(TTFont(static / "vendor" / "fontawesome" / "webfonts" / f"fa-{style}.woff2").getBestCmap())
             for style in ("solid-900", "regular-400", "brands-400")}
    original = (Path(pydata_sphinx_theme.__file__).parent / "theme" / "pydata_sphinx_theme" / "static"
                / "styles" / "pydata-sphinx-theme.css").read_text(encoding="utf-8")
    built = (static / "styles" / "pydata-sphinx-theme.css").read_text(encoding="utf-8")
    assert len(built) < len(original) - 50_000  # the unused icons' rules are gone
    icons, built_icons = _icon_rules(original), _icon_rules(built)
    assert len(icons) > 1500 and "fa-sun" in icons
    # each place that names icon classes: a class attribute of a page, a string of a script
    groups = [m for p in site.rglob("*.html") if static not in p.parents
              for m in re.findall(r'class="([^"]*\bfa-[^"]*)"', p.read_text(encoding="utf-8"))]
    groups += [m for p in static.rglob("*.js")
               for m in re.findall(r'"([^"\n]*\bfa-[a-z][^"\n]*)"', p.read_text(encoding="utf-8", errors="ignore"))]
    used, missing = set(), []
    for group in groups:
        classes = set(group.split())
        style = ("brands-400" if classes & {"fa-brands", "fab"} else
                 "regular-400" if classes & {"fa-regular", "far"} else "solid-900")
        for name in classes & set(icons):
            used.add(name)
            if built_icons.get(name) != icons[name]:
                missing.append(f"{name}: no rule in the built stylesheet")
            elif not {ord(c) for c in icons[name]} <= fonts[style]:
                missing.append(f"{name}: {icons[name]!r} not in fa-{style}")
    assert {"fa-sun", "fa-moon", "fa-circle-half-stroke", "fa-magnifying-glass", "fa-bars", "fa-list"} <= used
    # every private-use codepoint left in the built stylesheets (icon rules and the others)
    everywhere = set().union(*fonts.values())
    for css in static.rglob("*.css"):
        for string in _css_strings(css.read_text(encoding="utf-8")):
            missing += [f"{css.name}: U+{ord(c):04X}" for c in string
                        if 0xE000 <= ord(c) <= 0xF8FF and ord(c) not in everywhere]
    assert fonts["solid-900"] >= {0xF05A, 0xF0F3, 0xF071, 0xF107}  # info, bell, warning, angle-down
    assert not missing, "\n".join(missing)
    # the fonts really were cut (0.16 MB for the solid one before)
    assert (static / "vendor" / "fontawesome" / "webfonts" / "fa-solid-900.woff2").stat().st_size < 20_000


def _figure_pages(site) -> list[tuple[str, list[str]]]:
    out = []
    for p in TOC_PAGES:
        ids = re.findall(r'<figure class="cagd-figure" id="fig-([^"]+)"', (site / p).read_text())
        if ids:
            out.append((p, ids))
    return out


def test_every_slider_and_menu_changes_the_figure_to_cagds_values(browser, server, site):
    moved = 0
    for page_path, ids in _figure_pages(site):
        context, page, problems, _ = _open(browser, f"{server}/{page_path}")
        try:
            for fid in ids:
                fig = REGISTRY[fid]()
                for control in fig.controls:
                    before = page.evaluate("p => cagdRead(p)", fid)
                    name = f"{fid}/control/{control.name}"
                    page.evaluate("n => cagdFindView(n).el.scrollIntoView({block: 'center'})", name)
                    if isinstance(control, Slider):
                        handle = page.evaluate_handle(
                            "n => cagdFindView(n).shadow_el.querySelector('.noUi-handle')", name).as_element()
                        at_end = _meant(control, before["controls"][control.name]) >= control.grid[-1]
                        key = "ArrowLeft" if at_end else "ArrowRight"
                        handle.press(key)
                    else:
                        select = page.evaluate_handle(
                            "n => cagdFindView(n).shadow_el.querySelector('select')", name).as_element()
                        options = control.options
                        current = before["controls"][control.name]
                        select.select_option(options[(options.index(current) + 1) % len(options)])
                    page.wait_for_timeout(150)
                    after = page.evaluate("p => cagdRead(p)", fid)
                    where = f"{page_path} {fid} after moving {control.name}"
                    assert after["controls"][control.name] != before["controls"][control.name], where
                    if not _same_expectation(_expected(fig, before), _expected(fig, after)):
                        assert after["sources"] != before["sources"], f"{where}: nothing was redrawn"
                    expected = _expected(fig, after)
                    _assert_shows(fig, after["sources"], expected, where)
                    for source, text in after["readouts"].items():  # the line of text follows too
                        assert html.unescape(text) == expected[source]["text"][0], where
                    moved += 1
            assert not problems, "\n".join(problems)
        finally:
            context.close()
    assert moved >= 10  # Chapter 2 alone has more than ten controls


def _drag_target(fig, moving, index, xy_data, shown):
    """Where to drop dragged point ``index`` (data coordinates) and how to move: free points go
    up or down; a handle goes along its track, a quarter of the way toward the farther end; a
    stop handle (an end tangent, S0.6) to the stop of its slider two stops away."""
    stop_handles = fig.drag.stop_handles
    if stop_handles is not None and moving == stop_handles.source:
        slider = next(c for c in fig.frame_controls if c.name == stop_handles.sliders[index])
        points = shown["sources"][fig.drag.points]
        k = stop_handles.nearest(index, slider.grid, points, xy_data)
        z = np.asarray(points["x"]) + 1j * np.asarray(points["y"])
        stops = stop_handles.track(index, slider.grid) @ z
        plot = fig.layout.select_one({"name": f"{fig.id}/drag-plot"})
        (x0, x1), (y0, y1) = (plot.x_range.start, plot.x_range.end), (plot.y_range.start, plot.y_range.end)
        inside = [j for j in sorted(range(len(stops)), key=lambda j: (abs(abs(j - k) - 2), j))
                  if j != k and x0 + 0.05 < stops[j].real < x1 - 0.05 and y0 + 0.05 < stops[j].imag < y1 - 0.05]
        assert inside, f"{fig.id}: no other stop of handle {index} lies in the plot"
        return np.array([stops[inside[0]].real, stops[inside[0]].imag])
    handles = fig.drag.handles
    if handles is None or moving != handles.source:
        return None
    track = handles.tracks[index]
    k = int(np.argmin(((track - xy_data) ** 2).sum(axis=1)))
    far = 0 if k > len(track) // 2 else len(track) - 1
    return track[k + (far - k) // 4]


def test_every_draggable_point_moves_the_figure_to_cagds_values(browser, server, site):
    dragged = 0
    for page_path, ids in _figure_pages(site):
        context, page, problems, _ = _open(browser, f"{server}/{page_path}")
        try:
            for fid in ids:
                fig = REGISTRY[fid]()
                if fig.drag is None or not fig.drag.tool:  # (points set by column sliders only)
                    continue
                # the reader drags the points, or the handles that set one of their columns; in a
                # 3-D view, the projected net points ("screen/points"), which lift the world heights
                in_3d = getattr(fig, "view", None) is not None
                first = fig.drag.points if fig.drag.handles is None else fig.drag.handles.source
                if in_3d:
                    first = "screen/points"
                n_points = len(fig.sources[fig.drag.points if in_3d else first].data["x"])
                moves = [(first, i) for i in range(n_points)]
                if fig.drag.stop_handles is not None:  # the end tangents of S0.6, beside its points
                    h = fig.drag.stop_handles
                    moves += [(h.source, i) for i in range(len(h.sliders))]
                page.evaluate("n => cagdFindView(n).el.scrollIntoView({block: 'center'})", f"{fid}/drag-plot")
                for moving, index in moves:
                    before = page.evaluate("p => cagdRead(p)", fid)
                    to_screen = """([fid, x, y]) => {
                        const v = cagdFindView(fid + '/drag-plot');
                        const r = v.canvas_view.el.getBoundingClientRect();
                        return [r.left + v.frame.x_scale.compute(x), r.top + v.frame.y_scale.compute(y)]; }"""
                    here = [before["sources"][moving]["x"][index], before["sources"][moving]["y"][index]]
                    xy = page.evaluate(to_screen, [fid, *here])
                    target = _drag_target(fig, moving, index, np.array(here), before)
                    if in_3d:  # straight up or down on the screen: the height changes
                        direction = 1 if index % 2 else -1
                        path = [(xy[0], xy[1] + direction * 20), (xy[0], xy[1] + direction * 45)]
                    elif target is None:
                        direction = 1 if index % 2 else -1
                        path = [(xy[0] + 4, xy[1] + direction * 20), (xy[0] + 8, xy[1] + direction * 45)]
                    else:
                        end = page.evaluate(to_screen, [fid, *map(float, target)])
                        path = [((xy[0] + end[0]) / 2, (xy[1] + end[1]) / 2), tuple(end)]
                    page.mouse.move(*xy)
                    page.mouse.down()
                    # BokehJS starts a drag only after a move of more than 5 px within 300 ms of the
                    # press: the first move goes 10 px in one event, even on a loaded machine
                    step = np.subtract(path[0], xy)
                    if np.linalg.norm(step) > 0:
                        page.mouse.move(*(np.add(xy, 10 * step / np.linalg.norm(step))))
                    for point in path:
                        page.mouse.move(*point, steps=4)
                    # while the pointer is still down, the figure already follows it
                    during = page.evaluate("p => cagdRead(p)", fid)
                    expected_during = _expected(fig, during)
                    if fig.drag.handles is not None:  # a handle snaps to its stop only when released
                        expected_during.pop(fig.drag.handles.source)
                    if fig.drag.stop_handles is not None and moving == fig.drag.stop_handles.source:
                        expected_during.pop(moving)  # held by the pointer until released
                    _assert_shows(fig, during["sources"], expected_during, f"{fid} point {index} while dragging")
                    page.mouse.up()
                    page.wait_for_timeout(150)
                    after = page.evaluate("p => cagdRead(p)", fid)
                    where = f"{page_path} {fid} after dragging point {index} of {moving}"
                    moved_before, moved_after = before["sources"][moving], after["sources"][moving]
                    assert (moved_after["x"][index], moved_after["y"][index]) != tuple(here), where
                    points_before = before["sources"][fig.drag.points]
                    points_after = after["sources"][fig.drag.points]
                    for column in fig.drag.pinned:
                        assert points_after[column] == points_before[column], f"{where}: {column} must stay put"
                    if in_3d:  # the dragged point's world height changed, and only its height
                        changed = [i for i, (a, b) in enumerate(zip(points_before["z"], points_after["z"])) if a != b]
                        assert changed == [index], f"{where}: heights changed at {changed}"
                    if fig.drag.handles is not None and moving == fig.drag.handles.source:
                        stops = fig.drag.handles.tracks[index]  # the handle sits on a stop of its track
                        assert np.min(np.abs(stops - [moved_after["x"][index], moved_after["y"][index]])
                                      .sum(axis=1)) < 1e-12, where
                    if target is not None and fig.drag.stop_handles is not None:  # its slider moved there
                        name = fig.drag.stop_handles.sliders[index]
                        assert after["controls"][name] != before["controls"][name], where
                        np.testing.assert_allclose([moved_after["x"][index], moved_after["y"][index]], target,
                                                   atol=1e-9, err_msg=where)
                    _assert_shows(fig, after["sources"], _expected(fig, after), where)
                    dragged += 1
            assert not problems, "\n".join(problems)
        finally:
            context.close()
    assert dragged >= 9  # the quartic's 5 and the Hermite cubic's 4 points


def test_every_draggable_point_also_moves_from_the_keyboard(browser, server, site):
    """cagd-a11y.js: under each plot with draggable points, a panel chooses a point and moves it
    with buttons pressed from the keyboard; the figure then shows what cagd computes."""
    moved = 0
    for page_path, ids in _figure_pages(site):
        context, page, problems, _ = _open(browser, f"{server}/{page_path}")
        try:
            for fid in ids:
                fig = REGISTRY[fid]()
                panels = page.locator(f'figure[id="fig-{fid}"] .cagd-keys')
                if fig.drag is None or not fig.drag.tool:
                    assert panels.count() == 0, fid
                    continue
                panels.first.wait_for(timeout=10000)
                for p in range(panels.count()):
                    panel = panels.nth(p)
                    source = panel.get_attribute("data-source").removeprefix(fid + "/")
                    options = panel.locator("option").count()
                    for index in sorted({0, options - 1}):
                        before = page.evaluate("p => cagdRead(p)", fid)
                        panel.locator("select").select_option(str(index))
                        for direction in ("up", "right"):
                            panel.locator(f'button[data-direction="{direction}"]').press("Enter")
                            page.wait_for_function("el => !el.dataset.busy", arg=panel.element_handle(),
                                                   timeout=10000)
                            after = page.evaluate("p => cagdRead(p)", fid)
                            if after["sources"][source] != before["sources"][source]:
                                break
                        where = f"{page_path} {fid}: point {index} of {source} from the keyboard"
                        was, now = before["sources"][source], after["sources"][source]
                        assert (now["x"][index], now["y"][index]) != (was["x"][index], was["y"][index]), where
                        for column in fig.drag.pinned:
                            assert (after["sources"][fig.drag.points][column]
                                    == before["sources"][fig.drag.points][column]), where
                        _assert_shows(fig, after["sources"], _expected(fig, after), where)
                        moved += 1
            assert not problems, "\n".join(problems)
        finally:
            context.close()
    assert moved >= 9


CLAIM_DIV = re.compile(r'<div class="proof (theorem|lemma|corollary|proposition|example|algorithm|remark)'
                       r' admonition" id="([^"]+)"')


def test_every_labelled_claim_in_the_site_carries_its_checked_mark(site):
    """book/_ext/cagd_checked.py: each theorem, example… of a page ends with the tests checking it."""
    claims = 0
    for page in TOC_PAGES:
        text = (site / page).read_text(encoding="utf-8")
        for m in CLAIM_DIV.finditer(text):
            claims += 1
            mark = re.search(rf'<details class="cagd-checked" data-label="{re.escape(m.group(2))}">'
                             r'<summary>.*?Checked by (\d+) tests?</summary><ul>(.*?)</ul>', text[m.end():])
            assert mark, f"{page}: {m.group(2)} has no checked mark"
            assert int(mark.group(1)) == mark.group(2).count("<li>") >= 1
    assert claims > 90


def test_figures_are_numbered_per_chapter_and_prose_links_reach_them(site):
    """book/_ext/cagd_figures.py: Figure c.1, c.2, … in page order, c the chapter's number."""
    figures = 0
    for page in TOC_PAGES:
        text = (site / page).read_text(encoding="utf-8")
        ids = re.findall(r'<figure class="cagd-figure" id="fig-([^"]+)"', text)
        numbers = re.findall(r'<span class="cagd-figure-number" data-figure-id="([^"]+)">Figure ([\d.]+)</span>', text)
        assert "cagd-figure-id" not in text, page
        assert [i for i, _ in numbers] == ids, page
        if ids:
            chapter = re.search(r'<h1><span class="section-number">(\d+)\. </span>', text).group(1)
            assert [n for _, n in numbers] == [f"{chapter}.{k}" for k in range(1, len(ids) + 1)], page
        figures += len(ids)
        for href, label in re.findall(r'<a class="cagd-figref reference internal" href="([^"]*)">Figure ([\d.]+)</a>', text):
            target_page, fig_id = href.split("#fig-")
            target = (site / Path(page).parent / target_page) if target_page else site / page
            assert re.search(rf'data-figure-id="{re.escape(fig_id)}">Figure {re.escape(label)}<',
                             target.read_text(encoding="utf-8")), (page, href)
    assert figures > 50


def test_every_chapter_with_code_offers_its_notebook_and_says_how_to_run_it(site):
    """book/_ext/cagd_notebooks.py: a note under the title links to the .ipynb and the .md."""
    import nbformat

    chapters = 0
    for page in TOC_PAGES:
        source = ROOT / page.replace(".html", ".md")
        code = re.findall(r"^```\{code-cell\} ipython3\n(.*?)^```", source.read_text(encoding="utf-8"), re.S | re.M)
        text = (site / page).read_text(encoding="utf-8")
        if not code:
            assert "cagd-live-note" not in text, page
            continue
        chapters += 1
        note = re.search(r'<aside class="cagd-live-note".*?</aside>', text, re.S).group(0)
        assert "jupyter lab" in note and "make install" in note
        links = re.findall(r'href="([^"]+)" download', note)
        assert [Path(link).suffix for link in links] == [".ipynb", ".md"]
        ipynb, md = (site / Path(page).parent / link for link in links)
        assert md.read_text(encoding="utf-8") == source.read_text(encoding="utf-8")
        notebook = nbformat.read(ipynb, as_version=4)
        nbformat.validate(notebook)
        cells = [c for c in notebook.cells if c.cell_type == "code"]
        # the same code, cell by cell (metadata lines such as ":tags:" are not code)
        strip = lambda s: "\n".join(l for l in s.splitlines() if not l.startswith(":")).strip()  # noqa: E731
        assert [c.source.strip() for c in cells] == [strip(c) for c in code]
        assert all(not c.outputs for c in cells)
        assert "setup()" in cells[0].source
    assert chapters >= 7


def test_every_formula_is_typeset_with_the_packages_the_book_loads(browser, server):
    """book/_ext/cagd_assets.py loads only some MathJax components: no page may then show a
    TeX error or an undefined macro (MathJax marks both in the formula)."""
    found, formulas = [], 0
    for page_path in TOC_PAGES:
        context, page, problems, _ = _open(browser, f"{server}/{page_path}")
        try:
            page.evaluate("async () => { if (window.MathJax && MathJax.startup) await MathJax.startup.promise; }")
            # each formula's internal MathML: a TeX error is an <merror>, an undefined macro
            # (package noundefined) a red <mtext>; the rendered CHTML draws glyphs from CSS
            result = page.evaluate("""() => {
                const bad = [], items = window.MathJax && MathJax.startup && MathJax.startup.document
                                        ? [...MathJax.startup.document.math] : [];
                for (const item of items)
                    if (/<merror|mathcolor="red"/.test(MathJax.startup.toMML(item.root))) bad.push(item.math);
                const untypeset = [...document.querySelectorAll('.math')].filter(e => !e.querySelector('mjx-container'));
                return {formulas: items.length, bad: bad, untypeset: untypeset.length}; }""")
            formulas += result["formulas"]
            found += [f"{page_path}: {k} {v}" for k, v in result.items() if k != "formulas" and v]
            assert not problems, "\n".join(problems)
        finally:
            context.close()
    assert not found, "\n".join(found)
    assert formulas > 3000
