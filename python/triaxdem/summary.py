"""The paper's scalar results of one triaxial result file, on a terminal:
grains, e0 reached (interior and box), the preparation search, phi_max and its
strain, phi_cr (if the run reached 30 %), psi, E, nu, coordination at the
start and end of loading, the worst energy closure and lateral-stress error
(against sigma_c of the scene: before 2026-12-20 against the first loading
row's lateral stress, which the preparation leaves only within its settle
tolerance of sigma_c).

    .venv/bin/python -m triaxdem.summary result.h5
"""

import argparse

import numpy as np
import yaml

from . import analysis, results

START_UP_STRAIN = 0.005  # servo error counted after 0.5 % of strain
DEFAULT_SIGMA_C = 2.0e5  # test.confining_pressure_Pa's default (solver/schema.json)


def confining_pressure(attrs) -> float:
    """sigma_c of a result: test.confining_pressure_Pa of its scene_yaml."""
    scene = yaml.safe_load(attrs.get("scene_yaml", "")) or {}
    return float((scene.get("test") or {}).get("confining_pressure_Pa", DEFAULT_SIGMA_C))


def lateral_stray(series, sigma_c: float):
    """The worst |sigma_lateral - sigma_c| / sigma_c over the loading's rows
    with eps1 > START_UP_STRAIN, each lateral stress (sigma2, sigma3) the mean
    of two opposite walls; None when the loading never got that far."""
    load = series["stage"] == 2
    after = series["eps1"][load] > START_UP_STRAIN
    if not after.any():
        return None
    return max(float(np.abs(series[k][load][after] / sigma_c - 1).max()) for k in ("sigma2", "sigma3"))


def scalars(path) -> dict:
    """The loading's scalars of one result file: phi_max (deg), its eps1,
    phi_cr (deg, None before 30 %), psi (deg, None if undefined), E (MPa),
    nu, the coordination number at the start and end of loading, e0
    (interior, box), the worst energy closure and the lateral stray
    (lateral_stray: against sigma_c of the scene)."""
    a = results.load_attrs(path)
    s = results.load_series(path)
    load = s["stage"] == 2
    e1, ev = s["eps1"][load], s["epsv"][load]
    s3 = 0.5 * (s["sigma2"][load] + s["sigma3"][load])
    phi = analysis.mobilised_friction_angle(s["sigma1"][load], s3)
    phi_max, at = analysis.peak_friction(e1, phi)
    out = {
        "grains": int(a["grain_count"]),
        "e0_interior": float(a["void_ratio_interior_prepared"]),
        "e0_box": float(a["void_ratio_prepared"]),
        "phi_max_deg": float(phi_max),
        "eps1_at_peak": float(at),
        "phi_cr_deg": float(analysis.residual_friction(e1, phi)) if e1.max() >= 0.30 - 1e-9 else None,
        "psi_deg": None,
        "E_MPa": float(analysis.youngs_modulus_loading(e1, s["sigma1"][load], s3) / 1e6),
        "nu": float(analysis.poisson_ratio(e1, ev)),
        "coordination_start": float(s["coordination"][load][0]),
        "coordination_end": float(s["coordination"][load][-1]),
        "energy_closure": float(analysis.energy_closure(s)[load].max()),
        "lateral_stray": None,
        "eps1_reached": float(e1[-1]),
        "steps": int(a["steps"]),
        "wall_time_s": float(a["wall_time_s"]),
    }
    try:
        out["psi_deg"] = float(analysis.dilatancy_angle(e1, ev)[0])
    except ValueError:
        pass
    out["lateral_stray"] = lateral_stray(s, confining_pressure(a))
    return out


def membrane_correction(path):
    """With membranes (a /series column membrane_hoop_stress): the membrane
    correction. The solver's sigma2 and sigma3 are then the cell pressure
    plus the rings' hoop stress, the lateral stress acting on the grains (the
    figures and the scorecard use it); here phi_max and phi_cr also with
    sigma3 the cell pressure alone (uncorrected, as a lab would read its cell
    gauge), and the hoop stress at the peak and at the end, Pa. None
    without membranes."""
    s = results.load_series(path)
    if "membrane_hoop_stress" not in s:
        return None
    load = s["stage"] == 2
    e1, hoop = s["eps1"][load], s["membrane_hoop_stress"][load]
    s3 = 0.5 * (s["sigma2"][load] + s["sigma3"][load])
    out = {}
    for name, lateral in (("corrected", s3), ("uncorrected", s3 - hoop)):
        phi = analysis.mobilised_friction_angle(s["sigma1"][load], lateral)
        phi_max, at = analysis.peak_friction(e1, phi)
        out[f"phi_max_{name}_deg"] = float(phi_max)
        cr = analysis.residual_friction(e1, phi) if e1.max() >= 0.30 - 1e-9 else None
        out[f"phi_cr_{name}_deg"] = None if cr is None else float(cr)
        if name == "corrected":
            out["hoop_at_peak_Pa"] = float(hoop[np.argmin(np.abs(e1 - at))])
    out["hoop_end_Pa"] = float(hoop[-1])
    out["cell_pressure_Pa"] = confining_pressure(results.load_attrs(path))
    return out


def summary(path) -> str:
    a = results.load_attrs(path)
    v = scalars(path)
    lines = [
        f"grains {v['grains']} (spheres {int(a.get('sphere_count', a['grain_count']))}), "
        f"e0 interior {v['e0_interior']:.4f}, box {v['e0_box']:.4f}, "
        f"mu_prep {a['preparation_friction_deg']:.3f} deg"
    ]
    mu = np.atleast_1d(a.get("preparation_search_friction_deg", []))
    if mu.size:
        e = np.atleast_1d(a["preparation_search_void_ratio"])
        lines.append("search trials " + ", ".join(f"{m:.3f} deg -> {x:.4f}" for m, x in zip(mu, e)))
    lines.append(f"phi_max {v['phi_max_deg']:.2f} deg at eps1 {100 * v['eps1_at_peak']:.2f} %")
    if v["phi_cr_deg"] is not None:
        lines.append(f"phi_cr {v['phi_cr_deg']:.2f} deg")
    if v["psi_deg"] is not None:
        lines.append(f"psi {v['psi_deg']:.2f} deg")
    lines.append(f"E {v['E_MPa']:.1f} MPa, nu {v['nu']:.3f}")
    lines.append(f"coordination {v['coordination_start']:.2f} -> {v['coordination_end']:.2f}")
    m = membrane_correction(path)
    if m is not None:
        cr = lambda k: "-" if m[k] is None else f"{m[k]:.2f}"  # noqa: E731
        lines.append(
            f"membranes: sigma3 = cell pressure + hoop stress ({m['hoop_at_peak_Pa'] / 1e3:.2f} kPa at the peak, "
            f"{m['hoop_end_Pa'] / 1e3:.2f} at the end); phi_max {m['phi_max_corrected_deg']:.2f} deg, phi_cr "
            f"{cr('phi_cr_corrected_deg')} with it (above), {m['phi_max_uncorrected_deg']:.2f} and "
            f"{cr('phi_cr_uncorrected_deg')} with sigma3 the cell pressure alone (uncorrected)"
        )
    lines.append(f"energy closure max {v['energy_closure']:.2e}")
    if v["lateral_stray"] is not None:
        stray, start = 100 * v["lateral_stray"], 100 * START_UP_STRAIN
        lines.append(f"lateral stress within {stray:.3f} % of sigma_c after {start:.1f} % strain")
    lines.append(f"steps {v['steps']}, wall {v['wall_time_s']:.0f} s, eps1 reached {100 * v['eps1_reached']:.1f} %")
    return "\n".join(lines)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("results", nargs="+")
    for path in p.parse_args(argv).results:
        print(f"{path}:\n{summary(path)}\n")


if __name__ == "__main__":
    main()
