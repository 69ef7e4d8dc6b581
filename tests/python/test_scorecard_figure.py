"""The scorecard as a figure (figures/scorecard_figure.py) and the report
page laid out around it (triaxdem.report_page): which rows are pass marks
(the CSV's `role` column, or without it kind `simulation` and set not
`experiment`), rows not measurable left out and counted, the page opening
with the figure and a short table per study, every figure naming its runs."""

import csv

import matplotlib.pyplot as plt
import pytest

import scorecard_figure as F
from triaxdem import report_page as R

COLUMNS = "id,quantity,unit,set,kind,study,case,paper,ours,difference,tolerance,within,reason".split(",")


def row(id, study="void_ratio", case="dense", set="C6", kind="simulation", paper=40.0, ours=41.0, tol=2.0, **kw):
    within = "" if ours is None else str(abs(ours - paper) <= tol)
    r = dict(id=id, quantity="phi_max", unit="deg", set=set, kind=kind, study=study, case=case, paper=str(paper))
    r.update(ours="" if ours is None else str(ours), difference="", tolerance=str(tol), within=within, reason="")
    r.update(kw)
    return r


ROWS = [
    row("in"),
    row("miss", ours=50.0),
    row("far", ours=400.0),
    row("unmeasured", ours=None),
    row("wu", set="experiment", ours=45.0),
    row("shape", study="table1", case="a", set="none", kind="geometry", paper=1.0, ours=1.0, tol=0.05),
    row("mix", study="shape_mixture", case="A", set="MIX"),
]


def drawn_ids(fig):
    return {
        line.get_gid().split(":", 1)[1] for ax in fig.axes for line in ax.lines if (line.get_gid() or "")[:4] == "row:"
    }


def titles(fig):
    return [ax.get_title() for ax in fig.axes]


def test_without_a_role_column_pass_marks_are_simulation_rows_not_of_the_experiment():
    assert [F.role(r) for r in ROWS] == ["pass_mark"] * 4 + ["comparison", "geometry", "pass_mark"]
    fig = F.make_figure(ROWS)
    try:
        assert drawn_ids(fig) == {"in", "miss", "far", "wu", "mix"}  # unmeasured: not drawn
        assert "Pass marks: 2 of 4 within ±1" in titles(fig)
        assert "Not pass marks: 0 of 1 within ±1" in titles(fig)
        assert "Geometry (Table I): 1 of 1 within ±1" in titles(fig)
        texts = [t.get_text() for t in fig.axes[0].texts]
        assert "void_ratio (1 not measurable)" in texts and "+180" in texts  # a point beyond the axis
    finally:
        plt.close(fig)


def test_the_role_column_decides_where_it_is_given():
    rows = [dict(r, role="pass_mark") for r in ROWS]
    rows[1]["role"] = "contradicted"  # the paper contradicts itself on it: not a pass mark
    rows[4]["role"] = "comparison"
    assert F.role(rows[1]) == "contradicted" and F.role(rows[5]) == "geometry"
    fig = F.make_figure(rows)
    try:
        assert "Pass marks: 2 of 3 within ±1" in titles(fig)
        assert "Not pass marks: 0 of 2 within ±1" in titles(fig)
    finally:
        plt.close(fig)


def test_the_command_line_writes_png_and_pdf(tmp_path):
    path = tmp_path / "scorecard.csv"
    with open(path, "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=COLUMNS)
        w.writeheader()
        w.writerows(ROWS)
    F.main([str(path), "-o", str(tmp_path / "s.png")])
    assert (tmp_path / "s.png").stat().st_size > 5_000 and (tmp_path / "s.pdf").exists()
    F.main([str(path), "-o", str(tmp_path / "only.png"), "--no-pdf"])
    assert not (tmp_path / "only.pdf").exists()


PAGE = """# triax-dem report: scale `x`

## Reproduction scorecard (scale `x`)

**2 of 4 simulation numbers within tolerance**

### Simulation numbers measured (4)

| id | ... |

## Runs

| void_ratio | dense | [h5](void_ratio/dense/result.h5) |
| grain_range | base | [h5](grain_range/base/result.h5) |

## Figures

![Figure 2: fig02_void_ratio](figures/fig02_void_ratio.png)

Figure 2: ...

![overview_grain_range](figures/overview_grain_range.png)
"""


def test_the_page_opens_with_the_figure_and_a_short_table_per_study():
    page = R.lay_out(PAGE, ROWS, "figures/scorecard.png")
    assert R.lay_out(page, ROWS, "figures/scorecard.png") == page  # laid out again: the same
    head, full = page.split("### Simulation numbers measured", 1)
    assert head.index("**2 of 4") < head.index("![The scorecard as a figure](figures/scorecard.png)")
    assert "#### void_ratio: 1 of 3 within tolerance (1 not measurable at this scale)" in head
    assert "#### shape_mixture: 1 of 1 within tolerance" in head
    assert "| dense | phi_max | 50 deg | 40 deg | **no** |" in head
    assert "| void_ratio/dense | phi_max | comparison |" in head  # Wu's row: apart
    assert "Geometry (Table I's shape indexes): 1 of 1 within tolerance." in head
    # every figure names its runs: the scorecard all of them, figure 2 its study's, an overview its study's
    lines = page.splitlines()
    after = {lines[i]: lines[i + 2] for i, line in enumerate(lines) if line.startswith("![")}
    assert after["![The scorecard as a figure](figures/scorecard.png)"] == (
        "Drawn from: [void_ratio/dense](void_ratio/dense/result.h5), [grain_range/base](grain_range/base/result.h5)"
    )
    assert after["![Figure 2: fig02_void_ratio](figures/fig02_void_ratio.png)"] == (
        "Drawn from: [void_ratio/dense](void_ratio/dense/result.h5)"
    )
    assert after["![overview_grain_range](figures/overview_grain_range.png)"] == (
        "Drawn from: [grain_range/base](grain_range/base/result.h5)"
    )


@pytest.mark.parametrize("stem,name", [("report", "scorecard"), ("report_so_far", "scorecard_so_far")])
def test_the_figure_of_each_page(stem, name):
    assert R.figure_name(stem) == name
