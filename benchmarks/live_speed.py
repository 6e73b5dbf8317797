"""Live speed of the book's figures in JupyterLab, in headless Chromium (a measurement, not a test).

For every live figure of the chapters (every ipywidgets box that ``cagd.plot.live.widget`` shows
on a page), the first slider's handle is focused and gets key presses (ArrowRight, ArrowLeft,
... so that it stays near its start; ArrowLeft first when it starts at its end). Each press is
timed in the page, from the ``keydown`` (its ``timeStamp``) through

* the ipywidgets ``comm_msg`` (the new value) sent to the kernel,
* the kernel's observer (``redraw`` of ``cagd.plot.live``, timed in the kernel by wrapping it,
  and within it ``fig.compute``),
* the last Bokeh model of the figure changed by the kernel's messages (``jupyter_bokeh``'s patches),
* to two ``requestAnimationFrame`` after that change: the new data has been painted.

Printed: one row per figure and slider with p50 / p95 of key -> painted, the kernel's observer
and compute p50, what the kernel sent per press (messages, kB), then totals and the goal
(p95 < 100 ms). ``--breakdown FIGURE`` adds the median timeline of one figure's presses.

Reuses the JupyterLab server and page helpers of ``tests/browser/test_jupyterlab.py`` (one private
server on 127.0.0.1 with a token, user dirs in a temp dir, a copy of ``book/``). Run:

    .venv/bin/python benchmarks/live_speed.py                       # every chapter, ~7-8 min on 2 cores
    .venv/bin/python benchmarks/live_speed.py --figures C2.E1-convexity --presses 20 --breakdown C2.E1-convexity
    .venv/bin/python benchmarks/live_speed.py --pages bernstein.md --presses 5
"""

from __future__ import annotations

import argparse
import json
import secrets
import shutil
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "tests" / "browser"))
sys.path.insert(0, str(ROOT))
import test_jupyterlab as lab  # noqa: E402  (the server, the notebook and the slider helpers)

PAGES = ["bernstein.md", "bezier-curves.md", "rational-curves.md", "ph-curves.md", "triangular-patches.md",
         "triangle-bernstein.md", "triangle-positivity.md", "triangle-convexity.md", "coons-surfaces.md"]
PRESSES = 10
WARMUP = 2
GOAL_MS = 100.0
PRESS_TIMEOUT_S = 10.0

# -- in the kernel: wrap every live figure's observer and compute, list the figures ------------------

_KERNEL_HOOK = r"""
def _live_speed_hook():
    import json, time
    from ipywidgets.widgets import widget
    log = globals().setdefault("_live_speed_log", [])
    figures = []
    for w in list(widget._instances.values()):
        fig = getattr(w, "cagd_figure", None)
        if fig is None:
            continue
        if not getattr(w, "_live_speed_hooked", False):
            w._live_speed_hooked = True
            compute = fig.compute
            def timed_compute(*a, _c=compute, _fid=fig.id, **k):
                t0 = time.perf_counter()
                try:
                    return _c(*a, **k)
                finally:
                    log.append(["compute", _fid, None, time.time() * 1e3, (time.perf_counter() - t0) * 1e3])
            fig.compute = timed_compute
            for name, ctl in w.cagd_controls.items():
                handlers = ctl._trait_notifiers.get("value", {}).get("change", [])
                for i, h in enumerate(handlers):
                    if getattr(h, "__name__", "") != "redraw":
                        continue
                    def timed(change, _h=h, _fid=fig.id, _name=name):
                        t0, p0 = time.time() * 1e3, time.perf_counter()
                        try:
                            return _h(change)
                        finally:
                            log.append(["observer", _fid, _name, t0, (time.perf_counter() - p0) * 1e3])
                    timed.__name__ = "redraw"
                    handlers[i] = timed
        controls = []
        for c in fig.controls:
            wid = w.cagd_controls[c.name]
            controls.append({"name": c.name, "label": c.label, "kind": type(c).__name__,
                             "widget": type(wid).__name__, "value": str(wid.value),
                             "at_end": bool(getattr(wid, "index", None) == len(getattr(wid, "options", ())) - 1
                                            if hasattr(wid, "index") else getattr(wid, "value", 0) == getattr(wid, "max", None))})
        figures.append({"id": fig.id, "controls": controls})
    print(json.dumps(figures))
_live_speed_hook()
del _live_speed_hook
"""


_KERNEL_LOG = r"""
import json as _j
print(_j.dumps(_live_speed_log)); _live_speed_log.clear(); del _j
"""

# -- in the page: timestamps of the key, the kernel's messages, the Bokeh changes, the paint ---------

_INSTALL_JS = r"""
(fid) => {
  const ls = window.__liveSpeed = window.__liveSpeed || {events: [], armed: false, hooked: new Set()};
  const now = () => performance.now();
  if (!ls.keyListener) {
    ls.keyListener = (e) => { if (ls.armed) ls.events.push({k: 'keydown', t: e.timeStamp,
                                                            epoch: Date.now() - (now() - e.timeStamp)}); };
    document.addEventListener('keydown', ls.keyListener, true);
  }
  const kernel = window.__cagdNotebook.sessionContext.session.kernel;
  if (ls.kernel !== kernel) {
    ls.kernel = kernel;
    kernel.anyMessage.connect((_, args) => {
      if (!ls.armed) return;
      const msg = args.msg;
      ls.events.push({k: args.direction, t: now(), msg});
    });
  }
  // BokehJS applying the kernel's patches: how long each Document.apply_json_patch takes
  const Document = Bokeh.require('document').Document;
  if (!Document.prototype.__liveSpeed) {
    const apply = Document.prototype.apply_json_patch;
    Document.prototype.apply_json_patch = function (...a) {
      const t0 = now();
      try { return apply.apply(this, a); } finally { if (ls.armed) ls.events.push({k: 'apply', t: t0, end: now()}); }
    };
    Document.prototype.__liveSpeed = true;
  }
  // every named model of the figure, in every Bokeh document: its change signal
  let count = 0;
  for (const doc of Bokeh.documents) {
    for (const m of doc.all_models) {
      if (!m.name || !m.name.startsWith(fid + '/') || ls.hooked.has(m)) continue;
      ls.hooked.add(m);
      count++;
      m.change.connect(() => {
        if (!ls.armed) return;
        const t = now();
        const e = {k: 'change', t, name: m.name, paint: null};
        ls.events.push(e);
        requestAnimationFrame(() => requestAnimationFrame(() => { e.paint = now(); }));
      });
    }
  }
  return count;
}
"""

_ARM_JS = "() => { const ls = window.__liveSpeed; ls.events = []; ls.armed = true; }"

# done: the kernel went idle after the widget's update and the last change has been painted, 150 ms ago
_DONE_JS = r"""
() => {
  const ls = window.__liveSpeed, ev = ls.events, t = performance.now();
  const sent = ev.find(e => e.k === 'send' && e.msg.header.msg_type === 'comm_msg');
  if (!sent) return false;
  const id = sent.msg.header.msg_id;
  const idle = ev.find(e => e.k === 'recv' && e.msg.header.msg_type === 'status'
                       && e.msg.content.execution_state === 'idle' && e.msg.parent_header.msg_id === id);
  if (!idle) return false;
  const changes = ev.filter(e => e.k === 'change');
  if (!changes.length) return t - idle.t > 2000;   // nothing changed: give up after 2 s
  const last = changes[changes.length - 1];
  return last.paint !== null && t - last.paint > 150 && t - idle.t > 150;
}
"""

# the timeline of the press just made, relative to the keydown (ms)
_COLLECT_JS = r"""
() => {
  const ls = window.__liveSpeed, ev = ls.events;
  ls.armed = false;
  const key = ev.find(e => e.k === 'keydown');
  if (!key) return {error: 'no keydown'};
  const rel = (t) => t === null || t === undefined ? null : t - key.t;
  const sends = ev.filter(e => e.k === 'send' && e.msg.header.msg_type === 'comm_msg');
  const sent = sends[0];
  if (!sent) return {error: 'no comm_msg sent'};
  const id = sent.msg.header.msg_id;
  const mine = ev.filter(e => e.k === 'recv' && e.msg.parent_header && e.msg.parent_header.msg_id === id);
  const busy = mine.find(e => e.msg.header.msg_type === 'status' && e.msg.content.execution_state === 'busy');
  const idle = mine.find(e => e.msg.header.msg_type === 'status' && e.msg.content.execution_state === 'idle');
  const patch = (e) => { const d = e.msg.content.data;   // BokehModel.send: an ipywidgets custom message
                         return d && d.method === 'custom' && d.content && d.content.msg === 'patch'; };
  const patches = mine.filter(e => e.msg.header.msg_type === 'comm_msg' && patch(e));
  const others = mine.filter(e => e.msg.header.msg_type === 'comm_msg' && !patch(e))
    .map(e => e.msg.content.data.method + (e.msg.content.data.state ? '(' + Object.keys(e.msg.content.data.state).join(',') + ')' : ''));
  const lags = patches.map(e => e.t + performance.timeOrigin - Date.parse(e.msg.header.date));
  let bytes = 0;
  for (const e of patches) {
    const d = e.msg.content.data.content;
    bytes += d.payload ? d.payload.length : 0;
    for (const b of (e.msg.buffers || [])) bytes += b.byteLength;
  }
  const changes = ev.filter(e => e.k === 'change');
  const last = changes.length ? changes[changes.length - 1] : null;
  const kdate = (e) => e ? Date.parse(e.msg.header.date) : null;   // kernel's clock (ms), epoch
  return {
    key_epoch: key.epoch,
    sends: sends.length,
    // what the page sent back to the kernel after the widget's update (jupyter_bokeh's "jsevent"s)
    echoes: sends.slice(1).map(e => { const d = e.msg.content.data || {}, c = d.content || {};
                                      return [c.kind || d.method, c.attr || (c.cols ? 'cols' : ''),
                                              JSON.stringify(d).length]; }),
    echoes_sent: sends.length > 1 ? [rel(sends[1].t), rel(sends[sends.length - 1].t)] : null,
    sent: rel(sent.t),
    kernel_busy_epoch: kdate(busy),
    first_patch: patches.length ? rel(patches[0].t) : null,
    first_patch_epoch: patches.length ? kdate(patches[0]) : null,
    last_patch: patches.length ? rel(patches[patches.length - 1].t) : null,
    last_patch_epoch: patches.length ? kdate(patches[patches.length - 1]) : null,
    idle: rel(idle && idle.t),
    messages: patches.length,
    others,
    lag_median: lags.length ? lags.sort((a, b) => a - b)[Math.floor(lags.length / 2)] : null,
    lag_max: lags.length ? Math.max(...lags) : null,
    bytes,
    first_change: changes.length ? rel(changes[0].t) : null,
    last_change: last ? rel(last.t) : null,
    painted: last ? rel(last.paint) : null,
    changed: [...new Set(changes.map(e => e.name))],
    applies: ev.filter(e => e.k === 'apply').map(e => [rel(e.t), e.end - e.t]),
    change_times: changes.map(e => [e.name, rel(e.t), rel(e.paint)]),
  };
}
"""


def _pct(values, q):
    values = [v for v in values if v is not None]
    return float(np.percentile(values, q)) if values else float("nan")


class Run:
    """One JupyterLab server and one Chromium page for the whole run."""

    def __init__(self):
        self.tmp = Path(tempfile.mkdtemp(prefix="cagd-live-speed-"))
        root = self.tmp / "root"
        root.mkdir()
        shutil.copytree(lab.BOOK, root / "book", ignore=shutil.ignore_patterns(
            "_build", ".ipynb_checkpoints", "__pycache__", ".jupyter_cache", "*.pyc"))
        self.port, self.token = lab._free_port(), secrets.token_hex(16)
        self.base = f"http://127.0.0.1:{self.port}"
        self.log_path = self.tmp / "jupyter.log"
        self.log = open(self.log_path, "wb")
        self.proc = lab._start_server(self.tmp, root, self.port, self.token, self.log)
        lab._wait_for_server(self.proc, self.base, self.token, 60, self.log_path)

    def close(self):
        problems = lab._stop_server(self.proc, self.base, self.token, self.log_path)
        self.log.close()
        shutil.rmtree(self.tmp, ignore_errors=True)
        for p in problems:
            print("cleanup:", p, file=sys.stderr)


def kernel_run(page, code: str) -> str:
    text = page.evaluate(lab._KERNEL_RUN_JS, code)
    if text.startswith("ERROR"):
        raise RuntimeError(text)
    return text


def open_chapter(page, name: str):
    def wait(what, js, limit, arg=None, polling=200):
        try:
            page.wait_for_function(js, arg=arg, timeout=limit * 1000, polling=polling)
        except Exception as error:
            raise RuntimeError(f"{name}: {what}: not within {limit} s ({error})") from None

    opened = page.evaluate(lab._OPEN_JS, [f"book/{name}", 60_000])
    assert opened == f"book/{name}", opened
    wait("the kernel is idle", lab._KERNEL_IDLE_JS, 60)
    page.evaluate(lab._RUN_ALL_JS)
    wait("all cells run", f"() => {{ const s = ({lab._CELLS_JS})(); return s.pending === 0 || s.errors.length > 0; }}",
         180, polling=250)
    wait("the kernel is idle after running all cells", lab._KERNEL_IDLE_JS, 60)
    cells = page.evaluate(lab._CELLS_JS)
    if cells["errors"]:
        raise RuntimeError(f"cells of {name} failed: {cells['errors']}")


def close_chapter(page):
    page.evaluate("""async () => { const w = window.__cagdNotebook; window.__cagdNotebook = null;
                     await w.sessionContext.shutdown(); w.dispose(); }""")


def measure_figure(page, fid: str, control: dict, presses: int) -> list[dict]:
    slider = lab._figure_slider(page, lambda limit: limit, fid, control["label"])
    handle = slider.locator(".noUi-handle")
    page.evaluate(_INSTALL_JS, fid)
    handle.focus()
    keys = ("ArrowLeft", "ArrowRight") if control["at_end"] else ("ArrowRight", "ArrowLeft")
    rows = []
    for i in range(WARMUP + presses):
        page.wait_for_timeout(100)
        page.evaluate(_ARM_JS)
        handle.press(keys[i % 2])
        try:
            page.wait_for_function(_DONE_JS, timeout=PRESS_TIMEOUT_S * 1000, polling=50)
        except Exception:
            row = page.evaluate(_COLLECT_JS)
            raise RuntimeError(f"{fid}: press {i} did not complete within {PRESS_TIMEOUT_S} s: {row}") from None
        row = page.evaluate(_COLLECT_JS)
        if "error" in row:
            raise RuntimeError(f"{fid}: press {i}: {row['error']}")
        if i >= WARMUP:
            rows.append(row)
    return rows


def attach_kernel_times(rows: list[dict], log: list, fid: str) -> None:
    """Match each press with the observer run (and its compute) that started after its keydown."""
    observers = sorted((e for e in log if e[0] == "observer" and e[1] == fid), key=lambda e: e[3])
    computes = sorted((e for e in log if e[0] == "compute" and e[1] == fid), key=lambda e: e[3])
    for row in rows:
        obs = next((e for e in observers if e[3] >= row["key_epoch"] - 5), None)
        row["observer_ms"] = obs[4] if obs else None
        row["observer_start"] = obs[3] - row["key_epoch"] if obs else None
        row["observer_end"] = obs[3] + obs[4] - row["key_epoch"] if obs else None
        comp = next((e for e in computes if obs and e[3] >= obs[3] - 1), None)
        row["compute_ms"] = comp[4] if comp else None
        row["observer_runs"] = sum(1 for e in observers
                                   if row["key_epoch"] - 5 <= e[3] <= row["key_epoch"] + row["idle"] + 5)


def compute_times(fid: str, control: dict, repeats: int = 10) -> float:
    """The median time of ``fig.compute`` in this process, at the slider's first step from its start."""
    from cagd.plot import REGISTRY

    fig = REGISTRY[fid]()
    values = fig.initial_values()
    c = next(c for c in fig.controls if c.name == control["name"])
    grid = c.grid
    k = grid.index(c.value)
    step = c.live_step or c.step
    values[c.name] = c.value + (step if not control["at_end"] else -step) if not c.extra else grid[k + (1 if k + 1 < len(grid) else -1)]
    if type(c).__name__ == "ColumnSlider":
        values = fig.initial_values()  # the weight enters through the points' column; time the initial state
    times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        fig.compute(**values)
        times.append((time.perf_counter() - t0) * 1e3)
    return float(np.median(times))


BREAKDOWN = [("keydown", None), ("ipywidgets comm_msg sent", "sent"), ("kernel busy (kernel clock)", "busy"),
             ("observer start (kernel)", "observer_start"), ("observer end (kernel)", "observer_end"),
             ("first patch msg sent by kernel (kernel clock)", "first_patch_k"),
             ("last patch msg sent by kernel (kernel clock)", "last_patch_k"),
             ("first patch msg received (page)", "first_patch"), ("last patch msg received (page)", "last_patch"),
             ("first Bokeh model change", "first_change"), ("last Bokeh model change", "last_change"),
             ("kernel idle received", "idle"), ("painted (2 rAF after last change)", "painted")]


def print_breakdown(fid: str, rows: list[dict]):
    for r in rows:
        r["busy"] = r["kernel_busy_epoch"] - r["key_epoch"] if r["kernel_busy_epoch"] else None
        r["first_patch_k"] = r["first_patch_epoch"] - r["key_epoch"] if r["first_patch_epoch"] else None
        r["last_patch_k"] = r["last_patch_epoch"] - r["key_epoch"] if r["last_patch_epoch"] else None
    print(f"\nwhere the time goes, {fid} ({len(rows)} presses; ms after the keydown, p50 [p95])")
    for what, key in BREAKDOWN:
        if key is None:
            print(f"  {what:<48} {0:7.1f}")
        else:
            print(f"  {what:<48} {_pct([r[key] for r in rows], 50):7.1f} [{_pct([r[key] for r in rows], 95):6.1f}]")
    print(f"  observer {_pct([r['observer_ms'] for r in rows], 50):.1f} ms of which compute "
          f"{_pct([r['compute_ms'] for r in rows], 50):.1f} ms; {rows[0]['messages']} patch messages, "
          f"{rows[0]['bytes'] / 1e3:.1f} kB per press; other comm messages: {rows[0]['others']}")
    print(f"  a patch message's trip kernel -> page (kernel's send date to the page's receipt): median "
          f"{_pct([r['lag_median'] for r in rows], 50):.1f} ms, largest {_pct([r['lag_max'] for r in rows], 50):.1f} ms (p50 over presses)")
    echoes = rows[0]["echoes"]
    if echoes:
        print(f"  the page sent {len(echoes)} messages back to the kernel per press (jupyter_bokeh 'jsevent's, "
              f"{sum(e[2] for e in echoes) / 1e3:.1f} kB JSON), from {_pct([r['echoes_sent'][0] for r in rows if r['echoes_sent']], 50):.1f}"
              f" to {_pct([r['echoes_sent'][1] for r in rows if r['echoes_sent']], 50):.1f} ms: "
              + ", ".join(f"{k} {a} ({n / 1e3:.1f} kB)" for k, a, n in echoes))
    applies = [sum(d for _, d in r["applies"]) for r in rows]
    print(f"  BokehJS Document.apply_json_patch: {len(rows[0]['applies'])} calls per press, together "
          f"{_pct(applies, 50):.1f} ms [p95 {_pct(applies, 95):.1f}] of the page's main thread")
    print("  per model (p50 of its last change, and of 2 rAF after it):")
    for name in rows[0]["changed"]:
        last = [[t for n, t, _ in r["change_times"] if n == name][-1:] for r in rows]
        paint = [[q for n, _, q in r["change_times"] if n == name][-1:] for r in rows]
        print(f"    {name:<44} {_pct([x[0] for x in last if x], 50):7.1f} {_pct([x[0] for x in paint if x], 50):7.1f}")


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--pages", nargs="+", default=PAGES, help="book pages (default: every chapter with figures)")
    parser.add_argument("--figures", nargs="+", help="only these figure ids (their pages are found from the ids' chapters)")
    parser.add_argument("--presses", type=int, default=PRESSES, help=f"timed presses per slider (default {PRESSES})")
    parser.add_argument("--breakdown", nargs="*", default=None,
                        help="print the median timeline of these figures (no ids: of every figure)")
    parser.add_argument("--json", type=Path, help="write every press's timeline to this file")
    args = parser.parse_args(argv)
    from playwright.sync_api import sync_playwright

    pages = args.pages
    if args.figures:  # only the pages that show one of the figures
        pages = [p for p in pages if any(_shown_on(f, p) for f in args.figures)]
    started = time.monotonic()
    results, everything = [], {}
    run = Run()
    try:
        with sync_playwright() as p:
            browser = p.chromium.launch(executable_path=lab.CHROMIUM, headless=True, args=lab.CHROMIUM_ARGS)
            page = browser.new_context(viewport={"width": 1400, "height": 1000}).new_page()
            page.goto(f"{run.base}/lab?reset&token={run.token}", timeout=60_000)
            page.wait_for_function("() => !!window.jupyterapp", timeout=60_000)
            for name in pages:
                t0 = time.monotonic()
                print(f"[{time.monotonic() - started:5.0f} s] {name}: opening and running all cells ...", flush=True)
                open_chapter(page, name)
                figures = json.loads(kernel_run(page, _KERNEL_HOOK))
                print(f"[{time.monotonic() - started:5.0f} s] {name}: {len(figures)} live figures "
                      f"(ran in {time.monotonic() - t0:.0f} s)", flush=True)
                for fig in figures:
                    fid = fig["id"]
                    if args.figures and fid not in args.figures:
                        continue
                    sliders = [c for c in fig["controls"] if c["widget"].endswith("Slider")]
                    if not sliders:
                        results.append({"id": fid, "control": None, "note": "no slider: " + ", ".join(
                            f"{c['label']} ({c['widget']})" for c in fig["controls"]) or "no control"})
                        print(f"    {fid}: no slider, skipped", flush=True)
                        continue
                    control = sliders[0]
                    try:
                        rows = measure_figure(page, fid, control, args.presses)
                    except Exception as error:  # noqa: BLE001 - a benchmark reports and goes on
                        results.append({"id": fid, "control": control, "note": f"failed: {error}"[:200]})
                        print(f"    {fid}: FAILED {error}"[:300], flush=True)
                        kernel_run(page, _KERNEL_LOG)
                        continue
                    attach_kernel_times(rows, json.loads(kernel_run(page, _KERNEL_LOG)), fid)
                    result = {"id": fid, "control": control, "rows": rows, "page": name,
                              "local_compute": compute_times(fid, control)}
                    results.append(result)
                    everything[f"{fid}/{control['name']}"] = rows
                    print(f"    {fid} {control['label']}: p50 {_pct([r['painted'] for r in rows], 50):.0f} ms, "
                          f"p95 {_pct([r['painted'] for r in rows], 95):.0f} ms", flush=True)
                    if args.breakdown is not None and (not args.breakdown or fid in args.breakdown):
                        print_breakdown(fid, rows)
                close_chapter(page)
            browser.close()
    finally:
        run.close()
    if args.json:
        args.json.write_text(json.dumps(everything, indent=1), encoding="utf-8")
    report(results, args.presses, time.monotonic() - started)
    return 0


def _shown_on(fid: str, page: str) -> bool:
    """Whether the builder of ``fid`` is called on ``page`` (the ids are in cagd's figure modules)."""
    from cagd.plot import REGISTRY

    builder = REGISTRY.get(fid)
    if builder is None:
        raise SystemExit(f"unknown figure {fid!r}; the figures are those of cagd.plot.REGISTRY")
    text = (lab.BOOK / page).read_text(encoding="utf-8")
    module = builder.__module__.rsplit(".", 1)[-1]
    return f"cagd.plot.figures import {module}" in text and f".{builder.__name__}(" in text


def report(results, presses, elapsed):
    head = (f"{'figure':<28} {'control':<10} {'p50':>6} {'p95':>6} {'max':>6} {'goal':>4} | {'sent':>5} "
            f"{'obsrv':>6} {'comp':>6} {'compL':>6} {'msgs':>4} {'kB':>6} | {'data':>6} {'paint':>6}")
    print(f"\nLive speed: key press on the ipywidgets slider -> kernel observer -> new data in BokehJS -> painted "
          f"({presses} presses each; ms)")
    print("  p50/p95/max: keydown -> painted (2 rAF after the last Bokeh change); goal: p95 < 100 ms")
    print("  sent: keydown -> the widget's comm_msg sent; obsrv: the kernel's observer (redraw) p50; comp: its "
          "fig.compute p50;")
    print("  compL: fig.compute in this process; msgs/kB: patch messages and payload per press; data / paint: p50 of "
          "keydown -> last Bokeh change / painted")
    print(head)
    print("-" * len(head))
    all_painted = []
    meets = 0
    measured = 0
    for r in results:
        if "rows" not in r:
            label = r["control"]["label"] if r["control"] else "-"
            print(f"{r['id']:<28} {label:<10} {r['note']}")
            continue
        rows = r["rows"]
        painted = [x["painted"] for x in rows]
        all_painted += painted
        p95 = _pct(painted, 95)
        measured += 1
        meets += p95 < GOAL_MS
        print(f"{r['id']:<28} {r['control']['label'][:10]:<10} {_pct(painted, 50):6.0f} {p95:6.0f} "
              f"{max(painted):6.0f} {'ok' if p95 < GOAL_MS else 'NO':>4} | {_pct([x['sent'] for x in rows], 50):5.1f} "
              f"{_pct([x['observer_ms'] for x in rows], 50):6.1f} {_pct([x['compute_ms'] for x in rows], 50):6.1f} "
              f"{r['local_compute']:6.1f} {int(np.median([x['messages'] for x in rows])):4d} "
              f"{np.median([x['bytes'] for x in rows]) / 1e3:6.1f} | "
              f"{_pct([x['last_change'] for x in rows], 50):6.0f} {_pct(painted, 50):6.0f}")
    if all_painted:
        print("-" * len(head))
        print(f"{'all presses':<39} {_pct(all_painted, 50):6.0f} {_pct(all_painted, 95):6.0f} {max(all_painted):6.0f}")
        print(f"\n{meets} of {measured} sliders meet the goal (p95 < {GOAL_MS:.0f} ms); "
              f"{len(all_painted)} presses; run time {elapsed:.0f} s")


if __name__ == "__main__":
    sys.exit(main())
