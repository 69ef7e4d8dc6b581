"""The solver's OpenMP threads wait passively unless the user chose otherwise:
read back from the runtime itself (`triax openmp` prints omp_display_env); and
the thread count a run takes."""

import os
import shutil
import subprocess

import h5py
import pytest

from cli_helpers import triax, triax_bin


def wait_policy(**env_changes):
    env = {k: v for k, v in os.environ.items() if k != "OMP_WAIT_POLICY"}
    env.update(env_changes)
    r = subprocess.run([triax_bin(), "openmp"], capture_output=True, text=True, env=env)
    assert r.returncode == 0, r.stderr
    lines = [line for line in (r.stdout + r.stderr).splitlines() if "OMP_WAIT_POLICY" in line]
    assert len(lines) == 1, r.stderr
    return lines[0].split("=")[1].strip().strip("'")


def test_threads_wait_passively_by_default():
    assert wait_policy() == "PASSIVE"


def test_the_users_own_policy_wins():
    assert wait_policy(OMP_WAIT_POLICY="ACTIVE") == "ACTIVE"
    assert wait_policy(OMP_WAIT_POLICY="passive") == "PASSIVE"


# The thread count a run takes (app/thread_count.hpp), read back from `triax
# openmp` (its line "threads: N (source)") and from a result file, not timed.
def resolved_threads(*args, prefix=(), **env_changes):
    env = {k: v for k, v in os.environ.items() if k not in ("OMP_NUM_THREADS", "SLURM_CPUS_PER_TASK")}
    env.update(env_changes)
    r = subprocess.run([*prefix, triax_bin(), "openmp", *args], capture_output=True, text=True, env=env)
    assert r.returncode == 0, r.stderr
    line = next(line for line in r.stdout.splitlines() if line.startswith("threads:"))
    count, source = line.removeprefix("threads: ").split(" ", 1)
    return int(count), source.strip("()")


@pytest.mark.skipif(shutil.which("taskset") is None, reason="needs taskset (util-linux)")
def test_zero_threads_means_the_cpus_of_the_affinity_mask():
    assert resolved_threads(prefix=("taskset", "-c", "0")) == (1, "affinity mask")


def test_slurm_cpus_per_task_and_omp_num_threads_are_read():
    assert resolved_threads(SLURM_CPUS_PER_TASK="1") == (1, "SLURM_CPUS_PER_TASK")
    assert resolved_threads(OMP_NUM_THREADS="3") == (3, "OMP_NUM_THREADS")
    assert resolved_threads("--threads", "2", OMP_NUM_THREADS="3") == (2, "--threads")


def test_negative_thread_counts_are_refused():
    r = subprocess.run([triax_bin(), "openmp", "--threads", "-3"], capture_output=True, text=True)
    assert r.returncode == 2 and "-3" in r.stderr


def test_command_line_threads_win_over_the_scene(tmp_path):
    scene = tmp_path / "two_threads.yaml"
    scene.write_text(
        "threads: 2\n"
        "specimen: {side_m: 0.008, d_min_m: 0.00125, d_max_m: 0.00375, void_ratio: 0.6}\n"
        "preparation: {friction_search: false, wall_speed_m_s: 1.0, settle_kinetic_ratio: 1.0e-2}\n"
        "loading: {speed_m_s: 0.5, target_strain: 0.002}\n"
        "output: {snapshot_strains: [0]}\n"
    )
    out = tmp_path / "r.h5"
    r = triax("run", scene, "-o", out, "--threads", "1")
    assert r.returncode == 0, r.stderr
    assert "1 threads (--threads)" in r.stderr
    with h5py.File(out) as f:
        assert f.attrs["threads"] == 1
