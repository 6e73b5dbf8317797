"""Benchmark: evaluating a planar Bézier curve at many parameters.

Compares, for curves of degree 3, 10 and 30 and 10^3 ... 10^6 parameters in [0, 1]:

* ``cagd.bernstein.evaluate``          the O(n) VS scheme (Horner in Bernstein form), numpy;
* ``cagd.bernstein.de_casteljau``      all O(n^2) levels, of which the last one is the value;
* ``bezier.Curve.evaluate_multi``      the VS scheme in the Fortran core of ``bezier``.

Times are the best of several repeats (``time.perf_counter``, garbage collector off while
timing, several calls per repeat for the small cases). Errors are measured on the outputs of
the timed calls, at a fixed subsample of the parameters (0, 1, values next to them, and
random ones), against the exact value of ``sum_i C(n,i) t^i (1-t)^(n-i) b_i`` computed in
integer / ``Fraction`` arithmetic straight from that definition (no shared code with the
methods under test). An error is reported in ulps of ``M = max |coordinate of a control
point|``; since the curve lies in the convex hull of its control points, ``M`` bounds every
``|coordinate|`` of the curve on [0, 1].

Run ``python benchmarks/bench_evaluate.py`` (about a minute) or add ``--quick`` for a smoke
test (a few seconds). No result here is a pass/fail criterion.
"""

from __future__ import annotations

import argparse
import gc
import math
import os
import platform
import sys
import time
from fractions import Fraction
from pathlib import Path

import numpy as np

# Benchmark the checkout this script lives in, not some other installed ``cagd``.
_REPO_ROOT = Path(__file__).resolve().parents[1]
if str(_REPO_ROOT) not in sys.path:
    sys.path.insert(0, str(_REPO_ROOT))

import bezier  # noqa: E402

import cagd  # noqa: E402
from cagd import bernstein  # noqa: E402

FULL_DEGREES = (3, 10, 30)
FULL_POINTS = (10**3, 10**4, 10**5, 10**6)
QUICK_POINTS = (300, 2000)

METHODS = ("cagd", "decasteljau", "bezier")

# Parameters in every error subsample: the ends and their neighbours.
_EDGE_PARAMETERS = (
    0.0,
    5e-324,  # smallest subnormal
    1e-300,
    2.0**-60,
    2.0**-53,
    1e-12,
    1e-6,
    1e-3,
    0.5,
    1 - 1e-3,
    1 - 1e-6,
    1 - 1e-12,
    1 - 2.0**-52,
    float(np.nextafter(1.0, 0.0)),  # 1 - 2^-53
    1.0,
)


# --------------------------------------------------------------------------- inputs


def control_points(degree: int, seed: int) -> np.ndarray:
    """Fixed random control points in [-1, 1]^2, shape (degree + 1, 2)."""
    rng = np.random.default_rng([seed, degree])
    return rng.uniform(-1.0, 1.0, size=(degree + 1, 2))


def check_parameters(n_check: int, seed: int) -> np.ndarray:
    """The error subsample: the edge parameters, then uniform random ones in [0, 1)."""
    rng = np.random.default_rng([seed, 1])
    edge = np.array(_EDGE_PARAMETERS)
    extra = max(n_check - edge.size, 0)
    return np.concatenate([edge, rng.random(extra)])[:n_check]


def parameters(n_points: int, check: np.ndarray, seed: int) -> np.ndarray:
    """``n_points`` parameters in [0, 1]; the first ones are the error subsample ``check``."""
    rng = np.random.default_rng([seed, 2, n_points])
    k = min(check.size, n_points)
    return np.ascontiguousarray(np.concatenate([check[:k], rng.random(n_points - k)]))


def decasteljau_bytes(degree: int, n_points: int, dim: int = 2) -> int:
    """Peak memory of ``de_casteljau`` (float64): all levels 1..n kept, plus two temporaries."""
    kept = degree * (degree + 1) // 2  # points in levels 1..n, per parameter
    return (kept + 2 * degree) * n_points * dim * 8


# --------------------------------------------------------------------------- exact values


def exact_values(b: np.ndarray, t: np.ndarray) -> list[list[Fraction]]:
    """``p(t_k) = sum_i C(n,i) t_k^i (1-t_k)^(n-i) b_i`` for each t_k, exactly.

    Floats are dyadic rationals: with ``t = p/q`` and ``b_ij = B_ij / D`` (q, D powers of
    two, p, B_ij integers) the value is ``sum_i C(n,i) p^i (q-p)^(n-i) B_ij / (q^n D)``.
    """
    n = b.shape[0] - 1
    frac_b = [[Fraction(float(x)) for x in row] for row in b]
    denom = max(f.denominator for row in frac_b for f in row)
    big_b = [[int(f * denom) for f in row] for row in frac_b]
    out = []
    for tk in t:
        p, q = Fraction(float(tk)).as_integer_ratio()
        weights = [math.comb(n, i) * p**i * (q - p) ** (n - i) for i in range(n + 1)]
        scale = q**n * denom
        out.append(
            [
                Fraction(sum(w * row[j] for w, row in zip(weights, big_b)), scale)
                for j in range(b.shape[1])
            ]
        )
    return out


def max_error(computed: np.ndarray, exact: list[list[Fraction]]) -> Fraction:
    """max_{k,j} |computed[k, j] - exact[k][j]|, exactly (computed has shape (>=K, d))."""
    worst = Fraction(0)
    for row, ref in zip(computed, exact):
        for x, e in zip(row, ref):
            x = float(x)
            if not math.isfinite(x):
                raise FloatingPointError(f"non-finite value {x} in a computed curve point")
            worst = max(worst, abs(Fraction(x) - e))
    return worst


# --------------------------------------------------------------------------- timing


def best_time(func, *, budget: float, min_repeats: int, max_repeats: int, min_repeat_time: float):
    """Best seconds per call of ``func()`` and the value of the last call.

    One repeat runs ``func`` ``loops`` times, with ``loops`` chosen so that a repeat lasts at
    least ``min_repeat_time``; repeats continue until ``budget`` seconds have been spent,
    between ``min_repeats`` and ``max_repeats`` of them.
    """
    gc_was_enabled = gc.isenabled()
    gc.disable()
    try:
        start = time.perf_counter()
        value = func()
        first = time.perf_counter() - start
        loops = max(1, math.ceil(min_repeat_time / max(first, 1e-9)))
        times = [first] if loops == 1 else []
        spent = first
        while len(times) < min_repeats or (spent < budget and len(times) < max_repeats):
            start = time.perf_counter()
            for _ in range(loops):
                value = func()
            elapsed = time.perf_counter() - start
            spent += elapsed
            times.append(elapsed / loops)
    finally:
        if gc_was_enabled:
            gc.enable()
    return min(times), len(times), loops, value


# --------------------------------------------------------------------------- the benchmark


def run_case(b, t, exact, *, max_mem_bytes, timing):
    """Time the three methods on control points b (n+1, 2) and parameters t; measure errors."""
    n = b.shape[0] - 1
    curve = bezier.Curve(np.asfortranarray(b.T), degree=n)  # nodes are (d, n+1)
    funcs = {
        "cagd": lambda: bernstein.evaluate(b, t),
        "decasteljau": lambda: bernstein.de_casteljau(b, t)[-1][0],
        "bezier": lambda: curve.evaluate_multi(t),
    }
    m = Fraction(float(np.max(np.abs(b))))
    result = {"degree": n, "points": t.size, "max_abs_b": float(m)}
    for name in METHODS:
        if name == "decasteljau" and decasteljau_bytes(n, t.size) > max_mem_bytes:
            result[name] = {"skipped": f"needs ~{decasteljau_bytes(n, t.size) / 1e9:.1f} GB"}
            continue
        # bezier returns (d, N): its values are transposed to (N, d)
        result[name] = timed(funcs[name], exact, m, timing, shape=(t.size, 2), transpose=name == "bezier")
    return result


def timed(func, exact, m: Fraction, timing: dict, *, shape: tuple, transpose: bool = False) -> dict:
    """The best time of ``func`` and the largest error of its first ``len(exact)`` rows against
    the exact values, also in ulps of ``m`` (the largest coordinate; shared with bench_triangles.py)."""
    seconds, repeats, loops, value = best_time(func, **timing)
    value = np.asarray(value).T if transpose else np.asarray(value)
    assert value.shape == shape, value.shape
    err = max_error(value[: len(exact)], exact)
    ulp_m = Fraction(float(np.spacing(float(m))))
    return {
        "seconds": seconds,
        "repeats": repeats,
        "loops": loops,
        "max_error": float(err),
        "error_ulps": float(err / ulp_m),
        "relative_error": float(err / m) if m else float(err),
    }


def machine_lines() -> list[str]:
    try:
        affinity = len(os.sched_getaffinity(0))
    except (AttributeError, OSError):
        affinity = None
    cpu = platform.processor() or platform.machine()
    try:
        with open("/proc/cpuinfo") as f:
            cpu = next(line.split(":", 1)[1].strip() for line in f if line.startswith("model name"))
    except (OSError, StopIteration):
        pass
    try:
        from bezier import _speedup  # noqa: F401

        core = "Fortran core (bezier._speedup)"
    except ImportError:
        core = "pure-Python fallback, no Fortran core"
    cpus = f"{os.cpu_count()}" + (f" (usable: {affinity})" if affinity is not None else "")
    return [
        f"python {platform.python_version()} on {platform.system()} {platform.machine()}",
        f"numpy {np.__version__}; bezier {bezier.__version__}, {core}; cagd {cagd.__version__}",
        f"CPU count {cpus}; {cpu}",
    ]


def ms(seconds: float) -> str:
    """Milliseconds with about four significant digits (shared with bench_curves.py)."""
    ms = seconds * 1e3
    return f"{ms:.4f}" if ms < 1 else f"{ms:.3f}" if ms < 100 else f"{ms:.1f}"


def format_table(results) -> list[str]:
    header = [
        "degree", "points",
        "cagd ms", "deCast ms", "bezier ms",
        "cagd/bez", "dC/bez",
        "err cagd", "err dC", "err bez",
    ]
    rows = []
    for r in results:
        c, d, z = r["cagd"], r["decasteljau"], r["bezier"]
        d_skipped = "skipped" in d
        rows.append(
            [
                str(r["degree"]), f"{r['points']:,}",
                ms(c["seconds"]), "skipped*" if d_skipped else ms(d["seconds"]), ms(z["seconds"]),
                f"{c['seconds'] / z['seconds']:.2f}",
                "-" if d_skipped else f"{d['seconds'] / z['seconds']:.2f}",
                f"{c['error_ulps']:.2f}", "-" if d_skipped else f"{d['error_ulps']:.2f}",
                f"{z['error_ulps']:.2f}",
            ]
        )
    return aligned(header, rows)


def aligned(header: list[str], rows: list[list[str]]) -> list[str]:
    """A table's lines: right-aligned columns under a header and a rule (shared by the scripts)."""
    widths = [max(len(x) for x in col) for col in zip(header, *rows)]
    line = lambda cells: "  ".join(x.rjust(w) for x, w in zip(cells, widths))  # noqa: E731
    return [line(header), line(["-" * w for w in widths])] + [line(row) for row in rows]


def print_header(title: str) -> None:
    """The benchmark's title and the machine it runs on (shared with bench_curves.py)."""
    print(title)
    for line in machine_lines():
        print(line)
    print()


def timing_settings(quick: bool, budget: float) -> dict:
    """How long each cell of a table is timed (shared with bench_curves.py)."""
    return {
        "budget": budget,
        "min_repeats": 2 if quick else 5,
        "max_repeats": 3 if quick else 50,
        "min_repeat_time": 0.002 if quick else 0.02,
    }


def parse_args(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--quick", action="store_true",
                    help=f"smoke test: {', '.join(map(str, QUICK_POINTS))} points, few repeats")
    ap.add_argument("--degrees", type=int, nargs="+", default=list(FULL_DEGREES))
    ap.add_argument("--points", type=int, nargs="+", default=None,
                    help="numbers of parameters (default 1e3 1e4 1e5 1e6)")
    ap.add_argument("--check", type=int, default=200,
                    help="size of the error subsample (default 200)")
    ap.add_argument("--seed", type=int, default=20240620)
    ap.add_argument("--max-mem-gb", type=float, default=2.0,
                    help="skip de Casteljau where its levels would need more (default 2)")
    ap.add_argument("--budget", type=float, default=None,
                    help="seconds of timing per method and case (default 0.5; 0.02 with --quick)")
    args = ap.parse_args(argv)
    if args.points is None:
        args.points = list(QUICK_POINTS if args.quick else FULL_POINTS)
    if args.budget is None:
        args.budget = 0.02 if args.quick else 0.5
    return args


def main(argv=None):
    """Run the benchmark, print the machine and the table, return the list of results."""
    args = parse_args(argv)
    timing = timing_settings(args.quick, args.budget)
    wall = time.perf_counter()
    print_header("Bézier curve evaluation, planar (d = 2): cagd vs bezier")
    check = check_parameters(args.check, args.seed)
    results = []
    for degree in args.degrees:
        b = control_points(degree, args.seed)
        exact = exact_values(b, check)
        for n_points in args.points:
            t = parameters(n_points, check, args.seed)
            results.append(
                run_case(b, t, exact[: min(len(exact), n_points)],
                         max_mem_bytes=args.max_mem_gb * 1e9, timing=timing)
            )
    for line in format_table(results):
        print(line)
    print()
    print("ms: best time per call (time.perf_counter; best of >= "
          f"{timing['min_repeats']} repeats, {args.budget:g} s of timing per cell).")
    print("cagd = cagd.bernstein.evaluate (VS scheme); deCast = cagd.bernstein.de_casteljau, "
          "last level;")
    print("bezier = bezier.Curve(nodes, degree).evaluate_multi (curve built outside the timing).")
    print("ratios: time / bezier time (> 1 means slower than bezier).")
    print(f"err: max |computed - exact| over {len(check)} parameters (0, 1, values next to them "
          "down to 5e-324 and 1 - 2^-53,")
    print("     and random ones) and both coordinates, in ulps of M = max |control point "
          "coordinate|, i.e. / np.spacing(M);")
    scales = {r["degree"]: r["max_abs_b"] for r in results}
    print("     control points uniform in [-1, 1]^2; M (1 ulp) by degree: " + ", ".join(
        f"{deg}: {m:.3f} ({np.spacing(m):.2g})" for deg, m in scales.items()) + ";")
    print("     exact = sum C(n,i) t^i (1-t)^(n-i) b_i in integer arithmetic.")
    skipped = [r for r in results if "skipped" in r["decasteljau"]]
    for r in skipped:
        print(f"* de Casteljau skipped at degree {r['degree']}, {r['points']:,} points: it keeps "
              f"all levels, {r['decasteljau']['skipped']} > --max-mem-gb {args.max_mem_gb:g}.")
    print(f"total wall time {time.perf_counter() - wall:.1f} s")
    return results


if __name__ == "__main__":
    main()
