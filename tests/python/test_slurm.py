"""The SLURM profile (profiles/slurm): its dry run needs no SLURM at all, and
the smoke reproduction goes through a real single-node SLURM on localhost
(scripts/slurm_localhost.sh): sbatch, srun inside each job, accounting in
slurmdbd, and results that keep the HDF5 contract.

The real run (marker `slurm`) starts the cluster itself: the script installs
what is missing with apt-get and needs root. Where it cannot, the test is
skipped with the script's reason, or fails if TRIAX_REQUIRE_SLURM=1. A cluster
this test started is stopped afterwards; one that was already running stays.
Deselect with `-m "not slurm"`."""

import os
import re
import shutil
import subprocess
from pathlib import Path

import pytest

from cli_helpers import REPO, triax_bin, workflow_copy
from test_workflow import SNAKEMAKE, runnable_smoke_cases
from triaxdem import results

PROFILE = REPO / "profiles" / "slurm"
SCRIPT = REPO / "scripts" / "slurm_localhost.sh"
SLURM_COMMANDS = ("sbatch", "srun", "sinfo", "squeue", "sacct", "sacctmgr", "scontrol", "scancel", "sshare")


def _env(**extra):
    env = dict(os.environ)
    env.setdefault("OMP_WAIT_POLICY", "PASSIVE")
    for k in ("TRIAX_SLURM_PARTITION", "TRIAX_SLURM_ACCOUNT"):
        env.pop(k, None)
    env.update(extra)
    return env


def _dry_run_env(tmp_path, **extra):
    """PATH with the venv and the few commands snakemake calls, and no SLURM
    command, as on a machine without SLURM."""
    bin_dir = tmp_path / "bin"
    bin_dir.mkdir()
    for c in ("which", "sh", "bash", "env"):
        (bin_dir / c).symlink_to(shutil.which(c))
    env = _env(PATH=f"{Path(SNAKEMAKE).parent}{os.pathsep}{bin_dir}", **extra)
    env.pop("SLURM_CONF", None)
    return env


def _dry_run(env, workdir):
    return subprocess.run(
        [
            SNAKEMAKE,
            "--profile",
            str(PROFILE),
            "-n",
            "smoke",
            "--forceall",
            "--ignore-incomplete",
            "--config",
            f"triax={triax_bin()}",
        ],
        cwd=workdir,
        capture_output=True,
        text=True,
        env=env,
        timeout=300,
    )


def test_profile_dry_run_needs_no_slurm(tmp_path, workflow_dir):
    env = _dry_run_env(tmp_path)
    assert not any(shutil.which(c, path=env["PATH"]) for c in SLURM_COMMANDS)
    r = _dry_run(env, workflow_dir)
    assert r.returncode == 0, (r.stdout + r.stderr)[-3000:]
    assert "Using profile" in r.stdout + r.stderr
    for study, case in runnable_smoke_cases():
        assert f"results/smoke/{study}/{case}/result.h5" in r.stdout
    # The rules' own runtime wins over the profile's default; jobs without one
    # get the default.
    assert re.search(r"rule run:(?:\n .*)*\n +resources: .*runtime=30\b", r.stdout)
    assert re.search(r"rule overview:(?:\n .*)*\n +resources: .*runtime=60\b", r.stdout)
    assert "slurm_partition" not in r.stdout and "slurm_account" not in r.stdout


def test_slurm_runtimes_come_from_the_cost_estimate(tmp_path, workflow_dir):
    """Each prepare and run job asks for its own estimate x the margin (at
    least the floor): python -m triaxdem.cost, not a flat 7 days."""
    from triaxdem import cost

    r = subprocess.run(
        [SNAKEMAKE, "--profile", str(PROFILE), "-n", "all", "--forceall", "--ignore-incomplete",
         "--config", "scale=fast", f"triax={triax_bin()}"],
        cwd=workflow_dir, capture_output=True, text=True, env=_dry_run_env(tmp_path), timeout=300,
    )  # fmt: skip
    assert r.returncode == 0, (r.stdout + r.stderr)[-3000:]
    asked = {}
    for rule, body in re.findall(r"^rule (prepare|run):\n((?: .*\n)+)", r.stdout, re.M):
        w = dict(kv.split("=") for kv in re.search(r"wildcards: (.*)", body).group(1).split(", "))
        name = w["specimen"] if rule == "prepare" else f"{w['study']}/{w['case']}"
        asked[(rule, name)] = int(re.search(r"runtime=(\d+)", body).group(1))
    specimens, runs = cost.plan("fast")
    assert {n for rule, n in asked if rule == "prepare"} == {j.name for j in specimens}
    model = cost.CostModel.load()
    for (rule, name), minutes in asked.items():
        assert minutes == cost.job_runtime_minutes("fast", rule, name, 1, triax_bin()), (rule, name)
        assert minutes >= model.floor_minutes
    # The slowest jobs of the scale ask for more than the floor, all for less than the flat 7 days of before.
    assert max(asked.values()) > model.floor_minutes and max(asked.values()) < 7 * 24 * 60


def test_profile_takes_partition_and_account_from_the_environment(tmp_path, workflow_dir):
    r = _dry_run(_dry_run_env(tmp_path, TRIAX_SLURM_PARTITION="compute", TRIAX_SLURM_ACCOUNT="proj123"), workflow_dir)
    assert r.returncode == 0, (r.stdout + r.stderr)[-3000:]
    assert re.search(
        r"rule prepare:(?:\n .*)*\n +resources: .*slurm_partition=compute, slurm_account=proj123", r.stdout
    )


@pytest.fixture(scope="module")
def slurm_cluster():
    """SLURM_CONF of the localhost cluster, started by the script if needed."""
    if not SCRIPT.exists() or shutil.which("bash") is None:
        pytest.skip("scripts/slurm_localhost.sh or bash missing")
    was_running = subprocess.run(["bash", str(SCRIPT), "status"], capture_output=True, text=True).returncode == 0
    r = subprocess.run(["bash", str(SCRIPT), "start"], capture_output=True, text=True, timeout=1200)
    if r.returncode != 0:
        if not was_running:
            subprocess.run(["bash", str(SCRIPT), "stop"], capture_output=True, text=True, timeout=300)
        why = (r.stderr.strip().splitlines() or [f"exit {r.returncode}"])[-1]
        if os.environ.get("TRIAX_REQUIRE_SLURM") == "1":
            pytest.fail(f"no SLURM on localhost: {why}")
        pytest.skip(f"no SLURM on localhost: {why}")
    conf = re.search(
        r"SLURM_CONF=(\S+)",
        subprocess.run(["bash", str(SCRIPT), "env"], capture_output=True, text=True, check=True).stdout,
    ).group(1)
    yield conf
    if not was_running:
        subprocess.run(["bash", str(SCRIPT), "stop"], capture_output=True, text=True, timeout=300)


# What goes through SLURM: by default the smoke cases of the sphere (SM)
# studies (13 SLURM jobs, about 3 minutes on 2 cores, which keeps CI within
# its budget; every job takes the same path through the plugin), or
# TRIAX_SLURM_TARGET=smoke for the whole smoke reproduction (about 10 minutes).
FULL_SMOKE = os.environ.get("TRIAX_SLURM_TARGET", "") == "smoke"


@pytest.mark.slurm
def test_smoke_through_slurm_on_localhost(slurm_cluster, tmp_path):
    cases = runnable_smoke_cases() if FULL_SMOKE else runnable_smoke_cases(bases=("SM",))
    targets = ["smoke"] if FULL_SMOKE else sorted({study for study, _ in cases})
    work = workflow_copy(tmp_path / "repo")
    # The solver as it is now: a rebuild during the minutes of the run must not
    # give specimens and loading runs different binaries.
    triax = shutil.copy2(triax_bin(), work / "triax")
    env = _env(SLURM_CONF=slurm_cluster, TRIAX_SLURM_ACCOUNT="triax")
    # A fresh copy: its results/ and .snakemake/ are its own, so the normal
    # smoke results of the work tree stay as they are.
    r = subprocess.run(
        [
            SNAKEMAKE,
            "--profile",
            "profiles/slurm",
            *targets,
            "--config",
            f"triax={triax}",
            "scale=smoke",
            # a localhost cluster answers at once: poll sooner than on a real one
            "--slurm-init-seconds-before-status-checks",
            "5",
        ],
        cwd=work,
        capture_output=True,
        text=True,
        env=env,
        timeout=1800,
    )
    log = r.stdout + r.stderr
    assert r.returncode == 0, log[-5000:]

    # Every simulation went through sbatch: one SLURM job per prepare and run job.
    run_id = re.search(r"SLURM run ID: (\S+)", log).group(1)
    job_ids = re.findall(r"has been submitted with SLURM jobid (\d+)", log)
    n_sims = len(re.findall(r"^rule (?:prepare|run):$", log, re.M))
    n_runs = len(cases)
    assert n_sims > n_runs and len(job_ids) == n_sims, (job_ids, n_sims)

    # ... and slurmdbd accounted each: completed, in the account given, with
    # the srun step that the job step executor starts inside the batch script.
    acct = subprocess.run(
        ["sacct", "-n", "-P", "-j", ",".join(job_ids), "-o", "JobID,JobName,Account,State,ExitCode"],
        capture_output=True,
        text=True,
        env=env,
        check=True,
    ).stdout
    rows = [line.split("|") for line in acct.splitlines() if line]
    jobs = {row[0]: row for row in rows if "." not in row[0]}
    assert set(jobs) == set(job_ids), acct
    for jid, name, account, state, exit_code in jobs.values():
        assert (name, account, state, exit_code) == (run_id, "triax", "COMPLETED", "0:0"), (jid, acct)
    steps = {row[0].split(".")[0] for row in rows if row[0].endswith(".0") and row[3] == "COMPLETED"}
    assert steps == set(job_ids), acct

    for study, case in cases:
        path = work / f"results/smoke/{study}/{case}/result.h5"
        assert results.check_contract(path) == [], path
    figures = list((work / "results/smoke/figures").glob("overview_*.png"))
    assert figures and all(f.stat().st_size > 1000 for f in figures)
