"""Carrying a workflow's results through the repository (triaxdem.carry)."""

import json
import os
import subprocess
import sys

import pytest

from triaxdem import carry


def _tree(root):
    """A small results tree: a specimen, a finished run, a killed run's checkpoint."""
    files = {
        "specimens/abc.h5": os.urandom(300_000),
        "specimens/abc.benchmark.tsv": b"s\tcpu_time\tmax_rss\n1.0\t0.9\t12\n",
        "void_ratio/dense/result.h5": os.urandom(200_000),
        "void_ratio/loose/result.h5.checkpoint": os.urandom(123_457),
        "void_ratio/loose/run.log": b"triax: resumed\n",
    }
    for i, (rel, data) in enumerate(files.items()):
        p = root / rel
        p.parent.mkdir(parents=True, exist_ok=True)
        p.write_bytes(data)
        os.utime(p, ns=(1_700_000_000_000_000_000 + i * 10**9,) * 2)
    (root / ".snakemake_timestamp").write_text("hidden files are not carried\n")
    return files


def test_round_trip_keeps_bytes_and_modification_times(tmp_path):
    src = tmp_path / "results"
    files = _tree(src)
    m = carry.save(src, tmp_path / "carry", producer="test", part_bytes=100_000)
    assert len(m["parts"]) > 1  # the cut into parts is exercised
    assert all(p["bytes"] <= 100_000 for p in m["parts"])
    dest = tmp_path / "restored"
    written = carry.restore(tmp_path / "carry", dest)
    assert sorted(written) == sorted(files)
    for rel, data in files.items():
        assert (dest / rel).read_bytes() == data
        assert (dest / rel).stat().st_mtime_ns == (src / rel).stat().st_mtime_ns
    assert not (dest / ".snakemake_timestamp").exists()
    assert not [p for p in dest.rglob("*") if "carry-tmp" in p.name]


def test_restore_keeps_identical_files_and_refuses_different_ones(tmp_path):
    src = tmp_path / "results"
    _tree(src)
    carry.save(src, tmp_path / "carry")
    dest = tmp_path / "restored"
    carry.restore(tmp_path / "carry", dest)
    assert carry.restore(tmp_path / "carry", dest) == []  # all there, identical
    (dest / "specimens/abc.h5").write_bytes(b"a newer specimen")
    with pytest.raises(carry.CarryError, match=r"specimens/abc\.h5: exists and differs"):
        carry.restore(tmp_path / "carry", dest)
    assert (dest / "specimens/abc.h5").read_bytes() == b"a newer specimen"
    assert carry.restore(tmp_path / "carry", dest, overwrite=True) == ["specimens/abc.h5"]
    assert (dest / "specimens/abc.h5").read_bytes() == (src / "specimens/abc.h5").read_bytes()


def test_a_damaged_or_missing_part_is_named_and_nothing_is_written(tmp_path):
    src = tmp_path / "results"
    _tree(src)
    m = carry.save(src, tmp_path / "carry", part_bytes=100_000)
    part = tmp_path / "carry" / m["parts"][1]["name"]
    data = bytearray(part.read_bytes())
    data[10] ^= 0xFF
    part.write_bytes(bytes(data))
    dest = tmp_path / "restored"
    with pytest.raises(carry.CarryError, match=rf"{part.name}: size or SHA-256 differs"):
        carry.restore(tmp_path / "carry", dest)
    assert not dest.exists()
    part.unlink()
    with pytest.raises(carry.CarryError, match=rf"{part.name}: part missing"):
        carry.restore(tmp_path / "carry", dest)


def test_a_manifest_that_lies_about_a_file_is_refused(tmp_path):
    src = tmp_path / "results"
    _tree(src)
    carry.save(src, tmp_path / "carry")
    mpath = tmp_path / "carry" / carry.MANIFEST
    m = json.loads(mpath.read_text())
    m["files"][0]["sha256"] = "0" * 64
    mpath.write_text(json.dumps(m))
    dest = tmp_path / "restored"
    with pytest.raises(carry.CarryError, match="differs from its manifest entry"):
        carry.restore(tmp_path / "carry", dest)
    assert not [p for p in dest.rglob("*") if p.is_file()]


def test_save_replaces_an_older_archive_whole(tmp_path):
    src = tmp_path / "results"
    _tree(src)
    carry.save(src, tmp_path / "carry", part_bytes=100_000)
    (src / "void_ratio/loose/result.h5.checkpoint").unlink()
    m = carry.save(src, tmp_path / "carry")
    assert len(m["parts"]) == 1
    assert sorted(p.name for p in (tmp_path / "carry").iterdir()) == [carry.MANIFEST, "part-000.tar.gz"]


def test_cli_errors_are_one_line_and_nonzero(tmp_path):
    def run(*args):
        return subprocess.run([sys.executable, "-m", "triaxdem.carry", *args], capture_output=True, text=True)

    r = run("restore", str(tmp_path / "nothing"), str(tmp_path / "out"))
    assert r.returncode == 1
    assert r.stderr.strip().count("\n") == 0 and "MANIFEST.json: no such manifest" in r.stderr
    r = run("save", str(tmp_path / "missing"), str(tmp_path / "carry"))
    assert r.returncode == 1 and "no such results directory" in r.stderr
    src = tmp_path / "results"
    _tree(src)
    r = run("save", str(src), str(tmp_path / "carry"), "--producer", "abc123")
    assert r.returncode == 0, r.stderr
    assert "5 files" in r.stdout
    r = run("list", str(tmp_path / "carry"))
    assert r.returncode == 0 and "producer: abc123" in r.stdout and "specimens/abc.h5" in r.stdout
