"""Benchmark: the 3-D view's repaint in headless Chromium, from a camera key press to the painted frame.

Two kinds of case, each figure alone on a standalone page (its static HTML, BokehJS from the
installed bokeh package, served on 127.0.0.1):

* ``example``: the example patch of ``cagd.plot.view3d.example`` (a bicubic Bézier patch with
  its 4 x 4 B-net, one curve on it, draggable heights) with about 400, 900 and 2500 triangles;
* ``book``: every surface figure of the book, i.e. every figure of ``cagd.plot.REGISTRY``
  whose built Figure has a 3-D view (``fig.view``), found in the registry, not listed here.

On each page the azimuth slider's handle is pressed with ArrowRight / ArrowLeft. The time is
measured in the page: ``performance.now()`` before dispatching the ``keydown`` to the handle,
and again in the second ``requestAnimationFrame`` after it, when the frame that the repaint
caused has been drawn. Each press is checked to have moved the camera one step and repainted
the screen data. The first presses are warm-up and not counted. Prints, per figure, the
triangles, p50 / p95 / max and whether p95 meets the goal.

    .venv/bin/python benchmarks/bench_view3d.py [--cases example book | all] [--presses 60]
                                                [--samples 15 22 36] [--figures ID ...]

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

_HERE = Path(__file__).resolve().parent
_ROOT = _HERE.parent
for _path in (_ROOT, _ROOT / "tests", _HERE):
    if str(_path) not in sys.path:
        sys.path.insert(0, str(_path))

from bench_evaluate import aligned  # noqa: E402
from browser.conftest import CHROMIUM, CHROMIUM_ARGS  # noqa: E402
from browser.test_view3d import open_page, serve, write_page  # noqa: E402
from cagd.plot import view3d  # noqa: E402

WARM_UP = 5
GOAL_MS = 33.0  # two animation frames at 60 Hz: the view keeps up with every frame
CASES = ("example", "book")
KEYS = ("ArrowRight", "ArrowLeft")

# one press: dispatch the key on the handle, resolve after the second animation frame; report
# whether the camera moved and the painter wrote new screen data (it assigns fresh arrays)
PRESS = """
async ([name, key]) => {
  const handle = view3dHandle(name);
  const slider = view3dModel(name);
  const surface = view3dModel(name.split('/camera/')[0] + '/screen/surface');
  const before = surface.data.xs, angle = slider.value;
  const t0 = performance.now();
  handle.dispatchEvent(new KeyboardEvent('keydown', {key, bubbles: true, cancelable: true}));
  let script = null;
  setTimeout(() => { script = performance.now() - t0; }, 0);  // the callback and the painter have run
  await new Promise((done) => requestAnimationFrame(() => requestAnimationFrame(done)));
  return [performance.now() - t0, script, slider.value - angle, surface.data.xs !== before];
}
"""


def example_figures(samples) -> list:
    """The example patch with ``samples`` per side, 2 (s - 1)^2 triangles."""
    return [view3d.example(s, fid=f"view3d.example-{s}") for s in samples]


def book_figures() -> list:
    """Every figure of the book drawn in the 3-D view, in registry order."""
    import cagd.plot.figures  # noqa: F401  (registers every figure of the book)
    from cagd.plot import REGISTRY

    built = (build() for build in REGISTRY.values())
    return [fig for fig in built if getattr(fig, "view", None) is not None]


def chosen_figures(cases, samples) -> list:
    """The figures of ``cases`` (``"example"``, ``"book"``, ``"all"``), the example first."""
    chosen = CASES if "all" in cases else [c for c in CASES if c in cases]
    return (example_figures(samples) if "example" in chosen else []) + (book_figures() if "book" in chosen else [])


def measure(browser, fig, presses: int, warm_up: int = WARM_UP, keys=KEYS) -> dict:
    """Press the azimuth handle of ``fig``'s view ``warm_up + presses`` times, 20 presses
    with ``keys[0]`` then 20 with ``keys[1]`` and so on (the angle stays inside its range)."""
    name = f"{fig.id}/camera/azimuth"
    step = fig.view.azimuth.step
    with tempfile.TemporaryDirectory() as tmp:
        write_page(Path(tmp), [fig], title=fig.id)
        with serve(Path(tmp)) as url:
            context, page, problems = open_page(browser, url + "/index.html", 1)
            try:
                page.evaluate("n => view3dHandle(n).scrollIntoView({block: 'center'})", name)
                times, scripts = [], []
                for k in range(presses + warm_up):
                    key = keys[(k // 20) % len(keys)]
                    elapsed, script, turned, repainted = page.evaluate(PRESS, [name, key])
                    if abs(turned) != step or not repainted:
                        raise RuntimeError(f"press {k} ({key}) on {fig.id}: the azimuth moved by {turned} "
                                           f"(one step is {step}), {'' if repainted else 'not '}repainted")
                    if k >= warm_up:
                        times.append(elapsed)
                        scripts.append(script)
                if problems:
                    raise RuntimeError(f"{fig.id}:\n" + "\n".join(problems))
            finally:
                context.close()
    t, s = np.array(times), np.array(scripts, dtype=float)
    p95 = float(np.percentile(t, 95))
    return {"figure": fig.id, "triangles": len(fig.view.spec.triangles), "presses": len(t),
            "p50": float(np.percentile(t, 50)), "p95": p95, "max": float(t.max()),
            "script p50": float(np.nanpercentile(s, 50)), "script p95": float(np.nanpercentile(s, 95)),
            "goal": p95 <= GOAL_MS}


def table(results: list[dict]) -> list[str]:
    header = ["figure", "triangles", "presses", "p50", "p95", "max", "script p50", "script p95",
              f"p95 <= {GOAL_MS:g}"]
    rows = [[r["figure"], str(r["triangles"]), str(r["presses"]),
             *(f"{r[k]:.1f}" for k in ("p50", "p95", "max", "script p50", "script p95")),
             "yes" if r["goal"] else "NO"] for r in results]
    return aligned(header, rows)


def main(argv=None) -> list[dict]:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--cases", nargs="+", choices=[*CASES, "all"], default=["all"],
                        help="the example patch, the book's surface figures, or all (default)")
    parser.add_argument("--presses", type=int, default=60, help="timed presses per figure")
    parser.add_argument("--warm-up", type=int, default=WARM_UP, help="presses before the timed ones")
    parser.add_argument("--samples", type=int, nargs="+", default=[15, 22, 36],
                        help="the example's samples per side: 2 (s - 1)^2 triangles (392, 882, 2450)")
    parser.add_argument("--figures", nargs="+", metavar="ID", help="only these figures of the cases")
    args = parser.parse_args(argv)
    if args.presses < 1 or args.warm_up < 0:
        parser.error("--presses must be at least 1 and --warm-up at least 0")
    figures = chosen_figures(args.cases, args.samples)
    if args.figures:
        unknown = set(args.figures) - {f.id for f in figures}
        if unknown:
            parser.error(f"no surface figure {sorted(unknown)} among the cases {args.cases}")
        figures = [f for f in figures if f.id in args.figures]
    from playwright.sync_api import sync_playwright

    import bokeh

    print(f"bokeh {bokeh.__version__}, {platform.platform()}, CPU count {os.cpu_count()}, headless {CHROMIUM}")
    print("key press on the azimuth slider -> second requestAnimationFrame (ms), measured in the page")
    print("(two frames at 60 Hz: a press that starts a frame cannot be painted before ~33 ms); 'script' is\n"
          "the press -> slider, callback and painter done (a zero timeout), inside that budget")
    results = []
    with sync_playwright() as p:
        browser = p.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS)
        try:
            for fig in figures:
                print(f"  {fig.id} ...", file=sys.stderr, flush=True)
                results.append(measure(browser, fig, args.presses, args.warm_up))
        finally:
            browser.close()
    print("\n".join(table(results)), flush=True)
    return results


if __name__ == "__main__":
    main()
