"""The figures of Chapter 6 (book/triangle-bernstein.md) show what cagd says, checked independently.

Everything lives on Chang's triangle T1 = (1, 0), T2 = (0, 1), T3 = (0, 0), where the point
(x, y) has the area coordinates (x, y, 1 - x - y); the references below evaluate B^n f as the
explicit trinomial sum  sum f(i/n, j/n) n!/(i! j! k!) x^i y^j (1 - x - y)^k  (in Fractions where
the book is exact) and never call cagd.

* C6.1, C6.T6.1: the surface is B^n f, its normals (-p_x, -p_y, 1), the B-net polyline runs
  along every edge of S_n(T) with its vertices on the graph of f, the readout is the error;
* C6.2: B^n |x - y| (x + y - 2xy for n = 2), its diagonal section, the chord and the exact
  midpoint test of the readout;
* C6.3 (fig. 6.2): the shaded triangles are the downward ones of the formula, one node of
  S_(n+1) inside each, the others on the boundary;
* C6.3 (8), C6.4: the sections of B^n f and B^(n+1) f and their difference, the readout's extremes;
* C6.T6.8: the iterates (B^n)^k f by an explicit operator matrix, the corner plane, the gap.
"""

from __future__ import annotations

import math
import re
from fractions import Fraction

import numpy as np
import pytest

from cagd.plot import REGISTRY
from cagd.plot.figures import triangle_bernstein as tb

F = Fraction
FIGURE_IDS = ["C6.T6.1-approximation", "C6.2-abs-counterexample", "C6.3-downward-triangles", "C6.3-decreasing",
              "C6.T6.8-iterates"]


def triples(n: int):
    return [(i, j, n - i - j) for i in range(n, -1, -1) for j in range(n - i, -1, -1)]


def trinomial(n, i, j, k) -> int:
    return math.factorial(n) // (math.factorial(i) * math.factorial(j) * math.factorial(k))


def bernstein_xy(f, n: int, x, y):
    """B^n f at the points (x, y) of Chang's triangle, from definition (1), in floats."""
    x, y = np.asarray(x, dtype=float), np.asarray(y, dtype=float)
    z = 1 - x - y
    return sum(f(i / n, j / n) * trinomial(n, i, j, k) * x**i * y**j * z**k for i, j, k in triples(n))


def bernstein_exact(f, n: int, x: Fraction, y: Fraction) -> Fraction:
    z = 1 - x - y
    return sum((f(F(i, n), F(j, n)) * trinomial(n, i, j, k) * x**i * y**j * z**k for i, j, k in triples(n)), F(0))


def grid(m: int) -> tuple[np.ndarray, np.ndarray]:
    """The points (i/m, j/m), i + j <= m, of the triangle."""
    points = np.array([(i / m, j / m) for i in range(m + 1) for j in range(m + 1 - i)])
    return points[:, 0], points[:, 1]


def numbers(text: str) -> list[float]:
    return [float(v.replace("−", "-")) for v in re.findall(r"−?\d+\.\d+", text)]


def lattice(x, y, n: int) -> np.ndarray:
    """(i, j) of points (i/n, j/n), checked to be nodes of S_n(T)."""
    ij = np.column_stack([np.asarray(x) * n, np.asarray(y) * n])
    assert np.allclose(ij, np.round(ij), atol=1e-9) and np.all(ij.sum(axis=1) <= n + 1e-9)
    return np.round(ij).astype(int)


def assert_every_edge_once_or_more(x, y, n: int):
    """The polyline steps along edges of S_n(T) only, and covers all 3n(n+1)/2 of them."""
    ij = lattice(x, y, n)
    steps = np.diff(ij, axis=0)
    k_steps = -steps.sum(axis=1)
    assert np.all(np.abs(steps).sum(axis=1) + np.abs(k_steps) == 2), "a step that is not an edge of S_n(T)"
    edges = {tuple(sorted((tuple(a), tuple(b)))) for a, b in zip(ij[:-1].tolist(), ij[1:].tolist())}
    assert len(edges) == 3 * n * (n + 1) // 2


def test_the_five_figures_are_registered_with_captions_and_alt_texts():
    for fid in FIGURE_IDS:
        fig = REGISTRY[fid]()
        assert fig.id == fid and len(fig.caption) > 100 and len(fig.alt) > 100
        in_3d = fid not in ("C6.3-decreasing", "C6.3-downward-triangles")  # the two flat plots
        assert (getattr(fig, "view", None) is not None) == in_3d


# -- C6.1, C6.T6.1 --------------------------------------------------------------------------------

@pytest.mark.parametrize("n", [1, 2, 5, 12])
def test_C6_T6_1_surface_is_the_bernstein_polynomial_with_its_net_on_the_graph_of_f(n):
    fig = tb.approximation_figure()
    shown = fig.compute(n=n)
    s = shown["surface"]
    np.testing.assert_allclose(s["z"], bernstein_xy(tb.hill, n, s["x"], s["y"]), atol=1e-12)
    lattice(s["x"], s["y"], tb.SAMPLES)  # sampled at the nodes of S_16(T)
    h = 1e-6  # the normal (-p_x, -p_y, 1), against central differences of the explicit polynomial
    for column, (dx, dy) in (("nx", (h, 0)), ("ny", (0, h))):
        slope = (bernstein_xy(tb.hill, n, s["x"] + dx, s["y"] + dy)
                 - bernstein_xy(tb.hill, n, s["x"] - dx, s["y"] - dy)) / (2 * h)
        np.testing.assert_allclose(s[column], -slope, atol=1e-6)
    assert np.all(np.asarray(s["nz"]) == 1)
    # C6.1: the B-net's vertices are the points (P_ijk, f(P_ijk)) of the graph of f
    net = shown["net"]
    np.testing.assert_allclose(net["z"], tb.hill(net["x"], net["y"]), atol=1e-15)
    assert_every_edge_once_or_more(net["x"], net["y"], n)
    # the graph of f along the lines of S_4(T): on the graph, through every node of S_4
    graph = shown["f"]
    np.testing.assert_allclose(graph["z"], tb.hill(graph["x"], graph["y"]), atol=1e-15)
    on = {(round(a * 4, 9), round(b * 4, 9)) for a, b in zip(graph["x"], graph["y"])}
    assert {(float(i), float(j)) for i, j, _ in triples(4)} <= on
    # the readout: the largest error on the points (i/40, j/40)
    x, y = grid(40)
    error = np.max(np.abs(bernstein_xy(tb.hill, n, x, y) - tb.hill(x, y)))
    assert numbers(shown["readout"]["text"][0]) == [pytest.approx(error, abs=5e-4)]


def test_C6_T6_1_the_readout_error_decreases_with_n():  # C6.T6.1 on the figure's grid of n
    fig = tb.approximation_figure()
    errors = [numbers(fig.compute(n=n)["readout"]["text"][0])[0] for n in range(1, tb.MAX_N + 1)]
    assert all(a > b for a, b in zip(errors, errors[1:]))


# -- C6.2 ----------------------------------------------------------------------------------------

def test_C6_2_figure_at_n_2_shows_x_plus_y_minus_2xy_and_the_failed_midpoint_test():
    shown = tb.abs_counterexample_figure().compute(n=2)
    s = shown["surface"]
    np.testing.assert_allclose(s["z"], s["x"] + s["y"] - 2 * s["x"] * s["y"], atol=1e-14)  # Chang's B^2 f
    t = shown["section"]["x"]
    np.testing.assert_allclose(shown["section"]["y"], 2 * t - 2 * t * t, atol=1e-14)
    np.testing.assert_allclose(shown["midpoints"]["y"], [3 / 8, 1 / 4], atol=1e-15)
    assert shown["readout"]["text"][0] == ("n = 2: Bⁿf(¼, ¼) = 3/8 > 1/4 = ½[Bⁿf(0, 0) + Bⁿf(½, ½)]: "
                                           "Bⁿf is not convex")


@pytest.mark.parametrize("n", range(1, 11))
def test_C6_2_figure_section_chord_and_exact_readout(n):
    shown = tb.abs_counterexample_figure().compute(n=n)
    f = lambda x, y: abs(x - y)  # noqa: E731
    s = shown["surface"]
    np.testing.assert_allclose(s["z"], bernstein_xy(f, n, s["x"], s["y"]), atol=1e-12)
    t = np.asarray(shown["section"]["x"])
    np.testing.assert_allclose(shown["section"]["y"], bernstein_xy(f, n, t, t), atol=1e-12)
    d3 = shown["section 3d"]
    np.testing.assert_allclose([d3["x"], d3["y"], d3["z"]], [t, t, shown["section"]["y"]], atol=1e-15)
    ends = [bernstein_exact(f, n, F(0), F(0)), bernstein_exact(f, n, F(1, 2), F(1, 2))]
    middle = bernstein_exact(f, n, F(1, 4), F(1, 4))
    np.testing.assert_allclose(shown["chord"]["y"], [float(e) for e in ends], atol=1e-14)
    np.testing.assert_allclose(shown["chord 3d"]["z"], [float(e) for e in ends], atol=1e-14)
    np.testing.assert_allclose(shown["midpoints"]["y"], [float(middle), float(sum(ends) / 2)], atol=1e-15)
    text = shown["readout"]["text"][0]
    assert f"Bⁿf(¼, ¼) = {middle}" in text and f"{sum(ends) / 2} = ½[" in text
    assert ("not convex" in text) == (middle > sum(ends) / 2) == (n >= 2)
    # the graph of f: two planes, drawn along the boundary and the valley x = y
    g = shown["f"]
    np.testing.assert_allclose(g["z"], np.abs(np.asarray(g["x"]) - g["y"]), atol=1e-15)


# -- C6.3, fig. 6.2 ---------------------------------------------------------------------------------

def _polygons(x, y) -> list[np.ndarray]:
    """NaN-separated polygons of a patch source."""
    points = np.column_stack([x, y])
    cut = np.flatnonzero(np.isnan(points[:, 0]))
    pieces = [piece[~np.isnan(piece[:, 0])] for piece in np.split(points, cut)]
    return [piece for piece in pieces if len(piece)]


def _inside(point, triangle) -> bool:
    (ax, ay), (bx, by), (cx, cy) = triangle
    d = (by - cy) * (ax - cx) + (cx - bx) * (ay - cy)
    l1 = ((by - cy) * (point[0] - cx) + (cx - bx) * (point[1] - cy)) / d
    l2 = ((cy - ay) * (point[0] - cx) + (ax - cx) * (point[1] - cy)) / d
    return min(l1, l2, 1 - l1 - l2) > 1e-9


@pytest.mark.parametrize("n", range(1, 11))
def test_C6_3_shaded_triangles_are_the_downward_ones_with_one_node_of_S_n_plus_1_inside_each(n):
    shown = tb.downward_triangles_figure().compute(n=n)
    triangles = _polygons(shown["downward"]["x"], shown["downward"]["y"])
    # vertices ((i-1)/n, j/n), (i/n, (j-1)/n), (i/n, j/n) for i, j, k >= 1, i + j + k = n + 1
    expected = {tuple(sorted([((i - 1) / n, j / n), (i / n, (j - 1) / n), (i / n, j / n)]))
                for i, j, k in triples(n + 1) if min(i, j, k) >= 1}
    got = {tuple(sorted(map(tuple, np.round(t, 12).tolist()))) for t in triangles}
    rounded = {tuple(tuple(round(c, 12) for c in v) for v in t) for t in expected}
    assert got == rounded and len(triangles) == (n - 1) * n // 2
    inner = np.column_stack([shown["inner nodes"]["x"], shown["inner nodes"]["y"]])
    boundary = np.column_stack([shown["boundary nodes"]["x"], shown["boundary nodes"]["y"]])
    assert len(inner) + len(boundary) == (n + 2) * (n + 3) // 2  # all nodes of S_(n+1)(T)
    assert len(boundary) == 3 * (n + 1)
    assert np.all(np.isclose(boundary[:, 0], 0) | np.isclose(boundary[:, 1], 0) | np.isclose(boundary.sum(axis=1), 1))
    for p in inner:
        assert sum(_inside(p, t[:3]) for t in triangles) == 1
    text = shown["readout"]["text"][0]
    assert text.startswith(f"n = {n}: {(n - 1) * n // 2} downward triangles")
    assert f"of the {(n + 2) * (n + 3) // 2} nodes" in text and f"{3 * (n + 1)} = 3(n + 1) on the boundary" in text


# -- C6.3 (8), C6.T6.3, C6.4 --------------------------------------------------------------------------

@pytest.mark.parametrize("name", sorted(tb.DECREASING))
@pytest.mark.parametrize("n", [1, 2, 5, 12])
def test_C6_3_decreasing_figure_shows_the_sections_and_the_extremes_over_the_triangle(name, n):
    f = tb.DECREASING[name]
    shown = tb.decreasing_figure().compute(f=name, n=n)
    t = np.asarray(shown["f"]["x"])
    np.testing.assert_allclose(shown["f"]["y"], f(t, t), atol=1e-15)
    bn, bnext = bernstein_xy(f, n, t, t), bernstein_xy(f, n + 1, t, t)
    np.testing.assert_allclose(shown["bn"]["y"], bn, atol=1e-12)
    np.testing.assert_allclose(shown["bnext"]["y"], bnext, atol=1e-12)
    np.testing.assert_allclose(shown["gap"]["y"], bn - bnext, atol=1e-12)
    if name.startswith("−xy"):  # C6.4: B^n(-xy) = -(1 - 1/n) xy
        np.testing.assert_allclose(shown["bn"]["y"], -(1 - 1 / n) * t * t, atol=1e-14)
    x, y = grid(40)
    gap = bernstein_xy(f, n, x, y) - bernstein_xy(f, n + 1, x, y)
    above = bernstein_xy(f, n, x, y) - f(x, y)
    # the net of B^n f - B^(n+1) f in degree n + 1: the differences of (7)
    d = [F(i, n + 1) * (f((i - 1) / n, j / n) if i else 0) + F(j, n + 1) * (f(i / n, (j - 1) / n) if j else 0)
         + F(k, n + 1) * (f(i / n, j / n) if k else 0) - f(i / (n + 1), j / (n + 1)) for i, j, k in triples(n + 1)]
    d = np.array([float(v) for v in d])
    shown_numbers = numbers(shown["readout"]["text"][0])
    expected = [gap.min(), gap.max(), above.min(), above.max(), d.min(), d.max()]
    np.testing.assert_allclose(shown_numbers, np.where(np.abs(expected) < 5e-6, 0, expected), atol=6e-6)
    # (8) and C6.T6.3 for the two convex functions, and for -xy as well (C6.4)
    assert gap.min() > -1e-13 and above.min() > -1e-13 and d.min() > -1e-13


# -- C6.T6.8 -------------------------------------------------------------------------------------------

def operator(n: int) -> np.ndarray:
    """M[a, b] = B_b^n(P_a), the basis functions at the nodes, from the definition."""
    nodes = [(i / n, j / n, k / n) for i, j, k in triples(n)]
    return np.array([[trinomial(n, *t) * u[0] ** t[0] * u[1] ** t[1] * u[2] ** t[2] for t in triples(n)]
                     for u in nodes])


def test_C6_T6_8_the_slider_takes_the_stops_1_2_4_to_64():
    (control,) = tb.iterates_figure().controls
    assert control.grid == [1, 2, 4, 8, 16, 32, 64]


@pytest.mark.parametrize("k", [1, 2, 4, 8, 16, 32, 64])
def test_C6_T6_8_iterates_figure_shows_the_k_th_iterate_and_the_corner_plane(k):
    n = tb.ITERATES_N
    shown = tb.iterates_figure().compute(k=k)
    samples = np.array([tb.tilted_hill(i / n, j / n) for i, j, _ in triples(n)])
    net = np.linalg.matrix_power(operator(n), k - 1) @ samples  # (B^n)^(k) f, one B^n per step
    np.testing.assert_allclose(shown["net"]["z"], net, atol=1e-12)
    ij = lattice(shown["net"]["x"], shown["net"]["y"], n)
    assert [tuple(r) for r in ij.tolist()] == [(i, j) for i, j, _ in triples(n)]
    s = shown["surface"]
    z = sum(b * trinomial(n, i, j, kk) * s["x"] ** i * s["y"] ** j * (1 - s["x"] - s["y"]) ** kk
            for b, (i, j, kk) in zip(net, triples(n)))
    np.testing.assert_allclose(s["z"], z, atol=1e-12)
    # the corner plane, drawn as its triangle through (T_i, f(T_i))
    corners = [(1, 0), (0, 1), (0, 0)]
    plane = shown["corner plane"]
    expected = [(x, y, tb.tilted_hill(x, y)) for x, y in corners + corners[:1]]
    np.testing.assert_allclose(np.column_stack([plane["x"], plane["y"], plane["z"]]), expected, atol=1e-15)
    # the readout: the gap between the net and the plane's net u1 f(T1) + u2 f(T2) + u3 f(T3)
    values = [tb.tilted_hill(x, y) for x, y in corners]
    plane_net = np.array([(i * values[0] + j * values[1] + kk * values[2]) / n for i, j, kk in triples(n)])
    gap = np.max(np.abs(net - plane_net))
    text = shown["readout"]["text"][0].replace("−", "-")
    shown_gap = float(re.search(r"is ([\d.]+(?: × 10[⁻⁰¹²³⁴⁵⁶⁷⁸⁹]+)?)", shown["readout"]["text"][0]).group(1)
                      .replace(" × 10", "e").translate(str.maketrans("⁻⁰¹²³⁴⁵⁶⁷⁸⁹", "-0123456789")))
    assert shown_gap == pytest.approx(gap, rel=1e-3)
    assert float(re.search(r"= ([\d.]+) ×", text).group(1)) == pytest.approx(gap / (1 - 1 / n) ** k, abs=1e-4)


def test_C6_T6_8_the_gap_of_the_figure_shrinks_like_1_minus_1_over_n_to_the_k():
    """C6.T6.8: the page says the ratio gap / (1 - 1/n)^k settles at a constant."""
    n = tb.ITERATES_N
    samples = np.array([tb.tilted_hill(i / n, j / n) for i, j, _ in triples(n)])
    values = [tb.tilted_hill(x, y) for x, y in [(1, 0), (0, 1), (0, 0)]]
    plane_net = np.array([(i * values[0] + j * values[1] + k * values[2]) / n for i, j, k in triples(n)])
    M = operator(n)
    ratios = [np.max(np.abs(np.linalg.matrix_power(M, k - 1) @ samples - plane_net)) / (1 - 1 / n) ** k
              for k in (16, 32, 64)]
    assert ratios[0] == pytest.approx(ratios[1], rel=1e-6) and ratios[1] == pytest.approx(ratios[2], rel=1e-6)
    assert ratios[0] > 0.1
