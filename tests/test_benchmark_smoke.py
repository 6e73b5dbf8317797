"""Correctness smoke test of benchmarks/bench_evaluate.py (no timing is checked anywhere)."""

from __future__ import annotations

import math
from fractions import Fraction

import numpy as np
import pytest

from benchmark_scripts import load


@pytest.fixture(scope="module")
def bench():
    return load("bench_evaluate")


@pytest.fixture(scope="module")
def quick_results(bench):
    return bench.main(["--quick"])


def test_quick_run_reports_every_case(bench, quick_results, capsys):
    # quick_results was computed in the fixture; run once more to capture the printout
    results = bench.main(["--quick", "--degrees", "3", "--points", "250"])
    out = capsys.readouterr().out
    assert "numpy" in out and "bezier" in out and "CPU count" in out
    assert "err cagd" in out and "bezier ms" in out
    assert len(results) == 1 and results[0]["degree"] == 3 and results[0]["points"] == 250
    cases = {(r["degree"], r["points"]) for r in quick_results}
    assert cases == {(n, p) for n in bench.FULL_DEGREES for p in bench.QUICK_POINTS}


def test_quick_run_errors_are_small(bench, quick_results):
    for r in quick_results:
        for method in bench.METHODS:
            m = r[method]
            assert "skipped" not in m, (r["degree"], r["points"], method)
            assert math.isfinite(m["relative_error"])
            assert m["relative_error"] < 1e-10, (r["degree"], r["points"], method, m)


def test_exact_reference_matches_exact_de_casteljau(bench):
    """The integer-arithmetic reference agrees with cagd's de Casteljau run on Fractions."""
    from cagd import bernstein

    b = bench.control_points(7, seed=3)
    t = bench.check_parameters(20, seed=3)
    exact = bench.exact_values(b, t)
    frac_b = np.array([[Fraction(float(x)) for x in row] for row in b], dtype=object)
    for tk, ref in zip(t, exact):
        point = bernstein.de_casteljau(frac_b, Fraction(float(tk)))[-1][0]
        assert list(point) == ref


def test_error_measure_sees_one_ulp(bench):
    b = bench.control_points(3, seed=0)
    t = bench.check_parameters(16, seed=0)
    exact = bench.exact_values(b, t)
    rounded = np.array([[float(x) for x in row] for row in exact])
    assert bench.max_error(rounded, exact) <= Fraction(float(np.spacing(1.0)))
    off = rounded.copy()
    off[5, 1] += 1e-9
    assert bench.max_error(off, exact) > Fraction(9, 10**10)


def test_decasteljau_memory_guard(bench):
    assert bench.decasteljau_bytes(30, 10**6) > 2e9 > bench.decasteljau_bytes(10, 10**6)
