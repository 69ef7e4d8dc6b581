"""The job plan: the studies, their cases at each scale, which of them can run,
the specimens that loading runs share and the runs whose scenes are one
simulation. The workflow (rules/common.smk), the cost model
(triaxdem.cost) and the scorecard's copies (triaxdem.scorecard) read this
one plan; triaxdem.scene composes each scene it names.

A run's scene is composed from the study's case at a scale (triaxdem.scene).
Runs whose preparation is the same share one specimen (triaxdem.specimen_key):
its owner is the first (study, case) in study order whose scene prepares it.
Runs whose composed scenes are identical (the base case that several studies
share, e.g. void_ratio/dense, damping/a0p08, loading_speed/v10mm_s) are one
simulation: the first in study order runs, the others copy its result. The
solver is deterministic, so the copy is the result the duplicate would have
computed, bit for bit."""

from __future__ import annotations

import functools
from dataclasses import dataclass, field
from pathlib import Path

import yaml

from . import scene as scenes
from . import strict_yaml
from .specimen_key import specimen_id

REPO = Path(__file__).resolve().parents[2]
SCALES = ("smoke", "fast", "paper", "exact")
# Grain models the solver has (specimen.grains); studies needing others are
# listed but cannot run.
RUNNABLE_GRAINS = {"spheres", "C6", "mixture_A", "mixture_B", "mixture_C"}


@dataclass
class Job:
    """One job of a plan: a specimen's preparation or a loading run."""

    rule: str  # "prepare" or "run"
    name: str  # specimen id, or study/case
    scene: dict
    specimen: str  # the specimen id it makes or needs
    study: str = ""
    copies: list[str] = field(default_factory=list)  # study/case of identical scenes (run once, copied)
    steps: float = 0.0
    spheres: int = 0
    seconds: float = 0.0  # wall time of the job on threads_per_run threads


class UnknownScale(KeyError):
    """A scale that config/scales/ does not have."""


class Plan:
    """The plan of the checkout at `root` (its studies/ and config/scales/).
    Scenes are composed once each and shared: read them, do not change them."""

    def __init__(self, root: Path = REPO):
        self.root = Path(root)
        self.studies = sorted(p.stem for p in (self.root / "studies").glob("*.yaml") if p.stem != "base_sets")
        self.study = {s: strict_yaml.load_file(self.root / "studies" / f"{s}.yaml") for s in self.studies}
        # The paper's studies (`all`, `smoke`, the figures); the others (the
        # numerics study `convergence`) have targets of their own.
        self.paper_studies = [s for s in self.studies if self.study[s].get("paper", True)]
        self.scale = {s: strict_yaml.load_file(self.root / "config" / "scales" / f"{s}.yaml") for s in SCALES}
        self.compose = functools.cache(self._compose)

    def _compose(self, study: str, case: str, scale: str) -> dict:
        return scenes.compose(study, case, scale, self.root)

    def scene_text(self, study: str, case: str, scale: str) -> str:
        return scenes.scene_text(study, case, scale, self.root)

    def cases(self, study: str, scale: str) -> list[str]:
        """The cases of `study` that `scale` runs (a smoke-sized scale: the study's `smoke` list)."""
        if self.scale[scale]["cases"] == "smoke":
            return list(self.study[study]["smoke"])
        return list(self.study[study]["cases"])

    def runnable(self, study: str, scale: str, case: str) -> bool:
        """Whether the solver has what the case needs (its feature, its grains)."""
        return (
            self.study[study].get("requires") not in scenes.MISSING_FEATURES
            and self.compose(study, case, scale)["specimen"]["grains"] in RUNNABLE_GRAINS
        )

    def specimen_id(self, study: str, case: str, scale: str) -> str:
        return specimen_id(self.compose(study, case, scale))

    @functools.cached_property
    def specimen_owner(self) -> dict:
        """(scale, specimen id) -> (study, case) whose scene prepares it."""
        out = {}
        for scale in SCALES:
            for study in self.studies:
                for case in self.study[study]["cases"]:
                    out.setdefault((scale, self.specimen_id(study, case, scale)), (study, case))
        return out

    @functools.cached_property
    def run_owner(self) -> dict:
        """(scale, study, case) -> (study, case) that runs the scene (itself, or
        the first in study order with the same scene)."""
        out = {}
        for scale in SCALES:
            first = {}
            for study in self.studies:
                for case in self.study[study]["cases"]:
                    key = yaml.safe_dump(self.compose(study, case, scale), sort_keys=True)
                    out[(scale, study, case)] = first.setdefault(key, (study, case))
        return out

    def jobs(self, scale: str, studies: list[str]) -> tuple[list[Job], list[Job]]:
        """The prepare and run jobs of `studies` at `scale`: the runnable cases,
        one run per distinct scene (the first in study order; the others are
        its copies), one preparation per distinct specimen."""
        if scale not in self.scale:
            raise UnknownScale(scale)
        runs: dict[str, Job] = {}
        specimens: dict[str, Job] = {}
        for study in studies:
            for case in self.cases(study, scale):
                if not self.runnable(study, scale, case):
                    continue
                scene = self.compose(study, case, scale)
                key = yaml.safe_dump(scene, sort_keys=True)
                if key in runs:
                    runs[key].copies.append(f"{study}/{case}")
                    continue
                sid = specimen_id(scene)
                runs[key] = Job("run", f"{study}/{case}", scene, sid, study)
                specimens.setdefault(sid, Job("prepare", sid, scene, sid, study))
        return list(specimens.values()), list(runs.values())


def of(root: Path = REPO) -> Plan:
    """The plan of the checkout at `root`, made once per process: the workflow
    (rules/common.smk) and the cost model it asks for runtimes share it."""
    return _plan_of(Path(root).resolve())


@functools.cache
def _plan_of(root: Path) -> Plan:
    return Plan(root)
