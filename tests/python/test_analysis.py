"""Tests of triaxdem.analysis on synthetic curves with known answers.

Noise is drawn with fixed seeds; each tolerance is stated next to its assert
and is several times the noise-induced scatter but well below the effect the
test looks for.
"""

import numpy as np
import pytest

from triaxdem import analysis as A

SIGMA3 = 200e3  # Pa, constant confining pressure
D50 = 0.005  # m


def sigma1_for(phi_deg):
    """σ1 that mobilises friction angle φ at σ3 = SIGMA3."""
    s = np.sin(np.radians(phi_deg))
    return SIGMA3 * (1 + s) / (1 - s)


def phi_true(eps1, phi_peak=43.1, eps_peak=0.03, phi_cr=30.0):
    """Smooth friction curve: φcr at ε1 = 0, single peak φ_peak at eps_peak, back to φcr."""
    x = eps1 / eps_peak
    return phi_cr + (phi_peak - phi_cr) * x * np.exp(1 - x)


EPS1 = np.linspace(0.0, 0.30, 3001)  # 0.01 % strain per sample


# ----------------------------------------------------------------- friction


def test_mobilised_friction_angle_inverts_the_definition():
    phi = np.array([0.0, 10.0, 30.0, 43.1, 60.0])
    assert np.allclose(A.mobilised_friction_angle(sigma1_for(phi), SIGMA3), phi, atol=1e-9)
    # σ1 = 3σ3 is the textbook 30°
    assert A.mobilised_friction_angle(3 * SIGMA3, SIGMA3) == pytest.approx(30.0, abs=1e-12)


def noisy_phi(eps1, seed=1, sd=10e3):
    """φ from σ1 with Gaussian noise of sd Pa (10 kPa ≈ 1 % of σ1 at the peak)."""
    rng = np.random.default_rng(seed)
    return A.mobilised_friction_angle(sigma1_for(phi_true(eps1)) + rng.normal(0, sd, eps1.size), SIGMA3)


def test_peak_friction_is_robust_to_noise():
    phi = noisy_phi(EPS1)
    # the raw maximum is biased upwards by the noise (scatter ≈ 0.3°) ...
    assert phi.max() > 43.1 + 0.4
    # ... the smoothed peak is not: within 0.2° and 0.3 % strain of the truth
    phi_max, eps_peak = A.peak_friction(EPS1, phi)
    assert phi_max == pytest.approx(43.1, abs=0.2)
    assert eps_peak == pytest.approx(0.03, abs=0.003)


def test_peak_friction_noise_free_bias_is_tiny():
    phi_max, eps_peak = A.peak_friction(EPS1, phi_true(EPS1))
    assert phi_max == pytest.approx(43.1, abs=0.03)  # smoothing bias ≈ 0.015°
    assert eps_peak == pytest.approx(0.03, abs=2e-4)


def test_residual_friction_window_and_fallback():
    phi = noisy_phi(EPS1, seed=2)
    in_window = (EPS1 >= 0.25) & (EPS1 <= 0.30)
    expected = phi_true(EPS1[in_window]).mean()  # ≈ 30.06°
    assert A.residual_friction(EPS1, phi) == pytest.approx(expected, abs=0.08)

    short = EPS1 <= 0.20  # the run stops at 20 %: window becomes 17–20 %
    expected_short = phi_true(EPS1[short & (EPS1 >= 0.17)]).mean()  # ≈ 30.3°
    assert expected_short - expected > 0.15  # the two windows are distinguishable
    assert A.residual_friction(EPS1[short], phi[short]) == pytest.approx(expected_short, abs=0.08)


# ----------------------------------------------------------------- dilatancy


def epsv_piecewise(eps1):
    """εv (dilation positive): slope −tan 10° to 3 %, tan 40° to 10 %, then 0."""
    s1, s2 = -np.tan(np.radians(10)), np.tan(np.radians(40))
    return np.where(
        eps1 < 0.03, s1 * eps1, np.where(eps1 < 0.10, s1 * 0.03 + s2 * (eps1 - 0.03), s1 * 0.03 + s2 * 0.07)
    )


def test_dilatancy_and_contractancy_angles():
    rng = np.random.default_rng(3)
    epsv = epsv_piecewise(EPS1) + rng.normal(0, 2e-5, EPS1.size)  # slope scatter ≈ 0.1°
    psi_max, at_max = A.dilatancy_angle(EPS1, epsv)
    assert psi_max == pytest.approx(40.0, abs=0.5)
    assert 0.035 <= at_max <= 0.095  # inside the dilating segment
    psi_min, at_min = A.contractancy_angle(EPS1, epsv)
    assert psi_min == pytest.approx(-10.0, abs=0.5)
    assert 0.005 <= at_min <= 0.025
    x, psi = A.dilatancy_curve(EPS1, epsv)
    assert x.min() == pytest.approx(0.005) and x.max() == pytest.approx(0.295)  # full windows only
    assert np.abs(psi[x > 0.11]).max() < 1.0  # critical state: no volume change


# ----------------------------------------------------------------- stiffness

E_LOAD, E_UR = 67e6, 63e6  # Pa


def loading_with_loop(hysteresis=5e3):
    """ε1 0 → 0.5 % → 0.3 % → 0.5 % → 1 %: virgin slope E_LOAD to 0.7 % (then 30 MPa),
    an unload-reload loop whose tip-to-tip chord has slope E_UR and whose branches
    bulge by ±hysteresis Pa (symmetric, so the loop's mean slope is E_UR too)."""
    up = np.linspace(0, 0.005, 501)
    down = np.linspace(0.005, 0.003, 201)[1:]
    back = np.linspace(0.003, 0.005, 201)[1:]
    on = np.linspace(0.005, 0.010, 501)[1:]
    q_a = E_LOAD * 0.005

    def bump(e):
        s = (0.005 - e) / 0.002
        return hysteresis * 4 * s * (1 - s)

    q = np.concatenate(
        [
            E_LOAD * up,
            q_a - E_UR * (0.005 - down) + bump(down),
            q_a - E_UR * (0.005 - back) - bump(back),
            q_a + np.where(on <= 0.007, E_LOAD * (on - 0.005), E_LOAD * 0.002 + 30e6 * (on - 0.007)),
        ]
    )
    return np.concatenate([up, down, back, on]), SIGMA3 + q


def test_unload_reload_loop_detection():
    eps1, _ = loading_with_loop()
    i_a, i_b, i_c = A.unload_reload_loop(eps1)
    assert eps1[i_a] == pytest.approx(0.005)
    assert eps1[i_b] == pytest.approx(0.003)
    assert eps1[i_c] == pytest.approx(0.005) and i_c > i_b > i_a


def test_youngs_moduli_from_loading_and_unload_reload():
    eps1, sigma1 = loading_with_loop()
    assert A.youngs_modulus_loading(eps1, sigma1, SIGMA3) == pytest.approx(E_LOAD, rel=1e-9)
    secant = A.youngs_modulus_unload_reload(eps1, sigma1, SIGMA3, method="secant")
    assert secant == pytest.approx(E_UR, rel=1e-9)
    assert A.youngs_modulus_unload_reload(eps1, sigma1, SIGMA3) == pytest.approx(E_UR, rel=1e-6)

    rng = np.random.default_rng(4)
    noisy = sigma1 + rng.normal(0, 2e3, sigma1.size)  # 2 kPa against a 130 kPa loop
    assert A.youngs_modulus_loading(eps1, noisy, SIGMA3) == pytest.approx(E_LOAD, rel=0.01)
    assert A.youngs_modulus_unload_reload(eps1, noisy, SIGMA3) == pytest.approx(E_UR, rel=0.015)


def test_unload_reload_needs_a_loop():
    with pytest.raises(ValueError):
        A.youngs_modulus_unload_reload(EPS1, SIGMA3 + E_LOAD * EPS1, SIGMA3)


def test_poisson_ratio_from_volumetric_strain():
    nu = 0.25
    rng = np.random.default_rng(5)
    # elastic: εv (dilation +) = −(1 − 2ν)·ε1 up to 0.7 %, then dilation at slope 0.5
    epsv = np.where(EPS1 <= 0.007, -(1 - 2 * nu) * EPS1, -(1 - 2 * nu) * 0.007 + 0.5 * (EPS1 - 0.007))
    epsv = epsv + rng.normal(0, 1e-6, EPS1.size)
    assert A.poisson_ratio(EPS1, epsv) == pytest.approx(nu, abs=0.005)
    assert A.poisson_ratio(EPS1, -EPS1 * (1 - 2 * 0.4)) == pytest.approx(0.4, abs=1e-9)


# ----------------------------------------------------------------- void ratio and fabric


def simple_cubic(n=20, d=D50, radius=None):
    g = (np.arange(n) + 0.5) * d
    x, y, z = np.meshgrid(g, g, g, indexing="ij")
    pos = np.column_stack([x.ravel(), y.ravel(), z.ravel()])
    return pos, np.full(len(pos), d / 2 if radius is None else radius)


def test_void_ratio_map_of_simple_cubic_lattice():
    pos, rad = simple_cubic()  # touching spheres: solid fraction π/6
    u, v, e = A.void_ratio_map(pos, rad, [0, 0, 0], [0.1, 0.1, 0.1], D50)
    assert e.shape == (16, 16)  # (10 cm − 5·d50)/d50 + 1 cells each way
    assert np.allclose(u, 0.0125 + 0.005 * np.arange(16))
    assert np.allclose(v, u)
    e_exact = 6 / np.pi - 1  # 0.9099
    assert np.allclose(1 + e, 1 + e_exact, rtol=0.006)
    mean, std = A.void_ratio_map_stats(e)
    assert mean == pytest.approx(e_exact, abs=0.01)
    assert std < 0.005


def test_void_ratio_map_of_looser_lattice():
    pos, rad = simple_cubic(radius=0.4 * D50)  # solid fraction 4/3·π·0.4³ = 0.268
    e = A.void_ratio_map(pos, rad, [0, 0, 0], [0.1, 0.1, 0.1], D50)[2]
    e_exact = 1 / (4 / 3 * np.pi * 0.4**3) - 1  # 2.730
    assert np.allclose(1 + e, 1 + e_exact, rtol=0.01)


@pytest.mark.parametrize("axis_normal", [0, 1, 2])
def test_void_ratio_map_cuts_a_sphere_by_the_slab(axis_normal):
    """One sphere of radius 1.5·d50 at the centre: the slab of thickness t = d50 holds
    π(r²t − t³/12) of it; the cell with corner at 35 mm (index 7) contains that part."""
    r, t = 1.5 * D50, D50
    pos = np.array([[0.05, 0.05, 0.05]])
    u, v, e = A.void_ratio_map(pos, [r], [0, 0, 0], [0.1, 0.1, 0.1], D50, axis_normal=axis_normal)
    e_exact = 25 * D50**3 / (np.pi * (r * r * t - t**3 / 12)) - 1  # 2.673
    assert u[7] == pytest.approx(0.0475) and v[7] == pytest.approx(0.0475)
    assert 1 + e[7, 7] == pytest.approx(1 + e_exact, rel=0.005)
    assert np.isinf(e[0, 0])  # far from the sphere: no solid
    # a duplicate sphere overlaps completely and is counted once
    e2 = A.void_ratio_map(np.vstack([pos, pos]), [r, r], [0, 0, 0], [0.1, 0.1, 0.1], D50, axis_normal=axis_normal)[2]
    assert e2[7, 7] == pytest.approx(e[7, 7], rel=1e-12)
    assert A.void_ratio_map_stats(e)[0] == pytest.approx(np.mean(e[np.isfinite(e)]))


def test_force_network_keeps_body_contacts_in_the_mid_slice():
    snapshot = {
        "box_min": np.zeros(3),
        "box_max": np.full(3, 0.1),
        "position": np.array([[0.040, 0.050, 0.020], [0.045, 0.052, 0.030], [0.060, 0.090, 0.050]]),
        "contact_bodies": np.array([[0, 1], [1, 2], [0, -3], [2, 0]]),
        "contact_point": np.array(
            [[0.0425, 0.051, 0.025], [0.05, 0.071, 0.04], [0.04, 0.05, 0.0], [0.05, 0.045, 0.035]]
        ),
        "contact_normal_force": np.array([[3.0, 4.0, 0.0], [1.0, 0, 0], [9.0, 0, 0], [0, 0, 20.0]]),
        "contact_shear_force": np.array([[0.0, 0.0, 12.0], [0, 0, 0], [0, 0, 0], [0, 0, 0]]),
    }
    net = A.force_network(snapshot, slice_thickness=0.02)
    assert net.index.tolist() == [0, 3]  # (1, 2) lies outside, (0, wall) is a wall contact
    assert np.allclose(net.segments[0], [[0.040, 0.020], [0.045, 0.030]])  # (x, z) plane
    assert np.allclose(net.segments[1], [[0.060, 0.050], [0.040, 0.020]])
    assert np.allclose(net.force_normal, [5.0, 20.0])
    assert np.allclose(net.force_total, [13.0, 20.0])
    assert A.force_network(snapshot, slice_thickness=0.005).index.tolist() == [0]


def test_coordination_and_inertial_number():
    assert np.allclose(A.coordination_number([50, 30], 25), [4.0, 2.4])
    # 10 mm/s on each end of a 10 cm specimen: 0.2 /s
    inertial = A.inertial_number(0.2, D50, 2600.0, 200e3)
    assert inertial == pytest.approx(0.2 * 0.005 * np.sqrt(2600.0 / 200e3), rel=1e-12)
    assert inertial == pytest.approx(1.14e-4, rel=1e-2)


def test_energy_closure():
    w = np.linspace(0.0, 10.0, 11)
    parts = dict(
        E_el_normal=0.1 * w,
        E_el_shear=0.05 * w,
        E_el_roll=0.0 * w,
        E_kin_trans=0.01 * w,
        E_kin_rot=0.002 * w,
        D_plastic=0.788 * w,
        D_damping=0.05 * w,
    )
    series = dict(parts, W_boundary=w)
    assert np.allclose(A.energy_closure(series), 0.0, atol=1e-12)
    series["D_damping"] = 0.0 * w  # 5 % of the work unaccounted
    closure = A.energy_closure(series)
    assert closure[0] == 0.0
    assert np.allclose(closure[1:], 0.05)


def test_a_sample_exactly_half_a_window_away_is_inside():
    # Strains as a run writes them: sums of one increment, so x_j - x_i is
    # k x 0.1 only to the last bit. Every interior window of width 0.4 holds
    # exactly the five samples within +-0.2, whatever the rounding.
    x = np.cumsum(np.full(200, 0.1)) - 0.1
    lo, hi = A._window_bounds(x, 0.2)
    assert np.all((hi - lo)[2:-2] == 5)
    y = np.arange(200.0)
    np.testing.assert_allclose(A.moving_average(x, y, 0.4)[2:-2], y[2:-2], rtol=0, atol=1e-9)


def test_the_lateral_stray_is_against_sigma_c_after_half_a_percent():
    """summary's lateral stray: the worst |sigma2 or sigma3 - sigma_c| / sigma_c
    over the loading's rows past 0.5 % strain (not against the first loading
    row's stress, which the preparation leaves only within its tolerance)."""
    from triaxdem.summary import confining_pressure, lateral_stray

    s = {
        "stage": np.array([0, 2, 2, 2, 2]),
        "eps1": np.array([0.0, 0.0, 0.004, 0.006, 0.01]),
        "sigma2": np.array([1e5, 2.02e5, 2.03e5, 2.002e5, 1.999e5]),
        "sigma3": np.array([1e5, 2.02e5, 1.97e5, 1.997e5, 2.001e5]),
    }
    assert lateral_stray(s, 2e5) == pytest.approx(0.0015, rel=1e-9)
    assert lateral_stray({**s, "eps1": s["eps1"] / 10}, 2e5) is None  # never past 0.5 %
    assert confining_pressure({"scene_yaml": "test: {confining_pressure_Pa: 1.0e5}\n"}) == 1e5
    assert confining_pressure({"scene_yaml": "seed: 1\n"}) == 2e5  # the schema's default
