"""triaxdem is an installed package (pyproject.toml; scripts/bootstrap.sh
installs it editable into the venv): it imports from the venv with no
PYTHONPATH, its command-line modules print their help, and no Python file of
the repository puts a directory on sys.path by hand."""

import os
import subprocess

import pytest

from cli_helpers import REPO

VENV_PYTHON = REPO / ".venv" / "bin" / "python"
COMMANDS = ["triaxdem.scorecard", "triaxdem.profile_time", "triaxdem.carry", "triaxdem.cost"]


def venv_python(*args, cwd):
    """The venv's interpreter with none of the PYTHON* variables that would put
    the checkout on the path, run outside the checkout."""
    env = {k: v for k, v in os.environ.items() if not k.startswith("PYTHON")}
    return subprocess.run([str(VENV_PYTHON), *args], cwd=cwd, env=env, capture_output=True, text=True)


def test_triaxdem_imports_from_the_venv_without_pythonpath(tmp_path):
    r = venv_python(
        "-c",
        "import triaxdem, triaxdem.analysis, triaxdem.results, triaxdem.scorecard; print(triaxdem.__file__)",
        cwd=tmp_path,
    )
    assert r.returncode == 0, r.stderr
    # editable: the package is this checkout's python/triaxdem, not a copy
    assert r.stdout.strip() == str(REPO / "python" / "triaxdem" / "__init__.py")


@pytest.mark.parametrize("module", COMMANDS)
def test_command_line_modules_print_their_help(module, tmp_path):
    r = venv_python("-m", module, "--help", cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert r.stdout.startswith("usage:"), r.stdout


def test_no_python_file_inserts_into_sys_path():
    r = subprocess.run(["git", "ls-files", "*.py"], cwd=REPO, capture_output=True, text=True)
    if r.returncode == 0:
        files = [REPO / f for f in r.stdout.splitlines()]
    else:  # not a git checkout (an unpacked archive): every .py but the venv and the build
        files = [p for p in REPO.rglob("*.py") if not {".venv", "build"} & set(p.relative_to(REPO).parts)]
    assert files
    hack = "sys.path." + "insert"  # spelt in two so that this file does not match itself
    offenders = [str(f.relative_to(REPO)) for f in files if hack in f.read_text(encoding="utf-8")]
    assert not offenders, offenders
