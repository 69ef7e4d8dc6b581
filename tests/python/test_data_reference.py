"""data-reference/ is consistent: the paper's numbers, its claims, the vocabulary.

The CSV and the claims must refer only to studies and cases that exist in
studies/*.yaml and to quantities of data-reference/quantities.yaml (the one
source of the vocabulary, mirrored by the README table). A few key values are
pinned so that the reference cannot drift unnoticed, and every claim whose
operands all have a paper value in the CSV is evaluated on those values.
"""

import csv
import itertools
import math
import re
from pathlib import Path

import pytest
import yaml

REPO = Path(__file__).resolve().parents[2]
REF = REPO / "data-reference"
STUDIES_DIR = REPO / "studies"

COLUMNS = [
    "id",
    "quantity",
    "value",
    "unit",
    "set",
    "study",
    "case",
    "source",
    "tolerance",
    "tolerance_unit",
    "tolerance_reason",
    "role",
    "role_reason",
]
ROLES = {"pass_mark", "comparison", "contradicted"}
SETS = {"C6", "MIX", "SM", "experiment", "none"}
TOLERANCE_UNITS = {"abs", "rel_pct"}
QUANTITY_KINDS = {"scalar", "series"}
TABLE1_SHAPES = list("abcdefghi")
TABLE1_MIXTURES = list("ABC")
#: Mixture membership deduced from the Table I means (see the README notes).
MIXTURE_SHAPES = {"A": "abc", "B": "def", "C": "ghi"}
TABLE1_INDEXES = ("aspect_index", "convexity_c1", "convexity_c2")

KINDS_TWO = {"greater", "less"}
KINDS_ONE_BOUND = {"below", "above"}
KINDS_MONOTONE = {"monotone_increasing", "monotone_decreasing"}
KINDS_SERIES = {"falls_during_loading", "rises_during_loading"}
CLAIM_KINDS = KINDS_TWO | KINDS_ONE_BOUND | KINDS_MONOTONE | KINDS_SERIES | {"within"}

SNAKE = re.compile(r"^[a-z][a-z0-9]*(_[a-z0-9]+)*$")


# --------------------------------------------------------------------------- loading


def _load_yaml(path):
    with open(path, encoding="utf-8") as f:
        return yaml.safe_load(f)


@pytest.fixture(scope="module")
def quantities():
    return _load_yaml(REF / "quantities.yaml")["quantities"]


@pytest.fixture(scope="module")
def studies():
    """study name -> {"base": set name, "cases": [case names]}; plus table1."""
    out = {}
    for path in sorted(STUDIES_DIR.glob("*.yaml")):
        if path.stem == "base_sets":
            continue
        doc = _load_yaml(path)
        if doc.get("paper", True) is False:
            continue  # the numerics study (convergence) has no paper numbers
        out[path.stem] = {"base": doc["base"], "cases": list(doc["cases"])}
    out["table1"] = {"base": None, "cases": TABLE1_SHAPES + TABLE1_MIXTURES}
    return out


@pytest.fixture(scope="module")
def header():
    with open(REF / "paper_numbers.csv", newline="", encoding="utf-8") as f:
        return next(csv.reader(f))


@pytest.fixture(scope="module")
def rows():
    with open(REF / "paper_numbers.csv", newline="", encoding="utf-8") as f:
        return list(csv.DictReader(f))


@pytest.fixture(scope="module")
def claims():
    return _load_yaml(REF / "claims.yaml")["claims"]


@pytest.fixture(scope="module")
def values(rows):
    """(study, case, quantity) -> value, for the paper's own runs (not experiments)."""
    return {(r["study"], r["case"], r["quantity"]): float(r["value"]) for r in rows if r["set"] != "experiment"}


def _row(rows, row_id):
    matches = [r for r in rows if r["id"] == row_id]
    assert len(matches) == 1, row_id
    return matches[0]


# --------------------------------------------------------------------------- vocabulary


def test_quantities_are_well_formed(quantities):
    assert quantities, "quantities.yaml lists no quantity"
    for name, q in quantities.items():
        assert SNAKE.match(name), name
        assert (
            {"kind", "unit", "definition", "source"}
            <= set(q)
            <= {
                "kind",
                "unit",
                "definition",
                "source",
                "alternative",
            }
        ), name
        assert q["kind"] in QUANTITY_KINDS, name
        assert isinstance(q["unit"], str) and q["unit"], name
        for key in ("definition", "source", "alternative"):
            if key in q:
                assert isinstance(q[key], str) and q[key].strip(), (name, key)
                assert "|" not in q[key] and "\n" not in q[key], (name, key)


def test_every_definition_names_its_source(quantities):
    """A source is the paper (a section, figure or table), YADE (a class and
    member) or says that the choice is the project's."""
    for name, q in quantities.items():
        src = q["source"]
        assert re.search(r"sec\. \d|fig\. \d|Table I|YADE [A-Za-z]+::|the project's", src), (name, src)


def test_readme_table_mirrors_quantities_yaml(quantities):
    readme = (REF / "README.md").read_text(encoding="utf-8")
    block = re.search(r"<!-- quantities:begin -->\n(.*?)<!-- quantities:end -->", readme, re.S)
    assert block, "README.md lacks the quantities:begin/end markers"
    lines = [ln for ln in block.group(1).splitlines() if ln.startswith("| `")]
    listed = [re.match(r"\| `([^`]+)` \|", ln).group(1) for ln in lines]
    assert listed == list(quantities), "README table and quantities.yaml list different names or order"
    for name, line in zip(listed, lines):
        q = quantities[name]
        cells = (f"`{name}`", q["kind"], q["unit"], q["definition"], q["source"], q.get("alternative", "–"))
        expected = "| " + " | ".join(cells) + " |"
        assert line == expected, f"README row of {name} should read:\n{expected}"


# --------------------------------------------------------------------------- CSV


def test_csv_has_exactly_the_required_columns(header):
    assert header == COLUMNS


def test_csv_ids_are_unique_snake_case(rows):
    ids = [r["id"] for r in rows]
    assert len(ids) == len(set(ids)), [i for i in ids if ids.count(i) > 1]
    for i in ids:
        assert SNAKE.match(i), i


def test_csv_fields_are_filled_and_numeric(rows):
    assert len(rows) >= 100
    for r in rows:
        assert None not in r.values() and None not in r, f"{r.get('id')}: wrong number of fields"
        for col in COLUMNS:
            assert r[col].strip() == r[col], f"{r['id']}: padded {col}"
            assert r[col] != "" or col == "role_reason", f"{r['id']}: empty {col}"
        value, tol = float(r["value"]), float(r["tolerance"])
        assert math.isfinite(value), r["id"]
        assert math.isfinite(tol) and tol >= 0, r["id"]
        assert r["tolerance_unit"] in TOLERANCE_UNITS, r["id"]
        assert r["set"] in SETS, r["id"]
        assert r["role"] in ROLES, r["id"]


def test_csv_quantities_and_units_come_from_the_vocabulary(rows, quantities):
    for r in rows:
        assert r["quantity"] in quantities, f"{r['id']}: unknown quantity {r['quantity']}"
        q = quantities[r["quantity"]]
        assert q["kind"] == "scalar", f"{r['id']}: a CSV row needs a scalar quantity"
        assert r["unit"] == q["unit"], f"{r['id']}: unit {r['unit']} != {q['unit']}"


def test_csv_studies_and_cases_exist(rows, studies):
    for r in rows:
        assert r["study"] in studies, f"{r['id']}: no studies/{r['study']}.yaml"
        assert r["case"] in studies[r["study"]]["cases"], f"{r['id']}: no case {r['case']} in {r['study']}"


def test_csv_set_matches_the_study_base(rows, studies):
    for r in rows:
        if r["study"] == "table1":
            expected = "MIX" if r["case"] in TABLE1_MIXTURES else {"none", "C6"}
            assert r["set"] in (expected if isinstance(expected, set) else {expected}), r["id"]
            if r["set"] == "C6":
                assert r["case"] == "c", f"{r['id']}: the six-sphere cluster is Table I shape c"
        elif r["set"] in {"C6", "MIX", "SM"}:
            assert r["set"] == studies[r["study"]]["base"], r["id"]
        else:
            assert r["set"] == "experiment", f"{r['id']}: set none is only for Table I"


def test_csv_has_one_row_per_reference(rows):
    keys = [(r["set"], r["study"], r["case"], r["quantity"]) for r in rows]
    assert len(keys) == len(set(keys)), [k for k in keys if keys.count(k) > 1]


def test_csv_tolerances_are_consistent_per_quantity(rows):
    """All simulated rows of a quantity share one tolerance unit, and the
    angle, modulus and Table I rules are the ones the README states."""
    units = {}
    for r in rows:
        if r["set"] == "experiment":
            continue
        units.setdefault(r["quantity"], set()).add(r["tolerance_unit"])
    for q, u in units.items():
        assert len(u) == 1, f"{q}: mixed tolerance units {u}"
    rule = {
        "phi_max": (2, "abs"),
        "phi_cr": (2, "abs"),
        "psi_max": (3, "abs"),
        "contractancy_angle": (3, "abs"),
        "youngs_modulus": (20, "rel_pct"),
        "youngs_modulus_loading": (20, "rel_pct"),
        "youngs_modulus_unload_reload": (20, "rel_pct"),
        "youngs_modulus_wave": (20, "rel_pct"),
        "aspect_index": (3, "rel_pct"),
        "convexity_c1": (3, "rel_pct"),
        "convexity_c2": (3, "rel_pct"),
    }
    for r in rows:
        if r["quantity"] in rule:
            tol, unit = rule[r["quantity"]]
            assert (float(r["tolerance"]), r["tolerance_unit"]) == (tol, unit), r["id"]


def test_csv_min_max_pairs_are_ordered(values):
    for (study, case, q), v in values.items():
        if q.endswith("_min") and (study, case, q[:-4] + "_max") in values:
            assert v <= values[(study, case, q[:-4] + "_max")], (study, case, q)


# --------------------------------------------------------------------------- key values


@pytest.mark.parametrize(
    "row_id, value",
    [
        ("c6_dense_phi_max", 43.1),
        ("c6_dense_psi_max", 40),
        ("c6_dense_youngs_modulus", 65),
        ("c6_dense_contacts_per_grain_at_5pct", 3.341),
        ("c6_loose_contacts_per_grain_at_25pct", 2.7348),
        ("c6_dense_eps1_at_peak", 3),
        ("c6_dense_coordination_start", 8.5),
        ("c6_loose_contractancy_angle", -10),
        ("mix_c_phi_max", 49),
        ("mix_a_phi_cr", 26),
        ("sm_rough_phi_max", 54),
        ("sm_membranes_psi_max", 33.5),
        ("sm_rigid_youngs_modulus", 78),
        ("wu_dense_psi_max", 28.5),
        ("table1_shape_i_c1", 11.93),
        ("table1_mixture_c_c1", 5.69),
        ("c6_cluster_c2", 1.14),
    ],
)
def test_key_values_are_pinned(rows, row_id, value):
    assert float(_row(rows, row_id)["value"]) == value


def test_table1_is_complete(values):
    for case in TABLE1_SHAPES + TABLE1_MIXTURES:
        for q in TABLE1_INDEXES:
            assert ("table1", case, q) in values, (case, q)


def test_c6_cluster_is_table1_shape_c(rows):
    for short in ("a", "c1", "c2"):
        assert _row(rows, f"c6_cluster_{short}")["value"] == _row(rows, f"table1_shape_c_{short}")["value"]


def test_table1_mixture_means_match_their_shapes(values):
    """Each mixture index is the mean over its three shapes, to one unit of the
    printed last digit; no other triple of shapes fits (the deduced membership)."""

    def fits(mixture, shapes):
        return all(
            abs(sum(values[("table1", s, q)] for s in shapes) / 3 - values[("table1", mixture, q)]) <= 0.0101
            for q in TABLE1_INDEXES
        )

    for mixture, shapes in MIXTURE_SHAPES.items():
        fitting = [c for c in itertools.combinations(TABLE1_SHAPES, 3) if fits(mixture, c)]
        assert fitting == [tuple(shapes)], (mixture, fitting)


# --------------------------------------------------------------------------- claims


def _cases(operand):
    case = operand["case"]
    return case if isinstance(case, list) else [case]


def _check_ref(cid, operand, studies, quantities, want_kind):
    assert isinstance(operand, dict), f"{cid}: operand must be a mapping"
    assert set(operand) == {"study", "case", "quantity"}, f"{cid}: operand keys {set(operand)}"
    study = operand["study"]
    assert study in studies and study != "table1", f"{cid}: unknown study {study}"
    cases = _cases(operand)
    assert cases and len(cases) == len(set(cases)), f"{cid}: empty or repeated cases"
    for c in cases:
        assert c in studies[study]["cases"], f"{cid}: no case {c} in {study}"
    q = operand["quantity"]
    assert q in quantities, f"{cid}: unknown quantity {q}"
    assert quantities[q]["kind"] == want_kind, f"{cid}: {q} is not a {want_kind} quantity"


def _number(cid, claim, key):
    assert key in claim, f"{cid}: needs {key}"
    v = claim[key]
    assert isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v), f"{cid}: {key}"
    return v


def test_claims_count_and_ids(claims):
    assert 20 <= len(claims) <= 45
    ids = [c["id"] for c in claims]
    assert len(ids) == len(set(ids)), [i for i in ids if ids.count(i) > 1]
    for i in ids:
        assert SNAKE.match(i), i


def test_claims_are_well_formed(claims, studies, quantities):
    common = {"id", "text", "kind", "source"}
    for c in claims:
        cid = c["id"]
        assert isinstance(c.get("text"), str) and c["text"].strip(), cid
        assert isinstance(c.get("source"), str) and c["source"].strip(), cid
        kind = c.get("kind")
        assert kind in CLAIM_KINDS, f"{cid}: unknown kind {kind}"
        if kind in KINDS_TWO:
            allowed = common | {"a", "b", "factor"}
            _check_ref(cid, c["a"], studies, quantities, "scalar")
            _check_ref(cid, c["b"], studies, quantities, "scalar")
            if "factor" in c:
                assert _number(cid, c, "factor") > 0, cid
        elif kind == "within":
            allowed = common | {"a", "b", "value", "tol"}
            _check_ref(cid, c["a"], studies, quantities, "scalar")
            assert ("b" in c) != ("value" in c), f"{cid}: within needs exactly one of b, value"
            if "b" in c:
                _check_ref(cid, c["b"], studies, quantities, "scalar")
            else:
                _number(cid, c, "value")
            assert _number(cid, c, "tol") >= 0, cid
        elif kind in KINDS_ONE_BOUND:
            allowed = common | {"a", "bound"}
            _check_ref(cid, c["a"], studies, quantities, "scalar")
            _number(cid, c, "bound")
        elif kind in KINDS_SERIES:
            allowed = common | {"a"}
            _check_ref(cid, c["a"], studies, quantities, "series")
        else:  # monotone
            allowed = common | {"study", "cases", "quantity", "ordered_by"}
            study, cases = c["study"], c["cases"]
            assert study in studies and study != "table1", f"{cid}: unknown study {study}"
            assert isinstance(cases, list) and len(cases) >= 2 and len(set(cases)) == len(cases), cid
            for case in cases:
                assert case in studies[study]["cases"], f"{cid}: no case {case} in {study}"
            assert c["quantity"] in quantities and quantities[c["quantity"]]["kind"] == "scalar", cid
        assert set(c) <= allowed and common <= set(c), f"{cid}: fields {sorted(set(c) - allowed)}"
        if kind in KINDS_TWO and "b" in c:
            a, b = c["a"], c["b"]
            assert (a["study"], _cases(a), a["quantity"]) != (b["study"], _cases(b), b["quantity"]), cid


def test_claims_ordered_by_table1_follow_it(claims, values):
    for c in claims:
        if "ordered_by" not in c:
            continue
        order = c["ordered_by"]
        assert order["study"] == "table1" and order["quantity"] in TABLE1_INDEXES, c["id"]
        along = [values[("table1", case, order["quantity"])] for case in c["cases"]]
        assert along == sorted(along) and len(set(along)) == len(along), (c["id"], along)


def test_claims_cover_every_study(claims, studies):
    used = set()
    for c in claims:
        if c["kind"] in KINDS_MONOTONE:
            used.add(c["study"])
        for key in ("a", "b"):
            if isinstance(c.get(key), dict):
                used.add(c[key]["study"])
    # realisations and unload_reload carry only numbers (spreads, moduli) in the CSV.
    missing = set(studies) - used - {"table1", "realisations", "unload_reload"}
    assert not missing, missing


def _holds(c, values):
    """Evaluate a claim on the paper's own CSV values: True/False, or None when
    some operand has no paper value (series claims are never evaluable here)."""

    def get(study, case, q):
        return values.get((study, case, q))

    kind = c["kind"]
    if kind in KINDS_SERIES:
        return None
    if kind in KINDS_MONOTONE:
        vs = [get(c["study"], case, c["quantity"]) for case in c["cases"]]
        if None in vs:
            return None
        pairs = list(zip(vs, vs[1:]))
        return all(x < y for x, y in pairs) if kind == "monotone_increasing" else all(x > y for x, y in pairs)
    a = [get(c["a"]["study"], case, c["a"]["quantity"]) for case in _cases(c["a"])]
    if "b" in c:
        b = [get(c["b"]["study"], case, c["b"]["quantity"]) for case in _cases(c["b"])]
    elif kind == "within":
        b = [c["value"]]
    else:  # below, above: no second operand
        b = [0.0]
    if None in a or None in b:
        return None
    factor = c.get("factor", 1)
    test = {
        "greater": lambda x, y: x > factor * y,
        "less": lambda x, y: x < factor * y,
        "within": lambda x, y: abs(x - y) <= c["tol"] + 1e-12,
        "below": lambda x, _: x < c["bound"],
        "above": lambda x, _: x > c["bound"],
    }[kind]
    return all(test(x, y) for x in a for y in b)


def test_the_paper_passes_its_own_claims(claims, values):
    evaluated = {c["id"]: _holds(c, values) for c in claims}
    failed = [cid for cid, ok in evaluated.items() if ok is False]
    assert not failed, f"claims contradicted by the paper's own numbers: {failed}"
    assert sum(ok is True for ok in evaluated.values()) >= 10


# --------------------------------------------------------------------------- roles


def test_roles_comparison_targets_are_the_experiments(rows):
    for r in rows:
        assert (r["role"] == "comparison") == (r["set"] == "experiment"), r["id"]
        assert (r["role_reason"] == "") == (r["role"] == "pass_mark"), r["id"]


def test_contradicted_rows_state_the_computation_that_shows_it(rows):
    """The Rowe constant K = R_max/(1 + tan psi) stated in the reason of the
    mixture A rows is recomputed from the CSV's own values."""
    from triaxdem.paper_consistency import friction_angle_of_ratio, rowe_k

    v = {r["id"]: float(r["value"]) for r in rows}
    contradicted = {r["id"]: r["role_reason"] for r in rows if r["role"] == "contradicted"}
    assert set(contradicted) == {"mix_a_phi_max", "mix_a_psi_max", "sm_smooth_psi_max", "sm_rigid_psi_max"}
    k_a = rowe_k(v["mix_a_phi_max"], v["mix_a_psi_max"])
    assert f"K = {k_a:.2f}" in contradicted["mix_a_phi_max"]
    assert f"phi_f = {friction_angle_of_ratio(k_a):.1f} deg" in contradicted["mix_a_phi_max"]
    others = [
        rowe_k(v[f"{c}_phi_max"], v[f"{c}_psi_max"]) for c in ("c6_dense", "sm_rigid", "mix_b", "mix_c", "sm_membranes")
    ]
    assert k_a < 0.6 * min(others)  # far outside the paper's other cases
    assert f"K = {min(others):.2f}-{max(others):.2f}" in contradicted["mix_a_phi_max"]
    # the one SM baseline, given two psi values: scored once at their centre
    assert v["sm_base_psi_max"] == 0.5 * (v["sm_smooth_psi_max"] + v["sm_rigid_psi_max"])


def test_contacts_per_grain_are_the_stated_counts_over_the_stated_grain_count(rows):
    n_dense = 11000.0
    n_loose = n_dense * (1 + 0.53) / (1 + 0.79)  # the same box and grading at the loose void ratio
    counts = {("dense", "5pct"): 36751, ("dense", "25pct"): 30323, ("loose", "5pct"): 24219, ("loose", "25pct"): 25713}
    for (case, at), count in counts.items():
        r = _row(rows, f"c6_{case}_contacts_per_grain_at_{at}")
        grains = n_dense if case == "dense" else n_loose
        assert float(r["value"]) == pytest.approx(count / grains, abs=5e-5), r["id"]
        assert f"{count:,}" in r["source"], r["id"]
