"""Make the ``triaxdem`` package under <repo>/python importable in the tests."""

import sys
from pathlib import Path

PYTHON_DIR = Path(__file__).resolve().parents[2] / "python"
if str(PYTHON_DIR) not in sys.path:
    sys.path.insert(0, str(PYTHON_DIR))


def pytest_configure(config):
    config.addinivalue_line("markers", "slurm: runs the workflow through a real SLURM on localhost "
                                       "(scripts/slurm_localhost.sh); deselect with -m 'not slurm'")
