"""The arbiter (issue [fidelity]): one dense C6 specimen loaded by triax and by
YADE's own triaxial controller, at the same confining stress, strain rate,
masses (inertial number), time step, Cundall damping and contact law; psi,
phi_max, phi_cr, E from both by the scorecard's own functions.

    .venv/bin/python bench/yade_arbiter.py setup   --workdir W [--triax T] [--case void_ratio/dense] [--scale fast]
    nice -n 10 .venv/bin/python bench/yade_arbiter.py yade --workdir W   (long: YADE, one thread, progress on stdout)
    .venv/bin/python bench/yade_arbiter.py compare --workdir W [--csv C.csv] [--also LABEL=R.h5]

setup: the case's scene as the workflow composes it (workflow/scripts/make_scene.py),
its specimen (`triax prepare`, kept in W), the triax loading of that specimen
under `loading.control: strain_rate` at the rate the workflow's platen speed
has at the start (YADE's controller holds a true strain rate), written every
0.01 % of strain, and the specimen exported for YADE (W/specimen.npz: member
spheres, the clusters' union masses and inertias at the loading's density
scaling, velocities, walls, the loading's time step).
yade: bench/yade_arbiter_run.py under YADE (W/yade.csv, rows as they come).
compare: YADE's rows written as a result file of the solver's layout
(W/yade.h5) and both files measured by triaxdem.scorecard.measure, the
scorecard's definitions (logarithmic strains); YADE's run may have stopped
early: a quantity it has not reached is reported as not measurable.

Differences that remain, stated: YADE starts without triax's contact history
(shear forces at the end of the preparation), so it first holds the specimen
under sigma_c on all six walls (`hold_steps`); its strain-rate control ramps
the platen speed up over a few hundred steps (strainDamping 0.99), triax's
starts at full rate.
"""

import argparse
import csv
import math
import shutil
import subprocess
import sys
from pathlib import Path

import h5py
import numpy as np
import yaml

from triaxdem import results, scorecard

REPO = Path(__file__).resolve().parents[1]
SHAPES = REPO / "solver" / "shapes" / "cluster_shapes.yaml"
ROW_STRAIN = 1e-4  # both codes write a row every 0.01 % of axial strain
HOLD_STEPS = 3000
QUANTITIES = (
    ("youngs_modulus", "E MPa (0–0.7 %)"),
    ("poisson_ratio", "ν"),
    ("phi_max", "φmax °"),
    ("eps1_at_peak", "ε1 at peak %"),
    ("psi_max", "ψ °"),
    ("phi_cr", "φcr ° (25–30 %)"),
)


def quat_matrix(q):
    """Rotation matrices of (w, x, y, z) quaternions (normalised here), shape (n, 3, 3)."""
    q = np.asarray(q, dtype=float)
    q = q / np.linalg.norm(q, axis=-1, keepdims=True)
    w, x, y, z = q[..., 0], q[..., 1], q[..., 2], q[..., 3]
    return np.stack(
        [
            np.stack([1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)], -1),
            np.stack([2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)], -1),
            np.stack([2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)], -1),
        ],
        -2,
    )


def shape_library(path=SHAPES):
    """The solver's cluster shapes in the order of its library (the index a
    state file's cluster_shape holds)."""
    lib = yaml.safe_load(Path(path).read_text())["shapes"]
    return [dict(name=k, **v) for k, v in lib.items()]


def read_clusters(state_file, density_kg_m3, shapes=None):
    """The clusters of a triax state file, each with its union mass and
    principal inertia at `density_kg_m3` (from the shape library: volume d^3,
    inertia_per_volume d^2), its member offsets in its body frame, and its
    angular velocity (R I^-1 R^T L).

    Raises ValueError naming the file and the cluster where the members the
    file holds do not sit where the library's shape, the cluster's position,
    orientation and diameter put them (a file of another library)."""
    shapes = shapes or shape_library()
    with h5py.File(state_file, "r") as f:
        st = f["state"]
        owner = st["owner"][()].ravel().astype(int)
        pos, rad = st["position"][()], st["radius"][()]
        kind = st["cluster_shape"][()].ravel().astype(int)
        d = st["cluster_diameter"][()]
        com, q = st["cluster_position"][()], st["cluster_orientation"][()]
        vel, ang_mom = st["cluster_velocity"][()], st["cluster_angular_momentum"][()]
    if np.any(owner < 0):
        raise ValueError(f"{state_file}: {int(np.sum(owner < 0))} spheres belong to no cluster (a sphere specimen)")
    R = quat_matrix(q)
    n = len(d)
    mass = np.empty(n)
    inertia = np.empty((n, 3))
    for c in range(n):
        s = shapes[kind[c]]
        vol = s["volume"] * d[c] ** 3
        mass[c] = density_kg_m3 * vol
        inertia[c] = mass[c] * np.asarray(s["inertia_per_volume"]) * d[c] ** 2
    # the members in each cluster's body frame, (R^T (x - com) / d, r / d):
    # one rigid set per shape (the same for every cluster of it), and a
    # rotation of the library's (the solver lays the library's members on the
    # principal axes it computes; for C6 they are degenerate, so only the
    # rotation-invariant Gram matrix of the offsets is compared)
    members = [[] for _ in range(n)]
    for i, c in enumerate(owner):
        members[c].append(i)
    body = {}
    err = 0.0
    for c in range(n):
        s = shapes[kind[c]]
        idx = members[c]
        if len(idx) != len(s["spheres"]):
            raise ValueError(f"{state_file}: cluster {c} has {len(idx)} spheres, shape {s['name']} {len(s['spheres'])}")
        local = np.column_stack([(pos[idx] - com[c]) @ R[c] / d[c], rad[idx] / d[c]])
        if kind[c] not in body:
            lib = np.asarray(s["spheres"], dtype=float)
            gram = lambda m: m[:, :3] @ m[:, :3].T  # noqa: E731
            e = max(np.max(np.abs(gram(local) - gram(lib))), np.max(np.abs(local[:, 3] - lib[:, 3])))
            if e > 2e-6:  # the library's six decimals
                raise ValueError(f"{state_file}: cluster {c} is not the library's shape {s['name']} ({e:.2g} d off)")
            body[kind[c]] = local
        e = float(np.max(np.abs(local - body[kind[c]])))
        if e > 1e-9:
            raise ValueError(
                f"{state_file}: cluster {c} (shape {s['name']}): its members lie {e:.2g} d off the rigid shape"
            )
        err = max(err, e)
    # angular velocity: omega = R I^-1 R^T L
    omega = np.einsum("nij,nj->ni", R, np.einsum("nji,nj->ni", R, ang_mom) / inertia)
    return dict(
        owner=owner,
        position=pos,
        radius=rad,
        shape=kind,
        diameter=d,
        centre_of_mass=com,
        rotation=R,
        mass=mass,
        inertia=inertia,
        velocity=vel,
        angular_velocity=omega,
        placement_error=err,
    )


def export(state_file, scene, time_step, npz, target_strain=None, shapes=None):
    """The specimen of `state_file` and the loading of `scene` for bench/yade_arbiter_run.py."""
    mat = scene["material"]
    load = scene.get("loading", {})
    f_load = float(load.get("density_scaling", 1.0))
    f_prep = float(scene.get("preparation", {}).get("density_scaling", 1.0))
    c = read_clusters(state_file, float(mat["density_kg_m3"]) * f_load, shapes)
    aniso = np.ptp(c["inertia"], axis=1) / c["inertia"].mean(axis=1)
    if aniso.max() > 1e-3:
        # YADE keeps a clump's inertia in its own principal frame (of the
        # member spheres, overlaps counted twice); only an isotropic one can
        # be set without that frame
        raise ValueError(
            f"{state_file}: cluster {int(np.argmax(aniso))}: the export takes isotropic clusters (C6) only"
        )
    with h5py.File(state_file, "r") as f:
        walls = f["state"]["walls"][()].reshape(6, 6)[:, 0]
    np.savez(
        npz,
        position=c["position"],
        radius=c["radius"],
        owner=c["owner"],
        cluster_mass=c["mass"],
        cluster_inertia=c["inertia"],
        cluster_velocity=c["velocity"],
        cluster_angular_velocity=c["angular_velocity"],
        velocity_scale=math.sqrt(f_prep / f_load),  # as triax's loading.density_scaling: no kinetic energy appears
        wall_min=walls[0::2],
        wall_max=walls[1::2],
        time_step=float(time_step),
        material=np.array(
            [
                mat["contact_modulus_Pa"],
                mat["stiffness_ratio"],
                mat["friction_angle_deg"],
                mat["density_kg_m3"] * f_load,
            ]
        ),
        wall_friction_deg=float(scene.get("walls", {}).get("lateral_friction_deg", 0.0)),
        local_damping=float(scene.get("numerics", {}).get("local_damping", 0.08)),
        confining_pressure_Pa=float(scene["test"]["confining_pressure_Pa"]),
        strain_rate_per_s=float(load["strain_rate_per_s"]),
        target_strain=float(target_strain if target_strain is not None else load.get("target_strain", 0.3)),
        row_strain=ROW_STRAIN,
        hold_steps=HOLD_STEPS,
        max_wall_speed_m_s=1.0,  # the controller's default
        record_every_steps=10,
    )
    return c


def run(cmd, log):
    with open(log, "w") as fh:
        r = subprocess.run([str(x) for x in cmd], stdout=fh, stderr=subprocess.STDOUT)
    if r.returncode != 0:
        sys.exit(f"yade_arbiter: {cmd[0]} failed ({r.returncode}), see {log}")


def setup(a):
    w = a.workdir
    w.mkdir(parents=True, exist_ok=True)
    study, case = a.case.split("/")
    composed = w / "scene.composed.yaml"
    if not composed.exists():
        subprocess.run(
            [sys.executable, REPO / "workflow" / "scripts" / "make_scene.py", study, case, a.scale, "-o", composed],
            check=True,
        )
    scene = yaml.safe_load(composed.read_text())
    spec = w / "specimen.h5"
    if not spec.exists():
        print(f"prepare {spec}", flush=True)
        run([a.triax, "prepare", composed, "-o", spec, "--threads", "1"], w / "prepare.log")
    # the same loading at a true strain rate (YADE's controller): the rate of the
    # workflow's platen speed at the start, the workflow's masses and damping
    loading = dict(scene.get("loading", {}))
    rate = float(loading.pop("speed_m_s", 0.01)) / float(scene["specimen"]["side_m"])
    loading.update(control="strain_rate", strain_rate_per_s=round(rate, 9))
    scene["loading"] = loading
    scene["output"] = dict(scene.get("output", {}), interval_strain=ROW_STRAIN)
    scene_file = w / "scene.yaml"
    scene_file.write_text(yaml.safe_dump(scene, sort_keys=False))
    out = w / "triax.h5"
    if not out.exists():
        print(f"triax run {out}", flush=True)
        run([a.triax, "run", scene_file, "--specimen", spec, "-o", out, "--threads", "1", "-q"], w / "triax.log")
    dt = results.load_attrs(out)["time_step_s"]
    c = export(spec, scene, dt, w / "specimen.npz")
    print(
        f"exported {len(c['mass'])} clusters, {len(c['radius'])} spheres, dt {dt:.4g} s, "
        f"placement within {c['placement_error']:.1e} d: {w / 'specimen.npz'}"
    )


def yade(a):
    if shutil.which("yade") is None:
        sys.exit("yade_arbiter: YADE is not installed (TRIAX_WITH_YADE=1 scripts/bootstrap.sh installs Debian's yade)")
    w = a.workdir
    cmd = ["yade", "-j1", "-n", "-x", REPO / "bench" / "yade_arbiter_run.py", w / "specimen.npz", w / "yade.csv"]
    sys.exit(subprocess.run([str(x) for x in cmd]).returncode)


def yade_result(csv_file, h5_file, scene_yaml=""):
    """YADE's rows as a result file of the solver's layout (/series, stage 2),
    so that the scorecard measures both codes with the same functions."""
    rows = list(csv.DictReader(open(csv_file)))
    if len(rows) < 2:
        raise ValueError(f"{csv_file}: fewer than two rows (YADE has not started the loading)")
    cols = {
        k: np.array([float(r[k]) for r in rows]) for k in ("step", "time", "eps1", "epsv", "sigma1", "sigma2", "sigma3")
    }
    z = np.array([float(r["coordination"]) if r["coordination"] else np.nan for r in rows])
    ok = ~np.isnan(z)
    cols["coordination"] = np.interp(cols["eps1"], cols["eps1"][ok], z[ok]) if ok.any() else z
    cols["stage"] = np.full(len(rows), 2.0)
    with h5py.File(h5_file, "w") as f:
        f.attrs["code"] = "yade"
        f.attrs["scene_yaml"] = scene_yaml
        g = f.create_group("series")
        for k, v in cols.items():
            g.create_dataset(k, data=v)
    return cols


def measure_all(path):
    out = {}
    for q, _ in QUANTITIES:
        try:
            out[q] = scorecard.measure(q, path)
        except scorecard.NotMeasurable as why:
            out[q] = None
            out[q + "_why"] = str(why)
    s = results.load_loading(path)
    out["eps1_reached"] = float(np.max(s["eps1"]))
    z = s.get("coordination")
    out["coordination_start"] = float(z[0]) if z is not None else None
    return out


def compare(a):
    w = a.workdir
    scene_yaml = (w / "scene.yaml").read_text()
    yade_result(w / "yade.csv", w / "yade.h5", scene_yaml)
    both = {"triax": measure_all(w / "triax.h5"), "yade": measure_all(w / "yade.h5")}
    for extra in a.also:  # LABEL=RESULT.h5: more rows for the table (not the curves)
        label, _, path = extra.partition("=")
        both[label] = measure_all(path)
    # triax over the strain YADE reached, for the quantities a stopped run has
    reach = both["yade"]["eps1_reached"]
    head = "| code | ε1 reached % | Z at start | " + " | ".join(t for _, t in QUANTITIES) + " |"
    lines = [head, "|" + "---|" * (3 + len(QUANTITIES))]
    table = []
    for code, m in both.items():
        cells = [code, f"{100 * m['eps1_reached']:.1f}", f"{m['coordination_start']:.2f}"]
        for q, _ in QUANTITIES:
            v = m[q]
            cells.append("–" if v is None else (f"{v:.3f}" if q == "poisson_ratio" else f"{v:.2f}"))
        lines.append("| " + " | ".join(cells) + " |")
        table.append({"code": code, **{k: v for k, v in m.items() if not k.endswith("_why")}})
    lines.append(f"\n(YADE reached ε1 = {100 * reach:.2f} %, triax {100 * both['triax']['eps1_reached']:.2f} %)")
    # the curves, side by side every 0.5 % of strain (logarithmic strains)
    curves = []
    for code in ("triax", "yade"):
        s = results.load_loading(w / f"{code}.h5")
        e1 = -np.log1p(-s["eps1"])
        ev = np.log1p(s["epsv"])
        s3 = 0.5 * (s["sigma2"] + s["sigma3"])
        phi = np.degrees(np.arcsin((s["sigma1"] - s3) / (s["sigma1"] + s3)))
        curves.append((code, e1, ev, phi))
    reach_ln = min(c[1][-1] for c in curves)
    grid = np.concatenate([np.arange(0.0, 0.02, 0.0025), np.arange(0.02, 0.06, 0.005), np.arange(0.06, 0.40, 0.02)])
    grid = grid[grid <= reach_ln + 1e-12]
    lines.append("\n| ε1 (ln) % | " + " | ".join(f"εv {c[0]} % | φ {c[0]} °" for c in curves) + " |")
    lines.append("|" + "---|" * (1 + 2 * len(curves)))
    for x in grid:
        cells = []
        for _, e1, ev, phi in curves:
            cells += [f"{100 * np.interp(x, e1, ev):.3f}", f"{np.interp(x, e1, phi):.2f}"]
        lines.append(f"| {100 * x:.2f} | " + " | ".join(cells) + " |")
    text = "\n".join(lines) + "\n"
    (w / "arbiter.md").write_text(text)
    print(text)
    if a.csv:
        a.csv.parent.mkdir(parents=True, exist_ok=True)
        fields = []
        for r in table:
            fields += [k for k in r if k not in fields]
        with open(a.csv, "w", newline="") as fh:
            wr = csv.DictWriter(fh, fieldnames=fields)
            wr.writeheader()
            wr.writerows(table)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("what", choices=("setup", "yade", "compare"))
    p.add_argument("--workdir", required=True, type=Path)
    p.add_argument("--triax", default=str(REPO / "build" / "solver" / "triax"))
    p.add_argument("--case", default="void_ratio/dense")
    p.add_argument("--scale", default="fast")
    p.add_argument("--csv", type=Path, help="compare: the table also as CSV")
    p.add_argument("--also", action="append", default=[], help="compare: LABEL=RESULT.h5, another row of the table")
    a = p.parse_args(argv)
    {"setup": setup, "yade": yade, "compare": compare}[a.what](a)


if __name__ == "__main__":
    main()
