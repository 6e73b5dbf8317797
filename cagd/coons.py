"""Coons surfaces (Chang, Chapter 9): parametric patches, Coons' notation, blended patches.

A patch is a vector function ``r(u, v)`` on the unit square ``[0, 1]^2`` (C9.1). Coons writes
it ``uv`` and names everything on its boundary by two letters (C9.2): ``u0`` and ``u1`` are
the boundary curves ``r(u, 0)`` and ``r(u, 1)``, ``0v`` and ``1v`` the curves ``r(0, v)`` and
``r(1, v)``; the corners are ``00, 01, 10, 11`` (``01 = r(0, 1)``); subscripts are partial
derivatives, so ``u0_v`` is the *boundary slope* across ``u0``, ``0v_uu`` a boundary
"curvature", ``01_uv`` the *twist vector* at the corner ``01``.

Conventions of this module
--------------------------
* Boundary curves, slopes and curvatures are Bézier curves, control points of shape
  ``(n+1, d)``; a :class:`CoonsData` holds them for the four sides and gives every corner
  quantity by its Coons name (``data["01_uv"]``), computed from the curves.
* Surfaces are evaluated on grids: parameters ``u`` (shape ``(p,)``) and ``v`` (shape ``(q,)``)
  give points of shape ``(p, q, d)``, entry ``[i, j]`` at ``(u_i, v_j)``. A single number is a
  grid of one.
* The Hermite basis of order k (degree 2k+1) is listed as Chang lists it: ``F0, F1`` (values),
  ``G0, G1`` (first derivatives), ``H0, H1`` (second derivatives); function ``2j + e`` has
  derivative of order j equal to 1 at ``t = e`` and every other derivative of order <= k zero
  at 0 and 1 (the basis property, Chang (9)).
* Fractions stay exact: exact data at exact parameters give exact points.

>>> import numpy as np
>>> from cagd import coons
>>> line = lambda a, b: np.array([a, b], dtype=float)  # a straight boundary (degree 1)
>>> data = coons.CoonsData([line([0, 0, 0], [1, 0, 0])], [line([0, 1, 0], [1, 1, 1])],
...                        [line([0, 0, 0], [0, 1, 0])], [line([1, 0, 0], [1, 1, 1])])
>>> coons.bilinear(data, 0.5, 0.5)[0, 0].tolist()   # the hyperbolic paraboloid z = uv
[0.5, 0.5, 0.25]
"""

from __future__ import annotations

import math
import re
from fractions import Fraction

import numpy as np

from . import _validate, bernstein

__all__ = [
    "hermite_coefficients",
    "hermite_basis",
    "plane",
    "sphere",
    "sphere_partials",
    "normal",
    "CoonsData",
    "ruled",
    "blended",
    "blended_matrix",
    "boundary_matrix",
    "bilinear",
    "bilinear_matrix",
    "cubic_blended",
    "cubic_matrix",
    "quintic_blended",
    "quintic_matrix",
    "corner_matrix",
    "bicubic",
    "bicubic_normal",
    "bicubic_data",
    "g1_join",
]

#: the highest order of boundary data (0: curves, 1: slopes, 2: curvatures, ...) accepted
MAX_ORDER = 5
#: at most this many grid points in one evaluation
GRID_LIMIT = 1_000_000
#: ... and in one evaluation by a matrix form (a bordered matrix built at every point)
MATRIX_GRID_LIMIT = 2_500


# -- checks at the edge (through cagd._validate) ---------------------------------------------------

def _is_exact(a: np.ndarray) -> bool:
    return a.dtype == object


def _params(value, name: str) -> np.ndarray:
    """A number or a 1-D array of parameters; Fractions are kept (exact evaluation)."""
    arr = _validate.finite_array(value, name, allow_object=True)
    if arr.ndim == 0:
        arr = arr.reshape(1)
    if arr.ndim != 1:
        raise ValueError(f"{name} must be a number or a 1-D array of parameters; got an array of shape {arr.shape}")
    if arr.dtype == object:
        arr = np.array([Fraction(x) if isinstance(x, (int, Fraction)) else x for x in arr], dtype=object)
        if not all(isinstance(x, Fraction) for x in arr):
            arr = arr.astype(float)
    return arr


def _order(value, name: str = "order") -> int:
    k = _validate.nonnegative_int(value, name)
    if k > MAX_ORDER:
        raise ValueError(f"{name} must be at most {MAX_ORDER} (boundary derivatives up to that order); got {k}")
    return k


def _grid(u, v, limit: int = GRID_LIMIT, d: int = 1):
    u, v = _params(u, "u"), _params(v, "v")
    _validate.result_size(u.size * v.size, "u and v", limit=limit, what="grid points")
    _validate.result_size(u.size * v.size * d, "u and v", what="coordinates")
    return u, v


def _finite(names: str, compute):
    """``compute()``, refused by name when a float result overflows (cagd._validate)."""
    return _validate.finite_result(names, compute)


def _common(*arrays):
    """Arrays in one arithmetic: all exact (object) or all float."""
    if all(_is_exact(a) for a in arrays):
        return arrays
    return tuple(a.astype(float) for a in arrays)


# -- the Hermite basis (Chang Ch. 2 (7) and Ch. 9 §4) ---------------------------------------------

def hermite_coefficients(order: int) -> np.ndarray:
    """Bernstein coefficients (rows, exact Fractions) of the Hermite basis of degree 2k+1.

    Row ``2j + e`` is the polynomial whose j-th derivative is 1 at ``t = e`` and whose other
    derivatives of orders 0..k vanish at 0 and 1: ``F0, F1`` (k = 0: ``1 - t, t``), then
    ``G0, G1`` for k >= 1 (the cubic basis of Chang's Chapter 2), ``H0, H1`` for k >= 2
    (the quintic basis of Chapter 9 §4). With ``n = 2k+1``, ``p^(j)(0) = n!/(n-j)! Δ^j b_0``
    and ``b_j = Σ_i C(j, i) Δ^i b_0``, and symmetrically at t = 1.

    >>> [str(c) for c in hermite_coefficients(1)[2]]   # G0 = (0, 1/3, 0, 0)
    ['0', '1/3', '0', '0']
    """
    k = _order(order)
    n = 2 * k + 1
    rows = []
    for j in range(k + 1):
        for e in (0, 1):
            b = [Fraction(0)] * (n + 1)
            # the j-th derivative at t = e is 1: Δ^j b_0 (or (-1)^j ∇^j b_n) = (n-j)!/n!
            delta = Fraction(1, math.perm(n, j))
            for i in range(j, k + 1):  # b_i (or b_(n-i)) = C(i, j) Δ^j b_0, the only nonzero difference
                value = math.comb(i, j) * delta
                if e == 0:
                    b[i] = value
                else:
                    b[n - i] = value * (-1) ** j
            rows.append(b)
    return np.array(rows, dtype=object)


def _bernstein_values(n: int, t: np.ndarray) -> np.ndarray:
    """``B_i^n(t_k)``, shape ``(len(t), n + 1)``; exact for Fraction t."""
    if _is_exact(t):
        return np.array([[math.comb(n, i) * x ** i * (1 - x) ** (n - i) for i in range(n + 1)] for x in t],
                        dtype=object)
    return bernstein.basis_matrix(n, t)


def _poly_values(coefficients: np.ndarray, t: np.ndarray, derivative: int = 0) -> np.ndarray:
    """Values at t of Bernstein polynomials or curves (rows of coefficients: the degree)."""
    c = coefficients
    n = c.shape[0] - 1
    if derivative:
        if derivative > n:
            return np.zeros((len(t),) + c.shape[1:], dtype=c.dtype if _is_exact(c) and _is_exact(t) else float)
        try:
            c = bernstein.derivative(c, derivative)
        except ValueError as exc:  # an overflow: inf, for the caller to refuse by its own arguments' names
            if "overflows the float range" not in str(exc):
                raise
            return np.full((len(t),) + c.shape[1:], np.inf)
        n -= derivative
    B = _bernstein_values(n, t)
    c, B = _common(c, B)
    return np.dot(B, c)


def hermite_basis(order: int, t, derivative: int = 0) -> np.ndarray:
    """Values of the Hermite basis of degree 2k+1 (or its ``derivative``) at ``t``:
    shape ``(len(t), 2k + 2)``, columns ``F0, F1, G0, G1, ...`` (see :func:`hermite_coefficients`).

    >>> hermite_basis(1, [0.5]).tolist()   # F0, F1, G0, G1 at 1/2
    [[0.5, 0.5, 0.125, -0.125]]
    """
    k = _order(order)
    t = _params(t, "t")
    d = _validate.nonnegative_int(derivative, "derivative")
    return _finite("t", lambda: _hermite(k, t, d))


def _hermite(k: int, t: np.ndarray, derivative: int = 0) -> np.ndarray:
    return _poly_values(hermite_coefficients(k).T, t, derivative)


# -- C9.1: parametric surfaces ----------------------------------------------------------------------

def _vector(value, name: str, d: int | None = 3) -> np.ndarray:
    arr = _validate.finite_array(value, name, allow_object=True)
    if arr.ndim != 1 or (d is not None and arr.shape[0] != d):
        want = f"({d},)" if d is not None else "(d,)"
        raise ValueError(f"{name} must be a vector of shape {want}; got an array of shape {arr.shape}")
    return arr


def plane(a, b, c, u, v) -> np.ndarray:
    """The plane ``r(u, v) = a u + b v + c`` (Chang's example 1) on the grid ``u x v``:
    shape ``(len(u), len(v), 3)``. Its normal ``r_u x r_v = a x b`` is the same everywhere."""
    a, b, c = (_vector(x, name) for x, name in ((a, "a"), (b, "b"), (c, "c")))
    u, v = _grid(u, v, d=3)
    a, b, c = _common(a, b, c)
    return _finite("a, b, c, u and v", lambda: u[:, None, None] * a + v[None, :, None] * b + c)


def sphere(u, v) -> np.ndarray:
    """The unit sphere ``(sin u cos v, sin u sin v, cos u)`` (Chang's example 2), ``u`` in
    ``[0, π]`` (from the north pole), ``v`` in ``[0, 2π]``: shape ``(len(u), len(v), 3)``.
    A u-line (v fixed) is a meridian, a v-line (u fixed) a circle of latitude."""
    u, v = (x.astype(float) for x in _grid(u, v))
    su, cu, sv, cv = np.sin(u)[:, None], np.cos(u)[:, None], np.sin(v)[None, :], np.cos(v)[None, :]
    return np.stack([su * cv, su * sv, np.broadcast_to(cu, (len(u), len(v)))], axis=-1)


def sphere_partials(u, v) -> tuple[np.ndarray, np.ndarray]:
    """``(r_u, r_v)`` of :func:`sphere` on the grid, each of shape ``(len(u), len(v), 3)``."""
    u, v = (x.astype(float) for x in _grid(u, v))
    su, cu, sv, cv = np.sin(u)[:, None], np.cos(u)[:, None], np.sin(v)[None, :], np.cos(v)[None, :]
    ru = np.stack([cu * cv, cu * sv, np.broadcast_to(-su, (len(u), len(v)))], axis=-1)
    rv = np.stack([-su * sv, su * cv, np.zeros((len(u), len(v)))], axis=-1)
    return ru, rv


def normal(r_u, r_v) -> np.ndarray:
    """The normal ``r_u x r_v`` (Chang (3)) of tangent vectors of shape ``(..., 3)`` (not unit);
    the two arrays broadcast against each other."""
    a = _validate.finite_array(r_u, "r_u", allow_object=True)
    b = _validate.finite_array(r_v, "r_v", allow_object=True)
    for arr, name in ((a, "r_u"), (b, "r_v")):
        if arr.ndim < 1 or arr.shape[-1] != 3:
            raise ValueError(f"{name} must be vectors in R^3, an array of shape (..., 3); got shape {arr.shape}")
    try:
        np.broadcast_shapes(a.shape, b.shape)
    except ValueError:
        raise ValueError(f"r_v must have a shape that broadcasts with r_u's {a.shape}; got {b.shape}") from None
    return _finite("r_u and r_v", lambda: _cross(a, b))


def _cross(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    a, b = _common(a, b)
    return np.stack([a[..., 1] * b[..., 2] - a[..., 2] * b[..., 1], a[..., 2] * b[..., 0] - a[..., 0] * b[..., 2],
                     a[..., 0] * b[..., 1] - a[..., 1] * b[..., 0]], axis=-1)


# -- C9.2: Coons' notation ----------------------------------------------------------------------------

_SIDES = ("u0", "u1", "0v", "1v")
_NAME = re.compile(r"^(u0|u1|0v|1v|00|01|10|11)(?:_(u*)(v*))?$")


class CoonsData:
    """The boundary information of a patch in Coons' notation (C9.2).

    ``CoonsData(u0, u1, v0, v1)``: each argument lists Bézier curves (control points
    ``(n+1, d)``) for one side, ``[curve]`` or ``[curve, slope]`` or ``[curve, slope,
    curvature, ...]``; ``u0`` and ``u1`` are the sides ``v = 0`` and ``v = 1`` (curves in u,
    their cross derivatives ``u0_v, u0_vv`` ...), ``v0`` and ``v1`` the sides ``0v`` and ``1v``
    (``u = 0`` and ``u = 1``, curves in v, cross derivatives ``0v_u, 0v_uu`` ...). Every side
    must give the same number of curves: their count minus one is :attr:`order`.

    The four sides must fit together at the corners: every corner quantity of order <= order
    in each variable (the corner point, the two tangents, the twist ...) must come out the same
    from the two sides that meet there, within ``tol`` (exactly for Fractions), or a
    ``ValueError`` names the corner, the quantity and both values.

    ``data[name]`` gives a quantity by its Coons name: ``data["u0_v"]`` the control points of
    the slope across u0, ``data["01"]`` the corner point r(0, 1), ``data["10_uv"]`` the twist
    vector at (1, 0), ``data["00_uuv"]``... Corner quantities come from the side ``u0`` or
    ``u1`` (differentiated in u).
    """

    def __init__(self, u0, u1, v0, v1, *, tol: float = 1e-9):
        tol = _validate.tolerance(tol, "tol")
        sides = {}
        for key, value, arg in zip(_SIDES, (u0, u1, v0, v1), ("u0", "u1", "v0", "v1")):
            if isinstance(value, np.ndarray) or not isinstance(value, (list, tuple)) or not value:
                raise TypeError(f"{arg} must be a non-empty list of Bézier curves [curve, slope, ...] of side {key}; "
                                f"got {type(value).__name__}")
            sides[key] = [_validate.control_points(c, f"{arg}[{m}]", exact=True) for m, c in enumerate(value)]
        counts = {len(s) for s in sides.values()}
        if len(counts) != 1:
            raise ValueError("u0, u1, v0, v1 must give the same number of curves (curve, slope, ...) for every "
                             f"side; got {[len(s) for s in sides.values()]}")
        dims = {c.shape[1] for s in sides.values() for c in s}
        if len(dims) != 1:
            raise ValueError(f"u0, u1, v0, v1 must be curves in one space R^d; got dimensions {sorted(dims)}")
        self.sides = sides
        self.order = _order(counts.pop() - 1, "the number of curves per side minus one")
        self.dimension = dims.pop()
        self._check_corners(tol)

    def __repr__(self) -> str:
        return f"CoonsData(order={self.order}, dimension={self.dimension})"

    # corner (a, b) = r(a, b); its derivative ∂u^i ∂v^j from a side in u and from a side in v
    def _corner_from_u(self, a: int, b: int, i: int, j: int):
        curve = self.sides["u1" if b else "u0"][j]
        t = np.array([Fraction(a)], dtype=object) if _is_exact(curve) else np.array([float(a)])
        return _poly_values(curve, t, i)[0]

    def _corner_from_v(self, a: int, b: int, i: int, j: int):
        curve = self.sides["1v" if a else "0v"][i]
        t = np.array([Fraction(b)], dtype=object) if _is_exact(curve) else np.array([float(b)])
        return _poly_values(curve, t, j)[0]

    def _check_corners(self, tol: float):
        k = self.order
        for a in (0, 1):
            for b in (0, 1):
                for i in range(k + 1):
                    for j in range(k + 1):
                        p, q = _finite("u0, u1, v0, v1", lambda: (self._corner_from_u(a, b, i, j),
                                                                  self._corner_from_v(a, b, i, j)))
                        exact = _is_exact(np.asarray(p)) and _is_exact(np.asarray(q))
                        diff = np.asarray(p - q, dtype=object if exact else float)
                        scale = max(1.0, float(np.max(np.abs(np.asarray(p, dtype=float)))))
                        bad = any(x != 0 for x in diff) if exact else float(np.max(np.abs(diff))) > tol * scale
                        if bad:
                            name = f"{a}{b}" + ("_" + "u" * i + "v" * j if i + j else "")
                            ends = (f"u{b}" + ("_" + "v" * j if j else ""), f"{a}v" + ("_" + "u" * i if i else ""))
                            raise ValueError(
                                f"u0, u1, v0, v1 do not fit together at the corner {a}{b}: {name} is "
                                f"{_show(p)} from {ends[0]} but {_show(q)} from {ends[1]}")

    def __getitem__(self, name: str):
        if not isinstance(name, str) or not _NAME.match(name):
            raise KeyError(f"{name!r} is not a name of Coons' notation (u0, 0v_u, 01, 10_uv, ...)")
        base, us, vs = _NAME.match(name).groups()
        us, vs = len(us or ""), len(vs or ""),
        if base in _SIDES:  # u0, u1 are curves in u (derivatives across: in v); 0v, 1v the other way
            across = "v" if base[0] == "u" else "u"
            along, order = (us, vs) if across == "v" else (vs, us)
            if along:
                raise KeyError(f"{name!r}: a derivative along the side {base} is its curve's derivative; "
                               f"ask for {base}{'_' + across * order if order else ''} and differentiate it")
            if order > self.order:
                raise KeyError(f"{name!r}: this data holds derivatives across the sides up to order {self.order}")
            return self.sides[base][order].copy()
        if vs > self.order:
            raise KeyError(f"{name!r}: this data holds derivatives across the sides up to order {self.order}")
        return self._corner_from_u(int(base[0]), int(base[1]), us, vs)

    def curve(self, name: str, t) -> np.ndarray:
        """Points of the boundary quantity ``name`` (``"u0"``, ``"1v_u"``...) at parameters t."""
        if not isinstance(name, str) or name[:2] not in _SIDES:
            raise KeyError(f"{name!r} is not a boundary curve, slope or curvature of Coons' notation")
        return _poly_values(self[name], _params(t, "t"))


def _show(p) -> str:
    return "(" + ", ".join(str(x) if isinstance(x, Fraction) else f"{float(x):.6g}" for x in np.asarray(p)) + ")"


def _data(value, name: str = "data", order: int = 0) -> CoonsData:
    if not isinstance(value, CoonsData):
        raise TypeError(f"{name} must be a CoonsData (the boundary curves of the four sides); got "
                        f"{type(value).__name__}")
    if value.order < order:
        raise ValueError(f"{name} must hold boundary derivatives up to order {order} (slopes for 1, curvatures "
                         f"for 2); it holds order {value.order}")
    return value


# -- C9.3: the ruled surface ----------------------------------------------------------------------

def ruled(u0, u1, u, v) -> np.ndarray:
    """The ruled surface ``(1 - v) u0 + v u1`` between two Bézier curves (Chang (4)), on the
    grid ``u x v``: shape ``(len(u), len(v), d)``. Each v-line (u fixed)
    is a straight segment from ``u0(u)`` to ``u1(u)``."""
    a = _validate.control_points(u0, "u0", exact=True)
    b = _validate.control_points(u1, "u1", exact=True)
    if a.shape[1] != b.shape[1]:
        raise ValueError(f"u0 and u1 must be curves in one space; got points in R^{a.shape[1]} and R^{b.shape[1]}")
    u, v = _grid(u, v, d=a.shape[1])

    def compute():
        A, B = _poly_values(a, u), _poly_values(b, u)
        one = np.array([Fraction(1)], dtype=object) if _is_exact(v) else np.ones(1)
        A, B, w = _common(A, B, v)
        return (one[0] - w)[None, :, None] * A[:, None, :] + w[None, :, None] * B[:, None, :]

    return _finite("u0, u1, u and v", compute)


# -- C9.3 - C9.5: the blended patches -------------------------------------------------------------------

def _blend_parts(data: CoonsData, k: int, u, v, du: int, dv: int):
    """φ(u), φ(v) (Hermite basis of order k, differentiated), the side values S (in v), R (in u)
    and the corner block C (see :func:`corner_matrix`)."""
    Pu = _hermite(k, u, du)  # (p, 2k+2)
    Pv = _hermite(k, v, dv)
    # S_r(v) for r = 2j + e: side "ev", member j (∂^j/∂u^j at u = e), differentiated dv times in v
    S = np.stack([_poly_values(data.sides["1v" if e else "0v"][j], v, dv) for j in range(k + 1) for e in (0, 1)])
    R = np.stack([_poly_values(data.sides["u1" if e else "u0"][j], u, du) for j in range(k + 1) for e in (0, 1)])
    C = corner_matrix(data, k)
    return _common(Pu, Pv, S, R, C)


def _check_derivative_orders(du, dv):
    return _validate.nonnegative_int(du, "du"), _validate.nonnegative_int(dv, "dv")


def blended(data, u, v, order: int | None = None, *, du: int = 0, dv: int = 0) -> np.ndarray:
    """The Coons patch of order k blended by the Hermite basis of degree 2k+1 (or its partial
    derivative ``∂u^du ∂v^dv``), on the grid ``u x v``: shape ``(len(u), len(v), d)``.

    ``P1 + P2 - P12`` with ``P1 = Σ φ_r(u) S_r(v)`` (the sides 0v, 1v and their slopes ...),
    ``P2 = Σ R_s(u) φ_s(v)`` (the sides u0, u1 ...) and the tensor-product correction
    ``P12 = φ(u)^T C φ(v)`` over the corner block C: Chang (7) for k = 0 (bilinear blending),
    (18) for k = 1 (cubic), and the patch K of §4 for k = 2 (quintic). ``order`` defaults to
    the data's order. The patch takes the given boundary curves and, for k >= 1, the cross
    derivatives up to order k along all four sides.
    """
    data = _data(data)
    k = data.order if order is None else _order(order)
    if k > data.order:
        raise ValueError(f"order must be at most the order of the data ({data.order}); got {k}")
    du, dv = _check_derivative_orders(du, dv)
    u, v = _grid(u, v, d=data.dimension)

    def compute():
        Pu, Pv, S, R, C = _blend_parts(data, k, u, v, du, dv)
        P1 = np.tensordot(Pu, S, axes=(1, 0))  # (p, q, d)
        P2 = np.tensordot(R, Pv, axes=(0, 1)).transpose(0, 2, 1)  # R (r, p, d) x Pv (q, r) -> (p, d, q)
        P12 = np.tensordot(np.tensordot(Pu, C, axes=(1, 0)), Pv, axes=(1, 1)).transpose(0, 2, 1)
        return P1 + P2 - P12

    return _finite("data, u and v", compute)


def boundary_matrix(data, u, v, order: int | None = None) -> np.ndarray:
    """The bordered matrix of Coons' matrix forms at one point (u, v): Chang's 3 x 3 matrix of
    (8) for k = 0, the 5 x 5 of (19) for k = 1, the 7 x 7 ``M`` of (21) for k = 2, with vector
    entries: shape ``(2k + 3, 2k + 3, d)``. Row 0: ``0, u0, u1, u0_v, u1_v, ...`` at u;
    column 0: ``0, 0v, 1v, 0v_u, 1v_u, ...`` at v; the rest is the corner block."""
    data = _data(data)
    k = data.order if order is None else _order(order)
    if k > data.order:
        raise ValueError(f"order must be at most the order of the data ({data.order}); got {k}")
    u, v = _params(u, "u"), _params(v, "v")
    if u.size != 1 or v.size != 1:
        raise ValueError(f"u and v must be single numbers (the matrix depends on the point); got {u.size} and "
                         f"{v.size} values")
    return _finite("data, u and v", lambda: _bordered(data, k, u, v))


def _bordered(data: CoonsData, k: int, u: np.ndarray, v: np.ndarray) -> np.ndarray:
    """The bordered matrix at the single point (u[0], v[0]) (no checks)."""
    _, _, S, R, C = _blend_parts(data, k, u, v, 0, 0)
    m = 2 * k + 2
    M = np.zeros((m + 1, m + 1, data.dimension), dtype=C.dtype)
    if _is_exact(C):
        M[...] = Fraction(0)
    M[0, 1:], M[1:, 0], M[1:, 1:] = R[:, 0, :], S[:, 0, :], C
    return M


def blended_matrix(data, u, v, order: int | None = None) -> np.ndarray:
    """The same patch as :func:`blended`, by Coons' matrix form ``-[-1, φ(u)] M [-1, φ(v)]^T``
    with the bordered matrix M of :func:`boundary_matrix` at every grid point (Chang (8),
    (19), (20))."""
    data = _data(data)
    k = data.order if order is None else _order(order)
    if k > data.order:
        raise ValueError(f"order must be at most the order of the data ({data.order}); got {k}")
    u, v = _grid(u, v, limit=MATRIX_GRID_LIMIT)

    def compute():
        rows = []
        for x in u:
            a = np.concatenate([[-1], _hermite(k, np.array([x]))[0]])
            row = []
            for y in v:
                M = _bordered(data, k, np.array([x]), np.array([y]))
                b = np.concatenate([[-1], _hermite(k, np.array([y]))[0]])
                a_, M_, b_ = _common(np.asarray(a, dtype=M.dtype if _is_exact(M) else float), M,
                                     np.asarray(b, dtype=M.dtype if _is_exact(M) else float))
                row.append(-np.tensordot(a_, np.tensordot(M_, b_, axes=(1, 0)), axes=(0, 0)))
            rows.append(row)
        exact = all(_is_exact(np.asarray(r)) for row in rows for r in row)
        return np.array(rows, dtype=object if exact else float)

    return _finite("data, u and v", compute)


def bilinear(data, u, v) -> np.ndarray:
    """The bilinearly blended ("simple") Coons patch S(uv) of Chang (7): it takes the four
    boundary curves u0, u1, 0v, 1v (C9.3). Grid shape ``(len(u), len(v), d)``."""
    return blended(data, u, v, 0)


def bilinear_matrix(data, u, v) -> np.ndarray:
    """S(uv) by Coons' matrix form (8), ``-[-1, 1-u, u] M [-1, 1-v, v]^T`` (C9.3)."""
    return blended_matrix(data, u, v, 0)


def cubic_blended(data, u, v) -> np.ndarray:
    """The patch T(uv) of Chang (18), blended by the cubic Hermite basis F0, F1, G0, G1: it
    takes the four boundary curves and the four boundary slopes (C9.4)."""
    return blended(_data(data, order=1), u, v, 1)


def cubic_matrix(data, u, v) -> np.ndarray:
    """T(uv) by the 5 x 5 matrix form (19) (C9.4)."""
    return blended_matrix(_data(data, order=1), u, v, 1)


def quintic_blended(data, u, v) -> np.ndarray:
    """The patch K(uv) of Chang §4, blended by the quintic Hermite basis F0 ... H1: it takes
    the boundary curves, slopes and "curvatures" (C9.5)."""
    return blended(_data(data, order=2), u, v, 2)


def quintic_matrix(data, u, v) -> np.ndarray:
    """K(uv) by the 7 x 7 matrix form (20), (21) (C9.5)."""
    return blended_matrix(_data(data, order=2), u, v, 2)


# -- C9.6, C9.7: the bicubic patch --------------------------------------------------------------------

def corner_matrix(data, order: int = 1) -> np.ndarray:
    """The corner block of order k: entry ``[2i + a, 2j + b]`` is the corner quantity
    ``ab`` differentiated i times in u and j times in v, shape ``(2k + 2, 2k + 2, d)``. For
    k = 1 this is Chang's 4 x 4 corner-information matrix of (22)::

        [[00,   01,   00_v,  01_v ],
         [10,   11,   10_v,  11_v ],
         [00_u, 01_u, 00_uv, 01_uv],
         [10_u, 11_u, 10_uv, 11_uv]]
    """
    data = _data(data)
    k = _order(order)
    if k > data.order:
        raise ValueError(f"order must be at most the order of the data ({data.order}); got {k}")
    m = 2 * k + 2
    entries = [[data._corner_from_u(r % 2, s % 2, r // 2, s // 2) for s in range(m)] for r in range(m)]
    exact = all(_is_exact(np.asarray(e)) for row in entries for e in row)
    return np.array(entries, dtype=object if exact else float)


def _corner4(value, name: str = "M") -> np.ndarray:
    arr = _validate.finite_array(value, name, allow_object=True)
    if arr.ndim == 2:
        arr = arr[:, :, None]
    if arr.ndim != 3 or arr.shape[:2] != (4, 4) or arr.shape[2] == 0:
        raise ValueError(f"{name} must be a 4 x 4 corner-information matrix of points, shape (4, 4, d) (or (4, 4) "
                         f"for a scalar patch); got an array of shape {np.shape(value)}")
    return arr


def bicubic(M, u, v, *, du: int = 0, dv: int = 0) -> np.ndarray:
    """The bicubic patch ``C(uv) = [F0 F1 G0 G1](u) M [F0 F1 G0 G1](v)^T`` of Chang (22) (or its
    partial derivative ``∂u^du ∂v^dv``) on the grid ``u x v``, shape ``(len(u), len(v), d)``.

    ``M`` is the 4 x 4 corner-information matrix (:func:`corner_matrix`): positions, tangents
    and twist vectors at the corners, shape ``(4, 4, d)`` (``(4, 4)`` for a scalar patch)."""
    M = _corner4(M)
    du, dv = _check_derivative_orders(du, dv)
    u, v = _grid(u, v, d=M.shape[2])

    def compute():
        Pu, Pv, M_ = _common(_hermite(1, u, du), _hermite(1, v, dv), M)
        return np.tensordot(np.tensordot(Pu, M_, axes=(1, 0)), Pv, axes=(1, 1)).transpose(0, 2, 1)

    return _finite("M, u and v", compute)


def bicubic_normal(M, u, v) -> np.ndarray:
    """The normal ``C_u x C_v`` of a bicubic patch in R^3 on the grid, shape ``(len(u), len(v), 3)``."""
    M = _corner4(M)
    if M.shape[2] != 3:
        raise ValueError(f"M must be the corner matrix of a patch in R^3 for a normal; got shape {M.shape}")
    ru, rv = bicubic(M, u, v, du=1), bicubic(M, u, v, dv=1)
    return _finite("M, u and v", lambda: _cross(ru, rv))


def bicubic_data(M) -> CoonsData:
    """The boundary curves and slopes of the bicubic patch with corner matrix ``M``, as
    cubic Bézier curves (order 1): the data from which the cubic blended patch T(uv) of (18)
    rebuilds the bicubic patch exactly."""
    M = _corner4(M)
    H = np.array([[1, 0, 0, 0], [1, 0, Fraction(1, 3), 0], [0, 1, 0, Fraction(-1, 3)], [0, 1, 0, 0]], dtype=object)
    if not _is_exact(M):
        H = H.astype(float)

    def side(column_values):  # a cubic from (p(0), p(1), p'(0), p'(1)): Bézier points
        return _finite("M", lambda: np.tensordot(H, column_values, axes=(1, 0)))

    # the side v = e, member j: column 2j + e of M, as a cubic in u: rows of M are (p0, p1, d0, d1) in u
    u0 = [side(M[:, 0]), side(M[:, 2])]
    u1 = [side(M[:, 1]), side(M[:, 3])]
    v0 = [side(M[0, :]), side(M[2, :])]
    v1 = [side(M[1, :]), side(M[3, :])]
    return CoonsData(u0, u1, v0, v1)


def g1_join(M, lam, free=None) -> np.ndarray:
    """The corner matrix A of a bicubic patch joined to the patch C of ``M`` along C's side
    u1 = A's side u0, with a common tangent plane along it (C9.7, Chang (23)).

    Column 1 of A is column 2 of M (``01, 11, 01_u, 11_u``: A(u0) = C(u1)); column 3 of A is
    ``λ`` times column 4 of M (``λ (01_v, 11_v, 01_uv, 11_uv)``: A's slope across the seam is λ
    times C's), ``λ > 0``; columns 2 and 4 of A are free: ``free`` of shape ``(4, 2, d)``
    (the default continues C by a translation: C's columns 2 and 4 moved by C(u1) - C(u0)).
    """
    M = _corner4(M)
    lam = _validate.positive_number(lam, "lam", exact=True, what=" (λ scales the slope across the seam)")
    A = M.copy()
    if free is None:
        free = _finite("M", lambda: np.stack([M[:, 1] + (M[:, 1] - M[:, 0]), M[:, 3]], axis=1))
    else:
        free = _validate.finite_array(free, "free", allow_object=True)
        if free.ndim == 2 and M.shape[2] == 1:
            free = free[:, :, None]
        if free.shape != (4, 2, M.shape[2]):
            raise ValueError(f"free must hold A's columns 2 and 4, shape (4, 2, {M.shape[2]}); got shape "
                             f"{free.shape}")
    A, free = _common(A, free)
    if _is_exact(A):
        lam = Fraction(lam)
    else:
        lam = float(lam)
    A[:, 0] = M[:, 1]
    A[:, 2] = _finite("M and lam", lambda: lam * np.asarray(M[:, 3], dtype=A.dtype))
    A[:, 1] = free[:, 0]
    A[:, 3] = free[:, 1]
    return A
