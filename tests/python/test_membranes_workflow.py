"""The membranes study in the workflow (issue #19): it runs at every scale,
its pressure parts fit the membrane's rows there (the solver refuses more
parts than rows, naming membranes.pressure_parts), the smoke case shares the
rigid case's specimen (its smoke run: tests/python/test_figures_sm.py, with
the tests that read the smoke results)."""

import math

import pytest

from cli_helpers import REPO, triax
from triaxdem.scene import MISSING_FEATURES, compose
from triaxdem.specimen_key import specimen_id

SCALES = ["smoke", "fast", "paper", "exact"]


def membrane_rows(scene, height):
    """Rows of membrane spheres on a specimen `height` tall, by the solver's
    rule (Membranes::place: from a radius above the bottom platen to a radius
    below the top, at about sqrt(3)/2 of the spacing)."""
    spec, m = scene["specimen"], scene.get("membranes", {})
    d50 = 0.5 * (float(spec["d_min_m"]) + float(spec["d_max_m"]))
    radius = 0.5 * float(m.get("sphere_diameter_ratio", 1.1)) * d50
    pitch = 0.5 * math.sqrt(3) * float(m.get("spacing_ratio", 1.0)) * d50
    return max(2, round((height - 2 * radius) / pitch) + 1)


@pytest.mark.parametrize("scale", SCALES)
def test_membrane_parts_fit_the_rows_at_every_scale(scale):
    assert "membranes" not in MISSING_FEATURES
    scene = compose("membranes", "membranes", scale)
    assert scene["walls"]["lateral"] == "membranes"
    parts = int(scene.get("membranes", {}).get("pressure_parts", 8))
    # The prepared specimen is about the side tall (taller when loose): 90 % of it leaves room.
    assert parts <= membrane_rows(scene, 0.9 * float(scene["specimen"]["side_m"])), (scale, parts)


def test_the_smoke_case_shares_the_rigid_case_specimen():
    rigid, membranes = compose("membranes", "rigid", "smoke"), compose("membranes", "membranes", "smoke")
    assert specimen_id(rigid) == specimen_id(membranes)
    assert membranes["membranes"]["pressure_parts"] == 4  # 7 rows at this size


def test_too_many_parts_is_refused_naming_the_key(tmp_path):
    scene = (REPO / "tests/data/tiny.yaml").read_text()
    scene += "walls: {lateral: membranes}\nmembranes: {pressure_parts: 20}\n"
    p = tmp_path / "parts.yaml"
    p.write_text(scene)
    r = triax("run", p, "-o", tmp_path / "x.h5", "--threads", "1", "-q")
    assert r.returncode != 0
    assert "membranes.pressure_parts" in r.stderr and "rows" in r.stderr, r.stderr[-500:]


def test_membrane_correction_gives_phi_with_and_without_the_hoop_stress(tmp_path):
    """summary.membrane_correction: with membranes sigma3 is the cell pressure
    plus the rings' hoop stress; phi with sigma3 the cell pressure alone is
    given beside it. sigma1 600 kPa, cell 200 kPa, hoop 10 kPa: corrected
    asin(390/810), uncorrected asin(400/800) = 30 deg; without the column, None."""
    import h5py
    import numpy as np

    from triaxdem import summary

    n = 400
    eps1 = np.linspace(0, 0.3, n)
    series = {"stage": np.full(n, 2.0), "eps1": eps1, "sigma1": np.full(n, 6e5)}
    series["sigma2"] = series["sigma3"] = np.full(n, 2.1e5)
    path = tmp_path / "m.h5"
    with h5py.File(path, "w") as f:
        f.attrs["scene_yaml"] = "test: {confining_pressure_Pa: 2.0e5}\n"
        g = f.create_group("series")
        for name, values in series.items():
            g[name] = values
        g["membrane_hoop_stress"] = np.full(n, 1e4)
    m = summary.membrane_correction(path)
    assert m["phi_max_uncorrected_deg"] == pytest.approx(30.0)
    assert m["phi_cr_uncorrected_deg"] == pytest.approx(30.0)
    assert m["phi_max_corrected_deg"] == pytest.approx(math.degrees(math.asin(390 / 810)))
    assert m["hoop_end_Pa"] == pytest.approx(1e4) and m["cell_pressure_Pa"] == 2e5
    with h5py.File(path, "a") as f:
        del f["series/membrane_hoop_stress"]
    assert summary.membrane_correction(path) is None
