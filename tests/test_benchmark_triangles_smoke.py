"""Correctness smoke test of benchmarks/bench_triangles.py (no timing is checked anywhere)."""

from __future__ import annotations

import math
from fractions import Fraction

import numpy as np
import pytest

import triangle_reference as ref
from benchmark_scripts import load


@pytest.fixture(scope="module")
def bench():
    return load("bench_triangles")


@pytest.fixture(scope="module")
def quick_results(bench):
    return bench.main(["--quick"])


def test_quick_run_prints_every_row(bench, capsys):
    results = bench.main(["--quick", "--degrees", "3", "10", "--points", "250", "1200"])
    out = capsys.readouterr().out
    assert "numpy" in out and "bezier" in out and "CPU count" in out
    assert "cagd ms" in out and "bez-bary ms" in out and "bez-cart ms" in out and "err cagd" in out
    assert [(r["degree"], r["points"]) for r in results] == [(3, 250), (3, 1200), (10, 250), (10, 1200)]
    lines = out.splitlines()
    start = next(a for a, line in enumerate(lines) if line.lstrip().startswith("---")) + 1
    rows = [line.split() for line in lines[start : lines.index("", start)]]
    assert [(row[0], row[1]) for row in rows] == [("3", "250"), ("3", "1,200"), ("10", "250"), ("10", "1,200")]
    assert all(len(row) == 10 for row in rows)  # every cell printed


def test_quick_run_covers_every_case(bench, quick_results):
    cases = {(r["degree"], r["points"]) for r in quick_results}
    assert cases == {(n, p) for n in bench.FULL_DEGREES for p in bench.QUICK_POINTS}


def test_quick_run_errors_are_small(bench, quick_results):
    for r in quick_results:
        for method in bench.METHODS:
            m = r[method]
            key = (r["degree"], r["points"], method)
            assert math.isfinite(m["relative_error"]), key
            assert m["relative_error"] < 1e-13, (key, m)
            assert m["seconds"] > 0, key


def test_exact_reference_is_the_trinomial_sum(bench):
    """The script's integer reference agrees with the Fraction sum written from the definition."""
    for n in (0, 1, 4):
        b = bench.net(n, seed=7)
        st = bench.check_points(12, seed=7)
        u = bench.barycentric(st)
        exact = bench.exact_values(b, u)
        net = ref.unflat([tuple(Fraction(float(c)) for c in row) for row in b], n)
        for point, values in zip(u.tolist(), exact):
            assert values == ref.patch(net, [Fraction(x) for x in point])


def test_points_share_lambda1_with_bezier(bench):
    st = bench.points(500, bench.check_points(50, seed=1), seed=1)
    u = bench.barycentric(st)
    assert np.array_equal(u[:, 0], (1.0 - st[:, 0]) - st[:, 1])
    assert np.all(u >= 0)
    assert np.array_equal(st[:50], bench.check_points(50, seed=1))


def test_error_of_a_perturbed_value_is_seen(bench):
    b = bench.net(4, seed=0)
    u = bench.barycentric(bench.check_points(16, seed=0))
    values = bench.triangular.evaluate(b, u)
    exact = bench.exact_values(b, u)
    assert bench.max_error(values, exact) < Fraction(1, 10**14)
    values[7, 1] += 1e-9
    assert bench.max_error(values, exact) > Fraction(9, 10**10)


def test_bad_arguments_are_refused(bench):
    with pytest.raises(SystemExit):
        bench.parse_args(["--points", "0"])
