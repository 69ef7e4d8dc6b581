"""Figure 12: kinetic energy of the grains of the six-sphere-cluster
specimens (set C6) against epsilon_1: (a) rotational and (b) translational,
for (A) the dense (e0 = 0.53) and (B) the loose (e0 = 0.79; the paper's
caption says 0.76) specimen of study void_ratio (series E_kin_rot,
E_kin_trans; the state itself, not measured from the start of loading).
The legend gives the ratio of the mean translational to the mean rotational
energy over epsilon_1 = 1-30 % (ek_trans_over_rot) beside the paper's value."""

import numpy as np

import c6_panels as P
import style
from style import LABEL, plt

STUDY = "void_ratio"
ORDER = [("dense", "A"), ("loose", "B")]
PARTS = [
    (key, letter, text, style.ENERGY_COLOUR[key])
    for key, letter, text in [("Ek_rot", "a", "rotational"), ("Ek_trans", "b", "translational")]
]
RATIO_RANGE = (1.0, 30.0)  # % strain


def make_figure(paths):
    fig, ax = plt.subplots(1, 2, figsize=(7.0, 2.8), sharey=True)
    for axis, ((case, path), (_, letter)) in zip(ax, zip(P.select(paths, STUDY, [c for c, _ in ORDER]), ORDER)):
        P.panel_title(axis, letter, P.E0_LABEL[case])
        axis.set(xlabel=LABEL["eps1"])
        if path is None:
            style.no_data(axis)
            continue
        e = P.energies(path)
        for key, lt, text, colour in PARTS:
            axis.plot(e["eps1"], e[key], color=colour, lw=0.9, label=f"({lt}) {text}", gid=f"{key}:{case}")
        sel = (e["eps1"] >= RATIO_RANGE[0]) & (e["eps1"] <= RATIO_RANGE[1])
        title = None
        if sel.any() and np.mean(e["Ek_rot"][sel]) > 0:
            ratio = np.mean(e["Ek_trans"][sel]) / np.mean(e["Ek_rot"][sel])
            ref = P.reference(STUDY, case, "ek_trans_over_rot")
            title = f"trans/rot: run {ratio:.1f}" + (f", paper {ref['value']:g}" if ref else "")
        axis.legend(loc="upper left", fontsize=6, title=title, title_fontsize=5.5)
    ax[0].set_ylabel(r"kinetic energy $E_k$ [J]")
    fig.tight_layout()
    return fig


main = style.command(__doc__, make_figure)


if __name__ == "__main__":
    main()
