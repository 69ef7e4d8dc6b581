"""Tests of triaxdem.results: a tiny valid file passes; each kind of breakage is named."""

import os
import subprocess
import sys
from pathlib import Path

import h5py
import numpy as np
import pytest

from triaxdem import results as R

N_SAMPLES, N_BODIES, N_CONTACTS = 6, 4, 3


def write_valid(path, n=N_SAMPLES):
    rng = np.random.default_rng(0)
    with h5py.File(path, "w") as f:
        f.attrs.update(
            dict(
                solver_version="0.1.0",
                git_commit="0123abc",
                scene_yaml="specimen: {size: 0.1}\n",
                scene_file="scenes/test.yaml",
                seed=7,
                threads=2,
                wall_time_s=1.5,
                steps=500,
                time_step_s=1e-6,
                status="complete",
            )
        )
        series = f.create_group("series")
        for name, unit in R.SERIES_UNITS.items():
            values = np.arange(n) if name in R.INTEGER_SERIES else np.linspace(0.0, 1.0, n)
            series.create_dataset(name, data=values).attrs["unit"] = unit
        series.create_dataset("D_plastic_slide", data=np.zeros(n)).attrs["unit"] = "J"  # optional extra
        for k in range(2):
            g = f.create_group(f"snapshots/{k}")
            g.attrs.update(
                dict(eps1=0.05 * k, time=0.5 * k, step=100 * k, box_min=np.zeros(3), box_max=np.full(3, 0.1))
            )
            g["position"] = rng.uniform(0, 0.1, (N_BODIES, 3))
            g["radius"] = np.full(N_BODIES, 0.0025)
            g["velocity"] = np.zeros((N_BODIES, 3))
            g["angular_velocity"] = np.zeros((N_BODIES, 3))
            g["contact_bodies"] = np.array([[0, 1], [1, 2], [3, -6]], dtype=np.int64)
            g["contact_normal_force"] = np.ones((N_CONTACTS, 3))
            g["contact_shear_force"] = np.zeros((N_CONTACTS, 3))
            g["contact_point"] = rng.uniform(0, 0.1, (N_CONTACTS, 3))
    return path


@pytest.fixture
def valid(tmp_path):
    return write_valid(tmp_path / "run.h5")


def test_valid_file_passes(valid):
    assert R.check_contract(valid) == []


def test_readers(valid):
    series = R.load_series(valid)
    assert set(R.SERIES_UNITS) <= set(series) and "D_plastic_slide" in series
    assert np.allclose(series["eps1"], np.linspace(0, 1, N_SAMPLES))
    attrs = R.load_attrs(valid)
    assert attrs["seed"] == 7 and attrs["status"] == "complete" and attrs["time_step_s"] == 1e-6
    assert R.series_units(valid)["sigma1"] == "Pa"
    assert R.list_snapshots(valid) == [(0, 0.0), (1, 0.05)]
    snap = R.load_snapshot(valid, 1)
    assert snap["position"].shape == (N_BODIES, 3) and snap["contact_bodies"].shape == (N_CONTACTS, 2)
    assert snap["step"] == 100 and snap["eps1"] == pytest.approx(0.05)
    assert np.allclose(snap["box_max"], 0.1)


def _missing_dataset(f):
    del f["series/E_kin_rot"]


def _missing_unit(f):
    del f["series/sigma1"].attrs["unit"]


def _wrong_unit(f):
    f["series/sigma3"].attrs["unit"] = "kPa"


def _nan(f):
    f["series/epsv"][2] = np.nan


def _unequal_length(f):
    del f["series/void_ratio"]
    f["series"].create_dataset("void_ratio", data=np.zeros(N_SAMPLES + 1)).attrs["unit"] = "1"


def _missing_attr(f):
    del f.attrs["seed"]


def _wrong_attr_kind(f):
    f.attrs["threads"] = "two"


def _incomplete(f):
    f.attrs["status"] = "running"


def _snapshot_shape(f):
    del f["snapshots/1/position"]
    f["snapshots/1/position"] = np.zeros((N_BODIES, 2))


def _snapshot_contact_rows(f):
    del f["snapshots/0/contact_point"]
    f["snapshots/0/contact_point"] = np.zeros((N_CONTACTS + 1, 3))


def _snapshot_attr(f):
    del f["snapshots/0"].attrs["box_max"]


def _bad_body_id(f):
    f["snapshots/1/contact_bodies"][2, 1] = -7


@pytest.mark.parametrize(
    "breakage, where, words",
    [
        (_missing_dataset, "/series/E_kin_rot:", "missing"),
        (_missing_unit, "/series/sigma1:", "unit"),
        (_wrong_unit, "/series/sigma3:", "kPa"),
        (_nan, "/series/epsv:", "non-finite"),
        (_unequal_length, "/series/void_ratio:", "length"),
        (_missing_attr, "/:", "'seed'"),
        (_wrong_attr_kind, "/:", "'threads'"),
        (_incomplete, "/:", "running"),
        (_snapshot_shape, "/snapshots/1/position:", "shape"),
        (_snapshot_contact_rows, "/snapshots/0/contact_point:", "shape"),
        (_snapshot_attr, "/snapshots/0:", "'box_max'"),
        (_bad_body_id, "/snapshots/1/contact_bodies:", "ids"),
    ],
)
def test_each_breakage_is_reported_by_name(valid, breakage, where, words):
    with h5py.File(valid, "r+") as f:
        breakage(f)
    violations = R.check_contract(valid)
    assert violations, "a broken file must not pass"
    hits = [v for v in violations if v.startswith(where) and words in v]
    assert hits, violations
    # the breakage is local: nothing else is reported about other datasets
    assert all(v.startswith(where) for v in violations), violations


def test_unreadable_file(tmp_path):
    path = tmp_path / "not.h5"
    path.write_text("not hdf5")
    assert "cannot open" in R.check_contract(path)[0]


def test_command_line_exit_status(tmp_path, valid):
    broken = write_valid(tmp_path / "broken.h5")
    with h5py.File(broken, "r+") as f:
        _nan(f)
    env = dict(os.environ, PYTHONPATH=str(Path(R.__file__).resolve().parents[1]))

    def run(*files):
        return subprocess.run(
            [sys.executable, "-m", "triaxdem.results", "check", *map(str, files)],
            capture_output=True,
            text=True,
            env=env,
        )

    ok = run(valid)
    assert ok.returncode == 0 and "ok" in ok.stdout
    bad = run(valid, broken)
    assert bad.returncode == 1
    assert "/series/epsv" in bad.stdout and str(broken) in bad.stdout
