"""Figure 14 and Table I are made from the solver's own shape library
(`triax shapes -o`): non-empty PNG and PDF, and the table's computed indexes
within 3 % of the paper's on every row."""

import csv
import subprocess

from cli_helpers import REPO, triax

PYTHON = REPO / ".venv" / "bin" / "python"


def test_shape_library_file_and_its_figures(tmp_path):
    lib = tmp_path / "shape_library.h5"
    r = triax("shapes", "-o", lib)
    assert r.returncode == 0, r.stderr
    for script, name in (("fig14_grain_shapes.py", "fig14.png"), ("table1_shape_indexes.py", "table1.png")):
        out = tmp_path / name
        r = subprocess.run(
            [str(PYTHON), str(REPO / "figures" / script), str(lib), "-o", str(out)], capture_output=True, text=True
        )
        assert r.returncode == 0, r.stderr
        assert out.stat().st_size > 10_000 and out.with_suffix(".pdf").stat().st_size > 3_000
    rows = list(csv.DictReader((tmp_path / "table1.csv").open()))
    assert [r["shape"] for r in rows] == list("abcdefghi") + ["C6", "A", "B", "C"]
    assert all(float(r["max_rel_diff"]) <= 0.03 for r in rows), rows
