"""The pages against the inventory of the sources (../shared/CONTENT.md) and the figures."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from cagd.plot import REGISTRY
from cagd.plot.figures import PAGES as FIGURE_MODULES

ROOT = Path(__file__).resolve().parents[1]
BOOK = ROOT / "book"
PAGES = {p.stem: p.read_text() for p in BOOK.glob("*.md")}
ALL_TEXT = "\n".join(PAGES.values())
TESTS_TEXT = "\n".join(p.read_text() for p in (ROOT / "tests").rglob("*.py"))

# The inventory items this edition covers (Chang's Chapters 1-9, Štampar's Sections 2-4).
COVERED = ["C1.1", "C2.1", "C2.2", "C2.3", "C2.4", "C2.T2.1", "C2.E1", "C2.5", "C2.T2.2", "C2.T2.3",
           "C2.6", "C2.T2.4", "C2.T2.5", "C2.T2.6", "C2.7", "C2.T2.7", "S2.1",
           "C3.1", "C3.2", "C3.3", "C3.4", "C3.T3.1", "C3.T3.2", "C3.5", "C3.T3.3",
           "S2.3", "S2.4", "S2.5", "S2.6", "S2.7", "S2.8", "S4",
           "C4.1", "C4.2", "C4.3", "C4.4", "C4.5", "C4.6", "S3", "S3.1", "S3.2",
           "C5.1", "C5.2", "C5.3", "C5.T5.1", "C5.T5.2", "C5.4", "C5.T5.3",
           "C6.1", "C6.T6.1", "C6.2", "C6.3", "C6.T6.2", "C6.T6.3", "C6.4", "C6.T6.4", "C6.T6.5", "C6.T6.6",
           "C6.T6.7", "C6.T6.8",
           "C7.1", "C7.T7.1", "C7.2", "C7.3", "C7.T7.2", "C7.4", "C7.E1",
           "C8.1", "C8.T8.1", "C8.T8.2", "C8.T8.3", "C8.2", "C8.T8.4", "C8.3", "C8.T8.5", "C8.4", "C8.T8.6",
           "C8.5", "C8.T8.7", "C8.T8.8", "C8.6", "C8.7",
           # the chapter on PH curves that Štampar's title promised (written from Farouki's work)
           "S0", "S0.1", "S0.2", "S0.3", "S0.4", "S0.5", "S0.6",
           "C9.1", "C9.2", "C9.3", "C9.4", "C9.5", "C9.6", "C9.7", "C9.8"]


@pytest.mark.parametrize("item", COVERED)
def test_every_covered_item_is_labelled_in_a_page_and_named_in_a_test(item):
    label = re.compile(rf"(^\({re.escape(item)}[^)]*\)=|:label: {re.escape(item)}\b)", re.M)
    assert label.search(ALL_TEXT), f"{item}: no MyST target or prf label in book/"
    others = TESTS_TEXT.replace(Path(__file__).read_text(), "")  # not this file's list above
    named_here = f"def test_{item.replace('.', '_')}_" in Path(__file__).read_text()
    assert item in others or named_here, f"{item}: no test names it"


def test_C1_1_history_covers_the_milestones_of_the_source():
    """C1.1: the history chapter states the events, people and years Chang's Chapter 1 gives."""
    history = PAGES["history"]
    assert "(C1.1)=" in history
    for facts in [("de Casteljau", "Citroën", "1959"), ("Bézier", "Renault", "UNISURF", "1962"),
                  ("Coons", "1967"), ("Forrest", "1971"), ("Utah", "Barnhill", "Riesenfeld", "1974")]:
        for fact in facts:
            assert fact in history, f"history chapter does not mention {fact!r} ({facts})"


def test_both_sources_are_cited_and_in_the_bibliography():
    bib = (BOOK / "references.bib").read_text()
    for key in ("chang1995", "stampar2024"):
        assert re.search(rf"@\w+\{{{key},", bib), key
        assert key in PAGES["intro"] and key in PAGES["bernstein"], key
    assert "{bibliography}" in PAGES["bibliography"]


def test_every_registered_figure_is_shown_exactly_once_on_the_page_its_module_is_named_after():
    """A page's figures live in the module named after the page (book/bezier-curves.md ->
    cagd.plot.figures.bezier_curves), and each registered figure is shown once, there."""
    shown = []
    for page, module in FIGURE_MODULES.items():
        text = PAGES[page]
        assert f"from cagd.plot.figures import {module.__name__.rsplit('.', 1)[1]} as figures" in text, page
        shown += [(module.__name__, name) for name in re.findall(r"show\(figures\.(\w+)\(\)\)", text)]
    others = [p for p in PAGES if p not in FIGURE_MODULES]
    assert not any("show(figures." in PAGES[p] for p in others), "a page shows figures without a module of its own"
    builders = [(builder.__module__, builder.__name__) for builder in REGISTRY.values()]
    assert sorted(shown) == sorted(builders)


def test_the_source_slips_are_fixed_with_a_footnote():
    text = PAGES["bernstein"]
    assert "n!/(i!(n-1)!)" not in text.replace(" ", "")  # the misprinted binomial is not used
    footnotes = re.findall(r"^\[\^[\w-]+\]:", text, re.M)
    assert len(footnotes) >= 2
