"""Pieces shared by the figure scripts of figures 15-28 (shape mixtures,
spheres with contact moments "SM", membranes): the paper's case letters,
curves of several cases on one axes, energy parts, coordination, the
mid-section void-ratio scatter, grading curves, the paper's numbers and the
3D picture of a specimen.

Every plotted line carries a ``gid`` (the case name, or the energy part) so
that tests can find the data of a curve in the returned Figure.

Energies (figs 16 and 24) are counted from the start of loading (ε1 = 0): each
recorded quantity minus its value at the first loading row, so the parts add
up to the work of the loading, E = ΔEe + ΔEk + ΔDp + ΔDn.

Membrane datasets (not written by the solver yet; figs 26-28): a snapshot of a
run with flexible membranes may hold

* ``/snapshots/<k>/membrane_nodes``  (N×3 float64, m): centres of the membrane spheres;
* ``/snapshots/<k>/membrane_faces``  (M×3 integer): triangles of the membrane
  grid, rows index ``membrane_nodes``;
* ``/snapshots/<k>/membrane_side``   (N integer, optional): the lateral side
  each node belongs to, 0 = −x, 1 = +x, 2 = −y (the front, seen by the
  default camera), 3 = +y. Without it the side of a face is taken from the
  direction of its centroid from the specimen's vertical axis.

Without ``membrane_nodes`` the specimen is drawn from its grains alone.
"""

from __future__ import annotations

import csv
import functools
from pathlib import Path

import h5py
import numpy as np
import yaml

import style
from style import LABEL, plt
from triaxdem import analysis, results

REPO = Path(__file__).resolve().parents[1]
STUDIES_DIR = REPO / "studies"

COLOURS = ["tab:blue", "tab:red", "tab:green", "tab:orange", "tab:purple", "tab:brown"]
ENERGY_LABEL = "energy [J]"

#: Energy parts of figs 9/16/24 in the paper's order: (key, curve letter, symbol).
ENERGY_PARTS = [
    ("E", "a", r"$E$"),
    ("Dp", "b", r"$D_p$"),
    ("En", "c", r"$E_n^e$"),
    ("Es", "d", r"$E_s^e$"),
    ("Dn", "e", r"$D_n$"),
]

#: Membrane datasets of a snapshot (see the module docstring).
MEMBRANE_NODES = "membrane_nodes"
MEMBRANE_FACES = "membrane_faces"
MEMBRANE_SIDE = "membrane_side"
FRONT_SIDE = 2  # -y: the side facing the default camera (azim -60 deg)


# --------------------------------------------------------------------------- runs and cases


@functools.lru_cache(maxsize=64)
def _curves(path):
    return style.loading_curves(path)


def curves(path):
    """style.loading_curves of a result, read once per process."""
    return _curves(str(path))


@functools.lru_cache(maxsize=64)
def _scene(path):
    text = results.load_attrs(path).get("scene_yaml", "")
    return yaml.safe_load(text) if text else {}


def scene(path) -> dict:
    """The scene a result was run with (its root attribute ``scene_yaml``)."""
    return _scene(str(path))


def geometry(scene_dict) -> tuple[float, float, float]:
    """(side_m, d_min_m, d_max_m) of a scene dict."""
    sp = scene_dict.get("specimen", {})
    return float(sp.get("side_m", 0.1)), float(sp.get("d_min_m", 0.0025)), float(sp.get("d_max_m", 0.0075))


def paper_geometry(study, case):
    """(side_m, d_min_m, d_max_m) of a case as the study defines it (common + case)."""
    base = yaml.safe_load((STUDIES_DIR / "base_sets.yaml").read_text())
    spec = dict(base["common"]["specimen"])
    cases = yaml.safe_load((STUDIES_DIR / f"{study}.yaml").read_text())["cases"]
    spec.update((cases.get(case) or {}).get("specimen", {}))
    return geometry({"specimen": spec})


def d50(path) -> float:
    """Mean grain diameter of a run: (d_min + d_max)/2 of its linear grading (m)."""
    _, lo, hi = geometry(scene(path))
    return 0.5 * (lo + hi)


def describe(g) -> str:
    side, lo, hi = g
    return f"cube {100 * side:.3g} cm, d {1000 * lo:.3g}-{1000 * hi:.3g} mm"


def legend_below(fig, ax, ncol=2):
    """The legend of ax under the figure (for long entries); returns the
    figure y at which a footnote can go below it."""
    handles, labels = ax.get_legend_handles_labels()
    if not handles:
        return -0.02
    fig.legend(handles, labels, loc="upper center", bbox_to_anchor=(0.5, 0.0), ncol=ncol, fontsize=6, frameon=False)
    rows = -(-len(handles) // ncol)
    return -0.03 - 0.06 * rows


def geometry_note(fig, plotted, y=-0.02):
    """A footnote with the run geometry of each plotted case whose specimen or
    grading differs from the paper's (the smaller scales shrink both).
    plotted: [(letter, study, case, path)]."""
    groups = {}
    for letter, study, case, path in plotted:
        try:
            run, paper = geometry(scene(path)), paper_geometry(study, case)
        except (OSError, KeyError):
            continue
        if not np.allclose(run, paper, rtol=1e-6):
            groups.setdefault((describe(run), describe(paper)), []).append(letter)
    if groups:
        text = "; ".join(f"{', '.join(letters)}: {run} (paper: {paper})" for (run, paper), letters in groups.items())
        fig.text(0.0, y, "runs shrunk at this scale: " + text, fontsize=6, color="0.35", ha="left", va="top", wrap=True)


def finish(fig, study, plotted, legend_ax=None, ncol=2):
    """Lay the figure out, put the legend of `legend_ax` under it (if given;
    see legend_below) and then the geometry note of the plotted cases
    [(letter, case, path)] of `study`; returns fig."""
    fig.tight_layout()
    y = -0.02 if legend_ax is None else legend_below(fig, legend_ax, ncol=ncol)
    geometry_note(fig, [(letter, study, c, p) for letter, c, p in plotted], y=y)
    return fig


def mark_missing(ax, missing):
    """Say which cases the current scale does not run (all of them: style.no_data)."""
    if missing:
        ax.text(
            0.98,
            0.02,
            "not run at this scale: " + ", ".join(missing),
            ha="right",
            va="bottom",
            transform=ax.transAxes,
            fontsize=6,
            color="0.4",
        )


def _found(found, cases, missing):
    """(colour, case, letter, text, path) of each of `cases` [(case, letter, text)]
    that is in `found` {case: path}, in order; the colour is the case's place in
    `cases`. The letters of the others are appended to `missing`."""
    for i, (case, letter, text) in enumerate(cases):
        path = found.get(case)
        if path is None:
            missing.append(letter)
        else:
            yield COLOURS[i % len(COLOURS)], case, letter, text, path


def overlay(axes, found, cases, quantities, label=None):
    """Curves of several cases, one per case, on each of `axes` (one per quantity
    of style.loading_curves: 'sigma1', 'epsv', 'phi' against eps1).

    found: {case: path}; cases: [(case, letter, text)] in the paper's order.
    label(case, path) -> legend text (default "letter: text").
    Returns (plotted [(letter, case, path)], missing letters).
    """
    plotted, missing = [], []
    for colour, case, letter, text, path in _found(found, cases, missing):
        c = curves(path)
        lab = label(case, path) if label else f"{letter}: {text}"
        for ax, q in zip(axes, quantities):
            ax.plot(c["eps1"], c[q], color=colour, lw=0.9, label=lab, gid=case)
        plotted.append((letter, case, path))
    for ax, q in zip(axes, quantities):
        ax.set_xlabel(LABEL["eps1"])
        ax.set_ylabel(LABEL[q])
        if plotted:
            mark_missing(ax, missing)
        else:
            style.no_data(ax)
    return plotted, missing


def series_overlay(ax, found, cases, key, ylabel):
    """One loading-stage series of /series (e.g. 'coordination') per case against eps1 [%]."""
    plotted, missing = [], []
    for colour, case, letter, text, path in _found(found, cases, missing):
        s = style.loading_rows(path)
        ax.plot(100 * s["eps1"], s[key], color=colour, lw=0.9, label=f"{letter}: {text}", gid=case)
        plotted.append((letter, case, path))
    ax.set_xlabel(LABEL["eps1"])
    ax.set_ylabel(ylabel)
    if plotted:
        mark_missing(ax, missing)
        ax.legend()
    else:
        style.no_data(ax)
    return plotted, missing


def panel_title(ax, letter, text=""):
    ax.set_title(f"({letter}) {text}".strip(), fontsize=8)


# --------------------------------------------------------------------------- the paper's numbers


@functools.lru_cache(maxsize=1)
def _paper_rows():
    with (style.REFERENCE_DIR / "paper_numbers.csv").open() as f:
        return list(csv.DictReader(f))


def paper_number(study, case, quantity):
    """The paper's value of a quantity for a case (data-reference/paper_numbers.csv), or None."""
    for row in _paper_rows():
        if row["study"] == study and row["case"] == case and row["quantity"] == quantity and row["set"] != "experiment":
            return float(row["value"])
    return None


def strength(path):
    """(phi_max deg, eps1 at peak %, phi_cr deg, psi_max deg) of a run; None where it cannot be had."""
    s = curves(path)
    e = s["eps1"] / 100
    out = []
    for f in (
        lambda: analysis.peak_friction(e, s["phi"]),
        lambda: (analysis.residual_friction(e, s["phi"]),),
        lambda: analysis.dilatancy_angle(e, s["epsv"] / 100),
    ):
        try:
            out.append(f())
        except (ValueError, IndexError):
            out.append(None)
    (peak, res, dil) = out
    return (
        peak[0] if peak else None,
        100 * peak[1] if peak else None,
        res[0] if res else None,
        dil[0] if dil else None,
    )


def strength_label(study, cases):
    """A legend-text function for overlay(): "letter: text – phi_max, psi of the
    run (paper phi_max, psi)" (the paper's values from paper_numbers.csv)."""

    def label(case, path):
        letter, text = next((lt, t) for c, lt, t in cases if c == case)
        phi, _, _, psi = strength(path)
        ours = f"φmax {phi:.1f}°" if phi is not None else "φmax –"
        ours += f", ψ {psi:.0f}°" if psi is not None else ""
        p_phi, p_psi = (paper_number(study, case, q) for q in ("phi_max", "psi_max"))
        paper = f" (paper {p_phi:g}°, {p_psi:g}°)" if p_phi is not None and p_psi is not None else ""
        return f"{letter}: {text} – {ours}{paper}"

    return label


def paper_lines(ax, study, case, colour, quantities=("phi_max", "phi_cr"), label_prefix=None):
    """Horizontal lines at the paper's phi_max (dashed) and phi_cr (dotted) of a case;
    with label_prefix each line is a legend entry "<prefix>φmax 54°" (in its own colour)."""
    styles = {"phi_max": "--", "phi_cr": ":"}
    names = {"phi_max": "φmax", "phi_cr": "φcr"}
    drawn = []
    for q in quantities:
        v = paper_number(study, case, q)
        if v is not None:
            label = f"{label_prefix}{names.get(q, q)} {v:g}°" if label_prefix is not None else None
            ax.axhline(v, color=colour, ls=styles.get(q, "-."), lw=0.7, gid=f"paper_{q}_{case}", label=label)
            drawn.append(q)
    return drawn


# --------------------------------------------------------------------------- energies


def energies(path, without_moments=False):
    """Energy parts during loading, from the start of loading (J), and eps1 in %.

    E = Ee + Ek + Dp + Dn; Dp the plastic dissipation, En/Es the normal and
    tangential elastic energies, Dn the local-damping dissipation. With
    ``without_moments`` the contact moments' parts (rolling elastic energy
    E_el_roll and rolling plastic dissipation D_plastic_roll) are left out of
    E and Dp (the paper's fig. 24); Dn cannot be split and stays whole.
    """
    s = style.loading_rows(path)

    def d(key):
        return s[key] - s[key][0]

    if without_moments:
        slide = s["D_plastic_slide"] if "D_plastic_slide" in s else s["D_plastic"] - s["D_plastic_roll"]
        dp = slide - slide[0]
        total = d("E_el_normal") + d("E_el_shear") + d("E_kin_trans") + d("E_kin_rot") + dp + d("D_damping")
    else:
        dp = d("D_plastic")
        e = analysis.energy_total(s)
        total = e - e[0]
    return {
        "eps1": 100 * s["eps1"],
        "E": total,
        "Dp": dp,
        "En": d("E_el_normal"),
        "Es": d("E_el_shear"),
        "Dn": d("D_damping"),
    }


def energy_panel(ax, path, without_moments=False):
    """Curves a-e (E, Dp, En^e, Es^e, Dn) of one run."""
    en = energies(path, without_moments)
    for key, letter, symbol in ENERGY_PARTS:
        ax.plot(en["eps1"], en[key], color=style.ENERGY_COLOUR[key], lw=0.9, label=f"{letter}: {symbol}", gid=key)
    ax.set_xlabel(LABEL["eps1"])
    ax.set_ylabel(ENERGY_LABEL)
    ax.legend()


def kinetic_panel(ax, path):
    """Curves a (rotational) and b (translational kinetic energy) of one run."""
    s = style.loading_rows(path)
    rot, trans = style.ENERGY_COLOUR["Ek_rot"], style.ENERGY_COLOUR["Ek_trans"]
    ax.plot(100 * s["eps1"], s["E_kin_rot"], color=rot, lw=0.8, label="a: rotational", gid="E_kin_rot")
    ax.plot(100 * s["eps1"], s["E_kin_trans"], color=trans, lw=0.8, label="b: translational", gid="E_kin_trans")
    ax.set_xlabel(LABEL["eps1"])
    ax.set_ylabel(r"$E_k$ [J]")
    ax.ticklabel_format(axis="y", style="sci", scilimits=(-2, 3))
    ax.legend()


def panel_grid(found, panels, draw, ncols=None, figsize=None, sharey=True):
    """One panel per case (panels: [(case, panel letter, text)]); draw(ax, path)
    fills a panel, a case not run gets style.no_data. The panels share their
    axes (sharey) so that the cases compare at a glance. Returns the figure."""
    n = len(panels)
    ncols = ncols or n
    nrows = int(np.ceil(n / ncols))
    fig, axes = plt.subplots(
        nrows, ncols, figsize=figsize or (7.0, 2.6 * nrows), squeeze=False, sharex=sharey, sharey=sharey
    )
    axes = axes.ravel()
    for ax, (case, letter, text) in zip(axes, panels):
        panel_title(ax, letter, text)
        path = found.get(case)
        if path is None:
            style.no_data(ax)
            ax.set_xlabel(LABEL["eps1"])
        else:
            draw(ax, path)
    for ax in axes[n:]:
        ax.set_visible(False)
    if sharey:
        ylabel = next((a.get_ylabel() for a in axes[:n] if a.get_ylabel()), "")
        for i, ax in enumerate(axes[:n]):
            ax.set_ylabel(ylabel if i % ncols == 0 else "")
    fig.tight_layout()
    return fig


# --------------------------------------------------------------------------- grains and fabric


def grading_curve(radii):
    """Grading curve of a set of spheres: (d_mm, passing by mass %, passing by number %).

    The diameters are sorted; the curve starts at (d_min, 0 %) and each grain
    adds its share, so it ends at (d_max, 100 %). Mass is taken as d³ (one density).
    """
    d = np.sort(2000.0 * np.asarray(radii, dtype=float).reshape(-1))
    mass = d**3
    by_mass = 100.0 * np.concatenate(([0.0], np.cumsum(mass) / mass.sum()))
    by_number = 100.0 * np.arange(d.size + 1) / d.size
    return np.concatenate((d[:1], d)), by_mass, by_number


def void_ratio_std(path):
    """(eps1 %, std of the mid-section void-ratio map) at each snapshot of a run.

    The map is analysis.void_ratio_map (slab of thickness d50 normal to y, cells
    of 5 d50 moved by d50) with the run's d50; its std is
    analysis.void_ratio_map_stats. Snapshots too small for one cell are skipped.
    """
    e, sd = [], []
    dd = d50(path)
    for k, eps in results.list_snapshots(path):
        snap = results.load_snapshot(path, k)
        try:
            _, _, emap = analysis.void_ratio_map(snap["position"], snap["radius"], snap["box_min"], snap["box_max"], dd)
        except ValueError:
            continue
        e.append(100 * eps)
        sd.append(analysis.void_ratio_map_stats(emap)[1])
    return np.asarray(e), np.asarray(sd)


# --------------------------------------------------------------------------- membranes and 3D pictures


def load_membrane(path, k):
    """(nodes N×3, faces M×3 or None, side N or None) of snapshot k, or None without membrane data."""
    with h5py.File(path, "r") as f:
        g = f["snapshots"][str(int(k))]
        if MEMBRANE_NODES not in g:
            return None
        nodes = np.asarray(g[MEMBRANE_NODES][()], dtype=float).reshape(-1, 3)
        faces = np.asarray(g[MEMBRANE_FACES][()], dtype=np.int64).reshape(-1, 3) if MEMBRANE_FACES in g else None
        side = np.asarray(g[MEMBRANE_SIDE][()], dtype=np.int64).reshape(-1) if MEMBRANE_SIDE in g else None
    return nodes, faces, side


def lateral_sides(points, centre):
    """The lateral side (0 -x, 1 +x, 2 -y, 3 +y) of points: the horizontal
    direction in which each lies farthest from the specimen's vertical axis."""
    h = (np.asarray(points, dtype=float) - centre)[:, :2]
    axis = np.argmax(np.abs(h), axis=1)  # 0: x, 1: y
    return 2 * axis + (h[np.arange(len(h)), axis] > 0)


def face_sides(nodes, faces, side, centre):
    """The lateral side of each membrane face: that of its first node if
    membrane_side is given, otherwise that of the face centroid (lateral_sides)."""
    if side is not None:
        return side[faces[:, 0]]
    return lateral_sides(nodes[faces].mean(axis=1), centre)


def camera_direction(elev, azim):
    """Unit vector from the scene towards the camera of mplot3d's view_init(elev, azim)."""
    e, a = np.radians(elev), np.radians(azim)
    return np.array([np.cos(e) * np.cos(a), np.cos(e) * np.sin(a), np.sin(e)])


def draw_specimen(ax, snap, membrane=None, drop_sides=(), elev=20.0, azim=-60.0):
    """A 3D picture of a snapshot: its grains as markers sized by their radius
    and coloured by height (mplot3d draws them far to near), and (if given)
    the membrane triangles facing the camera, without the sides in
    drop_sides. Returns (grain collection, membrane collection or None)."""
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    pos = np.asarray(snap["position"], dtype=float).reshape(-1, 3)
    rad = np.asarray(snap["radius"], dtype=float).reshape(-1)
    lo, hi = np.asarray(snap["box_min"], float), np.asarray(snap["box_max"], float)
    if membrane is not None:
        lo = np.minimum(lo, membrane[0].min(axis=0))
        hi = np.maximum(hi, membrane[0].max(axis=0))
    span = float(np.max(hi - lo))
    centre = 0.5 * (lo + hi)
    ax.computed_zorder = False
    ax.view_init(elev=elev, azim=azim)
    ax.set(
        xlim=(centre[0] - span / 2, centre[0] + span / 2),
        ylim=(centre[1] - span / 2, centre[1] + span / 2),
        zlim=(centre[2] - span / 2, centre[2] + span / 2),
    )
    ax.set_box_aspect((1, 1, 1))
    ax.set_axis_off()
    # marker area in points²: diameter over the plotted span times the axes width in points
    bbox = ax.get_position()
    width_pt = bbox.width * ax.figure.get_figwidth() * 72.0
    size = (2 * rad / (span * 1.7) * width_pt) ** 2
    cam = camera_direction(elev, azim)
    order = np.argsort(pos @ cam)  # far grains first (mplot3d sorts them again when drawing)
    grains = ax.scatter(
        pos[order, 0],
        pos[order, 1],
        pos[order, 2],
        s=size[order],
        c=pos[order, 2],
        cmap="copper",
        vmin=lo[2],
        vmax=hi[2],
        depthshade=False,
        edgecolors="0.15",
        linewidths=0.2,
        zorder=1,
    )
    grains.set_gid("grains")
    membrane_art = None
    if membrane is not None:
        nodes, faces, side = membrane
        if faces is not None and len(faces):
            sides = face_sides(nodes, faces, side, centre)
            tri = nodes[faces]
            normal = np.cross(tri[:, 1] - tri[:, 0], tri[:, 2] - tri[:, 0])
            outward = tri.mean(axis=1) - centre
            outward[:, 2] = 0.0
            normal *= np.sign(np.einsum("ij,ij->i", normal, outward))[:, None]
            keep = (np.einsum("ij,j->i", normal, cam) > 0) & ~np.isin(sides, list(drop_sides))
            membrane_art = Poly3DCollection(
                tri[keep], facecolor="lightsteelblue", edgecolor="0.45", linewidth=0.2, alpha=1.0, zorder=2
            )
            membrane_art.set_gid("membrane")
            ax.add_collection3d(membrane_art)
        else:  # nodes without a triangulation: the membrane spheres as markers
            sides = lateral_sides(nodes, centre) if side is None else side
            keep = ~np.isin(sides, list(drop_sides))
            membrane_art = ax.scatter(*nodes[keep].T, s=4, color="lightsteelblue", depthshade=True, zorder=2)
            membrane_art.set_gid("membrane")
    return grains, membrane_art


def stress_and_volume_figure(paths, study, cases):
    """(A) sigma_1 and (B) epsilon_v against epsilon_1, one curve per case of
    `study` (figures 22 and 23)."""
    found = style.by_case(paths, study)
    fig, ax = plt.subplots(1, 2)
    plotted, _ = overlay(ax, found, cases, ["sigma1", "epsv"])
    panel_title(ax[0], "A")
    panel_title(ax[1], "B")
    if plotted:
        ax[0].legend(fontsize=6, loc="lower right", bbox_to_anchor=(1.0, 0.08))
    return finish(fig, study, plotted)


def case_panels_figure(paths, study, panels, draw):
    """One panel per case of `study`, drawn by `draw(ax, path)` (figures 16, 17)."""
    found = style.by_case(paths, study)
    fig = panel_grid(found, panels, draw)
    geometry_note(fig, [(letter, study, c, found[c]) for c, letter, _ in panels if c in found])
    return fig


def coordination_figure(paths, study, cases):
    """Coordination number against epsilon_1, one curve per case (figures 20, 27)."""
    found = style.by_case(paths, study)
    fig, ax = plt.subplots(figsize=(3.6, 2.8))
    plotted, _ = series_overlay(ax, found, cases, "coordination", "coordination number Z [-]")
    return finish(fig, study, plotted)
