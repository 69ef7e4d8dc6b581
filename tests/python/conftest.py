"""Shared fixtures. ``triaxdem`` is the package scripts/bootstrap.sh installs
(editable) into the venv; the figure and workflow scripts the tests import are
on the path by pyproject.toml's [tool.pytest.ini_options] pythonpath."""

from pathlib import Path

import pytest


def pytest_configure(config):
    config.addinivalue_line(
        "markers",
        "slurm: runs the workflow through a real SLURM on localhost "
        "(scripts/slurm_localhost.sh); deselect with -m 'not slurm'",
    )


@pytest.fixture(scope="session")
def smoke_outputs():
    """results/smoke of this checkout, made by the workflow's smoke target
    (the first test that asks runs it; later ones find it up to date)."""
    import os

    if os.environ.get("TRIAX_SMOKE_RESULTS"):  # development only: reuse a finished smoke directory
        return Path(os.environ["TRIAX_SMOKE_RESULTS"])
    from cli_helpers import snakemake_smoke

    r = snakemake_smoke()
    assert r.returncode == 0, r.stderr[-3000:]
    return Path(__file__).resolve().parents[2] / "results" / "smoke"


@pytest.fixture(scope="session")
def workflow_dir(tmp_path_factory):
    """A copy of the workflow for dry runs (cli_helpers.workflow_copy)."""
    from cli_helpers import workflow_copy

    return workflow_copy(tmp_path_factory.mktemp("workflow"))
