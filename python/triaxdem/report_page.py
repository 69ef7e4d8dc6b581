"""The layout of a report page (results/<scale>/report.md, a record's
report.md) around its scorecard: the page opens with the scorecard figure
(figures/scorecard_figure.py) and a short table per study (ours, paper,
within), the scorecard's full tables after; and every figure on the page says
which runs it is drawn from. Works on the page's Markdown and the scorecard
CSV beside it, so the workflow (workflow/scripts/make_report.py) and a
record (``python -m triaxdem.record draw``) lay out a page the same way; a
page laid out again gets the same text.

The CSV columns read: id, quantity, unit, set, kind, study, case, paper,
ours, within, and `role` where the CSV has it (pass_mark, comparison,
contradicted); without `role`, a pass mark is a row of kind `simulation`
whose set is not `experiment`. A row with no `ours` is not measurable."""

from __future__ import annotations

import csv
import re
from pathlib import Path

import yaml

REPO = Path(__file__).resolve().parents[2]
BEGIN = "<!-- scorecard at a glance (triaxdem.report_page; remade with the page, not edited) -->"
END = "<!-- end of the scorecard at a glance -->"
DRAWN = "Drawn from: "
#: a run's link on a page: [...](<where>/study/case/result.h5) (a record's: runs/study/case/result.h5)
RUN_LINK = re.compile(r"\]\(((?:[^()\s]*/)?([\w.-]+)/([\w.-]+)/result\.h5)\)")
IMAGE = re.compile(r"^!\[[^\]]*\]\(((?:figures|tables)/([\w.-]+)\.png)\)$")


def read_rows(path) -> list[dict]:
    with open(path, newline="") as fh:
        return list(csv.DictReader(fh))


def role(row: dict) -> str:
    """pass_mark, comparison or contradicted; geometry for the shape indexes."""
    if row.get("kind") == "geometry":
        return "geometry"
    if row.get("role"):
        return row["role"]
    return "comparison" if row.get("set") == "experiment" else "pass_mark"


def figure_name(page_stem: str) -> str:
    """The scorecard figure's stem of a page: report -> scorecard,
    report_so_far -> scorecard_so_far (rule scorecard_figure)."""
    return "scorecard" + page_stem.removeprefix("report")


def _number(text: str, unit: str) -> str:
    if not text:
        return "–"
    v = float(text)
    s = f"{v:.3g}" if abs(v) < 1000 else f"{v:.0f}"
    return s + ("" if unit == "1" else f" {unit}")


def page_runs(text: str) -> list[tuple[str, str, str]]:
    """(link, study, case) of every run the page links, in order, once each."""
    seen = {}
    for m in RUN_LINK.finditer(text):
        seen.setdefault((m.group(2), m.group(3)), m.group(1))
    return [(link, s, c) for (s, c), link in seen.items()]


def _links(runs) -> str:
    return ", ".join(f"[{s}/{c}]({link})" for link, s, c in runs)


def _short_table(header, rows, cells, miss) -> list[str]:
    """A Markdown table: `cells(row)` then the verdict (yes, or `miss`)."""
    out = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    for r in rows:
        out.append("| " + " | ".join((*cells(r), "yes" if r["within"] == "True" else miss)) + " |")
    return out + [""]


def glance(rows: list[dict], figure: str, runs) -> list[str]:
    """The block that opens the scorecard: its figure, the runs it is drawn
    from, and a short table per study of the pass marks measured."""
    out = [BEGIN, "", f"![The scorecard as a figure]({figure})", ""]
    if runs:
        out += [DRAWN + _links(runs), ""]
    out += [
        "Each pass mark as (ours − paper) / tolerance; the band ±1 is within tolerance. The short tables below "
        "give each study's pass marks measured at this scale; the full tables (every number, its tolerance and "
        "difference; the claims) follow them.",
        "",
    ]
    by_study = {}
    for r in rows:
        if role(r) == "pass_mark":
            by_study.setdefault(r["study"], []).append(r)
    for study, group in by_study.items():
        measured = [r for r in group if r["ours"]]
        n_in = sum(r["within"] == "True" for r in measured)
        head = f"#### {study}: {n_in} of {len(measured)} within tolerance"
        if len(group) > len(measured):
            head += f" ({len(group) - len(measured)} not measurable at this scale)"
        out += [head, ""]
        if measured:
            out += _short_table(
                ("case", "quantity", "ours", "paper", "within"),
                measured,
                lambda r: (r["case"], r["quantity"], _number(r["ours"], r["unit"]), _number(r["paper"], r["unit"])),
                miss="**no**",
            )
    others = [r for r in rows if role(r) in ("comparison", "contradicted") and r["ours"]]
    if others:
        out += ["#### Not pass marks: comparison targets and rows the paper contradicts", ""]
        out += _short_table(
            ("study/case", "quantity", "role", "ours", "paper", "within"),
            others,
            lambda r: (
                f"{r['study']}/{r['case']}",
                r["quantity"],
                role(r),
                _number(r["ours"], r["unit"]),
                _number(r["paper"], r["unit"]),
            ),
            miss="no",
        )
    geometry = [r for r in rows if role(r) == "geometry" and r["ours"]]
    if geometry:
        n_in = sum(r["within"] == "True" for r in geometry)
        out += [f"Geometry (Table I's shape indexes): {n_in} of {len(geometry)} within tolerance.", ""]
    return [*out, END]


def lead(text: str, rows: list[dict], figure: str) -> str:
    """The page with the glance block right after the scorecard's headline
    (the first line in bold), an earlier block replaced; unchanged without a
    headline."""
    text = re.sub(re.escape(BEGIN) + r".*?" + re.escape(END) + r"\n\n?", "", text, flags=re.S)
    m = re.search(r"^\*\*.+\*\*\n", text, flags=re.M)
    if m is None:
        return text
    block = "\n".join(glance(rows, figure, page_runs(text)))
    head, tail = text[: m.end()], text[m.end() :].lstrip("\n")
    return f"{head}\n{block}\n\n{tail}"


def feeding_studies() -> dict[str, list[str]]:
    """{figure id: studies that list it under `figures:`} (studies/*.yaml)."""
    out = {}
    for p in sorted((REPO / "studies").glob("*.yaml")):
        if p.stem == "base_sets":
            continue
        for f in (yaml.safe_load(p.read_text()) or {}).get("figures") or []:
            out.setdefault(f, []).append(p.stem)
    return out


def drawn_from(stem: str, runs, feeding=None) -> str:
    """The runs a figure of the page is drawn from, as a line of links."""
    feeding = feeding_studies() if feeding is None else feeding
    if stem.startswith("overview_"):
        studies = [stem.removeprefix("overview_")]
    elif stem.startswith(("table2_", "scorecard")):
        studies = None  # every run of the page
    else:
        studies = feeding.get(stem[:6] if stem.startswith("table1") else stem[:5], [])
    chosen = [r for r in runs if studies is None or r[1] in studies]
    if not chosen:
        return DRAWN + "no run (the solver's shape library or contact-law driver alone)."
    return DRAWN + _links(chosen)


def link_runs(text: str) -> str:
    """Every figure image on the page followed by the line of the runs it is
    drawn from (an earlier such line replaced)."""
    runs = page_runs(text)
    feeding = feeding_studies()
    lines = text.split("\n")
    out = []
    i = 0
    while i < len(lines):
        line = lines[i]
        out.append(line)
        m = IMAGE.match(line)
        i += 1
        if m:
            j = i
            while j < len(lines) and not lines[j].strip():
                j += 1
            if j < len(lines) and lines[j].startswith(DRAWN):
                i = j + 1  # the earlier line, replaced
            out += ["", drawn_from(m.group(2), runs, feeding)]
    return "\n".join(out)


def lay_out(text: str, rows: list[dict] | None, figure: str) -> str:
    """lead (when there are scorecard rows), then link_runs."""
    if rows is not None:
        text = lead(text, rows, figure)
    return link_runs(text)
