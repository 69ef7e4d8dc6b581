"""The reproduction scorecard (triaxdem.scorecard): every claim kind passes on
data that satisfies it and fails on data that violates it; numbers outside
their tolerance are not within; missing cases are not measurable, not failures;
the CLI, the report page and Table 2 on the smoke results."""

import csv
import math
import os
import subprocess
import sys

import h5py
import numpy as np
import pytest
import yaml

from cli_helpers import REPO
from triaxdem import analysis, profile_time, results
from triaxdem import scorecard as S

SIGMA_C = 2.0e5


# --------------------------------------------------------------------------- synthetic result files


def write_result(
    path, eps1, phi_deg, epsv=None, energies=None, coordination=None, d50=0.005, snapshots=(), side_m=0.1, strains="log"
):
    """A minimal result file: one stage-1 row, then the loading rows (eps1 as a
    fraction, phi in degrees at constant lateral stress SIGMA_C); snapshots as
    (eps1, positions, radii, box_min, box_max), their eps1 the solver's.

    strains="log": eps1 and epsv are the scorecard's (YADE's logarithmic)
    strains, written as the solver records them (engineering: 1 − e^−ε1,
    e^εv − 1), so that the scored reading sees exactly the curves given;
    strains="engineering": written as given."""
    eps1 = np.asarray(eps1, dtype=float)
    n = eps1.size
    if epsv is not None:
        epsv = np.asarray(epsv, dtype=float)
    if strains == "log":
        eps1 = -np.expm1(-eps1)
        epsv = None if epsv is None else np.expm1(epsv)
    s = np.sin(np.radians(np.asarray(phi_deg, dtype=float)))
    sigma1 = SIGMA_C * (1 + s) / (1 - s)

    def col(a, first=0.0):
        return np.concatenate(([first], np.broadcast_to(np.asarray(a, dtype=float), (n,))))

    zeros = np.zeros(n)
    energies = energies or {}
    series = {
        "stage": col(np.full(n, 2.0), 1.0),
        "time": col(np.arange(1, n + 1) * 1e-3),
        "step": col(np.arange(1, n + 1)),
        "eps1": col(eps1),
        "epsv": col(zeros if epsv is None else epsv),
        "sigma1": col(sigma1, SIGMA_C),
        "sigma2": col(np.full(n, SIGMA_C), SIGMA_C),
        "sigma3": col(np.full(n, SIGMA_C), SIGMA_C),
        "n_contacts": col(np.full(n, 500.0)),
        "coordination": col(np.full(n, 5.0) if coordination is None else coordination),
    }
    for name in (
        "E_el_normal",
        "E_el_shear",
        "E_el_roll",
        "E_kin_trans",
        "E_kin_rot",
        "D_plastic",
        "D_damping",
        "W_boundary",
    ):
        series[name] = col(energies.get(name, zeros))
    scene = {"specimen": {"d_min_m": 0.5 * d50, "d_max_m": 1.5 * d50, "side_m": side_m}}
    with h5py.File(path, "w") as f:
        f.attrs.update(
            {
                "grain_count": 200,
                "void_ratio_interior_prepared": 0.55,
                "void_ratio_prepared": 0.7,
                "wall_time_s": 1.0,
                "steps": 10,
                "scene_yaml": yaml.safe_dump(scene),
                "energy_tracked": 1,
                "status": "complete",
            }
        )
        g = f.create_group("series")
        for name, values in series.items():
            g.create_dataset(name, data=values).attrs["unit"] = "1"
        snaps = f.create_group("snapshots")
        for k, (e, pos, rad, lo, hi) in enumerate(snapshots):
            g = snaps.create_group(str(k))
            g.create_dataset("position", data=np.asarray(pos, dtype=float))
            g.create_dataset("radius", data=np.asarray(rad, dtype=float))
            g.attrs.update(
                {
                    "eps1": e,
                    "time": e,
                    "step": k,
                    "box_min": np.asarray(lo, dtype=float),
                    "box_max": np.asarray(hi, dtype=float),
                }
            )
    return path


def peak_curve(e_max=0.30, n=None, peak=40.0, at=0.05, residual=30.0):
    """φ: a smooth (Gaussian) peak of `peak` at `at` on a plateau `residual`."""
    e = np.linspace(0.0, e_max, n or int(round(e_max / 0.001)) + 1)
    return e, residual + (peak - residual) * np.exp(-(((e - at) / 0.03) ** 2))


@pytest.fixture
def run30(tmp_path):
    e, phi = peak_curve()
    return write_result(tmp_path / "r30.h5", e, phi)


# --------------------------------------------------------------------------- measure


def test_measure_peak_and_residual_of_a_synthetic_run(run30):
    e, phi = peak_curve()
    assert S.measure("phi_max", run30) == pytest.approx(40.0, abs=0.1)
    assert S.measure("eps1_at_peak", run30) == pytest.approx(5.0, abs=0.1)
    sel = (e >= 0.25) & (e <= 0.30)
    assert S.measure("phi_cr", run30) == pytest.approx(phi[sel].mean(), abs=1e-3)
    assert S.measure("coordination_end", run30) == pytest.approx(5.0)


def test_a_run_too_short_for_the_window_is_not_measurable(tmp_path):
    e, phi = peak_curve(e_max=0.10)
    path = write_result(tmp_path / "r10.h5", e, phi)
    assert S.measure("phi_max", path) == pytest.approx(40.0, abs=0.1)
    for q in ("phi_cr", "coordination_end", "ek_mean", "dp_over_e_at_30pct", "n_contacts_at_25pct"):
        with pytest.raises(S.NotMeasurable, match="stops at ε1 = 10.0 %"):
            S.measure(q, path)


def test_contact_counts_are_set_against_the_paper_only_at_its_specimen_size(tmp_path):
    e, phi = peak_curve()
    paper = write_result(tmp_path / "paper.h5", e, phi)
    half = write_result(tmp_path / "half.h5", e, phi, side_m=0.05)
    rows = {
        r["case"]: r
        for r in S.score_numbers(
            {("void_ratio", "dense"): paper, ("void_ratio", "loose"): half},
            [
                number("count_paper", 520, 10, "rel_pct", quantity="n_contacts_at_5pct"),
                number("count_half", 520, 10, "rel_pct", quantity="n_contacts_at_5pct", case="loose"),
            ],
        )
    }
    assert rows["dense"]["ours"] == pytest.approx(500.0) and rows["dense"]["within"] is True
    assert rows["loose"]["ours"] is None and "this run's cube is 5 cm" in rows["loose"]["reason"]
    # A claim comparing two runs of one size still reads the counts.
    assert S.measure("n_contacts_at_5pct", half) == pytest.approx(500.0)


def test_a_friction_angle_still_rising_at_the_end_has_no_peak(tmp_path):
    e = np.linspace(0, 0.007, 71)
    path = write_result(tmp_path / "rising.h5", e, 20 + 1000 * e)
    with pytest.raises(S.NotMeasurable, match="no peak"):
        S.measure("phi_max", path)


def test_series_study_level_and_unknown_quantities(run30):
    with pytest.raises(S.NotMeasurable, match="series"):
        S.measure("coordination", run30)
    x, z = S.measure_series("coordination", run30)
    assert x[-1] == pytest.approx(30.0) and np.all(z == 5.0)
    with pytest.raises(S.NotMeasurable, match="several results"):
        S.measure("phi_max_spread", run30)
    with pytest.raises(S.NotMeasurable, match="real sand"):
        S.measure("grain_d50", run30)
    with pytest.raises(ValueError, match="unknown quantity 'phi_maxx'"):
        S.measure("phi_maxx", run30)


def test_every_quantity_of_the_vocabulary_is_handled(run30):
    for name in S.load_quantities():
        try:
            v = S.measure(name, run30)
        except S.NotMeasurable as err:
            assert err.reason, name
        else:
            assert math.isfinite(v), name


def test_energy_shares_count_dissipation_from_the_start_of_loading(tmp_path):
    e = np.linspace(0, 0.30, 301)
    en = {
        "E_el_normal": 100 * e,
        "D_plastic": 5.0 + 300 * e,
        "D_damping": np.full(e.size, 7.0),
        "W_boundary": 20.0 + 400 * e,
    }
    path = write_result(tmp_path / "energy.h5", e, peak_curve()[1], energies=en)
    assert S.measure("ee_over_e_at_1pct", path) == pytest.approx(25.0)  # 1/(1 + 3), the offsets 5 and 7 removed
    assert S.measure("dp_over_e_at_30pct", path) == pytest.approx(75.0)
    assert S.measure("dn_over_e", path) == pytest.approx(0.0)
    assert S.measure("total_energy_end", path) == pytest.approx(120.0)


def test_dilation_onset_is_where_psi_turns_positive(tmp_path):
    e = np.linspace(0, 0.2, 201)
    epsv = np.where(e < 0.05, -0.5 * e, -0.025 + 0.5 * (e - 0.05))
    path = write_result(tmp_path / "dil.h5", e, peak_curve(0.2)[1], epsv=epsv)
    assert S.measure("eps1_dilation_onset", path) == pytest.approx(5.0, abs=0.1)
    assert S.measure("contractancy_angle", path) == pytest.approx(-math.degrees(math.atan(0.5)), abs=0.01)
    assert S.measure("psi_max", path) == pytest.approx(math.degrees(math.atan(0.5)), abs=0.01)


def test_void_ratio_map_quantities_from_snapshots(tmp_path):
    d = 0.01
    g = (np.arange(10) + 0.5) * d
    pos = np.column_stack([a.ravel() for a in np.meshgrid(g, g, g, indexing="ij")])
    lattice = (pos, np.full(len(pos), d / 2), [0, 0, 0], [0.1, 0.1, 0.1])  # simple cubic: e = 6/π − 1
    e, phi = peak_curve()
    path = write_result(tmp_path / "maps.h5", e, phi, d50=d, snapshots=[(x, *lattice) for x in (0.0, 0.15, 0.25)])
    e_exact = 6 / np.pi - 1
    for q in ("void_ratio_midsection_min", "void_ratio_midsection_max"):
        assert S.measure(q, path) == pytest.approx(e_exact, abs=0.015)
    assert S.measure("std_void_ratio_midsection_late", path) < 0.005
    x, std = S.measure_series("std_void_ratio_midsection", path)
    assert list(x) == pytest.approx([0, 15, 25]) and len(std) == 3
    early = write_result(tmp_path / "early.h5", e, phi, d50=d, snapshots=[(0.05, *lattice)])
    with pytest.raises(S.NotMeasurable, match="no snapshot at ε1 = 25 %"):
        S.measure("void_ratio_midsection_min", early)


# --------------------------------------------------------------------------- claims, every kind


def op(case, quantity="phi_max", study="void_ratio"):
    return {"study": study, "case": case, "quantity": quantity}


SERIES_UP = (np.linspace(0, 30, 31), np.linspace(4, 6, 31))
SERIES_DOWN = (np.linspace(0, 30, 31), np.linspace(8, 5, 31))

# (claim, values that satisfy it, values that violate it); values: {case: {quantity: value}}
KIND_CASES = [
    (
        {"kind": "greater", "a": op("dense"), "b": op("loose")},
        {"dense": {"phi_max": 45}, "loose": {"phi_max": 40}},
        {"dense": {"phi_max": 40}, "loose": {"phi_max": 40}},
    ),
    (
        {"kind": "greater", "a": op("dense"), "b": op("loose"), "factor": 1.5},
        {"dense": {"phi_max": 10}, "loose": {"phi_max": 6}},
        {"dense": {"phi_max": 10}, "loose": {"phi_max": 7}},
    ),
    (
        {"kind": "less", "a": op("dense"), "b": op("loose")},
        {"dense": {"phi_max": 30}, "loose": {"phi_max": 40}},
        {"dense": {"phi_max": 41}, "loose": {"phi_max": 40}},
    ),
    (
        {"kind": "less", "a": op("dense"), "b": op("loose"), "factor": 0.5},
        {"dense": {"phi_max": 19}, "loose": {"phi_max": 40}},
        {"dense": {"phi_max": 21}, "loose": {"phi_max": 40}},
    ),
    (
        {"kind": "within", "a": op("dense"), "b": op("loose"), "tol": 2},
        {"dense": {"phi_max": 41.5}, "loose": {"phi_max": 40}},
        {"dense": {"phi_max": 42.5}, "loose": {"phi_max": 40}},
    ),
    (
        {"kind": "within", "a": op("dense"), "value": 5, "tol": 2},
        {"dense": {"phi_max": 3.5}},
        {"dense": {"phi_max": 7.5}},
    ),
    (
        {"kind": "within", "a": op("dense"), "b": op(["loose", "medium"]), "tol": 1},
        {"dense": {"phi_max": 40}, "loose": {"phi_max": 40.5}, "medium": {"phi_max": 39.5}},
        {"dense": {"phi_max": 40}, "loose": {"phi_max": 40.5}, "medium": {"phi_max": 38.5}},
    ),
    (
        {
            "kind": "monotone_increasing",
            "study": "void_ratio",
            "cases": ["loose", "medium", "dense"],
            "quantity": "phi_max",
        },
        {"loose": {"phi_max": 1}, "medium": {"phi_max": 2}, "dense": {"phi_max": 3}},
        {"loose": {"phi_max": 1}, "medium": {"phi_max": 2}, "dense": {"phi_max": 2}},
    ),
    (
        {
            "kind": "monotone_decreasing",
            "study": "void_ratio",
            "cases": ["loose", "medium", "dense"],
            "quantity": "phi_max",
        },
        {"loose": {"phi_max": 3}, "medium": {"phi_max": 2}, "dense": {"phi_max": 1}},
        {"loose": {"phi_max": 3}, "medium": {"phi_max": 1}, "dense": {"phi_max": 2}},
    ),
    (
        {"kind": "below", "a": op(["dense", "loose"]), "bound": 10},
        {"dense": {"phi_max": 9}, "loose": {"phi_max": 1}},
        {"dense": {"phi_max": 9}, "loose": {"phi_max": 10}},
    ),
    ({"kind": "above", "a": op("dense"), "bound": 0}, {"dense": {"phi_max": 0.1}}, {"dense": {"phi_max": 0}}),
    (
        {"kind": "falls_during_loading", "a": op("dense", "coordination")},
        {"dense": {"coordination": SERIES_DOWN}},
        {"dense": {"coordination": SERIES_UP}},
    ),
    (
        {"kind": "rises_during_loading", "a": op("dense", "coordination")},
        {"dense": {"coordination": SERIES_UP}},
        {"dense": {"coordination": SERIES_DOWN}},
    ),
]


def given(values, study="void_ratio"):
    return {(study, case): v for case, v in values.items()}


@pytest.mark.parametrize(
    "claim,good,bad", KIND_CASES, ids=[f"{c['kind']}-{i}" for i, (c, _, _) in enumerate(KIND_CASES)]
)
def test_each_claim_kind_holds_and_fails(claim, good, bad):
    claim = {"id": "x", "text": "t", **claim}
    [row] = S.check_claims(given(good), [claim])
    assert row["status"] == S.STATUS_HOLDS, row
    assert row["numbers"]
    [row] = S.check_claims(given(bad), [claim])
    assert row["status"] == S.STATUS_FAILS, row


def test_every_kind_claims_yaml_uses_is_implemented_and_tested():
    used = {c["kind"] for c in S.load_claims()}
    assert used <= set(S.CLAIM_KINDS)
    assert used <= {c["kind"] for c, _, _ in KIND_CASES}


def test_a_missing_operand_makes_a_claim_not_checkable_and_names_it():
    claim = {"id": "x", "kind": "greater", "a": op("dense"), "b": op("loose")}
    [row] = S.check_claims(given({"dense": {"phi_max": 45}}), [claim])
    assert row["status"] == S.STATUS_UNCHECKABLE
    assert "void_ratio/loose phi_max" in row["reason"] and S.NO_RUN in row["reason"]
    assert "45" in row["numbers"]  # the value that was had is shown
    # ... but one failing comparison of a list claim fails it even with another case missing
    claim = {"id": "y", "kind": "above", "a": op(["dense", "loose"]), "bound": 50}
    [row] = S.check_claims(given({"dense": {"phi_max": 45}}), [claim])
    assert row["status"] == S.STATUS_FAILS
    # a monotone claim with a gap: the available cases already out of order fail it
    claim = {
        "id": "z",
        "kind": "monotone_increasing",
        "study": "void_ratio",
        "cases": ["a", "b", "c"],
        "quantity": "phi_max",
    }
    assert S.check_claims(given({"a": {"phi_max": 3}, "c": {"phi_max": 1}}), [claim])[0]["status"] == S.STATUS_FAILS
    assert (
        S.check_claims(given({"a": {"phi_max": 1}, "c": {"phi_max": 3}}), [claim])[0]["status"] == S.STATUS_UNCHECKABLE
    )


def test_a_series_claim_needs_the_late_window(tmp_path):
    e, phi = peak_curve(e_max=0.10)
    path = write_result(tmp_path / "r10.h5", e, phi, coordination=np.linspace(8, 6, e.size))
    claim = {"id": "x", "kind": "falls_during_loading", "a": op("dense", "coordination")}
    [row] = S.check_claims({("void_ratio", "dense"): path}, [claim])
    assert row["status"] == S.STATUS_UNCHECKABLE and "25–30 %" in row["reason"]


def test_malformed_claims_are_reported_with_file_claim_and_key(tmp_path):
    bad = tmp_path / "claims.yaml"
    for claim, message in [
        ({"id": "c1", "kind": "bigger", "a": op("dense"), "b": op("loose")}, r"claim 'c1': unknown kind 'bigger'"),
        ({"id": "c2", "kind": "greater", "a": op("dense")}, r"claim 'c2': kind 'greater' needs key 'b'"),
        (
            {"id": "c3", "kind": "above", "a": {"study": "void_ratio", "quantity": "phi_max"}, "bound": 0},
            r"claim 'c3'.a: missing key 'case'",
        ),
        ({"id": "c4", "kind": "within", "a": op("dense"), "tol": 1}, r"claim 'c4': kind 'within' needs exactly one"),
        ({"id": "c5", "kind": "above", "a": op("dense", "phi_mux"), "bound": 0}, r"unknown quantity 'phi_mux'"),
        ({"id": "c6", "kind": "rises_during_loading", "a": op("dense", "phi_max")}, r"needs a series"),
    ]:
        bad.write_text(yaml.safe_dump({"claims": [claim]}))
        with pytest.raises(ValueError, match=message) as err:
            S.load_claims(bad)
        assert str(bad) in str(err.value)


# --------------------------------------------------------------------------- numbers


def number(id, value, tol, unit="abs", quantity="phi_max", study="void_ratio", case="dense"):
    return {
        "id": id,
        "quantity": quantity,
        "value": str(value),
        "unit": "deg",
        "set": "C6",
        "study": study,
        "case": case,
        "source": "test",
        "tolerance": str(tol),
        "tolerance_unit": unit,
        "tolerance_reason": "test",
    }


def test_score_numbers_within_outside_and_missing(run30):
    rows = S.score_numbers(
        {("void_ratio", "dense"): run30},
        [
            number("far", 43.1, 2),
            number("near", 40.5, 2),
            number("rel", 44, 5, "rel_pct"),
            number("rel_ok", 41, 5, "rel_pct"),
            number("gone", 30, 2, case="loose"),
            number("no_loop", 30, 2, quantity="youngs_modulus_unload_reload"),
        ],
    )
    by = {r["id"]: r for r in rows}
    assert by["far"]["within"] is False and by["far"]["difference"] == pytest.approx(40 - 43.1, abs=0.05)
    assert by["near"]["within"] is True
    assert by["rel"]["within"] is False and by["rel"]["tolerance"] == pytest.approx(2.2)
    assert by["rel_ok"]["within"] is True
    for rid in ("gone", "no_loop"):
        assert by[rid]["ours"] is None and by[rid]["within"] is None and by[rid]["reason"]
    assert S.NO_RUN in by["gone"]["reason"]
    assert S.summary_line(rows, []) == (
        "2 of 4 pass marks within tolerance (2 not measurable at this scale); "
        "0 of 0 checkable claims hold (0 not checkable)"
    )


def test_the_headline_counts_simulation_numbers_and_geometry_apart():
    # Two simulation rows (one within), two shape indexes (both within), one
    # shape index not measured: the headline's first count is the simulation's.
    def row(rid, quantity, within, ours=1.0):
        return {"id": rid, "quantity": quantity, "ours": ours, "within": within}

    rows = [
        row("a", "phi_max", True),
        row("b", "youngs_modulus", False),
        row("c", "aspect_index", True),
        row("d", "convexity_c1", True),
        row("e", "convexity_c2", None, ours=None),
    ]
    assert [S.number_kind(r["quantity"]) for r in rows] == ["simulation"] * 2 + ["geometry"] * 3
    line = S.summary_line(rows, [])
    assert line.startswith("1 of 2 pass marks within tolerance (0 not measurable at this scale); ")
    assert "geometry: 2 of 2 shape indexes within tolerance (1 not measured); " in line
    for r in rows:
        r.update(unit="1", set="C6", study="s", case="c", paper=1.0, difference=0.0, tolerance=1.0, reason="")
    text = S.markdown_section(rows, [])
    geometry = "Geometry: shape indexes measured (Table I, from the grains' shapes alone) (2)"
    assert text.index("Pass marks measured (2)") < text.index(geometry)


def test_study_level_quantities_need_every_case():
    seeds = {f"seed{i}": {"phi_max": 40.0 + i} for i in range(1, 6)}
    rows = S.score_numbers(
        given(seeds, "realisations"),
        [number("spread", 4, 0.1, quantity="phi_max_spread", study="realisations", case="seed1")],
    )
    assert rows[0]["ours"] == pytest.approx(4.0) and rows[0]["within"]
    del seeds["seed4"]
    rows = S.score_numbers(
        given(seeds, "realisations"),
        [number("spread", 4, 0.1, quantity="phi_max_spread", study="realisations", case="seed1")],
    )
    assert rows[0]["ours"] is None and "seed4" in rows[0]["reason"]


def test_malformed_numbers_name_the_file_row_and_column(tmp_path):
    path = tmp_path / "numbers.csv"
    row = number("broken", "forty", 2)
    with open(path, "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(row))
        w.writeheader()
        w.writerow(row)
    with pytest.raises(ValueError, match=r"numbers.csv: row 'broken': column 'value' is not a number"):
        S.load_numbers(path)


def test_the_paper_passes_its_own_reference_numbers():
    numbers = [n for n in S.load_numbers() if n["set"] != "experiment"]  # Wu's tests share study/case keys
    given_values = {}
    for n in numbers:
        given_values.setdefault((n["study"], n["case"]), {})[n["quantity"]] = n["value"]
    rows = S.score_numbers(given_values, numbers)
    assert all(r["within"] for r in rows), [r for r in rows if not r["within"]][:3]


# --------------------------------------------------------------------------- on the smoke results


def env_with_python_path():
    env = dict(os.environ)
    env["PYTHONPATH"] = str(REPO / "python") + os.pathsep + env.get("PYTHONPATH", "")
    return env


def test_scorecard_cli_on_the_smoke_results(smoke_outputs, tmp_path):
    out = tmp_path / "scorecard.md"
    r = subprocess.run(
        [
            sys.executable,
            "-m",
            "triaxdem.scorecard",
            "--scale",
            "smoke",
            "--results",
            str(smoke_outputs),
            "-o",
            str(out),
        ],
        capture_output=True,
        text=True,
        cwd=REPO,
        env=env_with_python_path(),
    )
    assert r.returncode == 0, r.stderr
    line = r.stdout.strip()
    assert "pass marks within tolerance" in line and "checkable claims hold" in line, line
    text = out.read_text()
    assert line in text and "| id | quantity |" in text and "### Claims" in text
    with open(tmp_path / "scorecard.csv", newline="") as fh:
        rows = list(csv.DictReader(fh))
    assert len(rows) == len(S.load_numbers())
    measured = [r for r in rows if r["ours"]]
    assert measured, "no number measured on the smoke results"
    assert any(r["id"] == "c6_dense_phi_max" for r in measured)
    assert (tmp_path / "scorecard_claims.csv").exists()


def test_report_page_leads_with_the_scorecard_and_keeps_the_runs(smoke_outputs, tmp_path):
    import make_report

    runs = sorted(str(p) for p in smoke_outputs.glob("*/*/result.h5"))
    figs = sorted(str(p) for p in (smoke_outputs / "figures").glob("*.png"))[:2]
    out = tmp_path / "report.md"
    make_report.main(
        [
            "--scale",
            "smoke",
            "--results",
            *runs,
            "--figures",
            *figs,
            "-o",
            str(out),
            "--shape-library",
            str(smoke_outputs / "figures" / "shape_library.h5"),
        ]
    )
    lines = out.read_text().splitlines()
    body = [x for x in lines[1:] if x.strip() and not x.startswith("#")]
    assert "pass marks within tolerance" in body[0]
    text = "\n".join(lines)
    assert text.index("Reproduction scorecard") < text.index("## Runs") < text.index("## Figures")
    assert "| void_ratio | dense |" in text and "![" in text
    # Each run's loading CPU time comes from the workflow's benchmark file beside it.
    row = next(x for x in lines if x.startswith("| void_ratio | dense |")).split("|")
    header = next(x for x in lines if x.startswith("| study | case |")).split("|")
    cpu = float(row[header.index(" CPU of the loading job [s] ")])
    bench = profile_time.read_benchmark(smoke_outputs / "void_ratio" / "dense" / "benchmark.tsv")
    assert cpu == pytest.approx(bench["cpu_time"], abs=0.5)
    assert (tmp_path / "report_scorecard.csv").exists()
    # Copies of an identical scene are named; the profile's run time is on the page made in place.
    assert "- void_ratio/dense = contact_modulus/Ec_0p3GPa" in text
    in_place = smoke_outputs / "report_test.md"
    try:
        make_report.main(["--scale", "smoke", "--results", *runs, "-o", str(in_place), "--no-scorecard"])
        page = in_place.read_text()
        assert "## Run time" in page and "| prepare |" in page and "estimated wall time on 2 cores" in page
    finally:
        in_place.unlink(missing_ok=True)


def test_table2_on_the_smoke_results(smoke_outputs, tmp_path):
    runs = sorted(str(p) for p in smoke_outputs.glob("*/*/result.h5"))
    png = tmp_path / "table2_study_results.png"
    r = subprocess.run(
        [sys.executable, str(REPO / "figures" / "table2_study_results.py"), "-o", str(png), *runs],
        capture_output=True,
        text=True,
        cwd=REPO,
    )
    assert r.returncode == 0, r.stderr
    assert png.stat().st_size > 5000
    assert png.with_suffix(".pdf").stat().st_size > 1000
    with open(png.with_suffix(".csv"), newline="") as fh:
        rows = {(x["study"], x["case"]): x for x in csv.DictReader(fh)}
    assert len(rows) == len(runs)
    dense = smoke_outputs / "void_ratio" / "dense" / "result.h5"
    s = results.load_loading(dense)
    phi = analysis.mobilised_friction_angle(s["sigma1"], 0.5 * (s["sigma2"] + s["sigma3"]))
    eps1, _ = analysis.logarithmic_strains(s["eps1"], s["epsv"])  # the scorecard's strain (YADE's)
    phi_max, at = analysis.peak_friction(eps1, phi)
    row = rows[("void_ratio", "dense")]
    assert float(row["phi_max_deg"]) == pytest.approx(phi_max, rel=1e-9)
    assert float(row["eps1_at_peak_pct"]) == pytest.approx(100 * at, rel=1e-9)
    assert int(row["grains"]) == results.load_attrs(dense)["grain_count"]


# --------------------------------------------------------------------------- the paper's definitions


def test_psi_is_taken_on_yades_logarithmic_strains_and_the_engineering_reading_is_shown_beside(tmp_path):
    # An affine path whose logarithmic strains keep εv = k·ε1 throughout: the
    # scored ψ is arctan k at every strain. In engineering strains the same
    # path has d(e^{kε} − 1)/d(1 − e^{−ε}) = k·e^{(k+1)ε}, steeper as it goes.
    k, e = 0.6, np.linspace(0.0, 0.2, 401)
    path = write_result(tmp_path / "affine.h5", e, peak_curve(0.2, n=e.size)[1], epsv=k * e)
    assert S.measure("psi_max", path) == pytest.approx(math.degrees(math.atan(k)), abs=1e-6)
    # the alternative's largest window slope is the last full 1 % window's
    x_eng, y_eng = -np.expm1(-e), np.expm1(k * e)
    last = x_eng >= x_eng[-1] - 0.01 - 1e-12
    expected_eng = math.degrees(math.atan(np.polyfit(x_eng[last], y_eng[last], 1)[0]))
    assert S.measure("psi_max", path, S.READING_ALTERNATIVE) == pytest.approx(expected_eng, abs=0.05)
    row = S.score_numbers({("void_ratio", "dense"): path}, [number("psi", 31, 3, quantity="psi_max")])[0]
    assert row["ours"] == pytest.approx(math.degrees(math.atan(k)), abs=1e-6) and row["within"] is True
    assert row["ours_alternative"] == pytest.approx(expected_eng, abs=0.05)


def test_strain_windows_are_logarithmic_strains(tmp_path):
    # φ jumps at an engineering strain of 25 %: that is ε1 = −ln(0.75) = 28.77 % in
    # YADE's measure, inside the residual window 25–30 %, so φcr mixes both levels.
    e_eng = np.linspace(0.0, 0.30, 3001)
    phi = np.where(e_eng < 0.25, 30.0, 40.0)
    path = write_result(tmp_path / "jump.h5", e_eng, phi, strains="engineering")
    x = -np.log1p(-e_eng)
    scored = S.measure("phi_cr", path)
    assert scored == pytest.approx(analysis.residual_friction(x, phi, (0.25, 0.30)), abs=1e-9)
    assert 31.0 < scored < 39.0  # both levels in the window: 28.77 % lies inside 25–30 %
    assert S.measure("phi_cr", path, S.READING_ALTERNATIVE) == pytest.approx(40.0, abs=0.05)


def test_the_contractancy_angle_is_the_secant_of_the_contractant_phase(tmp_path):
    # Elastic start at dεv/dε1 = −(1 − 2ν) = −0.5 (ν = 0.25) up to 1 %, then a
    # slow contraction (−0.1) to the largest contraction at 10 %, then dilation.
    e = np.linspace(0.0, 0.20, 2001)
    epsv = np.where(e < 0.01, -0.5 * e, np.where(e < 0.10, -0.005 - 0.1 * (e - 0.01), -0.014 + 0.05 * (e - 0.10)))
    path = write_result(tmp_path / "loose.h5", e, peak_curve(0.2, n=e.size)[1], epsv=epsv)
    secant = math.degrees(math.atan(-0.014 / 0.10))
    assert S.measure("contractancy_angle", path) == pytest.approx(secant, abs=0.01)
    # the other reading, the tangent's minimum, is the elastic start's slope
    assert S.measure("contractancy_angle", path, S.READING_ALTERNATIVE) == pytest.approx(-26.57, abs=0.3)
    dilating = write_result(tmp_path / "dense.h5", e, peak_curve(0.2, n=e.size)[1], epsv=0.3 * e)
    with pytest.raises(S.NotMeasurable, match="no contractant phase"):
        S.measure("contractancy_angle", dilating)


def test_contact_counts_are_compared_per_grain(tmp_path):
    e, phi = peak_curve()
    small = write_result(tmp_path / "small.h5", e, phi, side_m=0.05)  # 500 contacts, 200 grains
    assert S.measure("contacts_per_grain_at_5pct", small) == pytest.approx(2.5)
    row = S.score_numbers(
        {("void_ratio", "dense"): small}, [number("c", 2.6, 10, "rel_pct", quantity="contacts_per_grain_at_5pct")]
    )[0]
    assert row["within"] is True and row["reason"] == ""  # any specimen size: a count per grain


def _lattice_with_loose_walls(d):
    """A simple cubic lattice (e = 6/π − 1) in a 10 d box, every second sphere
    of the two outer layers taken away (looser next to the walls)."""
    g = (np.arange(10) + 0.5) * d
    pos = np.column_stack([a.ravel() for a in np.meshgrid(g, g, g, indexing="ij")])
    idx = np.round(pos / d - 0.5).astype(int)
    outer = np.any((idx == 0) | (idx == 9), axis=1)
    checker = idx.sum(axis=1) % 2 == 0
    keep = ~(outer & checker)
    return pos[keep], np.full(int(keep.sum()), d / 2), [0, 0, 0], [10 * d] * 3


def test_midsection_maps_leave_out_the_cells_at_the_walls(tmp_path):
    d = 0.01
    lattice = _lattice_with_loose_walls(d)
    e, phi = peak_curve()
    path = write_result(tmp_path / "walls.h5", e, phi, d50=d, snapshots=[(x, *lattice) for x in (0.0, 0.25)])
    interior = 6 / np.pi - 1
    assert S.measure("void_ratio_midsection_max", path) == pytest.approx(interior, abs=0.015)
    assert S.measure("void_ratio_midsection_max", path, S.READING_ALTERNATIVE) > interior + 0.1
    # A record keeps the maps in place of the snapshots; they give the same values.
    from triaxdem import record

    kept = tmp_path / "kept.h5"
    record.write_compact(path, kept)
    assert not results.list_snapshots(kept) and S.stored_maps(kept)
    for reading in S.READINGS:
        assert S.measure("void_ratio_midsection_max", kept, reading) == pytest.approx(
            S.measure("void_ratio_midsection_max", path, reading), abs=1e-12
        )


def test_comparison_targets_and_contradicted_rows_never_enter_the_headline(run30):
    numbers = [
        number("mark", 40.0, 2),
        dict(number("wu", 40.0, 2), role="comparison", role_reason="an experiment", set="experiment"),
        dict(number("wu_off", 10.0, 2), role="comparison", role_reason="an experiment", set="experiment"),
        dict(number("contra", 10.0, 2), role="contradicted", role_reason="the paper says otherwise elsewhere"),
    ]
    rows = S.score_numbers({("void_ratio", "dense"): run30}, numbers)
    line = S.summary_line(rows, [])
    assert line.startswith("1 of 1 pass marks within tolerance (0 not measurable at this scale); ")
    assert "comparison targets (the experiment) 1 of 2 within, 1 rows the paper contradicts" in line
    text = S.markdown_section(rows, [])
    assert "Rows the paper contradicts (reported, not scored) (1)" in text
    assert "the paper says otherwise elsewhere" in text
    with pytest.raises(ValueError, match="needs its role_reason"):
        S.score_numbers({}, [dict(number("bad", 1, 1), role="comparison")])
    with pytest.raises(ValueError, match="column 'role'"):
        S.score_numbers({}, [dict(number("bad", 1, 1), role="maybe", role_reason="x")])
