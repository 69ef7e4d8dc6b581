"""Figure 23: effect of the specimen size (SM spheres with contact moments,
d50 = 5 mm; study specimen_size) on (A) sigma_1 and (B) epsilon_v against
epsilon_1: curve a 10 x 10 x 10 cm3, curve b 5 x 5 x 5 cm3."""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

import sm_panels  # noqa: E402
import style  # noqa: E402
from style import plt  # noqa: E402

STUDY = "specimen_size"
CASES = [("cube_10cm", "a", "10×10×10 cm³"), ("cube_5cm", "b", "5×5×5 cm³")]


def make_figure(paths):
    found = style.by_case(paths, STUDY)
    fig, ax = plt.subplots(1, 2)
    plotted, _ = sm_panels.overlay(ax, found, CASES, ["sigma1", "epsv"])
    sm_panels.panel_title(ax[0], "A")
    sm_panels.panel_title(ax[1], "B")
    if plotted:
        ax[0].legend(fontsize=6, loc="lower right", bbox_to_anchor=(1.0, 0.08))
    fig.tight_layout()
    sm_panels.geometry_note(fig, [(l, STUDY, c, p) for l, c, p in plotted])
    return fig


def main(argv=None):
    sm_panels.figure_main(__doc__, make_figure, argv)


if __name__ == "__main__":
    main()
