"""Checking the paper's claims: each claim of claims.yaml evaluated on the
measured quantities (holds, fails, not checkable) with the numbers it used."""

from __future__ import annotations

import numpy as np

from .measures import Measurer
from .quantities import LATE_WINDOW, STRAIN_SLACK
from .reference import (
    SERIES_KINDS,
    STATUS_FAILS,
    STATUS_HOLDS,
    STATUS_UNCHECKABLE,
    STUDIES_DIR,
    NotMeasurable,
    validate_claims,
)

# --------------------------------------------------------------------------- checking claims


def _fmt(x, digits=4):
    """A number for a table: integers of 1000 and more in full, else `digits` significant digits."""
    if x is None:
        return "–"
    x = float(x)
    if abs(x) >= 1000:
        return f"{x:.0f}"
    return f"{x:.{digits}g}"


def _label(study, case, quantity):
    return f"{study}/{case} {quantity}"


def _cases(op):
    return op["case"] if isinstance(op["case"], list) else [op["case"]]


def _operand(m, op):
    """[(label, value or None, reason)] for each case of an operand."""
    out = []
    for c in _cases(op):
        label = _label(op["study"], c, op["quantity"])
        try:
            out.append((label, m.value(op["quantity"], op["study"], c), None))
        except NotMeasurable as err:
            out.append((label, None, err.reason))
    return out


def _verdict(claim, checks, missing, known=()):
    """Row of a claim from its evaluated checks [(ok, text)], missing operands
    [(label, reason)] and the operand values that were had [(label, value)]."""
    failed = [t for ok, t in checks if not ok]
    if failed:
        status = STATUS_FAILS
    elif missing:
        status = STATUS_UNCHECKABLE
    else:
        status = STATUS_HOLDS
    reason = "; ".join(f"missing {label} ({why})" for label, why in missing)
    return {
        "id": claim["id"],
        "kind": claim["kind"],
        "text": claim.get("text", ""),
        "status": status,
        "numbers": "; ".join(t for _, t in checks) or "; ".join(f"{lab} = {_fmt(v)}" for lab, v in known),
        "reason": reason,
        "missing": [lab for lab, _ in missing],
        "checks": [{"ok": ok, "text": t} for ok, t in checks],
    }


def _check_binary(claim, m):
    kind = claim["kind"]
    a = _operand(m, claim["a"])
    if kind in ("greater", "less", "within") and "b" in claim:
        b = _operand(m, claim["b"])
    elif kind == "within":
        b = [(f"value {_fmt(claim['value'])}", float(claim["value"]), None)]
    else:  # below, above
        b = [(f"bound {_fmt(claim['bound'])}", float(claim["bound"]), None)]
    missing = [(lab, why) for lab, v, why in a + b if v is None]
    checks = []
    factor = float(claim.get("factor", 1))
    for la, va, _ in a:
        for lb, vb, _ in b:
            if va is None or vb is None:
                continue
            if kind == "greater":
                ok = va > factor * vb
                rhs = f"{_fmt(factor)}·{_fmt(vb)}" if factor != 1 else _fmt(vb)
                checks.append((ok, f"{la} {_fmt(va)} {'>' if ok else '≤'} {rhs} ({lb})"))
            elif kind == "less":
                ok = va < factor * vb
                rhs = f"{_fmt(factor)}·{_fmt(vb)}" if factor != 1 else _fmt(vb)
                checks.append((ok, f"{la} {_fmt(va)} {'<' if ok else '≥'} {rhs} ({lb})"))
            elif kind == "within":
                d = abs(va - vb)
                ok = d <= float(claim["tol"]) * (1 + 1e-12)
                other = _fmt(vb) if "b" not in claim else f"{lb} {_fmt(vb)}"
                checks.append(
                    (ok, f"|{la} {_fmt(va)} − {other}| = {_fmt(d)} {'≤' if ok else '>'} tol {_fmt(claim['tol'])}")
                )
            elif kind == "below":
                ok = va < vb
                checks.append((ok, f"{la} {_fmt(va)} {'<' if ok else '≥'} {_fmt(vb)}"))
            else:  # above
                ok = va > vb
                checks.append((ok, f"{la} {_fmt(va)} {'>' if ok else '≤'} {_fmt(vb)}"))
    known = [(lab, v) for lab, v, _ in a + (b if "b" in claim else []) if v is not None]
    return _verdict(claim, checks, missing, known)


def _check_monotone(claim, m):
    rising = claim["kind"] == "monotone_increasing"
    values = _operand(m, {"study": claim["study"], "case": claim["cases"], "quantity": claim["quantity"]})
    missing = [(lab, why) for lab, v, why in values if v is None]
    have = [(lab.split(" ")[0].split("/", 1)[1], v) for lab, v, _ in values if v is not None]
    checks = []
    # Strict monotony is transitive: consecutive *available* cases must already be in order.
    for (c0, v0), (c1, v1) in zip(have, have[1:]):
        ok = v1 > v0 if rising else v1 < v0
        sign = ("<" if ok else "≥") if rising else (">" if ok else "≤")
        checks.append((ok, f"{claim['study']} {claim['quantity']}: {c0} {_fmt(v0)} {sign} {c1} {_fmt(v1)}"))
    known = [(lab, v) for lab, v, _ in values if v is not None]
    return _verdict(claim, checks, missing, known)


def _check_series(claim, m):
    falls = claim["kind"] == "falls_during_loading"
    op = claim["a"]
    checks, missing = [], []
    lo, hi = LATE_WINDOW[0] * 100, LATE_WINDOW[1] * 100
    for c in _cases(op):
        label = _label(op["study"], c, op["quantity"])
        try:
            x, y = m.series(op["quantity"], op["study"], c)
            if x.size == 0 or x.max() < hi - 100 * STRAIN_SLACK:
                reached = f"{x.max():.1f}" if x.size else "no"
                raise NotMeasurable(op["quantity"], f"the run stops at ε1 = {reached} %, the claim needs 25–30 %")
            order = np.argsort(x, kind="stable")
            start = float(np.interp(0.0, x[order], y[order]))
            sel = (x >= lo - 100 * STRAIN_SLACK) & (x <= hi + 100 * STRAIN_SLACK)
            late = float(np.mean(y[sel]))
        except NotMeasurable as err:
            missing.append((label, err.reason))
            continue
        ok = late < start if falls else late > start
        sign = ("<" if ok else "≥") if falls else (">" if ok else "≤")
        checks.append((ok, f"{label}: mean over 25–30 % {_fmt(late)} {sign} {_fmt(start)} at ε1 = 0"))
    return _verdict(claim, checks, missing)


def check_claims(
    results_by_study_case, claims, shape_library=None, studies_dir=STUDIES_DIR, source="claims.yaml"
) -> list[dict]:
    """Evaluate every claim: one dict per claim with id, kind, text, status
    ("holds", "fails" or "not checkable"), numbers (the comparisons made),
    reason (the missing operands and why) and missing (their labels).

    A claim over a list of cases must hold for each (pair of) case(s): one
    failing comparison fails it; it holds only if every comparison could be
    made and holds; otherwise it is not checkable.
    """
    validate_claims(list(claims), source)
    m = (
        results_by_study_case
        if isinstance(results_by_study_case, Measurer)
        else Measurer(results_by_study_case, shape_library, studies_dir)
    )
    out = []
    for claim in claims:
        kind = claim["kind"]
        if kind.startswith("monotone_"):
            out.append(_check_monotone(claim, m))
        elif kind in SERIES_KINDS:
            out.append(_check_series(claim, m))
        else:
            out.append(_check_binary(claim, m))
    return out
