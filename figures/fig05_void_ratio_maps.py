"""Figure 5: void ratio in the vertical mid-section of the six-sphere-cluster
specimens (set C6, study void_ratio): maps for (A) the loose (e0 = 0.79) and
(B) the dense (e0 = 0.53) specimen at (a) epsilon_1 = 0, (b) 5, (c) 10,
(d) 15, (e) 20 and (f) 25 %, and (C) the mean and the standard deviation of
the cell values against epsilon_1 for (a) loose and (b) dense, at every
snapshot of the run (the paper's panel C, drawn as two: (C-1) the mean and
(C-2) the standard deviation). The section is the slab of thickness d50 through the
specimen centre normal to y; each value belongs to a cell of 5 d50 x 5 d50
moved by d50 (triaxdem.analysis.void_ratio_map, statistics by
void_ratio_map_stats); a map pixel is d50 wide and sits at its cell's
centre, inside the grey outline of the specimen (x horizontal, z vertical).
The paper's range of the map at 25 % and the strain beyond which the dense
scatter stays above the loose one are drawn in (C-1) and (C-2)."""

import numpy as np

import c6_panels as P
import style
from style import LABEL, analysis, plt, results

STUDY = "void_ratio"
ROWS = [("loose", "A", "a"), ("dense", "B", "b")]  # map row, letter of the curve in (C)
MAP_STRAINS = [0.0, 0.05, 0.10, 0.15, 0.20, 0.25]
COLUMN_LETTERS = "abcdef"


def section_map(path, k, d50=None):
    """(snapshot, centres_u, centres_v, e_map) of snapshot k of a run."""
    snap = results.load_snapshot(path, k)
    d50 = P.d50(path) if d50 is None else d50
    u, v, e = analysis.void_ratio_map(snap["position"], snap["radius"], snap["box_min"], snap["box_max"], d50)
    return snap, u, v, e


def _edges(centres, width):
    return np.concatenate((centres - 0.5 * width, [centres[-1] + 0.5 * width]))


def make_figure(paths):
    fig = plt.figure(figsize=(7.5, 6.4))
    grid = fig.add_gridspec(
        3,
        len(MAP_STRAINS) + 1,
        width_ratios=[1] * len(MAP_STRAINS) + [0.08],
        height_ratios=[1, 1, 1.1],
        hspace=0.55,
        wspace=0.12,
    )
    maps, stats = {}, {}
    for case, _, _ in ROWS:
        path = dict(P.select(paths, STUDY, [case]))[case]
        if path is None:
            continue
        d50 = P.d50(path)
        stats[case] = []
        for k, eps in results.list_snapshots(path):
            try:
                snap, u, v, e = section_map(path, k, d50)
            except ValueError:  # the specimen is smaller than one cell
                continue
            stats[case].append((100 * eps, *analysis.void_ratio_map_stats(e)))
            for j, target in enumerate(MAP_STRAINS):
                if abs(eps - target) <= 0.0025:
                    maps[case, j] = (k, snap, u, v, e, d50)
    finite = [m[4][np.isfinite(m[4])] for m in maps.values()]
    finite = np.concatenate(finite) if finite else np.array([])
    vmin, vmax = (float(finite.min()), float(finite.max())) if finite.size else (0.5, 0.9)
    if vmax - vmin < 1e-3:
        vmin, vmax = vmin - 0.01, vmax + 0.01
    mesh = None
    for r, (case, row_letter, _) in enumerate(ROWS):
        for j, target in enumerate(MAP_STRAINS):
            ax = fig.add_subplot(grid[r, j])
            ax.set_title(f"({row_letter}-{COLUMN_LETTERS[j]}) {100 * target:.0f} %", fontsize=7)
            ax.tick_params(labelsize=5.5)
            ax.grid(False)
            if (case, j) not in maps:
                ax.set_xticks([])
                ax.set_yticks([])
                if case in stats:
                    style.no_data(ax, "no snapshot\nat this strain")
                else:
                    style.no_data(ax, "no run at\nthis scale")
                if not j:
                    ax.set_ylabel(P.E0_LABEL[case], fontsize=6)
                continue
            k, snap, u, v, e, d50 = maps[case, j]
            mesh = ax.pcolormesh(
                1e3 * _edges(u, d50),
                1e3 * _edges(v, d50),
                np.ma.masked_invalid(e.T),
                cmap="viridis",
                vmin=vmin,
                vmax=vmax,
                shading="flat",
                gid=f"map:{case}:{k}",
            )
            P.specimen_outline(ax, snap)
            if j:
                ax.set_yticklabels([])
            else:
                ax.set_ylabel(f"{P.E0_LABEL[case]}\nz [mm]", fontsize=6)
            ax.set_xlabel("x [mm]", fontsize=5.5, labelpad=1)
    cax = fig.add_subplot(grid[0:2, -1])
    if mesh is not None:
        fig.colorbar(mesh, cax=cax).set_label("void ratio e", fontsize=6)
        cax.tick_params(labelsize=5.5)
    else:
        cax.axis("off")
    bottom = grid[2, :].subgridspec(1, 2, wspace=0.3)
    axm = fig.add_subplot(bottom[0, 0])
    axs = fig.add_subplot(bottom[0, 1])
    for case, _, letter in ROWS:
        label = f"({letter}) {P.E0_LABEL[case]}"
        colour = P.CASE_COLOUR[case]
        if case in stats and stats[case]:
            x, mean, std = np.array(stats[case]).T
            axm.plot(x, mean, "o-", ms=3, color=colour, lw=1.0, label=label, gid=f"mean:{case}")
            axs.plot(x, std, "o-", ms=3, color=colour, lw=1.0, label=label, gid=f"std:{case}")
        lo = P.reference(STUDY, case, "void_ratio_midsection_min")
        hi = P.reference(STUDY, case, "void_ratio_midsection_max")
        if lo and hi:
            axm.errorbar(
                25 + (0.4 if case == "dense" else -0.4),
                0.5 * (lo["value"] + hi["value"]),
                yerr=0.5 * (hi["value"] - lo["value"]),
                fmt="none",
                color=colour,
                capsize=3,
                lw=1.2,
                alpha=0.6,
                label=f"paper ({letter}): range of the map at 25 %",
            )
    cross = P.reference(STUDY, "dense", "eps1_std_void_ratio_exceeds_others")
    if cross:
        axs.axvline(cross["value"], color="0.4", ls=":", lw=0.8, label="paper: dense scatter larger beyond")
    missing = [f"({letter}) {P.E0_LABEL[c]}" for c, _, letter in ROWS if not stats.get(c)]
    axm.set(xlabel=LABEL["eps1"], ylabel="mean e in the section")
    axs.set(xlabel=LABEL["eps1"], ylabel="std of e in the section")
    P.panel_title(axm, "C-1", "mean void ratio")
    P.panel_title(axs, "C-2", "standard deviation of e")
    P.legend(axm, missing, loc="lower right", fontsize=5.5)
    P.legend(axs, missing, loc="lower right", fontsize=5.5)
    return fig


main = style.command(__doc__, make_figure)


if __name__ == "__main__":
    main()
