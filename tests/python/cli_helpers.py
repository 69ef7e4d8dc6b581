"""Shared helpers for tests that run the `triax` executable."""
import os
import subprocess
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
TINY_SCENE = REPO / "tests" / "data" / "tiny.yaml"


def triax_bin() -> str:
    return os.environ.get("TRIAX_BIN", str(REPO / "build" / "solver" / "triax"))


def triax(*args, check=False, **kw):
    return subprocess.run([triax_bin(), *map(str, args)], capture_output=True, text=True, check=check, **kw)
