"""Smoke test of benchmarks/bench_view3d.py: it finds every surface figure of the book, measures one
with tiny settings and prints its row, and its repaint check can fail (no time is checked)."""

from __future__ import annotations

from concurrent.futures import ThreadPoolExecutor

import pytest

from benchmark_scripts import load

pytestmark = pytest.mark.browser


def _in_thread(job):
    """Playwright's sync API refuses to start in a thread where another one runs (the session
    browser of tests/browser may be open in the main thread)."""
    with ThreadPoolExecutor(max_workers=1) as pool:
        return pool.submit(job).result()


@pytest.fixture(scope="module")
def bench():
    return load("bench_view3d")


def test_the_benchmark_finds_every_surface_figure_of_the_book(bench):
    import cagd.plot.figures  # noqa: F401
    from cagd.plot import REGISTRY

    # found here as a reader would: build each registered figure, keep those with a 3-D view
    surface = [fid for fid, build in REGISTRY.items() if getattr(build(), "view", None) is not None]
    assert {"C5.3-cubic-patch", "C5.T5.1-de-casteljau", "C5.T5.3-elevation"} <= set(surface)
    assert [f.id for f in bench.chosen_figures(["book"], [4])] == surface
    example = bench.chosen_figures(["example"], [4, 5])  # the example alone, 2 (s - 1)^2 triangles
    assert [(f.id, len(f.view.spec.triangles)) for f in example] == [("view3d.example-4", 18), ("view3d.example-5", 32)]


def test_a_tiny_run_prints_a_row_per_figure(bench, capsys):
    from cagd.plot import REGISTRY

    # one book figure (each page costs a second or two; the full run measures them all)
    fid = "C5.3-cubic-patch"
    triangles = len(REGISTRY[fid]().view.spec.triangles)
    results = _in_thread(lambda: bench.main(["--cases", "all", "--figures", fid, "view3d.example-4",
                                             "--samples", "4", "--presses", "2", "--warm-up", "1"]))
    out = capsys.readouterr().out
    assert [(r["figure"], r["triangles"], r["presses"]) for r in results] == [("view3d.example-4", 18, 2),
                                                                              (fid, triangles, 2)]
    rows = {line.split()[0]: line.split() for line in out.splitlines() if line.split()}
    for r in results:
        assert 0 < r["p50"] <= r["p95"] <= r["max"], r
        assert r["goal"] == (r["p95"] <= bench.GOAL_MS)
        row = rows[r["figure"]]  # figure, triangles, presses, p50, p95, max, script p50, p95, goal
        assert row[1:6] == [str(r["triangles"]), "2", f"{r['p50']:.1f}", f"{r['p95']:.1f}", f"{r['max']:.1f}"], row
        assert row[-1] == ("yes" if r["goal"] else "NO"), row


def test_a_press_that_does_not_turn_the_camera_is_reported(bench):
    """A key the slider ignores neither turns the camera nor repaints: the benchmark must say so
    rather than time it."""
    from playwright.sync_api import sync_playwright

    fig = bench.example_figures([4])[0]

    def job():
        with sync_playwright() as p:
            browser = p.chromium.launch(executable_path=bench.CHROMIUM, args=bench.CHROMIUM_ARGS)
            try:
                bench.measure(browser, fig, presses=1, warm_up=0, keys=("Shift",))
            finally:
                browser.close()

    with pytest.raises(RuntimeError, match=r"azimuth moved by 0 .* not repainted"):
        _in_thread(job)


def test_an_unknown_figure_is_refused(bench, capsys):
    with pytest.raises(SystemExit):
        bench.main(["--cases", "example", "--samples", "4", "--figures", "C5.3-cubic-patch"])
    assert "no surface figure ['C5.3-cubic-patch']" in capsys.readouterr().err
