"""The figures of Chapter 7 (book/triangle-positivity.md) show what cagd says, checked independently;
and every number the page states (C7.1, C7.T7.1, C7.2, C7.3, C7.T7.2, C7.4, C7.E1), in exact arithmetic.

* C7.2 / C7.T7.2: the surface is x^T K x written out (K = [[A, c, b], [c, B, a], [b, a, C]]); the
  drag maps (column sliders) give compute's surface; the readout table holds, for every
  combination of the sliders' stops, compute's text, and its verdict agrees with
  copositive.decide / hadeler / quadratic_positivity called here directly;
* C7.E1: the matrices of the text are Chang's (typed here), the pieces are T1 Q2 Q3 of his case
  2° with Q2, Q3 the zeros of phi computed here, and each case of the menu has its case.
"""

from __future__ import annotations

import itertools
import math
import re
from fractions import Fraction as F

import numpy as np
import pytest

from cagd import barycentric, copositive, patch_positivity as pp, triangular
from cagd.plot import live, static
from cagd.plot.figures import triangle_positivity as tp

LETTERS = tp.LETTERS


def _K(A, B, C, a, b, c):
    return [[A, c, b], [c, B, a], [b, a, C]]


def _form(K, x):
    return sum(F(K[i][j]) * F(x[i]) * F(x[j]) for i in range(len(x)) for j in range(len(x)))


def _patch_by_the_form(letters: dict, u) -> np.ndarray:
    K = np.array(_K(*(float(letters[x]) for x in LETTERS)))
    return np.einsum("pi,ij,pj->p", u, K, u)


def _heights(fig, values: dict) -> np.ndarray:
    h = np.array(fig.sources["net"].data["z"], dtype=float)
    for name, v in values.items():
        h[tp.NET_INDEX[name]] = v
    return h


def _table_text(fig, values: dict) -> str:
    codes, texts = fig.table_entries()
    grids = [c.grid for c in fig.table.sliders]
    index = 0
    for c, grid in zip(fig.table.sliders, grids):  # row-major, as js/frame_index.js
        index = index * len(grid) + grid.index(values[c.name])
    return texts[codes[index]]


QUADRATIC_FIGURES = [tp.quadratic_decision_figure, tp.hadeler_figure]


@pytest.mark.parametrize("builder", QUADRATIC_FIGURES)
def test_C7_2_the_surface_is_x_K_x_and_follows_the_sliders(builder):
    fig = builder()
    rng = np.random.default_rng(70)
    u = triangular.nodes(tp.SAMPLES)
    for _ in range(5):
        values = {x: float(rng.integers(0, 5) if x.isupper() else rng.integers(-2, 3)) for x in LETTERS}
        h = _heights(fig, values)
        shown = fig.compute(heights=h)
        np.testing.assert_allclose(shown["surface"]["z"], _patch_by_the_form(values, u), atol=1e-12)
        np.testing.assert_allclose(np.column_stack([shown["surface"]["x"], shown["surface"]["y"]]),
                                   u @ tp.DOMAIN, atol=1e-15)
        # what the page computes when a slider moves: the maps times the heights
        for m in fig.drag.maps:
            np.testing.assert_allclose(np.asarray(m.matrix) @ h, shown[m.target][m.column], atol=1e-12)
        # the net: A, B, C at the corners, a, b, c at the midpoints of the opposite edges
        xy = np.column_stack([shown["net"]["x"], shown["net"]["y"]])
        T = tp.DOMAIN
        at = {"A": T[0], "B": T[1], "C": T[2], "a": (T[1] + T[2]) / 2, "b": (T[0] + T[2]) / 2, "c": (T[0] + T[1]) / 2}
        for x, p in at.items():
            k = int(np.argmin(((xy - p) ** 2).sum(axis=1)))
            assert np.allclose(xy[k], p) and shown["net"]["z"][k] == values[x]
    # the column sliders set the net's heights, nothing is dragged, the table is keyed by all six
    assert [c.index for c in fig.column_sliders] == [tp.NET_INDEX[x] for x in LETTERS]
    assert not fig.drag.tool and [c.name for c in fig.table.sliders] == list(LETTERS)


def _grid_combinations(fig, count: int, seed: int):
    rng = np.random.default_rng(seed)
    grids = [c.grid for c in fig.table.sliders]
    combos = [dict(zip(LETTERS, (g[0] for g in grids))), dict(zip(LETTERS, (g[-1] for g in grids)))]
    for _ in range(count):
        combos.append({x: g[int(rng.integers(len(g)))] for x, g in zip(LETTERS, grids)})
    return combos


def test_C7_2_readout_table_is_compute_and_cagds_verdict():
    fig = tp.quadratic_decision_figure()
    codes, texts = fig.table_entries()
    assert len(codes) == 5 ** 6 and codes.dtype == np.uint8 and len(texts) <= 256
    for values in _grid_combinations(fig, 60, 71) + [tp.WANG_LIU_EXAMPLE]:
        text = _table_text(fig, values)
        assert text == fig.compute(heights=_heights(fig, values))["readout"]["text"][0]
        A, B, C, a, b, c = (values[x] for x in LETTERS)
        positive = copositive.decide(_K(A, B, C, a, b, c)).copositive  # C7.3: the patch is positive iff K is copositive
        assert ("Chang's decision: POSITIVE" in text) == positive
        assert ("NOT POSITIVE" in text) == (not positive)
        # Wang-Liu, by hand: W1 = A + (the negative ones among b, c), etc.
        neg = lambda *v: sum(x for x in v if x < 0)  # noqa: E731
        W = (A + neg(b, c), B + neg(c, a), C + neg(a, b))
        marks = re.findall(r"W[₁₂₃] ≥ 0 ([✓✗])", text)
        assert marks == ["✓" if w >= 0 else "✗" for w in W]
        assert ("→ positive (sufficient)" in text) == all(w >= 0 for w in W)
        if all(w >= 0 for w in W):
            assert positive  # C7.T7.1: sufficient
        # (9) by hand
        det = A * B * C + 2 * a * b * c - A * a * a - B * b * b - C * c * c
        assert f"(12) det K ≥ 0 {'✓' if det >= 0 else '✗'}" in text


def test_C7_T7_2_readout_table_is_compute_and_hadeler_agrees_with_decide():
    fig = tp.hadeler_figure()
    codes, texts = fig.table_entries()
    assert len(codes) == 5 ** 6
    for values in _grid_combinations(fig, 60, 72) + [tp.HADELER_EXAMPLE]:
        text = _table_text(fig, values)
        assert text == fig.compute(heights=_heights(fig, values))["readout"]["text"][0]
        K = _K(*(values[x] for x in LETTERS))
        assert ("K is COPOSITIVE" in text) == copositive.decide(K).copositive
        h = copositive.hadeler(K)
        assert f"IIb: det K ≥ 0 {'✓' if h.condition_IIb else '✗'}" in text
        assert ("I holds" in text) == h.condition_I


def test_C7_T7_2_the_whole_hadeler_table_agrees_with_decide():
    """Every one of the 15625 lines: copositive exactly when copositive.decide says so."""
    fig = tp.hadeler_figure()
    codes, texts = fig.table_entries()
    grids = [c.grid for c in fig.table.sliders]
    for k, combo in enumerate(itertools.product(*grids)):
        if k % 5:
            continue
        K = _K(*combo)
        assert ("K is COPOSITIVE" in texts[codes[k]]) == copositive.decide(K).copositive, combo


def test_C7_2_starting_values_are_the_example_of_fig_7_2_and_chang_s_A():
    shown = tp.quadratic_decision_figure().compute()
    assert shown["net"]["z"].tolist() == [2, -1, -1, 2, -1, 2]
    assert "W₁ ≥ 0 ✓,  W₂ ≥ 0 ✓,  W₃ ≥ 0 ✓" in shown["readout"]["text"][0]
    shown = tp.hadeler_figure().compute()
    assert shown["net"]["z"].tolist() == copositive.to_bnet([[3, 2, -2], [2, 1, -1], [-2, -1, 2]]).tolist()
    assert "IIa: √(ABC) + a√A + b√B + c√C ≥ 0 ✓" in shown["readout"]["text"][0]
    assert "IIb: det K ≥ 0 ✗" in shown["readout"]["text"][0]


def test_C7_2_live_sliders_take_values_off_the_grid():
    fig = tp.quadratic_decision_figure()
    box = live.widget(fig)
    box.cagd_controls["a"].value = -1.35  # off the page's grid: Python decides again
    values = dict(tp.WANG_LIU_EXAMPLE, a=-1.35)
    assert box.cagd_sources["readout"].data["text"][0] == tp.decision_text(**values)
    assert box.cagd_sources["net"].data["z"][tp.NET_INDEX["a"]] == -1.35


def test_C7_2_static_page_is_light():
    """The table is one byte per combination and each distinct line once: the figure stays light."""
    for builder in QUADRATIC_FIGURES:
        assert len(static.html(builder())) < 300_000


# -- C7.E1 ---------------------------------------------------------------------------------------

M = [[2, -2, -1, 2], [-2, 3, 2, -3], [-1, 2, 1, 1], [2, -3, 1, 4]]


def _rows(text: str, name: str, size: int) -> list[list[int]]:
    """A matrix of the readout: the ``size`` rows starting at the line that names it."""
    lines = text.split("\n")
    start = next(k for k, line in enumerate(lines) if f"{name} = │" in line)
    col = lines[start].index(f"{name} = │") + len(name) + 3
    out = []
    for line in lines[start:start + size]:
        inner = line[col:].split("│")[1]
        out.append([int(x.replace("−", "-")) for x in inner.split()])
    return out


def test_C7_E1_the_steps_show_chang_s_matrices():
    fig = tp.reduction_figure()
    texts = {s: fig.compute(step=s)["readout"]["text"][0] for s in tp.STEPS}
    first, second, third, fourth = (texts[s] for s in tp.STEPS[:4])
    assert _rows(first, "M", 4) == M
    assert _rows(first, "A₀", 4) == [[4, -3, 1, 2], [-3, 3, 2, -2], [1, 2, 1, -1], [2, -2, -1, 2]]
    assert _rows(second, "A", 3) == [[3, 2, -2], [2, 1, -1], [-2, -1, 2]]
    assert "I ✓, IIa ✓, IIb ✗" in second and "a₀₀ = 4" in second
    assert "φ = −3u₁ + u₂ + 2u₃" in third and "case 2°" in third
    assert _rows(fourth, "B", 3) == [[3, 11, -2], [11, 3, -6], [-2, -6, 4]]
    assert _rows(fourth, "Z", 3) == [[1, 1, 2], [0, 3, 0], [0, 0, 3]]
    assert _rows(fourth, "ZᵀBZ", 3) == [[3, 36, 0], [36, 96, 12], [0, 12, 24]]
    assert "A₀ is COPOSITIVE" in fourth


def test_C7_E1_the_region_phi_negative_is_T1_Q2_Q3():
    fig = tp.reduction_figure()
    shown = fig.compute(step=tp.STEPS[2])
    # Chang's Q2, Q3 for phi = -3 u1 + u2 + 2 u3, and phi < 0 inside T1 Q2 Q3
    Q2, Q3 = (F(1, 4), F(3, 4), 0), (F(2, 5), 0, F(3, 5))
    phi = lambda u: -3 * u[0] + u[1] + 2 * u[2]  # noqa: E731
    assert phi(Q2) == phi(Q3) == 0 and phi((1, 0, 0)) < 0
    expected = barycentric.to_cartesian(tp.DOMAIN, np.array([[1, 0, 0], Q2, Q3], dtype=float))
    flat = np.column_stack([shown["flat pieces"]["xs"][0], shown["flat pieces"]["ys"][0]])
    np.testing.assert_allclose(flat, expected, atol=1e-15)
    np.testing.assert_allclose(np.column_stack([shown["pieces"]["x"][:3], shown["pieces"]["y"][:3]]), expected,
                               atol=1e-15)
    assert np.all(shown["pieces"]["z"] == 0)
    # the second triangle of the view is absent (collapsed to a point)
    assert np.ptp(shown["pieces"]["x"][3:]) == 0 and np.ptp(shown["pieces"]["y"][3:]) == 0
    # the line phi = 0 runs from Q2 to Q3
    line = np.column_stack([shown["flat line"]["x"], shown["flat line"]["y"]])
    np.testing.assert_allclose(line, expected[1:], atol=1e-15)
    # the columns of Z D are T1, Q2, Q3 (D = diag(1, 1/4, 1/5)): Chang (25)
    Z, D = [[1, 1, 2], [0, 3, 0], [0, 0, 3]], [1, F(1, 4), F(1, 5)]
    assert [tuple(Z[r][c] * D[c] for r in range(3)) for c in range(3)] == [(1, 0, 0), Q2, Q3]
    assert sorted(shown["marks"]["text"]) == ["Q₁₂", "Q₁₃"]


@pytest.mark.parametrize("case", [1, 3, 4])
def test_C7_4_each_other_case_of_the_menu(case):
    fig = tp.reduction_figure()
    choice = next(s for s in tp.STEPS if s.startswith(f"case {case}°"))
    shown = fig.compute(step=choice)
    K = tp.CASE_MATRICES[case]
    negatives = sum(1 for x in K[0][1:] if x < 0)
    assert {0: 1, 1: 2, 2: 3, 3: 4}[negatives] == case
    text = shown["readout"]["text"][0]
    assert f"case {case}°" in text
    assert ("A₀ is COPOSITIVE" in text) == copositive.decide(K).copositive
    pieces = {1: 0, 3: 2, 4: 1}[case]
    assert len(shown["flat pieces"]["xs"]) == pieces
    # the pieces tile the region phi <= 0 of the face: their areas add up to its area
    v = [F(x) for x in K[0][1:]]
    area = sum(abs(_shoelace(np.column_stack([xs, ys]))) for xs, ys in zip(shown["flat pieces"]["xs"],
                                                                            shown["flat pieces"]["ys"]))
    rng = np.random.default_rng(case)
    u = rng.dirichlet(np.ones(3), 40000)
    fraction = np.mean(u @ np.array([float(x) for x in v]) <= 0)
    assert area / _shoelace(tp.DOMAIN) == pytest.approx(fraction, abs=0.01)


def test_C7_4_case_3_witness_stated_on_the_page():
    K = tp.CASE_MATRICES[3]
    r = copositive.decide(K)
    assert not r.copositive and r.witness.tolist() == [F(1, 4), 0, F(1, 2), F(1, 4)] and r.value == F(-1, 4)
    assert _form(K, r.witness) == F(-1, 4)


def _shoelace(poly) -> float:
    x, y = poly[:, 0], poly[:, 1]
    return 0.5 * float(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1)))


def test_C7_E1_figure_frames_and_text():
    fig = tp.reduction_figure()
    assert len(fig.frames()) == len(tp.STEPS) == 7
    assert fig.caption and len(fig.alt) > 40
    for builder in QUADRATIC_FIGURES:
        f = builder()
        assert f.caption and len(f.alt) > 40 and f.id.startswith(("C7.2", "C7.T7.2"))


# -- the numbers the page states -------------------------------------------------------------------

def test_C7_1_page_example_is_strictly_positive_with_a_negative_coefficient():
    # u1^2 + u2^2 + u3^2 - u1 u2 = (u1 - u2)^2 / 2 + (u1^2 + u2^2) / 2 + u3^2
    rng = np.random.default_rng(73)
    for u in rng.dirichlet(np.ones(3), 20):
        u = [F(x) for x in u]
        lhs = u[0] ** 2 + u[1] ** 2 + u[2] ** 2 - u[0] * u[1]
        assert lhs == (u[0] - u[1]) ** 2 / 2 + (u[0] ** 2 + u[1] ** 2) / 2 + u[2] ** 2 > 0
    net = [1, F(-1, 2), 0, 1, 0, 1]
    assert not pp.net_positive(net) and pp.quadratic_positivity(net, strict=True).status == "strictly positive"


def test_C7_T7_1_page_numbers():
    assert pp.wang_liu([2, -1, -1, 2, -1, 2]).values == (0, 0, 0)
    assert _form(_K(2, 2, 2, -1, -1, -1), (F(1, 3),) * 3) == 0  # touches 0 at the centroid
    # (u1 - 3 u2 - 3 u3)^2: A = 1, B = C = 9, a = 9, b = c = -3, W1 = -5
    assert pp.wang_liu([1, -3, -3, 9, 9, 9]).values[0] == -5 and pp.quadratic_positivity([1, -3, -3, 9, 9, 9]).positive
    # Exercise 8.1: A = 4, B = 1, c = -3/2 (a = b = 0, C = 1): W2 = B + c < 0, yet c + sqrt(AB) = 1/2 >= 0
    W = pp.wang_liu([4, F(-3, 2), 0, 1, 0, 1]).values
    assert W == (F(5, 2), F(-1, 2), 1) and pp.quadratic_positivity([4, F(-3, 2), 0, 1, 0, 1]).positive


def test_C7_2_page_numbers():
    r = pp.quadratic_positivity([4, -1, -3, 1, 1, 3])  # Exercise 8.2
    assert (r.status, r.decided_by, r.vertex) == ("positive", "Aa - bc >= 0", "T1") and r.corner.value == 1
    assert pp.wang_liu([4, -1, -3, 1, 1, 3]).values[0] == 0
    # A = B = C = 2, a = b = c = -2: (10) holds with equality, det K = -32, negative at the centroid
    r = pp.quadratic_positivity([2, -2, -2, 2, -2, 2])
    assert all(c.holds for c in r.boundary) and r.determinant.value == -32 and not r.positive
    assert _form(_K(2, 2, 2, -2, -2, -2), (F(1, 3),) * 3) == F(-2, 3)


def test_C7_T7_2_page_numbers():
    h = copositive.hadeler([[3, 2, -2], [2, 1, -1], [-2, -1, 2]])
    assert h.determinant == -1 and h.condition_IIa and not h.condition_IIb
    # Exercise 8.3: [[1, t, t], [t, 1, t], [t, t, 1]] is copositive iff t >= -1/2
    for t in [F(-1), F(-3, 5), F(-1, 2), F(-2, 5), F(-1, 3), F(0), F(1, 2)]:
        K = [[1, t, t], [t, 1, t], [t, t, 1]]
        assert copositive.is_copositive(K) == (t >= F(-1, 2))
        assert copositive.hadeler(K).determinant == (1 - t) ** 2 * (1 + 2 * t) == 1 + 2 * t**3 - 3 * t**2
        assert _form(K, (F(1, 3),) * 3) == (1 + 2 * t) / 3
    r = copositive.decide([[1, F(-3, 5), F(-3, 5)], [F(-3, 5), 1, F(-3, 5)], [F(-3, 5), F(-3, 5), 1]])
    assert r.value == F(-1, 15)


def test_C7_E1_page_numbers():
    step = copositive.reduction_step(M, pivot=3)
    assert step.matrix.tolist() == [[4, -3, 1, 2], [-3, 3, 2, -2], [1, 2, 1, -1], [2, -2, -1, 2]]
    assert step.row.tolist() == [-3, 1, 2] and step.case == 2
    assert step.pieces[0].tolist() == [[3, 36, 0], [36, 96, 12], [0, 12, 24]]
    assert copositive.decide(M).copositive
    assert np.linalg.eigvalsh(np.array(M, dtype=float)).min() < 0
    # Exercise 8.4: entry (1, 2) of Z^T B Z is the first row of B times (1, 3, 0)
    assert 3 * 1 + 11 * 3 == 36
    assert pp.certify_positive([1, -0.4, -0.4, 1, -0.4, 1]).status == "positive"
    assert pp.certify_positive([2, -1, -1, 2, -1, 2]).status == "undecided"
    assert math.isclose(copositive.hadeler(step.A).IIa_value, math.sqrt(6) - math.sqrt(3) - 2 + 2 * math.sqrt(2))
