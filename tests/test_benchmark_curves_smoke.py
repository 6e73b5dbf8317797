"""Correctness smoke test of benchmarks/bench_curves.py (no timing is checked anywhere)."""

from __future__ import annotations

import math
from fractions import Fraction

import numpy as np
import pytest

from benchmark_scripts import load


@pytest.fixture(scope="module")
def bench():
    return load("bench_curves")


@pytest.fixture(scope="module")
def quick_results(bench):
    return bench.main(["--quick"])


def _exact_array(rows):
    return np.array(rows, dtype=object)


def _tiny_curve():
    """A degree-4 planar curve with exact, non-dyadic rational control points."""
    return [
        [Fraction(0), Fraction(1, 3)],
        [Fraction(2, 7), Fraction(-5, 3)],
        [Fraction(1), Fraction(4, 9)],
        [Fraction(-3, 5), Fraction(1, 11)],
        [Fraction(2), Fraction(-1, 2)],
    ]


def test_quick_run_reports_every_case(bench, quick_results, capsys):
    # quick_results was computed in the fixture; run once more to capture the printout
    results = bench.main(["--quick", "--degrees", "3", "--points", "250"])
    out = capsys.readouterr().out
    assert "numpy" in out and "bezier" in out and "CPU count" in out
    assert "err cagd" in out and "bez per-s ms" in out and "ONCE PER PARAMETER" in out
    assert [(r["operation"], r["degree"], r["points"]) for r in results] == [
        ("subdivide", 3, None), ("restrict", 3, None), ("elevate", 3, None), ("hodograph", 3, 250)
    ]
    cases = {(r["operation"], r["degree"], r["points"]) for r in quick_results}
    expected = {(op, n, None) for op in bench.POINT_OPERATIONS for n in bench.FULL_DEGREES}
    expected |= {("hodograph", n, p) for n in bench.FULL_DEGREES for p in bench.QUICK_POINTS}
    assert cases == expected


def test_quick_run_errors_are_small(bench, quick_results):
    for r in quick_results:
        for method in bench.METHODS[r["operation"]]:
            m = r[method]
            key = (r["operation"], r["degree"], r["points"], method)
            assert math.isfinite(m["relative_error"]), key
            assert m["relative_error"] < 1e-10, (key, m)


def test_exact_references_match_cagd_in_exact_arithmetic(bench):
    """On Fraction input cagd is exact; the script's references must give the same numbers."""
    from cagd import bernstein, curves

    b = _tiny_curve()
    frac_b = _exact_array(b)
    t0, lo, hi = Fraction(37, 100), Fraction(1, 5), Fraction(7, 10)

    left, right = curves.subdivide(frac_b, t0)
    ref_left, ref_right = bench.exact_subdivision(b, t0)
    assert left.tolist() == ref_left and right.tolist() == ref_right

    assert curves.restrict(frac_b, lo, hi).tolist() == bench.exact_restriction(b, lo, hi)
    assert curves.elevate(frac_b, 1).tolist() == bench.exact_elevation(b)

    h = curves.hodograph(frac_b)
    assert h.tolist() == bench.exact_hodograph(b)
    ts = [Fraction(0), Fraction(1, 3), Fraction(37, 100), Fraction(1), Fraction(-1, 2)]
    for tk, ref in zip(ts, bench.exact_values(bench.exact_hodograph(b), ts)):
        assert bernstein.de_casteljau(h, tk)[-1][0].tolist() == ref


def test_exact_references_satisfy_their_definitions(bench):
    """Checked through exact evaluation only, without cagd."""
    b = _tiny_curve()
    t0, lo, hi = Fraction(37, 100), Fraction(1, 5), Fraction(7, 10)
    s = [Fraction(0), Fraction(1, 4), Fraction(2, 3), Fraction(1), Fraction(3, 2)]
    value = lambda pts, ts: bench.exact_values(pts, ts)  # noqa: E731

    left, right = bench.exact_subdivision(b, t0)
    assert value(left, s) == value(b, [t0 * x for x in s])
    assert value(right, s) == value(b, [t0 + x * (1 - t0) for x in s])
    assert value(bench.exact_restriction(b, lo, hi), s) == value(b, [lo + x * (hi - lo) for x in s])
    elevated = bench.exact_elevation(b)
    assert len(elevated) == len(b) + 1 and value(elevated, s) == value(b, s)

    # x = t, y = t^3 has P'(t) = (1, 3 t^2)
    cubic = [[Fraction(i, 3), Fraction(int(i == 3))] for i in range(4)]
    assert value(bench.exact_hodograph(cubic), s) == [[1, 3 * x * x] for x in s]


def test_exact_references_take_floats_exactly(bench):
    b = bench.control_points(5, seed=1)
    exact_b = bench.to_exact(b)
    assert all(Fraction(float(x)) == e for row, ref in zip(b, exact_b) for x, e in zip(row, ref))
    left, right = bench.exact_subdivision(exact_b, Fraction(0.37))
    assert left[0] == exact_b[0] and right[-1] == exact_b[-1] and left[-1] == right[0]


def test_error_measure_sees_one_ulp(bench):
    exact = bench.exact_elevation(bench.to_exact(bench.control_points(3, seed=0)))
    rounded = np.array([[float(x) for x in row] for row in exact])
    assert bench.max_error(rounded, exact) <= Fraction(float(np.spacing(1.0)))
    off = rounded.copy()
    off[2, 1] += 1e-9
    assert bench.max_error(off, exact) > Fraction(9, 10**10)
