"""Pieces shared by the scripts of the six-sphere-cluster figures (figs 2-13):
case lookup in the paper's legend order, legends that name the cases a scale
does not run, the loading-stage energies measured from the start of loading,
strain rates of energies, snapshot choice, the scene parameters of a run and
the paper's reference numbers (data-reference/paper_numbers.csv)."""

import csv

import numpy as np
import yaml
from matplotlib.lines import Line2D

import style
from style import analysis, results
from triaxdem import summary

#: The initial void ratio each case of studies/void_ratio.yaml prepares for.
E0 = {"dense": 0.53, "loose": 0.79}
E0_LABEL = {c: rf"$e_0$ = {e:.2f}" for c, e in E0.items()}
#: One colour per void-ratio case, the same in every figure.
CASE_COLOUR = {"dense": "k", "loose": "tab:red"}
#: Window of the sliding least-squares slope for the energy rates (strain):
#: the 1 % of data-reference/quantities.yaml (eps1_elastic_energy_peak).
RATE_WINDOW = 0.01
#: Contact force from which the paper draws a contact in red (N).
STRONG_FORCE_N = 20.0


# ------------------------------------------------------------------ cases and legends


def select(paths, study, order):
    """[(case, path or None)] of a study in the given (legend) order."""
    found = style.by_case(paths, study)
    return [(case, found.get(case)) for case in order]


def void_ratio_runs(paths, study, order, missing):
    """(case, letter, label, colour, path) of each void-ratio case of `order`
    [(case, letter)] that this scale runs, in that order; label is
    "(letter) e0 = ...", colour the case's. The labels of the cases not run
    are appended to `missing` (for legend)."""
    for case, letter in order:
        path = dict(select(paths, study, [case]))[case]
        label = f"({letter}) {E0_LABEL[case]}"
        if path is None:
            missing.append(label)
            continue
        yield case, letter, label, CASE_COLOUR[case], path


def paper_marker(ax, x, y, yerr, colour, label, gid, xerr=None, fmt="o"):
    """One of the paper's values as an open marker with its error bars; the
    marker's line gets `gid`."""
    bar = ax.errorbar(
        x, y, yerr=yerr, xerr=xerr, fmt=fmt, ms=4, mfc="none", color=colour, capsize=2, lw=0.8, label=label
    )
    bar[0].set_gid(gid)
    return bar


def finish(fig, ax, missing=(), **kw):
    """The legend of ax (see legend, `kw` go to it), the layout; returns fig."""
    legend(ax, missing, **kw)
    fig.tight_layout()
    return fig


def legend(ax, missing=(), **kw):
    """Legend of the plotted curves, plus one line per case not run at this
    scale; a panel with nothing plotted is marked with style.no_data."""
    handles, labels = ax.get_legend_handles_labels()
    if not handles:
        style.no_data(ax)
    for label in missing:
        handles.append(Line2D([], [], color="none"))
        labels.append(f"{label}: not run at this scale")

    def letter(label):  # the cases "(a) ...", "(b) ..." in legend order, everything else after them
        return label[1] if len(label) > 2 and label[0] == "(" and label[2] == ")" else "~"

    order = sorted(range(len(labels)), key=lambda i: letter(labels[i]))
    handles, labels = [handles[i] for i in order], [labels[i] for i in order]
    if handles:
        kw.setdefault("fontsize", 6)
        ax.legend(handles, labels, **kw)


def panel_title(ax, letter, text):
    ax.set_title(f"({letter}) {text}", fontsize=8)


# ------------------------------------------------------------------ run parameters


def scene(path):
    """The scene a run was made from (root attribute scene_yaml) as a dict."""
    return yaml.safe_load(results.load_attrs(path)["scene_yaml"])


def d50(path):
    """Mean grain diameter of a run (m): the middle of its linear grading."""
    spec = scene(path)["specimen"]
    return 0.5 * (float(spec["d_min_m"]) + float(spec["d_max_m"]))


def confining_pressure(path):
    """sigma_c of a run: its scene's test.confining_pressure_Pa, else the default."""
    return summary.confining_pressure(results.load_attrs(path))


# ------------------------------------------------------------------ energies


def energies(path):
    """The energies of the loading stage (J) against eps1 and epsv (both in %).

    The accumulated terms are measured from the start of loading (each minus
    its value at the first loading row, so all start at 0 at eps1 = 0): the
    total E = Ee + Ek + Dp + Dn (analysis.energy_total, equal to the boundary
    work W up to the closure error), the boundary work W, Dp, the normal (En),
    tangential (Es), rolling (Er) and whole (Ee) elastic energy and the
    damping dissipation Dn. The kinetic energies Ek_trans and Ek_rot are the
    state itself (not differences)."""
    s = style.loading_rows(path)
    out = {
        "eps1": 100 * s["eps1"],
        "epsv": 100 * s["epsv"],
        "E": analysis.energy_total(s),
        "W": s["W_boundary"],
        "Dp": s["D_plastic"],
        "En": s["E_el_normal"],
        "Es": s["E_el_shear"],
        "Er": s["E_el_roll"],
        "Dn": s["D_damping"],
    }
    out["Ee"] = out["En"] + out["Es"] + out["Er"]
    for key in ("E", "W", "Dp", "En", "Es", "Er", "Dn", "Ee"):
        out[key] = out[key] - out[key][0]
    out["Ek_trans"] = s["E_kin_trans"].copy()
    out["Ek_rot"] = s["E_kin_rot"].copy()
    return out


def rate(eps1, y, window=RATE_WINDOW):
    """dy/deps1 along a curve: at each sample the least-squares slope of y
    against eps1 over the samples within ±window/2 (eps1 and window in the
    same unit, non-decreasing eps1; the window is truncated at the ends). A
    window with fewer than three samples or no spread in eps1 gives NaN."""
    x = np.asarray(eps1, dtype=float)
    y = np.asarray(y, dtype=float)
    half = 0.5 * window * (1 + 1e-9)  # a sample right on the window's edge is inside on both sides
    lo = np.searchsorted(x, x - half, side="left")
    hi = np.searchsorted(x, x + half, side="right")
    x0, y0 = x.mean() if x.size else 0.0, y.mean() if y.size else 0.0

    def cum(a):
        return np.concatenate(([0.0], np.cumsum(a)))

    sx, sy, sxx, sxy = cum(x - x0), cum(y - y0), cum((x - x0) ** 2), cum((x - x0) * (y - y0))
    n = hi - lo
    Sx, Sy = sx[hi] - sx[lo], sy[hi] - sy[lo]
    Sxx, Sxy = sxx[hi] - sxx[lo], sxy[hi] - sxy[lo]
    den = n * Sxx - Sx * Sx
    with np.errstate(invalid="ignore", divide="ignore"):
        slope = (n * Sxy - Sx * Sy) / den
    with np.errstate(invalid="ignore", divide="ignore"):
        spread = np.sqrt(np.maximum(den, 0.0)) / n  # standard deviation of eps1 in the window
    bad = (n < 3) | ~(spread > 1e-6 * window)
    slope[bad] = np.nan
    return slope


# ------------------------------------------------------------------ snapshots


def snapshot_near(path, eps1, tol=0.0025):
    """(k, eps1_k) of the snapshot within tol (strain) of eps1, else None."""
    snaps = results.list_snapshots(path)
    if not snaps:
        return None
    k, e = min(snaps, key=lambda ke: abs(ke[1] - eps1))
    return (k, e) if abs(e - eps1) <= tol else None


def snapshot_or_last(path, eps1, tol=0.0025):
    """The snapshot at eps1 or, if the run stopped before, its last one."""
    hit = snapshot_near(path, eps1, tol)
    if hit is not None:
        return hit
    snaps = results.list_snapshots(path)
    return snaps[-1] if snaps else None


def snapshot_title(eps1_target, eps1_actual):
    """'eps1 = 25 %', or what was drawn instead when the run stopped before."""
    if abs(eps1_actual - eps1_target) <= 0.0025:
        return rf"$\varepsilon_1$ = {100 * eps1_target:.0f} %"
    return rf"$\varepsilon_1$ = {100 * eps1_actual:.0f} % (run ends before {100 * eps1_target:.0f} %)"


def mid_slab(snapshot, thickness, axis_normal=1):
    """Boolean mask of the bodies whose centre lies within ±thickness/2 of the
    specimen centre along axis_normal (the middle of box_min..box_max)."""
    mid = 0.5 * (snapshot["box_min"][axis_normal] + snapshot["box_max"][axis_normal])
    return np.abs(snapshot["position"][:, axis_normal] - mid) <= 0.5 * thickness


def specimen_outline(ax, snapshot, scale=1e3, u=0, v=2):
    """The specimen's section (box walls) as a grey rectangle, in mm."""
    from matplotlib.patches import Rectangle

    lo, hi = snapshot["box_min"] * scale, snapshot["box_max"] * scale
    ax.add_patch(Rectangle((lo[u], lo[v]), hi[u] - lo[u], hi[v] - lo[v], fill=False, ec="0.5", lw=0.6))
    ax.set_xlim(lo[u] - 0.03 * (hi[u] - lo[u]), hi[u] + 0.03 * (hi[u] - lo[u]))
    ax.set_ylim(lo[v] - 0.03 * (hi[v] - lo[v]), hi[v] + 0.03 * (hi[v] - lo[v]))
    ax.set_aspect("equal")


# ------------------------------------------------------------------ paper numbers


def reference_rows():
    with (style.REFERENCE_DIR / "paper_numbers.csv").open(newline="") as f:
        return list(csv.DictReader(f))


def reference(study, case, quantity, set_name=None):
    """The paper's row for (study, case, quantity) as a dict with float
    'value' and 'tolerance' (None if the paper gives none); set_name picks
    e.g. 'experiment' rows, otherwise the simulated (non-experiment) row."""
    for row in reference_rows():
        if (row["study"], row["case"], row["quantity"]) != (study, case, quantity):
            continue
        if (set_name is None and row["set"] != "experiment") or row["set"] == set_name:
            out = dict(row)
            out["value"] = float(row["value"])
            tol = float(row["tolerance"])
            out["tolerance"] = tol if row["tolerance_unit"] == "abs" else tol * out["value"] / 100
            return out
    return None


def sigma1_for_phi(phi_deg, sigma3):
    """sigma_1 that mobilises the friction angle phi at the lateral stress sigma3."""
    s = np.sin(np.radians(phi_deg))
    return sigma3 * (1 + s) / (1 - s)


def text_box(ax, lines, loc="lower right"):
    """A small boxed text in a corner of a panel."""
    x, ha = (0.98, "right") if "right" in loc else (0.02, "left")
    y, va = (0.03, "bottom") if "lower" in loc else (0.97, "top")
    ax.text(
        x,
        y,
        "\n".join(lines),
        transform=ax.transAxes,
        ha=ha,
        va=va,
        fontsize=5.5,
        bbox=dict(boxstyle="round", fc="white", ec="0.6", alpha=0.9),
    )
