"""Figure 2: effect of the initial void ratio on six-sphere clusters (set C6).
(A) vertical stress sigma_1 and (B) volumetric strain epsilon_v (dilation
positive) against the vertical strain epsilon_1, curve (a) loose, e0 = 0.79,
curve (b) dense, e0 = 0.53 (study void_ratio). The paper's numbers for these
runs (data-reference/paper_numbers.csv) are drawn beside the curves: the peak
(phi_max at eps1_at_peak, with its tolerance band) and the critical state
(phi_cr over 25-30 %) as sigma_1 markers, the dilatancy and contractancy
angles as slope segments, and a box sets each one against the run's own value.
The Wu (1992) experiment curves (c, d of the paper) are not data of this
project; only its scalar numbers appear in the boxes."""

import numpy as np

import c6_panels as P
import style
from style import LABEL, analysis, plt

STUDY = "void_ratio"
ORDER = [("loose", "a"), ("dense", "b")]


def _run_numbers(c):
    """The run's own scalars; a quantity its curve is too short for is left out."""
    rows = c["rows"]
    s3 = 0.5 * (rows["sigma2"] + rows["sigma3"])
    out = {"phi_cr_full": rows["eps1"].max() >= 0.30 - 1e-9}
    steps = {
        "peak": lambda: analysis.peak_friction(rows["eps1"], c["phi"]),
        "phi_cr": lambda: analysis.residual_friction(rows["eps1"], c["phi"]),
        "youngs_modulus": lambda: analysis.youngs_modulus_loading(rows["eps1"], rows["sigma1"], s3) / 1e6,
        "psi": lambda: analysis.dilatancy_angle(rows["eps1"], rows["epsv"]),
        "psi_min": lambda: analysis.contractancy_angle(rows["eps1"], rows["epsv"]),
    }
    for name, step in steps.items():
        try:
            value = step()
        except (ValueError, IndexError):
            continue
        if name == "peak":
            out["phi_max"], out["eps1_at_peak"] = value[0], 100 * value[1]
        elif name == "psi":
            out["psi_max"], out["eps1_psi_max"] = value
        elif name == "psi_min":
            out["contractancy_angle"], out["eps1_psi_min"] = value
        else:
            out[name] = value
    return out


def _slope_segment(ax, curve, eps1_at, angle_deg, colour, label):
    """A short segment of slope tan(angle) through the epsv curve at eps1_at (fractions)."""
    x0 = 100 * eps1_at
    y0 = float(np.interp(x0, curve["eps1"], curve["epsv"]))
    half = 1.0  # % strain each side
    x = np.array([x0 - half, x0 + half])
    ax.plot(x, y0 + np.tan(np.radians(angle_deg)) * (x - x0), ls="--", lw=1.0, color=colour, label=label)


def make_figure(paths):
    fig, ax = plt.subplots(1, 2, figsize=(7.0, 3.0))
    missing, boxes = [], ([], [])
    for case, letter, label, colour, path in P.void_ratio_runs(paths, STUDY, ORDER, missing):
        c = style.loading_curves(path)
        ax[0].plot(c["eps1"], c["sigma1"], color=colour, lw=1.0, label=label, gid=f"sigma1:{case}")
        ax[1].plot(c["eps1"], c["epsv"], color=colour, lw=1.0, label=label, gid=f"epsv:{case}")
        sigma3 = P.confining_pressure(path)
        run = _run_numbers(c)
        ref = {
            q: P.reference(STUDY, case, q)
            for q in (
                "phi_max",
                "eps1_at_peak",
                "phi_cr",
                "youngs_modulus",
                "psi_max",
                "contractancy_angle",
                "eps1_dilation_onset",
            )
        }
        exp = {
            q: P.reference(STUDY, case, q, "experiment")
            for q in ("phi_max", "psi_max", "youngs_modulus", "contractancy_angle")
        }
        # (A) the paper's peak and critical state as sigma_1 at this run's sigma_3
        if ref["phi_max"] and ref["eps1_at_peak"]:
            s_peak = P.sigma1_for_phi(ref["phi_max"]["value"], sigma3) / 1e6
            ds = P.sigma1_for_phi(ref["phi_max"]["value"] + ref["phi_max"]["tolerance"], sigma3) / 1e6 - s_peak
            P.paper_marker(
                ax[0],
                ref["eps1_at_peak"]["value"],
                s_peak,
                ds,
                colour,
                rf"paper ({letter}): $\phi_{{max}}$ at $\varepsilon_1$ of peak",
                f"ref_peak:{case}",
                xerr=ref["eps1_at_peak"]["tolerance"],
            )
        if ref["phi_cr"]:
            s_cr = P.sigma1_for_phi(ref["phi_cr"]["value"], sigma3) / 1e6
            ax[0].plot(
                [25, 30], [s_cr, s_cr], color=colour, lw=3, alpha=0.35, label=rf"paper ({letter}): $\phi_{{cr}}$"
            )[0].set_gid(f"ref_phi_cr:{case}")
        # (B) the paper's dilatancy / contractancy angles as slopes on the run's curve
        for quantity, at, name in (("psi_max", "eps1_psi_max", "max"), ("contractancy_angle", "eps1_psi_min", "min")):
            if ref[quantity] and at in run:
                angle = ref[quantity]["value"]
                _slope_segment(ax[1], c, run[at], angle, colour, rf"paper ({letter}): $\psi_{{{name}}}$ = {angle:g}°")
        if ref["eps1_dilation_onset"]:
            ax[1].axvline(
                ref["eps1_dilation_onset"]["value"],
                color=colour,
                ls=":",
                lw=0.8,
                label=f"paper ({letter}): end of contraction",
            )
        # the boxes: paper / Wu experiment / this run
        cr_where = "25-30 %" if run["phi_cr_full"] else "last 15 % of run"
        lines_a = [f"({letter}) paper (Wu exp.) | run"]
        for q, name, unit, fmt in (
            ("phi_max", "φmax", "°", ".1f"),
            ("eps1_at_peak", "ε1 at peak", " %", ".1f"),
            ("phi_cr", f"φcr ({cr_where})", "°", ".1f"),
            ("youngs_modulus", "E", " MPa", ".0f"),
        ):
            if ref[q] or exp.get(q):
                paper = f"{ref[q]['value']:g}" if ref[q] else "–"
                wu = f" (Wu {exp[q]['value']:g})" if exp.get(q) else ""
                mine = f"{run[q]:{fmt}}{unit}" if q in run else "–"
                lines_a.append(f"{name}: {paper}{wu} | {mine}")
        lines_b = [f"({letter}) paper (Wu exp.) | run"]
        for q, name in (("psi_max", "ψmax"), ("contractancy_angle", "ψmin")):
            if (ref[q] or exp.get(q)) and q in run:
                paper = f"{ref[q]['value']:g}" if ref[q] else "–"
                wu = f" (Wu {exp[q]['value']:g})" if exp.get(q) else ""
                lines_b.append(f"{name}: {paper}{wu} | {run[q]:.1f}°")
        boxes[0].append("\n".join(lines_a))
        if len(lines_b) > 1:
            boxes[1].append("\n".join(lines_b))
    ax[0].set(xlabel=LABEL["eps1"], ylabel=LABEL["sigma1"])
    ax[1].set(xlabel=LABEL["eps1"], ylabel=LABEL["epsv"])
    P.panel_title(ax[0], "A", r"$\sigma_1$ – $\varepsilon_1$")
    P.panel_title(ax[1], "B", r"$\varepsilon_v$ – $\varepsilon_1$ (dilation > 0)")
    P.legend(ax[0], missing, loc="upper right", fontsize=5.5)
    P.legend(ax[1], missing, loc="upper left", fontsize=5.5)
    for axis, texts in zip(ax, boxes):
        for i, text in enumerate(texts):  # one box per case, side by side under the panel
            axis.text(
                0.52 * i,
                -0.28,
                text,
                transform=axis.transAxes,
                ha="left",
                va="top",
                fontsize=5.5,
                bbox=dict(boxstyle="round", fc="white", ec="0.6"),
            )
    fig.tight_layout()
    return fig


main = style.command(__doc__, make_figure)


if __name__ == "__main__":
    main()
