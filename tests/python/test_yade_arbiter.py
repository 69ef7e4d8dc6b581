"""bench/yade_arbiter.py's export of a C6 specimen to YADE clumps: the clusters'
masses, inertias and member positions against the solver's own state file
(a tiny specimen prepared here)."""

import importlib.util

import h5py
import numpy as np
import pytest
import yaml

from cli_helpers import REPO, triax

SCENE = {
    "seed": 3,
    "material": {"contact_modulus_Pa": 3.0e8, "stiffness_ratio": 0.3, "friction_angle_deg": 30, "density_kg_m3": 2600},
    "numerics": {"local_damping": 0.08},
    "specimen": {"grains": "C6", "side_m": 0.009, "d_min_m": 0.00125, "d_max_m": 0.00375, "void_ratio": 0.70},
    "preparation": {
        "wall_speed_m_s": 1.0,
        "settle_kinetic_ratio": 1.0e-2,
        "friction_search": False,
        "friction_angle_deg": 0,
        "density_scaling": 10,
    },
    "test": {"confining_pressure_Pa": 2.0e5},
    "loading": {"speed_m_s": 0.2, "target_strain": 0.02, "density_scaling": 100},
}


def _arbiter():
    spec = importlib.util.spec_from_file_location("yade_arbiter", REPO / "bench" / "yade_arbiter.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.fixture(scope="module")
def specimen(tmp_path_factory):
    d = tmp_path_factory.mktemp("arbiter")
    scene = d / "tiny_c6.yaml"
    scene.write_text(yaml.safe_dump(SCENE))
    out = d / "tiny.spec.h5"
    r = triax("prepare", scene, "-o", out, "--threads", "1")
    assert r.returncode == 0, r.stderr
    return out


def test_export_keeps_each_cluster_rigid_and_its_union_mass(specimen, tmp_path):
    ya = _arbiter()
    scene = dict(SCENE, loading=dict(SCENE["loading"], strain_rate_per_s=20.0))
    c = ya.export(specimen, scene, 1e-6, tmp_path / "s.npz")
    p = np.load(tmp_path / "s.npz")
    with h5py.File(specimen, "r") as f:
        st = f["state"]
        pos, rad, owner = st["position"][()], st["radius"][()], st["owner"][()].ravel()
        d = st["cluster_diameter"][()]
        com = st["cluster_position"][()]
        walls = st["walls"][()].reshape(6, 6)[:, 0]
    # positions and radii go through unchanged, members by their owner
    assert np.array_equal(p["position"], pos) and np.array_equal(p["radius"], rad)
    assert np.array_equal(p["owner"], owner)
    assert np.array_equal(p["wall_min"], walls[0::2]) and np.array_equal(p["wall_max"], walls[1::2])
    # the centre of mass of an octahedral C6 is its members' mean
    for k in range(len(d)):
        assert np.allclose(pos[owner == k].mean(axis=0), com[k], atol=1e-9 * d[k])
    # the union's mass: below the sum over members (overlaps counted once) and
    # above one member's, at the loading's density scaling
    rho = SCENE["material"]["density_kg_m3"] * SCENE["loading"]["density_scaling"]
    members = np.bincount(owner, weights=4 / 3 * np.pi * rad**3)
    assert np.all(p["cluster_mass"] < rho * members) and np.all(p["cluster_mass"] > rho * members / 6)
    assert np.allclose(p["cluster_mass"], rho * 0.3136778 * d**3, rtol=1e-6)  # the library's C6 volume
    # the inertia of the union about its centre: below the members' parallel-axis sum
    sum_members = np.zeros(len(d))
    for i, k in enumerate(owner):
        r2 = np.sum((pos[i] - com[k]) ** 2)
        m = rho * 4 / 3 * np.pi * rad[i] ** 3
        sum_members[k] += 0.4 * m * rad[i] ** 2 + m * (r2 - (pos[i] - com[k])[0] ** 2)  # about x
    assert np.all(p["cluster_inertia"][:, 0] < sum_members)
    assert np.allclose(p["cluster_inertia"], p["cluster_inertia"].mean(axis=1, keepdims=True), rtol=1e-4)
    assert c["placement_error"] < 1e-9
    # the loading's masses: velocities scaled as triax scales them (no kinetic energy appears)
    assert p["velocity_scale"] == pytest.approx(np.sqrt(10 / 100))


def test_export_refuses_a_file_whose_members_are_not_the_shape(specimen, tmp_path):
    ya = _arbiter()
    bad = tmp_path / "bad.h5"
    bad.write_bytes(specimen.read_bytes())
    with h5py.File(bad, "r+") as f:
        f["state"]["position"][3, 0] += 1e-4
    with pytest.raises(ValueError, match=r"bad.h5: cluster 0 .*(rigid shape|library's shape)"):
        ya.read_clusters(bad, 2600.0)


def test_yade_rows_are_measured_as_a_result_file_of_the_solver(tmp_path):
    """YADE's CSV (engineering strains, compression-positive stresses) read
    back through the scorecard: a linear elastic start of known E and nu."""
    ya = _arbiter()
    E, nu, sigma_c = 60e6, 0.25, 2e5
    eps1 = np.arange(0, 0.0101, 1e-4)
    epsv = -(1 - 2 * nu) * eps1  # contraction of an elastic solid
    rows = ["step,time,eps1,epsv,sigma1,sigma2,sigma3,n_contacts,coordination,wall_s"]
    for k, (e, v) in enumerate(zip(eps1.tolist(), epsv.tolist())):
        z = "100,8.5" if k % 10 == 0 else ","
        rows.append(f"{k},{k * 1e-3},{e!r},{v!r},{sigma_c + E * e!r},{sigma_c},{sigma_c},{z},0")
    (tmp_path / "y.csv").write_text("\n".join(rows) + "\n")
    ya.yade_result(tmp_path / "y.csv", tmp_path / "y.h5")
    m = ya.measure_all(tmp_path / "y.h5")
    # the scorecard's logarithmic strains differ from the engineering ones by
    # under eps1/2 relative in this window
    assert m["youngs_modulus"] == pytest.approx(E / 1e6, rel=5e-3)
    assert m["poisson_ratio"] == pytest.approx(nu, rel=1e-2)
    assert m["eps1_reached"] == pytest.approx(0.01)
    assert m["coordination_start"] == 8.5
    assert m["phi_cr"] is None and "25" in m["phi_cr_why"]  # the run stops at 1 %
