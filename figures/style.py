"""Shared look of every figure: the paper's axes (sigma_1 in MPa, strains in %)."""
import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

plt.rcParams.update({
    "figure.figsize": (7.0, 2.6),
    "figure.dpi": 120,
    "font.size": 8,
    "axes.grid": True,
    "grid.alpha": 0.3,
    "legend.fontsize": 7,
    "savefig.bbox": "tight",
})

LABEL = {
    "eps1": r"$\varepsilon_1$ [%]",
    "epsv": r"$\varepsilon_v$ [%]",
    "sigma1": r"$\sigma_1$ [MPa]",
    "phi": r"$\phi$ [deg]",
}


def save(fig, png_path):
    """Write the PNG and a PDF beside it."""
    fig.savefig(png_path)
    fig.savefig(str(png_path)[: -len(".png")] + ".pdf")
