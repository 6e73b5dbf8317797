"""Figures of Chapter 7, positivity of triangular patches and copositive matrices (Chang Ch. 7).

* C7.2: a quadratic patch whose six coefficients A, B, C (corners) and a, b, c (edge midpoints)
  six sliders set, in the 3-D view, with every condition of Chang's decision (6), the corner
  condition, (12) and the three inequalities of Wang & Liu (C7.T7.1) shown true or false. The
  surface is linear in the coefficients: the sliders set the net's heights (ColumnSliders) and
  the page multiplies cagd's matrices; the conditions are not linear: cagd decides them for every
  combination of the sliders' stops and the page selects the line (a readout table);
* C7.T7.2: the same for a symmetric 3 x 3 matrix K and Hadeler's conditions I, IIa, IIb (the
  patch of K is x^T K x on the triangle);
* C7.E1: Chang's 4 x 4 example step by step, and one matrix for each other case 1°-4° of the
  reduction (a menu, frames): the tetrahedron T0 T1 T2 T3, the face T1 T2 T3 with the region where
  phi < 0 and the sub-triangles of the case, and the matrices A0, A, B, Z, Z^T B Z of
  copositive.reduction_step as text.
"""

from __future__ import annotations

import functools
import math
from fractions import Fraction

import numpy as np

from ... import barycentric, copositive, patch_positivity, triangular
from .. import style, view3d
from ..figure import Choice, ColumnSlider, Figure, LinearMap, register
from .triangular_patches import (DOMAIN, boundary_matrix, boundary_xy, domain_plot, net_columns, net_lines,
                                 patch_matrices, surface_columns)

_SUB = str.maketrans("0123456789", "₀₁₂₃₄₅₆₇₈₉")
YES, NO = "✓", "✗"

# -- C7.2 and C7.T7.2: a quadratic patch with six coefficients on sliders -------------------------

#: Chang's letters in the order of the sliders, and their places in the net (b200, b110, b101, b020, b011, b002)
LETTERS = ("A", "B", "C", "a", "b", "c")
NET_INDEX = {"A": 0, "c": 1, "b": 2, "B": 3, "a": 4, "C": 5}
CORNER_STOPS = (0, 4, 1)  # A, B, C: 0, 1, 2, 3, 4
EDGE_STOPS = (-2, 2, 1)  # a, b, c: -2, -1, 0, 1, 2 (5^6 = 15625 combinations)
LIVE_STEP = 0.05  # in JupyterLab the sliders take any value on this finer grid
#: fig. 7.2 (its numbers are lost in the scan): A = B = C = 2, a = b = c = -1, Wang-Liu with equality
WANG_LIU_EXAMPLE = dict(A=2, B=2, C=2, a=-1, b=-1, c=-1)
#: the 3 x 3 block A of Chang's 4 x 4 example (C7.E1): I and IIa hold, IIb does not
HADELER_EXAMPLE = dict(A=3, B=1, C=2, a=-1, b=-2, c=2)
SAMPLES = 12
QUADRATIC_BOUNDS = ((0, 1), (0, 0.87), (-2.0, 4.2))


def chang_net(A, B, C, a, b, c) -> np.ndarray:
    """The net b200, b110, b101, b020, b011, b002 of Chang's letters (fig. 7.1)."""
    return np.array([A, c, b, B, a, C], dtype=float)


def letters_of(net) -> dict:
    """Chang's letters of a quadratic net, as exact numbers (a float as the binary rational it is)."""
    return {x: Fraction(float(net[NET_INDEX[x]])) for x in LETTERS}


def _mark(ok) -> str:
    return YES if ok else NO


def _pretty(name: str) -> str:
    return (name.replace(">=", "≥").replace("sqrt(", "√(").replace(" - ", " − ")
            .replace("T1", "T₁").replace("T2", "T₂").replace("T3", "T₃"))


@functools.lru_cache(maxsize=None)
def _decision_text(values: tuple) -> str:
    net = list(values)  # A, c, b, B, a, C: the storage order b200, b110, b101, b020, b011, b002
    r = patch_positivity.quadratic_positivity(net)
    w = patch_positivity.wang_liu(net)
    lines = ["(6) boundary: " + ",  ".join(f"{_pretty(c.name)} {_mark(c.holds)}" for c in r.boundary)]
    if len(r.negative) <= 1:
        lines.append(f"negative among a, b, c: {', '.join(r.negative) or 'none'} (at most one: (6) suffices)")
    else:
        lines.append(f"negative among a, b, c: {', '.join(r.negative)}; corner {_pretty(r.vertex)}: "
                     f"{_pretty(r.corner.name)} {_mark(r.corner.holds)}")
    lines.append(f"(12) det K ≥ 0 {_mark(r.determinant.holds)}")
    lines.append("Wang–Liu (Thm 7.1): " + ",  ".join(f"W{str(k + 1).translate(_SUB)} ≥ 0 {_mark(v >= 0)}"
                                                   for k, v in enumerate(w.values))
                 + ("  → positive (sufficient)" if w.holds else "  → no conclusion"))
    lines.append(f"Chang's decision: {r.status.upper()}, decided by {_pretty(r.decided_by)}")
    return "\n".join(lines)


def decision_text(**letters) -> str:
    """The readout of the C7.2 figure for Chang's letters: every condition of the decision and of
    Wang & Liu, as cagd decides them (exactly)."""
    return _decision_text(tuple(Fraction(letters[x]) for x in ("A", "c", "b", "B", "a", "C")))


def _hadeler_names() -> list[str]:
    return ["A ≥ 0", "B ≥ 0", "C ≥ 0", "a + √(BC) ≥ 0", "b + √(CA) ≥ 0", "c + √(AB) ≥ 0"]


@functools.lru_cache(maxsize=None)
def _hadeler_text(values: tuple) -> str:
    A, c, b, B, a, C = values
    K = [[A, c, b], [c, B, a], [b, a, C]]
    h = copositive.hadeler(K)
    lines = ["I: " + ",  ".join(f"{n} {_mark(p)}" for n, p in zip(_hadeler_names(), h.condition_I_parts))
             + f"  → I {'holds' if h.condition_I else 'fails'}"]
    if h.condition_IIa is None:
        lines.append("IIa: √(ABC) + a√A + b√B + c√C ≥ 0: meaningless (a diagonal entry < 0)")
    else:
        lines.append(f"IIa: √(ABC) + a√A + b√B + c√C ≥ 0 {_mark(h.condition_IIa)}")
    lines.append(f"IIb: det K ≥ 0 {_mark(h.condition_IIb)}")
    if h.copositive:
        which = " and ".join(x for x, ok in (("IIa", h.condition_IIa), ("IIb", h.condition_IIb)) if ok)
        lines.append(f"Hadeler: K is COPOSITIVE (I and {which})")
    else:
        lines.append("Hadeler: K is NOT COPOSITIVE (" + ("I fails" if not h.condition_I else "IIa and IIb fail") + ")")
    return "\n".join(lines)


def hadeler_text(**letters) -> str:
    """The readout of the C7.T7.2 figure: Hadeler's conditions for K = [[A, c, b], [c, B, a], [b, a, C]]."""
    return _hadeler_text(tuple(Fraction(letters[x]) for x in ("A", "c", "b", "B", "a", "C")))


def _quadratic_figure(fid: str, letters: dict, text, slider_labels: dict, caption: str, alt: str, title: str):
    n = 2
    u = triangular.nodes(SAMPLES)
    Z, GX, GY = patch_matrices(n, u)
    EDGES, edges_xy = boundary_matrix(n), boundary_xy()
    floor = np.vstack([DOMAIN, DOMAIN[:1]])
    start = chang_net(**letters)

    def compute(heights=start):
        h = np.asarray(heights, dtype=float)
        return {"surface": surface_columns(h, u), "net": net_columns(h),
                "boundary": {"x": edges_xy[:, 0], "y": edges_xy[:, 1], "z": EDGES @ h},
                "floor": {"x": floor[:, 0], "y": floor[:, 1], "z": np.zeros(len(floor))},
                "readout": {"text": [text(**{x: h[NET_INDEX[x]] for x in LETTERS})]}}

    controls = []
    for x in LETTERS:
        lo, hi, step = CORNER_STOPS if x.isupper() else EDGE_STOPS
        controls.append(ColumnSlider(x, slider_labels[x], lo, hi, step, letters[x], live_step=LIVE_STEP,
                                     column="z", index=NET_INDEX[x]))
    fig = Figure(fid, compute, controls, caption=caption, alt=alt)
    view = view3d.surface_view(fig, surface="surface", triangles=triangular.subtriangles(SAMPLES).astype(np.int64),
                               net="net", net_lines=net_lines(n),
                               curves={"boundary": style.CURVE, "floor": style.GUIDE},
                               bounds=QUADRATIC_BOUNDS, z_scale=0.3, azimuth=-60, elevation=25, title=title)
    fig.draggable(None, "net", {"heights": "z"}, pinned=("x", "y"),
                  maps=[LinearMap("surface", "z", Z, input="z"), LinearMap("surface", "nx", -GX, input="z"),
                        LinearMap("surface", "ny", -GY, input="z"), LinearMap("boundary", "z", EDGES, input="z")])
    fig.readout_table("readout", list(LETTERS), text)
    fig.layout = fig.with_readout("readout", view.layout, preformatted=True)
    fig.view = view
    return fig


@register("C7.2-quadratic-decision")
def quadratic_decision_figure():
    """C7.T7.1, C7.2, Chang figs 7.1-7.3: a quadratic patch and every condition of its decision."""
    labels = {"A": "A = b₂₀₀ (at T₁)", "B": "B = b₀₂₀ (at T₂)", "C": "C = b₀₀₂ (at T₃)",
              "a": "a = b₀₁₁ (on T₂T₃)", "b": "b = b₁₀₁ (on T₁T₃)", "c": "c = b₁₁₀ (on T₁T₂)"}
    return _quadratic_figure(
        "C7.2-quadratic-decision", WANG_LIU_EXAMPLE, decision_text, labels,
        caption="A quadratic patch over the triangle with the coefficients A, B, C at the corners and a, b, c at "
                "the midpoints of the edges (Chang's fig. 7.1), its net in black and its boundary curves in "
                "blue; the grey triangle is the domain at height 0, dashed where the patch hides it. The "
                "text lists every step of Chang's decision, each condition true (✓) or false (✗): the "
                "boundary conditions (6), then which of a, b, c are negative, the corner condition, the "
                "determinant (12), and the sufficient condition of Wang and Liu (W₁ = A plus the negative "
                "ones among b, c, and so on), as cagd decides them exactly. It starts at A = B = C = 2, "
                "a = b = c = −1 (fig. 7.2), where Wang and Liu hold with equality and the patch touches 0 "
                "at the centroid. Move the sliders; drag in the view to turn it.",
        alt="A shaded curved triangular surface with its six-point control net in black and its three "
            "boundary curves in blue, over a grey triangle at height zero; six sliders set the coefficients "
            "A, B, C, a, b, c and two more turn the camera; several lines of text give each condition of "
            "the positivity test with a tick or a cross, and the verdict.",
        title="a quadratic patch: is it positive?")


@register("C7.T7.2-hadeler")
def hadeler_figure():
    """C7.3, C7.T7.2: a symmetric 3 x 3 matrix, its patch x^T K x on the triangle, Hadeler's conditions."""
    labels = {"A": "A = k₁₁", "B": "B = k₂₂", "C": "C = k₃₃", "a": "a = k₂₃", "b": "b = k₁₃", "c": "c = k₁₂"}
    return _quadratic_figure(
        "C7.T7.2-hadeler", HADELER_EXAMPLE, hadeler_text, labels,
        caption="A symmetric matrix K = [[A, c, b], [c, B, a], [b, a, C]] and its quadratic form xᵀKx on the "
                "triangle x₁ + x₂ + x₃ = 1, x ≥ 0, drawn as a Bézier patch whose net holds the entries of K "
                "(diagonal at the corners, off-diagonal at the midpoints of the edges). K is copositive "
                "exactly when the patch is nowhere below the grey triangle at height 0. The text shows "
                "Hadeler's conditions I, IIa and IIb, each true (✓) or false (✗), decided exactly by cagd. "
                "It starts at the block A of Chang's 4 × 4 example, which satisfies I and IIa but not IIb. "
                "Move the sliders; drag in the view to turn it.",
        alt="A shaded curved triangular surface, the quadratic form of a three-by-three symmetric matrix on "
            "the triangle, with its six-point net in black and its boundary curves in blue over a grey "
            "triangle at height zero; six sliders set the entries of the matrix and two more turn the "
            "camera; four lines of text give Hadeler's conditions with ticks and crosses and the verdict.",
        title="xᵀKx on the triangle")


# -- C7.4, C7.E1: the reduction of a 4 x 4 matrix on the tetrahedron ----------------------------

#: Chang's example (C7.E1)
CHANG_4X4 = [[2, -2, -1, 2], [-2, 3, 2, -3], [-1, 2, 1, 1], [2, -3, 1, 4]]
#: one matrix A0 (pivot row first) for each other case of the reduction, by the signs of a01, a02, a03
CASE_MATRICES = {
    1: [[4, 1, 0, 2], [1, 3, 2, -2], [0, 2, 1, -1], [2, -2, -1, 2]],
    3: [[4, 1, -2, -1], [1, 3, 2, -2], [-2, 2, 1, -1], [-1, -2, -1, 2]],
    4: [[4, -1, -1, -1], [-1, 3, 2, -2], [-1, 2, 1, -1], [-1, -2, -1, 2]],
}
STEPS = ["1. swap rows and columns 1 and 4", "2. a₀₀ and A (Hadeler)", "3. the plane φ and the region φ < 0",
         "4. B, Z and ZᵀBZ: the verdict", "case 1°: no a₀ᵢ < 0", "case 3°: two a₀ᵢ < 0", "case 4°: all a₀ᵢ < 0"]
APEX = np.array([0.5, math.sqrt(3) / 6, 0.9])  # T0 above the centroid of the face T1 T2 T3 (at height 0)
PIECE_COLOURS = [style.PALETTE["yellow"], style.PALETTE["purple"]]
MAX_PIECES = 2


def _number(x) -> str:
    return str(x).replace("-", "−")


def matrix_text(name: str, M) -> list[str]:
    """A matrix written in rows, its name on the first: ``['A = │ 1 2 │', '    │ 3 4 │']``."""
    rows = [[_number(x) for x in row] for row in np.asarray(M, dtype=object).tolist()]
    width = max(len(x) for row in rows for x in row)
    pad = " " * (len(name) + 3)
    return [(f"{name} = " if k == 0 else pad) + "│ " + " ".join(x.rjust(width) for x in row) + " │"
            for k, row in enumerate(rows)]


def _side_by_side(*blocks, gap: int = 3) -> list[str]:
    height = max(len(b) for b in blocks)
    widths = [max(len(line) for line in b) for b in blocks]
    return ["".join((b[k] if k < len(b) else "").ljust(w + gap) for b, w in zip(blocks, widths)).rstrip()
            for k in range(height)]


def piece_vertices(step: copositive.ReductionStep) -> list[np.ndarray]:
    """The sub-triangles of the region phi <= 0 of the face T1 T2 T3: the columns of each Z made
    area coordinates (each divided by its sum; Z D of Chang (25) has exactly these columns)."""
    out = []
    for Z in step.Z:
        cols = np.array(Z, dtype=object).T
        out.append(np.array([[float(Fraction(x) / sum(Fraction(y) for y in c)) for x in c] for c in cols]))
    return out


def zero_line(row) -> np.ndarray:
    """The segment where phi = a01 u1 + a02 u2 + a03 u3 = 0 crosses the face (area coordinates), from
    the zeros of phi on the edges; empty when phi has no sign change."""
    v = [Fraction(x) for x in row]
    points = []
    for i, j in ((0, 1), (0, 2), (1, 2)):
        if (v[i] < 0 < v[j]) or (v[j] < 0 < v[i]):
            p = [Fraction(0)] * 3
            p[i], p[j] = v[j] / (v[j] - v[i]), -v[i] / (v[j] - v[i])
            points.append([float(x) for x in p])
    return np.array(points, dtype=float).reshape(-1, 3)


def reduction_text(choice: str) -> tuple[str, copositive.ReductionStep]:
    """The text of one step of the figure and the reduction step it shows (cagd's)."""
    k = STEPS.index(choice)
    if k < 4:
        step = copositive.reduction_step(CHANG_4X4, pivot=3)
    else:
        case = int(choice.split("°")[0][-1])
        step = copositive.reduction_step(CASE_MATRICES[case], pivot=0)
    phi = linear_text(step.row)
    if k == 0:
        lines = _side_by_side(matrix_text("M", CHANG_4X4), matrix_text("A₀", step.matrix))
        lines += ["", "Row 4 of M has a single negative entry: make it row 1 (T₀ the vertex of the pivot).",
                  "A₀ is copositive iff M is (the same form with the variables renamed)."]
    elif k == 1:
        h = copositive.hadeler(step.A)
        lines = matrix_text("A", step.A)
        lines += ["", f"a₀₀ = {_number(step.a00)} ≥ 0 {_mark(step.a00 >= 0)};  A (on the face T₁T₂T₃), Hadeler: "
                  f"I {_mark(h.condition_I)}, IIa {_mark(h.condition_IIa)}, IIb {_mark(h.condition_IIb)}"
                  f" → A is {'copositive' if h.copositive else 'not copositive'}"]
    elif k == 2:
        names = ", ".join(f"a₀{i}".translate(_SUB) for i in step.negative)
        lines = [f"φ = {phi}  (19):  {len(step.negative)} negative coefficient ({names}): case {step.case}°",
                 "φ < 0 on the triangle " + "".join(_label(x) for x in step.labels[0])
                 + " (yellow); on the rest of the face (20) holds by itself."]
    else:
        lines = []
        if k >= 4:
            lines += _side_by_side(matrix_text("A₀", step.matrix), matrix_text("A", step.A)) + [""]
            lines += [f"φ = {phi}: case {step.case}°, "
                      + (f"{len(step.pieces)} sub-triangle{'s' if len(step.pieces) > 1 else ''}: "
                         + ", ".join("".join(_label(x) for x in lab) for lab in step.labels)
                         if step.pieces else "φ ≥ 0 on the whole face: no condition beyond a₀₀ and A")]
        blocks = [matrix_text("B", step.B)]
        for j, (Z, P) in enumerate(zip(step.Z, step.pieces)):
            suffix = "" if len(step.pieces) == 1 else f"{j + 1}".translate(_SUB)
            blocks += [matrix_text("Z" + suffix, Z), matrix_text(f"Z{suffix}ᵀBZ{suffix}", P)]
        if step.pieces:
            lines += _side_by_side(*blocks[:3]) + ([""] + _side_by_side(*blocks[3:]) if len(blocks) > 3 else [])
        verdicts = [copositive.decide(M) for M in step.matrices]
        subs = [""] if len(step.pieces) == 1 else [f"{j + 1}".translate(_SUB) for j in range(len(step.pieces))]
        names = ["A"] + [f"Z{x}ᵀBZ{x}" for x in subs[:len(step.pieces)]]
        lines += ["", "; ".join(f"{nm} {'copositive' if r.copositive else 'NOT copositive'}"
                                for nm, r in zip(names, verdicts))]
        whole = copositive.decide(step.matrix)
        if whole.copositive:
            lines.append("→ a₀₀ ≥ 0 and every matrix above is copositive: A₀ is COPOSITIVE")
        else:
            lines.append("→ a matrix above is not copositive: A₀ is NOT COPOSITIVE; cagd's witness x = ("
                         + ", ".join(str(x) for x in whole.witness) + f"), xᵀA₀x = {_number(whole.value)}")
    return "\n".join(lines), step


def _label(name: str) -> str:
    return name[0] + name[1:].translate(_SUB)


def linear_text(row) -> str:
    """``a01 u1 + a02 u2 + a03 u3`` written as a reader would: ``−3u₁ + u₂ + 2u₃``."""
    out = ""
    for i, x in enumerate(row):
        if x == 0:
            continue
        term = ("" if abs(x) == 1 else str(abs(x))) + "u" + str(i + 1).translate(_SUB)
        out += (("−" if x < 0 else "") if not out else (" − " if x < 0 else " + ")) + term
    return out or "0"


def _cartesian(u) -> np.ndarray:
    return barycentric.to_cartesian(DOMAIN, np.asarray(u, dtype=float).reshape(-1, 3))


@register("C7.E1-reduction")
def reduction_figure(step: str = STEPS[0]):
    """C7.4, C7.E1, Chang figs 7.4-7.6: the reduction of Chang's 4 x 4 example, step by step, and the other cases."""
    corners = np.column_stack([DOMAIN, np.zeros(3)])
    tet = np.vstack([APEX, corners[0], corners[1], corners[2], APEX, corners[2], corners[0], corners[1], APEX])
    tri = np.array([[0, 1, 2], [3, 4, 5]], dtype=np.int64)

    def compute(step):
        text, s = reduction_text(step)
        k = STEPS.index(step)
        if k == 0:
            pieces = []
        elif k == 1:
            pieces = [np.eye(3)]  # the face of A
        else:
            pieces = piece_vertices(s)
        xyz = np.zeros((3 * MAX_PIECES, 3))
        xyz[:] = corners[0]  # absent pieces collapse to a point: nothing drawn
        for j, p in enumerate(pieces):
            xyz[3 * j:3 * j + 3, :2] = _cartesian(p)
        line = _cartesian(zero_line(s.row)) if k >= 2 else np.zeros((0, 2))
        centre = _cartesian(np.mean(pieces[0], axis=0))[0] if (pieces and k >= 2) else None
        segment = np.array([APEX, [centre[0], centre[1], 0.0]]) if centre is not None else np.zeros((0, 3))
        flat = [_cartesian(p) for p in pieces]
        names = [] if k < 2 else [(_label(x), v) for lab, P in zip(s.labels, pieces) for x, v in zip(lab, P)]
        seen = {}
        for name, v in names:
            if name.startswith("Q"):  # (the vertices T are labelled by the domain plot)
                seen.setdefault(name, _cartesian(v)[0])
        return {"pieces": {"x": xyz[:, 0], "y": xyz[:, 1], "z": xyz[:, 2], "nx": np.zeros(6), "ny": np.zeros(6),
                           "nz": np.ones(6)},
                "tetrahedron": {"x": tet[:, 0], "y": tet[:, 1], "z": tet[:, 2]},
                "phi = 0": {"x": line[:, 0], "y": line[:, 1], "z": np.zeros(len(line))},
                "segment": {"x": segment[:, 0], "y": segment[:, 1], "z": segment[:, 2]},
                "flat pieces": {"xs": [f[:, 0] for f in flat], "ys": [f[:, 1] for f in flat],
                                "color": PIECE_COLOURS[:len(flat)]},
                "flat line": {"x": line[:, 0], "y": line[:, 1]},
                "marks": {"x": [v[0] for v in seen.values()], "y": [v[1] for v in seen.values()],
                          "text": list(seen)},
                "readout": {"text": [text]}}

    fig = Figure("C7.E1-reduction", compute, [Choice("step", "step", STEPS, step)],
                 caption="The reduction of a 4 × 4 copositivity question to 3 × 3 ones (Chang §3, figs 7.4–7.6). "
                         "The form xᵀA₀x lives on the tetrahedron T₀T₁T₂T₃ (edges in black); on each segment from "
                         "T₀ to a point of the face T₁T₂T₃ (green) it is a quadratic in Bernstein form, so A₀ is "
                         "copositive iff a₀₀ ≥ 0, the block A (the face) is copositive and, where the plane φ "
                         "is negative, the matrix B is copositive there. The menu walks through Chang's example "
                         "and shows one matrix for each other case: the region φ < 0 (vermilion line φ = 0) cut "
                         "into the sub-triangles of the case (yellow, pink), beside the view in the flat face. "
                         "Every matrix of the text is computed by cagd's reduction_step, every verdict by "
                         "copositive.decide.",
                 alt="A tetrahedron drawn by its edges in a 3-D view, with part of its bottom face shaded in "
                     "yellow or pink, a vermilion line across the face and a green segment from the top vertex "
                     "to the face; beside it the flat face with the same regions and their vertices labelled; a "
                     "menu chooses the step; below, the matrices of the step written in rows and the verdicts.")
    view = view3d.surface_view(fig, surface="pieces", triangles=tri,
                               fronts=[PIECE_COLOURS[0], PIECE_COLOURS[1]],
                               curves={"tetrahedron": style.POLYGON, "phi = 0": style.PALETTE["vermillion"],
                                       "segment": style.REFERENCE},
                               bounds=((-0.05, 1.05), (-0.05, 0.92), (-0.05, 0.95)), azimuth=-75, elevation=20,
                               title="the tetrahedron T₀T₁T₂T₃")
    flat = domain_plot("the face T₁T₂T₃")
    flat.patches("xs", "ys", source=fig.source("flat pieces"), fill_color="color", fill_alpha=0.8,
                 line_color=style.POLYGON, line_width=1)
    flat.line("x", "y", source=fig.source("flat line"), line_color=style.PALETTE["vermillion"], line_width=2.5)
    flat.text("x", "y", text="text", source=fig.source("marks"), text_font_size="12px", x_offset=4, y_offset=-2,
              text_color=style.FADED_DARK)
    flat.scatter("x", "y", source=fig.source("marks"), size=6, color=style.FADED_DARK)
    fig.layout = fig.with_readout("readout", view.beside(flat), preformatted=True)
    fig.view = view
    return fig
