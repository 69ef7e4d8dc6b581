"""The reproduction on record (triaxdem.record): compact copies of a scale's
runs that redraw its figures, grow over sittings, refuse mixed bits, stay
under the size cap; the committed records agree with the README."""

import json
import re
import shutil

import h5py
import numpy as np
import pytest

from cli_helpers import REPO, TINY_SCENE, run_scene
from triaxdem import record, results, summary


@pytest.fixture(scope="module")
def tiny_result(tmp_path_factory):
    return run_scene(tmp_path_factory, "tiny", TINY_SCENE)


CLEAN_COMMIT = "0123456789ab"  # the label of a build from a committed tree


def set_commit(path, label):
    """The solver's label in a result (the tests' own build may be dirty)."""
    with h5py.File(path, "r+") as f:
        f.attrs["git_commit"] = label


def results_dir(tmp_path, tiny_result, cases=(("void_ratio", "dense"), ("grain_range", "base"))):
    """results/<scale>/ with the tiny run under each study/case (identical
    scenes: the second is a copy), and a report page listing them."""
    res = tmp_path / "results"
    for study, case in cases:
        (res / study / case).mkdir(parents=True)
        shutil.copyfile(tiny_result, res / study / case / "result.h5")
        set_commit(res / study / case / "result.h5", CLEAN_COMMIT)
    (res / "figures").mkdir()
    from PIL import Image

    Image.new("RGB", (2400, 1200), "white").save(res / "figures" / "fig02_void_ratio.png")
    page = ["# report", "", "**3 of 4 simulation numbers within tolerance**", ""]
    page += [f"[h5]({s}/{c}/result.h5)" for s, c in cases]
    page += ["![](figures/fig02_void_ratio.png) [pdf](figures/fig02_void_ratio.pdf)"]
    (res / "report.md").write_text("\n".join(page) + "\n")
    (res / "report_scorecard.csv").write_text(
        "id,quantity,unit,set,kind,study,case,paper,ours,difference,tolerance,within,reason\n"
        "c6_dense_phi_max,phi_max,deg,C6,simulation,void_ratio,dense,43.1,44.2,1.1,2.0,True,\n"
    )
    return res


def test_a_record_holds_each_run_series_and_scalars_without_snapshots(tmp_path, tiny_result):
    res, rec = results_dir(tmp_path, tiny_result), tmp_path / "reproduction" / "test"
    meta = record.add("test", res, rec)
    assert meta["runs"] == 2 and meta["simulated"] == 1 and not meta["mixed"]
    assert meta["scorecard"] == "3 of 4 simulation numbers within tolerance"
    compact = rec / "runs" / "void_ratio" / "dense" / "result.h5"
    a, b = results.load_series(tiny_result), results.load_series(compact)
    assert set(a) == set(b)
    for k in a:
        np.testing.assert_array_equal(a[k], b[k], err_msg=k)
    assert results.list_snapshots(compact) == [] and results.list_snapshots(tiny_result)
    assert summary.scalars(compact) == summary.scalars(tiny_result)
    rows = record.read_manifest(rec)
    assert rows[("grain_range", "base")]["copy_of"] == "" and rows[("void_ratio", "dense")]["copy_of"] == (
        "grain_range/base"
    )
    assert rows[("void_ratio", "dense")]["git_commit"] == CLEAN_COMMIT
    page = (rec / "report.md").read_text()
    assert "(runs/void_ratio/dense/result.h5)" in page and ".pdf" not in page
    from PIL import Image

    with Image.open(rec / "figures" / "fig02_void_ratio.png") as im:
        assert im.size == (record.PNG_MAX_WIDTH_PX, 800)  # sized for reading
    assert (rec / "scorecard.csv").exists()
    assert record.check(rec) == []
    assert compact.stat().st_size < tiny_result.stat().st_size


def test_a_later_sitting_adds_runs_and_keeps_the_recorded_ones(tmp_path, tiny_result):
    res, rec = results_dir(tmp_path, tiny_result, cases=(("void_ratio", "dense"),)), tmp_path / "rec"
    record.add("test", res, rec)
    first = (rec / "runs" / "void_ratio" / "dense" / "result.h5").stat().st_mtime_ns
    shutil.rmtree(res / "void_ratio")  # a new machine: the earlier results are gone
    (res / "wall_roughness" / "smooth").mkdir(parents=True)
    shutil.copyfile(tiny_result, res / "wall_roughness" / "smooth" / "result.h5")
    set_commit(res / "wall_roughness" / "smooth" / "result.h5", CLEAN_COMMIT)
    meta = record.add("test", res, rec)
    assert meta["runs"] == 2 and meta["sittings"][-1]["added"] == ["wall_roughness/smooth"]
    assert (rec / "runs" / "void_ratio" / "dense" / "result.h5").stat().st_mtime_ns == first
    # the page lists a run the record holds no longer on disk: the earlier page is kept
    assert "void_ratio/dense" in (rec / "report.md").read_text()
    # nothing new: no sitting added
    assert len(record.add("test", res, rec)["sittings"]) == 2


def test_other_bits_for_a_recorded_scene_are_refused_and_nothing_is_written(tmp_path, tiny_result):
    res, rec = results_dir(tmp_path, tiny_result, cases=(("void_ratio", "dense"),)), tmp_path / "rec"
    record.add("test", res, rec)
    before = {p: p.read_bytes() for p in rec.rglob("*") if p.is_file()}
    with h5py.File(res / "void_ratio" / "dense" / "result.h5", "r+") as f:
        f["series"]["sigma1"][-1] *= 1 + 1e-12  # another build's last bits
    with pytest.raises(record.RecordError, match="other bits"):
        record.add("test", res, rec)
    assert {p: p.read_bytes() for p in rec.rglob("*") if p.is_file()} == before
    assert record.main(["add", "--scale", "test", "--results", str(res), "--record", str(rec)]) == 2
    # two cases of one scene with different bits in one sitting: refused too
    (res / "grain_range" / "base").mkdir(parents=True)
    shutil.copyfile(tiny_result, res / "grain_range" / "base" / "result.h5")
    set_commit(res / "grain_range" / "base" / "result.h5", CLEAN_COMMIT)
    with pytest.raises(record.RecordError, match="other bits"):
        record.add("test", res, tmp_path / "rec2")
    assert not (tmp_path / "rec2").exists()
    # --replace takes the new bits (after rerunning everything with the new build)
    shutil.rmtree(res / "grain_range")
    meta = record.add("test", res, rec, replace=True)
    assert meta["sittings"][-1]["replaced"] == ["void_ratio/dense"]


@pytest.mark.parametrize("label", [CLEAN_COMMIT + "-dirty", "unknown"])
def test_a_run_built_from_no_commit_is_refused_unless_allowed(tmp_path, tiny_result, label):
    res, rec = results_dir(tmp_path, tiny_result), tmp_path / "rec"
    set_commit(res / "void_ratio" / "dense" / "result.h5", label)
    with pytest.raises(record.RecordError, match="built from no commit"):
        record.add("test", res, rec)
    assert not rec.exists()
    assert record.main(["add", "--scale", "test", "--results", str(res), "--record", str(rec)]) == 2
    meta = record.add("test", res, rec, allow_dirty=True)
    assert meta["dirty"] == ["void_ratio/dense"] and meta["mixed"]
    assert "built from uncommitted sources: void_ratio/dense" in record.show(rec)


def test_the_size_cap_and_the_manifest_are_checked(tmp_path, tiny_result, monkeypatch):
    res, rec = results_dir(tmp_path, tiny_result), tmp_path / "rec"
    record.add("test", res, rec)
    monkeypatch.setattr(record, "SIZE_CAP_BYTES", 1000)
    assert any("over the cap" in p for p in record.check(rec))
    monkeypatch.undo()
    (rec / "runs" / "void_ratio" / "dense" / "result.h5").unlink()
    (rec / "figures" / "x.pdf").write_bytes(b"%PDF")
    problems = record.check(rec)
    assert any("has no runs/void_ratio/dense/result.h5" in p for p in problems)
    assert any("PDFs stay out" in p for p in problems)
    assert record.main(["check", "--scale", "test", "--record", str(rec)]) == 1


def test_a_series_figure_is_redrawn_from_the_record_alone(tmp_path, tiny_result):
    import subprocess
    import sys

    res, rec = results_dir(tmp_path, tiny_result), tmp_path / "rec"
    record.add("test", res, rec)
    out = tmp_path / "fig02.png"
    r = subprocess.run(
        [sys.executable, REPO / "figures" / "fig02_void_ratio.py", "-o", out, rec / "runs/void_ratio/dense/result.h5"],
        capture_output=True,
        text=True,
    )
    assert r.returncode == 0, r.stderr[-2000:]
    assert out.stat().st_size > 10_000


def test_a_record_keeps_the_midsection_maps_and_is_rescored_from_its_own_files(tmp_path, tiny_result, monkeypatch):
    """The record keeps no snapshots, but the map of each (what the map
    quantities need); `rescore` rewrites the scorecard from the record alone,
    and a case whose scene is a recorded run's (the workflow's copies) is
    scored from that run."""
    from triaxdem import plan as job_plan
    from triaxdem import scorecard

    res, rec = results_dir(tmp_path, tiny_result, cases=(("void_ratio", "dense"),)), tmp_path / "rec"
    record.add("test", res, rec)
    kept = rec / "runs" / "void_ratio" / "dense" / "result.h5"
    assert [m["k"] for m in scorecard.stored_maps(kept)] == [k for k, _ in results.list_snapshots(tiny_result)]
    for k, _ in results.list_snapshots(tiny_result):
        d50 = scorecard.Run(tiny_result).d50("void_ratio_midsection_min")
        np.testing.assert_array_equal(
            scorecard.midsection_map(kept, k, d50)["e_map"], scorecard.midsection_map(tiny_result, k, d50)["e_map"]
        )
    # the workflow runs void_ratio/dense once and copies it to void_ratio/loose (as a plan would say)
    job = job_plan.Job("run", "void_ratio/dense", {}, "x", "void_ratio", copies=["void_ratio/loose"])
    monkeypatch.setattr(job_plan.Plan, "jobs", lambda self, scale, studies: ([], [job]))
    mapping = record.record_results("test", rec)
    assert mapping[("void_ratio", "loose")] == mapping[("void_ratio", "dense")] == kept
    head = record.write_rescored("test", rec)
    meta = json.loads((rec / "record.json").read_text())
    assert meta["scorecard"] == head and "pass marks within tolerance" in head
    assert "rescored from the record's own files" in meta["scorecard_from"]
    page = (rec / "report.md").read_text()
    assert page.count("## Reproduction scorecard") == 1 and head in page and "(runs/void_ratio/dense/result.h5)" in page
    with open(rec / "scorecard.csv") as fh:
        header = fh.readline().strip().split(",")
    assert {"role", "role_reason", "ours_alternative"} <= set(header)
    shown = record.show(rec, "test")
    assert f"scorecard: {head}" in shown and "stored scorecard" not in shown
    assert record.check(rec) == []


def test_a_record_made_before_the_maps_gets_them_from_the_same_bits(tmp_path, tiny_result):
    res, rec = results_dir(tmp_path, tiny_result, cases=(("void_ratio", "dense"),)), tmp_path / "rec"
    record.add("test", res, rec)
    kept = rec / "runs" / "void_ratio" / "dense" / "result.h5"
    with h5py.File(kept, "r+") as f:
        del f["maps"]
        f.attrs["git_commit"] = "feedfacecafe"  # the recorded run's own label stays
    meta = record.add("test", res, rec)
    assert meta["sittings"][-1]["maps_added"] == ["void_ratio/dense"] and not meta["sittings"][-1]["added"]
    assert record.has_maps(kept)
    with h5py.File(kept, "r") as f:
        assert f.attrs["git_commit"] == "feedfacecafe"


COMMITTED = sorted(p for p in (REPO / "reproduction").glob("*") if (p / "record.json").exists())


@pytest.mark.parametrize("rec", COMMITTED, ids=[p.name for p in COMMITTED])
def test_each_committed_record_is_whole_and_under_the_cap(rec):
    assert record.check(rec) == []


@pytest.mark.parametrize("rec", COMMITTED, ids=[p.name for p in COMMITTED])
def test_the_readme_quotes_each_committed_records_scorecard(rec):
    """The status table's row of a recorded scale quotes the record's scorecard
    headline, or, while the record holds no report page yet, its run count."""
    meta = json.loads((rec / "record.json").read_text())
    rows = [line for line in (REPO / "README.md").read_text().splitlines() if line.startswith(f"| `{rec.name}` |")]
    if meta.get("scorecard"):
        quoted = [line for line in rows if re.search(r"within tolerance", line)]
        assert quoted, f"README.md has no scorecard row for `{rec.name}`"
        assert any(meta["scorecard"] in line for line in quoted), (meta["scorecard"], quoted)
    else:
        assert any(f"{meta['runs']} runs on record" in line for line in rows), (meta["runs"], rows)


def _pixels_alike(a, b):
    """Two PNGs of one drawing: the same size, and at most 1 % of the pixels
    apart (a font's hinting may differ between machines)."""
    from PIL import Image, ImageChops

    with Image.open(a) as x, Image.open(b) as y:
        if x.size != y.size:
            return False
        diff = ImageChops.difference(x.convert("RGB"), y.convert("RGB")).convert("L")
        changed = sum(diff.histogram()[16:])
        return changed <= 0.01 * x.size[0] * x.size[1]


@pytest.mark.parametrize("rec", COMMITTED, ids=[p.name for p in COMMITTED])
def test_each_committed_records_figures_and_page_are_drawn_from_its_own_files(rec, tmp_path):
    """`record draw` on a copy of the record remakes its scorecard figure,
    the README's picture and its page's layout as committed: none is a
    hand-placed file, and the committed ones are up to date with the record."""
    copy = tmp_path / rec.name
    shutil.copytree(rec, copy)
    wrote = record.draw(copy)
    assert record.SCORECARD_PNG in wrote and "report.md" in wrote
    for png in (record.SCORECARD_PNG, record.README_PNG):
        if png in wrote:
            assert (rec / png).exists(), f"{rec.name}: {png} not committed (python -m triaxdem.record draw)"
            assert _pixels_alike(copy / png, rec / png), f"{rec.name}: {png} is not the record's drawing"
    assert (copy / "report.md").read_text() == (rec / "report.md").read_text(), "python -m triaxdem.record draw"
    page = (rec / "report.md").read_text()
    head = page.split("\n### ", 1)[0]  # before the full tables
    assert f"]({record.SCORECARD_PNG})" in head and "| case | quantity | ours | paper | within |" in head
