"""The cost estimate (python -m triaxdem.cost, `triax check --estimate`): the
solver's step counts against a real run, the cost model file, the jobs of a
profile as the workflow makes them, and bad input."""

import copy
import subprocess
import sys

import h5py
import pytest
import yaml

from cli_helpers import REPO, TINY_SCENE, triax, triax_bin
from triaxdem import cost


def _cost(*args):
    return subprocess.run(
        [sys.executable, "-m", "triaxdem.cost", "--triax", triax_bin(), *args],
        capture_output=True,
        text=True,
        cwd=REPO,
    )


@pytest.fixture(scope="module")
def tiny_run(tmp_path_factory):
    """tests/data/tiny.yaml prepared, estimated from its specimen, and run from it."""
    d = tmp_path_factory.mktemp("tiny")
    spec, out = d / "spec.h5", d / "run.h5"
    r = triax("prepare", TINY_SCENE, "-o", spec, "--threads", "1", "-q")
    assert r.returncode == 0, r.stderr
    before = triax("check", TINY_SCENE, "--estimate")
    assert before.returncode == 0, before.stderr
    after = triax("check", TINY_SCENE, "--estimate", "--specimen", spec)
    assert after.returncode == 0, after.stderr
    run = triax("run", TINY_SCENE, "--specimen", spec, "-o", out, "--threads", "1")
    assert run.returncode == 0, run.stderr
    return yaml.safe_load(before.stdout), yaml.safe_load(after.stdout), out, run.stderr


def test_estimate_matches_the_run(tiny_run):
    before, after, out, stderr = tiny_run
    with h5py.File(out, "r") as f:
        a = f.attrs
        steps, prep, loading = int(a["steps"]), int(a["preparation_steps"]), int(a["loading_steps"])
        assert prep + loading == steps
        # The loading's time step is the solver's own, bit for bit; the grains those of the seed.
        assert before["time_step_loading_s"] == after["time_step_loading_s"] == float(a["time_step_s"])
        assert before["grain_count"] == int(a["grain_count"])
        assert before["sphere_count"] == after["sphere_count"] == int(a["sphere_count"])
        # Stage 1 after the specimen settles too: its minimum is a lower bound.
        with h5py.File(out.with_name("spec.h5"), "r") as s:
            stage1 = prep - int(s["state"].attrs["step"])
        assert stage1 >= after["friction_switch_min_steps"] == before["friction_switch_min_steps"] > 0
    # From the specimen's gap: the loading's steps within stage 1's settling of the gap;
    # from the target box edge (before a preparation): within the prepared gap's difference.
    assert after["loading_steps"] == pytest.approx(loading, rel=2e-3)
    assert before["loading_steps"] == pytest.approx(loading, rel=0.15)
    # The run's last line says its steps.
    last = stderr.strip().splitlines()[-1]
    assert last.startswith(f"triax: steps: {prep} preparation (stages 0 and 1), {loading} loading")


def test_the_cost_model_file_is_valid_and_sourced():
    model = cost.CostModel.load()
    assert all(r["source"].strip() for r in model.rates)
    for kind in cost.KINDS:
        assert model.rate(kind, 1, 1000) > 0 and model.rate(kind, 64, 1e6) > 0
    assert model.runtime_minutes(0) == model.floor_minutes
    assert model.runtime_minutes(3600) == max(model.floor_minutes, 60 * model.margin)


@pytest.mark.parametrize(
    "change, message",
    [
        (lambda m: m["rates"][0].pop("source"), "source"),
        (lambda m: m["rates"][0].update(sphere_steps_per_s=-1), "positive"),
        (lambda m: m["rates"][0].update(kind="rods"), "kind"),
        (lambda m: m.pop("runtime"), "runtime"),
        (lambda m: m.update(rates=[r for r in m["rates"] if r["kind"] == "spheres"]), "one-thread"),
    ],
)
def test_a_bad_cost_model_is_refused(change, message):
    raw = copy.deepcopy(cost.CostModel.load().raw)
    change(raw)
    with pytest.raises(cost.CostError, match=message):
        cost.CostModel.from_dict(raw)


def test_rates_interpolate_between_sizes_and_keep_the_nearest_beyond():
    m = cost.CostModel.load()
    raw = copy.deepcopy(m.raw)
    raw["rates"] = [
        {"kind": "spheres", "threads": 1, "spheres": 100, "sphere_steps_per_s": 1e6, "source": "t"},
        {"kind": "spheres", "threads": 1, "spheres": 10000, "sphere_steps_per_s": 4e6, "source": "t"},
        {"kind": "clusters", "threads": 1, "spheres": 100, "sphere_steps_per_s": 1e6, "source": "t"},
    ]
    m = cost.CostModel.from_dict(raw)
    assert m.rate("spheres", 1, 1000) == pytest.approx(2e6)
    assert m.rate("spheres", 1, 10) == pytest.approx(1e6) and m.rate("spheres", 4, 1e6) == pytest.approx(4e6)


def test_plan_runs_each_scene_once_and_shares_specimens():
    specimens, runs = cost.plan("smoke")
    names = [j.name for j in runs] + [c for j in runs for c in j.copies]
    assert len(names) == len(set(names))
    assert "void_ratio/dense" in names and "membranes/membranes" in names
    assert {j.specimen for j in runs} == {j.name for j in specimens}
    assert sum(len(j.copies) for j in runs) > 0


def test_estimate_prints_every_study_and_a_total():
    r = _cost("estimate", "--scale", "smoke", "--cores", "2")
    assert r.returncode == 0, r.stderr
    for study in ("void_ratio", "grain_range", "shape_mixture"):
        assert f"| {study} |" in r.stdout
    assert "| **total** |" in r.stdout


@pytest.mark.parametrize(
    "args, says",
    [
        (["estimate", "--scale", "huge"], "unknown scale 'huge'"),
        (["estimate", "--scale", "fast", "--cores", "0"], "--cores"),
        (["estimate", "--scale", "fast", "--cores", "two"], "--cores"),
        (["estimate", "--scale", "fast", "--target", "nothing"], "unknown target"),
        (["runtime", "--scale", "smoke", "run", "void_ratio/nothing"], "no run job"),
    ],
)
def test_bad_input_gives_one_line_and_a_nonzero_exit(args, says):
    r = _cost(*args)
    assert r.returncode == 2
    assert len(r.stderr.strip().splitlines()) == 1 and says in r.stderr, r.stderr


def test_without_a_solver_it_says_so():
    r = subprocess.run(
        [sys.executable, "-m", "triaxdem.cost", "--triax", "/nonexistent/triax", "estimate", "--scale", "smoke"],
        capture_output=True,
        text=True,
    )
    assert r.returncode == 2 and len(r.stderr.strip().splitlines()) == 1 and "build it" in r.stderr
