"""Sphinx extension: a "checked" mark on every theorem, example and claim that a test verifies.

At build time the test suite (``tests/``) is read, not run: every test function is searched for
the inventory IDs of ``../shared/CONTENT.md`` (``C3.T3.2``, ``S0.4``…) in its name (written
``C3_T3_2``), decorators, body and the comment lines just above it, and for the full labels of
the book's claims (``C3.3-convex-hull``); the browser tests and the tests of the book's text are
left out, as they check pages, not claims. Each labelled claim (a ``prf:`` theorem, lemma,
corollary, proposition, example, algorithm, remark…; not a definition) then ends with a small
collapsible mark naming the tests that check it: those that name its label if there are any,
else those that name its ID. A labelled claim that no test names is a build warning, so the
book's ``-W`` build fails.
"""

from __future__ import annotations

import ast
import html
import re
from functools import lru_cache
from pathlib import Path

from docutils import nodes
from sphinx.util import logging

logger = logging.getLogger(__name__)

# C2.1, C2.T2.7, C2.E1, S2.5, S0, S0.4 (the inventory's ID forms)
ID = re.compile(r"\b(?:C\d(?:\.(?:T\d\.\d+|E\d|\d+))?|S\d(?:\.\d+)?)\b")
# tests of the book's text and of the figures in the browser: they check pages, not claims
NOT_CLAIM_TESTS = {"test_book_content.py"}
CLAIMS = {"theorem", "lemma", "corollary", "proposition", "example", "algorithm", "remark",
          "property", "observation", "criterion", "conjecture"}


def _name_ids(name: str) -> set[str]:
    """The IDs in a test function's name, where dots are underscores: C2_T2_7, C2_E1, S0_4."""
    words, found = name.split("_"), set()
    for k, word in enumerate(words):
        if re.fullmatch(r"[CS]\d", word):
            rest = words[k + 1:k + 3] + ["", ""]
            if re.fullmatch(r"T\d", rest[0]) and rest[1].isdigit():
                word += f".{rest[0]}.{rest[1]}"
            elif re.fullmatch(r"E\d|\d+", rest[0]):
                word += f".{rest[0]}"
            found.add(word)
    return found


def scan_tests(tests_dir: Path) -> dict[str, tuple[set[str], str]]:
    """Every test function as ``"file.py::name"`` → (the IDs it names, its source text)."""
    found = {}
    for path in sorted(Path(tests_dir).rglob("test_*.py")):
        if path.name in NOT_CLAIM_TESTS or "browser" in path.relative_to(tests_dir).parts:
            continue
        source = path.read_text(encoding="utf-8")
        lines = source.splitlines()
        for node in ast.walk(ast.parse(source, filename=str(path))):
            if not isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef)) or not node.name.startswith("test"):
                continue
            first = min([d.lineno for d in node.decorator_list] + [node.lineno]) - 1
            while first > 0 and lines[first - 1].lstrip().startswith("#"):
                first -= 1  # the comment just above the test belongs to it
            text = "\n".join(lines[first:node.end_lineno])
            ids = set(ID.findall(text)) | _name_ids(node.name)
            found[f"{path.relative_to(tests_dir).as_posix()}::{node.name}"] = (ids, text)
    return found


def tests_checking(label: str, tests: dict[str, tuple[set[str], str]]) -> list[str]:
    """The tests that name ``label`` itself, or else the tests that name its inventory ID."""
    exact = [name for name, (_, text) in tests.items() if re.search(rf"{re.escape(label)}(?![\w-])", text)]
    if exact:
        return exact
    m = ID.match(label)
    return [name for name, (ids, _) in tests.items() if m and m.group(0) in ids]


def mark_html(label: str, names: list[str]) -> str:
    count = f"{len(names)} test" + ("s" if len(names) != 1 else "")
    items = "".join(f"<li><code>{html.escape(n)}</code></li>" for n in names)
    return (f'<details class="cagd-checked" data-label="{html.escape(label)}">'
            f'<summary><span aria-hidden="true">✓</span> Checked by {count}</summary>'
            f'<ul>{items}</ul></details>')


@lru_cache(maxsize=None)
def _suite(tests_dir: str):
    return scan_tests(Path(tests_dir))


def _add_marks(app, doctree, docname):
    tests = _suite(str(Path(app.srcdir) / "tests"))
    for node in doctree.findall(nodes.Admonition):
        if node.get("realtype") not in CLAIMS or not node.get("label"):
            continue
        label = node["label"]
        names = tests_checking(label, tests)
        if not names:
            logger.warning(f"claim {label!r} is labelled but no test in tests/ names it "
                           f"(put {label} or its inventory ID in a test's name or comment)",
                           location=node, type="cagd", subtype="unchecked")
            continue
        node += nodes.raw("", mark_html(label, names), format="html")


def setup(app):
    app.connect("doctree-resolved", _add_marks)
    return {"parallel_read_safe": True, "parallel_write_safe": True}
