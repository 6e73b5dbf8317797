"""Redraw speed of the static figures in headless Chromium (a measurement, not a test).

For every slider of every page: its handle gets a ``keydown`` (ArrowRight five times, then
ArrowLeft five times, so it stays in range), and the time runs until two animation frames later
(the repainted frame). For every plot with draggable points: the keyboard panel's "up" and
"down" buttons are pressed (the same data path as a mouse drag: the points change, js/drag.js
recomputes), timed the same way, each figure scrolled into view first. Prints each control's
median and 95th percentile, then the totals, and the least time this can measure (two frame
intervals: a change painted in the next frame). Run after `make book`:

    .venv/bin/python benchmarks/redraw_speed.py [SITE_DIR]
"""

from __future__ import annotations

import functools
import http.server
import re
import sys
import threading
from pathlib import Path

import numpy as np
from playwright.sync_api import sync_playwright

from page_weight import pages  # the pages of _toc.yml, in order

ROOT = Path(__file__).resolve().parents[1]
ARGS = ["--no-sandbox", "--disable-gpu", "--disable-background-networking", "--disable-component-update"]
PRESSES = 10
GOAL_MS = 33

TIMING = """
window.cagdTime = async (el, action) => {
  const frames = () => new Promise(r => requestAnimationFrame(() => requestAnimationFrame(r)));
  await frames();
  const t0 = performance.now();
  action(el);
  await frames();
  return performance.now() - t0;
};
window.cagdSliders = () => {   // [figure id, title, handle] of every slider, through the shadow roots
  const out = [], stack = [...Bokeh.index.roots];
  const figureOf = (el) => { while (el) { const f = el.closest('figure.cagd-figure'); if (f) return f;
                                          el = el.getRootNode().host || null; } return null; };
  while (stack.length) {
    const v = stack.pop();
    if (v.child_views) stack.push(...v.child_views);
    if (!v.slider_el) continue;
    const handle = v.slider_el.querySelector('[role="slider"]'), figure = figureOf(v.el);
    if (handle && figure) out.push([figure.id.slice(4), v.model.title, handle]);
  }
  return out;
};
"""
SCROLL_TO = """id => { document.getElementById('fig-' + id).scrollIntoView({block: 'center'}); }"""
# Two animation frames are the least this can measure: a change painted in the very next frame
# takes two frame intervals (33.3 ms at 60 Hz). Measured once per page, as the median of 30.
FRAME_INTERVAL = """async () => { const t = [];
  for (let i = 0; i < 31; i++) t.push(await new Promise(r => requestAnimationFrame(r)));
  const d = t.slice(1).map((x, i) => x - t[i]).sort((a, b) => a - b); return d[15]; }"""
PRESS_KEY = """async ([i, key]) => { const [, , h] = cagdSliders()[i];
  return cagdTime(h, el => el.dispatchEvent(new KeyboardEvent('keydown', {key, bubbles: true}))); }"""
PRESS_BUTTON = """async ([i, direction]) => { const panel = document.querySelectorAll('.cagd-keys')[i];
  return cagdTime(panel.querySelector(`button[data-direction="${direction}"]`), el => el.click()); }"""


def _show(page, fid: str) -> None:
    """Scroll the figure into view, as a reader sees the figure whose control they move (the
    page skips drawing what is off the screen, book/assets/cagd.css)."""
    page.evaluate(SCROLL_TO, fid)
    page.wait_for_timeout(300)


def measure(page) -> list[tuple[str, str, list[float]]]:
    page.evaluate(TIMING)
    rows = []
    sliders = page.evaluate("() => cagdSliders().map(([f, t]) => [f, t])")
    for i, (fid, title) in enumerate(sliders):
        _show(page, fid)
        times = [page.evaluate(PRESS_KEY, [i, "ArrowRight" if k < PRESSES // 2 else "ArrowLeft"])
                 for k in range(PRESSES)]
        rows.append((fid, f"slider {title}", times))
    panels = page.evaluate("""() => [...document.querySelectorAll('.cagd-keys')].map(p =>
        [p.closest('figure').id.slice(4), p.dataset.source])""")
    for i, (fid, source) in enumerate(panels):
        _show(page, fid)
        times = [page.evaluate(PRESS_BUTTON, [i, "up" if k % 2 == 0 else "down"]) for k in range(PRESSES)]
        rows.append((fid, f"drag {source.split('/')[-1]}", times))
    return rows


def main(site: Path):
    class Quiet(http.server.SimpleHTTPRequestHandler):
        def log_message(self, *args):
            pass

    httpd = http.server.ThreadingHTTPServer(("127.0.0.1", 0), functools.partial(Quiet, directory=str(site)))
    threading.Thread(target=httpd.serve_forever, daemon=True).start()
    base = f"http://127.0.0.1:{httpd.server_address[1]}"
    every, intervals = [], []
    print(f"{'page':28} {'figure':26} {'control':30} {'p50 ms':>7} {'p95 ms':>7}")
    with sync_playwright() as p:
        browser = p.chromium.launch(executable_path="/usr/bin/chromium", args=ARGS)
        for page_path in pages():
            text = (site / page_path).read_text(encoding="utf-8")
            figures = len(re.findall(r'<figure class="cagd-figure"', text))
            if not figures:
                continue
            context = browser.new_context(viewport={"width": 1280, "height": 900})
            page = context.new_page()
            page.goto(f"{base}/{page_path}", wait_until="load")
            page.wait_for_function("n => window.Bokeh && Bokeh.documents.length >= n", arg=figures, timeout=60000)
            page.wait_for_timeout(2000)
            intervals.append(page.evaluate(FRAME_INTERVAL))
            for fid, control, times in measure(page):
                every.append((page_path, fid, control, times))
                print(f"{page_path:28} {fid[:26]:26} {control[:30]:30} {np.median(times):7.1f} "
                      f"{np.percentile(times, 95):7.1f}", flush=True)
            context.close()
        browser.close()
    httpd.shutdown()
    floor = 2 * float(np.median(intervals))
    for kind in ("slider", "drag"):
        rows = [r for r in every if r[2].startswith(kind)]
        if not rows:
            continue
        all_times = np.concatenate([r[3] for r in rows])
        slow = [r for r in rows if np.percentile(r[3], 95) > GOAL_MS]
        late = [r for r in rows if np.percentile(r[3], 95) > floor + 1]
        print(f"{kind}s: {len(rows)} controls, {len(all_times)} presses: p50 {np.median(all_times):.1f} ms, "
              f"p95 {np.percentile(all_times, 95):.1f} ms; {len(slow)} controls with p95 > {GOAL_MS} ms, "
              f"{len(late)} with p95 later than the next frame (> {floor + 1:.1f} ms)")
    print(f"time from a key press (or panel button) to two animation frames later, {PRESSES} presses per "
          f"control, the figure scrolled into view, headless Chromium; goal (issue 12): p95 <= {GOAL_MS} ms for "
          f"every control. Two frames are the least this measures: {floor:.1f} ms here (a frame every "
          f"{floor / 2:.1f} ms), a change painted in the very next frame")


if __name__ == "__main__":
    main(Path(sys.argv[1]) if len(sys.argv) > 1 else ROOT / "_build" / "html")
