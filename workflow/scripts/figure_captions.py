"""Captions of the workflow's figures and tables: the docstring of the script
that draws each product (figures/<stem>.py; study_overview.py for
overview_<study>). Light (standard library only): rules/figures.smk reads it
for the captions of `snakemake --report`, make_report.py for the report page."""

import ast
import re
from pathlib import Path

FIGURE_DIR = Path(__file__).resolve().parents[2] / "figures"


def caption(stem: str) -> str:
    """The caption of a product, one paragraph per docstring paragraph; "" if
    no script draws it."""
    study = None
    if stem.startswith("overview_"):
        stem, study = "study_overview", stem[len("overview_") :]
    script = FIGURE_DIR / f"{stem}.py"
    if not script.exists():
        return ""
    doc = ast.get_docstring(ast.parse(script.read_text())) or ""
    paragraphs = [" ".join(p.split()) for p in re.split(r"\n\s*\n", doc) if p.strip()]
    if study and paragraphs:
        paragraphs[0] = f"Study `{study}`. " + paragraphs[0]
    return "\n\n".join(paragraphs)


def rst_caption(stem: str) -> str:
    """caption() as reStructuredText plain text (its markup characters escaped),
    for workflow/report/figure.rst."""
    return re.sub(r"([\\`*_|])", r"\\\1", caption(stem))
