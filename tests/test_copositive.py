"""Tests of cagd.copositive: the n x n decision against an independent criterion, witnesses, the
reduction step, Hadeler's criterion, the B-net of the form, exactness and hostile input.

The independent check is Kaplan's criterion (W. Kaplan, A test for copositive matrices, Linear
Algebra Appl. 313 (2000) 203-206): a symmetric K is copositive iff no principal submatrix has an
eigenvector v > 0 with an eigenvalue < 0. It is computed here with numpy's eigh, a method and
code shared with nothing in cagd.copositive (which solves linear systems exactly or reduces the
order). Floating point is handled with care: a matrix is used only where the eigen-test is
unambiguous (every eigenvalue clearly negative or not - an eigenvalue near 0 must be an exact 0,
checked by an exact determinant - no repeated negative eigenvalue, no eigenvector component
near 0 that would decide its sign), and a violation it finds is confirmed in exact arithmetic.
"""

from __future__ import annotations

import itertools
import math
from decimal import Decimal, getcontext
from fractions import Fraction

import numpy as np
import pytest

import triangle_reference as ref
from cagd import copositive, positivity, triangular

F = Fraction
CHANG = [[2, -2, -1, 2], [-2, 3, 2, -3], [-1, 2, 1, 1], [2, -3, 1, 4]]  # C7.E1


# ---------------------------------------------------------------------------------------------
# Independent references
# ---------------------------------------------------------------------------------------------


def exact_form(K, x) -> Fraction:
    """x^T K x in Fractions, straight from the definition."""
    n = len(x)
    return sum((F(x[i]) * F(K[i][j]) * F(x[j]) for i in range(n) for j in range(n)), F(0))


def exact_rank(M) -> int:
    """The rank of a small integer matrix by fraction-free elimination (Python ints)."""
    R = [[int(x) for x in row] for row in M]
    rank = 0
    for c in range(len(R[0]) if R else 0):
        p = next((r for r in range(rank, len(R)) if R[r][c] != 0), None)
        if p is None:
            continue
        R[rank], R[p] = R[p], R[rank]
        pivot = R[rank]
        for r in range(rank + 1, len(R)):
            f = R[r][c]
            if f:
                row = [pivot[c] * x - f * y for x, y in zip(R[r], pivot)]
                g = math.gcd(*row)
                R[r] = [x // g for x in row] if g > 1 else row
        rank += 1
    return rank


def kaplan(K, tol: float = 1e-7):
    """Kaplan's criterion in floats: True (copositive), False (not, confirmed exactly) or None (ambiguous)."""
    K = np.asarray(K)
    Kf = K.astype(float)
    n = K.shape[0]
    scale = max(1.0, float(np.max(np.abs(Kf))))
    eps = tol * scale
    ambiguous = False
    for size in range(1, n + 1):
        subsets = np.array(list(itertools.combinations(range(n), size)))
        w, V = np.linalg.eigh(Kf[subsets[:, :, None], subsets[:, None, :]])  # every principal submatrix of this size
        # an eigenvalue near 0 must be an exact 0 (counted by the exact rank)
        for s in np.flatnonzero(np.any(np.abs(w) < eps, axis=1)):
            S = subsets[s]
            if size - exact_rank(K[np.ix_(S, S)].tolist()) != np.sum(np.abs(w[s]) < eps):
                ambiguous = True
        negative = w < -eps
        repeated = np.sum(np.abs(w[:, :, None] - w[:, None, :]) < 1e-6 * scale, axis=2) > 1
        if np.any(negative & repeated):
            ambiguous = True  # a repeated negative eigenvalue: its eigenspace is not one line
        s_idx, e_idx = np.nonzero(negative & ~repeated)
        vectors = V[s_idx, :, e_idx]  # (candidates, size): the eigenvectors of the negative eigenvalues
        flip = np.sign(vectors[np.arange(len(vectors)), np.argmax(np.abs(vectors), axis=1)])
        vectors = vectors * flip[:, None]
        positive = np.all(vectors > 1e-6, axis=1)
        if np.any(np.all(vectors > -1e-6, axis=1) & ~positive):
            ambiguous = True  # a component near 0 decides whether v > 0
        for c in np.flatnonzero(positive):
            S = subsets[s_idx[c]]
            x = [F(float(t)) for t in vectors[c]]
            assert exact_form(K[np.ix_(S, S)].tolist(), x) < 0  # the violation, confirmed exactly
            return False
    return None if ambiguous else True


def symmetric(upper: np.ndarray) -> np.ndarray:
    u = np.triu(upper)
    return u + np.triu(u, 1).T


def small_entries(rng, n):
    """Entries in {-2, ..., 2}: many near the boundary of copositivity for small n."""
    return symmetric(rng.integers(-2, 3, size=(n, n)))


def _minus_one(rng, K):
    """K with 1 subtracted from a random entry (and its mirror)."""
    n = K.shape[0]
    i, j = rng.integers(0, n, size=2)
    K[i, j] -= 1
    if i != j:
        K[j, i] -= 1
    return K


def nearly_copositive(rng, n):
    """PSD of random rank + a sparse nonnegative matrix (copositive), minus 1 at one entry: at the boundary."""
    M = rng.integers(-2, 3, size=(int(rng.integers(1, n + 1)), n))
    N = symmetric(rng.integers(0, 2, size=(n, n)) * (rng.random((n, n)) < 0.3))
    return _minus_one(rng, M.T @ M + N)


def horn(n: int) -> np.ndarray:
    """1 on the diagonal, -1 for cyclic neighbours, +1 elsewhere (Horn's matrix for n = 5)."""
    H = np.ones((n, n), dtype=int)
    for i in range(n):
        H[i, (i + 1) % n] = H[(i + 1) % n, i] = -1
    return H


def perturbed_horn(rng, n):
    """2 H + a sparse 0/1 matrix (copositive for n = 5), and half of the time minus 1 at one entry."""
    K = 2 * horn(n) + symmetric(rng.integers(0, 2, size=(n, n)) * (rng.random((n, n)) < 0.3))
    return _minus_one(rng, K) if rng.random() < 0.5 else K


GENERATORS = {"small": small_entries, "nearly": nearly_copositive, "horn": perturbed_horn}


def random_matrices(seed: int, count: int, sizes=range(2, 8)):
    rng = np.random.default_rng(seed)
    for t in range(count):
        n = int(sizes[t % len(sizes)])
        gen = list(GENERATORS.values())[(t // len(sizes)) % len(GENERATORS)]
        if gen is perturbed_horn and n < 4:
            gen = nearly_copositive
        yield gen(rng, n)


def assert_witness(K, result):
    """A witness is a point of the simplex where the form is negative, checked from the definition."""
    x = result.witness
    assert x is not None and len(x) == len(K)
    assert all(isinstance(t, Fraction) and t >= 0 for t in x) and sum(x) == 1
    v = exact_form(np.asarray(K).tolist(), list(x))
    assert v < 0 and v == result.value


# ---------------------------------------------------------------------------------------------
# The decision against Kaplan's criterion (the independent check)
# ---------------------------------------------------------------------------------------------


def test_decision_agrees_with_kaplan_on_thousands_of_boundary_matrices():
    agree = ambiguous = copositive_count = 0
    for K in random_matrices(7001, 3000):
        r = copositive.decide(K)
        if not r.copositive:
            assert_witness(K, r)
        k = kaplan(K)
        if k is None:
            ambiguous += 1
            continue
        assert r.copositive == k, K.tolist()
        agree += 1
        copositive_count += k
    assert agree >= 2700 and ambiguous <= 300  # the check is not vacuous...
    assert 600 <= copositive_count <= agree - 600  # ... and both answers occur often


def test_the_two_methods_agree_and_their_witnesses_hold():
    for K in random_matrices(7002, 600, sizes=range(2, 7)):
        a = copositive.decide(K)
        b = copositive.decide(K, method="reduction")
        assert a.copositive == b.copositive, K.tolist()
        for r in (a, b):
            if not r.copositive:
                assert_witness(K, r)


def test_grid_minimum_never_contradicts_the_decision():
    """The exact minimum of x^T K x over a grid of the simplex (n = 3, 4) is >= 0 for a copositive K."""
    rng = np.random.default_rng(7003)
    m = 24
    for n in (3, 4):
        grid = np.array([c for c in itertools.product(range(m + 1), repeat=n - 1) if sum(c) <= m])
        grid = np.column_stack([grid, m - grid.sum(axis=1)])  # integer points, sum m
        for _ in range(150):
            K = nearly_copositive(rng, n) if rng.random() < 0.5 else small_entries(rng, n)
            values = np.einsum("pi,ij,pj->p", grid, K, grid)  # m^2 x^T K x, exact in int64
            r = copositive.decide(K)
            if r.copositive:
                assert values.min() >= 0
            elif values.min() >= 0:  # the negative region misses the grid: the witness must be real
                assert_witness(K, r)
            if values.min() < 0:
                assert not r.copositive


def test_known_matrices():
    assert copositive.is_copositive(horn(5))  # Horn's matrix: copositive, neither PSD nor >= 0
    assert np.linalg.eigvalsh(horn(5)).min() < 0
    assert not copositive.is_copositive(horn(3))  # x = (1, 1, 1): 3 - 6 < 0
    for n in range(2, 9):
        K = n * np.eye(n, dtype=int) - np.ones((n, n), dtype=int)  # PSD and singular: at the boundary
        assert copositive.decide(K).copositive
        assert copositive.decide(K, strict=True).status == "not strictly copositive"
        bad = K.copy()
        bad[0, 1] = bad[1, 0] = -2
        r = copositive.decide(bad)
        assert not r.copositive
        assert_witness(bad, r)
    assert copositive.decide(np.eye(4)).status == "copositive"
    assert copositive.decide(np.eye(4), strict=True).status == "strictly copositive"


def test_the_witness_has_the_smallest_support():
    # 2 x 2 blocks are copositive, the 3 x 3 is not: the witness needs all three coordinates
    K = [[1, -1, -1], [-1, 1, -1], [-1, -1, 1]]
    r = copositive.decide(K)
    assert r.witness.tolist() == [F(1, 3)] * 3 and r.value == F(-1, 3)
    K = [[3, -2, 0, 5], [-2, 1, 4, 5], [0, 4, 2, 5], [5, 5, 5, 1]]
    r = copositive.decide(K)
    assert r.support == (0, 1) and r.witness.tolist()[2:] == [0, 0]
    assert_witness(K, r)


def test_strict_copositivity_of_psd_matrices_and_its_witness():
    """K = v v^T + D (D >= 0 diagonal): x^T K x = (v.x)^2 + sum D_ii x_i^2 vanishes for some x >= 0, x != 0
    iff x lives where D_ii = 0 and v.x = 0 there: iff v restricted to {i : D_ii = 0} has a zero entry
    or entries of both signs."""
    rng = np.random.default_rng(7004)
    seen = 0
    for _ in range(400):
        n = int(rng.integers(2, 6))
        v = rng.integers(-2, 3, size=n)
        d = rng.integers(0, 2, size=n)
        K = np.outer(v, v) + np.diag(d)
        vz = v[d == 0]
        strictly = vz.size == 0 or bool(np.all(vz > 0) or np.all(vz < 0))
        r = copositive.decide(K, strict=True)
        assert copositive.decide(K).copositive and r.copositive == strictly
        if r.copositive:
            continue
        x = r.witness
        assert all(t >= 0 for t in x) and sum(x) == 1 and exact_form(K.tolist(), list(x)) == 0 == r.value
        seen += 1
    assert seen > 50


# ---------------------------------------------------------------------------------------------
# Exactness
# ---------------------------------------------------------------------------------------------


def test_fractions_and_floats_are_decided_exactly():
    tiny = F(1, 2**60)
    K = [[F(1), -1 - tiny], [-1 - tiny, F(1)]]  # 2 - 2 - 2 tiny < 0 at (1/2, 1/2)
    r = copositive.decide(K)
    assert r.status == "not copositive" and r.value == F(1, 4) * (2 - 2 - 2 * tiny)
    assert copositive.decide([[F(1), F(-1)], [F(-1), F(1)]]).copositive
    # floats are their binary values: -1 - 2^-52 is a float, and it breaks copositivity
    e = 2.0**-52
    r = copositive.decide(np.array([[1.0, -1.0 - e], [-1.0 - e, 1.0]]))
    assert not r.copositive and r.value == -F(e) / 2
    assert copositive.decide(np.array([[1.0, -1.0], [-1.0, 1.0]])).copositive
    # 0.1 is not 1/10: [[0.01, -0.1], [-0.1, 1]] has det 0.01 - 0.1^2 as floats' exact values
    d = F(0.01) - F(0.1) ** 2
    assert copositive.decide(np.array([[0.01, -0.1], [-0.1, 1.0]])).copositive == (d >= 0)
    # huge integers stay exact
    big = 10**30
    assert copositive.decide([[big, -big], [-big, big]]).copositive
    assert not copositive.decide([[big, -big - 1], [-big - 1, big]]).copositive


def test_scaling_and_permutation_do_not_change_the_answer():
    rng = np.random.default_rng(7005)
    for K in random_matrices(7006, 200, sizes=range(2, 6)):
        n = K.shape[0]
        p = rng.permutation(n)
        d = rng.integers(1, 4, size=n)
        L = (d[:, None] * K * d[None, :])[np.ix_(p, p)]  # D K D, permuted: same copositivity
        assert copositive.is_copositive(L) == copositive.is_copositive(K)


# ---------------------------------------------------------------------------------------------
# Hadeler's criterion and the 2 x 2 criterion
# ---------------------------------------------------------------------------------------------


def test_hadeler_against_the_exact_grid_minimum_of_the_patch():
    rng = np.random.default_rng(7007)
    m = 60
    grid = np.array([(i, j, m - i - j) for i in range(m + 1) for j in range(m + 1 - i)])
    unresolved = 0
    for t in range(600):
        if t % 2:
            K = small_entries(rng, 3)
        else:  # corners >= 0 and edges < 0: the interesting cases (IIa, IIb)
            K = symmetric(rng.integers(-6, 7, size=(3, 3)))
            K[np.diag_indices(3)] = rng.integers(0, 7, size=3)
            K[np.triu_indices(3, 1)] = K[np.tril_indices(3, -1)] = -rng.integers(0, 5, size=3)
        h = copositive.hadeler(K)
        minimum = np.einsum("pi,ij,pj->p", grid, K, grid).min()  # m^2 times the form: exact
        if h.copositive:
            assert minimum >= 0, K.tolist()
        elif minimum >= 0:
            unresolved += 1  # a negative region between the grid points: the exact witness decides
            assert_witness(K, copositive.decide(K))
        assert h.copositive == copositive.is_copositive(K)
    assert unresolved <= 15


def test_hadeler_reports_each_condition():
    # Chang's A of C7.E1: I and IIa hold, IIb (det = -1) does not
    h = copositive.hadeler([[3, 2, -2], [2, 1, -1], [-2, -1, 2]])
    assert h.condition_I_parts == (True,) * 6 and h.condition_IIa and not h.condition_IIb
    assert h.determinant == -1
    assert h.IIa_value == pytest.approx(math.sqrt(6) - math.sqrt(3) - 2 + 2 * math.sqrt(2))
    # A < 0: I fails and IIa has no meaning
    h = copositive.hadeler([[-1, 0, 0], [0, 1, 0], [0, 0, 1]])
    assert not h.condition_I and h.condition_IIa is None and not h.copositive
    # A = B = C = 1, a = b = c = -0.9: I holds (-0.9 + 1 > 0), IIa: 1 - 2.7 < 0, IIb: 1 - 1.458 - 2.43 < 0
    h = copositive.hadeler([[1, -0.9, -0.9], [-0.9, 1, -0.9], [-0.9, -0.9, 1]])
    assert h.condition_I and not h.condition_IIa and not h.condition_IIb and not h.copositive
    # a = b = c = -1/2: IIa is 1 - 3/2 < 0, but det = 1 - 1/4 - 3/4 = 0: copositive by IIb alone (PSD)
    h = copositive.hadeler([[1, -0.5, -0.5], [-0.5, 1, -0.5], [-0.5, -0.5, 1]])
    assert not h.condition_IIa and h.condition_IIb and h.determinant == 0.0 and h.copositive
    # A = 4, B = C = 1, a = 1, b = c = -1: IIa = 2 + 2 - 1 - 1 = 2, det = 4 + 2 - 4 - 1 - 1 = 0
    h = copositive.hadeler([[4, -1, -1], [-1, 1, 1], [-1, 1, 1]])
    assert h.condition_IIa and h.IIa_value == 2.0 and h.determinant == 0 and h.condition_IIb and h.copositive


def test_hadeler_IIa_is_decided_exactly_at_zero():
    # sqrt(ABC) + a sqrt(A) + b sqrt(B) + c sqrt(C) with A = 2, B = 3, C = 6: sqrt 36 = 6, and
    # a = -sqrt(3)... is not rational; instead: a = b = c = -1/3 at A = B = C = 1 gives exactly 0
    third = F(1, 3)
    K = [[1, -third, -third], [-third, 1, -third], [-third, -third, 1]]
    assert copositive.hadeler(K).condition_IIa
    worse = third + F(1, 10**40)
    K = [[1, -worse, -worse], [-worse, 1, -worse], [-worse, -worse, 1]]
    assert copositive.hadeler(K).condition_IIa is False  # 1 - 3 worse < 0, beyond float resolution


def test_hadeler_IIa_sign_against_high_precision():
    getcontext().prec = 80
    rng = np.random.default_rng(7008)
    for _ in range(800):
        A, B, C = (F(int(x), int(y)) for x, y in zip(rng.integers(0, 30, 3), rng.integers(1, 9, 3)))
        a, b, c = (F(int(x), int(y)) for x, y in zip(rng.integers(-30, 5, 3), rng.integers(1, 9, 3)))
        K = [[A, c, b], [c, B, a], [b, a, C]]
        D = lambda q: Decimal(q.numerator) / Decimal(q.denominator)  # noqa: E731
        s = (D(A * B * C).sqrt() + D(a) * D(A).sqrt() + D(b) * D(B).sqrt() + D(c) * D(C).sqrt())
        if abs(s) > Decimal(10) ** -60:
            assert copositive.hadeler(K).condition_IIa == (s > 0)


def test_two_by_two_criterion_is_theorem_2_1():
    rng = np.random.default_rng(7009)
    for _ in range(500):
        a11, a12, a22 = (int(x) for x in rng.integers(-4, 5, size=3))
        K = [[a11, a12], [a12, a22]]
        assert copositive.copositive_2x2(K) == positivity.quadratic_is_positive([F(a11), F(a12), F(a22)], strict=False)
        assert copositive.copositive_2x2(K) == copositive.is_copositive(K)


# ---------------------------------------------------------------------------------------------
# The B-net of the form (Micchelli & Pinkus)
# ---------------------------------------------------------------------------------------------


def test_bnet_of_the_form_is_the_inverse_of_quadratic_form_and_evaluates_to_it():
    rng = np.random.default_rng(7010)
    for _ in range(40):
        K = symmetric(rng.integers(-5, 6, size=(3, 3)))
        net = copositive.to_bnet(K)
        assert np.array_equal(triangular.quadratic_form(ref.fractions(net)), K)
        assert np.array_equal(copositive.from_bnet(net), K)
        u = ref.random_point(rng)
        assert ref.patch(ref.unflat(list(net), 2), u) == exact_form(K.tolist(), u)


def test_bnet_on_the_tetrahedron_is_the_bernstein_form():
    """sum_(|alpha| = 2) b_alpha 2!/alpha! x^alpha = x^T K x on the 3-simplex (n = 4)."""
    rng = np.random.default_rng(7011)
    alphas = copositive.bnet_indices(4)
    assert alphas.tolist() == [list(a) for a in itertools.product(range(3), repeat=4) if sum(a) == 2][::-1]
    for _ in range(20):
        K = symmetric(rng.integers(-5, 6, size=(4, 4)))
        net = copositive.to_bnet(K)
        x = [F(int(t)) for t in rng.integers(0, 9, size=4)]
        value = sum(F(b) * F(2, math.prod(math.factorial(e) for e in al)) * math.prod(xi**e for xi, e in zip(x, al))
                    for b, al in zip(net, alphas.tolist()))
        assert value == exact_form(K.tolist(), x) == copositive.value(K, x)


# ---------------------------------------------------------------------------------------------
# The reduction step
# ---------------------------------------------------------------------------------------------


def in_some_cone(Zs, u) -> bool:
    """Whether u = Z w with w >= 0 for one of the matrices Z (exact solve)."""
    for Z in Zs:
        Zf = [[F(x) for x in row] for row in np.asarray(Z).tolist()]
        m = len(Zf)
        # solve Z w = u in Fractions (Gauss-Jordan); Z is invertible
        M = [row + [F(t)] for row, t in zip(Zf, u)]
        for c in range(m):
            p = next(r for r in range(c, m) if M[r][c] != 0)
            M[c], M[p] = M[p], M[c]
            M[c] = [x / M[c][c] for x in M[c]]
            for r in range(m):
                if r != c:
                    M[r] = [x - M[r][c] * y for x, y in zip(M[r], M[c])]
        if all(M[r][m] >= 0 for r in range(m)):
            return True
    return False


def test_reduction_pieces_cover_the_region_where_phi_is_negative():
    rng = np.random.default_rng(7012)
    for _ in range(120):
        n = int(rng.integers(3, 8))
        K = symmetric(rng.integers(-3, 4, size=(n, n)))
        step = copositive.reduction_step(K, pivot=0)
        v = np.asarray(step.row, dtype=object)
        p, q = int(np.sum(v > 0)), int(np.sum(v < 0))
        assert len(step.pieces) == (math.comb(p + q - 1, p) if q else 0)
        for Z in step.Z:
            assert exact_rank(np.asarray(Z).tolist()) == n - 1  # a simplicial cone
            assert all(F(z) >= 0 for z in np.asarray(Z).ravel())
            assert all(sum(F(a) * F(z) for a, z in zip(v, col)) <= 0 for col in np.asarray(Z).T)  # phi <= 0
        for _ in range(10):
            u = [F(int(t)) for t in rng.integers(0, 5, size=n - 1)]
            if sum(u) and sum(F(a) * t for a, t in zip(v, u)) < 0:  # (where phi >= 0 no piece is needed)
                assert in_some_cone(step.Z, u)


def test_reduction_step_is_an_equivalence():
    """A0 copositive <=> a00 >= 0, A copositive, every Z^T B Z copositive (decided by the other method)."""
    for K in random_matrices(7013, 240, sizes=range(3, 7)):
        for pivot in range(K.shape[0]):
            step = copositive.reduction_step(K, pivot=pivot)
            parts = step.a00 >= 0 and all(copositive.is_copositive(M) for M in step.matrices)
            assert parts == copositive.is_copositive(K)


def test_reduction_cases_for_four_by_four():
    base = np.array([[5, 0, 0, 0], [0, 2, 1, 1], [0, 1, 2, 1], [0, 1, 1, 2]])

    def with_row(r):
        K = base.copy()
        K[0, 1:] = K[1:, 0] = r
        return copositive.reduction_step(K, pivot=0)

    step = with_row([1, 2, 0])
    assert (step.case, len(step.pieces), step.negative) == (1, 0, ())
    step = with_row([-1, 2, 3])  # 2°: one triangle T1 Q12 Q13, Z = [[1, a02, a03], [0, -a01, 0], [0, 0, -a01]]
    assert (step.case, step.labels) == (2, (("T1", "Q12", "Q13"),))
    assert step.Z[0].tolist() == [[1, 2, 3], [0, 1, 0], [0, 0, 1]]
    step = with_row([1, -2, -3])  # 3°: the quadrilateral Q12 T2 T3 Q13 in two triangles (cut along Q12 T3)
    assert step.case == 3 and sorted(map(sorted, step.labels)) == [["Q12", "Q13", "T3"], ["Q12", "T2", "T3"]]
    step = with_row([-1, -2, -3])  # 4°: the whole face, Z = I, the piece is B
    assert step.case == 4 and step.Z[0].tolist() == np.eye(3, dtype=int).tolist()
    assert step.pieces[0].tolist() == step.B.tolist() == (5 * base[1:, 1:] - np.outer([1, 2, 3], [1, 2, 3])).tolist()
    step = with_row([0, -2, -3])  # a01 = 0: Chang's second triangle of 3° degenerates; one piece is left
    assert step.case == 3 and len(step.pieces) == 1 and step.Z[0].tolist() == np.eye(3, dtype=int).tolist()


def test_reduction_step_picks_the_cheapest_pivot():
    step = copositive.reduction_step(CHANG)
    assert step.order == (3, 1, 2, 0)  # rows 3 and 4 have one negative entry; 4 has the larger diagonal
    assert copositive.reduction_step(CHANG, pivot=2).order == (2, 1, 0, 3)


def test_float_matrices_give_float_steps():
    step = copositive.reduction_step(np.array(CHANG, dtype=float), pivot=3)
    assert step.B.dtype == float and step.B.tolist() == [[3, 11, -2], [11, 3, -6], [-2, -6, 4]]
    assert isinstance(step.a00, float)


# ---------------------------------------------------------------------------------------------
# Hostile input
# ---------------------------------------------------------------------------------------------


@pytest.mark.parametrize("func", [copositive.decide, copositive.is_copositive, copositive.to_bnet,
                                  copositive.reduction_step])
@pytest.mark.parametrize("bad, error, words", [
    ([[1, 2], [3, 4]], ValueError, "symmetric"),
    ([[1, 2, 3], [2, 3, 4]], ValueError, "square"),
    ([1, 2, 3], ValueError, "square"),
    (np.zeros((0, 0)), ValueError, "at least 1 x 1"),
    ([[np.nan, 0], [0, 1]], ValueError, "finite"),
    ([[np.inf, 0], [0, 1]], ValueError, "finite"),
    ([[True, False], [False, True]], TypeError, "booleans"),
    ([["a", "b"], ["b", "a"]], TypeError, "real numbers"),
    ([[1, 2], [2]], ValueError, "array of numbers"),
    (np.zeros((2, 2, 2)), ValueError, "square"),
])
def test_hostile_matrices_are_refused_naming_the_argument(func, bad, error, words):
    with pytest.raises(error, match=words) as info:
        func(bad)
    assert "K" in str(info.value)


def test_hostile_arguments_of_each_function():
    with pytest.raises(ValueError, match="2 x 2"):
        copositive.copositive_2x2(np.eye(3))
    with pytest.raises(ValueError, match="3 x 3"):
        copositive.hadeler(np.eye(2))
    with pytest.raises(ValueError, match="at least 2 x 2"):
        copositive.reduction_step([[1]])
    with pytest.raises(ValueError, match="pivot"):
        copositive.reduction_step(np.eye(3), pivot=3)
    with pytest.raises(TypeError, match="pivot"):
        copositive.reduction_step(np.eye(3), pivot=1.0)
    with pytest.raises(ValueError, match="method"):
        copositive.decide(np.eye(2), method="eigen")
    with pytest.raises(TypeError, match="strict"):
        copositive.decide(np.eye(2), strict="yes")
    with pytest.raises(ValueError, match=r"n\(n\+1\)/2"):
        copositive.from_bnet([1, 2, 3, 4])
    with pytest.raises(ValueError, match=r"n\(n\+1\)/2"):
        copositive.from_bnet([])
    with pytest.raises(ValueError, match="scalar"):
        copositive.from_bnet(np.zeros((3, 2)))
    with pytest.raises(ValueError, match="x must be a vector of 2"):
        copositive.value(np.eye(2), [1, 2, 3])
    with pytest.raises(ValueError, match="finite"):
        copositive.value(np.eye(2), [1, np.nan])
    with pytest.raises(ValueError, match="n must be at least 1"):
        copositive.bnet_indices(0)
    with pytest.raises(ValueError, match="K asks for"):  # 2^20 principal submatrices: refused up front
        copositive.decide(20 * np.eye(20, dtype=int) - np.ones((20, 20), dtype=int))
    # but the cheap answers come first, whatever the size
    assert copositive.decide(np.ones((30, 30), dtype=int)).copositive
    assert not copositive.decide(-np.eye(30, dtype=int)).copositive


def test_no_result_shares_memory_with_the_input():
    K = np.array([[1.0, 2.0], [2.0, 1.0]])
    net = copositive.to_bnet(K)
    net[0] = 99
    assert K[0, 0] == 1.0
    step = copositive.reduction_step(K)
    step.A[0, 0] = 99
    assert K[1, 1] == 1.0


# ---------------------------------------------------------------------------------------------
# The benchmark script runs (its times are never checked)
# ---------------------------------------------------------------------------------------------


def test_benchmark_quick_run(capsys):
    from benchmark_scripts import load

    bench = load("bench_copositive")
    rows = bench.main(["--quick"])
    out = capsys.readouterr().out
    assert "CPU count" in out and "supports ms" in out
    assert {r["n"] for r in rows} == set(bench.QUICK_SIZES)
    assert all(r["agree"] for r in rows)


def test_huge_finite_floats_are_decided_exactly_and_reported_without_overflow():
    big = 1e300
    K = [[big, -big, -big], [-big, big, -big], [-big, -big, big]]  # big (2I - J): negative at the centroid
    h = copositive.hadeler(K)
    assert not h.copositive and h.determinant == -math.inf and h.IIa_value == -math.inf  # det = -4 big^3
    r = copositive.decide(K)
    assert not r.copositive and r.value == F(big) * F(-1, 3)
    assert copositive.value(K, [1, 0, 0]) == big
    with pytest.raises(ValueError, match="overflows the float range"):
        copositive.value(K, [1e10, 0, 0])
