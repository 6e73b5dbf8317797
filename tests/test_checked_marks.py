"""The "checked" marks of the book (book/_ext/cagd_checked.py): which tests name which claim,
and a labelled claim without a test fails the build."""

from __future__ import annotations

import re
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "book" / "_ext"))
import cagd_checked  # noqa: E402

CLAIM = re.compile(r"^```\{prf:(theorem|lemma|corollary|proposition|example|algorithm|remark)\}"
                   r"[^\n]*\n:label: (\S+)", re.M)


def _write(path: Path, text: str) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text, encoding="utf-8")
    return path


def test_ids_are_found_in_names_comments_and_bodies(tmp_path):
    _write(tmp_path / "test_a.py", (
        "# checks C4.6 as well\n"
        "def test_C3_T3_2_subdivision():\n"
        "    assert 1\n\n"
        "def test_S0_4_length_and_C2_E1():\n"
        "    assert 1\n\n"
        "def test_plain():\n"
        "    '''C5.T5.1-de-casteljau by its label'''\n\n"
        "def helper_C9_1():\n"
        "    pass\n"))
    _write(tmp_path / "browser" / "test_page.py", "def test_C3_T3_2_figure():\n    pass\n")
    found = cagd_checked.scan_tests(tmp_path)
    assert set(found) == {"test_a.py::test_C3_T3_2_subdivision", "test_a.py::test_S0_4_length_and_C2_E1",
                          "test_a.py::test_plain"}  # helpers and browser tests are no claim tests
    assert found["test_a.py::test_C3_T3_2_subdivision"][0] == {"C3.T3.2", "C4.6"}
    assert found["test_a.py::test_S0_4_length_and_C2_E1"][0] == {"S0.4", "C2.E1"}
    # a test that names the full label is preferred to the tests that only name its ID
    assert cagd_checked.tests_checking("C5.T5.1-de-casteljau", found) == ["test_a.py::test_plain"]
    assert cagd_checked.tests_checking("C3.T3.2-reversal", found) == ["test_a.py::test_C3_T3_2_subdivision"]
    assert cagd_checked.tests_checking("C3.T3.20-other", found) == []
    assert cagd_checked.tests_checking("C9.1-sphere", found) == []


def test_every_labelled_claim_of_the_book_names_real_tests_that_name_it():
    tests = cagd_checked.scan_tests(ROOT / "tests")
    claims = [m.group(2) for md in sorted((ROOT / "book").glob("*.md")) for m in CLAIM.finditer(md.read_text())]
    assert len(claims) > 90
    for label in claims:
        names = cagd_checked.tests_checking(label, tests)
        assert names, f"no test names {label}"
        the_id = re.match(r"[CS]\d[.\w]*?(?=-|$)", label).group(0)
        for name in names:  # read back from the file itself, not from the scanner
            file, function = name.split("::")
            source = (ROOT / "tests" / file).read_text()
            assert f"def {function}(" in source
            assert label in source or the_id in source or the_id.replace(".", "_") in function


CONF = """
import sys
sys.path.insert(0, {ext!r})
extensions = ["sphinx_proof", "cagd_checked"]
"""
INDEX = """Test
====

.. prf:theorem:: Checked
   :label: C2.T2.1-quadratic

   A claim with a test.

.. prf:theorem:: Unchecked
   :label: {label}

   A claim that no test names.

.. prf:definition:: Not a claim
   :label: C9.8-definition

   Definitions need no test.
"""


@pytest.mark.parametrize("label, fails", [("C9.9-nowhere", True), ("C2.T2.1-second", False)])
def test_a_claim_without_a_test_fails_a_warnings_as_errors_build(tmp_path, label, fails):
    _write(tmp_path / "conf.py", CONF.format(ext=str(ROOT / "book" / "_ext")))
    _write(tmp_path / "index.rst", INDEX.format(label=label))
    _write(tmp_path / "tests" / "test_x.py", "def test_C2_T2_1_positive():\n    assert 1\n")
    run = subprocess.run([sys.executable, "-m", "sphinx", "-W", "-q", "-b", "html", str(tmp_path),
                          str(tmp_path / "_out")], capture_output=True, text=True, timeout=300)
    page = (tmp_path / "_out" / "index.html").read_text() if (tmp_path / "_out" / "index.html").exists() else ""
    if fails:
        assert run.returncode != 0
        assert "C9.9-nowhere" in run.stderr and "no test" in run.stderr
    else:
        assert run.returncode == 0, run.stderr
        assert page.count('class="cagd-checked"') == 2
        assert "test_x.py::test_C2_T2_1_positive" in page
