"""scripts/check_layers.py, the lint check that no solver file includes one
from a folder above its own: it passes on the solver as its layers stand in
scripts/lint.sh, and fails, naming the file and the line, on an upward include."""

import re
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]
CHECK = REPO / "scripts" / "check_layers.py"


def lint_layers():
    text = (REPO / "scripts" / "lint.sh").read_text()
    m = re.search(r"solver_layers=\(([^)]*)\)", text)
    return m.group(1).split()


def run(src, layers):
    return subprocess.run([sys.executable, CHECK, src, *layers], capture_output=True, text=True)


def test_the_solver_has_no_upward_include():
    r = run(REPO / "solver" / "src", lint_layers())
    assert r.returncode == 0, r.stderr


def test_an_upward_include_fails_naming_file_and_line(tmp_path):
    (tmp_path / "low").mkdir()
    (tmp_path / "high").mkdir()
    (tmp_path / "high" / "b.hpp").write_text('#include "../low/a.hpp"\n')  # down: fine
    (tmp_path / "low" / "a.hpp").write_text('#pragma once\n#include <vector>\n#include "../high/b.hpp"\n')
    r = run(tmp_path, ["low", "high"])
    assert r.returncode == 1, r.stderr
    assert "low/a.hpp:3: includes high/b.hpp (layer high) from layer low" in r.stderr, r.stderr
    assert run(tmp_path, ["high", "low"]).returncode == 1  # now b's include runs up
    (tmp_path / "low" / "a.hpp").write_text("#pragma once\n")
    assert run(tmp_path, ["low", "high"]).returncode == 0


def test_a_folder_outside_the_order_is_an_error(tmp_path):
    (tmp_path / "stray").mkdir()
    (tmp_path / "stray" / "c.cpp").write_text("int c;\n")
    r = run(tmp_path, ["low"])
    assert r.returncode == 2 and "stray/ is not in the layer order" in r.stderr, r.stderr
