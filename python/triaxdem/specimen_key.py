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
a profile's scenes use from ones left over from earlier settings. A new
stage-0 key changes every id (the workflow prepares its specimens again);
the solver itself still loads a specimen file made before a key existed
when the scene leaves that key at its default.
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


def specimen_id(scene: dict) -> str:
    """12 hex digits of the SHA-1 of the scene's resolved specimen keys (a
    composed scene, or a scene.yaml the workflow wrote, read back: the same dict)."""
    key = {path: resolved_value(scene, path) for path in shaping_keys()}
    return hashlib.sha1(json.dumps(key, sort_keys=True).encode()).hexdigest()[:12]
