"""What the figures of the Bernstein page show, checked independently with cagd (C2.*)."""

from __future__ import annotations

import numpy as np
import pytest

from cagd import bernstein, operator
from cagd.plot import live
from cagd.plot.figures import bernstein as bernstein_figures


def test_live_convexity_figure_holds_cagd_values():  # C2.E1
    box = live.widget(bernstein_figures.convexity_figure())
    shown = box.cagd_sources
    box.cagd_controls["eps"].value = -1.5
    np.testing.assert_allclose(shown["curve"].data["y"],
                               bernstein.evaluate([1, 0, -1.5, 0, 1], bernstein_figures.T), rtol=1e-14)
    assert "NOT convex" in shown["verdict"].data["text"][0]
    box.cagd_controls["eps"].value = 0.5  # a live value need not lie on the static grid
    assert "p is convex" in shown["verdict"].data["text"][0]


def test_partition_figure_top_is_one():  # S2.1 partition of unity
    fig = bernstein_figures.partition_figure()
    for n in (0, 1, 5, 12):
        np.testing.assert_allclose(fig.compute(n=n)["total"]["y"], 1.0, atol=1e-14)


@pytest.mark.parametrize("eps", [-2.0, -1.05, -1.0, 0.0, 0.5, 1.0, 1.05, 2.0])
def test_convexity_verdict_matches_example_C2_E1(eps):  # C2.E1: convex iff |eps| <= 1
    text = bernstein_figures.convexity_figure().compute(eps=eps)["verdict"]["text"][0]
    fine = np.linspace(0, 1, 4001)
    second = bernstein.evaluate(bernstein.derivative([1, 0, eps, 0, 1], 2), fine)
    assert ("p is convex" in text) == (abs(eps) <= 1) == bool(second.min() >= -1e-12)


def test_elevation_figure_keeps_the_polynomial():  # C2.5
    fig = bernstein_figures.elevation_figure()
    for r in (0, 1, 10, 40):
        polygon = fig.compute(r=r)["elevated"]
        a = polygon["y"]
        np.testing.assert_allclose(bernstein.evaluate(a, bernstein_figures.T),
                                   bernstein.evaluate(bernstein_figures.ELEVATION_CUBIC, bernstein_figures.T), atol=1e-13)


def test_approximation_figure_error_for_x_squared():  # C2.7: B^n(x^2) - x^2 = x(1-x)/n
    fig = bernstein_figures.approximation_figure()
    for n in (1, 5, 25):
        error = fig.compute(f="x²", n=n)["error"]["y"]
        np.testing.assert_allclose(-error, bernstein_figures.T * (1 - bernstein_figures.T) / n, atol=1e-14)


def test_kelisky_rivlin_figure_limit_is_the_chord():  # C2.T2.7
    data = bernstein_figures.kelisky_rivlin_figure().compute(n="6", k=1)
    f = bernstein_figures._wiggle
    chord = f(0) + (f(1) - f(0)) * bernstein_figures.T
    np.testing.assert_allclose(data["limit"]["y"], chord, atol=1e-14)
    np.testing.assert_allclose(data["iterate"]["y"], operator.bernstein_polynomial(f, 6, bernstein_figures.T), atol=1e-14)


def _quartic_by_the_formula(a, x):
    """sum a_i C(n, i) x^i (1 - x)^(n - i), written out (not cagd's evaluation)."""
    from math import comb
    n = len(a) - 1
    x = np.asarray(x, dtype=float)
    return sum(a[i] * comb(n, i) * x**i * (1 - x) ** (n - i) for i in range(n + 1))


def test_C2_3_chord_figure_shows_chords_above_the_convex_graph():
    # C2.3 (Chang fig. 2.2), definition (6): every chord of the convex quartic lies on or above
    # its graph; the chord's ends are on the graph and the shaded gap is chord - graph >= 0
    fig = bernstein_figures.chord_figure()
    a = bernstein_figures.CHORD_QUARTIC
    assert np.all(np.diff(a, 2) >= 0)  # a convex control polygon, so a convex quartic
    fine = np.linspace(0, 1, 2001)
    assert np.all(np.diff(_quartic_by_the_formula(a, fine), 2) >= -1e-15)  # convex, sampled
    x1s, x2s = fig.controls[0].grid, fig.controls[1].grid
    assert len(x1s) == len(x2s) == 21
    for x1 in x1s:
        for x2 in x2s:
            data = fig.compute(x1=x1, x2=x2)
            np.testing.assert_allclose(data["ends"]["x"], [x1, x2])
            np.testing.assert_allclose(data["ends"]["y"], _quartic_by_the_formula(a, [x1, x2]), atol=1e-14)
            x, chord, graph = data["gap"]["x"], data["gap"]["chord"], data["gap"]["graph"]
            lam = np.linspace(0, 1, len(x))
            np.testing.assert_allclose(x, (1 - lam) * x1 + lam * x2, atol=1e-15)
            np.testing.assert_allclose(graph, _quartic_by_the_formula(a, x), atol=1e-14)
            np.testing.assert_allclose(chord, (1 - lam) * data["ends"]["y"][0] + lam * data["ends"]["y"][1],
                                       atol=1e-15)
            assert np.all(chord - graph >= -1e-14)
            # a chord between distinct points of a strictly convex graph is strictly above inside
            if abs(x2 - x1) > 0.01:
                assert np.all((chord - graph)[1:-1] > 0)
            assert "chord − graph ≥ 0.0000" in data["label"]["text"][0]
