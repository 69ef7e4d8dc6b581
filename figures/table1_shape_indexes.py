"""Table I: aspect index a and convexity indexes c1, c2 of the shapes a-i,
the six-sphere cluster C6 and the mixtures A-C, computed by the solver
(`triax shapes -o`) beside the paper's values; also written as CSV."""

import argparse
import csv

import h5py
import numpy as np

import style
from style import plt


def rows(library):
    with h5py.File(library, "r") as f:
        out = []
        for group, names in (("shapes", list("abcdefghi") + ["C6"]), ("mixtures", ["A", "B", "C"])):
            for n in names:
                g = f[group][n]
                out.append((n, np.asarray(g.attrs["indexes_a_c1_c2"]), np.asarray(g.attrs["table_i_a_c1_c2"])))
        return out


def make_table(table):
    """The table as a figure: each cell wide enough for its text (columns sized
    to their widest entry, e.g. shape i's "11.93 (11.93)")."""
    cells = [
        [n, *(f"{g:.2f} ({w:.2f})" for g, w in zip(got, want)), f"{100 * np.max(np.abs(got / want - 1)):.1f}"]
        for n, got, want in table
    ]
    fig, ax = plt.subplots(figsize=(4.6, 0.25 * len(cells) + 0.6))
    ax.set_axis_off()
    t = ax.table(
        cellText=cells,
        colLabels=["shape", "a (paper)", "c1 (paper)", "c2 (paper)", "max diff %"],
        loc="center",
        cellLoc="center",
    )
    t.auto_set_font_size(False)
    t.set_fontsize(7)
    t.scale(1, 1.2)
    t.auto_set_column_width(list(range(5)))  # after the font is set: widths from the drawn text
    return fig


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("library", help="HDF5 from `triax shapes -o`")
    p.add_argument("-o", "--output", required=True, help="PNG path (a PDF and a CSV are written beside it)")
    a = p.parse_args(argv)
    table = rows(a.library)
    with open(str(a.output)[: -len(".png")] + ".csv", "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(["shape", "a", "c1", "c2", "paper_a", "paper_c1", "paper_c2", "max_rel_diff"])
        for n, got, want in table:
            w.writerow([n, *np.round(got, 4), *want, f"{np.max(np.abs(got / want - 1)):.4f}"])
    fig = make_table(table)
    style.save(fig, a.output)


if __name__ == "__main__":
    main()
