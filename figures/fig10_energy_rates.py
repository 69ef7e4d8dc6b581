"""Figure 10: energy rates of the six-sphere-cluster specimens (set C6)
against epsilon_1: (a) dE/d(epsilon_1) of the total energy E (= boundary work W),
(b) dEe/d(epsilon_1) of the elastic energy Ee = En^e + Es^e (+ rolling part,
zero for clusters) and (c) dDp/d(epsilon_1) of the plastic dissipation, for
(A) the dense (e0 = 0.53) and (B) the loose (e0 = 0.79; the paper's caption
says 0.76) specimen of study void_ratio. Each rate is the least-squares slope
over a sliding window of 1 % strain (c6_panels.rate), with epsilon_1 as a
fraction, so a rate is in J per unit strain."""

import c6_panels as P
import style
from style import LABEL, plt

STUDY = "void_ratio"
ORDER = [("dense", "A"), ("loose", "B")]
RATES = [
    (key, letter, text, style.ENERGY_COLOUR[key])
    for key, letter, text in [
        ("E", "a", r"$dE/d\varepsilon_1$"),
        ("Ee", "b", r"$dE_e/d\varepsilon_1$"),
        ("Dp", "c", r"$dD_p/d\varepsilon_1$"),
    ]
]
YLABEL = r"energy rate [J per unit $\varepsilon_1$]"


def energy_rates(path):
    """eps1 (%) and the rates of E, Ee and Dp (J per unit strain) of a run."""
    e = P.energies(path)
    x = e["eps1"] / 100
    return {"eps1": e["eps1"], **{key: P.rate(x, e[key]) for key, *_ in RATES}}


def make_figure(paths):
    fig, ax = plt.subplots(1, 2, figsize=(7.0, 2.8), sharey=True)
    for axis, ((case, path), (_, letter)) in zip(ax, zip(P.select(paths, STUDY, [c for c, _ in ORDER]), ORDER)):
        P.panel_title(axis, letter, P.E0_LABEL[case])
        axis.set(xlabel=LABEL["eps1"], ylabel=YLABEL if axis is ax[0] else "")
        if path is None:
            style.no_data(axis)
            continue
        r = energy_rates(path)
        axis.axhline(0, color="0.5", lw=0.6)
        for key, lt, text, colour in RATES:
            axis.plot(r["eps1"], r[key], color=colour, lw=1.0, label=f"({lt}) {text}", gid=f"rate_{key}:{case}")
        axis.legend(loc="upper right", fontsize=6)
    fig.tight_layout()
    return fig


main = style.command(__doc__, make_figure)


if __name__ == "__main__":
    main()
