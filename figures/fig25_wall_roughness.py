"""Figure 25: effect of the roughness of the loading platens (top and bottom
walls) on the mobilised friction angle phi against epsilon_1 (SM spheres with
contact moments; study wall_roughness): curve a rough platens (wall friction
18 deg), curve b smooth platens (0 deg). Dashed and dotted lines in the
case's colour mark the paper's phi_max and phi_cr of that case (each in the
legend, in its case's colour)."""

import sm_panels
import style
from style import plt

STUDY = "wall_roughness"
CASES = [("rough", "a", "rough platens (18°)"), ("smooth", "b", "smooth platens (0°)")]


def make_figure(paths):
    found = style.by_case(paths, STUDY)
    fig, ax = plt.subplots(figsize=(3.8, 2.9))
    plotted, _ = sm_panels.overlay([ax], found, CASES, ["phi"])
    # the paper's lines in the colour of their case, each its own legend entry
    for i, (case, letter, _) in enumerate(CASES):
        sm_panels.paper_lines(ax, STUDY, case, sm_panels.COLOURS[i], label_prefix=f"{letter}: paper ")
    ax.legend(fontsize=6, loc="lower right", bbox_to_anchor=(1.0, 0.08))
    return sm_panels.finish(fig, STUDY, plotted)


main = style.command(__doc__, make_figure)


if __name__ == "__main__":
    main()
