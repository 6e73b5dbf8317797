"""Copositive matrices and quadratic patches on a simplex (Chang, Chapter 7, §§2-3).

A real symmetric n x n matrix K is **copositive** if ``x^T K x >= 0`` for every x >= 0 (every
x with non-negative entries), and **strictly copositive** if ``x^T K x > 0`` for every x >= 0,
x != 0. Since the form is homogeneous it is enough to look at the points of the simplex
``x >= 0, x_1 + ... + x_n = 1``, and there ``x^T K x`` is a quadratic Bézier patch: its B-net
on the (n-1)-simplex has the coefficient ``K[i, j]`` at the node ``(e_i + e_j) / 2``
(Micchelli & Pinkus 1989; for n = 3 the triangular patch with matrix K of Chang (14), see
:func:`to_bnet`). So K is copositive iff that patch is non-negative (C7.3, C7.4).

What is here
------------
* :func:`value`, :func:`to_bnet`, :func:`from_bnet`, :func:`bnet_indices` - the form and its net;
* :func:`copositive_2x2` - the 2 x 2 criterion (Chang's Theorem 2.1 in matrix language);
* :func:`hadeler` - Hadeler's 3 x 3 criterion (C7.T7.2): conditions I and (IIa or IIb), each
  reported;
* :func:`reduction_step` - one step of the reduction of Li & Feng (1993) and Andersson, Chang &
  Elfving (1995), Chang (16)-(27): an n x n matrix is copositive iff a00 >= 0, the (n-1) x (n-1)
  block A is copositive, and ``Z^T B Z`` is copositive for the matrices Z of a triangulation of
  the region where the plane ``phi = a01 u1 + ... `` is negative; for n = 4 these are Chang's cases
  1°-4° and the matrices B (24) and Z (27);
* :func:`decide`, :func:`is_copositive` - the decision for any n, with a witness x >= 0,
  ``x^T K x < 0`` when K is not copositive.

Exactness
---------
Every decision is exact: integers and Fractions are used as they are, and a float is taken as
the binary rational it is (``Fraction(0.1)``), so a float matrix is decided exactly *as given*
(a matrix that is copositive only up to rounding may well be reported as not copositive, with
a witness whose value is tiny). Witnesses are points of the simplex as Fractions; their value
``x^T K x`` is given exactly. Inside, the matrix is scaled by the common denominator of its
entries (a positive factor, which changes nothing) and all arithmetic is on Python integers.

Cost as n grows
---------------
Copositivity is co-NP-complete (Murty & Kabadi 1987): no method is known that is polynomial in
n, and both methods here are exponential.

* ``method="supports"`` (the default) tries the principal submatrices K_SS, smallest first: K is
  copositive iff none of them has ``K_SS y = (1, ..., 1)`` with y < 0 (see :func:`decide`). At most
  2^n - 1 linear systems of size |S|, solved exactly by fraction-free elimination: about
  ``2^n n^3 / 8`` integer operations, a few milliseconds for n = 6 and well under a second for
  n = 10 (``benchmarks/bench_copositive.py``). Submatrices that cannot give such a y (a row with no
  negative entry, or negative entries that do not connect S) are skipped without solving, and a
  non-copositive K usually stops at a small S.
* ``method="reduction"`` is Chang's reduction applied recursively, down to Hadeler's criterion
  for 3 x 3 and the 2 x 2 criterion. A step on an n x n matrix whose pivot row has p positive
  and q negative off-diagonal entries creates ``1 + C(p + q - 1, p)`` matrices of order n - 1
  (two for Chang's example), and their entries grow (B = a00 A - v v^T squares them): readable,
  fast for n <= 6, but the number of sub-matrices can grow like a product of binomials; it is
  capped (a ``ValueError`` says so) and meant for the chapter's sizes.

>>> from cagd import copositive
>>> K = [[2, -2, -1, 2], [-2, 3, 2, -3], [-1, 2, 1, 1], [2, -3, 1, 4]]   # Chang's example
>>> copositive.decide(K).status
'copositive'
>>> r = copositive.decide([[1, -3, 0], [-3, 1, 0], [0, 0, 1]])
>>> r.status, [str(x) for x in r.witness], str(r.value)
('not copositive', ['1/2', '1/2', '0'], '-1')
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass, field
from fractions import Fraction

import numpy as np

from . import _exact, _validate

__all__ = [
    "value",
    "bnet_indices",
    "to_bnet",
    "from_bnet",
    "copositive_2x2",
    "HadelerResult",
    "hadeler",
    "ReductionStep",
    "reduction_step",
    "CopositivityResult",
    "decide",
    "is_copositive",
]

#: ``decide(method="supports")``: a cap on sum_S |S|^3 over the principal submatrices (n = 13).
_SUPPORTS_WORK_LIMIT = _validate.EXACT_WORK_LIMIT
#: ``decide(method="reduction")``: at most this many sub-matrices are decided (a few seconds).
_REDUCTION_NODE_LIMIT = 20_000

METHODS = ("supports", "reduction")


# ---------------------------------------------------------------------------------------------
# Exact numbers
# ---------------------------------------------------------------------------------------------


def _matrix(K, name: str = "K", *, size: int | None = None) -> tuple[list[list[Fraction]], bool]:
    """The checked symmetric matrix as rows of Fractions, and whether the input was floats."""
    arr = _validate.symmetric_matrix(K, name, size=size)
    return [[_exact.fraction(v) for v in row] for row in arr.tolist()], arr.dtype != object


def _integers(F: list[list[Fraction]]) -> list[list[int]]:
    """The matrix times the common denominator of its entries: integers, the same copositivity."""
    q = math.lcm(*(x.denominator for row in F for x in row))
    return [[int(x * q) for x in row] for row in F]


def _exact_out(x: Fraction):
    """An exact result: an int when it is a whole number (as for integer input), else the Fraction."""
    return int(x) if x.denominator == 1 else x


def _as_array(rows, exact: bool) -> np.ndarray:
    """Nested lists of Fractions as an object array of exact numbers (see _exact_out) or floats."""
    if not exact:
        return np.array(rows, dtype=float)
    arr = np.empty(np.shape(rows), dtype=object)
    for index in np.ndindex(arr.shape):
        v = rows
        for i in index:
            v = v[i]
        arr[index] = _exact_out(Fraction(v))
    return arr


def _fractions_vector(values) -> np.ndarray:
    out = np.empty(len(values), dtype=object)
    out[:] = [Fraction(v) for v in values]
    return out


def _form(N, x) -> Fraction:
    """x^T N x for rows N and a vector x of exact numbers."""
    n = len(x)
    return sum((x[i] * N[i][j] * x[j] for i in range(n) for j in range(n) if x[i] and x[j]), Fraction(0))


# ---------------------------------------------------------------------------------------------
# The form and its B-net on the simplex (Micchelli & Pinkus)
# ---------------------------------------------------------------------------------------------


def value(K, x):
    """``x^T K x``, exactly: a Fraction for exact K and x, else the correctly rounded float.

    >>> value([[1, -1], [-1, 1]], [1, 1])
    Fraction(0, 1)
    """
    F, float_input = _matrix(K)
    v = _validate.finite_array(_exact.exact_integers(x), "x", allow_object=True)
    if v.shape != (len(F),):
        raise ValueError(f"x must be a vector of {len(F)} numbers (K is {len(F)} x {len(F)}); got shape {v.shape}")
    result = _form(F, [_exact.fraction(t) for t in v.tolist()])
    if float_input or v.dtype != object:
        return _validate.finite_result("K, x", lambda: np.float64(_exact.to_float(result))).item()
    return result


def bnet_indices(n: int) -> np.ndarray:
    """The multi-indices alpha (|alpha| = 2) of a quadratic B-net on the (n-1)-simplex, in storage order.

    Chang's order extended: the first exponent descending, then the second, ...; the entry for
    ``e_i + e_j`` (i <= j) holds K[i, j], so the net lists the upper triangle of K row by row.

    >>> bnet_indices(3).tolist()
    [[2, 0, 0], [1, 1, 0], [1, 0, 1], [0, 2, 0], [0, 1, 1], [0, 0, 2]]
    """
    n = _validate.nonnegative_int(n, "n")
    if n == 0:
        raise ValueError("n must be at least 1 (the simplex of a 1 x 1 matrix is a point); got 0")
    _validate.result_size(n * n * (n + 1) // 2, "n", what="indices")
    out = np.zeros((n * (n + 1) // 2, n), dtype=np.int64)
    for row, (i, j) in enumerate((i, j) for i in range(n) for j in range(i, n)):
        out[row, i] += 1
        out[row, j] += 1
    return out


def to_bnet(K) -> np.ndarray:
    """The B-net of the quadratic patch ``x^T K x`` on the (n-1)-simplex (Micchelli & Pinkus 1989).

    With the Bernstein basis ``B_(2 e_i) = x_i^2`` and ``B_(e_i + e_j) = 2 x_i x_j`` the
    coefficient at ``e_i + e_j`` is K[i, j]; the order is that of :func:`bnet_indices`. For n = 3
    it is a B-net of :mod:`cagd.triangular` and :func:`cagd.triangular.quadratic_form` is the
    inverse map. Integers and Fractions give an object array (exact), floats a float array.

    >>> to_bnet([[1, 2, 3], [2, 4, 5], [3, 5, 6]]).tolist()
    [1, 2, 3, 4, 5, 6]
    """
    arr = _validate.symmetric_matrix(K, "K")
    n = arr.shape[0]
    return arr[np.triu_indices(n)].copy()


def from_bnet(net) -> np.ndarray:
    """The symmetric matrix of a quadratic B-net on a simplex: the inverse of :func:`to_bnet`.

    ``net`` holds n(n+1)/2 coefficients (1, 3, 6, 10, ...) for the (n-1)-simplex. Integers and
    Fractions stay exact (an object array), floats give a float array.

    >>> from_bnet([1, 2, 3, 4, 5, 6]).tolist()
    [[1, 2, 3], [2, 4, 5], [3, 5, 6]]
    """
    b = _validate.finite_array(_exact.exact_integers(net), "net", allow_object=True)
    if b.ndim != 1:
        raise ValueError(f"net must be a scalar quadratic B-net, shape (n(n+1)/2,); got an array of shape {b.shape}")
    length = b.shape[0]
    n = (math.isqrt(8 * length + 1) - 1) // 2
    if length == 0 or n * (n + 1) // 2 != length:
        raise ValueError(
            "net must hold n(n+1)/2 coefficients for a quadratic on the (n-1)-simplex (1, 3, 6, 10, "
            f"15, ...); got {length}, which fits no n"
        )
    out = np.empty((n, n), dtype=b.dtype)
    rows, cols = np.triu_indices(n)
    out[rows, cols] = b
    out[cols, rows] = b
    return out


# ---------------------------------------------------------------------------------------------
# 2 x 2 and 3 x 3 (C7.3, C7.T7.2)
# ---------------------------------------------------------------------------------------------


def copositive_2x2(K) -> bool:
    """The 2 x 2 criterion: ``a11 >= 0, a22 >= 0, a12 + sqrt(a11 a22) >= 0`` (Chang C7.3).

    It is Chang's Theorem 2.1 for the quadratic ``(a11, a12, a22)`` in Bernstein form: the form
    on the segment x1 + x2 = 1 is ``a11 (1 - t)^2 + 2 a12 t (1 - t) + a22 t^2``. Exact.

    >>> copositive_2x2([[1, -1], [-1, 1]]), copositive_2x2([[1, -2], [-2, 3]])
    (True, False)
    """
    (a11, a12), (_, a22) = _matrix(K, size=2)[0]
    return bool(a11 >= 0 and a22 >= 0 and _exact.plus_sqrt_sign(a12, a11 * a22) >= 0)


@dataclass(frozen=True)
class HadelerResult:
    """Hadeler's criterion (C7.T7.2) for ``K = [[A, c, b], [c, B, a], [b, a, C]]`` (Chang (11)).

    ``condition_I_parts`` are the six inequalities of I in the order ``A >= 0, B >= 0, C >= 0,
    a + sqrt(BC) >= 0, b + sqrt(CA) >= 0, c + sqrt(AB) >= 0`` (they say that the three boundary
    curves of the patch are non-negative, Chang (10)); ``condition_IIa`` is
    ``sqrt(ABC) + a sqrt(A) + b sqrt(B) + c sqrt(C) >= 0`` (``None`` when A, B or C < 0, where it
    has no meaning); ``condition_IIb`` is ``det K >= 0``. K is copositive iff I holds and IIa or
    IIb does. All are decided exactly; ``determinant`` is exact for exact K (a float for float K)
    and ``IIa_value`` is a float (both +-inf beyond the float range).
    """

    condition_I_parts: tuple[bool, bool, bool, bool, bool, bool]
    condition_IIa: bool | None
    condition_IIb: bool
    determinant: object
    IIa_value: float | None

    @property
    def condition_I(self) -> bool:
        return all(self.condition_I_parts)

    @property
    def copositive(self) -> bool:
        return self.condition_I and (bool(self.condition_IIa) or self.condition_IIb)

    NAMES_I = ("A >= 0", "B >= 0", "C >= 0", "a + sqrt(BC) >= 0", "b + sqrt(CA) >= 0", "c + sqrt(AB) >= 0")


def _hadeler(F) -> HadelerResult:
    (A, c, b), (_, B, a), (_, _, C) = F
    parts = (A >= 0, B >= 0, C >= 0,  # a square root of a negative number: the condition fails
             B >= 0 and C >= 0 and _exact.plus_sqrt_sign(a, B * C) >= 0,
             C >= 0 and A >= 0 and _exact.plus_sqrt_sign(b, C * A) >= 0,
             A >= 0 and B >= 0 and _exact.plus_sqrt_sign(c, A * B) >= 0)
    det = _exact.det3_symmetric(F)
    if A >= 0 and B >= 0 and C >= 0:
        sign = _exact.sign_of_radicals([(Fraction(1), A * B * C), (a, A), (b, B), (c, C)])
        # IIa is homogeneous of degree 3/2: evaluate it on K / s (entries <= 1), then scale back
        s = max(abs(x) for x in (A, B, C, a, b, c)) or Fraction(1)
        A1, B1, C1, a1, b1, c1 = (_exact.to_float(x / s) for x in (A, B, C, a, b, c))
        scaled = math.sqrt(A1 * B1 * C1) + a1 * math.sqrt(A1) + b1 * math.sqrt(B1) + c1 * math.sqrt(C1)
        root = math.sqrt(_exact.to_float(s))
        iia_value = scaled * root * root * root if scaled else 0.0  # (a product overflows to inf, ** raises)
        iia = sign >= 0
    else:
        iia, iia_value = None, None
    return HadelerResult(tuple(bool(p) for p in parts), iia, bool(det >= 0), det, iia_value)


def hadeler(K) -> HadelerResult:
    """Hadeler's criterion (Hadeler 1983; Chang's Theorem 7.2, C7.T7.2) for a 3 x 3 matrix.

    With Chang's names ``K = [[A, c, b], [c, B, a], [b, a, C]]`` (so A, B, C sit at the corners of
    the triangular patch and c, b, a at the midpoints of the edges T1T2, T1T3, T2T3), K is
    copositive iff

    * I: ``A, B, C >= 0`` and ``a + sqrt(BC) >= 0, b + sqrt(CA) >= 0, c + sqrt(AB) >= 0``, and
    * IIa: ``sqrt(ABC) + a sqrt(A) + b sqrt(B) + c sqrt(C) >= 0`` or IIb: ``det K >= 0``.

    Every condition is reported (:class:`HadelerResult`), decided exactly (the sign of a sum of
    square roots of rationals is found by squaring, never in floats).

    >>> r = hadeler([[3, 2, -2], [2, 1, -1], [-2, -1, 2]])     # A of Chang's 4 x 4 example
    >>> r.condition_I, r.condition_IIa, r.condition_IIb, r.copositive
    (True, True, False, True)
    """
    F, float_input = _matrix(K, size=3)
    r = _hadeler(F)
    det = _exact.to_float(r.determinant) if float_input else _exact_out(r.determinant)
    return HadelerResult(r.condition_I_parts, r.condition_IIa, r.condition_IIb, det, r.IIa_value)


# ---------------------------------------------------------------------------------------------
# The reduction (C7.4): one step, exposed for a figure
# ---------------------------------------------------------------------------------------------


def _pieces(v) -> list[tuple[list[list[int]], list[str]]]:
    """The simplicial cones of ``{u >= 0 : phi(u) = v . u <= 0}`` for an integer vector v.

    Returns a list of (columns, labels): each piece is spanned by m = len(v) vectors (the columns
    of Z) named ``T<j>`` (the vertex e_j, 1-based as in Chang) or ``Q<i><j>`` (the zero of phi on
    the edge T_i T_j, the vector ``v_i e_j - v_j e_i`` with v_i > 0 > v_j). With P the positive and
    N the negative entries of v, the cone is linearly the cone over the product of simplices
    Delta_N x Delta_(P + apex) (the apex stands for the vertices e_j themselves): its staircase
    triangulation has one piece per monotone lattice path, C(|P| + |N| - 1, |P|) of them. The
    vertices e_i with v_i = 0 are joined to every piece. Columns are ordered by the vertex index
    they belong to, so Chang's case 2° gives his Z (27).
    """
    m = len(v)
    pos = [i for i in range(m) if v[i] > 0]
    neg = [j for j in range(m) if v[j] < 0]
    zero = [i for i in range(m) if v[i] == 0]
    if not neg:
        return []
    p, q = len(pos), len(neg)

    def ray(a, b):
        j = neg[a]
        col = [0] * m
        if b == p:  # the apex: the vertex e_j
            col[j] = 1
            return (j, j), col, f"T{j + 1}"
        i = pos[b]
        col[i], col[j] = -v[j], v[i]
        return (i, j), col, f"Q{min(i, j) + 1}{max(i, j) + 1}"

    pieces = []
    for downs in itertools.combinations(range(p + q - 1), q - 1):  # which steps of the path go down
        a = b = 0
        path = [ray(a, b)]
        for step in range(p + q - 1):
            if step in downs:
                a += 1
            else:
                b += 1
            path.append(ray(a, b))
        for i in zero:
            col = [0] * m
            col[i] = 1
            path.append(((i, i), col, f"T{i + 1}"))
        path.sort(key=lambda r: r[0])
        columns = [r[1] for r in path]
        Z = [[columns[c][r] for c in range(m)] for r in range(m)]  # the rays are the columns
        pieces.append((Z, [r[2] for r in path]))
    return pieces


def _transform(B, Z):
    """Z^T B Z for lists of lists (exact)."""
    m = len(Z[0])
    BZ = [[sum(B[r][k] * Z[k][c] for k in range(len(B)) if Z[k][c]) for c in range(m)] for r in range(len(B))]
    return [[sum(Z[k][r] * BZ[k][c] for k in range(len(B)) if Z[k][r]) for c in range(m)] for r in range(m)]


def _case(negatives: int, m: int) -> int:
    """Chang's case for n = 4 (1° none, 2° one, 3° two, 4° all of a01, a02, a03 negative), for any n."""
    if negatives == 0:
        return 1
    if negatives == m:
        return 4
    return 2 if negatives == 1 else 3


@dataclass(frozen=True)
class ReductionStep:
    """One step of the reduction of :func:`reduction_step`, with every intermediate matrix.

    ``order`` lists the indices of K in the order of ``matrix`` (= A0: the pivot swapped with the
    first row and column); ``a00``, ``row = (a01, ..., a0m)`` and ``A`` are the blocks of A0;
    ``case`` is Chang's 1°-4° (1: no a0i < 0, 2: one, 3: more but not all, 4: all; exactly his
    cases for n = 4); ``negative`` the 1-based indices i with a0i < 0; ``B = a00 A - row^T row``
    (24); ``Z`` the matrices (27) of the pieces of the region phi <= 0, with ``labels`` naming
    their columns (``T2``, ``Q12`` ...) and ``pieces`` the matrices Z^T B Z. A0 (and so K) is
    copositive iff a00 >= 0, A is copositive and every matrix of ``pieces`` is copositive.
    Exact numbers for exact K (object arrays), floats for float K.
    """

    order: tuple[int, ...]
    matrix: np.ndarray
    a00: object
    row: np.ndarray
    A: np.ndarray
    case: int
    negative: tuple[int, ...]
    B: np.ndarray
    Z: tuple[np.ndarray, ...]
    labels: tuple[tuple[str, ...], ...]
    pieces: tuple[np.ndarray, ...]

    @property
    def matrices(self) -> tuple[np.ndarray, ...]:
        """The (n-1) x (n-1) matrices that must all be copositive (with a00 >= 0): A, then the pieces."""
        return (self.A,) + self.pieces


def _pivot_cost(F, r) -> tuple:
    """How many matrices a step on pivot r makes (fewer is better), then a larger a_rr."""
    off = [F[r][c] for c in range(len(F)) if c != r]
    p, q = sum(1 for x in off if x > 0), sum(1 for x in off if x < 0)
    return (math.comb(p + q - 1, p) if q else 0, -F[r][r], r)


def _swap_order(n: int, pivot: int) -> list[int]:
    order = list(range(n))
    order[0], order[pivot] = order[pivot], order[0]
    return order


def _step(F, pivot):
    """(order, A0, a00, v, A, B, pieces as (Z, labels, Z^T B Z)) for rows F of exact numbers."""
    order = _swap_order(len(F), pivot)
    A0 = [[F[r][c] for c in order] for r in order]
    a00, v = A0[0][0], A0[0][1:]
    A = [row[1:] for row in A0[1:]]
    B = [[a00 * A[r][c] - v[r] * v[c] for c in range(len(v))] for r in range(len(v))]
    pieces = [(Z, labels, _transform(B, Z)) for Z, labels in _pieces(v)]
    return order, A0, a00, v, A, B, pieces


def reduction_step(K, pivot: int | None = None) -> ReductionStep:
    """One step of Chang's reduction of an n x n copositivity question to order n - 1 (C7.4, n >= 2).

    Swap row and column ``pivot`` with the first (Chang swaps the 1st and 4th of his example,
    whose 4th row has only one negative entry) to get ``A0 = [[a00, v], [v^T, A]]``, v = (a01, ...,
    a0m). On the segment from the vertex T0 of the simplex to a point u of the opposite face the
    form is ``a00 (1 - t)^2 + 2 phi(u) t (1 - t) + u^T A u t^2`` with the plane
    ``phi(u) = v . u`` (20), (22), so by Theorem 2.1 A0 is copositive iff a00 >= 0, A is
    copositive and ``sqrt(a00 u^T A u) + phi(u) >= 0`` (21). That holds by itself where phi >= 0;
    where phi < 0 it says ``u^T B u >= 0`` with ``B = a00 A - v^T v`` (23), (24). The region
    phi <= 0 of the face is cut into simplices; on a simplex with vertices the columns of Z,
    ``u = Z D w`` with D > 0 diagonal and w in the simplex, so the condition is that ``Z^T B Z`` is
    copositive (26), (27). Chang's cases for n = 4, by the signs of a01, a02, a03: 1° none negative,
    phi >= 0, no piece; 2° one, a01 < 0: one triangle T1 Q2 Q3 and his Z (27); 3° two: the
    quadrilateral Q2 T2 T3 Q3, two triangles; 4° all: the whole face, Z = I, the piece is B.

    ``pivot=None`` picks the row giving the fewest pieces (ties: the larger diagonal entry, then
    the first). See :class:`ReductionStep` for what is returned.

    >>> step = reduction_step([[2, -2, -1, 2], [-2, 3, 2, -3], [-1, 2, 1, 1], [2, -3, 1, 4]])
    >>> step.order, step.case, step.B.tolist(), step.Z[0].tolist()
    ((3, 1, 2, 0), 2, [[3, 11, -2], [11, 3, -6], [-2, -6, 4]], [[1, 1, 2], [0, 3, 0], [0, 0, 3]])
    >>> step.pieces[0].tolist()
    [[3, 36, 0], [36, 96, 12], [0, 12, 24]]
    """
    F, float_input = _matrix(K)
    n = len(F)
    if n < 2:
        raise ValueError(f"K must be at least 2 x 2 for a reduction step (order n - 1 >= 1); got {n} x {n}")
    if pivot is None:
        pivot = min(range(n), key=lambda r: _pivot_cost(F, r))
    else:
        pivot = _validate.nonnegative_int(pivot, "pivot")
        if pivot >= n:
            raise ValueError(f"pivot must be a row index 0..{n - 1} of K; got {pivot}")
    order, A0, a00, v, A, B, pieces = _step(F, pivot)
    exact = not float_input
    negative = tuple(i + 1 for i, x in enumerate(v) if x < 0)
    return ReductionStep(
        order=tuple(order),
        matrix=_as_array(A0, exact),
        a00=_exact_out(a00) if exact else float(a00),
        row=_as_array(v, exact),
        A=_as_array(A, exact),
        case=_case(len(negative), len(v)),
        negative=negative,
        B=_as_array(B, exact),
        Z=tuple(_as_array([[Fraction(x) for x in r] for r in Z], exact) for Z, _, _ in pieces),
        labels=tuple(tuple(labels) for _, labels, _ in pieces),
        pieces=tuple(_as_array(P, exact) for _, _, P in pieces),
    )


# ---------------------------------------------------------------------------------------------
# The decision for any n
# ---------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class CopositivityResult:
    """The answer of :func:`decide`.

    ``status`` is ``'copositive'`` or ``'not copositive'`` (with ``strict=True``: ``'strictly
    copositive'`` or ``'not strictly copositive'``). ``witness`` is a point x of the simplex (x >= 0,
    sum 1, Fractions) with ``value = x^T K x < 0`` (``<= 0`` for the strict question), exact, or
    None. ``reason`` says in words what decided; ``examined`` counts the linear systems solved
    (``'supports'``) or the matrices decided (``'reduction'``).
    """

    status: str
    witness: np.ndarray | None
    value: Fraction | None
    method: str
    reason: str
    examined: int = 0
    strict: bool = False
    support: tuple[int, ...] = field(default=())

    @property
    def copositive(self) -> bool:
        return not self.status.startswith("not")


def _normalized(x) -> np.ndarray:
    total = sum(Fraction(t) for t in x)
    return _fractions_vector([Fraction(t) / total for t in x])


def _precheck(N):
    """(copositive?, witness, reason) from the diagonal, the 2 x 2 minors and the signs; or None."""
    n = len(N)
    for i in range(n):
        if N[i][i] < 0:
            x = [0] * n
            x[i] = 1
            return False, x, f"K[{i}, {i}] < 0"
    for i in range(n):
        for j in range(i + 1, n):
            a, b, c = N[i][i], N[i][j], N[j][j]
            if b < 0 and b * b > a * c:  # the 2 x 2 criterion fails: the minimum of the edge
                x = [0] * n
                x[i], x[j] = c - b, a - b
                return False, x, f"K[{i}, {j}] < -sqrt(K[{i}, {i}] K[{j}, {j}]) (the 2 x 2 criterion)"
    if all(x >= 0 for row in N for x in row):
        return True, None, "no entry of K is negative"
    if n <= 2:
        return True, None, "the 2 x 2 criterion holds"
    return None


def _solve_ones(N, S):
    """Fraction-free Gauss-Jordan on [K_SS | 1]: (d, numerators) with y = numerators / d, or None.

    Each step replaces row r by ``(pivot * row_r - row_r[c] * row_c) / previous pivot`` for every
    row r != c; the division is exact (Bareiss), all numbers stay integers, and at the end the
    matrix is [d I | d y] with d = +-det K_SS.
    """
    k = len(S)
    M = [[N[r][c] for c in S] + [1] for r in S]
    previous = 1
    for c in range(k):
        p = next((r for r in range(c, k) if M[r][c] != 0), None)
        if p is None:
            return None  # singular
        if p != c:
            M[c], M[p] = M[p], M[c]
        pivot_row = M[c]
        pivot = pivot_row[c]
        for r in range(k):
            if r != c:
                row = M[r]
                f = row[c]
                # columns < c hold d I already (only the diagonal, never read again): skip them
                row[c:] = [(pivot * x - f * y) // previous for x, y in zip(row[c:], pivot_row[c:])]
        previous = pivot
    return previous, [M[r][k] for r in range(k)]


def _connected(mask: int, neighbours: list[int]) -> bool:
    """Whether the graph of negative entries, restricted to the set ``mask``, is connected."""
    start = mask & -mask
    seen, frontier = start, start
    while frontier:
        low = frontier & -frontier
        frontier ^= low
        new = neighbours[low.bit_length() - 1] & mask & ~seen
        seen |= new
        frontier |= new
    return seen == mask


def _supports(N):
    """(copositive, witness, reason, examined, support) by the principal submatrices (see decide)."""
    n = len(N)
    pre = _precheck(N)
    if pre is not None:
        ok, x, reason = pre
        return ok, x, reason, 0, tuple(i for i in range(n) if x and x[i])
    neighbours = [sum(1 << j for j in range(n) if j != i and N[i][j] < 0) for i in range(n)]
    examined = 0
    for size in range(3, n + 1):
        for S in itertools.combinations(range(n), size):
            mask = sum(1 << i for i in S)
            if any(not neighbours[i] & mask for i in S) or not _connected(mask, neighbours):
                continue
            examined += 1
            solved = _solve_ones(N, S)
            if solved is None:
                continue
            d, numerators = solved
            if all(t * d < 0 for t in numerators):
                x = [0] * n
                sign = 1 if d > 0 else -1
                for i, t in zip(S, numerators):
                    x[i] = -t * sign
                return False, x, f"K_SS y = (1, ..., 1) has a solution y < 0 for S = {set(S)}", examined, S
    return True, None, "no principal submatrix K_SS has K_SS y = (1, ..., 1) with y < 0", examined, ()


class _Budget:
    def __init__(self, limit: int):
        self.limit, self.count = limit, 0

    def spend(self) -> None:
        self.count += 1
        if self.count > self.limit:
            raise ValueError(
                f"decide(K, method='reduction') needs more than {self.limit} sub-matrices (a few "
                "seconds); use method='supports'"
            )


def _lift(a00, v, A, u):
    """A point (s, u) of the segment from T0 where the form of A0 is negative, from u with u^T B u < 0.

    The form there is ``a00 s^2 + 2 phi s + Q`` (phi = v.u < 0, Q = u^T A u >= 0): its minimum over
    s >= 0 is at s = -phi / a00, with value ``(u^T B u) / a00 < 0`` (for a00 = 0 any large s).
    """
    phi = sum((vi * ui for vi, ui in zip(v, u)), Fraction(0))
    Q = _form(A, u)
    s = -phi / a00 if a00 > 0 else (Q + 1) / -phi
    return [s] + list(u)


def _gcd_scaled(P):
    g = math.gcd(*(int(x) for row in P for x in row))
    return P if g in (0, 1) else [[x // g for x in row] for row in P]


def _reduction(N, budget: _Budget):
    """(copositive, witness) for integer rows N, by Chang's reduction applied recursively."""
    budget.spend()
    n = len(N)
    pre = _precheck(N)
    if pre is not None:
        return pre[0], pre[1]
    if n == 3 and _hadeler([[Fraction(x) for x in row] for row in N]).copositive:
        return True, None
    pivot = min(range(n), key=lambda r: _pivot_cost(N, r))
    order, A0, a00, v, A, B, pieces = _step(N, pivot)
    ok, y = _reduction(A, budget)
    if not ok:
        x = [0] + list(y)
    else:
        x = None
        for Z, _, P in pieces:
            ok, y = _reduction(_gcd_scaled(P), budget)
            if not ok:
                u = [sum(Z[r][c] * Fraction(y[c]) for c in range(len(y))) for r in range(len(Z))]
                x = _lift(a00, v, A, u)
                break
        if x is None:
            return True, None
    out = [0] * n
    for position, index in enumerate(order):
        out[index] = x[position]
    return False, out


def _kernel_witness(N):
    """A point x >= 0 with x^T K x = 0 for a copositive K, or None if K is strictly copositive.

    A zero of the form with the smallest support S satisfies K_SS x_S = 0 (it is a minimum), and
    then the kernel of K_SS is the line through x_S (else moving along the kernel would reach a
    zero with a smaller support): so try every S, smallest first, for a kernel of dimension 1
    spanned by a positive vector. As in :func:`_supports`, S must be linked by negative entries
    (if S = S1 + S2 with K_(S1 S2) >= 0, each part of the form is >= 0, so x restricted to S1 would
    be a zero with a smaller support).
    """
    n = len(N)
    for i in range(n):
        if N[i][i] == 0:
            x = [Fraction(0)] * n
            x[i] = Fraction(1)
            return x, (i,)
    neighbours = [sum(1 << j for j in range(n) if j != i and N[i][j] < 0) for i in range(n)]
    for size in range(2, n + 1):
        for S in itertools.combinations(range(n), size):
            mask = sum(1 << i for i in S)
            if any(not neighbours[i] & mask for i in S) or not _connected(mask, neighbours):
                continue
            kernel = _kernel([[Fraction(N[r][c]) for c in S] for r in S])
            if kernel is not None and (all(t > 0 for t in kernel) or all(t < 0 for t in kernel)):
                x = [Fraction(0)] * n
                for i, t in zip(S, kernel):
                    x[i] = abs(t)
                return x, S
    return None, ()


def _kernel(M):
    """A vector spanning the kernel of M when it has dimension exactly 1, else None (Fractions)."""
    k = len(M)
    R = [row[:] for row in M]
    pivots, r = [], 0
    for c in range(k):
        p = next((i for i in range(r, k) if R[i][c] != 0), None)
        if p is None:
            continue
        R[r], R[p] = R[p], R[r]
        R[r] = [x / R[r][c] for x in R[r]]
        for i in range(k):
            if i != r and R[i][c] != 0:
                f = R[i][c]
                R[i] = [x - f * y for x, y in zip(R[i], R[r])]
        pivots.append(c)
        r += 1
    free = [c for c in range(k) if c not in pivots]
    if len(free) != 1:
        return None
    x = [Fraction(0)] * k
    x[free[0]] = Fraction(1)
    for row, c in enumerate(pivots):
        x[c] = -R[row][free[0]]
    return x


def decide(K, *, method: str = "supports", strict: bool = False) -> CopositivityResult:
    """Decide whether the symmetric matrix K is copositive (C7.3, C7.4), exactly, with a witness if not.

    ``method="supports"`` (default): K is **not** copositive iff some principal submatrix K_SS
    has a solution y < 0 of ``K_SS y = (1, ..., 1)``; then ``x = -y`` (zero off S) is a witness:
    ``K_SS x = -(1, ..., 1)``, so ``x^T K x = -(x_1 + ... + x_n) < 0``. Why the converse holds: if
    the minimum of x^T K x over the simplex is mu < 0, take a minimizer
    x with the smallest support S; by Lagrange ``K_SS x_S = mu (1, ..., 1)``, and K_SS is invertible
    (a kernel vector z would give minimizers x + t z, and one with a smaller support). The subsets
    S are tried smallest first (so the witness has the smallest support possible, and a K_SS
    whose rows are not all linked by negative entries is skipped: it would contain a smaller
    non-copositive block, found before). ``method="reduction"``: Chang's reduction, recursively
    (:func:`reduction_step`, Hadeler for 3 x 3); the witness then comes from the segment of the
    step that fails. See the module docstring for the cost of each.

    ``strict=True`` asks whether K is strictly copositive (x^T K x > 0 for x >= 0, x != 0): a
    copositive K is not strictly copositive iff some K_SS has a kernel of dimension 1 spanned by a
    positive vector, the witness (value 0).

    >>> decide([[1, -1], [-1, 1]]).status, decide([[1, -1], [-1, 1]], strict=True).status
    ('copositive', 'not strictly copositive')
    """
    if method not in METHODS:
        raise ValueError(f"method must be one of {METHODS}; got {method!r}")
    strict = _validate.flag(strict, "strict")
    F, _ = _matrix(K)
    N = _integers(F)
    n = len(N)
    if method == "supports":
        if _precheck(N) is None:  # the cheap answers first; then the cap on the work
            _validate.work(sum(math.comb(n, k) * k**3 for k in range(3, n + 1)), "K",
                           "operations on integers (principal submatrices)", True)
        ok, x, reason, examined, support = _supports(N)
    else:
        budget = _Budget(_REDUCTION_NODE_LIMIT)
        ok, x = _reduction(N, budget)
        examined = budget.count
        reason = "Chang's reduction: every sub-matrix is copositive" if ok else "Chang's reduction finds a negative value"
        support = tuple(i for i in range(n) if x and x[i])
    prefix = "strictly " if strict else ""
    if not ok:
        w = _normalized(x)
        val = _form(F, list(w))
        assert val < 0, "internal error: the witness does not give a negative value"  # noqa: S101
        return CopositivityResult(f"not {prefix}copositive", w, val, method, reason, examined, strict, support)
    if strict:
        _validate.work(sum(math.comb(n, k) * k**3 for k in range(2, n + 1)), "K",
                       "operations on Fractions (kernels of principal submatrices)", True)
        zero, support = _kernel_witness(N)
        if zero is not None:
            w = _normalized(zero)
            return CopositivityResult("not strictly copositive", w, _form(F, list(w)), method,
                                      f"K_SS has a positive kernel vector for S = {set(support)}: a zero of the form",
                                      examined, True, tuple(support))
        reason += "; no principal submatrix has a positive kernel vector"
    return CopositivityResult(f"{prefix}copositive", None, None, method, reason, examined, strict, ())


def is_copositive(K, *, strict: bool = False) -> bool:
    """``decide(K).copositive``: whether x^T K x >= 0 (> 0 with ``strict``) for every x >= 0, x != 0.

    >>> is_copositive([[2, -2, -1, 2], [-2, 3, 2, -3], [-1, 2, 1, 1], [2, -3, 1, 4]])
    True
    """
    return decide(K, strict=strict).copositive
