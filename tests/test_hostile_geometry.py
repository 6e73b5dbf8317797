"""Hostile input for every public function of cagd.curves, cagd.planar, cagd.splines, cagd.circle,
cagd.ph, cagd.coons and cagd.tensor.

For each argument of each function (the table :data:`ARGUMENTS`) a list of bad values of its
kind (control points, a real number, a positive number, a tolerance, a count, a flag, an array
of parameters, ...) must be refused with the right exception type and a message that starts
with the argument's name. Then: copies scaled to coordinates near 1e+-200 give the verdicts of
the unscaled input and values that scale as they should; requests for huge results meet a
``ValueError`` before anything is allocated; results that overflow the float range are refused
by name; and no result shares memory with an input (float and Fraction input, trivial cases).
For the PH curves (S0): data with no answer (zero end derivatives, a preimage through 0, a
polygon of the wrong size or not PH) are refused by name and with the reason.

References are independent of the code under test: closed forms (written out here), exact
Fraction arithmetic, or the unscaled call (the scaled one must agree with it).
"""

from __future__ import annotations

import inspect
import math
import re
from fractions import Fraction

import numpy as np
import pytest

from cagd import circle, coons, curves, ph, planar, splines, tensor

F = Fraction
NAN, INF = float("nan"), float("inf")

ARCH = np.array([[0.0, 0.0], [1.0, 2.0], [3.0, 2.0], [4.0, 0.0]])  # a convex arch
ZIGZAG = np.array([[0.0, 0.0], [1.0, 2.0], [3.0, -2.0], [4.0, 0.0]])  # an S-curve
SPACE = np.array([[0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [2.0, 1.0, 0.0], [3.0, 3.0, 3.0]])  # 3 (t, t^2, t^3)


def quarter(lam) -> np.ndarray:
    """Chang's quarter-circle cubic (1, 0), (1, λ), (λ, 1), (0, 1)."""
    return np.array([[1.0, 0.0], [1.0, lam], [lam, 1.0], [0.0, 1.0]])


CUSP, LOOP, INFLECTED = quarter(2.0), quarter(3.0), quarter(4 / 3)
PH_W = np.array([[1.0, -0.4], [0.55, 0.1], [1.0, 0.45]])  # the preimage of a PH quintic (S0.3)
PH_CUBIC_W = np.array([[1.0, 0.0], [1.0, 1.0]])
PH_CUBIC = np.array([[0.0, 0.0], [1 / 3, 0.0], [2 / 3, 1 / 3], [2 / 3, 1.0]])  # its control points
P_JOIN = np.array([[0.0, 0.0], [1.0, 1.0], [2.0, 1.0]])
Q_JOIN = np.array([[2.0, 1.0], [4.0, 1.0], [5.0, 2.0]])  # GC1, not C1
SEGMENTS = [ARCH, np.array([[4.0, 0.0], [5.0, -2.0], [5.0, -6.0], [9.0, 1.0]])]
KNOTS = [0.0, 1.0, 2.0]


#: a bicubic patch (its corner-information matrix), its boundary data, a line, a bicubic net
CORNER = np.arange(48, dtype=float).reshape(4, 4, 3) / 10
DATA1 = coons.bicubic_data(CORNER)
SIDES = {s: [DATA1[s], DATA1[s + ("_v" if s[0] == "u" else "_u")]] for s in ("u0", "u1", "0v", "1v")}
NET = np.arange(48, dtype=float).reshape(4, 4, 3) / 7 + np.eye(4)[:, :, None] * [0, 0, 1]


def net_data(net, order: int) -> coons.CoonsData:
    """The boundary data up to this order of the tensor-product patch of ``net`` (compatible)."""
    d = [[tensor.derivative(net, 0, j), tensor.derivative(net, j, 0)] for j in range(order + 1)]
    return coons.CoonsData([dv[:, 0] for dv, _ in d], [dv[:, -1] for dv, _ in d], [du[0] for _, du in d],
                           [du[-1] for _, du in d])


DATA2 = net_data(NET, 2)


def fracs(rows) -> np.ndarray:
    return np.array([[F(x) for x in row] for row in rows], dtype=object)


# ---------------------------------------------------------------------------------------------
# The table: every public name, and every argument of every function with its kind
# ---------------------------------------------------------------------------------------------

#: name -> a call with good input whose keyword arguments may be replaced one at a time
CALLS = {
    curves: {
        "evaluate": lambda points=ARCH, t=0.3: curves.evaluate(points, t),
        "de_casteljau": lambda points=ARCH, t=0.3: curves.de_casteljau(points, t),
        "hodograph": lambda points=ARCH: curves.hodograph(points),
        "derivative": lambda points=ARCH, order=2: curves.derivative(points, order),
        "curvature": lambda points=ARCH, t=0.3: curves.curvature(points, t),
        "torsion": lambda points=SPACE, t=0.3: curves.torsion(points, t),
        "reverse": lambda points=ARCH: curves.reverse(points),
        "subdivide": lambda points=ARCH, t0=0.3: curves.subdivide(points, t0),
        "restrict": lambda points=ARCH, a=0.2, b=0.7: curves.restrict(points, a, b),
        "subdivide_repeatedly": lambda points=ARCH, depth=2: curves.subdivide_repeatedly(points, depth),
        "elevate": lambda points=ARCH, times=2: curves.elevate(points, times),
        "convex_hull": lambda points=ARCH: curves.convex_hull(points),
        "hulls_may_intersect": lambda p=ARCH, q=ZIGZAG: curves.hulls_may_intersect(p, q),
        "hull_intersection_pairs": lambda p=ARCH, q=ZIGZAG, depth=3: curves.hull_intersection_pairs(p, q, depth),
        "bezier_basis": lambda n=3, t=0.3: curves.bezier_basis(n, t),
        "to_edge_vectors": lambda points=ARCH: curves.to_edge_vectors(points),
        "from_edge_vectors": lambda a=ARCH: curves.from_edge_vectors(a),
    },
    planar: {
        "polygon_is_convex": lambda points=ARCH, rtol=1e-12: planar.polygon_is_convex(points, rtol=rtol),
        "curve_is_convex": lambda points=ARCH, samples=64, atol=1e-12: planar.curve_is_convex(points, samples, atol=atol),
        "inflection_quadratic": lambda points=INFLECTED: planar.inflection_quadratic(points),
        "inflections": lambda points=INFLECTED, all_real=False: planar.inflections(points, all_real=all_real),
        "curvature_sign_changes": lambda points=INFLECTED: planar.curvature_sign_changes(points),
        "cusps": lambda points=CUSP, all_real=False, rtol=1e-9: planar.cusps(points, all_real=all_real, rtol=rtol),
        "self_intersection": lambda points=LOOP, all_real=False: planar.self_intersection(points, all_real=all_real),
    },
    splines: {
        "gc0_join": lambda p=P_JOIN: splines.gc0_join(p),
        "gc1_join": lambda p=P_JOIN, alpha=2.0, m=None: splines.gc1_join(p, alpha, m=m),
        "gc2_join": lambda p=P_JOIN, alpha=2.0, eta=1.0, m=None: splines.gc2_join(p, alpha, eta, m=m),
        "join_continuity": lambda p=P_JOIN, q=Q_JOIN, tol=1e-9, du0=1.0, du1=1.0: splines.join_continuity(
            p, q, tol=tol, du0=du0, du1=du1
        ),
        "c1_next_point": lambda p=P_JOIN, du0=1.0, du1=2.0: splines.c1_next_point(p, du0, du1),
        "cr_next_points": lambda p=ARCH, du0=1.0, du1=2.0, r=2: splines.cr_next_points(p, du0, du1, r),
        "parametric_continuity": lambda segments=SEGMENTS, knots=KNOTS, r=2, tol=1e-9: splines.parametric_continuity(
            segments, knots, r, tol=tol
        ),
        "evaluate_spline": lambda segments=SEGMENTS, knots=KNOTS, u=0.5: splines.evaluate_spline(segments, knots, u),
    },
    circle: {
        "quarter_circle_cubic": lambda lam=0.5: circle.quarter_circle_cubic(lam),
        "radial_error": lambda lam=0.5, t=0.3: circle.radial_error(lam, t),
        "radial_error_coefficients": lambda lam=0.5: circle.radial_error_coefficients(lam),
        "radial_error_closed_form": lambda lam=0.5: circle.radial_error_closed_form(lam),
        "max_radial_error": lambda lam=0.5: circle.max_radial_error(lam),
        "inflection_parameters": lambda lam=1.5: circle.inflection_parameters(lam),
        "double_point": lambda lam=3.0: circle.double_point(lam),
        "gc1_circle": lambda lam=0.5: circle.gc1_circle(lam),
        "tangent_cubic": lambda lam=0.5, mu=2.0: circle.tangent_cubic(lam, mu),
        "singular_point": lambda points=LOOP, tol=1e-9: circle.singular_point(points, tol=tol),
        "classify": lambda lam=2.5, mu=2.5, tol=1e-12: circle.classify(lam, mu, tol=tol),
        "classify_curve": lambda points=LOOP, tol=1e-9: circle.classify_curve(points, tol=tol),
        "cusp_curve": lambda lam=2.0: circle.cusp_curve(lam),
        "classification_grid": lambda lams=(0.5, 3.0), mus=(0.5, 3.0), method="regions": circle.classification_grid(
            lams, mus, method=method
        ),
    },
    ph: {  # S0: planar PH curves (w: the preimage as rows (a_k, b_k), or complex)
        "preimage_pairs": lambda w=PH_W, name="w": ph.preimage_pairs(w, name),
        "hodograph": lambda w=PH_W: ph.hodograph(w),
        "control_points": lambda w=PH_W, p0=(0.5, 0.5): ph.control_points(w, p0),
        "evaluate": lambda w=PH_W, t=0.3, p0=(0.0, 0.0): ph.evaluate(w, t, p0),
        "speed": lambda w=PH_W: ph.speed(w),
        "arc_length_polynomial": lambda w=PH_W: ph.arc_length_polynomial(w),
        "arc_length": lambda w=PH_W, t=0.3: ph.arc_length(w, t),
        "length": lambda w=PH_W: ph.length(w),
        "parameter_at_length": lambda w=PH_W, s=0.5: ph.parameter_at_length(w, s),
        "quadrature_length": lambda points=ARCH, nodes=8: ph.quadrature_length(points, nodes),
        "unit_tangent": lambda w=PH_W, t=0.3: ph.unit_tangent(w, t),
        "unit_normal": lambda w=PH_W, t=0.3: ph.unit_normal(w, t),
        "curvature": lambda w=PH_W, t=0.3: ph.curvature(w, t),
        "tangent_angle": lambda w=PH_W, t=(0.0, 0.3, 1.0): ph.tangent_angle(w, t),
        "offset": lambda w=PH_W, d=0.2, p0=(0.0, 0.0): ph.offset(w, d, p0),
        "offset_cusps": lambda w=PH_W, d=-0.4: ph.offset_cusps(w, d),
        "cubic_polygon_conditions": lambda points=PH_CUBIC: ph.cubic_polygon_conditions(points),
        "is_ph_cubic": lambda points=PH_CUBIC, rtol=1e-9: ph.is_ph_cubic(points, rtol=rtol),
        "cubic_preimage": lambda points=PH_CUBIC, rtol=1e-9: ph.cubic_preimage(points, rtol=rtol),
        "tschirnhausen": lambda s=0.3: ph.tschirnhausen(s),
        "tschirnhausen_form": lambda w=PH_CUBIC_W, p0=(0.0, 0.0): ph.tschirnhausen_form(w, p0),
        "rotation_index": lambda w=PH_W: ph.rotation_index(w),
        "bending_energy": lambda w=PH_W: ph.bending_energy(w),
        "hermite_quintics": lambda p0=(0.0, 0.0), p1=(1.0, 0.0), d0=(1.0, 1.0), d1=(1.0, -1.0): ph.hermite_quintics(
            p0, p1, d0, d1
        ),
        "good_hermite_quintic": lambda p0=(0.0, 0.0), p1=(1.0, 0.0), d0=(1.0, 1.0), d1=(1.0, -1.0): (
            ph.good_hermite_quintic(p0, p1, d0, d1)
        ),
        "good_of": lambda quintics=ph.hermite_quintics(0, 1, 1 + 1j, 1 - 1j): ph.good_of(quintics),
    },
    coons: {
        "hermite_coefficients": lambda order=2: coons.hermite_coefficients(order),
        "hermite_basis": lambda order=1, t=0.3, derivative=1: coons.hermite_basis(order, t, derivative),
        "plane": lambda a=(1, 0, 0), b=(0, 1, 0), c=(0, 0, 1), u=0.3, v=0.4: coons.plane(a, b, c, u, v),
        "sphere": lambda u=0.3, v=0.4: coons.sphere(u, v),
        "sphere_partials": lambda u=0.3, v=0.4: coons.sphere_partials(u, v),
        "normal": lambda r_u=(1, 0, 0), r_v=(0, 1, 0): coons.normal(r_u, r_v),
        "CoonsData": lambda u0=SIDES["u0"], u1=SIDES["u1"], v0=SIDES["0v"], v1=SIDES["1v"], tol=1e-9: coons.CoonsData(
            u0, u1, v0, v1, tol=tol),
        "ruled": lambda u0=ARCH, u1=ZIGZAG, u=0.3, v=0.4: coons.ruled(u0, u1, u, v),
        "blended": lambda data=DATA1, u=0.3, v=0.4, order=1, du=1, dv=0: coons.blended(data, u, v, order, du=du, dv=dv),
        "blended_matrix": lambda data=DATA1, u=0.3, v=0.4, order=1: coons.blended_matrix(data, u, v, order),
        "boundary_matrix": lambda data=DATA1, u=0.3, v=0.4, order=1: coons.boundary_matrix(data, u, v, order),
        "bilinear": lambda data=DATA1, u=0.3, v=0.4: coons.bilinear(data, u, v),
        "bilinear_matrix": lambda data=DATA1, u=0.3, v=0.4: coons.bilinear_matrix(data, u, v),
        "cubic_blended": lambda data=DATA1, u=0.3, v=0.4: coons.cubic_blended(data, u, v),
        "cubic_matrix": lambda data=DATA1, u=0.3, v=0.4: coons.cubic_matrix(data, u, v),
        "quintic_blended": lambda data=DATA2, u=0.3, v=0.4: coons.quintic_blended(data, u, v),
        "quintic_matrix": lambda data=DATA2, u=0.3, v=0.4: coons.quintic_matrix(data, u, v),
        "corner_matrix": lambda data=DATA1, order=1: coons.corner_matrix(data, order),
        "bicubic": lambda M=CORNER, u=0.3, v=0.4, du=0, dv=1: coons.bicubic(M, u, v, du=du, dv=dv),
        "bicubic_normal": lambda M=CORNER, u=0.3, v=0.4: coons.bicubic_normal(M, u, v),
        "bicubic_data": lambda M=CORNER: coons.bicubic_data(M),
        "g1_join": lambda M=CORNER, lam=0.5, free=np.zeros((4, 2, 3)): coons.g1_join(M, lam, free),
    },
    tensor: {
        "evaluate": lambda net=NET, u=0.3, v=0.4: tensor.evaluate(net, u, v),
        "de_casteljau": lambda net=NET, u=0.3, v=0.4: tensor.de_casteljau(net, u, v),
        "elevate": lambda net=NET, times_u=1, times_v=2: tensor.elevate(net, times_u, times_v),
        "derivative": lambda net=NET, du=1, dv=1: tensor.derivative(net, du, dv),
        "normal": lambda net=NET, u=0.3, v=0.4: tensor.normal(net, u, v),
        "weights": lambda m=3, n=2, u=0.3, v=0.4: tensor.weights(m, n, u, v),
        "from_hermite": lambda M=CORNER: tensor.from_hermite(M),
        "to_hermite": lambda net=NET: tensor.to_hermite(net),
    },
}

#: public names that are not functions (classes of results, constants)
NOT_FUNCTIONS = {
    ph: {"TschirnhausenForm", "HermiteQuintic"},
    splines: {"JoinReport", "SplineContinuity"},
    circle: {"LAMBDA0", "ERROR_CONSTANT", "ERROR_BOUND", "ERROR_MAX", "ERROR_ARGMAX", "CUSP_LAMBDA", "SHAPES"},
}

#: the kind of each argument, by its name (every public function names its arguments alike) ...
KIND = {
    "w": "points", "p0": "point", "p1": "point", "d0": "point", "d1": "point", "d": "real", "s": "parameters",
    "nodes": "count", "name": "name", "quintics": "hermite quintics",
    "points": "points", "p": "points", "q": "points", "a": "points",
    "t": "parameters", "u": "parameters", "lams": "parameters", "mus": "parameters",
    "t0": "real", "b": "real", "eta": "real", "lam": "real", "mu": "real",
    "alpha": "positive", "du0": "positive", "du1": "positive",
    "tol": "tolerance", "rtol": "tolerance", "atol": "tolerance",
    "order": "count", "depth": "count", "times": "count", "n": "count", "samples": "count", "r": "count",
    "m": "count or None", "all_real": "flag", "segments": "segments", "knots": "knots", "method": "method",
    "v": "parameters", "du": "count", "dv": "count", "derivative": "count", "times_u": "count", "times_v": "count",
    "net": "net", "M": "corner matrix", "data": "coons data", "free": "free", "r_u": "vector", "r_v": "vector",
    "c": "vector", "u0": "points", "u1": "points", "v0": "sides", "v1": "sides",
}
#: ... but for these
KIND_HERE = {
    ("restrict", "a"): "real", ("classify", "lam"): "positive", ("classify", "mu"): "positive",
    ("cusp_curve", "lam"): "parameters",
    ("control_points", "p0"): "point or None", ("evaluate", "p0"): "point or None",  # None: the origin
    ("plane", "a"): "vector", ("plane", "b"): "vector", ("CoonsData", "u0"): "sides", ("CoonsData", "u1"): "sides",
    ("blended", "order"): "count or None", ("blended_matrix", "order"): "count or None",
    ("boundary_matrix", "order"): "count or None", ("g1_join", "lam"): "positive",
    ("de_casteljau", "u"): "real", ("de_casteljau", "v"): "real", ("weights", "m"): "count",
}


def _signature(module, func) -> list[str]:
    return list(inspect.signature(getattr(module, func)).parameters)


#: (module, function, argument, kind): every argument of every public function
ARGUMENTS = [
    (module, func, arg, KIND_HERE.get((func, arg), KIND.get(arg)))
    for module, calls in CALLS.items()
    for func in calls
    for arg in _signature(module, func)
]

#: kind -> bad values with the exception each must raise
BAD_VALUES = {
    "points": [
        ([[0.0, 1.0], [NAN, 2.0]], ValueError), ([[0.0, INF], [1.0, 2.0]], ValueError), ([], ValueError),
        (np.zeros((0, 2)), ValueError), (np.zeros((2, 2, 2)), ValueError), ([[0.0, 1.0], [2.0]], ValueError),
        ("abc", TypeError), (None, TypeError), ({}, TypeError), ([[True, False], [False, True]], TypeError),
        (np.array([[F(1), 2j]], dtype=object), TypeError),
    ],
    "real": [
        (NAN, ValueError), (INF, ValueError), (-INF, ValueError), (None, TypeError), ("0.5", TypeError), ({}, TypeError),
        (True, TypeError), (np.bool_(False), TypeError), ([0.5, 0.6], TypeError), (np.array([0.5, 0.6]), ValueError),
        (1 + 2j, TypeError),
    ],
    "tolerance": [
        (None, TypeError), (-1.0, ValueError), (-1e-300, ValueError), (NAN, ValueError), (INF, ValueError),
        (True, TypeError), ("1e-9", TypeError), ([1e-9], TypeError),
    ],
    "count": [(-1, ValueError), (1.5, TypeError), (True, TypeError), (None, TypeError), ("3", TypeError), (2.0, TypeError)],
    "flag": [("yes", TypeError), (1, TypeError), (0, TypeError), (None, TypeError), ([True], TypeError)],
    "parameters": [
        (NAN, ValueError), ([0.5, INF], ValueError), ("x", TypeError), (None, TypeError), (True, TypeError),
        ({}, TypeError), ([[0.5], [0.1, 0.2]], ValueError),
    ],
    "segments": [
        (None, TypeError), ("abc", TypeError), (5, TypeError), ([], ValueError),
        ([[[NAN, 0.0], [1.0, 1.0]]] * 2, ValueError),
        ([[[True, False], [False, True]]] * 2, TypeError),
    ],
    "knots": [
        ([0.0, NAN, 2.0], ValueError), ([0.0, 2.0, 1.0], ValueError), ([[0.0, 1.0, 2.0]], ValueError),
        ("abc", TypeError), (None, TypeError), ([False, True, True], TypeError), ([-1e308, 1e308, 1.5e308], ValueError),
    ],
    "method": [("guess", ValueError), (None, ValueError), (3, ValueError)],
    "point": [  # a point of the plane: a pair or a complex number (a real x is x + 0i)
        (NAN, ValueError), ([0.0, INF], ValueError), ([1.0, 2.0, 3.0], ValueError), (None, TypeError),
        ("abc", TypeError), (True, TypeError), ([True, False], TypeError), ({}, TypeError),
    ],
    "name": [],  # the name errors are given under (any string)
}
BAD_VALUES.update({
    "hermite quintics": [([], ValueError), (None, TypeError), ("abc", TypeError), ([1, 2], TypeError),
                         (np.zeros((3, 2)), TypeError)],
    "net": [
        (np.zeros(4), ValueError), ([[NAN, 0.0], [0.0, 0.0]], ValueError), (np.zeros((0, 2)), ValueError),
        (np.zeros((2, 2, 2, 2)), ValueError), ("abc", TypeError), (None, TypeError),
        ([[True, False], [False, True]], TypeError),
    ],
    "corner matrix": [
        (np.zeros((3, 4, 3)), ValueError), (np.full((4, 4, 3), NAN), ValueError), (np.zeros((4, 4, 0)), ValueError),
        (np.zeros(4), ValueError), ("abc", TypeError), (None, TypeError),
    ],
    "coons data": [(None, TypeError), ([1, 2], TypeError), ("abc", TypeError), (np.zeros((4, 4, 3)), TypeError)],
    "sides": [
        (None, TypeError), ("abc", TypeError), (np.zeros((2, 3)), TypeError), ([], TypeError),
        ([[[NAN, 0.0, 0.0], [1.0, 1.0, 1.0]]], ValueError), ([[[True, False, True]]], TypeError),
    ],
    "vector": [
        ([1.0, 2.0], ValueError), ([NAN, 0.0, 0.0], ValueError), ("abc", TypeError), (None, TypeError),
        ([True, False, True], TypeError),
    ],
    "free": [(np.zeros((4, 3, 3)), ValueError), (np.full((4, 2, 3), NAN), ValueError), ("abc", TypeError),
             ([[True]], TypeError)],
})
BAD_VALUES["positive"] = BAD_VALUES["real"] + [
    (0.0, ValueError), (-1.0, ValueError), (0, ValueError), (F(-1, 2), ValueError),
]
BAD_VALUES["point or None"] = [(v, e) for v, e in BAD_VALUES["point"] if v is not None]
BAD_VALUES["count or None"] = [(v, e) for v, e in BAD_VALUES["count"] if v is not None]

CASES = [
    pytest.param(module, func, arg, value, error, id=f"{func}-{arg}-{k}")
    for module, func, arg, kind in ARGUMENTS
    for k, (value, error) in enumerate(BAD_VALUES.get(kind, []))
]


def _public_functions(module) -> set[str]:
    return set(module.__all__) - NOT_FUNCTIONS.get(module, set())


@pytest.mark.parametrize("module", [curves, planar, splines, circle, ph, coons, tensor], ids=lambda m: m.__name__)
def test_every_public_name_is_in_the_table(module):
    # a new public function must come with its good call in CALLS
    assert set(CALLS[module]) == _public_functions(module)
    assert NOT_FUNCTIONS.get(module, set()) <= set(module.__all__)


@pytest.mark.parametrize("module", [curves, planar, splines, circle, ph, coons, tensor], ids=lambda m: m.__name__)
def test_every_argument_of_every_function_has_a_kind(module):
    for func, call in CALLS[module].items():
        assert list(inspect.signature(call).parameters) == _signature(module, func), func  # each can be replaced
    assert [(f, arg) for m, f, arg, kind in ARGUMENTS if m is module and kind not in BAD_VALUES] == []


@pytest.mark.parametrize("module", [curves, planar, splines, circle, ph, coons, tensor], ids=lambda m: m.__name__)
def test_the_good_calls_work(module):
    for func, call in CALLS[module].items():
        call()  # raises if the table's good input is not good


@pytest.mark.parametrize("module, func, arg, value, error", CASES)
def test_bad_argument_is_refused_by_name(module, func, arg, value, error):
    with pytest.raises(error, match="^" + re.escape(arg)):
        CALLS[module][func](**{arg: value})


# ---------------------------------------------------------------------------------------------
# The examples of the issue
# ---------------------------------------------------------------------------------------------


def test_negative_tolerances_no_longer_change_answers():
    with pytest.raises(ValueError, match=r"^rtol must be >= 0"):
        planar.cusps(CUSP, rtol=-1)
    with pytest.raises(ValueError, match=r"^tol must be >= 0"):
        circle.classify(2, 2, tol=-1)
    with pytest.raises(TypeError, match=r"^tol must be a real number >= 0"):
        circle.classify(2, 2, tol=None)
    with pytest.raises(ValueError, match=r"^atol must be >= 0"):
        planar.curve_is_convex(ARCH, atol=-1)
    assert circle.classify(2, 2, tol=0) == "cusp"  # the cusp of Chang C4.3, λ = 2
    assert planar.cusps(CUSP, rtol=0).tolist() == [0.5]  # P'(1/2) = 0 exactly for λ = 2


def test_bool_is_refused_everywhere_a_number_is_expected():
    for call in (
        lambda: circle.classify(True, 2), lambda: circle.quarter_circle_cubic(True), lambda: splines.gc1_join(P_JOIN, True),
        lambda: curves.subdivide(ARCH, True), lambda: curves.derivative(ARCH, True),
        lambda: splines.c1_next_point(P_JOIN, 1, True),
        lambda: curves.evaluate(ARCH, True), lambda: planar.curve_is_convex(ARCH, True),
    ):
        with pytest.raises(TypeError, match="True|booleans"):
            call()


# ---------------------------------------------------------------------------------------------
# Extreme magnitudes: verdicts as unscaled, values scaled
# ---------------------------------------------------------------------------------------------

SCALES = [1e200, 1e-200, 2.0**665, 2.0**-665, 3e150, 7e-180]
scales = pytest.mark.parametrize("s", SCALES, ids=lambda s: f"{s:.0e}")


def test_curvature_far_outside_the_unit_interval():
    # y = x^2, x = 2t - 1: κ = 2 / (1 + 4x^2)^(3/2); at t = 1e103 the cube of the speed overflows a float
    parabola = np.array([[-1.0, 1.0], [0.0, -1.0], [1.0, 1.0]])
    for t in (1e20, 1e103, -1e120):
        q = float(1 + 4 * (2 * F(t) - 1) ** 2)
        assert math.isclose(float(curves.curvature(parabola, t)), 2 / q / math.sqrt(q), rel_tol=1e-12)


@scales
def test_curvature_and_torsion_scale_as_one_over_s(s):
    t = np.linspace(0, 1, 7)
    # parabola y = x^2 (x = 2t - 1): κ = 2 / (1 + 4x^2)^(3/2); the twisted cubic: τ = 1/(1 + 9t^2 + 9t^4)
    x = 2 * t - 1
    parabola = np.array([[-1.0, 1.0], [0.0, -1.0], [1.0, 1.0]])
    np.testing.assert_allclose(curves.curvature(parabola * s, t) * s, 2 / (1 + 4 * x * x) ** 1.5, rtol=1e-12)
    np.testing.assert_allclose(curves.torsion(SPACE * s, t) * s, 1 / (1 + 9 * t**2 + 9 * t**4), rtol=1e-12)
    np.testing.assert_allclose(curves.curvature(SPACE * s, t) * s, curves.curvature(SPACE, t), rtol=1e-12)


@scales
def test_convex_hull_and_the_hull_test_keep_every_vertex(s):
    hull = curves.convex_hull(np.vstack([ARCH, [[2.0, 1.0], [1.0, 0.0]]]) * s)
    np.testing.assert_allclose(hull / s, [[0, 0], [4, 0], [3, 2], [1, 2]], rtol=1e-15)
    assert curves.hulls_may_intersect(ARCH * s, (ARCH + [0.0, 2.5]) * s) is False  # one above the other
    assert curves.hulls_may_intersect(ARCH * s, (ARCH + [0.0, 1.5]) * s) is True
    assert curves.hulls_may_intersect(ARCH * s, ARCH[::-1] * s) is True


@scales
def test_convexity_verdicts_do_not_depend_on_the_scale(s):
    pentagram = np.array([[math.cos(4 * math.pi * k / 5), math.sin(4 * math.pi * k / 5)] for k in range(5)])
    for points, convex in ((ARCH, True), (ZIGZAG, False), (pentagram, False), (quarter(0.5), True)):
        assert planar.polygon_is_convex(points * s) is convex
    assert planar.curve_is_convex(ARCH * s) is True
    assert planar.curve_is_convex(ZIGZAG * s) is False
    assert planar.curve_is_convex(CUSP * s) is False


@scales
def test_singular_points_do_not_depend_on_the_scale(s):
    # Chang C4.3: inflections at t^2 - t + (λ - 1)/(3λ - 2) = 0; the loop of λ = 3 at 1/2 -+ sqrt(3/28)
    r = math.sqrt(1 - 4 * (1 / 3) / 2) / 2
    np.testing.assert_allclose(planar.inflections(INFLECTED * s), [0.5 - r, 0.5 + r], rtol=1e-12)
    np.testing.assert_allclose(planar.curvature_sign_changes(INFLECTED * s), [0.5 - r, 0.5 + r], rtol=1e-6)
    np.testing.assert_allclose(planar.cusps(CUSP * s), [0.5], rtol=1e-12)
    v = math.sqrt(3 / 28)
    np.testing.assert_allclose(planar.self_intersection(LOOP * s), [0.5 - v, 0.5 + v], rtol=1e-12)
    kind, a, b = circle.singular_point(LOOP * s)
    assert kind == "crunode"
    np.testing.assert_allclose([a, b], [0.5 - v, 0.5 + v], rtol=1e-12)
    assert circle.classify_curve(LOOP * s) == "loop"
    assert circle.classify_curve(CUSP * s) == "cusp"


@pytest.mark.parametrize("s", [1e100, 1e-100, 2.0**300], ids=lambda s: f"{s:.0e}")
def test_inflection_quadratic_scales_as_s_squared(s):
    # for λ = 4/3: -λ(3λ - 2) [t^2 - t + (λ - 1)/(3λ - 2)] = -(8/3)(t^2 - t + 1/6)
    np.testing.assert_allclose(planar.inflection_quadratic(INFLECTED * s) / (s * s), [-8 / 3, 8 / 3, -4 / 9], rtol=1e-12)


def test_inflection_quadratic_refuses_coefficients_beyond_the_float_range():
    with pytest.raises(ValueError, match=r"^points: the result overflows the float range"):
        planar.inflection_quadratic(INFLECTED * 1e200)


@scales
def test_join_continuity_verdicts_and_scaled_values(s):
    base = splines.join_continuity(P_JOIN, Q_JOIN)
    assert (base.C0, base.C1, base.C2, base.GC1, base.GC2) == (True, False, False, True, False)
    report = splines.join_continuity(P_JOIN * s, Q_JOIN * s)
    assert (report.C0, report.C1, report.C2, report.GC1, report.GC2) == (True, False, False, True, False)
    # the curvature of P at its end: x'y'' - y'x'' over |P'|^3 with P'(1) = (2, 0), P''(1) = (0, -2)
    assert math.isclose(report.curvature_p * s, -4 / 8, rel_tol=1e-12)
    assert math.isclose(report.alpha, 2.0, rel_tol=1e-12)
    broken = splines.join_continuity(P_JOIN * s, (Q_JOIN + [0.0, 1.0]) * s)
    assert broken.C0 is False and math.isclose(broken.gap / s, 1.0, rel_tol=1e-12)


@scales
def test_join_continuity_with_extreme_knot_intervals(s):
    # C1 over intervals du0, du1 iff q1 - q0 = (du1/du0)(p2 - p1): here du1/du0 = 2
    q = np.array([[2.0, 1.0], [4.0, 1.0], [5.0, 2.0]])
    report = splines.join_continuity(P_JOIN, q, du0=s, du1=2 * s)
    assert report.C1 is True and report.C2 is False


@scales
def test_parametric_continuity_verdicts_and_scaled_jumps(s):
    p = SEGMENTS[0]
    q = np.vstack([splines.cr_next_points(p, 1, 2, 2), [[9.0, 1.0]]])  # C2 over knots 0, 1, 3
    assert splines.parametric_continuity([p * s, q * s], [0, 1, 3], 3).orders.tolist() == [2]
    assert splines.parametric_continuity([p, q], np.array([0, 1, 3]) * s, 3).orders.tolist() == [2]
    # the jump of the third derivative: 3! (Δ^3 q_0 / 2^3 - Δ^3 p_0), largest coordinate, times s
    jumps = splines.parametric_continuity([p * s, q * s], [0, 1, 3], 3).jumps
    third = 6 * np.abs((q[3] - 3 * q[2] + 3 * q[1] - q[0]) / 8 - (p[3] - 3 * p[2] + 3 * p[1] - p[0])).max()
    assert math.isclose(jumps[0, 3] / s, third, rel_tol=1e-12)
    assert jumps[0, 0] == 0


def test_classify_and_cusp_curve_for_huge_tangent_lengths():
    for lam, mu in ((1e300, 1e300), (1e300, 1.5), (1.5, 1e300), (1e154, 1e154)):
        g = F(lam) * F(mu) - 4 * (F(lam) - 1) * (F(mu) - 1)  # the sign of g, exactly
        assert circle.classify(lam, mu) == ("two inflections" if g > 0 else "loop")
    assert math.isclose(float(circle.cusp_curve(1e300)), 4 / 3, rel_tol=1e-15)  # the asymptote μ = 4/3
    assert float(circle.cusp_curve(1.7e308)) == pytest.approx(4 / 3)


def test_exact_polygons_beyond_the_float_range():
    huge = fracs(ARCH) * 10**400
    assert planar.polygon_is_convex(huge) is True
    assert planar.polygon_is_convex(fracs(ZIGZAG) * 10**400) is False
    assert planar.polygon_is_convex(fracs(ARCH) / 10**400) is True


# ---------------------------------------------------------------------------------------------
# Huge requests: a ValueError before allocation
# ---------------------------------------------------------------------------------------------


def test_huge_results_are_refused_before_allocation():
    with pytest.raises(ValueError, match=r"^depth asks for a result of .* above the limit"):
        curves.subdivide_repeatedly(np.zeros((100, 3)), 20)
    with pytest.raises(ValueError, match=r"^depth asks for a result"):
        curves.subdivide_repeatedly(fracs([[0, 0], [1, 2], [3, 2], [4, 0]]), 15)  # exact: a lower cap
    assert curves.subdivide_repeatedly(fracs([[0, 0], [1, 2], [3, 2], [4, 0]]), 4).shape == (16, 4, 2)
    with pytest.raises(ValueError, match=r"^n asks for a result"):
        curves.bezier_basis(10**9, 0.5)
    with pytest.raises(ValueError, match=r"^n asks for a result"):
        curves.bezier_basis(999, np.linspace(0, 1, 10**4))
    with pytest.raises(ValueError, match=r"^samples asks for a result"):
        planar.curve_is_convex(ARCH, samples=2**40)
    with pytest.raises(ValueError, match=r"^r asks for a result"):
        splines.parametric_continuity(SEGMENTS, KNOTS, 10**9)
    with pytest.raises(ValueError, match=r"^lams and mus asks for a result"):
        circle.classification_grid(np.linspace(0.1, 4, 4000), np.linspace(0.1, 4, 4000))
    with pytest.raises(ValueError, match=r"^lams and mus asks for a result"):
        circle.classification_grid(np.linspace(0.1, 4, 100), np.linspace(0.1, 4, 100), method="curve")
    with pytest.raises(ValueError, match=r"^points asks for a result"):
        curves.convex_hull(np.zeros((curves.MAX_HULL_POINTS + 1, 2)))
    ring = np.array([[math.cos(a), math.sin(a)] for a in np.linspace(0, 2 * math.pi, 3000, endpoint=False)])
    with pytest.raises(ValueError, match=r"^p and q asks for a result"):
        curves.hulls_may_intersect(ring, ring + 0.5)
    with pytest.raises(ValueError, match=r"^points must be those of a curve of degree at most 200"):
        planar.curvature_sign_changes(np.random.default_rng(0).random((202, 2)))


def test_r_above_the_degree_checks_no_more_than_the_degree():
    # derivatives of order > n vanish on both sides: a C^n join is C^r for every r
    p = SEGMENTS[0]
    q = splines.cr_next_points(p, 1, 2, 3)  # the same polynomial continued
    result = splines.parametric_continuity([p, q], [0, 1, 3], 1000)
    assert result.orders.tolist() == [1000] and result.holds
    assert result.jumps.shape == (1, 1001) and not np.any(result.jumps[:, 4:])


def test_regions_grid_is_classify_cell_by_cell():
    lams = np.array([0.3, 1.0, 1.2, 4 / 3, 1.5, 2.0, 2.5, 3.0, 10.0])
    codes = circle.classification_grid(lams, lams)
    expected = [[circle.SHAPES.index(circle.classify(float(lam), float(mu))) for lam in lams] for mu in lams]
    assert codes.tolist() == expected


def test_singular_point_and_self_intersection_agree():
    rng = np.random.default_rng(7)
    for _ in range(200):
        points = rng.normal(size=(4, 2))
        kind, s, t = circle.singular_point(points, tol=0)
        pair = planar.self_intersection(points, all_real=True)
        assert (kind == "crunode") == (pair is not None)
        if pair is not None:
            np.testing.assert_allclose([s, t], pair, rtol=1e-12, atol=1e-12)
            p = curves.evaluate(points, [s, t])  # a double point: P(s) = P(t)
            np.testing.assert_allclose(p[0], p[1], atol=1e-6 * (1 + abs(s) + abs(t)) ** 3)


# ---------------------------------------------------------------------------------------------
# Overflow of the result: refused by name
# ---------------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "call, names",
    [
        (lambda: curves.evaluate([[0.0], [1e308]], 3.0), "points and t"),
        (lambda: curves.de_casteljau([[0.0], [1e308]], 3.0), "points and t"),
        (lambda: curves.subdivide([[0.0], [1e308]], 3.0), "points and t0"),
        (lambda: curves.restrict([[0.0], [1e308]], 0.0, 3.0), "points, a and b"),
        (lambda: curves.curvature(ARCH, 1e200), "points and t"),
        (lambda: curves.torsion(SPACE, -1e200), "points and t"),
        (lambda: curves.to_edge_vectors([[1e308], [-1e308]]), "points"),
        (lambda: curves.from_edge_vectors([[1e308], [1e308]]), "a"),
        (lambda: curves.bezier_basis(5, 1e100), "n and t"),
        (lambda: splines.gc1_join(P_JOIN, 1e308), "p and alpha"),
        (lambda: splines.gc2_join(P_JOIN, 1e300, 1.0), "p, alpha and eta"),
        (lambda: splines.c1_next_point(P_JOIN, 1e-300, 1e300), "du1/du0"),
        (lambda: splines.cr_next_points([[0.0, 0.0], [1e300, 1e300]], 1.0, 1e10, 1), "p, du0 and du1"),
        (lambda: circle.radial_error(1e200, 0.5), "lam and t"),
        (lambda: circle.radial_error_closed_form(1e200), "lam"),
        (lambda: circle.max_radial_error(1e200), "lam"),
        (lambda: circle.radial_error_coefficients(1e200), "lam"),
        (lambda: ph.hodograph(1e200 * PH_W), "w"),  # S0: w² of w near 1e200
        (lambda: ph.control_points(1e200 * PH_W), "w"),
        (lambda: ph.control_points(1e154 * PH_W, (1.7e308, 0.0)), "w and p0"),
        (lambda: ph.speed([[1e200, 0.0], [0.0, 1e200]]), "w"),
        (lambda: ph.length(1e200 * PH_W), "w"),
        (lambda: ph.arc_length_polynomial(1e155 * PH_W), "w"),
        (lambda: ph.evaluate(PH_W, 1e120), "w, t and p0"),
        (lambda: ph.arc_length(PH_W, 1e120), "w and t"),
        (lambda: ph.offset(1e200 * PH_W, 0.1), "w, d and p0"),
        (lambda: ph.offset_cusps(1e100 * PH_W, 1e300), "w and d"),
        (lambda: ph.tschirnhausen(1e120), "s"),
        (lambda: ph.tschirnhausen_form([[1e200, 0.0], [1e200, 1e200]]), "w and p0"),
        (lambda: ph.hermite_quintics(0, 1e308, 1e308, 1e308), "p0, p1, d0 and d1"),
    ],
)
def test_results_beyond_the_float_range_are_refused(call, names):
    with pytest.raises(ValueError, match="^" + re.escape(names)):
        call()


# ---------------------------------------------------------------------------------------------
# No result shares memory with an input
# ---------------------------------------------------------------------------------------------


def _arrays(result):
    if isinstance(result, np.ndarray):
        yield result
    elif isinstance(result, (tuple, list)):
        for part in result:
            yield from _arrays(part)
    elif hasattr(result, "__dataclass_fields__"):
        for name in result.__dataclass_fields__:
            yield from _arrays(getattr(result, name))


ONE_POINT = [[1.0, 2.0]]
ALIAS_CALLS = [
    ("evaluate", lambda P: curves.evaluate(P, 0.0)),
    ("de_casteljau", lambda P: curves.de_casteljau(P, F(1, 2))),
    ("hodograph", curves.hodograph),
    ("derivative 0", lambda P: curves.derivative(P, 0)),
    ("reverse", curves.reverse),
    ("subdivide 0", lambda P: curves.subdivide(P, 0)),
    ("subdivide 1", lambda P: curves.subdivide(P, 1)),
    ("restrict 0 1", lambda P: curves.restrict(P, 0, 1)),
    ("subdivide_repeatedly 0", lambda P: curves.subdivide_repeatedly(P, 0)),
    ("elevate 0", lambda P: curves.elevate(P, 0)),
    ("convex_hull", curves.convex_hull),
    ("to_edge_vectors", curves.to_edge_vectors),
    ("from_edge_vectors", curves.from_edge_vectors),
    ("inflection_quadratic", planar.inflection_quadratic),
    ("gc0_join", splines.gc0_join),
    ("gc1_join", lambda P: splines.gc1_join(P, 1)),
    ("gc2_join", lambda P: splines.gc2_join(P, 1, 2, m=2)),
    ("join_continuity", lambda P: splines.join_continuity(P, P[::-1])),
    ("c1_next_point", lambda P: splines.c1_next_point(P, 1, 1)),
    ("cr_next_points 0", lambda P: splines.cr_next_points(P, 1, 1, 0)),
    ("cr_next_points n", lambda P: splines.cr_next_points(P, 1, 1, P.shape[0] - 1)),
    ("parametric_continuity", lambda P: splines.parametric_continuity([P, P], [0, 1, 2], 1)),
    ("evaluate_spline", lambda P: splines.evaluate_spline([P], [0, 1], [0.0, 1.0])),
    ("ph.preimage_pairs", ph.preimage_pairs),  # S0: P read as a preimage (rows (a_k, b_k))
    ("ph.hodograph", ph.hodograph),
    ("ph.control_points", ph.control_points),
    ("ph.speed", ph.speed),
    ("ph.arc_length_polynomial", ph.arc_length_polynomial),
]


@pytest.mark.parametrize("name, call", ALIAS_CALLS, ids=[name for name, _ in ALIAS_CALLS])
@pytest.mark.parametrize("exact", [False, True], ids=["floats", "fractions"])
def test_no_result_shares_memory_with_its_input(name, call, exact):
    for rows in ([[0, 0], [1, 2], [3, 2], [4, 0]], [[0, 0], [2, 1]]):
        points = fracs(rows) if exact else np.array(rows, dtype=float)
        _assert_unshared(name, call, points)


def _assert_unshared(name, call, given):
    """``call(given)`` returns arrays that share no memory and no element with ``given``."""
    before = given.copy()
    parts = list(_arrays(call(given)))
    assert parts, name
    for part in parts:
        assert not np.shares_memory(part, given), name
        if part.dtype == object:  # no shared element either: writing to it leaves the input alone
            part.flat[:] = 99
    assert np.array_equal(given, before)


def test_no_result_shares_memory_with_a_one_point_input():
    for points in (np.array(ONE_POINT), fracs(ONE_POINT)):
        for call in (curves.reverse, curves.convex_hull, curves.from_edge_vectors, curves.to_edge_vectors,
                     lambda P: curves.subdivide_repeatedly(P, 0), lambda P: curves.elevate(P, 0),
                     lambda P: curves.derivative(P, 0), lambda P: curves.de_casteljau(P, 0)[0]):
            assert not np.shares_memory(call(points), points)
        segments = [points, points]
        assert not np.shares_memory(splines.evaluate_spline(segments, [0, 1, 2], 1.0), points)


# ---------------------------------------------------------------------------------------------
# PH curves (S0): data with no answer, and scale
# ---------------------------------------------------------------------------------------------

ZERO_DERIVATIVES = [0, 0.0, 0j, -0.0 + 0j, (0.0, 0.0), [0.0, -0.0], (F(0), F(0)), np.zeros(2)]
HERMITE = dict(p0=(0.0, 0.0), p1=(1.0, 0.0), d0=(1.0, 1.0), d1=(1.0, -1.0))


@pytest.mark.parametrize("func", [ph.hermite_quintics, ph.good_hermite_quintic], ids=lambda f: f.__name__)
@pytest.mark.parametrize("end", ["d0", "d1"])
@pytest.mark.parametrize("zero", ZERO_DERIVATIVES, ids=repr)
def test_S0_6_zero_end_derivatives_are_refused_by_name(func, end, zero):
    # r'(0) = w0² = 0 (or r'(1) = w2² = 0): w vanishes at an end, a cusp; no regular interpolant
    with pytest.raises(ValueError, match=rf"^{end} must be a non-zero end derivative: r'\({end[1]}\) = w² = 0"):
        func(**dict(HERMITE, **{end: zero}))


@pytest.mark.parametrize("end", ["p0", "p1", "d0", "d1"])
@pytest.mark.parametrize("bad, error", [
    (complex(NAN, 0.0), ValueError), (complex(0.0, INF), ValueError), ([1.0, 2.0, 3.0], ValueError),
    ([[1.0, 2.0]], ValueError), (np.array([1 + 1j, 2]), TypeError), ("1+2j", TypeError),
], ids=["nan", "inf", "3d", "2x1", "complex array", "string"])
def test_S0_6_bad_end_data_are_refused_by_name(end, bad, error):
    with pytest.raises(error, match=rf"^{end} "):
        ph.hermite_quintics(**dict(HERMITE, **{end: bad}))


THROUGH_ZERO = [  # preimages with w(t) = 0 for some t in [0, 1]: a cusp of r
    [[1.0, 0.0], [-1.0, 0.0]],  # w(1/2) = 0
    [[0.0, 0.0], [1.0, 1.0]],  # w(0) = 0
    [[2.0, 1.0], [0.0, 0.0]],  # w(1) = 0
    [[0.0, 0.0], [0.0, 0.0]],  # w = 0: a point
    [[1.0, 1.0], [-1.0, -1.0], [1.0, 1.0]],  # a quintic: w(1/2) = 0 (double)
]


@pytest.mark.parametrize("w", THROUGH_ZERO, ids=lambda w: str(w))
@pytest.mark.parametrize("call", [
    lambda w: ph.offset(w, 0.1), ph.rotation_index, ph.bending_energy,
    lambda w: ph.tangent_angle(w, np.linspace(0, 1, 5)),
], ids=["offset", "rotation_index", "bending_energy", "tangent_angle"])
def test_S0_a_preimage_through_zero_is_refused_where_a_tangent_is_needed(w, call):
    with pytest.raises(ValueError, match=r"^w vanishes"):
        call(w)


@pytest.mark.parametrize("call", [ph.unit_tangent, ph.unit_normal, ph.curvature], ids=lambda f: f.__name__)
def test_S0_tangent_normal_and_curvature_refuse_a_zero_of_w_by_its_parameter(call):
    with pytest.raises(ValueError, match=r"^w vanishes at t = 0\.5: the curve stops there"):
        call([[1.0, 0.0], [-1.0, 0.0]], [0.25, 0.5])
    call([[1.0, 0.0], [-1.0, 0.0]], [0.25, 0.75])  # elsewhere it is a regular straight line


@pytest.mark.parametrize("call, message", [
    (lambda: ph.tschirnhausen_form(PH_W), r"^w must be the preimage of a cubic \(2 control points\); got 3"),
    (lambda: ph.tschirnhausen_form([[1.0, 0.0], [3.0, 0.0]]), r"^w: w0 and w1 are real multiples"),
    (lambda: ph.tschirnhausen_form([[1.0, 1.0], [1.0, 1.0]]), r"^w: w0 and w1 are real multiples"),
    (lambda: ph.cubic_preimage(np.zeros((5, 2))), r"^points must be the 4 control points of a cubic"),
    (lambda: ph.cubic_polygon_conditions(np.zeros((3, 2))), r"^points must be the 4 control points"),
    (lambda: ph.is_ph_cubic(np.zeros((4, 3))), r"^points must be points in the plane"),
    (lambda: ph.cubic_preimage(ARCH), r"^points are not the control polygon of a PH cubic: L2 = "),
    (lambda: ph.hodograph(np.ones((2, 2), dtype=complex)), r"^w must be complex control points of shape \(m\+1,\)"),
    (lambda: ph.hodograph(np.ones((2, 3))), r"^w must be points in the plane"),
    (lambda: ph.hodograph([1j, complex(NAN, 1.0)]), r"^w must be finite"),
    (lambda: ph.hodograph(np.zeros(0, dtype=complex)), r"^w must hold at least one control point"),
    (lambda: ph.parameter_at_length(PH_W, [0.1, 2.0]), r"^s must lie in \[0, length\]"),
    (lambda: ph.parameter_at_length(PH_W, -1e-3), r"^s must lie in \[0, length\]"),
    (lambda: ph.quadrature_length(ARCH, 0), r"^nodes must be at least 1"),
    (lambda: ph.tangent_angle(PH_W, [[0.5]]), r"^t must be a 1-D array of parameters"),
])
def test_S0_data_of_the_wrong_kind_are_refused_with_the_reason(call, message):
    with pytest.raises(ValueError, match=message):
        call()


def test_S0_booleans_among_complex_points_are_refused():
    with pytest.raises(TypeError, match=r"^w must contain numbers, got booleans"):
        ph.hodograph([True, 1j])
    with pytest.raises(TypeError, match=r"^p0 "):
        ph.control_points([1j, 1.0], np.bool_(True))


@pytest.mark.parametrize("s", [2.0**300, 2.0**-300, 1e150, 3e-140], ids=lambda s: f"{s:.0e}")
def test_S0_scale_free_answers_do_not_depend_on_the_scale_of_w(s):
    # scaling w by s scales r' = w² by s², so the tangent, normal, angle and rotation index stay,
    # the curvature scales by 1/s² and the bending energy ∫κ² ds = ∫κ² σ dt by 1/s² too
    t = np.linspace(0.0, 1.0, 7)
    big = s * PH_W
    np.testing.assert_allclose(ph.unit_tangent(big, t), ph.unit_tangent(PH_W, t), rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(ph.unit_normal(big, t), ph.unit_normal(PH_W, t), rtol=1e-12, atol=1e-15)
    np.testing.assert_allclose(ph.tangent_angle(big, t), ph.tangent_angle(PH_W, t), rtol=1e-12, atol=1e-15)
    assert math.isclose(ph.rotation_index(big), ph.rotation_index(PH_W), rel_tol=1e-12)
    np.testing.assert_allclose(ph.curvature(big, t) * s * s, ph.curvature(PH_W, t), rtol=1e-12)
    assert math.isclose(ph.bending_energy(big) * s * s, ph.bending_energy(PH_W), rel_tol=1e-12)


# cagd.coons and cagd.tensor: huge grids, overflow, no shared memory
# ---------------------------------------------------------------------------------------------

#: a corner matrix whose entries alternate in sign near the float limit: differences overflow
ALTERNATING = np.where(np.indices((4, 4, 3)).sum(axis=0) % 2 == 0, 1.0, -1.0) * 1.7e308
LINE_DATA = coons.CoonsData([[[0.0], [1.0]]], [[[1.0], [2.0]]], [[[0.0], [1.0]]], [[[1.0], [2.0]]])


def test_coons_and_tensor_refuse_huge_grids_before_allocation():
    fine = np.linspace(0, 1, 1001)  # 1001^2 grid points: above the limit of 10^6
    for call in (lambda: coons.bicubic(CORNER, fine, fine), lambda: coons.blended(DATA1, fine, fine),
                 lambda: coons.plane((1, 0, 0), (0, 1, 0), (0, 0, 0), fine, fine), lambda: coons.sphere(fine, fine),
                 lambda: tensor.evaluate(NET, fine, fine), lambda: tensor.weights(3, 3, fine, fine)):
        with pytest.raises(ValueError, match=r"^u and v asks for a result of 1e\+06 grid points"):
            call()
    # the matrix forms build a bordered matrix at every point: a lower cap
    t = np.linspace(0, 1, 51)
    with pytest.raises(ValueError, match=r"^u and v asks for a result of 2.6e\+03 grid points"):
        coons.cubic_matrix(DATA1, t, t)
    assert coons.cubic_matrix(DATA1, t[:50], t[:50]).shape == (50, 50, 3)
    # few grid points but many coordinates each
    wide = np.zeros((2, 2, 10**5))
    with pytest.raises(ValueError, match=r"^u and v asks for a result of .* coordinates"):
        tensor.evaluate(wide, t, t[:20])
    with pytest.raises(ValueError, match=r"^times_u and times_v asks for a result"):
        tensor.elevate(np.zeros((2, 2, 1)), 10**4, 10**4)


@pytest.mark.parametrize(
    "call, names",
    [
        (lambda: coons.hermite_basis(1, 1e200), "t"),
        (lambda: coons.plane((1e308, 0, 0), (1e308, 0, 0), (0, 0, 0), 1.5, 1.5), "a, b, c, u and v"),
        (lambda: coons.normal((1e200, 1e200, 0), (0, 1e200, 1e200)), "r_u and r_v"),
        (lambda: coons.CoonsData([[[-1.7e308], [1.7e308]], [[0.0], [0.0]]], [[[1e308], [1e308]], [[0.0], [0.0]]],
                                 [[[-1.7e308], [1e308]], [[0.0], [0.0]]], [[[1.7e308], [1e308]], [[0.0], [0.0]]]),
         "u0, u1, v0, v1"),
        (lambda: coons.ruled([[1e308]], [[-1e308]], 0.5, 3.0), "u0, u1, u and v"),
        (lambda: coons.bilinear(LINE_DATA, 1e155, 1e155), "data, u and v"),
        (lambda: coons.blended(DATA1, 1e120, 1e120), "data, u and v"),
        (lambda: coons.blended_matrix(DATA1, 1e120, 0.5), "data, u and v"),
        (lambda: coons.boundary_matrix(DATA1, 1e120, 0.5), "data, u and v"),
        (lambda: coons.quintic_blended(DATA2, 0.5, 1e80), "data, u and v"),
        (lambda: coons.bicubic(CORNER * 1e307, 3.0, 3.0), "M, u and v"),
        (lambda: coons.bicubic(CORNER, 1e200, 0.5), "M, u and v"),
        (lambda: coons.bicubic_normal(CORNER * 1e200, 0.5, 0.5), "M, u and v"),
        (lambda: coons.bicubic_data(ALTERNATING), "M"),
        (lambda: coons.g1_join(CORNER * 1e307, 1e10), "M and lam"),
        (lambda: coons.g1_join(ALTERNATING, 1), "M"),
        (lambda: tensor.evaluate(NET * 1e306, 5.0, 5.0), "net, u and v"),
        (lambda: tensor.de_casteljau(NET * 1e306, 5.0, 5.0), "net, u and v"),
        (lambda: tensor.derivative(ALTERNATING, 0, 2), "net"),
        (lambda: tensor.normal(NET * 1e200, 0.5, 0.5), "net, u and v"),
        (lambda: tensor.weights(3, 3, 1e200, 0.5), "u and v"),
        (lambda: tensor.from_hermite(ALTERNATING), "M"),
        (lambda: tensor.to_hermite(ALTERNATING), "net"),
    ],
)
def test_coons_and_tensor_results_beyond_the_float_range_are_refused(call, names):
    with pytest.raises(ValueError, match="^" + re.escape(names) + ": the result overflows the float range"):
        call()


def test_coons_and_tensor_keep_extreme_but_finite_results():
    # convex combinations of huge points stay finite: no false alarm
    big = np.full((4, 4, 3), 1.7e308)
    assert np.all(tensor.evaluate(big, [0.0, 0.5, 1.0], 0.5) == 1.7e308)
    np.testing.assert_allclose(tensor.elevate(big, 2, 1), np.full((6, 5, 3), 1.7e308), rtol=1e-15)
    tiny = CORNER * 1e-300  # the bicubic patch and its Bézier form scale as the data
    np.testing.assert_allclose(coons.bicubic(tiny, 0.3, 0.6) / 1e-300, coons.bicubic(CORNER, 0.3, 0.6), rtol=1e-12)
    np.testing.assert_allclose(tensor.from_hermite(tiny) / 1e-300, tensor.from_hermite(CORNER), rtol=1e-12,
                               atol=1e-12 * np.abs(CORNER).max())  # entries near 0 come from cancellation


COONS_ALIAS_CALLS = [
    ("plane", lambda M: coons.plane(M[0, 0], M[0, 1], M[0, 2], 0.0, 0.0)),
    ("normal", lambda M: coons.normal(M, M)),
    ("ruled", lambda M: coons.ruled(M[0], M[1], 0.0, 0.0)),
    ("bicubic", lambda M: coons.bicubic(M, 0, 0)),
    ("bicubic_data", lambda M: coons.bicubic_data(M).sides["u0"]),
    ("corner_matrix", lambda M: coons.corner_matrix(coons.bicubic_data(M))),
    ("g1_join", lambda M: coons.g1_join(M, 1)),
    ("g1_join free", lambda M: coons.g1_join(M, 1, M[:, :2])),
    ("evaluate", lambda M: tensor.evaluate(M, 0, 0)),
    ("de_casteljau 0", lambda M: tensor.de_casteljau(M, 0, 0)),
    ("elevate 0", lambda M: tensor.elevate(M, 0, 0)),
    ("derivative 0", lambda M: tensor.derivative(M, 0, 0)),
    ("from_hermite", tensor.from_hermite),
    ("to_hermite", tensor.to_hermite),
]


@pytest.mark.parametrize("name, call", COONS_ALIAS_CALLS, ids=[name for name, _ in COONS_ALIAS_CALLS])
@pytest.mark.parametrize("exact", [False, True], ids=["floats", "fractions"])
def test_no_coons_or_tensor_result_shares_memory_with_its_input(name, call, exact):
    M = np.array([[[F(int(x), 3) for x in p] for p in row] for row in np.arange(48).reshape(4, 4, 3)], dtype=object)
    _assert_unshared(name, call, M if exact else M.astype(float))


def test_coons_data_is_not_changed_through_its_inputs_or_answers():
    u0 = DATA1["u0"]
    data = coons.CoonsData([u0, DATA1["u0_v"]], SIDES["u1"], SIDES["0v"], SIDES["1v"])
    u0[:] = 7.0  # the caller's array changes afterwards ...
    data["u0"][:] = 5.0  # ... and so does an answer
    np.testing.assert_array_equal(data["u0"], DATA1["u0"])
