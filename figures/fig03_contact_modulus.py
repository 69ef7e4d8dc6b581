"""Figure 3: stiffness of the dense six-sphere-cluster specimen (set C6,
e0 = 0.53). (A) sigma_1 against epsilon_1 over the first 0.7 % of strain,
with one unload-reload cycle (study unload_reload), and the two slopes the
paper reads off it: the loading modulus (least squares over the virgin path,
analysis.youngs_modulus_loading) and the mean unload-reload modulus
(analysis.youngs_modulus_unload_reload), run values beside the paper's 67 and
63 MPa. (B) sigma_1 against epsilon_1 for the contact modulus (a) Ec = 3 GPa,
(b) 0.3 GPa and (c) 0.03 GPa (study contact_modulus)."""

import numpy as np

import c6_panels as P
import style
from style import LABEL, analysis, plt

CYCLE = ("unload_reload", "cycle")
MODULUS_ORDER = [
    ("Ec_3GPa", "a", r"$E_c$ = 3 GPa"),
    ("Ec_0p3GPa", "b", r"$E_c$ = 0.3 GPa"),
    ("Ec_0p03GPa", "c", r"$E_c$ = 0.03 GPa"),
]
MODULUS_COLOUR = {"Ec_3GPa": "tab:blue", "Ec_0p3GPa": "k", "Ec_0p03GPa": "tab:red"}


def _slope_line(ax, rows, s3, samples, modulus, x, fmt, **kw):
    """A line of slope `modulus` in (eps1, sigma1 - sigma3) through the mean of
    the fitted `samples`, over x (fractions), drawn in (eps1 %, sigma1 MPa)."""
    x0, q0 = rows["eps1"][samples].mean(), (rows["sigma1"] - s3)[samples].mean()
    ax.plot(100 * x, (q0 + modulus * (x - x0) + s3[samples].mean()) / 1e6, fmt, **kw)


def _modulus_line(name, ref, modulus):
    """A line of the text box: the paper's E | the run's E (Pa) in MPa."""
    return f"E {name}: {ref['value']:g} | {modulus / 1e6:.0f} MPa" if ref else f"E {name}: – | {modulus / 1e6:.0f} MPa"


def _cycle_panel(ax, path):
    c = style.loading_curves(path)
    rows = c["rows"]
    s3 = 0.5 * (rows["sigma2"] + rows["sigma3"])
    ax.plot(c["eps1"], c["sigma1"], "k.-", lw=0.8, ms=2.5, label="run", gid="sigma1:cycle")
    lines = ["paper | run"]
    e_load = analysis.youngs_modulus_loading(rows["eps1"], rows["sigma1"], s3)
    ref = P.reference(*CYCLE, "youngs_modulus_loading")
    # the loading slope drawn through the mean of the fitted samples (virgin path, 0-0.7 %)
    virgin = rows["eps1"] >= np.maximum.accumulate(rows["eps1"])
    sel = virgin & (rows["eps1"] <= analysis.INITIAL_RANGE[1])
    x = np.array([0.0, analysis.INITIAL_RANGE[1]])
    label = rf"loading slope $E$ = {e_load / 1e6:.0f} MPa"
    _slope_line(ax, rows, s3, sel, e_load, x, "--", color="tab:blue", lw=0.9, label=label, gid="slope:loading")
    lines.append(_modulus_line("loading", ref, e_load))
    try:
        i_a, i_b, i_c = analysis.unload_reload_loop(rows["eps1"])
    except ValueError:
        lines.append("E unload-reload: no loop in this run")
    else:
        e_ur = analysis.youngs_modulus_unload_reload(rows["eps1"], rows["sigma1"], s3)
        loop = slice(i_a, i_c + 1)
        x = np.array([rows["eps1"][i_b], rows["eps1"][i_a]])
        label = rf"unload-reload slope $E$ = {e_ur / 1e6:.0f} MPa"
        kw = dict(color="tab:red", lw=1.6, alpha=0.6, label=label, gid="slope:unload_reload")
        _slope_line(ax, rows, s3, loop, e_ur, x, "-", **kw)
        lines.append(_modulus_line("unload-reload", P.reference(*CYCLE, "youngs_modulus_unload_reload"), e_ur))
    P.text_box(ax, lines, "lower right")
    ax.set_xlim(0, 100 * analysis.INITIAL_RANGE[1] * 1.02)


def make_figure(paths):
    fig, ax = plt.subplots(1, 2, figsize=(7.0, 2.8))
    cycle = style.by_case(paths, CYCLE[0]).get(CYCLE[1])
    if cycle is None:
        style.no_data(ax[0])
    else:
        _cycle_panel(ax[0], cycle)
        ax[0].legend(loc="upper left", fontsize=6)
    missing = []
    for (case, path), (_, letter, text) in zip(
        P.select(paths, "contact_modulus", [c for c, *_ in MODULUS_ORDER]), MODULUS_ORDER
    ):
        label = f"({letter}) {text}"
        if path is None:
            missing.append(label)
            continue
        c = style.loading_curves(path)
        ax[1].plot(c["eps1"], c["sigma1"], color=MODULUS_COLOUR[case], lw=1.0, label=label, gid=f"sigma1:{case}")
    P.legend(ax[1], missing, loc="lower right")
    for axis in ax:
        axis.set(xlabel=LABEL["eps1"], ylabel=LABEL["sigma1"])
    P.panel_title(ax[0], "A", r"$\varepsilon_1$ = 0–0.7 %, unload–reload")
    P.panel_title(ax[1], "B", r"contact modulus $E_c$")
    fig.tight_layout()
    return fig


main = style.command(__doc__, make_figure)


if __name__ == "__main__":
    main()
