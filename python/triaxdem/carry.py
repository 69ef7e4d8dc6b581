"""Carry a workflow's results from one machine to the next.

    python -m triaxdem.carry save results/paper ARCHIVE [--producer TEXT]
    python -m triaxdem.carry restore ARCHIVE results/paper
    python -m triaxdem.carry list ARCHIVE

A profile such as `paper` takes longer than one sitting, and a sitting may end
on a machine the next one does not get. `save` packs everything a stopped
workflow leaves under results/<scale> (specimens, results, benchmark files,
logs, and the checkpoints and search journals of the jobs that were killed)
into gzip'd tar parts of at most 40 MiB with a manifest (every file's size,
SHA-256 and modification time, every part's SHA-256, who produced them), to
be put on storage the next machine reaches (results are not kept in git).
`restore` checks every part and file against the manifest and puts the files
back with their modification times, which is what lets Snakemake see them as
up to date; a killed job then resumes from its
checkpoint (`snakemake ... --rerun-incomplete`, the same `triax=` path).

Nothing is written half: the archive is built in a temporary folder and
renamed; restored files are written to temporary names and renamed. A file
already at the destination is kept when identical and refused otherwise
(`--overwrite` replaces it).
"""

from __future__ import annotations

import argparse
import io
import json
import os
import shutil
import sys
import tarfile
import tempfile
import time
from pathlib import Path

from triaxdem.integrity import sha256

MANIFEST = "MANIFEST.json"
PART_BYTES = 40 * 1024 * 1024  # under the 50 MB a git host warns about
FORMAT = 1


class CarryError(Exception):
    """One line naming the archive, part or file."""


def replace_directory(new: Path, dest: Path) -> None:
    """Put the finished directory `new` at `dest` (beside it, same file
    system), the old `dest` moved aside first and removed last, so that a
    reader sees the old or the new one, never half of either."""
    if dest.exists():
        old = dest.with_name(dest.name + ".old.carry-tmp")
        dest.rename(old)
        new.rename(dest)
        shutil.rmtree(old)
    else:
        new.rename(dest)


def _files_under(root: Path) -> list[Path]:
    """Regular files below root, relative, sorted; hidden files and folders skipped."""
    out = []
    for dirpath, dirnames, filenames in os.walk(root):
        dirnames[:] = sorted(d for d in dirnames if not d.startswith("."))
        for name in sorted(filenames):
            if name.startswith(".") or name.endswith(".carry-tmp"):
                continue
            p = Path(dirpath) / name
            if p.is_file() and not p.is_symlink():
                out.append(p.relative_to(root))
    return out


class _PartWriter(io.RawIOBase):
    """A write-only stream cut into numbered files of at most PART_BYTES."""

    def __init__(self, folder: Path, part_bytes: int):
        self.folder, self.part_bytes = folder, part_bytes
        self.names: list[str] = []
        self._fh = None
        self._left = 0

    def writable(self):
        return True

    def write(self, data):
        view = memoryview(data)
        while view:
            if self._left == 0:
                if self._fh:
                    self._fh.close()
                name = f"part-{len(self.names):03d}.tar.gz"
                self.names.append(name)
                self._fh = open(self.folder / name, "wb")
                self._left = self.part_bytes
            n = min(self._left, len(view))
            self._fh.write(view[:n])
            self._left -= n
            view = view[n:]
        return len(data)

    def close(self):
        if self._fh:
            self._fh.close()
            self._fh = None
        super().close()


def save(results_dir, archive_dir, producer: str = "", part_bytes: int = PART_BYTES) -> dict:
    """Pack results_dir into archive_dir (replaced as a whole); returns the manifest."""
    root, dest = Path(results_dir), Path(archive_dir)
    if not root.is_dir():
        raise CarryError(f"{root}: no such results directory")
    files = _files_under(root)
    if not files:
        raise CarryError(f"{root}: nothing to carry (no files)")
    dest.parent.mkdir(parents=True, exist_ok=True)
    tmp = Path(tempfile.mkdtemp(prefix=dest.name + ".", suffix=".carry-tmp", dir=dest.parent))
    try:
        entries = []
        writer = _PartWriter(tmp, part_bytes)
        with (
            io.BufferedWriter(writer, buffer_size=1 << 20) as stream,
            tarfile.open(fileobj=stream, mode="w|gz", format=tarfile.PAX_FORMAT) as tar,
        ):
            for rel in files:
                p = root / rel
                st = p.stat()
                entries.append(
                    {"path": rel.as_posix(), "bytes": st.st_size, "sha256": sha256(p), "mtime_ns": st.st_mtime_ns}
                )
                tar.add(p, arcname=rel.as_posix(), recursive=False)
        manifest = {
            "format": FORMAT,
            "created_utc": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
            "source": str(root),
            "producer": producer,
            "files": entries,
            "parts": [{"name": n, "bytes": (tmp / n).stat().st_size, "sha256": sha256(tmp / n)} for n in writer.names],
        }
        (tmp / MANIFEST).write_text(json.dumps(manifest, indent=1) + "\n")
        replace_directory(tmp, dest)
        return manifest
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise


def read_manifest(archive_dir) -> dict:
    path = Path(archive_dir) / MANIFEST
    try:
        manifest = json.loads(path.read_text())
    except FileNotFoundError:
        raise CarryError(f"{path}: no such manifest (not a carry archive)") from None
    except json.JSONDecodeError as e:
        raise CarryError(f"{path}: not JSON ({e.msg} at line {e.lineno})") from None
    if not isinstance(manifest, dict) or manifest.get("format") != FORMAT:
        raise CarryError(
            f"{path}: unknown format {manifest.get('format') if isinstance(manifest, dict) else None!r}"
            f" (this reader knows {FORMAT})"
        )
    for key in ("files", "parts"):
        if not isinstance(manifest.get(key), list):
            raise CarryError(f"{path}: key {key!r} missing or not a list")
    return manifest


class _PartReader(io.RawIOBase):
    def __init__(self, paths: list[Path]):
        self._paths, self._fh = list(paths), None

    def readable(self):
        return True

    def readinto(self, buf):
        while True:
            if self._fh is None:
                if not self._paths:
                    return 0
                self._fh = open(self._paths.pop(0), "rb")
            n = self._fh.readinto(buf)
            if n:
                return n
            self._fh.close()
            self._fh = None


def restore(archive_dir, results_dir, overwrite: bool = False) -> list[str]:
    """Unpack archive_dir into results_dir; returns the paths written."""
    archive, root = Path(archive_dir), Path(results_dir)
    manifest = read_manifest(archive)
    for part in manifest["parts"]:
        p = archive / part["name"]
        if not p.is_file():
            raise CarryError(f"{p}: part missing")
        if p.stat().st_size != part["bytes"] or sha256(p) != part["sha256"]:
            raise CarryError(f"{p}: size or SHA-256 differs from {archive / MANIFEST}")
    expected = {e["path"]: e for e in manifest["files"]}
    for rel, e in expected.items():
        target = root / rel
        if Path(rel).is_absolute() or ".." in Path(rel).parts:
            raise CarryError(f"{archive / MANIFEST}: file {rel!r} is outside the destination")
        if target.exists() and not overwrite and sha256(target) != e["sha256"]:
            raise CarryError(f"{target}: exists and differs from the archive's (--overwrite replaces it)")
    root.mkdir(parents=True, exist_ok=True)
    staging = Path(tempfile.mkdtemp(prefix=".restore.", suffix=".carry-tmp", dir=root))
    written = []
    try:
        reader = io.BufferedReader(_PartReader([archive / p["name"] for p in manifest["parts"]]), 1 << 20)
        with tarfile.open(fileobj=reader, mode="r|gz") as tar:
            for member in tar:
                if member.name not in expected:
                    raise CarryError(f"{archive}: holds {member.name!r}, which its manifest does not list")
                tar.extract(member, staging, filter="data")
        for rel, e in expected.items():
            got = staging / rel
            if not got.is_file():
                raise CarryError(f"{archive}: {rel} is in the manifest but not in the parts")
            if got.stat().st_size != e["bytes"] or sha256(got) != e["sha256"]:
                raise CarryError(f"{archive}: {rel} differs from its manifest entry")
        for rel, e in expected.items():
            target = root / rel
            if target.exists() and sha256(target) == e["sha256"]:
                os.utime(target, ns=(e["mtime_ns"], e["mtime_ns"]))
                continue
            target.parent.mkdir(parents=True, exist_ok=True)
            os.replace(staging / rel, target)
            os.utime(target, ns=(e["mtime_ns"], e["mtime_ns"]))
            written.append(rel)
    except tarfile.TarError as e:
        raise CarryError(f"{archive}: broken archive ({e})") from None
    finally:
        shutil.rmtree(staging, ignore_errors=True)
    return written


def _size(n: int) -> str:
    return f"{n / 1024 / 1024:.1f} MiB"


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="python -m triaxdem.carry", description=__doc__.splitlines()[0])
    sub = ap.add_subparsers(dest="command", required=True)
    s = sub.add_parser("save", help="pack results/<scale> into an archive folder")
    s.add_argument("results_dir")
    s.add_argument("archive_dir")
    s.add_argument("--producer", default="", help="what made the results (commit, binary, command)")
    r = sub.add_parser("restore", help="unpack an archive folder into results/<scale>")
    r.add_argument("archive_dir")
    r.add_argument("results_dir")
    r.add_argument("--overwrite", action="store_true", help="replace files that differ")
    ls = sub.add_parser("list", help="what an archive holds")
    ls.add_argument("archive_dir")
    a = ap.parse_args(argv)
    try:
        if a.command == "save":
            m = save(a.results_dir, a.archive_dir, a.producer)
            print(
                f"carry: {len(m['files'])} files ({_size(sum(e['bytes'] for e in m['files']))}) -> "
                f"{a.archive_dir}: {len(m['parts'])} parts, {_size(sum(p['bytes'] for p in m['parts']))}"
            )
        elif a.command == "restore":
            written = restore(a.archive_dir, a.results_dir, a.overwrite)
            total = len(read_manifest(a.archive_dir)["files"])
            print(
                f"carry: {len(written)} files written into {a.results_dir}, "
                f"{total - len(written)} were there already, identical"
            )
        else:
            m = read_manifest(a.archive_dir)
            print(f"created {m['created_utc']} from {m['source']}; producer: {m['producer'] or '-'}")
            for e in m["files"]:
                print(f"{e['bytes']:>12}  {e['path']}")
    except (CarryError, OSError) as e:
        print(f"carry: error: {e}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
