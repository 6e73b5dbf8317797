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
