"""The printable edition: one PDF of the whole book, printed by the installed Chromium.

Serves the built site (``_build/html``, from ``make book``) on 127.0.0.1, opens every page of
``_toc.yml`` in headless Chromium with the print stylesheet, waits until the figures are drawn
(in their default state) and the mathematics is typeset, prints each page to PDF and binds the
pages into one file with a bookmark per chapter. Nothing is downloaded.

    .venv/bin/python tools/print_book.py [SITE_DIR] [OUT_PDF]      # what `make pdf` runs
"""

from __future__ import annotations

import functools
import html
import http.server
import io
import re
import sys
import threading
import time
from pathlib import Path

import yaml

ROOT = Path(__file__).resolve().parents[1]
CHROMIUM = "/usr/bin/chromium"
ARGS = ["--no-sandbox", "--disable-gpu", "--disable-background-networking", "--disable-component-update"]
OUT = ROOT / "_build" / "pdf" / "from-bernstein-to-bezier.pdf"
PAPER = {"format": "A4", "margin": {"top": "16mm", "bottom": "16mm", "left": "14mm", "right": "14mm"}}
FOOTER = ('<div style="font-size:8px;width:100%;text-align:center;color:#555">'
          '{title} · <span class="pageNumber"></span></div>')


def toc_pages() -> list[str]:
    toc = yaml.safe_load((ROOT / "_toc.yml").read_text())
    pages = [toc["root"]]
    for part in toc.get("parts", []):
        pages += [chapter["file"] for chapter in part.get("chapters", [])]
    return [p + ".html" for p in pages]


class _Quiet(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args):
        pass


def _serve(site: Path):
    handler = functools.partial(_Quiet, directory=str(site))
    httpd = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    threading.Thread(target=httpd.serve_forever, daemon=True).start()
    return httpd, f"http://127.0.0.1:{httpd.server_address[1]}"


def _title(page) -> str:
    return page.evaluate("() => (document.querySelector('h1') || {}).innerText || document.title").strip("#¶ \n")


def _print_page(browser, url: str):
    """One page as PDF bytes, with its title; figures drawn and MathJax done first."""
    context = browser.new_context(viewport={"width": 760, "height": 1000})
    page = context.new_page()
    page.emulate_media(media="print")
    page.goto(url, wait_until="load")
    figures = page.locator("figure.cagd-figure").count()
    if figures:
        page.wait_for_function("n => window.Bokeh && Bokeh.documents.length >= n", arg=figures, timeout=60000)
    # MathJax (loaded before the load event) typesets asynchronously: wait for its promise
    page.evaluate("async () => { if (window.MathJax && MathJax.startup) await MathJax.startup.promise; }")
    page.wait_for_timeout(800)  # the last Bokeh paint after the print layout settled
    title = _title(page)
    pdf = page.pdf(**PAPER, print_background=True, display_header_footer=True,
                   header_template="<div></div>", footer_template=FOOTER.format(title=html.escape(title)))
    context.close()
    return title, figures, pdf


def print_book(site: Path = ROOT / "_build" / "html", out: Path = OUT, browser=None) -> Path:
    """Print the built ``site`` into ``out``; with ``browser`` (a Playwright Chromium already
    running, as in the tests) use it, else launch the installed Chromium."""
    from pypdf import PdfReader, PdfWriter

    if not (site / "index.html").exists():
        sys.exit(f"{site} has no built book: run `make book` first")
    if browser is None:
        from playwright.sync_api import sync_playwright

        if not Path(CHROMIUM).exists():
            sys.exit(f"{CHROMIUM} is missing: `make chromium` installs Debian's chromium")
        with sync_playwright() as p:
            launched = p.chromium.launch(executable_path=CHROMIUM, args=ARGS)
            try:
                return print_book(site, out, launched)
            finally:
                launched.close()
    httpd, base = _serve(site)
    writer = PdfWriter()
    try:
        for name in toc_pages():
            start = time.perf_counter()
            title, figures, pdf = _print_page(browser, f"{base}/{name}")
            first = len(writer.pages)
            writer.append(PdfReader(io.BytesIO(pdf)))
            writer.add_outline_item(title=re.sub(r"\s+", " ", title), page_number=first)
            print(f"  printed {name:32s} {len(writer.pages) - first:3d} pages, {figures:2d} figures"
                  f"  ({time.perf_counter() - start:.1f} s)", flush=True)
    finally:
        httpd.shutdown()
    writer.add_metadata({"/Title": "From Bernstein to Bézier", "/Creator": "tools/print_book.py (Chromium)"})
    out.parent.mkdir(parents=True, exist_ok=True)
    with out.open("wb") as f:
        writer.write(f)
    print(f"==> {out} ({len(writer.pages)} pages)")
    return out


if __name__ == "__main__":
    args = [Path(a) for a in sys.argv[1:]]
    print_book(*args)
