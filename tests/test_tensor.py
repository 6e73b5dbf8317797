"""cagd.tensor: tensor-product Bézier patches. References written here: the double Bernstein
sum, de Casteljau's repeated interpolation of the net by hand, finite differences, and the
Bernstein form of the Hermite cubics."""

from __future__ import annotations

import doctest
import math
from fractions import Fraction

import numpy as np
import pytest

from cagd import coons, tensor

F = Fraction


def bern(n, i, t):
    return math.comb(n, i) * t ** i * (1 - t) ** (n - i)


def double_sum(net, u, v):
    m, n = net.shape[0] - 1, net.shape[1] - 1
    return sum(bern(m, i, u) * bern(n, j, v) * net[i, j] for i in range(m + 1) for j in range(n + 1))


def exact_net(m, n, d=3, seed=0):
    values = np.random.default_rng(seed).integers(-9, 10, size=(m + 1, n + 1, d))
    return np.array([[[F(int(x), 5) for x in p] for p in r] for r in values], dtype=object)


def test_module_doctests():
    assert doctest.testmod(tensor).failed == 0


def test_evaluate_is_the_double_bernstein_sum_exactly():
    net = exact_net(3, 2, seed=1)
    u, v = [F(0), F(2, 7), F(1)], [F(1, 3), F(4, 5)]
    got = tensor.evaluate(net, u, v)
    assert got.shape == (3, 2, 3)
    for i, x in enumerate(u):
        for j, y in enumerate(v):
            assert list(got[i, j]) == list(double_sum(net, x, y))


def test_de_casteljau_in_u_then_v_gives_the_point_and_its_levels():
    net = exact_net(3, 4, seed=2)
    u, v = F(1, 3), F(3, 4)
    point, u_levels, v_levels = tensor.de_casteljau(net, u, v)
    assert list(point) == list(double_sum(net, u, v))
    assert [lv.shape[0] for lv in u_levels] == [4, 3, 2, 1] and [lv.shape[0] for lv in v_levels] == [5, 4, 3, 2, 1]
    # the last u-level is the v-line through the point: a Bézier curve in v
    curve = u_levels[-1][0]
    for y in (F(0), F(1, 2), F(1)):
        assert list(sum(bern(4, j, y) * curve[j] for j in range(5))) == list(double_sum(net, u, y))
    p, _, _ = tensor.de_casteljau(net.astype(float), 0.25, 0.5)
    np.testing.assert_allclose(p, double_sum(net, F(1, 4), F(1, 2)).astype(float), atol=1e-15)


def test_elevation_keeps_the_surface():
    net = exact_net(2, 3, seed=3)
    up = tensor.elevate(net, 2, 1)
    assert up.shape == (5, 5, 3)
    for x, y in ((F(1, 5), F(2, 3)), (F(9, 10), F(1, 8))):
        assert list(double_sum(up, x, y)) == list(double_sum(net, x, y))
    assert (tensor.elevate(net, 0, 0) == net).all()


def test_partial_derivatives_and_normal():
    net = np.random.default_rng(4).normal(size=(4, 3, 3))
    u, v, h = np.array([0.2, 0.7]), np.array([0.4, 0.9]), 1e-6
    du = tensor.evaluate(tensor.derivative(net, 1, 0), u, v)
    np.testing.assert_allclose(du, (tensor.evaluate(net, u + h, v) - tensor.evaluate(net, u - h, v)) / (2 * h),
                               atol=1e-7)
    dv = tensor.evaluate(tensor.derivative(net, 0, 1), u, v)
    np.testing.assert_allclose(dv, (tensor.evaluate(net, u, v + h) - tensor.evaluate(net, u, v - h)) / (2 * h),
                               atol=1e-7)
    np.testing.assert_allclose(tensor.normal(net, u, v), np.cross(du, dv), atol=1e-14)
    assert tensor.derivative(net, 4, 0).shape == (1, 3, 3) and not tensor.derivative(net, 4, 0).any()


def test_hermite_conversion_both_ways_and_the_twist_from_the_net():
    M = exact_net(3, 3, seed=5)
    net = tensor.from_hermite(M)
    assert (tensor.to_hermite(net) == M).all()
    # 00_uv = 9 (b00 - b10 - b01 + b11): the twist measures how far the corner quad is from a parallelogram
    assert list(M[2, 2]) == list(9 * (net[0, 0] - net[1, 0] - net[0, 1] + net[1, 1]))
    u = [F(1, 4), F(2, 3)]
    assert (tensor.evaluate(net, u, u) == coons.bicubic(M, u, u)).all()


BAD = [
    ("net", lambda: tensor.evaluate(np.zeros(4), [0], [0]), ValueError),
    ("net", lambda: tensor.evaluate([[np.nan, 0], [0, 0]], [0], [0]), ValueError),
    ("u", lambda: tensor.evaluate(np.zeros((2, 2)), [[0.0]], [0]), ValueError),
    ("u", lambda: tensor.de_casteljau(np.zeros((2, 2)), [0.1, 0.2], 0.3), TypeError),
    ("v", lambda: tensor.de_casteljau(np.zeros((2, 2)), 0.1, None), TypeError),
    ("times_u", lambda: tensor.elevate(np.zeros((2, 2)), -1), ValueError),
    ("dv", lambda: tensor.derivative(np.zeros((2, 2)), 0, 1.5), TypeError),
    ("net", lambda: tensor.normal(np.zeros((2, 2, 2)), [0], [0]), ValueError),
    ("m", lambda: tensor.weights(-1, 2, [0], [0]), ValueError),
    ("net", lambda: tensor.to_hermite(np.zeros((3, 4, 3))), ValueError),
    ("M", lambda: tensor.from_hermite(np.zeros((4, 3, 3))), ValueError),
]


@pytest.mark.parametrize("name, call, error", BAD, ids=[f"{b[0]}-{k}" for k, b in enumerate(BAD)])
def test_bad_input_is_refused_by_name(name, call, error):
    with pytest.raises(error) as info:
        call()
    assert str(info.value).startswith(name), str(info.value)
