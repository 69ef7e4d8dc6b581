"""Issue 35, the three parts done last: targets out of reach named as such,
the lateral servo on a small specimen, preparation at the default step, the
monodisperse grading among them (the step bounded by the stiffest binary
collision too)."""

import h5py
import numpy as np

from cli_helpers import TINY_SCENE, triax
from triaxdem import analysis, results, summary

# The fast scale's specimen_size/cube_5cm (129 spheres of 2.5-7.5 mm in a
# 2.5 cm cube, loading at the masses of inertial number 3.6e-3), frictionless
# walls; the template takes the void ratio, grading and the loading's end.
SMALL = """\
seed: 1
specimen: {{side_m: {side}, d_min_m: {d_min}, d_max_m: {d_max}, void_ratio: {e}{spacing}}}
preparation: {{density_scaling: 10{prep}}}
loading: {{speed_m_s: 0.005, target_strain: {target}, density_scaling: 997.0}}
numerics: {{local_damping: 0.08}}
walls: {{top_bottom_friction_deg: 0, lateral_friction_deg: 0}}
output: {{interval_strain: 0.001, snapshot_strains: []}}
material: {{contact_modulus_Pa: 3.0e8, stiffness_ratio: 0.3, friction_angle_deg: 18,
  rolling_stiffness_coefficient: 0.7, rolling_limit_coefficient: 0.4, density_kg_m3: 2600}}
"""


def scene(tmp_path, name="scene.yaml", side=0.025, d_min=0.0025, d_max=0.0075, e=0.53, spacing="", prep="", target=0.3):
    p = tmp_path / name
    p.write_text(SMALL.format(side=side, d_min=d_min, d_max=d_max, e=e, spacing=spacing, prep=prep, target=target))
    return p


def one_error_line(r, code=2):
    assert r.returncode == code, (r.returncode, r.stderr)
    lines = [x for x in r.stderr.splitlines() if x.strip()]
    assert len(lines) == 1 and lines[0].startswith("triax: error: "), r.stderr
    return lines[0]


# --- 1. targets out of reach --------------------------------------------------------------------


def test_a_target_looser_than_the_generated_grid_is_refused_before_the_run(tmp_path):
    # One 5 mm sphere per 5 mm cell: the grid itself is at e = 6/pi - 1 = 0.91,
    # and the walls only close in on it.
    p = scene(
        tmp_path,
        side=0.02,
        d_min=0.005,
        d_max=0.005,
        e=1.2,
        spacing=", grid_spacing_m: 0.005",
        prep=", friction_search: false",
    )
    for args in (("check", p), ("run", p, "-o", tmp_path / "out.h5", "-q")):
        msg = one_error_line(triax(*args))
        assert "key 'specimen.void_ratio': 1.2 is out of reach" in msg, msg
        e_grid = float(msg.split("grid at e = ")[1].split()[0])
        assert abs(e_grid - (6 / np.pi - 1)) < 1e-3, msg
    assert sorted(x.name for x in tmp_path.iterdir()) == ["scene.yaml"]
    # Below the grid's packing the same scene is accepted.
    ok = scene(
        tmp_path,
        name="ok.yaml",
        side=0.02,
        d_min=0.005,
        d_max=0.005,
        e=0.8,
        spacing=", grid_spacing_m: 0.005",
        prep=", friction_search: false",
    )
    assert triax("check", ok).returncode == 0


def test_a_target_denser_than_frictionless_preparation_is_refused_by_the_search(tmp_path):
    # 0.30 is denser than any frictionless packing of spheres: the search's
    # first trial proves it, and the run leaves nothing behind.
    p = scene(tmp_path, side=0.015, d_min=0.00125, d_max=0.00375, e=0.30, prep=", wall_speed_m_s: 1.0")
    out = tmp_path / "out.h5"
    msg = one_error_line(triax("run", p, "-o", out, "-q"))
    assert "key 'specimen.void_ratio': 0.3 (interior e0" in msg and "is out of reach" in msg, msg
    bound = float(msg.split("already gives e0 = ")[1].split(",")[0])
    assert 0.4 < bound < 0.8 and "the densest reachable" in msg, msg
    assert sorted(x.name for x in tmp_path.iterdir()) == ["scene.yaml"]


# --- 2. the lateral servo on a small specimen -----------------------------------------------------


def test_the_lateral_servo_holds_sigma_c_on_a_129_grain_specimen(tmp_path):
    # Near eps1 = 0.26 this specimen gives way sideways: one pair of walls has
    # to close at 4x the platen speed. With the cap fixed at 2x the platen
    # speed sigma_2 fell to 45 % of sigma_c (solver of 2026-12-23); a cap that
    # follows the grains' layer keeps it within 2 % (single rows; 1.0 % here).
    p = scene(tmp_path)
    out = tmp_path / "out.h5"
    r = triax("run", p, "-o", out, "-q", "--threads", "1")
    assert r.returncode == 0, r.stderr
    s = results.load_series(out)
    load = s["stage"] == 2
    assert s["eps1"][load].max() > 0.29
    stray = summary.lateral_stray(s, 2e5)
    assert stray < 0.02, stray


# --- 3. preparation at the default step --------------------------------------------------------


def _ledger(path):
    s = results.load_series(path)
    return s, np.abs(analysis.energy_closure(s)).max()


def test_the_10mm_grains_in_a_5cm_box_prepare_at_the_default_step(tmp_path):
    # The fast scale's mean_grain_size/d50_10mm (129 spheres of 5-15 mm),
    # frictionless: until 2026-12-24 it stopped on the energy ledger at step
    # 1018 (closure 6.4e-3 of the energy scale) as the walls met the grains
    # at 0.5 m/s, and ran at half the step. The ledger booked each step's
    # wall work and damping with the forces at t over the step centred on t,
    # half a step past the energies at t: a closure of about the elastic
    # energy over the steps a contact takes to load. Now the ledger stops at
    # t (Simulation::ledger()).
    p = scene(tmp_path, side=0.05, d_min=0.005, d_max=0.015, prep=", friction_search: false, friction_angle_deg: 0")
    out = tmp_path / "out.h5"
    r = triax("prepare", p, "-o", out, "-q", "--threads", "1")
    assert r.returncode == 0, r.stderr
    s, closure = _ledger(out)
    # |W - E| / W over the rows: second order in the step now.
    assert closure < 2e-3, closure
    with h5py.File(out) as f:
        e_interior = f["driver"].attrs["prepared_void_ratio_interior"]
    # The fast scale's specimen_size/cube_5cm, this specimen at half the
    # size, prepares to about the same interior e0 (0.5315 with main's bits
    # before #33): the scene is the same in units of the grain size. Within
    # 0.06: 129 spheres jam into another packing when only the summation
    # order changes (the bodies' spatial order, #33, gave 0.477 here; the
    # tiny scene's 210 spheres 0.489 against 0.527).
    assert abs(e_interior - 0.5315) < 0.06, e_interior


def test_a_loose_target_under_the_grid_is_refused_as_unreachable(tmp_path):
    # e0 = 3 is below the generated grid's e (about 11) but looser than any
    # preparation friction reaches. The search's trial at 89 deg stopped on
    # the energy ledger (closure 2.3e-2, exit 3, "time step too large") until
    # 2026-12-24: a frictional contact that opens loses its tangential and
    # moment springs' energy, which the ledger did not book. It is booked as
    # slip now (the caps fall to zero with the normal force), and the search
    # refuses the target.
    text = (
        TINY_SCENE.read_text()
        .replace("  friction_angle_deg: 0\n  friction_search: false", "  friction_search: true")
        .replace("void_ratio: 0.53", "void_ratio: 3.0")
    )
    assert "void_ratio: 3.0" in text and "friction_search: true" in text
    p = tmp_path / "scene.yaml"
    p.write_text(text)
    msg = one_error_line(triax("run", p, "-o", tmp_path / "out.h5", "-q", "--threads", "1"))
    assert "key 'specimen.void_ratio': 3 (interior e0" in msg and "is out of reach" in msg, msg
    assert "the loosest reachable" in msg, msg
    assert sorted(x.name for x in tmp_path.iterdir()) == ["scene.yaml"]


def _estimate(path):
    import json

    r = triax("check", path, "--estimate")
    assert r.returncode == 0, r.stderr
    return json.loads(r.stdout)["time_step_preparation_s"]


def test_a_monodisperse_grading_prepares_at_the_default_step(tmp_path):
    # d_min = d_max = 2.5 mm in a 12.5 mm cube (157 spheres on a grid). Every
    # collision is then one of the stiffest, and the leapfrog's error at each
    # contact that opens or closes within a step (second order in dt) summed
    # over the compaction's collisions past the ledger's tolerance: at 0.8 of
    # the stability bound it stopped (step 3285, closure -5.9e-3 of the energy
    # scale; 2.4e-3 at 0.5), with a jittered grid and with walls at 0.1 m/s
    # too. The step now also spans the stiffest binary collision by
    # numerics.collision_steps steps, which binds for narrow gradings only.
    prep = ", friction_search: false, friction_angle_deg: 0"
    p = scene(tmp_path, side=0.0125, d_min=0.0025, d_max=0.0025, prep=prep)
    out = tmp_path / "out.h5"
    r = triax("prepare", p, "-o", out, "-q", "--threads", "1")
    assert r.returncode == 0, r.stderr
    s = results.load_series(out)
    w, e = np.asarray(s["W_boundary"]), analysis.energy_total(s)
    closure = np.abs(w - e).max() / np.maximum(np.abs(w), e).max()
    assert closure < 5e-3, closure
    with h5py.File(out) as f:
        e_box = f["driver"].attrs["prepared_void_ratio"]
        e_interior = f["driver"].attrs["prepared_void_ratio_interior"]
    # Equal frictionless spheres from a grid: no denser than the densest
    # packing (FCC, e 0.3505: Kepler), not looser than about 0.7 in the
    # interior of so small a box; the walls loosen the box.
    assert 0.3505 < e_interior < 0.7 and e_interior < e_box < 1.0, (e_interior, e_box)
    # Without the collision bound the default step is the stability bound's
    # and the ledger stops the compaction, naming the step's key.
    off = tmp_path / "off.yaml"
    numerics = "numerics: {local_damping: 0.08"
    off.write_text(p.read_text().replace(numerics, numerics + ", collision_steps: 0"))
    line = one_error_line(triax("prepare", off, "-o", tmp_path / "off.h5", "-q", "--threads", "1"), code=3)
    assert "energy ledger" in line and "numerics.time_step_safety_factor" in line, line
    assert not list(tmp_path.glob("off.h5*"))
    assert _estimate(p) < 0.85 * _estimate(off)


def test_the_collision_bound_leaves_the_step_of_the_studies_gradings(tmp_path):
    # d_max/d_min = 3 (the paper's), 5/3 (grain_range/narrow) and 1.2: the
    # bound binds for the narrowest only.
    for d_min, d_max, binds in ((0.0025, 0.0075, False), (0.00375, 0.00625, False), (0.0025, 0.003, True)):
        p = scene(tmp_path, side=0.03, d_min=d_min, d_max=d_max)
        off = tmp_path / "off.yaml"
        numerics = "numerics: {local_damping: 0.08"
        off.write_text(p.read_text().replace(numerics, numerics + ", collision_steps: 0"))
        assert (_estimate(p) < _estimate(off)) == binds, (d_min, d_max)
