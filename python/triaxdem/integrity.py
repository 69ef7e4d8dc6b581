"""Integrity of the workflow's HDF5 files: a SHA-256 side file beside each
specimen and result, written when the job that made it finishes, and checked
when the workflow starts.

Why: a damaged specimen (truncated by a full disk, altered by hand) used to
reach a loading job, which failed; Snakemake then deleted that job's good
result, and every rerun failed again until the specimen was deleted by hand.
With its modification time kept, the damage went unseen. Now the workflow
moves a damaged file aside (``NAME.damaged``) before it plans, so the job that
makes it runs again, and what depends on it is re-made from a sound copy.

    python -m triaxdem.integrity write FILE    # FILE.sha256, as sha256sum writes it
    python -m triaxdem.integrity check DIR     # list damaged files, change nothing
"""

from __future__ import annotations

import argparse
import hashlib
import os
import sys
from pathlib import Path

SUFFIX = ".sha256"
DAMAGED = ".damaged"
# Files made beside a result that go with it (the XDMF points into result.h5).
SIBLINGS = (".xdmf",)


def side_file(path: Path) -> Path:
    return path.with_name(path.name + SUFFIX)


def sha256(path: Path) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


def write(path: Path) -> Path:
    """Write PATH.sha256 (sha256sum's format), atomically."""
    path = Path(path)
    out = side_file(path)
    tmp = out.with_name(out.name + ".tmp")
    tmp.write_text(f"{sha256(path)}  {path.name}\n")
    os.replace(tmp, out)
    return out


def damage(path: Path) -> str | None:
    """Why PATH is damaged, or None when it is sound. Without a side file
    (made before side files existed) the test is that HDF5 can open it and
    read every dataset."""
    path = Path(path)
    sf = side_file(path)
    if sf.exists():
        fields = sf.read_text().split()
        if not fields:
            return f"{sf} is empty"
        if sha256(path) != fields[0]:
            return f"its SHA-256 differs from {sf.name}"
        return None
    try:
        import h5py

        with h5py.File(path, "r") as f:
            f.visititems(lambda _n, obj: obj[()] if isinstance(obj, h5py.Dataset) else None)
    except Exception as e:  # any failure to read is damage
        return f"HDF5 cannot read it ({type(e).__name__}: {str(e).splitlines()[0] if str(e) else ''})"
    return None


def workflow_files(results: Path):
    """The files whose damage the workflow repairs: specimens and results."""
    results = Path(results)
    yield from sorted(results.glob("*/specimens/*.h5"))
    yield from sorted(results.glob("*/*/*/result.h5"))


def quarantine(path: Path) -> None:
    """Move PATH aside as PATH.damaged (replacing an older one); its side file
    and its siblings go, so that nothing stale is left to be mistaken for it."""
    path = Path(path)
    os.replace(path, path.with_name(path.name + DAMAGED))
    for p in [side_file(path)] + [path.with_suffix(s) for s in SIBLINGS]:
        p.unlink(missing_ok=True)


def repair(results: Path, move: bool = True, log=sys.stderr) -> list[tuple[Path, str]]:
    """Check every specimen and result under RESULTS; move the damaged ones
    aside when MOVE (the workflow then re-makes them). Returns (path, why)."""
    found = []
    for p in workflow_files(results):
        why = damage(p)
        if why is None:
            continue
        found.append((p, why))
        if move:
            quarantine(p)
            print(f"triaxdem.integrity: {p} is damaged ({why}): moved to {p.name}{DAMAGED}, to be made again", file=log)
        else:
            print(f"triaxdem.integrity: {p} is damaged ({why}): a real run moves it aside and makes it again", file=log)
    return found


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m triaxdem.integrity", description=__doc__.split("\n\n")[0])
    sub = ap.add_subparsers(dest="command", required=True)
    w = sub.add_parser("write", help="write FILE.sha256")
    w.add_argument("file", type=Path)
    c = sub.add_parser("check", help="list the damaged specimens and results under DIR; change nothing")
    c.add_argument("dir", type=Path)
    a = ap.parse_args(argv)
    if a.command == "write":
        if not a.file.is_file():
            print(f"triaxdem.integrity: {a.file}: no such file", file=sys.stderr)
            return 2
        write(a.file)
        return 0
    return 1 if repair(a.dir, move=False) else 0


if __name__ == "__main__":
    sys.exit(main())
