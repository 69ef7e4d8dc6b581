"""triaxdem.profile_time: a profile's simulation time from the benchmark files."""

from pathlib import Path

import h5py
import pytest
import yaml

from triaxdem import profile_time
from triaxdem.specimen_key import specimen_id

REPO = Path(__file__).resolve().parents[2]

HEADER = "s\th:m:s\tmax_rss\tmax_vms\tmax_uss\tmax_pss\tio_in\tio_out\tmean_load\tcpu_time\n"


def _bench(path, wall, cpu, rss=20.0):
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(HEADER + f"{wall}\t0:00:00\t{rss}\t1\t1\t1\t0\t0\t50\t{cpu}\n")


@pytest.fixture
def results(tmp_path):
    root = tmp_path / "results" / "fast"
    _bench(root / "specimens/aaa.benchmark.tsv", 6000.0, 400.0)  # stopped for a while: wall >> cpu
    (root / "specimens/aaa.log").write_text("triax: resuming the search trial at 0 deg from x (step 10)\n")
    _bench(root / "specimens/bbb.benchmark.tsv", 30.0, 20.0)
    _bench(root / "void_ratio/dense/benchmark.tsv", 300.0, 290.0, rss=80.0)
    _bench(root / "void_ratio/loose/benchmark.tsv", 310.0, 300.0)
    (root / "void_ratio/loose/run.log").write_text("loading: eps1 1 %\n")
    # Resumed twice: its last process took 100 s of CPU, all three 700 s (the result says so).
    _bench(root / "damping/a0p50/benchmark.tsv", 110.0, 100.0)
    (root / "damping/a0p50/run.log").write_text(
        "triax: resuming from results/fast/damping/a0p50/result.h5.checkpoint\n"
    )
    with h5py.File(root / "damping/a0p50/result.h5", "w") as f:
        f.attrs["wall_time_s"] = 700.0
    # A prepared specimen that was not resumed: its CPU time counts, whatever its file says.
    with h5py.File(root / "specimens/bbb.h5", "w") as f:
        f.attrs["wall_time_s"] = 9999.0
    return root


def test_jobs_are_found_per_rule_with_their_cpu_time(results):
    jobs = {(j.rule, j.name): j for j in profile_time.collect(results)}
    assert set(jobs) == {
        ("prepare", "aaa"),
        ("prepare", "bbb"),
        ("run", "void_ratio/dense"),
        ("run", "void_ratio/loose"),
        ("run", "damping/a0p50"),
    }
    assert jobs["prepare", "aaa"].cpu_s == 400.0 and jobs["prepare", "aaa"].wall_s == 6000.0
    assert jobs["prepare", "aaa"].resumed and not jobs["prepare", "bbb"].resumed
    assert not jobs["run", "void_ratio/loose"].resumed
    assert jobs["run", "void_ratio/dense"].max_rss_mb == 80.0


def test_a_resumed_job_counts_the_solver_time_of_all_its_processes(results):
    jobs = {(j.rule, j.name): j for j in profile_time.collect(results)}
    resumed = jobs["run", "damping/a0p50"]
    assert resumed.resumed and resumed.cpu_s == 100.0 and resumed.solver_wall_s == 700.0
    assert resumed.time_s == 700.0
    assert jobs["prepare", "bbb"].time_s == 20.0  # not resumed: its CPU time
    assert jobs["prepare", "aaa"].solver_wall_s == 0.0 and jobs["prepare", "aaa"].time_s == 400.0  # no output yet


def test_estimate_is_cpu_over_cores_but_never_below_the_longest_job(results):
    jobs = profile_time.collect(results)
    assert profile_time.estimate_wall_s(jobs, 2) == pytest.approx((400 + 20 + 290 + 300 + 700) / 2)
    assert profile_time.estimate_wall_s(jobs, 1) == pytest.approx(1710)
    assert profile_time.estimate_wall_s(jobs, 64) == pytest.approx(700)  # the longest job
    assert profile_time.estimate_wall_s([], 2) == 0.0


def test_cli_prints_the_table_and_writes_the_csv(results, tmp_path, capsys):
    out = tmp_path / "times.csv"
    assert profile_time.main([str(results), "--cores", "2", "--csv", str(out)]) == 0
    text = capsys.readouterr().out
    assert "| prepare | 2 | 1 | 7 min 00 s |" in text
    assert "| run | 3 | 1 | 21 min 30 s |" in text
    assert "on 2 cores, one single-thread job per core: 14 min 15 s" in text
    lines = out.read_text().splitlines()
    assert lines[0] == "rule,name,wall_s,cpu_s,max_rss_mb,resumed,solver_wall_s,time_s,specimen,counted"
    assert len(lines) == 6 and lines[1].endswith(",aaa,1")  # no scene.yaml here: every specimen counts
    assert not out.with_name(out.name + ".tmp").exists()


def test_bad_input_is_one_line_naming_the_file(results, tmp_path, capsys):
    assert profile_time.main([str(tmp_path / "nope")]) == 1
    assert "nope: no such results directory" in capsys.readouterr().err
    empty = tmp_path / "empty"
    empty.mkdir()
    assert profile_time.main([str(empty)]) == 1
    assert "no benchmark.tsv" in capsys.readouterr().err
    bad = results / "void_ratio/dense/benchmark.tsv"
    bad.write_text(HEADER + "x\t0\t1\t1\t1\t1\t0\t0\t50\t1\n")
    assert profile_time.main([str(results)]) == 1
    err = capsys.readouterr().err.strip()
    assert "void_ratio/dense/benchmark.tsv: column 's'" in err and len(err.splitlines()) == 1
    assert profile_time.main([str(results), "--cores", "0"]) == 2
    assert "--cores must be at least 1" in capsys.readouterr().err
    bad.write_text(HEADER + "1\t0\t1\t1\t1\t1\t0\t0\t50\t1\n")
    (results / "damping/a0p50/result.h5").write_bytes(b"not hdf5")
    assert profile_time.main([str(results)]) == 1
    err = capsys.readouterr().err.strip()
    assert "damping/a0p50/result.h5: not a readable HDF5 file" in err and len(err.splitlines()) == 1


def _scene(path, void_ratio, speed=0.01):
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(
        "# composed by the workflow\n"
        + yaml.safe_dump(
            {
                "seed": 1,
                "specimen": {"void_ratio": void_ratio},
                "material": {"friction_angle_deg": 30, "density_kg_m3": 2600},
                "loading": {"speed_m_s": speed},
            },
            sort_keys=False,
        )
    )
    return specimen_id(yaml.safe_load(path.read_text()))


def test_only_specimens_a_scene_uses_count_and_a_run_waits_for_its_specimen(tmp_path, capsys):
    root = tmp_path / "results" / "fast"
    dense = _scene(root / "void_ratio/dense/scene.yaml", 0.53)
    slow = _scene(root / "loading_speed/slow/scene.yaml", 0.53, speed=0.001)  # same preparation, other loading
    loose = _scene(root / "void_ratio/loose/scene.yaml", 0.79)
    assert dense == slow != loose
    _bench(root / f"specimens/{dense}.benchmark.tsv", 1000.0, 1000.0)
    _bench(root / f"specimens/{loose}.benchmark.tsv", 100.0, 100.0)
    _bench(root / "specimens/0123456789ab.benchmark.tsv", 5000.0, 5000.0)  # prepared under earlier settings
    _bench(root / "void_ratio/dense/benchmark.tsv", 900.0, 900.0)
    _bench(root / "loading_speed/slow/benchmark.tsv", 100.0, 100.0)
    _bench(root / "void_ratio/loose/benchmark.tsv", 100.0, 100.0)
    jobs = {(j.rule, j.name): j for j in profile_time.collect(root)}
    assert not jobs["prepare", "0123456789ab"].used and jobs["prepare", dense].used
    assert jobs["run", "void_ratio/dense"].specimen == dense and jobs["run", "void_ratio/loose"].specimen == loose
    # Counted: 1000 + 100 + 900 + 100 + 100 = 2200 s, 1100 s on 2 cores; but the
    # dense specimen and its run are a chain of 1900 s.
    assert profile_time.estimate_wall_s(list(jobs.values()), 2) == pytest.approx(1900)
    assert profile_time.estimate_wall_s(list(jobs.values()), 1) == pytest.approx(2200)
    assert profile_time.main([str(root)]) == 0
    text = capsys.readouterr().out
    assert "| prepare | 2 | 0 | 18 min 20 s |" in text
    assert (
        "not counted: 1 specimens no scene here uses (left over from earlier settings), 1 h 23 min: 0123456789ab"
        in text
    )
    assert "one single-thread job per core: 31 min 40 s" in text


def test_the_specimen_id_is_the_workflows(tmp_path):
    # The workflow names specimen files by this id (rules/common.smk uses the same function);
    # a scene written by the workflow and read back gives the id of the composed scene.
    from triaxdem.scene import compose

    scene = compose("void_ratio", "dense", "smoke")
    path = tmp_path / "scene.yaml"
    path.write_text("# header\n" + yaml.safe_dump(scene, sort_keys=False))
    assert specimen_id(yaml.safe_load(path.read_text())) == specimen_id(scene)
    # The loading, walls, output and test friction are not part of the preparation; the rest is.
    other = dict(scene, loading={"speed_m_s": 1.0}, walls={"top_bottom_friction_deg": 18})
    other["material"] = dict(scene["material"], friction_angle_deg=5)
    other["numerics"] = dict(scene.get("numerics", {}), max_overlap_fraction=2.0)  # a guard, not the preparation
    assert specimen_id(other) == specimen_id(scene)
    other["numerics"]["local_damping"] = 0.5
    assert specimen_id(other) != specimen_id(scene)
    denser = dict(scene, specimen=dict(scene["specimen"], void_ratio=0.5))
    assert specimen_id(denser) != specimen_id(scene)


def test_an_unreadable_scene_is_named(tmp_path, capsys):
    root = tmp_path / "results" / "fast"
    _bench(root / "void_ratio/dense/benchmark.tsv", 1.0, 1.0)
    (root / "void_ratio/dense/scene.yaml").write_text("seed: [1\n")
    assert profile_time.main([str(root)]) == 1
    assert "void_ratio/dense/scene.yaml: not a readable scene" in capsys.readouterr().err
