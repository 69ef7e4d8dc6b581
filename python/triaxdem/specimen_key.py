"""Which prepared specimen a run's scene needs: the workflow's specimen id.

Runs whose preparation is the same share one specimen: the id hashes
everything in the scene but the loading, the walls, the output, the test
friction and the overlap guard `numerics.max_overlap_fraction` (it only stops
a run, and changes no bit of one that it lets finish). The solver checks the
same when a run starts from a specimen (`specimen_key` in solver/src/io: the
guard is not in it either) and refuses a specimen prepared otherwise. The workflow names specimen files after it
(rules/common.smk) and `triaxdem.profile_time` uses it to tell the specimens
a profile's scenes use from ones left over from earlier settings.
"""

from __future__ import annotations

import hashlib

import yaml

NOT_PREPARATION = ("loading", "walls", "output")


def specimen_id(scene: dict) -> str:
    """12 hex digits of the SHA-1 of the scene's preparation part (a composed
    scene, or a scene.yaml the workflow wrote, read back: the same dict)."""
    prep = {k: v for k, v in scene.items() if k not in NOT_PREPARATION}
    prep["material"] = {k: v for k, v in prep.get("material", {}).items() if k != "friction_angle_deg"}
    if "numerics" in prep:
        prep["numerics"] = {k: v for k, v in prep["numerics"].items() if k != "max_overlap_fraction"}
        if not prep["numerics"]:
            del prep["numerics"]
    return hashlib.sha1(yaml.safe_dump(prep, sort_keys=True).encode()).hexdigest()[:12]
