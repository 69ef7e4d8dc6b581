"""Figure 11: rate of the elastic energy dEe/d(epsilon_1) (J per unit
strain, sliding 1 % least-squares slope as in figure 10) against the
volumetric strain epsilon_v (%, dilation positive) of the six-sphere-cluster
specimens (set C6): (a) loose, e0 = 0.79, (b) dense, e0 = 0.53 (study
void_ratio). The curve runs in the order of loading; dots mark
epsilon_1 = 1, 5 and 10 % on it."""

import numpy as np

import c6_panels as P
import style
from style import LABEL, plt

STUDY = "void_ratio"
ORDER = [("loose", "a"), ("dense", "b")]
MARKS = (1.0, 5.0, 10.0)  # % strain


def make_figure(paths):
    fig, ax = plt.subplots(figsize=(3.6, 2.8))
    missing = []
    for case, _, label, colour, path in P.void_ratio_runs(paths, STUDY, ORDER, missing):
        e = P.energies(path)
        dee = P.rate(e["eps1"] / 100, e["Ee"])
        ax.plot(e["epsv"], dee, color=colour, lw=1.0, label=label, gid=f"rate_Ee:{case}")
        for m in MARKS:
            if e["eps1"][-1] >= m:
                i = int(np.argmin(np.abs(e["eps1"] - m)))
                ax.plot(e["epsv"][i], dee[i], "o", ms=3, color=colour)
                ax.annotate(
                    f"{m:g} %",
                    (e["epsv"][i], dee[i]),
                    textcoords="offset points",
                    xytext=(3, 3),
                    fontsize=5.5,
                    color=colour,
                )
    ax.axhline(0, color="0.5", lw=0.6)
    ax.set(xlabel=LABEL["epsv"], ylabel=r"$dE_e/d\varepsilon_1$ [J]")
    ax.set_title(r"elastic energy rate against $\varepsilon_v$ (dots: $\varepsilon_1$)", fontsize=8)
    return P.finish(fig, ax, missing, loc="upper right")


main = style.command(__doc__, make_figure)


if __name__ == "__main__":
    main()
