"""The README as a front page: short (at most README_MAX_LINES lines and
README_MAX_CHARS characters), its picture a record's drawing
(figures/readme_figure.py through `python -m triaxdem.record draw`; test_record.py
checks the committed PNG against a fresh drawing), and its Status table the one
`python -m triaxdem.record readme-status` makes from the records, on the first
screen: before the Quick start."""

import re

from cli_helpers import REPO
from triaxdem import record

README_MAX_LINES = 130
README_MAX_CHARS = 11_000


def readme():
    return (REPO / "README.md").read_text(encoding="utf-8")


def test_the_readme_is_short():
    text = readme()
    assert len(text.splitlines()) <= README_MAX_LINES, len(text.splitlines())
    assert len(text) <= README_MAX_CHARS, len(text)


def test_the_status_table_is_made_from_the_records():
    text = readme()
    assert record.STATUS_BEGIN in text and record.STATUS_END in text
    block = text[text.index(record.STATUS_BEGIN) : text.index(record.STATUS_END) + len(record.STATUS_END)]
    assert block == record.readme_status(), "run: .venv/bin/python -m triaxdem.record readme-status, paste it"


def test_the_first_screen_shows_the_picture_and_each_records_headline():
    import json

    first = readme().split("\n## Quick start", 1)[0]
    images = re.findall(r"!\[[^\]]*\]\(([^)]+)\)", first)
    assert images and images[0] == f"reproduction/paper/{record.README_PNG}", images
    assert (REPO / images[0]).exists()
    for rec in sorted((REPO / "reproduction").glob("*/record.json")):
        headline = json.loads(rec.read_text()).get("scorecard")
        if headline:
            assert headline in first, rec.parent.name
