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
def smoke_run(tmp_path_factory):
    """The main job in a copy of this checkout (cli_helpers.smoke_checkout),
    as a user runs it, then that copy moved to another folder and the README's
    next commands planned there: the suite never writes in this checkout's
    results/ (a user's), and the plans say what a newcomer would find."""
    import os

    from cli_helpers import SmokeRun, smoke_checkout

    if os.environ.get("TRIAX_SMOKE_RESULTS"):  # development only: reuse a finished smoke directory
        return SmokeRun(checkout=None, results=Path(os.environ["TRIAX_SMOKE_RESULTS"]), plans={})
    return smoke_checkout(tmp_path_factory.mktemp("smoke"))


@pytest.fixture(scope="session")
def smoke_outputs(smoke_run):
    """results/smoke of the smoke run's checkout copy (smoke_run; the first
    test that asks runs it, later ones find it made)."""
    return smoke_run.results


@pytest.fixture(scope="session")
def workflow_dir(tmp_path_factory):
    """A copy of the workflow for dry runs (cli_helpers.workflow_copy)."""
    from cli_helpers import workflow_copy

    return workflow_copy(tmp_path_factory.mktemp("workflow"))
