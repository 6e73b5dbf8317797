"""Benchmark: the n x n copositivity decision of ``cagd.copositive`` for n = 3 ... 10.

For each n, seeded matrices of five families are decided by both methods of
``copositive.decide``:

* ``random``     symmetric integer matrices, diagonal in [0, 5], off-diagonal in [-5, 5]: most are
                 not copositive and are answered from a small principal submatrix;
* ``PSD+N``      ``M^T M + N`` with M integer in [-3, 3] and N >= 0: copositive, so every
                 principal submatrix that could give a witness must be tried;
* ``nI-J``       ``n I - J`` (J all ones): PSD and singular, every off-diagonal entry negative, so
                 nothing can be skipped - the worst case of ``method="supports"``;
* ``nI-J-e11``   the same with 1 subtracted from K[0, 0]: not copositive, and the smallest
                 witness needs all n coordinates (x = (1, ..., 1)), so again everything is tried;
* ``Horn``       1 on the diagonal, -1 for cyclic neighbours, +1 elsewhere (Horn's matrix for n = 5).

Times are per matrix (a batch of matrices per cell, best of several repeats; see
``bench_evaluate.best_time``). ``examined`` is the number of linear systems that
``method="supports"`` solved (the mean over the batch); ``reduction`` is "capped" where Chang's
recursive reduction needs more sub-matrices than its cap (``decide`` raises a ValueError there).
Every answer is checked: both methods must agree, and each witness must satisfy x >= 0 and
x^T K x < 0 exactly (computed here from the definition, in Fractions).

Run ``python benchmarks/bench_copositive.py`` (about half a minute) or add ``--quick`` for a smoke
test (a few seconds). No result here is a pass/fail criterion.
"""

from __future__ import annotations

import argparse
import sys
import time
from fractions import Fraction
from pathlib import Path

import numpy as np

# Benchmark the checkout this script lives in; the helpers shared with bench_evaluate.py
# (timing, machine info, formatting) live next to it.
_HERE = Path(__file__).resolve().parent
_REPO_ROOT = _HERE.parent
for _path in (_REPO_ROOT, _HERE):
    if str(_path) not in sys.path:
        sys.path.insert(0, str(_path))

from bench_evaluate import aligned, best_time, ms, print_header, timing_settings  # noqa: E402
from cagd import copositive  # noqa: E402

FULL_SIZES = tuple(range(3, 11))
QUICK_SIZES = (3, 4, 5)
FAMILIES = ("random", "PSD+N", "nI-J", "nI-J-e11", "Horn")
BATCH = {"random": 20, "PSD+N": 5, "nI-J": 1, "nI-J-e11": 1, "Horn": 1}


def _symmetric(upper: np.ndarray) -> np.ndarray:
    u = np.triu(upper)
    return u + np.triu(u, 1).T


def matrices(family: str, n: int, seed: int, count: int) -> list[np.ndarray]:
    rng = np.random.default_rng([seed, n, FAMILIES.index(family)])
    out = []
    for _ in range(count):
        if family == "random":
            K = _symmetric(rng.integers(-5, 6, size=(n, n)))
            K[np.diag_indices(n)] = rng.integers(0, 6, size=n)
        elif family == "PSD+N":
            M = rng.integers(-3, 4, size=(n, n))
            K = M.T @ M + _symmetric(rng.integers(0, 3, size=(n, n)))
        elif family in ("nI-J", "nI-J-e11"):
            K = n * np.eye(n, dtype=np.int64) - np.ones((n, n), dtype=np.int64)
            if family == "nI-J-e11":
                K[0, 0] -= 1
        else:
            K = np.ones((n, n), dtype=np.int64)
            for i in range(n):
                K[i, (i + 1) % n] = K[(i + 1) % n, i] = -1
        out.append(K)
    return out


def _form(K: np.ndarray, x) -> Fraction:
    n = len(x)
    return sum((Fraction(x[i]) * int(K[i, j]) * Fraction(x[j]) for i in range(n) for j in range(n)), Fraction(0))


def check(Ks, results) -> bool:
    """Every witness is a point of the simplex with a negative value (from the definition)."""
    for K, r in zip(Ks, results):
        if not r.copositive:
            x = r.witness
            if not (all(t >= 0 for t in x) and sum(x) == 1 and _form(K, list(x)) < 0):
                return False
    return True


def run_cell(family: str, n: int, seed: int, timing: dict) -> dict:
    Ks = matrices(family, n, seed, BATCH[family])
    seconds, _, _, results = best_time(lambda: [copositive.decide(K) for K in Ks], **timing)
    row = {
        "n": n,
        "family": family,
        "copositive": sum(r.copositive for r in results),
        "count": len(Ks),
        "supports": seconds / len(Ks),
        "examined": sum(r.examined for r in results) / len(Ks),
    }
    agree = check(Ks, results)
    try:
        start = time.perf_counter()
        reduced = [copositive.decide(K, method="reduction") for K in Ks]
        first = time.perf_counter() - start
        if first < 2.0:  # time it properly only where one run is quick
            first, _, _, reduced = best_time(lambda: [copositive.decide(K, method="reduction") for K in Ks], **timing)
        row["reduction"] = first / len(Ks)
        agree = agree and check(Ks, reduced) and all(a.copositive == b.copositive for a, b in zip(results, reduced))
    except ValueError:
        row["reduction"] = None
    row["agree"] = agree
    return row


def format_table(rows) -> list[str]:
    header = ["n", "family", "copositive", "supports ms", "examined", "reduction ms", "agree"]
    body = []
    for r in rows:
        body.append([
            str(r["n"]), r["family"], f"{r['copositive']}/{r['count']}", ms(r["supports"]),
            f"{r['examined']:.0f}", "capped" if r["reduction"] is None else ms(r["reduction"]),
            "yes" if r["agree"] else "NO",
        ])
    return aligned(header, body)


def parse_args(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--quick", action="store_true", help=f"smoke test: n = {', '.join(map(str, QUICK_SIZES))}, few repeats")
    ap.add_argument("--sizes", type=int, nargs="+", default=None, help="the orders n (default 3 ... 10)")
    ap.add_argument("--seed", type=int, default=20240701)
    ap.add_argument("--budget", type=float, default=None, help="seconds of timing per cell (default 0.3, quick 0.02)")
    return ap.parse_args(argv)


def main(argv=None) -> list[dict]:
    args = parse_args(argv)
    sizes = args.sizes or (QUICK_SIZES if args.quick else FULL_SIZES)
    budget = args.budget if args.budget is not None else (0.02 if args.quick else 0.3)
    timing = timing_settings(args.quick, budget)
    print_header("cagd.copositive.decide: the exact n x n decision (time per matrix)")
    rows = [run_cell(family, n, args.seed, timing) for n in sizes for family in FAMILIES]
    for line in format_table(rows):
        print(line)
    print()
    return rows


if __name__ == "__main__":
    main()
