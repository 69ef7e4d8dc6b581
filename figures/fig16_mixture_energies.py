"""Figure 16: energies during loading for the grain shape mixtures (A), (B)
and (C) (study shape_mixture, clusters without contact moments), as figure 9:
curves a total energy E = Ee + Ek + Dp + Dn, b plastic dissipation Dp,
c normal elastic energy En^e, d tangential elastic energy Es^e, e damping
dissipation Dn against epsilon_1, all counted from the start of loading."""

import sm_panels
import style

STUDY = "shape_mixture"
PANELS = [("A", "A", "mixture A"), ("B", "B", "mixture B"), ("C", "C", "mixture C")]


def make_figure(paths):
    return sm_panels.case_panels_figure(paths, STUDY, PANELS, sm_panels.energy_panel)


main = style.command(__doc__, make_figure)


if __name__ == "__main__":
    main()
