"""Benchmark: operations on planar Bézier curves — subdivision, restriction, elevation, hodograph.

Compares ``cagd.curves`` with the Fortran core of ``bezier`` on planar curves (d = 2) of
degree 3, 10 and 30 with seeded random control points in [-1, 1]^2:

* subdivision at t0 = 0.37:  ``cagd.curves.subdivide(b, t0)`` vs
  ``bezier.Curve.specialize(0, t0)`` and ``.specialize(t0, 1)`` (both pieces);
* restriction to [0.2, 0.7]: ``cagd.curves.restrict(b, 0.2, 0.7)`` vs ``.specialize(0.2, 0.7)``;
* degree elevation once:     ``cagd.curves.elevate(b, 1)`` vs ``bezier.Curve.elevate()``;
* the hodograph P' at 10^4 and 10^5 parameters: ``cagd.curves.evaluate(cagd.curves.hodograph(b),
  t)`` vs ``bezier.Curve.evaluate_hodograph(s)``, which takes one float ``s`` and so is
  called once per parameter (bezier has no vectorized hodograph evaluation). For scale, the
  vectorized route that bezier's own ``evaluate_hodograph`` follows inside (differences of
  the nodes, ``evaluate_multi`` on them, times n) is timed too, through bezier's public
  ``Curve(...).evaluate_multi``.

Times are the best of several repeats (``time.perf_counter``, garbage collector off, many
calls per repeat for the microsecond cases; see ``bench_evaluate.best_time``); ``bezier.Curve``
objects are built outside the timing, the ``Curve`` objects bezier returns inside it.
Errors are measured on the outputs of the timed calls against exact references computed
here in ``Fraction`` / integer arithmetic straight from the definitions, sharing no code with
the methods under test:

* subdivision: the two diagonals of de Casteljau's scheme run in Fractions at the exact
  value of the float t0;
* restriction: the blossom values ``P[a, ..., a, b, ..., b]`` (n - i times a, i times b),
  the control points of ``s -> P(a + s (b - a))``, with a, b the exact floats 0.2, 0.7;
* elevation: ``b*_i = i/(n+1) b_(i-1) + (n+1-i)/(n+1) b_i``;
* hodograph: the exact control points ``n (b_(i+1) - b_i)``, then the exact
  ``sum_i C(n-1,i) t^i (1-t)^(n-1-i) h_i`` at a fixed subsample of the parameters (0, 1,
  values next to them, and random ones).

An error is reported in ulps of ``M``, the largest |coordinate| of the input control points
(which bounds every coordinate of the pieces and of the elevated polygon, all in the convex
hull of the input) or, for the hodograph, of its exact control points ``n (b_(i+1) - b_i)``
(which bound |P'(t)| on [0, 1] by the convex hull property).

Run ``python benchmarks/bench_curves.py`` (well under two minutes) or add ``--quick`` for a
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

# Benchmark the checkout this script lives in, not some other installed ``cagd``; the
# helpers shared with bench_evaluate.py (inputs, timing, machine info) live next to it.
_HERE = Path(__file__).resolve().parent
_REPO_ROOT = _HERE.parent
for _path in (_REPO_ROOT, _HERE):
    if str(_path) not in sys.path:
        sys.path.insert(0, str(_path))

import bezier  # noqa: E402

from bench_evaluate import (  # noqa: E402
    aligned,
    best_time,
    check_parameters,
    control_points,
    ms,
    parameters,
    print_header,
    timing_settings,
)
from cagd import curves  # noqa: E402

FULL_DEGREES = (3, 10, 30)
FULL_POINTS = (10**4, 10**5)
QUICK_POINTS = (300, 2000)

T0 = 0.37
INTERVAL = (0.2, 0.7)

#: Operations on control points (one row per degree), then the hodograph (one per size).
POINT_OPERATIONS = ("subdivide", "restrict", "elevate")
OPERATIONS = POINT_OPERATIONS + ("hodograph",)
#: Methods timed per operation: bezier's per-parameter call, and for the hodograph also
#: bezier's vectorized evaluate_multi on the hodograph ("bezier_vec").
METHODS = {op: ("cagd", "bezier") for op in POINT_OPERATIONS}
METHODS["hodograph"] = ("cagd", "bezier", "bezier_vec")

Exact = list[list[Fraction]]  # rows of exact points


# --------------------------------------------------------------------------- exact references


def to_exact(points) -> Exact:
    """Rows of exact numbers: floats become the dyadic rationals they are; Fractions stay."""
    return [[x if isinstance(x, Fraction) else Fraction(float(x)) for x in row] for row in points]


def _lerp(p, q, t):
    """(1 - t) p + t q, coordinatewise, exactly."""
    return [(1 - t) * x + t * y for x, y in zip(p, q)]


def exact_subdivision(b: Exact, t0: Fraction) -> tuple[Exact, Exact]:
    """The diagonals of de Casteljau's scheme at t0: ``b_0^(r)``, r = 0..n, and ``b_i^(n-i)``.

    Level r is ``b_i^(r) = (1 - t0) b_i^(r-1) + t0 b_(i+1)^(r-1)``; ``left`` collects the
    first point of every level, ``right`` the last one (from level n back to level 0).
    """
    level = [list(p) for p in b]
    left, right = [level[0]], [level[-1]]
    while len(level) > 1:
        level = [_lerp(level[i], level[i + 1], t0) for i in range(len(level) - 1)]
        left.append(level[0])
        right.append(level[-1])
    return left, right[::-1]


def exact_blossom(b: Exact, arguments) -> list[Fraction]:
    """The blossom ``P[u_1, ..., u_n]``: de Casteljau with parameter u_r at level r."""
    level = [list(p) for p in b]
    assert len(arguments) == len(level) - 1
    for u in arguments:
        level = [_lerp(level[i], level[i + 1], u) for i in range(len(level) - 1)]
    return level[0]


def exact_restriction(b: Exact, a: Fraction, c: Fraction) -> Exact:
    """Control points of ``s -> P(a + s (c - a))``: ``P[a^(n-i), c^i]``, i = 0..n (blossoming)."""
    n = len(b) - 1
    return [exact_blossom(b, [a] * (n - i) + [c] * i) for i in range(n + 1)]


def exact_elevation(b: Exact) -> Exact:
    """``b*_i = i/(n+1) b_(i-1) + (n+1-i)/(n+1) b_i``, i = 0..n+1 (b_(-1), b_(n+1) unused)."""
    m = len(b)  # n + 1
    d = len(b[0])
    zero = [Fraction(0)] * d
    out = []
    for i in range(m + 1):
        below = b[i - 1] if i > 0 else zero
        here = b[i] if i < m else zero
        out.append([Fraction(i, m) * x + Fraction(m - i, m) * y for x, y in zip(below, here)])
    return out


def exact_hodograph(b: Exact) -> Exact:
    """``h_i = n (b_(i+1) - b_i)``, i = 0..n-1 (one zero point for a constant curve)."""
    n = len(b) - 1
    if n == 0:
        return [[Fraction(0)] * len(b[0])]
    return [[n * (y - x) for x, y in zip(b[i], b[i + 1])] for i in range(n)]


def exact_values(b: Exact, t) -> Exact:
    """``sum_i C(n,i) t^i (1-t)^(n-i) b_i`` at each rational t (floats taken exactly).

    With ``t = p/q`` and ``b_ij = B_ij / D`` (D the common denominator) the value is
    ``sum_i C(n,i) p^i (q-p)^(n-i) B_ij / (q^n D)``, an integer sum.
    """
    n = len(b) - 1
    denom = math.lcm(*(x.denominator for row in b for x in row))
    big_b = [[int(x * denom) for x in row] for row in b]
    out = []
    for tk in t:
        p, q = (tk if isinstance(tk, Fraction) else Fraction(float(tk))).as_integer_ratio()
        weights = [math.comb(n, i) * p**i * (q - p) ** (n - i) for i in range(n + 1)]
        scale = q**n * denom
        out.append(
            [Fraction(sum(w * row[j] for w, row in zip(weights, big_b)), scale) for j in range(len(b[0]))]
        )
    return out


def max_abs(exact: Exact) -> Fraction:
    return max(abs(x) for row in exact for x in row)


def max_error(computed, exact: Exact) -> Fraction:
    """max_{k,j} |computed[k][j] - exact[k][j]|, exactly; shapes must agree row by row."""
    computed = np.asarray(computed)
    assert computed.shape[0] >= len(exact) and computed.shape[1] == len(exact[0]), computed.shape
    worst = Fraction(0)
    for row, ref in zip(computed, exact):
        for x, e in zip(row, ref):
            x = float(x)
            if not math.isfinite(x):
                raise FloatingPointError(f"non-finite value {x} in a computed result")
            worst = max(worst, abs(Fraction(x) - e))
    return worst


# --------------------------------------------------------------------------- the benchmark


def _measure(func, extract, exact: Exact, scale: Fraction, timing) -> dict:
    """Time ``func``; ``extract`` turns its last value into an array of rows to compare."""
    seconds, repeats, loops, value = best_time(func, **timing)
    computed = extract(value)
    err = max_error(computed, exact)
    ulp = Fraction(float(np.spacing(float(scale))))
    return {
        "seconds": seconds,
        "repeats": repeats,
        "loops": loops,
        "max_error": float(err),
        "error_ulps": float(err / ulp),
        "relative_error": float(err / scale) if scale else float(err),
    }


def run_point_operations(b: np.ndarray, timing) -> list[dict]:
    """Subdivision, restriction and elevation of the curve with control points b (n+1, 2)."""
    n = b.shape[0] - 1
    curve = bezier.Curve(np.asfortranarray(b.T), degree=n)  # nodes are (d, n+1)
    exact_b = to_exact(b)
    scale = max_abs(exact_b)
    t0, (lo, hi) = T0, INTERVAL
    nodes = lambda c: c.nodes.T  # noqa: E731  bezier Curve (d, n+1) -> rows (n+1, d)

    left, right = exact_subdivision(exact_b, Fraction(t0))
    cases = {
        "subdivide": (
            lambda: curves.subdivide(b, t0),
            lambda v: np.concatenate(v),
            lambda: (curve.specialize(0.0, t0), curve.specialize(t0, 1.0)),
            lambda v: np.concatenate([nodes(v[0]), nodes(v[1])]),
            left + right,
        ),
        "restrict": (
            lambda: curves.restrict(b, lo, hi),
            np.asarray,
            lambda: curve.specialize(lo, hi),
            nodes,
            exact_restriction(exact_b, Fraction(lo), Fraction(hi)),
        ),
        "elevate": (
            lambda: curves.elevate(b, 1),
            np.asarray,
            lambda: curve.elevate(),
            nodes,
            exact_elevation(exact_b),
        ),
    }
    results = []
    for op in POINT_OPERATIONS:
        f_cagd, x_cagd, f_bez, x_bez, exact = cases[op]
        results.append(
            {
                "operation": op,
                "degree": n,
                "points": None,
                "scale": float(scale),
                "cagd": _measure(f_cagd, x_cagd, exact, scale, timing),
                "bezier": _measure(f_bez, x_bez, exact, scale, timing),
            }
        )
    return results


def run_hodograph(b: np.ndarray, t: np.ndarray, exact: Exact, scale: Fraction, timing) -> dict:
    """P'(t) at every parameter: cagd vectorized, bezier once per parameter, bezier vectorized."""
    n = b.shape[0] - 1
    nodes = np.asfortranarray(b.T)
    curve = bezier.Curve(nodes, degree=n)
    hodograph_at = curve.evaluate_hodograph
    s_list = t.tolist()  # Python floats, built outside the timing like the Curve

    def bezier_per_parameter():
        return np.hstack([hodograph_at(s) for s in s_list])  # each call gives (d, 1)

    def bezier_vectorized():  # what evaluate_hodograph does inside, for all s at once
        diff = np.asfortranarray(nodes[:, 1:] - nodes[:, :-1])
        return n * bezier.Curve(diff, degree=n - 1, copy=False).evaluate_multi(t)

    funcs = {
        "cagd": (lambda: curves.evaluate(curves.hodograph(b), t), np.asarray),
        "bezier": (bezier_per_parameter, lambda v: v.T),
        "bezier_vec": (bezier_vectorized, lambda v: v.T),
    }
    result = {"operation": "hodograph", "degree": n, "points": t.size, "scale": float(scale)}
    for name in METHODS["hodograph"]:
        func, extract = funcs[name]

        def checked(v, extract=extract):
            v = extract(v)
            assert v.shape == (t.size, 2), (name, v.shape)
            return v

        result[name] = _measure(func, checked, exact, scale, timing)
    return result


def _table(header, rows) -> list[str]:
    return aligned(header, rows)


def format_tables(results) -> list[str]:
    point_rows = [
        [
            r["operation"], str(r["degree"]),
            ms(r["cagd"]["seconds"]), ms(r["bezier"]["seconds"]),
            f"{r['cagd']['seconds'] / r['bezier']['seconds']:.2f}",
            f"{r['cagd']['error_ulps']:.2f}", f"{r['bezier']['error_ulps']:.2f}",
        ]
        for r in results
        if r["operation"] in POINT_OPERATIONS
    ]
    hodo_rows = [
        [
            str(r["degree"]), f"{r['points']:,}",
            ms(r["cagd"]["seconds"]), ms(r["bezier"]["seconds"]), ms(r["bezier_vec"]["seconds"]),
            f"{r['cagd']['seconds'] / r['bezier']['seconds']:.3f}",
            f"{r['cagd']['seconds'] / r['bezier_vec']['seconds']:.2f}",
            f"{r['cagd']['error_ulps']:.2f}", f"{r['bezier']['error_ulps']:.2f}",
            f"{r['bezier_vec']['error_ulps']:.2f}",
        ]
        for r in results
        if r["operation"] == "hodograph"
    ]
    out = _table(
        ["operation", "degree", "cagd ms", "bezier ms", "cagd/bez", "err cagd", "err bez"],
        point_rows,
    )
    out.append("")
    out += _table(
        [
            "degree", "points", "cagd ms", "bez per-s ms", "bezV ms",
            "cagd/bez per-s", "cagd/bezV", "err cagd", "err per-s", "err bezV",
        ],
        hodo_rows,
    )
    return out


def parse_args(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--quick", action="store_true",
                    help=f"smoke test: hodograph at {', '.join(map(str, QUICK_POINTS))} points, "
                         "few repeats")
    ap.add_argument("--degrees", type=int, nargs="+", default=list(FULL_DEGREES))
    ap.add_argument("--points", type=int, nargs="+", default=None,
                    help="numbers of hodograph parameters (default 1e4 1e5)")
    ap.add_argument("--check", type=int, default=200,
                    help="size of the hodograph error subsample (default 200)")
    ap.add_argument("--seed", type=int, default=20240620)
    ap.add_argument("--budget", type=float, default=None,
                    help="seconds of timing per method and case (default 0.4; 0.02 with --quick)")
    args = ap.parse_args(argv)
    if args.points is None:
        args.points = list(QUICK_POINTS if args.quick else FULL_POINTS)
    if args.budget is None:
        args.budget = 0.02 if args.quick else 0.4
    if min(args.degrees) < 1:
        ap.error("degrees must be >= 1 (bezier's specialize assumes a degree >= 1)")
    return args


def main(argv=None):
    """Run the benchmark, print the machine and the tables, return the list of results."""
    args = parse_args(argv)
    timing = timing_settings(args.quick, args.budget)
    wall = time.perf_counter()
    print_header("Bézier curve operations, planar (d = 2): cagd vs bezier")
    check = check_parameters(args.check, args.seed)
    results = []
    for degree in args.degrees:
        b = control_points(degree, args.seed)
        results += run_point_operations(b, timing)
        exact_h = exact_hodograph(to_exact(b))
        scale_h = max_abs(exact_h)
        exact = exact_values(exact_h, check)
        for n_points in args.points:
            t = parameters(n_points, check, args.seed)
            k = min(len(exact), n_points)
            results.append(run_hodograph(b, t, exact[:k], scale_h, timing))
    for line in format_tables(results):
        print(line)
    print()
    print("ms: best time per call (time.perf_counter; best of >= "
          f"{timing['min_repeats']} repeats, {args.budget:g} s of timing per cell).")
    print(f"subdivide: cagd.curves.subdivide(b, {T0}) vs bezier.Curve.specialize(0, {T0}) and "
          f"specialize({T0}, 1), both pieces;")
    print(f"restrict: cagd.curves.restrict(b, {INTERVAL[0]}, {INTERVAL[1]}) vs "
          f"specialize({INTERVAL[0]}, {INTERVAL[1]}); elevate: cagd.curves.elevate(b, 1) vs "
          "bezier.Curve.elevate().")
    print("hodograph: cagd.curves.evaluate(cagd.curves.hodograph(b), t), vectorized over t, vs")
    print("  bez per-s = bezier.Curve.evaluate_hodograph(s) CALLED ONCE PER PARAMETER (it takes "
          "one float; bezier has no")
    print("  vectorized hodograph), looping over a list of floats, results stacked with "
          "np.hstack;")
    print("  bezV = n * bezier.Curve(nodes[:, 1:] - nodes[:, :-1], n - 1).evaluate_multi(t), the "
          "same computation vectorized")
    print("  (differences in numpy, evaluation in bezier's Fortran VS scheme), for scale.")
    print("bezier.Curve of the input built outside the timing; ratios: cagd time / bezier time "
          "(> 1: cagd slower).")
    print("err: max |computed - exact| over all output control points (hodograph: over "
          f"{len(check)} of the parameters, including 0, 1")
    print("     and values next to them) and both coordinates, in ulps of M, i.e. / np.spacing(M);")
    scales = {r["degree"]: r["scale"] for r in results if r["operation"] == "subdivide"}
    print("     M = max |input control point coordinate| (points uniform in [-1, 1]^2): " + ", ".join(
        f"{deg}: {m:.3f}" for deg, m in scales.items()) + ";")
    scales = {r["degree"]: r["scale"] for r in results if r["operation"] == "hodograph"}
    print("     for the hodograph M = max |coordinate of n (b_(i+1) - b_i)|: " + ", ".join(
        f"{deg}: {m:.3f}" for deg, m in scales.items()) + ".")
    print("exact references in Fractions: de Casteljau diagonals (subdivide), blossoms "
          "P[a^(n-i), b^i] (restrict),")
    print("     i/(n+1) b_(i-1) + (n+1-i)/(n+1) b_i (elevate), n (b_(i+1) - b_i) evaluated in "
          "integer arithmetic (hodograph).")
    print(f"total wall time {time.perf_counter() - wall:.1f} s")
    return results


if __name__ == "__main__":
    main()
