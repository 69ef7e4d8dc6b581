"""Robustness of the `triax` inputs and outputs (issue 17): scenes that must be
refused, outputs that would destroy an input or cannot be written, state files
altered by hand, runs that go unstable without an overlap, and the workflow's
YAML reader."""

import re
import shutil
import time
from pathlib import Path

import h5py
import numpy as np
import pytest

from cli_helpers import REPO, TINY_SCENE, triax
from triaxdem import strict_yaml


def write(tmp_path, text, name="scene.yaml"):
    p = tmp_path / name
    p.write_text(text)
    return p


def one_error_line(r, code=2):
    """The single `triax: error:` line of a failed command."""
    assert r.returncode == code, (r.returncode, r.stderr)
    lines = [x for x in r.stderr.splitlines() if x.strip()]
    assert len(lines) == 1, r.stderr
    assert lines[0].startswith("triax: error: "), r.stderr
    return lines[0]


# --- scenes that used to be accepted -------------------------------------------------------------


def test_a_directory_is_not_a_scene(tmp_path):
    d = tmp_path / "d"
    d.mkdir()
    msg = one_error_line(triax("check", d))
    assert f"{d}: is a directory" in msg


@pytest.mark.parametrize("text", ["", "# nothing but comments\n\n", "~\n"])
def test_an_empty_scene_is_refused_and_runs_nothing(tmp_path, text):
    p = write(tmp_path, text)
    assert "the scene is empty" in one_error_line(triax("check", p))
    out = tmp_path / "out.h5"
    assert "the scene is empty" in one_error_line(triax("run", p, "-o", out, "-q"))
    assert sorted(x.name for x in tmp_path.iterdir()) == ["scene.yaml"]


def test_an_empty_mapping_is_a_scene_of_defaults(tmp_path):
    r = triax("check", write(tmp_path, "{}\n"))
    assert r.returncode == 0 and "ok" in r.stdout, r.stderr


@pytest.mark.parametrize(
    "text, line, key",
    [
        ("seed: 1\nseed: 2\n", 2, "seed"),
        ("material:\n  friction_angle_deg: 10\n  friction_angle_deg: 20\n", 3, "material.friction_angle_deg"),
        ("material:\n  friction_angle_deg: 10\nmaterial:\n  density_kg_m3: 2000\n", 3, "material"),
    ],
)
def test_duplicate_keys_are_refused_naming_file_line_key(tmp_path, text, line, key):
    p = write(tmp_path, text)
    msg = one_error_line(triax("check", p))
    assert f"{p}:{line}: key '{key}': duplicate key" in msg, msg


def test_a_second_document_is_refused(tmp_path):
    p = write(tmp_path, "seed: 1\n---\nseed: 2\n")
    assert f"{p}:2: a second YAML document" in one_error_line(triax("check", p))  # the '---' line


@pytest.mark.parametrize("text", [",", ", a", "# comment\n  ,\n"])
def test_a_stray_comma_is_malformed_not_a_hang(tmp_path, text):
    # yaml-cpp's LoadAll never returned on these (found by fuzz_scene).
    p = write(tmp_path, text)
    r = triax("check", p, timeout=20)
    assert "malformed YAML: the parser cannot get past" in one_error_line(r)


def test_a_specimen_beyond_the_grain_cap_is_refused_before_the_run(tmp_path):
    # Some 1e9 grains: `check` said ok and `run` died of std::bad_alloc after 11 s.
    p = write(tmp_path, "specimen:\n  side_m: 1.0\n  d_min_m: 0.0005\n  d_max_m: 0.0010\n")
    msg = one_error_line(triax("check", p))
    assert re.search(rf"{re.escape(str(p))}:2: key 'specimen.side_m': about 2.66e\+09 grains \(5.33e\+03 GB", msg), msg
    for key in ("specimen.d_min_m", "specimen.d_max_m", "specimen.void_ratio"):
        assert key in msg
    t0 = time.monotonic()
    one_error_line(triax("run", p, "-o", tmp_path / "out.h5"))
    assert time.monotonic() - t0 < 5


@pytest.mark.parametrize(
    "text, words",
    [
        ("seed: 4294967296\n", "value 4294967296 is outside the allowed range [0, 4294967295]"),
        ("seed: 1\n[a, b]: 2\n", ":2: key '(root)': a key must be a plain word, not a list"),
        ("material:\n  contact_modulus_Pa: 1.0e5\n", "contact too soft for the confining pressure"),
        (
            "material: {rolling_stiffness_coefficient: 0.7, twisting_limit_coefficient: 0.4}\n",
            "key 'material.twisting_limit_coefficient': is read only with material.twisting: separate",
        ),
    ],
)
def test_messages_name_the_problem(tmp_path, text, words):
    msg = one_error_line(triax("check", write(tmp_path, text)))
    assert words in msg, msg


def test_an_unterminated_quote_gives_one_short_line(tmp_path):
    text = 'material:\n  friction_angle_deg: "30\n' + "".join(f"k{i}: a value on its own line\n" for i in range(30))
    msg = one_error_line(triax("check", write(tmp_path, text)))
    assert len(msg) < 250, msg


# --- outputs that would destroy an input, or cannot be written ----------------------------------


def test_output_that_is_its_own_xdmf_or_the_scene_is_refused(tmp_path):
    scene = tmp_path / "s.yaml"
    shutil.copy(TINY_SCENE, scene)
    before = scene.read_text()
    msg = one_error_line(triax("run", scene, "-o", tmp_path / "r.xdmf", "-q"))
    assert "XDMF" in msg and "replace the result" in msg, msg
    msg = one_error_line(triax("run", scene, "-o", scene, "-q"))
    assert "is the scene file" in msg, msg
    (tmp_path / "link.yaml").hardlink_to(scene)
    msg = one_error_line(triax("run", tmp_path / "link.yaml", "-o", scene, "-q"))
    assert "is the scene file" in msg, msg
    assert scene.read_text() == before
    assert sorted(x.name for x in tmp_path.iterdir()) == ["link.yaml", "s.yaml"]


@pytest.mark.parametrize("where", ["missing_dir", "a_directory", "empty", "unwritable"])
def test_unwritable_output_fails_before_the_run(tmp_path, where):
    out = {
        "missing_dir": tmp_path / "no" / "r.h5",
        "a_directory": tmp_path,
        "empty": "",
        "unwritable": "/proc/triax_test.h5",
    }[where]
    r = triax("run", TINY_SCENE, "-o", out)
    msg = one_error_line(r)
    assert "grains, dt" not in r.stderr  # no simulation started
    assert {
        "missing_dir": "does not exist",
        "a_directory": "names a directory",
        "empty": "output path is empty",
        "unwritable": "cannot write",
    }[where] in msg, msg


@pytest.mark.parametrize("args", [["--threads", "5000"], ["--threads", "-1"]])
def test_thread_counts_beyond_the_cap_are_refused(tmp_path, args):
    r = triax("run", TINY_SCENE, "-o", tmp_path / "r.h5", *args)
    assert r.returncode == 2 and "--threads" in r.stderr, r.stderr
    assert not (tmp_path / "r.h5").exists()


def test_contact_law_radius_out_of_range_is_refused(tmp_path):
    r = triax("contact-law", "-o", tmp_path / "f.h5", "--radius", "1e300")
    assert r.returncode == 2 and "--radius" in r.stderr, r.stderr
    assert not (tmp_path / "f.h5").exists()


# --- state files altered by hand ----------------------------------------------------------------


@pytest.fixture(scope="module")
def specimen(tmp_path_factory):
    d = tmp_path_factory.mktemp("specimen")
    out = d / "tiny_spec.h5"
    r = triax("prepare", TINY_SCENE, "-o", out, "--threads", "1", "-q")
    assert r.returncode == 0, r.stderr
    return out


def _replace(f, name, data):
    del f[name]
    f[name] = data


def _half_pairs(f):
    _replace(f, "state/pair_bodies", f["state/pair_bodies"][: len(f["state/pair_bodies"]) // 2])


def _one_wall(f):
    _replace(f, "state/walls", f["state/walls"][:1])


def _ten_positions(f):
    _replace(f, "state/position", f["state/position"][:10])


def _huge_index(f):
    ab = f["state/pair_bodies"][:]
    ab[0, 1] = 10**9
    _replace(f, "state/pair_bodies", ab)


def _swapped_pair(f):
    ab = f["state/pair_bodies"][:]
    ab[0] = ab[0, ::-1]
    _replace(f, "state/pair_bodies", ab)


def _wall_seven(f):
    ab = f["state/wall_contact_bodies"][:]
    ab[0, 1] = 7
    _replace(f, "state/wall_contact_bodies", ab)


def _nan_velocity(f):
    v = f["state/velocity"][:]
    v[3, 1] = np.nan
    _replace(f, "state/velocity", v)


def _nan_feed_forward(f):
    v = f["state/wall_servo_feed_forward"][:]
    v[2] = np.nan
    _replace(f, "state/wall_servo_feed_forward", v)


def _short_series(f):
    _replace(f, "series/time", f["series/time"][:-1])


def _repeated_order(f):
    v = f["state/sphere_order"][:]
    v[1] = v[0]
    _replace(f, "state/sphere_order", v)


def _snapshot_box(f):
    if "0" in f["snapshots"]:
        f["snapshots/0"].attrs["box_min"] = [0.0]
    else:
        f["state"].attrs["ledger"] = [0.0]


@pytest.mark.parametrize(
    "alter, dataset, words",
    [
        (_half_pairs, "/state/pair_bodies", "rows, expected"),
        (_one_wall, "/state/walls", "1 rows, expected 6"),
        (_ten_positions, "/state/position", "10 rows, expected"),
        (_huge_index, "/state/pair_bodies", "a body index outside"),
        (_swapped_pair, "/state/pair_bodies", "the first body must be the smaller"),
        (_wall_seven, "/state/wall_contact_bodies", "wall index outside 0..5"),
        (_nan_velocity, "/state/velocity", "non-finite value"),
        (_nan_feed_forward, "/state/wall_servo_feed_forward", "non-finite value"),
        (_repeated_order, "/state/sphere_order", "out of range or repeated"),
        (_short_series, "/series/", "rows, expected"),
        (_snapshot_box, "", "values, expected"),
    ],
)
def test_altered_specimens_are_refused_naming_file_and_dataset(tmp_path, specimen, alter, dataset, words):
    bad = tmp_path / "bad.h5"
    shutil.copy(specimen, bad)
    with h5py.File(bad, "r+") as f:
        alter(f)
    msg = one_error_line(triax("run", TINY_SCENE, "-o", tmp_path / "r.h5", "--specimen", bad, "-q"))
    assert f"{bad}: {dataset}" in msg and words in msg, msg


def test_files_number_the_bodies_as_built_whatever_the_solver_order(tmp_path, specimen):
    """The solver steps the bodies in their spatial order (sphere_order, a
    permutation that is not the identity), but the specimen and the result
    list them as the generator built them: the snapshot's radii are the
    specimen's row for row, most grains barely moved from their row's place,
    and the contacts are listed by their ends in that numbering."""
    with h5py.File(specimen) as f:
        order = f["state/sphere_order"][:, 0]
        radius, position = f["state/radius"][:], f["state/position"][:]
    assert sorted(order) == list(range(len(order))) and (order != np.arange(len(order))).any()
    out = tmp_path / "r.h5"
    r = triax("run", TINY_SCENE, "-o", out, "--specimen", specimen, "-q")
    assert r.returncode == 0, r.stderr
    with h5py.File(out) as f:
        s = f["snapshots/0"]
        np.testing.assert_array_equal(s["radius"][:], radius)
        moved = np.linalg.norm(s["position"][:] - position, axis=1)
        assert np.median(moved) < 0.01 * radius.min()
        ab = s["contact_bodies"][:]
    pairs = ab[ab[:, 1] >= 0]
    assert len(pairs) > 100 and (pairs[:, 0] < pairs[:, 1]).all()
    assert (np.diff(pairs[:, 0] * len(radius) + pairs[:, 1]) > 0).all()


def test_a_result_file_is_not_a_specimen(tmp_path, specimen):
    res = tmp_path / "res.h5"
    with h5py.File(res, "w") as f:  # what a result file has at the root, no `kind`
        f.attrs["status"] = "complete"
        f.create_group("series")
    msg = one_error_line(triax("run", TINY_SCENE, "-o", tmp_path / "r.h5", "--specimen", res, "-q"))
    assert "not a prepared specimen" in msg and "result file" in msg, msg


def test_an_empty_checkpoint_says_to_use_no_resume(tmp_path):
    out = tmp_path / "r.h5"
    (tmp_path / "r.h5.checkpoint").write_bytes(b"")
    msg = one_error_line(triax("run", TINY_SCENE, "-o", out, "-q"))
    assert "r.h5.checkpoint: the file is empty" in msg and "--no-resume" in msg, msg


# --- runs that go unstable without an overlap ---------------------------------------------------


def test_energy_instability_stops_the_run(tmp_path):
    # Ended `complete` with E_kin_rot < 0 in 67 of 72 rows and a 1.1e-2 ledger error.
    text = TINY_SCENE.read_text() + "numerics:\n  coordination_bound: 1\n  time_step_safety_factor: 2.0\n"
    out = tmp_path / "r.h5"
    r = triax("run", write(tmp_path, text), "-o", out, "-q", "--threads", "1")
    msg = one_error_line(r, code=3)
    assert re.search(r"unstable at step \d+ \(row \d+ of /series\)", msg), msg
    assert "kinetic energy is negative" in msg or "ledger does not close" in msg, msg
    for key in ("numerics.time_step_safety_factor", "numerics.coordination_bound", "numerics.time_step_s"):
        assert key in msg, msg
    assert not out.exists()


def test_quasi_static_warning(tmp_path):
    text = TINY_SCENE.read_text().replace("speed_m_s: 0.2", "speed_m_s: 3.0")
    out = tmp_path / "r.h5"
    r = triax("run", write(tmp_path, text), "-o", out, "-q", "--threads", "1")
    assert r.returncode == 0, r.stderr
    warning = [x for x in r.stderr.splitlines() if x.startswith("triax: warning: not quasi-static")]
    assert len(warning) == 1, r.stderr
    with h5py.File(out) as f:
        w = f.attrs["quasi_static_warning"]
        assert "E_kin/E_el reached" in (w.decode() if isinstance(w, bytes) else w)
    r = triax("run", TINY_SCENE, "-o", tmp_path / "slow.h5", "-q", "--threads", "1")
    assert r.returncode == 0 and "warning" not in r.stderr, r.stderr
    with h5py.File(tmp_path / "slow.h5") as f:
        assert "quasi_static_warning" not in f.attrs


# --- the workflow's YAML -----------------------------------------------------------------------


def test_strict_yaml_refuses_duplicate_keys(tmp_path):
    assert strict_yaml.load("a: 1\nb: {c: 2}\n") == {"a": 1, "b": {"c": 2}}
    for text in ("a: 1\na: 2\n", "m:\n  x: 1\nm:\n  y: 2\n", "m:\n  x: 1\n  x: 3\n"):
        with pytest.raises(strict_yaml.DuplicateKeyError, match="duplicate key"):
            strict_yaml.load(text)
    p = write(tmp_path, "cases:\n  a: {}\ncases:\n  b: {}\n", "study.yaml")
    with pytest.raises(strict_yaml.DuplicateKeyError, match=r"study\.yaml.*line 3"):
        strict_yaml.load_file(p)


def test_make_scene_refuses_duplicate_keys(tmp_path):
    from triaxdem import scene as make_scene

    p = write(tmp_path, "material:\n  friction_angle_deg: 10\nmaterial:\n  density_kg_m3: 2000\n", "set.yaml")
    with pytest.raises(strict_yaml.DuplicateKeyError):
        make_scene._read(p)


# --- issue 35: outputs that are not regular files ------------------------------------------------


def _fifo(p):
    import os

    os.mkfifo(p)


@pytest.mark.parametrize(
    "side, make, kind",
    [
        ("r.h5", _fifo, "a FIFO"),
        ("r.h5", lambda p: p.symlink_to("/dev/null"), "a symbolic link"),
        ("r.xdmf", lambda p: p.mkdir(), "a directory"),
        ("r.h5.tmp", lambda p: p.mkdir(), "a directory"),
        ("r.h5.checkpoint", lambda p: p.mkdir(), "a directory"),
        ("r.h5.checkpoint.tmp", _fifo, "a FIFO"),
        ("r.xdmf.tmp", lambda p: p.mkdir(), "a directory"),
        ("r.h5.search", _fifo, "a FIFO"),
        ("r.h5.search-best.tmp", lambda p: p.symlink_to(p.parent / "victim"), "a symbolic link"),
        ("r.h5.search-trial", lambda p: p.mkdir(), "a directory"),
    ],
)
def test_a_path_of_the_run_that_is_not_a_regular_file_is_refused_before_it(tmp_path, side, make, kind):
    (tmp_path / "victim").write_text("not the run's")
    make(tmp_path / side)
    r = triax("run", TINY_SCENE, "-o", tmp_path / "r.h5", "-q", timeout=120)  # a FIFO opened would block
    msg = one_error_line(r)
    assert f"{tmp_path / side}: " in msg and f"exists and is {kind}" in msg, msg
    assert "regular files only" in msg, msg
    assert sorted(x.name for x in tmp_path.iterdir()) == sorted({"victim", side})
    assert (tmp_path / "victim").read_text() == "not the run's"


def _device(p, minor):
    """A character device node at p (1, minor: 3 null, 7 full), as root only: the
    test never names a real /dev file, so a solver that wrote to its output
    would replace the node in the test's folder, not the machine's device."""
    import os
    import stat

    try:
        os.mknod(p, 0o666 | stat.S_IFCHR, os.makedev(1, minor))
    except PermissionError:
        pytest.skip("making a device node needs root")


def _socket(p):
    import socket

    s = socket.socket(socket.AF_UNIX)
    s.bind(str(p))
    s.close()


@pytest.mark.parametrize(
    "make, kind",
    [
        (lambda p: _device(p, 3), "a character device"),  # as /dev/null
        (lambda p: _device(p, 7), "a character device"),  # as /dev/full
        (_socket, "a socket"),
    ],
)
@pytest.mark.parametrize(
    "command", [["run", TINY_SCENE, "-q"], ["prepare", TINY_SCENE, "-q"], ["contact-law"], ["shapes"]]
)
def test_a_device_or_socket_is_never_an_output(tmp_path, make, kind, command):
    out = tmp_path / "out.h5"
    make(out)
    r = triax(*command, "-o", out, timeout=120)
    assert r.returncode == 2, r.stderr
    assert f"{out}: the output exists and is {kind}" in r.stderr, r.stderr
    assert r.stdout == "", r.stdout  # `shapes` prints nothing before the refusal
    assert [x.name for x in tmp_path.iterdir()] == ["out.h5"]
    assert not out.is_file()


# --- issue 35: a scene of the largest size allowed round-trips -----------------------------------

MIB = 1 << 20


def _scene_of_size(text, size):
    """`text` padded with comment lines to exactly `size` bytes."""
    line = "#" + "x" * 98 + "\n"
    body = text + line * ((size - len(text)) // len(line))
    return body + "#" * (size - len(body) - 1) + "\n"


def _run_and_signal(scene, out, sig):
    """`triax run` on one thread, sent `sig` once its first periodic checkpoint
    (the scene's checkpoint_interval_s) is on disk: the run is then past its
    set-up, signal handlers included, whatever the machine's load (a fixed
    delay raced the parse of a 1 MiB scene on a loaded machine); (exit status,
    stderr)."""
    import subprocess

    from cli_helpers import triax_bin, triax_env

    proc = subprocess.Popen(
        [triax_bin(), "run", str(scene), "-o", str(out), "--threads", "1", "-q"],
        stderr=subprocess.PIPE,
        text=True,
        env=triax_env(),
    )
    checkpoint = Path(str(out) + ".checkpoint")
    deadline = time.monotonic() + 120
    while not checkpoint.exists() and proc.poll() is None and time.monotonic() < deadline:
        time.sleep(0.01)
    assert proc.poll() is None, "the run ended before its first checkpoint: the test scene is too short"
    proc.send_signal(sig)
    _, err = proc.communicate(timeout=120)
    return proc.returncode, err


def test_a_scene_of_one_mib_goes_whole_into_results_and_checkpoints(tmp_path):
    import signal

    text = _scene_of_size(TINY_SCENE.read_text() + "  checkpoint_interval_s: 0.2\n", MIB)
    scene = write(tmp_path, text)
    assert scene.stat().st_size == MIB
    out = tmp_path / "r.h5"
    returncode, err = _run_and_signal(scene, out, signal.SIGTERM)
    assert returncode == 143, err
    with h5py.File(tmp_path / "r.h5.checkpoint") as f:
        assert f.attrs["scene_yaml"].decode() == text
    r = triax("run", scene, "-o", out, "--threads", "1", "-q")
    assert r.returncode == 0 and "resuming from" in r.stderr, r.stderr
    with h5py.File(out) as f:
        assert f.attrs["scene_yaml"].decode() == text
    spec = tmp_path / "spec.h5"
    r = triax("prepare", scene, "-o", spec, "-q")
    assert r.returncode == 0, r.stderr
    with h5py.File(spec) as f:
        assert f.attrs["scene_yaml"].decode() == text
    r = triax("run", scene, "-o", tmp_path / "from_spec.h5", "--specimen", spec, "-q")
    assert r.returncode == 0, r.stderr
    big = write(tmp_path, _scene_of_size(TINY_SCENE.read_text(), MIB + 1), "big.yaml")
    assert "too large for a scene file (at most 1 MiB)" in one_error_line(triax("check", big))


# --- issue 35: a key given where it does not apply -----------------------------------------------


@pytest.mark.parametrize(
    "text, key, mode",
    [
        ("material: {poisson_ratio: 0.3}\n", "material.poisson_ratio", "material.contact_law: linear"),
        ("membranes: {links: false}\n", "membranes.links", "walls.lateral: rigid"),
        ("membranes: {stiffness_ratio: 0.02}\n", "membranes.stiffness_ratio", "walls.lateral: rigid"),
        ("loading: {strain_rate_per_s: 0.2}\n", "loading.strain_rate_per_s", "loading.control: platen_speed"),
        ("loading: {control: strain_rate, speed_m_s: 0.1}\n", "loading.speed_m_s", "loading.control: strain_rate"),
        ("preparation: {friction_angle_deg: 5}\n", "preparation.friction_angle_deg",
         "preparation.friction_search: true"),
        ("preparation: {friction_search: false, search_max_friction_deg: 30}\n",
         "preparation.search_max_friction_deg", "preparation.friction_search: false"),
        ("preparation: {friction_search: false, void_ratio_tolerance: 0.01}\n", "preparation.void_ratio_tolerance",
         "preparation.friction_search: false"),
        ("material: {rolling_limit_coefficient: 0.4}\n", "material.rolling_limit_coefficient",
         "material.rolling_stiffness_coefficient: 0"),
        ("loading: {unload_by_strain: 0.01}\n", "loading.unload_by_strain", "loading.unload_at_strain: 0"),
    ],
)  # fmt: skip
def test_a_key_given_where_it_does_not_apply_is_refused(tmp_path, text, key, mode):
    p = write(tmp_path, text)
    for args in (["check", p], ["run", p, "-o", tmp_path / "r.h5", "-q"]):
        msg = one_error_line(triax(*args))
        assert f"key '{key}': applies only with " in msg and f"the scene has {mode}" in msg, msg
    assert sorted(x.name for x in tmp_path.iterdir()) == ["scene.yaml"]


def test_each_key_says_when_it_applies_in_the_schema():
    import json

    table = triax("schema").stdout
    assert "| applies when |" in table.splitlines()[0]
    assert "| `material.poisson_ratio` |" in table and "`material.contact_law: hertz_mindlin`" in table
    keys = {k["path"]: k for k in json.loads(triax("schema", "--json").stdout)}
    assert keys["membranes.links"]["applies_when"] == "walls.lateral: membranes"
    assert keys["seed"]["applies_when"] == ""
    for path in ("loading.speed_m_s", "loading.strain_rate_per_s", "preparation.friction_angle_deg",
                 "preparation.search_max_friction_deg", "preparation.void_ratio_tolerance",
                 "material.rolling_limit_coefficient", "loading.unload_by_strain"):  # fmt: skip
        assert keys[path]["applies_when"], path


def test_the_workflow_composes_no_key_its_scene_does_not_read(tmp_path):
    """Every scene the workflow composes, at every scale, passes `triax check`
    (the base sets give preparation.friction_angle_deg: 0 to scales that search)."""
    from triaxdem import scene as make_scene
    from triaxdem.strict_yaml import load

    n = 0
    for study in sorted((REPO / "studies").glob("*.yaml")):
        if study.stem == "base_sets":
            continue
        for case in load(study.read_text()).get("cases") or {}:
            for scale in ("smoke", "fast", "paper", "exact"):
                p = tmp_path / f"{study.stem}-{case}-{scale}.yaml"
                p.write_text(make_scene.scene_text(study.stem, case, scale))
                n += 1
    assert n > 150
    for p in sorted(tmp_path.iterdir()):
        r = triax("check", p)
        assert r.returncode == 0, r.stderr


def test_a_scene_composed_before_the_keys_were_dropped_keeps_its_run():
    import yaml

    from triaxdem import scene as make_scene

    now = make_scene.compose("void_ratio", "loose", "fast")
    assert "friction_angle_deg" not in now["preparation"]  # 60 deg, which the search never read
    old = make_scene.scene_text("void_ratio", "loose", "fast").replace(
        "preparation:\n", "preparation:\n  friction_angle_deg: 60\n", 1
    )
    assert yaml.safe_load(old)["preparation"]["friction_angle_deg"] == 60
    assert make_scene.only_keys_that_do_not_apply_dropped(old, "void_ratio", "loose", "fast")
    other = old.replace("void_ratio: 0.79", "void_ratio: 0.8")
    assert not make_scene.only_keys_that_do_not_apply_dropped(other, "void_ratio", "loose", "fast")
    # At smoke the search is off and the 60 deg are read: kept.
    assert make_scene.compose("void_ratio", "loose", "smoke")["preparation"]["friction_angle_deg"] == 60


# --- issue 35: other acceptances -------------------------------------------------------------------


@pytest.mark.parametrize("radius", ["nan", "inf", "-inf", "1e300", "0", "2e-3x"])
def test_contact_law_takes_a_finite_radius_in_range_only(tmp_path, radius):
    r = triax("contact-law", "-o", tmp_path / "f.h5", "--radius", radius)
    assert r.returncode == 2 and "--radius" in r.stderr, r.stderr
    assert list(tmp_path.iterdir()) == []


@pytest.mark.parametrize("threads", ["0x1", "1e0", "+1", "1.0", " 1", ""])
def test_threads_are_decimal_digits(tmp_path, threads):
    r = triax("run", TINY_SCENE, "-o", tmp_path / "r.h5", "-q", "--threads", threads)
    assert r.returncode == 2 and "--threads" in r.stderr, r.stderr
    assert "grains, dt" not in r.stderr and list(tmp_path.iterdir()) == []
    r = triax("openmp", "--threads", threads)
    assert r.returncode == 2 and "--threads" in r.stderr, r.stderr


@pytest.mark.parametrize(
    "args",
    [
        ["run", TINY_SCENE, "-o", "OUT", "-q", "--specimen", ""],
        ["check", TINY_SCENE, "--estimate", "--specimen", ""],
        ["contact-law", "-o", "OUT", "--scene", ""],
        ["shapes", "-o", ""],
    ],
)
def test_an_empty_path_is_refused_not_taken_as_absent(tmp_path, args):
    r = triax(*[tmp_path / "r.h5" if a == "OUT" else a for a in args])
    assert r.returncode == 2 and "the path is empty" in r.stderr, r.stderr
    assert r.stdout == "" and list(tmp_path.iterdir()) == []


def _zero_quaternion(f):
    q = f["state/orientation"][:]
    q[7] = 0
    _replace(f, "state/orientation", q)


def _grain_outside(f):
    p = f["state/position"][:]
    p[3, 0] = f["state/walls"][1, 0] + 0.05  # 5 cm beyond the x max wall
    _replace(f, "state/position", p)


def _radii_doubled(f):
    _replace(f, "state/radius", 2 * f["state/radius"][:])


@pytest.mark.parametrize(
    "alter, words",
    [
        (_zero_quaternion, "/state/orientation: row 7 (sphere 7): the quaternion is zero and cannot be normalised"),
        (_grain_outside, "sphere 3 at ("),
        (_radii_doubled, "beyond numerics.max_overlap_fraction"),
    ],
)
def test_a_specimen_whose_bodies_cannot_be_is_refused_naming_the_body(tmp_path, specimen, alter, words):
    bad = tmp_path / "bad.h5"
    shutil.copy(specimen, bad)
    with h5py.File(bad, "r+") as f:
        alter(f)
    r = triax("run", TINY_SCENE, "-o", tmp_path / "r.h5", "--specimen", bad, "-q")
    msg = one_error_line(r)  # exit 2: the file, not the time step
    assert f"{bad}: " in msg and words in msg, msg
    if alter is _grain_outside:
        assert "is outside the walls: its centre is 0.05" in msg and "beyond the x max wall" in msg, msg
    assert "time step" not in msg, msg


def test_sighup_checkpoints_as_sigterm_and_the_run_resumes_bit_for_bit(tmp_path):
    import signal

    from triaxdem import results

    text = TINY_SCENE.read_text() + "  checkpoint_interval_s: 0.5\n"
    p = write(tmp_path, text)
    whole = tmp_path / "whole.h5"
    assert triax("run", p, "-o", whole, "--threads", "1", "-q").returncode == 0
    out = tmp_path / "resumed.h5"
    returncode, err = _run_and_signal(p, out, signal.SIGHUP)
    assert returncode == 129, err  # 128 + SIGHUP, after the checkpoint
    assert "checkpoint written" in err and (tmp_path / "resumed.h5.checkpoint").exists()
    r = triax("run", p, "-o", out, "--threads", "1")
    assert r.returncode == 0 and "resuming from" in r.stderr, r.stderr
    a, b = results.load_series(whole), results.load_series(out)
    assert a.keys() == b.keys()
    for k in a:
        np.testing.assert_array_equal(a[k], b[k], err_msg=k)


@pytest.mark.parametrize(
    "text, line",
    [
        ("seed: " + "[" * 100000 + "]" * 100000 + "\n", 1),
        ("seed: 1\nmaterial: " + "[" * 70 + "]" * 70 + "\n", 2),
        ("".join(" " * i + f"k{i}:\n" for i in range(80)), 65),
        ("a:\n" + "".join(" " * i + "-\n" for i in range(1, 80)), 65),
    ],
)
def test_deep_nesting_is_refused_in_one_short_line(tmp_path, text, line):
    msg = one_error_line(triax("check", write(tmp_path, text)))
    assert f"scene.yaml:{line}: the YAML nests deeper than 64 levels" in msg and len(msg) < 300, msg


def test_an_over_long_output_path_is_refused_in_one_short_line(tmp_path):
    long_name = tmp_path / ("x" * 5000 + ".h5")
    msg = one_error_line(triax("run", TINY_SCENE, "-o", long_name, "-q"))
    assert "characters long" in msg and len(msg) < 300, msg
    msg = one_error_line(triax("run", TINY_SCENE, "-o", tmp_path / ("y" * 250 + ".h5"), "-q"))  # .search-trial.tmp
    assert "-o: the output path (with .search-trial.tmp)" in msg and len(msg) < 300, msg
    msg = one_error_line(triax("check", tmp_path / ("z" * 300 + ".yaml")))
    assert "the scene path" in msg and len(msg) < 300, msg


def test_an_inertial_number_above_the_quasi_static_bound_is_warned_before_the_run_and_named(tmp_path):
    # Masses x 1e8: I = 19 at the start; it failed as "the time step is too large", no word on I.
    heavy = "  target_strain: 0.03\n  density_scaling: 1.0e8\n"
    text = TINY_SCENE.read_text().replace("  target_strain: 0.03\n", heavy)
    r = triax("run", write(tmp_path, text), "-o", tmp_path / "r.h5", "-q", "--threads", "1")
    lines = [x for x in r.stderr.splitlines() if x.strip()]
    assert lines[0].startswith("triax: warning: inertial number 19 is above 1e-02, the quasi-static bound"), r.stderr
    if r.returncode != 0:
        assert r.returncode == 3 and "the loading is not quasi-static: inertial number" in lines[-1], r.stderr
        assert "time step is too large" not in r.stderr, r.stderr
    r = triax("run", TINY_SCENE, "-o", tmp_path / "slow.h5", "-q", "--threads", "1")
    assert r.returncode == 0 and "warning" not in r.stderr, r.stderr


def test_a_checkpoint_with_a_grain_outside_its_walls_is_refused_naming_it(tmp_path):
    import signal
    import subprocess

    from cli_helpers import triax_bin, triax_env

    p = write(tmp_path, TINY_SCENE.read_text() + "  checkpoint_interval_s: 0.2\n")
    out = tmp_path / "r.h5"
    proc = subprocess.Popen(
        [triax_bin(), "run", str(p), "-o", str(out), "--threads", "1", "-q"], stderr=subprocess.PIPE, env=triax_env()
    )
    time.sleep(0.8)
    proc.send_signal(signal.SIGTERM)
    proc.communicate(timeout=120)
    assert proc.returncode == 143
    checkpoint = tmp_path / "r.h5.checkpoint"
    with h5py.File(checkpoint, "r+") as f:
        _grain_outside(f)
    msg = one_error_line(triax("run", p, "-o", out, "-q"))
    assert f"{checkpoint}: sphere 3 at (" in msg and "is outside the walls" in msg, msg
