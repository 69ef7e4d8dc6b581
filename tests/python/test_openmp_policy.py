"""The solver's OpenMP threads wait passively unless the user chose otherwise:
read back from the runtime itself (`triax openmp` prints omp_display_env)."""

import os
import subprocess

from cli_helpers import triax_bin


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
