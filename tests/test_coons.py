"""cagd.coons as a library: shapes, float and exact arithmetic, derivatives, and the checks at
its edge (every bad argument is refused with a message that names it). The claims of Chang's
Chapter 9 are in test_chapter9_claims.py; here the references are finite differences, the
Fraction results, and the closed forms written out."""

from __future__ import annotations

import doctest
import math
from fractions import Fraction

import numpy as np
import pytest

from cagd import coons

F = Fraction


def float_data(order: int, seed: int = 0) -> coons.CoonsData:
    """Boundary data of order k of a random bicubic patch (a consistent set), in floats."""
    M = np.random.default_rng(seed).normal(size=(4, 4, 3))
    data = coons.bicubic_data(M)
    if order == 1:
        return data
    s = data.sides
    if order == 0:
        return coons.CoonsData(s["u0"][:1], s["u1"][:1], s["0v"][:1], s["1v"][:1])

    raise ValueError(order)


def test_module_doctests():
    assert doctest.testmod(coons).failed == 0


def test_shapes_and_scalars_are_grids_of_one():
    data = float_data(1)
    assert coons.bilinear(data, 0.5, [0.1, 0.2]).shape == (1, 2, 3)
    assert coons.cubic_blended(data, np.linspace(0, 1, 5), np.linspace(0, 1, 4)).shape == (5, 4, 3)
    assert coons.hermite_basis(2, [0.0, 0.5, 1.0]).shape == (3, 6)
    assert coons.boundary_matrix(data, 0.3, 0.4).shape == (5, 5, 3)
    assert coons.boundary_matrix(data, 0.3, 0.4, order=0).shape == (3, 3, 3)
    assert coons.corner_matrix(data).shape == (4, 4, 3)
    assert coons.bicubic(np.ones((4, 4)), [0.2], [0.3]).shape == (1, 1, 1)  # a scalar patch


def test_float_results_agree_with_exact_ones():
    M = np.random.default_rng(3).integers(-5, 6, size=(4, 4, 3))
    exact = np.array([[[F(int(x)) for x in p] for p in r] for r in M], dtype=object)
    t = [F(1, 7), F(3, 5), F(9, 10)]
    for f in (coons.bilinear, coons.cubic_blended, coons.cubic_matrix):
        e = f(coons.bicubic_data(exact), t, t)
        x = f(coons.bicubic_data(M.astype(float)), [float(a) for a in t], [float(a) for a in t])
        assert e.dtype == object and x.dtype == float
        np.testing.assert_allclose(x, e.astype(float), rtol=1e-13, atol=1e-13)


def test_partial_derivatives_agree_with_finite_differences():
    data = float_data(1, seed=4)
    u, v, h = np.array([0.3, 0.6]), np.array([0.2, 0.8]), 1e-6
    for k in (0, 1):
        du = coons.blended(data, u, v, k, du=1)
        dv = coons.blended(data, u, v, k, dv=1)
        np.testing.assert_allclose(du, (coons.blended(data, u + h, v, k) - coons.blended(data, u - h, v, k)) / (2 * h),
                                   atol=1e-7)
        np.testing.assert_allclose(dv, (coons.blended(data, u, v + h, k) - coons.blended(data, u, v - h, k)) / (2 * h),
                                   atol=1e-7)
    M = np.random.default_rng(5).normal(size=(4, 4, 3))
    n = coons.bicubic_normal(M, u, v)
    cross = np.cross(coons.bicubic(M, u, v, du=1), coons.bicubic(M, u, v, dv=1))
    np.testing.assert_allclose(n, cross, atol=1e-14)


def test_ruled_surface_of_exact_curves_at_float_parameters_is_float():
    a = np.array([[F(0), F(0)], [F(1), F(1)]], dtype=object)
    r = coons.ruled(a, a + 1, [0.5], [0.25])
    assert r.dtype == float and r[0, 0].tolist() == [0.75, 0.75]


def test_names_of_coons_notation():
    data = float_data(1, seed=6)
    assert data.order == 1 and data.dimension == 3 and "order=1" in repr(data)
    for bad in ("u0_u", "0v_v", "u0_vv", "2v", "uv", 7):
        with pytest.raises(KeyError):
            data[bad]
    with pytest.raises(KeyError):
        data.curve("00", [0.5])
    np.testing.assert_allclose(data.curve("u0", [0.0])[0], data["00"])


BAD = [
    ("u", lambda: coons.bilinear(float_data(0), [[0.1]], [0.2]), ValueError),
    ("u", lambda: coons.bilinear(float_data(0), [np.nan], [0.2]), ValueError),
    ("v", lambda: coons.bilinear(float_data(0), [0.1], "x"), TypeError),
    ("data", lambda: coons.bilinear([1, 2], [0.1], [0.2]), TypeError),
    ("data", lambda: coons.cubic_blended(float_data(0), [0.1], [0.2]), ValueError),
    ("order", lambda: coons.blended(float_data(0), [0.1], [0.2], 1), ValueError),
    ("order", lambda: coons.hermite_basis(-1, [0.1]), ValueError),
    ("order", lambda: coons.hermite_basis(9, [0.1]), ValueError),
    ("derivative", lambda: coons.hermite_basis(1, [0.1], True), TypeError),
    ("du", lambda: coons.blended(float_data(1), [0.1], [0.2], du=-1), ValueError),
    ("a", lambda: coons.plane([1, 2], [0, 1, 0], [0, 0, 0], [0], [0]), ValueError),
    ("r_u", lambda: coons.normal([1, 0], [0, 1]), ValueError),
    ("u0", lambda: coons.ruled([[0, 0]], [[0, 0, 0]], [0], [0]), ValueError),
    ("u0", lambda: coons.CoonsData(np.zeros((2, 3)), [np.zeros((2, 3))], [np.zeros((2, 3))], [np.zeros((2, 3))]),
     TypeError),
    ("u0, u1, v0, v1", lambda: coons.CoonsData([np.zeros((2, 3))], [np.zeros((2, 3))], [np.zeros((2, 3))],
                                               [np.zeros((2, 3)), np.zeros((2, 3))]), ValueError),
    ("u0, u1, v0, v1", lambda: coons.CoonsData([np.zeros((2, 3))], [np.zeros((2, 3))], [np.zeros((2, 3))],
                                               [np.zeros((2, 2))]), ValueError),
    ("v1[0]", lambda: coons.CoonsData([np.zeros((2, 3))], [np.zeros((2, 3))], [np.zeros((2, 3))],
                                      [[[0, 0, np.inf], [0, 0, 0]]]), ValueError),
    ("tol", lambda: coons.CoonsData([np.zeros((2, 3))], [np.zeros((2, 3))], [np.zeros((2, 3))],
                                    [np.zeros((2, 3))], tol=-1), ValueError),
    ("M", lambda: coons.bicubic(np.zeros((3, 4, 3)), [0], [0]), ValueError),
    ("M", lambda: coons.bicubic_normal(np.zeros((4, 4, 2)), [0], [0]), ValueError),
    ("lam", lambda: coons.g1_join(np.zeros((4, 4, 3)), 0.0), ValueError),
    ("lam", lambda: coons.g1_join(np.zeros((4, 4, 3)), -2), ValueError),
    ("lam", lambda: coons.g1_join(np.zeros((4, 4, 3)), np.nan), ValueError),
    ("lam", lambda: coons.g1_join(np.zeros((4, 4, 3)), True), TypeError),
    ("free", lambda: coons.g1_join(np.zeros((4, 4, 3)), 1.0, np.zeros((4, 3, 3))), ValueError),
    ("u and v", lambda: coons.boundary_matrix(float_data(0), [0.1, 0.2], [0.3]), ValueError),
    ("u and v", lambda: coons.bilinear(float_data(0), np.zeros(2000), np.zeros(2000)), ValueError),
]


@pytest.mark.parametrize("name, call, error", BAD, ids=[f"{b[0]}-{k}" for k, b in enumerate(BAD)])
def test_bad_input_is_refused_by_name(name, call, error):
    with pytest.raises(error) as info:
        call()
    assert str(info.value).startswith(name), str(info.value)


def test_no_result_shares_memory_with_its_input():
    M = np.random.default_rng(7).normal(size=(4, 4, 3))
    A = coons.g1_join(M, 1.5)
    assert not np.shares_memory(A, M)
    data = coons.bicubic_data(M)
    got = data["u0"]
    got[0] = 99.0
    assert data["u0"][0, 0] != 99.0
    assert math.isclose(float(coons.hermite_basis(1, [0.5])[0, 0]), 0.5)
