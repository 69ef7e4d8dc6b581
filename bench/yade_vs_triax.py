"""triax against YADE on the same SM specimen, in one go, one thread each.

    .venv/bin/python bench/yade_vs_triax.py [--workdir bench_run] [--steps 1000]

1. triax: build/bench/triax_bench DenseStep/5000/1 (Google Benchmark) on the
   dense SM packing it prepares and caches (bench_packing_spheres_5000.h5);
2. the same packing (positions, velocities, radii, walls, time step, friction)
   exported to an .npz and stepped by YADE (bench/yade_sm_step.py, Debian's
   `yade` package: TRIAX_WITH_YADE=1 scripts/bootstrap.sh) with the paper's law;
3. both throughputs in particle-steps per second, and their ratio.
Differences that remain (stated, both favour YADE): YADE starts without the
contact history and does no energy bookkeeping; triax tracks every energy term
and keeps its six walls servo-controlled."""

import argparse
import json
import shutil
import subprocess
import sys
from pathlib import Path

import h5py
import numpy as np

REPO = Path(__file__).resolve().parents[1]


def triax_throughput(bench, workdir, threads):
    r = subprocess.run(
        [str(bench), f"--benchmark_filter=^DenseStep/5000/{threads}/", "--benchmark_format=json"],
        cwd=workdir,
        capture_output=True,
        text=True,
        check=True,
    )
    b = json.loads(r.stdout)["benchmarks"][0]
    return {
        "code": "triax",
        "spheres": int(b["spheres"]),
        "contacts": int(b["contacts"]),
        "particle_steps_per_s": b["particle_steps_per_s"],
        "seconds_per_step": b["real_time"] * 1e-6,
    }


def export_packing(state_file, npz):
    with h5py.File(state_file, "r") as f:
        st = f["state"]
        walls = st["walls"][()].reshape(6, 6)[:, 0]  # x_min, x_max, y_min, y_max, z_min, z_max
        material = [3.0e8, 0.3, float(st.attrs["friction_angle_deg"]), 0.7, 0.4, 2600.0, 0.08]
        np.savez(
            npz,
            position=st["position"][()],
            radius=st["radius"][()],
            velocity=st["velocity"][()],
            angular_velocity=st["angular_velocity"][()],
            wall_min=walls[0::2],
            wall_max=walls[1::2],
            time_step=float(st.attrs["time_step"]),
            material=np.array(material),
        )


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--workdir", default="bench_run", help="where the packing is cached (created)")
    p.add_argument("--steps", type=int, default=1000, help="YADE steps timed (after 200 to settle)")
    p.add_argument("--bench", default=str(REPO / "build" / "bench" / "triax_bench"))
    a = p.parse_args(argv)
    if shutil.which("yade") is None:
        sys.exit("yade_vs_triax: YADE is not installed (TRIAX_WITH_YADE=1 scripts/bootstrap.sh installs Debian's yade)")
    work = Path(a.workdir)
    work.mkdir(parents=True, exist_ok=True)
    ours = triax_throughput(Path(a.bench).resolve(), work, 1)
    npz = work / "packing_for_yade.npz"
    export_packing(work / "bench_packing_spheres_5000.h5", npz)
    r = subprocess.run(
        ["yade", "-j1", "-n", "-x", str(REPO / "bench" / "yade_sm_step.py"), str(npz), str(a.steps)],
        capture_output=True,
        text=True,
    )
    lines = [ln for ln in r.stdout.splitlines() if ln.startswith("{")]
    if r.returncode != 0 or not lines:
        sys.exit(f"yade_vs_triax: YADE failed ({r.returncode}): {r.stderr.strip().splitlines()[-1:]}")
    theirs = json.loads(lines[-1])
    print(f"{'code':6} {'spheres':>8} {'contacts':>9} {'particle-steps/s':>17}")
    for row in (theirs, ours):
        print(f"{row['code']:6} {row['spheres']:8d} {row['contacts']:9d} {row['particle_steps_per_s']:17.4g}")
    print(f"ratio triax / YADE (1 thread each): {ours['particle_steps_per_s'] / theirs['particle_steps_per_s']:.2f}")


if __name__ == "__main__":
    main()
