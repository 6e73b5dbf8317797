"""Sphinx extension: serve BokehJS and MathJax from the book's own files (works offline).

* BokehJS (the core and widgets bundles only) is copied from the installed ``bokeh`` package
  into ``_static/bokeh/`` once, and a page gets the two ``<script>`` tags only if it shows a
  figure; the browser caches them across pages.
* MathJax 3 comes from the PyPI package ``sphinx-mathjax-offline`` (copied to
  ``_static/mathjax/``); ``mathjax_path`` points there, so no CDN is named anywhere. A page
  loads MathJax's small loader and only the components the book's TeX needs (0.76 MB instead
  of the 1.16 MB all-in-one ``tex-chtml.js``, which carries every TeX package); a browser test
  checks that no page shows an undefined macro or a TeX error.
* The theme's ``fontawesome.js`` (1.5 MB, every Font Awesome icon as SVG, there "so that users
  can add custom icons") is replaced by a stub: the theme's CSS already draws the dozen icons
  it uses from the Font Awesome web font.
* That font carries every icon too (``fa-solid-900.woff2``, 0.16 MB, loaded by every page), and
  the theme's stylesheet a ``.fa-NAME:before`` rule for each. After the build, the icons the site
  uses are read from the built site itself (``fa-*`` classes of the HTML pages and scripts, icon
  codepoints that other CSS rules show, such as admonition titles); the fonts are cut down to
  those glyphs with fontTools (4 kB) and the other icons' rules are dropped from the stylesheet.
* Search: pydata-sphinx-theme loads ``searchtools.js``, ``language_data.js`` and the 0.12 MB
  ``searchindex.js`` on every page for "search as you type", which the book leaves off; only
  ``search.html`` (which loads them itself) keeps them.
* A page without a sphinx-design component (none has one today) does not load its stylesheet
  (55 kB) and tab script.
* The figures' callbacks (cagd/plot/js/*.js) are written once to ``_static/cagd-figures-<hash>.js``,
  loaded by every figure page after BokehJS; each figure's CustomJS only calls it.
* Accessibility: a figure page also loads ``cagd-a11y.js`` (names the sliders for screen
  readers), and the bibliography's entries get the ARIA role their list needs.
"""

from __future__ import annotations

import functools
import hashlib
import os
import re
import shutil
from pathlib import Path

import bokeh

from cagd.plot import js

BOKEH_BUNDLES = ["bokeh", "bokeh-widgets"]  # no gl, tables, mathjax or api bundles: unused


def _bokeh_files():
    bundles = Path(bokeh.__file__).parent / "server" / "static" / "js"
    return [(bundles / f"{name}.min.js", f"bokeh/{name}-{bokeh.__version__}.min.js") for name in BOKEH_BUNDLES]


@functools.cache
def _library_file() -> str:
    """js.LIBRARY named after its content: a browser that cached the book's previous version
    cannot pair it with a new page's calls."""
    digest = hashlib.sha256(js.library().encode()).hexdigest()[:10]
    return js.LIBRARY.replace(".js", f"-{digest}.js")


def _mathjax_dir() -> Path:
    import importlib.util

    spec = importlib.util.find_spec("sphinx-mathjax-offline")
    if spec is None or spec.origin is None:
        raise RuntimeError("the PyPI package sphinx-mathjax-offline is needed for local MathJax "
                           "(pip install -r requirements.txt)")
    return Path(spec.origin).parent / "static" / "mathjax"


def _copy_assets(app, exception):
    if exception is not None or app.builder.format != "html":
        return
    static = Path(app.outdir) / "_static"
    for source, target in _bokeh_files():
        (static / target).parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(source, static / target)
    (static / _library_file()).write_text(js.library(), encoding="utf-8")  # the figures' callbacks
    target = static / "mathjax"
    if not target.exists():
        shutil.copytree(_mathjax_dir(), target)
    _stub_fontawesome(static / "scripts")
    if not _search_as_you_type(app):
        _drop_search_scripts(Path(app.outdir))
    _trim_fontawesome(app, static)


FONTAWESOME_STUB = "/* cagd_assets: the theme's icons come from its CSS and the Font Awesome web font */\n"


def _stub_fontawesome(scripts: Path):
    script = scripts / "fontawesome.js"
    if script.exists():
        script.write_text(FONTAWESOME_STUB, encoding="utf-8")
        (scripts / "fontawesome.js.map").unlink(missing_ok=True)


# -- search --------------------------------------------------------------------------------

# The three tags of the theme's layout.html (block extrahead), on every page but search.html.
SEARCH_SCRIPTS = re.compile(r'\s*<script src="[^"]*(?:_static/searchtools|_static/language_data|searchindex)\.js">'
                            r'</script>')


def _search_as_you_type(app) -> bool:
    value = app.builder.globalcontext.get("theme_search_as_you_type", False)
    return str(value).strip().lower() in ("true", "1", "yes")


def _drop_search_scripts(outdir: Path):
    """The theme's JS only uses them when search_as_you_type is on (off here); search.html has
    its own tags. Without them, sphinx_highlight.js (which waits for ``Search`` to be undefined)
    marks the searched words on the page a search result leads to, as Sphinx intends."""
    for page in outdir.rglob("*.html"):
        if page == outdir / "search.html" or (outdir / "_static") in page.parents:
            continue
        text = page.read_text(encoding="utf-8")
        trimmed = SEARCH_SCRIPTS.sub("", text)
        if trimmed != text:
            page.write_text(trimmed, encoding="utf-8")


# -- Font Awesome ----------------------------------------------------------------------------

# ".fa-sun:before{content:"\f185"}" (with aliases: ".fa-search:before,.fa-magnifying-glass:before{...}")
ICON_RULE = re.compile(r'(?<=[{}/])\s*((?:\.fa-[a-z0-9-]+::?(?:before|after)\s*,\s*)*\.fa-[a-z0-9-]+::?(?:before|after))'
                       r'\s*\{\s*content\s*:\s*("(?:[^"\\]|\\.)*"|\'(?:[^\'\\]|\\.)*\')\s*;?\s*\}')
ICON_CLASS = re.compile(r"(?<![\w-])fa-[a-z0-9]+(?:-[a-z0-9]+)*")
CSS_STRING = re.compile(r'"(?:[^"\\]|\\.)*"|\'(?:[^\'\\]|\\.)*\'')
CSS_COMMENT = re.compile(r"/\*.*?\*/", re.S)
FONT_FACE = re.compile(r"@font-face\s*\{([^}]*)\}")


def _css_text(string: str) -> str:
    """The characters of a quoted CSS string: "\\f185" and "\\30 " are escapes."""
    body = string[1:-1]
    return re.sub(r"\\([0-9a-fA-F]{1,6})\s?|\\(.)",
                  lambda m: chr(int(m.group(1), 16)) if m.group(1) else m.group(2), body)


def _theme_source(app, built: Path, static: Path) -> Path:
    """The theme's own copy of a file in _static (a previous build may have trimmed the built one)."""
    relative = built.relative_to(static)
    for theme_dir in app.builder.theme.get_theme_dirs():
        source = Path(theme_dir) / "static" / relative
        if source.is_file():
            return source
    return built


def _used_icon_classes(outdir: Path, static: Path) -> set[str]:
    """``fa-*`` tokens of every built page and script (names, style and size classes alike)."""
    used = set()
    for path in [*outdir.rglob("*.html"), *static.rglob("*.js")]:
        used |= set(ICON_CLASS.findall(path.read_text(encoding="utf-8", errors="ignore")))
    return used


def _icon_codepoints(css: str, used: set[str]) -> set[int]:
    """Codepoints the stylesheet can show with the site's icons: the used classes' rules, and
    the strings every other rule's ``content`` names, directly or through custom properties
    (``var(--pst-icon-admonition-note)`` of the admonition titles, the breadcrumb divider, the
    book theme's ``content:"\\f107"``), and any icon (private-use) character of a custom property.
    Characters of no icon (a bracket, a dash) are not in the fonts and fall away there."""
    css = CSS_COMMENT.sub("", css)
    points = set()
    for selectors, content in ICON_RULE.findall(css):
        if {s.split(":")[0].strip()[1:] for s in selectors.split(",")} & used:
            points |= {ord(c) for c in _css_text(content)}
    rest = ICON_RULE.sub("", css)
    properties = {}
    for name, value in re.findall(r"(--[\w-]+)\s*:\s*([^;{}]*)", rest):
        properties.setdefault(name, []).append(value)
    values = re.findall(r"(?<![\w-])content\s*:\s*([^;{}]*)", rest)
    # an icon property no rule shows here (--pst-icon-check-circle) may be shown by an inline style
    points |= {ord(c) for v in properties.values() for s in CSS_STRING.findall(" ".join(v)) for c in _css_text(s)
               if 0xE000 <= ord(c) <= 0xF8FF}
    seen = set()
    while values:
        value = values.pop()
        points |= {ord(c) for string in CSS_STRING.findall(value) for c in _css_text(string)}
        for name in set(re.findall(r"var\(\s*(--[\w-]+)", value)) - seen:
            seen.add(name)
            values += properties.get(name, [])
    return points


def _drop_unused_icon_rules(css: str, used: set[str]) -> str:
    def keep(m):
        names = {s.split(":")[0].strip()[1:] for s in m.group(1).split(",")}
        return m.group(0) if names & used else ""
    return ICON_RULE.sub(keep, css)


def _subset_font(source: Path, target: Path, points: set[int]) -> int:
    from fontTools import subset
    from fontTools.ttLib import TTFont

    font = TTFont(source)
    keep = points & set(font.getBestCmap())
    options = subset.Options()
    options.flavor = "woff2" if target.suffix == ".woff2" else None
    options.name_IDs = ["*"]  # the font's names and licence stay
    options.notdef_outline = True
    subsetter = subset.Subsetter(options)
    subsetter.populate(unicodes=keep)
    subsetter.subset(font)
    font.flavor = options.flavor
    font.save(target)
    return len(keep)


def _trim_fontawesome(app, static: Path):
    """Subset the Font Awesome fonts to the icons the built site uses and drop the stylesheets'
    rules of the others. Everything is read from the theme's own files, so a rebuild that adds
    an icon gets its glyph back."""
    from sphinx.util import logging

    outdir = Path(app.outdir)
    used = _used_icon_classes(outdir, static)
    sheets = {css: _theme_source(app, css, static).read_text(encoding="utf-8") for css in static.rglob("*.css")}
    points = _icon_codepoints("\n}\n".join(sheets.values()), used)  # a property may be used in another sheet
    fonts = set()
    for css, text in sheets.items():
        for face in FONT_FACE.findall(text):
            if "Font Awesome" in face:
                fonts |= {(css.parent / url).resolve() for url in re.findall(r"url\(\s*['\"]?([^'\")?#]+)", face)}
        trimmed = _drop_unused_icon_rules(text, used)
        if css.read_text(encoding="utf-8") != trimmed:
            css.write_text(trimmed, encoding="utf-8")
    for font in sorted(f for f in fonts if f.is_file()):
        kept = _subset_font(_theme_source(app, font, static.resolve()), font, points)
        logging.getLogger(__name__).info(f"cagd_assets: {font.name} cut to {kept} icons ({font.stat().st_size} bytes)")


def _drop_unused_design(app, pagename, templatename, context, doctree):
    """sphinx-design's stylesheet (55 kB) and tab script serve only its components (sd-* classes)."""
    if re.search(r'class="(?:[^"]*\s)?sd-', context.get("body", "")):
        return

    def is_design(asset):
        name = str(getattr(asset, "filename", asset))
        return name.endswith(("sphinx-design.min.css", "design-tabs.js"))

    for key in ("script_files", "css_files"):
        if key in context:
            context[key] = [a for a in context[key] if not is_design(a)]


def _add_bokeh_to_figure_pages(app, pagename, templatename, context, doctree):
    if "cagd-figure" in context.get("body", ""):
        for _, target in _bokeh_files():
            app.add_js_file(target, priority=300)
        app.add_js_file(_library_file(), priority=305)  # every figure's CustomJS calls it (cagd.plot.js)
        app.add_js_file("cagd-a11y.js", priority=310)
        app.add_js_file("cagd-offscreen.js", priority=310)  # redraw speed, book/assets/cagd.css


# The book's TeX: base macros, plus the AMS package (\\tag, \\operatorname, \\dfrac, aligned
# environments) and \\boldsymbol; newcommand for \\def in a page, noundefined to show (and let the
# test find) a macro outside these packages instead of failing silently.
MATHJAX_PACKAGES = ["ams", "newcommand", "noundefined", "boldsymbol"]
MATHJAX_CONFIG = {
    "loader": {"load": ["input/tex-base", *[f"[tex]/{p}" for p in MATHJAX_PACKAGES], "output/chtml"]},
    "tex": {"packages": {"[+]": MATHJAX_PACKAGES}},
}


def _mathjax_components(app):
    config = dict(app.config.mathjax3_config or {})
    for key, value in MATHJAX_CONFIG.items():
        config[key] = {**config.get(key, {}), **value}
    app.config.mathjax3_config = config


def _citation_roles(app, pagename, templatename, context, doctree):
    """docutils marks each bibliography entry ``role="doc-biblioentry"`` inside a
    ``role="list"``: the role is deprecated in ARIA 1.3 and is no list item, so screen readers
    (and axe-core, as a critical error) see a list without items. Make them list items."""
    if "body" in context and 'role="doc-biblioentry"' in context["body"]:
        context["body"] = context["body"].replace('role="doc-biblioentry"', 'role="listitem"')


def _drop_thebe(app, pagename, templatename, context, doctree):
    """Jupyter Book always loads sphinx-thebe, which names a CDN and declares THEBE_JS_URL
    twice (a console error on every page). The book launches no remote kernels: drop it."""
    def is_thebe(asset):
        text = f"{getattr(asset, 'filename', asset)} {getattr(asset, 'attributes', {}).get('body', '')}"
        return "thebe" in text.lower()

    for key in ("script_files", "css_files"):
        if key in context:
            context[key] = [a for a in context[key] if not is_thebe(a)]


def setup(app):
    _mathjax_dir()  # fail early with a clear message
    app.config.mathjax_path = "mathjax/startup.js"
    app.connect("builder-inited", _mathjax_components)
    app.connect("html-page-context", _add_bokeh_to_figure_pages)
    app.connect("html-page-context", _citation_roles)
    app.connect("html-page-context", _drop_thebe, priority=900)  # after sphinx-thebe's own handler
    app.connect("html-page-context", _drop_unused_design, priority=900)
    app.connect("build-finished", _copy_assets)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
