"""Run time against error of the numerics (the `convergence` target).

Every case of studies/convergence.yaml loads the same prepared specimen with
other loading-stage numerics (time-step safety factor, loading speed, density
scaling). Each is compared with the study's reference (the tightest setting):
errors in phi_max, psi_max, phi_cr, E, the RMS error of the sigma1/sigma3 and
epsv curves over the common strain range, and the energy closure; against the
cost of its loading stage in time steps (every case has the same grains, so a
step costs the same in each; steps are exact where the wall time of a run on a
shared machine is not). Left: |error in phi_max| and right: RMS error of
epsv, each against the steps, the Pareto front drawn through the cases no
other case beats on both cost and error. A CSV beside the PNG lists every
number (with the inertial number, the speed-up over the reference in steps,
and the measured wall time of each case)."""

import argparse
import csv
from pathlib import Path

import numpy as np
import yaml

import style
from style import analysis, plt, results

COLUMNS = [
    "case",
    "safety_factor",
    "speed_mm_s",
    "density_scaling",
    "inertial_number",
    "loading_steps",
    "speedup",
    "wall_time_s",
    "phi_max",
    "d_phi_max",
    "psi_max",
    "d_psi_max",
    "phi_cr",
    "d_phi_cr",
    "E_MPa",
    "dE_percent",
    "rms_stress_ratio",
    "rms_epsv_percent",
    "energy_closure",
]


def case_row(path):
    """The numerics and the scalar results of one run."""
    attrs = results.load_attrs(path)
    scene = yaml.safe_load(attrs["scene_yaml"]) or {}
    load = scene.get("loading", {})
    s = style.loading_rows(path)
    sigma3 = 0.5 * (s["sigma2"] + s["sigma3"])
    phi = analysis.mobilised_friction_angle(s["sigma1"], sigma3)
    row = {
        "case": style.study_case(path)[1],
        "safety_factor": load.get("time_step_safety_factor", 0)
        or scene.get("numerics", {}).get("time_step_safety_factor", 0.3),
        "speed_mm_s": 1000 * load.get("speed_m_s", 0.01),
        "density_scaling": load.get("density_scaling", 1),
        "inertial_number": attrs.get("inertial_number", np.nan),
        "loading_steps": int(s["step"][-1] - s["step"][0]),
        "wall_time_s": attrs["wall_time_s"],
        "phi_max": analysis.peak_friction(s["eps1"], phi)[0],
        "E_MPa": analysis.youngs_modulus_loading(s["eps1"], s["sigma1"], sigma3) / 1e6,
        "energy_closure": float(np.nanmax(np.abs(analysis.energy_closure(s)))),
    }
    try:
        row["psi_max"] = analysis.dilatancy_angle(s["eps1"], s["epsv"])[0]
    except ValueError:
        row["psi_max"] = np.nan
    try:
        row["phi_cr"] = analysis.residual_friction(s["eps1"], phi)
    except ValueError:
        row["phi_cr"] = np.nan
    return row, s


def curve_rms(s, ref, key_of):
    """RMS difference of a curve against the reference's, on the reference's
    strain samples within the strain range both runs reached."""
    top = min(s["eps1"].max(), ref["eps1"].max())
    grid = ref["eps1"][ref["eps1"] <= top]
    ours = np.interp(grid, s["eps1"], key_of(s))
    theirs = key_of(ref)[: len(grid)]
    return float(np.sqrt(np.mean((ours - theirs) ** 2)))


def stress_ratio(s):
    return s["sigma1"] / (0.5 * (s["sigma2"] + s["sigma3"]))


def table(paths, reference):
    rows, series = {}, {}
    for p in paths:
        row, s = case_row(p)
        rows[row["case"]], series[row["case"]] = row, s
    if reference not in rows:
        raise SystemExit(f"convergence_pareto: the reference case '{reference}' is not among the results")
    ref, ref_s = rows[reference], series[reference]
    for case, row in rows.items():
        s = series[case]
        row["d_phi_max"] = row["phi_max"] - ref["phi_max"]
        row["d_psi_max"] = row["psi_max"] - ref["psi_max"]
        row["d_phi_cr"] = row["phi_cr"] - ref["phi_cr"]
        row["dE_percent"] = 100 * (row["E_MPa"] / ref["E_MPa"] - 1)
        row["rms_stress_ratio"] = curve_rms(s, ref_s, stress_ratio)
        row["rms_epsv_percent"] = 100 * curve_rms(s, ref_s, lambda x: x["epsv"])
        row["speedup"] = ref["loading_steps"] / row["loading_steps"]
    return [rows[c] for c in sorted(rows, key=lambda c: rows[c]["loading_steps"])]


def pareto_front(times, errors):
    """Indices of the cases no other case beats on both cost and error, by cost."""
    order = np.argsort(times)
    front, best = [], np.inf
    for i in order:
        if errors[i] < best:
            front.append(i)
            best = errors[i]
    return front


def make_figure(paths, reference):
    rows = table(paths, reference)
    fig, axes = plt.subplots(1, 2)
    t = np.array([r["loading_steps"] for r in rows], dtype=float)
    for ax, key, label in (
        (axes[0], "d_phi_max", r"$|\Delta\phi_{max}|$ [deg]"),
        (axes[1], "rms_epsv_percent", r"RMS error of $\varepsilon_v$ [%]"),
    ):
        err = np.abs(np.array([r[key] for r in rows], dtype=float))
        others = [i for i, r in enumerate(rows) if r["case"] != reference]
        ax.scatter(t[others], err[others], s=12, gid=f"cases_{key}")
        for i in others:
            ax.annotate(rows[i]["case"], (t[i], err[i]), fontsize=5, xytext=(2, 2), textcoords="offset points")
        front = [i for i in pareto_front(t[others], err[others])]
        ax.plot(t[others][front], err[others][front], "k--", lw=0.8, label="Pareto front", gid=f"front_{key}")
        ax.set_xscale("log")
        ax.set_xlabel("time steps of the loading")
        ax.set_ylabel(label)
        ax.legend()
    fig.suptitle(f"errors against the reference {reference}")
    return fig, rows


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("results", nargs="+")
    p.add_argument("--reference", required=True, help="case every other case is compared with")
    p.add_argument("-o", "--output", required=True, help="PNG path (a PDF and a CSV are written beside it)")
    a = p.parse_args(argv)
    fig, rows = make_figure(a.results, a.reference)
    style.save(fig, a.output)
    out = Path(a.output).with_suffix(".csv")
    tmp = out.with_suffix(".csv.tmp")
    with open(tmp, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=COLUMNS)
        w.writeheader()
        for r in rows:
            w.writerow({k: (f"{r[k]:.6g}" if isinstance(r[k], float) else r[k]) for k in COLUMNS})
    tmp.replace(out)


if __name__ == "__main__":
    main()
