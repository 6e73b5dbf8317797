"""Bézier triangular patches and Bernstein polynomials on a triangle (Chang, Chapters 5 and 6).

A patch of degree n is ``B^n(u) = sum_(i+j+k=n) b_ijk B_ijk^n(u)`` (Chang (11)) with the
trinomial basis ``B_ijk^n(u) = n!/(i! j! k!) u1^i u2^j u3^k`` of the area coordinates
``u = (u1, u2, u3)`` of a point w.r.t. the coordinate (domain) triangle T1 T2 T3 (see
:mod:`cagd.barycentric`). Every function here takes points as area coordinates, an array of
shape ``(3,)`` or ``(..., 3)`` whose rows sum to 1; ``barycentric.coordinates(T, xy)`` turns
Cartesian points into them.

Storage order of a B-net
------------------------
The ``count(n) = (n+1)(n+2)/2`` coefficients ``b_ijk`` are stored in a flat array in
**Chang's order**, the order in which he lists them (C5.T5.1): ``i`` descending, then ``j``
descending::

    b_n00,  b_(n-1)10, b_(n-1)01,  b_(n-2)20, b_(n-2)11, b_(n-2)02,  ...,  b_0n0, ..., b_00n

i.e. row ``r = n - i`` (r = 0..n) of Chang's triangular picture (T1 at the top, rows parallel
to the edge T2T3), left to right. The flat index is ``index(i, j, k, n) = r (r + 1)/2 + k``
with ``r = j + k``; :func:`indices` lists the triples. A **scalar** net (a patch
``z = p(u)`` over a domain triangle; a Bernstein polynomial) has shape ``(N,)``, a
**parametric** net (a patch in R^d, e.g. d = 3) has shape ``(N, d)``. The ``bezier``
package stores the same nodes in another order (k, then j, ascending): see
:func:`to_bezier_order`.

Coefficients given as ``Fraction`` objects (an object array) together with Fraction area
coordinates stay exact in :func:`evaluate`, :func:`de_casteljau`, :func:`subdivide`,
:func:`restrict`, :func:`elevate`, :func:`elevate_closed_form`, :func:`basis`,
:func:`basis_matrix`, :func:`gradient` and the operator functions with ``exact=True``. No
result shares memory with an input.

>>> import numpy as np
>>> from fractions import Fraction as F
>>> from cagd import triangular
>>> net = [1, 0, 0, -1, 2, 3, 1, 4, 3, 0]                 # Chang's example, n = 3
>>> exact = np.array([F(b) for b in net], dtype=object)
>>> triangular.evaluate(exact, [F(1, 4), F(1, 4), F(1, 2)])
Fraction(119, 64)
>>> triangular.indices(2).tolist()
[[2, 0, 0], [1, 1, 0], [1, 0, 1], [0, 2, 0], [0, 1, 1], [0, 0, 2]]
"""

from __future__ import annotations

import functools
import math
from fractions import Fraction

import numpy as np

from . import _validate, bernstein
from .barycentric import _vertex_coordinates
from .barycentric import coordinates as _cartesian_to_barycentric
from .barycentric import to_cartesian as _to_cartesian

__all__ = [
    # storage
    "count",
    "degree",
    "index",
    "indices",
    "to_bezier_order",
    "from_bezier_order",
    # domain
    "nodes",
    "control_points",
    "upward_triangles",
    "downward_triangles",
    "downward_count",
    "subtriangles",
    # basis and evaluation
    "basis",
    "basis_matrix",
    "evaluate",
    "de_casteljau",
    "quadratic_form",
    # geometry
    "corners",
    "boundary_curves",
    "tangent_points",
    "gradient",
    "tangent_plane",
    # subdivision and elevation
    "subdivide",
    "restrict",
    "elevate",
    "elevate_closed_form",
    "common_degree",
    "net_deviation",
    # the Bernstein operator (Chapter 6)
    "bernstein_net",
    "bernstein_polynomial",
    "operator_matrix",
    "apply_operator",
    "iterate",
    "corner_plane",
    "limit_plane",
]

#: Above this degree the trinomials n!/(i! j! k!) (up to 3^n) come close to the float range:
#: :func:`evaluate` and :func:`basis_matrix` then form the basis from logarithms.
_FLOAT_TRINOMIAL_MAX_DEGREE = 300

#: Points per block in :func:`evaluate` (the temporaries of a block stay in cache).
_EVALUATE_BLOCK = 4096


# ---------------------------------------------------------------------------------------------
# Checkers that _validate does not have
# ---------------------------------------------------------------------------------------------


def _is_exact(a: np.ndarray) -> bool:
    return a.dtype == object


def count(n: int) -> int:
    """The number ``(n+1)(n+2)/2`` of coefficients b_ijk, i + j + k = n (Chang, after (10)).

    >>> [count(n) for n in range(5)]
    [1, 3, 6, 10, 15]
    """
    n = _validate.nonnegative_int(n, "n")
    return (n + 1) * (n + 2) // 2


def _degree_of_length(length: int):
    """n with count(n) = length, or None."""
    return _validate.bnet_degree(length)


def degree(net) -> int:
    """The degree n of a B-net of ``(n+1)(n+2)/2`` coefficients.

    >>> degree(np.zeros((10, 3)))
    3
    """
    return _degree_of_length(_validate.bnet(net).shape[0])


def _degree_at_least(net: np.ndarray, minimum: int, name: str, purpose: str) -> int:
    n = _degree_of_length(net.shape[0])
    if n < minimum:
        raise ValueError(f"{name} must have degree n >= {minimum} {purpose}; got degree {n}")
    return n


def _positive_degree(n, purpose: str, name: str = "n") -> int:
    n = _validate.nonnegative_int(n, name)
    if n == 0:
        raise ValueError(f"{name} must be at least 1 {purpose}; got 0")
    return n


# ---------------------------------------------------------------------------------------------
# Storage order
# ---------------------------------------------------------------------------------------------


@functools.lru_cache(maxsize=64)
def _indices(n: int) -> np.ndarray:
    rows = [(n - r, r - k, k) for r in range(n + 1) for k in range(r + 1)]
    out = np.array(rows, dtype=np.int64).reshape(-1, 3)
    out.flags.writeable = False
    return out


def _check_size(n: int, name: str = "n") -> None:
    _validate.result_size(3 * count(n), name, what="indices i, j, k")


def indices(n: int) -> np.ndarray:
    """The triples (i, j, k), i + j + k = n, in the storage order: an int array of shape (N, 3).

    >>> indices(1).tolist()
    [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
    """
    n = _validate.nonnegative_int(n, "n")
    _check_size(n)
    return _indices(n).copy()


def index(i: int, j: int, k: int, n: int) -> int:
    """The position of b_ijk in a net of degree n: ``r (r + 1)/2 + k`` with r = j + k = n - i.

    >>> index(1, 1, 1, 3), index(0, 0, 3, 3)
    (4, 9)
    """
    n = _validate.nonnegative_int(n, "n")
    i, j, k = (_validate.nonnegative_int(v, name) for v, name in ((i, "i"), (j, "j"), (k, "k")))
    if i + j + k != n:
        raise ValueError(f"i + j + k must equal the degree n = {n}; got i + j + k = {i + j + k} ({i}, {j}, {k})")
    return _flat(i, j, k)


def _flat(i, j, k):
    """The storage index r (r + 1)/2 + k, r = j + k, of b_ijk (ints or int arrays; any degree)."""
    return (j + k) * (j + k + 1) // 2 + k


def _bezier_permutation(n: int) -> np.ndarray:
    """perm with ``ours = bezier_nodes.T[perm]``: bezier's linear index of each of our (i, j, k)."""
    ijk = _indices(n)
    i, j, k = ijk[:, 0], ijk[:, 1], ijk[:, 2]
    return j + k * (2 * (i + j) + k + 3) // 2


def to_bezier_order(net) -> np.ndarray:
    """The net in the order of the ``bezier`` package: ``bezier.Triangle(to_bezier_order(net).T, n)``.

    bezier lists ``v_ijk`` (the same ``lambda1^i lambda2^j lambda3^k`` convention) row by row
    from the edge k = 0 up, j ascending in a row: index ``j + k (2 (i + j) + k + 3)/2``.

    >>> to_bezier_order([200, 110, 101, 20, 11, 2]).tolist()
    [200.0, 110.0, 20.0, 101.0, 11.0, 2.0]
    """
    b = _validate.bnet(net)
    out = np.empty_like(b)
    out[_bezier_permutation(_degree_of_length(b.shape[0]))] = b
    return out if _is_exact(b) else out.astype(float)


def from_bezier_order(nodes) -> np.ndarray:
    """A net in the storage order of cagd from one in bezier's order (``Triangle.nodes.T``)."""
    b = _validate.bnet(nodes, "nodes")
    out = b[_bezier_permutation(_degree_of_length(b.shape[0]))]
    return out if _is_exact(b) else out.astype(float)


# ---------------------------------------------------------------------------------------------
# The domain: nodes P_ijk, the subdivision S_n(T) (C5.2, C6.3)
# ---------------------------------------------------------------------------------------------


def nodes(n: int, triangle=None, *, exact: bool = False) -> np.ndarray:
    """The nodes ``P_ijk = (i/n, j/n, k/n)`` of S_n(T) in storage order (Chang C5.2).

    Area coordinates, shape (N, 3) (``i/n`` correctly rounded, or Fractions with
    ``exact=True``); with ``triangle`` (shape (3, 2)) their Cartesian positions, shape (N, 2)
    (exact for Fraction vertices with ``exact=True``). Needs n >= 1.

    >>> nodes(2).tolist()
    [[1.0, 0.0, 0.0], [0.5, 0.5, 0.0], [0.5, 0.0, 0.5], [0.0, 1.0, 0.0], [0.0, 0.5, 0.5], [0.0, 0.0, 1.0]]
    >>> nodes(1, [[0, 0], [2, 0], [0, 2]]).tolist()
    [[0.0, 0.0], [2.0, 0.0], [0.0, 2.0]]
    """
    n = _positive_degree(n, "for the nodes P_ijk = (i/n, j/n, k/n)")
    _check_size(n)
    ijk = _indices(n)
    if exact:
        u = np.array([Fraction(int(x), n) for x in ijk.flat], dtype=object).reshape(ijk.shape)
    else:
        u = ijk / n
    if triangle is None:
        return u
    tri = _validate.triangle(triangle)
    if not exact:
        tri = tri.astype(float)
    return _to_cartesian(tri, u)


def control_points(net, triangle) -> np.ndarray:
    """The control points ``(P_ijk; b_ijk)`` in R^3 of a scalar patch over ``triangle`` (C5.2).

    Shape (N, 3): the Cartesian node and the coefficient; exact for Fractions. Joined along
    :func:`subtriangles` they are the B-net, a piecewise linear surface.

    >>> control_points([1, 2, 3], [[0, 0], [1, 0], [0, 1]]).tolist()
    [[0.0, 0.0, 1.0], [1.0, 0.0, 2.0], [0.0, 1.0, 3.0]]
    """
    b = _validate.bnet(net)
    if b.ndim != 1:
        raise ValueError(
            f"net must be a scalar net, shape (N,), for control points (P_ijk; b_ijk); got shape "
            f"{b.shape} (a parametric net is its own control points)"
        )
    n = _degree_of_length(b.shape[0])
    tri = _validate.triangle(triangle)
    exact = _is_exact(b) and _is_exact(tri)
    if n == 0:
        xy = tri.sum(axis=0).reshape(1, 2) / 3  # the one node: say the centroid
    else:
        xy = nodes(n, tri, exact=exact)
    if not exact:
        xy, b = xy.astype(float), b.astype(float)
    return np.column_stack([xy, b])


def upward_triangles(n: int) -> np.ndarray:
    """The n(n+1)/2 sub-triangles of S_n(T) that point like T, as triples of flat net indices.

    Row ``(index(i+1,j,k), index(i,j+1,k), index(i,j,k+1))`` for i + j + k = n - 1, in storage
    order of (i, j, k); the vertices turn the way T1, T2, T3 do. Shape (n(n+1)/2, 3).

    >>> upward_triangles(2).tolist()
    [[0, 1, 2], [1, 3, 4], [2, 4, 5]]
    """
    n = _positive_degree(n, "for the sub-triangles of S_n(T)")
    _check_size(n)
    ijk = _indices(n - 1)
    s = ijk[:, 1] + ijk[:, 2]
    first = s * (s + 1) // 2 + ijk[:, 2]
    second = (s + 1) * (s + 2) // 2 + ijk[:, 2]
    return np.column_stack([first, second, second + 1])


def downward_triangles(n: int) -> np.ndarray:
    """The downward sub-triangles of S_n(T) (Chang C6.3, fig. 6.2), as triples of flat net indices.

    Vertices ``((i-1)/n, j/n, k/n), (i/n, (j-1)/n, k/n), (i/n, j/n, (k-1)/n)`` for positive
    integers i + j + k = n + 1 (storage order of (i, j, k) of degree n + 1); they point
    against T (a half turn of an upward one, so the same orientation). There are
    ``(n - 1) n / 2`` of them (:func:`downward_count`). Shape ((n-1)n/2, 3).

    >>> downward_triangles(2).tolist()             # (0,1,1), (1,0,1), (1,1,0)
    [[4, 2, 1]]
    """
    n = _positive_degree(n, "for the sub-triangles of S_n(T)")
    _check_size(n)
    ijk = _indices(n + 1)
    ijk = ijk[np.all(ijk > 0, axis=1)]
    i, j, k = ijk[:, 0], ijk[:, 1], ijk[:, 2]
    return np.column_stack([_flat(i - 1, j, k), _flat(i, j - 1, k), _flat(i, j, k - 1)]).reshape(-1, 3)


def downward_count(n: int) -> int:
    """``(n - 1) n / 2``, the number of downward sub-triangles of S_n(T) (Chang C6.3).

    >>> [downward_count(n) for n in range(1, 6)]
    [0, 1, 3, 6, 10]
    """
    n = _positive_degree(n, "for the sub-triangles of S_n(T)")
    return (n - 1) * n // 2


def subtriangles(n: int) -> np.ndarray:
    """All n^2 sub-triangles of S_n(T) (Chang C5.2, fig. 5.4): upward ones, then downward ones.

    Triples of flat net indices, shape (n^2, 3): what a figure needs to draw the B-net.

    >>> subtriangles(2).shape
    (4, 3)
    """
    return np.concatenate([upward_triangles(n), downward_triangles(n)])


# ---------------------------------------------------------------------------------------------
# The basis (C5.2)
# ---------------------------------------------------------------------------------------------


@functools.lru_cache(maxsize=64)
def _trinomials(n: int) -> tuple[int, ...]:
    """n!/(i! j! k!) = C(n, i) C(n - i, j) in storage order, exact integers."""
    return tuple(math.comb(n, int(i)) * math.comb(n - int(i), int(j)) for i, j, _ in _indices(n))


def _float_trinomials(n: int) -> np.ndarray:
    return np.array([float(c) for c in _trinomials(n)])


def basis(n: int, i: int, j: int, k: int, u) -> np.ndarray:
    """Values of ``B_ijk^n(u) = n!/(i! j! k!) u1^i u2^j u3^k`` (Chang C5.2), shape ``u.shape[:-1]``.

    Exact for Fraction coordinates. (Chang prints the denominator as ``i! i! k!``; it is
    ``i! j! k!``, the trinomial coefficient of (10).)

    >>> float(basis(2, 1, 1, 0, [0.5, 0.5, 0.0]))
    0.5
    """
    n = _validate.nonnegative_int(n, "n")
    index(i, j, k, n)  # checks i, j, k and i + j + k = n
    u = _validate.area_coordinates(u)
    _validate.result_size(u.size // 3, "u", what="basis values")
    if not _is_exact(u):
        u = u.astype(float)
        c = float(_trinomials(n)[index(i, j, k, n)]) if n <= _FLOAT_TRINOMIAL_MAX_DEGREE else None
        if c is not None:
            with np.errstate(over="ignore", invalid="ignore"):
                return c * u[..., 0] ** i * u[..., 1] ** j * u[..., 2] ** k
        return _log_basis(n, np.array([[i, j, k]]), u.reshape(-1, 3))[:, 0].reshape(u.shape[:-1])
    c = math.comb(n, i) * math.comb(n - i, j)
    return c * u[..., 0] ** i * u[..., 1] ** j * u[..., 2] ** k


def _powers(x: np.ndarray, n: int) -> np.ndarray:
    """x^0, ..., x^n in columns: shape (len(x), n + 1)."""
    out = np.empty((x.shape[0], n + 1), dtype=x.dtype)
    out[:, 0] = 1
    for e in range(1, n + 1):
        out[:, e] = out[:, e - 1] * x
    return out


def _log_basis(n: int, ijk: np.ndarray, u: np.ndarray) -> np.ndarray:
    """B_ijk^n(u) for float u (m, 3) from logarithms (no n!/(i!j!k!) as a float): (m, len(ijk))."""
    i, j, k = (ijk[:, c].astype(float) for c in range(3))
    log_factorial = np.vectorize(math.lgamma)
    log_c = math.lgamma(n + 1) - log_factorial(i + 1) - log_factorial(j + 1) - log_factorial(k + 1)
    with np.errstate(divide="ignore", invalid="ignore"):
        logs = np.log(np.abs(u))  # (m, 3)
        total = log_c[None, :]
        for col, e in ((0, i), (1, j), (2, k)):
            term = np.where(e[None, :] == 0, 0.0, e[None, :] * logs[:, col : col + 1])
            total = total + term
        negative = np.zeros(total.shape, dtype=bool)
        for col, e in ((0, ijk[:, 0]), (1, ijk[:, 1]), (2, ijk[:, 2])):
            negative ^= (u[:, col : col + 1] < 0) & (e[None, :] % 2 == 1)
        return np.where(negative, -1.0, 1.0) * np.exp(total)


def basis_matrix(n: int, u) -> np.ndarray:
    """The matrix ``M[..., a] = B_(ijk)_a^n(u)`` of every basis function at every point: ``(..., N)``.

    For m points ``u`` of shape (m, 3) it has shape (m, N) (samples x coefficients, storage
    order), and ``basis_matrix(n, u) @ net`` evaluates the patch: evaluation is linear in the
    net, which is what lets a static page redraw a patch while a height is dragged. Exact for
    Fraction coordinates. At most 5e7 entries.

    >>> basis_matrix(1, [[1, 0, 0], [0.25, 0.25, 0.5]]).tolist()
    [[1.0, 0.0, 0.0], [0.25, 0.25, 0.5]]
    """
    n = _validate.nonnegative_int(n, "n")
    u = _validate.area_coordinates(u)
    N = count(n)
    m = u.size // 3
    _validate.result_size(m * N, "basis_matrix(n, u)", what="matrix entries")
    ijk = _indices(n)
    flat = u.reshape(-1, 3)
    if _is_exact(u):
        _validate.work(m * N * 4, "basis_matrix(n, u)", "exact products", True)
        out = np.empty((m, N), dtype=object)
        c = np.array(_trinomials(n), dtype=object)
        for row, point in enumerate(flat):
            p = [_powers(np.array([x], dtype=object), n)[0] for x in point]
            out[row] = c * p[0][ijk[:, 0]] * p[1][ijk[:, 1]] * p[2][ijk[:, 2]]
        return out.reshape(u.shape[:-1] + (N,))
    flat = flat.astype(float)
    if n > _FLOAT_TRINOMIAL_MAX_DEGREE:
        return _log_basis(n, ijk, flat).reshape(u.shape[:-1] + (N,))
    with np.errstate(over="ignore", invalid="ignore"):
        p1, p2, p3 = (_powers(flat[:, c], n) for c in range(3))
        out = _float_trinomials(n) * p1[:, ijk[:, 0]] * p2[:, ijk[:, 1]] * p3[:, ijk[:, 2]]
    return out.reshape(u.shape[:-1] + (N,))


# ---------------------------------------------------------------------------------------------
# Evaluation and de Casteljau's algorithm (C5.3, C5.T5.1)
# ---------------------------------------------------------------------------------------------


def _step_maps(m: int) -> tuple[int, np.ndarray, np.ndarray]:
    """For one step from degree m to m - 1: (N', I2, I3) with b_(i+1)jk = b[:N'], b_i(j+1)k = b[I2], b_ij(k+1) = b[I3].

    In storage order ``index(i, j, k) = s (s + 1)/2 + k`` (s = j + k) does not depend on the
    degree, so ``(i+1, j, k)`` of degree m sits where ``(i, j, k)`` sits in degree m - 1.
    """
    ijk = _indices(m - 1)
    s, k = ijk[:, 1] + ijk[:, 2], ijk[:, 2]
    i2 = (s + 1) * (s + 2) // 2 + k
    return ijk.shape[0], i2, i2 + 1


def _levels(b: np.ndarray, u: np.ndarray, *, keep: bool = True) -> list[np.ndarray]:
    """De Casteljau's levels of a checked net b (N, ...) at checked coordinates u (..., 3).

    Level l has shape (count(n - l),) + u.shape[:-1] + b.shape[1:]; level 0 keeps length-1
    axes in place of those of u. Exact iff both are object arrays.
    """
    n = _degree_of_length(b.shape[0])
    batch = u.shape[:-1]
    coef = b.shape[1:]
    a = b.reshape((b.shape[0],) + (1,) * len(batch) + coef)
    w = [u[..., c].reshape(batch + (1,) * len(coef)) for c in range(3)]
    levels = [a]
    with np.errstate(over="ignore", invalid="ignore"):
        for m in range(n, 0, -1):
            size, i2, i3 = _step_maps(m)
            a = w[0] * a[:size] + w[1] * a[i2] + w[2] * a[i3]
            if keep:
                levels.append(a)
    if not keep:
        levels.append(a)
    if not _is_exact(a) and not all(np.all(np.isfinite(level)) for level in levels):
        raise ValueError(
            "u is too far outside the triangle for de Casteljau's algorithm on this net: its "
            "levels overflow the float range"
        )
    return levels


def _working(b: np.ndarray, u: np.ndarray) -> tuple[np.ndarray, np.ndarray, bool]:
    """Both exact if both are exact, else both floats."""
    exact = _is_exact(b) and _is_exact(u)
    if not exact:
        return b.astype(float), u.astype(float), False
    return b, u, True


def _net_at(net, u):
    """The checked net and points in one arithmetic: (b, u, exact, n, number of points, width)."""
    b, u, exact = _working(_validate.bnet(net), _validate.area_coordinates(u))
    return b, u, exact, _degree_of_length(b.shape[0]), u.size // 3, math.prod(b.shape[1:])


def de_casteljau(net, u) -> list[np.ndarray]:
    """Every level of de Casteljau's algorithm on the triangle at ``u`` (Chang (15), (16)).

    ``b_ijk^(0) = b_ijk`` and ``b_ijk^(l) = u1 b_(i+1)jk^(l-1) + u2 b_i(j+1)k^(l-1) +
    u3 b_ij(k+1)^(l-1)`` for i + j + k = n - l; each level is a net of degree n - l in storage
    order, and the last one, ``b_000^(n)``, is the value ``B^n(u)`` (C5.T5.1 1°). The three
    points of level n - 1 span the tangent plane (2°, :func:`tangent_points`). Level l >= 1
    has shape ``(count(n - l),) + u.shape[:-1] + net.shape[1:]``; level 0 (a copy of the net)
    has length-1 axes in place of those of u. Exact for a Fraction net at Fraction
    coordinates. Costs O(n^3) per point: use :func:`evaluate` for values only.

    >>> [level.tolist() for level in de_casteljau([1, 2, 3, 4, 5, 6], [0.5, 0.5, 0.0])]
    [[1.0, 2.0, 3.0, 4.0, 5.0, 6.0], [1.5, 3.0, 4.0], [2.25]]
    """
    b, u, exact, n, points, width = _net_at(net, u)
    _validate.result_size((n + 1) * (n + 2) * (n + 3) // 6 * points * width, "u", what="numbers in the levels")
    _validate.work((n + 1) * (n + 2) * (n + 3) // 2 * points * width, "u", "operations", exact)
    levels = _levels(b, u)
    if not exact:
        levels[0] = levels[0].astype(float)
    else:
        levels[0] = levels[0].copy()
    return levels


def evaluate(net, u) -> np.ndarray:
    """The patch ``B^n(u) = sum b_ijk B_ijk^n(u)`` at points ``u`` (Chang (11)): O(n^2) per point.

    Returns shape ``u.shape[:-1] + net.shape[1:]``. In floats: for each row r = j + k of the
    net, the products ``u2^j u3^k`` of a block of points times the row's coefficients (with
    the trinomials folded in) is one small matrix product, weighted by ``u1^(n-r)``; every
    coordinate of the net is scaled by a power of two first, so nothing overflows for points
    in the triangle. Above degree 300 the basis comes from logarithms. A Fraction net at
    Fraction coordinates gives the exact value (the same sum in integers over one common
    denominator, O(n^2) per point). Any point of the plane
    may be given (outside the triangle the polynomial is extrapolated).

    >>> evaluate([1, 0, 0, -1, 2, 3, 1, 4, 3, 0], [0.25, 0.25, 0.5]) * 64
    np.float64(119.0)
    >>> evaluate(np.eye(3), [[1, 0, 0], [0.2, 0.3, 0.5]]).tolist()      # n = 1: the plane
    [[1.0, 0.0, 0.0], [0.2, 0.3, 0.5]]
    """
    b, u, exact, n, points, width = _net_at(net, u)
    _validate.result_size(points * width, "u", what="values")
    if exact:
        _validate.work(count(n) * points * width, "u", "exact integer products", True)
        values = _exact_values(b, u)
        return values[()] if values.ndim == 0 else values  # one value: the Fraction itself
    _validate.work(count(n) * points * (width + 2), "u", "operations", False)
    rows = b.reshape(b.shape[0], -1)
    flat = u.reshape(-1, 3)
    if n > _FLOAT_TRINOMIAL_MAX_DEGREE:
        out = np.empty((points, rows.shape[1]))
        step = max(1, 2**22 // count(n))
        for start in range(0, points, step):
            out[start : start + step] = _log_basis(n, _indices(n), flat[start : start + step]) @ rows
    else:
        shift = np.frexp(np.max(np.abs(rows), axis=0))[1]  # max |scaled| in [0.5, 1)
        scaled = np.ascontiguousarray((np.ldexp(rows, -shift) * _float_trinomials(n)[:, None]).T)
        columns = np.ascontiguousarray(flat.T)  # (3, points): every array below is contiguous
        out = np.empty((rows.shape[1], points))
        with np.errstate(over="ignore", invalid="ignore", under="ignore"):
            for start in range(0, points, _EVALUATE_BLOCK):
                block = columns[:, start : start + _EVALUATE_BLOCK]
                out[:, start : start + _EVALUATE_BLOCK] = _evaluate_block(scaled, block, n)
            out = np.ldexp(out.T, shift)
    if not np.all(np.isfinite(out)):
        raise ValueError(
            f"u is too far outside the triangle for this patch of degree {n}: its values overflow "
            "the float range"
        )
    return out.reshape(u.shape[:-1] + b.shape[1:])


def _exact_values(b: np.ndarray, u: np.ndarray) -> np.ndarray:
    """The exact patch at exact points, in integers: with u = a / q and b = B / d,
    ``B^n(u) = sum C_ijk B_ijk a1^i a2^j a3^k / (d q^n)`` (one denominator for all terms)."""
    n = _degree_of_length(b.shape[0])
    numerators, d = bernstein._numerators(b.reshape(b.shape[0], -1))
    weighted = numerators * np.array(_trinomials(n), dtype=object)[:, None]  # C_ijk B_ijk
    ijk = _indices(n)
    flat = u.reshape(-1, 3)
    out = np.empty((flat.shape[0], weighted.shape[1]), dtype=object)
    for row, point in enumerate(flat):
        a, q = bernstein._numerators(point)
        powers = [[1] for _ in range(3)]
        for c in range(3):
            for _ in range(n):
                powers[c].append(powers[c][-1] * int(a[c]))
        monomials = np.array([powers[0][i] * powers[1][j] * powers[2][k] for i, j, k in ijk.tolist()], dtype=object)
        totals = monomials.dot(weighted)
        out[row] = [Fraction(int(t), d * q**n) for t in totals]
    return out.reshape(u.shape[:-1] + b.shape[1:])


def _evaluate_block(scaled: np.ndarray, u: np.ndarray, n: int) -> np.ndarray:
    """``sum_r u1^(n-r) scaled[:, row r] @ [u2^(r-k) u3^k]_k`` for a block of points u (3, m): (D, m).

    ``scaled`` is (D, N), the net (times the trinomials) transposed; row r of the net holds
    b_(n-r)(r-k)k, k = 0..r, at the flat indices r(r+1)/2 + k.
    """
    p1, p2, p3 = (_powers_rows(u[c], n) for c in range(3))
    out = np.zeros((scaled.shape[0], u.shape[1]))
    for r in range(n + 1):
        start = r * (r + 1) // 2
        products = p2[r::-1] * p3[: r + 1]  # u2^(r-k) u3^k, k = 0..r: (r + 1, m)
        row = scaled[:, start : start + r + 1] @ products
        if r < n:
            row *= p1[n - r]
        out += row
    return out


def _powers_rows(x: np.ndarray, n: int) -> np.ndarray:
    """x^0, ..., x^n in rows: shape (n + 1, len(x))."""
    out = np.empty((n + 1, x.shape[0]))
    out[0] = 1.0
    for e in range(1, n + 1):
        np.multiply(out[e - 1], x, out=out[e])
    return out


def quadratic_form(net) -> np.ndarray:
    """The symmetric matrix A of a quadratic patch, ``B^2(u) = u A u^T`` (Chang (14)).

    ``A = [[b200, b110, b101], [b110, b020, b011], [b101, b011, b002]]``; shape (3, 3) for a
    scalar net, (3, 3, d) for a net in R^d. Exact for Fractions.

    >>> quadratic_form([1, 0, 0.5, 1, 0.5, 0]).tolist()
    [[1.0, 0.0, 0.5], [0.0, 1.0, 0.5], [0.5, 0.5, 0.0]]
    """
    b = _validate.bnet(net)
    n = _degree_of_length(b.shape[0])
    if n != 2:
        raise ValueError(
            f"net must be quadratic, degree n = 2 (6 coefficients), for the matrix form (14); got degree {n}"
        )
    if not _is_exact(b):
        b = b.astype(float)
    at = [[0, 1, 2], [1, 3, 4], [2, 4, 5]]
    return b[np.array(at)]


# ---------------------------------------------------------------------------------------------
# Corners, boundary curves, tangent planes (C5.3, C5.T5.1 2°)
# ---------------------------------------------------------------------------------------------


def _as_output(b: np.ndarray) -> np.ndarray:
    return b.copy() if _is_exact(b) else b.astype(float)


def corners(net) -> np.ndarray:
    """The corner coefficients ``b_n00, b_0n0, b_00n``: the patch at T1, T2, T3 (Chang (13)).

    Shape ``(3,) + net.shape[1:]``.

    >>> corners([1, 0, 0, -1, 2, 3, 1, 4, 3, 0]).tolist()
    [1.0, 1.0, 0.0]
    """
    b = _validate.bnet(net)
    n = _degree_of_length(b.shape[0])
    return _as_output(b[[0, count(n) - n - 1, count(n) - 1]])


def boundary_curves(net) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The three boundary curves as Bézier curves: control points of the edges T1T2, T2T3, T3T1 (C5.3).

    Going round the triangle the way T1, T2, T3 go: the edge T1 -> T2 (u3 = 0) has control
    points ``b_(n-m)m0``, T2 -> T3 (u1 = 0) has ``b_0(n-m)m``, T3 -> T1 (u2 = 0) has
    ``b_m0(n-m)``, m = 0..n; the curve's parameter t is the point ``(1 - t) T_a + t T_b``.
    (Chang writes the edge u1 = 0 the other way, ``B^n(0, u2, 1 - u2) = sum b_0,i,n-i B_i^n(u2)``,
    from T3 to T2: the reverse of the second curve.) Each has shape ``(n + 1,) + net.shape[1:]``,
    usable with :mod:`cagd.bernstein` and :mod:`cagd.curves`.

    >>> [c.tolist() for c in boundary_curves([1, 2, 3, 4, 5, 6])]
    [[1.0, 2.0, 4.0], [4.0, 5.0, 6.0], [6.0, 3.0, 1.0]]
    """
    b = _validate.bnet(net)
    n = _degree_of_length(b.shape[0])
    m = np.arange(n + 1)
    edges = (_flat(n - m, m, 0 * m), _flat(0 * m, n - m, m), _flat(m, 0 * m, n - m))
    return tuple(_as_output(b[e]) for e in edges)


def tangent_points(net, u) -> np.ndarray:
    """The three points of de Casteljau's level n - 1 at ``u``; they span the tangent plane (C5.T5.1 2°).

    ``b_100^(n-1), b_010^(n-1), b_001^(n-1)``: shape ``(3,) + u.shape[:-1] + net.shape[1:]``.
    The directional derivative of the patch along ``T_a - T_b`` is ``n (q_a - q_b)``. At the
    corner T1 they are ``b_n00, b_(n-1)10, b_(n-1)01``, the corner triangle of the B-net
    (Chang fig. 5.6), and likewise at T2, T3. Needs n >= 1. Exact for Fractions.

    >>> tangent_points([0, 1, 2, 3, 4, 5], [1, 0, 0]).tolist()       # b_200, b_110, b_101
    [0.0, 1.0, 2.0]
    """
    _degree_at_least(_validate.bnet(net), 1, "net", "for a tangent plane (a constant patch has none)")
    b, u, exact, n, points, width = _net_at(net, u)
    _validate.result_size(3 * points * width, "u", what="numbers")
    _validate.work((n + 1) * (n + 2) * (n + 3) // 2 * points * width, "u", "operations", exact)
    return _levels_to(b, u, 1)


def _levels_to(b: np.ndarray, u: np.ndarray, degree_n: int) -> np.ndarray:
    """The de Casteljau level of degree ``degree_n`` (a net of count(degree_n) points)."""
    n = _degree_of_length(b.shape[0])
    batch, coef = u.shape[:-1], b.shape[1:]
    a = b.reshape((b.shape[0],) + (1,) * len(batch) + coef)
    w = [u[..., c].reshape(batch + (1,) * len(coef)) for c in range(3)]
    with np.errstate(over="ignore", invalid="ignore"):
        for m in range(n, degree_n, -1):
            size, i2, i3 = _step_maps(m)
            a = w[0] * a[:size] + w[1] * a[i2] + w[2] * a[i3]
    a = np.broadcast_to(a, (a.shape[0],) + batch + coef).copy()
    if not _is_exact(a) and not np.all(np.isfinite(a)):
        raise ValueError("u is too far outside the triangle: de Casteljau's levels overflow the float range")
    return a


def gradient(net, u, triangle) -> np.ndarray:
    """The gradient ``(dz/dx, dz/dy)`` of a scalar patch z = p over ``triangle`` at ``u``: shape ``(..., 2)``.

    From the tangent points q_a (:func:`tangent_points`): the tangent plane passes through
    ``(P + (T_a - P)/n, q_a)``, so ``g . (T_a - T3) = n (q_a - q3)`` for a = 1, 2, a 2 x 2
    system. Exact for a Fraction net, coordinates and triangle.

    >>> gradient([0, 1, 0], [1/3, 1/3, 1/3], [[0, 0], [1, 0], [0, 1]]).tolist()   # z = x
    [1.0, 0.0]
    """
    b = _validate.bnet(net)
    if b.ndim != 1:
        raise ValueError(
            f"net must be a scalar net, shape (N,), for the gradient of z = p(x, y); got shape {b.shape} "
            "(for a parametric patch use tangent_points or tangent_plane)"
        )
    n = _degree_at_least(b, 1, "net", "for a gradient (it is 0 for a constant patch)")
    tri = _validate.triangle(triangle)
    q = tangent_points(b, u)
    exact = _is_exact(q) and _is_exact(tri)
    if not exact:
        q, tri = q.astype(float), tri.astype(float)
    (a11, a12), (a21, a22) = tri[0] - tri[2], tri[1] - tri[2]
    r1, r2 = n * (q[0] - q[2]), n * (q[1] - q[2])
    det = a11 * a22 - a12 * a21
    return np.stack([(a22 * r1 - a12 * r2) / det, (a11 * r2 - a21 * r1) / det], axis=-1)


def tangent_plane(net, u, triangle=None) -> tuple[np.ndarray, np.ndarray]:
    """The point of the patch at ``u`` and the unit normal of its tangent plane, both ``(..., 3)``.

    For a patch in R^3 (net of shape (N, 3)) the normal is ``(q1 - q3) x (q2 - q3)`` of the
    tangent points (:func:`tangent_points`), normalized; for a scalar patch z = p over
    ``triangle`` (needed then) the point is ``(x, y, p)`` and the normal ``(-p_x, -p_y, 1)``,
    normalized (the same cross product, upward for a counter-clockwise triangle). Where the
    patch is singular (the tangent points are collinear) the normal is NaN. Floats.

    >>> point, normal = tangent_plane([0, 1, 0], [1/3, 1/3, 1/3], [[0, 0], [1, 0], [0, 1]])
    >>> (normal.round(6) + 0.0).tolist()           # z = x: normal (-1, 0, 1)/sqrt(2)
    [-0.707107, 0.0, 0.707107]
    """
    b = _validate.bnet(net)
    if b.ndim == 1:
        if triangle is None:
            raise ValueError(
                "triangle (the domain triangle, shape (3, 2)) is needed for the tangent plane of a "
                "scalar patch z = p(x, y); got None"
            )
        g = gradient(b, u, triangle).astype(float)
        uu = _validate.area_coordinates(u).astype(float)
        xy = _to_cartesian(_validate.triangle(triangle).astype(float), uu)
        point = np.concatenate([xy, evaluate(b.astype(float), uu)[..., None]], axis=-1)
        normal = np.concatenate([-g, np.ones(g.shape[:-1] + (1,))], axis=-1)
    else:
        if b.shape[1] != 3:
            raise ValueError(
                f"net must be a patch in R^3, shape (N, 3), for a tangent plane with a normal; got shape "
                f"{b.shape} (tangent_points works in any dimension)"
            )
        q = tangent_points(b, u).astype(float)
        point = evaluate(b.astype(float), _validate.area_coordinates(u).astype(float))
        normal = np.cross(q[0] - q[2], q[1] - q[2])
    length = np.sqrt(np.sum(normal * normal, axis=-1, keepdims=True))
    with np.errstate(divide="ignore", invalid="ignore"):
        unit = np.where(length > 0, normal / np.where(length > 0, length, 1.0), np.nan)
    return point, unit


# ---------------------------------------------------------------------------------------------
# Subdivision (C5.T5.2 and Chang & Davis 1984)
# ---------------------------------------------------------------------------------------------


def _single_point(u, name: str = "u") -> np.ndarray:
    u = _validate.area_coordinates(u, name)
    if u.shape != (3,):
        raise ValueError(f"{name} must be one point, area coordinates of shape (3,); got shape {u.shape}")
    return u


def subdivide(net, u) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The nets of the patch over P T2 T3, T1 P T3 and T1 T2 P, for the point P = ``u`` (Chang C5.T5.2).

    They are by-products of de Casteljau's algorithm at P (19): ``b_ijk = b_0jk^(i)``,
    ``b_i0k^(j)`` and ``b_ij0^(k)`` respectively, each a net of degree n in storage order
    w.r.t. its own coordinate triangle (vertices in the order named). P may be any point of
    the plane (for P outside T a piece has the opposite orientation; for P on an edge a piece
    is degenerate, its net still exact). Exact for a Fraction net and a Fraction point.

    >>> [piece.tolist() for piece in subdivide([1, 0, 0], [0.5, 0.25, 0.25])]  # the patch u1
    [[0.5, 0.0, 0.0], [1.0, 0.5, 0.0], [1.0, 0.0, 0.5]]
    """
    b = _validate.bnet(net)
    u = _single_point(u)
    b, u, exact = _working(b, u)
    n = _degree_of_length(b.shape[0])
    width = math.prod(b.shape[1:])
    _validate.work((n + 1) * (n + 2) * (n + 3) // 2 * width, "net", "operations", exact)
    levels = _levels(b, u)
    ijk = _indices(n)
    pieces = []
    for which in range(3):  # the piece opposite vertex T_(which+1)
        rows = []
        for triple in ijk:
            level = int(triple[which])
            at = list(int(x) for x in triple)
            at[which] = 0
            rows.append(levels[level][_flat(*at)])
        pieces.append(np.array(rows, dtype=object if exact else float).reshape(b.shape))
    return tuple(pieces)


def restrict(net, vertices, triangle=None) -> np.ndarray:
    """The net, over another triangle Q1 Q2 Q3, of the same polynomial (Chang & Davis 1984).

    ``vertices`` are the area coordinates of Q1, Q2, Q3 w.r.t. the domain triangle (shape
    (3, 3), one row each), or, with ``triangle`` given, their Cartesian positions (shape (3, 2)).
    Q may lie anywhere in the plane (then the patch is extrapolated), but must not be
    degenerate. The new coefficients are the blossom values ``c_ijk = b[Q1^i, Q2^j, Q3^k]``:
    de Casteljau steps with Q1 applied i times, Q2 j times, Q3 k times (the steps commute),
    computed for all (i, j, k) at once, level by level: O(n^5) operations (a few million at
    n = 20). Exact for a Fraction net and Fraction vertices. ``restrict(net, [P, T2, T3])``
    is the first piece of :func:`subdivide`.

    >>> restrict([0, 0, 0, 1, 1, 1], [[0, 1, 0], [0, 0, 1], [1, 0, 0]]).tolist()  # (1 - u1)^2 over T2 T3 T1
    [1.0, 1.0, 0.0, 1.0, 0.0, 0.0]
    """
    b = _validate.bnet(net)
    if triangle is None:
        q = _vertex_coordinates(vertices, "vertices")
    else:
        tri = _validate.triangle(triangle)
        new = _validate.triangle(vertices, "vertices")
        q = _cartesian_to_barycentric(tri, new)
    b, q, exact = _working(b, q)
    n = _degree_of_length(b.shape[0])
    width = math.prod(b.shape[1:])
    _validate.work(sum(count(l + 1) * count(n - l - 1) for l in range(n)) * 3 * width, "net", "operations", exact)
    level = b[None]  # (count(l), count(n - l), ...): the nets after l steps, one per (a, b, c)
    for l in range(n):
        nxt = _indices(l + 1)
        # parent of (a, b, c): remove one Q1 if a > 0, else one Q2 if b > 0, else one Q3
        which = np.where(nxt[:, 0] > 0, 0, np.where(nxt[:, 1] > 0, 1, 2))
        parent = nxt.copy()
        parent[np.arange(parent.shape[0]), which] -= 1
        parents = level[_flat(parent[:, 0], parent[:, 1], parent[:, 2])]
        w = q[which]  # (count(l + 1), 3)
        size, i2, i3 = _step_maps(n - l)
        shape = (w.shape[0], 1) + (1,) * (b.ndim - 1)
        with np.errstate(over="ignore", invalid="ignore"):
            level = (
                w[:, 0].reshape(shape) * parents[:, :size]
                + w[:, 1].reshape(shape) * parents[:, i2]
                + w[:, 2].reshape(shape) * parents[:, i3]
            )
    out = level[:, 0]
    if not exact and not np.all(np.isfinite(out)):
        raise ValueError("vertices are too far outside the triangle: the new net overflows the float range")
    return out


# ---------------------------------------------------------------------------------------------
# Degree elevation (C5.4, C5.T5.3)
# ---------------------------------------------------------------------------------------------


def _elevate_once(b: np.ndarray, exact: bool) -> np.ndarray:
    """(23): b*_ijk = (i b_(i-1)jk + j b_i(j-1)k + k b_ij(k-1)) / (n + 1), i + j + k = n + 1."""
    n = _degree_of_length(b.shape[0])
    ijk = _indices(n + 1)
    i, j, k = ijk[:, 0], ijk[:, 1], ijk[:, 2]
    s = j + k
    zero = b.shape[0]  # a zero row appended: the terms with a negative index
    from_i = np.where(i > 0, s * (s + 1) // 2 + k, zero)
    from_j = np.where(j > 0, (s - 1) * s // 2 + k, zero)
    from_k = np.where(k > 0, (s - 1) * s // 2 + k - 1, zero)
    padded = np.concatenate([b, np.zeros((1,) + b.shape[1:], dtype=b.dtype)])
    if exact:
        padded[zero] = 0
        weights = [np.array([Fraction(int(x), n + 1) for x in e], dtype=object) for e in (i, j, k)]
    else:
        weights = [e / (n + 1) for e in (i, j, k)]
    shape = (-1,) + (1,) * (b.ndim - 1)
    return sum(w.reshape(shape) * padded[f] for w, f in zip(weights, (from_i, from_j, from_k)))


def elevate(net, times: int = 1) -> np.ndarray:
    """The net of the same patch written with degree ``n + times`` (Chang (23), applied ``times`` times).

    ``b*_ijk = (i b_(i-1)jk + j b_i(j-1)k + k b_ij(k-1)) / (n + 1)`` for i + j + k = n + 1 (a
    term with a negative index is 0): each new coefficient is a convex combination of old
    ones. Exact for Fractions. The result holds at most 5e7 numbers; the work is capped.

    >>> elevate([0, 0, 0, 1, 1, 1]).tolist()              # (u2 + u3)^2 from degree 2 to 3
    [0.0, 0.0, 0.0, 0.3333333333333333, 0.3333333333333333, 0.3333333333333333, 1.0, 1.0, 1.0, 1.0]
    """
    b = _validate.bnet(net)
    times = _validate.nonnegative_int(times, "times")
    exact = _is_exact(b)
    if not exact:
        b = b.astype(float)
    n = _degree_of_length(b.shape[0])
    width = math.prod(b.shape[1:])
    _validate.result_size(count(n + times) * width, "times", what="coefficients")
    _validate.work(times * count(n + times) * 4 * width, "times", "operations", exact)
    for _ in range(times):
        b = _elevate_once(b, exact)
    return b.copy()


def elevate_closed_form(net, m: int) -> np.ndarray:
    """The m-fold elevated net in one step, by Chang's closed form (24).

    ``b_rst^(m) = m! n!/(m + n)! sum_(i+j+k=n) b_ijk C(r, i) C(s, j) C(t, k)`` for
    r + s + t = n + m: the weights are exact integers over C(m + n, n) (they sum to 1), turned
    into correctly rounded floats for a float net, kept as Fractions for a Fraction net. The
    same net as :func:`elevate` with ``times = m``. At most 5e7 weights; the work is capped.

    >>> elevate_closed_form([0, 0, 0, 1, 1, 1], 1).tolist()[3:6]
    [0.3333333333333333, 0.3333333333333333, 0.3333333333333333]
    """
    b = _validate.bnet(net)
    m = _validate.nonnegative_int(m, "m")
    exact = _is_exact(b)
    n = _degree_of_length(b.shape[0])
    width = math.prod(b.shape[1:])
    rows, cols = count(n + m), count(n)
    _validate.result_size(rows * max(cols, width), "m", what="weights")
    _validate.work(rows * cols * (4 + width), "m", "operations", exact)
    binomial = np.array([[math.comb(a, c) for c in range(n + 1)] for a in range(n + m + 1)], dtype=object)
    rst, ijk = _indices(n + m), _indices(n)
    numerators = binomial[rst[:, 0:1], ijk[None, :, 0]]  # C(r, i) C(s, j) C(t, k), (rows, cols)
    for c in (1, 2):
        numerators = numerators * binomial[rst[:, c : c + 1], ijk[None, :, c]]
    denominator = math.comb(n + m, n)
    if exact:
        weights = np.empty(numerators.shape, dtype=object)
        weights.flat[:] = [Fraction(int(x), denominator) for x in numerators.flat]
        return weights.dot(b)
    weights = np.array([int(x) / denominator for x in numerators.flat]).reshape(numerators.shape)
    with np.errstate(over="ignore", invalid="ignore"):
        s = _validate.power_of_two_scale(b.astype(float))
        return weights @ (b.astype(float) / s) * s


def common_degree(a, b) -> tuple[np.ndarray, np.ndarray]:
    """Two nets written with the same degree: the one of lower degree is elevated (:func:`elevate`).

    Two patches are the same polynomial iff these nets are equal; ``a - b`` of the result is
    the net of their difference (e.g. ``B^n f - B^(n+1) f``, Chang C6.3 (8)). The nets must be
    both scalar or both in the same R^d.

    >>> [x.tolist() for x in common_degree([1, 1, 1], [1])]
    [[1.0, 1.0, 1.0], [1.0, 1.0, 1.0]]
    """
    a = _validate.bnet(a, "a")
    b = _validate.bnet(b, "b")
    if a.shape[1:] != b.shape[1:]:
        raise ValueError(
            f"a and b must be nets of the same kind (both scalar, or both in the same R^d); got "
            f"shapes {a.shape} and {b.shape}"
        )
    na, nb = _degree_of_length(a.shape[0]), _degree_of_length(b.shape[0])
    return elevate(a, max(0, nb - na)), elevate(b, max(0, na - nb))


def net_deviation(net):
    """How far the B-net is from its patch at the nodes: ``max |b_ijk - B^n(P_ijk)|`` (C5.T5.3).

    The largest over the nodes and the coordinates (max norm); exact for a Fraction net. The
    elevated nets of a patch converge to it (Farin 1979): this tends to 0 like C / (number of
    elevations). 0 for degree 0 and for a plane.

    >>> net_deviation([1, 0, 0, 0, 0, 0])                 # u1^2: b_200 = 1, B^2(P_200) = 1 ...
    0.25
    """
    b = _validate.bnet(net)
    n = _degree_of_length(b.shape[0])
    exact = _is_exact(b)
    if n == 0:
        return Fraction(0) if exact else 0.0
    values = evaluate(b, nodes(n, exact=exact))
    diff = np.abs(values - b)
    return max(diff.flat) if exact else float(np.max(diff))


# ---------------------------------------------------------------------------------------------
# The Bernstein operator on a triangle (Chapter 6)
# ---------------------------------------------------------------------------------------------


def bernstein_net(f, n: int, triangle=None, *, exact: bool = False) -> np.ndarray:
    """The net ``f(P_ijk)`` of the Bernstein polynomial ``B^n(f)`` on the triangle (Chang C6.1 (1)).

    Without ``triangle`` ``f`` is a function of the area coordinates, called as
    ``f(u1, u2, u3)``; with ``triangle`` (shape (3, 2)) a function of the Cartesian position,
    ``f(x, y)``. It is called once on arrays of all N nodes if it accepts them (numpy
    functions do), else once per node. With ``exact=True`` it is called per node on Fractions
    and its results are kept (the triangle's vertices should then be exact too). Needs n >= 1.

    >>> bernstein_net(lambda x, y: abs(x - y), 2, [[1, 0], [0, 1], [0, 0]]).tolist()  # C6.2
    [1.0, 0.0, 0.5, 1.0, 0.5, 0.0]
    """
    if not callable(f):
        raise TypeError(f"f must be a function on the triangle, got {type(f).__name__}")
    n = _positive_degree(n, "for the Bernstein polynomial B^n f")
    _validate.result_size(count(n), "n", what="samples f(P_ijk)")
    points = nodes(n, triangle, exact=exact)
    columns = [points[:, c] for c in range(points.shape[1])]
    if exact:
        values = np.empty(points.shape[0], dtype=object)
        for a in range(points.shape[0]):
            values[a] = f(*(c[a] for c in columns))
        return _validate.finite_array(values, "f(P_ijk)", allow_object=True)
    try:
        values = np.asarray(f(*columns))
    except (TypeError, ValueError):  # not vectorized (math functions, an `if` on the point)
        values = None
    if values is None or values.shape != (points.shape[0],):
        values = [f(*(float(c[a]) for c in columns)) for a in range(points.shape[0])]
    values = _validate.finite_array(values, "f(P_ijk)")
    if values.shape != (points.shape[0],):
        raise ValueError(
            f"f must return one real number at each node; got values of shape {values.shape} at the "
            f"{points.shape[0]} nodes P_ijk"
        )
    return values


def bernstein_polynomial(f, n: int, u, triangle=None) -> np.ndarray:
    """Values ``B^n(f; u)`` at area coordinates ``u`` (w.r.t. ``triangle`` if given) (Chang C6.1).

    >>> float(bernstein_polynomial(lambda x, y: abs(x - y), 2, [0.25, 0.25, 0.5], [[1, 0], [0, 1], [0, 0]]))
    0.375
    """
    u = _validate.area_coordinates(u)
    return evaluate(bernstein_net(f, n, triangle), u.astype(float))


def operator_matrix(n: int, *, exact: bool = False) -> np.ndarray:
    """The matrix of B^n on patches of degree n, in B-net coefficients: ``M[a, b] = B_b^n(P_a)``.

    If ``net`` is the net of p (degree n), ``M @ net`` is the net of ``B^n p`` (its values at
    the nodes). Rows sum to 1. Shape (N, N); exact with ``exact=True`` (capped: n <= 30 or so).

    >>> operator_matrix(1).tolist()                        # linear patches are fixed
    [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
    """
    n = _positive_degree(n, "for the Bernstein operator")
    N = count(n)
    _validate.result_size(N * N, "n", what="matrix entries")
    if exact:
        _validate.work(N * N * 4, "n", "exact products", True)
    return basis_matrix(n, nodes(n, exact=exact))


def apply_operator(net, times: int = 1) -> np.ndarray:
    """The net of ``(B^n)^times p`` for the patch p of degree n given by ``net`` (Chang C6.3).

    ``times`` products by :func:`operator_matrix` (by repeated squaring in floats when that is
    cheaper); exact for a Fraction net (capped: the numbers grow at every step).

    >>> apply_operator([0, 0, 0, 0, 1, 0], 1).tolist()     # 2 u2 u3 -> (1 - 1/2) 2 u2 u3
    [0.0, 0.0, 0.0, 0.0, 0.5, 0.0]
    """
    b = _validate.bnet(net)
    times = _validate.nonnegative_int(times, "times")
    exact = _is_exact(b)
    n = _degree_at_least(b, 1, "net", "for the Bernstein operator")
    N = b.shape[0]
    width = math.prod(b.shape[1:])
    if times == 0:
        return _as_output(b)
    _validate.work(times * N * N * width + (4 * N * N if exact else 0), "times", "operations", exact)
    m = operator_matrix(n, exact=exact)
    if exact:
        for _ in range(times):
            b = m.dot(b)
        return b
    b = b.astype(float)
    if times > 4 * N:
        return np.linalg.matrix_power(m, times) @ b
    for _ in range(times):
        b = m @ b
    return b


def iterate(f, n: int, k: int, triangle=None, *, exact: bool = False) -> np.ndarray:
    """The net of the k-th iterate ``(B^n)^(k) f``, k >= 1 (Chang C6.T6.8, Chang & Feng 1986).

    ``(B^n)^(1) f = B^n f`` has the net :func:`bernstein_net`; every further iterate applies
    :func:`operator_matrix`. As k grows the nets tend to :func:`limit_plane`.

    >>> iterate(lambda u1, u2, u3: u2 * u3, 2, 3).tolist()  # (1 - 1/2)^3 u2 u3 = b_011 B_011^2
    [0.0, 0.0, 0.0, 0.0, 0.0625, 0.0]
    """
    k = _validate.nonnegative_int(k, "k")
    if k == 0:
        raise ValueError("k must be at least 1: (B^n)^(0) f is f itself, not a polynomial")
    return apply_operator(bernstein_net(f, n, triangle, exact=exact), k - 1)


def corner_plane(net) -> np.ndarray:
    """The net (same degree n) of the plane through the corners: ``u1 b_n00 + u2 b_0n0 + u3 b_00n``.

    Its coefficients are ``(i b_n00 + j b_0n0 + k b_00n) / n`` (a plane is its own Bernstein
    polynomial). The limit of :func:`apply_operator` as ``times`` grows (C6.T6.8). Exact for
    Fractions; needs n >= 1.

    >>> corner_plane([3, 9, 9, 0, 9, 6]).tolist()
    [3.0, 1.5, 4.5, 0.0, 3.0, 6.0]
    """
    b = _validate.bnet(net)
    n = _degree_at_least(b, 1, "net", "for the plane through its corners")
    exact = _is_exact(b)
    c = corners(b)
    ijk = _indices(n)
    if exact:
        w = np.array([Fraction(int(x), n) for x in ijk.flat], dtype=object).reshape(ijk.shape)
        return w.dot(c)
    s = _validate.power_of_two_scale(c)
    return (ijk @ (c / s)) / n * s


def limit_plane(f, n: int, triangle=None, *, exact: bool = False) -> np.ndarray:
    """The net of ``u1 f(T1) + u2 f(T2) + u3 f(T3)``, the limit of the iterates ``(B^n)^(k) f`` (C6.T6.8).

    >>> limit_plane(lambda u1, u2, u3: u1 * u1, 2).tolist()
    [1.0, 0.5, 0.5, 0.0, 0.0, 0.0]
    """
    return corner_plane(bernstein_net(f, n, triangle, exact=exact))
