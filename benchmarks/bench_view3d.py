"""Benchmark: the 3-D view's repaint in headless Chromium, from a camera key press to the painted frame.

For each case the example patch of ``cagd.plot.view3d.example`` (a bicubic Bézier patch with
its 4 x 4 B-net, one curve on it, draggable heights) is drawn with about 400, 900 and 2500
triangles on a standalone page (BokehJS from the installed bokeh package, served on
127.0.0.1), and the azimuth slider's handle is pressed with ArrowRight / ArrowLeft. The time
is measured in the page: ``performance.now()`` before dispatching the ``keydown`` to the
handle, and again in the second ``requestAnimationFrame`` after it, when the frame that the
repaint caused has been drawn. Each press is checked to have repainted the screen data.
The first presses are warm-up and not counted. Prints p50 / p95 / max per case.

    .venv/bin/python benchmarks/bench_view3d.py [--presses 60] [--samples 15 22 36]

Needs Debian's chromium (/usr/bin/chromium) and the playwright package. The goal on the
development machine is p95 <= 33 ms (30 frames per second); no result here is a pass/fail test.
"""

from __future__ import annotations

import argparse
import os
import platform
import sys
import tempfile
from pathlib import Path

import numpy as np

_ROOT = Path(__file__).resolve().parent.parent
for _path in (_ROOT, _ROOT / "tests"):
    if str(_path) not in sys.path:
        sys.path.insert(0, str(_path))

from browser.conftest import CHROMIUM, CHROMIUM_ARGS  # noqa: E402
from browser.test_view3d import open_page, serve, write_page  # noqa: E402
from cagd.plot import view3d  # noqa: E402

WARM_UP = 5

# one press: dispatch the key on the handle, resolve after the second animation frame
PRESS = """
async ([name, key]) => {
  const handle = view3dHandle(name);
  const surface = view3dModel(name.split('/camera/')[0] + '/screen/surface');
  const before = surface.data.xs;
  const t0 = performance.now();
  handle.dispatchEvent(new KeyboardEvent('keydown', {key, bubbles: true, cancelable: true}));
  let script = null;
  setTimeout(() => { script = performance.now() - t0; }, 0);  // the callback and the painter have run
  await new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done)));
  return [performance.now() - t0, script, surface.data.xs !== before];
}
"""


def measure(browser, samples: int, presses: int) -> dict:
    fig = view3d.example(samples, fid=f"bench-{samples}")
    with tempfile.TemporaryDirectory() as tmp:
        write_page(Path(tmp), [fig])
        with serve(Path(tmp)) as url:
            context, page, problems = open_page(browser, url + "/index.html", 1)
            try:
                name = f"{fig.id}/camera/azimuth"
                page.evaluate("n => view3dHandle(n).scrollIntoView({block: 'center'})", name)
                times, scripts = [], []
                for k in range(presses + WARM_UP):
                    key = "ArrowRight" if (k // 20) % 2 == 0 else "ArrowLeft"  # stay inside the range
                    elapsed, script, repainted = page.evaluate(PRESS, [name, key])
                    if not repainted:
                        raise RuntimeError(f"press {k} ({key}) did not repaint the view of {fig.id}")
                    if k >= WARM_UP:
                        times.append(elapsed)
                        scripts.append(script)
                if problems:
                    raise RuntimeError("\n".join(problems))
            finally:
                context.close()
    t, s = np.array(times), np.array(scripts, dtype=float)
    return {"samples": samples, "triangles": len(fig.view.spec.triangles), "presses": len(t),
            "p50": float(np.percentile(t, 50)), "p95": float(np.percentile(t, 95)), "max": float(t.max()),
            "script p50": float(np.nanpercentile(s, 50)), "script p95": float(np.nanpercentile(s, 95))}


def main(argv=None) -> list[dict]:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--presses", type=int, default=60, help="timed presses per case (after 5 warm-up)")
    parser.add_argument("--samples", type=int, nargs="+", default=[15, 22, 36],
                        help="samples per side: 2 (s - 1)^2 triangles (392, 882, 2450)")
    args = parser.parse_args(argv)
    from playwright.sync_api import sync_playwright

    import bokeh

    print(f"bokeh {bokeh.__version__}, {platform.platform()}, CPU count {os.cpu_count()}, headless {CHROMIUM}")
    print("key press on the azimuth slider -> second requestAnimationFrame (ms), measured in the page")
    print("(two frames at 60 Hz: a press that starts a frame cannot be painted before ~33 ms); 'script' is\n"
          "the press -> slider, callback and painter done (a zero timeout), inside that budget")
    print(f"{'triangles':>9} {'presses':>7} {'p50':>7} {'p95':>7} {'max':>7} {'script p50':>11} {'script p95':>11}")
    results = []
    with sync_playwright() as p:
        browser = p.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS)
        try:
            for s in args.samples:
                r = measure(browser, s, args.presses)
                results.append(r)
                print(f"{r['triangles']:>9} {r['presses']:>7} {r['p50']:>7.1f} {r['p95']:>7.1f} {r['max']:>7.1f} "
                      f"{r['script p50']:>11.1f} {r['script p95']:>11.1f}", flush=True)
        finally:
            browser.close()
    return results


if __name__ == "__main__":
    main()
