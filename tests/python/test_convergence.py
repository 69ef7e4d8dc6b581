"""The loading-stage numerics of the run-time-versus-error study: one prepared
specimen loaded with another time-step safety factor or with density scaling,
the critical step grows by the square root of the mass factor while the energy
ledger still closes, and the Pareto script compares the cases with the
reference; the `convergence` target plans one shared specimen for all cases."""

import csv
import json
import subprocess

import numpy as np
import pytest
import yaml

from cli_helpers import REPO, TINY_SCENE, triax, triax_bin
from triaxdem import analysis, results

FIGURES = REPO / "figures"
SCHEMA = json.loads((REPO / "solver" / "schema.json").read_text())


def tiny_scene_with(section, keys):
    """The tiny scene with `keys` set in one of its sections."""
    scene = yaml.safe_load(TINY_SCENE.read_text())
    scene[section].update(keys)
    return scene


def loading_variant(tmp_path, name, **loading):
    scene = tiny_scene_with("loading", loading)
    path = tmp_path / name / "result.h5"  # results/<scale>/<study>/<case>/ layout: the case is the folder
    path.parent.mkdir(parents=True)
    scene_file = path.parent / "scene.yaml"
    scene_file.write_text(yaml.safe_dump(scene))
    return scene_file, path


@pytest.fixture(scope="module")
def ladder(tmp_path_factory):
    tmp = tmp_path_factory.mktemp("convergence")
    specimen = tmp / "specimen.h5"
    r = triax("prepare", TINY_SCENE, "-o", specimen, "--threads", "1", "-q")
    assert r.returncode == 0, r.stderr
    runs = {}
    for name, loading in {
        "s0p1": {"time_step_safety_factor": 0.1},
        "s0p3": {"time_step_safety_factor": 0.3},
        "s0p3_m100": {"time_step_safety_factor": 0.3, "density_scaling": 100.0},
        "m100": {"density_scaling": 100.0},
    }.items():
        scene, out = loading_variant(tmp, name, **loading)
        r = triax("run", scene, "-o", out, "--specimen", specimen, "--threads", "1", "-q")
        assert r.returncode == 0, (name, r.stderr)
        runs[name] = out
    return runs


def test_density_scaling_lengthens_the_step_by_its_square_root_and_keeps_the_ledger(ladder):
    a, b = results.load_attrs(ladder["s0p3"]), results.load_attrs(ladder["s0p3_m100"])
    assert b["time_step_s"] / a["time_step_s"] == pytest.approx(10.0, rel=1e-12)
    # Without a loading safety factor the step follows the masses too, at the
    # preparation's factor (the tiny scene keeps the default).
    c = results.load_attrs(ladder["m100"])
    default = next(k["default"] for k in SCHEMA if k["path"] == "numerics.time_step_safety_factor")
    assert c["time_step_s"] == pytest.approx(b["time_step_s"] * float(default) / 0.3, rel=1e-12)
    assert b["inertial_number"] / a["inertial_number"] == pytest.approx(10.0, rel=1e-12)
    assert b["steps"] < a["steps"]
    for run in ladder.values():
        s = results.load_loading(run)
        assert np.nanmax(analysis.energy_closure(s)) < 1e-2, run


def test_safety_factor_sets_the_loading_step_on_a_shared_specimen(ladder):
    a, b = results.load_attrs(ladder["s0p1"]), results.load_attrs(ladder["s0p3"])
    assert b["time_step_s"] / a["time_step_s"] == pytest.approx(3.0, rel=1e-12)
    # Same specimen: the loading starts from the same void ratio.
    ea = results.load_loading(ladder["s0p1"])["void_ratio"][0]
    eb = results.load_loading(ladder["s0p3"])["void_ratio"][0]
    assert ea == pytest.approx(eb, abs=1e-6)


def test_pareto_script_compares_every_case_with_the_reference(tmp_path, ladder):
    png = tmp_path / "pareto.png"
    r = subprocess.run(
        [
            str(REPO / ".venv/bin/python"),
            str(FIGURES / "convergence_pareto.py"),
            "--reference",
            "s0p1",
            "-o",
            str(png),
            *map(str, ladder.values()),
        ],
        capture_output=True,
        text=True,
    )
    assert r.returncode == 0, r.stderr
    assert png.stat().st_size > 5000 and png.with_suffix(".pdf").stat().st_size > 1000
    rows = {row["case"]: row for row in csv.DictReader(open(png.with_suffix(".csv")))}
    assert set(rows) == set(ladder)
    assert float(rows["s0p1"]["d_phi_max"]) == 0 and float(rows["s0p1"]["rms_epsv_percent"]) == 0
    assert float(rows["s0p3_m100"]["density_scaling"]) == 100
    # Cost in loading steps: a step 3x (10x) the reference's takes a third (a
    # thirtieth) of its steps.
    assert float(rows["s0p1"]["speedup"]) == 1
    assert float(rows["s0p3"]["speedup"]) == pytest.approx(3.0, rel=0.02)
    assert float(rows["s0p3_m100"]["speedup"]) == pytest.approx(30.0, rel=0.05)
    # A looser step is not the reference: its curve differs somewhat.
    assert float(rows["s0p3"]["rms_stress_ratio"]) > 0


def test_a_missing_reference_is_an_error(tmp_path, ladder):
    r = subprocess.run(
        [
            str(REPO / ".venv/bin/python"),
            str(FIGURES / "convergence_pareto.py"),
            "--reference",
            "nope",
            "-o",
            str(tmp_path / "p.png"),
            str(ladder["s0p3"]),
        ],
        capture_output=True,
        text=True,
    )
    assert r.returncode != 0 and "reference case 'nope'" in r.stderr


def test_convergence_target_plans_one_specimen_for_every_case(workflow_dir):
    r = subprocess.run(
        [
            str(REPO / ".venv/bin/snakemake"),
            "-n",
            "--forceall",
            "--ignore-incomplete",
            "convergence",
            "--cores",
            "2",
            "--config",
            f"triax={triax_bin()}",
        ],
        cwd=workflow_dir,
        capture_output=True,
        text=True,
    )
    assert r.returncode == 0, (r.stdout + r.stderr)[-2000:]
    study = yaml.safe_load((REPO / "studies/convergence.yaml").read_text())
    for case in study["cases"]:
        assert f"results/exact/convergence/{case}/result.h5" in r.stdout, case
    assert "results/exact/figures/convergence_pareto.png" in r.stdout
    stats = r.stdout[r.stdout.index("Job stats") :]
    prepare = [line.split() for line in stats.splitlines() if line.startswith("prepare")]
    assert prepare and prepare[0][1] == "1", stats


def test_a_density_scaled_loading_survives_kill_and_resume(tmp_path):
    """SIGTERM during a density-scaled loading (on its first progress line),
    resume: the masses come back scaled (not twice, not unscaled) and the
    series equals the uninterrupted run bit for bit."""
    import signal
    import time

    import h5py

    from cli_helpers import triax_env

    specimen = tmp_path / "specimen.h5"
    assert triax("prepare", TINY_SCENE, "-o", specimen, "--threads", "1", "-q").returncode == 0
    scene, whole = loading_variant(tmp_path, "whole", density_scaling=4.0, speed_m_s=0.01)
    assert triax("run", scene, "-o", whole, "--specimen", specimen, "--threads", "1", "-q").returncode == 0
    data = yaml.safe_load(scene.read_text())
    data.setdefault("output", {})["checkpoint_interval_s"] = 0.2
    scene.write_text(yaml.safe_dump(data))  # (the checkpoint interval changes no result)
    out = tmp_path / "resumed.h5"
    checkpoint = tmp_path / "resumed.h5.checkpoint"
    proc = subprocess.Popen(
        [triax_bin(), "run", str(scene), "-o", str(out), "--specimen", str(specimen), "--threads", "1", "-q"],
        stderr=subprocess.PIPE,
        text=True,
        env=triax_env(),
    )
    # Kill once a checkpoint shows the loading stage (stage 2 in /series).
    while proc.poll() is None:
        time.sleep(0.05)
        try:
            with h5py.File(checkpoint, "r") as f:
                if f["series/stage"][-1] == 2:
                    proc.send_signal(signal.SIGTERM)
                    break
        except (OSError, KeyError):
            continue  # not written yet, or being renamed
    _, err = proc.communicate(timeout=120)
    assert proc.returncode == 143, err
    r = triax("run", scene, "-o", out, "--specimen", specimen, "--threads", "1")
    assert r.returncode == 0, r.stderr
    assert "resuming from" in r.stderr and "(loading)" in r.stderr, r.stderr
    a, b = results.load_series(whole), results.load_series(out)
    for k in a:
        np.testing.assert_array_equal(a[k], b[k], err_msg=k)


def preparation_variant(tmp_path, name, **preparation):
    path = tmp_path / f"{name}.yaml"
    path.write_text(yaml.safe_dump(tiny_scene_with("preparation", preparation)))
    return path


def preparation_steps(series):
    """dt of stage 0 (from time and step) and the steps before loading."""
    stage, t, step = series["stage"], series["time"], series["step"]
    rows = np.flatnonzero(stage == 0)
    steps = np.diff(step[rows])
    dt = np.diff(t[rows])[steps > 0] / steps[steps > 0]  # rows a step apart only
    loading = np.flatnonzero(stage == 2)[0]
    return np.median(dt), step[loading]


def test_preparation_density_scaling_lengthens_only_the_preparation_step(tmp_path):
    """preparation.density_scaling = 100: stage 0 runs at 10x the step and
    takes fewer steps; the loading is at the true masses (the same dt and
    inertial number as without scaling) and the ledger closes."""
    runs = {}
    for name, f in {"true": 1.0, "scaled": 100.0}.items():
        out = tmp_path / f"{name}.h5"
        r = triax("run", preparation_variant(tmp_path, name, density_scaling=f), "-o", out, "--threads", "1", "-q")
        assert r.returncode == 0, r.stderr
        runs[name] = out
    dt_true, steps_true = preparation_steps(results.load_series(runs["true"]))
    dt_scaled, steps_scaled = preparation_steps(results.load_series(runs["scaled"]))
    assert dt_scaled / dt_true == pytest.approx(10.0, rel=1e-9)
    assert steps_scaled < steps_true
    a, b = results.load_attrs(runs["true"]), results.load_attrs(runs["scaled"])
    assert b["time_step_s"] == pytest.approx(a["time_step_s"], rel=1e-12)
    # I = (v / h0) d50 sqrt(rho / sigma_c) with each specimen's own h0 (the
    # two preparations differ): the same I h0, the loading's true masses.
    h0 = {k: results.load_series(p)["box_z"][int(results.load_attrs(p)["loading_start_row"])] for k, p in runs.items()}
    assert b["inertial_number"] * h0["scaled"] == pytest.approx(a["inertial_number"] * h0["true"], rel=1e-12)
    s = results.load_loading(runs["scaled"])
    assert np.nanmax(analysis.energy_closure(s)) < 1e-2
    # The same physics prepared the specimen: a similar dense packing.
    assert abs(b["void_ratio_interior_prepared"] - a["void_ratio_interior_prepared"]) < 0.1


def test_a_density_scaled_preparation_survives_kill_and_resume(tmp_path):
    """SIGTERM during a density-scaled preparation, resume: the masses come
    back scaled and the prepared specimen equals the uninterrupted one."""
    import signal
    import time

    from cli_helpers import triax_env

    scene = preparation_variant(tmp_path, "scaled", density_scaling=100.0, settle_kinetic_ratio=1e-4)
    whole = tmp_path / "whole.h5"
    assert triax("prepare", scene, "-o", whole, "--threads", "1", "-q").returncode == 0
    data = yaml.safe_load(scene.read_text())
    data.setdefault("output", {})["checkpoint_interval_s"] = 0.1
    scene.write_text(yaml.safe_dump(data))  # (the checkpoint interval changes no result)
    out = tmp_path / "resumed.h5"
    checkpoint = tmp_path / "resumed.h5.checkpoint"
    proc = subprocess.Popen(
        [triax_bin(), "prepare", str(scene), "-o", str(out), "--threads", "1", "-q"],
        stderr=subprocess.PIPE,
        text=True,
        env=triax_env(),
    )
    while proc.poll() is None and not checkpoint.exists():
        time.sleep(0.02)
    proc.send_signal(signal.SIGTERM)
    _, err = proc.communicate(timeout=120)
    assert proc.returncode == 143, f"the preparation ended before its first checkpoint: {err}"
    r = triax("prepare", scene, "-o", out, "--threads", "1")
    assert r.returncode == 0, r.stderr
    assert "resuming from" in r.stderr, r.stderr
    a, b = results.load_series(whole), results.load_series(out)
    for k in a:
        np.testing.assert_array_equal(a[k], b[k], err_msg=k)


def test_a_specimen_prepared_at_scaled_density_loads_at_the_true_one(tmp_path):
    """`triax prepare` with preparation.density_scaling, then `run --specimen`:
    the specimen file comes back with its scaled masses for stage 1 and the
    loading is at the true masses (the step of an unscaled loading)."""
    scaled = preparation_variant(tmp_path, "scaled", density_scaling=100.0)
    specimen = tmp_path / "specimen.h5"
    assert triax("prepare", scaled, "-o", specimen, "--threads", "1", "-q").returncode == 0
    out = tmp_path / "from_specimen.h5"
    r = triax("run", scaled, "-o", out, "--specimen", specimen, "--threads", "1", "-q")
    assert r.returncode == 0, r.stderr
    true = tmp_path / "true.h5"
    assert triax("run", preparation_variant(tmp_path, "true"), "-o", true, "--threads", "1", "-q").returncode == 0
    a, b = results.load_attrs(true), results.load_attrs(out)
    assert b["time_step_s"] == pytest.approx(a["time_step_s"], rel=1e-12)
    s = results.load_loading(out)
    assert np.nanmax(analysis.energy_closure(s)) < 1e-2
    # Stage 1 ran at the scaled masses: from its first row to the loading's
    # first, the step was the preparation's, 10x the loading's.
    series = results.load_series(out)
    first1, first2 = np.flatnonzero(series["stage"] == 1)[0], np.flatnonzero(series["stage"] == 2)[0]
    dt1 = (series["time"][first2] - series["time"][first1]) / (series["step"][first2] - series["step"][first1])
    assert dt1 == pytest.approx(10 * a["time_step_s"], rel=1e-9)
