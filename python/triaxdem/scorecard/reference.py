"""The scorecard's reference files: the paper's numbers (paper_numbers.csv),
its claims (claims.yaml, checked against the quantities' vocabulary) and the
quantities (quantities.yaml); the studies' cases and a results folder's runs
(with the copies the job plan makes of a shared scene)."""

from __future__ import annotations

import csv
import math
from collections.abc import Mapping
from pathlib import Path

from .. import strict_yaml

REPO = Path(__file__).resolve().parents[3]
REFERENCE_DIR = REPO / "data-reference"
STUDIES_DIR = REPO / "studies"
NUMBERS_FILE = REFERENCE_DIR / "paper_numbers.csv"
CLAIMS_FILE = REFERENCE_DIR / "claims.yaml"
QUANTITIES_FILE = REFERENCE_DIR / "quantities.yaml"

STATUS_HOLDS, STATUS_FAILS, STATUS_UNCHECKABLE = "holds", "fails", "not checkable"
NO_RUN = "case not run at this scale"


class NotMeasurable(Exception):
    """A quantity that cannot be had from the given results, with the reason."""

    def __init__(self, quantity, reason):
        super().__init__(f"{quantity}: {reason}")
        self.quantity = quantity
        self.reason = reason


# --------------------------------------------------------------------------- reference files


def load_quantities(path=QUANTITIES_FILE) -> dict:
    """``{name: {kind, unit, definition}}`` of quantities.yaml."""
    data = strict_yaml.load(Path(path).read_text())
    if not isinstance(data, dict) or not isinstance(data.get("quantities"), dict):
        raise ValueError(f"{path}: expected a mapping under the key 'quantities'")
    for name, entry in data["quantities"].items():
        for key in ("kind", "unit"):
            if not isinstance(entry, dict) or key not in entry:
                raise ValueError(f"{path}: quantity {name!r}: missing key {key!r}")
    return data["quantities"]


NUMBER_COLUMNS = (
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
)


#: What a row of paper_numbers.csv is to the scorecard (column `role`): a
#: pass mark (counted in the headline), a comparison target (the experiments:
#: reported apart) or a number the paper contradicts (reported with the
#: computation in `role_reason`, not scored).
ROLE_PASS_MARK, ROLE_COMPARISON, ROLE_CONTRADICTED = "pass_mark", "comparison", "contradicted"
ROLES = (ROLE_PASS_MARK, ROLE_COMPARISON, ROLE_CONTRADICTED)


def _number_row(row, source) -> dict:
    rid = row.get("id", "?")
    for col in NUMBER_COLUMNS:
        if col not in row or row[col] is None:
            raise ValueError(f"{source}: row {rid!r}: missing column {col!r}")
    out = dict(row)
    for col in ("value", "tolerance"):
        try:
            out[col] = float(row[col])
        except (TypeError, ValueError):
            raise ValueError(f"{source}: row {rid!r}: column {col!r} is not a number ({row[col]!r})") from None
    out["role"] = row.get("role") or ROLE_PASS_MARK
    out["role_reason"] = row.get("role_reason") or ""
    if out["role"] not in ROLES:
        raise ValueError(f"{source}: row {rid!r}: column 'role' is {out['role']!r}, expected one of {', '.join(ROLES)}")
    if out["role"] != ROLE_PASS_MARK and not out["role_reason"]:
        raise ValueError(f"{source}: row {rid!r}: a {out['role']} row needs its role_reason")
    if out["tolerance_unit"] not in ("abs", "rel_pct"):
        raise ValueError(
            f"{source}: row {rid!r}: column 'tolerance_unit' is {out['tolerance_unit']!r}, expected 'abs' or 'rel_pct'"
        )
    return out


def load_numbers(path=NUMBERS_FILE) -> list[dict]:
    """The rows of paper_numbers.csv, ``value`` and ``tolerance`` as floats."""
    with open(path, newline="") as fh:
        return [_number_row(r, path) for r in csv.DictReader(fh)]


CLAIM_KINDS = {
    # kind: (required fields, optional fields)
    "greater": ({"a", "b"}, {"factor"}),
    "less": ({"a", "b"}, {"factor"}),
    "within": ({"a", "tol"}, {"b", "value"}),
    "monotone_increasing": ({"study", "cases", "quantity"}, {"ordered_by"}),
    "monotone_decreasing": ({"study", "cases", "quantity"}, {"ordered_by"}),
    "below": ({"a", "bound"}, set()),
    "above": ({"a", "bound"}, set()),
    "falls_during_loading": ({"a"}, set()),
    "rises_during_loading": ({"a"}, set()),
}
SERIES_KINDS = {"falls_during_loading", "rises_during_loading"}
CLAIM_COMMON = {"id", "text", "source", "kind"}


def _check_operand(op, where, vocabulary, want_series):
    if not isinstance(op, Mapping):
        raise ValueError(f"{where}: expected a mapping {{study, case, quantity}}, got {op!r}")
    for key in ("study", "case", "quantity"):
        if key not in op:
            raise ValueError(f"{where}: missing key {key!r}")
    extra = set(op) - {"study", "case", "quantity"}
    if extra:
        raise ValueError(f"{where}: unknown key(s) {sorted(extra)}")
    cases = op["case"] if isinstance(op["case"], list) else [op["case"]]
    if not cases or not all(isinstance(c, str) for c in cases):
        raise ValueError(f"{where}.case: expected a case name or a non-empty list of them, got {op['case']!r}")
    _check_quantity(op["quantity"], f"{where}.quantity", vocabulary, want_series)


def _check_quantity(q, where, vocabulary, want_series):
    if vocabulary is None:
        return
    if q not in vocabulary:
        raise ValueError(f"{where}: unknown quantity {q!r} (not in quantities.yaml)")
    kind = vocabulary[q].get("kind")
    if want_series and kind != "series":
        raise ValueError(f"{where}: {q!r} is a {kind} quantity; this kind of claim needs a series")
    if not want_series and kind != "scalar":
        raise ValueError(f"{where}: {q!r} is a {kind} quantity; this kind of claim needs a scalar")


def _is_number(x):
    return isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x)


def validate_claims(claims, source="claims.yaml", vocabulary=None) -> list[dict]:
    """Check the claims' format (README.md of data-reference); raise ValueError
    naming ``source``, the claim and the key on the first problem."""
    if not isinstance(claims, list):
        raise ValueError(f"{source}: 'claims' must be a list, got {type(claims).__name__}")
    seen = set()
    for i, c in enumerate(claims):
        if not isinstance(c, Mapping):
            raise ValueError(f"{source}: claim #{i}: expected a mapping, got {c!r}")
        cid = c.get("id", f"#{i}")
        where = f"{source}: claim {cid!r}"
        for key in ("id", "kind"):
            if key not in c:
                raise ValueError(f"{where}: missing key {key!r}")
        if cid in seen:
            raise ValueError(f"{where}: duplicate id")
        seen.add(cid)
        kind = c["kind"]
        if kind not in CLAIM_KINDS:
            raise ValueError(f"{where}: unknown kind {kind!r} (known kinds: {', '.join(CLAIM_KINDS)})")
        required, optional = CLAIM_KINDS[kind]
        for key in sorted(required):
            if key not in c:
                raise ValueError(f"{where}: kind {kind!r} needs key {key!r}")
        extra = set(c) - required - optional - CLAIM_COMMON
        if extra:
            raise ValueError(f"{where}: key(s) {sorted(extra)} not used by kind {kind!r}")
        if kind == "within" and ("b" in c) == ("value" in c):
            raise ValueError(f"{where}: kind 'within' needs exactly one of the keys 'b' and 'value'")
        for key in ("factor", "tol", "bound", "value"):
            if key in c and not _is_number(c[key]):
                raise ValueError(f"{where}.{key}: expected a number, got {c[key]!r}")
        if "tol" in c and c["tol"] < 0:
            raise ValueError(f"{where}.tol: must not be negative ({c['tol']})")
        for key in ("a", "b"):
            if key in c:
                _check_operand(c[key], f"{where}.{key}", vocabulary, kind in SERIES_KINDS)
        if kind.startswith("monotone_"):
            cases = c["cases"]
            if not isinstance(cases, list) or len(cases) < 2 or not all(isinstance(x, str) for x in cases):
                raise ValueError(f"{where}.cases: expected a list of at least two case names, got {cases!r}")
            if not isinstance(c["study"], str):
                raise ValueError(f"{where}.study: expected a study name, got {c['study']!r}")
            _check_quantity(c["quantity"], f"{where}.quantity", vocabulary, False)
    return claims


def load_claims(path=CLAIMS_FILE, quantities_path=QUANTITIES_FILE) -> list[dict]:
    """The claims of claims.yaml, checked (see :func:`validate_claims`)."""
    data = strict_yaml.load(Path(path).read_text())
    if not isinstance(data, Mapping) or "claims" not in data:
        raise ValueError(f"{path}: expected a mapping with the key 'claims'")
    vocabulary = load_quantities(quantities_path) if quantities_path else None
    return validate_claims(data["claims"], str(path), vocabulary)


def study_cases(study, studies_dir=STUDIES_DIR) -> list[str]:
    """The cases of studies/<study>.yaml, in file order."""
    path = Path(studies_dir) / f"{study}.yaml"
    if not path.exists():
        raise NotMeasurable(study, f"no study file {path}")
    cases = (strict_yaml.load(path.read_text()) or {}).get("cases")
    if not isinstance(cases, Mapping):
        raise ValueError(f"{path}: missing mapping 'cases'")
    return list(cases)


def collect_results(directory) -> dict:
    """``{(study, case): path}`` of every ``<directory>/<study>/<case>/result.h5``."""
    out = {}
    for path in sorted(Path(directory).glob("*/*/result.h5")):
        out[(path.parent.parent.name, path.parent.name)] = path
    return out


def with_copies(found: dict, scale: str | None) -> dict:
    """`found` ({(study, case): path}) and every case of the scale whose scene
    is one of theirs (the workflow runs a scene once and copies its result:
    triaxdem.plan), pointed at that result; `found` alone for no scale
    or a scale the workflow does not know."""
    out = dict(found)
    if not scale:
        return out
    from .. import plan as job_plan

    plan = job_plan.of()
    try:
        _, runs = plan.jobs(scale, plan.paper_studies)
    except job_plan.UnknownScale:
        return out
    for job in runs:
        group = [tuple(job.name.split("/", 1))] + [tuple(c.split("/", 1)) for c in job.copies]
        have = next((out[k] for k in group if k in out), None)
        if have is not None:
            for k in group:
                out.setdefault(k, have)
    return out
