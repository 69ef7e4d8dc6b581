"""The `triax` command line: validation errors, output contract, failure modes,
kill-and-resume, thread determinism."""

import signal
import subprocess
import time

import h5py
import numpy as np
import pytest

from cli_helpers import TINY_SCENE, triax, triax_bin, triax_env
from triaxdem import results


def write(tmp_path, text, name="scene.yaml"):
    p = tmp_path / name
    p.write_text(text)
    return p


def run_and_kill(scene, out, threads, after_s=0.8):
    """Start `triax run`, send SIGTERM after `after_s` seconds: it must stop
    with 143 (interrupted, checkpoint written), not finish."""
    proc = subprocess.Popen(
        [triax_bin(), "run", str(scene), "-o", str(out), "--threads", str(threads), "-q"],
        stderr=subprocess.PIPE,
        text=True,
        env=triax_env(),
    )
    time.sleep(after_s)
    proc.send_signal(signal.SIGTERM)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 143, err  # interrupted, not finished


def test_version_and_help():
    r = triax("--version")
    assert r.returncode == 0 and r.stdout.startswith("triax 0.")
    r = triax("--help")
    assert r.returncode == 0 and "run" in r.stdout and "check" in r.stdout


def test_check_accepts_the_tiny_scene():
    r = triax("check", TINY_SCENE)
    assert r.returncode == 0, r.stderr
    assert "ok" in r.stdout


@pytest.mark.parametrize(
    "text, line, key, words",
    [
        ("seed: 1\nmaterial:\n  contact_modulus: 3e8\n", 3, "material.contact_modulus", "unknown key"),
        ("material:\n  friction_angle_deg: steep\n", 2, "material.friction_angle_deg", "expected a number"),
        ("seed: 2\nspecimen:\n  void_ratio: -0.5\n", 3, "specimen.void_ratio", "outside the allowed range"),
        ("test:\n  confining_pressure_Pa: [1, 2]\n", 2, "test.confining_pressure_Pa", "expected a number"),
        ("specimen:\n  grains: cubes\n", 2, "specimen.grains", "not one of"),
        ("numerics:\n  energy: maybe\n", 2, "numerics.energy", "true or false"),
        ("specimen:\n  d_min_m: 0.004\n  d_max_m: 0.003\n", 3, "specimen.d_max_m", "must not be smaller"),
    ],
)
def test_check_rejects_bad_scenes_with_one_line_naming_file_line_key(tmp_path, text, line, key, words):
    p = write(tmp_path, text)
    r = triax("check", p)
    assert r.returncode == 2
    msg = r.stderr.strip()
    assert len(msg.splitlines()) == 1, msg
    assert f"{p}:{line}:" in msg and f"'{key}'" in msg and words in msg, msg


def test_malformed_yaml_and_missing_file(tmp_path):
    p = write(tmp_path, "material: [unclosed\n")
    r = triax("check", p)
    assert r.returncode == 2 and "malformed YAML" in r.stderr and str(p) in r.stderr
    r = triax("check", tmp_path / "nope.yaml")
    assert r.returncode == 2 and "nope.yaml" in r.stderr and "cannot open" in r.stderr


def test_bad_scene_writes_no_output(tmp_path):
    p = write(tmp_path, "seed: 1\nbogus: 3\n")
    out = tmp_path / "out.h5"
    r = triax("run", p, "-o", out)
    assert r.returncode == 2
    assert list(tmp_path.iterdir()) == [p]


def test_unstable_run_stops_with_step_and_body_and_writes_nothing(tmp_path):
    text = TINY_SCENE.read_text() + "numerics:\n  time_step_s: 2.0e-5\n"
    p = write(tmp_path, text)
    out = tmp_path / "out.h5"
    r = triax("run", p, "-o", out, "-q")
    assert r.returncode == 3, r.stderr
    msg = r.stderr.strip()
    assert "unstable at step" in msg and ("body" in msg or "bodies" in msg or "kinetic energy" in msg), msg
    assert not out.exists() and not (tmp_path / "out.h5.tmp").exists()


@pytest.fixture(scope="module")
def tiny_run(tmp_path_factory):
    d = tmp_path_factory.mktemp("tiny")
    out = d / "tiny.h5"
    r = triax("run", TINY_SCENE, "-o", out, "--threads", "1", "-q")
    assert r.returncode == 0, r.stderr
    return out


def test_series_and_snapshot_datasets_say_what_they_are(tiny_run):
    with h5py.File(tiny_run) as f:
        for name, ds in f["series"].items():
            assert ds.attrs.get("description", b"") != b"", name
        assert b"x walls" in f["series/sigma2"].attrs["description"]
        assert b"y walls" in f["series/sigma3"].attrs["description"]
        assert b"dilation positive" in f["series/epsv"].attrs["description"]
        # the inter-particle angle, named so (it is no mobilised angle), and counts as integers
        assert "friction_angle" not in f["series"] and "interparticle_friction_angle" in f["series"]
        for name in ("step", "stage", "n_contacts", "n_wall_contacts"):
            assert f["series"][name].dtype == np.int64, name
        snap = f["snapshots/0"]
        for name in ("position", "contact_bodies", "contact_normal_force"):
            assert snap[name].attrs.get("description", b"") != b"", name


def test_result_follows_the_hdf5_contract(tiny_run):
    assert results.check_contract(tiny_run) == []
    attrs = results.load_attrs(tiny_run)
    assert attrs["threads"] == 1 and attrs["seed"] == 5
    assert "contact_modulus_Pa" in attrs["scene_yaml"]
    s = results.load_series(tiny_run)
    loading = s["stage"] == 2
    assert s["eps1"][loading][-1] >= 0.03
    # compression positive: the platens push harder than the confinement
    assert s["sigma1"][loading][-1] > 2 * s["sigma3"][loading][-1] > 0
    snaps = results.list_snapshots(tiny_run)
    assert [round(e, 3) for _, e in snaps] == [0.0, 0.02]
    snap = results.load_snapshot(tiny_run, 1)
    assert snap["displacement_fluctuation"].shape == snap["position"].shape


def test_results_do_not_depend_on_threads_and_survive_kill_and_resume(tmp_path, tiny_run):
    """Interrupt a 2-thread run with SIGTERM, resume it: the series equals the
    uninterrupted 1-thread run bit for bit, and the wall time counts both parts."""
    text = TINY_SCENE.read_text() + "  checkpoint_interval_s: 0.5\n"
    p = write(tmp_path, text)
    out = tmp_path / "resumed.h5"
    run_and_kill(p, out, threads=2)
    assert (tmp_path / "resumed.h5.checkpoint").exists()
    assert not out.exists()
    with h5py.File(tmp_path / "resumed.h5.checkpoint") as f:
        before = float(f.attrs["wall_time_s"])
    assert 0.2 < before < 30  # the killed process ran for about 0.8 s
    r = triax("run", p, "-o", out, "--threads", "2")
    assert r.returncode == 0, r.stderr
    assert "resuming from" in r.stderr
    assert not (tmp_path / "resumed.h5.checkpoint").exists()
    # The result reports the wall time of the whole run, both processes.
    with h5py.File(out) as f:
        assert float(f.attrs["wall_time_s"]) > before
    a, b = results.load_series(tiny_run), results.load_series(out)
    assert a.keys() == b.keys()
    for k in a:
        np.testing.assert_array_equal(a[k], b[k], err_msg=k)


def test_prepared_specimen_is_reused_and_checked(tmp_path):
    spec = tmp_path / "spec.h5"
    r = triax("prepare", TINY_SCENE, "-o", spec, "-q")
    assert r.returncode == 0, r.stderr
    with h5py.File(spec) as f:
        assert f.attrs["kind"] == b"specimen" or f.attrs["kind"] == "specimen"
    out = tmp_path / "from_spec.h5"
    r = triax("run", TINY_SCENE, "-o", out, "--specimen", spec, "-q")
    assert r.returncode == 0, r.stderr
    s = results.load_series(out)
    assert (s["stage"] == 0).sum() == 0 and s["eps1"][-1] >= 0.03
    # A scene whose preparation differs may not reuse it: the key is named.
    other = write(tmp_path, TINY_SCENE.read_text().replace("seed: 5", "seed: 6"))
    r = triax("run", other, "-o", tmp_path / "x.h5", "--specimen", spec)
    assert r.returncode == 2 and "seed=5" in r.stderr and "seed=6" in r.stderr
    # Every key that shapes stage 0 is checked, stage 0's damping and masses among them.
    for extra, named in (
        ("  local_damping: 0.3\n", "preparation.local_damping"),
        ("  density_scaling: 10\n", "preparation.density_scaling"),
        ("  settle_void_ratio_change: 1.0e-3\n", "preparation.settle_void_ratio_change"),
    ):
        other = write(tmp_path, TINY_SCENE.read_text().replace("preparation:\n", "preparation:\n" + extra))
        r = triax("run", other, "-o", tmp_path / "x.h5", "--specimen", spec)
        assert r.returncode == 2 and named in r.stderr, (extra, r.stderr)
        assert not (tmp_path / "x.h5").exists()
    # The loading's own damping is not the specimen's business.
    other = write(tmp_path, TINY_SCENE.read_text().replace("loading:\n", "loading:\n  local_damping: 0.3\n"))
    r = triax("run", other, "-o", tmp_path / "y.h5", "--specimen", spec, "-q")
    assert r.returncode == 0, r.stderr


def test_a_specimen_made_before_a_stage0_key_existed_serves_scenes_at_its_default(tmp_path):
    """A specimen file whose key lacks a stage-0 key (made by a solver before
    the key was added) was made at that key's default: a scene leaving the key
    at its default may load it, a scene setting it otherwise is refused with
    the key named, and a key the solver does not know is refused."""
    spec = tmp_path / "spec.h5"
    assert triax("prepare", TINY_SCENE, "-o", spec, "-q").returncode == 0
    with h5py.File(spec, "r+") as f:
        key = f.attrs["specimen_key"]
        key = key.decode() if isinstance(key, bytes) else key
        assert "walls.contact_stiffness=virtual_sphere\n" in key
        # as the solver writes it: a fixed-length string
        f.attrs["specimen_key"] = np.bytes_(key.replace("walls.contact_stiffness=virtual_sphere\n", ""))
    r = triax("run", TINY_SCENE, "-o", tmp_path / "old.h5", "--specimen", spec, "-q")
    assert r.returncode == 0, r.stderr
    flat = write(tmp_path, TINY_SCENE.read_text() + "walls: {contact_stiffness: flat}\n", "flat.yaml")
    r = triax("run", flat, "-o", tmp_path / "flat.h5", "--specimen", spec)
    assert r.returncode == 2 and "before walls.contact_stiffness existed" in r.stderr, r.stderr
    assert not (tmp_path / "flat.h5").exists()
    with h5py.File(spec, "r+") as f:
        f.attrs["specimen_key"] = np.bytes_(key + "material.colour=red\n")
    r = triax("run", TINY_SCENE, "-o", tmp_path / "unknown.h5", "--specimen", spec)
    assert r.returncode == 2 and "material.colour" in r.stderr, r.stderr


def test_flat_walls_are_read_with_the_linear_law_only(tmp_path):
    text = TINY_SCENE.read_text().replace("rolling_stiffness_coefficient: 0.7", "rolling_stiffness_coefficient: 0")
    text = text.replace("  rolling_limit_coefficient: 0.4\n", "")
    text = text.replace("material:\n", "material:\n  contact_law: hertz_mindlin\n")
    r = triax("check", write(tmp_path, text, "hertz_walls.yaml"))
    assert r.returncode == 0, r.stderr
    r = triax("check", write(tmp_path, text + "walls: {contact_stiffness: flat}\n", "hertz.yaml"))
    assert r.returncode != 0 and "walls.contact_stiffness" in r.stderr and "linear" in r.stderr, r.stderr


def test_a_run_ends_its_progress_with_strain_speed_and_time_left(tmp_path):
    import re

    r = triax("run", TINY_SCENE, "-o", tmp_path / "p.h5", "--threads", "1")
    assert r.returncode == 0, r.stderr
    last = [line for line in r.stderr.splitlines() if line.startswith("loading:")][-1]
    m = re.match(
        r"loading: eps1 +([\d.]+) % of (\d+) % \| +([\d.e+]+) steps/s \| +([\d.e+]+) particle-steps/s \| ETA (\S+)",
        last,
    )
    assert m, last
    assert float(m.group(1)) == pytest.approx(3.0) and m.group(2) == "3"
    assert float(m.group(3)) > 0 and float(m.group(4)) > float(m.group(3))  # many grains per step
    assert m.group(5) == "0s"


def test_a_preparation_shows_its_stress_its_settle_ratio_and_time_left(tmp_path):
    import re

    r = triax("prepare", TINY_SCENE, "-o", tmp_path / "s.h5", "--threads", "1")
    assert r.returncode == 0, r.stderr
    last = [line for line in r.stderr.splitlines() if " (mu_prep " in line][-1]
    m = re.search(
        r"t [\d.]+ of at most ([\d.e+]+) s \| e [\d.]+ \| sigma_z (\d+) % of sigma_c \| "
        r"Ek/Ee [\d.e+-]+ to ([\d.e+-]+) \| +[\d.e+]+ steps/s \| ETA (\S+)",
        last,
    )
    assert m, last
    assert float(m.group(1)) == 10 and 95 <= int(m.group(2)) <= 105 and float(m.group(3)) == 1e-2
    assert m.group(4) == "0s"


def test_a_resumed_run_may_change_only_keys_that_do_not_touch_its_state(tmp_path, tiny_run):
    """Kill a run that was to stop at 2 %, resume it with the target at 3 %:
    refused without --resume-changed (naming the key), refused for a key that
    shaped the state, and with the flag the run goes on to 3 % exactly as the
    uninterrupted 3 % run (bit for bit) and records what changed."""
    base = TINY_SCENE.read_text() + "  checkpoint_interval_s: 0.5\n"
    assert "target_strain: 0.03" in base
    first = write(tmp_path, base.replace("target_strain: 0.03", "target_strain: 0.02"), "first.yaml")
    longer = write(tmp_path, base, "longer.yaml")
    other = write(tmp_path, base.replace("friction_angle_deg: 18", "friction_angle_deg: 20"), "other.yaml")
    out = tmp_path / "run.h5"
    run_and_kill(first, out, threads=1, after_s=0.3)  # the 2 % run ends after about 0.6 s on a quiet machine
    checkpoint = tmp_path / "run.h5.checkpoint"
    assert checkpoint.exists() and not out.exists()

    r = triax("run", longer, "-o", out, "--threads", "1")
    assert r.returncode != 0 and len(r.stderr.strip().splitlines()) == 1, r.stderr
    assert "checkpoint of another scene (loading.target_strain: 0.02 -> 0.03)" in r.stderr
    assert "--resume-changed" in r.stderr
    r = triax("run", other, "-o", out, "--threads", "1", "--resume-changed")
    assert r.returncode != 0 and "cannot change material.friction_angle_deg (18 -> 20)" in r.stderr, r.stderr
    assert checkpoint.exists() and not out.exists()  # both refusals left everything as it was

    r = triax("run", longer, "-o", out, "--threads", "1", "--resume-changed")
    assert r.returncode == 0, r.stderr
    assert "resuming with scene changes at step" in r.stderr
    attrs = results.load_attrs(out)
    assert attrs["scene_changes"].startswith("at step ")
    assert attrs["scene_changes"].endswith(": loading.target_strain: 0.02 -> 0.03")
    assert attrs["scene_yaml"] == longer.read_text()
    assert results.check_contract(out) == []
    a, b = results.load_series(tiny_run), results.load_series(out)
    for k in a:
        np.testing.assert_array_equal(a[k], b[k], err_msg=k)


def test_loading_damping_applies_to_the_loading_only_and_shares_the_specimen(tmp_path):
    """loading.local_damping: the same preparation bit for bit (so runs that
    differ only in it share a specimen), a different loading, more damping
    dissipation for the larger alpha; equal to numerics.local_damping it
    changes nothing at all."""
    text = TINY_SCENE.read_text()
    plain = write(tmp_path, text, "plain.yaml")
    same = write(tmp_path, text.replace("  speed_m_s: 0.2\n", "  speed_m_s: 0.2\n  local_damping: 0.08\n"), "same.yaml")
    heavy = write(
        tmp_path, text.replace("  speed_m_s: 0.2\n", "  speed_m_s: 0.2\n  local_damping: 0.5\n"), "heavy.yaml"
    )
    runs = {}
    for name, scene in (("plain", plain), ("same", same), ("heavy", heavy)):
        r = triax("run", scene, "-o", tmp_path / f"{name}.h5", "-q", "--threads", "1")
        assert r.returncode == 0, r.stderr
        runs[name] = results.load_series(tmp_path / f"{name}.h5")
    for key in runs["plain"]:
        assert np.array_equal(runs["plain"][key], runs["same"][key]), key
    prep = runs["plain"]["stage"] < 2
    n_prep = int(prep.sum())
    assert n_prep >= 5 and np.array_equal(runs["heavy"]["stage"][:n_prep], runs["plain"]["stage"][prep])
    for key in ("void_ratio", "sigma3", "E_kin_trans", "D_damping"):
        assert np.array_equal(runs["plain"][key][prep], runs["heavy"][key][:n_prep]), key
    loading = lambda s: s["D_damping"][s["stage"] >= 2]  # noqa: E731
    gain_plain, gain_heavy = (loading(runs[n])[-1] - loading(runs[n])[0] for n in ("plain", "heavy"))
    assert gain_heavy > 3 * gain_plain > 0, (gain_heavy, gain_plain)
    assert not np.array_equal(runs["plain"]["sigma1"][~prep], runs["heavy"]["sigma1"][runs["heavy"]["stage"] >= 2])
    # One specimen serves both: prepared with the plain scene, loaded with the heavy one.
    spec = tmp_path / "spec.h5"
    assert triax("prepare", plain, "-o", spec, "-q").returncode == 0
    r = triax("run", heavy, "-o", tmp_path / "heavy_from_spec.h5", "--specimen", spec, "-q", "--threads", "1")
    assert r.returncode == 0, r.stderr
    from_spec = results.load_series(tmp_path / "heavy_from_spec.h5")
    assert np.array_equal(
        from_spec["sigma1"][from_spec["stage"] >= 2], runs["heavy"]["sigma1"][runs["heavy"]["stage"] >= 2]
    )


@pytest.mark.parametrize("args", [["frobnicate"], ["runn", "scene.yaml"]])
def test_an_unknown_subcommand_is_named_with_the_known_ones(args):
    r = triax(*args)
    assert r.returncode == 2
    assert f"unknown subcommand '{args[0]}'" in r.stderr and "run, prepare, check" in r.stderr
    assert len(r.stderr.strip().splitlines()) == 1
