"""The documentation keeps up with the code."""

import re

from cli_helpers import REPO, triax


def test_solver_readme_holds_the_schema_table_triax_prints():
    printed = triax("schema", check=True).stdout
    readme = (REPO / "solver" / "README.md").read_text()
    block = re.search(r"<!-- schema:begin -->\n(.*?)<!-- schema:end -->", readme, re.S).group(1)
    assert block == printed, "run: build/solver/triax schema, and paste it into solver/README.md"


def test_every_series_dataset_is_documented(tmp_path):
    from triaxdem.results import MEMBRANE_SERIES_UNITS, SERIES_UNITS

    readme = (REPO / "solver" / "README.md").read_text()
    for name in {**SERIES_UNITS, **MEMBRANE_SERIES_UNITS}:
        assert f"`{name}`" in readme, name


def test_every_committed_scene_passes_the_solvers_check():
    from cli_helpers import REPO, triax

    scenes = sorted((REPO / "scenes").rglob("*.yaml")) + sorted((REPO / "bench" / "scenes").glob("*.yaml"))
    assert scenes
    for scene in scenes:
        r = triax("check", scene)
        assert r.returncode == 0, (scene, r.stderr)
