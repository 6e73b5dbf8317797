"""The figures and numbers of Chapter 8 (book/triangle-convexity.md), checked independently of cagd's code paths.

* C8.T8.3 explorer: the surface is the trinomial sum of the chosen net; D1, D2, D3 in the readout
  are recovered from finite differences of the patch along three directions; the conditions
  (11) and the verdict follow from them; the marked pairs of small triangles are those whose
  heights fold the wrong way (written out here);
* C8.T8.8 join: the neighbour's forced rows are the natural extension (the patch of b evaluated
  over T* T2 T3), the worked example's numbers are exact, and the order of continuity in the
  readout is the one the nets have (rows compared with the extension);
* C8.6 split: each piece is the whole patch on its triangle, Chang's centroid numbers (-1/9)
  are exact, and the readouts say convex / weakly convex as the inequalities written out here.
Every numeric claim of the page is checked here with its ID in the test name.
"""

from __future__ import annotations

import math
import re
from fractions import Fraction as F
from pathlib import Path

import numpy as np
import pytest

from cagd import barycentric, convexity, triangular
from cagd.plot.figures import triangle_convexity as tc
from cagd.plot.figures import triangular_patches as tp

PAGE = (Path(__file__).resolve().parents[1] / "book" / "triangle-convexity.md").read_text()


def trinomial(net, u) -> np.ndarray:
    n = triangular.degree(net)
    u = np.atleast_2d(np.asarray(u, dtype=float))
    out = np.zeros(len(u))
    for b, (i, j, k) in zip(net, triangular.indices(n)):
        c = math.factorial(n) // (math.factorial(i) * math.factorial(j) * math.factorial(k))
        out += float(b) * c * u[:, 0] ** i * u[:, 1] ** j * u[:, 2] ** k
    return out


def exact_patch(net, u) -> F:
    n = triangular.degree(net)
    total = F(0)
    for b, (i, j, k) in zip(net, triangular.indices(n)):
        c = math.factorial(n) // (math.factorial(int(i)) * math.factorial(int(j)) * math.factorial(int(k)))
        total += F(b) * c * F(u[0]) ** int(i) * F(u[1]) ** int(j) * F(u[2]) ** int(k)
    return total


def second_derivative(net, u, xi, h=1e-3) -> float:
    u, xi = np.asarray(u, float), np.asarray(xi, float)
    return float((trinomial(net, u + h * xi) - 2 * trinomial(net, u) + trinomial(net, u - h * xi))[0] / h ** 2)


def d_by_differences(net, u) -> np.ndarray:
    """D1, D2, D3 from second derivatives along (0,1,-1), (1,0,-1), (1,-1,0): D2+D3, D1+D3, D1+D2."""
    s23, s13, s12 = (second_derivative(net, u, xi) for xi in ([0, 1, -1], [1, 0, -1], [1, -1, 0]))
    total = (s23 + s13 + s12) / 2
    return np.array([total - s23, total - s13, total - s12])


def _numbers(text):
    return [F(x.replace("−", "-")) for x in re.findall(r"= (−?\d+(?:/\d+)?)", text)]


# -- the page and the figures ----------------------------------------------------------------------

def test_figures_have_ids_captions_alt_texts_and_are_on_the_page():
    for builder, fid in ((tc.convexity_explorer_figure, "C8.T8.3-convexity-explorer"), (tc.join_figure, "C8.T8.8-join"),
                         (tc.split_figure, "C8.6-centroid-split")):
        fig = builder()
        assert fig.id == fid and fid.split("-")[0] in fig.id
        assert len(fig.caption) > 200 and len(fig.alt) > 150
        assert f"show(figures.{builder.__name__}())" in PAGE
        assert getattr(fig, "view", None) is not None


def test_every_C8_id_is_a_label_on_the_page():
    for item in ["C8.1", "C8.T8.1", "C8.T8.2", "C8.T8.3", "C8.2", "C8.T8.4", "C8.3", "C8.T8.5", "C8.4", "C8.T8.6",
                 "C8.5", "C8.T8.7", "C8.T8.8", "C8.6", "C8.7"]:
        assert f"({item})=" in PAGE or f":label: {item}" in PAGE, item


# -- C8.T8.3 explorer ---------------------------------------------------------------------------------

@pytest.mark.parametrize("name", list(tc.EXPLORER_NETS))
def test_C8_T8_3_explorer_shows_the_patch_its_Ds_conditions_and_verdict(name):
    fig = tc.convexity_explorer_figure()
    shown = fig.compute(net=name)
    net = tc.EXPLORER_NETS[name]
    u = triangular.nodes(tp.SAMPLES)
    np.testing.assert_allclose(shown["surface"]["z"], trinomial(net, u), atol=1e-12)
    np.testing.assert_allclose(shown["net"]["z"], [float(x) for x in net])
    # D's by finite differences at an interior point (a quadratic: exact up to rounding)
    d = d_by_differences(net, [0.3, 0.3, 0.4])
    text = shown["readout"]["text"][0]
    nums = _numbers(text)
    np.testing.assert_allclose([float(x) for x in nums[:3]], d, atol=1e-5)
    d1, d2, d3 = (F(round(x)) for x in d)
    expected = [d1 + d3, d2 + d3, d1 * d2 + d2 * d3 + d3 * d1]
    assert nums[3:6] == expected
    convex = all(x >= 0 for x in expected)
    assert ("the patch is convex" in text) == convex and ("the patch is not convex" in text) == (not convex)
    # the net's inequalities (15), written out for n = 2: A + a - b - c and cyclically
    A, c, b, B, a, C = net
    deltas = [A + a - b - c, B + b - c - a, C + c - a - b]
    assert ("the net is convex" in text) == all(x >= 0 for x in deltas)
    assert shown["inequalities"]["text"] == [tc.fmt(x) for x in deltas]
    assert len(shown["failing"]["xs"]) == 2 * sum(x < 0 for x in deltas)
    # (19) for n = 2 is (11) up to the factor 2
    assert ("not weakly convex" not in text) == convex


def test_C8_3_example_numbers():
    """C8.3: D1 = -2, D2 = D3 = 4; (11) gives 2, 8, 0; Delta_1 b_000 = -1; (19) gives (1, 4, 0)."""
    net = tc.EXPLORER_NETS["−u₁² + 2u₂² + 2u₃² (C8.3, fig. 8.5)"]
    assert convexity.d_nets(net)[0].tolist() == [-2, 4, 4]
    np.testing.assert_allclose(d_by_differences(net, [0.2, 0.5, 0.3]), [-2, 4, 4], atol=1e-5)
    assert convexity.conditions([F(-2), F(4), F(4)]).tolist() == [2, 8, 0]
    assert convexity.convex_net_inequalities(net).values.tolist() == [-1, 2, 2]
    assert convexity.weak_convexity(net).tolist() == [[1, 4, 0]]
    assert convexity.decide(net).status == "convex" and not convexity.is_convex_net(net)
    text = tc.convexity_explorer_figure().compute(net="−u₁² + 2u₂² + 2u₃² (C8.3, fig. 8.5)")["readout"]["text"][0]
    assert "Δ₁b₀₀₀ = −1" in text and "weakly convex" in text


def test_C8_T8_2_example_u1_squared_has_D_2_0_0():
    square = np.array([F(1), 0, 0, 0, 0, 0], dtype=object)
    assert convexity.d_nets(square)[0].tolist() == [2, 0, 0]
    np.testing.assert_allclose(d_by_differences(square, [0.2, 0.5, 0.3]), [2, 0, 0], atol=1e-5)


def test_C8_T8_3_page_cubic_witness_second_derivative_minus_12_at_T1():
    b = np.array([F(x) for x in tp.CHANG_CUBIC.astype(int)], dtype=object)
    v = convexity.decide(b)
    assert v.status == "not convex"
    # the stated witness: at T1 along (0, 1, -1), second derivative -12, recomputed by differences
    assert v.point.tolist() == [1, 0, 0] and v.direction.tolist() == [0, 1, -1] and v.value == -12
    assert second_derivative(b, [1, 0, 0], [0, 1, -1]) == pytest.approx(-12, abs=1e-4)


def test_C8_2_number_of_inequalities_and_exercise_8_2():
    for n in (2, 3, 4, 5):
        net = np.zeros(triangular.count(n))
        assert len(convexity.convex_net_inequalities(net).values) == 3 * (n - 1) * n // 2
        assert 3 * n * (n + 1) // 2 - 3 * n == 3 * (n - 1) * n // 2
    assert 3 * 2 * 3 // 2 == 9


def test_C8_T8_4_page_bowl_is_convex_and_stays_so_when_elevated():
    bowl = triangular.elevate(np.array([F(x) for x in [1, 0, 0, 1, 0, 1]], dtype=object))
    assert [str(x) for x in bowl] == ["1", "1/3", "1/3", "1/3", "0", "1/3", "1", "1/3", "1/3", "1"]
    assert convexity.is_convex_net(bowl) and convexity.is_convex_net(triangular.elevate(bowl, 5))


def test_C8_exercises_8_1_and_8_3():
    uv = np.array([F(0), F(1, 2), 0, 0, 0, 0], dtype=object)  # u1 u2
    assert convexity.d_nets(uv)[0].tolist() == [-1, -1, 1]
    assert convexity.conditions(convexity.d_nets(uv)[0]).tolist() == [0, 0, -1]
    assert second_derivative(uv, [0.3, 0.3, 0.4], [1, -1, 0]) == pytest.approx(-2, abs=1e-5)
    for t in (F(-1), F(0), F(1), F(3, 2), F(2), F(5, 2), F(10)):
        net = np.array([F(-1), 0, 0, t, 0, t], dtype=object)
        assert convexity.d_nets(net)[0].tolist() == [-2, 2 * t, 2 * t]
        assert (convexity.decide(net).status == "convex") == (t >= 2) == convexity.is_weakly_convex_net(net)
        assert not convexity.is_convex_net(net)


# -- C8.T8.8 join -----------------------------------------------------------------------------------------

def test_C8_T8_8_worked_example_numbers():
    """T* = (-2, 3/2, 3/2): rows 1,4,3,0; 19/2, 13/2, -3/2; 21, -15/2; the C3 top is -59/4 = B^3(u*)."""
    u_star = tc.STARS["T* = (−2, 3/2, 3/2) (Chang's example)"]
    b = tc.JOIN_CUBIC
    c = convexity.join(b, u_star, 2, np.array([F(0)] * 10, dtype=object))
    assert c.tolist() == [0, 21, F(-15, 2), F(19, 2), F(13, 2), F(-3, 2), 1, 4, 3, 0]
    assert exact_patch(b, u_star) == F(-59, 4) == convexity.extension(b, u_star)[0]
    # the weights of row 2 sum to 1
    assert [4, -6, -6, F(9, 4), F(9, 2), F(9, 4)] == [u_star[0] ** 2, 2 * u_star[0] * u_star[1], 2 * u_star[0] * u_star[2],
                                                     u_star[1] ** 2, 2 * u_star[1] * u_star[2], u_star[2] ** 2]
    assert convexity.continuity_order(b, c, u_star) == 2
    text = tc.join_figure().compute(star="T* = (−2, 3/2, 3/2) (Chang's example)", r="C2")["readout"]["text"][0]
    assert "row 1: 19/2, 13/2, −3/2; row 2: 21, −15/2" in text and text.endswith("C2")


@pytest.mark.parametrize("star", list(tc.STARS))
@pytest.mark.parametrize("r", tc.ORDERS)
def test_C8_T8_8_join_figure_forced_rows_are_the_extension_and_order_is_measured(star, r):
    fig = tc.join_figure()
    shown = fig.compute(star=star, r=r)
    order = tc.ORDERS.index(r)
    u_star = tc.STARS[star]
    b = tc.JOIN_CUBIC
    # the extension by interpolation: the patch of b at the nodes of S_3(T* T2 T3), solved for a net
    Q = np.array([[float(x) for x in u_star], [0, 1, 0], [0, 0, 1]])
    nodes = triangular.nodes(3) @ Q  # area coordinates w.r.t. T of the nodes over T* T2 T3
    M = triangular.basis_matrix(3, triangular.nodes(3))
    ext = np.linalg.solve(M, trinomial(b, nodes))
    c = np.asarray(tc.join_net(u_star, order), dtype=float)
    i = triangular.indices(3)[:, 0]
    np.testing.assert_allclose(c[i <= order], ext[i <= order], atol=1e-9)
    if order < 3:
        assert np.all(np.abs(c[i == order + 1] - ext[i == order + 1]) > 0.1)
    text = shown["readout"]["text"][0]
    assert text.split("join: C")[1].startswith(str(order))
    # the drawn surface: b over T, the neighbour over T* T2 T3 (trinomial sum of its net)
    v = triangular.nodes(tc.JOIN_SAMPLES)
    z = shown["surface"]["z"]
    np.testing.assert_allclose(z[:len(v)], trinomial(b, v), atol=1e-9)
    np.testing.assert_allclose(z[len(v):], trinomial(c, v), atol=1e-9)
    T = tc.star_triangle(u_star)
    np.testing.assert_allclose(np.column_stack([shown["surface"]["x"][len(v):], shown["surface"]["y"][len(v):]]),
                               v @ T, atol=1e-12)
    # near the edge the two agree to order r: the gap at distance h shrinks like h^(r+1)
    edge = 0.5 * (T[1] + T[2])
    normal = T[0] - edge
    gaps = []
    for h in (0.02, 0.01):
        p = edge + h * normal
        inner = trinomial(b, barycentric.coordinates(tp.DOMAIN, p))
        outer = trinomial(c, barycentric.coordinates(T, p))
        gaps.append(abs(outer - inner)[0])
    if order < 3:
        assert gaps[0] / gaps[1] == pytest.approx(2 ** (order + 1), rel=0.2)
    else:
        assert max(gaps) < 1e-9
    # the forced rows curve runs through the neighbour's control points of rows 0..r
    assert len(shown["forced rows"]["z"]) == sum(4 - k for k in range(order + 1))
    assert set(np.round(shown["forced rows"]["z"], 9)) <= set(np.round(c[i <= order], 9))


def test_C8_T8_8_join_figure_frames():
    fig = tc.join_figure()
    assert len(fig.frame_values()) == len(tc.STARS) * 4


# -- C8.6 split -------------------------------------------------------------------------------------------

@pytest.mark.parametrize("point", list(tc.SPLIT_POINTS))
def test_C8_6_split_pieces_are_the_patch_and_readouts_follow_15_and_19(point):
    fig = tc.split_figure()
    shown = fig.compute(point=point)
    P = tc.SPLIT_POINTS[point]
    v = triangular.nodes(tc.JOIN_SAMPLES)
    m = len(v)
    z = shown["surface"]["z"]
    text = shown["readout"]["text"][0].split(";  ")
    for k, T in enumerate(tp.piece_triangles([float(x) for x in P])):
        xy = v @ T
        whole = trinomial(tc.SPLIT_CUBIC, barycentric.coordinates(tp.DOMAIN, xy))
        np.testing.assert_allclose(z[k * m:(k + 1) * m], whole, atol=1e-12)
        # the piece's net, recomputed: de Casteljau's pieces are the patch over T, by interpolation
        Q = np.array([[float(x) for x in P] if s == k else np.eye(3)[s] for s in range(3)])
        net = np.linalg.solve(triangular.basis_matrix(3, triangular.nodes(3)), trinomial(tc.SPLIT_CUBIC, triangular.nodes(3) @ Q))
        # (15) written out on the recomputed net
        b = {tuple(t): x for t, x in zip(triangular.indices(3).tolist(), net)}
        deltas = []
        for (i, j, kk) in triangular.indices(1).tolist():
            deltas += [b[(i + 2, j, kk)] + b[(i, j + 1, kk + 1)] - b[(i + 1, j + 1, kk)] - b[(i + 1, j, kk + 1)],
                       b[(i, j + 2, kk)] + b[(i + 1, j, kk + 1)] - b[(i, j + 1, kk + 1)] - b[(i + 1, j + 1, kk)],
                       b[(i, j, kk + 2)] + b[(i + 1, j + 1, kk)] - b[(i + 1, j, kk + 1)] - b[(i, j + 1, kk + 1)]]
        convex = all(x >= -1e-12 for x in deltas)
        assert ("net not convex" not in text[k]) == convex
        assert text[k].endswith(" weakly convex") and "not weakly" not in text[k]
    assert len(shown["failing"]["xs"]) == 2 * sum(len(p.inequalities.failing)
                                                  for p in convexity.split_convexity(tc.SPLIT_CUBIC, P))


def test_C8_6_centroid_numbers():
    """The centroid split of u1^2 + u2^2 + u3^2 (degree 3): each piece fails (15) three times by -1/9, across edges parallel to its outer edge."""
    pieces = convexity.split_convexity(tc.SPLIT_CUBIC)
    assert pieces[0].net.tolist() == [F(1, 3), F(1, 3), F(1, 3), F(5, 9), F(2, 9), F(5, 9), 1, F(1, 3), F(1, 3), 1]
    for k, p in enumerate(pieces):
        values = p.inequalities.values
        assert sorted(values[p.inequalities.failing].tolist()) == [F(-1, 9)] * 3
        assert not p.convex and p.weakly_convex
        # all three are folds across edges parallel to the piece's outer edge (opposite P, its vertex k)
        assert p.inequalities.kind[p.inequalities.failing].tolist() == [k + 1] * 3


def test_C8_6_grandine_numbers():
    net, u_star, o = convexity.grandine_example(3)
    assert np.array_equal(net, tc.SPLIT_CUBIC)
    assert all(x == F(1, 3) for x in convexity.second_differences(net).ravel())
    assert o.forced[:, 1].tolist() == [F(-2, 3)] * 2 and not o.neighbour_can_be_convex
    assert u_star.tolist() == [-1, F(-1, 2), F(5, 2)]


# -- C8.4 net lines ---------------------------------------------------------------------------------------

def lines_by_indices(net, d):
    """Net line m of direction d from the (i, j, k) of the net (Chang C8.4): d = 3 holds k = n - m, i ascending;
    d = 1 holds i = n - m, j ascending; d = 2 holds j = n - m, k ascending."""
    n = triangular.degree(net)
    b = {tuple(t): x for t, x in zip(triangular.indices(n).tolist(), net)}
    out = []
    for m in range(n + 1):
        if d == 3:
            out.append([b[(s, m - s, n - m)] for s in range(m + 1)])
        elif d == 1:
            out.append([b[(n - m, s, m - s)] for s in range(m + 1)])
        else:
            out.append([b[(m - s, n - m, s)] for s in range(m + 1)])
    return out


def bernstein_sum(coefficients, t):
    m = len(coefficients) - 1
    return sum(float(c) * math.comb(m, l) * t ** l * (1 - t) ** (m - l) for l, c in enumerate(coefficients))


def node_xyz(net, triple):
    n = triangular.degree(net)
    b = {tuple(t): x for t, x in zip(triangular.indices(n).tolist(), net)}
    xy = np.array(triple, dtype=float) / n @ tp.DOMAIN
    return [xy[0], xy[1], float(b[tuple(triple)])]


@pytest.mark.parametrize("name", list(tc.NET_LINE_NETS))
@pytest.mark.parametrize("d", tc.DIRECTIONS)
def test_C8_4_net_lines_figure_draws_the_lines_and_their_polygons(name, d):
    fig = tc.net_lines_figure()
    shown = fig.compute(net=name, direction=d)
    net, d = tc.NET_LINE_NETS[name], int(d)
    lines = lines_by_indices(net, d)
    # the surface is the patch
    np.testing.assert_allclose(shown["surface"]["z"], trinomial(net, triangular.nodes(tp.SAMPLES)), atol=1e-12)
    # the highlighted 3-D curves: line m through its net points, in order
    n = 3
    for m in range(1, n + 1):
        triples = [(s, m - s, n - m) if d == 3 else (n - m, s, m - s) if d == 1 else (m - s, n - m, s)
                   for s in range(m + 1)]
        expected = np.array([node_xyz(net, t) for t in triples])
        got = np.column_stack([shown[f"line {m}"][c] for c in "xyz"])
        np.testing.assert_allclose(got, expected, atol=1e-12)
    # the other lines: those of the two other directions
    others = sorted(tuple(np.round(np.asarray(shown[f"other {k}"]["z"], float), 9)) for k in range(tc.OTHER_LINES))
    expected = sorted(tuple(np.round([float(x) for x in line], 9)) for e in (1, 2, 3) if e != d
                      for line in lines_by_indices(net, e)[1:])
    assert others == expected
    # the flat plot: the coefficients as polygons over [0, 1], and their Bernstein polynomials
    t = np.linspace(0, 1, tc.LINE_SAMPLES)
    for m, line in enumerate(lines):
        np.testing.assert_allclose(shown["polygons"]["ys"][m], [float(x) for x in line])
        np.testing.assert_allclose(shown["polygons"]["xs"][m], np.linspace(0, 1, m + 1))
        np.testing.assert_allclose(shown["line curves"]["ys"][m], bernstein_sum(line, t), atol=1e-12)
    assert shown["polygons"]["color"] == shown["line curves"]["color"]
    # the readout: (24) on every line, and the net's (weak) convexity
    text = shown["readout"]["text"][0]
    convex_lines = all(line[l] - 2 * line[l + 1] + line[l + 2] >= 0 for line in lines for l in range(len(line) - 2))
    assert text.startswith(f"all net lines of direction {d} are convex") == convex_lines
    assert text.startswith("not all net lines") == (not convex_lines)
    weak = "not weakly convex" not in text
    if weak:  # C8.4: a weakly convex net has convex net lines in all three directions
        assert convex_lines
    assert weak == (name in list(tc.NET_LINE_NETS)[:2])
    assert ("the net is convex" in text) == (name == list(tc.NET_LINE_NETS)[0])


def test_C8_4_net_lines_numbers():
    """The saddle 2u1u2 fails (24) in direction 3 only, by -2/3; Chang's cubic in directions 1 and 2."""
    saddle = tc.NET_LINE_NETS["2u₁u₂: a saddle"]
    text = tc.net_lines_figure().compute(net="2u₁u₂: a saddle", direction="3")["readout"]["text"][0]
    assert "line 2: second differences −2/3; line 3: second differences −2/3, −2/3" in text
    assert [convexity.net_lines_convex(saddle, d) for d in (1, 2, 3)] == [True, True, False]
    cubic = tc.NET_LINE_NETS["Chang's cubic (C5.T5.1)"]
    assert [convexity.net_lines_convex(cubic, d) for d in (1, 2, 3)] == [False, False, True]
    assert len(tc.net_lines_figure().frame_values()) == 12


# -- C8.6 Grandine -----------------------------------------------------------------------------------------

@pytest.mark.parametrize("star", list(tc.GRANDINE_STARS))
def test_C8_6_grandine_figure_forced_rows_and_readout(star):
    fig = tc.grandine_figure()
    shown = fig.compute(star=star)
    u_star = tc.GRANDINE_STARS[star]
    b = tc.GRANDINE_NET
    # the neighbour's net: rows 0 and 1 are the extension, recomputed by interpolation
    Q = np.array([[float(x) for x in u_star], [0, 1, 0], [0, 0, 1]])
    ext = np.linalg.solve(triangular.basis_matrix(3, triangular.nodes(3)), trinomial(b, triangular.nodes(3) @ Q))
    v = triangular.nodes(tc.JOIN_SAMPLES)
    z = shown["surface"]["z"]
    np.testing.assert_allclose(z[:len(v)], trinomial(b, v), atol=1e-9)
    c = np.asarray(shown["net"]["z"][10:], dtype=float)
    i = triangular.indices(3)[:, 0]
    np.testing.assert_allclose(c[i <= 1], ext[i <= 1], atol=1e-9)
    np.testing.assert_allclose(z[len(v):], trinomial(c, v), atol=1e-9)
    assert sorted(np.round(shown["forced rows"]["z"], 9)) == sorted(np.round(c[i <= 1], 9))
    # the forced differences Delta_2 c_0jk, Delta_3 c_0jk (j + k = 1), written out
    cc = {tuple(t): x for t, x in zip(triangular.indices(3).tolist(), ext)}
    forced = []
    for j, k in ((1, 0), (0, 1)):
        d2 = cc[(0, j + 2, k)] + cc[(1, j, k + 1)] - cc[(0, j + 1, k + 1)] - cc[(1, j + 1, k)]
        d3 = cc[(0, j, k + 2)] + cc[(1, j + 1, k)] - cc[(1, j, k + 1)] - cc[(0, j + 1, k + 1)]
        forced.append((d2, d3))
    text = shown["readout"]["text"][0]
    shown_forced = _numbers_in(text.split("forced by C1: Δ₂c, Δ₃c = ")[1].split(";  ")[0])
    np.testing.assert_allclose([float(x) for x in shown_forced], np.ravel(forced), atol=1e-9)
    negative = min(np.ravel(forced)) < -1e-9
    assert ("no C1 neighbour's net can be convex" in text) == negative
    assert ("the neighbour's net can be convex" in text) == (not negative)
    # the quadrilateral T1 T2 T* T3 is convex iff u2*, u3* >= 0
    assert ("T₁T₂T*T₃ is convex" in text) == (u_star[1] >= 0 and u_star[2] >= 0)
    assert negative == (not (u_star[1] >= 0 and u_star[2] >= 0))


def _numbers_in(text):
    return [F(x.replace("−", "-")) for x in re.findall(r"−?\d+(?:/\d+)?", text)]


def test_C8_6_grandine_figure_numbers():
    text = tc.grandine_figure().compute(star="T* = (−1, −1/2, 5/2) (Grandine's example)")["readout"]["text"][0]
    assert "Δ₂c, Δ₃c = (4/3, −2/3); (4/3, −2/3)" in text and "cannot" not in text
    assert "no C1 neighbour's net can be convex" in text


def test_C8_4_and_C8_6_new_figures_have_captions_alt_texts_and_are_on_the_page():
    for builder, fid in ((tc.net_lines_figure, "C8.4-net-lines"), (tc.grandine_figure, "C8.6-grandine")):
        fig = builder()
        assert fig.id == fid
        assert len(fig.caption) > 200 and len(fig.alt) > 150
        assert f"show(figures.{builder.__name__}())" in PAGE
        assert getattr(fig, "view", None) is not None
