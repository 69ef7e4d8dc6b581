"""The report page (workflow/scripts/make_report.py): every run, the simulated
ones included where only their copies are given, each copy marked as the copy
of its run; every paper figure 1-28 and Table I with its caption, shown where
its product is given, otherwise with the reason it is missing."""

import re
from pathlib import Path

import pytest

import make_report

PAPER_IDS = [f"Figure {n}" for n in range(1, 29)] + ["Table I"]


@pytest.fixture(scope="module")
def page(smoke_outputs, tmp_path_factory):
    runs = sorted(smoke_outputs.glob("*/*/result.h5"))
    copies = {r: make_report.copied_from(r) for r in runs}
    owners = {v for v in copies.values() if v}
    assert owners, "the smoke set has no copy"
    # as the workflow did before: the owners of copies left out of --results
    given = [r for r in runs if f"{r.parent.parent.name}/{r.parent.name}" not in owners]
    figures = sorted((smoke_outputs / "figures").glob("*.png")) + sorted((smoke_outputs / "tables").glob("*.png"))
    figures = [f for f in figures if not f.name.startswith("fig07_")]  # one paper figure left out
    out = tmp_path_factory.mktemp("report") / "report.md"
    args = ["--scale", "smoke", "--no-scorecard", "-o", str(out), "--results", *map(str, given)]
    make_report.main(args + ["--figures", *map(str, figures)])
    return out.read_text(), runs, copies, figures


def test_every_run_is_listed_and_copies_are_marked(page):
    text, runs, copies, _ = page
    for r in runs:
        study, case = r.parent.parent.name, r.parent.name
        row = [line for line in text.splitlines() if line.startswith(f"| {study} | {case} |")]
        assert len(row) == 1, (study, case)
        made = row[0].split("|")[3].strip()
        assert made == (f"copy of {copies[r]}" if copies[r] else "simulated"), row
    n_copies = sum(1 for v in copies.values() if v)
    assert f"{len(runs)} runs: {len(runs) - n_copies} simulated, {n_copies} copies" in text


def test_the_membrane_runs_have_their_correction_row(page):
    """With membranes, sigma3 on the grains is the cell pressure plus the rings'
    hoop stress: each membrane run has one row of the correction table, and
    no rigid-wall run has one."""
    text, runs, _, _ = page
    assert "Membrane correction:" in text
    for r in runs:
        run = f"{r.parent.parent.name}/{r.parent.name}"
        rows = [line for line in text.splitlines() if line.startswith(f"| {run} |")]
        expected = 1 if run == "membranes/membranes" else 0
        assert len(rows) == expected, (run, rows)


def test_every_paper_figure_is_listed_with_a_caption(page):
    text, _, _, figures = page
    sections = re.split(r"^### ", text.split("## Figures", 1)[1], flags=re.M)[1:]
    by_name = {s.split(" (", 1)[0].split("\n", 1)[0]: s for s in sections}
    assert [n for n in by_name if n in PAPER_IDS] == PAPER_IDS
    given = {f.stem for f in figures}
    for name in PAPER_IDS:
        body = by_name[name]
        assert f"\n{name}:" in body, (name, body[:200])  # the caption, from the script's docstring
        shown = re.findall(r"!\[[^]]*\]\(([^)]+)\)", body)
        if shown:
            assert all(re.search(r"[^/]+(?=\.png$)", s).group(0) in given for s in shown)
        else:
            assert "**Not made at scale `smoke`:**" in body, name
    assert "Not made at scale `smoke`:** not made for this page" in by_name["Figure 7"]
    assert "![" in by_name["Figure 2"] and "![" in by_name["Table I"]
    assert "### Other figures and tables" in text and "#### table2_study_results" in text


def test_why_a_figure_is_missing(monkeypatch):
    blocked = [("membranes", {"requires": "membranes", "smoke": ["membranes"]})]
    monkeypatch.setitem(make_report.MISSING_FEATURES, "membranes", "flexible membranes")
    assert "cannot run its studies yet" in make_report.why_missing("fig26", "smoke", blocked)
    assert "has a case" in make_report.why_missing("fig02", "smoke", [("void_ratio", {"smoke": []})])
    assert "no script" in make_report.why_missing("fig99", "smoke", [])
    assert "snakemake --cores N fig02" in make_report.why_missing("fig02", "smoke", [("void_ratio", {"smoke": ["x"]})])


def test_snakemake_report_has_every_figure_with_its_caption(smoke_outputs, tmp_path):
    """`snakemake --report` (rules/figures.smk marks the PNGs with report()):
    every figure and table PNG of the smoke run, its caption the script's docstring."""
    import os
    import shutil
    import subprocess
    import sys

    from cli_helpers import triax_bin, workflow_copy

    wf = workflow_copy(tmp_path / "wf")
    # the smoke results, linked file by file (the workflow's integrity check may move links, never the files)
    shutil.copytree(smoke_outputs, wf / "results" / "smoke", copy_function=os.symlink, dirs_exist_ok=True)
    html = tmp_path / "report.html"
    snakemake = str(Path(sys.executable).parent / "snakemake")
    r = subprocess.run(
        [snakemake, "--report", str(html), "smoke", "--config", f"triax={triax_bin()}"],
        cwd=wf,
        capture_output=True,
        text=True,
    )
    assert r.returncode == 0, r.stderr[-3000:]
    text = html.read_text()
    pngs = sorted((smoke_outputs / "figures").glob("fig*.png")) + sorted((smoke_outputs / "tables").glob("*.png"))
    assert pngs
    for png in pngs:
        entry = re.search(rf'"name": "{re.escape(png.name)}", [^{{}}]*?"caption": "([^"]*)', text)
        assert entry, png.name
        assert entry.group(1).startswith(("<p>Figure", "<p>Table")), (png.name, entry.group(1)[:80])
    assert '"Paper figures"' in text and '"Study overviews"' in text
