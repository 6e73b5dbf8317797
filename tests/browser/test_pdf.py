"""The printable edition (`make pdf`, tools/print_book.py): one PDF with every chapter and every
figure, each figure drawn (an image in the PDF) on the page of its numbered caption."""

from __future__ import annotations

import html
import re
import sys
from pathlib import Path

import pytest

pytestmark = pytest.mark.browser

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tools"))
import print_book  # noqa: E402


@pytest.fixture(scope="module")
def pdf(site, browser, tmp_path_factory):
    from pypdf import PdfReader

    # the session's Chromium: a second Playwright cannot start inside the running one
    out = print_book.print_book(site, tmp_path_factory.mktemp("pdf") / "book.pdf", browser)
    return PdfReader(out)


def _site_chapters(site):
    """(title, figure numbers) of every page of the table of contents, read from the HTML."""
    chapters = []
    for page in print_book.toc_pages():
        text = (site / page).read_text(encoding="utf-8")
        h1 = re.search(r"<h1>(.*?)</h1>", text, re.S).group(1)
        title = html.unescape(re.sub(r"<[^>]+>", "", h1)).replace("#", "").strip()
        chapters.append((title, re.findall(r'data-figure-id="[^"]+">Figure ([\d.]+)</span>', text)))
    return chapters


def test_the_pdf_has_a_bookmark_for_every_chapter_in_order(pdf, site):
    titles = [re.sub(r"\s+", " ", t) for t, _ in _site_chapters(site)]
    marks = [re.sub(r"\s+", " ", item.title) for item in pdf.outline]
    assert marks == titles
    assert len(pdf.pages) > 10 * len(titles)


def test_every_figure_is_printed_with_its_number_and_drawn(pdf, site):
    texts = [page.extract_text() for page in pdf.pages]
    figures = [n for _, numbers in _site_chapters(site) for n in numbers]
    assert len(figures) > 50
    for number in figures:
        pages = [i for i, t in enumerate(texts) if re.search(rf"Figure {re.escape(number)}(?!\d)", t)]
        assert pages, f"Figure {number} is not in the PDF"
        # the caption's page holds the figure's canvas as an image (the figure is never split)
        assert any(len(pdf.pages[i].images) > 0 for i in pages), f"Figure {number} is not drawn"
