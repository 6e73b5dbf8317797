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
    "power_of_two_scale",
]


def finite_array(value, name: str, *, allow_object: bool = False) -> np.ndarray:
    """``value`` as a float array (or an object array of exact numbers), all finite."""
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
    return arr.astype(float) if arr.dtype == object else arr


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
    w = finite_array(value, name, allow_object=True)
    if w.dtype == object:
        w = w.astype(float)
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


def power_of_two_scale(arr: np.ndarray) -> float:
    """A power of two s with max|arr / s| in [0.5, 1) (1.0 for an all-zero or exact array).

    Scale-invariant questions (is a polygon convex? where are the inflections?) are asked
    of ``arr / s``: dividing by a power of two is exact, and keeps products and squares of
    coordinates near 1e+-200 from overflowing or underflowing.
    """
    if arr.dtype == object or arr.size == 0:
        return 1.0
    biggest = float(np.max(np.abs(arr)))
    if biggest == 0.0 or not math.isfinite(biggest):
        return 1.0
    return math.ldexp(1.0, math.frexp(biggest)[1])
