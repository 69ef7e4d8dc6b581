"""Figure 19: effect of the grain size range at d50 = 5 mm (SM spheres with
contact moments; study grain_range): (A) the grading curves, computed from
the grain radii of each run's first snapshot (percent passing by mass, solid;
by number, dashed), (B) sigma_1 and (C) epsilon_v against epsilon_1; curves
a 3.75-6.25 mm, b 2.5-7.5 mm, c 1.5-8.5 mm. The paper's experimental curve d
is not drawn (the paper gives no table of it)."""

import sm_panels
import style
from style import plt
from triaxdem import results

STUDY = "grain_range"
CASES = [("narrow", "a", "3.75–6.25 mm"), ("base", "b", "2.5–7.5 mm"), ("wide", "c", "1.5–8.5 mm")]


def first_radii(path):
    k = results.list_snapshots(path)[0][0]
    return results.load_snapshot(path, k)["radius"]


def make_figure(paths):
    found = style.by_case(paths, STUDY)
    fig, ax = plt.subplots(1, 3, figsize=(7.5, 2.6))
    missing = []
    for i, (case, letter, text) in enumerate(CASES):
        if case not in found:
            missing.append(letter)
            continue
        d, by_mass, by_number = sm_panels.grading_curve(first_radii(found[case]))
        colour = sm_panels.COLOURS[i]
        ax[0].plot(d, by_mass, color=colour, lw=0.9, label=f"{letter}: {text}", gid=case)
        ax[0].plot(d, by_number, color=colour, lw=0.6, ls="--", gid=f"{case}_number")
    ax[0].set_xlabel("grain diameter d [mm]")
    ax[0].set_ylabel("passing [%]")
    ax[0].set_ylim(0, 100)
    if len(missing) == len(CASES):
        style.no_data(ax[0])
    else:
        sm_panels.mark_missing(ax[0], missing)
        ax[0].legend(title="solid: mass, dashed: number", title_fontsize=6, fontsize=6, loc="upper left")
    plotted, _ = sm_panels.overlay(ax[1:], found, CASES, ["sigma1", "epsv"])
    if plotted:
        ax[1].legend(fontsize=6, loc="lower right", bbox_to_anchor=(1.0, 0.08))
    for a, letter in zip(ax, "ABC"):
        sm_panels.panel_title(a, letter)
    return sm_panels.finish(fig, STUDY, plotted)


main = style.command(__doc__, make_figure)


if __name__ == "__main__":
    main()
