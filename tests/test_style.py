"""The look shared by all figures (cagd/plot/style.py)."""

from cagd.plot import style


def test_a_legend_below_gets_as_many_columns_as_fit_a_phone():
    short = ["P", "b", "hull"]
    assert style.legend_columns(short, 3) == 3
    # three long labels side by side need ~3 * (30 + 6.8 * 22) = 540 px: one per row
    long = ["control polygon of Q(t)", "control polygon of R(t)", "the point P(t) itself"]
    assert style.legend_columns(long, 3) == 1
    # two short and one long: the widest column decides
    mixed = ["P", "levels of the de Casteljau scheme", "b", "hull"]
    n = style.legend_columns(mixed, 3)
    widths = [style.LEGEND_ITEM + style.LEGEND_CHAR * len(t) for t in mixed]
    assert sum(max(widths[c::n]) for c in range(n)) + style.LEGEND_PADDING <= style.PHONE_LEGEND_WIDTH
    assert n < 3  # all four in three columns would be too wide
    assert sum(max(widths[c::n + 1]) for c in range(n + 1)) + style.LEGEND_PADDING > style.PHONE_LEGEND_WIDTH
    assert style.legend_columns(short, 1) == 1
