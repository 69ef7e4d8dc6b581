"""Shared helpers for tests that run the `triax` executable."""
import os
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
    return subprocess.run([triax_bin(), *map(str, args)], capture_output=True, text=True, check=check,
                          env=triax_env(), **kw)
