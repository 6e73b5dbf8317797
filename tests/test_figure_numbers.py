"""Figure numbers (book/_ext/cagd_figures.py): captions read "Figure c.k", {fig} links to them."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]

CONF = f"""
import sys
sys.path.insert(0, {str(ROOT / "book" / "_ext")!r})
extensions = ["cagd_figures"]
"""
INDEX = """Book
====

.. toctree::
   :numbered:

   first
   second
"""
FIRST = """First chapter
=============

.. raw:: html

   <figure class="cagd-figure" id="fig-C3.3-hull"><figcaption><span class="cagd-figure-id">C3.3-hull</span> A hull.</figcaption></figure>

See :fig:`S2.5-cut` and :fig:`{other}`.
"""
SECOND = """Second chapter
==============

.. raw:: html

   <figure class="cagd-figure" id="fig-S2.4-a"><figcaption><span class="cagd-figure-id">S2.4-a</span> One.</figcaption></figure>
   <figure class="cagd-figure" id="fig-S2.5-cut"><figcaption><span class="cagd-figure-id">S2.5-cut</span> Two.</figcaption></figure>

As :fig:`C3.3-hull` shows.
"""


def _build(tmp_path, other):
    for name, text in {"conf.py": CONF, "index.rst": INDEX, "first.rst": FIRST.format(other=other),
                       "second.rst": SECOND}.items():
        (tmp_path / name).write_text(text, encoding="utf-8")
    return subprocess.run([sys.executable, "-m", "sphinx", "-W", "-q", "-b", "html", str(tmp_path),
                           str(tmp_path / "_out")], capture_output=True, text=True, timeout=300)


def test_captions_are_numbered_per_chapter_and_references_link_across_pages(tmp_path):
    run = _build(tmp_path, "C3.3-hull")
    assert run.returncode == 0, run.stderr
    first = (tmp_path / "_out" / "first.html").read_text()
    second = (tmp_path / "_out" / "second.html").read_text()
    assert '<span class="cagd-figure-number" data-figure-id="C3.3-hull">Figure 1.1</span> A hull.' in first
    assert 'data-figure-id="S2.4-a">Figure 2.1</span>' in second
    assert 'data-figure-id="S2.5-cut">Figure 2.2</span>' in second
    assert 'href="second.html#fig-S2.5-cut"' in first and ">Figure 2.2<" in first
    assert 'href="#fig-C3.3-hull"' in first  # on its own page, a link within the page
    assert 'href="first.html#fig-C3.3-hull"' in second
    assert "cagd-figure-id" not in first + second


@pytest.mark.parametrize("other", ["C9.9-missing"])
def test_a_reference_to_no_figure_fails_a_warnings_as_errors_build(tmp_path, other):
    run = _build(tmp_path, other)
    assert run.returncode != 0
    assert "C9.9-missing" in run.stderr and "no figure" in run.stderr
