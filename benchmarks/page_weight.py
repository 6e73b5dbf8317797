"""Page weight of the built book on a cold load, per page (a measurement, not a test).

Serves _build/html on 127.0.0.1, opens each page of _toc.yml in a fresh headless Chromium
context (empty cache) and adds up the bytes of every response, by kind; then the same gzip-compressed
(as a static host serves text), cold and warm (the files shared with another page cached).
Run after `make book`:

    .venv/bin/python benchmarks/page_weight.py [SITE_DIR]
"""

from __future__ import annotations

import functools
import gzip
import http.server
import sys
import threading
from collections import defaultdict
from pathlib import Path
from urllib.parse import unquote, urlsplit

import yaml
from playwright.sync_api import sync_playwright

ROOT = Path(__file__).resolve().parents[1]
ARGS = ["--no-sandbox", "--disable-gpu", "--disable-background-networking", "--disable-component-update"]


def pages() -> list[str]:
    toc = yaml.safe_load((ROOT / "_toc.yml").read_text())
    out = [toc["root"]]
    for part in toc.get("parts", []):
        out += [c["file"] for c in part.get("chapters", [])]
    return [p + ".html" for p in out]


def kind(url: str) -> str:
    if "/bokeh/" in url:
        return "BokehJS"
    if "/mathjax/" in url:
        return "MathJax"
    if url.endswith(".html") or url.rstrip("/").count("/") <= 2:
        return "HTML"
    return "theme"


def _gzip_size(path: Path, cache: dict) -> int:
    """The file's size gzip-compressed at level 6, as a static host compresses text."""
    if path not in cache:
        cache[path] = len(gzip.compress(path.read_bytes(), 6)) if path.is_file() else 0
    return cache[path]


def _requests(browser, base: str, site: Path, page_path: str) -> dict:
    """{local file: (kind, raw bytes)} of every file a cold load of the page requests."""
    context = browser.new_context()
    page = context.new_page()
    files = {}

    def on_response(response):
        path = urlsplit(response.url).path
        local = site / unquote(path).lstrip("/")
        if local.is_dir():
            local = local / "index.html"
        # the server sends Content-Length for every file; bodies may be gone by now
        files[local] = (kind(response.url), int(response.headers.get("content-length", 0)))

    page.on("response", on_response)
    page.goto(f"{base}/{page_path}", wait_until="networkidle")
    # MathJax fetches its components and fonts while it typesets, which on a page with many
    # figures starts late (its loader is deferred): wait until it is done
    page.wait_for_function("() => !document.querySelector('script[src*=\"mathjax\"]') "
                           "|| (window.MathJax && MathJax.startup && MathJax.startup.promise)", timeout=60000)
    page.evaluate("async () => { if (window.MathJax && MathJax.startup) await MathJax.startup.promise; }")
    # the page draws what is off the screen only when it scrolls into view (book/assets/cagd.css),
    # and fonts are fetched when text needs them: read to the end, as a reader does
    height = page.evaluate("() => document.documentElement.scrollHeight")
    for y in range(0, height + 900, 600):
        page.evaluate("y => window.scrollTo(0, y)", y)
        page.wait_for_timeout(30)
    page.wait_for_load_state("networkidle")
    page.wait_for_timeout(1000)
    context.close()
    return files


def main(site: Path):
    class Quiet(http.server.SimpleHTTPRequestHandler):
        def log_message(self, *args):
            pass

    handler = functools.partial(Quiet, directory=str(site))
    httpd = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    threading.Thread(target=httpd.serve_forever, daemon=True).start()
    base = f"http://127.0.0.1:{httpd.server_address[1]}"
    kinds = ["HTML", "BokehJS", "MathJax", "theme"]
    with sync_playwright() as p:
        browser = p.chromium.launch(executable_path="/usr/bin/chromium", args=ARGS)
        loads = {page_path: _requests(browser, base, site, page_path) for page_path in pages()}
        browser.close()
    httpd.shutdown()
    # warm: a reader who has opened another page has the files it shares with this one cached
    seen = defaultdict(int)
    for files in loads.values():
        for f in files:
            seen[f] += 1
    zipped = {}
    print(f"{'page':30} {'files':>5} " + " ".join(f"{k:>8}" for k in kinds)
          + f" {'cold raw':>9} {'cold gz':>8} {'warm raw':>9} {'warm gz':>8}")
    for page_path, files in loads.items():
        by_kind = defaultdict(int)
        for k, raw in files.values():
            by_kind[k] += raw
        cold_raw = sum(raw for _, raw in files.values())
        cold_gz = sum(_gzip_size(f, zipped) for f in files)
        own = [f for f in files if seen[f] == 1]
        warm_raw = sum(files[f][1] for f in own)
        warm_gz = sum(_gzip_size(f, zipped) for f in own)
        print(f"{page_path:30} {len(files):5d} " + " ".join(f"{by_kind[k] / 1e6:7.2f}M" for k in kinds)
              + f" {cold_raw / 1e6:8.2f}M {cold_gz / 1e6:7.2f}M {warm_raw / 1e6:8.2f}M {warm_gz / 1e6:7.2f}M")
    print("raw: bytes as served by python's http.server (no compression); gz: each file gzip -6, as a static host "
          "compresses; cold: empty cache; warm: the files this page shares with another page are cached; "
          "MB = 10^6 bytes. Goal (issue 12): cold <= 4 MB raw and <= 1.2 MB gz, warm <= 0.4 MB gz.")


if __name__ == "__main__":
    main(Path(sys.argv[1]) if len(sys.argv) > 1 else ROOT / "_build" / "html")
