"""Tests of cagd.patch_positivity: Wang & Liu's condition, Chang's quadratic decision and the
certificate for any degree, each against the minimum of the patch on a dense grid (computed
here from the definition, in integers or Fractions where it decides a sign) and against
witnesses evaluated with tests/triangle_reference.py.
"""

from __future__ import annotations

import math
from fractions import Fraction

import numpy as np
import pytest

import triangle_reference as ref
from cagd import patch_positivity as pp
from cagd import triangular

F = Fraction


def rng(offset: int):
    return np.random.default_rng(7100 + offset)


def integer_grid(m: int) -> np.ndarray:
    """The points (i, j, k), i + j + k = m: m times the area coordinates of a grid on T."""
    return np.array([(i, j, m - i - j) for i in range(m + 1) for j in range(m + 1 - i)], dtype=np.int64)


def grid_values(net, n: int, m: int) -> np.ndarray:
    """m^n times the patch at the grid points, exactly (int64; n!/(i!j!k!) b u1^i u2^j u3^k summed)."""
    g = integer_grid(m)
    out = np.zeros(len(g), dtype=np.int64)
    for b, (i, j, k) in zip(np.asarray(net).tolist(), ref.triples(n)):
        if b:
            out += int(b) * ref.trinomial(n, i, j, k) * g[:, 0] ** i * g[:, 1] ** j * g[:, 2] ** k
    return out


def float_grid_min(net, m: int = 60) -> float:
    u = integer_grid(m) / m
    return float(triangular.evaluate(np.asarray(net, dtype=float), u).min())


def assert_witness(net, result, *, strict: bool):
    """The witness is a point of T where the patch (from the definition) is < 0 (<= 0 if strict)."""
    u = result.witness
    assert u is not None and all(isinstance(t, Fraction) and t >= 0 for t in u) and sum(u) == 1
    n = triangular.degree(np.asarray(net, dtype=object))
    value = ref.patch(ref.unflat([F(b) for b in np.asarray(net, dtype=object).tolist()], n), tuple(u))
    assert (value <= 0) if strict else (value < 0)
    assert value == result.value


def biased_quadratic(g) -> np.ndarray:
    """Corners in 0..6, edges in -6..2 (mostly negative): every branch of Chang's procedure occurs."""
    A, B, C = (int(x) for x in g.integers(0, 7, size=3))
    a, b, c = (int(x) for x in g.integers(-6, 3, size=3))
    return np.array([A, c, b, B, a, C])


# ---------------------------------------------------------------------------------------------
# C7.1: the coefficient test
# ---------------------------------------------------------------------------------------------


def test_net_positive():
    assert pp.net_positive([0, 1, 2]) and not pp.net_positive([0, 1, 2], strict=True)
    assert pp.net_positive([1, 2, 3], strict=True)
    assert not pp.net_positive([1, -1e-300, 1])
    assert pp.net_positive([F(1, 3)] * 6, strict=True)


# ---------------------------------------------------------------------------------------------
# Wang & Liu
# ---------------------------------------------------------------------------------------------


def test_wang_liu_never_says_positive_for_a_patch_negative_somewhere():
    g = rng(1)
    held = 0
    for _ in range(600):
        n = int(g.integers(1, 6))
        N = triangular.count(n)
        net = g.integers(-3, 8, size=N)  # mostly positive, some negative coefficients
        corners = [0, N - n - 1, N - 1]
        net[corners] = g.integers(0, 12, size=3)
        r = pp.wang_liu(net)
        if r.holds:
            held += 1
            assert grid_values(net, n, 30).min() >= 0, net.tolist()  # exact, at 496 points
            assert pp.certify_positive(net, max_pieces=300).status != "not positive"
    assert held >= 100


def test_wang_liu_values_against_the_formula():
    g = rng(2)
    for _ in range(100):
        n = int(g.integers(1, 6))
        net = [F(int(x), int(y)) for x, y in zip(g.integers(-9, 9, triangular.count(n)), g.integers(1, 5, triangular.count(n)))]
        r = pp.wang_liu(np.array(net, dtype=object))
        triples = ref.triples(n)
        fact = math.factorial
        corner = {0: (n, 0, 0), 1: (0, n, 0), 2: (0, 0, n)}
        for which in range(3):
            expected = net[triples.index(corner[which])] + fact(n - 1) * sum(
                F(t[which], fact(t[0]) * fact(t[1]) * fact(t[2])) * b for b, t in zip(net, triples) if b < 0)
            assert r.values[which] == expected


def test_wang_liu_float_net_is_judged_exactly():
    # A + b + c = 1 - 0.5 - 0.5 = 0 exactly in binary: holds; 0.1 + 0.2 is not 0.3 in binary
    assert pp.wang_liu([1.0, -0.5, -0.5, 1.0, -0.5, 1.0]).holds
    r = pp.wang_liu([0.3, -0.1, -0.2, 1.0, 0.0, 1.0])
    assert r.holds == (F(0.3) - F(0.1) - F(0.2) >= 0)
    assert isinstance(r.values[0], float)


# ---------------------------------------------------------------------------------------------
# Chang's decision for quadratic patches
# ---------------------------------------------------------------------------------------------


def test_quadratic_decision_against_the_dense_grid_minimum():
    g = rng(3)
    m = 72
    missed = 0
    seen = set()
    for t in range(1000):
        net = biased_quadratic(g) if t % 3 else g.integers(-3, 4, size=6)
        values = grid_values(net, 2, m)  # m^2 times the patch at 2701 points: exact
        for strict in (False, True):
            r = pp.quadratic_positivity(net, strict=strict)
            seen.add((strict, r.decided_by))
            if r.positive:
                assert (values.min() > 0) if strict else (values.min() >= 0), (net.tolist(), strict)
            else:
                assert_witness(net, r, strict=strict)
                if ((values.min() > 0) if strict else (values.min() >= 0)):
                    missed += 1  # the bad region falls between the grid points: the witness is exact
    assert missed <= 30
    branches = {"A >= 0", "B >= 0", "C >= 0", "a + sqrt(BC) >= 0", "b + sqrt(CA) >= 0", "c + sqrt(AB) >= 0",
                "at most one of a, b, c < 0", "Aa - bc >= 0", "Bb - ca >= 0", "Cc - ab >= 0", "det K >= 0 (9)"}
    assert {name for strict, name in seen if not strict} == branches  # every branch was exercised


def test_quadratic_decision_on_fractions_at_the_boundary():
    # A = B = C = 1, a = b = c = -1/2: (3/2) I - J/2 is PSD and singular: positive, not strictly
    half = F(1, 2)
    net = np.array([1, -half, -half, 1, -half, 1], dtype=object)
    r = pp.quadratic_positivity(net)
    assert r.positive and r.decided_by == "det K >= 0 (9)" and r.determinant.value == 0
    s = pp.quadratic_positivity(net, strict=True)
    assert not s.positive and s.decided_by == "det K > 0 (9)"
    assert s.witness.tolist() == [F(1, 3)] * 3 and s.value == 0
    # one part in 10^30 more negative breaks positivity; floats could not see it
    e = F(1, 10**30)
    r = pp.quadratic_positivity(np.array([1, -half - e, -half - e, 1, -half - e, 1], dtype=object))
    assert not r.positive and r.value < 0


def test_quadratic_decision_reports_every_condition():
    r = pp.quadratic_positivity([4, -1, -3, 1, 1, 3])  # A=4, c=-1, b=-3, B=1, a=1, C=3
    assert r.coefficients == {"A": 4, "B": 1, "C": 3, "a": 1, "b": -3, "c": -1}
    assert [c.holds for c in r.boundary] == [True] * 6
    assert r.negative == ("b", "c") and r.vertex == "T1"
    assert r.corner.value == 4 * 1 - (-3) * (-1)  # Aa - bc = 1
    assert r.determinant.value == 4 * 1 * 3 + 2 * 1 * (-3) * (-1) - 4 * 1 - 1 * 9 - 3 * 1  # = 2
    # a and b negative: the corner is T3 and its condition Cc - ab
    r = pp.quadratic_positivity([3, 1, -1, 3, -2, 3])  # A=3, c=1, b=-1, B=3, a=-2, C=3
    assert r.vertex == "T3" and r.corner.name == "Cc - ab >= 0" and r.corner.value == 3 * 1 - (-2) * (-1)
    # a boundary failure is named; the witness lies on that edge
    r = pp.quadratic_positivity([1, 0, 0, 1, -2, 1])  # a + sqrt(BC) = -1
    assert r.decided_by == "a + sqrt(BC) >= 0" and r.boundary[3].value == -1.0 and r.witness[0] == 0


def test_quadratic_decision_float_input():
    r = pp.quadratic_positivity([1.0, -0.5, -0.5, 1.0, -0.5, 1.0])
    assert r.positive and isinstance(r.determinant.value, float) and r.determinant.value == 0.0
    r = pp.quadratic_positivity([1.0, -0.6, -0.6, 1.0, -0.6, 1.0])
    assert not r.positive and isinstance(r.value, float) and r.value < 0


# ---------------------------------------------------------------------------------------------
# The certificate for any degree
# ---------------------------------------------------------------------------------------------


def test_certificate_against_the_grid_and_witnesses():
    g = rng(4)
    counts = {}
    for t in range(240):
        n = 1 + t % 6
        net = g.integers(-4, 9, size=triangular.count(n))
        for strict in (False, True):
            r = pp.certify_positive(net, strict=strict, max_pieces=2000)
            counts[r.status] = counts.get(r.status, 0) + 1
            if r.status in ("positive", "strictly positive"):
                lowest = grid_values(net, n, 24).min()
                assert lowest > 0 if strict else lowest >= 0
                areas = [abs(np.linalg.det(tri)) for tri in r.triangles]  # area coordinates: det = area ratio
                assert math.isclose(sum(areas), 1.0, rel_tol=1e-9)
            elif r.status != "undecided":
                assert_witness(net, r, strict=strict)
    assert counts.get("positive", 0) > 30 and counts.get("not positive", 0) > 30


def test_strictly_positive_patches_are_certified():
    """Completeness for strict positivity: shifted random patches with a known positive minimum."""
    g = rng(5)
    for n in range(1, 9):
        for _ in range(4):
            net = g.uniform(-1, 1, triangular.count(n))
            net = net - float_grid_min(net, 80) + 0.05  # min over T is about 0.05 (> 0.04 surely)
            r = pp.certify_positive(net, strict=True)
            assert r.status == "strictly positive", (n, net.tolist())
            e = pp.certify_positive(net, strict=True, elevations=3)
            assert e.status == "strictly positive" and e.pieces <= r.pieces


def test_negative_patches_give_a_witness_where_the_grid_shows_it():
    g = rng(6)
    for n in range(1, 9):
        for _ in range(4):
            net = np.array([F(int(x), 8) for x in g.integers(-16, 17, triangular.count(n))], dtype=object)
            floats = net.astype(float)
            if float_grid_min(floats) < -1e-3:
                r = pp.certify_positive(net)
                assert r.status == "not positive"
                assert_witness(net, r, strict=False)


def test_certificate_budget_and_zeros():
    centre = [1, -1, 0, 2, -1, 1]  # (u1 - u2)^2 + (u2 - u3)^2 = 0 only at the centroid, never a piece vertex
    r = pp.certify_positive(centre, max_depth=12)
    assert r.status == "undecided" and r.depth == 12 and r.witness is None
    assert pp.certify_positive(centre, max_pieces=5).pieces == 5
    assert pp.certify_positive(centre, strict=True).status == "undecided"
    # the zero of (u1 - u2)^2 + u3^2 on the edge T1T2 is at its midpoint, a vertex after one bisection
    assert pp.certify_positive([1, -1, 0, 1, 0, 1]).status == "positive"
    r = pp.certify_positive([1, -1, 0, 1, 0, 1], strict=True)
    assert r.status == "not strictly positive" and r.witness.tolist() == [F(1, 2), F(1, 2), 0] and r.value == 0
    assert pp.certify_positive([3], strict=True).status == "strictly positive"
    assert pp.certify_positive([3]).status == "positive"
    assert pp.certify_positive([0]).status == "positive"
    assert pp.certify_positive([0], strict=True).status == "not strictly positive"
    assert pp.certify_positive([-1]).status == "not positive"


def test_certificate_float_net_is_judged_exactly():
    # elevating in floats perturbs the polynomial: its zero at the centroid becomes a tiny positive minimum
    exact = triangular.elevate(ref.fractions([1, -1, 0, 2, -1, 1]), 1)
    assert pp.certify_positive(exact, max_depth=30).status == "undecided"
    floats = exact.astype(float)
    centroid = ref.patch(ref.unflat([F(x) for x in floats.tolist()], 3), (F(1, 3),) * 3)
    r = pp.certify_positive(floats, max_depth=80)
    assert r.status == ("positive" if centroid >= 0 else "not positive")


def test_quadratic_decision_and_certificate_never_contradict():
    g = rng(7)
    for _ in range(300):
        net = biased_quadratic(g)
        d = pp.quadratic_positivity(net)
        c = pp.certify_positive(net, max_pieces=400)
        assert c.positive is None or c.positive == d.positive


# ---------------------------------------------------------------------------------------------
# Hostile input
# ---------------------------------------------------------------------------------------------


@pytest.mark.parametrize("func", [pp.net_positive, pp.wang_liu, pp.quadratic_positivity, pp.certify_positive])
@pytest.mark.parametrize("bad, error, words", [
    ([1, 2, 3, 4], ValueError, "fits no degree"),
    ([], ValueError, "at least one coefficient"),
    (np.zeros((6, 3)), ValueError, "scalar B-net"),
    ([1, np.nan, 1], ValueError, "finite"),
    ([True, False, True], TypeError, "booleans"),
    (["a", "b", "c"], TypeError, "real numbers"),
    ([[1, 2], [3]], ValueError, "array of numbers"),
])
def test_hostile_nets_are_refused_naming_the_argument(func, bad, error, words):
    with pytest.raises(error, match=words) as info:
        func(bad)
    assert "net" in str(info.value)


def test_degree_and_options_are_checked():
    with pytest.raises(ValueError, match="degree n >= 1"):
        pp.wang_liu([1])
    with pytest.raises(ValueError, match="quadratic, degree n = 2"):
        pp.quadratic_positivity([1, 2, 3])
    with pytest.raises(ValueError, match="quadratic, degree n = 2"):
        pp.quadratic_positivity(np.ones(10))
    with pytest.raises(TypeError, match="strict"):
        pp.quadratic_positivity(np.ones(6), strict=1)
    with pytest.raises(TypeError, match="strict"):
        pp.certify_positive(np.ones(6), strict=None)
    with pytest.raises(ValueError, match="max_depth"):
        pp.certify_positive(np.ones(6), max_depth=-1)
    with pytest.raises(TypeError, match="max_pieces"):
        pp.certify_positive(np.ones(6), max_pieces=2.5)
    with pytest.raises(ValueError, match="max_pieces asks for"):
        pp.certify_positive(np.ones(66), max_pieces=10**9)
    with pytest.raises(TypeError, match="elevations"):
        pp.certify_positive(np.ones(6), elevations="3")


def test_huge_finite_floats_are_decided_exactly():
    big = 1e300
    r = pp.quadratic_positivity([big, -big, -big, big, -big, big])  # a + sqrt(BC) = 0 holds; det = -4 big^3 < 0
    assert not r.positive and r.decided_by == "det K >= 0 (9)" and r.determinant.value == -math.inf
    assert r.value == -big / 3  # at the centroid
    assert pp.certify_positive([big, -big, -big, big, -big, big]).status == "not positive"
