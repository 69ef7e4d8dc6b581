"""Figure 1's data come from the solver's own contact law: `triax
contact-law` drives one contact of two 2.5 mm spheres (set SM) and the
curves must show the law's stiffnesses and caps (paper eqs. 1-6)."""

import subprocess

import h5py
import numpy as np
import pytest

from cli_helpers import REPO, triax

EC, NU_C, MU_DEG, BETA, ETA, R = 3.0e8, 0.3, 18.0, 0.7, 0.4, 0.0025


@pytest.fixture(scope="module")
def curves(tmp_path_factory):
    out = tmp_path_factory.mktemp("law") / "law.h5"
    r = triax("contact-law", "-o", out)
    assert r.returncode == 0, r.stderr
    with h5py.File(out) as f:
        return {g: {k: np.asarray(f[g][k]) for k in f[g]} for g in ("normal", "tangential", "rolling")} | {
            "attrs": dict(f.attrs)
        }


def test_normal_force_is_linear_elastic_without_tension(curves):
    kn = EC * 2 * R * R / (R + R)
    u, f = curves["normal"]["overlap"], curves["normal"]["force"]
    touching = u > 0
    assert np.allclose(f[touching], kn * u[touching], rtol=1e-12)  # loading and unloading on one line
    assert np.all(f[~touching] == 0)  # no tension
    assert curves["attrs"]["normal_stiffness_N_m"] == pytest.approx(kn)


def test_tangential_force_is_elastic_then_capped_and_unloads_elastically(curves):
    ks = NU_C * EC * R
    fn = curves["attrs"]["normal_stiffness_N_m"] * curves["attrs"]["overlap_of_shear_paths_m"]
    cap = fn * np.tan(np.radians(MU_DEG))
    x, f = curves["tangential"]["displacement"], curves["tangential"]["force"]
    assert np.abs(f).max() == pytest.approx(cap, rel=1e-12)
    elastic = np.abs(x) < 0.9 * cap / ks
    first = elastic & (np.arange(len(x)) < len(x) // 6)
    assert np.allclose(f[first], ks * x[first], rtol=1e-9)
    # After the reversal at +x_max the force falls at slope Ks from +cap.
    i_rev = int(np.argmax(x))
    dx, df = x[i_rev + 1] - x[i_rev], f[i_rev + 1] - f[i_rev]
    assert df / dx == pytest.approx(ks, rel=1e-9)
    assert f.min() == pytest.approx(-cap, rel=1e-12)  # slides the other way at the opposite cap


def test_rolling_moment_is_elastic_then_capped(curves):
    kr = BETA * NU_C * EC * R * R * R
    fn = curves["attrs"]["normal_stiffness_N_m"] * curves["attrs"]["overlap_of_shear_paths_m"]
    cap = ETA * R * fn  # eta (Ra + Rb)/2 |Fn|
    t, m = curves["rolling"]["rotation"], curves["rolling"]["moment"]
    assert curves["attrs"]["rolling_stiffness_Nm_rad"] == pytest.approx(kr)
    assert np.abs(m).max() == pytest.approx(cap, rel=1e-12)
    assert m[1] / t[1] == pytest.approx(kr, rel=1e-9)
    i_rev = int(np.argmax(t))
    assert (m[i_rev + 1] - m[i_rev]) / (t[i_rev + 1] - t[i_rev]) == pytest.approx(kr, rel=1e-9)


def test_figure_one_script_draws_png_and_pdf(tmp_path):
    law = tmp_path / "law.h5"
    assert triax("contact-law", "-o", law).returncode == 0
    png = tmp_path / "fig01_contact_law.png"
    r = subprocess.run(
        [str(REPO / ".venv/bin/python"), str(REPO / "figures/fig01_contact_law.py"), str(law), "-o", str(png)],
        capture_output=True,
        text=True,
    )
    assert r.returncode == 0, r.stderr
    assert png.stat().st_size > 10_000 and png.with_suffix(".pdf").stat().st_size > 5_000
