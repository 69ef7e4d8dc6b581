"""Figure 21: standard deviation of the void ratio in the vertical mid-section
(slab of thickness d50 normal to y, cells of 5 d50 x 5 d50 moved by d50;
triaxdem.analysis.void_ratio_map and void_ratio_map_stats on each snapshot)
against epsilon_1 for the three grain size ranges at d50 = 5 mm (SM; study
grain_range): curves a 3.75-6.25 mm, b 2.5-7.5 mm, c 1.5-8.5 mm. A dotted
line marks the strain beyond which the paper finds the widest range c the
most scattered (10 %)."""

import sm_panels
import style
from style import LABEL, plt

STUDY = "grain_range"
CASES = [("narrow", "a", "3.75–6.25 mm"), ("base", "b", "2.5–7.5 mm"), ("wide", "c", "1.5–8.5 mm")]


def make_figure(paths):
    found = style.by_case(paths, STUDY)
    fig, ax = plt.subplots(figsize=(3.6, 2.8))
    plotted, missing = [], []
    for i, (case, letter, text) in enumerate(CASES):
        if case not in found:
            missing.append(letter)
            continue
        eps, sd = sm_panels.void_ratio_std(found[case])
        ax.plot(eps, sd, "o-", ms=3, color=sm_panels.COLOURS[i], lw=0.9, label=f"{letter}: {text}", gid=case)
        plotted.append((letter, case, found[case]))
    ax.set_xlabel(LABEL["eps1"])
    ax.set_ylabel("std of void ratio e [-]")
    if plotted:
        sm_panels.mark_missing(ax, missing)
        crossing = sm_panels.paper_number(STUDY, "wide", "eps1_std_void_ratio_exceeds_others")
        if crossing is not None:
            ax.axvline(
                crossing,
                color="0.5",
                ls=":",
                lw=0.8,
                gid="paper_crossing",
                label=f"paper: c largest beyond {crossing:g} %",
            )
        ax.legend(fontsize=6)
    else:
        style.no_data(ax)
    return sm_panels.finish(fig, STUDY, plotted)


main = style.command(__doc__, make_figure)


if __name__ == "__main__":
    main()
