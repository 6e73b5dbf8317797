"""Input checks shared by every module of :mod:`cagd`.

Each checker turns user input into a float array of a documented shape or raises a
``ValueError`` / ``TypeError`` that names the argument and says what was expected, so a
student never meets a numpy traceback from deep inside an algorithm. There is one checker per
concept (a number, a tolerance, a count, coefficients, control points, weights, a result size):
modules call these at the edge of every public function and write no checks of their own.

Rules that hold everywhere:

* ``bool`` is not a number: ``True`` is refused wherever a number, a count or an array of
  numbers is expected (it is almost always a slip, e.g. a flag passed in the wrong position);
* a checked array never shares memory with the caller's input, so a result built from it
  cannot alias the caller's data (:func:`finite_array` always copies);
* tolerances are finite reals >= 0 (:func:`tolerance`).
"""

from __future__ import annotations

import math
import numbers
from fractions import Fraction

import numpy as np

__all__ = [
    "coefficients",
    "control_points",
    "parameters",
    "real_number",
    "nonnegative_int",
    "finite_array",
    "tolerance",
    "positive_weights",
    "weights_are_positive",
    "result_size",
    "work",
    "positive_number",
    "flag",
    "finite_result",
    "power_of_two_scale",
    "plane_points",
    "rows",
    "triangle",
    "area_coordinates",
    "bnet",
    "bnet_degree",
    "area_direction",
    "symmetric_matrix",
]

#: A triangle whose area is at most this times the square of its longest edge is degenerate:
#: coordinates w.r.t. it would have a condition number above about 1 / TRIANGLE_DEGENERACY.
TRIANGLE_DEGENERACY = 1e-12
#: Float area coordinates must sum to 1 within this, relative to max(1, max |u_i|).
AREA_SUM_TOLERANCE = 1e-9

#: Caps on the work of an algorithm (see :func:`work`): a few seconds at most. Float work
#: counts elementary operations; exact work counts operations on Python integers (callers
#: weight an operation on long integers by their length).
FLOAT_WORK_LIMIT = 4 * 10**8
EXACT_WORK_LIMIT = 4 * 10**6


def _has_bool(value) -> bool:
    """True when a (nested) list or tuple holds a bool, which numpy would turn into 0 or 1."""
    if isinstance(value, (bool, np.bool_)):
        return True
    return isinstance(value, (list, tuple)) and any(_has_bool(v) for v in value)


def finite_array(value, name: str, *, allow_object: bool = False) -> np.ndarray:
    """``value`` as a float array (or an object array of exact numbers), all finite."""
    if _has_bool(value):
        raise TypeError(f"{name} must contain real numbers, got booleans")
    try:
        arr = np.asarray(value)
    except Exception as exc:  # ragged lists and the like
        raise ValueError(f"{name} must be an array of numbers ({exc})") from exc
    if arr.dtype == object and allow_object:
        arr = arr.copy()  # a result never shares memory with an input
        for v in arr.flat:
            if not isinstance(v, numbers.Real) or isinstance(v, bool):
                raise TypeError(f"{name} must contain real numbers, got {type(v).__name__}")
            if not isinstance(v, numbers.Rational) and not math.isfinite(v):
                raise ValueError(f"{name} must be finite (it contains NaN or infinity)")
        return arr
    if arr.dtype.kind == "b":
        raise TypeError(f"{name} must contain real numbers, got booleans")
    if arr.dtype.kind not in "iuf":
        raise TypeError(f"{name} must contain real numbers, got dtype {arr.dtype}")
    arr = arr.astype(float)  # always a copy: a result never shares memory with an input
    if not np.all(np.isfinite(arr)):
        raise ValueError(f"{name} must be finite (it contains NaN or infinity)")
    return arr


def coefficients(value, name: str = "coefficients", *, exact: bool = False) -> np.ndarray:
    """Bernstein coefficients or control points: shape ``(n+1,)`` or ``(n+1, d)``, n >= 0.

    With ``exact=True`` an object array of Fractions (or ints) is kept as it is, so the
    same algorithms run in exact rational arithmetic.
    """
    arr = finite_array(value, name, allow_object=exact)
    if arr.ndim not in (1, 2):
        raise ValueError(
            f"{name} must have shape (n+1,) or (n+1, d); got an array of shape {arr.shape}"
        )
    if arr.shape[0] == 0:
        raise ValueError(f"{name} must hold at least one coefficient (degree n >= 0); got none")
    if arr.ndim == 2 and arr.shape[1] == 0:
        raise ValueError(f"{name} must have at least one coordinate; got shape {arr.shape}")
    return arr


def parameters(value, name: str = "t") -> np.ndarray:
    """Parameter values: a scalar or any array of finite reals (every real t is allowed).

    Exact numbers (a ``Fraction`` t) are accepted and rounded to floats.
    """
    arr = finite_array(value, name, allow_object=True)
    if arr.dtype != object:
        return arr
    try:
        return arr.astype(float)
    except OverflowError:  # an exact number beyond the float range
        raise ValueError(f"{name} must be within the float range (about ±1.8e308); got an exact number "
                         "beyond it") from None


def nonnegative_int(value, name: str) -> int:
    """An integer >= 0 (degree, order of a derivative, number of steps)."""
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        raise TypeError(f"{name} must be a non-negative integer, got {value!r}")
    if value < 0:
        raise ValueError(f"{name} must be a non-negative integer, got {value}")
    return int(value)


def control_points(
    value, name: str = "points", *, exact: bool = False, dimension: int | None = None, purpose: str = ""
) -> np.ndarray:
    """Control points of a curve: shape ``(n+1, d)``, one row per point, n >= 0, d >= 1.

    With ``dimension`` the points must lie in R^dimension (``purpose`` says why, e.g.
    "for a planar convex hull"). With ``exact=True`` Fractions are kept (an object array).
    """
    arr = finite_array(value, name, allow_object=exact)
    for_what = f" {purpose}" if purpose else ""
    if arr.ndim != 2:
        hint = (
            " (a row per control point; for a curve in R^1 use shape (n+1, 1), for the "
            "coefficients of a scalar polynomial use cagd.bernstein)"
            if arr.ndim == 1
            else ""
        )
        raise ValueError(
            f"{name} must be control points of shape (n+1, d){for_what}; got an array of shape "
            f"{arr.shape}{hint}"
        )
    if arr.shape[0] == 0:
        raise ValueError(f"{name} must hold at least one control point (degree n >= 0); got none")
    if arr.shape[1] == 0:
        raise ValueError(f"{name} must have at least one coordinate; got shape {arr.shape}")
    if dimension is not None and arr.shape[1] != dimension:
        space = "the plane" if dimension == 2 else f"R^{dimension}"
        raise ValueError(
            f"{name} must be points in {space}, shape (n+1, {dimension}){for_what}; "
            f"got shape {arr.shape}"
        )
    return arr


def real_number(value, name: str, *, exact: bool = False):
    """A single finite real number (a parameter t0, an interval end): a float.

    With ``exact=True`` an int or a ``Fraction`` is returned as a ``Fraction`` (other reals as
    floats), so that algorithms on Fraction control points can stay exact.
    """
    if isinstance(value, np.ndarray):
        if value.shape != ():
            raise ValueError(f"{name} must be a single real number; got an array of shape {value.shape}")
        value = value.item()
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, numbers.Real):
        if isinstance(value, (list, tuple)):
            raise TypeError(f"{name} must be a single real number, got a {type(value).__name__} {value!r}")
        raise TypeError(f"{name} must be a real number, got {value!r}")
    if isinstance(value, numbers.Rational):
        if not exact:
            return float(value)
        if isinstance(value, numbers.Integral):
            return Fraction(int(value))
        return Fraction(value.numerator, value.denominator)
    value = float(value)
    if not math.isfinite(value):
        raise ValueError(f"{name} must be finite, got {value!r}")
    return value


def tolerance(value, name: str = "tol") -> float:
    """A tolerance: a finite real number >= 0, as a float.

    ``None``, a negative number, NaN or infinity would silently change answers (a negative
    tolerance makes every "is it zero?" test fail), so they are refused.
    """
    if value is None:
        raise TypeError(f"{name} must be a real number >= 0 (a tolerance), got None")
    value = float(real_number(value, name))
    if value < 0:
        raise ValueError(f"{name} must be >= 0 (a tolerance), got {value!r}")
    return value


def positive_weights(value, count: int | None = None, name: str = "weights") -> np.ndarray:
    """``value`` as a 1-D float array of ``count`` strictly positive, finite weights.

    ``count`` is the number of control points the weights belong to (n + 1); ``None`` skips
    the length check (but at least one weight is still required).
    """
    w = parameters(value, name)  # (exact weights become floats, with a clear error beyond the range)
    if w.ndim != 1:
        raise ValueError(f"{name} must be a 1-D array (w_0, ..., w_n); got an array of shape {w.shape}")
    if w.shape[0] == 0:
        raise ValueError(f"{name} must hold at least one weight; got none")
    if count is not None and w.shape[0] != count:
        raise ValueError(
            f"{name} must have one weight per control point: {count} control points, "
            f"got {w.shape[0]} weights"
        )
    bad = np.flatnonzero(~(w > 0))
    if bad.size:
        listed = ", ".join(f"w_{i} = {float(w[i])!r}" for i in bad[:5]) + (", ..." if bad.size > 5 else "")
        raise ValueError(f"{name} must be positive (every w_i > 0); got {listed}")
    return w


def weights_are_positive(value) -> bool:
    """True iff ``value`` is a non-empty 1-D array of finite numbers, all strictly positive.

    Never raises (whatever ``value`` is): it is the question to ask of weights produced by
    extrapolation.
    """
    try:
        if _has_bool(value) or np.asarray(value).dtype.kind == "b":  # bool is not a number
            return False
        w = np.asarray(value, dtype=float)
        return bool(w.ndim == 1 and w.size > 0 and np.all(np.isfinite(w)) and np.all(w > 0))
    except Exception:  # noqa: BLE001 - any junk is simply "not positive weights"
        return False


def result_size(count: int, name: str, *, limit: int = 50_000_000, what: str = "numbers") -> int:
    """Refuse a result of more than ``limit`` ``what`` before it is allocated.

    ``name`` is the argument that asked for it; the message gives the size and the cap, so
    a user asking for 2**40 samples meets a ``ValueError`` and not a ``MemoryError``.
    """
    if count > limit:
        raise ValueError(
            f"{name} asks for a result of {count:.3g} {what}, above the limit of {limit:.3g}; "
            "ask for fewer"
        )
    return int(count)


def work(count: int, name: str, what: str, exact: bool) -> None:
    """Refuse a computation of more than the work limit before it starts, naming ``name``:
    a cap on the running time, as :func:`result_size` is a cap on memory."""
    limit = EXACT_WORK_LIMIT if exact else FLOAT_WORK_LIMIT
    if count > limit:
        mode = "exact (Fraction)" if exact else "floating-point"
        raise ValueError(
            f"{name} asks for about {count:.3g} {what}, above the limit of {limit:.3g} for "
            f"{mode} arithmetic (a few seconds); ask for less"
        )


def positive_number(value, name: str, *, exact: bool = False, what: str = ""):
    """A finite real number > 0 (a length, a speed ratio); ``what`` says what it is."""
    number = real_number(value, name, exact=exact)
    if not number > 0:
        raise ValueError(f"{name} must be > 0{what}, got {value!r}")
    return number


def flag(value, name: str) -> bool:
    """True or False: a string, a number or None in the place of a flag is a slip."""
    if not isinstance(value, (bool, np.bool_)):
        raise TypeError(f"{name} must be True or False, got {value!r}")
    return bool(value)


def finite_result(names: str, compute):
    """``compute()``, whose arrays (one, or a tuple or list of them) must come out finite.

    Inputs are finite when this runs, so inf or NaN in the result means that it overflowed
    the float range: a ``ValueError`` naming the inputs, not a ``RuntimeWarning`` and inf.
    Exact (object) arrays cannot overflow.
    """
    with np.errstate(over="ignore", invalid="ignore"):
        result = compute()
    for part in result if isinstance(result, (tuple, list)) else (result,):
        arr = np.asarray(part)
        if arr.dtype != object and not np.all(np.isfinite(arr)):
            raise ValueError(f"{names}: the result overflows the float range (values beyond about 1.8e308)")
    return result


def power_of_two_scale(arr: np.ndarray) -> float:
    """A power of two s with max|arr / s| in [1, 2) (1.0 for an all-zero or exact array).

    Scale-invariant questions (is a polygon convex? where are the inflections?) are asked
    of ``arr / s``: dividing by a power of two is exact, and keeps products and squares of
    coordinates near 1e+-200 from overflowing or underflowing.
    """
    if arr.dtype == object or arr.size == 0:
        return 1.0
    biggest = float(np.max(np.abs(arr)))
    if biggest == 0.0 or not math.isfinite(biggest):
        return 1.0
    return math.ldexp(1.0, math.frexp(biggest)[1] - 1)  # 2^(e-1) <= biggest: never overflows


# ---------------------------------------------------------------------------------------------
# Triangles, area coordinates and B-nets (cagd.barycentric, cagd.triangular)
# ---------------------------------------------------------------------------------------------


def _is_exact(a: np.ndarray) -> bool:
    return a.dtype == object


def _cross(a, b):
    """The z-component of the cross product of plane vectors (..., 2): twice a signed area."""
    return a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0]


def triangle(value, name: str = "triangle") -> np.ndarray:
    """Three vertices in the plane, shape (3, 2), not degenerate; Fractions are kept exact."""
    tri = finite_array(value, name, allow_object=True)
    if tri.shape != (3, 2):
        raise ValueError(
            f"{name} must be the three vertices T1, T2, T3 of a triangle in the plane, shape (3, 2); "
            f"got an array of shape {tri.shape}"
        )
    _check_not_degenerate(tri, name)
    return tri


def _check_not_degenerate(tri: np.ndarray, name: str) -> None:
    """Refuse a (3, 2) triangle of zero area, or of area tiny for the length of its edges."""
    if _is_exact(tri):
        if _cross(tri[1] - tri[0], tri[2] - tri[0]) == 0:
            raise ValueError(
                f"{name} is degenerate: its vertices are collinear (zero area), so area "
                f"coordinates are undefined; got {[[str(x) for x in row] for row in tri]}"
            )
        return
    s = power_of_two_scale(tri)
    t = tri / s  # exact; products neither overflow nor underflow
    edges = t[[1, 2, 0]] - t
    longest2 = float(np.max(np.sum(edges * edges, axis=1)))
    area2 = abs(float(_cross(t[1] - t[0], t[2] - t[0])))
    if not area2 > TRIANGLE_DEGENERACY * 2 * longest2:  # also catches longest2 = 0 (one point)
        ratio = area2 / 2 / longest2 if longest2 > 0 else 0.0
        raise ValueError(
            f"{name} is degenerate: its area is {ratio:.3g} times the square of its longest edge "
            f"(at most {TRIANGLE_DEGENERACY:g} counts as collinear vertices), so area coordinates are "
            f"undefined or meaningless; got {tri.tolist()}"
        )


def rows(value, name: str, width: int, what: str) -> np.ndarray:
    """Finite rows of ``width`` numbers in the last axis, shape (..., width); Fractions are kept."""
    arr = finite_array(value, name, allow_object=True)
    if arr.ndim == 0 or arr.shape[-1] != width:
        raise ValueError(
            f"{name} must be {what}, shape ({width},) for one point or (m, {width}) for m points "
            f"(any (..., {width})); got an array of shape {arr.shape}"
        )
    return arr


def plane_points(value, name: str = "points") -> np.ndarray:
    """Points of the plane, shape (..., 2); Fractions are kept."""
    return rows(value, name, 2, "points of the plane")


def area_coordinates(value, name: str = "u") -> np.ndarray:
    """Area coordinates, shape (..., 3), each row summing to 1; Fractions are kept exact."""
    u = rows(value, name, 3, "area coordinates (u1, u2, u3)")
    c0, c1, c2 = u[..., 0], u[..., 1], u[..., 2]
    total = np.asarray(c0 + c1 + c2)
    if _is_exact(u):
        bad = np.flatnonzero(np.array([s != 1 for s in np.ravel(total)], dtype=bool))
    else:
        size = np.maximum(np.maximum(np.abs(c0), np.abs(c1)), np.maximum(np.abs(c2), 1.0))
        bad = np.flatnonzero(np.ravel(~(np.abs(total - 1.0) <= AREA_SUM_TOLERANCE * size)))
    if bad.size:
        first = np.unravel_index(bad[0], total.shape) if total.ndim else ()
        row = u[first] if first else u
        where = f" (point {tuple(int(i) for i in first)})" if first else ""
        raise ValueError(
            f"{name} must be area coordinates with u1 + u2 + u3 = 1; got "
            f"{[str(x) if _is_exact(u) else float(x) for x in row]}{where}, which sums to "
            f"{total[first] if first else total}"
        )
    return u


def bnet_degree(length: int):
    """The degree n of a B-net of ``length = (n+1)(n+2)/2`` coefficients, or None if none fits."""
    n = (math.isqrt(8 * length + 1) - 3) // 2
    return n if n >= 0 and (n + 1) * (n + 2) // 2 == length else None


def bnet(value, name: str = "net") -> np.ndarray:
    """A B-net: shape (N,) or (N, d), N = (n+1)(n+2)/2 for some n >= 0; Fractions kept."""
    arr = finite_array(value, name, allow_object=True)
    if arr.ndim not in (1, 2):
        raise ValueError(
            f"{name} must be a B-net of shape (N,) (a scalar patch) or (N, d) (a patch in R^d), "
            f"N = (n+1)(n+2)/2, in the storage order of cagd.triangular; got an array of shape "
            f"{arr.shape}"
        )
    length = arr.shape[0]
    if length == 0:
        raise ValueError(f"{name} must hold at least one coefficient (degree n >= 0); got none")
    if arr.ndim == 2 and arr.shape[1] == 0:
        raise ValueError(f"{name} must have at least one coordinate; got shape {arr.shape}")
    n = bnet_degree(length)
    if n is None:
        below = (math.isqrt(8 * length + 1) - 3) // 2
        size = lambda m: (m + 1) * (m + 2) // 2  # noqa: E731
        raise ValueError(
            f"{name} must hold (n+1)(n+2)/2 coefficients for some degree n (1, 3, 6, 10, 15, 21, "
            f"...); got {length}, which fits no degree (n = {below} needs {size(below)}, "
            f"n = {below + 1} needs {size(below + 1)})"
        )
    return arr


def area_direction(value, name: str = "xi") -> np.ndarray:
    """A direction in area coordinates, ``(xi1, xi2, xi3)`` with ``xi1 + xi2 + xi3 = 0``, not all 0.

    The difference of the area coordinates of two points (Chang C8.1 (4), (6)); shape (3,).
    Fractions are kept exact (their sum must be exactly 0); float components must sum to 0
    within ``AREA_SUM_TOLERANCE`` times ``max |xi_i|``.
    """
    xi = finite_array(value, name, allow_object=True)
    if xi.shape != (3,):
        raise ValueError(
            f"{name} must be a direction in area coordinates (xi1, xi2, xi3), shape (3,), with "
            f"xi1 + xi2 + xi3 = 0; got an array of shape {xi.shape}"
        )
    shown = [str(x) if _is_exact(xi) else float(x) for x in xi]
    if _is_exact(xi):
        zero, total = all(x == 0 for x in xi), xi[0] + xi[1] + xi[2]
        bad = total != 0
    else:
        size = float(np.max(np.abs(xi)))
        zero, total = size == 0.0, float(xi[0] + xi[1] + xi[2])
        bad = not abs(total) <= AREA_SUM_TOLERANCE * size
    if zero:
        raise ValueError(f"{name} must be a direction, not the zero vector; got {shown}")
    if bad:
        raise ValueError(
            f"{name} must be a direction in area coordinates, xi1 + xi2 + xi3 = 0 (a difference of two "
            f"points); got {shown}, which sums to {total}"
        )
    return xi


# ---------------------------------------------------------------------------------------------
# Matrices (cagd.copositive)
# ---------------------------------------------------------------------------------------------


def symmetric_matrix(value, name: str = "K", *, size: int | None = None) -> np.ndarray:
    """A real symmetric matrix, shape (n, n) with n >= 1 (or exactly ``size``), all finite.

    Integers and Fractions are kept exact (an object array of Python ints / Fractions); floats
    give a float array. Symmetry is exact, ``K[i, j] == K[j, i]``: a float matrix made
    symmetric as ``(M + M.T) / 2`` passes, one that is symmetric only up to rounding does not
    (the message names the first pair that differs).
    """
    if not _has_bool(value):
        try:
            probe = np.asarray(value)
        except Exception:  # noqa: BLE001 - ragged input: finite_array gives the message
            probe = None
        if probe is not None and probe.dtype.kind in "iu":
            value = probe.astype(object)  # numpy ints -> Python ints: exact, never overflow
            value.flat[:] = [int(v) for v in probe.flat]
    arr = finite_array(value, name, allow_object=True)
    if arr.ndim != 2 or arr.shape[0] != arr.shape[1]:
        raise ValueError(f"{name} must be a square matrix, shape (n, n); got an array of shape {arr.shape}")
    n = arr.shape[0]
    if n == 0:
        raise ValueError(f"{name} must be at least 1 x 1; got an empty matrix")
    if size is not None and n != size:
        raise ValueError(f"{name} must be a {size} x {size} matrix; got shape {arr.shape}")
    for i in range(n):
        for j in range(i + 1, n):
            if arr[i, j] != arr[j, i]:
                raise ValueError(
                    f"{name} must be symmetric ({name}[i, j] == {name}[j, i]); got {name}[{i}, {j}] = "
                    f"{arr[i, j]!s} but {name}[{j}, {i}] = {arr[j, i]!s}"
                )
    return arr
