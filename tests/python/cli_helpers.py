"""Shared helpers for tests that run the `triax` executable."""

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


def snakemake_smoke(*extra):
    """Run the workflow's smoke target with this checkout's triax."""
    import sys

    snakemake = str(Path(sys.executable).parent / "snakemake")
    return subprocess.run(
        [snakemake, "smoke", *extra, "--cores", "2", "--config", f"triax={triax_bin()}"],
        cwd=REPO,
        capture_output=True,
        text=True,
        env=triax_env(),
    )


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
