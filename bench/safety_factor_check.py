"""The time step's safety factor on the `fast` scale: one specimen per seed,
loaded at two safety factors, side by side (docs/benchmarks.md, "The time
step's default").

    .venv/bin/python bench/safety_factor_check.py [--study grain_range] [--case base]
        [--seeds 1 2 3] [--factors 0.3 0.8] [--workdir bench_safety]

For each seed: the case's `fast` scene (workflow/scripts/make_scene.py) with
that seed, prepared once at the last factor, then loaded from that specimen at
each factor (loading.time_step_safety_factor); prints the loading's steps,
phi_max, E, psi, phi_cr and the energy closure, and each difference from the
first factor. Runs resume: finished files are kept in the workdir.
"""

import argparse
import subprocess
import sys
from pathlib import Path

import numpy as np
import yaml

from triaxdem import analysis, results

REPO = Path(__file__).resolve().parents[1]


def metrics(path):
    a, s = results.load_attrs(path), results.load_loading(path)
    s3 = 0.5 * (s["sigma2"] + s["sigma3"])
    phi = analysis.mobilised_friction_angle(s["sigma1"], s3)
    return {
        "steps": int(a.get("loading_steps", a["steps"])),
        "phi_max": analysis.peak_friction(s["eps1"], phi)[0],
        "E_MPa": analysis.youngs_modulus_loading(s["eps1"], s["sigma1"], s3) / 1e6,
        "psi": analysis.dilatancy_angle(s["eps1"], s["epsv"])[0],
        "phi_cr": analysis.residual_friction(s["eps1"], phi),
        "closure": float(np.nanmax(analysis.energy_closure(s))),
    }


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--study", default="grain_range")
    p.add_argument("--case", default="base")
    p.add_argument("--seeds", type=int, nargs="+", default=[1, 2, 3])
    p.add_argument("--factors", type=float, nargs=2, default=[0.3, 0.8])
    p.add_argument("--workdir", type=Path, default=Path("bench_safety"))
    p.add_argument("--triax", default=str(REPO / "build" / "solver" / "triax"))
    args = p.parse_args(argv)
    args.workdir.mkdir(parents=True, exist_ok=True)
    base = args.workdir / "base.yaml"
    subprocess.run(
        [sys.executable, str(REPO / "workflow/scripts/make_scene.py"), args.study, args.case, "fast", "-o", str(base)],
        check=True,
    )
    scene = yaml.safe_load(base.read_text())
    print(f"| seed | factor | loading steps | phi_max | E (MPa) | psi | phi_cr | closure |\n|{'---|' * 8}")
    for seed in args.seeds:
        runs = {}
        prep = {
            **scene,
            "seed": seed,
            "numerics": {**scene.get("numerics", {}), "time_step_safety_factor": args.factors[1]},
        }
        for f in args.factors:
            s = {**prep, "loading": {**prep["loading"], "time_step_safety_factor": f}}
            path = args.workdir / f"seed{seed}_load{f}.yaml"
            path.write_text(yaml.safe_dump(s))
            runs[f] = path
        specimen = args.workdir / f"seed{seed}_specimen.h5"
        if not specimen.exists():
            subprocess.run([args.triax, "prepare", str(runs[args.factors[1]]), "-o", str(specimen), "-q"], check=True)
        first = None
        for f, path in runs.items():
            out = path.with_suffix(".h5")
            if not out.exists():
                subprocess.run(
                    [args.triax, "run", str(path), "--specimen", str(specimen), "-o", str(out), "-q"], check=True
                )
            m = metrics(out)
            d = (
                ""
                if first is None
                else " ("
                + ", ".join(f"{k} {m[k] - first[k]:+.2f}" for k in ("phi_max", "E_MPa", "psi", "phi_cr"))
                + ")"
            )
            first = first or m
            print(
                f"| {seed} | {f} | {m['steps']} | {m['phi_max']:.2f} | {m['E_MPa']:.2f} | {m['psi']:.2f} | "
                f"{m['phi_cr']:.2f} | {m['closure']:.1e} |{d}"
            )


if __name__ == "__main__":
    main()
