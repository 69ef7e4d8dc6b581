"""solver/schema.json is the solver's schema table, and the workflow's specimen
id hashes exactly the keys the solver's specimen key holds."""

import json

import h5py
import yaml

from cli_helpers import REPO, TINY_SCENE, triax
from triaxdem.specimen_key import SCHEMA_JSON, resolved_value, shaping_keys, specimen_id


def test_schema_json_is_what_triax_prints():
    printed = triax("schema", "--json", check=True).stdout
    assert SCHEMA_JSON == REPO / "solver" / "schema.json"
    assert json.loads(SCHEMA_JSON.read_text()) == json.loads(printed), (
        "run: build/solver/triax schema --json > solver/schema.json"
    )


def test_the_specimen_id_follows_the_shaping_keys_only():
    scene = yaml.safe_load(TINY_SCENE.read_text())
    same = {
        **scene,
        "loading": {"speed_m_s": 1.0},
        "threads": 2,
        "output": {"interval_strain": 0.01},
        "material": {**scene["material"], "friction_angle_deg": 30},
    }
    assert specimen_id(same) == specimen_id(scene)
    explicit = {**scene, "seed": scene["seed"], "test": {"confining_pressure_Pa": 2.0e5}}  # the default
    assert specimen_id(explicit) == specimen_id(scene)
    assert specimen_id({**scene, "seed": 6}) != specimen_id(scene)
    # preparation.local_damping defaults to numerics.local_damping
    damped = {**scene, "numerics": {"local_damping": 0.3}}
    assert specimen_id(damped) != specimen_id(scene)
    assert specimen_id(damped) == specimen_id({**scene, "preparation": {**scene["preparation"], "local_damping": 0.3}})


def test_the_solver_specimen_key_holds_the_same_keys_and_values(tmp_path):
    out = tmp_path / "tiny_prepared.h5"
    r = triax("prepare", TINY_SCENE, "-o", out, "--threads", "1", "-q")
    assert r.returncode == 0, r.stderr
    with h5py.File(out) as f:
        key = f.attrs["specimen_key"]
    key = key.decode() if isinstance(key, bytes) else key
    pairs = [line.split("=", 1) for line in key.splitlines()]
    assert [k for k, _ in pairs] == shaping_keys()
    scene = yaml.safe_load(TINY_SCENE.read_text())
    for k, v in pairs:
        want = resolved_value(scene, k)
        got = {"1": True, "0": False}[v] if isinstance(want, bool) else type(want)(v)
        assert got == want, k


def test_a_stage0_key_newer_than_the_ids_keeps_them_at_its_default():
    """walls.contact_stiffness came after the ids of 2026-12-20: at its default
    it leaves a scene's specimen id as it was (the hash of the keys of that
    day, old keys at their defaults included), set away from it the id
    changes."""
    import hashlib
    import json

    from triaxdem.specimen_key import KEYS_OF_2026_12_20, resolved_value, shaping_keys, specimen_id

    scene = {"seed": 3, "specimen": {"void_ratio": 0.6}}
    old = {p: resolved_value(scene, p) for p in shaping_keys() if p in KEYS_OF_2026_12_20}
    assert specimen_id(scene) == hashlib.sha1(json.dumps(old, sort_keys=True).encode()).hexdigest()[:12]
    assert "walls.contact_stiffness" in shaping_keys() and "walls.contact_stiffness" not in KEYS_OF_2026_12_20
    same = {**scene, "walls": {"contact_stiffness": "virtual_sphere"}}
    assert specimen_id(same) == specimen_id(scene)
    assert specimen_id({**scene, "walls": {"contact_stiffness": "flat"}}) != specimen_id(scene)
