"""Exact arithmetic shared by the decisions of Chapter 7 (cagd.copositive, cagd.patch_positivity).

Numbers are Fractions (a float is taken as the binary rational it is); signs of sums of square
roots are decided without rounding; a value is turned into a float only to be reported.
"""

from __future__ import annotations

import itertools
import math
import numbers
from fractions import Fraction

import numpy as np


def fraction(v) -> Fraction:
    """An exact number as a Fraction; a float converts exactly (its binary value)."""
    if isinstance(v, Fraction):
        return v
    if isinstance(v, numbers.Integral):
        return Fraction(int(v))
    if isinstance(v, numbers.Rational):
        return Fraction(v.numerator, v.denominator)
    return Fraction(float(v))


def exact_integers(value):
    """An integer array as an object array of Python ints (kept exact); anything else unchanged."""
    try:
        arr = np.asarray(value)
    except Exception:  # noqa: BLE001 - ragged input: the checker gives the message
        return value
    if arr.dtype.kind not in "iu":
        return value
    out = np.empty(arr.shape, dtype=object)
    out.flat[:] = [int(v) for v in arr.flat]
    return out


def to_float(x: Fraction) -> float:
    """The float nearest to an exact number, or +-inf beyond the float range (a reported value only)."""
    try:
        return float(x)
    except OverflowError:
        return math.inf if x > 0 else -math.inf


def sqrt_float(v: Fraction) -> float:
    return math.sqrt(to_float(v)) if v > 0 else 0.0


def plus_sqrt_sign(a: Fraction, p: Fraction) -> int:
    """The sign of ``a + sqrt(p)`` for p >= 0, exactly."""
    if a >= 0:
        return 0 if a == 0 and p == 0 else 1
    square = a * a
    return (square < p) - (square > p)


def sign_of_radicals(terms) -> int:
    """The exact sign of ``sum r sqrt(s)`` over pairs (r, s) of Fractions, s >= 0 (at most 4 terms).

    Split the sum in two halves L + R; if their signs differ, the sign is that of L times the
    sign of ``L^2 - R^2``, a sum of fewer independent square roots: the recursion ends in
    rational numbers.
    """
    merged: dict[Fraction, Fraction] = {}
    for r, s in terms:
        if r != 0 and s != 0:
            merged[s] = merged.get(s, Fraction(0)) + r
    items = [(r, s) for s, r in merged.items() if r != 0]
    if not items:
        return 0
    if len(items) == 1:
        return 1 if items[0][0] > 0 else -1
    half = len(items) // 2
    left, right = items[:half], items[half:]
    sl, sr = sign_of_radicals(left), sign_of_radicals(right)
    if sl == 0 or sr == 0 or sl == sr:
        return sl or sr

    def square(part):
        out = [(r * r * s, Fraction(1)) for r, s in part]
        out += [(2 * r1 * r2, s1 * s2) for (r1, s1), (r2, s2) in itertools.combinations(part, 2)]
        return out

    difference = square(left) + [(-r, s) for r, s in square(right)]
    return sl * sign_of_radicals(difference)


def det3_symmetric(F) -> Fraction:
    """The determinant of a symmetric 3 x 3 matrix [[A, c, b], [c, B, a], [b, a, C]] (rows F)."""
    (A, c, b), (_, B, a), (_, _, C) = F
    return A * B * C + 2 * a * b * c - A * a * a - B * b * b - C * c * c
