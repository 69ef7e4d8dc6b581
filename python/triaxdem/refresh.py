"""Put a results folder right before Snakemake plans it: damaged specimens and
results moved aside, scene files that a study or scale change left stale
composed again. scripts/snakemake.sh runs it before every Snakemake command
(the workflow itself moves and writes nothing while it is parsed).

    python -m triaxdem.refresh [--root CHECKOUT] [--results DIR] [--list]
    python -m triaxdem.refresh [--root CHECKOUT] -- SNAKEMAKE_ARGS...

A damaged specimen or result (its SHA-256 side file disagrees, or HDF5 cannot
read it) is moved aside (triaxdem.integrity): a result is then made again, a
specimen when a job next needs it, instead of a job that reads it failing (and
Snakemake deleting that job's good result). A stale scene file is written anew
(atomically), so that its run, older than it now, is made again: the scene
rule has no input files to say so, so Snakemake would keep it and its run
(removing it would not do: Snakemake leaves a missing input alone while the
output that needs it exists). A scene file that differs only by keys its mode
never read is the same run: it is rewritten with its times kept and its run
stays. With --list (and for the Snakemake invocations that change nothing:
dry runs, summaries, graphs, lint, listings) both are only listed."""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

from . import integrity
from . import plan as job_plan
from . import scene as scenes

# Snakemake's flags of the invocations that change nothing.
_ONLY_PLANS = (
    "dryrun",
    "summary",
    "detailed_summary",
    "lint",
    "dag",
    "rulegraph",
    "filegraph",
    "d3dag",
    "list_rules",
    "list_target_rules",
    "list_changes",
    "list_untracked",
    "print_compilation",
)


def stale_scenes(plan: job_plan.Plan, results_root: Path):
    """(path, text now) of each scene file under results_root that differs
    from what its study, case and scale compose to now."""
    for path in sorted(Path(results_root).glob("*/*/*/scene.yaml")):
        scale, study, case = path.parts[-4:-1]
        if scale in plan.scale and study in plan.study and case in plan.study[study]["cases"]:
            text = plan.scene_text(study, case, scale)
            if path.read_text() != text:
                yield path, text


def _write(path: Path, text: str, keep_times: bool) -> None:
    times = path.stat()
    tmp = path.with_suffix(".yaml.tmp")
    tmp.write_text(text)
    if keep_times:
        os.utime(tmp, ns=(times.st_atime_ns, times.st_mtime_ns))
    tmp.replace(path)


def refresh(root: Path, results: Path, move: bool = True, log=sys.stderr) -> None:
    """Damaged files moved aside and stale scenes written anew under
    `results` (by the plan of the checkout at `root`); only listed unless move."""
    integrity.repair(results, move=move, log=log)
    plan = job_plan.of(Path(root))
    for path, text in stale_scenes(plan, results):
        scale, study, case = path.parts[-4:-1]
        if scenes.only_keys_that_do_not_apply_dropped(path.read_text(), study, case, scale, plan.root):
            # Composed before the keys its mode does not read were left out (the
            # solver now refuses them): the same run, so its times are kept.
            if move:
                _write(path, text, keep_times=True)
            continue
        verb = "composed again" if move else "would be composed again"
        print(
            f"{path}: stale (its study or scale changed since it was composed): {verb}; its run is made again", file=log
        )
        if move:
            _write(path, text, keep_times=False)


def snakemake_changes_nothing(args: list[str]) -> tuple[bool, str | None]:
    """Whether a Snakemake command line only plans, and its --directory."""
    from snakemake.cli import get_argument_parser

    try:
        parsed, _ = get_argument_parser().parse_known_args(args)
    except SystemExit:  # --help, --version, or arguments Snakemake refuses: it says so itself
        return True, None
    return any(getattr(parsed, f, False) for f in _ONLY_PLANS), getattr(parsed, "directory", None)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m triaxdem.refresh", description=__doc__.split("\n\n")[0])
    ap.add_argument("--root", type=Path, default=job_plan.REPO, help="the checkout whose studies and scales compose")
    ap.add_argument("--results", type=Path, default=None, help="the results folder (default: results)")
    ap.add_argument("--list", action="store_true", help="list what is damaged or stale; change nothing")
    ap.add_argument("snakemake", nargs="*", help="after --: the Snakemake command line that follows")
    a = ap.parse_args(argv)
    move = not a.list
    results = a.results or Path("results")
    if a.snakemake:
        only_plans, directory = snakemake_changes_nothing(a.snakemake)
        move = move and not only_plans
        if a.results is None and directory:
            results = Path(directory) / "results"
    if results.is_dir():
        refresh(a.root, results, move=move)
    return 0


if __name__ == "__main__":
    sys.exit(main())
