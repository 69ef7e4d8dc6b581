"""One job plan (triaxdem.plan): the workflow's jobs at every scale are the
plan's, the cost model estimates the same jobs, and a results folder is put
right before the plan by python -m triaxdem.refresh, not while the workflow is
parsed."""

import re
import subprocess

import pytest
import yaml

from cli_helpers import REPO, workflow_copy
from triaxdem import cost, refresh
from triaxdem import plan as job_plan

SNAKEMAKE = REPO / ".venv" / "bin" / "snakemake"


def planned_jobs(workflow_dir, target, scale):
    """{rule: [(inputs, outputs)]} of `snakemake -n --forceall TARGET` at `scale`."""
    cmd = [str(SNAKEMAKE), "-n", "--forceall", "--cores", "1", target, "--config", f"scale={scale}"]
    r = subprocess.run(cmd, cwd=workflow_dir, capture_output=True, text=True)
    assert r.returncode == 0, (r.stdout + r.stderr)[-3000:]
    jobs = {}
    for block in re.split(r"^rule ", r.stdout, flags=re.M)[1:]:
        rule = block.split(":", 1)[0]
        fields = dict(re.findall(r"^    (input|output): (.*)$", block, flags=re.M))
        jobs.setdefault(rule, []).append((fields.get("input", "").split(", "), fields.get("output", "").split(", ")))
    return jobs


def case_of(path):
    study, case = path.split("/")[2:4]
    return study, case


@pytest.mark.parametrize("scale", job_plan.SCALES)
def test_the_workflow_plans_the_jobs_the_cost_model_estimates(workflow_dir, scale):
    jobs = planned_jobs(workflow_dir, "all", scale)
    plan = job_plan.of()
    specimens, runs = cost.plan(scale)
    assert {f"results/{scale}/specimens/{j.name}.h5" for j in specimens} == {
        outputs[0] for _, outputs in jobs["prepare"]
    }
    simulated = {case_of(outputs[0]) for inputs, outputs in jobs["run"] if inputs[0].endswith("scene.yaml")}
    copied = {case_of(outputs[0]) for inputs, outputs in jobs["run"] if inputs[0].endswith("result.h5")}
    assert simulated and not simulated & copied

    def key(scene):
        return yaml.safe_dump(scene, sort_keys=True)

    # The solver runs once per distinct scene of the plan, no more.
    assert sorted(key(plan.compose(s, c, scale)) for s, c in simulated) == sorted(key(j.scene) for j in runs)
    planned = {tuple(n.split("/")) for j in runs for n in [j.name, *j.copies]}
    assert planned <= simulated | copied
    # Anything more is the run a planned copy copies (the first in study order).
    assert (simulated | copied) - planned <= {plan.run_owner[(scale, *c)] for c in planned}
    # Every planned case is a runnable case of a paper study at this scale.
    assert planned == {(s, c) for s in plan.paper_studies for c in plan.cases(s, scale) if plan.runnable(s, scale, c)}


def test_the_cost_model_reads_the_workflows_plan_object():
    assert job_plan.of() is job_plan.of(REPO)
    _, runs = cost.plan("smoke")
    assert all(j.scene is job_plan.of().compose(*j.name.split("/"), "smoke") for j in runs)


def test_parsing_the_workflow_writes_nothing(tmp_path):
    """A stale scene and a damaged result are left as they are by snakemake
    itself (a dry run and a listing); python -m triaxdem.refresh lists them
    for a dry run and puts them right for a real one."""
    workflow_dir = workflow_copy(tmp_path / "workflow")
    scene = workflow_dir / "results/smoke/void_ratio/dense/scene.yaml"
    scene.parent.mkdir(parents=True, exist_ok=True)
    scene.write_text("# stale\n")
    result = scene.parent / "result.h5"
    result.write_bytes(b"not HDF5")
    for args in (["-n", "--cores", "1", "smoke"], ["--list-rules"]):
        r = subprocess.run([str(SNAKEMAKE), *args], cwd=workflow_dir, capture_output=True, text=True)
        assert r.returncode == 0, r.stderr[-2000:]
        assert scene.read_text() == "# stale\n" and result.read_bytes() == b"not HDF5"
    found = list(refresh.stale_scenes(job_plan.of(workflow_dir), workflow_dir / "results"))
    assert [p for p, _ in found] == [scene]
    refresh.main(["--root", str(workflow_dir), "--", "-d", str(workflow_dir), "-n"])  # a dry run: listed only
    assert scene.read_text() == "# stale\n" and result.exists()
    refresh.main(["--root", str(workflow_dir), "--results", str(workflow_dir / "results")])
    assert scene.read_text() == job_plan.of(workflow_dir).scene_text("void_ratio", "dense", "smoke")
    assert not result.exists() and (scene.parent / "result.h5.damaged").exists()
