"""Table 2: the scalar results of every study run of a scale, one row per
result file: study, case, grains, e0 reached (interior; the box value in the
CSV), peak friction angle phi_max and its strain eps1, maximum dilatancy
angle psi, residual friction angle phi_cr, Young's modulus E and Poisson's
ratio nu of the initial branch, coordination number at the start and the end
of loading, and the wall time.

Every quantity is measured by triaxdem.scorecard.measure as
data-reference/quantities.yaml defines it; a quantity the run cannot give
(phi_cr or the end coordination of a run stopped before 30 %, phi_max of a
run whose friction angle still rises at its end, ...) is shown as "–", left
empty in the CSV and its reason listed in the CSV column `not_measured`.

    python figures/table2_study_results.py -o results/<scale>/tables/table2_study_results.png RESULT.h5 ...

writes the PNG, a PDF and a CSV beside it.
"""

import csv
from pathlib import Path

import style
from style import plt
from triaxdem import results, scorecard

#: (CSV column, table header, scorecard quantity, format of the table cell)
MEASURED = [
    ("phi_max_deg", "φmax [°]", "phi_max", "{:.1f}"),
    ("eps1_at_peak_pct", "ε1 peak [%]", "eps1_at_peak", "{:.1f}"),
    ("psi_max_deg", "ψ [°]", "psi_max", "{:.1f}"),
    ("phi_cr_deg", "φcr [°]", "phi_cr", "{:.1f}"),
    ("youngs_modulus_MPa", "E [MPa]", "youngs_modulus", "{:.0f}"),
    ("poisson_ratio", "ν", "poisson_ratio", "{:.3f}"),
    ("coordination_start", "Z start", "coordination_start", "{:.2f}"),
    ("coordination_end", "Z end", "coordination_end", "{:.2f}"),
]
CSV_COLUMNS = (
    ["study", "case", "grains", "e0_interior", "e0_box"]
    + [c for c, _, _, _ in MEASURED]
    + ["wall_time_s", "not_measured"]
)
HEADERS = ["study", "case", "grains", "e0"] + [h for _, h, _, _ in MEASURED] + ["wall [s]"]


def row(path):
    """The CSV row (a dict) of one result file."""
    study, case = style.study_case(path)
    a = results.load_attrs(path)
    out = {
        "study": study,
        "case": case,
        "grains": int(a["grain_count"]),
        "e0_interior": float(a["void_ratio_interior_prepared"]),
        "e0_box": float(a["void_ratio_prepared"]),
        "wall_time_s": float(a["wall_time_s"]),
    }
    why = []
    for column, _, quantity, _ in MEASURED:
        try:
            out[column] = scorecard.measure(quantity, path)
        except scorecard.NotMeasurable as err:
            out[column] = None
            why.append(f"{quantity}: {err.reason}")
    out["not_measured"] = "; ".join(why)
    return out


def cells(r):
    """The table cells of one row."""

    def f(v, fmt):
        return "–" if v is None else fmt.format(v)

    return (
        [r["study"], r["case"], str(r["grains"]), f"{r['e0_interior']:.3f}"]
        + [f(r[c], fmt) for c, _, _, fmt in MEASURED]
        + [f"{r['wall_time_s']:.0f}"]
    )


def write_csv(rows, path):
    with open(path, "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(CSV_COLUMNS)
        for r in rows:
            w.writerow(["" if r[c] is None else (repr(r[c]) if isinstance(r[c], float) else r[c]) for c in CSV_COLUMNS])


def draw(rows, png_path):
    table = [cells(r) for r in rows] or [["no runs"] + [""] * (len(HEADERS) - 1)]
    fig, ax = plt.subplots(figsize=(9.0, 0.22 * len(table) + 0.9))
    ax.set_axis_off()
    t = ax.table(cellText=table, colLabels=HEADERS, loc="center", cellLoc="center")
    t.auto_set_font_size(False)
    t.set_fontsize(7)
    t.scale(1, 1.25)
    t.auto_set_column_width(list(range(len(HEADERS))))
    for (i, _), cell in t.get_celld().items():
        if i == 0:
            cell.set_text_props(weight="bold")
            cell.set_facecolor("0.9")
    ax.set_title(
        "Scalar results of the studies (e0: interior void ratio after preparation; –: not measurable from this run)",
        fontsize=7,
    )
    style.save(fig, png_path)
    plt.close(fig)


def main(argv=None):
    a = style.figure_arguments(__doc__, argv)
    if not str(a.output).endswith(".png"):
        raise SystemExit(f"-o {a.output}: expected a .png path (the PDF and CSV are written beside it)")
    rows = sorted((row(p) for p in a.results), key=lambda r: (r["study"], r["case"]))
    Path(a.output).parent.mkdir(parents=True, exist_ok=True)
    write_csv(rows, str(a.output)[: -len(".png")] + ".csv")
    draw(rows, a.output)


if __name__ == "__main__":
    main()
