"""The look of the figures (issue #21): panel letters are unique, line widths
follow the force, panels without data show no bare axes, axis labels name
their units, one colour per energy term in every figure (style.ENERGY_COLOUR),
legend entries have the colour of their lines, labels and table cells do not
overlap or overflow. Read back from the matplotlib objects the scripts make,
from the smoke results (TRIAX_SMOKE_RESULTS or the workflow's smoke run)."""

import importlib
import re

import matplotlib
import numpy as np
import pytest
from matplotlib.collections import LineCollection
from matplotlib.colors import to_rgba

matplotlib.use("Agg")
import matplotlib.pyplot as plt

import style
from triaxdem import analysis, results


@pytest.fixture(autouse=True)
def close_figures():
    yield
    plt.close("all")


def script(name):
    return importlib.import_module(name)


def runs(smoke, study):
    return sorted(str(p) for p in (smoke / study).glob("*/result.h5"))


def renderer(fig):
    fig.canvas.draw()
    return fig.canvas.get_renderer()


def same_colour(a, b):
    return np.allclose(to_rgba(a), to_rgba(b))


def test_fig05_panel_letters_are_unique(smoke_outputs):
    fig = script("fig05_void_ratio_maps").make_figure(runs(smoke_outputs, "void_ratio"))
    letters = [m.group(1) for ax in fig.axes if (m := re.match(r"\(([^)]+)\)", ax.get_title()))]
    assert len(letters) == 2 * 6 + 2
    assert len(set(letters)) == len(letters), letters


def test_fig06_width_grows_with_the_force_and_empty_panels_have_no_axes(smoke_outputs):
    fig06 = script("fig06_force_network")
    path = smoke_outputs / "void_ratio" / "dense" / "result.h5"
    fig = fig06.make_figure([str(path)])
    k = results.list_snapshots(path)[1][0]  # the 5 % snapshot
    net = analysis.force_network(results.load_snapshot(path, k), slice_thickness=fig06.SLICE_M)
    force, width = [], []
    for name, *_ in fig06.CLASSES:
        (lc,) = fig.findobj(lambda a, name=name: a.get_gid() == f"{name}:dense:{k}")
        assert isinstance(lc, LineCollection)
        cls = fig06.classify(net.force_normal) == [n for n, *_ in fig06.CLASSES].index(name)
        w = np.broadcast_to(lc.get_linewidths(), (int(cls.sum()),))
        force += list(net.force_normal[cls])
        width += list(w)
    force, width = np.array(force), np.array(width)
    np.testing.assert_allclose(width, np.maximum(fig06.MIN_WIDTH, fig06.MAX_WIDTH * force / force.max()))
    weak = force < fig06.MEDIUM_FORCE_N
    assert len(np.unique(width[weak])) > 10  # within a class too, not one width per class
    empty = [ax for ax in fig.axes if any("no run" in t.get_text() for t in ax.texts)]
    assert len(empty) == 2 and not any(ax.axison for ax in empty)  # the loose row: note only


def test_fig10_rate_label_names_the_unit(smoke_outputs):
    fig = script("fig10_energy_rates").make_figure(runs(smoke_outputs, "void_ratio"))
    assert "per unit" in fig.axes[0].get_ylabel() and "varepsilon_1" in fig.axes[0].get_ylabel()


ENERGY_FIGURES = {  # script: (study, {gid of a line: energy term})
    "fig09_energies": ("void_ratio", {f"{k}:dense:0": k for k in ("E", "Dp", "En", "Es", "Dn")}),
    "fig10_energy_rates": ("void_ratio", {f"rate_{k}:dense": k for k in ("E", "Ee", "Dp")}),
    "fig12_kinetic_energy": ("void_ratio", {f"{k}:dense": k for k in ("Ek_rot", "Ek_trans")}),
    "fig16_mixture_energies": ("shape_mixture", {k: k for k in ("E", "Dp", "En", "Es", "Dn")}),
    "fig17_mixture_kinetic": ("shape_mixture", {"E_kin_rot": "Ek_rot", "E_kin_trans": "Ek_trans"}),
    "fig24_sm_energies": ("realisations", {k: k for k in ("E", "Dp", "En", "Es", "Dn")}),
}


@pytest.mark.parametrize("name", ENERGY_FIGURES)
def test_one_colour_per_energy_term(name, smoke_outputs):
    study, terms = ENERGY_FIGURES[name]
    fig = script(name).make_figure(runs(smoke_outputs, study))
    lines = [ln for ax in fig.axes for ln in ax.get_lines()]
    for gid, term in terms.items():
        found = [ln for ln in lines if ln.get_gid() == gid]
        assert found, (name, gid)
        for ln in found:
            assert same_colour(ln.get_color(), style.ENERGY_COLOUR[term]), (name, gid, ln.get_color())
    assert len(set(style.ENERGY_COLOUR.values())) == len(style.ENERGY_COLOUR)  # one term, one colour


def test_fig25_legend_colours_are_the_line_colours(smoke_outputs):
    fig = script("fig25_wall_roughness").make_figure(runs(smoke_outputs, "wall_roughness"))
    (ax,) = [a for a in fig.axes if a.get_legend()]
    lines = {ln.get_label(): ln for ln in ax.get_lines()}
    legend = ax.get_legend()
    assert len(legend.get_texts()) >= 6  # curves a and b, the paper's phi_max and phi_cr of each
    for handle, text in zip(legend.legend_handles, legend.get_texts()):
        line = lines[text.get_text()]
        assert same_colour(handle.get_color(), line.get_color()), text.get_text()
        assert handle.get_linestyle() == line.get_linestyle()
    assert {ln.get_gid() for ln in ax.get_lines()} >= {"rough", "smooth"}  # the smooth base case is a smoke copy


@pytest.mark.parametrize("study", ["grain_range", "realisations", "void_ratio"])
def test_overview_labels_do_not_collide(study, smoke_outputs):
    fig = script("study_overview").make_figure(runs(smoke_outputs, study), study)
    r = renderer(fig)
    axes = fig.axes
    for left, right in zip(axes, axes[1:]):
        label = right.yaxis.label.get_window_extent(r)
        ticks = [t.get_window_extent(r) for t in left.get_xticklabels() + left.get_yticklabels() if t.get_text()]
        assert not label.overlaps(left.get_window_extent(r)), study
        assert not any(label.overlaps(t) for t in ticks), study
    for legend in fig.legends:
        box = legend.get_window_extent(r)
        assert not any(box.overlaps(ax.get_tightbbox(r)) for ax in axes)


def test_table1_text_fits_its_cells(smoke_outputs):
    t1 = script("table1_shape_indexes")
    fig = t1.make_table(t1.rows(smoke_outputs / "figures" / "shape_library.h5"))
    r = renderer(fig)
    (table,) = fig.axes[0].tables
    cells = table.get_celld().values()
    assert any(c.get_text().get_text().startswith("11.93") for c in cells)
    for cell in cells:
        text, box = cell.get_text().get_window_extent(r), cell.get_window_extent(r)
        assert text.width < box.width, cell.get_text().get_text()
