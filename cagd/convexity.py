"""Convexity of Bézier triangular patches, directional derivatives and C^r joins (Chang, Chapter 8).

A scalar patch ``z = p(u) = sum b_ijk B_ijk^n(u)`` (a net of shape (N,), in the storage order
of :mod:`cagd.triangular`) is *convex* on its triangle T when its graph is: when p restricted
to every segment of T is a convex function. Everything here works in area coordinates, and
convexity is affine-invariant, so the shape of T never matters.

Directions and derivatives (C8.1)
---------------------------------
A *direction* is a triple ``xi = (xi1, xi2, xi3)`` with ``xi1 + xi2 + xi3 = 0``: the difference
of the area coordinates of two points (Chang (4), (6)). The derivative of p along it is
``d/dt p(u + t xi)`` at t = 0; with Chang's shift operators ``E1, E2, E3``
(``E1 b_ijk = b_(i+1)jk``) the r-th derivative along ``xi^(1), ..., xi^(r)`` is the patch of
degree n - r with the net ``n!/(n-r)! (xi^(1).E) ... (xi^(r).E) b`` (:func:`derivative_net`).
The second derivative is the Hessian form ``xi H xi^T`` (5) (:func:`hessian`), which on
directions reduces to ``D1 xi1^2 + D2 xi2^2 + D3 xi3^2`` (the lemma of C8.T8.1,
:func:`diagonal_form`) with (9)::

    D1 = (d1 - d2)(d1 - d3) p,  D2 = (d2 - d3)(d2 - d1) p,  D3 = (d3 - d1)(d3 - d2) p,

polynomials of degree n - 2 whose nets are ``n (n - 1) Delta_a b`` (:func:`d_nets`), with the
second differences (17) ``Delta_1 = (E1 - E2)(E1 - E3)`` and so on (:func:`second_differences`).

Convexity (C8.T8.1 - C8.T8.5)
-----------------------------
p is convex iff at every point of T (C8.T8.3)::

    D1 + D3 >= 0,   D2 + D3 >= 0,   D1 D2 + D2 D3 + D3 D1 >= 0        (11)

(:func:`conditions`): the triples (D1, D2, D3) allowed form a convex cone K. :func:`decide`
decides it: exactly for quadratics (the D's are constants); for higher degree it checks that
every coefficient triple of the D-net lies in K (then every value does: a sufficient test, and
at the first step exactly the weak convexity (19) of the net), refining the D-net by midpoint
subdivision (or by degree elevation) within a budget, and looks for a point where (11) fails.
It answers ``"convex"``, ``"not convex"`` (with a witness point and direction) or
``"undecided"``. A *convex net* satisfies the 3(n-1)n/2 inequalities ``Delta_a b_ijk >= 0`` (15),
one per pair of adjacent small triangles of the net (:func:`convex_net_inequalities`); a
*weakly convex net* satisfies (19): every coefficient triple ``(Delta_1, Delta_2, Delta_3) b_ijk``
lies in K (:func:`weak_convexity`). Convex nets give convex patches (Chang & Davis, C8.T8.4),
and so do weakly convex ones (Chang & Feng, C8.T8.5).

Net lines, joins, Grandine (C8.4 - C8.6)
----------------------------------------
:func:`net_lines` gives the net lines of the three directions as univariate Bernstein
coefficient rows (:func:`segment`, :func:`line_restriction` the patch on a line); :func:`edge_rows`,
:func:`contact_order` the rows of coefficients at an edge (C8.T8.7); :func:`extension`,
:func:`join`, :func:`continuity_order` Farin's C^r join of a patch on T1 T2 T3 with one on
T* T2 T3 (C8.T8.8), :func:`join_residuals`, :func:`coplanar_pairs` and :func:`is_c1_in_space`
its geometric meaning; :func:`c1_obstruction` and :func:`grandine_example` Grandine's
obstruction, :func:`split_convexity` the nets of a split patch.

Fraction nets (with Fraction points and directions) stay exact everywhere. No result shares
memory with an input.

>>> from fractions import Fraction as F
>>> import numpy as np
>>> from cagd import convexity
>>> b = np.array([F(-1), 0, 0, 2, 0, 2], dtype=object)      # -u1^2 + 2 u2^2 + 2 u3^2 (C8.3)
>>> convexity.d_nets(b).tolist()                             # D1, D2, D3 (constants)
[[Fraction(-2, 1), Fraction(4, 1), Fraction(4, 1)]]
>>> convexity.is_convex_net(b), convexity.decide(b).status
(False, 'convex')
"""

from __future__ import annotations

import collections
import math
from dataclasses import dataclass, field
from fractions import Fraction

import numpy as np

from . import _validate, triangular
from ._validate import _cross, _is_exact
from .barycentric import _vertex_coordinates
from .triangular import _degree_of_length, _flat, _indices, _step_maps

__all__ = [
    # directions and derivatives (C8.1)
    "cartesian_direction",
    "derivative_net",
    "derivative",
    "hessian",
    "diagonal_form",
    "second_differences",
    "d_nets",
    "d_values",
    # convexity (C8.T8.1 - C8.T8.5, C8.2, C8.3)
    "conditions",
    "in_cone",
    "decide",
    "Decision",
    "convex_net_inequalities",
    "NetInequalities",
    "is_convex_net",
    "weak_convexity",
    "is_weakly_convex_net",
    "quadratic_decomposition",
    # net lines (C8.4, C8.T8.6)
    "net_lines",
    "net_line_differences",
    "net_lines_monotone",
    "net_lines_convex",
    "segment",
    "line_restriction",
    # joins (C8.5, C8.T8.7, C8.T8.8)
    "edge_rows",
    "contact_order",
    "extension",
    "join",
    "continuity_order",
    "join_residuals",
    "coplanar_pairs",
    "is_c1_in_space",
    # C8.6
    "c1_obstruction",
    "Obstruction",
    "grandine_example",
    "split_convexity",
    "Piece",
]

#: The default number of sub-triangles :func:`decide` examines, and of elevations it tries.
DEFAULT_PIECES = 1024
DEFAULT_ELEVATIONS = 32
#: The default tolerance of float comparisons (relative to the size of the numbers compared).
FLOAT_TOL = 1e-10

_NEXT = {1: (0, 1, -1), 2: (-1, 0, 1), 3: (1, -1, 0)}  # a net line of direction d runs along this


# ---------------------------------------------------------------------------------------------
# Helpers
# ---------------------------------------------------------------------------------------------


def _scalar_net(net, name: str, purpose: str) -> np.ndarray:
    """A checked scalar net (exact kept, else floats)."""
    b = _validate.bnet(net, name)
    if b.ndim != 1:
        raise ValueError(
            f"{name} must be a scalar net, shape (N,), {purpose}; got shape {b.shape} (convexity is "
            "a property of a patch z = p(u))"
        )
    return b if _is_exact(b) else b.astype(float)


def _any_net(net, name: str) -> np.ndarray:
    b = _validate.bnet(net, name)
    return b if _is_exact(b) else b.astype(float)


def _degree(b: np.ndarray, minimum: int, name: str, purpose: str) -> int:
    n = _degree_of_length(b.shape[0])
    if n < minimum:
        raise ValueError(f"{name} must have degree n >= {minimum} {purpose}; got degree {n}")
    return n


def _step(b: np.ndarray, w) -> np.ndarray:
    """``w1 E1 + w2 E2 + w3 E3`` applied to a net of degree m: a net of degree m - 1 (w any triple)."""
    m = _degree_of_length(b.shape[0])
    size, i2, i3 = _step_maps(m)
    if _is_exact(b):
        return w[0] * b[:size] + w[1] * b[i2] + w[2] * b[i3]
    return float(w[0]) * b[:size] + float(w[1]) * b[i2] + float(w[2]) * b[i3]


def _finite(names: str, compute):
    return _validate.finite_result(names, compute)


def _scale(arr: np.ndarray) -> float:
    """max |arr| as a float (1.0 for an empty or all-zero array): the size tolerances refer to."""
    if arr.size == 0:
        return 1.0
    try:
        biggest = max(abs(float(x)) for x in np.ravel(arr)) if _is_exact(arr) else float(np.max(np.abs(arr)))
    except OverflowError:  # an exact number beyond the float range
        return float(np.finfo(float).max)
    return biggest if biggest > 0 else 1.0


def _tol(tol, exact: bool) -> float:
    if tol is None:
        return 0.0 if exact else FLOAT_TOL
    return _validate.tolerance(tol)


def _unit(a: int, exact: bool) -> np.ndarray:
    e = np.array([0, 0, 0], dtype=object) if exact else np.zeros(3)
    e[a] = 1
    return e


def _identity(exact: bool) -> np.ndarray:
    return np.array([[Fraction(int(i == j)) for j in range(3)] for i in range(3)], dtype=object) if exact else np.eye(3)


def _single_point(u, name: str) -> np.ndarray:
    u = _validate.area_coordinates(u, name)
    if u.shape != (3,):
        raise ValueError(f"{name} must be one point, area coordinates of shape (3,); got shape {u.shape}")
    return u


def _direction_index(direction, name: str = "direction") -> int:
    d = _validate.nonnegative_int(direction, name)
    if d not in (1, 2, 3):
        raise ValueError(f"{name} must be 1, 2 or 3 (the coordinate u_d held fixed); got {d}")
    return d


# ---------------------------------------------------------------------------------------------
# Directions and directional derivatives (C8.1, (3), (5), (9); the lemma of C8.T8.1)
# ---------------------------------------------------------------------------------------------


def cartesian_direction(triangle, vector) -> np.ndarray:
    """The direction ``xi`` in area coordinates w.r.t. ``triangle`` of a plane vector ``(vx, vy)``.

    ``xi = u(P + v) - u(P)`` for any point P (area coordinates are affine), so the derivative of
    a patch along ``xi`` (:func:`derivative_net`) is its Cartesian derivative along v. Exact for
    Fraction vertices and vector.

    >>> cartesian_direction([[0, 0], [2, 0], [0, 2]], [1, 0]).tolist()
    [-0.5, 0.5, 0.0]
    """
    tri = _validate.triangle(triangle)
    v = _validate.plane_points(vector, "vector")
    if v.shape != (2,):
        raise ValueError(f"vector must be one plane vector, shape (2,); got shape {v.shape}")
    exact = _is_exact(tri) and _is_exact(v)
    if not exact:
        tri, v = tri.astype(float), v.astype(float)
    out = np.empty(3, dtype=object if exact else float)
    for i in range(3):
        j, k = (i + 1) % 3, (i + 2) % 3
        base = tri[k] - tri[j]
        out[i] = _cross(base, v) / _cross(base, tri[i] - tri[j])
    if not exact and not np.all(np.isfinite(out)):
        raise ValueError("vector is too long for this triangle: its direction overflows the float range")
    return out


def derivative_net(net, *directions) -> np.ndarray:
    """The net of the derivative of the patch along ``directions`` (one for each order): degree n - r.

    For r directions ``xi^(1), ..., xi^(r)`` (each a triple summing to 0, see
    :func:`cartesian_direction`) the mixed derivative ``d^r/(dt_1 ... dt_r) p(u + t_1 xi^(1) + ...)``
    is the patch of degree n - r with the net ``n!/(n-r)! (xi^(1).E) ... (xi^(r).E) b``, where
    ``(xi.E) b_ijk = xi1 b_(i+1)jk + xi2 b_i(j+1)k + xi3 b_ij(k+1)`` (Chang (3), (16); C8.5). One
    direction gives the first directional derivative, the same one twice the second (5). Works
    for scalar nets and nets in R^d; exact for a Fraction net and Fraction directions. Needs
    n >= r >= 1.

    >>> derivative_net([0, 0, 0, 1, 1, 1], [1, -1, 0]).tolist()     # (u2 + u3)^2 along T2 -> T1
    [0.0, -2.0, -2.0]
    """
    b = _any_net(net, "net")
    if not directions:
        raise ValueError("directions must hold at least one direction (the order r >= 1 of the derivative); got none")
    xis = [_validate.area_direction(xi, f"directions[{l}]") for l, xi in enumerate(directions)]
    r = len(xis)
    n = _degree(b, r, "net", f"for a derivative of order r = {r} (the number of directions)")
    exact = _is_exact(b) and all(_is_exact(xi) for xi in xis)
    if not exact:
        b, xis = b.astype(float), [xi.astype(float) for xi in xis]
    factor = math.perm(n, r)

    def compute():
        c = b
        for xi in xis:
            c = _step(c, xi)
        return c * factor

    return _finite("net and directions", compute)


def derivative(net, u, *directions) -> np.ndarray:
    """The derivative of the patch along ``directions`` (:func:`derivative_net`) at points ``u``.

    Shape ``u.shape[:-1] + net.shape[1:]``; exact for Fractions throughout.

    >>> float(derivative([0, 0, 0, 1, 1, 1], [0.5, 0.25, 0.25], [1, -1, 0], [1, -1, 0]))  # 2 (xi2 + xi3)^2
    2.0
    """
    _validate.area_coordinates(u)
    return triangular.evaluate(derivative_net(net, *directions), u)


def hessian(net, u) -> np.ndarray:
    """The Hessian matrix H(p) of (5) at ``u``: ``d^2 p / du_a du_b`` of the homogeneous form, shape (..., 3, 3).

    The patch is read as the homogeneous polynomial ``sum b_ijk n!/(i!j!k!) u1^i u2^j u3^k``, so
    that ``d^2 p/du_a du_b = n (n - 1) sum (E_a E_b b)_ijk B_ijk^(n-2)`` (16). Only ``xi H eta^T``
    for directions is intrinsic (it is the mixed second derivative, :func:`derivative`); the
    matrix itself depends on the homogeneous form. Scalar nets, n >= 2; exact for Fractions.

    >>> hessian([1, 0, 0, 0, 0, 0], [1/3, 1/3, 1/3]).tolist()           # u1^2
    [[2.0, 0.0, 0.0], [0.0, 0.0, 0.0], [0.0, 0.0, 0.0]]
    """
    b = _scalar_net(net, "net", "for its Hessian")
    n = _degree(b, 2, "net", "for a Hessian (a plane's second derivatives vanish)")
    u = _validate.area_coordinates(u)
    exact = _is_exact(b) and _is_exact(u)
    if not exact:
        b = b.astype(float)
    nets = np.empty((triangular.count(n - 2), 3, 3), dtype=b.dtype)
    for a in range(3):
        first = _step(b, _unit(a, exact))
        for c in range(a, 3):
            nets[:, a, c] = nets[:, c, a] = _step(first, _unit(c, exact)) * (n * (n - 1))
    return triangular.evaluate(nets.reshape(nets.shape[0], 9), u if exact else u.astype(float)).reshape(
        u.shape[:-1] + (3, 3)
    )


def diagonal_form(matrix) -> np.ndarray:
    """The d's of the lemma of C8.T8.1: ``(A + a - b - c, B + b - c - a, C + c - a - b)`` of
    ``[[A, c, b], [c, B, a], [b, a, C]]``.

    For directions xi, eta: ``xi M eta^T = sum_a d_a xi_a eta_a`` with these d's, because the
    rest of M is ``v 1^T + 1 v^T`` (Chang (8)), which vanishes on directions. ``matrix`` is a
    symmetric (..., 3, 3) array (e.g. :func:`hessian`); the result has shape (..., 3). Exact for
    Fractions.

    >>> diagonal_form([[-1, 0, 0], [0, 2, 0], [0, 0, 2]]).tolist()
    [-1.0, 2.0, 2.0]
    """
    m = _validate.finite_array(matrix, "matrix", allow_object=True)
    if m.ndim < 2 or m.shape[-2:] != (3, 3):
        raise ValueError(f"matrix must be a 3 x 3 matrix (any (..., 3, 3)); got an array of shape {m.shape}")
    exact = _is_exact(m)
    if not exact:
        m = m.astype(float)
    asym = m - np.swapaxes(m, -1, -2)
    scale = _scale(m)
    if (exact and any(x != 0 for x in asym.flat)) or (not exact and np.max(np.abs(asym)) > 1e-12 * scale):
        raise ValueError("matrix must be symmetric (a Hessian, or the matrix K of a quadratic (12)); it is not")
    A, B, C = m[..., 0, 0], m[..., 1, 1], m[..., 2, 2]
    a, b, c = m[..., 1, 2], m[..., 0, 2], m[..., 0, 1]
    return np.stack([A + a - b - c, B + b - c - a, C + c - a - b], axis=-1)


_DIFFERENCE_PAIRS = {0: (0, 1, 2), 1: (1, 2, 0), 2: (2, 0, 1)}  # Delta_a = (E_a - E_b)(E_a - E_c)


def _second_differences(b: np.ndarray) -> np.ndarray:
    exact = _is_exact(b)
    out = []
    for a, (_, p, q) in _DIFFERENCE_PAIRS.items():
        first = _step(b, _unit(a, exact) - _unit(p, exact))
        out.append(_step(first, _unit(a, exact) - _unit(q, exact)))
    return np.stack(out, axis=-1)


def second_differences(net) -> np.ndarray:
    """``(Delta_1, Delta_2, Delta_3) b_ijk`` for i + j + k = n - 2 (Chang (15), (17)): shape (count(n-2), 3).

    ``Delta_1 = (E1 - E2)(E1 - E3)``, so ``Delta_1 b_ijk = b_(i+2)jk - b_(i+1)(j+1)k - b_(i+1)j(k+1) +
    b_i(j+1)(k+1)``, and cyclically. Row t (storage order of degree n - 2) holds the three
    differences at the t-th (i, j, k). Scalar nets, n >= 2; exact for Fractions.

    >>> second_differences([-1, 0, 0, 2, 0, 2]).tolist()        # C8.3: the net of fig. 8.5
    [[-1.0, 2.0, 2.0]]
    """
    b = _scalar_net(net, "net", "for its second differences")
    _degree(b, 2, "net", "for second differences Delta_a b_ijk, i + j + k = n - 2")
    return _finite("net", lambda: _second_differences(b))


def d_nets(net) -> np.ndarray:
    """The nets of Chang's D1, D2, D3 (9): ``n (n - 1) Delta_a b``, degree n - 2, as columns: (count(n-2), 3).

    A net in R^3 in the sense of :mod:`cagd.triangular` (``triangular.evaluate(d_nets(b), u)``
    gives the three values). The second derivative of p along a direction xi is
    ``D1 xi1^2 + D2 xi2^2 + D3 xi3^2`` (C8.T8.2). Scalar nets, n >= 2; exact for Fractions.

    >>> d_nets([1, 0, 0, 0, 0, 0]).tolist()                         # u1^2 (example 1): D = (2, 0, 0)
    [[2.0, 0.0, 0.0]]
    """
    b = _scalar_net(net, "net", "for D1, D2, D3")
    n = _degree(b, 2, "net", "for D1, D2, D3 (a plane has D = 0)")
    return _finite("net", lambda: _second_differences(b) * (n * (n - 1)))


def d_values(net, u) -> np.ndarray:
    """The values ``(D1, D2, D3)`` of (9) at points ``u``: shape ``u.shape[:-1] + (3,)``; exact for Fractions.

    >>> d_values([1, 0, 0, 0, 0, 0, 0, 0, 0, 0], [0.5, 0.25, 0.25]).tolist()   # u1^3: D1 = 6 u1
    [3.0, 0.0, 0.0]
    """
    d = d_nets(net)
    _validate.area_coordinates(u)
    return triangular.evaluate(d, u)


# ---------------------------------------------------------------------------------------------
# The cone K of (11) (C8.T8.3)
# ---------------------------------------------------------------------------------------------


def conditions(d) -> np.ndarray:
    """The three quantities of (11), ``(D1 + D3, D2 + D3, D1 D2 + D2 D3 + D3 D1)``, for triples ``d`` (..., 3).

    ``sum D_a xi_a^2 = (D1 + D3) xi1^2 + 2 D3 xi1 xi2 + (D2 + D3) xi2^2`` on directions
    (xi3 = -xi1 - xi2), a binary quadratic form: it is >= 0 for every direction iff all three are
    >= 0 (C8.T8.3). Exact for Fractions.

    >>> conditions([-2, 4, 4]).tolist()                                # C8.3: all >= 0
    [2.0, 8.0, 0.0]
    """
    d = _validate.rows(d, "d", 3, "triples (D1, D2, D3)")
    if not _is_exact(d):
        d = d.astype(float)
    d1, d2, d3 = d[..., 0], d[..., 1], d[..., 2]
    return _finite("d", lambda: np.stack([d1 + d3, d2 + d3, d1 * d2 + d2 * d3 + d3 * d1], axis=-1))


def _gram(t: np.ndarray):
    """The form in (xi1, xi2): entries (a, b, c) of [[a, b], [b, c]] for triples t (..., 3)."""
    return t[..., 0] + t[..., 2], t[..., 2], t[..., 1] + t[..., 2]


def _smallest_eigenvalue(t: np.ndarray) -> np.ndarray:
    a, b, c = _gram(t.astype(float))
    return (a + c) / 2 - np.hypot((a - c) / 2, b)


def _cone_mask(t: np.ndarray, eps: float) -> np.ndarray:
    """True for the triples (rows of t, (..., 3)) in the cone K: exactly, or within eps (floats)."""
    if _is_exact(t) or eps == 0.0:
        a, b, c = _gram(t)
        ok = (a >= 0) & (c >= 0) & (a * c - b * b >= 0)
        return np.asarray(ok, dtype=bool)
    return _smallest_eigenvalue(t) >= -eps


def in_cone(d, tol: float = 0.0) -> np.ndarray:
    """True where the triples ``d`` (..., 3) satisfy (11): ``sum d_a xi_a^2 >= 0`` for every direction.

    Exact for Fractions (then ``tol`` is not used). With ``tol > 0`` (floats) a triple counts
    when the smallest eigenvalue of the form ``[[d1 + d3, d3], [d3, d2 + d3]]`` is
    >= ``-tol * max |d|``.

    >>> in_cone([[-2, 4, 4], [-2, 4, 3]]).tolist()
    [True, False]
    """
    d = _validate.rows(d, "d", 3, "triples (D1, D2, D3)")
    tol = _validate.tolerance(tol)
    if not _is_exact(d):
        d = d.astype(float)
    return _cone_mask(d, tol * _scale(d) if tol else 0.0)


def _witness_direction(t: np.ndarray, exact: bool):
    """A direction xi with sum t_a xi_a^2 < 0 for a triple t outside K, and that value."""
    a, b, c = _gram(t)
    if exact:
        if a < 0:
            xi = (1, 0, -1)
        elif c < 0:
            xi = (0, 1, -1)
        elif a > 0:  # a c - b^2 < 0: xi1 = -b, xi2 = a gives a (a c - b^2)
            xi = (-b, a, b - a)
        else:  # a = 0, b != 0: 2 b xi1 xi2 + c xi2^2 with xi2 = 1, xi1 = -(c + 1)/(2 b) gives -1
            x1 = -Fraction(c + 1) / (2 * b)
            xi = (x1, 1, -x1 - 1)
        xi = np.array([Fraction(x) for x in xi], dtype=object)
    else:
        w, v = np.linalg.eigh(np.array([[a, b], [b, c]], dtype=float))
        x1, x2 = v[:, 0]
        xi = np.array([x1, x2, -x1 - x2])
        xi = xi / np.max(np.abs(xi))
    value = t[0] * xi[0] ** 2 + t[1] * xi[1] ** 2 + t[2] * xi[2] ** 2
    return xi, (value if exact else float(value))


# ---------------------------------------------------------------------------------------------
# Deciding convexity of a patch (C8.T8.1 - C8.T8.3, C8.T8.5)
# ---------------------------------------------------------------------------------------------


@dataclass(frozen=True, eq=False)
class Decision:
    """The answer of :func:`decide`.

    ``status`` is ``"convex"``, ``"not convex"`` or ``"undecided"``. For ``"not convex"``,
    ``point`` (area coordinates) and ``direction`` (a triple summing to 0) witness it: ``value``
    is the second derivative ``d^2/dt^2 p(point + t direction)`` at t = 0, < 0 (exact for a
    Fraction net). ``certified`` and ``undecided`` list the sub-triangles (each a (3, 3) array of
    the area coordinates of its vertices, one per row) on which (11) was proved, or which were
    left when the budget ran out; ``pieces`` counts the sub-triangles examined, ``level`` is
    the deepest subdivision level (or the last number of elevations) reached.
    """

    status: str
    method: str
    point: np.ndarray | None = None
    direction: np.ndarray | None = None
    value: object = None
    pieces: int = 0
    level: int = 0
    certified: tuple = field(default=(), repr=False)
    undecided: tuple = field(default=(), repr=False)


def _midpoint_children(exact: bool) -> list[np.ndarray]:
    half = Fraction(1, 2) if exact else 0.5
    e = _identity(exact)
    m12, m13, m23 = (e[0] + e[1]) * half, (e[0] + e[2]) * half, (e[1] + e[2]) * half
    return [np.array(q) for q in ([e[0], m12, m13], [m12, e[1], m23], [m13, m23, e[2]], [m23, m13, m12])]


def decide(net, *, method: str = "subdivide", budget: int | None = None, tol: float | None = None) -> Decision:
    """Is the patch convex on its triangle? ``"convex"``, ``"not convex"`` (with a witness) or ``"undecided"``.

    p is convex iff the triple (D1, D2, D3) of (9) lies in the cone K of (11) at every point
    (C8.T8.3). The D's form a net in R^3 of degree n - 2 (:func:`d_nets`); if every coefficient
    triple of that net lies in K, so does every value (K is a convex cone and the values are
    convex combinations of the coefficients): a sufficient test, which for the net itself is the
    weak convexity (19) of C8.T8.5. For a quadratic the D's are constants and the answer is exact.
    Otherwise the test is refined:

    * ``method="subdivide"`` (default): the D-net is split at the midpoints of the edges into 4
      sub-nets (:func:`cagd.triangular.restrict`), breadth first, each sub-triangle certified by
      its coefficients or split again, at most ``budget`` sub-triangles (default 1024);
    * ``method="elevate"``: the D-net is elevated 1, 2, 4, ... times, up to ``budget`` (default
      32) (:func:`cagd.triangular.elevate`); the coefficients converge only like 1/budget, so
      this is the weaker refinement, kept for comparison with Chang & Feng's second proof of
      C8.T8.4.

    A sub-triangle whose corner (a value of the D's) or, for elevation, a node of the elevated
    net, falls outside K is a witness: the result gives the point, a direction xi and the
    (negative) second derivative along it. Planes (n <= 1) are convex. Strictly convex and
    non-convex patches are decided within a budget that depends on how close to the boundary of K
    they come; a patch that touches it (D's on the boundary of K on a curve) may stay
    ``"undecided"``.

    Exact for a Fraction net: every comparison is exact (``tol`` is not used), "convex" is a
    proof and a witness is made of Fractions. For floats, ``tol`` (default 1e-10) is relative to
    max |D|: a triple counts as in K when the smallest eigenvalue of its form is
    >= -tol max |D|, and a witness must fall below that; the answer is then up to rounding.

    >>> decide([0, 0, 0, 1, 1, 1]).status                        # (u2 + u3)^2
    'convex'
    >>> d = decide([0, 0.5, 0, 0, 0, 0]); d.status, d.value < 0   # u1 u2
    ('not convex', True)
    """
    b = _scalar_net(net, "net", "to decide its convexity")
    if not isinstance(method, str) or method not in ("subdivide", "elevate"):
        raise ValueError(f"method must be 'subdivide' or 'elevate'; got {method!r}")
    exact = _is_exact(b)
    if budget is None:
        budget = DEFAULT_PIECES if method == "subdivide" else DEFAULT_ELEVATIONS
    else:
        budget = _validate.nonnegative_int(budget, "budget")
        if method == "subdivide" and budget == 0:
            raise ValueError("budget must be at least 1 (the number of sub-triangles to examine); got 0")
    tol = _tol(tol, exact)
    n = _degree_of_length(b.shape[0])
    whole = _identity(exact)
    if n <= 1:
        return Decision("convex", method, certified=(whole,))
    d = d_nets(b)
    eps = tol * _scale(d) if tol else 0.0
    m = n - 2

    def witness(point, level, pieces):
        """The Decision for a point where the D's leave K, or None if, evaluated directly, they do not."""
        t = triangular.evaluate(d, point)
        if not exact:
            t = np.asarray(t, dtype=float)
            if _cone_mask(t, eps):
                return None  # a rounding artefact of the sub-net's corner
        xi, value = _witness_direction(t, exact)
        return Decision("not convex", method, point=point, direction=xi, value=value, pieces=pieces, level=level)

    if method == "elevate":
        times, level = 0, 0
        while True:
            e = triangular.elevate(d, times) if times else d
            degree = m + times
            pts = triangular.nodes(degree, exact=exact) if degree >= 1 else whole.sum(axis=0, keepdims=True) / 3
            values = triangular.evaluate(d, pts)
            for a in np.flatnonzero(~_cone_mask(values, eps)):
                found = witness(pts[a], times, 1)
                if found is not None:
                    return found
            if np.all(_cone_mask(e, eps)):
                return Decision("convex", method, pieces=1, level=times, certified=(whole,))
            level = times
            nxt = 1 if times == 0 else 2 * times
            if nxt > budget:
                return Decision("undecided", method, pieces=1, level=level, undecided=(whole,))
            times = nxt

    children = _midpoint_children(exact)
    corners = [0, triangular.count(m) - m - 1, triangular.count(m) - 1]
    queue = collections.deque([(d, whole, 0)])
    certified, examined, deepest = [], 0, 0
    while queue and examined < budget:
        piece, verts, level = queue.popleft()
        examined += 1
        deepest = max(deepest, level)
        inside = _cone_mask(piece, eps)
        for c in range(3):
            if not inside[corners[c]]:
                found = witness(verts[c].copy(), level, examined)
                if found is not None:
                    return found
        if np.all(inside):
            certified.append(verts)
            continue
        for q in children:
            child = triangular.restrict(piece, q) if m > 0 else piece.copy()
            queue.append((child, q.dot(verts) if exact else q @ verts, level + 1))
    undecided = tuple(v for _, v, _ in queue)
    status = "undecided" if undecided else "convex"
    return Decision(status, method, pieces=examined, level=deepest, certified=tuple(certified), undecided=undecided)


# ---------------------------------------------------------------------------------------------
# Convex and weakly convex B-nets (C8.2 (14), (15); C8.T8.4; C8.T8.5 (19))
# ---------------------------------------------------------------------------------------------


@dataclass(frozen=True, eq=False)
class NetInequalities:
    """The 3(n-1)n/2 inequalities (15) of a net of degree n, one per interior edge of the net.

    Entry t is ``values[t] = Delta_a b_ijk >= 0`` with ``a = kind[t]`` (1, 2, 3) and
    ``(i, j, k) = ijk[t]`` (i + j + k = n - 2): the two small triangles ``(opposite[t, 0], edge[t])``
    and ``(opposite[t, 1], edge[t])`` (flat net indices) share the edge ``edge[t]``, and the net is
    convex across it iff the heights at the two opposite nodes sum to at least those at the
    edge's ends: ``b[opposite].sum() - b[edge].sum() = values[t]``. The edges of kind a are
    parallel to the edge of the domain triangle opposite T_a. :attr:`failing` lists the entries
    that fail, for a figure to mark.
    """

    values: np.ndarray
    kind: np.ndarray
    ijk: np.ndarray
    edge: np.ndarray
    opposite: np.ndarray

    @property
    def failing(self) -> np.ndarray:
        """The positions t with ``values[t] < 0``."""
        return np.flatnonzero(np.array([v < 0 for v in self.values], dtype=bool))

    @property
    def triangles(self) -> np.ndarray:
        """The two small triangles of each entry, flat net indices, shape (M, 2, 3)."""
        out = np.empty((self.values.shape[0], 2, 3), dtype=np.int64)
        for s in range(2):
            out[:, s, 0] = self.opposite[:, s]
            out[:, s, 1:] = self.edge
        return out


def convex_net_inequalities(net) -> NetInequalities:
    """The inequalities (15) of a convex B-net: one per pair of adjacent small triangles (C8.2).

    For i + j + k = n - 2: ``Delta_1 b_ijk = b_(i+2)jk + b_i(j+1)(k+1) - b_(i+1)(j+1)k - b_(i+1)j(k+1)``
    (the edge from P_(i+1)(j+1)k to P_(i+1)j(k+1), parallel to T2T3), and cyclically; 3 (n-1) n/2
    entries in all, kind 1 first, each kind in storage order of (i, j, k). See
    :class:`NetInequalities`. Degree n <= 1 gives none. Exact for Fractions.

    >>> ineq = convex_net_inequalities([-1, 0, 0, 2, 0, 2])        # C8.3, fig. 8.5
    >>> ineq.values.tolist(), ineq.failing.tolist()
    ([-1.0, 2.0, 2.0], [0])
    """
    b = _scalar_net(net, "net", "for the convexity of its B-net")
    n = _degree_of_length(b.shape[0])
    if n < 2:
        empty = np.zeros((0, 2), dtype=np.int64)
        none = np.zeros(0, dtype=np.int64)
        return NetInequalities(np.zeros(0, dtype=b.dtype), none, np.zeros((0, 3), dtype=np.int64), empty, empty.copy())
    delta = _finite("net", lambda: _second_differences(b))
    ijk = _indices(n - 2)
    i, j, k = ijk[:, 0], ijk[:, 1], ijk[:, 2]
    edges = [
        (_flat(i + 1, j + 1, k), _flat(i + 1, j, k + 1)),
        (_flat(i, j + 1, k + 1), _flat(i + 1, j + 1, k)),
        (_flat(i + 1, j, k + 1), _flat(i, j + 1, k + 1)),
    ]
    opposite = [
        (_flat(i + 2, j, k), _flat(i, j + 1, k + 1)),
        (_flat(i, j + 2, k), _flat(i + 1, j, k + 1)),
        (_flat(i, j, k + 2), _flat(i + 1, j + 1, k)),
    ]
    return NetInequalities(
        values=np.concatenate([delta[:, a] for a in range(3)]),
        kind=np.repeat(np.arange(1, 4), ijk.shape[0]),
        ijk=np.tile(ijk, (3, 1)),
        edge=np.concatenate([np.column_stack(e) for e in edges]).reshape(-1, 2),
        opposite=np.concatenate([np.column_stack(o) for o in opposite]).reshape(-1, 2),
    )


def is_convex_net(net, tol: float = 0.0) -> bool:
    """True iff the B-net is convex: every inequality (15) holds (C8.2; then the patch is convex, C8.T8.4).

    With ``tol`` an inequality may fail by ``tol * max |b|``. Nets of degree <= 1 are convex.

    >>> is_convex_net([1, 0, 0, 0, 0, 0]), is_convex_net([0, 1, 0, 0, 0, 0])   # u1^2, 2 u1 u2
    (True, False)
    """
    values = convex_net_inequalities(net).values
    tol = _validate.tolerance(tol)
    if values.size == 0:
        return True
    eps = tol * _scale(_scalar_net(net, "net", "for the convexity of its B-net")) if tol else 0
    return bool(all(v >= -eps for v in values))


def weak_convexity(net) -> np.ndarray:
    """The quantities of (19) for each i + j + k = n - 2: shape (count(n-2), 3) (C8.T8.5).

    Row t is ``((Delta_1 + Delta_3) b, (Delta_2 + Delta_3) b, (Delta_1 Delta_2 + Delta_2 Delta_3 +
    Delta_3 Delta_1) b)`` at the t-th (i, j, k): :func:`conditions` of the coefficient triples of
    the D-net (up to the factor n (n - 1)). The net is *weakly convex* when all are >= 0.
    Exact for Fractions; n >= 2.

    >>> weak_convexity([-1, 0, 0, 2, 0, 2]).tolist()                   # C8.3: weakly convex
    [[1.0, 4.0, 0.0]]
    """
    return conditions(second_differences(net))


def is_weakly_convex_net(net, tol: float = 0.0) -> bool:
    """True iff the net satisfies (19) (C8.T8.5; then the patch is convex, and for n = 2, 3 conversely).

    Nets of degree <= 1 are weakly convex. With ``tol > 0`` (floats) as in :func:`in_cone`,
    relative to the largest second difference.

    >>> is_weakly_convex_net([-1, 0, 0, 2, 0, 2]), is_convex_net([-1, 0, 0, 2, 0, 2])
    (True, False)
    """
    b = _scalar_net(net, "net", "for its weak convexity")
    tol = _validate.tolerance(tol)
    if _degree_of_length(b.shape[0]) < 2:
        return True
    t = second_differences(b)
    return bool(np.all(_cone_mask(t, tol * _scale(t) if tol else 0.0)))


def quadratic_decomposition(net):
    """A quadratic as ``sum_a delta_a u_a^2`` plus a plane (Chang (8), (13), figs. 8.2, 8.3).

    For the net ``b200, b110, b101, b020, b011, b002`` = ``A, c, b, B, a, C`` of (12) returns
    ``(delta, plane)``: ``delta = (A + a - b - c, B + b - c - a, C + c - a - b)`` (= D/2, the
    Delta's) and the net ``[b + c - a, c, b, c + a - b, a, a + b - c]`` of the linear rest (the
    matrix M of (8)), whose every mid-edge value is the mean of its ends (fig. 8.3). The net is
    convex iff every delta_a >= 0 (14) (then the quadratic is a sum of convex u_a^2 and a plane);
    the quadratic itself is convex iff ``2 delta`` (its D's) satisfies (11). Exact for Fractions.

    >>> delta, plane = quadratic_decomposition([1, 2, 3, 4, 5, 6])
    >>> delta.tolist(), plane.tolist()                          # u1^2 plus a plane
    ([1.0, 0.0, 0.0], [0.0, 2.0, 3.0, 4.0, 5.0, 6.0])
    """
    b = _scalar_net(net, "net", "for the decomposition (13)")
    n = _degree_of_length(b.shape[0])
    if n != 2:
        raise ValueError(
            f"net must be quadratic, degree n = 2 (6 coefficients), for the decomposition (13); got degree {n}"
        )
    A, c, bb, B, a, C = b
    delta = np.array([A + a - bb - c, B + bb - c - a, C + c - a - bb], dtype=b.dtype)
    plane = np.array([bb + c - a, c, bb, c + a - bb, a, a + bb - c], dtype=b.dtype)
    return _finite("net", lambda: (delta, plane))


# ---------------------------------------------------------------------------------------------
# Net lines and restrictions to lines (C8.4, C8.T8.6)
# ---------------------------------------------------------------------------------------------


def _line_indices(n: int, d: int, m: int) -> np.ndarray:
    """Flat indices of the m-th net line of direction d (the d-th index = n - m), in its order."""
    s = np.arange(m + 1)
    fixed = np.full(m + 1, n - m)
    if d == 3:  # k fixed, i ascending
        return _flat(s, m - s, fixed)
    if d == 1:  # i fixed, j ascending
        return _flat(fixed, s, m - s)
    return _flat(m - s, fixed, s)  # j fixed, k ascending


def net_lines(net, direction: int) -> list[np.ndarray]:
    """The net lines of the given direction as univariate Bernstein coefficient rows (Chang C8.4 (25)).

    The net lines of the third direction (``direction=3``) are the polylines of the net over
    ``u3 = k/n``: line m (m = 0..n; Chang's "(n-k)-th line", k = n - m) is
    ``b_(0, m, k), b_(1, m-1, k), ..., b_(m, 0, k)``, running along (1, -1, 0) from the edge T2T3
    towards T1T3; line 0 is the corner b_00n, line n the edge u3 = 0. Cyclically, direction 1
    holds u1 fixed (``b_(i, 0, m), b_(i, 1, m-1), ...``, along (0, 1, -1)) and direction 2 holds u2
    fixed (``b_(m, j, 0), b_(m-1, j, 1), ...``, along (-1, 0, 1)). Row m has m + 1 coefficients (a
    polynomial of degree m for :mod:`cagd.bernstein`). Any net (N,) or (N, d); exact kept.

    >>> [row.tolist() for row in net_lines([1, 2, 3, 4, 5, 6], 3)]
    [[6.0], [5.0, 3.0], [4.0, 2.0, 1.0]]
    """
    b = _any_net(net, "net")
    d = _direction_index(direction)
    n = _degree_of_length(b.shape[0])
    return [b[_line_indices(n, d, m)].copy() for m in range(n + 1)]


def net_line_differences(net, direction: int, order: int = 1) -> np.ndarray:
    """The differences of order ``order`` along the net lines of ``direction``, as a net of degree n - order.

    For direction 3, ``(E1 - E2)^order b``: order 1 gives ``b_(i+1)jk - b_i(j+1)k`` (the rises of
    the third-direction lines, Chang (26)), order 2 gives ``b_(i+2)jk - 2 b_(i+1)(j+1)k + b_i(j+2)k``
    (24); cyclically ``(E2 - E3)^order`` for direction 1 and ``(E3 - E1)^order`` for 2. The
    patch's derivative of that order along the lines is ``n!/(n-order)!`` times this net
    (:func:`derivative_net`). 1 <= order <= n; exact kept.

    >>> net_line_differences([1, 2, 3, 4, 5, 6], 3, 2).tolist()       # b200 - 2 b110 + b020
    [1.0]
    """
    b = _any_net(net, "net")
    d = _direction_index(direction)
    order = _validate.nonnegative_int(order, "order")
    if order == 0:
        raise ValueError("order must be at least 1 (the differences of order 0 are the net itself); got 0")
    _degree(b, order, "net", f"for differences of order {order} along its net lines")
    w = _NEXT[d]

    def compute():
        c = b
        for _ in range(order):
            c = _step(c, w)
        return c

    return _finite("net", compute)


def net_lines_monotone(net, direction: int):
    """+1 if every net line of ``direction`` is nondecreasing (along :func:`net_lines`' order), -1 if every
    one is nonincreasing, 0 if all are constant, None otherwise (Chang C8.T8.6 1°).

    Then the patch restricted to every line u_d = const is monotone the same way.

    >>> net_lines_monotone([1, 2, 3, 4, 5, 6], 3), net_lines_monotone([1, 2, 3, 4, 5, 6], 2)
    (-1, 1)
    """
    b = _scalar_net(net, "net", "for the monotonicity of its net lines")
    _degree(b, 1, "net", "for net lines with a rise")
    rises = net_line_differences(b, direction, 1)
    up = all(x >= 0 for x in rises)
    down = all(x <= 0 for x in rises)
    return 0 if up and down else 1 if up else -1 if down else None


def net_lines_convex(net, direction: int) -> bool:
    """True iff every net line of ``direction`` is a convex polyline (Chang (24); C8.T8.6 2°).

    Then the patch restricted to every line u_d = const is convex. A weakly convex net has all
    its net lines convex (C8.4). Nets of degree <= 1 have straight lines.

    >>> net_lines_convex([1, 0, 0, 0, 0, 0], 3), net_lines_convex([0, 1, 0, 0, 0, 0], 3)
    (True, False)
    """
    b = _scalar_net(net, "net", "for the convexity of its net lines")
    _direction_index(direction)
    if _degree_of_length(b.shape[0]) < 2:
        return True
    return bool(all(x >= 0 for x in net_line_differences(b, direction, 2)))


def segment(net, u0, u1) -> np.ndarray:
    """The Bernstein coefficients (degree n, t in [0, 1]) of the patch on the segment from ``u0`` to ``u1``.

    ``p((1 - t) u0 + t u1) = sum_l c_l B_l^n(t)`` with the blossom values
    ``c_l = b[u0^(n-l), u1^l]``: n - l de Casteljau steps at u0 and l at u1 (they commute). Any
    two points of the plane (equal ones give a constant). Shape ``(n + 1,) + net.shape[1:]``;
    exact for Fractions.

    >>> segment([1, 0, 0, 0, 0, 0], [0, 1, 0], [1, 0, 0]).tolist()     # u1^2 from T2 to T1: t^2
    [0.0, 0.0, 1.0]
    """
    b = _any_net(net, "net")
    p0, p1 = _single_point(u0, "u0"), _single_point(u1, "u1")
    exact = _is_exact(b) and _is_exact(p0) and _is_exact(p1)
    if not exact:
        b, p0, p1 = b.astype(float), p0.astype(float), p1.astype(float)
    n = _degree_of_length(b.shape[0])
    _validate.work((n + 1) ** 4 * math.prod(b.shape[1:]), "net", "operations", exact)

    def compute():
        out, level = [], b
        for l in range(n + 1):
            c = level
            for _ in range(n - l):
                c = _step(c, p0)
            out.append(c[0])
            if l < n:
                level = _step(level, p1)
        return np.array(out, dtype=object if exact else float).reshape((n + 1,) + b.shape[1:])

    return _finite("net, u0 and u1", compute)


def line_restriction(net, direction: int, c) -> np.ndarray:
    """The patch on the line ``u_d = c`` across the triangle, as Bernstein coefficients of degree n (C8.T8.6).

    The segment runs the way :func:`net_lines` runs: for direction 3 from ``(0, 1 - c, c)`` on
    T2T3 to ``(1 - c, 0, c)`` on T3T1, for direction 1 from ``(c, 0, 1 - c)`` to ``(c, 1 - c, 0)``,
    for direction 2 from ``(1 - c, c, 0)`` to ``(0, c, 1 - c)``; 0 <= c <= 1 (c = 1 is a corner).
    Exact for a Fraction net and c.

    >>> line_restriction([1, 2, 3, 4, 5, 6], 3, 0).tolist()            # the edge u3 = 0, T2 -> T1
    [4.0, 2.0, 1.0]
    """
    b = _any_net(net, "net")
    d = _direction_index(direction)
    c = _validate.real_number(c, "c", exact=_is_exact(b))
    if not 0 <= c <= 1:
        raise ValueError(f"c must be in [0, 1] (the line u_{d} = c must cross the triangle); got {c}")
    one = Fraction(1) if isinstance(c, Fraction) else 1.0
    zero = one * 0
    starts = {3: ([zero, one - c, c], [one - c, zero, c]), 1: ([c, zero, one - c], [c, one - c, zero]),
              2: ([one - c, c, zero], [zero, c, one - c])}
    a0, a1 = starts[d]
    kind = object if isinstance(c, Fraction) else float
    return segment(b, np.array(a0, dtype=kind), np.array(a1, dtype=kind))


# ---------------------------------------------------------------------------------------------
# Rows at an edge and C^r joins (C8.5, C8.T8.7, C8.T8.8)
# ---------------------------------------------------------------------------------------------


def _edge_row_indices(n: int, edge: int, l: int) -> np.ndarray:
    m = np.arange(n - l + 1)
    fixed = np.full(n - l + 1, l)
    if edge == 1:  # u1 = 0, T2 -> T3: b_(l, n-l-m, m)
        return _flat(fixed, n - l - m, m)
    if edge == 2:  # u2 = 0, T3 -> T1: b_(m, l, n-l-m)
        return _flat(m, fixed, n - l - m)
    return _flat(n - l - m, m, fixed)  # u3 = 0, T1 -> T2: b_(n-l-m, m, l)


def _edge(edge, name: str = "edge") -> int:
    e = _validate.nonnegative_int(edge, name)
    if e not in (1, 2, 3):
        raise ValueError(f"{name} must be 1, 2 or 3 (the edge u_e = 0, opposite T_e); got {e}")
    return e


def edge_rows(net, edge: int = 1, r: int | None = None) -> list[np.ndarray]:
    """The rows of coefficients parallel to the edge ``u_edge = 0``, nearest first: rows 0..r (C8.T8.7).

    Row l holds the coefficients whose ``edge``-th index is l, in the order of the boundary
    curve of :func:`cagd.triangular.boundary_curves` (edge 1 = T2 -> T3, 2 = T3 -> T1,
    3 = T1 -> T2): for edge 1, ``b_(l, n-l, 0), b_(l, n-l-1, 1), ..., b_(l, 0, n-l)``. They are
    Chang's "first-direction net lines" nearest to the edge T2T3. ``r`` defaults to n.

    >>> [row.tolist() for row in edge_rows([1, 2, 3, 4, 5, 6], 1, 1)]
    [[4.0, 5.0, 6.0], [2.0, 3.0]]
    """
    b = _any_net(net, "net")
    e = _edge(edge)
    n = _degree_of_length(b.shape[0])
    r = n if r is None else _validate.nonnegative_int(r, "r")
    if r > n:
        raise ValueError(f"r must be at most the degree n = {n} (there are n + 1 rows); got {r}")
    return [b[_edge_row_indices(n, e, l)].copy() for l in range(r + 1)]


def _equal(x: np.ndarray, y: np.ndarray, eps) -> bool:
    if _is_exact(x) and _is_exact(y):
        return all(a == c for a, c in zip(np.ravel(x), np.ravel(y)))
    return bool(np.all(np.abs(x.astype(float) - y.astype(float)) <= eps))


def _same_kind(b: np.ndarray, c: np.ndarray, names: str) -> None:
    if b.shape != c.shape:
        raise ValueError(
            f"{names} must be nets of the same degree and kind; got shapes {b.shape} and {c.shape} "
            "(elevate the lower one with cagd.triangular.common_degree)"
        )


def contact_order(b, c, edge: int = 1, tol: float | None = None) -> int:
    """The largest r such that the two patches (one triangle, same degree) agree to order r on an edge.

    By C8.T8.7 two patches of degree n have equal derivatives of every kind up to order r along
    the edge ``u_edge = 0`` iff their rows 0..r at that edge (:func:`edge_rows`) are equal. Returns
    -1 if they differ on the edge itself and n if the nets are equal. Exact comparison for
    Fractions; for floats two numbers count as equal within ``tol`` (default 1e-10) times the
    largest |coefficient|.

    >>> contact_order([1, 2, 3, 4, 5, 6], [0, 2, 3, 4, 5, 6], 1)
    1
    """
    b = _any_net(b, "b")
    c = _any_net(c, "c")
    _same_kind(b, c, "b and c")
    e = _edge(edge)
    exact = _is_exact(b) and _is_exact(c)
    tol = _tol(tol, exact)
    eps = tol * max(_scale(b), _scale(c))
    n = _degree_of_length(b.shape[0])
    for l in range(n + 1):
        idx = _edge_row_indices(n, e, l)
        if not _equal(b[idx], c[idx], eps):
            return l - 1
    return n


def _star(u_star, name: str = "u_star") -> np.ndarray:
    """The area coordinates of T* w.r.t. T: one point beyond the edge T2T3 (u1* < 0)."""
    u = _single_point(u_star, name)
    if u[0] == 0:
        raise ValueError(
            f"{name} must not lie on the line of the edge T2T3 (u1* = 0): the triangle T*T2T3 would be "
            f"degenerate; got {[str(x) if _is_exact(u) else float(x) for x in u]}"
        )
    exact = _is_exact(u)
    try:
        _vertex_coordinates(np.array([u, _unit(1, exact), _unit(2, exact)]), name)
    except ValueError:
        raise ValueError(
            f"{name} is so close to the line of the edge T2T3 that the triangle T*T2T3 is degenerate; "
            f"got u1* = {float(u[0])!r}"
        ) from None
    if u[0] > 0:
        raise ValueError(
            f"{name} must be beyond the edge T2T3 (u1* < 0), so that T*T2T3 and T1T2T3 share only that "
            f"edge; got u1* = {u[0]}"
        )
    return u


def extension(net, u_star) -> np.ndarray:
    """The net over T* T2 T3 of the natural extension of the patch: ``c_ijk = b_0jk^(i)(u*)`` (36).

    ``u_star`` are the area coordinates of T* w.r.t. T1 T2 T3, beyond the edge T2T3 (u1* < 0).
    The coefficients are de Casteljau's values at u* (Chang (36)): the first piece of
    :func:`cagd.triangular.subdivide`. The two patches join C^infinity across T2T3. Exact for
    Fractions.

    >>> extension([0, 1, 0], [-1, 1, 1]).tolist()                      # the plane u2 over T*T2T3
    [1.0, 1.0, 0.0]
    """
    b = _any_net(net, "net")
    u = _star(u_star)
    return triangular.subdivide(b, u)[0]


def join(net, u_star, r: int, other=None) -> np.ndarray:
    """A patch over T* T2 T3 joining the patch of ``net`` C^r across T2T3 (Farin; Chang C8.T8.8 (37)).

    Its rows i = 0..r (i the index of T*) are forced: ``c_ijk = b_0jk^(i)(u*)`` (:func:`extension`);
    the rows i > r are free and are taken from ``other`` (a net of the same degree over T* T2 T3)
    or, without ``other``, from the extension itself. 0 <= r <= n. Exact for Fractions.

    >>> join([0, 1, 0], [-1, 1, 1], 0, [5, 5, 5]).tolist()             # C0: the edge row only
    [5.0, 1.0, 0.0]
    """
    b = _any_net(net, "net")
    n = _degree_of_length(b.shape[0])
    r = _validate.nonnegative_int(r, "r")
    if r > n:
        raise ValueError(f"r must be at most the degree n = {n}; got {r}")
    ext = extension(b, u_star)
    if other is None:
        return ext
    c = _any_net(other, "other")
    _same_kind(b, c, "net and other")
    exact = _is_exact(ext) and _is_exact(c)
    out = c.copy() if exact else c.astype(float)
    forced = _indices(n)[:, 0] <= r
    out[forced] = ext[forced] if exact else ext[forced].astype(float)
    return out


def continuity_order(b, c, u_star, tol: float | None = None) -> int:
    """The order r of continuity across T2T3 of ``b`` (over T1 T2 T3) and ``c`` (over T* T2 T3) (C8.T8.8).

    The largest r with (37) for i = 0..r: -1 if the boundary curves differ, n if ``c`` is the
    extension. Tolerances as in :func:`contact_order`.

    >>> continuity_order([0, 1, 0], [1, 1, 0], [-1, 1, 1]), continuity_order([0, 1, 0], [5, 1, 0], [-1, 1, 1])
    (1, 0)
    """
    b = _any_net(b, "b")
    c = _any_net(c, "c")
    _same_kind(b, c, "b and c")
    return contact_order(extension(b, u_star), c, 1, tol)


def join_residuals(b, c, u_star) -> list[np.ndarray]:
    """The geometric form of the join conditions (37): ``c_sjk`` minus a small patch of ``b`` at u*.

    For s = 0..n and j + k = n - s, residual ``[s][t]`` (t in storage order, j descending) is
    ``c_sjk - sum_(a+b+g=s) B_abg^s(u*) b_(a, j+b, k+g)``: the difference between the neighbour's
    coefficient and the value at u* of the degree-s patch whose net is the triangle of ``b``'s
    coefficients with apex row s over the sub-triangle ``P_sjk, P_0(j+s)k, P_0j(k+s)`` (C0: the
    edge rows agree; C1: each pair of small triangles at the edge is coplanar, fig. 8.7; C2: the
    neighbour's row-2 point lies on the extension of a quadratic sub-net, fig. 8.8). The join is
    C^r iff residuals 0..r vanish. Evaluated directly from the basis (not by de Casteljau).

    >>> [r.tolist() for r in join_residuals([0, 1, 0], [1, 1, 0], [-1, 1, 1])]
    [[0.0, 0.0], [0.0]]
    """
    b = _any_net(b, "b")
    c = _any_net(c, "c")
    _same_kind(b, c, "b and c")
    u = _star(u_star)
    exact = _is_exact(b) and _is_exact(c) and _is_exact(u)
    if not exact:
        b, c, u = b.astype(float), c.astype(float), u.astype(float)
    n = _degree_of_length(b.shape[0])
    out = []
    for s in range(n + 1):
        weights = triangular.basis_matrix(s, u)  # (count(s),)
        abg = _indices(s)
        rows = []
        for j in range(n - s, -1, -1):  # (s, j, k), j + k = n - s, j descending
            k = n - s - j
            sub = b[_flat(abg[:, 0], j + abg[:, 1], k + abg[:, 2])]
            value = np.tensordot(weights, sub, axes=(0, 0)) if not exact else weights.dot(sub)
            rows.append(c[_flat(s, j, k)] - value)
        out.append(np.array(rows, dtype=object if exact else float).reshape((len(rows),) + b.shape[1:]))
    return out


def coplanar_pairs(b, c, triangle, t_star) -> np.ndarray:
    """The C1 test in space: for each pair of small triangles at the edge, the volume their 4 points span (fig. 8.7).

    ``triangle`` is T1 T2 T3 (Cartesian, (3, 2)) and ``t_star`` the Cartesian point T*; ``b`` is
    a scalar net over T, ``c`` over T* T2 T3. For j + k = n - 1 (j descending) the small triangle
    ``(P_1jk, P_0(j+1)k, P_0j(k+1))`` of b's net and the one of c's net with apex ``P*_1jk``
    (``P*_ijk = (i T* + j T2 + k T3)/n``) share an edge; entry t is the determinant of
    ``[B - A, C - A, D - A]`` for the control points ``A = (P_1jk, b_1jk)``, B, C on the edge (b's
    heights) and ``D = (P*_1jk, c_1jk)``: six times the signed volume of the tetrahedron. The join
    is C1 iff the edge rows agree (C0) and every entry is 0. n >= 1; exact for Fractions.

    >>> coplanar_pairs([0, 1, 0], [1, 1, 0], [[0, 0], [1, 0], [0, 1]], [1, 1]).tolist()
    [0.0]
    """
    b = _scalar_net(b, "b", "for the C1 test")
    c = _scalar_net(c, "c", "for the C1 test")
    _same_kind(b, c, "b and c")
    n = _degree(b, 1, "b", "for pairs of small triangles at the edge")
    tri = _validate.triangle(triangle)
    ts = _validate.plane_points(t_star, "t_star")
    if ts.shape != (2,):
        raise ValueError(f"t_star must be one point of the plane, shape (2,); got shape {ts.shape}")
    kind = object if _is_exact(ts) and _is_exact(tri) else float
    _validate.triangle(np.array([ts, tri[1], tri[2]], dtype=kind), "t_star")  # T* not on the line T2T3
    exact = all(_is_exact(x) for x in (b, c, tri, ts))
    if not exact:
        b, c, tri, ts = b.astype(float), c.astype(float), tri.astype(float), ts.astype(float)
    out = []
    for j in range(n - 1, -1, -1):  # j + k = n - 1, j descending
        k = n - 1 - j

        def point(apex, i, jj, kk, h):
            xy = (i * apex + jj * tri[1] + kk * tri[2]) / n
            return np.array([xy[0], xy[1], h], dtype=object if exact else float)

        A = point(tri[0], 1, j, k, b[_flat(1, j, k)])
        B = point(tri[0], 0, j + 1, k, b[_flat(0, j + 1, k)])
        C = point(tri[0], 0, j, k + 1, b[_flat(0, j, k + 1)])
        D = point(ts, 1, j, k, c[_flat(1, j, k)])
        m = np.array([B - A, C - A, D - A], dtype=object if exact else float)
        out.append(
            m[0, 0] * (m[1, 1] * m[2, 2] - m[1, 2] * m[2, 1])
            - m[0, 1] * (m[1, 0] * m[2, 2] - m[1, 2] * m[2, 0])
            + m[0, 2] * (m[1, 0] * m[2, 1] - m[1, 1] * m[2, 0])
        )
    return _finite("b, c, triangle and t_star", lambda: np.array(out, dtype=object if exact else float))


def is_c1_in_space(b, c, triangle, t_star, tol: float | None = None) -> bool:
    """The geometric C1 predicate of fig. 8.7: the edge rows agree and every pair of small triangles is coplanar.

    ``b`` over ``triangle`` T1 T2 T3, ``c`` over T* T2 T3 (Cartesian ``t_star``); see
    :func:`coplanar_pairs`. Equivalent to ``continuity_order(b, c, u*) >= 1`` (C8.T8.8). Exact for
    Fractions; for floats, ``tol`` (default 1e-10) is relative to the size of the numbers.

    >>> is_c1_in_space([0, 1, 0], [1, 1, 0], [[0, 0], [1, 0], [0, 1]], [1, 1])
    True
    """
    volumes = coplanar_pairs(b, c, triangle, t_star)
    bb, cc = _scalar_net(b, "b", "for the C1 test"), _scalar_net(c, "c", "for the C1 test")
    exact = volumes.dtype == object
    tol = _tol(tol, exact)
    n = _degree_of_length(bb.shape[0])
    size = max(_scale(bb), _scale(cc))
    tri = _validate.triangle(triangle).astype(float)
    reach = _scale(tri) + _scale(_validate.plane_points(t_star, "t_star").astype(float))
    edge = _edge_row_indices(n, 1, 0)
    same_edge = _equal(bb[edge], cc[edge], tol * size)
    flat = all(v == 0 for v in volumes) if exact else bool(np.all(np.abs(volumes) <= tol * size * reach**2))
    return bool(same_edge and flat)


# ---------------------------------------------------------------------------------------------
# C8.6: Grandine's obstruction; the nets of a split patch
# ---------------------------------------------------------------------------------------------


@dataclass(frozen=True, eq=False)
class Obstruction:
    """What a C1 join forces on the neighbour's convexity (Grandine 1989; Chang C8.6, figs. 8.12, 8.13).

    ``rows`` are the neighbour's forced rows 0 and 1 (C1, :func:`join`). For j + k = n - 2 (the
    seven points of fig. 8.13 along the edge: a = b_0(j+2)k, b = b_0(j+1)(k+1), c = b_0j(k+2) on
    the edge, x = b_1(j+1)k, y = b_1j(k+1) in T, x*, y* in T*):

    * ``own`` (shape (n-1, 3)): b's ``Delta_2 b_0jk``, ``Delta_3 b_0jk`` (>= 0 for a convex net) and
      ``(Delta_2 + Delta_3) b_0jk = a - 2b + c`` (the edge's second difference (41));
    * ``forced`` (shape (n-1, 2)): the neighbour's ``Delta_2 c_0jk`` and ``Delta_3 c_0jk``, which
      use only rows 0, 1 and so are forced; identically
      ``Delta_3 c_0jk = u1* Delta_3 b_0jk + u2* (Delta_2 + Delta_3) b_0jk`` and
      ``Delta_2 c_0jk = u1* Delta_2 b_0jk + u3* (Delta_2 + Delta_3) b_0jk``.

    When T1 T2 T* T3 is not convex (u2* < 0 or u3* < 0; ``quadrilateral_convex`` False) and b's
    net is convex, a forced entry is <= 0, and 0 only where the seven points are coplanar: a
    convex neighbour net exists only if ``coplanar`` (rows 0 and 1 of b lie on one plane near the
    edge). ``neighbour_can_be_convex`` says whether every forced inequality holds.
    """

    u_star: np.ndarray
    rows: tuple
    own: np.ndarray
    forced: np.ndarray
    quadrilateral_convex: bool
    coplanar: bool
    neighbour_can_be_convex: bool
    #: (n-1, 5) flat net indices of a, b, c, x, y for each row of ``own``; x* and y* sit at the
    #: indices of x and y in the neighbour's net (the same (i, j, k) w.r.t. T* T2 T3)
    points: np.ndarray = field(default=None, repr=False)


def c1_obstruction(net, u_star) -> Obstruction:
    """Grandine's obstruction to joining two convex B-nets C1 across a non-convex quadrilateral (C8.6).

    See :class:`Obstruction`. Scalar nets, n >= 2; exact for Fractions.

    >>> o = c1_obstruction([1, 0, 0, 0, 0, 0], [-1, 2, 0])      # u1^2; T* beyond the line T1T3 too
    >>> o.quadrilateral_convex, o.coplanar, o.neighbour_can_be_convex
    (True, True, True)
    """
    b = _scalar_net(net, "net", "for Grandine's obstruction")
    n = _degree(b, 2, "net", "for Grandine's obstruction (two rows at the edge and a second difference)")
    u = _star(u_star)
    exact = _is_exact(b) and _is_exact(u)
    if not exact:
        b, u = b.astype(float), u.astype(float)
    c = join(b, u, 1)
    rows = tuple(edge_rows(c, 1, 1))
    db, dc = _second_differences(b), _second_differences(c)
    at_edge = np.flatnonzero(_indices(n - 2)[:, 0] == 0)  # (0, j, k), j + k = n - 2, j descending
    own = np.column_stack([db[at_edge, 1], db[at_edge, 2], db[at_edge, 1] + db[at_edge, 2]])
    forced = np.column_stack([dc[at_edge, 1], dc[at_edge, 2]])
    eps = 0 if exact else FLOAT_TOL * _scale(b) * max(1.0, float(np.max(np.abs(u.astype(float)))))
    coplanar = all(abs(x) <= eps for x in np.ravel(own))
    j = np.arange(n - 2, -1, -1)
    k = n - 2 - j
    zero, one = 0 * j, 0 * j + 1
    points = np.column_stack([
        _flat(zero, j + 2, k), _flat(zero, j + 1, k + 1), _flat(zero, j, k + 2),  # a, b, c
        _flat(one, j + 1, k), _flat(one, j, k + 1),  # x, y
    ])
    return Obstruction(
        points=points,
        u_star=u.copy(),
        rows=rows,
        own=own,
        forced=forced,
        quadrilateral_convex=bool(u[1] >= 0 and u[2] >= 0),
        coplanar=bool(coplanar),
        neighbour_can_be_convex=bool(all(x >= -eps for x in np.ravel(forced))),
    )


def grandine_example(n: int = 3):
    """The data of Grandine's example (figs. 8.12, 8.13), computed: ``(net, u_star, obstruction)``.

    ``net`` is the convex, nowhere planar net of degree n of ``u1^2 + u2^2 + u3^2`` (x^2 + y^2 on
    an equilateral triangle, up to a plane; every second difference is 2/(n(n-1)) > 0), and
    ``u_star = (-1, -1/2, 5/2)`` puts T* beyond T2T3 and beyond the line T1T3, so that
    T1 T2 T* T3 is not convex at T3 (u1* < 0, u2* < 0, Chang's case). ``obstruction`` is
    :func:`c1_obstruction` of them: every forced ``Delta_3 c_0jk = u1* Delta_3 b + u2* (Delta_2 +
    Delta_3) b = -2/(n(n-1)) - 2/(n(n-1))`` is negative, so no C1 neighbour net is convex. Exact
    (Fractions). n >= 2.

    >>> net, u_star, o = grandine_example()
    >>> o.forced[:, 1].tolist(), o.neighbour_can_be_convex
    ([Fraction(-2, 3), Fraction(-2, 3)], False)
    """
    n = _validate.nonnegative_int(n, "n")
    if n < 2:
        raise ValueError(f"n must be at least 2 for Grandine's example (a convex net with a second row); got {n}")
    _validate.result_size(triangular.count(n), "n", what="coefficients")
    net = np.array([Fraction(sum(int(x) * (int(x) - 1) for x in t), n * (n - 1)) for t in _indices(n)], dtype=object)
    u_star = np.array([Fraction(-1), Fraction(-1, 2), Fraction(5, 2)], dtype=object)
    return net, u_star, c1_obstruction(net, u_star)


@dataclass(frozen=True, eq=False)
class Piece:
    """One piece of :func:`split_convexity`: its net and whether that net is convex / weakly convex."""

    net: np.ndarray
    convex: bool
    weakly_convex: bool
    inequalities: NetInequalities = field(repr=False)


def split_convexity(net, u=None) -> tuple[Piece, Piece, Piece]:
    """Split the patch at the point ``u`` (default the centroid) and test the three pieces' nets (C8.6).

    The pieces over P T2 T3, T1 P T3, T1 T2 P (:func:`cagd.triangular.subdivide`). Subdivision
    does not keep the convexity of a B-net: for a convex, non-planar cubic net split at the
    centroid some piece's net is not convex (figs. 8.14, 8.15, by Grandine's obstruction across
    the three edges at P), yet every piece stays weakly convex (Feng et al. 1994). Scalar nets;
    exact for a Fraction net (the centroid is then exact).

    >>> [(p.convex, p.weakly_convex) for p in split_convexity([1, 0, 0, 0, 0, 0])]   # u1^2
    [(True, True), (False, True), (False, True)]
    """
    b = _scalar_net(net, "net", "to split it")
    if u is None:
        third = Fraction(1, 3) if _is_exact(b) else 1 / 3
        u = np.array([third] * 3, dtype=object if _is_exact(b) else float)
    u = _single_point(u, "u")
    pieces = triangular.subdivide(b, u)
    return tuple(
        Piece(
            net=p, convex=is_convex_net(p), weakly_convex=is_weakly_convex_net(p), inequalities=convex_net_inequalities(p)
        )
        for p in pieces
    )
