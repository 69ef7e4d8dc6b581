"""Whole runs of one scene under several solver settings that must not change
the result (Verlet skin, threads), timed in one go, with the ratio of each
against the first and a check that every series is bit for bit the same.

    .venv/bin/python bench/whole_run.py SCENE.yaml [--skins 0.5 0.25 0.1] [--threads 1 2]

Each variant is a full `triax run` (preparation, loading, output) of SCENE with
`numerics.skin_fraction` (fraction of the smallest radius) and `--threads` set;
its particle-steps per second come from the result file (spheres x steps /
wall time), so neighbour-list rebuilds during a real loading are counted,
which a bench of the step on a static packing cannot show."""

import argparse
import subprocess
import sys
import tempfile
from pathlib import Path

import h5py
import numpy as np
import yaml

REPO = Path(__file__).resolve().parents[1]


def run(triax, scene, skin, threads, work):
    data = yaml.safe_load(Path(scene).read_text())
    data.setdefault("numerics", {})["skin_fraction"] = skin
    data.setdefault("output", {})["checkpoint_interval_s"] = 0
    name = f"skin{skin}_t{threads}"
    variant = work / f"{name}.yaml"
    variant.write_text(yaml.safe_dump(data))
    out = work / f"{name}.h5"
    r = subprocess.run(
        [triax, "run", str(variant), "-o", str(out), "--threads", str(threads), "-q", "--no-resume"],
        capture_output=True,
        text=True,
    )
    if r.returncode != 0:
        sys.exit(f"whole_run: {name} failed: {r.stderr.strip()}")
    with h5py.File(out, "r") as f:
        a = f.attrs
        series = {k: f["series"][k][()] for k in f["series"]}
        return {
            "name": name,
            "skin": skin,
            "threads": threads,
            "steps": int(a["steps"]),
            "spheres": int(a["sphere_count"]),
            "wall_s": float(a["wall_time_s"]),
            "series": series,
        }


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("scene")
    p.add_argument("--skins", type=float, nargs="+", default=[0.5, 0.25, 0.1])
    p.add_argument("--threads", type=int, nargs="+", default=[1, 2])
    p.add_argument("--triax", default=str(REPO / "build" / "solver" / "triax"))
    a = p.parse_args(argv)
    with tempfile.TemporaryDirectory() as tmp:
        rows = [run(a.triax, a.scene, s, t, Path(tmp)) for t in a.threads for s in a.skins]
    first = rows[0]
    print(f"{'variant':14} {'steps':>9} {'wall [s]':>9} {'particle-steps/s':>17} {'ratio':>6}  same result")
    for r in rows:
        same = all(np.array_equal(first["series"][k], r["series"][k]) for k in first["series"])
        rate = r["spheres"] * r["steps"] / r["wall_s"]
        print(
            f"{r['name']:14} {r['steps']:9d} {r['wall_s']:9.2f} {rate:17.4g} {first['wall_s'] / r['wall_s']:6.2f}  "
            f"{'yes' if same else 'NO'}"
        )


if __name__ == "__main__":
    main()
