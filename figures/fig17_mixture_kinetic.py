"""Figure 17: kinetic energy of the grains during loading for the grain shape
mixtures (A), (B) and (C) (study shape_mixture): curve a rotational, curve b
translational kinetic energy against epsilon_1."""

import sm_panels
import style

STUDY = "shape_mixture"
PANELS = [("A", "A", "mixture A"), ("B", "B", "mixture B"), ("C", "C", "mixture C")]


def make_figure(paths):
    return sm_panels.case_panels_figure(paths, STUDY, PANELS, sm_panels.kinetic_panel)


main = style.command(__doc__, make_figure)


if __name__ == "__main__":
    main()
