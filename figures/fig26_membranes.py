"""Figure 26: flexible membranes against rigid lateral walls (SM spheres with
contact moments; study membranes): (A) sigma_1, (B) the mobilised friction
angle phi and (C) epsilon_v against epsilon_1; curve a membranes, curve b
rigid walls. Each legend entry gives the run's phi_max and psi beside the
paper's; in (B) dashed and dotted lines in the case's colour mark the paper's
phi_max and phi_cr. The paper's experimental curve c is not drawn (the paper
gives no table of it). The membrane run starts at the seated membrane
(solver/README.md): its eps_v excludes the seating. Its phi is drawn with
sigma_3 the lateral stress acting on the grains: the cell pressure plus the
latex rings' hoop stress (the membrane correction; /series
membrane_hoop_stress), as the scorecard reads it."""

import sm_panels
import style
from style import plt

STUDY = "membranes"
CASES = [("membranes", "a", "membranes"), ("rigid", "b", "rigid walls")]


def make_figure(paths):
    found = style.by_case(paths, STUDY)
    fig, ax = plt.subplots(1, 3, figsize=(7.5, 2.6))
    plotted, _ = sm_panels.overlay(
        ax, found, CASES, ["sigma1", "phi", "epsv"], label=sm_panels.strength_label(STUDY, CASES)
    )
    for i, (case, _, _) in enumerate(CASES):
        sm_panels.paper_lines(ax[1], STUDY, case, sm_panels.COLOURS[i])
    ax[1].plot([], [], color="0.4", ls="--", lw=0.7, label=r"paper $\phi_{max}$")
    ax[1].plot([], [], color="0.4", ls=":", lw=0.7, label=r"paper $\phi_{cr}$")
    for a, letter in zip(ax, "ABC"):
        sm_panels.panel_title(a, letter)
    return sm_panels.finish(fig, STUDY, plotted, legend_ax=ax[1])


main = style.command(__doc__, make_figure)


if __name__ == "__main__":
    main()
