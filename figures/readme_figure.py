"""The README's picture: the dense and loose six-sphere-cluster runs (set C6,
study void_ratio) of a record beside the paper's numbers for them. (A) The
mobilised friction angle phi against the vertical strain eps1, with the
paper's peak (phi_max at eps1 of peak) and critical state (phi_cr over
25-30 %) as boxes of their tolerances; (B) the volumetric strain eps_v
(dilation positive) against eps1, with the paper's dilatancy angle (dense)
and contractancy angle (loose) as slopes through the run's steepest point.
The paper gives numbers, not curves (no digitised curve is on record):
data-reference/paper_numbers.csv. Drawn by `python -m triaxdem.record draw`
from the record's own runs: figures/readme_figure.py -o readme.png
reproduction/paper/runs/void_ratio/*/result.h5."""

import numpy as np
from matplotlib.patches import Rectangle

import c6_panels as P
import style
from style import LABEL, analysis, plt

STUDY = "void_ratio"
ORDER = [("dense", "b"), ("loose", "a")]


def _box(ax, x, dx, y, dy, colour, label):
    ax.add_patch(Rectangle((x - dx, y - dy), 2 * dx, 2 * dy, fc=colour, ec=colour, alpha=0.25, lw=0.8, label=label))


def _slope(ax, c, angle_deg, steepest, colour, label):
    """A segment of slope tan(angle) through the epsv curve where it rises
    (steepest=max) or falls (min) fastest, as the paper's angles are read."""
    rows = c["rows"]
    try:
        if steepest == "max":
            _, at = analysis.dilatancy_angle(rows["eps1"], rows["epsv"])
        else:
            _, at = analysis.contractancy_angle(rows["eps1"], rows["epsv"])
    except (ValueError, IndexError):
        return
    x0 = 100 * at
    y0 = float(np.interp(x0, c["eps1"], c["epsv"]))
    x = np.array([x0 - 1.5, x0 + 1.5])
    ax.plot(x, y0 + np.tan(np.radians(angle_deg)) * (x - x0), ls="--", lw=1.2, color=colour, label=label)


def make_figure(paths):
    fig, ax = plt.subplots(1, 2, figsize=(7.0, 2.6))
    missing = []
    for case, letter, label, colour, path in P.void_ratio_runs(paths, STUDY, ORDER, missing):
        c = style.loading_curves(path)
        ax[0].plot(c["eps1"], c["phi"], color=colour, lw=1.0, label=f"ours {label}")
        ax[1].plot(c["eps1"], c["epsv"], color=colour, lw=1.0, label=f"ours {label}")
        peak, at = P.reference(STUDY, case, "phi_max"), P.reference(STUDY, case, "eps1_at_peak")
        if peak and at:
            label = f"paper ({letter}): φmax"
            _box(ax[0], at["value"], at["tolerance"], peak["value"], peak["tolerance"], colour, label)
        cr = P.reference(STUDY, case, "phi_cr")
        if cr:
            _box(ax[0], 27.5, 2.5, cr["value"], cr["tolerance"], colour, f"paper ({letter}): φcr")
        for quantity, steepest in (("psi_max", "max"), ("contractancy_angle", "min")):
            ref = P.reference(STUDY, case, quantity)
            if ref:
                name = "ψmax" if steepest == "max" else "ψmin"
                _slope(ax[1], c, ref["value"], steepest, colour, f"paper ({letter}): {name} = {ref['value']:g}°")
    ax[0].set(xlabel=LABEL["eps1"], ylabel=LABEL["phi"])
    ax[1].set(xlabel=LABEL["eps1"], ylabel=LABEL["epsv"])
    P.panel_title(ax[0], "A", "friction angle")
    P.panel_title(ax[1], "B", "volumetric strain (dilation > 0)")
    P.legend(ax[0], missing, loc="lower right", fontsize=5.5)
    P.legend(ax[1], missing, loc="upper left", fontsize=5.5)
    fig.tight_layout()
    return fig


main = style.command(__doc__, make_figure)


if __name__ == "__main__":
    main()
