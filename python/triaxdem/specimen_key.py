"""Which prepared specimen a run's scene needs: the workflow's specimen id.

Runs whose preparation is the same share one specimen: the id hashes the
scene keys that shape stage 0, each resolved to its value or its default.
Which keys those are, and their defaults, come from the solver's schema
table (`shapes_specimen`), committed as solver/schema.json (`triax schema
--json`; a test keeps the two the same): the solver's `specimen_key`, which
it checks when a run starts from a specimen, is made from the same flag, so
the two cannot disagree. The loading, the walls (their contact stiffness
apart), the output, the test friction, threads, the Verlet skin and the
overlap guard are not in it. The workflow names specimen files after it
(rules/common.smk) and `triaxdem.profile_time` uses it to tell the specimens
a profile's scenes use from ones left over from earlier settings. A stage-0
key added after 2026-12-20 leaves every id as it was while a scene keeps it
at its default (specimen_id), as the solver loads a specimen file made before
a key existed into a scene that leaves the key at its default.
"""

from __future__ import annotations

import functools
import hashlib
import json
from pathlib import Path

import yaml

SCHEMA_JSON = Path(__file__).resolve().parents[2] / "solver" / "schema.json"


@functools.cache
def schema() -> dict[str, dict]:
    """The solver's scene keys by path (solver/schema.json)."""
    return {k["path"]: k for k in json.loads(SCHEMA_JSON.read_text())}


def shaping_keys() -> list[str]:
    """The keys that shape a specimen, in schema order."""
    return [path for path, k in schema().items() if k["shapes_specimen"]]


def resolved_value(scene: dict, path: str):
    """Key `path` of the scene, else its default (a default naming another
    key is that key's value), as the key's type."""
    key, node = schema()[path], scene
    for part in path.split("."):
        node = node.get(part) if isinstance(node, dict) else None
    if node is None:
        if key["default"] in schema():
            return resolved_value(scene, key["default"])
        node = key["default"]
    if key["type"] == "real":
        return float(node)
    if key["type"] == "integer":
        return int(float(node))
    if key["type"] == "bool":
        return node if isinstance(node, bool) else bool(yaml.safe_load(str(node)))
    return str(node)


#: The stage-0 keys of 2026-12-20 (commit 1901475), hashed always. A key
#: added since enters the id only when the scene sets it away from its
#: default, so that a new key keeps every existing specimen id (and its
#: specimen file, which the solver accepts at the key's default: it was made
#: there).
KEYS_OF_2026_12_20 = frozenset(
    {
        "material.contact_law", "material.contact_modulus_Pa", "material.density_kg_m3", "material.poisson_ratio",
        "material.rolling_limit_coefficient", "material.rolling_stiffness_coefficient", "material.stiffness_ratio",
        "material.twisting", "material.twisting_limit_coefficient", "material.twisting_stiffness_coefficient",
        "numerics.coordination_bound", "numerics.energy", "numerics.time_step_s", "numerics.time_step_safety_factor",
        "preparation.density_scaling", "preparation.friction_angle_deg", "preparation.friction_search",
        "preparation.local_damping", "preparation.search_max_friction_deg", "preparation.servo_gain",
        "preparation.settle_kinetic_ratio", "preparation.settle_stress_tolerance",
        "preparation.settle_void_ratio_change", "preparation.settle_window_crossings",
        "preparation.void_ratio_measure", "preparation.void_ratio_tolerance", "preparation.wall_speed_m_s", "seed",
        "specimen.d_max_m", "specimen.d_min_m", "specimen.grains", "specimen.grid_spacing_m", "specimen.side_m",
        "specimen.void_ratio", "test.confining_pressure_Pa",
    }
)  # fmt: skip


def specimen_id(scene: dict) -> str:
    """12 hex digits of the SHA-1 of the scene's resolved specimen keys (a
    composed scene, or a scene.yaml the workflow wrote, read back: the same
    dict); a key newer than KEYS_OF_2026_12_20 only where it is not at its
    default."""
    key = {}
    for path in shaping_keys():
        value = resolved_value(scene, path)
        if path in KEYS_OF_2026_12_20 or value != resolved_value({}, path):
            key[path] = value
    return hashlib.sha1(json.dumps(key, sort_keys=True).encode()).hexdigest()[:12]
