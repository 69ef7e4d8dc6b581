"""solver/version.cmake: the commit label a build writes into the binary (and
so into every result's `git_commit`): the commit of the checkout, with
"-dirty" exactly when the solver's sources differ from it."""

import shutil
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
SCRIPT = ROOT / "solver" / "version.cmake"

pytestmark = pytest.mark.skipif(
    shutil.which("cmake") is None or shutil.which("git") is None, reason="needs cmake and git"
)


def git(repo, *args):
    return subprocess.run(["git", "-C", str(repo), *args], check=True, capture_output=True, text=True).stdout.strip()


def label(repo, tmp_path):
    """Run the script as the build does; return the label it wrote."""
    template = tmp_path / "version.hpp.in"
    template.write_text('commit = "@TRIAX_GIT_COMMIT@" version = "@PROJECT_VERSION@"\n')
    out = tmp_path / "version.hpp"
    subprocess.run(
        [
            "cmake",
            f"-DSOURCE_DIR={repo}",
            f"-DINPUT={template}",
            f"-DOUTPUT={out}",
            f"-DGIT={shutil.which('git')}",
            "-DPROJECT_VERSION=9.9.9",
            "-P",
            str(SCRIPT),
        ],
        check=True,
        capture_output=True,
    )
    text = out.read_text()
    assert 'version = "9.9.9"' in text
    assert not (tmp_path / "version.hpp.tmp").exists()
    return text.split('"')[1]


@pytest.fixture
def repo(tmp_path):
    r = tmp_path / "repo"
    (r / "solver").mkdir(parents=True)
    (r / "solver" / "law.cpp").write_text("int k = 1;\n")
    (r / "README.md").write_text("docs\n")
    git(r, "init", "-q")
    git(r, "add", ".")
    git(r, "-c", "user.name=t", "-c", "user.email=t@t", "commit", "-qm", "one")
    return r


def test_clean_tree_is_the_commit(repo, tmp_path):
    assert label(repo, tmp_path) == git(repo, "rev-parse", "--short=12", "HEAD")


def test_a_changed_solver_source_is_dirty(repo, tmp_path):
    head = git(repo, "rev-parse", "--short=12", "HEAD")
    (repo / "solver" / "law.cpp").write_text("int k = 2;\n")
    assert label(repo, tmp_path) == head + "-dirty"


def test_a_new_solver_file_is_dirty(repo, tmp_path):
    head = git(repo, "rev-parse", "--short=12", "HEAD")
    (repo / "solver" / "new_law.cpp").write_text("int j = 0;\n")
    assert label(repo, tmp_path) == head + "-dirty"


def test_changes_outside_the_solver_are_not(repo, tmp_path):
    (repo / "README.md").write_text("other docs\n")
    (repo / "notes.txt").write_text("x\n")
    assert label(repo, tmp_path) == git(repo, "rev-parse", "--short=12", "HEAD")


def test_the_label_follows_a_new_commit_without_reconfiguring(repo, tmp_path):
    first = label(repo, tmp_path)
    (repo / "solver" / "law.cpp").write_text("int k = 3;\n")
    git(repo, "-c", "user.name=t", "-c", "user.email=t@t", "commit", "-qam", "two")
    second = label(repo, tmp_path)
    assert second != first and second == git(repo, "rev-parse", "--short=12", "HEAD")


def test_no_git_checkout_is_unknown(tmp_path):
    plain = tmp_path / "plain"
    plain.mkdir()
    assert label(plain, tmp_path) == "unknown"
