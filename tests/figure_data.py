"""Comparison of a figure's plotted data with what its ``compute`` (that is, cagd) gives."""

from __future__ import annotations

import numpy as np


def assert_same_columns(shown: dict, expected: dict, label: str = "", rtol=1e-12, atol=1e-12,
                        column_atol: dict | None = None):
    """Every column of ``expected`` is in ``shown`` with the same values (numbers to the
    tolerance, ``column_atol[column]`` where given; strings, e.g. labels, exactly; ragged columns
    element by element)."""
    assert set(expected) <= set(shown), f"{label}: columns {set(expected) - set(shown)} missing"
    for column, values in expected.items():
        got, where = shown[column], f"{label} column {column!r}"
        atol_here = (column_atol or {}).get(column, atol)
        if isinstance(values, list) and any(isinstance(v, (str, list, np.ndarray)) for v in values):
            assert len(got) == len(values), where
            for g, v in zip(got, values):
                if isinstance(v, str):
                    assert g == v, where
                else:
                    np.testing.assert_allclose(np.asarray(g, float), np.asarray(v, float), rtol=rtol,
                                               atol=atol_here, err_msg=where)
        else:
            np.testing.assert_allclose(np.asarray(got, float), np.asarray(values, float), rtol=rtol,
                                       atol=atol_here, err_msg=where)


def assert_same_sources(shown: dict, expected: dict, label: str = "", rtol=1e-12, atol=1e-12,
                        column_atol: dict | None = None):
    """``shown`` and ``expected`` map source names to columns; compare every expected source
    (``column_atol[(source, column)]``: the tolerance of that column, where given)."""
    assert set(expected) <= set(shown), f"{label}: sources {set(expected) - set(shown)} missing"
    for name, columns in expected.items():
        here = {c: a for (n, c), a in (column_atol or {}).items() if n == name}
        assert_same_columns(shown[name], columns, f"{label} {name}", rtol, atol, here)


#: A static page rounds each numeric column of its frames to 65 535 levels between the column's
#: least and greatest value over all frames (cagd.plot.static.pack_column): within half a level.
FRAME_LEVELS = 65534
_FRAME_TOLERANCES: dict = {}


def frame_tolerances(fig, names=None) -> dict:
    """``{(source, column): atol}`` for what the static page shows of ``fig``'s frames: one level
    of the column's range over every frame of the controls (twice the rounding bound), computed
    here from ``compute`` itself; at least 2e-6 (columns sent as float32 lists)."""
    key = (fig.id, None if names is None else tuple(names))
    if key not in _FRAME_TOLERANCES:
        frames = fig.frames()
        out = {}
        for name in (names or frames[0]):
            for column in frames[0][name]:
                # every number of the column in every frame (arrays, or lists of arrays, per frame)
                pieces = [a for f in frames for a in (f[name][column] if isinstance(f[name][column], list)
                                                      else [f[name][column]])]
                if pieces and all(isinstance(a, np.ndarray) and a.dtype.kind == "f" and a.ndim == 1 for a in pieces):
                    flat = np.concatenate(pieces)
                    finite = flat[np.isfinite(flat)]
                    span = float(finite.max() - finite.min()) if finite.size else 0.0
                    out[(name, column)] = max(2e-6, span / FRAME_LEVELS * (1 + 1e-9))
        _FRAME_TOLERANCES[key] = out
    return _FRAME_TOLERANCES[key]


def frame_map_tolerances(fig) -> dict:
    """``{(target, column): atol}`` for the sources the page draws from its frames
    (Figure.draw_from_frames): the browser applies cagd's matrices to control points rounded to
    the frames' levels, so a drawn column is off by at most (the largest row sum of |matrix|) x
    (the input's rounding); for a rational map also (the weights' rounding) x (the reach of the
    points) x (row sum) / (the least weighted row sum). Twice that, computed here from compute's
    own frames and the maps' matrices."""
    if not fig.frame_maps:
        return {}
    levels = frame_tolerances(fig)
    frames = fig.frames()
    out = {}
    for m in fig.frame_maps:
        matrices = fig.map_matrices(m)
        row_sum = max(float(np.abs(a).sum(axis=1).max()) for a in matrices)
        tol = row_sum * levels.get((m.from_source, m.input), 2e-6)
        if m.weights is not None:
            reach = max(float(np.abs(f[m.from_source][m.input]).max()) for f in frames)
            least = min(float((matrices[k if len(matrices) > 1 else 0] @ np.asarray(f[m.from_source][m.weights])).min())
                        for k, f in enumerate(frames))
            tol += levels.get((m.from_source, m.weights), 2e-6) * 2 * reach * row_sum / least
        out[(m.target, m.column)] = 2 * tol + 1e-12
    return out
