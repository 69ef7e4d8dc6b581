"""Figure 15: effect of the grain shape mixture (clusters of spheres, dense
specimen) on (A) the vertical stress sigma_1 and (B) the volumetric strain
epsilon_v against the vertical strain epsilon_1; curves a, b, c are the
mixtures A, B, C (study shape_mixture). Each legend entry gives the run's
peak friction angle and dilatancy angle beside the paper's. The paper's
experimental curve d is not drawn (the paper gives no table of it)."""

import sm_panels
import style
from style import plt

STUDY = "shape_mixture"
CASES = [("A", "a", "mixture A"), ("B", "b", "mixture B"), ("C", "c", "mixture C")]


def make_figure(paths):
    found = style.by_case(paths, STUDY)
    fig, ax = plt.subplots(1, 2)
    plotted, _ = sm_panels.overlay(ax, found, CASES, ["sigma1", "epsv"], label=sm_panels.strength_label(STUDY, CASES))
    sm_panels.panel_title(ax[0], "A")
    sm_panels.panel_title(ax[1], "B")
    return sm_panels.finish(fig, STUDY, plotted, legend_ax=ax[0], ncol=1)


main = style.command(__doc__, make_figure)


if __name__ == "__main__":
    main()
