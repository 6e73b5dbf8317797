"""What importing the figure modules costs beyond Bokeh's own import (a measurement, not a test).

Each row is the median wall time of ``--runs`` fresh interpreters (``python -X importtime`` is
not used: it slows every import down) running one import statement:

* ``bokeh.plotting``: the baseline every figure module needs;
* ``cagd.plot``: the toolkit and every module of ``cagd.plot.figures`` (which registers every
  figure of the book without building any);
* building every registered figure once, for comparison (what ``register`` used to do at import).

    .venv/bin/python benchmarks/bench_import.py [--runs 7]
"""

from __future__ import annotations

import argparse
import statistics
import subprocess
import sys
import time

from bench_evaluate import print_header

CASES = [
    ("python alone", "pass"),
    ("import bokeh.plotting", "import bokeh.plotting"),
    ("import cagd.plot (all figure modules)", "import bokeh.plotting, cagd.plot"),
    ("... and build every figure", "import cagd.plot\nfor b in cagd.plot.REGISTRY.values(): b()"),
]


def wall_time(statement: str) -> float:
    start = time.perf_counter()
    subprocess.run([sys.executable, "-c", statement], check=True)
    return time.perf_counter() - start


def measure(runs: int) -> dict[str, float]:
    return {label: statistics.median(wall_time(code) for _ in range(runs)) for label, code in CASES}


def main(argv=None) -> dict[str, float]:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--runs", type=int, default=7, help="fresh interpreters per row (median)")
    args = ap.parse_args(argv)
    print_header(f"Import cost of the figure modules (median of {args.runs} fresh interpreters)")
    times = measure(args.runs)
    base = times["import bokeh.plotting"]
    width = max(len(label) for label in times)
    print(f"{'':{width}}  {'seconds':>8}  {'beyond bokeh':>12}")
    for label, seconds in times.items():
        beyond = f"{seconds - base:+.3f}" if label != "python alone" else ""
        print(f"{label:{width}}  {seconds:8.3f}  {beyond:>12}")
    return times


if __name__ == "__main__":
    main()
