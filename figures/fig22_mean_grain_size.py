"""Figure 22: effect of the mean grain size (SM spheres with contact moments,
10 cm cube; study mean_grain_size) on (A) sigma_1 and (B) epsilon_v against
epsilon_1: curves a d50 = 2.5 mm (1.25-3.75 mm), b d50 = 5 mm (2.5-7.5 mm),
c d50 = 10 mm (5-15 mm). The paper's experimental curve d is not drawn (the
paper gives no table of it)."""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

import sm_panels  # noqa: E402
import style  # noqa: E402
from style import plt  # noqa: E402

STUDY = "mean_grain_size"
CASES = [("d50_2p5mm", "a", "d50 = 2.5 mm (1.25–3.75 mm)"), ("d50_5mm", "b", "d50 = 5 mm (2.5–7.5 mm)"),
         ("d50_10mm", "c", "d50 = 10 mm (5–15 mm)")]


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
