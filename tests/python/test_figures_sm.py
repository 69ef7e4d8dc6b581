"""Figures 15-28 (shape mixtures, spheres with contact moments, membranes):
each script's main() writes a non-empty PNG and PDF from the smoke results of
its studies (figures 26-28 also from synthetic membrane results, whose
corner cases the smoke run may not have), and its make_figure() plots the data it should: the HDF5
curves, grading curves ending at 0 % and 100 %, the void-ratio map std, the
energies without the rolling parts, the membrane drawn or left out."""

import importlib
import shutil
import sys

import h5py
import numpy as np
import pytest

from cli_helpers import REPO
from triaxdem import analysis, results

# script -> the studies whose smoke results it is given (as the workflow does)
SCRIPTS = {
    "fig15_mixtures": ["shape_mixture"],
    "fig16_mixture_energies": ["shape_mixture"],
    "fig17_mixture_kinetic": ["shape_mixture"],
    "fig18_realisations": ["realisations"],
    "fig19_grain_range": ["grain_range"],
    "fig20_grain_range_coordination": ["grain_range"],
    "fig21_grain_range_void_std": ["grain_range"],
    "fig22_mean_grain_size": ["mean_grain_size"],
    "fig23_specimen_size": ["specimen_size"],
    "fig24_sm_energies": ["realisations", "grain_range", "mean_grain_size", "specimen_size"],
    "fig25_wall_roughness": ["wall_roughness"],
    "fig26_membranes": ["membranes"],
    "fig27_membrane_coordination": ["membranes"],
    "fig28_membrane_specimen": ["membranes"],
}
MEMBRANE_SCRIPTS = ["fig26_membranes", "fig27_membrane_coordination", "fig28_membrane_specimen"]


def loading_rows(path):
    """The loading rows as the figures draw them: YADE's logarithmic strains
    (figures/style.py loading_rows, the scorecard's measure)."""
    return analysis.with_logarithmic_strains(results.load_loading(path))


@pytest.fixture(autouse=True)
def close_figures():
    yield
    import matplotlib.pyplot as plt

    plt.close("all")


def script(name):
    return importlib.import_module(name)


def smoke_paths(root, studies):
    paths = sorted(str(p) for s in studies for p in (root / s).glob("*/result.h5"))
    assert paths, (root, studies)
    return paths


def lines_by_gid(fig):
    return {line.get_gid(): line for ax in fig.axes for line in ax.get_lines() if line.get_gid()}


def assert_outputs(png):
    assert png.stat().st_size > 5_000
    assert png.with_suffix(".pdf").stat().st_size > 5_000


# --------------------------------------------------------------------------- synthetic membrane runs


def membrane_grid(box_min, box_max, n=6, bulge=0.0):
    """Membrane nodes on the four lateral sides of a box (bulging outward by
    `bulge` at mid-height), their triangles and their side (0 -x, 1 +x, 2 -y, 3 +y)."""
    lo, hi = np.asarray(box_min, float), np.asarray(box_max, float)
    c = 0.5 * (lo + hi)
    s = np.linspace(0, 1, n)
    nodes, faces, side = [], [], []
    for k, (axis, sign) in enumerate([(0, -1), (0, 1), (1, -1), (1, 1)]):
        other = 1 - axis
        u, w = np.meshgrid(lo[other] + s * (hi[other] - lo[other]), lo[2] + s * (hi[2] - lo[2]), indexing="ij")
        p = np.zeros(u.shape + (3,))
        p[..., other] = u
        p[..., 2] = w
        out = np.sin(np.pi * (w - lo[2]) / (hi[2] - lo[2])) * np.sin(np.pi * (u - lo[other]) / (hi[other] - lo[other]))
        p[..., axis] = c[axis] + sign * (0.5 * (hi[axis] - lo[axis]) + bulge * out)
        base = sum(len(x) for x in nodes)
        idx = base + np.arange(n * n).reshape(n, n)
        for i in range(n - 1):
            for j in range(n - 1):
                faces += [[idx[i, j], idx[i + 1, j], idx[i + 1, j + 1]], [idx[i, j], idx[i + 1, j + 1], idx[i, j + 1]]]
        nodes.append(p.reshape(-1, 3))
        side.append(np.full(n * n, k))
    return np.concatenate(nodes), np.asarray(faces, dtype=np.int64), np.concatenate(side)


def make_membrane_results(root, smoke, with_membrane=True, with_side=True):
    """results-like tree root/membranes/{membranes,rigid}/result.h5: copies of a
    real smoke run (same layout); the membranes case gets a softer, lower-Z
    response and membrane datasets in every snapshot."""
    src = smoke / "realisations" / "seed1" / "result.h5"
    out = {}
    for case in ("membranes", "rigid"):
        dst = root / "membranes" / case / "result.h5"
        dst.parent.mkdir(parents=True)
        shutil.copy(src, dst)
        if case == "membranes":
            with h5py.File(dst, "r+") as f:
                for name, factor in (("sigma1", 0.95), ("coordination", 0.8)):
                    ds = f["series"][name]
                    ds[...] = ds[()] * factor
                if with_membrane:
                    for k in f["snapshots"]:
                        g = f["snapshots"][k]
                        nodes, faces, side = membrane_grid(g.attrs["box_min"], g.attrs["box_max"], bulge=0.001 * int(k))
                        g["membrane_nodes"] = nodes
                        g["membrane_faces"] = faces
                        if with_side:
                            g["membrane_side"] = side
        out[case] = dst
    return out


@pytest.fixture
def membrane_runs(tmp_path, smoke_outputs):
    return make_membrane_results(tmp_path / "results", smoke_outputs)


# --------------------------------------------------------------------------- every script writes its figure


@pytest.mark.parametrize("name", sorted(SCRIPTS))
def test_script_writes_png_and_pdf(name, smoke_outputs, tmp_path):
    png = tmp_path / f"{name}.png"
    script(name).main(["-o", str(png)] + smoke_paths(smoke_outputs, SCRIPTS[name]))
    assert_outputs(png)


def test_script_runs_as_the_workflow_calls_it(smoke_outputs, tmp_path):
    """python figures/figNN_x.py -o OUT.png RESULT.h5 ... from the repository (rule paper_figure)."""
    import subprocess

    png = tmp_path / "fig25_wall_roughness.png"
    r = subprocess.run(
        [sys.executable, "figures/fig25_wall_roughness.py", "-o", str(png)]
        + smoke_paths(smoke_outputs, ["wall_roughness"]),
        cwd=REPO,
        capture_output=True,
        text=True,
    )
    assert r.returncode == 0, r.stderr
    assert_outputs(png)


@pytest.mark.parametrize("name", MEMBRANE_SCRIPTS)
def test_membrane_script_writes_png_and_pdf(name, membrane_runs, tmp_path):
    png = tmp_path / f"{name}.png"
    script(name).main(["-o", str(png)] + [str(p) for p in membrane_runs.values()])
    assert_outputs(png)


def test_synthetic_membrane_results_keep_the_contract(membrane_runs):
    for path in membrane_runs.values():
        assert results.check_contract(path) == []
    with h5py.File(membrane_runs["membranes"], "r") as f:
        g = f["snapshots"]["0"]
        assert g["membrane_nodes"].shape[1] == 3 and g["membrane_faces"].shape[1] == 3


# --------------------------------------------------------------------------- the plotted data


def test_loading_curves_are_the_hdf5_series(smoke_outputs):
    """sigma1 [MPa] and epsv [%] of figs 15, 18, 19, 22, 23 are the loading rows of the file."""
    for name, study, panels in (
        ("fig15_mixtures", "shape_mixture", ("sigma1", "epsv")),
        ("fig18_realisations", "realisations", ("sigma1",)),
        ("fig19_grain_range", "grain_range", (None, "sigma1", "epsv")),
        ("fig22_mean_grain_size", "mean_grain_size", ("sigma1", "epsv")),
        ("fig23_specimen_size", "specimen_size", ("sigma1", "epsv")),
    ):
        paths = smoke_paths(smoke_outputs, [study])
        fig = script(name).make_figure(paths)
        for path in paths:
            case = path.split("/")[-2]
            s = loading_rows(path)
            expected = {"sigma1": s["sigma1"] / 1e6, "epsv": 100 * s["epsv"]}
            for ax, q in zip(fig.axes, panels):
                if q is None:
                    continue
                line = next(ln for ln in ax.get_lines() if ln.get_gid() == case)
                np.testing.assert_allclose(line.get_xdata(), 100 * s["eps1"])
                np.testing.assert_allclose(line.get_ydata(), expected[q])


def test_missing_cases_are_marked(smoke_outputs):
    """fig15 at smoke has only mixture B: a and c are said to be missing."""
    fig = script("fig15_mixtures").make_figure(smoke_paths(smoke_outputs, ["shape_mixture"]))
    texts = [t.get_text() for t in fig.axes[0].texts]
    assert any("not run at this scale: a, c" in t for t in texts), texts
    fig = script("fig16_mixture_energies").make_figure(smoke_paths(smoke_outputs, ["shape_mixture"]))
    assert [bool(ax.get_lines()) for ax in fig.axes] == [False, True, False]
    assert "no run" in fig.axes[0].texts[0].get_text()


def test_mixture_energies_add_up_to_the_total(smoke_outputs):
    path = smoke_paths(smoke_outputs, ["shape_mixture"])[0]
    fig = script("fig16_mixture_energies").make_figure([path])
    lines = lines_by_gid(fig)
    s = loading_rows(path)
    total = analysis.energy_total(s)
    np.testing.assert_allclose(lines["E"].get_ydata(), total - total[0])
    np.testing.assert_allclose(lines["Dp"].get_ydata(), s["D_plastic"] - s["D_plastic"][0])
    np.testing.assert_allclose(lines["Es"].get_ydata(), s["E_el_shear"] - s["E_el_shear"][0])


def test_kinetic_energies_are_the_series(smoke_outputs):
    path = smoke_paths(smoke_outputs, ["shape_mixture"])[0]
    lines = lines_by_gid(script("fig17_mixture_kinetic").make_figure([path]))
    s = loading_rows(path)
    np.testing.assert_allclose(lines["E_kin_rot"].get_ydata(), s["E_kin_rot"])
    np.testing.assert_allclose(lines["E_kin_trans"].get_ydata(), s["E_kin_trans"])


def test_grading_curves_run_from_0_to_100_percent(smoke_outputs):
    paths = smoke_paths(smoke_outputs, ["grain_range"])
    fig = script("fig19_grain_range").make_figure(paths)
    ax = fig.axes[0]
    for path in paths:
        case = path.split("/")[-2]
        radius = results.load_snapshot(path, 0)["radius"]
        for gid in (case, f"{case}_number"):
            line = next(ln for ln in ax.get_lines() if ln.get_gid() == gid)
            d, passing = line.get_xdata(), line.get_ydata()
            assert d[0] == pytest.approx(2000 * radius.min()) and passing[0] == 0
            assert d[-1] == pytest.approx(2000 * radius.max()) and passing[-1] == pytest.approx(100)
            assert np.all(np.diff(passing) >= 0) and np.all(np.diff(d) >= 0)
    # the wide range spreads over more diameters than the narrow one
    spans = {ln.get_gid(): np.ptp(ln.get_xdata()) for ln in ax.get_lines()}
    assert spans["wide"] > spans["narrow"]


def test_coordination_curves_are_the_series(smoke_outputs):
    for name, paths in (("fig20_grain_range_coordination", smoke_paths(smoke_outputs, ["grain_range"])),):
        lines = lines_by_gid(script(name).make_figure(paths))
        for path in paths:
            s = loading_rows(path)
            np.testing.assert_allclose(lines[path.split("/")[-2]].get_ydata(), s["coordination"])


def test_void_ratio_std_is_the_map_statistic(smoke_outputs):
    path = str(smoke_outputs / "grain_range" / "wide" / "result.h5")
    lines = lines_by_gid(script("fig21_grain_range_void_std").make_figure([path]))
    scene = results.load_attrs(path)["scene_yaml"]
    import yaml

    sp = yaml.safe_load(scene)["specimen"]
    d50 = 0.5 * (sp["d_min_m"] + sp["d_max_m"])
    eps, std = [], []
    for k, e in results.list_snapshots(path):
        snap = results.load_snapshot(path, k)
        _, _, emap = analysis.void_ratio_map(snap["position"], snap["radius"], snap["box_min"], snap["box_max"], d50)
        eps.append(100 * e)
        std.append(analysis.void_ratio_map_stats(emap)[1])
    np.testing.assert_allclose(lines["wide"].get_xdata(), eps)
    np.testing.assert_allclose(lines["wide"].get_ydata(), std)
    assert "paper_crossing" in lines


def test_sm_energies_leave_out_the_rolling_parts(smoke_outputs):
    paths = smoke_paths(smoke_outputs, SCRIPTS["fig24_sm_energies"])
    mod = script("fig24_sm_energies")
    src = mod.sources(paths)
    assert src["A"][:2] == ("realisations", "seed1")
    assert src["B"][:2] == ("grain_range", "wide")
    assert "C" not in src  # d50 2.5 mm is not a smoke case
    assert src["D"][:2] == ("specimen_size", "cube_5cm")
    fig = mod.make_figure(paths)
    axes = dict(zip("ABCD", fig.axes))
    assert not axes["C"].get_lines()
    for letter in "ABD":
        s = loading_rows(src[letter][2])
        lines = {ln.get_gid(): ln for ln in axes[letter].get_lines()}
        d = {k: s[k] - s[k][0] for k in s}
        full = analysis.energy_total(s)
        expected_e = full - full[0] - d["E_el_roll"] - d["D_plastic_roll"]
        np.testing.assert_allclose(lines["E"].get_ydata(), expected_e, rtol=1e-9, atol=1e-12)
        np.testing.assert_allclose(lines["Dp"].get_ydata(), d["D_plastic_slide"], atol=1e-12)
        assert d["E_el_roll"][-1] + d["D_plastic_roll"][-1] > 0  # the runs do have a rolling part to leave out
        assert lines["E"].get_ydata()[-1] < (full - full[0])[-1]


def test_wall_roughness_shows_phi_and_the_paper_values(smoke_outputs):
    path = str(smoke_outputs / "wall_roughness" / "rough" / "result.h5")
    lines = lines_by_gid(script("fig25_wall_roughness").make_figure([path]))
    s = loading_rows(path)
    phi = analysis.mobilised_friction_angle(s["sigma1"], 0.5 * (s["sigma2"] + s["sigma3"]))
    np.testing.assert_allclose(lines["rough"].get_ydata(), phi)
    assert lines["paper_phi_max_rough"].get_ydata()[0] == 54
    assert lines["paper_phi_max_smooth"].get_ydata()[0] == 42
    assert lines["paper_phi_cr_rough"].get_ydata()[0] == 48


def test_membrane_figures_plot_both_cases(membrane_runs):
    paths = [str(p) for p in membrane_runs.values()]
    fig = script("fig26_membranes").make_figure(paths)
    for case, path in membrane_runs.items():
        s = loading_rows(path)
        line = next(ln for ln in fig.axes[0].get_lines() if ln.get_gid() == case)
        np.testing.assert_allclose(line.get_ydata(), s["sigma1"] / 1e6)
    phi_lines = {ln.get_gid() for ln in fig.axes[1].get_lines()}
    assert {"membranes", "rigid", "paper_phi_max_membranes", "paper_phi_cr_rigid"} <= phi_lines
    lines = lines_by_gid(script("fig27_membrane_coordination").make_figure(paths))
    assert lines["membranes"].get_ydata().mean() < lines["rigid"].get_ydata().mean()


def _membrane_faces(ax):
    ax.figure.canvas.draw()  # a 3D collection gets its 2D paths when drawn
    art = [c for c in ax.collections if c.get_gid() == "membrane"]
    return len(art[0].get_paths()) if art else 0


def test_specimen_picture_with_and_without_the_front_membrane(membrane_runs, tmp_path, smoke_outputs):
    mod = script("fig28_membrane_specimen")
    fig = mod.make_figure([str(p) for p in membrane_runs.values()])
    a, b = fig.axes[:2]
    last = results.list_snapshots(membrane_runs["membranes"])[-1][0]  # smoke stops at 10 %: the nearest to 30 %
    n_grains = results.load_snapshot(membrane_runs["membranes"], last)["radius"].size
    for ax in (a, b):
        grains = next(c for c in ax.collections if c.get_gid() == "grains")
        assert len(grains.get_offsets()) == n_grains
    # the camera sees two lateral sides: (b) drops the front one of them
    assert _membrane_faces(a) > 0 and 0 < _membrane_faces(b) < _membrane_faces(a)
    # without membrane_side the front is found from the geometry: the same faces
    alt = make_membrane_results(tmp_path / "noside", smoke_outputs, with_side=False)
    fig2 = mod.make_figure([str(alt["membranes"])])
    assert [_membrane_faces(ax) for ax in fig2.axes[:2]] == [_membrane_faces(a), _membrane_faces(b)]
    # a result without membrane datasets is drawn from its grains alone
    bare = make_membrane_results(tmp_path / "bare", smoke_outputs, with_membrane=False)
    fig3 = mod.make_figure([str(bare["membranes"])])
    assert [_membrane_faces(ax) for ax in fig3.axes[:2]] == [0, 0]
    assert any("no membrane data" in t.get_text() for t in fig3.texts)


def test_smoke_membrane_run_has_the_seated_reference_and_the_membrane(smoke_outputs):
    """The smoke run starts its series at the seated membrane (eps1 = epsv = 0,
    sigma1 = sigma_c from the platen servo) and its snapshots carry the grid."""
    path = smoke_outputs / "membranes" / "membranes" / "result.h5"
    with h5py.File(path) as f:
        start = int(f.attrs["loading_start_row"])
        s = f["series"]
        assert s["eps1"][start] == 0 and s["epsv"][start] == 0
        assert abs(s["sigma1"][start] - 2e5) < 0.05 * 2e5
        last = sorted(f["snapshots"], key=int)[-1]
        assert f["snapshots"][last]["membrane_nodes"].shape[1] == 3
