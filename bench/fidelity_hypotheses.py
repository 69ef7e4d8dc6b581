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
        [--cases c6_dense,c6_loose,sm] [--only damping_off] [--triax build/solver/triax]

It prints, and writes to WORKDIR/hypotheses.csv and hypotheses.md, for each
case and hypothesis psi, phi_max, phi_cr, E and the coordination number at
the start of loading, with the change from the case's baseline.
"""

import argparse
import csv
import subprocess
import sys
from pathlib import Path

import yaml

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
    "grid_count": (
        "the paper's grain count (a full grid of 10 mm sites: 22^3 clusters, 19^3 spheres in its 10 cm box, "
        "scaled with the box's volume), the box following (side from the baseline's count)",
        "grid_count",
        None,
        True,
    ),
}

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


COLUMNS = ("psi_deg", "phi_max_deg", "phi_cr_deg", "E_MPa", "coordination_start")


def deep_merge(base, over):
    out = dict(base)
    for k, v in over.items():
        out[k] = deep_merge(out[k], v) if isinstance(v, dict) and isinstance(out.get(k), dict) else v
    return out


def scene_of(case, hypothesis, scale, work):
    """The workflow's scene of the case (workflow/scripts/make_scene.py), the
    hypothesis's keys laid over it."""
    study, name = CASES[case]
    composed = work / f"{case}.{scale}.composed.yaml"
    if not composed.exists():
        subprocess.run(
            [sys.executable, REPO / "workflow" / "scripts" / "make_scene.py", study, name, scale, "-o", composed],
            check=True,
        )
    scene = yaml.safe_load(composed.read_text())
    keys = HYPOTHESES[hypothesis][1]
    if keys == "grid_count":
        keys = grid_count_keys(scene, work, case)
    return deep_merge(scene, keys)


class NotRun(Exception):
    """A hypothesis's specimen or run failed (the solver's last line says why,
    e.g. a target e0 no preparation reaches): a finding, kept in the table."""


def run(cmd, log):
    with open(log, "w") as fh:
        r = subprocess.run(cmd, stdout=fh, stderr=subprocess.STDOUT)
    if r.returncode != 0:
        lines = [x for x in Path(log).read_text().splitlines() if x.strip()]
        raise NotRun(lines[-1] if lines else f"rc {r.returncode}")


def one(case, hypothesis, a, work):
    scene = scene_of(case, hypothesis, a.scale, work)
    scene_file = work / f"{case}.{hypothesis}.yaml"
    scene_file.write_text(yaml.safe_dump(scene, sort_keys=False))
    own_specimen = HYPOTHESES[hypothesis][3]
    spec = work / (f"{case}.{hypothesis}.spec.h5" if own_specimen else f"{case}.baseline.spec.h5")
    if not spec.exists():
        source = scene_file if own_specimen else work / f"{case}.baseline.yaml"
        if not source.exists():
            source.write_text(yaml.safe_dump(scene_of(case, "baseline", a.scale, work), sort_keys=False))
        print(f"  prepare {spec.name}", flush=True)
        run([a.triax, "prepare", source, "-o", spec, "--threads", str(a.threads)], work / f"{spec.stem}.log")
    out = work / f"{case}.{hypothesis}.h5"
    if not out.exists():
        print(f"  run {out.name}", flush=True)
        run(
            [a.triax, "run", scene_file, "--specimen", spec, "-o", out, "--threads", str(a.threads), "-q"],
            work / f"{case}.{hypothesis}.log",
        )
    return scalars(out)


def fmt(v, d=2):
    return "–" if v is None else f"{v:.{d}f}"


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--workdir", required=True, type=Path)
    p.add_argument("--scale", default="fast")
    p.add_argument("--cases", default=",".join(CASES))
    p.add_argument("--only", default="", help="comma-separated hypotheses (the baseline always runs)")
    p.add_argument("--triax", default=str(REPO / "build" / "solver" / "triax"))
    p.add_argument("--threads", type=int, default=1)
    a = p.parse_args(argv)
    a.workdir.mkdir(parents=True, exist_ok=True)
    cases = [c for c in a.cases.split(",") if c]
    wanted = ["baseline"] + [h for h in (a.only.split(",") if a.only else HYPOTHESES) if h and h != "baseline"]
    for c in cases:
        if c not in CASES:
            p.error(f"--cases: unknown case {c!r} (known: {', '.join(CASES)})")
    for h in wanted:
        if h not in HYPOTHESES:
            p.error(f"--only: unknown hypothesis {h!r} (known: {', '.join(HYPOTHESES)})")
    rows = []
    for case in cases:
        base = None
        for h in wanted:
            applies = HYPOTHESES[h][2]
            if applies is not None and case not in applies:
                continue
            print(f"{case} / {h}", flush=True)
            try:
                v = one(case, h, a, a.workdir)
            except NotRun as why:
                print(f"  not run: {why}", flush=True)
                rows.append({"case": case, "hypothesis": h, "not_run": str(why)})
                continue
            base = base or v
            row = {"case": case, "hypothesis": h, **{k: v[k] for k in COLUMNS}}
            for k in COLUMNS:
                row["d_" + k] = None if v[k] is None or base[k] is None else v[k] - base[k]
            row.update(e0_interior=v["e0_interior"], lateral_stray=v["lateral_stray"], grains=v["grains"])
            rows.append(row)
    fields = []
    for r in rows:
        fields += [k for k in r if k not in fields]
    with open(a.workdir / "hypotheses.csv", "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=fields)
        w.writeheader()
        w.writerows(rows)
    lines = [
        "| case | hypothesis | grains | e0 (interior) | ψ (Δ) | φmax (Δ) | φcr (Δ) | E MPa (Δ) | coordination (Δ) |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        if "not_run" in r:
            lines.append(f"| {r['case']} | {r['hypothesis']} | not run: {r['not_run']} |||||||")
            continue
        digits = {k: 1 if k == "E_MPa" else 2 for k in COLUMNS}
        cells = [f"{fmt(r[k], digits[k])} ({fmt(r['d_' + k], digits[k])})" for k in COLUMNS]
        head = f"| {r['case']} | {r['hypothesis']} | {r['grains']} | {r['e0_interior']:.3f} | "
        lines.append(head + " | ".join(cells) + " |")
    text = "\n".join(lines) + "\n"
    (a.workdir / "hypotheses.md").write_text(text)
    print(text)


if __name__ == "__main__":
    main()
