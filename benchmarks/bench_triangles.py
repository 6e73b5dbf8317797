"""Benchmark: evaluating a Bézier triangular patch in R^3 at many points.

Compares, for patches of degree 3, 10 and 20 (seeded random nets in [-1, 1]^3) at 10^3,
10^4 and 10^5 points of the domain triangle:

* ``cagd.triangular.evaluate(net, u)``              area coordinates u, shape (m, 3);
* ``bezier.Triangle.evaluate_barycentric_multi``     the same coordinates, bezier's Fortran core;
* ``bezier.Triangle.evaluate_cartesian_multi``       (s, t) = (u2, u3), bezier computes
  lambda1 = 1 - s - t itself.

The points are built as floats s = u2, t = u3 and u1 = (1 - s) - t (rounded as bezier rounds
it), so all three methods evaluate the polynomial at the same three floats. Times are the best
of several repeats (``time.perf_counter``, garbage collector off; see
``bench_evaluate.best_time``); the ``bezier.Triangle`` is built outside the timing. cagd always
checks its input (finite, shape (m, 3), rows summing to 1) inside the timing; bezier is called
with ``verify=False``, its fast path: its default check (``verify=True``) loops over the points
in Python and costs about 14 microseconds per point, far more than the evaluation itself.
Errors are measured on the outputs of the timed calls, at a fixed subsample of the points
(the corners, points on and next to the edges, random ones), against the exact value of
``sum n!/(i! j! k!) u1^i u2^j u3^k b_ijk`` computed here in integer arithmetic from the
definition (one common denominator; no code shared with either library). An error is
reported in ulps of ``M = max |coordinate of the net|``, which bounds the patch on the triangle
(convex hull property).

Run ``python benchmarks/bench_triangles.py`` (about half a minute) or add ``--quick`` for a
smoke test (a few seconds). No result here is a pass/fail criterion.
"""

from __future__ import annotations

import argparse
import math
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

import bezier  # noqa: E402

from bench_evaluate import aligned, max_error, ms, print_header, timed, timing_settings  # noqa: E402,F401  (max_error: for its smoke test)
from cagd import triangular  # noqa: E402

FULL_DEGREES = (3, 10, 20)
FULL_POINTS = (10**3, 10**4, 10**5)
QUICK_POINTS = (300, 2000)
DIMENSION = 3

METHODS = ("cagd", "bezier_bary", "bezier_cart")

#: (s, t) = (u2, u3) in every error subsample: the corners, edge points and their neighbours.
_EDGE_POINTS = (
    (0.0, 0.0), (1.0, 0.0), (0.0, 1.0), (0.5, 0.5), (0.5, 0.0), (0.0, 0.5),
    (1e-300, 0.0), (0.0, 2.0**-60), (1e-12, 1e-12), (1 - 2.0**-52, 0.0), (0.0, 1 - 1e-12),
    (0.25, 0.75 - 2.0**-54), (1 / 3, 1 / 3), (1e-6, 1 - 1e-6 - 1e-9),
)


# --------------------------------------------------------------------------- inputs


def net(degree: int, seed: int) -> np.ndarray:
    """A seeded random net (N, 3) in [-1, 1]^3, in cagd's storage order."""
    return np.random.default_rng(seed + degree).uniform(-1.0, 1.0, (triangular.count(degree), DIMENSION))


def check_points(n_check: int, seed: int) -> np.ndarray:
    """(s, t) of the error subsample: the edge points, then random points of the triangle."""
    r = np.random.default_rng(seed + 1)
    extra = r.dirichlet([1, 1, 1], size=max(0, n_check - len(_EDGE_POINTS)))[:, 1:]
    return np.concatenate([np.array(_EDGE_POINTS), extra])[:n_check]


def points(n_points: int, check: np.ndarray, seed: int) -> np.ndarray:
    """(s, t) of n_points points of the triangle, beginning with the error subsample."""
    r = np.random.default_rng(seed + 2)
    rest = r.dirichlet([1, 1, 1], size=max(0, n_points - len(check)))[:, 1:]
    return np.concatenate([check, rest])[:n_points]


def barycentric(st: np.ndarray) -> np.ndarray:
    """(u1, u2, u3) = ((1 - s) - t, s, t) in floats, the lambda1 bezier computes from (s, t)."""
    return np.column_stack([(1.0 - st[:, 0]) - st[:, 1], st[:, 0], st[:, 1]])


# --------------------------------------------------------------------------- exact reference


def exact_values(b: np.ndarray, u: np.ndarray) -> list[list[Fraction]]:
    """sum n!/(i!j!k!) u1^i u2^j u3^k b_ijk per point, exactly, from the definition.

    Floats are dyadic rationals: with one common denominator for the coordinates of a point
    (2^e) and one for the net (2^f), every term is an integer over 2^(n e + f).
    """
    n = triangular.degree(b)
    triples = [(n - r, r - k, k) for r in range(n + 1) for k in range(r + 1)]  # the storage order
    multinomial = [math.factorial(n) // (math.factorial(i) * math.factorial(j) * math.factorial(k)) for i, j, k in triples]
    coefficients = [[Fraction(float(x)) for x in row] for row in b]
    f_den = math.lcm(*(c.denominator for row in coefficients for c in row))
    big = [[c.numerator * (f_den // c.denominator) for c in row] for row in coefficients]
    out = []
    for point in u:
        exact = [Fraction(float(x)) for x in point]
        e_den = math.lcm(*(x.denominator for x in exact))
        a = [x.numerator * (e_den // x.denominator) for x in exact]
        totals = [0] * b.shape[1]
        for (i, j, k), m, row in zip(triples, multinomial, big):
            w = m * a[0] ** i * a[1] ** j * a[2] ** k
            for c in range(len(totals)):
                totals[c] += w * row[c]
        out.append([Fraction(t, e_den**n * f_den) for t in totals])
    return out


# --------------------------------------------------------------------------- the benchmark


def run_case(b: np.ndarray, st: np.ndarray, exact, *, timing) -> dict:
    """Time the three methods on the net b at the points (s, t); measure their errors."""
    n = triangular.degree(b)
    u = barycentric(st)
    triangle = bezier.Triangle(np.asfortranarray(triangular.to_bezier_order(b).T), degree=n)
    u_f, st_f = np.asfortranarray(u), np.asfortranarray(st)
    funcs = {
        "cagd": lambda: triangular.evaluate(b, u),
        "bezier_bary": lambda: triangle.evaluate_barycentric_multi(u_f, verify=False),
        "bezier_cart": lambda: triangle.evaluate_cartesian_multi(st_f, verify=False),
    }
    m = Fraction(float(np.max(np.abs(b))))
    result = {"degree": n, "points": st.shape[0], "max_abs_b": float(m)}
    for name in METHODS:  # bezier returns (d, N): transposed to (N, d)
        result[name] = timed(funcs[name], exact, m, timing, shape=(st.shape[0], DIMENSION), transpose=name != "cagd")
    return result


def format_table(results) -> list[str]:
    header = [
        "degree", "points",
        "cagd ms", "bez-bary ms", "bez-cart ms",
        "cagd/bary", "cagd/cart",
        "err cagd", "err bary", "err cart",
    ]
    rows = []
    for r in results:
        c, a, z = r["cagd"], r["bezier_bary"], r["bezier_cart"]
        rows.append(
            [
                str(r["degree"]), f"{r['points']:,}",
                ms(c["seconds"]), ms(a["seconds"]), ms(z["seconds"]),
                f"{c['seconds'] / a['seconds']:.2f}", f"{c['seconds'] / z['seconds']:.2f}",
                f"{c['error_ulps']:.2f}", f"{a['error_ulps']:.2f}", f"{z['error_ulps']:.2f}",
            ]
        )
    return aligned(header, rows)


def parse_args(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--quick", action="store_true",
                    help=f"smoke test: {', '.join(map(str, QUICK_POINTS))} points, few repeats")
    ap.add_argument("--degrees", type=int, nargs="+", default=list(FULL_DEGREES))
    ap.add_argument("--points", type=int, nargs="+", default=None,
                    help="numbers of points (default 1e3 1e4 1e5)")
    ap.add_argument("--check", type=int, default=200, help="size of the error subsample (default 200)")
    ap.add_argument("--seed", type=int, default=20240620)
    ap.add_argument("--budget", type=float, default=None,
                    help="seconds of timing per method and case (default 0.5; 0.02 with --quick)")
    args = ap.parse_args(argv)
    if args.points is None:
        args.points = list(QUICK_POINTS if args.quick else FULL_POINTS)
    if args.budget is None:
        args.budget = 0.02 if args.quick else 0.5
    for name in ("degrees", "points"):
        if min(getattr(args, name)) < (0 if name == "degrees" else 1):
            ap.error(f"--{name} must be positive")
    return args


def main(argv=None):
    """Run the benchmark, print the machine and the table, return the list of results."""
    args = parse_args(argv)
    timing = timing_settings(args.quick, args.budget)
    wall = time.perf_counter()
    print_header(f"Bézier triangular patch evaluation in R^{DIMENSION}: cagd vs bezier")
    check = check_points(args.check, args.seed)
    results = []
    for degree in args.degrees:
        b = net(degree, args.seed)
        exact = exact_values(b, barycentric(check))
        for n_points in args.points:
            st = points(n_points, check, args.seed)
            results.append(run_case(b, st, exact[: min(len(exact), n_points)], timing=timing))
    for line in format_table(results):
        print(line)
    print()
    print(f"ms: best time per call (time.perf_counter; best of >= {timing['min_repeats']} repeats, "
          f"{args.budget:g} s of timing per cell).")
    print("cagd = cagd.triangular.evaluate(net, u), u = area coordinates (m, 3);")
    print("bez-bary = bezier.Triangle.evaluate_barycentric_multi(u, verify=False); bez-cart = "
          "bezier.Triangle.evaluate_cartesian_multi((u2, u3), verify=False);")
    print("     the Triangle is built outside the timing; cagd checks its input inside it, bezier "
          "does not (verify=False).")
    print("ratios: cagd time / bezier time (> 1 means cagd is slower).")
    print(f"err: max |computed - exact| over {len(check)} points (corners, on and next to the edges, "
          "random ones) and the 3 coordinates,")
    print("     in ulps of M = max |net coordinate| (np.spacing(M)); exact values in integer "
          "arithmetic from the definition.")
    print(f"total wall time {time.perf_counter() - wall:.1f} s")
    return results


if __name__ == "__main__":
    main()
