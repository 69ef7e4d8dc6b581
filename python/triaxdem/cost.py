"""What a profile of the workflow will cost, before it runs.

    python -m triaxdem.cost estimate --scale fast --cores 2 [--threads-per-run 1] [--target all]
    python -m triaxdem.cost fit results/smoke [more results dirs] [--write]
    python -m triaxdem.cost runtime --scale paper prepare SPECIMEN_ID | run STUDY/CASE

The steps come from the solver: `triax check SCENE --estimate` generates the
grains of each scene (its seed) and prints their counts, the time steps of the
preparation and of the loading (the solver's own critical-step estimate and
safety factors) and the loading's steps (strain path / platen travel per step,
and the snapshots' fluctuation steps). The loading's count is exact given the
prepared platen gap; before the preparation the target box edge stands in for
it (the prepared gap differs by a few %). The preparation settles, so its steps
are not known before it ran: they are modelled as the steps the walls need to
close the grid box onto the specimen at the preparation's wall speed (the
solver reports them) times a ratio measured on finished runs, times the trials
of a friction search (stage 1 then takes its minimum, three wave crossings,
which the solver also reports).

The cost of a step: sphere-steps per second of one job by grain kind (free
spheres, set SM; clusters, sets C6 and MIX), thread count and size, from
config/cost_model.yaml (each number with its source; `fit` refits the
measured ones from results folders: a job's CPU time from its Snakemake
benchmark file, its steps from its result and specimen files). Between two
measured sizes the rate is interpolated in log-log, beyond them the nearest is
kept; a thread count without data takes the largest measured one below it.

Jobs as the workflow makes them (triaxdem.plan, which rules/common.smk reads): one `prepare` job per
distinct specimen, one `run` job per distinct scene (copies of an identical
scene cost nothing). The wall time on N cores is Snakemake's schedule bounded
from below: the job times over N / threads_per_run parallel slots, at least
the longest chain of a specimen and one of its runs (as
triaxdem.profile_time estimates a finished profile).
"""

from __future__ import annotations

import argparse
import csv
import functools
import json
import math
import re
import statistics
import subprocess
import sys
import tempfile
from dataclasses import dataclass
from pathlib import Path

import yaml

from . import plan as job_plan
from . import strict_yaml
from .plan import RUNNABLE_GRAINS, SCALES, Job  # noqa: F401  (RUNNABLE_GRAINS: a public name of cost before triaxdem.plan)
from .specimen_key import specimen_id

REPO = Path(__file__).resolve().parents[2]
COST_MODEL = REPO / "config" / "cost_model.yaml"
KINDS = ("spheres", "clusters")
FIT_SOURCE = "fit:"  # rates from `fit` name their results folder after this


class CostError(Exception):
    """Bad input or a missing piece: one line for the user."""


def grain_kind(scene: dict) -> str:
    return "spheres" if scene["specimen"]["grains"] == "spheres" else "clusters"


# ---- the jobs of a profile -------------------------------------------------


def studies_of(target: str) -> list[str]:
    """The studies a target runs: `all` (the paper's studies) or one study."""
    jp = job_plan.of()
    if target == "all":
        return list(jp.paper_studies)
    if target not in jp.studies:
        raise CostError(f"unknown target '{target}' (all, or a study: {', '.join(jp.studies)})")
    return [target]


def plan(scale: str, target: str = "all") -> tuple[list[Job], list[Job]]:
    """The prepare and run jobs of `target` at `scale`, as the workflow makes
    them (triaxdem.plan): specimens shared by id, identical scenes run once
    (the first in study order), non-runnable cases left out."""
    if scale not in SCALES:
        raise CostError(f"unknown scale '{scale}' (one of {', '.join(SCALES)})")
    return job_plan.of().jobs(scale, studies_of(target))


# ---- the solver's estimate -------------------------------------------------


def default_triax() -> Path:
    cfg = strict_yaml.load_file(REPO / "config" / "config.yaml")
    return REPO / cfg["triax"]


@functools.cache
def _solver_estimate(triax: str, scene_text: str) -> dict:
    with tempfile.TemporaryDirectory() as d:
        path = Path(d) / "scene.yaml"
        path.write_text(scene_text)
        try:
            r = subprocess.run([triax, "check", str(path), "--estimate"], capture_output=True, text=True, timeout=600)
        except OSError as e:
            raise CostError(f"{triax}: cannot run the solver ({e.strerror}; build it: scripts/build.sh)") from None
    if r.returncode != 0:
        lines = (r.stderr or r.stdout).strip().splitlines()
        raise CostError(f"{triax} check --estimate: {lines[-1] if lines else f'exit {r.returncode}'}")
    return json.loads(r.stdout)


def solver_estimate(scene: dict, triax=None) -> dict:
    """`triax check --estimate` of a scene (a dict as make_scene composes it)."""
    return _solver_estimate(str(triax or default_triax()), yaml.safe_dump(scene, sort_keys=False))


# ---- the cost model --------------------------------------------------------


@dataclass
class CostModel:
    rates: list[dict]  # {kind, threads, spheres, sphere_steps_per_s, source}
    steps_per_compression_step: float
    friction_switch_per_min_step: float
    rate_factor: float
    search_trials: float
    margin: float
    floor_minutes: float
    raw: dict

    @classmethod
    def load(cls, path=COST_MODEL) -> CostModel:
        path = Path(path)
        try:
            raw = strict_yaml.load_file(path)
        except (OSError, yaml.YAMLError) as e:
            raise CostError(f"{path}: not a readable cost model ({e})") from None
        return cls.from_dict(raw, str(path))

    @classmethod
    def from_dict(cls, raw: dict, where: str = "cost model") -> CostModel:
        def need(d, key, what):
            if not isinstance(d, dict) or key not in d:
                raise CostError(f"{where}: {what} '{key}' missing")
            return d[key]

        def positive(v, what):
            if isinstance(v, bool) or not isinstance(v, (int, float)) or not v > 0 or not math.isfinite(v):
                raise CostError(f"{where}: {what} must be a positive number, not {v!r}")
            return float(v)

        rates = need(raw, "rates", "key")
        if not isinstance(rates, list) or not rates:
            raise CostError(f"{where}: rates must be a non-empty list")
        for i, r in enumerate(rates):
            for k in ("kind", "threads", "spheres", "sphere_steps_per_s", "source"):
                need(r, k, f"rates[{i}]:")
            if r["kind"] not in KINDS:
                raise CostError(f"{where}: rates[{i}]: kind must be one of {', '.join(KINDS)}, not {r['kind']!r}")
            if not isinstance(r["threads"], int) or isinstance(r["threads"], bool) or r["threads"] < 1:
                raise CostError(f"{where}: rates[{i}]: threads must be a whole number >= 1, not {r['threads']!r}")
            positive(r["spheres"], f"rates[{i}].spheres")
            positive(r["sphere_steps_per_s"], f"rates[{i}].sphere_steps_per_s")
            if not isinstance(r["source"], str) or not r["source"].strip():
                raise CostError(f"{where}: rates[{i}]: source must say where the number comes from")
        for kind in KINDS:
            if not any(r["kind"] == kind and r["threads"] == 1 for r in rates):
                raise CostError(f"{where}: no one-thread rate for {kind}")
        prep = need(raw, "preparation", "key")
        runtime = need(raw, "runtime", "key")
        return cls(
            rates=rates,
            steps_per_compression_step=positive(
                need(need(prep, "steps_per_compression_step", "preparation:"), "value", "steps_per_compression_step:"),
                "preparation.steps_per_compression_step.value",
            ),
            friction_switch_per_min_step=positive(
                need(
                    need(prep, "friction_switch_per_min_step", "preparation:"), "value", "friction_switch_per_min_step:"
                ),
                "preparation.friction_switch_per_min_step.value",
            ),
            rate_factor=positive(
                need(need(prep, "rate_factor", "preparation:"), "value", "rate_factor:"),
                "preparation.rate_factor.value",
            ),
            search_trials=positive(
                need(need(prep, "search_trials", "preparation:"), "value", "search_trials:"),
                "preparation.search_trials.value",
            ),
            margin=positive(need(runtime, "margin", "runtime:"), "runtime.margin"),
            floor_minutes=positive(need(runtime, "floor_minutes", "runtime:"), "runtime.floor_minutes"),
            raw=raw,
        )

    def rate(self, kind: str, threads: int, spheres: float) -> float:
        """Sphere-steps per second of one job (see the module's docstring)."""
        have = sorted({r["threads"] for r in self.rates if r["kind"] == kind and r["threads"] <= threads})
        if not have:
            raise CostError(f"no rate for {kind} on {threads} threads in the cost model")
        t = have[-1]
        by_size: dict[float, list[float]] = {}
        for r in self.rates:
            if r["kind"] == kind and r["threads"] == t:
                by_size.setdefault(float(r["spheres"]), []).append(float(r["sphere_steps_per_s"]))
        pts = sorted((n, statistics.geometric_mean(v)) for n, v in by_size.items())
        if spheres <= pts[0][0]:
            return pts[0][1]
        if spheres >= pts[-1][0]:
            return pts[-1][1]
        for (n0, r0), (n1, r1) in zip(pts, pts[1:]):
            if n0 <= spheres <= n1:
                w = math.log(spheres / n0) / math.log(n1 / n0)
                return math.exp((1 - w) * math.log(r0) + w * math.log(r1))
        raise AssertionError("unreachable")

    def runtime_minutes(self, seconds: float) -> int:
        """A SLURM runtime request: the estimate x the margin, at least the floor."""
        return int(max(self.floor_minutes, math.ceil(self.margin * seconds / 60)))


def preparation_steps(est: dict, model: CostModel) -> float:
    """Stage 0 of a specimen (all trials of a search): modelled, see the docstring."""
    trials = model.search_trials if est["preparation_search"] else 1
    return trials * model.steps_per_compression_step * est["preparation_compression_steps"]


def run_steps(est: dict, model: CostModel) -> float:
    """A run from a specimen: stage 1 (it settles too: its minimum, three wave
    crossings, x a measured ratio) and the loading (the solver's count)."""
    return model.friction_switch_per_min_step * est["friction_switch_min_steps"] + est["loading_steps"]


def cost_jobs(jobs: list[Job], model: CostModel, threads: int, triax=None) -> None:
    for j in jobs:
        est = solver_estimate(j.scene, triax)
        j.spheres = int(est["sphere_count"])
        j.steps = preparation_steps(est, model) if j.rule == "prepare" else run_steps(est, model)
        rate = model.rate(grain_kind(j.scene), threads, j.spheres)
        j.seconds = j.steps * j.spheres / (rate * (model.rate_factor if j.rule == "prepare" else 1.0))


def wall_s(specimens: list[Job], runs: list[Job], cores: int, threads: int) -> float:
    """Job times over cores // threads slots, at least the longest specimen-then-run chain."""
    jobs = specimens + runs
    if not jobs:
        return 0.0
    slots = max(1, cores // threads)
    prep = {j.specimen: j.seconds for j in specimens}
    chain = max([j.seconds for j in specimens] + [j.seconds + prep.get(j.specimen, 0.0) for j in runs])
    return max(sum(j.seconds for j in jobs) / slots, chain)


@dataclass
class Estimate:
    scale: str
    cores: int
    threads: int
    specimens: list[Job]
    runs: list[Job]

    def cpu_s(self, jobs=None) -> float:
        return sum(j.seconds for j in (jobs if jobs is not None else self.specimens + self.runs)) * self.threads

    def wall_s(self) -> float:
        return wall_s(self.specimens, self.runs, self.cores, self.threads)

    def study_rows(self):
        """Per study: the specimens first made for it, the runs it owns, its
        copies of other studies' scenes, CPU s and wall s of its jobs alone."""
        copies = [c for j in self.runs for c in j.copies]
        studies = {j.study for j in self.specimens + self.runs} | {c.split("/")[0] for c in copies}
        for study in sorted(studies):
            sp = [j for j in self.specimens if j.study == study]
            rn = [j for j in self.runs if j.study == study]
            n_copies = sum(c.split("/")[0] == study for c in copies)
            yield study, sp, rn, n_copies, self.cpu_s(sp + rn), wall_s(sp, rn, self.cores, self.threads)


def estimate(scale, cores, threads=1, target="all", model=None, triax=None) -> Estimate:
    if not isinstance(cores, int) or cores < 1:
        raise CostError(f"--cores must be a whole number >= 1, not {cores!r}")
    if not isinstance(threads, int) or threads < 1:
        raise CostError(f"--threads-per-run must be a whole number >= 1, not {threads!r}")
    model = model or CostModel.load()
    specimens, runs = plan(scale, target)
    cost_jobs(specimens + runs, model, threads, triax)
    return Estimate(scale, cores, threads, specimens, runs)


def hms(seconds: float) -> str:
    s = int(round(seconds))
    if s >= 86400:
        return f"{s // 86400} d {s % 86400 // 3600:02d} h"
    if s >= 3600:
        return f"{s // 3600} h {s % 3600 // 60:02d} min"
    return f"{s // 60} min {s % 60:02d} s"


def table(e: Estimate) -> str:
    lines = [
        f"Estimated cost of scale {e.scale} (target's studies) on {e.cores} cores, {e.threads} thread(s) per run "
        f"(python -m triaxdem.cost; config/cost_model.yaml)",
        "",
        "| study | specimens | runs (+ copies of identical scenes) | steps | CPU hours | wall time alone |",
        "|---|---|---|---|---|---|",
    ]
    for study, sp, rn, copies, cpu, wall in e.study_rows():
        steps = sum(j.steps for j in sp + rn)
        lines.append(f"| {study} | {len(sp)} | {len(rn)} (+{copies}) | {steps:.3g} | {cpu / 3600:.2f} | {hms(wall)} |")
    steps = sum(j.steps for j in e.specimens + e.runs)
    copies = sum(len(j.copies) for j in e.runs)
    lines.append(
        f"| **total** | {len(e.specimens)} | {len(e.runs)} (+{copies}) | {steps:.3g} | "
        f"{e.cpu_s() / 3600:.2f} | **{hms(e.wall_s())}** |"
    )
    longest = max(e.specimens + e.runs, key=lambda j: j.seconds, default=None)
    if longest is not None:
        lines += [
            "",
            f"longest job: {longest.rule} {longest.name} ({longest.spheres} spheres, "
            f"{longest.steps:.3g} steps, {hms(longest.seconds)})",
        ]
    return "\n".join(lines)


# ---- SLURM runtimes --------------------------------------------------------


@functools.cache
def _planned(scale: str):
    specimens, runs = plan(scale, "all")
    conv_sp, conv_runs = plan(scale, "convergence") if scale == "exact" else ([], [])
    by_specimen = {j.name: j for j in specimens + conv_sp}
    by_run = {}
    for j in runs + conv_runs:
        by_run[j.name] = j
        for c in j.copies:
            by_run[c] = None  # a copy: no simulation
    return by_specimen, by_run


def job_runtime_minutes(scale: str, rule: str, name: str, threads: int = 1, triax=None, model=None) -> int:
    """The `runtime` (minutes) of one prepare (name: specimen id) or run (name: study/case) job."""
    model = model or CostModel.load()
    by_specimen, by_run = _planned(scale)
    if rule == "prepare":
        job = by_specimen.get(name)
    elif rule == "run":
        if name in by_run and by_run[name] is None:
            return int(model.floor_minutes)
        job = by_run.get(name)
    else:
        raise CostError(f"unknown rule '{rule}' (prepare or run)")
    if job is None:
        raise CostError(f"no {rule} job '{name}' at scale {scale}")
    cost_jobs([job], model, threads, triax)
    return model.runtime_minutes(job.seconds)


# ---- fit from results ------------------------------------------------------


def _benchmark_cpu(path: Path) -> float | None:
    """A job's CPU seconds from its Snakemake benchmark file, made whole.

    Snakemake samples the job's CPU time every BENCHMARK_INTERVAL_SHORT s for
    its first BENCHMARK_INTERVAL samples, then every BENCHMARK_INTERVAL s, and
    writes the last sample: a job longer than the short phase loses its tail.
    The sampled CPU time is scaled by the job's wall time over the time of its
    last sample (the CPU share assumed even over the job)."""
    try:
        with open(path, newline="") as fh:
            rows = list(csv.DictReader(fh, delimiter="\t"))
        cpu, wall = float(rows[-1]["cpu_time"]), float(rows[-1]["s"])
    except (OSError, KeyError, IndexError, ValueError):
        return None
    from snakemake.benchmark import BENCHMARK_INTERVAL, BENCHMARK_INTERVAL_SHORT

    short_end = BENCHMARK_INTERVAL_SHORT * BENCHMARK_INTERVAL
    if wall <= short_end:
        last = BENCHMARK_INTERVAL_SHORT * math.floor(wall / BENCHMARK_INTERVAL_SHORT)
    else:
        last = short_end + BENCHMARK_INTERVAL * math.floor((wall - short_end) / BENCHMARK_INTERVAL)
    return cpu * wall / last if last > 0 and cpu > 0 else None


def _threads_of(log: Path) -> int | None:
    try:
        m = re.search(r", (\d+) threads \(", log.read_text(errors="replace"))
    except OSError:
        return None
    return int(m.group(1)) if m else None


def measured_jobs(results_dir, triax=None) -> list[dict]:
    """Every simulated job of a results folder with its steps and time:
    run jobs (not copies) from result.h5 and their specimen, prepare jobs of
    specimens without a search (a search's trials each count from zero)."""
    import h5py

    root = Path(results_dir)
    if not root.is_dir():
        raise CostError(f"{root}: no such results directory")
    out = []
    for res in sorted(root.glob("*/*/result.h5")):
        log = res.with_name("run.log")
        if "same scene as" in (log.read_text(errors="replace") if log.exists() else ""):
            continue
        with h5py.File(res, "r") as f:
            a = f.attrs
            text = a["scene_yaml"]
            scene = strict_yaml.load(text.decode() if isinstance(text, bytes) else text)
            sid = specimen_id(scene)
            spec = root / "specimens" / f"{sid}.h5"
            if not spec.exists():
                continue
            with h5py.File(spec, "r") as s:
                start = int(s["state"].attrs["step"])
            loading_start = int(f["series/step"][int(a["loading_start_row"])])
            threads = int(a["threads"])
            cpu = _benchmark_cpu(res.with_name("benchmark.tsv"))
            seconds = cpu if threads == 1 and cpu else float(a["wall_time_s"])
            out.append(
                dict(
                    rule="run",
                    name=f"{res.parts[-3]}/{res.parts[-2]}",
                    kind=grain_kind(scene),
                    threads=threads,
                    spheres=int(a["sphere_count"]),
                    steps=int(a["steps"]) - start,
                    seconds=seconds,
                    scene=scene,
                    per_min_step=(loading_start - start) / solver_estimate(scene, triax)["friction_switch_min_steps"],
                )
            )
    for spec in sorted(root.glob("specimens/*.h5")):
        scene_file = spec.with_suffix(".yaml")
        if not scene_file.exists():
            continue
        scene = strict_yaml.load_file(scene_file)
        with h5py.File(spec, "r") as s:
            trials = len(s["driver"].attrs.get("search_friction_deg", []))
            if trials > 0:  # only the trials: each trial's steps count from zero
                out.append(dict(rule="search", name=spec.stem, trials=trials))
                continue
            steps = int(s["state"].attrs["step"])
            spheres = int(s["state/radius"].shape[0])
            wall = float(s.attrs["wall_time_s"])
        threads = _threads_of(spec.with_suffix(".log")) or 1
        cpu = _benchmark_cpu(spec.with_suffix(".benchmark.tsv"))
        seconds = cpu if threads == 1 and cpu else wall
        est = solver_estimate(scene, triax)
        out.append(
            dict(
                rule="prepare",
                name=spec.stem,
                kind=grain_kind(scene),
                threads=threads,
                spheres=spheres,
                steps=steps,
                seconds=seconds,
                scene=scene,
                per_compression_step=steps / est["preparation_compression_steps"],
            )
        )
    return out


def fit(results_dirs, triax=None) -> tuple[list[dict], float, list[dict]]:
    """Rates per (kind, threads, spheres) of the run jobs (median over jobs),
    and the medians of the preparation's coefficients (CostModel)."""
    jobs = []
    for d in results_dirs:
        for j in measured_jobs(d, triax):
            j["folder"] = str(d)
            jobs.append(j)
    groups: dict[tuple, list[dict]] = {}
    for j in jobs:
        if j["rule"] == "run" and j["seconds"] > 0:
            groups.setdefault((j["kind"], j["threads"], j["spheres"]), []).append(j)
    rates = []
    for (kind, threads, spheres), js in sorted(groups.items()):
        rate = statistics.median(j["steps"] * j["spheres"] / j["seconds"] for j in js)
        folders = sorted({j["folder"] for j in js})
        rates.append(
            dict(
                kind=kind,
                threads=threads,
                spheres=spheres,
                sphere_steps_per_s=float(f"{rate:.3g}"),
                source=f"{FIT_SOURCE} {', '.join(folders)}: median of {len(js)} jobs "
                f"({', '.join(j['name'] for j in js)}); CPU time of the benchmark file "
                "with its unsampled tail (one thread), else the solver's wall_time_s",
            )
        )
    ratios = [j["per_compression_step"] for j in jobs if j["rule"] == "prepare"]
    switch = [j["per_min_step"] for j in jobs if j["rule"] == "run"]
    # A preparation steps a loose packing, cheaper than the loading's: its
    # rate over the loading's at its size (the rates just fitted, else the model's).
    model = CostModel.from_dict({**CostModel.load().raw, "rates": rates} if rates else CostModel.load().raw)
    speed = [
        j["steps"] * j["spheres"] / j["seconds"] / model.rate(j["kind"], j["threads"], j["spheres"])
        for j in jobs
        if j["rule"] == "prepare" and j["seconds"] > 0
    ]
    med = lambda v: statistics.median(v) if v else float("nan")  # noqa: E731
    return (
        rates,
        {
            "steps_per_compression_step": med(ratios),
            "friction_switch_per_min_step": med(switch),
            "rate_factor": med(speed),
            "search_trials": med([j["trials"] for j in jobs if j["rule"] == "search"]),
        },
        [j for j in jobs if j["rule"] != "search"],
    )


HEADER = """\
# The cost model of python -m triaxdem.cost (estimate, and the SLURM runtime
# of each prepare and run job, rules/simulate.smk). Every number says where it
# came from; `python -m triaxdem.cost fit results/<scale> --write` replaces
# the rates whose source starts with "fit:" and the preparation ratio by
# those measured in the given results folders, and keeps the others.
#
# rates: sphere-steps per second of one job (a cluster's member spheres
#   count), by grain kind (spheres: set SM; clusters: C6 and the mixtures),
#   OpenMP threads and specimen size (spheres); interpolated in log-log
#   between sizes, the nearest kept beyond them.
# preparation: stage 0 settles, so its steps are modelled: the steps to
#   close the grid box onto the specimen at the wall speed (the solver
#   reports them) x steps_per_compression_step, x search_trials when the
#   preparation friction is searched; stage 1 (in the run job) its minimum,
#   three wave crossings (the solver reports it), x friction_switch_per_min_step.
#   A preparation's rate is rate_factor x the loading's at its size (rates
#   are the loading's: dense packings, as the benchmarks step).
# runtime: a SLURM job asks for margin x its estimate, at least floor_minutes.
"""


def write_model(path: Path, raw: dict) -> None:
    tmp = path.with_suffix(path.suffix + ".tmp")
    tmp.write_text(HEADER + yaml.safe_dump(raw, sort_keys=False, width=100, allow_unicode=True))
    tmp.replace(path)


# ---- command line ----------------------------------------------------------


class _Parser(argparse.ArgumentParser):
    def error(self, message):  # one line, exit 2
        print(f"cost: error: {message}", file=sys.stderr)
        sys.exit(2)


def _positive_int(text: str) -> int:
    try:
        v = int(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a whole number: {text!r}") from None
    if v < 1:
        raise argparse.ArgumentTypeError(f"must be at least 1, not {v}")
    return v


def main(argv=None) -> int:
    ap = _Parser(prog="python -m triaxdem.cost", description=__doc__.splitlines()[0])
    ap.add_argument("--model", default=str(COST_MODEL), help="cost model file (default config/cost_model.yaml)")
    ap.add_argument("--triax", help="the solver (default: config/config.yaml's triax)")
    sub = ap.add_subparsers(dest="command", required=True, parser_class=_Parser)
    e = sub.add_parser("estimate", help="print the estimated CPU hours and wall time of a scale")
    e.add_argument("--scale", required=True, help=", ".join(SCALES))
    e.add_argument("--cores", type=_positive_int, default=2)
    e.add_argument("--threads-per-run", type=_positive_int, default=1)
    e.add_argument("--target", default="all", help="all (default) or one study")
    e.add_argument("--jobs", action="store_true", help="also list every job")
    f = sub.add_parser("fit", help="measure the rates and the preparation ratio from results folders")
    f.add_argument("results", nargs="+")
    f.add_argument("--write", action="store_true", help="write them into the model file")
    r = sub.add_parser("runtime", help="the SLURM runtime (minutes) of one job")
    r.add_argument("--scale", required=True)
    r.add_argument("--threads-per-run", type=_positive_int, default=1)
    r.add_argument("rule", choices=["prepare", "run"])
    r.add_argument("name", help="specimen id (prepare) or study/case (run)")
    a = ap.parse_args(argv)
    try:
        if a.command == "estimate":
            model = CostModel.load(a.model)
            est = estimate(a.scale, a.cores, a.threads_per_run, a.target, model, a.triax)
            print(table(est))
            if a.jobs:
                print("\n| job | name | spheres | steps | time |\n|---|---|---|---|---|")
                for j in est.specimens + est.runs:
                    print(f"| {j.rule} | {j.name} | {j.spheres} | {j.steps:.4g} | {hms(j.seconds)} |")
        elif a.command == "runtime":
            print(job_runtime_minutes(a.scale, a.rule, a.name, a.threads_per_run, a.triax, CostModel.load(a.model)))
        else:
            rates, prep, jobs = fit(a.results, a.triax)
            if not jobs:
                raise CostError(f"no finished prepare or run job in {', '.join(a.results)}")
            print("| job | name | kind | threads | spheres | steps | time s | sphere-steps/s |")
            print("|---|---|---|---|---|---|---|---|")
            for j in jobs:
                rate = j["steps"] * j["spheres"] / j["seconds"] if j["seconds"] > 0 else float("nan")
                print(
                    f"| {j['rule']} | {j['name']} | {j['kind']} | {j['threads']} | {j['spheres']} | {j['steps']} "
                    f"| {j['seconds']:.2f} | {rate:.3g} |"
                )
            print()
            print(yaml.safe_dump({"rates": rates, "preparation": prep}, sort_keys=False, width=100))
            if a.write:
                path = Path(a.model)
                model = CostModel.load(path)
                raw = dict(model.raw)
                raw["rates"] = [x for x in raw["rates"] if not str(x["source"]).startswith(FIT_SOURCE)] + rates
                what = {
                    "steps_per_compression_step": "the specimens without a search",
                    "friction_switch_per_min_step": "the runs (stage 1; copies left out)",
                    "rate_factor": "the specimens: their rate over the loading's at their size",
                    "search_trials": "the specimens whose preparation friction was searched",
                }
                for key, value in prep.items():
                    if math.isfinite(value):
                        source = f"{FIT_SOURCE} {', '.join(a.results)}: median over {what[key]}"
                        raw["preparation"][key] = {"value": float(f"{value:.3g}"), "source": source}
                CostModel.from_dict(raw, str(path))
                write_model(path, raw)
                print(f"wrote {path}")
    except CostError as err:
        print(f"cost: error: {err}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
