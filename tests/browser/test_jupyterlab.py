"""End to end: the live (JupyterLab) mode of the book's figures, in headless Chromium.

A private JupyterLab server is started on 127.0.0.1 with every user directory (HOME, Jupyter
config, data and runtime dirs, IPython dir) in a temporary folder, serving a *copy* of the
repository's ``book/`` folder, so a run leaves nothing in the repository (no
``.ipynb_checkpoints``, workspaces, autosaves or ``__pycache__``). The venv's own
``share/jupyter`` (lab extensions, kernel spec) and ``etc/jupyter`` (jupytext) stay in use:
they are found through ``sys.prefix``, not through the redirected user directories.

The test opens ``book/bernstein.md`` as a notebook (jupytext), runs every cell, waits for
the ipywidgets sliders and the Bokeh documents of ``jupyter_bokeh.BokehModel``, presses
ArrowRight on the ε slider of figure C2.E1-convexity and checks that the Python observer's
``compute`` reached the browser: the source ``"C2.E1-convexity/curve"`` in ``Bokeh.documents``
must then hold ``cagd.bernstein.evaluate([1, 0, ε, 0, 1], T)`` for the new ε. Other tests do
the same for dragged points (Chapters 3 and 4) and for the 3-D view of ``book/triangular-patches.md``:
its camera slider, a net point dragged in the view (the kernel's copy of the figure must then hold
the new heights) and a slider recomputed by the kernel, each compared with cagd and with the
Python camera ``cagd.plot.view3d.paint``.

It also records every request the page makes (all must go to 127.0.0.1 / localhost: the
page must work offline) and fails on error outputs of cells, on uncaught page errors and on
console errors (JupyterLab 4.6 with this venv's extensions logs none, so there is no
allow-list). Every wait is bounded and the whole test stays within ``TEST_BUDGET``.
"""

from __future__ import annotations

import json
import html
import math
import os
import secrets
import shutil
import socket
import subprocess
import sys
import tempfile
import time
import urllib.error
import urllib.request
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path
from urllib.parse import urlparse

import numpy as np
import pytest

REPO = Path(__file__).resolve().parents[2]
BOOK = REPO / "book"
PAGE = "bernstein.md"  # inside BOOK; opened as "book/bernstein.md" below the server root

FIGURE = "C2.E1-convexity"
SOURCE = f"{FIGURE}/curve"
LABEL = "ε"
EPS_INITIAL = 1.0
EPS_STEP = 0.05

CHROMIUM = "/usr/bin/chromium"
CHROMIUM_ARGS = ["--no-sandbox", "--disable-gpu", "--disable-background-networking",
                 "--disable-component-update", "--no-first-run", "--disable-sync",
                 "--no-proxy-server", "--disable-quic"]
LOCAL_HOSTS = {"127.0.0.1", "localhost"}
TEST_BUDGET = 170.0  # seconds for the whole test, cleanup excluded

# Only what JupyterLab itself would otherwise ask the internet for is turned off.
OVERRIDES = {
    "@jupyterlab/apputils-extension:notification": {"fetchNews": "false", "checkForUpdates": False},
    "@jupyterlab/extensionmanager-extension:plugin": {"enabled": False},
}

# -- JavaScript run in the page -------------------------------------------------------------

_OPEN_JS = """
async ([path, ms]) => {
  const open = async () => {
    await window.jupyterapp.restored;
    const widget = await window.jupyterapp.commands.execute(
        'docmanager:open', {path, factory: 'Notebook'});
    await widget.context.ready;
    await widget.sessionContext.ready;
    window.__cagdNotebook = widget;
    return widget.context.path;
  };
  const late = new Promise((_, reject) => setTimeout(
      () => reject(new Error(`opening ${path} took more than ${ms} ms`)), ms));
  return await Promise.race([open(), late]);
}
"""

_KERNEL_IDLE_JS = """
() => {
  const w = window.__cagdNotebook;
  const k = w && w.sessionContext.session && w.sessionContext.session.kernel;
  return !!k && k.connectionStatus === 'connected' && k.status === 'idle';
}
"""

# not awaited: the command's promise settles only when every cell has run
_RUN_ALL_JS = """
() => {
  const w = window.__cagdNotebook;
  window.jupyterapp.shell.activateById(w.id);
  window.jupyterapp.commands.execute('notebook:run-all-cells').catch(
      e => console.error(`notebook:run-all-cells failed: ${e}`));
}
"""

# The data of every Bokeh model called `name`, one entry per document holding it.
_SOURCE_JS = """
(name) => {
  if (!window.Bokeh || !window.Bokeh.documents) return [];
  const out = [];
  for (const doc of window.Bokeh.documents) {
    const model = doc.get_model_by_name(name);
    if (model === null || model === undefined) continue;
    const data = model.data instanceof Map ? Object.fromEntries(model.data) : model.data;
    const plain = {};
    for (const [k, v] of Object.entries(data)) plain[k] = Array.from(v);
    out.push(plain);
  }
  return out;
}
"""

# The number of code cells that have not run yet and the errors of those that have.
_CELLS_JS = """
() => {
  const w = window.__cagdNotebook;
  const cells = w.content.model.cells;
  let pending = 0, code = 0;
  const errors = [];
  for (let i = 0; i < cells.length; i++) {
    const cell = cells.get(i);
    if (cell.type !== 'code') continue;
    code++;
    if (cell.executionCount === null || cell.executionCount === undefined) pending++;
    const tags = cell.getMetadata('tags') || [];
    for (const o of cell.outputs.toJSON()) {
      if (o.output_type === 'error' && !tags.includes('raises-exception')) {
        errors.push(`cell ${i}: ${o.ename}: ${o.evalue}`);
      }
    }
  }
  return {code, pending, errors};
}
"""


# -- helpers ---------------------------------------------------------------------------------

def _free_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


_opener = urllib.request.build_opener(urllib.request.ProxyHandler({}))  # never via a proxy


def _api(base: str, token: str, path: str, method: str = "GET", timeout: float = 5.0):
    request = urllib.request.Request(base + path, method=method,
                                     headers={"Authorization": f"token {token}"})
    with _opener.open(request, timeout=timeout) as response:
        body = response.read()
    return json.loads(body) if body else None


def _expected_curve(eps: float) -> np.ndarray:
    from cagd import bernstein
    from cagd.plot.figures import bernstein as bernstein_figures

    return bernstein.evaluate([1.0, 0.0, eps, 0.0, 1.0], bernstein_figures.T)


def _expected_verdict(eps: float):
    from cagd.plot.figures import bernstein as bernstein_figures

    return bernstein_figures.convexity_figure().compute(eps=eps)["verdict"]["text"]


def _start_server(tmp: Path, root: Path, port: int, token: str, log):
    home, config, data, runtime = (tmp / d for d in ("home", "config", "data", "runtime"))
    settings = tmp / "app-settings"
    for d in (home, config, data, runtime, settings):
        d.mkdir()
    (settings / "overrides.json").write_text(json.dumps(OVERRIDES), encoding="utf-8")
    env = dict(os.environ)
    env.pop("CAGD_FIGURES", None)  # the default must be live mode
    for key in ("JUPYTER_TOKEN", "JUPYTER_PATH", "JUPYTER_CONFIG_PATH"):
        env.pop(key, None)
    env.update(
        HOME=str(home),
        # user-level Jupyter dirs only; the venv's share/jupyter and etc/jupyter are
        # found through sys.prefix and keep providing the lab extensions and jupytext
        JUPYTER_CONFIG_DIR=str(config),
        JUPYTER_DATA_DIR=str(data),
        JUPYTER_RUNTIME_DIR=str(runtime),
        IPYTHONDIR=str(home / ".ipython"),
        XDG_CACHE_HOME=str(home / ".cache"),
        PYTHONDONTWRITEBYTECODE="1",  # the kernel imports cagd from the repository
        NO_PROXY="127.0.0.1,localhost", no_proxy="127.0.0.1,localhost",
    )
    command = [
        sys.executable, "-m", "jupyter", "lab", "--no-browser", "--ip=127.0.0.1",
        f"--port={port}", "--ServerApp.port_retries=0", f"--IdentityProvider.token={token}",
        "--allow-root", f"--ServerApp.root_dir={root}",
        "--LabApp.news_url=None",
        "--LabApp.check_for_updates_class=jupyterlab.handlers.announcements.NeverCheckForUpdate",
        "--LabApp.expose_app_in_browser=True",
        f"--LabApp.app_settings_dir={settings}",
    ]
    return subprocess.Popen(command, cwd=root, env=env, stdout=log, stderr=subprocess.STDOUT,
                            stdin=subprocess.DEVNULL)


def _wait_for_server(proc, base: str, token: str, timeout: float, log_path: Path):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if proc.poll() is not None:
            pytest.fail(f"jupyter lab exited with {proc.returncode}:\n{log_path.read_text()[-4000:]}")
        try:
            _api(base, token, "/api/status", timeout=2.0)
            return
        except (urllib.error.URLError, ConnectionError, OSError):
            time.sleep(0.25)
    pytest.fail(f"jupyter lab did not answer within {timeout:.0f} s:\n{log_path.read_text()[-4000:]}")


def _stop_server(proc, base: str, token: str, log_path: Path) -> list[str]:
    problems = []
    try:
        for session in _api(base, token, "/api/sessions") or []:
            _api(base, token, f"/api/sessions/{session['id']}", method="DELETE", timeout=10.0)
    except Exception as error:  # the server may already be gone; still stop it below
        problems.append(f"deleting sessions: {error!r}")
    proc.terminate()
    try:
        proc.wait(timeout=15)
    except subprocess.TimeoutExpired:
        problems.append("jupyter lab ignored SIGTERM; killed")
        proc.kill()
        proc.wait(timeout=10)
    return problems


# -- the JupyterLab run shared by the tests -------------------------------------------------

def _in_jupyterlab(page_name: str, scenario) -> None:
    """Start a private JupyterLab, open ``book/<page_name>`` as a notebook, run all its cells
    (none may fail), then call ``scenario(page, wait, remaining)`` in the browser thread; at
    the end, fail on requests outside 127.0.0.1, page errors and console errors."""
    page_file = BOOK / page_name
    # no fallback: the real book page must exist
    assert page_file.is_file(), f"{page_file} is missing: the live-mode test opens the real book page"
    if not Path(CHROMIUM).exists():
        pytest.fail(f"{CHROMIUM} is missing (the test never downloads a browser)")
    from playwright.sync_api import TimeoutError as PlaywrightTimeout
    from playwright.sync_api import sync_playwright

    started = time.monotonic()

    def remaining(limit: float) -> float:
        """A wait of at most `limit` seconds that keeps the whole test within its budget."""
        left = TEST_BUDGET - (time.monotonic() - started)
        if left <= 1:
            pytest.fail(f"the test ran out of its {TEST_BUDGET:.0f} s budget")
        return min(limit, left)

    tmp = Path(tempfile.mkdtemp(prefix="cagd-jupyterlab-"))
    root = tmp / "root"
    root.mkdir()
    shutil.copytree(BOOK, root / "book", ignore=shutil.ignore_patterns(
        "_build", ".ipynb_checkpoints", "__pycache__", ".jupyter_cache", "*.pyc"))
    port, token = _free_port(), secrets.token_hex(16)
    base = f"http://127.0.0.1:{port}"
    log_path = tmp / "jupyter.log"
    log = open(log_path, "wb")

    requests: list[str] = []
    console_errors: list[str] = []
    page_errors: list[str] = []
    proc = None
    try:
        proc = _start_server(tmp, root, port, token, log)
        _wait_for_server(proc, base, token, remaining(60), log_path)

        def drive():
            """The browser part; in its own thread, since Playwright's sync API refuses to
            start while another sync_playwright() is active in this thread (as the session
            `browser` fixture of the site tests may be)."""
            with sync_playwright() as p:
                browser = p.chromium.launch(executable_path=CHROMIUM, headless=True, args=CHROMIUM_ARGS)
                try:
                    context = browser.new_context(viewport={"width": 1400, "height": 1000})
                    context.on("request", lambda r: requests.append(r.url))
                    page = context.new_page()
                    page.on("websocket", lambda ws: requests.append(ws.url))
                    page.on("console", lambda m: m.type == "error" and console_errors.append(
                        f"{m.text} [{m.location.get('url', '')}:{m.location.get('lineNumber', '')}]"))
                    page.on("pageerror", lambda e: page_errors.append(str(e)))

                    def wait(what: str, js: str, limit: float, arg=None, polling=200):
                        """page.wait_for_function, failing with what was awaited and what went wrong."""
                        timeout = remaining(limit)
                        try:
                            page.wait_for_function(js, arg=arg, timeout=timeout * 1000, polling=polling)
                        except PlaywrightTimeout:
                            pytest.fail(f"{what}: not within {timeout:.0f} s\npage errors: {page_errors}\n"
                                        f"console errors: {console_errors}\n"
                                        f"server log:\n{log_path.read_text(errors='replace')[-3000:]}")

                    page.goto(f"{base}/lab?reset&token={token}", timeout=remaining(60) * 1000)
                    wait("JupyterLab starts (window.jupyterapp)", "() => !!window.jupyterapp", 60)
                    opened = page.evaluate(_OPEN_JS, [f"book/{page_name}", remaining(60) * 1000])
                    assert opened == f"book/{page_name}"
                    wait("the notebook's kernel is idle", _KERNEL_IDLE_JS, 60)

                    page.evaluate(_RUN_ALL_JS)
                    # every code cell of the page has run (or one failed), then none of them failed
                    wait("all cells run", f"() => {{ const s = ({_CELLS_JS})();"
                                          " return s.pending === 0 || s.errors.length > 0; }", 90, polling=250)
                    wait("the kernel is idle after running all cells", _KERNEL_IDLE_JS, 30)
                    cells = page.evaluate(_CELLS_JS)
                    assert not cells["errors"], f"cells of {page_name} failed in JupyterLab: {cells['errors']}"
                    assert cells["pending"] == 0, f"cells of {page_name} did not run: {cells}"
                    scenario(page, wait, remaining)
                finally:
                    browser.close()

        with ThreadPoolExecutor(max_workers=1) as pool:
            pool.submit(drive).result()

        outside = [u for u in requests if urlparse(u).scheme not in ("data", "blob", "about")
                   and urlparse(u).hostname not in LOCAL_HOSTS]
        assert not outside, f"the page made requests outside 127.0.0.1/localhost: {outside}"
        assert not page_errors, f"uncaught errors in the page: {page_errors}"
        # JupyterLab 4.6 with these extensions logs no console error on this machine, so any
        # error (a failed request, a widget or BokehJS failure) is a regression
        assert not console_errors, "console errors:\n  " + "\n  ".join(console_errors)
        print(f"{len(requests)} requests, all to 127.0.0.1; "
              f"runtime {time.monotonic() - started:.1f} s")
    finally:
        problems = _stop_server(proc, base, token, log_path) if proc is not None else []
        log.close()
        shutil.rmtree(tmp, ignore_errors=True)
        if problems:
            print("cleanup:", *problems, sep="\n  ")


def _figure_slider(page, remaining, figure: str, label: str):
    """The ipywidgets slider labelled `label` in the VBox whose caption names `figure`,
    scrolled into view (off-screen cells are not rendered: JupyterLab's windowing)."""
    box = page.locator(".widget-vbox").filter(has=page.locator(".widget-html", has_text=figure))
    assert box.count() == 1, f"{box.count()} widget boxes carry the caption {figure!r}"
    slider = box.locator(".widget-slider").filter(has=page.locator(".widget-label", has_text=label))
    assert slider.count() == 1, f"{slider.count()} sliders labelled {label!r} in {figure}"
    slider.locator(".noUi-handle").scroll_into_view_if_needed(timeout=remaining(10) * 1000)
    return slider


def _step_right(page, wait, remaining, figure: str, label: str, shown, now: str):
    """Press ArrowRight on the slider ``label`` of ``figure``, whose readout must show ``shown``
    (a number, or a string for a selection slider) before and satisfy the JS test ``now`` after."""
    slider = _figure_slider(page, remaining, figure, label)
    readout = slider.locator(".widget-readout")
    if isinstance(shown, str):
        assert readout.text_content().strip() == shown
    else:
        assert float(readout.text_content()) == pytest.approx(shown)
    handle = slider.locator(".noUi-handle")
    handle.focus()
    handle.press("ArrowRight")
    wait(f"the {label} readout of {figure} moves one step", now, 10, arg=readout.element_handle())
    return readout


def _readout_near(value: float) -> str:
    return "(el) => Math.abs(parseFloat(el.textContent) - %r) < 1e-9" % value


# A pointer must move more than 5 px (UIGestures.move_threshold in bokeh.js) within 300 ms of
# being pressed to start a drag; the tests' first move after a press goes this far in one event.
BOKEH_MOVE_PX = 10

# -- the tests -------------------------------------------------------------------------------

@pytest.mark.browser
def test_live_slider_recomputes_in_jupyterlab():
    def scenario(page, wait, remaining):
        wait(f"the widgets render and BokehJS holds {SOURCE!r}",
             "(name) => !!document.querySelector('.widget-slider') && !!window.Bokeh"
             " && !!window.Bokeh.documents"
             " && window.Bokeh.documents.some(d => d.get_model_by_name(name) !== null)",
             60, arg=SOURCE, polling=250)

        before = page.evaluate(_SOURCE_JS, SOURCE)
        assert len(before) == 1, f"{len(before)} Bokeh documents hold {SOURCE!r}"
        np.testing.assert_allclose(before[0]["y"], _expected_curve(EPS_INITIAL), rtol=0, atol=1e-12)

        # the ε slider of this figure: in the VBox whose caption names the figure
        eps = EPS_INITIAL + EPS_STEP
        readout = _step_right(page, wait, remaining, FIGURE, LABEL, EPS_INITIAL, _readout_near(eps))
        # the observer ran compute() in the kernel and the new data reached BokehJS
        wait(f"the kernel's observer updates {SOURCE!r} in BokehJS",
             "([name, y0]) => { const d = window.Bokeh.documents"
             ".map(doc => doc.get_model_by_name(name)).filter(m => m);"
             " return d.length > 0 && d.every(m => m.data.y[60] !== y0); }",
             30, arg=[SOURCE, before[0]["y"][60]], polling=100)
        after = page.evaluate(_SOURCE_JS, SOURCE)
        assert len(after) == 1
        expected = _expected_curve(eps)
        assert not np.allclose(expected, before[0]["y"]), "ε did not change the curve"
        np.testing.assert_allclose(after[0]["x"], before[0]["x"], rtol=0, atol=0)
        np.testing.assert_allclose(after[0]["y"], expected, rtol=0, atol=1e-12)
        assert not math.isclose(after[0]["y"][60], before[0]["y"][60])

        # the verdict text follows too (same round trip, another source: its message may come a
        # moment after the curve's on a loaded machine)
        wait("the kernel's observer updates the verdict",
             "([name, text]) => window.Bokeh.documents.map(d => d.get_model_by_name(name)).filter(m => m)"
             ".some(m => m.data.text[0] === text)", 10,
             arg=[f"{FIGURE}/verdict", _expected_verdict(eps)[0]], polling=100)
        verdict = page.evaluate(_SOURCE_JS, f"{FIGURE}/verdict")
        assert verdict and verdict[0]["text"] == list(_expected_verdict(eps))
        # and the line of text above the plots, linked to that source in BokehJS
        wait("the readout shows the new verdict",
             "([name, text]) => window.Bokeh.documents.map(d => d.get_model_by_name(name))"
             ".some(m => m && m.text === text)", 10,
             arg=[f"{FIGURE}/readout/verdict", html.escape(_expected_verdict(eps)[0], quote=False)])

    _in_jupyterlab(PAGE, scenario)


# The screen position of point `i` of source `pts` in the plot `plot` (found, as in
# test_site.py, by walking the Bokeh views from Bokeh.index.roots via child_views).
_POINT_XY_JS = """
([plot, pts, i]) => {
  for (const doc of Bokeh.documents) {
    const model = doc.get_model_by_name(plot);
    if (!model) continue;
    let found = null;
    const walk = (v) => { if (!v || found) return; if (v.model === model) { found = v; return; }
                          for (const c of (v.child_views || [])) walk(c); };
    for (const root of Bokeh.index.roots) walk(root);
    if (!found) continue;
    const s = doc.get_model_by_name(pts);
    const r = found.canvas_view.el.getBoundingClientRect();
    return [r.left + found.frame.x_scale.compute(s.data.x[i]),
            r.top + found.frame.y_scale.compute(s.data.y[i])];
  }
  return null;
}
"""

def _settled_point_xy(page, plot: str, points: str, i: int, limit: float = 15.0):
    """The screen position of point ``i`` once it stops moving: after a scroll JupyterLab may
    still render cells and MathJax typeset formulas above the plot, shifting it."""
    deadline = time.monotonic() + limit
    last = page.evaluate(_POINT_XY_JS, [plot, points, i])
    while time.monotonic() < deadline:
        page.wait_for_timeout(300)
        now = page.evaluate(_POINT_XY_JS, [plot, points, i])
        if now is not None and now == last:
            return now
        last = now
    raise AssertionError(f"point {i} of {points!r} in {plot!r} kept moving on the screen for {limit} s")


# scroll the Bokeh plot of that name into the middle of the window
_SCROLL_TO_PLOT_JS = """(plot) => { for (const doc of Bokeh.documents) {
    const m = doc.get_model_by_name(plot); if (!m) continue;
    const walk = (v) => { if (!v) return null; if (v.model === m) return v;
      for (const c of (v.child_views || [])) { const f = walk(c); if (f) return f; } return null; };
    for (const r of Bokeh.index.roots) { const v = walk(r); if (v) { v.el.scrollIntoView({block: 'center'}); return; } } } }"""

# true once the named source's first (x, y) differs from `xy0` in every document holding it
_MOVED_JS = """
([name, xy0]) => { const d = window.Bokeh.documents.map(doc => doc.get_model_by_name(name))
                   .filter(m => m);
                   return d.length > 0 && d.every(m => m.data.x[0] !== xy0[0] || m.data.y[0] !== xy0[1]); }
"""

DC_FIGURE = "C3.T3.1-de-casteljau"
DC_PAGE = "bezier-curves.md"
DC_POINT = f"{DC_FIGURE}/level 3"  # P(t)
DC_POINTS = f"{DC_FIGURE}/points"
T_INITIAL, T_STEP = 0.40, 0.02


@pytest.mark.browser
def test_live_drag_with_slider_in_jupyterlab():
    """The de Casteljau figure has draggable points AND the t slider. In live mode the t slider
    is recomputed by Python, which also sends the drag callback the cagd matrices of the new t;
    a drag is then redrawn in the browser by the same JavaScript as the static page, at the
    current t (not the initial one)."""
    from cagd import curves
    from cagd.plot.figures import bezier_curves

    def scenario(page, wait, remaining):
        wait(f"the widgets render and BokehJS holds {DC_POINT!r}",
             "(name) => !!document.querySelector('.widget-slider') && !!window.Bokeh"
             " && !!window.Bokeh.documents"
             " && window.Bokeh.documents.some(d => d.get_model_by_name(name) !== null)",
             60, arg=DC_POINT, polling=250)
        start = page.evaluate(_SOURCE_JS, DC_POINT)
        assert len(start) == 1, f"{len(start)} Bokeh documents hold {DC_POINT!r}"
        np.testing.assert_allclose([start[0]["x"][0], start[0]["y"][0]],
                                   curves.evaluate(bezier_curves.CUBIC, T_INITIAL), rtol=0, atol=1e-12)

        # (1) the t slider one step right: Python recomputes P(t) at t = 0.42 (and the drag matrices)
        t = T_INITIAL + T_STEP
        readout = _step_right(page, wait, remaining, DC_FIGURE, "t", T_INITIAL, _readout_near(t))
        wait(f"the kernel's observer updates {DC_POINT!r} after t moved", _MOVED_JS, 30,
             arg=[DC_POINT, [start[0]["x"][0], start[0]["y"][0]]], polling=100)
        moved = page.evaluate(_SOURCE_JS, DC_POINT)
        np.testing.assert_allclose([moved[0]["x"][0], moved[0]["y"][0]],
                                   curves.evaluate(bezier_curves.CUBIC, t), rtol=0, atol=1e-12)

        # (2) drag control point 1 with the mouse: P(t) follows at the current t
        plot = f"{DC_FIGURE}/drag-plot"
        page.evaluate(_SCROLL_TO_PLOT_JS, plot)
        xy = _settled_point_xy(page, plot, DC_POINTS, 1)
        page.mouse.move(*xy)
        page.mouse.down()
        page.mouse.move(xy[0] + 2, xy[1] + BOKEH_MOVE_PX)  # off at once (see BOKEH_MOVE_PX)
        page.mouse.move(xy[0] + 4, xy[1] + 20, steps=2)
        page.mouse.move(xy[0] + 8, xy[1] + 45, steps=4)
        page.mouse.up()
        wait(f"{DC_POINT!r} follows the drag", _MOVED_JS, 30,
             arg=[DC_POINT, [moved[0]["x"][0], moved[0]["y"][0]]], polling=100)
        page.wait_for_timeout(500)  # the last of the drag's updates settles
        points = page.evaluate(_SOURCE_JS, DC_POINTS)
        assert len(points) == 1
        dragged = np.column_stack([points[0]["x"], points[0]["y"]])
        assert not np.allclose(dragged, bezier_curves.CUBIC), "the drag did not move a control point"
        np.testing.assert_allclose(dragged[[0, 2, 3]], bezier_curves.CUBIC[[0, 2, 3]], rtol=0, atol=0)
        after = page.evaluate(_SOURCE_JS, DC_POINT)
        at_t = curves.evaluate(dragged, t)
        at_initial = curves.evaluate(dragged, T_INITIAL)
        got = [after[0]["x"][0], after[0]["y"][0]]
        assert not np.allclose(got, at_initial, rtol=0, atol=1e-9), \
            f"P(t) was recomputed at the initial t = {T_INITIAL}, not at the current t = {t}"
        np.testing.assert_allclose(got, at_t, rtol=0, atol=1e-12)
        assert float(readout.text_content()) == pytest.approx(t)

    _in_jupyterlab(DC_PAGE, scenario)


RC_PAGE = "rational-curves.md"
QC_FIGURE = "C4.1-quarter-circle"
FARIN_FIGURE = "S3.2-farin-points"


def _xy(data) -> np.ndarray:
    return np.column_stack([data["x"], data["y"]])


@pytest.mark.browser
def test_live_lambda0_stop_and_farin_drag_in_jupyterlab():
    """Chapter 4 live. The λ slider (an ipywidgets SelectionSlider: λ0 is a stop of its own)
    starts at λ0 and one step right is 17/30, recomputed by Python. Dragging a Farin point
    along its edge runs the handles' callback (nearest stop, product of ratios) in BokehJS:
    the weights must then be cagd's weights of the Farin points where the handles stopped."""
    from cagd import bernstein, circle, rational
    from cagd.plot.figures import rational_curves

    curve, farin = f"{QC_FIGURE}/curve", f"{FARIN_FIGURE}/farin"
    points_name, rational_curve = f"{FARIN_FIGURE}/points", f"{FARIN_FIGURE}/curve"

    def scenario(page, wait, remaining):
        wait("the widgets render and BokehJS holds both figures",
             "(names) => !!document.querySelector('.widget-slider') && !!window.Bokeh"
             " && !!window.Bokeh.documents"
             " && names.every(n => window.Bokeh.documents.some(d => d.get_model_by_name(n) !== null))",
             60, arg=[curve, farin], polling=250)

        # (1) λ starts at λ0 exactly; ArrowRight goes to the next stop, 17/30
        start = page.evaluate(_SOURCE_JS, curve)
        assert len(start) == 1
        np.testing.assert_allclose(_xy(start[0]), bernstein.evaluate(
            circle.quarter_circle_cubic(circle.LAMBDA0), rational_curves.T), rtol=0, atol=1e-12)
        _step_right(page, wait, remaining, QC_FIGURE, "λ", "0.5523", "(el) => el.textContent.trim() === '0.5667'")
        wait(f"the kernel's observer updates {curve!r}", _MOVED_JS, 30,
             arg=[curve, [start[0]["x"][1], start[0]["y"][1]]], polling=100)
        page.wait_for_timeout(300)
        moved = page.evaluate(_SOURCE_JS, curve)
        np.testing.assert_allclose(_xy(moved[0]), bernstein.evaluate(
            circle.quarter_circle_cubic(17 / 30), rational_curves.T), rtol=0, atol=1e-12)

        # (2) drag Farin point 0 most of the way toward b_1
        plot = f"{FARIN_FIGURE}/drag-plot"
        page.evaluate(_SCROLL_TO_PLOT_JS, plot)
        before = page.evaluate(_SOURCE_JS, points_name)
        xy = _settled_point_xy(page, plot, farin, 0)
        b1 = page.evaluate(_POINT_XY_JS, [plot, points_name, 1])
        # press and move off at once, farther than BOKEH_MOVE_PX: BokehJS takes a pointer that has
        # not moved that far within 300 ms of the press as a press, not as the start of a drag (on
        # a loaded machine the next mouse event may come later); then slide along the edge
        page.mouse.move(*xy)
        page.mouse.down()
        first = max(0.1, BOKEH_MOVE_PX / math.dist(xy, b1))
        for f in [first] + [0.1 * k for k in range(2, 7) if 0.1 * k > first]:
            page.mouse.move(xy[0] + f * (b1[0] - xy[0]), xy[1] + f * (b1[1] - xy[1]), steps=1 if f == first else 3)
        page.mouse.up()
        wait("the weights follow the drag",
             "([name, w]) => Bokeh.documents.map(d => d.get_model_by_name(name)).filter(m => m)"
             ".every(m => Array.from(m.data.w).some((v, i) => v !== w[i]))", 30,
             arg=[points_name, before[0]["w"]], polling=100)
        page.wait_for_timeout(300)
        shown = page.evaluate(_SOURCE_JS, farin)[0]
        weights = np.asarray(page.evaluate(_SOURCE_JS, points_name)[0]["w"])
        stops = rational_curves.farin_points_figure().drag.handles.tracks
        for i, point in enumerate(_xy(shown)):  # every handle sits on a stop of its own edge
            assert np.abs(stops[i] - point).sum(axis=1).min() < 1e-12, f"Farin point {i} is off its stops"
        np.testing.assert_allclose(weights, rational.weights_from_farin_points(rational_curves.FARIN_CUBIC, _xy(shown)),
                                   rtol=1e-9)
        assert weights[1] > 2 * before[0]["w"][1], "moving f_0 toward b_1 must raise w_1"
        np.testing.assert_allclose(_xy(page.evaluate(_SOURCE_JS, rational_curve)[0]),
                                   rational.evaluate(rational_curves.FARIN_CUBIC, weights, rational_curves.T), rtol=0, atol=1e-9)

    _in_jupyterlab(RC_PAGE, scenario)


# -- Chapter 5: the 3-D view in live mode -----------------------------------------------------

TP_PAGE = "triangular-patches.md"
PATCH_FIGURE = "C5.3-cubic-patch"
DC3_FIGURE = "C5.T5.1-de-casteljau"

# Python run in the notebook's kernel: what the kernel's copy of a displayed figure holds (the
# box of cagd.plot.live.widget, found among the live ipywidgets), printed as one line of JSON.
_KERNEL_PROBE = """
def _cagd_probe(fid):
    import json
    from ipywidgets.widgets import widget
    boxes = [w for w in list(widget._instances.values()) if getattr(getattr(w, "cagd_figure", None), "id", None) == fid]
    layout = [c for c in boxes[0].children if hasattr(c, "_model")][0]._model  # the BokehModel's layout
    camera = {k: m.value for k in ("azimuth", "elevation")
              if (m := layout.select_one({"name": f"{fid}/camera/{k}"})) is not None}  # a 3-D view's
    sources = {n: {c: [float(v) for v in s.data[c]] for c in ("x", "y", "z") if c in s.data}
               for n, s in boxes[0].cagd_sources.items()}
    controls = {n: w.value for n, w in boxes[0].cagd_controls.items() if isinstance(w.value, (int, float))}
    print(json.dumps({"boxes": len(boxes), "camera": camera, "sources": sources, "controls": controls}))
_cagd_probe(%r)
del _cagd_probe
"""

# run code in the notebook's kernel (not in a cell) and return what it printed
_KERNEL_RUN_JS = """
async (code) => {
  const kernel = window.__cagdNotebook.sessionContext.session.kernel;
  const future = kernel.requestExecute({code, silent: false, store_history: false});
  const out = [];
  future.onIOPub = (msg) => {
    const t = msg.header.msg_type;
    if (t === 'stream') out.push(msg.content.text);
    if (t === 'error') out.push(`ERROR ${msg.content.ename}: ${msg.content.evalue}`);
  };
  await future.done;
  return out.join('');
}
"""


def _kernel_state(page, fid: str) -> dict:
    text = page.evaluate(_KERNEL_RUN_JS, _KERNEL_PROBE % fid)
    assert not text.startswith("ERROR"), text
    state = json.loads(text)
    assert state["boxes"] == 1, f"the kernel holds {state['boxes']} live boxes of {fid}"
    return state


def _assert_world_computed(fig, shown: dict, **values) -> None:
    """Every world source of the 3-D view of ``fig`` in ``shown`` is what ``fig.compute(**values)``
    gives, and the view paints them as the Python camera does."""
    from tests.browser.test_view3d import assert_painted

    expected = fig.compute(**values)
    for name in fig.view.spec.world_names:
        for column, want in expected[name].items():
            np.testing.assert_allclose(shown["sources"][name][column], want, rtol=0, atol=1e-9,
                                       err_msg=f"{name}.{column} after the drag")
    assert_painted(fig, shown)


def _drag_net_point_up(page, wait, fid: str, index: int, z0: float) -> None:
    """Drag net point ``index`` of the 3-D view of ``fid`` 40 px up on the screen, until its
    world height (``z0`` before) changes."""
    xy = _settled_point_xy(page, f"{fid}/drag-plot", f"{fid}/screen/points", index)
    page.mouse.move(*xy)
    page.mouse.down()
    # off at once, farther than BOKEH_MOVE_PX (else a press, see the Farin drag), then up in steps
    for dy in (BOKEH_MOVE_PX, 16, 22, 28, 34, 40):
        page.mouse.move(xy[0] + 0.5, xy[1] - dy)
    page.mouse.up()
    wait("the dragged height reaches the world net",
         "([fid, i, z]) => view3dModel(fid + '/net').data.z[i] !== z", 10, arg=[fid, index, z0], polling=100)
    page.wait_for_timeout(300)  # the last of the drag's updates settles


def _one_document(page, names):
    """Every model of ``names`` sits in exactly one Bokeh document (a figure rendered once)."""
    counts = page.evaluate("(names) => names.map(n => Bokeh.documents.filter(d => d.get_model_by_name(n)).length)",
                           names)
    assert counts == [1] * len(names), dict(zip(names, counts))


def _same_points(got: dict, want: np.ndarray, where: str):
    """The polyline's vertices and the points ``want`` are the same set (a path may repeat points)."""
    xyz = np.column_stack([got[c] for c in ("x", "y", "z")])
    far = lambda a, b: np.abs(a[:, None, :] - b[None, :, :]).max(axis=2).min(axis=1).max()  # noqa: E731
    assert far(xyz, want) < 1e-12 and far(want, xyz) < 1e-12, f"{where}: {xyz} is not {want}"


@pytest.mark.browser
def test_live_3d_view_camera_drag_and_slider_in_jupyterlab():
    """Chapter 5 live, on one JupyterLab. C5.3: the view's own Bokeh camera slider repaints in the
    browser exactly as the Python camera (view3d.paint) says; a net point dragged up in the view
    lifts one height, the surface is cagd's patch of the new heights, and the kernel's copy of
    the figure holds them (BokehModel syncs the drag back). C5.T5.1: the ipywidgets u₁ slider is
    recomputed by the kernel, the levels are cagd's de Casteljau at the new point, and the view
    repaints them."""
    from cagd import triangular
    from cagd.plot import REGISTRY
    from cagd.plot.figures import triangular_patches
    from tests.browser.test_view3d import READ, assert_painted

    patch_fig, dc_fig = REGISTRY[PATCH_FIGURE](), REGISTRY[DC3_FIGURE]()
    # where the camera starts and one step of its azimuth slider, as the builder set them
    camera0 = {"azimuth": patch_fig.view.azimuth.value, "elevation": patch_fig.view.elevation.value}
    camera1 = dict(camera0, azimuth=camera0["azimuth"] + patch_fig.view.azimuth.step)
    assert camera1["azimuth"] <= patch_fig.view.azimuth.end
    u1_slider = next(c for c in dc_fig.controls if c.name == "u1")
    u2_value = next(c for c in dc_fig.controls if c.name == "u2").value
    domain, sample_nodes = triangular_patches.DOMAIN, triangular.nodes(triangular_patches.SAMPLES)

    def scenario(page, wait, remaining):
        def read(fid):  # every source and camera slider of the figure, as in the static test
            return page.evaluate("p => view3dRead(p)", fid)

        names = [f"{PATCH_FIGURE}/screen/surface", f"{DC3_FIGURE}/screen/surface", f"{DC3_FIGURE}/level 1"]
        wait("the widgets render and BokehJS holds both 3-D figures",
             "(names) => !!document.querySelector('.widget-slider') && !!window.Bokeh && !!window.Bokeh.documents"
             " && names.every(n => window.Bokeh.documents.some(d => d.get_model_by_name(n) !== null))",
             60, arg=names, polling=250)
        page.evaluate(READ)  # view3dRead, view3dHandle, view3dModel as in the static test
        _one_document(page, names)

        # (1) the camera: the view's Bokeh azimuth slider, one step to the right
        fid = PATCH_FIGURE
        page.evaluate(_SCROLL_TO_PLOT_JS, f"{fid}/drag-plot")
        first = read(fid)
        assert first["camera"] == camera0
        assert_painted(patch_fig, first, tol=1e-6)  # the initial screen data are rounded to 1e-6
        handle = page.evaluate_handle("n => view3dHandle(n)", f"{fid}/camera/azimuth").as_element()
        assert handle is not None, "no handle on the azimuth slider of the live view"
        handle.scroll_into_view_if_needed(timeout=remaining(10) * 1000)
        handle.press("ArrowRight")
        wait(f"the view repaints at azimuth {camera1['azimuth']}",
             "([fid, a, xs]) => view3dModel(fid + '/camera/azimuth').value === a"
             " && JSON.stringify(Array.from(view3dModel(fid + '/screen/surface').data.xs[0])) !== xs",
             10, arg=[fid, camera1["azimuth"], json.dumps(first["sources"]["screen/surface"]["xs"][0])], polling=100)
        turned = read(fid)
        assert turned["camera"] == camera1
        assert turned["sources"]["net"] == first["sources"]["net"]  # turning moves no data
        assert_painted(patch_fig, turned)

        # (2) drag the inner net point b111 (or another visible one) 40 px up on the screen
        points = turned["sources"]["screen/points"]
        index = next((i for i in (4, 1, 2, 3, 5, 7, 8) if not points["hidden"][i]), None)
        assert index is not None, "the surface hides every net point but the corners at this camera"
        _drag_net_point_up(page, wait, fid, index, turned["sources"]["net"]["z"][index])
        dragged = read(fid)
        net_before, net_after = turned["sources"]["net"], dragged["sources"]["net"]
        assert dragged["camera"] == turned["camera"]  # dragging a point does not turn the camera
        assert net_after["x"] == net_before["x"] and net_after["y"] == net_before["y"]
        moved = [i for i, (a, b) in enumerate(zip(net_before["z"], net_after["z"])) if a != b]
        assert moved == [index], f"heights changed at {moved}, expected only at {index}"
        assert net_after["z"][index] > net_before["z"][index] + 0.1, "dragged up, the height must rise"
        heights = np.array(net_after["z"])
        # the surface is cagd's patch of the new heights (computed here, not by the figure) ...
        surface = dragged["sources"]["surface"]
        np.testing.assert_allclose(surface["z"], triangular.evaluate(heights, sample_nodes), rtol=0, atol=1e-9)
        gradient = triangular.gradient(heights, sample_nodes, domain)
        np.testing.assert_allclose(surface["nx"], -gradient[:, 0], rtol=0, atol=1e-9)
        np.testing.assert_allclose(surface["ny"], -gradient[:, 1], rtol=0, atol=1e-9)
        # ... every world source is what compute() gives for them, and the view paints them
        _assert_world_computed(patch_fig, dragged, heights=heights)
        # the kernel's copy of the figure: the camera and the dragged heights came back from the page
        kernel = _kernel_state(page, fid)
        assert kernel["camera"] == camera1
        assert kernel["sources"]["net"]["z"] == net_after["z"]
        np.testing.assert_allclose(kernel["sources"]["surface"]["z"], triangular.evaluate(heights, sample_nodes),
                                   rtol=0, atol=1e-9)

        # (3) C5.T5.1: the u₁ slider (ipywidgets) one step right; the kernel recomputes
        fid = DC3_FIGURE
        before = read(fid)
        u1, u2 = u1_slider.value + u1_slider.step, u2_value
        # (the readout shows two decimals, 0.38 for 0.375; the levels below tell what the kernel took)
        _step_right(page, wait, remaining, fid, u1_slider.label, u1_slider.value,
                    "(el) => Math.abs(parseFloat(el.textContent) - %r) <= 0.0051" % u1)
        wait(f"the kernel's observer updates {fid}/level 2", _MOVED_JS, 30,
             arg=[f"{fid}/level 2", [before["sources"]["level 2"]["x"][0], before["sources"]["level 2"]["y"][0]]],
             polling=100)
        page.wait_for_timeout(300)  # every source of the same update has arrived
        shown = read(fid)
        P = np.array([u1, u2, 1 - u1 - u2])
        levels = triangular.de_casteljau(triangular.control_points(triangular_patches.CHANG_CUBIC, domain), P)
        value = float(triangular.evaluate(triangular_patches.CHANG_CUBIC, P))
        assert levels[3][0][2] == pytest.approx(value, abs=1e-12)  # de Casteljau's last level is the patch
        _same_points(shown["sources"]["level 1"], levels[1], "level 1")
        _same_points(shown["sources"]["level 2"], levels[2], "level 2")
        height = shown["sources"]["height"]
        np.testing.assert_allclose([height[c][-1] for c in ("x", "y", "z")], levels[3][0], rtol=0, atol=1e-12)
        assert shown["sources"]["surface"] == before["sources"]["surface"]  # P moves, the patch does not
        readout = page.evaluate(_SOURCE_JS, f"{fid}/readout")
        assert readout == [{"text": [triangular_patches.de_casteljau_readout(P, value)]}]
        assert f"{value:.6g}".replace("-", "−") in readout[0]["text"][0]  # the value, as cagd evaluates it
        wait("the line of text shows the new P",
             "([name, text]) => Bokeh.documents.map(d => d.get_model_by_name(name)).some(m => m && m.text === text)",
             10, arg=[f"{fid}/readout/readout", html.escape(readout[0]["text"][0], quote=False)])
        # the view repainted the kernel's new levels at its camera
        assert shown["sources"]["screen/curves"] != before["sources"]["screen/curves"]
        assert_painted(dc_fig, shown)

    _in_jupyterlab(TP_PAGE, scenario)


# -- Chapter 7: a quadratic patch and its positivity decision, live ---------------------------

POS_PAGE = "triangle-positivity.md"
QUADRATIC_FIGURE = "C7.2-quadratic-decision"
CONV_PAGE = "triangle-convexity.md"
EXPLORER_FIGURE = "C8.T8.3-convexity-explorer"
EXPLORER_OPTION = "2u₁u₂: a saddle"


@pytest.mark.browser
def test_live_chapter7_and_8_figures_in_jupyterlab():
    """Chapter 7 live. C7.2: the ipywidgets slider of the edge coefficient a one step (LIVE_STEP)
    right; the kernel recomputes: the net holds the new a, the surface is the quadratic form
    xᵀKx, K = [[A, c, b], [c, B, a], [b, a, C]], at the surface's nodes (evaluated here, not by
    the figure), and the readout is cagd's decision (patch_positivity) for the new coefficients.
    Chapter 8 live, on a second JupyterLab page. C8.T8.3: the ipywidgets Dropdown of the explorer
    set to another net; the kernel recomputes: the net, the surface and the readout are
    compute()'s for the new option, the net is the option's, and the readout states cagd's verdict."""
    from fractions import Fraction

    from cagd import barycentric, patch_positivity
    from cagd.plot.figures import triangle_positivity as tp
    from cagd.plot.figures import triangular_patches

    fid = QUADRATIC_FIGURE
    fig = tp.quadratic_decision_figure()
    a_slider = next(c for c in fig.controls if c.name == "a")
    a0, a1 = a_slider.value, a_slider.value + tp.LIVE_STEP
    start = tp.chang_net(**tp.WANG_LIU_EXAMPLE)
    names = [f"{fid}/surface", f"{fid}/net", f"{fid}/readout"]

    def scenario(page, wait, remaining):
        wait(f"the widgets render and BokehJS holds {fid}",
             "(names) => !!document.querySelector('.widget-slider') && !!window.Bokeh && !!window.Bokeh.documents"
             " && names.every(n => window.Bokeh.documents.some(d => d.get_model_by_name(n) !== null))",
             60, arg=names, polling=250)
        _one_document(page, names)
        before = {n: page.evaluate(_SOURCE_JS, n)[0] for n in names}
        assert before[f"{fid}/net"]["z"] == list(start)
        assert before[f"{fid}/readout"]["text"] == list(fig.compute(start)["readout"]["text"])

        # the a slider one step right; the kernel's observer recomputes every source
        # (ipywidgets writes the minus sign as U+2212: "−1.00", then "−0.95")
        _step_right(page, wait, remaining, fid, a_slider.label, f"{a0:.2f}".replace("-", "\u2212"),
                    "(el) => Math.abs(parseFloat(el.textContent.replace('\u2212', '-')) - %r) < 1e-9" % a1)
        wait(f"the kernel's observer updates {fid}/surface",
             "([name, z]) => Bokeh.documents.map(d => d.get_model_by_name(name)).filter(m => m)"
             ".every(m => JSON.stringify(Array.from(m.data.z)) !== z)", 30,
             arg=[f"{fid}/surface", json.dumps(before[f"{fid}/surface"]["z"])], polling=100)
        page.wait_for_timeout(300)  # every source of the same update has arrived
        after = {n: page.evaluate(_SOURCE_JS, n)[0] for n in names}

        # the net: only a (b011, index 4) moved, to the slider's new value
        net = np.array(after[f"{fid}/net"]["z"])
        moved = [i for i, (p, q) in enumerate(zip(start, net)) if p != q]
        assert moved == [tp.NET_INDEX["a"]], f"heights changed at {moved}"
        assert net[tp.NET_INDEX["a"]] == pytest.approx(a1, abs=1e-9)
        A, c, b, B, a, C = net
        K = np.array([[A, c, b], [c, B, a], [b, a, C]])
        # the surface: xᵀKx at its nodes, the nodes found back from its (x, y) on the triangle
        surface = after[f"{fid}/surface"]
        xy = np.column_stack([surface["x"], surface["y"]])
        u = np.asarray(barycentric.coordinates(triangular_patches.DOMAIN, xy), dtype=float)
        np.testing.assert_allclose(u.sum(axis=1), 1, rtol=0, atol=1e-12)
        assert u.min() > -1e-12, "a surface node lies outside the triangle"
        np.testing.assert_allclose(surface["z"], np.einsum("ki,ij,kj->k", u, K, u), rtol=0, atol=1e-12)
        assert not np.allclose(surface["z"], before[f"{fid}/surface"]["z"]), "a did not change the surface"

        # the readout: compute()'s text for the new net, which states cagd's decision
        text = fig.compute(net)["readout"]["text"][0]
        assert after[f"{fid}/readout"]["text"] == [text]
        r = patch_positivity.quadratic_positivity([Fraction(float(x)) for x in net])
        assert f"Chang's decision: {r.status.upper()}" in text
        wait("the line of text shows the new decision",
             "([name, text]) => Bokeh.documents.map(d => d.get_model_by_name(name)).some(m => m && m.text === text)",
             10, arg=[f"{fid}/readout/readout", html.escape(text, quote=False)])
        # the kernel's copy of the figure holds the same net
        kernel = _kernel_state(page, fid)
        assert kernel["sources"]["net"]["z"] == list(net)

    _in_jupyterlab(POS_PAGE, scenario)

    # -- Chapter 8: the convexity explorer's Dropdown ------------------------------------------
    from cagd import convexity, triangular
    from cagd.plot.figures import triangle_convexity as tc

    fid8 = EXPLORER_FIGURE
    explorer = tc.convexity_explorer_figure()
    choice = explorer.controls[0]
    option = EXPLORER_OPTION
    assert option != choice.value and option in choice.options
    names8 = [f"{fid8}/surface", f"{fid8}/net", f"{fid8}/readout"]

    def scenario8(page, wait, remaining):
        wait(f"the widgets render and BokehJS holds {fid8}",
             "(names) => !!document.querySelector('.widget-dropdown') && !!window.Bokeh && !!window.Bokeh.documents"
             " && names.every(n => window.Bokeh.documents.some(d => d.get_model_by_name(n) !== null))",
             60, arg=names8, polling=250)
        _one_document(page, names8)
        first = explorer.compute(choice.value)
        before = {n: page.evaluate(_SOURCE_JS, n)[0] for n in names8}
        np.testing.assert_allclose(before[f"{fid8}/net"]["z"], first["net"]["z"], rtol=0, atol=0)
        assert before[f"{fid8}/readout"]["text"] == list(first["readout"]["text"])

        box = page.locator(".widget-vbox").filter(has=page.locator(".widget-html", has_text=fid8))
        assert box.count() == 1, f"{box.count()} widget boxes carry the caption {fid8!r}"
        select = box.locator(".widget-dropdown select")
        assert select.count() == 1, f"{select.count()} dropdowns in {fid8}"
        select.scroll_into_view_if_needed(timeout=remaining(10) * 1000)
        assert select.input_value() == choice.value
        select.select_option(label=option, timeout=remaining(10) * 1000)
        wait(f"the kernel's observer updates {fid8}/net",
             "([name, z]) => Bokeh.documents.map(d => d.get_model_by_name(name)).filter(m => m)"
             ".every(m => JSON.stringify(Array.from(m.data.z)) !== z)", 30,
             arg=[f"{fid8}/net", json.dumps(before[f"{fid8}/net"]["z"])], polling=100)
        page.wait_for_timeout(300)  # every source of the same update has arrived
        after = {n: page.evaluate(_SOURCE_JS, n)[0] for n in names8}

        expected = explorer.compute(option)
        net = tc.EXPLORER_NETS[option]
        np.testing.assert_allclose(after[f"{fid8}/net"]["z"], [float(x) for x in net], rtol=0, atol=0)
        for name in ("net", "surface"):
            for column, values in expected[name].items():
                np.testing.assert_allclose(after[f"{fid8}/{name}"][column], values, rtol=0, atol=1e-12,
                                           err_msg=f"{name}.{column} after choosing {option!r}")
        # the surface is cagd's patch of the chosen net at the sampled nodes
        np.testing.assert_allclose(after[f"{fid8}/surface"]["z"],
                                   triangular.evaluate(np.array(net, dtype=float), triangular.nodes(tc.SAMPLES)),
                                   rtol=0, atol=1e-12)
        text = expected["readout"]["text"][0]
        assert after[f"{fid8}/readout"]["text"] == [text]
        assert text != first["readout"]["text"][0]
        assert f"the patch is {convexity.decide(net).status};" in text
        wait("the line of text shows the new verdict",
             "([name, text]) => Bokeh.documents.map(d => d.get_model_by_name(name)).some(m => m && m.text === text)",
             10, arg=[f"{fid8}/readout/readout", html.escape(text, quote=False)])

    _in_jupyterlab(CONV_PAGE, scenario8)


def _drag_with_mouse(page, xy, sx: int = 1, sy: int = 1):
    """Press at ``xy``, move off at once (BOKEH_MOVE_PX), on to 45 px down (sy = 1) or up
    (sy = −1) and a little right (sx = 1) or left (sx = −1), and release."""
    page.mouse.move(*xy)
    page.mouse.down()
    page.mouse.move(xy[0] + 2 * sx, xy[1] + BOKEH_MOVE_PX * sy)
    page.mouse.move(xy[0] + 4 * sx, xy[1] + 20 * sy, steps=2)
    page.mouse.move(xy[0] + 8 * sx, xy[1] + 45 * sy, steps=4)
    page.mouse.up()


PH_PAGE = "ph-curves.md"
PH_CUBIC_FIGURE = "S0.2-ph-cubic"
PH_QUINTIC_FIGURE = "S0.3-ph-quintic"
PH_LENGTH_FIGURE = "S0.4-arc-length"
PH_OFFSET_FIGURE = "S0.5-offsets"
PH_HERMITE_FIGURE = "S0.6-hermite"

# true once entry `i` of the named source's (x, y) differs from `xy0` in every document holding
# it (a PH curve starts at p0 = 0 whatever moves, so entry 0 does not tell)
_MOVED_AT_JS = """
([name, i, xy0]) => { const d = window.Bokeh.documents.map(doc => doc.get_model_by_name(name))
                      .filter(m => m);
                      return d.length > 0 && d.every(m => m.data.x[i] !== xy0[0] || m.data.y[i] !== xy0[1]); }
"""


@pytest.mark.browser
def test_live_ph_figures_in_jupyterlab():
    """The PH chapter live, every figure (S0.2-S0.6). (1) S0.6: the angle slider of r'(0) of the
    Hermite figure one step right (45° to 50°, a value the static page has no frame for): the
    kernel's ``compute`` must put cagd's good PH quintic for 50° into the browser; then the end
    point p1 dragged (the browser places the curves) and the tangent handle of r'(0) dragged (the
    kernel moves the angle to the nearest 5° and recomputes). (2) S0.2: a
    preimage point of the PH cubic dragged with the mouse: the browser multiplies the dragged
    points in pairs (LinearMap products, js/drag.js), the curve must be cagd's PH cubic of the
    new preimage, and the kernel's copy of the figure holds the dragged points. (3) S0.3: the
    same for the last preimage point of the quintic, its curve and its speed |w|². (4) S0.4: the
    s/L slider one step: the kernel finds the point at the new exact arc length. (5) S0.5: the
    d slider one step: the kernel's offset is cagd's rational offset at the new distance."""
    from cagd import bernstein, ph
    from cagd.plot.figures import ph_curves

    good_source = f"{PH_HERMITE_FIGURE}/good"
    curve_source, points_source = f"{PH_CUBIC_FIGURE}/curve", f"{PH_CUBIC_FIGURE}/points"

    def good_at(theta0, theta1=-45.0, ends=ph_curves.HERMITE_ENDS):
        p0, p1 = complex(*ends[0]), complex(*ends[1])
        d0, d1 = (1.5 * (p1 - p0) * np.exp(1j * np.radians(a)) for a in (theta0, theta1))
        return bernstein.evaluate(ph.good_hermite_quintic(p0, p1, d0, d1).points, ph_curves.T_FRAMES)

    def scenario(page, wait, remaining):
        wait(f"the widgets render and BokehJS holds {good_source!r} and {curve_source!r}",
             "(names) => !!document.querySelector('.widget-slider') && !!window.Bokeh"
             " && !!window.Bokeh.documents"
             " && names.every(n => window.Bokeh.documents.some(d => d.get_model_by_name(n) !== null))",
             60, arg=[good_source, curve_source], polling=250)
        start = page.evaluate(_SOURCE_JS, good_source)
        assert len(start) == 1, f"{len(start)} Bokeh documents hold {good_source!r}"
        np.testing.assert_allclose(_xy(start[0]), good_at(45.0), rtol=0, atol=1e-12)

        # (1) the slider: 45° -> 50°, recomputed by the kernel
        _step_right(page, wait, remaining, PH_HERMITE_FIGURE, "angle of r′(0)", 45.0, _readout_near(50.0))
        wait(f"the kernel's observer updates {good_source!r}", _MOVED_AT_JS, 30,
             arg=[good_source, 30, [start[0]["x"][30], start[0]["y"][30]]], polling=100)
        page.wait_for_timeout(300)
        moved = page.evaluate(_SOURCE_JS, good_source)
        np.testing.assert_allclose(_xy(moved[0]), good_at(50.0), rtol=0, atol=1e-12)

        # (1b) drag the end point p1: the browser places the curves of the chord 0 -> 1 on the
        # new ends (js/drag.js, a complex matrix times the ends): cagd's good quintic of the new data
        plot = f"{PH_HERMITE_FIGURE}/drag-plot"
        ends_name = f"{PH_HERMITE_FIGURE}/points"
        handles_name = f"{PH_HERMITE_FIGURE}/tangent handles"
        page.evaluate(_SCROLL_TO_PLOT_JS, plot)
        before = page.evaluate(_SOURCE_JS, good_source)[0]
        _drag_with_mouse(page, _settled_point_xy(page, plot, ends_name, 1), -1, -1)
        wait(f"{good_source!r} follows the drag of p1", _MOVED_AT_JS, 30,
             arg=[good_source, 60, [before["x"][60], before["y"][60]]], polling=100)
        page.wait_for_timeout(500)
        ends = _xy(page.evaluate(_SOURCE_JS, ends_name)[0])
        assert not np.allclose(ends[1], ph_curves.HERMITE_ENDS[1]), "the drag did not move p1"
        np.testing.assert_allclose(_xy(page.evaluate(_SOURCE_JS, good_source)[0]), good_at(50.0, ends=ends),
                                   rtol=0, atol=1e-9)

        # (1c) drag the tangent handle of r'(0): the browser picks the nearest 5° stop, the kernel
        # moves the angle slider there and recomputes; the handle sits on its stop
        before = page.evaluate(_SOURCE_JS, handles_name)[0]
        readout = _figure_slider(page, remaining, PH_HERMITE_FIGURE, "angle of r′(0)").locator(".widget-readout")
        page.evaluate(_SCROLL_TO_PLOT_JS, plot)
        _drag_with_mouse(page, _settled_point_xy(page, plot, handles_name, 0), 1, 1)
        wait("the kernel moves the angle slider of r'(0)",
             "(el) => Math.abs(parseFloat(el.textContent.replace('\u2212', '-')) - 50) > 1e-9",
             30, arg=readout.element_handle())
        # (while the handle moved, the kernel may have been sent several angles: wait until the
        # page shows what the kernel computed for its last one)
        deadline = time.monotonic() + remaining(20)
        while True:
            page.wait_for_timeout(500)
            theta0 = _kernel_state(page, PH_HERMITE_FIGURE)["controls"]["theta0"]
            shown = _xy(page.evaluate(_SOURCE_JS, handles_name)[0])
            good = _xy(page.evaluate(_SOURCE_JS, good_source)[0])
            if np.allclose(good, good_at(theta0, ends=ends), rtol=0, atol=1e-9) or time.monotonic() > deadline:
                break
        assert theta0 != 50.0 and theta0 % 5 == 0, theta0
        p0, p1 = complex(*ends[0]), complex(*ends[1])
        stop = p0 + 0.5 * (p1 - p0) * np.exp(1j * np.radians(theta0))  # p0 + r'(0)/3
        np.testing.assert_allclose(shown[0], [stop.real, stop.imag], rtol=0, atol=1e-9)
        assert not np.allclose(shown[0], [before["x"][0], before["y"][0]])
        np.testing.assert_allclose(good, good_at(theta0, ends=ends), rtol=0, atol=1e-9)

        # (2) drag preimage point w1 of the PH cubic
        plot = f"{PH_CUBIC_FIGURE}/drag-plot"
        before = page.evaluate(_SOURCE_JS, curve_source)
        page.evaluate(_SCROLL_TO_PLOT_JS, plot)
        _drag_with_mouse(page, _settled_point_xy(page, plot, points_source, 1))
        last = len(before[0]["x"]) - 1
        wait(f"{curve_source!r} follows the drag", _MOVED_AT_JS, 30,
             arg=[curve_source, last, [before[0]["x"][last], before[0]["y"][last]]], polling=100)
        page.wait_for_timeout(500)  # the last of the drag's updates settles
        points = page.evaluate(_SOURCE_JS, points_source)
        w = _xy(points[0])
        assert not np.allclose(w, ph_curves.CUBIC_W), "the drag did not move a preimage point"
        np.testing.assert_allclose(w[0], ph_curves.CUBIC_W[0], rtol=0, atol=0)
        after = page.evaluate(_SOURCE_JS, curve_source)
        np.testing.assert_allclose(_xy(after[0]), ph.evaluate(w, ph_curves.T), rtol=1e-12, atol=1e-12)
        kernel = _kernel_state(page, PH_CUBIC_FIGURE)  # BokehModel synced the drag back
        np.testing.assert_allclose(_xy(kernel["sources"]["points"]), w, rtol=0, atol=0)

        # (3) drag the last preimage point of the PH quintic: curve and speed follow
        plot = f"{PH_QUINTIC_FIGURE}/drag-plot"
        names = {n: f"{PH_QUINTIC_FIGURE}/{n}" for n in ("points", "curve", "speed")}
        before = page.evaluate(_SOURCE_JS, names["curve"])
        last = len(before[0]["x"]) - 1
        page.evaluate(_SCROLL_TO_PLOT_JS, plot)
        _drag_with_mouse(page, _settled_point_xy(page, plot, names["points"], 2), -1, -1)
        wait(f"{names['curve']!r} follows the drag", _MOVED_AT_JS, 30,
             arg=[names["curve"], last, [before[0]["x"][last], before[0]["y"][last]]], polling=100)
        page.wait_for_timeout(500)
        w = _xy(page.evaluate(_SOURCE_JS, names["points"])[0])
        np.testing.assert_allclose(w[:2], ph_curves.QUINTIC_W[:2], rtol=0, atol=0)
        assert not np.allclose(w[2], ph_curves.QUINTIC_W[2]), "the drag did not move w2"
        np.testing.assert_allclose(_xy(page.evaluate(_SOURCE_JS, names["curve"])[0]), ph.evaluate(w, ph_curves.T),
                                   rtol=1e-12, atol=1e-12)
        z = bernstein.evaluate(w, ph_curves.T)  # σ = |w|², from w(t) itself
        np.testing.assert_allclose(page.evaluate(_SOURCE_JS, names["speed"])[0]["y"], (z * z).sum(axis=1),
                                   rtol=1e-12, atol=1e-12)

        # (4) the s/L slider one step right: the kernel walks to the new exact arc length
        point = f"{PH_LENGTH_FIGURE}/point"
        start = page.evaluate(_SOURCE_JS, point)[0]
        _step_right(page, wait, remaining, PH_LENGTH_FIGURE, "s / L", 0.5, _readout_near(0.55))
        wait(f"the kernel's observer updates {point!r}", _MOVED_AT_JS, 30,
             arg=[point, 0, [start["x"][0], start["y"][0]]], polling=100)
        page.wait_for_timeout(300)
        w = ph_curves.SPEED_W
        t = ph.parameter_at_length(w, 0.55 * ph.length(w))
        assert float(ph.arc_length(w, t)) == pytest.approx(0.55 * ph.length(w), rel=1e-12)
        np.testing.assert_allclose(_xy(page.evaluate(_SOURCE_JS, point)[0]), ph.evaluate(w, [t]),
                                   rtol=0, atol=1e-12)

        # (5) the d slider one step right (−0.20 to −0.15): the kernel's rational offset
        offset = f"{PH_OFFSET_FIGURE}/offset"
        start = page.evaluate(_SOURCE_JS, offset)[0]
        _step_right(page, wait, remaining, PH_OFFSET_FIGURE, "d", "\u22120.20",
                    "(el) => Math.abs(parseFloat(el.textContent.replace('\u2212', '-')) + 0.15) < 1e-9")
        wait(f"the kernel's observer updates {offset!r}", _MOVED_AT_JS, 30,
             arg=[offset, 30, [start["x"][30], start["y"][30]]], polling=100)
        page.wait_for_timeout(300)
        got = _xy(page.evaluate(_SOURCE_JS, offset)[0])
        w, t = ph_curves.OFFSET_W, ph_curves.T_FRAMES
        np.testing.assert_allclose(got, ph.offset(w, -0.15)(t), rtol=0, atol=1e-12)
        # and at distance 0.15 along the normal, n = (y', −x')/σ from w(t) (r' = w²)
        z = bernstein.evaluate(w, t)
        n = np.column_stack([2 * z[:, 0] * z[:, 1], z[:, 1] ** 2 - z[:, 0] ** 2]) / (z * z).sum(axis=1)[:, None]
        np.testing.assert_allclose(got - ph.evaluate(w, t), -0.15 * n, rtol=0, atol=1e-12)

    _in_jupyterlab(PH_PAGE, scenario)


# -- Chapter 9: a G1 join and a Bézier net, live -------------------------------------------------

COONS_PAGE = "coons-surfaces.md"
JOIN_FIGURE = "C9.7-g1-join"
NET_FIGURE = "C9.8-bezier-net"
NOTATION_FIGURE = "C9.2-notation"
RULED_FIGURE = "C9.3-ruled-and-bilinear"
BLENDING_FIGURE = "C9.4-C9.5-blending"
TWIST_FIGURE = "C9.6-twist"


@pytest.mark.browser
def test_live_chapter9_figures_in_jupyterlab():
    """Chapter 9 live, on one JupyterLab page; all six figures render, and each is recomputed by
    the kernel after a change of one of its controls. C9.7: the ipywidgets λ slider one step right; the
    kernel recomputes the second patch A: its points are the bicubic patch (22) of the corner
    matrix built here by hand from C's (A's first column C's second, its third λ times C's
    fourth, the free columns C's second shifted and C's fourth), evaluated with the Hermite
    polynomials written out; the two patches share the seam and the readout says G1. C9.8: a net
    point dragged up in the 3-D view lifts one height; the surface is the double Bernstein sum of
    the new heights (written out here), the view paints it as the Python camera does, and the
    kernel's copy of the figure holds the new heights. C9.2: the menu set to u0; the marked curve
    is the patch at v = 0 (Hermite polynomials written out). C9.3: the menu set to the ruled
    surface; its heights are (1 - v) u0(u) + v u1(u) of the cubic boundaries (Bernstein sums written
    out). C9.4: the slope-bump slider one step right; the surface is cagd's cubic blended patch of
    the new data. C9.6: the twist 00_uv slider one step right; the surface is the bicubic patch of
    the new corner matrix (written out)."""
    from cagd import coons
    from cagd.plot.figures import coons_surfaces as cs
    from tests.browser.test_view3d import READ, assert_painted

    join_fig, net_fig = cs.g1_join_figure(), cs.bezier_net_figure()
    lam = next(c for c in join_fig.controls if c.name == "lam")
    lam1 = lam.value + lam.step
    n = cs.JOIN_SAMPLES

    def hermite(t):  # F0, F1, G0, G1 of Chang's Chapter 2, formula (7)
        return np.array([1 - 3 * t ** 2 + 2 * t ** 3, 3 * t ** 2 - 2 * t ** 3, t - 2 * t ** 2 + t ** 3,
                         -t ** 2 + t ** 3])

    C = np.concatenate([cs.plane_matrix(), cs.JOIN_HEIGHTS[:, :, None]], axis=2)
    A = np.stack([C[:, 1], 2 * C[:, 1] - C[:, 0], lam1 * C[:, 3], C[:, 3]], axis=1)
    want_A = np.array([[np.einsum("r,rsd,s->d", hermite(u), A, hermite(v)) for v in cs.JOIN_U] for u in cs.JOIN_U])

    def bernstein_sum(h, u, v):
        return sum(math.comb(3, i) * u ** i * (1 - u) ** (3 - i) * math.comb(3, j) * v ** j * (1 - v) ** (3 - j)
                   * h[i, j] for i in range(4) for j in range(4))

    def scenario(page, wait, remaining):
        def read(fid):
            return page.evaluate("p => view3dRead(p)", fid)

        names = [f"{JOIN_FIGURE}/surface", f"{JOIN_FIGURE}/readout", f"{NET_FIGURE}/screen/surface",
                 *(f"{f}/surface" for f in (NOTATION_FIGURE, RULED_FIGURE, BLENDING_FIGURE, TWIST_FIGURE))]
        wait("the widgets render and BokehJS holds all six figures",
             "(names) => !!document.querySelector('.widget-slider') && !!window.Bokeh && !!window.Bokeh.documents"
             " && names.every(n => window.Bokeh.documents.some(d => d.get_model_by_name(n) !== null))",
             60, arg=names, polling=250)
        page.evaluate(READ)
        _one_document(page, names)

        # (1) C9.7: λ one step right, recomputed by the kernel
        fid = JOIN_FIGURE
        before = read(fid)
        _step_right(page, wait, remaining, fid, lam.label, lam.value, _readout_near(lam1))
        wait(f"the kernel's observer updates {fid}/surface",
             "([name, z]) => Bokeh.documents.map(d => d.get_model_by_name(name)).filter(m => m)"
             ".every(m => JSON.stringify(Array.from(m.data.z)) !== z)", 30,
             arg=[f"{fid}/surface", json.dumps(before["sources"]["surface"]["z"])], polling=100)
        page.wait_for_timeout(300)  # every source of the same update has arrived
        shown = read(fid)
        surface = shown["sources"]["surface"]
        xyz = np.column_stack([surface[c] for c in ("x", "y", "z")])
        np.testing.assert_allclose(xyz[n * n:].reshape(n, n, 3), want_A, rtol=0, atol=1e-12)
        np.testing.assert_allclose(xyz[:n * n].reshape(n, n, 3)[:, -1], want_A[:, 0], rtol=0, atol=1e-12)  # the seam
        text = page.evaluate(_SOURCE_JS, f"{fid}/readout")[0]["text"][0]
        assert text == join_fig.compute(lam=lam1, join=cs.JOINS[0])["readout"]["text"][0] and "(G1)" in text
        assert_painted(join_fig, shown)

        # (2) C9.8: drag a visible inner net point 40 px up in the view
        fid = NET_FIGURE
        page.evaluate(_SCROLL_TO_PLOT_JS, f"{fid}/drag-plot")
        first = read(fid)
        points = first["sources"]["screen/points"]
        index = next((i for i in (5, 6, 9, 10, 1, 2, 4, 8) if not points["hidden"][i]), None)
        assert index is not None, "the surface hides every inner net point at this camera"
        _drag_net_point_up(page, wait, fid, index, first["sources"]["net"]["z"][index])
        dragged = read(fid)
        z_before, z_after = first["sources"]["net"]["z"], dragged["sources"]["net"]["z"]
        moved = [i for i, (a, b) in enumerate(zip(z_before, z_after)) if a != b]
        assert moved == [index], f"heights changed at {moved}, expected only at {index}"
        assert z_after[index] > z_before[index] + 0.05, "dragged up, the height must rise"
        h = np.array(z_after).reshape(4, 4)
        want = np.array([[bernstein_sum(h, u, v) for v in cs.U] for u in cs.U]).ravel()
        np.testing.assert_allclose(dragged["sources"]["surface"]["z"], want, rtol=0, atol=1e-9)
        _assert_world_computed(net_fig, dragged, heights=np.array(z_after))
        kernel = _kernel_state(page, fid)
        assert kernel["sources"]["net"]["z"] == z_after

        def changed(fid, name, column, before):  # wait until the kernel has replaced the column
            wait(f"the kernel's observer updates {fid}/{name}",
                 "([name, column, old]) => Bokeh.documents.map(d => d.get_model_by_name(name)).filter(m => m)"
                 ".every(m => JSON.stringify(Array.from(m.data[column])) !== old)", 30,
                 arg=[f"{fid}/{name}", column, json.dumps(before["sources"][name][column])], polling=100)
            page.wait_for_timeout(300)  # every source of the same update has arrived
            return read(fid)

        def choose(fid, option):
            box = page.locator(".widget-vbox").filter(has=page.locator(".widget-html", has_text=fid))
            assert box.count() == 1, f"{box.count()} widget boxes carry the caption {fid!r}"
            select = box.locator(".widget-dropdown select")
            assert select.count() == 1, f"{select.count()} dropdowns in {fid}"
            select.scroll_into_view_if_needed(timeout=remaining(10) * 1000)
            select.select_option(label=option, timeout=remaining(10) * 1000)

        def grid_xyz(source, q):
            return np.column_stack([source[c] for c in ("x", "y", "z")]).reshape(-1, q, 3)

        def cubic(b, t):  # a cubic Bézier function, the Bernstein sum written out
            return sum(math.comb(3, i) * t ** i * (1 - t) ** (3 - i) * b[i] for i in range(4))

        # (3) C9.2: the menu set to the curve u0
        fid = NOTATION_FIGURE
        before = read(fid)
        choose(fid, "u0 (v = 0)")
        shown = changed(fid, "mark", "x", before)
        mark = np.column_stack([shown["sources"]["mark"][c] for c in ("x", "y", "z")])
        want = np.array([np.einsum("r,rsd,s->d", hermite(u), cs.NOTATION_MATRIX, hermite(0.0)) for u in cs.EDGE])
        np.testing.assert_allclose(mark, want, rtol=0, atol=1e-12)

        # (4) C9.3: the menu set to the ruled surface
        fid = RULED_FIGURE
        before = read(fid)
        choose(fid, cs.SURFACES[1])
        shown = changed(fid, "surface", "z", before)
        h = cs.RING_HEIGHTS
        b0, b1 = h[cs.SIDE_INDEX["u0"]], h[cs.SIDE_INDEX["u1"]]
        want = np.array([[(1 - v) * cubic(b0, u) + v * cubic(b1, u) for v in cs.U] for u in cs.U])
        np.testing.assert_allclose(grid_xyz(shown["sources"]["surface"], len(cs.U))[..., 2], want, rtol=0,
                                   atol=1e-12)

        def step(fid, control):  # a slider of the figure one step right; its new value and the new data
            before = read(fid)
            _step_right(page, wait, remaining, fid, control.label, control.value,
                        _readout_near(control.value + control.step))
            return control.value + control.step, changed(fid, "surface", "z", before)

        # (5) C9.4: the slope bump s one step right: cagd's cubic blended patch of the new data
        fid = BLENDING_FIGURE
        s1, shown = step(fid, next(c for c in cs.blending_figure().controls if c.name == "s"))
        want = coons.cubic_blended(cs.blending_data(s1, 0.0), cs.U, cs.U)
        np.testing.assert_allclose(grid_xyz(shown["sources"]["surface"], len(cs.U)), want, rtol=0, atol=1e-12)

        # (6) C9.6: the twist 00_uv one step right: the bicubic patch (22) of the new corner matrix
        fid = TWIST_FIGURE
        t1, shown = step(fid, next(c for c in cs.twist_figure().controls if c.name == "t00"))
        Z = cs.TWIST_HEIGHTS.copy()
        Z[2, 2] = t1  # 00_uv
        want = np.array([[hermite(u) @ Z @ hermite(v) for v in cs.U] for u in cs.U])
        np.testing.assert_allclose(grid_xyz(shown["sources"]["surface"], len(cs.U))[..., 2], want, rtol=0,
                                   atol=1e-12)

    _in_jupyterlab(COONS_PAGE, scenario)
