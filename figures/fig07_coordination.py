"""Figure 7: coordination number Z = 2 (grain-grain contacts)/(grains) of the
six-sphere-cluster specimens (set C6) against epsilon_1 (series
coordination; a cluster counts as one grain, wall contacts are left out):
(a) dense, e0 = 0.53, (b) loose, e0 = 0.79 (study void_ratio). The paper's
values at the start of loading (coordination_start, at epsilon_1 = 0) and at
its end (coordination_end, the mean over 25-30 %) are drawn as markers with
their tolerance."""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

import c6_panels as P  # noqa: E402
import style  # noqa: E402
from style import LABEL, plt, results  # noqa: E402

STUDY = "void_ratio"
ORDER = [("dense", "a"), ("loose", "b")]


def make_figure(paths):
    fig, ax = plt.subplots(figsize=(3.6, 2.8))
    missing = []
    for case, letter in ORDER:
        path = dict(P.select(paths, STUDY, [case]))[case]
        label = f"({letter}) {P.E0_LABEL[case]}"
        colour = P.CASE_COLOUR[case]
        if path is None:
            missing.append(label)
            continue
        s = results.load_loading(path)
        ax.plot(100 * s["eps1"], s["coordination"], color=colour, lw=1.0, label=label, gid=f"coordination:{case}")
        start, end = P.reference(STUDY, case, "coordination_start"), P.reference(STUDY, case, "coordination_end")
        if start:
            bar = ax.errorbar(
                0,
                start["value"],
                yerr=start["tolerance"],
                fmt="s",
                ms=4,
                mfc="none",
                color=colour,
                capsize=2,
                lw=0.8,
                label=f"paper ({letter}): start",
            )
            bar[0].set_gid(f"ref_start:{case}")
        if end:
            bar = ax.errorbar(
                27.5,
                end["value"],
                xerr=2.5,
                yerr=end["tolerance"],
                fmt="o",
                ms=4,
                mfc="none",
                color=colour,
                capsize=2,
                lw=0.8,
                label=f"paper ({letter}): mean over 25–30 %",
            )
            bar[0].set_gid(f"ref_end:{case}")
    ax.set(xlabel=LABEL["eps1"], ylabel="coordination number Z [-]")
    ax.set_title("coordination number", fontsize=8)
    P.legend(ax, missing, loc="upper right")
    fig.tight_layout()
    return fig


def main(argv=None):
    a = style.figure_arguments(__doc__, argv)
    style.save(make_figure(a.results), a.output)


if __name__ == "__main__":
    main()
