"""The Snakemake workflow: dry runs list the expected jobs, and the smoke
reproduction runs for real (in a copy of the checkout: conftest.smoke_run)
and writes results that keep the HDF5 contract; after it, the README's next
commands find nothing to do."""

import os
import subprocess
import sys
from pathlib import Path

import pytest
import yaml

from cli_helpers import PLANS_AFTER_SMOKE, REPO, files_and_times, triax_bin
from triaxdem import results

SNAKEMAKE = str(Path(sys.executable).parent / "snakemake")


def snakemake(where, *args):
    """Snakemake in the checkout copy `where` (never this checkout's results/)."""
    env = dict(os.environ)
    return subprocess.run(
        [SNAKEMAKE, *args, "--cores", "2", "--config", f"triax={triax_bin()}"],
        cwd=where,
        capture_output=True,
        text=True,
        env=env,
    )


def runnable_smoke_cases(bases=("SM", "C6", "MIX")):
    """(study, case) of every smoke case the solver can run, of studies on `bases`."""
    out = []
    for p in sorted((REPO / "studies").glob("*.yaml")):
        if p.stem == "base_sets":
            continue
        study = yaml.safe_load(p.read_text())
        if study["base"] in bases and not study.get("requires"):
            out += [(p.stem, c) for c in study["smoke"]]
    return out


def test_dry_run_of_smoke_lists_every_runnable_case(workflow_dir):
    # --forceall: the listing must not depend on results already on disk
    r = snakemake(workflow_dir, "-n", "smoke", "--forceall")
    assert r.returncode == 0, r.stderr
    for study, case in runnable_smoke_cases():
        path = f"results/smoke/{study}/{case}/result.h5"
        assert path in r.stdout, path


def test_study_that_needs_a_missing_feature_says_so(monkeypatch, tmp_path):
    # No study needs a missing feature now (membranes arrived with issue #19):
    # the refusal is checked on the membranes study with its feature marked missing.
    from triaxdem import scene as make_scene

    monkeypatch.setitem(make_scene.MISSING_FEATURES, "membranes", "flexible membranes")
    try:
        make_scene.main(["membranes", "membranes", "smoke", "-o", str(tmp_path / "s.yaml")])
    except SystemExit as e:
        assert "needs flexible membranes" in str(e)
    else:
        raise AssertionError("make_scene composed a study whose feature is missing")


def test_smoke_reproduction_runs_and_keeps_the_contract(smoke_outputs):
    res = smoke_outputs
    for study, case in runnable_smoke_cases():
        path = res / f"{study}/{case}/result.h5"
        assert results.check_contract(path) == [], path
    figures = list((res / "figures").glob("overview_*.png"))
    assert figures and all(f.stat().st_size > 1000 for f in figures)
    for name in ("fig01_contact_law", "fig14_grain_shapes"):
        assert (res / f"figures/{name}.pdf").stat().st_size > 1000
    # Every paper figure whose studies run at this scale was drawn from them.
    runnable_studies = {study for study, _ in runnable_smoke_cases()}
    drawn = 0
    for script in sorted((REPO / "figures").glob("fig[0-9][0-9]_*.py")):
        feeding = [
            p.stem
            for p in (REPO / "studies").glob("*.yaml")
            if script.stem[:5] in (yaml.safe_load(p.read_text()) or {}).get("figures", [])
        ]
        if not set(feeding) & runnable_studies:
            continue  # a figure none of whose studies runs yet (none since the membranes, #19)
        for ext in ("png", "pdf"):
            assert (res / f"figures/{script.stem}.{ext}").stat().st_size > 1000, script.stem
        drawn += 1
    assert drawn >= 24, drawn
    for ext in ("png", "pdf", "csv"):
        assert (res / f"tables/table2_study_results.{ext}").stat().st_size > 100
    # The report page lists every run and shows every figure.
    report = (res / "report.md").read_text()
    for study, case in runnable_smoke_cases():
        assert f"| {study} | {case} |" in report, (study, case)
    assert report.count("![") >= len(figures) + drawn + 3
    assert "pass marks within tolerance" in report and "claims hold" in report  # the scorecard


def _composed_scene_groups(scale, runs):
    """Groups of (study, case) whose composed scenes are identical, as the workflow finds them."""
    from triaxdem.scene import compose

    groups = {}
    for study, case in runs:
        groups.setdefault(yaml.safe_dump(compose(study, case, scale), sort_keys=True), []).append((study, case))
    return [g for g in groups.values() if len(g) > 1]


def test_identical_scenes_run_once_and_the_others_copy_the_result(smoke_outputs):
    ran = [(p.parts[-3], p.parts[-2]) for p in sorted(smoke_outputs.glob("*/*/result.h5"))]
    groups = _composed_scene_groups("smoke", ran)
    assert groups, "the smoke scale has no shared base case to check"
    for group in groups:
        files = [smoke_outputs / f"{s}/{c}/result.h5" for s, c in group]
        owner, *copies = files
        for copy in copies:
            assert copy.read_bytes() == owner.read_bytes(), (copy, owner)
            assert "copied" in (copy.parent / "run.log").read_text()
        assert "copied" not in (owner.parent / "run.log").read_text()
    # The fast scale's base cases are shared in the same way: one C6 run for four cases.
    every_case = [
        (p.stem, c)
        for p in sorted((REPO / "studies").glob("*.yaml"))
        if p.stem != "base_sets"
        for c in yaml.safe_load(p.read_text())["cases"]
    ]
    fast = [g for g in _composed_scene_groups("fast", every_case) if ("void_ratio", "dense") in g]
    assert fast and {("damping", "a0p08"), ("loading_speed", "v10mm_s"), ("contact_modulus", "Ec_0p3GPa")} <= set(
        fast[0]
    )


def test_a_study_target_remakes_the_report_when_the_scale_has_run(smoke_run):
    """With every smoke run on disk, rerunning one study also remakes the
    report page (its scorecard and runs table; the figures it links)."""
    if smoke_run.checkout is None:
        pytest.skip("TRIAX_SMOKE_RESULTS: no checkout of the smoke run")
    r = snakemake(smoke_run.checkout, "-n", "grain_range", "--forcerun", "run")  # the default scale, smoke
    assert r.returncode == 0, r.stderr[-2000:]
    assert "report_page" in r.stdout and "results/smoke/report.md" in r.stdout, r.stdout[-3000:]


@pytest.mark.parametrize("plan", PLANS_AFTER_SMOKE)
def test_after_the_main_job_the_readme_commands_find_nothing_to_do(smoke_run, plan):
    """The Quick start's main job (scripts/smoke.sh's smoke target), then its
    checkout moved, then a How-do-I study command, the main target again, and
    the main target with the solver by its absolute path, each planned with
    -n: nothing to do (the rules' params name the solver and the venv by paths
    relative to the checkout, rules/common.smk checkout_path)."""
    if smoke_run.checkout is None:
        pytest.skip("TRIAX_SMOKE_RESULTS: no checkout of the smoke run")
    r = smoke_run.plans[plan]
    assert r.returncode == 0, (r.stdout + r.stderr)[-3000:]
    assert "Nothing to be done" in r.stdout + r.stderr, (r.stdout + r.stderr)[-3000:]


def test_the_smoke_run_leaves_this_checkouts_results_alone(smoke_run):
    """The smoke run and its plans happened in a copy (conftest.smoke_run):
    this checkout's results/ (a user's) holds the files it held before, unchanged."""
    if smoke_run.checkout is None:
        pytest.skip("TRIAX_SMOKE_RESULTS: no checkout of the smoke run")
    assert REPO not in smoke_run.results.parents
    assert files_and_times(REPO / "results") == smoke_run.own_results
