"""Figure 7: coordination number Z = 2 (grain-grain contacts)/(grains) of the
six-sphere-cluster specimens (set C6) against epsilon_1 (series
coordination; a cluster counts as one grain, wall contacts are left out):
(a) dense, e0 = 0.53, (b) loose, e0 = 0.79 (study void_ratio). The paper's
values at the start of loading (coordination_start, at epsilon_1 = 0) and at
its end (coordination_end, the mean over 25-30 %) are drawn as markers with
their tolerance."""

import c6_panels as P
import style
from style import LABEL, plt

STUDY = "void_ratio"
ORDER = [("dense", "a"), ("loose", "b")]


def make_figure(paths):
    fig, ax = plt.subplots(figsize=(3.6, 2.8))
    missing = []
    for case, letter, label, colour, path in P.void_ratio_runs(paths, STUDY, ORDER, missing):
        s = style.loading_rows(path)
        ax.plot(100 * s["eps1"], s["coordination"], color=colour, lw=1.0, label=label, gid=f"coordination:{case}")
        start, end = P.reference(STUDY, case, "coordination_start"), P.reference(STUDY, case, "coordination_end")
        if start:
            P.paper_marker(
                ax,
                0,
                start["value"],
                start["tolerance"],
                colour,
                f"paper ({letter}): start",
                f"ref_start:{case}",
                fmt="s",
            )
        if end:
            P.paper_marker(
                ax,
                27.5,
                end["value"],
                end["tolerance"],
                colour,
                f"paper ({letter}): mean over 25–30 %",
                f"ref_end:{case}",
                xerr=2.5,
            )
    ax.set(xlabel=LABEL["eps1"], ylabel="coordination number Z [-]")
    ax.set_title("coordination number", fontsize=8)
    return P.finish(fig, ax, missing, loc="upper right")


main = style.command(__doc__, make_figure)


if __name__ == "__main__":
    main()
