"""Overview of one study: sigma_1, epsilon_v and the mobilised friction angle
against epsilon_1 for each of its runs (not a figure of the paper; the paper's
figures have their own scripts)."""

import argparse
from pathlib import Path

import style
from style import LABEL, plt
from triaxdem import analysis, results


def make_figure(paths, title=""):
    """sigma_1, epsilon_v and phi against epsilon_1, one curve per run (its case)."""
    fig, ax = plt.subplots(1, 3, figsize=(7.5, 2.6))
    for path in paths:
        s = results.load_series(path)
        load = s["stage"] == 2
        e1 = 100 * s["eps1"][load]
        s3 = 0.5 * (s["sigma2"][load] + s["sigma3"][load])
        label = Path(path).parent.name
        ax[0].plot(e1, s["sigma1"][load] / 1e6, label=label, gid=f"sigma1:{label}")
        ax[1].plot(e1, 100 * s["epsv"][load], label=label, gid=f"epsv:{label}")
        ax[2].plot(e1, analysis.mobilised_friction_angle(s["sigma1"][load], s3), label=label, gid=f"phi:{label}")
    for axis, y in zip(ax, ["sigma1", "epsv", "phi"]):
        axis.set_xlabel(LABEL["eps1"])
        axis.set_ylabel(LABEL[y])
    fig.suptitle(title)
    # layout first (labels apart), then the legend below the panels, one entry per case
    fig.tight_layout()
    handles, labels = ax[0].get_legend_handles_labels()
    if handles:
        fig.legend(
            handles,
            labels,
            loc="upper center",
            bbox_to_anchor=(0.5, 0.0),
            ncol=min(len(handles), 6),
            fontsize=7,
            frameon=False,
        )
    return fig


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("results", nargs="+")
    p.add_argument("-o", "--output", required=True, help="PNG path (a PDF is written beside it)")
    p.add_argument("--title", default="")
    a = p.parse_args(argv)
    fig = make_figure(a.results, a.title)
    style.save(fig, a.output)
    plt.close(fig)


if __name__ == "__main__":
    main()
