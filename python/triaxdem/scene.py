"""Compose the scene file of one run: common keys, the study's parameter set,
the case's overrides, then the scale's reductions (see config/scales/).

    python -m triaxdem.scene STUDY CASE SCALE -o scene.yaml

The workflow's scene rules call it through workflow/scripts/make_scene.py (a
wrapper that names its own checkout as the root); the job plan
(triaxdem.plan), the cost model and the tests import it."""

import argparse
import copy
import functools
import sys
from pathlib import Path

import yaml

from .specimen_key import resolved_value, schema
from .strict_yaml import load as load_yaml  # refuses duplicate keys

REPO = Path(__file__).resolve().parents[2]

# Study features the solver does not have yet, by the `requires:` key (none
# now: flexible membranes arrived with issue #19).
MISSING_FEATURES: dict[str, str] = {}


def deep_merge(base: dict, over: dict) -> dict:
    out = copy.deepcopy(base)
    for k, v in (over or {}).items():
        out[k] = deep_merge(out[k], v) if isinstance(v, dict) and isinstance(out.get(k), dict) else copy.deepcopy(v)
    return out


@functools.cache
def _read(path: Path) -> dict:
    """A YAML file, parsed once per process (the workflow composes every case
    of every study at every scale when it starts). Callers must not mutate it."""
    return load_yaml(path.read_text())


def inertial_number(scene: dict, density_scaling: float = 1.0) -> float:
    """I = strain rate x d50 x sqrt(rho / p) of a scene's loading (d50 =
    (d_min + d_max) / 2, p = sigma_c), before it runs: the rate is
    loading.strain_rate_per_s with loading.control: strain_rate, else the
    platen speed over specimen.side_m. The solver's attribute divides the
    speed by the prepared height h0 instead, which is a few per cent larger
    (10.6 cm for 10 cm): its I is that much lower than this one."""
    spec, load = scene["specimen"], scene["loading"]
    # float(): YAML 1.1 reads "2.0e5" (no exponent sign) as a string.
    if load.get("control") == "strain_rate":
        rate = float(load["strain_rate_per_s"])
    else:
        rate = float(load["speed_m_s"]) / float(spec["side_m"])
    d50 = 0.5 * (float(spec["d_min_m"]) + float(spec["d_max_m"]))
    rho = float(scene["material"]["density_kg_m3"]) * density_scaling
    return rate * d50 * (rho / float(scene["test"]["confining_pressure_Pa"])) ** 0.5


def density_scaling_for(scene: dict, inertial_number_max: float, density_scaling_max: float) -> float:
    """The mass factor that brings a loading up to inertial_number_max (never
    above density_scaling_max, never below 1: a faster case keeps its own I).
    Masses x f multiply I by sqrt(f); three significant digits."""
    f = (inertial_number_max / inertial_number(scene)) ** 2
    f = min(max(f, 1.0), density_scaling_max)
    return float(f"{f:.3g}")


def _check_case_keys(scale: dict, scale_name: str, root: Path = REPO) -> None:
    """Every key of a scale's per-case maps names a study/case that exists."""
    for what in ("case_scene", "case_target_strain"):
        for key in scale.get(what) or {}:
            named_study, _, named_case = key.partition("/")
            named = root / "studies" / f"{named_study}.yaml"
            if not named.exists() or named_case not in (_read(named).get("cases") or {}):
                raise SystemExit(f"make_scene: config/scales/{scale_name}.yaml: {what}: '{key}' is not a study/case")


def compose(study_name: str, case: str, scale_name: str, root: Path = REPO) -> dict:
    """The scene of one run of the checkout at `root` (its studies/ and config/scales/)."""
    root = Path(root)
    sets = _read(root / "studies" / "base_sets.yaml")
    study = _read(root / "studies" / f"{study_name}.yaml")
    scale = _read(root / "config" / "scales" / f"{scale_name}.yaml")
    if case not in study["cases"]:
        raise SystemExit(f"make_scene: study '{study_name}' has no case '{case}'")
    scene = deep_merge(sets["common"], sets["sets"][study["base"]])
    scene = deep_merge(scene, study.get("common") or {})  # what every case of the study shares
    scene = deep_merge(scene, study["cases"][case] or {})
    # Scale: lengths, then the edge once more, speed, strain, fixed keys.
    spec = scene["specimen"]
    side = spec["side_m"]
    for key in ("d_min_m", "d_max_m", "side_m"):
        spec[key] = spec[key] * scale["length_factor"]
    if "grid_spacing_m" in spec:
        spec["grid_spacing_m"] *= scale["length_factor"]
    spec["side_m"] = max(spec["side_m"] * scale["side_factor"], 3 * spec["d_max_m"])
    load = scene["loading"]
    load["speed_m_s"] = load["speed_m_s"] * scale["speed_factor"]
    if load.get("control") == "strain_rate":  # the rate the scaled speed gives on the scaled edge
        load["strain_rate_per_s"] = float(load["strain_rate_per_s"]) * scale["speed_factor"] * side / spec["side_m"]
    load["target_strain"] = min(load.get("target_strain", 0.3), scale["target_strain"])
    # A scale may set scene keys of one case (what that case needs at this size)
    # and stop one case earlier (the `fast` scale's slowest loading).
    _check_case_keys(scale, scale_name, root)
    scene = deep_merge(scene, (scale.get("case_scene") or {}).get(f"{study_name}/{case}") or {})
    load = scene["loading"]
    shorter = (scale.get("case_target_strain") or {}).get(f"{study_name}/{case}")
    if shorter is not None:
        load["target_strain"] = min(load["target_strain"], shorter)
    if scale.get("inertial_number_max") and "density_scaling" not in load:
        load["density_scaling"] = density_scaling_for(
            scene, scale["inertial_number_max"], scale.get("density_scaling_max", 1e8)
        )
    scene = deep_merge(scene, scale.get("scene") or {})
    strains = scene["output"].get("snapshot_strains", [])
    scene["output"]["snapshot_strains"] = [e for e in strains if e <= load["target_strain"] + 1e-12]
    return drop_keys_that_do_not_apply(scene)


def applies(scene: dict, when: str) -> bool:
    """Whether a key whose schema `applies_when` is `when` ("" always; "key: word"
    or "key > 0", the solver's forms) is read in this scene."""
    if not when:
        return True
    if " > " in when:
        path, _, bound = when.partition(" > ")
        return resolved_value(scene, path) > float(bound)
    path, _, word = when.partition(": ")
    value = resolved_value(scene, path)
    return value is (word == "true") if isinstance(value, bool) else str(value) == word


def drop_keys_that_do_not_apply(scene: dict) -> dict:
    """The composed scene without the keys its mode does not read (the solver
    refuses them, solver/README.md: "applies when"): the base sets and studies
    give keys for every scale, and a scale's mode may not read them (the
    common preparation.friction_angle_deg: 0 with the search on, void_ratio/loose's
    60 deg at a scale that searches, shape_mixture/C's search bracket at one that
    does not). The solver never read them: no run's physics changes."""
    out = copy.deepcopy(scene)
    for path, key in schema().items():
        if applies(scene, key.get("applies_when", "")):
            continue
        *sections, name = path.split(".")
        node = out
        for part in sections:
            node = node.get(part) if isinstance(node, dict) else None
        if isinstance(node, dict):
            node.pop(name, None)
    return out  # a section left empty stays ({}), as callers index it


def only_keys_that_do_not_apply_dropped(old_text: str, study: str, case: str, scale: str, root: Path = REPO) -> bool:
    """Whether a scene file composed before drop_keys_that_do_not_apply differs
    from today's only by keys its mode never read (the same run, bit for bit)."""
    old = drop_keys_that_do_not_apply(load_yaml(old_text) or {})
    return yaml.safe_dump(old, sort_keys=False) == yaml.safe_dump(compose(study, case, scale, root), sort_keys=False)


def scene_text(study: str, case: str, scale: str, root: Path = REPO) -> str:
    """The scene file of one run, as written (the workflow compares a scene
    file on disk with it to find one that a config change left stale). The
    header names the workflow's script, the scene rules' entry point (every
    scene written before the composition moved into the package says so)."""
    header = f"# {study}/{case} at scale {scale}: composed by workflow/scripts/make_scene.py\n"
    return header + yaml.safe_dump(compose(study, case, scale, root), sort_keys=False)


def main(argv=None, root: Path = REPO):
    root = Path(root)
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("study")
    p.add_argument("case")
    p.add_argument("scale")
    p.add_argument("-o", "--output", required=True)
    a = p.parse_args(argv)
    study = load_yaml((root / "studies" / f"{a.study}.yaml").read_text())
    if study.get("requires") in MISSING_FEATURES:
        raise SystemExit(
            f"make_scene: study '{a.study}' needs {MISSING_FEATURES[study['requires']]}, "
            "which the solver does not have yet"
        )
    out = Path(a.output)
    tmp = out.with_suffix(out.suffix + ".tmp")
    tmp.write_text(scene_text(a.study, a.case, a.scale, root))
    tmp.replace(out)


if __name__ == "__main__":
    sys.exit(main())
