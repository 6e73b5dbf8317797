"""Exact references for the triangle tests, written from Chang's definitions (they never call cagd).

A net is a dict ``{(i, j, k): b_ijk}`` here; :func:`flat` lays it out in cagd's documented
storage order (Chang's order: i descending, then j descending) and :func:`unflat` reads it back.
"""

from __future__ import annotations

import math
from fractions import Fraction

import numpy as np


def fractions(values) -> np.ndarray:
    """An object array of Fractions of the same shape (ints, Fractions and floats convert exactly)."""
    arr = np.asarray(values, dtype=object)
    out = np.empty(arr.shape, dtype=object)
    for index in np.ndindex(arr.shape):
        out[index] = Fraction(arr[index])
    return out


def triples(n: int) -> list[tuple[int, int, int]]:
    """(i, j, k), i + j + k = n, in the order Chang lists b_300, b_210, b_201, b_120, ..."""
    return [(i, j, n - i - j) for i in range(n, -1, -1) for j in range(n - i, -1, -1)]


def flat(net: dict, n: int) -> np.ndarray:
    """The dict net as an array in storage order (an object array keeps Fractions exact)."""
    values = [net[t] for t in triples(n)]
    out = np.empty((len(values),) + np.shape(values[0]), dtype=object)
    for a, v in enumerate(values):
        out[a] = v
    return out


def unflat(values, n: int) -> dict:
    return {t: values[a] for a, t in enumerate(triples(n))}


def trinomial(n: int, i: int, j: int, k: int) -> int:
    return math.factorial(n) // (math.factorial(i) * math.factorial(j) * math.factorial(k))


def basis(n: int, i: int, j: int, k: int, u) -> Fraction:
    """B_ijk^n(u) = n!/(i! j! k!) u1^i u2^j u3^k, exactly."""
    u1, u2, u3 = (Fraction(x) for x in u)
    return trinomial(n, i, j, k) * u1**i * u2**j * u3**k


def patch(net: dict, u):
    """sum b_ijk B_ijk^n(u) in Fractions; coefficients may be numbers or coordinate tuples."""
    n = sum(next(iter(net)))
    first = next(iter(net.values()))
    if np.ndim(first) == 0:
        return sum((Fraction(b) * basis(n, *t, u) for t, b in net.items()), Fraction(0))
    d = len(first)
    return [sum((Fraction(b[c]) * basis(n, *t, u) for t, b in net.items()), Fraction(0)) for c in range(d)]


def random_net(n: int, rng, *, d: int | None = None, denominator: int = 7) -> dict:
    """A net of small Fractions m / denominator, m in [-20, 20]; coordinate tuples if d is given."""
    def number():
        return Fraction(int(rng.integers(-20, 21)), denominator)

    return {t: (number() if d is None else tuple(number() for _ in range(d))) for t in triples(n)}


def random_point(rng, *, inside: bool = True, denominator: int = 16) -> tuple[Fraction, Fraction, Fraction]:
    """Exact area coordinates summing to 1 (strictly inside the triangle if ``inside``)."""
    if inside:
        a, b = sorted(int(x) for x in rng.choice(np.arange(1, denominator), size=2, replace=False))
        return Fraction(a, denominator), Fraction(b - a, denominator), Fraction(denominator - b, denominator)
    u1, u2 = (Fraction(int(x), denominator) for x in rng.integers(-2 * denominator, 2 * denominator + 1, size=2))
    return u1, u2, 1 - u1 - u2


def directional_derivative(net: dict, u, a: int, b: int) -> Fraction:
    """d/ds p(u + s (e_a - e_b)) at s = 0 for a scalar net, by differentiating each monomial exactly."""
    n = sum(next(iter(net)))
    u = [Fraction(x) for x in u]
    total = Fraction(0)
    for t, coefficient in net.items():
        for axis, sign in ((a, 1), (b, -1)):
            e = t[axis]
            if e == 0:
                continue
            term = Fraction(coefficient) * trinomial(n, *t) * e
            for c in range(3):
                term *= u[c] ** (t[c] - (1 if c == axis else 0))
            total += sign * term
    return total
