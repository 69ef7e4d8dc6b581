"""Every paper figure (1-28) and Table I has a workflow target, every study
family feeds at least one, and a dry run of each figure target resolves."""

import re
import subprocess

import yaml

from cli_helpers import REPO
from triaxdem.scene import MISSING_FEATURES

SNAKEMAKE = REPO / ".venv" / "bin" / "snakemake"
FIGURES = [f"fig{n:02d}" for n in range(1, 29)] + ["table1"]


def test_every_study_names_paper_figures():
    for path in sorted((REPO / "studies").glob("*.yaml")):
        if path.stem == "base_sets":
            continue
        study = yaml.safe_load(path.read_text())
        figs = study["figures"]
        if study.get("paper", True) is False:  # the numerics study: its own target and figure
            assert figs == [] and path.stem == "convergence", path.name
            continue
        assert figs and all(f in FIGURES for f in figs), (path.name, figs)


def test_every_figure_and_table_is_a_target_of_the_workflow(workflow_dir):
    r = subprocess.run([str(SNAKEMAKE), "--list-rules"], cwd=workflow_dir, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    rules = set(r.stdout.split())
    missing = [f for f in FIGURES if f not in rules]
    assert not missing, missing


def dry_run(workflow_dir, target, scale, cores):
    """`snakemake -n --forceall` of one target at one scale (the plan, nothing runs)."""
    cmd = [str(SNAKEMAKE), "-n", "--forceall", "--ignore-incomplete", "--cores", str(cores), target]
    return subprocess.run([*cmd, "--config", f"scale={scale}"], cwd=workflow_dir, capture_output=True, text=True)


def test_table1_dry_run_plans_the_shape_table(workflow_dir):
    r = dry_run(workflow_dir, "table1", "smoke", 1)
    assert r.returncode == 0, (r.stdout + r.stderr)[-3000:]
    assert re.search(r"table1_shape_indexes", r.stdout), r.stdout[-2000:]


# The workflow has one environment (the bootstrap's venv and Debian packages)
# and no per-rule conda or container environments, on purpose (README), so
# Snakemake's recommendation to give each rule one is the lint it may report.
ACCEPTED_LINTS = {"Specify a conda environment or container for each rule."}


def test_snakemake_lint_passes(workflow_dir):
    r = subprocess.run([str(SNAKEMAKE), "--lint"], cwd=workflow_dir, capture_output=True, text=True)
    text = r.stdout + r.stderr
    lints = set(re.findall(r"^\s+\* (.+?):?$", text, flags=re.M))
    assert r.returncode == 0 or (lints and lints <= ACCEPTED_LINTS), text[-3000:]


def test_dry_run_of_all_lists_every_runnable_case_at_each_scale(workflow_dir):
    for scale in ("smoke", "fast", "paper", "exact"):
        r = dry_run(workflow_dir, "all", scale, 2)
        assert r.returncode == 0, (scale, (r.stdout + r.stderr)[-2000:])
        for path in sorted((REPO / "studies").glob("*.yaml")):
            if path.stem == "base_sets":
                continue
            study = yaml.safe_load(path.read_text())
            if study.get("paper", True) is False:
                continue  # `convergence` has its own target (tests/python/test_convergence.py)
            if study.get("requires") in MISSING_FEATURES:
                continue  # a study the solver cannot run yet (test_workflow checks the message)
            cases = study["smoke"] if scale == "smoke" else list(study["cases"])
            for case in cases:
                assert f"results/{scale}/{path.stem}/{case}/result.h5" in r.stdout, (scale, path.stem, case)
        for product in ("fig01_contact_law.png", "fig14_grain_shapes.png"):
            assert f"results/{scale}/figures/{product}" in r.stdout, (scale, product)


def test_a_study_target_remakes_the_paper_figures_it_feeds(workflow_dir):
    """`snakemake grain_range` leaves none of its figures stale (fig24, which
    other studies feed too, brings their runs along)."""
    r = dry_run(workflow_dir, "grain_range", "smoke", 2)
    assert r.returncode == 0, r.stderr[-2000:]
    for product in (
        "fig19_grain_range",
        "fig20_grain_range_coordination",
        "fig21_grain_range_void_std",
        "fig24_sm_energies",
    ):
        assert f"results/smoke/figures/{product}.png" in r.stdout, product
    assert "results/smoke/specimen_size/" in r.stdout  # a run fig24 needs
    assert "fig02_" not in r.stdout  # a figure of another study only
