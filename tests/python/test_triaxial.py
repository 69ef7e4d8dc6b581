"""The triaxial test on a small dense specimen of spheres with moments (about
500 grains, tests/data/small_dense.yaml), prepared by the friction search and
loaded to 10 %; and a loose preparation. Physical checks with stated bounds."""

import xml.etree.ElementTree as ET

import h5py
import numpy as np
import pytest

from cli_helpers import REPO, run_scene, triax
from triaxdem import analysis, results

SCENE = REPO / "tests" / "data" / "small_dense.yaml"
SIGMA_C = 2.0e5
START_UP_STRAIN = 0.005  # the servo settles within 0.5 % of strain


@pytest.fixture(scope="module")
def dense(tmp_path_factory):
    return run_scene(tmp_path_factory, "dense", SCENE)


loading = results.load_loading


def test_preparation_meets_the_target_void_ratio(dense):
    a = results.load_attrs(dense)
    assert abs(a["void_ratio_interior_prepared"] - 0.60) <= 0.005
    trials_e = np.atleast_1d(a["preparation_search_void_ratio"])
    assert len(trials_e) >= 2 and trials_e.min() < 0.60 < trials_e.max()  # a real bracket was searched
    assert 0 < a["preparation_friction_deg"] < 18


def test_each_search_trial_reports_its_steps(dense):
    # The discarded trials are a cost the run's step count leaves out.
    a = results.load_attrs(dense)
    steps = np.atleast_1d(a["preparation_search_steps"])
    mu = np.atleast_1d(a["preparation_search_friction_deg"])
    assert len(steps) == len(mu) and (steps > 0).all()
    chosen = steps[np.argmin(np.abs(mu - a["preparation_friction_deg"]))]
    first_loading_row = int(a["loading_start_row"])
    s = results.load_series(dense)
    # the run continues from the chosen trial: its steps come before the friction switch and the loading
    assert chosen < s["step"][first_loading_row] <= a["steps"]


def test_servo_holds_the_confining_pressure_within_half_a_percent(dense):
    # The feed-forward servo (solver/README.md, "Servo"): 0.05 % measured on
    # this scene (the proportional servo alone: 0.7 %, under a bound of 1 %).
    s = loading(dense)
    after = s["eps1"] > START_UP_STRAIN
    for key in ("sigma2", "sigma3"):
        deviation = np.abs(s[key][after] / SIGMA_C - 1)
        assert deviation.max() < 0.005, (key, deviation.max())


def test_dense_sand_contracts_then_dilates_with_a_realistic_peak(dense):
    s = loading(dense)
    i_min = np.argmin(s["epsv"])
    assert s["epsv"][i_min] < 0 and s["eps1"][i_min] < 0.03  # contraction first
    assert s["epsv"][-1] > s["epsv"][i_min] + 0.01  # then dilation
    phi = analysis.mobilised_friction_angle(s["sigma1"], 0.5 * (s["sigma2"] + s["sigma3"]))
    phi_max, _ = analysis.peak_friction(s["eps1"], phi)
    assert 30 < phi_max < 55
    psi, _ = analysis.dilatancy_angle(s["eps1"], s["epsv"])
    assert psi > 10


def test_energy_closure_below_one_percent(dense):
    s = results.load_series(dense)
    closure = analysis.energy_closure(s)
    assert closure[s["stage"] == 2].max() < 0.01


def test_contact_orientations_are_isotropic_after_preparation(dense):
    """Fabric tensor of the sphere-sphere contact normals at the start of
    loading: eigenvalues within 0.05 of 1/3 (about 900 contacts; the
    sampling scatter of such a tensor is about 0.02)."""
    snap = results.load_snapshot(dense, 0)
    grains = snap["contact_bodies"][:, 1] >= 0
    f = snap["contact_normal_force"][grains]
    n = f / np.linalg.norm(f, axis=1)[:, None]
    eig = np.linalg.eigvalsh(n.T @ n / len(n))
    assert np.abs(eig - 1 / 3).max() < 0.05, eig


def test_xdmf_beside_the_result_points_at_existing_datasets(dense):
    """Every HDF array the XDMF names exists with its dimensions; each
    snapshot shows the spheres (with orientation), the contact network as
    lines between touching pairs, the wall contacts and the walls' box."""
    xdmf = dense.with_suffix(".xdmf")
    root = ET.parse(xdmf).getroot()
    items = [i for i in root.iter("DataItem") if i.get("Format") == "HDF"]
    assert len(items) >= 3 * len(results.list_snapshots(dense))
    with h5py.File(dense) as f:
        for item in items:
            name, path = item.text.split(":")
            assert name == dense.name
            dims = tuple(int(x) for x in item.get("Dimensions").split())
            assert f[path].shape == dims, path
        # HyperSlabs: start, stride and count inside their dataset
        for slab in root.iter("DataItem"):
            if slab.get("ItemType") != "HyperSlab":
                continue
            select, data = list(slab)
            start, _, count = np.array(select.text.split(), dtype=int).reshape(3, 2)
            rows = f[data.text.split(":")[1]].shape[0]
            assert start[0] + count[0] <= rows
        snapshots = root.find("Domain/Grid").findall("Grid")
        assert len(snapshots) == len(results.list_snapshots(dense))
        for k, snap in enumerate(snapshots):
            grids = {g.get("Name"): g for g in snap.findall("Grid")}
            assert {"spheres", "contacts", "wall_contacts", "walls"} <= set(grids)
            bodies = f[f"snapshots/{k}/contact_bodies"][()]
            pairs = int(np.sum(bodies[:, 1] >= 0))
            assert np.all(bodies[:pairs, 1] >= 0)  # the pair rows come first, as the lines assume
            assert int(grids["contacts"].find("Topology").get("NumberOfElements")) == pairs
            names = {a.get("Name") for a in grids["spheres"].findall("Attribute")}
            assert {"radius", "velocity", "angular_velocity", "orientation_w", "orientation_xyz"} <= names
            corners = np.array(grids["walls"].find("Geometry/DataItem").text.split(), dtype=float).reshape(8, 3)
            lo, hi = f[f"snapshots/{k}"].attrs["box_min"], f[f"snapshots/{k}"].attrs["box_max"]
            assert np.array_equal(corners.min(axis=0), lo) and np.array_equal(corners.max(axis=0), hi)


def test_loose_target_is_reached_and_an_unreachable_one_is_refused(tmp_path):
    loose = tmp_path / "loose.yaml"
    loose.write_text(SCENE.read_text().replace("void_ratio: 0.60", "void_ratio: 0.66"))
    r = triax("prepare", loose, "-o", tmp_path / "loose.h5", "--threads", "2", "-q")
    assert r.returncode == 0, r.stderr
    with h5py.File(tmp_path / "loose.h5") as f:
        # the interior e at the end of stage 0
        assert abs(f["driver"].attrs["prepared_void_ratio_interior"] - 0.66) <= 0.005
    far = tmp_path / "far.yaml"
    far.write_text(SCENE.read_text().replace("void_ratio: 0.60", "void_ratio: 0.30"))
    r = triax("prepare", far, "-o", tmp_path / "far.h5", "--threads", "2", "-q")
    # Proven out of reach by the search: a scene error on the key, nothing left.
    assert r.returncode == 2, r.stderr
    assert "key 'specimen.void_ratio'" in r.stderr and "densest reachable" in r.stderr
    assert not list(tmp_path.glob("far.h5*"))


def _kill_after_the_first_trial(out):
    """Run SCENE's friction search to OUT and send SIGTERM once the first
    trial is in the journal (the second is then running): it must stop with
    143, not finish. Its stderr."""
    import signal
    import subprocess
    import time

    from cli_helpers import triax_bin, triax_env

    journal = out.with_name(out.name + ".search")
    proc = subprocess.Popen(
        [triax_bin(), "run", str(SCENE), "-o", str(out), "--threads", "2", "-q"],
        stderr=subprocess.PIPE,
        text=True,
        env=triax_env(),
    )
    deadline = time.time() + 600
    while not (journal.exists() and journal.read_text().strip()) and time.time() < deadline:
        time.sleep(0.2)
    proc.send_signal(signal.SIGTERM)
    _, err = proc.communicate(timeout=600)
    assert proc.returncode == 143, err
    return err


def test_a_killed_search_resumes_from_its_finished_trials(tmp_path, dense):
    """SIGTERM during the second trial of the friction search: the first trial
    is in the journal, the second is checkpointed where it was; the same
    command picks both up and gives the uninterrupted result bit for bit."""
    out = tmp_path / "resumed.h5"
    journal = tmp_path / "resumed.h5.search"
    err = _kill_after_the_first_trial(out)
    assert "preparation search" in err and journal.exists() and not out.exists()
    assert (tmp_path / "resumed.h5.search-trial").exists()
    with h5py.File(tmp_path / "resumed.h5.search-trial") as f:
        killed_after = float(f.attrs["wall_time_s"])
    assert killed_after > 0
    r = triax("run", SCENE, "-o", out, "--threads", "2")
    assert r.returncode == 0, r.stderr
    assert "resuming the preparation search" in r.stderr
    assert "resuming the search trial" in r.stderr
    with h5py.File(out) as f:  # the whole run's wall time, the killed part too
        assert float(f.attrs["wall_time_s"]) > killed_after
    for left in ("search", "search-best", "search-trial"):
        assert not (tmp_path / f"resumed.h5.{left}").exists(), left
    a, b = results.load_series(dense), results.load_series(out)
    for k in a:
        np.testing.assert_array_equal(a[k], b[k], err_msg=k)


def test_a_killed_search_resumes_with_a_changed_target_and_records_it(tmp_path, dense):
    """The same kill during the search, resumed with --resume-changed and the
    loading cut to 5 %: the search picks up its journal and trial, the run
    stops at 5 %, every row it records is the uninterrupted 10 % run's, bit
    for bit, and the change is in the result."""
    text = SCENE.read_text()
    assert "target_strain: 0.10," in text
    shorter = tmp_path / "shorter.yaml"
    shorter.write_text(text.replace("target_strain: 0.10,", "target_strain: 0.05,"))
    out = tmp_path / "run.h5"
    _kill_after_the_first_trial(out)
    assert (tmp_path / "run.h5.search-trial").exists()
    r = triax("run", shorter, "-o", out, "--threads", "2", "--resume-changed")
    assert r.returncode == 0, r.stderr
    assert "resuming the preparation search" in r.stderr
    assert "resuming the trial with scene changes at step" in r.stderr
    attrs = results.load_attrs(out)
    assert attrs["scene_changes"].endswith(": loading.target_strain: 0.10 -> 0.05"), attrs["scene_changes"]
    a, b = results.load_series(dense), results.load_series(out)
    assert 0.05 <= b["eps1"][-1] < 0.051 and len(b["eps1"]) < len(a["eps1"])
    n = len(b["eps1"]) - 1  # the last row is the run's end, between two recording strains
    for k in a:
        np.testing.assert_array_equal(a[k][:n], b[k][:n], err_msg=k)
