"""A readout table in headless Chromium: column sliders move the surface (cagd's matrices) and
select the readout's line from the table cagd computed (Figure.readout_table), on a standalone
page with Chapter 7's quadratic figure (C7.2): what the page shows is compute at the sliders' stops."""

from __future__ import annotations

import html

import numpy as np
import pytest

from cagd.plot.figures import triangle_positivity as tp
from tests.browser.test_view3d import open_page, press, serve, write_page

pytestmark = pytest.mark.browser


def test_C7_2_sliders_select_cagds_verdict_and_move_the_surface(browser, tmp_path):
    fig = tp.quadratic_decision_figure()
    write_page(tmp_path, [fig], title="readout table")
    with serve(tmp_path) as url:
        context, page, problems = open_page(browser, f"{url}/index.html", 1)
        try:
            heights = np.array(fig.sources["net"].data["z"], dtype=float)
            for name, key, times in [("a", "ArrowLeft", 1), ("b", "ArrowLeft", 1), ("c", "ArrowLeft", 1),
                                     ("A", "ArrowRight", 2), ("a", "ArrowRight", 3)]:
                press(page, f"{fig.id}/control/{name}", key, times)
                page.wait_for_timeout(200)
                step = 1 if key == "ArrowRight" else -1
                heights[tp.NET_INDEX[name]] += step * times
                shown = page.evaluate("p => view3dRead(p)", fig.id)
                expected = fig.compute(heights=heights)
                assert shown["sources"]["net"]["z"] == heights.tolist()
                np.testing.assert_allclose(shown["sources"]["surface"]["z"], expected["surface"]["z"], atol=1e-9)
                text = page.evaluate("n => view3dModel(n).text", f"{fig.id}/readout/readout")
                assert html.unescape(text) == expected["readout"]["text"][0]
                letters = {x: heights[tp.NET_INDEX[x]] for x in tp.LETTERS}
                assert html.unescape(text) == tp.decision_text(**letters)
            assert not problems, "\n".join(problems)
        finally:
            context.close()
