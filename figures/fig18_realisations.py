"""Figure 18: vertical stress sigma_1 against vertical strain epsilon_1 of five
random realisations of the dense SM specimen (spheres with contact moments;
study realisations, seeds 1-5). A box gives the scatter of the peak friction
angle and of the strain at the peak over the runs shown, beside the paper's
(up to 2 deg and 10 %)."""

import numpy as np

import sm_panels
import style
from style import plt

STUDY = "realisations"
CASES = [(f"seed{i}", str(i), f"realisation {i}") for i in range(1, 6)]


def spread(found):
    """(phi_max range deg, (max − min)/mean of the strain at the peak %, count) over the runs."""
    peaks = [sm_panels.strength(p)[:2] for p in found.values()]
    peaks = [(phi, e) for phi, e in peaks if phi is not None]
    if len(peaks) < 2:
        return None
    phi, e = np.array(peaks).T
    return float(np.ptp(phi)), float(100 * np.ptp(e) / np.mean(e)), len(peaks)


def make_figure(paths):
    found = style.by_case(paths, STUDY)
    fig, ax = plt.subplots(figsize=(3.6, 2.8))
    plotted, _ = sm_panels.overlay([ax], found, CASES, ["sigma1"])
    if plotted:
        ax.legend(fontsize=6, loc="lower right", bbox_to_anchor=(1.0, 0.08))
    sp = spread({c: found[c] for c, _, _ in CASES if c in found})
    if sp is not None:
        p_phi = sm_panels.paper_number(STUDY, "seed1", "phi_max_spread")
        p_eps = sm_panels.paper_number(STUDY, "seed1", "eps1_at_peak_spread")
        ax.text(
            0.03,
            0.97,
            f"{sp[2]} runs: φmax range {sp[0]:.1f}° (paper {p_phi:g}°)\n"
            f"ε1 at peak range {sp[1]:.0f} % of mean (paper {p_eps:g} %)",
            transform=ax.transAxes,
            va="top",
            fontsize=6,
            bbox=dict(boxstyle="round", fc="white", ec="0.7"),
        )
    return sm_panels.finish(fig, STUDY, plotted)


main = style.command(__doc__, make_figure)


if __name__ == "__main__":
    main()
