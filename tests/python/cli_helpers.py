"""Shared helpers for tests that run the `triax` executable."""

import dataclasses
import os
import shutil
import subprocess
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
TINY_SCENE = REPO / "tests" / "data" / "tiny.yaml"


def triax_bin() -> str:
    return os.environ.get("TRIAX_BIN", str(REPO / "build" / "solver" / "triax"))


def triax_env():
    """OpenMP threads sleep instead of spinning while they wait: a test machine
    may run other work beside the test."""
    env = dict(os.environ)
    env.setdefault("OMP_WAIT_POLICY", "PASSIVE")
    return env


def triax(*args, check=False, **kw):
    return subprocess.run(
        [triax_bin(), *map(str, args)], capture_output=True, text=True, check=check, env=triax_env(), **kw
    )


def run_scene(tmp_path_factory, name, scene, threads=2):
    """Run `scene` to a result file in a fresh temporary directory; the path."""
    out = tmp_path_factory.mktemp(name) / f"{name}.h5"
    r = triax("run", scene, "-o", out, "--threads", str(threads), "-q")
    assert r.returncode == 0, r.stderr
    return out


# The README's commands planned after the main job (smoke_checkout): each must
# find nothing to do. The How-do-I study command, the main target again, and
# the main target with the solver named by an absolute path (as the tests'
# TRIAX_BIN names it), which once replanned every job ("Params have changed").
PLANS_AFTER_SMOKE = {
    "study": ["--cores", "2", "grain_range"],
    "smoke": ["--cores", "2", "smoke"],
    "smoke, absolute solver path": ["--cores", "2", "smoke", "--config", "triax={checkout}/build/solver/triax"],
}


@dataclasses.dataclass
class SmokeRun:
    checkout: Path | None  # the copy the smoke target ran in, after its move
    results: Path  # its results/smoke
    plans: dict  # PLANS_AFTER_SMOKE name -> the dry run (subprocess.CompletedProcess)
    own_results: dict | None = None  # this checkout's results/ before the run (files_and_times)


def files_and_times(root):
    """Every file under `root` with its modification time (none: empty)."""
    return {str(p): p.stat().st_mtime_ns for p in Path(root).rglob("*") if p.is_file()}


def smoke_checkout(tmp):
    """Run the main job as scripts/smoke.sh does (scripts/snakemake.sh --cores 2
    smoke, default config) in a copy of this checkout under `tmp` whose venv
    is this checkout's and whose build/solver/triax is the solver under test
    (TRIAX_BIN), both by links; then move the copy to another folder and plan
    the PLANS_AFTER_SMOKE commands there with `-n`. Each test session runs
    the smoke workflow once, here."""
    own_results = files_and_times(REPO / "results")
    made = workflow_copy(tmp / "made" / "checkout")
    (made / ".venv").symlink_to(REPO / ".venv")
    (made / "build" / "solver").mkdir(parents=True)
    (made / "build" / "solver" / "triax").symlink_to(Path(triax_bin()).resolve())
    r = subprocess.run(
        [str(made / "scripts" / "snakemake.sh"), "--cores", "2", "smoke"],
        cwd=made,
        capture_output=True,
        text=True,
        env=triax_env(),
    )
    assert r.returncode == 0, (r.stdout + r.stderr)[-3000:]
    (tmp / "moved").mkdir()
    checkout = made.rename(tmp / "moved" / "checkout")  # a moved checkout must not replan
    plans = {}
    for name, args in PLANS_AFTER_SMOKE.items():
        args = [a.format(checkout=checkout) for a in args]
        plans[name] = subprocess.run(
            [str(checkout / "scripts" / "snakemake.sh"), *args, "-n"],
            cwd=checkout,
            capture_output=True,
            text=True,
            env=triax_env(),
        )
    return SmokeRun(checkout, checkout / "results" / "smoke", plans, own_results)


# What a copy of the workflow leaves behind: build products, results and
# Snakemake's own state of this checkout.
NOT_COPIED = {
    ".git",
    ".venv",
    "build",
    "results",
    ".snakemake",
    ".pytest_cache",
    "logs",
    "benchmarks",
    "__pycache__",
    "bench_run",
}


def workflow_copy(dest):
    """A copy of the workflow (Snakefile, rules, studies, config, scripts, ...)
    at `dest`, with its own empty results/ and .snakemake/. Snakemake commands
    that only read the workflow (dry runs, lint, list-rules) run there: in this
    checkout another test process may be running the smoke workflow at the
    same moment, and a dry run reads the lock files that run writes and
    deletes."""
    dest = Path(dest)
    dest.mkdir(parents=True, exist_ok=True)
    for p in REPO.iterdir():
        if p.name in NOT_COPIED:
            continue
        if p.is_dir():
            shutil.copytree(p, dest / p.name, symlinks=True, ignore=shutil.ignore_patterns(*NOT_COPIED))
        else:
            shutil.copy2(p, dest / p.name)
    return dest
