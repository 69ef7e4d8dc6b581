"""Why the reproduction misses where it misses: one run per hypothesis and case,
each against its baseline on the same build (issue [fidelity], docs/fidelity.md).

A case is a study case of the workflow at a scale (the scene that
workflow/scripts/make_scene.py composes); a hypothesis is a set of scene keys
laid over it. A hypothesis that only touches the loading reuses the case's
baseline specimen (`triax run --specimen`: the solver refuses a specimen whose
stage-0 keys differ), one that changes the preparation prepares its own.
Everything lands in --workdir and is reused when there: a killed campaign
goes on where it stopped (each `triax run` resumes from its checkpoint).

    .venv/bin/python bench/fidelity_hypotheses.py --workdir /tmp/hyp \\
        [--cases c6_dense,c6_loose,sm] [--only damping_off] [--seeds 1,2,3] [--triax build/solver/triax] \\
        [--no-baseline-run]

It prints, and writes to WORKDIR/hypotheses.csv and hypotheses.md, for each
case and hypothesis psi, phi_max, phi_cr, E and the coordination number at
the start of loading, with the change from the case's baseline at the same
seed; with several seeds also the mean change and its standard deviation;
E also over the windows 0-0.05 %, 0-0.1 % and 0-0.2 % (where the rows are
that dense) and on the unload-reload loop (where the run has one). The
scalars are those of triaxdem.summary (engineering strains, as in the first
two passes); the scorecard's logarithmic strains differ from them by under
eps1/2 relative in E and nu, and lower a dense specimen's psi by about
2 deg (dense C6 at `fast`: 59.7 engineering, 57.9 logarithmic).
"""

import argparse
import csv
import shutil
import subprocess
import sys
from pathlib import Path

import h5py
import numpy as np
import yaml

from triaxdem import analysis, results, scorecard
from triaxdem.summary import scalars

REPO = Path(__file__).resolve().parents[1]

CASES = {
    "c6_dense": ("void_ratio", "dense"),
    "c6_loose": ("void_ratio", "loose"),
    "sm": ("grain_range", "base"),
}

# name: (what it tests, the keys laid over the case's scene, cases it applies
# to (None: all), whether it changes the preparation)
HYPOTHESES = {
    "baseline": ("the case as the workflow runs it", {}, None, False),
    "damping_off": (
        "no local damping during the loading (alpha 0; the preparation keeps its own)",
        {"loading": {"local_damping": 0.0}},
        None,
        False,
    ),
    "e0_on_box": (
        "the target e0 met by the whole box's void ratio, not the interior's",
        {"preparation": {"void_ratio_measure": "box"}},
        None,
        True,
    ),
    "twist_off": (
        "no resistance to twisting: the rolling spring and cap act on the bending part only (material.twisting off)",
        {"material": {"twisting": "off"}},
        ["sm"],
        True,
    ),
    "twist_separate": (
        "YADE's CohFrict twist: its own spring (alphaKtw 2, YADE's default) and cap (eta 0.4, the rolling one's)",
        {
            "material": {
                "twisting": "separate",
                "twisting_stiffness_coefficient": 2.0,
                "twisting_limit_coefficient": 0.4,
            }
        },
        ["sm"],
        True,
    ),
    "wall_flat": (
        "walls as flat half-spaces: Kn = 2 Ec R (the pair law's Rb -> infinity limit) against YADE's virtual "
        "sphere of the grain's radius, Ec R (walls.contact_stiffness; in preparation and loading)",
        {"walls": {"contact_stiffness": "flat"}},
        None,
        True,
    ),
    "strain_rate": (
        "the platens driven at a constant true strain rate (YADE's triaxial controller), the rate of the "
        "case's platen speed at the start (loading.control strain_rate)",
        "strain_rate",
        None,
        False,
    ),
    "prep_real_masses": (
        "the preparation at the grains' real masses (preparation.density_scaling 1; the workflow's is 10): a "
        "slower, more nearly quasi-static isotropic compression",
        {"preparation": {"density_scaling": 1.0}},
        None,
        True,
    ),
    "fine_output": (
        "the same loading written every 0.01 % of strain to eps1 = 2 % (the workflow's: every 0.1 %), so that E "
        "can be fitted over 0-0.1 % and 0-0.2 % as well as the scorecard's 0-0.7 % (a measurement, not a model)",
        {"output": {"interval_strain": 0.0001}, "loading": {"target_strain": 0.02}},
        None,
        False,
    ),
    "grid_count": (
        "the paper's grain count (a full grid of 10 mm sites: 22^3 clusters, 19^3 spheres in its 10 cm box, "
        "scaled with the box's volume), the box following (side from the baseline's count)",
        "grid_count",
        None,
        True,
    ),
    # issue [fidelity], third pass: the loose specimen's softness
    "cycle": (
        "the unload-reload cycle of the `unload_reload` study (to 0.7 %, unloaded at 0.4 % by 0.2 %, rows every "
        "0.005 %) on the case's specimen: E on loading and on reloading",
        {
            "loading": {"target_strain": 0.007, "unload_at_strain": 0.004, "unload_by_strain": 0.002},
            "output": {"interval_strain": 0.00005, "snapshot_strains": [0]},
        },
        None,
        False,
    ),
    "cycle_x100": (
        "the cycle at masses x 100 (the case's: up to 3,990): the platens' reversal without the heavy grains' "
        "overshoot",
        {
            "loading": {
                "target_strain": 0.007,
                "unload_at_strain": 0.004,
                "unload_by_strain": 0.002,
                "density_scaling": 100.0,
            },
            "output": {"interval_strain": 0.00005, "snapshot_strains": [0]},
        },
        None,
        False,
    ),
    "mass_x1": (
        "the loading at the grains' real masses (loading.density_scaling 1; the case's: up to 3,990) to 0.5 %, rows "
        "every 0.001 %: E over 0-0.05 % and 0-0.1 % (the inertial number falls by sqrt(f))",
        {"loading": {"density_scaling": 1.0, "target_strain": 0.005}, "output": {"interval_strain": 0.00001}},
        None,
        False,
    ),
    "mass_x10": (
        "as mass_x1, masses x 10",
        {"loading": {"density_scaling": 10.0, "target_strain": 0.005}, "output": {"interval_strain": 0.00001}},
        None,
        False,
    ),
    "mass_x100": (
        "as mass_x1, masses x 100",
        {"loading": {"density_scaling": 100.0, "target_strain": 0.005}, "output": {"interval_strain": 0.00001}},
        None,
        False,
    ),
    "mass_case": (
        "the case's masses, to 0.5 % with rows every 0.001 % (the reference of the mass_x* rows: the same windows)",
        {"loading": {"target_strain": 0.005}, "output": {"interval_strain": 0.00001}},
        None,
        False,
    ),
    # the dense specimen's dilatancy: how the preparation packs it
    "prep_low_damping": (
        "the preparation (isotropic compression) with local damping 0.02 instead of 0.08 (preparation.local_damping)",
        {"preparation": {"local_damping": 0.02}},
        None,
        True,
    ),
    "prep_real_masses_low_damping": (
        "the preparation at real masses and local damping 0.02",
        {"preparation": {"density_scaling": 1.0, "local_damping": 0.02}},
        None,
        True,
    ),
    # issue [fidelity], fifth pass: the loose specimen's start without the platens' jump to full speed
    "ramp_0p1pct": (
        "mass_case with the platens accelerated uniformly from rest over eps1 = 0.1 % (loading.platen_ramp_strain; "
        "0.6 p-wave crossings at the case's masses) instead of starting at full speed",
        {
            "loading": {"target_strain": 0.005, "platen_ramp_strain": 0.001},
            "output": {"interval_strain": 0.00001},
        },
        None,
        False,
    ),
    "ramp_0p3pct": (
        "as ramp_0p1pct over eps1 = 0.3 % (about two p-wave crossings at the case's masses: the E windows lie on "
        "the ramp, at under 60 % of the speed)",
        {
            "loading": {"target_strain": 0.005, "platen_ramp_strain": 0.003},
            "output": {"interval_strain": 0.00001},
        },
        None,
        False,
    ),
    # issue [fidelity], fourth pass: SM's dilatancy under YADE's rolling cap
    "roll_cap_min": (
        "YADE's rolling cap eta min(Ra, Rb) |Fn| (CohFrictPhys) for the paper's eta (Ra+Rb)/2 |Fn| "
        "(material.rolling_limit_radius min; a stage-0 key: the specimen is prepared again, and is the baseline's "
        "to the bit where the preparation turns no grain)",
        {"material": {"rolling_limit_radius": "min"}},
        ["sm"],
        True,
    ),
    "moment_total": (
        "YADE's default moment law (Law2_ScGeom6D_CohFrictPhys_CohesionMoment, useIncrementalForm false): "
        "M = -Kr theta since the contact formed, capped where applied and never kept capped (reversible; "
        "material.moment_form total), the paper's cap",
        {"material": {"moment_form": "total"}},
        ["sm"],
        True,
    ),
    "yade_moment": (
        "YADE's CohFrict moment as it comes: the total form and the cap eta min(Ra, Rb) |Fn| together",
        {"material": {"moment_form": "total", "rolling_limit_radius": "min"}},
        ["sm"],
        True,
    ),
}

#: Hypotheses whose stage-0 keys act only on contact moments at their caps
#: (the cap's radius; the moment's form, which below the caps is the
#: incremental one bit for bit): where the baseline's preparation left every
#: pair moment below 1e-9 of the smallest cap either radius gives (a
#: frictionless preparation turns no grain: its moments are round-off; on
#: SM's seed 1 the specimen prepared with the min cap has every dataset of
#: the baseline's), the baseline's own specimen is loaded,
#: its specimen key rewritten to these values (the solver refuses a specimen
#: whose stage-0 keys differ). The same specimen loaded twice: a paired run.
UNTURNED_REUSE = {
    "roll_cap_min": {"material.rolling_limit_radius": "min"},
    "moment_total": {"material.moment_form": "total"},
    "yade_moment": {"material.rolling_limit_radius": "min", "material.moment_form": "total"},
}
MOMENT_ROUND_OFF = 1e-9


def reuse_unturned(base_spec, spec, scene, rewrite):
    """Copy base_spec to spec with its specimen key rewritten; False (and
    nothing written) where a pair moment is not round-off against the cap
    eta min(Ra, Rb) |Fn|."""
    eta = float(scene["material"]["rolling_limit_coefficient"])
    with h5py.File(base_spec, "r") as f:
        st = f["state"]
        moment = np.linalg.norm(st["pair_moment"][()], axis=1)
        fn = st["pair_normal_force"][()]
        r = st["radius"][()]
        ab = st["pair_bodies"][()].astype(int)
        key = f.attrs["specimen_key"]
    key = key.decode() if isinstance(key, bytes) else str(key)
    cap = eta * np.minimum(r[ab[:, 0]], r[ab[:, 1]]) * fn
    touching = fn > 0
    if touching.any() and (moment[touching] > MOMENT_ROUND_OFF * cap[touching]).any():
        return False
    lines = key.splitlines()
    for path, value in rewrite.items():
        hits = [i for i, x in enumerate(lines) if x.startswith(path + "=")]
        if len(hits) > 1:
            raise NotRun(f"{base_spec.name}: specimen key has {len(hits)} lines {path}=")
        if hits:
            lines[hits[0]] = f"{path}={value}"
        else:  # made before the key existed, at its default (the solver reads the key's lines in any order)
            lines.append(f"{path}={value}")
    tmp = spec.with_suffix(".tmp.h5")
    shutil.copyfile(base_spec, tmp)
    with h5py.File(tmp, "r+") as f:
        # a fixed-length string, as the solver writes and reads it
        f.attrs.create("specimen_key", np.bytes_(("\n".join(lines) + "\n").encode()))
    tmp.replace(spec)
    worst = float((moment[touching] / cap[touching]).max()) if touching.any() else 0.0
    print(f"  {spec.name}: the baseline's specimen (largest pair moment {worst:.2g} of its min cap), key rewritten")
    return True


# The grid sites of the paper's 10 cm specimens (its grain counts: about
# 11,000 clusters and 6,600 spheres; PAPER-SPEC section 2, issue [fidelity]).
PAPER_GRID_COUNT = {"C6": 22**3, "spheres": 19**3}


def grid_count_keys(scene, work, case):
    """specimen.side_m scaled so that the grain count becomes the paper's
    grid count at this box size: side x (target / baseline count)^(1/3)."""
    baseline = work / f"{case}.baseline.h5"
    if not baseline.exists():
        raise NotRun(f"grid_count needs {baseline.name} (the baseline did not run)")
    count = scalars(baseline)["grains"]
    side = float(scene["specimen"]["side_m"])
    kind = "C6" if scene["specimen"].get("grains") == "C6" else "spheres"
    target = PAPER_GRID_COUNT[kind] * (side / 0.1) ** 3
    return {"specimen": {"side_m": round(side * (target / count) ** (1 / 3), 6)}}


def strain_rate_keys(scene, work, case):
    """loading.control strain_rate at the rate the case's platen speed has at
    the start (speed / side: the specimen's height at the start of loading is
    within a few per mille of the side)."""
    loading = scene.get("loading", {})
    rate = float(loading.get("speed_m_s", 0.01)) / float(scene["specimen"]["side_m"])
    return {"loading": {"control": "strain_rate", "strain_rate_per_s": round(rate, 9), "speed_m_s": None}}


KEY_FUNCTIONS = {"grid_count": grid_count_keys, "strain_rate": strain_rate_keys}

COLUMNS = ("psi_deg", "phi_max_deg", "phi_cr_deg", "E_MPa", "coordination_start")
#: The same four in the scorecard's reading (triaxdem.scorecard.measure:
#: logarithmic strains, the secant psi; data-reference/quantities.yaml).
SCORECARD = {
    "sc_psi_deg": "psi_max",
    "sc_phi_max_deg": "phi_max",
    "sc_phi_cr_deg": "phi_cr",
    "sc_E_MPa": "youngs_modulus",
}
PAIRED = COLUMNS + tuple(SCORECARD)


def scorecard_values(path) -> dict:
    """SCORECARD of a result (None where the run cannot give it, e.g. phi_cr before 30 %)."""
    out = {}
    for name, quantity in SCORECARD.items():
        try:
            out[name] = scorecard.measure(quantity, path)
        except scorecard.NotMeasurable:
            out[name] = None
    return out


#: E fitted over shorter windows of the initial loading (eps1 from 0 to each):
#: the loose specimens' curve bends early, so E depends on the window.
E_WINDOWS = {"E_0p05pct_MPa": 0.0005, "E_0p1pct_MPa": 0.001, "E_0p2pct_MPa": 0.002}


def windowed_moduli(path) -> dict:
    """E_WINDOWS for a result (None where the window holds fewer than three rows)."""
    s = results.load_series(path)
    load = s["stage"] == 2
    e1 = s["eps1"][load] - s["eps1"][load][0]
    s3 = 0.5 * (s["sigma2"][load] + s["sigma3"][load])
    out = {}
    for name, hi in E_WINDOWS.items():
        enough = (e1 <= hi).sum() >= 3
        out[name] = analysis.youngs_modulus_loading(e1, s["sigma1"][load], s3, (0, hi)) / 1e6 if enough else None
    try:  # E on the unload-reload loop, where the run has one (the `cycle` hypothesis)
        out["E_ur_MPa"] = analysis.youngs_modulus_unload_reload(e1, s["sigma1"][load], s3) / 1e6
    except ValueError:
        out["E_ur_MPa"] = None
    return out


def deep_merge(base, over):
    """`over` laid over `base`; a None in `over` removes the key."""
    out = dict(base)
    for k, v in over.items():
        if v is None:
            out.pop(k, None)
        else:
            out[k] = deep_merge(out[k], v) if isinstance(v, dict) and isinstance(out.get(k), dict) else v
    return out


def stem(case, hypothesis, seed):
    """File stem of a case's run: seed 1 (the workflow's) keeps the plain name."""
    return f"{case}.{hypothesis}" if seed == 1 else f"{case}.seed{seed}.{hypothesis}"


def scene_of(case, hypothesis, scale, work, seed=1):
    """The workflow's scene of the case (workflow/scripts/make_scene.py), the
    hypothesis's keys laid over it, at `seed`."""
    study, name = CASES[case]
    composed = work / f"{case}.{scale}.composed.yaml"
    if not composed.exists():
        subprocess.run(
            [sys.executable, REPO / "workflow" / "scripts" / "make_scene.py", study, name, scale, "-o", composed],
            check=True,
        )
    scene = yaml.safe_load(composed.read_text())
    keys = HYPOTHESES[hypothesis][1]
    if isinstance(keys, str):
        keys = KEY_FUNCTIONS[keys](scene, work, case)
    scene = deep_merge(scene, keys)
    if seed != 1:
        scene["seed"] = seed
    return scene


class NotRun(Exception):
    """A hypothesis's specimen or run failed (the solver's last line says why,
    e.g. a target e0 no preparation reaches): a finding, kept in the table."""


def run(cmd, log):
    with open(log, "w") as fh:
        r = subprocess.run(cmd, stdout=fh, stderr=subprocess.STDOUT)
    if r.returncode != 0:
        lines = [x for x in Path(log).read_text().splitlines() if x.strip()]
        raise NotRun(lines[-1] if lines else f"rc {r.returncode}")


def one(case, hypothesis, a, work, seed=1):
    scene = scene_of(case, hypothesis, a.scale, work, seed)
    name = stem(case, hypothesis, seed)
    scene_file = work / f"{name}.yaml"
    scene_file.write_text(yaml.safe_dump(scene, sort_keys=False))
    own_specimen = HYPOTHESES[hypothesis][3]
    spec = work / f"{name if own_specimen else stem(case, 'baseline', seed)}.spec.h5"
    base_spec = work / f"{stem(case, 'baseline', seed)}.spec.h5"
    if not spec.exists() and hypothesis in UNTURNED_REUSE and base_spec.exists():
        reuse_unturned(base_spec, spec, scene, UNTURNED_REUSE[hypothesis])
    if not spec.exists():
        source = scene_file if own_specimen else work / f"{stem(case, 'baseline', seed)}.yaml"
        if not source.exists():
            source.write_text(yaml.safe_dump(scene_of(case, "baseline", a.scale, work, seed), sort_keys=False))
        print(f"  prepare {spec.name}", flush=True)
        run([a.triax, "prepare", source, "-o", spec, "--threads", str(a.threads)], work / f"{spec.stem}.log")
    out = work / f"{name}.h5"
    if not out.exists():
        print(f"  run {out.name}", flush=True)
        run(
            [a.triax, "run", scene_file, "--specimen", spec, "-o", out, "--threads", str(a.threads), "-q"],
            work / f"{name}.log",
        )
    return {**scalars(out), **windowed_moduli(out), **scorecard_values(out)}


def seed_means(rows):
    """Per case and hypothesis run at more than one seed: the mean and the
    sample standard deviation over seeds of each change from the same seed's
    baseline (a paired comparison: the realisation scatter cancels as far as
    the hypothesis leaves the packing alone)."""
    out = []
    groups = {}
    for r in rows:
        if "not_run" not in r and r["hypothesis"] != "baseline":
            groups.setdefault((r["case"], r["hypothesis"]), []).append(r)
    for (case, h), rs in groups.items():
        if len(rs) < 2:
            continue
        m = {"case": case, "hypothesis": h, "seed": f"mean of {len(rs)}"}
        for k in PAIRED:
            d = [r["d_" + k] for r in rs if r["d_" + k] is not None]
            m["d_" + k] = float(np.mean(d)) if d else None
            m["sd_" + k] = float(np.std(d, ddof=1)) if len(d) > 1 else None
            v = [r[k] for r in rs if r[k] is not None]
            m[k] = float(np.mean(v)) if v else None
        m.update(grains=rs[0]["grains"], e0_interior=float(np.mean([r["e0_interior"] for r in rs])))
        out.append(m)
    return out


def fmt(v, d=2):
    return "–" if v is None else f"{v:.{d}f}"


def paired_cell(r, k, digits):
    """'value (change ± sd over seeds)' of column k of a row."""
    sd = f" ± {fmt(r['sd_' + k], digits)}" if r.get("sd_" + k) is not None else ""
    return f"{fmt(r.get(k), digits)} ({fmt(r.get('d_' + k), digits)}{sd})"


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--workdir", required=True, type=Path)
    p.add_argument("--scale", default="fast")
    p.add_argument("--cases", default=",".join(CASES))
    p.add_argument("--only", default="", help="comma-separated hypotheses (the baseline always runs)")
    p.add_argument("--triax", default=str(REPO / "build" / "solver" / "triax"))
    p.add_argument("--threads", type=int, default=1)
    p.add_argument("--seeds", default="1", help="comma-separated seeds: each hypothesis against its seed's baseline")
    p.add_argument(
        "--no-baseline-run",
        action="store_true",
        help="prepare the baseline's specimen but do not load it (hypotheses that carry their own reference, "
        "e.g. mass_case for the mass_x* rows; no changes from the baseline are reported)",
    )
    a = p.parse_args(argv)
    try:
        seeds = [int(s) for s in a.seeds.split(",") if s]
    except ValueError:
        p.error(f"--seeds: not a list of integers: {a.seeds!r}")
    a.workdir.mkdir(parents=True, exist_ok=True)
    cases = [c for c in a.cases.split(",") if c]
    wanted = [] if a.no_baseline_run else ["baseline"]
    wanted += [h for h in (a.only.split(",") if a.only else HYPOTHESES) if h and h != "baseline"]
    for c in cases:
        if c not in CASES:
            p.error(f"--cases: unknown case {c!r} (known: {', '.join(CASES)})")
    for h in wanted:
        if h not in HYPOTHESES:
            p.error(f"--only: unknown hypothesis {h!r} (known: {', '.join(HYPOTHESES)})")
    rows = []
    for case in cases:
        for seed in seeds:
            base = None
            for h in wanted:
                applies = HYPOTHESES[h][2]
                if applies is not None and case not in applies:
                    continue
                print(f"{case} / seed {seed} / {h}", flush=True)
                try:
                    v = one(case, h, a, a.workdir, seed)
                except NotRun as why:
                    print(f"  not run: {why}", flush=True)
                    rows.append({"case": case, "hypothesis": h, "seed": seed, "not_run": str(why)})
                    continue
                if h == "baseline":
                    base = v
                row = {"case": case, "hypothesis": h, "seed": seed, **{k: v[k] for k in PAIRED}}
                for k in PAIRED:
                    row["d_" + k] = None if base is None or v[k] is None or base[k] is None else v[k] - base[k]
                row.update(e0_interior=v["e0_interior"], lateral_stray=v["lateral_stray"], grains=v["grains"])
                row.update({k: v[k] for k in (*E_WINDOWS, "E_ur_MPa")})
                rows.append(row)
    rows += seed_means(rows)
    fields = []
    for r in rows:
        fields += [k for k in r if k not in fields]
    with open(a.workdir / "hypotheses.csv", "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=fields)
        w.writeheader()
        w.writerows(rows)
    lines = [
        "| case | hypothesis | seed | grains | e0 (interior) | ψ (Δ) | φmax (Δ) | φcr (Δ) | E MPa (Δ) "
        "| coordination (Δ) | E 0–0.05 % | E 0–0.1 % | E 0–0.2 % | E reload "
        "| scorecard ψ (Δ) | scorecard φmax (Δ) | scorecard φcr (Δ) | scorecard E MPa (Δ) |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        if "not_run" in r:
            lines.append(f"| {r['case']} | {r['hypothesis']} | {r['seed']} | not run: {r['not_run']} |||||||||")
            continue
        digits = {k: 1 if k.endswith("E_MPa") else 2 for k in PAIRED}
        cells = [paired_cell(r, k, digits[k]) for k in COLUMNS]
        cells += [fmt(r.get(k), 1) for k in (*E_WINDOWS, "E_ur_MPa")]
        cells += [paired_cell(r, k, digits[k]) for k in SCORECARD]
        head = f"| {r['case']} | {r['hypothesis']} | {r['seed']} | {r['grains']} | {r['e0_interior']:.3f} | "
        lines.append(head + " | ".join(cells) + " |")
    text = "\n".join(lines) + "\n"
    (a.workdir / "hypotheses.md").write_text(text)
    print(text)


if __name__ == "__main__":
    main()
