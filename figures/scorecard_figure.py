"""The scorecard as a figure: each pass mark, the paper's number against ours
as (ours - paper) / tolerance, grouped by study; the band |x| <= 1 (within
tolerance) shaded, a miss drawn as a red cross, a point beyond the axis at its
edge with its value. Apart, on the right: the comparison targets (Wu's
experiments, and rows the paper contradicts itself on) and the geometry (the
Table I shape indexes). Rows the scale could not measure (no `ours`) are not
drawn; each study's label counts them. Drawn from one scorecard CSV
(python -m triaxdem.scorecard, a report page's report_scorecard.csv, a
record's scorecard.csv); which rows are pass marks: its `role` column
(pass_mark, comparison, contradicted), or without one, kind `simulation` and
set not `experiment`."""

import argparse
import csv
import math

import style
from style import plt

XLIM = 4.0  # |x| drawn; beyond it a point sits at the edge with its value
GREEK = {"phi": "φ", "psi": "ψ", "eps1": "ε1", "epsv": "εv"}


def role(row):
    """pass_mark, comparison, contradicted or geometry (panel of the row)."""
    if row["kind"] == "geometry":
        return "geometry"
    if row.get("role"):
        return row["role"]
    return "comparison" if row["set"] == "experiment" else "pass_mark"


def scaled(row):
    """(ours - paper) / tolerance, or None where ours is not measured."""
    if not row["ours"]:
        return None
    diff = float(row["ours"]) - float(row["paper"])
    tol = float(row["tolerance"] or 0)
    if tol > 0:
        return diff / tol
    return 0.0 if diff == 0 else math.copysign(math.inf, diff)


def within(row, x):
    if row.get("within") in ("True", "False"):
        return row["within"] == "True"
    return abs(x) <= 1


def read(path):
    with open(path, newline="") as fh:
        return list(csv.DictReader(fh))


def label(row):
    q = row["quantity"]
    for k, v in GREEK.items():
        q = q.replace(k, v)
    return f"{row['case']} · {q}"


def _panel(ax, groups, title):
    """Rows grouped ({group: [rows]}), one line each; returns (within, drawn)."""
    y, ticks, names, n_in, n_drawn = 0, [], [], 0, 0
    ax.axvspan(-1, 1, color="tab:green", alpha=0.15, lw=0)
    ax.axvline(0, color="0.5", lw=0.6)
    for group, rows in groups.items():
        drawn = [(r, scaled(r)) for r in rows if scaled(r) is not None]
        unmeasured = len(rows) - len(drawn)
        if not drawn and not unmeasured:
            continue
        head = f"{group}" + (f" ({unmeasured} not measurable)" if unmeasured else "")
        ax.text(-XLIM, y, head, fontsize=6.5, fontweight="bold", va="center", ha="left")
        y += 1
        for r, x in drawn:
            ok = within(r, x)
            n_in, n_drawn = n_in + ok, n_drawn + 1
            xd = max(-XLIM, min(XLIM, x))
            if ok:
                ax.plot(xd, y, "o", ms=3.5, color="tab:green", gid=f"row:{r['id']}")
            else:
                ax.plot(xd, y, "x", ms=4.5, mew=1.4, color="tab:red", gid=f"row:{r['id']}")
            if abs(x) > XLIM:
                text = "∞" if math.isinf(x) else f"{x:+.0f}"
                ax.annotate(
                    text,
                    (xd, y),
                    xytext=(-3 if x > 0 else 3, 0),
                    textcoords="offset points",
                    ha="right" if x > 0 else "left",
                    va="center",
                    fontsize=5.5,
                    color="tab:red",
                )
            ticks.append(y)
            names.append(label(r))
            y += 1
        y += 0.5
    ax.set_yticks(ticks, names, fontsize=5.5)
    ax.set_ylim(y - 0.5, -1)
    ax.set_xlim(-XLIM - 0.3, XLIM + 0.3)
    ax.set_xlabel("(ours − paper) / tolerance", fontsize=7)
    ax.grid(axis="y", alpha=0.15)
    ax.set_title(f"{title}: {n_in} of {n_drawn} within ±1", fontsize=7.5)
    return n_in, n_drawn


def _by(rows, key):
    out = {}
    for r in rows:
        out.setdefault(key(r), []).append(r)
    return out


def make_figure(rows):
    panels = _by(rows, role)
    marks = panels.get("pass_mark", [])
    other = panels.get("comparison", []) + panels.get("contradicted", [])
    geometry = panels.get("geometry", [])
    n_marks = len(marks) + 1.5 * len(_by(marks, lambda r: r["study"])) + 2
    n_other = sum(1 for r in other if r["ours"]) + 1.5 * len(_by(other, role)) + 3
    n_geom = len(_by(geometry, lambda r: r["quantity"])) + 3
    fig = plt.figure(figsize=(7.0, max(3.5, 0.105 * n_marks + 0.8)))
    # one height unit per row in every panel; the right column's rest is empty
    rest = max(n_marks - n_other - n_geom, 0.1)
    grid = fig.add_gridspec(3, 2, width_ratios=[1.25, 1], height_ratios=[n_other, n_geom, rest])
    _panel(fig.add_subplot(grid[:, 0]), _by(marks, lambda r: r["study"]), "Pass marks")
    kinds = _by(other, lambda r: "comparison targets" if role(r) == "comparison" else "contradicted by the paper")
    _panel(fig.add_subplot(grid[0, 1]), kinds, "Not pass marks")
    # geometry: one line per shape index, a point per shape
    gax = fig.add_subplot(grid[1, 1])
    by_q = _by([r for r in geometry if r["ours"]], lambda r: r["quantity"])
    flat = {f"{q} ({len(rs)} shapes)": [dict(r, case="all") for r in rs] for q, rs in by_q.items()}
    _geometry(gax, flat)
    key = fig.add_subplot(grid[2, 1])
    key.axis("off")
    key.text(
        0.0,
        1.0,
        "● within tolerance   × a miss\nshaded: |ours − paper| ≤ tolerance\n"
        f"beyond ±{XLIM:g}: at the edge, with its value\n"
        "not measurable at this scale: not drawn\n(counted after each study)",
        transform=key.transAxes,
        va="top",
        fontsize=6.5,
    )
    fig.tight_layout(h_pad=0.5)
    return fig


def _geometry(ax, groups):
    ax.axvspan(-1, 1, color="tab:green", alpha=0.15, lw=0)
    ax.axvline(0, color="0.5", lw=0.6)
    n_in = n = 0
    for y, rows in enumerate(groups.values()):
        for r in rows:
            x = scaled(r)
            ok = within(r, x)
            n_in, n = n_in + ok, n + 1
            ax.plot(max(-XLIM, min(XLIM, x)), y, "o" if ok else "x", ms=3, color="tab:green" if ok else "tab:red")
    ax.set_yticks(range(len(groups)), list(groups), fontsize=5.5)
    ax.set_ylim(len(groups) - 0.5, -0.5)
    ax.set_xlim(-XLIM - 0.3, XLIM + 0.3)
    ax.set_xlabel("(ours − paper) / tolerance", fontsize=7)
    ax.set_title(f"Geometry (Table I): {n_in} of {n} within ±1", fontsize=7.5)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("scorecard", help="a scorecard CSV (id,quantity,unit,set,kind,study,case,paper,ours,...)")
    p.add_argument("-o", "--output", required=True, help="PNG path (a PDF is written beside it)")
    p.add_argument("--no-pdf", action="store_true", help="the PNG only (a record keeps no PDF)")
    a = p.parse_args(argv)
    fig = make_figure(read(a.scorecard))
    if a.no_pdf:
        fig.savefig(a.output)
    else:
        style.save(fig, a.output)
    plt.close(fig)


if __name__ == "__main__":
    main()
