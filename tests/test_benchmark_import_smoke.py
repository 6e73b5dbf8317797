"""Smoke test of benchmarks/bench_import.py: it runs and reports every row (no time is checked)."""

from __future__ import annotations

from benchmark_scripts import load


def test_import_benchmark_reports_every_case(capsys):
    bench = load("bench_import")
    times = bench.main(["--runs", "1"])
    out = capsys.readouterr().out
    assert set(times) == {label for label, _ in bench.CASES}
    assert all(seconds > 0 for seconds in times.values())
    for label, _ in bench.CASES:
        assert label in out
    assert "beyond bokeh" in out
