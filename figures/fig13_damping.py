"""Figure 13: numerical (local non-viscous) damping dissipation Dn against
epsilon_1 for the dense six-sphere-cluster specimen (set C6, e0 = 0.53) and
the damping parameter (a) alpha = 0.01, (b) 0.04, (c) 0.08, (d) 0.20,
(e) 0.50 (study damping). Dn is measured from the start of loading (the
damping work of the preparation is not part of the test). A second panel
(not in the paper) gives Dn as a share of the total energy
E = Ee + Ek + Dp + Dn of the same run, from epsilon_1 = 0.5 % on."""

import numpy as np

import c6_panels as P
import style
from style import LABEL, plt

STUDY = "damping"
ORDER = [("a0p01", "a", 0.01), ("a0p04", "b", 0.04), ("a0p08", "c", 0.08), ("a0p20", "d", 0.20), ("a0p50", "e", 0.50)]
COLOURS = ["tab:blue", "tab:green", "k", "tab:orange", "tab:red"]
SHARE_FROM = 0.5  # % strain: below it E is too small for a meaningful share


def make_figure(paths):
    fig, ax = plt.subplots(1, 2, figsize=(7.0, 2.8))
    missing = []
    for (case, path), (_, letter, alpha), colour in zip(P.select(paths, STUDY, [o[0] for o in ORDER]), ORDER, COLOURS):
        label = rf"({letter}) $\alpha$ = {alpha:.2f}"
        if path is None:
            missing.append(label)
            continue
        e = P.energies(path)
        ax[0].plot(e["eps1"], e["Dn"], color=colour, lw=1.0, label=label, gid=f"Dn:{case}")
        with np.errstate(invalid="ignore", divide="ignore"):
            share = np.where((e["E"] > 0) & (e["eps1"] >= SHARE_FROM), 100 * e["Dn"] / e["E"], np.nan)
        ax[1].plot(e["eps1"], share, color=colour, lw=1.0, label=label, gid=f"Dn_share:{case}")
    ax[0].set(xlabel=LABEL["eps1"], ylabel=r"$D_n$ [J]")
    ax[1].set(xlabel=LABEL["eps1"], ylabel=r"$D_n / E$ [%]")
    ax[0].set_title(r"damping dissipation $D_n$", fontsize=8)
    ax[1].set_title(r"$D_n$ as a share of $E$ (not in the paper)", fontsize=8)
    P.legend(ax[0], missing, loc="upper left")
    if not ax[1].lines:
        style.no_data(ax[1])
    fig.tight_layout()
    return fig


main = style.command(__doc__, make_figure)


if __name__ == "__main__":
    main()
