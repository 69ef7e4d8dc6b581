"""Figure 6: contact force network of the six-sphere-cluster specimens
(set C6, study void_ratio) in the vertical mid-section of thickness 2 cm
(the grain-grain contacts whose contact point lies within 1 cm of the centre
plane normal to y; triaxdem.analysis.force_network), at (a) epsilon_1 = 5 %
and (b) 25 % (or the last snapshot, if the run stops before), for (A) the
loose (e0 = 0.79) and (B) the dense (e0 = 0.53) specimen. Each contact is
the segment between the centres of its two spheres, projected on the x-z
plane, its width proportional to the contact's normal force (the largest
force of the map the widest): red for a normal force of 20 N or more, orange
for 10-20 N and yellow below 10 N. The line under each map counts
the drawn and the red contacts and sets the specimen's grain-grain contact
count (series n_contacts) beside the paper's."""

import numpy as np
from matplotlib.collections import LineCollection
from matplotlib.lines import Line2D

import c6_panels as P
import style
from style import analysis, plt, results

STUDY = "void_ratio"
ROWS = [("loose", "A"), ("dense", "B")]
# the paper's counts are compared per grain (its 10 cm specimens of about 11,000 clusters)
COLUMNS = [(0.05, "a", "contacts_per_grain_at_5pct"), (0.25, "b", "contacts_per_grain_at_25pct")]
SLICE_M = 0.02
MIN_WIDTH, MAX_WIDTH = 0.15, 3.0  # line widths (points) of the weakest and the largest force
MEDIUM_FORCE_N = 10.0
CLASSES = [  # (name, colour, lower bound N, upper bound N), drawn in this order
    ("weak", "gold", 0.0, MEDIUM_FORCE_N),
    ("medium", "darkorange", MEDIUM_FORCE_N, P.STRONG_FORCE_N),
    ("strong", "red", P.STRONG_FORCE_N, np.inf),
]


def snapshot_for(path, target):
    """(k, eps1) drawn in a column: the snapshot at target, else the last one
    if it lies beyond the previous column's strain, else None."""
    hit = P.snapshot_near(path, target)
    if hit is not None or target <= COLUMNS[0][0]:
        return hit
    snaps = results.list_snapshots(path)
    return snaps[-1] if snaps and snaps[-1][1] > COLUMNS[0][0] + 0.0025 else None


def classify(force):
    """Index of CLASSES for each normal force (-1: no force, not drawn)."""
    out = np.full(force.shape, -1)
    for i, (_, _, lo, hi) in enumerate(CLASSES):
        out[(force > lo if lo == 0 else force >= lo) & (force < hi)] = i
    return out


def line_widths(force, fmax):
    """Line width (points) of each contact: proportional to its normal force,
    MAX_WIDTH at the largest force of the specimen's drawn contacts, at least
    MIN_WIDTH (the weakest stay visible). The colour gives the class."""
    return np.maximum(MIN_WIDTH, MAX_WIDTH * np.asarray(force, float) / max(fmax, 1e-12))


def draw_network(ax, snap, tag):
    net = analysis.force_network(snap, slice_thickness=SLICE_M)
    cls = classify(net.force_normal)
    fmax = float(net.force_normal.max()) if net.force_normal.size else 0.0
    for i, (name, colour, _, _) in enumerate(CLASSES):
        sel = cls == i
        ax.add_collection(
            LineCollection(
                1e3 * net.segments[sel],
                colors=colour,
                linewidths=line_widths(net.force_normal[sel], fmax),
                gid=f"{name}:{tag}",
                zorder=2 + i,
            )
        )
    P.specimen_outline(ax, snap)
    return net, cls


def make_figure(paths):
    fig, ax = plt.subplots(2, 2, figsize=(6.4, 6.6))
    for r, (case, row_letter) in enumerate(ROWS):
        path = dict(P.select(paths, STUDY, [case]))[case]
        series = style.loading_rows(path) if path else None
        for c, (target, col_letter, count_quantity) in enumerate(COLUMNS):
            axis = ax[r, c]
            axis.grid(False)
            hit = snapshot_for(path, target) if path else None
            if hit is None:
                axis.set_title(
                    rf"({row_letter}-{col_letter}) {P.E0_LABEL[case]}, "
                    rf"$\varepsilon_1$ = {100 * target:.0f} %",
                    fontsize=8,
                )
                style.no_data(
                    axis, "no run of this case at this scale" if path is None else "no snapshot at this strain"
                )
                axis.set_axis_off()  # no map: the note alone, not a frame with bare 0-1 axes
                continue
            k, eps = hit
            axis.set_title(
                f"({row_letter}-{col_letter}) {P.E0_LABEL[case]}, {P.snapshot_title(target, eps)}", fontsize=7
            )
            net, cls = draw_network(axis, results.load_snapshot(path, k), f"{case}:{k}")
            n_run = float(np.interp(eps, series["eps1_engineering"], series["n_contacts"]))  # snapshots: engineering
            grains = int(results.load_attrs(path)["grain_count"])
            ref = P.reference(STUDY, case, count_quantity)
            lines = [
                f"drawn {int((cls >= 0).sum())}, ≥ {P.STRONG_FORCE_N:g} N: {int((cls == 2).sum())}",
                f"contacts: {n_run:.0f}, {n_run / grains:.2f} per grain"
                + (f" (paper {ref['value']:.2f})" if ref else ""),
            ]
            axis.set_xlabel("x [mm]\n" + "; ".join(lines), fontsize=7)
            axis.set_ylabel("z [mm]")
    handles = [Line2D([], [], color=colour, lw=1.5) for _, colour, _, _ in CLASSES]
    labels = [
        rf"0 < $F_n$ < {MEDIUM_FORCE_N:g} N",
        rf"{MEDIUM_FORCE_N:g} N ≤ $F_n$ < {P.STRONG_FORCE_N:g} N",
        rf"$F_n$ ≥ {P.STRONG_FORCE_N:g} N",
    ]
    fig.legend(
        handles,
        labels,
        loc="lower center",
        ncol=3,
        fontsize=7,
        frameon=False,
        title="line width proportional to the normal force",
        title_fontsize=6.5,
    )
    fig.tight_layout(rect=(0, 0.04, 1, 1))
    return fig


main = style.command(__doc__, make_figure)


if __name__ == "__main__":
    main()
