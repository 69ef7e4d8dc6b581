"""Scoring the paper's numbers: each row of paper_numbers.csv measured, set
against its value within its tolerance, or said not measurable and why."""

from __future__ import annotations

from collections.abc import Mapping

from .measures import Measurer
from .quantities import SHAPE_INDEXES, _run
from .reference import STUDIES_DIR, NotMeasurable, _number_row, load_quantities

# --------------------------------------------------------------------------- scoring numbers


# A number is geometry when it follows from the grains' shapes alone (the
# shape indexes of Table I: no simulation), simulation otherwise. The
# headline counts the simulation numbers; geometry is reported apart.
KIND_SIMULATION, KIND_GEOMETRY = "simulation", "geometry"


def number_kind(quantity) -> str:
    return KIND_GEOMETRY if quantity in SHAPE_INDEXES else KIND_SIMULATION


def tolerance_of(row) -> float:
    """The half width t of a number's acceptance interval, in its unit."""
    t = float(row["tolerance"])
    return t if row["tolerance_unit"] == "abs" else t * abs(float(row["value"])) / 100.0


#: Counts over the whole specimen scale with its grains: a run is set against
#: the paper's number only at the paper's specimen size (sec. 3.1, fig. 6: the
#: 10 cm cube). Claims that compare two runs of one scale use them at any size;
#: the coordination number is the per-grain comparison.
SPECIMEN_COUNTS = {"n_contacts_at_5pct", "n_contacts_at_25pct"}
PAPER_COUNT_SIDE_M = 0.10


def _check_count_comparable(quantity, entry):
    if quantity not in SPECIMEN_COUNTS or isinstance(entry, Mapping) or entry is None:
        return
    run = _run(entry)
    try:
        side = float(run.scene["specimen"]["side_m"])
    except (KeyError, TypeError, ValueError):
        raise NotMeasurable(quantity, f"{run.path}: scene_yaml has no specimen.side_m") from None
    if abs(side - PAPER_COUNT_SIDE_M) > 1e-3 * PAPER_COUNT_SIDE_M:
        raise NotMeasurable(
            quantity,
            f"a count over the whole specimen: the paper's is of its "
            f"{100 * PAPER_COUNT_SIDE_M:g} cm cube, this run's cube is {100 * side:g} cm "
            "(the coordination number compares per grain)",
        )


def score_numbers(
    results_by_study_case, numbers, shape_library=None, studies_dir=STUDIES_DIR, source="paper_numbers.csv"
) -> list[dict]:
    """Score every reference number against the results.

    Returns one dict per number: id, quantity, unit, set, study, case, role
    (pass_mark, comparison or contradicted) and role_reason, paper, ours
    (None if not measurable), difference (ours − paper), tolerance (the half
    width, in the unit), within (True/False, None if not measured), reason
    (why not measurable, else ""), and ours_alternative: the value in the
    other reading, for a quantity whose quantities.yaml entry names an
    `alternative` (None otherwise or if not measurable).
    """
    m = (
        results_by_study_case
        if isinstance(results_by_study_case, Measurer)
        else Measurer(results_by_study_case, shape_library, studies_dir)
    )
    other = m.other_reading()
    with_alternative = {name for name, q in load_quantities().items() if q.get("alternative")}
    rows = []
    for raw in numbers:
        n = _number_row(raw, source)
        row = {k: n[k] for k in ("id", "quantity", "unit", "set", "study", "case", "role", "role_reason")}
        row["kind"] = number_kind(n["quantity"])
        row.update(paper=n["value"], tolerance=tolerance_of(n), ours=None, difference=None, within=None, reason="")
        row["ours_alternative"] = None
        if n["quantity"] in with_alternative:
            try:
                row["ours_alternative"] = other.value(n["quantity"], n["study"], n["case"])
            except NotMeasurable:
                pass
        try:
            _check_count_comparable(n["quantity"], m.results.get((n["study"], n["case"])))
            ours = m.value(n["quantity"], n["study"], n["case"])
        except NotMeasurable as err:
            row["reason"] = err.reason
        else:
            diff = ours - n["value"]
            row.update(ours=ours, difference=diff, within=bool(abs(diff) <= row["tolerance"] * (1 + 1e-12) + 1e-300))
        rows.append(row)
    return rows
