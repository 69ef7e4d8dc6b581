"""Issue 35's closing table: every case the issue lists, run against one
solver binary in a temporary folder, one line per case: the exit status and
the message (the solver's error line, else the last line it wrote to stderr)
and what was measured.

    .venv/bin/python bench/robustness_cases.py BIN [--quick | --long-only | --servo-only]

--quick leaves out the servo and stability cases (whole runs and
preparations, minutes on a loaded machine), --long-only runs just those,
--servo-only just the three whole runs. Nothing is written outside the
temporary folder but what a device case opens: /dev/null and /dev/full are
named as outputs only after the binary has refused a device node of the same
kind made in the folder (which needs root; else those two cases are skipped),
so a binary that would replace its output never gets a real device.
"""

from __future__ import annotations

import argparse
import os
import signal
import socket
import stat
import subprocess
import tempfile
import time
from pathlib import Path

import h5py
import numpy as np

from triaxdem import analysis, results, strict_yaml, summary
from triaxdem import scene as make_scene

REPO = Path(__file__).resolve().parents[1]
TINY = (REPO / "tests" / "data" / "tiny.yaml").read_text()
MIB = 1 << 20

# The small scene of tests/python/test_issue35_rest.py (the fast scale's
# specimen_size/cube_5cm at a given size and grading).
SMALL = """\
seed: 1
specimen: {{side_m: {side}, d_min_m: {d_min}, d_max_m: {d_max}, void_ratio: 0.53}}
preparation: {{density_scaling: 10, friction_search: false, friction_angle_deg: 0}}
loading: {{speed_m_s: 0.005, target_strain: 0.3, density_scaling: 997.0}}
numerics: {{local_damping: 0.08}}
walls: {{top_bottom_friction_deg: 0, lateral_friction_deg: 0}}
output: {{interval_strain: 0.001, snapshot_strains: []}}
material: {{contact_modulus_Pa: 3.0e8, stiffness_ratio: 0.3, friction_angle_deg: 18,
  rolling_stiffness_coefficient: 0.7, rolling_limit_coefficient: 0.4, density_kg_m3: 2600}}
"""


class Cases:
    def __init__(self, binary: str, work: Path):
        self.bin, self.work, self.n = binary, work, 0
        self.env = dict(os.environ, OMP_WAIT_POLICY="PASSIVE")

    def folder(self) -> Path:
        self.n += 1
        d = self.work / f"case{self.n:02d}"
        d.mkdir()
        return d

    def triax(self, *args, timeout=600):
        return subprocess.run(
            [self.bin, *map(str, args)], capture_output=True, text=True, env=self.env, timeout=timeout
        )

    def message(self, r) -> str:
        """The solver's error line (the first naming an error), else its last
        line on stderr but CLI11's hint after its own message."""
        lines = [x for x in r.stderr.splitlines() if x.strip() and x != "Run with --help for more information."]
        errors = [x for x in lines if "error" in x.lower()]
        return (errors or lines or ["(no message)"])[0 if errors else -1].replace(str(self.work), "TMP")

    def line(self, name: str, rc, msg: str, note: str = ""):
        msg = msg if len(msg) <= 400 else msg[:400] + f"... ({len(msg)} characters)"
        print(f"{name} | exit {rc} | {msg}{' | ' + note if note else ''}", flush=True)

    def show(self, name, r, d: Path | None = None, keep=(), note=""):
        """One line; `d`: also say what the case left in its folder beyond `keep`."""
        if d is not None:
            left = sorted(x.name for x in d.iterdir() if x.name not in keep)
            note = "left: " + (", ".join(left) if left else "nothing")
        self.line(name, r.returncode, self.message(r), note)

    def scene(self, d: Path, text: str, name="scene.yaml") -> Path:
        p = d / name
        p.write_text(text)
        return p

    # --- outputs ---------------------------------------------------------------------------------

    def device_refused(self, minor: int) -> bool:
        """The binary refuses a character device (1, minor) made in a folder."""
        d = self.folder()
        node = d / "node.h5"
        try:
            os.mknod(node, 0o666 | stat.S_IFCHR, os.makedev(1, minor))
        except PermissionError:
            return False
        r = self.triax("run", self.scene(d, TINY, "s.yaml"), "-o", node, "-q", timeout=120)
        return r.returncode == 2 and stat.S_ISCHR(node.lstat().st_mode)

    def outputs(self):
        for dev, minor in (("/dev/null", 3), ("/dev/full", 7)):
            if not self.device_refused(minor):
                self.line(f"-o {dev}", "-", "skipped: a device node in the folder was not refused (or no root)")
                continue
            d = self.folder()
            r = self.triax("run", self.scene(d, TINY), "-o", dev, "-q", timeout=120)
            ok = stat.S_ISCHR(os.lstat(dev).st_mode)
            self.show(f"-o {dev}", r, d, keep=("scene.yaml",))
            if not ok:
                self.line(f"-o {dev}", "-", "THE DEVICE WAS REPLACED")
        d = self.folder()
        os.mkfifo(d / "pipe.h5")
        r = self.triax("run", self.scene(d, TINY), "-o", d / "pipe.h5", "-q", timeout=120)
        self.show("-o pipe.h5 (an existing FIFO)", r, d, keep=("scene.yaml", "pipe.h5"))
        d = self.folder()
        s = d / "sock.h5"
        sk = socket.socket(socket.AF_UNIX)
        sk.bind(str(s))
        sk.close()
        r = self.triax("run", self.scene(d, TINY), "-o", s, "-q", timeout=120)
        self.show("-o sock.h5 (a socket)", r, d, keep=("scene.yaml", "sock.h5"))
        for side in ("r.h5.tmp", "r.xdmf", "r.h5.checkpoint", "r.xdmf.tmp"):
            d = self.folder()
            (d / side).mkdir()
            r = self.triax("run", self.scene(d, TINY), "-o", d / "r.h5", "-q", timeout=120)
            self.show(f"{side} a directory", r, d, keep=("scene.yaml", side))

    # --- scene size ------------------------------------------------------------------------------

    @staticmethod
    def padded(text: str, size: int) -> str:
        line = "#" + "x" * 98 + "\n"
        body = text + line * ((size - len(text)) // len(line))
        return body + "#" * (size - len(body) - 1) + "\n"

    def scene_size(self):
        for size in (64 * 1024 + 1, MIB):
            d = self.folder()
            text = self.padded(TINY, size)
            p = self.scene(d, text)
            for command in ("run", "prepare"):
                out = d / f"{command}.h5"
                r = self.triax(command, p, "-o", out, "-q", "--threads", "1")
                same = out.exists() and h5py.File(out)["/"].attrs["scene_yaml"].decode() == text
                self.line(f"a scene of {size} bytes, {command}", r.returncode, self.message(r),
                          f"scene_yaml round-trips: {'yes' if same else 'no'}")  # fmt: skip
        d = self.folder()
        r = self.triax("check", self.scene(d, self.padded(TINY, MIB + 1)))
        self.show(f"a scene of {MIB + 1} bytes, check", r)

    # --- keys given where they do not apply --------------------------------------------------------

    IGNORED = [
        "material: {poisson_ratio: 0.3}",
        "membranes: {links: false}",
        "membranes: {stiffness_ratio: 0.02}",
        "loading: {strain_rate_per_s: 0.2}",
        "loading: {control: strain_rate, speed_m_s: 0.1}",
        "preparation: {friction_angle_deg: 5}",
        "preparation: {friction_search: false, search_max_friction_deg: 30}",
        "preparation: {friction_search: false, void_ratio_tolerance: 0.01}",
        "material: {rolling_limit_coefficient: 0.4}",
        "loading: {unload_by_strain: 0.01}",
    ]

    def ignored_keys(self):
        for text in self.IGNORED:
            d = self.folder()
            r = self.triax("run", self.scene(d, text + "\n"), "-o", d / "r.h5", "-q")
            self.show(f"`{text}`, run", r, d, keep=("scene.yaml",))

    # --- other acceptances -----------------------------------------------------------------------

    def specimen(self) -> Path:
        d = self.folder()
        out = d / "spec.h5"
        r = self.triax("prepare", self.scene(d, TINY), "-o", out, "-q", "--threads", "1")
        assert r.returncode == 0, r.stderr
        return out

    def altered(self, spec: Path, name: str, alter):
        d = self.folder()
        bad = d / "bad.h5"
        bad.write_bytes(spec.read_bytes())
        with h5py.File(bad, "r+") as f:
            alter(f)
        r = self.triax("run", self.scene(d, TINY), "-o", d / "r.h5", "--specimen", bad, "-q")
        self.show(name, r, d, keep=("scene.yaml", "bad.h5"))

    @staticmethod
    def _replace(f, name, data):
        del f[name]
        f[name] = data

    def acceptances(self):
        d = self.folder()
        r = self.triax("contact-law", "-o", d / "f.h5", "--radius", "nan")
        self.show("contact-law --radius nan", r, d)
        d = self.folder()
        r = self.triax("run", self.scene(d, TINY), "-o", d / "r.h5", "-q", "--specimen", "")
        self.show("run --specimen ''", r, d, keep=("scene.yaml",))
        d = self.folder()
        r = self.triax("run", self.scene(d, TINY), "-o", d / "r.h5", "-q", "--threads", "0x1")
        self.show("run --threads 0x1", r, d, keep=("scene.yaml",))
        spec = self.specimen()

        def zero_quaternion(f):
            q = f["state/orientation"][:]
            q[7] = 0
            self._replace(f, "state/orientation", q)

        def grain_outside(f):
            p = f["state/position"][:]
            p[3, 0] = f["state/walls"][1, 0] + 0.05
            self._replace(f, "state/position", p)

        def radii_doubled(f):
            self._replace(f, "state/radius", 2 * f["state/radius"][:])

        self.altered(spec, "a specimen with a zero quaternion", zero_quaternion)
        self.altered(spec, "a specimen with a grain 5 cm outside its walls", grain_outside)
        self.altered(spec, "a specimen with every radius doubled", radii_doubled)

    # --- causes --------------------------------------------------------------------------------------

    def causes(self):
        d = self.folder()
        text = TINY.replace("  friction_angle_deg: 0\n  friction_search: false", "  friction_search: true")
        text = text.replace("void_ratio: 0.53", "void_ratio: 3.0")
        r = self.triax("run", self.scene(d, text), "-o", d / "r.h5", "-q", "--threads", "1")
        self.show("specimen.void_ratio: 3 (search on)", r, d, keep=("scene.yaml",))
        d = self.folder()
        text = TINY.replace("  target_strain: 0.03\n", "  target_strain: 0.03\n  density_scaling: 1.0e8\n")
        r = self.triax("run", self.scene(d, text), "-o", d / "r.h5", "-q", "--threads", "1")
        first = [x for x in r.stderr.splitlines() if x.strip()][:1]
        self.line("loading.density_scaling: 1e8", r.returncode, self.message(r),
                  "first line: " + (first[0] if first else "(none)"))  # fmt: skip
        d = self.folder()
        r = self.triax("check", self.scene(d, "seed: " + "[" * 100000 + "]" * 100000 + "\n"))
        self.show("100,000 nested lists", r)
        d = self.folder()
        r = self.triax("run", self.scene(d, TINY), "-o", d / ("x" * 5000 + ".h5"), "-q")
        self.show("a 5,000-character -o", r, d, keep=("scene.yaml",))
        self.sighup()
        self.yaml_merge()

    def sighup(self):
        d = self.folder()
        p = self.scene(d, TINY + "  checkpoint_interval_s: 0.5\n")
        whole = d / "whole.h5"
        self.triax("run", p, "-o", whole, "--threads", "1", "-q")
        out = d / "resumed.h5"
        proc = subprocess.Popen([self.bin, "run", str(p), "-o", str(out), "--threads", "1", "-q"],
                                stderr=subprocess.PIPE, text=True, env=self.env)  # fmt: skip
        checkpoint = Path(str(out) + ".checkpoint")
        deadline = time.monotonic() + 120
        while not checkpoint.exists() and proc.poll() is None and time.monotonic() < deadline:
            time.sleep(0.01)
        proc.send_signal(signal.SIGHUP)
        _, err = proc.communicate(timeout=120)
        lines = [x for x in err.splitlines() if x.strip()]
        r = self.triax("run", p, "-o", out, "--threads", "1", "-q")
        same = "no result"
        if r.returncode == 0:
            with h5py.File(whole) as a, h5py.File(out) as b:
                same = all(np.array_equal(a["series"][k][:], b["series"][k][:]) for k in a["series"])
                same = "series bit for bit" if same else "series DIFFER"
        last = lines[-1].replace(str(self.work), "TMP") if lines else "(no message)"
        self.line("SIGHUP after the first checkpoint", proc.returncode, last,
                  f"resumed: exit {r.returncode}, {same}")  # fmt: skip

    def yaml_merge(self):
        d = self.folder()
        text = "seed: 1\nmaterial:\n  <<: {friction_angle_deg: 10}\n"
        p = self.scene(d, text)
        try:
            read = f"reads {strict_yaml.load(text)}"
        except Exception as e:  # noqa: BLE001 - the reader's refusal is the result
            read = f"refuses: {str(e).splitlines()[0]}"
        self.show("YAML `<<` merge key, check", self.triax("check", p), note=f"the workflow's reader {read}")

    # --- servo and stability ---------------------------------------------------------------------

    def whole_run(self, name: str, text: str, sigma_c: float, prepare_only=False):
        d = self.folder()
        out = d / "r.h5"
        r = self.triax("prepare" if prepare_only else "run", self.scene(d, text), "-o", out, "-q", "--threads", "1",
                       timeout=3600)  # fmt: skip
        if r.returncode != 0:
            self.show(name, r)
            return
        s = results.load_series(out)
        w, e = np.asarray(s["W_boundary"], float), analysis.energy_total(s)
        scale = np.maximum(np.abs(w), e)
        closure = np.where(scale > 0, (w - e) / np.where(scale > 0, scale, 1.0), 0.0)
        if prepare_only:
            with h5py.File(out) as f:
                e0 = f["driver"].attrs["prepared_void_ratio_interior"]
        else:
            v = summary.scalars(out)
            e0 = v["e0_interior"]
        note = f"worst ledger closure {closure[np.argmax(np.abs(closure))]:+.2e}, interior e0 {e0:.4f}"
        if not prepare_only:
            stray = summary.lateral_stray(s, sigma_c)
            note += f", lateral stray {100 * stray:.2f} % of sigma_c after 0.5 %, phi_max {v['phi_max_deg']:.2f} deg"
        self.line(name, r.returncode, self.message(r), note)

    def servo_and_stability(self, servo_only=False):
        if not servo_only:
            self.whole_run("monodisperse 2.5 mm in a 12.5 mm cube, prepare at the default step",
                           SMALL.format(side=0.0125, d_min=0.0025, d_max=0.0025), 2e5, prepare_only=True)  # fmt: skip
        for study, case, scale, prepare_only in (
            ("mean_grain_size", "d50_10mm", "fast", True),
            ("grain_range", "narrow", "fast", True),
            ("contact_modulus", "Ec_0p03GPa", "fast", True),
            ("mean_grain_size", "d50_10mm", "paper", True),
            ("specimen_size", "cube_5cm", "fast", False),
            ("mean_grain_size", "d50_10mm", "fast", False),
            ("wall_roughness", "rough", "smoke", False),
        ):
            if servo_only and prepare_only:
                continue
            text = make_scene.scene_text(study, case, scale)
            what = "prepare" if prepare_only else "run"
            # PyYAML reads 2.0e5 (no exponent sign) as text
            sigma_c = float(make_scene.compose(study, case, scale).get("test", {}).get("confining_pressure_Pa", 2e5))
            self.whole_run(f"{scale} {study}/{case}, {what}", text, sigma_c, prepare_only)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("binary")
    part = ap.add_mutually_exclusive_group()
    part.add_argument("--quick", action="store_true", help="leave out the servo and stability cases")
    part.add_argument("--long-only", action="store_true", help="the servo and stability cases only")
    part.add_argument("--servo-only", action="store_true", help="the servo cases only (three whole runs)")
    a = ap.parse_args()
    binary = str(Path(a.binary).resolve())
    with tempfile.TemporaryDirectory(prefix="robustness_cases.") as tmp:
        c = Cases(binary, Path(tmp))
        print(f"# {binary}: case | exit status | message | what was measured or left behind")
        if not (a.long_only or a.servo_only):
            c.outputs()
            c.scene_size()
            c.ignored_keys()
            c.acceptances()
            c.causes()
        if not a.quick:
            c.servo_and_stability(servo_only=a.servo_only)


if __name__ == "__main__":
    main()
