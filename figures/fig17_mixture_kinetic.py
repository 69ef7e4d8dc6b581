"""Figure 17: kinetic energy of the grains during loading for the grain shape
mixtures (A), (B) and (C) (study shape_mixture): curve a rotational, curve b
translational kinetic energy against epsilon_1."""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

import sm_panels  # noqa: E402
import style  # noqa: E402

STUDY = "shape_mixture"
PANELS = [("A", "A", "mixture A"), ("B", "B", "mixture B"), ("C", "C", "mixture C")]


def make_figure(paths):
    return sm_panels.case_panels_figure(paths, STUDY, PANELS, sm_panels.kinetic_panel)


main = style.command(__doc__, make_figure)


if __name__ == "__main__":
    main()
