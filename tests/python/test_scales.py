"""The workflow's scales (config/scales/): the `fast` scale's masses are
and the `paper` scale's masses are scaled so every loading runs at an
inertial number up to its bound, a case's own density scaling is kept, and
`exact` leaves the masses alone."""

import pytest
import yaml

from cli_helpers import REPO
from triaxdem.scene import compose, density_scaling_for, inertial_number

FAST = yaml.safe_load((REPO / "config/scales/fast.yaml").read_text())
PAPER = yaml.safe_load((REPO / "config/scales/paper.yaml").read_text())


def runnable_cases():
    for path in sorted((REPO / "studies").glob("*.yaml")):
        study = yaml.safe_load(path.read_text())
        if path.stem == "base_sets" or study.get("requires") or study.get("paper") is False:
            continue
        for case in study["cases"]:
            yield path.stem, case


def test_inertial_number_is_rate_times_d50_times_root_density_over_pressure():
    scene = {
        "specimen": {"side_m": 0.1, "d_min_m": 0.0025, "d_max_m": 0.0075},
        "loading": {"speed_m_s": 0.01},
        "material": {"density_kg_m3": 2600},
        "test": {"confining_pressure_Pa": "2.0e5"},
    }  # (a string, as YAML 1.1 reads it)
    assert inertial_number(scene) == pytest.approx(0.1 * 0.005 * (2600 / 2e5) ** 0.5, rel=1e-12)
    assert inertial_number(scene, 100) == pytest.approx(10 * inertial_number(scene), rel=1e-12)
    # Up to I = 2e-3 but at most 1000x; never below 1 (a fast case keeps its I).
    assert density_scaling_for(scene, 2e-3, 1e8) == pytest.approx((2e-3 / inertial_number(scene)) ** 2, rel=1e-3)
    assert density_scaling_for(scene, 2e-3, 1000) == 1000
    assert density_scaling_for(scene, 1e-6, 1000) == 1
    # At a strain rate (loading.control: strain_rate) the rate is the key's.
    scene["loading"] = {"speed_m_s": 0.01, "control": "strain_rate", "strain_rate_per_s": 0.25}
    assert inertial_number(scene) == pytest.approx(0.25 * 0.005 * (2600 / 2e5) ** 0.5, rel=1e-12)


@pytest.mark.parametrize("name, scale", [("fast", FAST), ("paper", PAPER)])
def test_scaled_scales_run_every_loading_at_most_at_their_inertial_number(name, scale):
    bound, most = scale["inertial_number_max"], scale["density_scaling_max"]
    seen = set()
    for study, case in runnable_cases():
        scene = compose(study, case, name)
        f = scene["loading"]["density_scaling"]
        assert 1 <= f <= most, (study, case, f)
        i = inertial_number(scene, f)
        assert i <= bound * 1.002, (study, case, i)
        # a case whose scale sets its masses keeps them (below the bound)
        own = "density_scaling" in ((scale.get("case_scene") or {}).get(f"{study}/{case}") or {}).get("loading", {})
        if 1 < f < most and not own:
            assert i == pytest.approx(bound, rel=2e-3), (study, case)
        seen.add(f)
        assert scene["preparation"]["density_scaling"] == scale["scene"]["preparation"]["density_scaling"]
    assert len(seen) > 1  # the faster cases of the speed study get less


def test_a_case_keeps_its_own_density_scaling_and_exact_scales_none():
    assert compose("convergence", "s0p3_v10_m100", "fast")["loading"]["density_scaling"] == 100
    for study, case in runnable_cases():
        scene = compose(study, case, "exact")
        assert scene["specimen"] == compose(study, case, "paper")["specimen"]  # the same specimens
        assert "density_scaling" not in scene["loading"], (study, case)
        assert "density_scaling" not in scene.get("preparation", {}), (study, case)


def test_cluster_sets_settle_by_the_looser_rule_except_in_the_smoke_scale():
    sets = yaml.safe_load((REPO / "studies/base_sets.yaml").read_text())["sets"]
    assert sets["C6"]["preparation"] == sets["MIX"]["preparation"]  # one rule, written once
    for scale in ("fast", "paper", "exact"):
        for study, case in (("void_ratio", "dense"), ("shape_mixture", "A")):
            prep = compose(study, case, scale)["preparation"]
            assert prep["settle_kinetic_ratio"] == 3e-3 and prep["settle_void_ratio_change"] == 3e-3, (scale, study)
        assert "settle_void_ratio_change" not in compose("grain_range", "base", scale)["preparation"]
    smoke = compose("void_ratio", "dense", "smoke")["preparation"]
    assert smoke["settle_void_ratio_change"] == 2e-4 and smoke["settle_kinetic_ratio"] == 1e-2


def test_a_scale_may_stop_one_case_earlier():
    assert FAST["case_target_strain"] == {"loading_speed/v1mm_s": 0.10}
    assert compose("loading_speed", "v1mm_s", "fast")["loading"]["target_strain"] == 0.10
    assert compose("loading_speed", "v10mm_s", "fast")["loading"]["target_strain"] == 0.30
    assert compose("loading_speed", "v1mm_s", "exact")["loading"]["target_strain"] == 0.30
    # Snapshots past the end are dropped with it.
    assert max(compose("loading_speed", "v1mm_s", "fast")["output"]["snapshot_strains"]) <= 0.10


def test_a_case_target_strain_naming_no_study_case_is_refused(monkeypatch):
    from triaxdem import scene as make_scene

    real_read = make_scene._read

    def read(path):
        data = real_read(path)
        if path.name == "fast.yaml" and path.parent.name == "scales":
            data = dict(data, case_target_strain={"loading_speed/v2mm_s": 0.1})
        return data

    monkeypatch.setattr(make_scene, "_read", read)
    with pytest.raises(SystemExit, match=r"config/scales/fast.yaml: case_target_strain: 'loading_speed/v2mm_s'"):
        make_scene.compose("void_ratio", "dense", "fast")


def test_a_scale_may_set_keys_of_one_case():
    for scale in ("fast", "paper"):  # the narrow grading's frictionless interior e0 is above 0.53 at both sizes
        narrow = compose("grain_range", "narrow", scale)
        assert narrow["preparation"]["friction_search"] is False and narrow["preparation"]["friction_angle_deg"] == 0
        # prepared at the default step: no case of a scale overrides it (#35)
        assert "time_step_safety_factor" not in narrow.get("numerics", {}), scale
    assert compose("grain_range", "narrow", "exact")["preparation"].get("friction_search", True) is True


def test_no_case_of_a_scale_overrides_the_time_step():
    # Since the ledger stops at the time of its energies (#35), every case
    # prepares and loads at the default step: a case's own step would hide a
    # fault a user's new case meets first.
    for path in sorted((REPO / "config" / "scales").glob("*.yaml")):
        for case, keys in (yaml.safe_load(path.read_text()).get("case_scene") or {}).items():
            for group in ("numerics", "loading"):
                assert "time_step_safety_factor" not in (keys or {}).get(group, {}), (path.name, case)
