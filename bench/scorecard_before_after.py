"""Rows of two scorecards side by side: what a change of definitions did.

    python bench/scorecard_before_after.py \
        --before <(git show b26c312:reproduction/paper/scorecard.csv) \
        --after reproduction/paper/scorecard.csv

prints a Markdown table of every row whose value, verdict or role differs
(a row present in one only is listed too), ids matched across a rename by
--rename OLD=NEW (contact counts became counts per grain).
"""

from __future__ import annotations

import argparse
import csv
import sys


def _read(path) -> dict[str, dict]:
    with open(path, newline="") as fh:
        return {r["id"]: r for r in csv.DictReader(fh)}


def _num(text):
    return None if text in ("", None) else float(text)


def _fmt(x):
    if x is None:
        return "–"
    return f"{x:.0f}" if abs(x) >= 1000 else f"{x:.4g}"


def _verdict(r):
    if r is None:
        return "–"
    if r.get("role", "pass_mark") != "pass_mark":
        return r["role"]
    return {"True": "within", "False": "**outside**"}.get(r["within"], "not measured")


def table(before: dict, after: dict, renames: dict[str, str]) -> list[str]:
    lines = [
        "| row | quantity | paper before → after | ours before | ours after | other reading | before | after |",
        "|---|---|---|---|---|---|---|---|",
    ]
    back = {new: old for old, new in renames.items()}
    ids = list(after) + [i for i in before if i not in after and renames.get(i) not in after]
    for rid in ids:
        a = after.get(rid)
        b = before.get(back.get(rid, rid))
        va, vb = (_num(a["ours"]) if a else None), (_num(b["ours"]) if b else None)
        same_value = va == vb or (va is not None and vb is not None and abs(va - vb) <= 1e-6 * max(1.0, abs(vb)))
        if a and b and same_value and _verdict(a) == _verdict(b) and a["paper"] == b["paper"]:
            continue
        row = a or b
        paper = _fmt(_num(b["paper"])) if b else "–"
        if a and (not b or a["paper"] != b["paper"]):
            paper += f" → {_fmt(_num(a['paper']))}"
        other = _fmt(_num(a.get("ours_alternative"))) if a else "–"
        cells = (rid, row["quantity"], paper, _fmt(vb), _fmt(va), other, _verdict(b), _verdict(a))
        lines.append("| " + " | ".join(cells) + " |")
    return lines


def main(argv=None) -> int:
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--before", required=True)
    p.add_argument("--after", required=True)
    p.add_argument("--rename", action="append", default=[], metavar="OLD=NEW")
    a = p.parse_args(argv)
    renames = dict(r.split("=", 1) for r in a.rename)
    print("\n".join(table(_read(a.before), _read(a.after), renames)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
