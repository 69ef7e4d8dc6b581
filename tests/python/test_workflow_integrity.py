"""The workflow stops cleanly and repairs damage: SIGTERM to scripts/snakemake.sh
checkpoints the running jobs and a rerun resumes them to the bits of an
uninterrupted run; a damaged specimen or result (even with its modification
time kept) is moved aside before the plan is made (scripts/snakemake.sh runs
python -m triaxdem.refresh first), good results are kept, and no side file
outlives its result."""

import json
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import h5py
import numpy as np
import pytest
import yaml

from cli_helpers import REPO, TINY_SCENE, triax_bin, triax_env, workflow_copy
from triaxdem import integrity, results

SNAKEMAKE = str(Path(sys.executable).parent / "snakemake")
WRAPPER = REPO / "scripts" / "snakemake.sh"
# Attributes that record how a run went, not what it computed.
RUN_RECORD = {"command", "scene_file", "git_commit", "wall_time_s", "threads", "solver_version"}


def same_results(a: Path, b: Path) -> list[str]:
    """The datasets and attributes in which two result files differ (timing
    and provenance apart); empty when they hold the same numbers bit for bit."""
    diffs = []
    with h5py.File(a, "r") as fa, h5py.File(b, "r") as fb:
        names_a, names_b = [], []
        fa.visit(names_a.append)
        fb.visit(names_b.append)
        if names_a != names_b:
            return [f"objects: {sorted(set(names_a) ^ set(names_b))}"]
        for name in ["/"] + names_a:
            oa, ob = fa[name], fb[name]
            if isinstance(oa, h5py.Dataset) and not np.array_equal(oa[()], ob[()]):
                diffs.append(name)
            for k, v in oa.attrs.items():
                if k in RUN_RECORD or k.endswith("_seconds"):
                    continue
                if k not in ob.attrs or not np.array_equal(np.asarray(v), np.asarray(ob.attrs[k])):
                    diffs.append(f"{name}@{k}")
    return diffs


def keep_mtime_and(path: Path, change):
    st = path.stat()
    change(path)
    os.utime(path, ns=(st.st_atime_ns, st.st_mtime_ns))


def flip_a_byte(path: Path, at: int = 4000):
    with open(path, "r+b") as f:
        f.seek(at)
        b = f.read(1)
        f.seek(at)
        f.write(bytes([b[0] ^ 0xFF]))


def truncate(path: Path):
    os.truncate(path, 5000)


# --- the side files -----------------------------------------------------


def test_a_changed_byte_with_the_time_kept_is_damage_and_quarantine_leaves_nothing_stale(tmp_path):
    res = tmp_path / "results" / "smoke" / "study" / "case"
    res.mkdir(parents=True)
    f = res / "result.h5"
    with h5py.File(f, "w") as h:
        h["x"] = np.arange(2000.0)
    (res / "result.xdmf").write_text("<Xdmf/>")
    integrity.write(f)
    assert integrity.damage(f) is None
    keep_mtime_and(f, flip_a_byte)
    assert "SHA-256" in integrity.damage(f)
    assert [p for p, _ in integrity.repair(tmp_path / "results", move=False)] == [f]
    assert f.exists()  # listing changes nothing
    integrity.repair(tmp_path / "results")
    assert not f.exists() and (res / "result.h5.damaged").exists()
    assert not (res / "result.xdmf").exists() and not (res / "result.h5.sha256").exists()


def test_without_a_side_file_a_truncated_file_is_damage(tmp_path):
    f = tmp_path / "s.h5"
    with h5py.File(f, "w") as h:
        h["x"] = np.arange(4000.0)
    assert integrity.damage(f) is None
    truncate(f)
    assert "HDF5 cannot read it" in integrity.damage(f)


def test_write_refuses_a_missing_file(tmp_path):
    r = subprocess.run(
        [sys.executable, "-m", "triaxdem.integrity", "write", str(tmp_path / "no.h5")], capture_output=True, text=True
    )
    assert r.returncode == 2 and "no such file" in r.stderr


# --- stopping the workflow --------------------------------------------------


def test_sigterm_to_the_wrapper_checkpoints_the_job_and_a_rerun_resumes_to_the_same_bits(tmp_path):
    scene = yaml.safe_load(TINY_SCENE.read_text())
    scene["loading"]["target_strain"] = 0.15  # long enough to be stopped in the middle
    scene.setdefault("numerics", {})["time_step_safety_factor"] = 0.3  # whatever the default
    (tmp_path / "long.yaml").write_text(yaml.safe_dump(scene))
    (tmp_path / "Snakefile").write_text(
        "rule run:\n"
        '    input: "long.yaml"\n'
        '    output: "out.h5"\n'
        f'    shell: "touch started && {triax_bin()} run {{input}} -o {{output}} --threads 1 -q"\n'
    )
    args = [str(WRAPPER), "-s", str(tmp_path / "Snakefile"), "-d", str(tmp_path), "--cores", "1"]
    p = subprocess.Popen(args, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, env=triax_env())
    deadline = time.time() + 120
    while not (tmp_path / "started").exists():
        assert time.time() < deadline and p.poll() is None, p.stdout.read() if p.poll() is not None else "no start"
        time.sleep(0.1)
    time.sleep(2.0)  # the solver is stepping by now
    assert p.poll() is None, "the job finished before it could be stopped: lengthen the scene"
    p.send_signal(signal.SIGTERM)
    out, _ = p.communicate(timeout=120)
    assert p.returncode != 0, out
    assert (tmp_path / "out.h5.checkpoint").exists(), out
    assert not (tmp_path / "out.h5").exists()
    assert "interrupted; checkpoint written" in out
    r = subprocess.run(args + ["--rerun-incomplete"], capture_output=True, text=True, env=triax_env())
    assert r.returncode == 0, r.stderr[-2000:]
    assert "resuming from out.h5.checkpoint" in r.stderr
    direct = tmp_path / "direct.h5"
    subprocess.run(
        [triax_bin(), "run", tmp_path / "long.yaml", "-o", direct, "--threads", "1", "-q"], check=True, env=triax_env()
    )
    assert same_results(direct, tmp_path / "out.h5") == []


# --- damage in a workflow ---------------------------------------------------

CASE = "results/smoke/specimen_size/cube_5cm"  # the cheapest smoke case (seconds)


@pytest.fixture(scope="module")
def flow(tmp_path_factory):
    """A workflow copy that has run one smoke case."""
    wf = workflow_copy(tmp_path_factory.mktemp("integrity"))
    # the rules then call the venv by its relative path, as in a checkout
    (wf / ".venv").symlink_to(REPO / ".venv")
    r = snakemake(wf, f"{CASE}/result.h5")
    assert r.returncode == 0, r.stderr[-3000:]
    return wf


def snakemake(wf, *args):
    """Snakemake by the copy's own wrapper, as a user of that checkout runs it:
    scripts/snakemake.sh puts results/ right first (python -m triaxdem.refresh,
    by the copy's own venv path: a moved checkout's venv is made again there,
    venvs do not move)."""
    return subprocess.run(
        [str(wf / "scripts/snakemake.sh"), *args, "--cores", "2", "--config", f"triax={triax_bin()}"],
        cwd=wf,
        capture_output=True,
        text=True,
        env=triax_env(),
    )


def specimen_of(wf):
    (s,) = sorted((wf / "results/smoke/specimens").glob("*.h5"))
    return s


def test_every_job_output_has_its_side_file(flow):
    for f in [flow / CASE / "result.h5", specimen_of(flow)]:
        assert integrity.side_file(f).exists() and integrity.damage(f) is None, f
    assert (flow / CASE / "result.xdmf").exists()


def test_a_damaged_specimen_is_moved_aside_and_the_good_result_kept(flow):
    result = flow / CASE / "result.h5"
    kept = result.read_bytes(), result.stat().st_mtime_ns
    spec = specimen_of(flow)
    keep_mtime_and(spec, truncate)  # as a full disk would leave it, its time unchanged
    r = snakemake(flow, "-n", f"{CASE}/result.h5")
    assert r.returncode == 0 and "is damaged" in r.stderr, r.stderr[-2000:]
    assert spec.exists()  # a dry run changes nothing
    r = snakemake(flow, f"{CASE}/result.h5")
    assert r.returncode == 0, r.stderr[-2000:]
    assert f"{spec.name}.damaged" in r.stderr and not spec.exists()
    assert (result.read_bytes(), result.stat().st_mtime_ns) == kept  # not run again, not deleted
    # The next job that needs the specimen makes it again, to the same bits.
    result.unlink()
    r = snakemake(flow, f"{CASE}/result.h5")
    assert r.returncode == 0, r.stderr[-2000:]
    assert spec.exists() and integrity.damage(spec) is None
    assert result.read_bytes() != b"" and integrity.damage(result) is None


def test_a_damaged_result_is_made_again_to_the_same_bits_with_a_fresh_xdmf(flow, tmp_path):
    result = flow / CASE / "result.h5"
    before = tmp_path / "before.h5"
    before.write_bytes(result.read_bytes())
    xdmf_time = (flow / CASE / "result.xdmf").stat().st_mtime_ns
    keep_mtime_and(result, flip_a_byte)
    r = snakemake(flow, f"{CASE}/result.h5")
    assert r.returncode == 0, r.stderr[-2000:]
    assert "result.h5.damaged" in r.stderr
    assert integrity.damage(result) is None
    assert same_results(before, result) == []
    assert (flow / CASE / "result.xdmf").stat().st_mtime_ns > xdmf_time


def test_a_moved_checkout_is_up_to_date(flow, tmp_path):
    moved = tmp_path / "elsewhere"
    shutil.copytree(flow, moved, symlinks=True)  # as cp -a or a restored archive would
    r = snakemake(moved, "-n", f"{CASE}/result.h5")
    assert r.returncode == 0, r.stderr[-2000:]
    assert "Nothing to be done" in r.stdout + r.stderr, r.stdout[-3000:]


def test_a_scene_left_stale_by_a_scale_change_is_made_again_with_its_run(flow, tmp_path):
    wf = tmp_path / "changed"
    shutil.copytree(flow, wf, symlinks=True)
    scene, result = wf / CASE / "scene.yaml", wf / CASE / "result.h5"
    before = scene.read_text(), result.stat().st_mtime_ns
    scale = wf / "config/scales/smoke.yaml"
    text = scale.read_text()
    assert "target_strain: 0.10" in text
    scale.write_text(text.replace("target_strain: 0.10", "target_strain: 0.02"))  # a loading key only
    r = snakemake(wf, "-n", f"{CASE}/result.h5")
    assert r.returncode == 0 and "scene.yaml: stale" in r.stderr and "would be composed again" in r.stderr, r.stderr
    assert scene.read_text() == before[0]  # a dry run changes nothing
    r = snakemake(wf, f"{CASE}/result.h5")
    assert r.returncode == 0, r.stderr[-2000:]
    assert "target_strain: 0.02" in scene.read_text()
    assert result.stat().st_mtime_ns > before[1]
    assert results.load_series(result)["eps1"][-1] == pytest.approx(0.02, abs=2e-3)
    # made again once: the next plan has nothing to do and names nothing stale
    r = snakemake(wf, "-n", f"{CASE}/result.h5")
    assert "stale" not in r.stderr and "Nothing to be done" in r.stdout + r.stderr, r.stderr[-2000:]


def test_the_record_of_a_scale_run_in_part_takes_the_page_of_the_runs_so_far(flow, tmp_path):
    wf = tmp_path / "part"
    shutil.copytree(flow, wf, symlinks=True)
    shutil.rmtree(wf / "reproduction", ignore_errors=True)
    r = snakemake(wf, "record", "--config", "scale=smoke")  # one smoke run of 17 is on disk
    assert r.returncode == 0, r.stderr[-3000:]
    page = (wf / "results/smoke/report_so_far.md").read_text()
    assert "The runs finished so far: 1 of the" in page
    assert "(specimen_size/cube_5cm/result.h5)" in page
    assert "![Table I" in page  # needs no run: made
    assert "**Not made at scale `smoke`:**" in page  # figures whose runs are missing say so
    rec = wf / "reproduction/smoke"
    meta = json.loads((rec / "record.json").read_text())
    assert meta["runs"] == 1 and "report_so_far.md" in meta["scorecard_from"]
    assert meta["scorecard"] and meta["scorecard"] in (rec / "report.md").read_text()
    assert (rec / "scorecard.csv").exists() and "(runs/specimen_size/cube_5cm/result.h5)" in (
        rec / "report.md"
    ).read_text()
    assert list((rec / "tables").glob("table1_*.png"))


def test_a_scene_composed_with_a_key_its_mode_does_not_read_keeps_its_run(flow, tmp_path):
    """A scene file written before make_scene left out the keys a scene's mode
    does not read (the solver now refuses them): the same run, so it is
    rewritten without them, its times kept, and its run stays."""
    wf = tmp_path / "old_scene"
    shutil.copytree(flow, wf, symlinks=True)
    scene, result = wf / CASE / "scene.yaml", wf / CASE / "result.h5"
    now, result_time = scene.read_text(), result.stat().st_mtime_ns
    assert "friction_search: false" in now and "search_max_friction_deg" not in now
    old = now.replace("  friction_search: false\n", "  friction_search: false\n  search_max_friction_deg: 10\n")
    keep_mtime_and(scene, lambda p: p.write_text(old))
    times = scene.stat().st_mtime_ns
    r = snakemake(wf, f"{CASE}/result.h5")
    assert r.returncode == 0 and "stale" not in r.stderr, r.stderr[-2000:]
    assert "Nothing to be done" in r.stdout + r.stderr, r.stderr[-2000:]
    assert scene.read_text() == now and scene.stat().st_mtime_ns == times
    assert result.stat().st_mtime_ns == result_time
