"""The scorecard written: its summary line, the Markdown section, the CSVs of
the numbers and claims, and the command line (python -m triaxdem.scorecard)."""

from __future__ import annotations

import argparse
import csv
import os
from pathlib import Path

from .claims import _fmt, check_claims
from .measures import Measurer
from .reference import (
    CLAIMS_FILE,
    NUMBERS_FILE,
    ROLE_COMPARISON,
    ROLE_CONTRADICTED,
    ROLE_PASS_MARK,
    STATUS_FAILS,
    STATUS_HOLDS,
    STATUS_UNCHECKABLE,
    STUDIES_DIR,
    collect_results,
    load_claims,
    load_numbers,
    with_copies,
)
from .scoring import KIND_GEOMETRY, KIND_SIMULATION, number_kind, score_numbers

# --------------------------------------------------------------------------- writing


def _kind_of(row):
    return row.get("kind") or number_kind(row["quantity"])


def role_of(row) -> str:
    return row.get("role") or ROLE_PASS_MARK


def _count(number_rows, kind, role=ROLE_PASS_MARK):
    rows = [r for r in number_rows if _kind_of(r) == kind and role_of(r) == role]
    measured = [r for r in rows if r["ours"] is not None]
    return sum(1 for r in measured if r["within"]), len(measured), len(rows) - len(measured)


def summary_line(number_rows, claim_rows) -> str:
    """'12 of 40 pass marks within tolerance (47 not measurable at this
    scale); apart: comparison targets (the experiment) 1 of 4 within, 4 rows
    the paper contradicts; geometry: 36 of 39 shape indexes within
    tolerance; 5 of 9 checkable claims hold (30 not checkable)'. Only the
    simulation pass marks count in the first number; the parts on comparison
    targets, contradicted rows and geometry are left out when there are none."""
    within, measured, unmeasured = _count(number_rows, KIND_SIMULATION)
    g_within, g_measured, g_unmeasured = _count(number_rows, KIND_GEOMETRY)
    c_within, c_measured, _ = _count(number_rows, KIND_SIMULATION, ROLE_COMPARISON)
    contradicted = sum(1 for r in number_rows if role_of(r) == ROLE_CONTRADICTED)
    checkable = [r for r in claim_rows if r["status"] != STATUS_UNCHECKABLE]
    holds = sum(1 for r in checkable if r["status"] == STATUS_HOLDS)
    apart = []
    if c_measured:
        apart.append(f"comparison targets (the experiment) {c_within} of {c_measured} within")
    if contradicted:
        apart.append(f"{contradicted} rows the paper contradicts")
    geometry = ""
    if g_measured or g_unmeasured:
        geometry = f"geometry: {g_within} of {g_measured} shape indexes within tolerance"
        geometry += f" ({g_unmeasured} not measured); " if g_unmeasured else "; "
    return (
        f"{within} of {measured} pass marks within tolerance "
        f"({unmeasured} not measurable at this scale); "
        + (f"apart: {', '.join(apart)}; " if apart else "")
        + f"{geometry}{holds} of {len(checkable)} checkable claims hold "
        f"({len(claim_rows) - len(checkable)} not checkable)"
    )


def _cell(text):
    return str(text).replace("|", "\\|").replace("\n", " ")


def _number_table(rows, with_reason=False):
    head = "| id | quantity | study/case | set | paper | ours | ours − paper | ± tol | within | other reading |"
    rule = "|---|---|---|---|---|---|---|---|---|---|"
    if with_reason:
        head, rule = head + " why not scored |", rule + "---|"
    lines = [head, rule]
    for r in rows:
        unit = "" if r["unit"] == "1" else f" {r['unit']}"
        within = "–" if r["ours"] is None else ("yes" if r["within"] else "**no**")
        line = (
            f"| {r['id']} | {r['quantity']} | {r['study']}/{r['case']} | {r['set']} | "
            f"{_fmt(r['paper'])}{unit} | {_fmt(r['ours'])} | {_fmt(r['difference'])} | "
            f"{_fmt(r['tolerance'])} | {within} | {_fmt(r.get('ours_alternative'))} |"
        )
        if with_reason:
            line += f" {_cell(r.get('role_reason', ''))} |"
        lines.append(line)
    return lines + [""]


def markdown_section(number_rows, claim_rows, scale=None, heading="##") -> str:
    """The scorecard as Markdown: the summary line first, then the tables:
    pass marks, comparison targets, rows the paper contradicts, geometry,
    claims, numbers not measured."""
    sub = heading + "#"
    title = f"{heading} Reproduction scorecard" + (f" (scale `{scale}`)" if scale else "")
    lines = [
        title,
        "",
        f"**{summary_line(number_rows, claim_rows)}**",
        "",
        "Paper values from `data-reference/paper_numbers.csv` and claims from `data-reference/claims.yaml`, "
        "measured as `data-reference/quantities.yaml` defines them, each definition with its source "
        "(`python -m triaxdem.scorecard`). Strains are YADE's logarithmic ones (ε1 = ln(h0/h), "
        "εv = ln(V/V0)). A number is within tolerance if |ours − paper| ≤ tol. The headline counts pass "
        "marks only: Wu's (1992) experiments are comparison targets, and a number the paper contradicts "
        "is reported with the computation that shows it, not scored. *Other reading*: the value under "
        "the definition the sources leave open (quantities.yaml's `alternative`: engineering strains, "
        "the contractancy tangent's minimum, maps to the walls). Energies of the loading stage count work "
        "and dissipation from ε1 = 0; contact counts are member–member contact points, per grain.",
        "",
    ]
    measured = [r for r in number_rows if r["ours"] is not None]
    unmeasured = [r for r in number_rows if r["ours"] is None]
    sets = {}
    for r in measured:
        if _kind_of(r) == KIND_SIMULATION and role_of(r) == ROLE_PASS_MARK:
            sets.setdefault(r["set"], []).append(bool(r["within"]))
    if sets:
        lines += [
            "Pass marks within tolerance by set: "
            + "; ".join(f"{name} {sum(v)} of {len(v)}" for name, v in sets.items())
            + ".",
            "",
        ]
    if not measured:
        lines += [f"{sub} Numbers measured (0)", "", "No number could be measured.", ""]
    groups = (
        ("Pass marks measured", lambda r: _kind_of(r) == KIND_SIMULATION and role_of(r) == ROLE_PASS_MARK, False),
        (
            "Comparison targets measured (Wu's experiments; not pass marks)",
            lambda r: _kind_of(r) == KIND_SIMULATION and role_of(r) == ROLE_COMPARISON,
            False,
        ),
        (
            "Geometry: shape indexes measured (Table I, from the grains' shapes alone)",
            lambda r: _kind_of(r) == KIND_GEOMETRY,
            False,
        ),
    )
    for heading_text, keep, reason in groups:
        rows = [r for r in measured if keep(r)]
        if rows:
            lines += [f"{sub} {heading_text} ({len(rows)})", ""] + _number_table(rows, reason)
    contradicted = [r for r in number_rows if role_of(r) == ROLE_CONTRADICTED]
    if contradicted:
        lines += [
            f"{sub} Rows the paper contradicts (reported, not scored) ({len(contradicted)})",
            "",
        ] + _number_table(contradicted, with_reason=True)
    lines += [
        f"{sub} Claims",
        "",
        "| id | kind | claim | status | numbers | missing |",
        "|---|---|---|---|---|---|",
    ]
    for r in claim_rows:
        status = {STATUS_HOLDS: "holds", STATUS_FAILS: "**fails**"}.get(r["status"], "not checkable")
        lines.append(
            f"| {r['id']} | {r['kind']} | {_cell(r['text'])} | {status} | {_cell(r['numbers']) or '–'} | "
            f"{_cell(r['reason']) or '–'} |"
        )
    unscored = [r for r in unmeasured if role_of(r) != ROLE_CONTRADICTED]
    lines += ["", f"{sub} Numbers not measured ({len(unscored)})", ""]
    if unscored:
        lines += ["| id | quantity | study/case | role | paper | why not |", "|---|---|---|---|---|---|"]
        for r in unscored:
            unit = "" if r["unit"] == "1" else f" {r['unit']}"
            lines.append(
                f"| {r['id']} | {r['quantity']} | {r['study']}/{r['case']} | {role_of(r)} | "
                f"{_fmt(r['paper'])}{unit} | {_cell(r['reason'])} |"
            )
    return "\n".join(lines) + "\n"


NUMBER_CSV_COLUMNS = (
    "id",
    "quantity",
    "unit",
    "set",
    "kind",
    "study",
    "case",
    "paper",
    "ours",
    "difference",
    "tolerance",
    "within",
    "reason",
    "role",
    "role_reason",
    "ours_alternative",
)
CLAIM_CSV_COLUMNS = ("id", "kind", "status", "numbers", "reason", "text")


def _csv_value(v):
    if v is None:
        return ""
    if isinstance(v, float):
        return repr(round(v, 10))
    return v


def write_csv(number_rows, path, columns=NUMBER_CSV_COLUMNS):
    with open(path, "w", newline="") as fh:
        w = csv.writer(fh)
        w.writerow(columns)
        for r in number_rows:
            w.writerow([_csv_value(r.get(c)) for c in columns])


def build(
    results_by_study_case,
    shape_library=None,
    numbers_path=NUMBERS_FILE,
    claims_path=CLAIMS_FILE,
    studies_dir=STUDIES_DIR,
):
    """(number rows, claim rows) of the reference files against the results."""
    m = Measurer(results_by_study_case, shape_library, studies_dir)
    number_rows = score_numbers(m, load_numbers(numbers_path), source=str(numbers_path))
    claims = load_claims(claims_path)
    return number_rows, check_claims(m, claims, source=str(claims_path))


def write_outputs(number_rows, claim_rows, output, scale=None):
    """Write the Markdown section to ``output`` and the CSVs beside it; the paths."""
    out = Path(output)
    stem = out.with_suffix("")
    paths = (out, Path(f"{stem}.csv"), Path(f"{stem}_claims.csv"))
    for p, write in zip(
        paths,
        (
            lambda p: p.write_text(markdown_section(number_rows, claim_rows, scale)),
            lambda p: write_csv(number_rows, p),
            lambda p: write_csv(claim_rows, p, CLAIM_CSV_COLUMNS),
        ),
    ):
        tmp = p.with_name(p.name + ".tmp")
        write(tmp)
        os.replace(tmp, p)
    return paths


DESCRIPTION = "The reproduction scorecard: our results against the paper's numbers and claims."


def main(argv=None) -> int:
    p = argparse.ArgumentParser(
        prog="python -m triaxdem.scorecard",
        description=DESCRIPTION,
    )
    p.add_argument("--scale", default=None, help="scale name shown in the heading (smoke, fast, paper)")
    p.add_argument("--results", required=True, help="directory results/<scale> holding <study>/<case>/result.h5")
    p.add_argument(
        "--shape-library",
        default=None,
        help="shape library for the Table I indexes (default: RESULTS/figures/shape_library.h5 if present)",
    )
    p.add_argument("--numbers", default=str(NUMBERS_FILE), help="paper_numbers.csv")
    p.add_argument("--claims", default=str(CLAIMS_FILE), help="claims.yaml")
    p.add_argument("-o", "--output", required=True, help="Markdown file (CSVs are written beside it)")
    a = p.parse_args(argv)
    if not Path(a.results).is_dir():
        p.error(f"--results {a.results}: not a directory")
    library = a.shape_library or Path(a.results) / "figures" / "shape_library.h5"
    found = with_copies(collect_results(a.results), a.scale)  # the scale's copies of a run, where it has one
    number_rows, claim_rows = build(found, library, a.numbers, a.claims)
    write_outputs(number_rows, claim_rows, a.output, a.scale)
    print(summary_line(number_rows, claim_rows))
    return 0
