"""Every command of the README's "How do I" table runs as written: Snakemake
commands through a dry run (`-n` added) in a copy of the checkout, the others
verbatim. A command the test cannot run (it installs software, or waits for
input) is listed in NOT_RUN with the reason and the test that covers it, so a
new row cannot go untested unnoticed. The smoke results must exist (this file
is in the pytest_workflow entry, after the smoke run)."""

import re
import subprocess
import sys
from pathlib import Path

import pytest

from cli_helpers import REPO, triax_bin, triax_env, workflow_copy

NOT_RUN = {
    "tail -f results/<scale>/<study>/<case>/run.log": "waits for ever; the progress lines: test_cli.py",
    "kill -TERM <pid of scripts/snakemake.sh>": "test_workflow_integrity.py stops and resumes a workflow so",
    "python -m triaxdem.carry save/restore": "a pair of commands named, not a command; test_carry.py",
    "TRIAX_WITH_YADE=1 scripts/bootstrap.sh": "installs YADE; the bench's own script",
    ".venv/bin/python bench/yade_vs_triax.py --workdir bench_run": "needs YADE (above)",
    "results/<scale>/report.md": "a path",
    "results/<scale>/<study>/<case>/result.xdmf": "a path (test_triaxial.py checks the XDMF)",
    "results/<scale>/specimens/<id>.log": "a path",
    "--rerun-incomplete": "a flag (with the stop command above)",
    "-n": "a flag",
    "scripts/snakemake.sh --cores 2 --report report.html smoke": "test_figures_report.py builds a --report page",
    "fig01": "a target name",
    "fig28": "a target name",
    "table1": "a target name",
    "triax check": "a subcommand named (test_cli.py)",
    "triax schema": "a subcommand named (test_docs.py)",
    "reproduction/fast/": "a path (test_record.py checks each committed record)",
    ".venv/bin/python -m triaxdem.record draw --scale paper": "writes into the record; test_record.py draws a copy"
    " of each committed record and compares",
}


def how_do_i_commands():
    text = (REPO / "README.md").read_text()
    table = text.split("## How do I", 1)[1].split("\n## ", 1)[0]
    rows = [line for line in table.splitlines() if line.startswith("| ") and not line.startswith("| to ")]
    out = []
    for row in rows:
        cells = row.split(" | ")
        out += re.findall(r"`([^`]+)`", cells[-1])
    return out


def test_the_table_has_its_rows():
    cmds = how_do_i_commands()
    assert len(cmds) >= 12 and any(c.startswith("scripts/snakemake.sh") for c in cmds), cmds


@pytest.fixture(scope="module")
def checkout_copy(tmp_path_factory):
    wf = workflow_copy(tmp_path_factory.mktemp("readme"))
    (wf / ".venv").symlink_to(REPO / ".venv")
    return wf


@pytest.mark.parametrize("command", how_do_i_commands())
def test_every_command_of_the_how_do_i_table_runs(command, checkout_copy, smoke_outputs, tmp_path):
    if command in NOT_RUN:
        return
    if command.startswith("scripts/snakemake.sh"):
        # The plan, in a copy (nothing runs): the target, profile and config resolve.
        args = command.split()[1:] + ["-n"]
        if "--config" in args:  # one --config flag: a second would replace the first
            args.insert(args.index("--config") + 1, f"triax={triax_bin()}")
        else:
            args += ["--config", f"triax={triax_bin()}"]
        r = subprocess.run(
            [str(checkout_copy / "scripts/snakemake.sh"), *args], capture_output=True, text=True, env=triax_env()
        )
        assert r.returncode == 0, (command, r.stderr[-2000:])
        return

    # Files a command writes go to a temporary folder, not into the checkout.
    # The results are the smoke run's (TRIAX_SMOKE_RESULTS may put them elsewhere).
    def outputs_to_tmp(args):
        where = {"results/smoke": str(smoke_outputs), "results": str(smoke_outputs.parent)}
        return [str(tmp_path / a) if a.endswith((".h5", ".md")) and "/" not in a else where.get(a, a) for a in args]

    if command.startswith("build/solver/triax"):
        args = outputs_to_tmp(command.split()[1:])
        r = subprocess.run([triax_bin(), *args], cwd=REPO, capture_output=True, text=True, env=triax_env())
        assert r.returncode == 0, (command, r.stderr[-2000:])
        return
    if command.startswith(".venv/bin/python -m triaxdem."):
        r = subprocess.run(outputs_to_tmp(command.split()), cwd=REPO, capture_output=True, text=True)
        assert r.returncode == 0, (command, r.stdout[-1000:], r.stderr[-2000:])
        return
    if command.startswith(".venv/bin/python figures/"):
        # A figure redrawn from committed files (the record): globs expand in the checkout.
        args = []
        for a in command.split()[1:]:
            matched = sorted(str(p) for p in REPO.glob(a)) if "*" in a else [a]
            assert matched, (command, f"{a} matches no file in the checkout")
            args += matched
        args = [str(tmp_path / Path(a).name) if i and args[i - 1] == "-o" else a for i, a in enumerate(args)]
        r = subprocess.run([sys.executable, *args], cwd=REPO, capture_output=True, text=True)
        assert r.returncode == 0, (command, r.stderr[-2000:])
        return
    pytest.fail(f"README command {command!r} is neither run here nor listed in NOT_RUN with a reason")
