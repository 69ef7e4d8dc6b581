"""How long a profile's simulations took, from the workflow's `benchmark:` files.

    python -m triaxdem.profile_time results/fast [--cores 2] [--csv out.csv]

Every `prepare` job writes results/<scale>/specimens/<key>.benchmark.tsv and
every `run` job results/<scale>/<study>/<case>/benchmark.tsv (Snakemake's
columns: `s` wall seconds, `cpu_time` CPU seconds, `max_rss` MB, ...). This
sums them per rule and estimates the profile's wall time on N cores.

Why CPU time and not `s`: a job's wall time counts whatever else the machine
did meanwhile (another job on the same core, or a stopped process), its CPU
time only the job itself. A single-thread job alone on a core takes its CPU
time in wall time, so N cores working through single-thread jobs need about
sum(job time) / N, and never less than the longest job: that is the estimate
printed. A job that was killed and resumed has a benchmark file of its last
process only (the earlier processes' time is not in it); such jobs are
counted and reported. For them the solver's own clock is read instead: every
state and result file carries `wall_time_s`, the wall time of all the
processes that made it (a checkpoint hands it on), so a resumed job counts as
max(its last process's CPU time, that total). That total is wall time: stop
such a run with SIGTERM and start it again (a checkpoint), not SIGSTOP, or the
pause is counted.

Which specimens count: those some scene of the profile uses, by the
workflow's specimen id of each results/<scale>/<study>/<case>/scene.yaml
(triaxdem.specimen_key). A specimen no scene uses any more (left over from
earlier settings of a scale) is listed apart and not counted. Without any
scene.yaml every specimen counts. A run cannot start before its specimen is
prepared, so the estimate is also never below the longest chain of a
specimen and one of its runs.
"""

from __future__ import annotations

import argparse
import csv
import sys
from dataclasses import dataclass
from pathlib import Path


@dataclass
class JobTime:
    rule: str  # "prepare" or "run"
    name: str  # specimen key, or study/case
    wall_s: float  # Snakemake's `s`
    cpu_s: float  # Snakemake's `cpu_time`
    max_rss_mb: float
    resumed: bool  # a checkpoint of an earlier process was there
    solver_wall_s: float = 0.0  # the output file's `wall_time_s`: all its processes (0: no output yet)
    specimen: str = ""  # a run: the specimen id its scene needs ("" unknown); a prepare job: its own id
    used: bool = True  # a prepare job: some scene of the profile uses its specimen

    @property
    def time_s(self) -> float:
        """The job's time: its CPU time, or for a resumed job the solver's total if larger."""
        return max(self.cpu_s, self.solver_wall_s) if self.resumed else self.cpu_s


def read_benchmark(path: Path) -> dict[str, float]:
    """The last row of a Snakemake benchmark file: `s`, `cpu_time`, `max_rss`."""
    with open(path, newline="") as fh:
        rows = list(csv.DictReader(fh, delimiter="\t"))
    if not rows:
        raise ValueError(f"{path}: no row")
    row = rows[-1]  # one row per repeat; the workflow runs each job once

    def number(key):
        try:
            return float(row[key])
        except (KeyError, TypeError, ValueError):
            raise ValueError(f"{path}: column {key!r} missing or not a number") from None

    return {"s": number("s"), "cpu_time": number("cpu_time"), "max_rss": number("max_rss")}


def _was_resumed(log: Path) -> bool:
    """The solver's log says so when it picks up an earlier process's state."""
    try:
        text = log.read_text(errors="replace")
    except OSError:
        return False
    return "resum" in text


def _solver_wall_s(output: Path) -> float:
    """`wall_time_s` of a state or result file (0 when the job wrote none yet)."""
    if not output.is_file():
        return 0.0
    import h5py

    try:
        with h5py.File(output, "r") as f:
            return float(f.attrs.get("wall_time_s", 0.0))
    except OSError as e:
        raise ValueError(f"{output}: not a readable HDF5 file ({e})") from None


def scene_specimens(root: Path) -> dict[str, str]:
    """study/case -> the specimen id its scene.yaml needs."""
    import yaml

    from . import strict_yaml
    from .specimen_key import specimen_id

    out = {}
    for path in sorted(root.glob("*/*/scene.yaml")):
        if path.parts[-3] == "specimens":
            continue
        try:
            scene = strict_yaml.load(path.read_text())
        except (OSError, yaml.YAMLError) as e:
            raise ValueError(f"{path}: not a readable scene ({e})") from None
        if not isinstance(scene, dict):
            raise ValueError(f"{path}: not a scene (a mapping of keys)")
        out[f"{path.parts[-3]}/{path.parts[-2]}"] = specimen_id(scene)
    return out


def collect(results_dir) -> list[JobTime]:
    root = Path(results_dir)
    if not root.is_dir():
        raise FileNotFoundError(f"{root}: no such results directory")
    needs = scene_specimens(root)
    used = set(needs.values())
    jobs = []
    for path in sorted(root.glob("specimens/*.benchmark.tsv")):
        b = read_benchmark(path)
        key = path.name[: -len(".benchmark.tsv")]
        jobs.append(
            JobTime(
                "prepare",
                key,
                b["s"],
                b["cpu_time"],
                b["max_rss"],
                _was_resumed(path.with_name(key + ".log")),
                _solver_wall_s(path.with_name(key + ".h5")),
                specimen=key,
                used=not needs or key in used,
            )
        )
    for path in sorted(root.glob("*/*/benchmark.tsv")):
        if path.parts[-3] == "specimens":
            continue
        b = read_benchmark(path)
        name = f"{path.parts[-3]}/{path.parts[-2]}"
        jobs.append(
            JobTime(
                "run",
                name,
                b["s"],
                b["cpu_time"],
                b["max_rss"],
                _was_resumed(path.with_name("run.log")),
                _solver_wall_s(path.with_name("result.h5")),
                specimen=needs.get(name, ""),
            )
        )
    return jobs


def counted(jobs: list[JobTime]) -> list[JobTime]:
    """The jobs of the profile: all but specimens no scene uses."""
    return [j for j in jobs if j.used]


def estimate_wall_s(jobs: list[JobTime], cores: int) -> float:
    """sum(job time) / cores, at least the longest job and the longest chain
    of a specimen and one of its runs (unused specimens left out)."""
    jobs = counted(jobs)
    if not jobs:
        return 0.0
    prepare = {j.specimen: j.time_s for j in jobs if j.rule == "prepare"}
    chain = max(j.time_s + (prepare.get(j.specimen, 0.0) if j.rule == "run" else 0.0) for j in jobs)
    return max(sum(j.time_s for j in jobs) / cores, chain)


def _hms(seconds: float) -> str:
    s = int(round(seconds))
    return f"{s // 3600} h {s % 3600 // 60:02d} min" if s >= 3600 else f"{s // 60} min {s % 60:02d} s"


def summary(jobs: list[JobTime], cores: int) -> str:
    lines = [
        "| rule | jobs | resumed | time (CPU; resumed: solver total) | wall time (as run, last process) "
        "| longest job |",
        "|---|---|---|---|---|---|",
    ]
    for rule in ("prepare", "run"):
        js = [j for j in counted(jobs) if j.rule == rule]
        if not js:
            continue
        longest = max(js, key=lambda j: j.time_s)
        lines.append(
            f"| {rule} | {len(js)} | {sum(j.resumed for j in js)} | {_hms(sum(j.time_s for j in js))} | "
            f"{_hms(sum(j.wall_s for j in js))} | {_hms(longest.time_s)} ({longest.name}) |"
        )
    lines.append("")
    unused = [j for j in jobs if not j.used]
    if unused:
        lines.append(
            f"not counted: {len(unused)} specimens no scene here uses (left over from earlier settings), "
            f"{_hms(sum(j.time_s for j in unused))}: {', '.join(j.name for j in unused)}"
        )
        lines.append("")
    lines.append(
        f"estimated wall time on {cores} cores, one single-thread job per core: {_hms(estimate_wall_s(jobs, cores))}"
    )
    return "\n".join(lines)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("results_dir", help="results/<scale> of a workflow run")
    ap.add_argument("--cores", type=int, default=2)
    ap.add_argument("--csv", help="also write every job's times here")
    a = ap.parse_args(argv)
    if a.cores < 1:
        print("profile_time: error: --cores must be at least 1", file=sys.stderr)
        return 2
    try:
        jobs = collect(a.results_dir)
    except (OSError, ValueError) as e:
        print(f"profile_time: error: {e}", file=sys.stderr)
        return 1
    if not jobs:
        print(f"profile_time: error: {a.results_dir}: no benchmark.tsv of a prepare or run job", file=sys.stderr)
        return 1
    print(summary(jobs, a.cores))
    if a.csv:
        tmp = Path(a.csv + ".tmp")
        with open(tmp, "w", newline="") as fh:
            w = csv.writer(fh)
            w.writerow(
                [
                    "rule",
                    "name",
                    "wall_s",
                    "cpu_s",
                    "max_rss_mb",
                    "resumed",
                    "solver_wall_s",
                    "time_s",
                    "specimen",
                    "counted",
                ]
            )
            for j in jobs:
                w.writerow(
                    [
                        j.rule,
                        j.name,
                        j.wall_s,
                        j.cpu_s,
                        j.max_rss_mb,
                        int(j.resumed),
                        j.solver_wall_s,
                        j.time_s,
                        j.specimen,
                        int(j.used),
                    ]
                )
        tmp.replace(a.csv)
    return 0


if __name__ == "__main__":
    sys.exit(main())
