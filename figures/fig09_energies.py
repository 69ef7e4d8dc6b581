"""Figure 9: energy budget of the six-sphere-cluster specimens (set C6)
against epsilon_1: (a) total energy E = Ee + Ek + Dp + Dn (equal to the
boundary work W; the legend gives the closure |W - E|/W at the end of
loading, both measured from its start), (b) plastic
(sliding) dissipation Dp, (c) normal elastic energy En^e, (d) tangential
elastic energy Es^e and (e) numerical damping dissipation Dn, for (A) the
dense (e0 = 0.53) and (B) the loose (e0 = 0.79; the paper's caption says
0.76) specimen of study void_ratio. Row (I) is the wide view; row (II)
zooms the energy axis onto the three small terms. Every term is measured
from the start of loading, so all start at 0 at epsilon_1 = 0."""

import numpy as np

import c6_panels as P
import style
from style import LABEL, plt

STUDY = "void_ratio"
ORDER = [("dense", "A"), ("loose", "B")]
TERMS = [
    (key, letter, text, style.ENERGY_COLOUR[key])
    for key, letter, text in [
        ("E", "a", r"$E$"),
        ("Dp", "b", r"$D_p$"),
        ("En", "c", r"$E_n^e$"),
        ("Es", "d", r"$E_s^e$"),
        ("Dn", "e", r"$D_n$"),
    ]
]
SMALL = ("En", "Es", "Dn")


def make_figure(paths):
    fig, ax = plt.subplots(2, 2, figsize=(7.0, 5.0), sharey="row")  # A and B on one energy scale
    small = 0.0
    for col, ((case, path), (_, letter)) in enumerate(zip(P.select(paths, STUDY, [c for c, _ in ORDER]), ORDER)):
        for row, view in enumerate(("I", "II")):
            P.panel_title(
                ax[row, col], f"{letter}-{view}", f"{P.E0_LABEL[case]}, " + ("wide view" if view == "I" else "zoom")
            )
            ax[row, col].set(xlabel=LABEL["eps1"], ylabel="energy [J]" if col == 0 else "")
        if path is None:
            for row in range(2):
                style.no_data(ax[row, col])
            continue
        e = P.energies(path)
        for row in range(2):
            for key, lt, text, colour in TERMS:
                ax[row, col].plot(
                    e["eps1"], e[key], color=colour, lw=1.0, label=f"({lt}) {text}", gid=f"{key}:{case}:{row}"
                )
        small = max([small] + [float(np.nanmax(e[k])) for k in SMALL])
        title = None
        if e["W"][-1] > 0:
            title = f"end of loading: |W − E|/W = {abs(e['W'][-1] - e['E'][-1]) / e['W'][-1]:.1e}"
        ax[0, col].legend(loc="upper left", fontsize=6, title=title, title_fontsize=5.5)
    if small > 0:
        ax[1, 0].set_ylim(-0.05 * small, 1.3 * small)
    fig.tight_layout()
    return fig


main = style.command(__doc__, make_figure)


if __name__ == "__main__":
    main()
