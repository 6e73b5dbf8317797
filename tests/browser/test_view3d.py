"""The 3-D view in headless Chromium: what the page paints is what the Python camera says.

A standalone page (BokehJS from the installed bokeh package, served on 127.0.0.1) shows the
example patch of :func:`cagd.plot.view3d.example` twice: with draggable heights, and with a
slider whose frames scale the heights. The reader's moves are made with the keyboard and the
mouse (camera sliders, a drag in the view, a drag of a net point); after each, the screen
sources must be :func:`cagd.plot.view3d.paint` of the world data at the angles the page
shows: coordinates to 1e-9, the depth order back to front, colours to one unit per channel.
"""

from __future__ import annotations

import contextlib
import functools
import http.server
import shutil
import threading
from pathlib import Path

import bokeh
import numpy as np
import pytest

from cagd.plot import js, static, view3d
from figure_data import frame_tolerances

pytestmark = pytest.mark.browser

BUNDLES = ["bokeh", "bokeh-widgets"]  # as book/_ext/cagd_assets.py serves them

# every source and camera slider of one figure, as plain JSON; the view's plot view
READ = """
window.view3dModel = (name) => {
  for (const doc of Bokeh.documents) { const m = doc.get_model_by_name(name); if (m) return m; }
  return null;
};
window.view3dRead = (prefix) => {
  const out = {sources: {}, camera: {}};
  const plain = (v) => (ArrayBuffer.isView(v) ? Array.from(v) : Array.isArray(v) ? v.map(plain) : v);
  for (const doc of Bokeh.documents) for (const m of doc.all_models) {
    if (!m.name || !m.name.startsWith(prefix + '/')) continue;
    const rest = m.name.slice(prefix.length + 1);
    if (rest.startsWith('camera/')) out.camera[rest.slice(7)] = m.value;
    else if (m.data !== undefined) {
      const d = {}; for (const [k, v] of Object.entries(m.data)) d[k] = plain(v); out.sources[rest] = d;
    }
  }
  return out;
};
window.view3dView = (prefix) => {
  let found = null;
  const names = [prefix + '/drag-plot', prefix + '/view'];
  const walk = (v) => { if (!v || found) return; if (v.model && names.includes(v.model.name)) { found = v; return; }
                        for (const c of (v.child_views || [])) walk(c); };
  for (const root of Bokeh.index.roots) walk(root);
  return found;
};
window.view3dToPage = (prefix, x, y) => {   // data coordinates -> page pixels
  const v = view3dView(prefix), r = v.canvas_view.el.getBoundingClientRect();
  return [r.left + v.frame.x_scale.compute(x), r.top + v.frame.y_scale.compute(y)];
};
window.view3dHandle = (name) => {
  const walk = (v) => { if (!v) return null; if (v.model && v.model.name === name) return v;
                        for (const c of (v.child_views || [])) { const f = walk(c); if (f) return f; } return null; };
  for (const root of Bokeh.index.roots) { const f = walk(root); if (f) return f.shadow_el.querySelector('.noUi-handle'); }
  return null;
};
"""


def write_page(directory: Path, figures, title: str = "view3d") -> Path:
    """A standalone page of ``figures`` (static HTML) with BokehJS and the figures' callbacks
    (js.LIBRARY, as the book loads them) next to it."""
    bundles = Path(bokeh.__file__).parent / "server" / "static" / "js"
    for name in BUNDLES:
        shutil.copyfile(bundles / f"{name}.min.js", directory / f"{name}.min.js")
    (directory / js.LIBRARY).write_text(js.library(), encoding="utf-8")
    scripts = "".join(f'<script src="{src}"></script>' for src in [*(f"{name}.min.js" for name in BUNDLES), js.LIBRARY])
    body = "".join(static.html(fig) for fig in figures)
    page = directory / "index.html"
    page.write_text(f'<!DOCTYPE html><html lang="en"><head><meta charset="utf-8"><title>{title}</title><link rel="icon" href="data:,">'
                    f'{scripts}</head><body style="margin: 16px">{body}</body></html>', encoding="utf-8")
    return page


class _Quiet(http.server.SimpleHTTPRequestHandler):
    def log_message(self, *args):
        pass


@contextlib.contextmanager
def serve(directory: Path):
    """``directory`` on http://127.0.0.1:<free port> while the block runs."""
    httpd = http.server.ThreadingHTTPServer(("127.0.0.1", 0), functools.partial(_Quiet, directory=str(directory)))
    thread = threading.Thread(target=httpd.serve_forever, daemon=True)
    thread.start()
    try:
        yield f"http://127.0.0.1:{httpd.server_address[1]}"
    finally:
        httpd.shutdown()
        httpd.server_close()


def open_page(browser, url: str, documents: int):
    """The page in a fresh context, and the list its problems go into (requests outside
    127.0.0.1, console errors and warnings, page errors)."""
    context = browser.new_context(viewport={"width": 1000, "height": 1100})
    page = context.new_page()
    problems = []
    page.on("request", lambda r: None if r.url.startswith(("http://127.0.0.1", "data:", "blob:"))
            else problems.append(f"request outside 127.0.0.1: {r.url}"))
    page.on("console", lambda m: problems.append(f"console {m.type}: {m.text}") if m.type in ("error", "warning")
            else None)
    page.on("pageerror", lambda e: problems.append(f"page error: {e}"))
    page.goto(url, wait_until="load")
    page.wait_for_function("n => window.Bokeh && Bokeh.documents.length >= n && Bokeh.index.roots.length >= n",
                           arg=documents, timeout=30000)
    page.evaluate(READ)
    page.wait_for_timeout(300)
    return context, page, problems


def _channels(colour) -> np.ndarray:
    """The red, green and blue of a colour number 0xRRGGBBAA."""
    return np.array([(int(colour) >> shift) & 0xFF for shift in (24, 16, 8)])


def assert_painted(fig, shown: dict, tol: float = 1e-9) -> None:
    """The screen sources shown are the Python camera's paint of the world data shown."""
    spec = fig.view.spec
    world = {name: shown["sources"][name] for name in spec.world_names}
    az, el = shown["camera"]["azimuth"], shown["camera"]["elevation"]
    expected = view3d.paint(spec, world, az, el)
    screen = {name: shown["sources"][f"screen/{name}"] for name in spec.screen_names}
    where = f"{fig.id} at azimuth {az}, elevation {el}"
    # the triangles: back to front by the reference depths, each one where the camera puts it
    xyz = np.column_stack([np.asarray(world[spec.surface][c], float) for c in ("x", "y", "z")])
    X, Y, D = view3d.project(xyz, az, el, spec.box)
    tri = spec.triangles
    order = np.asarray(screen["surface"]["order"], dtype=int)
    assert sorted(order) == list(range(len(tri))), where
    depth = D[tri].mean(axis=1)[order]
    assert np.all(np.diff(depth) >= -1e-12), f"{where}: not back to front"
    np.testing.assert_allclose(np.array(screen["surface"]["xs"], float), X[tri[order]], atol=tol, rtol=0, err_msg=where)
    np.testing.assert_allclose(np.array(screen["surface"]["ys"], float), Y[tri[order]], atol=tol, rtol=0, err_msg=where)
    ref_colour = dict(zip(expected["surface"]["order"], expected["surface"]["color"]))
    got = np.array([_channels(c) for c in screen["surface"]["color"]])
    want = np.array([_channels(ref_colour[t]) for t in order])
    assert np.abs(got - want).max() <= 1, f"{where}: colours"
    # lines and points: the same pieces, visible and hidden, at the same places
    for name in spec.screen_names[1:]:
        for column, values in expected[name].items():
            got = screen[name][column]
            if column in ("color",) or isinstance(values, list) and values and isinstance(values[0], str):
                assert list(got) == list(values), f"{where}: {name}.{column}"
            elif column in ("xs", "ys"):
                assert len(got) == len(values), f"{where}: {name} has {len(got)} pieces, expected {len(values)}"
                for g, v in zip(got, values):
                    np.testing.assert_allclose(np.asarray(g, float), v, atol=tol, rtol=0, err_msg=f"{where}: {name}")
            else:
                np.testing.assert_allclose(np.asarray(got, float), np.asarray(values, float), atol=tol, rtol=0,
                                           err_msg=f"{where}: {name}.{column}")


def press(page, name: str, key: str, times: int = 1) -> None:
    handle = page.evaluate_handle("n => view3dHandle(n)", name).as_element()
    handle.scroll_into_view_if_needed()
    for _ in range(times):
        handle.press(key)
    page.wait_for_timeout(150)


@pytest.fixture(scope="module")
def figures():
    return view3d.example(draggable=True), view3d.example(draggable=False, fid="view3d-frames")


@pytest.fixture(scope="module")
def site(tmp_path_factory, figures):
    directory = tmp_path_factory.mktemp("view3d")
    write_page(directory, figures)
    with serve(directory) as url:
        yield url, directory


def test_the_page_paints_what_the_python_camera_says(browser, site, figures):
    url, directory = site
    drag_fig, frames_fig = figures
    context, page, problems = open_page(browser, url + "/index.html", 2)
    try:
        fid = drag_fig.id
        first = page.evaluate("p => view3dRead(p)", fid)
        assert first["camera"] == {"azimuth": -60, "elevation": 25}
        assert_painted(drag_fig, first, tol=1e-6)  # Python's initial data (rounded to 1e-6)
        page.screenshot(path=str(directory / "initial.png"))

        # the camera sliders, with the keyboard
        press(page, f"{fid}/camera/azimuth", "ArrowRight", 3)
        press(page, f"{fid}/camera/elevation", "ArrowLeft", 2)
        shown = page.evaluate("p => view3dRead(p)", fid)
        assert shown["camera"] == {"azimuth": -45, "elevation": 15}
        assert_painted(drag_fig, shown)

        # a drag in an empty corner of the view turns the camera: 0.5 degree per pixel
        start = page.evaluate("([p, x, y]) => view3dToPage(p, x, y)", [fid, -0.98, -0.98])
        page.mouse.move(*start)
        page.mouse.down()
        for k in range(1, 11):
            page.mouse.move(start[0] + 6 * k, start[1] - 3 * k)
        page.mouse.up()
        page.wait_for_timeout(150)
        shown = page.evaluate("p => view3dRead(p)", fid)
        assert shown["camera"]["azimuth"] == pytest.approx(-45 - 30, abs=1e-9)
        assert shown["camera"]["elevation"] == pytest.approx(15 - 15, abs=1e-9)
        assert_painted(drag_fig, shown)
        # a camera slider pressed after a drag steps on from where the drag left it
        press(page, f"{fid}/camera/elevation", "ArrowRight", 6)
        shown = page.evaluate("p => view3dRead(p)", fid)
        assert shown["camera"]["elevation"] == pytest.approx(30, abs=1e-9)
        assert_painted(drag_fig, shown)
        page.screenshot(path=str(directory / "turned.png"))

        # a net point dragged up on screen: its height follows along the projected z axis
        before = shown
        points = before["sources"]["screen/points"]
        index = next(i for i in (5, 6, 9, 10) if not points["hidden"][i])  # an inner, visible point
        here = page.evaluate("([p, x, y]) => view3dToPage(p, x, y)", [fid, points["x"][index], points["y"][index]])
        page.mouse.move(*here)
        page.mouse.down()
        for k in range(1, 9):
            page.mouse.move(here[0] + 0.5 * k, here[1] - 5 * k)
        page.wait_for_timeout(100)
        during = page.evaluate("p => view3dRead(p)", fid)  # the surface follows while the point moves
        assert during["sources"]["net"]["z"][index] > before["sources"]["net"]["z"][index]
        assert during["sources"]["screen/points"]["x"][index] == pytest.approx(points["x"][index], abs=1e-12)
        page.mouse.up()
        page.wait_for_timeout(200)
        after = page.evaluate("p => view3dRead(p)", fid)
        assert after["camera"] == before["camera"]  # dragging a point does not turn the camera
        net_before, net_after = before["sources"]["net"], after["sources"]["net"]
        assert net_after["x"] == net_before["x"] and net_after["y"] == net_before["y"]
        moved = [i for i in range(16) if net_after["z"][i] != net_before["z"][i]]
        assert moved == [index]
        rise = after["sources"]["screen/points"]["y"][index] - points["y"][index]
        assert rise == pytest.approx(40 * 2 * view3d.RANGE / view3d.SIZE, rel=0.05)  # 40 px up
        P = np.column_stack([net_before[c] for c in ("x", "y", "z")])
        target_y = np.array(points["y"], float)
        target_y[index] = after["sources"]["screen/points"]["y"][index]
        lifted = view3d.lift(P, target_y, after["camera"]["azimuth"], after["camera"]["elevation"], drag_fig.view.spec.box)
        np.testing.assert_allclose(net_after["z"], lifted, atol=1e-9, rtol=0)
        expected = drag_fig.compute(heights=np.array(net_after["z"]))  # the surface is cagd's for the new heights
        for name in ("surface", "curve"):
            for column, values in expected[name].items():
                np.testing.assert_allclose(after["sources"][name][column], values, atol=1e-9, rtol=0)
        assert_painted(drag_fig, after)
        page.screenshot(path=str(directory / "lifted.png"))

        # the second figure: a frame slider changes the world data, and the view repaints
        fid = frames_fig.id
        before = page.evaluate("p => view3dRead(p)", fid)
        press(page, f"{fid}/control/c", "ArrowLeft", 3)  # c = 1 -> 0.25
        shown = page.evaluate("p => view3dRead(p)", fid)
        expected = frames_fig.compute(c=0.25)
        np.testing.assert_allclose(shown["sources"]["surface"]["z"], expected["surface"]["z"], rtol=0,
                                   atol=frame_tolerances(frames_fig)[("surface", "z")])  # frames: 16-bit levels
        assert shown["sources"]["screen/surface"] != before["sources"]["screen/surface"]
        assert_painted(frames_fig, shown)
        press(page, f"{fid}/camera/elevation", "ArrowLeft", 10)  # from below: the orange back side
        shown = page.evaluate("p => view3dRead(p)", fid)
        assert shown["camera"]["elevation"] == -25
        assert_painted(frames_fig, shown)
        page.evaluate("n => view3dView(n).el.scrollIntoView({block: 'center'})", fid)
        page.screenshot(path=str(directory / "from-below.png"))
        assert not problems, "\n".join(problems)
    finally:
        context.close()


def test_pieces_in_their_own_colours_are_painted_as_python_says(browser, tmp_path):
    """C5.T5.2: the subdivision figure gives each triangle its own front colour; the browser
    painter must use the same colours as the reference, at the first paint and after a frame
    slider and a camera slider moved (the net and the domain curves as well)."""
    from cagd.plot.figures import triangular_patches

    fig = triangular_patches.subdivision_figure()
    write_page(tmp_path, [fig])
    with serve(tmp_path) as url:
        context, page, problems = open_page(browser, url + "/index.html", 1)
        try:
            fid = fig.id
            assert_painted(fig, page.evaluate("p => view3dRead(p)", fid), tol=1e-6)
            press(page, f"{fid}/control/u1", "ArrowRight", 2)  # u1 = 0.4 -> 0.7: P near the edge u3 = 0
            press(page, f"{fid}/camera/azimuth", "ArrowLeft", 4)
            shown = page.evaluate("p => view3dRead(p)", fid)
            assert shown["camera"]["azimuth"] == fig.view.azimuth.value - 4 * fig.view.azimuth.step
            expected = fig.compute(u1=0.7, u2=0.25)
            np.testing.assert_allclose(shown["sources"]["net"]["z"], expected["net"]["z"], rtol=0,
                                       atol=frame_tolerances(fig)[("net", "z")])  # frames: 16-bit levels
            assert_painted(fig, shown)
            colours = {tuple(_channels(c)) for c in shown["sources"]["screen/surface"]["color"]}
            assert len(colours) > 3  # shaded, in several hues
            page.evaluate("n => view3dView(n).el.scrollIntoView({block: 'center'})", fid)
            page.screenshot(path=str(tmp_path / "pieces.png"))
            assert not problems, "\n".join(problems)
        finally:
            context.close()
