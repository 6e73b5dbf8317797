"""Every claim of Chang's Chapter 7 (positivity of triangular patches, copositive matrices), checked by computation.

Test names carry the IDs of ../shared/CONTENT.md (C7.1, C7.T7.1, C7.2, C7.3, C7.T7.2, C7.4,
C7.E1). Chang's names for a quadratic net are A = b200, B = b020, C = b002 at the corners and
c = b110, b = b101, a = b011 at the midpoints of the edges T1T2, T1T3, T2T3, so that the patch is
u K u^T with K = [[A, c, b], [c, B, a], [b, a, C]] (Chang (11), (14)). The source is exact, so the
claims are checked in Fractions, with expected values worked out here by hand (never taken from
cagd's output); patches are evaluated with tests/triangle_reference.py, straight from the
definition.
"""

from __future__ import annotations

import itertools
import math
from fractions import Fraction

import numpy as np

import triangle_reference as ref
from cagd import copositive, patch_positivity as pp, positivity, triangular

F = Fraction


def rng(offset: int = 0):
    return np.random.default_rng(7700 + offset)


def chang_net(A, B, C, a, b, c) -> np.ndarray:
    """The quadratic net in storage order b200, b110, b101, b020, b011, b002 = A, c, b, B, a, C."""
    return ref.fractions([A, c, b, B, a, C])


def patch2(A, B, C, a, b, c, u) -> Fraction:
    """u K u^T written out (Chang (14))."""
    u1, u2, u3 = (F(t) for t in u)
    return A * u1 * u1 + B * u2 * u2 + C * u3 * u3 + 2 * a * u2 * u3 + 2 * b * u1 * u3 + 2 * c * u1 * u2


def form(K, x) -> Fraction:
    return sum((F(K[i][j]) * F(x[i]) * F(x[j]) for i in range(len(x)) for j in range(len(x))), F(0))


def simplex_grid(m: int, dim: int) -> np.ndarray:
    """Integer points with dim coordinates summing to m."""
    pts = [c for c in itertools.product(range(m + 1), repeat=dim - 1) if sum(c) <= m]
    return np.array([list(c) + [m - sum(c)] for c in pts], dtype=np.int64)


def random_fraction_net(g, n, lo=-6, hi=7):
    return [F(int(x), int(y)) for x, y in zip(g.integers(lo, hi, triangular.count(n)), g.integers(1, 4, triangular.count(n)))]


# ---------------------------------------------------------------------------------------------
# C7.1 positivity, strict positivity; the coefficient test is only sufficient
# ---------------------------------------------------------------------------------------------


def test_C7_1_nonnegative_coefficients_give_a_positive_patch():
    g = rng(1)
    for n in range(0, 6):
        net = [F(int(x), 3) for x in g.integers(0, 5, triangular.count(n))]
        assert pp.net_positive(ref.fractions(net))
        for _ in range(5):
            assert ref.patch(ref.unflat(net, n), ref.random_point(g)) >= 0  # a convex combination of the b_ijk


def test_C7_1_degree_one_is_positive_iff_its_three_coefficients_are():
    # B^1 = b100 u1 + b010 u2 + b001 u3 takes the values b100, b010, b001 at the corners
    for net in itertools.product([-1, 0, 2], repeat=3):
        positive = all(b >= 0 for b in net)
        assert pp.net_positive(list(net)) == positive
        assert pp.certify_positive(list(net)).positive == positive
        assert pp.certify_positive(list(net), strict=True).positive == all(b > 0 for b in net)


def test_C7_1_the_coefficient_test_is_not_necessary_for_n_at_least_2():
    # A = B = C = 1, c = -1/2, a = b = 0: u1^2 + u2^2 + u3^2 - u1 u2 = (u1 - u2)^2 / 2 + (u1^2 + u2^2) / 2 + u3^2 > 0
    net = chang_net(1, 1, 1, 0, 0, F(-1, 2))
    assert not pp.net_positive(net)
    assert pp.quadratic_positivity(net, strict=True).positive
    # elevated to degree N the coefficients of a quadratic are [i(i-1) A + j(j-1) B + k(k-1) C + 2ij c
    # + 2ik b + 2jk a] / (N(N-1)); here [i(i-1) + j(j-1) + k(k-1) - ij] / (N(N-1)): at N = 3 the
    # centre (1, 1, 1) is -1/6, at N = 6 every coefficient is >= 2/30 (C5.T5.3: elevation converges)
    for N in (3, 6):
        expected = [F(i * (i - 1) + j * (j - 1) + k * (k - 1) - i * j, N * (N - 1)) for i, j, k in ref.triples(N)]
        up = triangular.elevate(net, N - 2)
        assert up.tolist() == expected
        assert pp.net_positive(up) == (N == 6) and min(expected) == (F(-1, 6) if N == 3 else F(2, 30))


# ---------------------------------------------------------------------------------------------
# C7.T7.1 Wang & Liu
# ---------------------------------------------------------------------------------------------


def test_C7_T7_1_am_gm_inequality_3():
    g = rng(2)
    for _ in range(200):
        n = int(g.integers(1, 7))
        i, j = sorted(int(x) for x in g.integers(0, n + 1, size=2))
        i, j, k = i, j - i, n - j
        u = ref.random_point(g)
        assert u[0] ** i * u[1] ** j * u[2] ** k <= (i * u[0] ** n + j * u[1] ** n + k * u[2] ** n) / n


def test_C7_T7_1_the_patch_is_above_W1_u1n_plus_W2_u2n_plus_W3_u3n():
    """The proof: B^n(u) >= W1 u1^n + W2 u2^n + W3 u3^n with Wang & Liu's three sums W."""
    g = rng(3)
    for _ in range(80):
        n = int(g.integers(1, 6))
        net = random_fraction_net(g, n)
        W = pp.wang_liu(ref.fractions(net)).values
        for _ in range(4):
            u = ref.random_point(g)
            assert ref.patch(ref.unflat(net, n), u) >= sum(w * t**n for w, t in zip(W, u))


def test_C7_T7_1_quadratic_case_is_A_plus_b_plus_c():
    g = rng(4)
    for _ in range(50):
        A, B, C = (F(int(x)) for x in g.integers(0, 9, 3))
        a, b, c = (F(-int(x), 2) for x in g.integers(1, 9, 3))
        r = pp.wang_liu(chang_net(A, B, C, a, b, c))
        assert r.values == (A + b + c, B + c + a, C + a + b)  # Chang (2)
        assert r.holds == (A + b + c >= 0 and B + c + a >= 0 and C + a + b >= 0)
        if r.holds:
            assert pp.quadratic_positivity(chang_net(A, B, C, a, b, c)).positive


def test_C7_T7_1_an_example_in_the_spirit_of_fig_7_2():
    # (fig. 7.2's numbers are lost in the scan.) A = B = C = 2, a = b = c = -1: A + b + c = 0 for each
    # corner, so the patch is positive; indeed it is (u1 - u2)^2 + (u2 - u3)^2 + (u3 - u1)^2, 0 at the centroid
    net = chang_net(2, 2, 2, -1, -1, -1)
    assert pp.wang_liu(net).values == (0, 0, 0) and pp.wang_liu(net).holds
    g = rng(5)
    for _ in range(20):
        u = ref.random_point(g)
        assert patch2(2, 2, 2, -1, -1, -1, u) == (u[0] - u[1]) ** 2 + (u[1] - u[2]) ** 2 + (u[2] - u[0]) ** 2
    assert patch2(2, 2, 2, -1, -1, -1, (F(1, 3),) * 3) == 0


def test_C7_T7_1_the_condition_is_only_sufficient():
    # (u1 - 3 u2 - 3 u3)^2 >= 0: A = 1, B = C = 9, a = 9, b = c = -3, but A + b + c = -5 < 0
    net = chang_net(1, 9, 9, 9, -3, -3)
    assert pp.wang_liu(net).values[0] == 1 - 3 - 3 and not pp.wang_liu(net).holds
    assert pp.quadratic_positivity(net).positive
    u = (F(3, 4), F(1, 8), F(1, 8))
    assert patch2(1, 9, 9, 9, -3, -3, u) == (u[0] - 3 * u[1] - 3 * u[2]) ** 2 == 0


# ---------------------------------------------------------------------------------------------
# C7.2 the complete decision for quadratic patches
# ---------------------------------------------------------------------------------------------


def test_C7_2_boundary_curve_and_the_segment_from_T1():
    g = rng(6)
    for _ in range(30):
        A, B, C, a, b, c = (F(int(x), 3) for x in g.integers(-9, 10, 6))
        t, u2 = (F(int(x), 17) for x in g.integers(0, 18, 2))
        # the edge u1 = 0: C (1 - u2)^2 + 2 a u2 (1 - u2) + B u2^2
        assert patch2(A, B, C, a, b, c, (0, u2, 1 - u2)) == C * (1 - u2) ** 2 + 2 * a * u2 * (1 - u2) + B * u2**2
        # (4): the segment from T1 to (0, u2, u3)
        u3 = 1 - u2
        assert patch2(A, B, C, a, b, c, (1 - t, t * u2, t * u3)) == (
            A * (1 - t) ** 2 + 2 * (b * u3 + c * u2) * t * (1 - t) + (B * u2**2 + 2 * a * u2 * u3 + C * u3**2) * t**2)
        # (6) is A (B u2^2 + 2 a u2 u3 + C u3^2) - (b u3 + c u2)^2
        Q = B * u2**2 + 2 * a * u2 * u3 + C * u3**2
        assert A * Q - (b * u3 + c * u2) ** 2 == (A * B - c * c) * u2**2 + 2 * (A * a - b * c) * u2 * u3 + (A * C - b * b) * u3**2
        # (8) = (9): (AB - c^2)(AC - b^2) - (Aa - bc)^2 = A det K
        det = A * B * C + 2 * a * b * c - A * a * a - B * b * b - C * c * c
        assert (A * B - c * c) * (A * C - b * b) - (A * a - b * c) ** 2 == A * det


def test_C7_2_the_procedure_step_by_step():
    cases = [
        # (A, B, C, a, b, c), positive?, the condition that decides (worked out by hand)
        ((-1, 1, 1, 0, 0, 0), False, "A >= 0"),
        ((1, 4, 1, -3, 0, 0), False, "a + sqrt(BC) >= 0"),       # -3 + 2 < 0
        ((1, 4, 1, -2, 0, 0), True, "at most one of a, b, c < 0"),  # -2 + 2 = 0: the edge touches 0
        ((4, 1, 3, 1, -3, -1), True, "Aa - bc >= 0"),            # 4 - 3 = 1 >= 0 (b, c < 0: corner T1)
        ((1, 1, 1, -F(1, 2), -F(1, 2), -F(1, 2)), True, "det K >= 0 (9)"),   # det = 1 - 1/4 - 3/4 = 0
        ((1, 1, 1, -F(3, 5), -F(3, 5), -F(3, 5)), False, "det K >= 0 (9)"),  # det = 1 - 54/125 - 27/25 < 0
        ((3, 3, 3, -2, -1, 1), True, "Cc - ab >= 0"),            # a, b < 0: corner T3, 3 - 2 = 1
        ((3, 3, 3, -1, 1, -2), True, "Bb - ca >= 0"),            # c, a < 0: corner T2, 3 - 2 = 1
    ]
    for (A, B, C, a, b, c), positive, decided_by in cases:
        r = pp.quadratic_positivity(chang_net(A, B, C, a, b, c))
        assert (r.positive, r.decided_by) == (positive, decided_by), (A, B, C, a, b, c)


def test_C7_2_with_a_b_c_all_negative_positivity_is_10_and_9():
    g = rng(7)
    for _ in range(300):
        A, B, C = (F(int(x)) for x in g.integers(0, 8, 3))
        a, b, c = (F(-int(x), 2) for x in g.integers(1, 9, 3))
        ten = (all(x >= 0 for x in (A, B, C)) and a * a <= B * C and b * b <= C * A and c * c <= A * B)
        nine = A * B * C + 2 * a * b * c - A * a * a - B * b * b - C * c * c >= 0
        assert pp.quadratic_positivity(chang_net(A, B, C, a, b, c)).positive == (ten and nine)


def test_C7_2_the_decision_against_the_patch_on_a_grid():
    g = rng(8)
    pts = simplex_grid(40, 3)
    for _ in range(300):
        A, B, C = (int(x) for x in g.integers(0, 6, 3))
        a, b, c = (int(x) for x in g.integers(-5, 3, 3))
        K = np.array([[A, c, b], [c, B, a], [b, a, C]])
        lowest = np.einsum("pi,ij,pj->p", pts, K, pts).min()
        r = pp.quadratic_positivity(chang_net(A, B, C, a, b, c))
        if r.positive:
            assert lowest >= 0
        if lowest < 0:
            assert not r.positive


# ---------------------------------------------------------------------------------------------
# C7.3 copositive matrices; 2 x 2; 3 x 3 copositive <=> its quadratic patch is positive
# ---------------------------------------------------------------------------------------------


def test_C7_3_two_by_two_criterion():
    for a11, a12, a22 in itertools.product([-1, 0, 1, 4], [-3, -2, -1, 0, 2], [-1, 0, 1, 4]):
        by_hand = a11 >= 0 and a22 >= 0 and (a12 >= 0 or a12 * a12 <= a11 * a22)  # a12 + sqrt(a11 a22) >= 0
        assert copositive.copositive_2x2([[a11, a12], [a12, a22]]) == by_hand
        assert positivity.quadratic_is_positive([F(a11), F(a12), F(a22)], strict=False) == by_hand  # Theorem 2.1


def test_C7_3_a_3x3_matrix_is_copositive_iff_its_patch_is_positive():
    g = rng(9)
    for _ in range(300):
        K = g.integers(-4, 5, size=(3, 3))
        K = np.triu(K) + np.triu(K, 1).T
        net = copositive.to_bnet(K)
        assert list(net) == [K[0, 0], K[0, 1], K[0, 2], K[1, 1], K[1, 2], K[2, 2]]  # A, c, b, B, a, C
        assert np.array_equal(triangular.quadratic_form(ref.fractions(net)), K)
        assert copositive.is_copositive(K) == pp.quadratic_positivity(net).positive
        u = ref.random_point(g)
        assert ref.patch(ref.unflat(list(net), 2), u) == form(K, u)


# ---------------------------------------------------------------------------------------------
# C7.T7.2 Hadeler's theorem
# ---------------------------------------------------------------------------------------------


def test_C7_T7_2_hadeler_is_equivalent_to_copositivity():
    g = rng(10)
    pts = simplex_grid(50, 3)
    for _ in range(400):
        A, B, C = (int(x) for x in g.integers(0, 6, 3))
        a, b, c = (int(x) for x in g.integers(-5, 3, 3))
        K = np.array([[A, c, b], [c, B, a], [b, a, C]])
        h = copositive.hadeler(K)
        assert h.copositive == copositive.is_copositive(K) == pp.quadratic_positivity(chang_net(A, B, C, a, b, c)).positive
        if h.copositive:
            assert np.einsum("pi,ij,pj->p", pts, K, pts).min() >= 0


def test_C7_T7_2_proof_identities():
    """With B = p^2, C = q^2 (so sqrt(BC) = pq) the identities of the proof are exact in Fractions."""
    g = rng(11)
    for _ in range(100):
        p, q, r = (F(int(x), int(y)) for x, y in zip(g.integers(1, 7, 3), g.integers(1, 4, 3)))
        A, B, C = r * r, p * p, q * q
        a, b, c = (F(int(x), 3) for x in g.integers(-9, 10, 3))
        sA, sB, sC, sBC = r, p, q, p * q
        # necessity: Aa + A sqrt(BC) + b sqrt(AB) + c sqrt(AC) - (b + sqrt(AC))(c + sqrt(AB)) = Aa - bc
        assert A * a + A * sBC + b * sA * sB + c * sA * sC - (b + sA * sC) * (c + sA * sB) == A * a - b * c
        # sufficiency: (13) + (14) = 2 (Aa - bc)(sqrt(BC) + a)
        lhs13 = A * B * C + A * a * a - B * b * b - C * c * c + 2 * a * A * sBC - 2 * b * c * sBC
        lhs14 = A * a * a + B * b * b + C * c * c - A * B * C - 2 * a * b * c
        assert lhs13 + lhs14 == 2 * (A * a - b * c) * (sBC + a)
        # (13) is (sqrt(ABC) + a sqrt(A))^2 - (b sqrt(B) + c sqrt(C))^2
        assert lhs13 == (sA * sBC + a * sA) ** 2 - (b * sB + c * sC) ** 2


def test_C7_T7_2_each_condition_is_needed():
    # I fails: a + sqrt(BC) = -2 + 1 < 0
    assert not copositive.hadeler([[1, 0, 0], [0, 1, -2], [0, -2, 1]]).condition_I
    # I holds, IIa and IIb fail: A = B = C = 1, a = b = c = -3/5
    t = F(-3, 5)
    h = copositive.hadeler([[1, t, t], [t, 1, t], [t, t, 1]])
    assert h.condition_I and h.condition_IIa is False and h.condition_IIb is False and not h.copositive
    assert form([[1, t, t], [t, 1, t], [t, t, 1]], (F(1, 3),) * 3) == (1 + 2 * t) / 3 < 0  # (3 + 6t) / 9
    # IIb without IIa (a = b = c = -1/2, det = 0) and IIa without IIb (Chang's A of C7.E1, det = -1)
    h = copositive.hadeler([[1, F(-1, 2), F(-1, 2)], [F(-1, 2), 1, F(-1, 2)], [F(-1, 2), F(-1, 2), 1]])
    assert (h.condition_IIa, h.condition_IIb, h.copositive) == (False, True, True)
    h = copositive.hadeler([[3, 2, -2], [2, 1, -1], [-2, -1, 2]])
    assert (h.condition_IIa, h.condition_IIb, h.copositive) == (True, False, True)


# ---------------------------------------------------------------------------------------------
# C7.4 n x n: the simplex (Micchelli & Pinkus), the reduction of a 4 x 4 matrix on the tetrahedron
# ---------------------------------------------------------------------------------------------


def test_C7_4_copositivity_is_positivity_of_a_quadratic_patch_on_the_simplex():
    g = rng(12)
    alphas = [a for a in itertools.product(range(3), repeat=4) if sum(a) == 2][::-1]  # 2000, 1100, ...
    pts = simplex_grid(16, 4)
    for _ in range(60):
        K = g.integers(-3, 5, size=(4, 4))
        K = np.triu(K) + np.triu(K, 1).T
        net = copositive.to_bnet(K)
        for x in pts[::37]:
            bernstein = sum(F(int(b)) * F(2, math.prod(math.factorial(e) for e in al)) * math.prod(int(xi) ** e for xi, e in zip(x, al))
                            for b, al in zip(net, alphas))
            assert bernstein == form(K, x)
        if copositive.is_copositive(K):
            assert np.einsum("pi,ij,pj->p", pts, K, pts).min() >= 0


def test_C7_4_segment_from_T0_and_the_matrix_B():
    g = rng(13)
    for _ in range(50):
        K = g.integers(-4, 5, size=(4, 4))
        K = np.triu(K) + np.triu(K, 1).T
        a00, v, A = int(K[0, 0]), K[0, 1:], K[1:, 1:]
        u = [F(int(x)) for x in g.integers(0, 5, 3)]
        t = F(int(g.integers(0, 9)), 8)
        phi = sum(F(int(vi)) * ui for vi, ui in zip(v, u))  # (22)
        Q = form(A, u)
        # (20): the form on (1 - t, t u)
        x = [1 - t] + [t * ui for ui in u]
        assert form(K, x) == a00 * (1 - t) ** 2 + 2 * phi * t * (1 - t) + Q * t**2
        # (23), (24): a00 u^T A u - phi^2 = u^T B u with B = a00 A - v v^T
        Bm = a00 * A - np.outer(v, v)
        assert form(Bm, u) == a00 * Q - phi**2
        assert copositive.reduction_step(K, pivot=0).B.tolist() == Bm.tolist()


def test_C7_4_case_2_the_triangle_T1_Q2_Q3_and_Z_D():
    # a01 < 0 <= a02, a03: Q2, Q3 are the zeros of phi on T1T2, T1T3, and u = Z D v maps the simplex onto T1 Q2 Q3
    a01, a02, a03 = -3, 1, 2
    Q2 = (F(a02, a02 - a01), F(-a01, a02 - a01), 0)
    Q3 = (F(a03, a03 - a01), 0, F(-a01, a03 - a01))
    phi = lambda u: a01 * u[0] + a02 * u[1] + a03 * u[2]  # noqa: E731
    assert phi(Q2) == phi(Q3) == 0 and sum(Q2) == sum(Q3) == 1
    Z = [[1, a02, a03], [0, -a01, 0], [0, 0, -a01]]  # (27)
    D = [1, F(1, a02 - a01), F(1, a03 - a01)]
    for col, P in zip(range(3), ((1, 0, 0), Q2, Q3)):
        assert tuple(Z[r][col] * D[col] for r in range(3)) == P  # the columns of Z D are T1, Q2, Q3
    K = np.array([[4, a01, a02, a03], [a01, 3, 2, -2], [a02, 2, 1, -1], [a03, -2, -1, 2]])
    step = copositive.reduction_step(K, pivot=0)
    assert step.case == 2 and step.Z[0].tolist() == Z


def test_C7_4_cases_1_to_4_and_the_theorem():
    """The four cases by the signs of (a01, a02, a03); A0 copositive iff a00 >= 0, A and every Z^T B Z are."""
    g = rng(14)
    seen = set()
    for _ in range(400):
        K = g.integers(-3, 5, size=(4, 4))
        K = np.triu(K) + np.triu(K, 1).T
        step = copositive.reduction_step(K, pivot=0)
        negatives = sum(int(x) < 0 for x in K[0, 1:])
        zeros = sum(int(x) == 0 for x in K[0, 1:])
        assert step.case == {0: 1, 1: 2, 2: 3, 3: 4}[negatives]
        # Chang: no piece (1°), one triangle (2°), two triangles (3°; one when a01 = 0 makes the second flat), B (4°)
        assert len(step.pieces) == {1: 0, 2: 1, 3: 2 - (zeros > 0), 4: 1}[step.case]
        seen.add(step.case)
        parts = step.a00 >= 0 and all(copositive.is_copositive(M) for M in step.matrices)
        assert parts == copositive.is_copositive(K)
    assert seen == {1, 2, 3, 4}


# ---------------------------------------------------------------------------------------------
# C7.E1 the worked 4 x 4 example
# ---------------------------------------------------------------------------------------------


def test_C7_E1_chang_worked_example():
    M = [[2, -2, -1, 2], [-2, 3, 2, -3], [-1, 2, 1, 1], [2, -3, 1, 4]]
    step = copositive.reduction_step(M, pivot=3)  # swap the 1st and 4th rows and columns
    A0 = [[4, -3, 1, 2], [-3, 3, 2, -2], [1, 2, 1, -1], [2, -2, -1, 2]]
    assert step.matrix.tolist() == A0 and step.a00 == 4
    assert step.A.tolist() == [[3, 2, -2], [2, 1, -1], [-2, -1, 2]]
    B = [[3, 11, -2], [11, 3, -6], [-2, -6, 4]]
    Z = [[1, 1, 2], [0, 3, 0], [0, 0, 3]]
    ZtBZ = [[3, 36, 0], [36, 96, 12], [0, 12, 24]]
    assert (np.array(Z).T @ np.array(B) @ np.array(Z)).tolist() == ZtBZ  # Chang's product, by numpy
    assert (4 * np.array(A0)[1:, 1:] - np.outer([-3, 1, 2], [-3, 1, 2])).tolist() == B  # (24), by numpy
    assert step.case == 2 and step.B.tolist() == B and step.Z[0].tolist() == Z and step.pieces[0].tolist() == ZtBZ
    assert len(step.pieces) == 1
    # A satisfies I and IIa (not IIb); Z^T B Z has no negative entry: A0, and so M, is copositive
    h = copositive.hadeler(step.A)
    assert h.condition_I and h.condition_IIa and not h.condition_IIb
    assert all(x >= 0 for row in ZtBZ for x in row)
    assert copositive.is_copositive(M) and copositive.is_copositive(A0)
    assert copositive.decide(M, method="reduction").copositive
    assert copositive.reduction_step(M).order == (3, 1, 2, 0)  # the default pivot is Chang's choice too
    # it is not PSD and has negative entries: neither easy certificate applies
    assert np.linalg.eigvalsh(np.array(M, dtype=float)).min() < 0
    assert np.linalg.det(np.array(step.A, dtype=float)) < 0
