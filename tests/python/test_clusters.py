"""Rigid clusters through the command line: the shape index table of
`triax shapes` against Table I, and a small dense C6 specimen (about 400
six-sphere clusters, tests/data/small_c6.yaml) loaded to 10 %."""

import csv
import io

import numpy as np
import pytest

from cli_helpers import REPO, run_scene, triax
from triaxdem import analysis, results

SCENE = REPO / "tests" / "data" / "small_c6.yaml"
# Table I of the paper (a, c1, c2); C6 from its section 3.1.
TABLE_I = {
    "a": (1.0, 1.0, 1.0),
    "b": (2.0, 4.15, 1.04),
    "c": (1.0, 1.67, 1.14),
    "d": (2.0, 2.26, 1.15),
    "e": (2.0, 2.95, 1.05),
    "f": (2.0, 2.08, 1.03),
    "g": (1.75, 2.81, 1.11),
    "h": (1.0, 2.35, 1.2),
    "i": (2.7, 11.93, 1.3),
    "C6": (1.0, 1.67, 1.14),
    "A": (1.33, 2.27, 1.06),
    "B": (2.0, 2.43, 1.08),
    "C": (1.81, 5.69, 1.2),
}


def test_shapes_prints_the_index_table_as_csv_within_three_percent_of_table_i():
    r = triax("shapes")
    assert r.returncode == 0, r.stderr
    rows = list(csv.DictReader(io.StringIO(r.stdout)))
    assert [row["shape"] for row in rows] == list("abcdefghi") + ["C6", "A", "B", "C"]
    assert r.stdout.splitlines()[0] == "shape,a,c1,c2"
    for row in rows:
        got = np.array([float(row[k]) for k in ("a", "c1", "c2")])
        want = np.array(TABLE_I[row["shape"]])
        assert np.all(np.abs(got / want - 1) <= 0.03), (row, want)


@pytest.fixture(scope="module")
def c6(tmp_path_factory):
    return run_scene(tmp_path_factory, "c6", SCENE)


loading = results.load_loading


def test_c6_specimen_is_made_of_clusters(c6):
    a = results.load_attrs(c6)
    assert a["sphere_count"] == 6 * a["grain_count"]
    assert 300 < a["grain_count"] < 600
    snap = results.load_snapshot(c6, 0)
    assert "cluster" in snap and np.bincount(snap["cluster"].ravel()).max() == 6
    # ParaView colours members by their cluster from the XDMF beside the result
    import xml.etree.ElementTree as ET

    spheres = ET.parse(c6.with_suffix(".xdmf")).getroot().find(".//Grid[@Name='spheres']")
    assert "cluster" in {a.get("Name") for a in spheres.findall("Attribute")}


def test_dense_c6_contracts_then_dilates(c6):
    s = loading(c6)
    i_min = np.argmin(s["epsv"])
    assert s["epsv"][i_min] < 0 and s["eps1"][i_min] < 0.04  # contraction first
    assert s["epsv"][-1] > s["epsv"][i_min] + 0.005  # then dilation
    phi = analysis.mobilised_friction_angle(s["sigma1"], 0.5 * (s["sigma2"] + s["sigma3"]))
    phi_max, _ = analysis.peak_friction(s["eps1"], phi)
    assert 25 < phi_max < 60


def test_c6_energy_closure_below_one_percent(c6):
    s = results.load_series(c6)
    closure = analysis.energy_closure(s)
    assert closure[s["stage"] == 2].max() < 0.01


def test_summary_reports_the_paper_scalars(c6):
    from triaxdem.summary import summary

    text = summary(c6)
    for key in ("grains", "e0 interior", "phi_max", "psi", "E ", "coordination", "energy closure"):
        assert key in text, (key, text)
