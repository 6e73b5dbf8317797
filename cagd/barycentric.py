"""Area (barycentric) coordinates of points of the plane (Chang C5.1).

A *coordinate triangle* ``T1 T2 T3`` is an array of shape ``(3, 2)``, one vertex per row.
The area coordinates of a point P are the ratios of signed areas (Chang (1))::

    u1 = [P T2 T3] / [T1 T2 T3],   u2 = [T1 P T3] / [T1 T2 T3],   u3 = [T1 T2 P] / [T1 T2 T3]

where ``[A B C]`` is the area of the triangle ABC, positive when A, B, C turn
counter-clockwise and negative when they turn clockwise. Every point of the plane has such
coordinates, ``u1 + u2 + u3 = 1`` always (Chang (2)); they are all >= 0 exactly on the closed
triangle, and their signs split the plane into 7 regions (:data:`REGIONS`, Chang figs
5.1–5.3). Chang lists the vertices counter-clockwise; the coordinates are ratios of areas, so
they come out the same for a clockwise triangle.

Points are arrays of shape ``(..., 2)`` (one point ``(2,)``, m points ``(m, 2)``, a grid
``(a, b, 2)``), coordinates arrays of shape ``(..., 3)``: the leading axes are kept. Vertices
and points given as ``Fraction`` objects (an object array) give exact coordinates.

A degenerate triangle (its vertices collinear, or so nearly that its area is below
``DEGENERACY`` times the square of its longest edge) is refused with a ``ValueError``: its
coordinates would be undefined, or noise.

>>> import numpy as np
>>> from cagd import barycentric
>>> T = [[0, 0], [4, 0], [0, 4]]
>>> barycentric.coordinates(T, [[1, 1], [4, 4]]).tolist()
[[0.5, 0.25, 0.25], [-1.0, 1.0, 1.0]]
>>> barycentric.to_cartesian(T, [-1, 1, 1]).tolist()      # T1 T2 P T3 is a parallelogram
[4.0, 4.0]
>>> [barycentric.REGIONS[r] for r in barycentric.region([[0.5, 0.25, 0.25], [-1, 1, 1]])]
['inside', 'beyond edge T2T3']
"""

from __future__ import annotations

import numpy as np

from . import _validate

__all__ = [
    "signed_area",
    "coordinates",
    "to_cartesian",
    "REGIONS",
    "REGION_SIGNS",
    "signs",
    "region",
    "change_triangle",
    "relative_coordinates",
    "DEGENERACY",
]

#: A triangle whose area is at most this times the square of its longest edge is degenerate
#: (its coordinates would have a condition number above about 1 / DEGENERACY); the check is
#: :func:`cagd._validate.triangle`'s.
DEGENERACY = _validate.TRIANGLE_DEGENERACY

#: The 7 regions of the plane cut out by the lines of the three edges (Chang fig. 5.3), in
#: the order :func:`region` numbers them; :data:`REGION_SIGNS` gives their sign patterns.
REGIONS = (
    "inside",
    "beyond edge T2T3",
    "beyond edge T3T1",
    "beyond edge T1T2",
    "beyond vertex T1",
    "beyond vertex T2",
    "beyond vertex T3",
)

#: The signs of (u1, u2, u3) in each region of :data:`REGIONS` (0 counts as +).
REGION_SIGNS = (
    (1, 1, 1),
    (-1, 1, 1),
    (1, -1, 1),
    (1, 1, -1),
    (1, -1, -1),
    (-1, 1, -1),
    (-1, -1, 1),
)

#: Region number of a sign pattern coded as 4 [u1 >= 0] + 2 [u2 >= 0] + [u3 >= 0] (-1: impossible).
_REGION_OF_CODE = np.full(8, -1)
for _r, _pattern in enumerate(REGION_SIGNS):
    _REGION_OF_CODE[sum(int(p > 0) << (2 - i) for i, p in enumerate(_pattern))] = _r
del _r, _pattern


# ---------------------------------------------------------------------------------------------
# Helpers (the checkers are cagd._validate's: triangle, area_coordinates, plane_points)
# ---------------------------------------------------------------------------------------------


from ._validate import _cross, _is_exact  # noqa: E402  (one definition, shared with the checkers)


# ---------------------------------------------------------------------------------------------
# Areas and the two conversions (C5.1 (1)-(4))
# ---------------------------------------------------------------------------------------------


def signed_area(a, b, c):
    """The signed area ``[A B C]``: positive when A, B, C turn counter-clockwise (Chang (1)).

    ``a``, ``b``, ``c`` are points of shape ``(..., 2)`` that broadcast against each other;
    the result has their common leading shape. Exact for Fractions.

    >>> float(signed_area([0, 0], [1, 0], [0, 1])), float(signed_area([0, 0], [0, 1], [1, 0]))
    (0.5, -0.5)
    """
    a, b, c = _validate.plane_points(a, "a"), _validate.plane_points(b, "b"), _validate.plane_points(c, "c")
    exact = _is_exact(a) and _is_exact(b) and _is_exact(c)
    if not exact:
        a, b, c = a.astype(float), b.astype(float), c.astype(float)
    twice = _cross(b - a, c - a)
    if exact:
        return twice / 2
    with np.errstate(over="ignore", invalid="ignore"):
        out = twice / 2
    if not np.all(np.isfinite(out)):
        raise ValueError("a, b and c give an area beyond the float range (about 1.8e308)")
    return out


def coordinates(triangle, points) -> np.ndarray:
    """Area coordinates ``(u1, u2, u3)`` of ``points`` w.r.t. ``triangle`` (Chang (1), (3)).

    ``points`` has shape ``(..., 2)``, the result ``(..., 3)``. Each u_i is the ratio of two
    signed areas on the same base edge, ``[P T_j T_k] / [T_i T_j T_k]``, so that the vertices
    get exactly (1, 0, 0), (0, 1, 0), (0, 0, 1), and a point on the line of the edge
    ``T_j T_k`` (exactly representable) gets ``u_i = 0`` exactly. Points outside the triangle
    get negative coordinates; the sum is 1 up to rounding. Fraction vertices and points give
    exact coordinates. Computed in a frame scaled by a power of two, so vertices near 1e+-200
    are fine.

    >>> coordinates([[0, 0], [2, 0], [0, 2]], [[0, 0], [1, 1], [0.5, 0.5]]).tolist()
    [[1.0, 0.0, 0.0], [0.0, 0.5, 0.5], [0.5, 0.25, 0.25]]
    """
    tri = _validate.triangle(triangle)
    pts = _validate.plane_points(points)
    exact = _is_exact(tri) and _is_exact(pts)
    if not exact:
        s = _validate.power_of_two_scale(tri.astype(float))
        tri, pts = tri.astype(float) / s, pts.astype(float) / s
    _validate.result_size(pts.size // 2 * 3, "points", what="coordinates")
    out = np.empty(pts.shape[:-1] + (3,), dtype=object if exact else float)
    with np.errstate(over="ignore", invalid="ignore"):
        for i in range(3):
            j, k = (i + 1) % 3, (i + 2) % 3
            base = tri[k] - tri[j]
            out[..., i] = _cross(base, pts - tri[j]) / _cross(base, tri[i] - tri[j])
    if not exact and not np.all(np.isfinite(out)):
        raise ValueError("points are too far from the triangle: their area coordinates overflow")
    return out


def to_cartesian(triangle, u) -> np.ndarray:
    """Cartesian coordinates ``x = sum u_i x_i``, ``y = sum u_i y_i`` of points (Chang (4)).

    ``u`` has shape ``(..., 3)`` (rows summing to 1), the result ``(..., 2)``. Exact for
    Fraction vertices and coordinates. The inverse of :func:`coordinates`.

    >>> to_cartesian([[0, 0], [2, 0], [0, 2]], [[0.5, 0.25, 0.25], [1, 0, 0]]).tolist()
    [[0.5, 0.5], [0.0, 0.0]]
    """
    tri = _validate.triangle(triangle)
    u = _validate.area_coordinates(u)
    exact = _is_exact(tri) and _is_exact(u)
    if not exact:
        tri, u = tri.astype(float), u.astype(float)
    _validate.result_size(u.size // 3 * 2, "u", what="coordinates")
    with np.errstate(over="ignore", invalid="ignore"):
        out = u[..., 0:1] * tri[0] + u[..., 1:2] * tri[1] + u[..., 2:3] * tri[2]
    if not exact and not np.all(np.isfinite(out)):
        raise ValueError("triangle and u give points beyond the float range (about 1.8e308)")
    return out


# ---------------------------------------------------------------------------------------------
# The 7 sign regions (C5.1, fig. 5.3)
# ---------------------------------------------------------------------------------------------


def signs(u, tol: float = 0.0) -> np.ndarray:
    """The signs (-1, 0, +1) of area coordinates, shape ``(..., 3)``; |u_i| <= tol gives 0.

    >>> signs([[0.5, 0.5, 0.0], [-1, 1, 1]]).tolist()
    [[1, 1, 0], [-1, 1, 1]]
    """
    u = _validate.area_coordinates(u)
    tol = _validate.tolerance(tol)
    out = np.zeros(u.shape, dtype=np.int64)
    out[u > tol] = 1
    out[u < -tol] = -1
    return out


def region(u, tol: float = 0.0) -> np.ndarray:
    """Which of the 7 regions of :data:`REGIONS` each point is in (Chang fig. 5.3): an int array.

    The three lines of the edges cut the plane into the triangle (0, all u_i >= 0), three
    regions beyond an edge (1–3: only the coordinate of the opposite vertex is negative) and
    three beyond a vertex (4–6: only that vertex's coordinate is positive); all three negative
    is impossible since they sum to 1. A coordinate with |u_i| <= tol counts as 0, and 0
    counts as positive: each region is closed on the side of the triangle, so every point
    gets exactly one region and the closed triangle is region 0. ``u`` has shape ``(..., 3)``,
    the result ``(...)``.

    >>> region([[1/3, 1/3, 1/3], [-1, 1, 1], [2, -0.5, -0.5], [0, 0, 1]]).tolist()
    [0, 1, 4, 0]
    """
    s = signs(u, tol) >= 0  # True: on the side of the triangle (or on the line)
    out = _REGION_OF_CODE[s[..., 0] * 4 + s[..., 1] * 2 + s[..., 2] * 1]
    if np.any(out < 0):  # only if the coordinates do not sum to 1 (refused above)
        raise ValueError("u has a point with all three coordinates negative: they cannot sum to 1")
    return out


# ---------------------------------------------------------------------------------------------
# Change of the coordinate triangle (C5.1 (8), (9))
# ---------------------------------------------------------------------------------------------


def _vertex_coordinates(q, name: str = "q") -> np.ndarray:
    """The coordinates of Q1, Q2, Q3 w.r.t. the old triangle, rows of a (3, 3) array; Q not degenerate."""
    q = _validate.area_coordinates(q, name)
    if q.shape != (3, 3):
        raise ValueError(
            f"{name} must hold the area coordinates of the three vertices Q1, Q2, Q3 of the new "
            f"triangle, one per row: shape (3, 3); got shape {q.shape}"
        )
    # (u1, u2) are Cartesian coordinates w.r.t. the right triangle (1,0), (0,1), (0,0): an
    # affine image of the old triangle, where the degeneracy test of _validate.triangle applies
    try:
        _validate.triangle(q[:, :2], name)
    except ValueError:
        rows = [[str(x) if _is_exact(q) else float(x) for x in row] for row in q]
        raise ValueError(
            f"{name} (the new triangle) is degenerate: its vertices are collinear or nearly so, so "
            f"it is no coordinate triangle; got the area coordinates {rows}"
        ) from None
    return q


def change_triangle(v, q) -> np.ndarray:
    """Old coordinates ``u`` of points with coordinates ``v`` w.r.t. a new triangle Q (Chang (8), (9)).

    Row i of ``q`` (shape (3, 3)) holds the coordinates ``(u_1^i, u_2^i, u_3^i)`` of the new
    vertex Q_i w.r.t. the old triangle T; then ``P = sum_i v_i Q_i`` and
    ``u_j = sum_i u_j^i v_i`` (8), i.e. ``u = v @ q`` (the matrix form (9)). ``v`` has shape
    ``(..., 3)``. Exact for Fractions. The new triangle must not be degenerate.

    >>> q = [[1/4, 1/4, 1/2], [0, 1, 0], [0, 0, 1]]      # Q = P T2 T3, P = (1/4, 1/4, 1/2)
    >>> change_triangle([1/2, 1/4, 1/4], q).tolist()
    [0.125, 0.375, 0.5]
    """
    q = _vertex_coordinates(q)
    v = _validate.area_coordinates(v, "v")
    exact = _is_exact(q) and _is_exact(v)
    if not exact:
        q, v = q.astype(float), v.astype(float)
    _validate.result_size(v.size, "v", what="coordinates")
    return v @ q


def relative_coordinates(u, q) -> np.ndarray:
    """Coordinates ``v`` w.r.t. a new triangle Q of points with old coordinates ``u``: the inverse of (8).

    ``q`` is as in :func:`change_triangle`. By Cramer's rule on ``u = v @ q``, v_i is again a
    ratio of signed areas, ``[P Q_j Q_k] / [Q_i Q_j Q_k]``, with the areas measured in old
    area coordinates (determinants of rows of coordinates). Exact for Fractions.

    >>> q = [[1/4, 1/4, 1/2], [0, 1, 0], [0, 0, 1]]
    >>> relative_coordinates([0.125, 0.375, 0.5], q).tolist()
    [0.5, 0.25, 0.25]
    """
    q = _vertex_coordinates(q)
    u = _validate.area_coordinates(u)
    exact = _is_exact(q) and _is_exact(u)
    if not exact:
        q, u = q.astype(float), u.astype(float)
    _validate.result_size(u.size, "u", what="coordinates")

    def det(a, b, c):  # rows of coordinates (..., 3): the triple product
        return (
            a[..., 0] * (b[..., 1] * c[..., 2] - b[..., 2] * c[..., 1])
            - a[..., 1] * (b[..., 0] * c[..., 2] - b[..., 2] * c[..., 0])
            + a[..., 2] * (b[..., 0] * c[..., 1] - b[..., 1] * c[..., 0])
        )

    out = np.empty(u.shape, dtype=u.dtype)
    with np.errstate(over="ignore", invalid="ignore"):
        for i in range(3):
            j, k = (i + 1) % 3, (i + 2) % 3
            out[..., i] = det(u, q[j], q[k]) / det(q[i], q[j], q[k])
    if not exact and not np.all(np.isfinite(out)):
        raise ValueError("u is too far from the new triangle: the coordinates overflow")
    return out
