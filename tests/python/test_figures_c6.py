"""The six-sphere-cluster figures (figs 2-13, figures/fig02_*.py .. fig13_*.py)
drawn from the smoke results: every script writes a PNG and a PDF, works
with a case missing (or none at all), and plots the data of the result files
(checked against the HDF5 series and snapshots through triaxdem.results and
triaxdem.analysis, not through the scripts' own helpers where avoidable)."""

import importlib.util
import sys
from functools import cache

import matplotlib
import numpy as np
import pytest
import yaml

matplotlib.use("Agg")
import matplotlib.pyplot as plt
from matplotlib.collections import LineCollection, QuadMesh
from matplotlib.quiver import Quiver

from cli_helpers import REPO
from triaxdem import analysis, results

FIGURES = REPO / "figures"
SCRIPTS = [
    "fig02_void_ratio",
    "fig03_contact_modulus",
    "fig04_loading_speed",
    "fig05_void_ratio_maps",
    "fig06_force_network",
    "fig07_coordination",
    "fig08_fluctuations",
    "fig09_energies",
    "fig10_energy_rates",
    "fig11_elastic_energy_rate",
    "fig12_kinetic_energy",
    "fig13_damping",
]


@cache
def script(name):
    spec = importlib.util.spec_from_file_location(name, FIGURES / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def smoke_inputs(smoke, name):
    """What the workflow passes a script at the smoke scale: the smoke cases of
    every study that lists the figure under `figures:`."""
    out = []
    for path in sorted((REPO / "studies").glob("*.yaml")):
        study = yaml.safe_load(path.read_text())
        if path.stem != "base_sets" and name[:5] in study.get("figures", []):
            out += [smoke / path.stem / case / "result.h5" for case in study["smoke"]]
    return out


def loading(path):
    """The loading rows as the figures draw them: YADE's logarithmic strains
    (figures/style.py loading_rows, the scorecard's measure)."""
    return analysis.with_logarithmic_strains(results.load_loading(path))


def by_gid(fig, gid):
    """The artist of a figure with this gid (exactly one)."""
    found = fig.findobj(lambda a: a.get_gid() == gid)
    assert len(found) == 1, (gid, found)
    return found[0]


def legend_texts(fig):
    return [t.get_text() for ax in fig.axes if ax.get_legend() for t in ax.get_legend().get_texts()]


def all_texts(fig):
    return [t.get_text() for t in fig.findobj(matplotlib.text.Text)]


@pytest.fixture(scope="module")
def smoke(smoke_outputs):
    return smoke_outputs


@pytest.fixture
def close_figures():
    yield
    plt.close("all")


# ------------------------------------------------------------------ every script


@pytest.mark.parametrize("name", SCRIPTS)
def test_main_writes_png_and_pdf_from_the_smoke_results(name, smoke, tmp_path, close_figures):
    paths = smoke_inputs(smoke, name)
    assert paths and all(p.exists() for p in paths), paths
    assert script(name).__doc__.startswith(f"Figure {int(name[3:5])}:")
    png = tmp_path / f"{name}.png"
    script(name).main(["-o", str(png), *map(str, paths)])
    assert png.stat().st_size > 5_000
    assert png.with_suffix(".pdf").stat().st_size > 1_000


@pytest.mark.parametrize("name", SCRIPTS)
def test_no_result_at_all_still_gives_a_figure(name, close_figures):
    fig = script(name).make_figure([])
    assert any("not run" in t or "no run" in t for t in all_texts(fig)), all_texts(fig)


# ------------------------------------------------------------------ the data plotted


def test_fig02_curves_are_the_loading_stage_and_the_missing_loose_case_is_marked(smoke, close_figures):
    dense = smoke / "void_ratio" / "dense" / "result.h5"
    fig = script("fig02_void_ratio").make_figure([str(dense)])
    s = loading(dense)
    line = by_gid(fig, "sigma1:dense")
    np.testing.assert_allclose(line.get_xdata(), 100 * s["eps1"])
    np.testing.assert_allclose(line.get_ydata(), s["sigma1"] / 1e6)
    np.testing.assert_allclose(by_gid(fig, "epsv:dense").get_ydata(), 100 * s["epsv"])
    # the paper's peak: phi_max = 43.1 deg at the stated eps1 = 3 %, as sigma_1 at sigma_3 = 200 kPa
    peak = by_gid(fig, "ref_peak:dense")
    sin = np.sin(np.radians(43.1))
    np.testing.assert_allclose(np.asarray(peak.get_xdata(), float), [3.0])
    np.testing.assert_allclose(np.asarray(peak.get_ydata(), float), [0.2 * (1 + sin) / (1 - sin)], rtol=1e-9)
    np.testing.assert_allclose(by_gid(fig, "ref_phi_cr:dense").get_ydata(), [0.6, 0.6], rtol=1e-9)
    assert any(t.startswith("(a) $e_0$ = 0.79") and "not run at this scale" in t for t in legend_texts(fig))
    assert not fig.findobj(lambda a: a.get_gid() == "sigma1:loose")


def test_fig02_with_both_cases_draws_both(smoke, tmp_path, close_figures):
    dense = smoke / "void_ratio" / "dense" / "result.h5"
    paths = []
    for case in ("dense", "loose"):  # the smoke runs only dense: stand it in for loose too
        (tmp_path / "void_ratio" / case).mkdir(parents=True)
        (tmp_path / "void_ratio" / case / "result.h5").symlink_to(dense)
        paths.append(str(tmp_path / "void_ratio" / case / "result.h5"))
    fig = script("fig02_void_ratio").make_figure(paths)
    for case in ("dense", "loose"):
        by_gid(fig, f"sigma1:{case}")
    assert not any("not run" in t for t in legend_texts(fig))


def test_fig03_cycle_curve_and_its_slopes(smoke, close_figures):
    cycle = smoke / "unload_reload" / "cycle" / "result.h5"
    ec = smoke / "contact_modulus" / "Ec_0p03GPa" / "result.h5"
    fig = script("fig03_contact_modulus").make_figure([str(cycle), str(ec)])
    s = loading(cycle)
    np.testing.assert_allclose(by_gid(fig, "sigma1:cycle").get_ydata(), s["sigma1"] / 1e6)
    assert s["eps1"].max() <= 0.0071 and np.any(np.diff(s["eps1"]) < 0)  # the panel holds the unload branch
    s3 = 0.5 * (s["sigma2"] + s["sigma3"])
    for gid, modulus in (
        ("slope:loading", analysis.youngs_modulus_loading(s["eps1"], s["sigma1"], s3)),
        ("slope:unload_reload", analysis.youngs_modulus_unload_reload(s["eps1"], s["sigma1"], s3)),
    ):
        x, y = by_gid(fig, gid).get_data()
        slope = (y[1] - y[0]) / (x[1] - x[0])  # MPa per % strain
        np.testing.assert_allclose(slope, modulus / 1e6 / 100, rtol=1e-9)
    np.testing.assert_allclose(by_gid(fig, "sigma1:Ec_0p03GPa").get_ydata(), loading(ec)["sigma1"] / 1e6)
    missing = [t for t in legend_texts(fig) if "not run" in t]
    assert [t[:3] for t in missing] == ["(a)", "(b)"], missing


def test_fig03_without_the_cycle_marks_panel_a(smoke, close_figures):
    ec = smoke / "contact_modulus" / "Ec_0p03GPa" / "result.h5"
    fig = script("fig03_contact_modulus").make_figure([str(ec)])
    assert "no run of this case at this scale" in [t.get_text() for t in fig.axes[0].texts]
    by_gid(fig, "sigma1:Ec_0p03GPa")


def test_fig04_sigma1_of_the_loading_stage(smoke, close_figures):
    path = smoke / "loading_speed" / "v100mm_s" / "result.h5"
    fig = script("fig04_loading_speed").make_figure([str(path)])
    s = loading(path)
    line = by_gid(fig, "sigma1:v100mm_s")
    np.testing.assert_allclose(line.get_xdata(), 100 * s["eps1"])
    np.testing.assert_allclose(line.get_ydata(), s["sigma1"] / 1e6)


def test_fig05_maps_and_their_statistics(smoke, close_figures):
    path = smoke / "void_ratio" / "dense" / "result.h5"
    fig = script("fig05_void_ratio_maps").make_figure([str(path)])
    spec = yaml.safe_load(results.load_attrs(path)["scene_yaml"])["specimen"]
    d50 = 0.5 * (spec["d_min_m"] + spec["d_max_m"])
    snaps = results.list_snapshots(path)
    means, stds = [], []
    for k, _ in snaps:
        snap = results.load_snapshot(path, k)
        u, v, e = analysis.void_ratio_map(snap["position"], snap["radius"], snap["box_min"], snap["box_max"], d50)
        mean, std = analysis.void_ratio_map_stats(e)
        means.append(mean)
        stds.append(std)
        mesh = by_gid(fig, f"map:dense:{k}")  # every smoke snapshot (0, 5, 10 %) is one of the map strains
        assert isinstance(mesh, QuadMesh)
        np.testing.assert_allclose(np.ma.filled(mesh.get_array(), np.nan).ravel(), e.T.ravel())
    np.testing.assert_allclose(by_gid(fig, "mean:dense").get_xdata(), [100 * e for _, e in snaps])
    np.testing.assert_allclose(by_gid(fig, "mean:dense").get_ydata(), means)
    np.testing.assert_allclose(by_gid(fig, "std:dense").get_ydata(), stds)
    texts = all_texts(fig)
    assert texts.count("no run at\nthis scale") == 6  # the loose row
    assert texts.count("no snapshot\nat this strain") == 3  # 15, 20, 25 %: the smoke stops at 10 %


def test_fig06_red_segments_are_the_contacts_of_20_N_or_more(smoke, close_figures):
    path = smoke / "void_ratio" / "dense" / "result.h5"
    fig = script("fig06_force_network").make_figure([str(path)])
    drawn = 0
    for k, _ in results.list_snapshots(path):
        red = fig.findobj(lambda a, k=k: a.get_gid() == f"strong:dense:{k}")
        if not red:
            continue
        drawn += 1
        net = analysis.force_network(results.load_snapshot(path, k), slice_thickness=0.02)
        strong = net.force_normal >= 20.0
        assert isinstance(red[0], LineCollection)
        assert len(red[0].get_segments()) == int(strong.sum())
        np.testing.assert_allclose(
            np.array(red[0].get_segments()).reshape(-1, 2, 2), 1e3 * net.segments[strong].reshape(-1, 2, 2)
        )
        total = sum(len(by_gid(fig, f"{c}:dense:{k}").get_segments()) for c in ("weak", "medium", "strong"))
        assert total == int((net.force_normal > 0).sum())
    assert drawn == 2  # 5 % and, for 25 %, the last smoke snapshot (10 %)


def test_fig07_coordination_series(smoke, close_figures):
    path = smoke / "void_ratio" / "dense" / "result.h5"
    fig = script("fig07_coordination").make_figure([str(path)])
    s = loading(path)
    np.testing.assert_allclose(by_gid(fig, "coordination:dense").get_ydata(), s["coordination"])
    np.testing.assert_allclose(np.asarray(by_gid(fig, "ref_start:dense").get_ydata(), float), [8.5])
    assert any(t.startswith("(b)") and "not run" in t for t in legend_texts(fig))


def test_fig08_arrows_are_the_fluctuations_of_the_mid_section(smoke, close_figures):
    path = smoke / "void_ratio" / "dense" / "result.h5"
    fig = script("fig08_fluctuations").make_figure([str(path)])
    k, eps = results.list_snapshots(path)[-1]  # the smoke stops before 25 %
    snap = results.load_snapshot(path, k)
    spec = yaml.safe_load(results.load_attrs(path)["scene_yaml"])["specimen"]
    d50 = 0.5 * (spec["d_min_m"] + spec["d_max_m"])
    mid = 0.5 * (snap["box_min"][1] + snap["box_max"][1])
    sel = np.abs(snap["position"][:, 1] - mid) <= 0.5 * d50
    q = by_gid(fig, f"fluctuation:dense:{k}")
    assert isinstance(q, Quiver) and 0 < sel.sum() < sel.size
    np.testing.assert_allclose(q.U, 1e6 * snap["displacement_fluctuation"][sel, 0])
    np.testing.assert_allclose(q.V, 1e6 * snap["displacement_fluctuation"][sel, 2])
    np.testing.assert_allclose(q.get_offsets(), 1e3 * snap["position"][sel][:, [0, 2]])


def test_fig09_energies_start_at_zero_and_are_the_series_increments(smoke, close_figures):
    path = smoke / "void_ratio" / "dense" / "result.h5"
    fig = script("fig09_energies").make_figure([str(path)])
    s = loading(path)
    for key, name in (("Dp", "D_plastic"), ("En", "E_el_normal"), ("Es", "E_el_shear"), ("Dn", "D_damping")):
        for row in (0, 1):
            line = by_gid(fig, f"{key}:dense:{row}")
            np.testing.assert_allclose(line.get_xdata(), 100 * s["eps1"])
            np.testing.assert_allclose(line.get_ydata(), s[name] - s[name][0], atol=1e-15)
    total = by_gid(fig, "E:dense:0").get_ydata()
    assert total[0] == 0 and total[-1] > 0
    work = s["W_boundary"] - s["W_boundary"][0]
    np.testing.assert_allclose(total[-1], work[-1], rtol=1e-2)  # E closes on the boundary work
    assert sum("no run of this case" in t for t in all_texts(fig)) == 2  # (B-I) and (B-II): loose not run


def test_rate_is_the_exact_slope_of_a_quadratic():
    c6_panels = script("c6_panels")
    x = np.linspace(0, 0.1, 101)
    r = c6_panels.rate(x, 3 * x**2 + 2 * x, window=0.01)
    inner = (x >= 0.005 + 1e-12) & (x <= 0.095 - 1e-12)
    np.testing.assert_allclose(r[inner], 6 * x[inner] + 2, rtol=1e-9)
    assert np.isnan(c6_panels.rate(np.zeros(5), np.arange(5.0))).all()


def test_fig10_rates_integrate_to_the_energy_gained(smoke, close_figures):
    path = smoke / "void_ratio" / "dense" / "result.h5"
    fig = script("fig10_energy_rates").make_figure([str(path)])
    s = loading(path)
    x = s["eps1"]
    gained = {
        "E": analysis.energy_total(s),
        "Dp": s["D_plastic"],
        "Ee": s["E_el_normal"] + s["E_el_shear"] + s["E_el_roll"],
    }
    for key, series in gained.items():
        rate = by_gid(fig, f"rate_{key}:dense").get_ydata()
        assert np.isfinite(rate).all()
        # a centred slope loses a little at the two ends only: the integral is the gain to a few %
        np.testing.assert_allclose(
            np.trapezoid(rate, x), series[-1] - series[0], rtol=0.05, atol=0.02 * abs(series[-1] - series[0])
        )
    assert "no run of this case at this scale" in [t.get_text() for t in fig.axes[1].texts]


def test_fig11_is_the_elastic_rate_against_epsv(smoke, close_figures):
    path = smoke / "void_ratio" / "dense" / "result.h5"
    fig11 = script("fig11_elastic_energy_rate").make_figure([str(path)])
    fig10 = script("fig10_energy_rates").make_figure([str(path)])
    line = by_gid(fig11, "rate_Ee:dense")
    np.testing.assert_allclose(line.get_xdata(), 100 * loading(path)["epsv"])
    np.testing.assert_allclose(line.get_ydata(), by_gid(fig10, "rate_Ee:dense").get_ydata())


def test_fig12_kinetic_energies(smoke, close_figures):
    path = smoke / "void_ratio" / "dense" / "result.h5"
    fig = script("fig12_kinetic_energy").make_figure([str(path)])
    s = loading(path)
    np.testing.assert_allclose(by_gid(fig, "Ek_rot:dense").get_ydata(), s["E_kin_rot"])
    np.testing.assert_allclose(by_gid(fig, "Ek_trans:dense").get_ydata(), s["E_kin_trans"])


def test_fig13_damping_dissipation_from_the_start_of_loading(smoke, close_figures):
    path = smoke / "damping" / "a0p50" / "result.h5"
    fig = script("fig13_damping").make_figure([str(path)])
    s = loading(path)
    line = by_gid(fig, "Dn:a0p50")
    np.testing.assert_allclose(line.get_ydata(), s["D_damping"] - s["D_damping"][0])
    assert line.get_ydata()[0] == 0
    missing = [t[:3] for t in legend_texts(fig) if "not run" in t]
    assert missing == ["(a)", "(b)", "(c)", "(d)"], missing


def test_command_line_as_the_workflow_calls_it(smoke, tmp_path):
    """python figures/figNN_x.py -o OUT.png RESULT.h5 ... from the repository (rule paper_figure)."""
    import subprocess

    png = tmp_path / "fig07_coordination.png"
    r = subprocess.run(
        [
            sys.executable,
            "figures/fig07_coordination.py",
            "-o",
            str(png),
            *map(str, smoke_inputs(smoke, "fig07_coordination")),
        ],
        cwd=REPO,
        capture_output=True,
        text=True,
    )
    assert r.returncode == 0, r.stderr
    assert png.stat().st_size > 5_000 and png.with_suffix(".pdf").exists()
