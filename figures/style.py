"""Shared look of every figure: the paper's axes (sigma_1 in MPa, strains in %)."""

import argparse
from pathlib import Path

import matplotlib

from triaxdem import analysis, results

matplotlib.use("Agg")
import matplotlib.pyplot as plt

plt.rcParams.update(
    {
        "figure.figsize": (7.0, 2.6),
        "figure.dpi": 120,
        "font.size": 8,
        "axes.grid": True,
        "grid.alpha": 0.3,
        "legend.fontsize": 7,
        "savefig.bbox": "tight",
    }
)

LABEL = {
    "eps1": r"$\varepsilon_1$ [%]",
    "epsv": r"$\varepsilon_v$ [%]",
    "sigma1": r"$\sigma_1$ [MPa]",
    "phi": r"$\phi$ [deg]",
}

#: One colour per energy term, the same in every figure (figs 9, 10, 12, 16,
#: 17, 24): total E, boundary work W, plastic dissipation Dp, normal,
#: tangential and rolling elastic energy En, Es, Er, the whole elastic energy
#: Ee, damping dissipation Dn, and the kinetic energies (translational,
#: rotational). Figures that plot one term for several cases colour by case.
ENERGY_COLOUR = {
    "E": "k",
    "W": "0.55",
    "Dp": "tab:red",
    "En": "tab:blue",
    "Es": "tab:green",
    "Er": "tab:olive",
    "Ee": "tab:cyan",
    "Dn": "tab:orange",
    "Ek_trans": "tab:brown",
    "Ek_rot": "tab:purple",
}


def save(fig, png_path):
    """Write the PNG and a PDF beside it."""
    fig.savefig(png_path)
    fig.savefig(str(png_path)[: -len(".png")] + ".pdf")


# ---------------------------------------------------------------- shared by the figure scripts
REFERENCE_DIR = Path(__file__).resolve().parents[1] / "data-reference"


def figure_arguments(doc, argv=None):
    """The command line every run-fed figure script takes:
    script -o OUT.png RESULT.h5 ...  (results/<scale>/<study>/<case>/result.h5)."""
    p = argparse.ArgumentParser(description=doc)
    p.add_argument("results", nargs="*", help="result files; study and case are read from their paths")
    p.add_argument("-o", "--output", required=True, help="PNG path (a PDF is written beside it)")
    return p.parse_args(argv)


def command(doc, make_figure):
    """The `main(argv=None)` of a run-fed figure script: ``script -o OUT.png
    RESULT.h5 ...`` draws make_figure(results) and saves it (style.save)."""

    def main(argv=None):
        a = figure_arguments(doc, argv)
        fig = make_figure(a.results)
        save(fig, a.output)
        plt.close(fig)

    return main


def study_case(path):
    """(study, case) of results/<scale>/<study>/<case>/result.h5."""
    p = Path(path)
    return p.parent.parent.name, p.parent.name


def by_case(paths, study=None):
    """{case: path} of the given results (of one study if named)."""
    out = {}
    for path in paths:
        s, c = study_case(path)
        if study is None or s == study:
            out[c] = path
    return out


def loading_rows(path):
    """The loading rows of a result with the strains the paper's figures and the
    scorecard use: YADE's logarithmic eps1 = ln(h0/h) and epsv = ln(V/V0)
    (data-reference/quantities.yaml, "Conventions"); the solver's engineering
    strains stay under eps1_engineering / epsv_engineering."""
    return analysis.with_logarithmic_strains(results.load_loading(path))


def loading_curves(path):
    """The loading branch in the paper's units: eps1 and epsv in % (YADE's
    logarithmic strains, loading_rows), sigma1 in MPa, phi in degrees, and the
    loading rows under 'rows'."""
    s = loading_rows(path)
    sigma3 = 0.5 * (s["sigma2"] + s["sigma3"])
    return {
        "eps1": 100 * s["eps1"],
        "epsv": 100 * s["epsv"],
        "sigma1": s["sigma1"] / 1e6,
        "phi": analysis.mobilised_friction_angle(s["sigma1"], sigma3),
        "rows": s,
    }


def no_data(ax, what="no run of this case at this scale"):
    """Mark an empty panel (a case the current scale does not run)."""
    ax.text(0.5, 0.5, what, ha="center", va="center", transform=ax.transAxes, fontsize=7, color="0.4")
