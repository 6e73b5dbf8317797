"""Positivity of Bézier triangular patches (Chang, Chapter 7, §1).

A patch ``B^n(u) = sum b_ijk B_ijk^n(u)`` (a scalar B-net of :mod:`cagd.triangular`, storage order
b_n00, b_(n-1)10, b_(n-1)01, ...) is **positive** on its triangle T if ``B^n(u) >= 0`` for every
u in T, and **strictly positive** if ``B^n(u) > 0`` (Chang's words, C7.1).

* :func:`net_positive` - all coefficients >= 0 (> 0): sufficient, and necessary only for n <= 1;
* :func:`wang_liu` - the sufficient condition of Wang & Liu (1988) (C7.T7.1), from the AM-GM
  inequality; for n = 2 with a, b, c < 0 it reads A + b + c >= 0, B + c + a >= 0, C + a + b >= 0;
* :func:`quadratic_positivity` - the complete decision for n = 2 (C7.2), with every condition of
  Chang's procedure reported (for a figure that shows each one true or false);
* :func:`certify_positive` - any degree: "positive" with a certificate (a subdivision of T into
  triangles whose nets are >= 0, possibly after degree elevation), "not positive" with a witness
  point where the patch is < 0, or "undecided" within a stated budget.

Everything is decided exactly: integers and Fractions as they are, floats as the binary
rationals they are (``Fraction(0.1)``); a float net is judged as given.

Chang's names for a quadratic net (fig. 7.1)::

              A                    A = b200, B = b020, C = b002   (the corners T1, T2, T3)
            c   b                  c = b110 (edge T1T2), b = b101 (edge T1T3), a = b011 (edge T2T3)
          B   a   C                matrix form (14): u K u^T, K = [[A, c, b], [c, B, a], [b, a, C]]

>>> from cagd import patch_positivity as pp
>>> r = pp.quadratic_positivity([1, -1, -1, 1, -1, 1])   # A = B = C = 1, a = b = c = -1
>>> r.status, r.decided_by
('not positive', 'det K >= 0 (9)')
>>> pp.certify_positive([1, -0.4, -0.4, 1, -0.4, 1]).status
'positive'
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from fractions import Fraction

import numpy as np

from . import _exact, _validate, copositive, triangular

__all__ = [
    "net_positive",
    "WangLiuResult",
    "wang_liu",
    "Condition",
    "QuadraticPositivity",
    "quadratic_positivity",
    "PatchPositivityResult",
    "certify_positive",
]


# ---------------------------------------------------------------------------------------------
# Input
# ---------------------------------------------------------------------------------------------


def _scalar_net(net, name: str = "net") -> tuple[list[Fraction], int, bool]:
    """The checked scalar net as Fractions, its degree, and whether it was given in floats."""
    b = _validate.bnet(_exact.exact_integers(net), name)
    if b.ndim != 1:
        raise ValueError(
            f"{name} must be a scalar B-net, shape (N,) (the heights of a patch z = B^n(u)); got an "
            f"array of shape {b.shape}"
        )
    return [_exact.fraction(v) for v in b.tolist()], _validate.bnet_degree(b.shape[0]), b.dtype != object


def _out(x: Fraction, float_input: bool):
    """A reported value: a float for float input (+-inf beyond the float range), else exact."""
    if float_input:
        return _exact.to_float(x)
    return int(x) if x.denominator == 1 else x


# ---------------------------------------------------------------------------------------------
# C7.1 and the theorem of Wang & Liu (C7.T7.1)
# ---------------------------------------------------------------------------------------------


def net_positive(net, *, strict: bool = False) -> bool:
    """Whether every coefficient is >= 0 (> 0 with ``strict``) - then the patch is positive (C7.1).

    The basis functions are >= 0 on T and sum to 1, so the patch lies between the smallest and
    the largest coefficient. Necessary only for n <= 1 (for n = 1 the patch is the plane through
    the three corner values): ``(1, -0.1, 0, 1, 0, 1)`` is a positive quadratic with a negative
    coefficient.

    >>> net_positive([1, 0, 0, 1, 0, 1]), net_positive([1, 0, 0, 1, 0, 1], strict=True)
    (True, False)
    """
    b, _, _ = _scalar_net(net)
    strict = _validate.flag(strict, "strict")
    return all(x > 0 for x in b) if strict else all(x >= 0 for x in b)


@dataclass(frozen=True)
class WangLiuResult:
    """The three left-hand sides of Wang & Liu's inequalities (1) of Chapter 7, and their verdict.

    ``values[0] = b_n00 + (n-1)! sum_(b_ijk < 0) i / (i! j! k!) b_ijk`` and likewise with j, k for
    the corners T2, T3; ``holds`` is True iff all three are >= 0, and then the patch is positive.
    The values are exact for exact nets, floats (of the exact value) for float nets.
    """

    values: tuple
    holds: bool
    degree: int


def wang_liu(net) -> WangLiuResult:
    """The sufficient condition of Wang & Liu (1988), Chang's Theorem 7.1 (C7.T7.1); needs n >= 1.

    By the AM-GM inequality ``u1^i u2^j u3^k <= (i u1^n + j u2^n + k u3^n) / n`` (Chang (3)), so
    each negative term ``b_ijk B_ijk^n`` is at least ``(n-1)!/(i! j! k!) b_ijk (i u1^n + j u2^n +
    k u3^n)``: the patch is >= ``W1 u1^n + W2 u2^n + W3 u3^n`` with the three sums W of
    :class:`WangLiuResult`, and it is positive if they are >= 0. The weight ``(n-1)! i/(i! j! k!)``
    is the trinomial ``(n-1)!/((i-1)! j! k!)``. Only sufficient: the test is exact arithmetic.

    >>> wang_liu([3, -1, -1, 3, -1, 3]).values        # A + b + c, B + c + a, C + a + b
    (1, 1, 1)
    """
    b, n, float_input = _scalar_net(net)
    if n < 1:
        raise ValueError("net must have degree n >= 1 for the theorem of Wang & Liu (it has (n-1)!); got degree 0")
    fact = math.factorial
    sums = [Fraction(0)] * 3
    for position, (i, j, k) in enumerate(triangular.indices(n).tolist()):
        if b[position] < 0:
            for which, e in enumerate((i, j, k)):
                if e:
                    others = [i, j, k]
                    others[which] -= 1
                    sums[which] += Fraction(fact(n - 1), fact(others[0]) * fact(others[1]) * fact(others[2])) * b[position]
    corners = (b[0], b[triangular.count(n) - n - 1], b[-1])
    values = tuple(c + s for c, s in zip(corners, sums))
    return WangLiuResult(tuple(_out(v, float_input) for v in values), all(v >= 0 for v in values), n)


# ---------------------------------------------------------------------------------------------
# The complete decision for quadratic patches (C7.2)
# ---------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Condition:
    """One inequality of Chang's procedure: its name, whether it holds, and the quantity compared with 0.

    ``value`` is exact (or a float for float input) for a polynomial condition; for one with a
    square root (``a + sqrt(BC) >= 0``) it is the float value, the verdict being exact.
    """

    name: str
    holds: bool
    value: object


@dataclass(frozen=True)
class QuadraticPositivity:
    """The answer of :func:`quadratic_positivity`, with every step of Chang's procedure (C7.2).

    * ``boundary``: the six inequalities (10), ``A >= 0, B >= 0, C >= 0, a + sqrt(BC) >= 0,
      b + sqrt(CA) >= 0, c + sqrt(AB) >= 0`` (``>``, with ``strict``): the boundary curves are
      positive;
    * ``negative``: which of a, b, c are < 0; with at most one of them the patch is positive once
      (10) holds;
    * ``vertex``: 'T1', 'T2' or 'T3', the corner whose two edge coefficients are negative (T1 when
      all three are), and ``corner``: the condition ``Aa - bc >= 0`` written for that corner (``Bb -
      ca`` for T2, ``Cc - ab`` for T3), sufficient there;
    * ``determinant``: ``det K >= 0`` (9) (``> 0`` with ``strict``), needed when the corner condition
      fails; always computed, so a figure can show it.

    ``decided_by`` names the condition that settled the question, ``positive`` is the verdict,
    ``status`` is 'positive' / 'not positive' ('strictly positive' / 'not strictly positive' with
    ``strict``) and ``witness`` is a point (area coordinates, Fractions) where the patch is < 0
    (<= 0 with ``strict``) when it is not, with ``value`` the exact value there.
    """

    positive: bool
    status: str
    decided_by: str
    strict: bool
    coefficients: dict
    boundary: tuple[Condition, ...]
    negative: tuple[str, ...]
    vertex: str | None
    corner: Condition | None
    determinant: Condition
    witness: np.ndarray | None
    value: object


#: (corner, its two edge coefficients, the opposite edge) for T1, T2, T3 in Chang's letters
_CORNERS = (("T1", "A", ("b", "c"), "a"), ("T2", "B", ("c", "a"), "b"), ("T3", "C", ("a", "b"), "c"))


def quadratic_positivity(net, *, strict: bool = False) -> QuadraticPositivity:
    """Chang's complete decision of the positivity of a quadratic patch (C7.2), step by step.

    With Chang's names (module docstring) the procedure is:

    1. the boundary conditions (10) must hold (each boundary curve is a quadratic in Bernstein
       form; Theorem 2.1); if one fails the patch is not positive;
    2. if at most one of a, b, c is negative, the patch is positive;
    3. otherwise take the corner whose two edge coefficients are negative, e.g. b, c < 0 at T1:
       on the segment from T1 to a point (0, u2, u3) the patch is
       ``A (1-t)^2 + 2 (b u3 + c u2) t (1-t) + (B u2^2 + 2 a u2 u3 + C u3^2) t^2`` (4), and the
       question becomes the positivity of ``(AB - c^2) u2^2 + 2 (Aa - bc) u2 u3 + (AC - b^2) u3^2``
       (6): if ``Aa - bc >= 0`` the patch is positive, else it is positive iff ``det K >= 0`` (9).

    ``strict=True`` decides strict positivity: the same steps with ``>`` in (10) and (9) (the
    corner condition stays ``>= 0``). Exact (see the module docstring); for a figure every
    condition is evaluated, also those the procedure did not need.

    >>> r = quadratic_positivity([4, -1, -3, 1, 1, 3])     # A=4, c=-1, b=-3, B=1, a=1, C=3
    >>> r.positive, r.decided_by, r.vertex, r.corner.name
    (True, 'Aa - bc >= 0', 'T1', 'Aa - bc >= 0')
    """
    b, n, float_input = _scalar_net(net)
    strict = _validate.flag(strict, "strict")
    if n != 2:
        raise ValueError(f"net must be quadratic, degree n = 2 (6 coefficients), for Chang's decision (C7.2); got degree {n}")
    A, c, bb, B, a, C = b
    names = {"A": A, "B": B, "C": C, "a": a, "b": bb, "c": c}
    rel = ">" if strict else ">="

    def ok(sign: int) -> bool:
        return sign > 0 if strict else sign >= 0

    def sign(x: Fraction) -> int:
        return (x > 0) - (x < 0)

    boundary = [Condition(f"{x} {rel} 0", ok(sign(names[x])), _out(names[x], float_input)) for x in "ABC"]
    for edge, (p, q) in (("a", "BC"), ("b", "CA"), ("c", "AB")):
        P, Q = names[p], names[q]
        defined = P >= 0 and Q >= 0
        holds = defined and ok(_exact.plus_sqrt_sign(names[edge], P * Q))
        approx = _exact.to_float(names[edge]) + _exact.sqrt_float(P) * _exact.sqrt_float(Q) if defined else math.nan
        boundary.append(Condition(f"{edge} + sqrt({p}{q}) {rel} 0", bool(holds), approx))
    negative = tuple(x for x in "abc" if names[x] < 0)
    K = [[A, c, bb], [c, B, a], [bb, a, C]]
    det = _exact.det3_symmetric(K)
    determinant = Condition(f"det K {rel} 0 (9)", ok(sign(det)), _out(det, float_input))
    vertex = corner = None
    if len(negative) >= 2:
        vertex, X, (e1, e2), opposite = next(t for t in _CORNERS if names[t[2][0]] < 0 and names[t[2][1]] < 0)
        value = names[X] * names[opposite] - names[e1] * names[e2]
        corner = Condition(f"{X}{opposite} - {e1}{e2} >= 0", bool(value >= 0), _out(value, float_input))
    failed = next((cond for cond in boundary if not cond.holds), None)
    if failed is not None:
        positive, decided_by = False, failed.name
    elif len(negative) <= 1:
        positive, decided_by = True, "at most one of a, b, c < 0"
    elif corner.holds:
        positive, decided_by = True, corner.name
    else:
        positive, decided_by = determinant.holds, determinant.name
    witness = value_at = None
    if not positive:
        r = copositive.decide(K, strict=strict)
        assert not r.copositive, "internal error: Chang's procedure and the copositivity test disagree"  # noqa: S101
        witness, value_at = r.witness, _out(r.value, float_input)
    word = "strictly positive" if strict else "positive"
    return QuadraticPositivity(
        positive=positive,
        status=word if positive else f"not {word}",
        decided_by=decided_by,
        strict=strict,
        coefficients={k: _out(v, float_input) for k, v in names.items()},
        boundary=tuple(boundary),
        negative=negative,
        vertex=vertex,
        corner=corner,
        determinant=determinant,
        witness=witness,
        value=value_at,
    )


# ---------------------------------------------------------------------------------------------
# Any degree: a certificate by subdivision and elevation
# ---------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class PatchPositivityResult:
    """The answer of :func:`certify_positive`.

    ``status`` is ``'positive'`` (certificate: ``triangles`` cover T and the net of the patch over
    each, elevated at most ``elevations`` times, is >= 0), ``'not positive'`` (``witness``: area
    coordinates w.r.t. T, Fractions, with ``value = B^n(witness) < 0`` exactly) or ``'undecided'``
    (the budget ran out); with ``strict``: ``'strictly positive'`` (nets > 0), ``'not strictly
    positive'`` (value <= 0) or ``'undecided'``. ``pieces`` counts the nets examined, ``depth`` the
    bisections of the deepest of them; ``triangles`` (shape (m, 3, 3), area coordinates of the
    vertices, floats) are the certified pieces (empty unless positive).
    """

    status: str
    witness: np.ndarray | None
    value: object
    pieces: int
    depth: int
    triangles: np.ndarray

    @property
    def positive(self):
        """True (certified), False (witness) or None (undecided)."""
        if self.status == "undecided":
            return None
        return not self.status.startswith("not")


def _integer_net(b: list[Fraction]) -> np.ndarray:
    q = math.lcm(*(x.denominator for x in b))
    out = np.empty(len(b), dtype=object)
    out[:] = [int(x * q) for x in b]
    return out


def _renaming(n: int, old_position: tuple[int, int, int]) -> np.ndarray:
    """Index array P with ``new_net = old_net[P]`` when the vertices are listed in a new order.

    ``old_position[v]`` is the place, in the old list of vertices, of the v-th new vertex: the
    exponent of that vertex is the same in both nets.
    """
    ijk = triangular.indices(n)
    old = np.empty_like(ijk)
    for new_axis, old_axis in enumerate(old_position):
        old[:, old_axis] = ijk[:, new_axis]
    return triangular._flat(old[:, 0], old[:, 1], old[:, 2])


class _Bisection:
    """Newest-vertex bisection of nets in integers (each net up to a positive factor).

    A piece is (vertices V0, V1, V2, net) with V0 the newest vertex, so the edge V1V2 is cut at its
    midpoint M. De Casteljau at M = (0, 1/2, 1/2) only adds neighbours (and halves, which a
    positive factor absorbs): level l is ``2^l`` times the true one. The children are M V0 V1 and
    M V2 V0 (their newest vertex M first), so the triangles keep a few shapes and their size
    halves every two steps.
    """

    def __init__(self, n: int):
        self.n = n
        self.maps = [triangular._step_maps(m) for m in range(n, 0, -1)]
        ijk = triangular.indices(n)
        i, j, k = ijk[:, 0], ijk[:, 1], ijk[:, 2]
        # piece (V0, V1, M): c_ijk = level k at (i, j, 0); piece (V0, M, V2): c_ijk = level j at (i, 0, k)
        self.left_level, self.left_at = k, triangular._flat(i, j, 0 * j)
        self.right_level, self.right_at = j, triangular._flat(i, 0 * j, k)
        self.to_left_child = _renaming(n, (2, 0, 1))   # (V0, V1, M) -> (M, V0, V1)
        self.to_right_child = _renaming(n, (1, 2, 0))  # (V0, M, V2) -> (M, V2, V0)

    def split(self, N: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        n = self.n
        levels = [N]
        a = N
        for size, i2, i3 in self.maps:
            a = a[i2] + a[i3]  # weights (0, 1, 1): the midpoint of V1 V2, times 2
            levels.append(a)
        scale = [1 << (n - l) for l in range(n + 1)]  # bring level l to the common factor 2^n
        left = np.array([levels[l][at] * scale[l] for l, at in zip(self.left_level, self.left_at)], dtype=object)
        right = np.array([levels[l][at] * scale[l] for l, at in zip(self.right_level, self.right_at)], dtype=object)
        return left[self.to_left_child], right[self.to_right_child]


def _elevate_integers(N: np.ndarray, n: int) -> np.ndarray:
    """Degree elevation (23) times n + 1: ``i b_(i-1)jk + j b_i(j-1)k + k b_ij(k-1)``."""
    ijk = triangular.indices(n + 1)
    i, j, k = ijk[:, 0], ijk[:, 1], ijk[:, 2]
    padded = np.concatenate([N, np.zeros(1, dtype=object)])
    padded[-1] = 0
    zero = N.shape[0]
    s = j + k
    from_i = np.where(i > 0, s * (s + 1) // 2 + k, zero)
    from_j = np.where(j > 0, (s - 1) * s // 2 + k, zero)
    from_k = np.where(k > 0, (s - 1) * s // 2 + k - 1, zero)
    return i.astype(object) * padded[from_i] + j.astype(object) * padded[from_j] + k.astype(object) * padded[from_k]


def certify_positive(net, *, strict: bool = False, max_depth: int = 20, max_pieces: int | None = None,
                     elevations: int = 0) -> PatchPositivityResult:
    """Decide the positivity of a patch of any degree by subdivision (and elevation), exactly.

    The triangle is cut by repeated bisection (newest-vertex bisection: the edge opposite the
    newest vertex is halved); the net of each piece comes from de Casteljau's algorithm (Chang
    C5.T5.2). A piece is settled when its net is >= 0 (> 0 with ``strict``), directly or after
    ``elevations`` degree elevations (C5.4); otherwise it is bisected again, down to
    ``max_depth`` bisections, examining at most ``max_pieces`` nets in all (by default as many as
    fit in the work limit of a few seconds: about 5500 at degree 10, 10^5 at degree 3, fewer for
    a larger ``max_depth``, since the numbers gain n bits per bisection). The
    corners of every piece are values of the patch, so a corner value < 0 (<= 0 with ``strict``)
    is a witness.

    Complete for strict positivity: if the patch is > 0 on T, the nets of small pieces are > 0
    (they are within O(h^2) of the patch on a piece of size h; Farin's convergence C5.T5.3 for
    elevation), so with a large enough budget the answer is 'strictly positive'. A patch that is
    >= 0 but vanishes at an interior point or along a curve may stay 'undecided' (as (1, -1, 1)
    for curves, C2.T2.3). Exact: each net is kept as integers up to a positive factor (the
    midpoint rule only adds), so neither rounding nor the size of the numbers can give a wrong
    answer; each bisection costs O(n^3) integer additions.

    >>> certify_positive([1, -1, 0, 2, -1, 1]).status    # (u1 - u2)^2 + (u2 - u3)^2: 0 at the centroid
    'undecided'
    >>> certify_positive([1, -1, 0, 1, 0, 1]).status     # (u1 - u2)^2 + u3^2: 0 at a vertex of a piece
    'positive'
    >>> r = certify_positive([1, -2, 0, 1, 0, 1])
    >>> r.status, [str(x) for x in r.witness], str(r.value)
    ('not positive', ['1/2', '1/2', '0'], '-1/2')
    """
    b, n, float_input = _scalar_net(net)
    strict = _validate.flag(strict, "strict")
    max_depth = _validate.nonnegative_int(max_depth, "max_depth")
    elevations = _validate.nonnegative_int(elevations, "elevations")
    size = triangular.count(n)
    # integer operations per piece; the numbers gain n bits per bisection, and long ones cost more
    growth = 1 + max_depth * max(n, 1) // 256
    per_piece = (size * (n + 1) + elevations * triangular.count(n + elevations) * 4) * growth
    if max_pieces is None:
        max_pieces = max(1, _validate.EXACT_WORK_LIMIT // per_piece)
    max_pieces = _validate.nonnegative_int(max_pieces, "max_pieces")
    _validate.work(max_pieces * per_piece, "max_pieces", "integer operations", True)
    word = "strictly positive" if strict else "positive"
    bad = (lambda x: x <= 0) if strict else (lambda x: x < 0)
    good = (lambda x: x > 0) if strict else (lambda x: x >= 0)
    exact_net = np.empty(len(b), dtype=object)
    exact_net[:] = b
    eye = tuple(tuple(Fraction(int(r == c)) for c in range(3)) for r in range(3))
    corners_at = (0, size - n - 1, size - 1)
    splitter = _Bisection(n) if n >= 1 else None
    level = [(eye, _integer_net(b))]
    certified, examined = [], 0
    for depth in range(max_depth + 1):
        following, unsettled = [], False
        for vertices, N in level:
            if examined >= max_pieces:
                return PatchPositivityResult("undecided", None, None, examined, depth, np.zeros((0, 3, 3)))
            examined += 1
            for corner, at in zip(vertices, corners_at):
                if bad(N[at]):
                    u = np.empty(3, dtype=object)
                    u[:] = corner
                    val = triangular.evaluate(exact_net, u)
                    return PatchPositivityResult(f"not {word}", u, _out(val, float_input),
                                                 examined, depth, np.zeros((0, 3, 3)))
            if all(good(x) for x in N):
                certified.append(vertices)
                continue
            E, m = N, n
            settled = False
            for _ in range(elevations):
                E, m = _elevate_integers(E, m), m + 1
                if all(good(x) for x in E):
                    settled = True
                    break
            if settled:
                certified.append(vertices)
                continue
            unsettled = True
            if splitter is None or depth == max_depth:  # (degree 0 is always settled above)
                continue
            V0, V1, V2 = vertices
            M = tuple((x + y) / 2 for x, y in zip(V1, V2))
            left, right = splitter.split(N)
            following.append(((M, V0, V1), left))
            following.append(((M, V2, V0), right))
        if not unsettled:
            triangles = np.array([[[float(x) for x in v] for v in t] for t in certified], dtype=float)
            return PatchPositivityResult(word, None, None, examined, depth, triangles.reshape(-1, 3, 3))
        level = following
    return PatchPositivityResult("undecided", None, None, examined, max_depth, np.zeros((0, 3, 3)))
