"""The smoke set shows every case it has at no cost: a study's case whose
composed smoke scene equals one the smoke set already simulates (the workflow
copies that result, rule `run`) is in the study's `smoke:` list, so its
figure draws it instead of calling it "not run"; and the smoke set simulates
no more scenes than before (CI time)."""

import yaml

from triaxdem import plan as job_plan
from triaxdem.scene import MISSING_FEATURES

# Distinct scenes the smoke set simulates: 13 since 2026-12-18, 14 with the
# membranes case (2026-12-20; its rigid case is a copy); adding a copy keeps it.
SMOKE_SIMULATIONS = 14


def studies():
    """The paper's studies of the job plan (triaxdem.plan) that the solver can run, by name."""
    plan = job_plan.of()
    return {s: plan.study[s] for s in plan.paper_studies if plan.study[s].get("requires") not in MISSING_FEATURES}


def key(study, case):
    return yaml.safe_dump(job_plan.of().compose(study, case, "smoke"), sort_keys=True)


def test_costless_cases_are_in_smoke():
    s = studies()
    simulated = {key(st, c) for st, d in s.items() for c in d["smoke"]}
    left_out = [
        f"{st}/{c}" for st, d in s.items() for c in d["cases"] if c not in d["smoke"] and key(st, c) in simulated
    ]
    assert not left_out, f"same scene as a smoke run (a free copy), add to smoke: {left_out}"


def test_smoke_simulates_no_more_scenes():
    s = studies()
    simulated = {key(st, c) for st, d in s.items() for c in d["smoke"]}
    assert len(simulated) == SMOKE_SIMULATIONS
    _, runs = job_plan.of().jobs("smoke", list(s))  # the jobs the workflow and the cost model plan
    assert len(runs) == SMOKE_SIMULATIONS
