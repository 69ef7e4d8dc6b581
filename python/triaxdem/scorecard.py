"""The reproduction scorecard: our results against the paper's numbers and claims.

The paper's numbers (``data-reference/paper_numbers.csv``) and qualitative claims
(``data-reference/claims.yaml``, format and kinds in ``data-reference/README.md``)
are set against what the result files ``results/<scale>/<study>/<case>/result.h5``
give, each quantity computed as ``data-reference/quantities.yaml`` defines it.

* :func:`measure` gives one scalar quantity of one result file, in the unit of
  quantities.yaml; :func:`measure_series` a series quantity as ``(eps1 %, values)``.
  Both raise :class:`NotMeasurable` with the reason when the quantity cannot be
  had from that file (a series asked as a scalar, a run too short for the
  quantity's strain window, a quantity that needs several runs, ...).
* :func:`score_numbers` scores every reference number; :func:`check_claims`
  evaluates every claim (holds / fails / not checkable); :func:`summary_line`
  condenses both; :func:`markdown_section` and :func:`write_csv` write them.

Conventions of the measurement (where quantities.yaml leaves a choice):

* The lateral stress σ3 is the mean of the two lateral wall stresses (x and y).
* Strain windows are taken literally: a run "reaches" ε1 if its largest ε1 is
  within :data:`STRAIN_SLACK` of it; a quantity defined over ε1 = 25–30 % (φcr,
  Z at the end, kinetic means, shares at 30 %, ...) is not measurable on a run
  stopped at 10 %. There is no fallback to "the last part of the run".
* φmax is only a peak if it lies before the last half smoothing window of the
  run; a friction angle still rising at the end of the run has no φmax.
* Energies of the loading stage: the work W and the dissipations Dp, Dn are
  counted from the start of loading (their value at ε1 = 0 is subtracted), the
  elastic and kinetic energies Ee, Ek are state values; E = Ee + Ek + Dp + Dn
  (= W − W(0) + Ee(0) + Ek(0) up to the energy closure), so the shares of E
  add up to 100 %. "End of loading" is ε1 = 30 %.
* Contact counts: n_contacts counts member–member contact points (two clusters
  touching at two points count twice), walls excluded, rattlers included; the
  coordination number is the solver's 2·n_contacts/grains.
* Void-ratio maps use d50 = (d_min + d_max)/2 of the run's scene (linear grading)
  and a snapshot within :data:`SNAPSHOT_SLACK` of the wanted strain.

Command line::

    python -m triaxdem.scorecard --scale smoke --results results/smoke -o scorecard.md

prints the summary line and writes the Markdown section, ``scorecard.csv`` (the
numbers) and ``scorecard_claims.csv`` (the claims) beside it.
"""

from __future__ import annotations

import argparse
import csv
import math
import os
import sys
from collections.abc import Mapping
from pathlib import Path

import h5py
import numpy as np
import yaml

from . import analysis, results, strict_yaml

REPO = Path(__file__).resolve().parents[2]
REFERENCE_DIR = REPO / "data-reference"
STUDIES_DIR = REPO / "studies"
NUMBERS_FILE = REFERENCE_DIR / "paper_numbers.csv"
CLAIMS_FILE = REFERENCE_DIR / "claims.yaml"
QUANTITIES_FILE = REFERENCE_DIR / "quantities.yaml"

#: A run reaches strain x if its largest ε1 is at least x − STRAIN_SLACK (0.01 % strain).
STRAIN_SLACK = 1e-4
#: A snapshot is "at" strain x if its ε1 is within this of x (0.25 % strain).
SNAPSHOT_SLACK = 2.5e-3
LATE_WINDOW = (0.25, 0.30)  # φcr, Z end, series "mean over 25-30 %"
END_OF_LOADING = 0.30
KINETIC_WINDOW = (0.01, 0.30)  # ek_*, ees_over_een
RATIO_WINDOW = (0.05, 0.30)  # *_dense_over_loose
FLUCTUATION_WINDOW = (0.10, 0.30)  # phi_fluctuation
FLUCTUATION_AVERAGE = 0.02  # moving average of φ for the fluctuation
ENERGY_RATE_SMOOTHING = 0.01  # energies smoothed over 1 % strain before a rate
DISSIPATION_SHARE = 0.9  # eps1_dissipation_dominant
MAP_STRAIN = 0.25  # void_ratio_midsection_min/max
LATE_MAP_STRAIN = 0.15  # std_void_ratio_midsection_late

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
    triaxdem.cost.plan), pointed at that result; `found` alone for no scale
    or a scale the workflow does not know."""
    out = dict(found)
    if not scale:
        return out
    from . import cost

    try:
        _, runs = cost.plan(scale)
    except cost.CostError:
        return out
    for job in runs:
        group = [tuple(job.name.split("/", 1))] + [tuple(c.split("/", 1)) for c in job.copies]
        have = next((out[k] for k in group if k in out), None)
        if have is not None:
            for k in group:
                out.setdefault(k, have)
    return out


# --------------------------------------------------------------------------- one run


def _increasing(x):
    """Mask of the samples where x exceeds every earlier sample (the first one kept)."""
    x = np.asarray(x, dtype=float)
    keep = np.ones(x.size, dtype=bool)
    if x.size > 1:
        keep[1:] = x[1:] > np.maximum.accumulate(x)[:-1]
    return keep


def _crossing(x, g, i):
    """x where g crosses zero between samples i and i + 1 (linear)."""
    g0, g1 = g[i], g[i + 1]
    if g1 == g0:
        return float(x[i + 1])
    return float(x[i] + (x[i + 1] - x[i]) * (0.0 - g0) / (g1 - g0))


#: The two readings the scorecard computes of every quantity: the one it
#: scores (quantities.yaml's `definition`: YADE's logarithmic strains, the
#: contractancy secant, maps without wall cells) and the other reading
#: (quantities.yaml's `alternative`: engineering strains, the tangent's
#: minimum, maps to the walls), shown beside the scored value.
READING_SCORED, READING_ALTERNATIVE = "scored", "alternative"
READINGS = (READING_SCORED, READING_ALTERNATIVE)


class Run:
    """The loading stage of one result file, read once; the measurements of it
    in one reading (READING_SCORED or READING_ALTERNATIVE)."""

    def __init__(self, path, reading=READING_SCORED):
        if reading not in READINGS:
            raise ValueError(f"unknown reading {reading!r} (one of {', '.join(READINGS)})")
        self.reading = reading
        self.path = Path(path)
        try:
            self.attrs = results.load_attrs(self.path)
            rows = results.load_loading(self.path)
        except (OSError, KeyError) as err:
            raise ValueError(f"{self.path}: cannot read the loading stage ({err})") from None
        self.rows = rows
        if rows["eps1"].size < 2:
            raise ValueError(f"{self.path}: fewer than two loading rows in /series")
        if reading == READING_SCORED:
            try:
                self.eps1, self.epsv = analysis.logarithmic_strains(rows["eps1"], rows["epsv"])
            except ValueError as err:
                raise ValueError(f"{self.path}: {err}") from None
        else:
            self.eps1, self.epsv = rows["eps1"], rows["epsv"]
        self.sigma3 = 0.5 * (rows["sigma2"] + rows["sigma3"])
        self.phi = analysis.mobilised_friction_angle(rows["sigma1"], self.sigma3)
        self.e_max = float(np.max(self.eps1))
        inc = _increasing(self.eps1)
        self.inc = inc
        self.x = self.eps1[inc]  # strictly increasing strain of the virgin path
        self._maps = {}
        self._stored = None
        self._scene = None

    # ---------------------------------------------------------------- helpers
    def reaches(self, strain):
        return self.e_max >= strain - STRAIN_SLACK

    def need(self, quantity, strain, why=""):
        if not self.reaches(strain):
            raise NotMeasurable(
                quantity,
                f"the run stops at ε1 = {100 * self.e_max:.1f} %, "
                f"{why or 'the quantity needs'} ε1 = {100 * strain:g} %",
            )

    def series(self, name, quantity):
        if name not in self.rows:
            raise NotMeasurable(quantity, f"{self.path}: no dataset /series/{name}")
        return self.rows[name][self.inc]

    def at(self, quantity, name_or_values, strain):
        self.need(quantity, strain)
        y = self.series(name_or_values, quantity) if isinstance(name_or_values, str) else name_or_values
        return float(np.interp(min(strain, self.x[-1]), self.x, y))

    def window_mean(self, quantity, y, window):
        lo, hi = window
        self.need(quantity, hi, f"the window {100 * lo:g}–{100 * hi:g} % needs")
        sel = (self.x >= lo - STRAIN_SLACK) & (self.x <= hi + STRAIN_SLACK)
        if not np.any(sel):
            raise NotMeasurable(quantity, f"no sample in ε1 = {100 * lo:g}–{100 * hi:g} %")
        return float(np.mean(np.asarray(y)[sel]))

    @property
    def scene(self):
        if self._scene is None:
            try:
                self._scene = yaml.safe_load(self.attrs.get("scene_yaml", "")) or {}
            except yaml.YAMLError as err:
                raise ValueError(f"{self.path}: root attribute 'scene_yaml' is not YAML ({err})") from None
        return self._scene

    def d50(self, quantity):
        spec = self.scene.get("specimen", {})
        try:
            return 0.5 * (float(spec["d_min_m"]) + float(spec["d_max_m"]))
        except (KeyError, TypeError, ValueError):
            raise NotMeasurable(quantity, f"{self.path}: scene_yaml has no specimen.d_min_m/d_max_m") from None

    def energies(self, quantity):
        if not int(self.attrs.get("energy_tracked", 1)):
            raise NotMeasurable(quantity, "the run did not track energies (energy_tracked = 0)")
        r = self.rows
        need = (
            "E_el_normal",
            "E_el_shear",
            "E_el_roll",
            "E_kin_trans",
            "E_kin_rot",
            "D_plastic",
            "D_damping",
            "W_boundary",
        )
        missing = [n for n in need if n not in r]
        if missing:
            raise NotMeasurable(quantity, f"{self.path}: no dataset /series/{missing[0]}")
        ee = (r["E_el_normal"] + r["E_el_shear"] + r["E_el_roll"])[self.inc]
        ek = (r["E_kin_trans"] + r["E_kin_rot"])[self.inc]
        dp = (r["D_plastic"] - r["D_plastic"][0])[self.inc]
        dn = (r["D_damping"] - r["D_damping"][0])[self.inc]
        w = (r["W_boundary"] - r["W_boundary"][0])[self.inc]
        return {
            "Ee": ee,
            "Ek": ek,
            "Dp": dp,
            "Dn": dn,
            "W": w,
            "E": ee + ek + dp + dn,
            "Ees": r["E_el_shear"][self.inc],
            "Een": r["E_el_normal"][self.inc],
            "Ek_trans": r["E_kin_trans"][self.inc],
            "Ek_rot": r["E_kin_rot"][self.inc],
        }

    def share(self, quantity, part, strain):
        en = self.energies(quantity)
        total = self.at(quantity, en["E"], strain)
        if total <= 0:
            raise NotMeasurable(quantity, f"E is not positive at ε1 = {100 * strain:g} %")
        return 100.0 * self.at(quantity, en[part], strain) / total

    def rate(self, y):
        return np.gradient(analysis.moving_average(self.x, y, ENERGY_RATE_SMOOTHING), self.x)

    def d_max(self, quantity):
        try:
            return float(self.scene["specimen"]["d_max_m"])
        except (KeyError, TypeError, ValueError):
            raise NotMeasurable(quantity, f"{self.path}: scene_yaml has no specimen.d_max_m") from None

    @property
    def stored(self) -> dict:
        """{k: map} of the maps a record's file keeps in place of its snapshots, read once."""
        if self._stored is None:
            self._stored = {m["k"]: m for m in stored_maps(self.path)}
        return self._stored

    def map_snapshots(self):
        """``(k, eps1)`` of the snapshots of a result file, or of the maps a
        record keeps in their place (``/maps/midsection``, see :func:`midsection_maps`)."""
        snaps = results.list_snapshots(self.path)
        return snaps if snaps else [(k, m["eps1"]) for k, m in self.stored.items()]

    def void_ratio_map(self, quantity, k):
        """The mid-section map at snapshot k in this run's reading: wall cells
        left out (NaN) when scored, every cell for the alternative."""
        if k not in self._maps:
            full = self.stored.get(k) or midsection_map(self.path, k, self.d50(quantity), quantity)
            e_map = full["e_map"]
            if self.reading == READING_SCORED:
                e_map = analysis.without_wall_cells(
                    full["centres_u"],
                    full["centres_v"],
                    e_map,
                    full["box_min"],
                    full["box_max"],
                    full["d50_m"],
                    self.d_max(quantity),
                )
                if not np.any(np.isfinite(e_map)):
                    raise NotMeasurable(quantity, f"snapshot {k}: no cell of the map lies d_max away from the walls")
            self._maps[k] = e_map
        return self._maps[k]

    def snapshot_at(self, quantity, strain):
        snaps = self.map_snapshots()
        near = [(abs(e - strain), k) for k, e in snaps if abs(e - strain) <= SNAPSHOT_SLACK]
        if not near:
            have = ", ".join(f"{100 * e:.1f}" for _, e in snaps) or "none"
            raise NotMeasurable(quantity, f"no snapshot at ε1 = {100 * strain:g} % (snapshots at {have} %)")
        return min(near)[1]

    def std_void_ratio(self, quantity):
        """(eps1 of each snapshot, std of its mid-section map)."""
        snaps = self.map_snapshots()
        if not snaps:
            raise NotMeasurable(quantity, "the run has no snapshots (and, a record's run, no maps of them)")
        e = np.array([s[1] for s in snaps])
        std = np.array([analysis.void_ratio_map_stats(self.void_ratio_map(quantity, k))[1] for k, _ in snaps])
        return e, std


#: Where a record keeps the mid-section maps of a run's snapshots (it keeps
#: no snapshots): one group per snapshot k with datasets centres_u,
#: centres_v, e_map (every cell) and attributes eps1, box_min, box_max, d50_m.
MAPS_GROUP = "maps/midsection"


def stored_maps(path) -> list[dict]:
    """The maps a record's file keeps, in order of k (none for a result file)."""
    out = []
    with h5py.File(path, "r") as f:
        if MAPS_GROUP not in f:
            return out
        for name in sorted(f[MAPS_GROUP], key=int):
            g = f[MAPS_GROUP][name]
            out.append(
                {
                    "k": int(name),
                    "eps1": float(g.attrs["eps1"]),
                    "box_min": np.asarray(g.attrs["box_min"], dtype=float),
                    "box_max": np.asarray(g.attrs["box_max"], dtype=float),
                    "d50_m": float(g.attrs["d50_m"]),
                    **{d: np.asarray(g[d][()], dtype=float) for d in ("centres_u", "centres_v", "e_map")},
                }
            )
    return out


def midsection_map(path, k, d50, quantity="void_ratio_midsection_min") -> dict:
    """The whole mid-section map of snapshot k (every cell): from the
    snapshot of a result file, else from the maps a record keeps."""
    if any(kk == k for kk, _ in results.list_snapshots(path)):
        snap = results.load_snapshot(path, k)
        try:
            cu, cv, e_map = analysis.void_ratio_map(
                snap["position"], snap["radius"], snap["box_min"], snap["box_max"], d50
            )
        except ValueError as err:
            raise NotMeasurable(quantity, f"snapshot {k}: {err}") from None
        return dict(
            k=k,
            eps1=float(snap["eps1"]),
            box_min=snap["box_min"],
            box_max=snap["box_max"],
            d50_m=d50,
            centres_u=cu,
            centres_v=cv,
            e_map=e_map,
        )
    for m in stored_maps(path):
        if m["k"] == k:
            return m
    raise NotMeasurable(quantity, f"{path}: no snapshot {k} and no map of it")


def midsection_maps(path) -> list[dict]:
    """Every snapshot's whole mid-section map of a result file (what a record keeps)."""
    run = Run(path)
    d50 = run.d50("void_ratio_midsection_min")
    return [midsection_map(path, k, d50) for k, _ in results.list_snapshots(path)]


# ---------------------------------------------------------------- per-run scalar quantities

_SCALARS = {}


def _scalar(*names):
    def register(fn):
        for n in names:
            _SCALARS[n] = fn
        return fn

    return register


@_scalar("phi_max", "eps1_at_peak")
def _peak(run, q):
    phi_max, at = analysis.peak_friction(run.eps1, run.phi)
    if at >= run.e_max - 0.5 * analysis.PEAK_SMOOTHING_WINDOW:
        raise NotMeasurable(
            q, f"no peak: φ still rises at the end of the run (ε1 = {100 * run.e_max:.1f} %, φ = {phi_max:.1f}°)"
        )
    return phi_max if q == "phi_max" else 100.0 * at


@_scalar("phi_cr")
def _phi_cr(run, q):
    run.need(q, LATE_WINDOW[1], "the window 25–30 % needs")
    return analysis.residual_friction(run.eps1, run.phi, LATE_WINDOW)


def _measured(q, fn, *args):
    """fn(*args); a ValueError of the analysis (too few samples, no loop, ...)
    becomes NotMeasurable(q, its message)."""
    try:
        return fn(*args)
    except ValueError as err:
        raise NotMeasurable(q, str(err)) from None


def _psi_curve(run, q):
    return _measured(q, analysis.dilatancy_curve, run.eps1, run.epsv)


@_scalar("psi_max")
def _psi_max(run, q):
    x, psi = _psi_curve(run, q)
    return float(np.nanmax(psi))


@_scalar("contractancy_angle")
def _contractancy(run, q):
    if run.reading == READING_SCORED:  # the secant over the contractant phase
        return _measured(q, analysis.contractancy_secant, run.eps1, run.epsv)[0]
    x, psi = _psi_curve(run, q)  # the tangent's minimum
    return float(np.nanmin(psi))


@_scalar("eps1_dilation_onset")
def _dilation_onset(run, q):
    x, psi = _psi_curve(run, q)
    i = int(np.nanargmin(psi))
    if psi[i] >= 0:
        raise NotMeasurable(q, "no contractant phase: ψ is never negative")
    after = np.nonzero(psi[i:] > 0)[0]
    if after.size == 0:
        raise NotMeasurable(q, f"ψ is still negative at the end of the run (ε1 = {100 * run.e_max:.1f} %)")
    j = i + int(after[0]) - 1
    return 100.0 * _crossing(x, psi, j)


@_scalar("phi_fluctuation")
def _phi_fluctuation(run, q):
    lo, hi = FLUCTUATION_WINDOW
    run.need(q, hi, "the window 10–30 % needs")
    phi = run.phi[run.inc]
    dev = phi - analysis.moving_average(run.x, phi, FLUCTUATION_AVERAGE)
    sel = (run.x >= lo - STRAIN_SLACK) & (run.x <= hi + STRAIN_SLACK)
    return float(np.std(dev[sel]))


@_scalar("youngs_modulus", "youngs_modulus_loading")
def _youngs(run, q):
    run.need(q, analysis.INITIAL_RANGE[1], "the initial range 0–0.7 % needs")
    return _measured(q, analysis.youngs_modulus_loading, run.eps1, run.rows["sigma1"], run.sigma3) / 1e6


@_scalar("youngs_modulus_unload_reload")
def _youngs_ur(run, q):
    try:
        i_a, _, _ = analysis.unload_reload_loop(run.eps1)
        if run.eps1[i_a] > analysis.INITIAL_RANGE[1] + STRAIN_SLACK:
            raise NotMeasurable(
                q, f"the unload-reload loop starts at ε1 = {100 * run.eps1[i_a]:.2f} %, outside 0–0.7 %"
            )
        return analysis.youngs_modulus_unload_reload(run.eps1, run.rows["sigma1"], run.sigma3) / 1e6
    except ValueError as err:
        raise NotMeasurable(q, f"no unload-reload loop ({err})") from None


@_scalar("poisson_ratio")
def _poisson(run, q):
    run.need(q, analysis.INITIAL_RANGE[1], "the initial range 0–0.7 % needs")
    return _measured(q, analysis.poisson_ratio, run.eps1, run.epsv)


@_scalar("coordination_start")
def _z_start(run, q):
    return float(run.series("coordination", q)[0])


@_scalar("coordination_end")
def _z_end(run, q):
    return run.window_mean(q, run.series("coordination", q), LATE_WINDOW)


@_scalar("coordination_mean")
def _z_mean(run, q):
    return float(np.mean(run.series("coordination", q)))


@_scalar("n_contacts_at_5pct", "n_contacts_at_25pct")
def _contacts_at(run, q):
    return run.at(q, "n_contacts", {"n_contacts_at_5pct": 0.05, "n_contacts_at_25pct": 0.25}[q])


@_scalar("contacts_per_grain_at_5pct", "contacts_per_grain_at_25pct")
def _contacts_per_grain_at(run, q):
    try:
        grains = int(run.attrs["grain_count"])
    except (KeyError, TypeError, ValueError):
        raise NotMeasurable(q, f"{run.path}: no root attribute 'grain_count'") from None
    if grains <= 0:
        raise NotMeasurable(q, f"{run.path}: grain_count is {grains}")
    strain = {"contacts_per_grain_at_5pct": 0.05, "contacts_per_grain_at_25pct": 0.25}[q]
    return run.at(q, "n_contacts", strain) / grains


@_scalar("void_ratio_midsection_min", "void_ratio_midsection_max")
def _map_extreme(run, q):
    e = run.void_ratio_map(q, run.snapshot_at(q, MAP_STRAIN))
    e = e[np.isfinite(e)]
    if e.size == 0:
        raise NotMeasurable(q, "the map has no cell with solid")
    return float(e.min() if q.endswith("_min") else e.max())


@_scalar("std_void_ratio_midsection_late")
def _std_late(run, q):
    e, std = run.std_void_ratio(q)
    sel = e >= LATE_MAP_STRAIN - SNAPSHOT_SLACK
    if not np.any(sel):
        raise NotMeasurable(
            q,
            f"no snapshot at ε1 ≥ {100 * LATE_MAP_STRAIN:g} % "
            f"(snapshots at {', '.join(f'{100 * x:.1f}' for x in e)} %)",
        )
    return float(np.mean(std[sel]))


@_scalar("total_energy_end")
def _total_energy_end(run, q):
    return run.at(q, run.energies(q)["E"], END_OF_LOADING)


@_scalar("dn_over_e")
def _dn_over_e(run, q):
    return run.share(q, "Dn", END_OF_LOADING)


@_scalar("dp_over_e_at_5pct")
def _dp5(run, q):
    return run.share(q, "Dp", 0.05)


@_scalar("dp_over_e_at_30pct")
def _dp30(run, q):
    return run.share(q, "Dp", 0.30)


@_scalar("ee_over_e_at_1pct")
def _ee1(run, q):
    return run.share(q, "Ee", 0.01)


@_scalar("ee_over_e_at_30pct")
def _ee30(run, q):
    return run.share(q, "Ee", 0.30)


def _ratio(q, num, den, what):
    if den == 0:
        raise NotMeasurable(q, f"the {what} is zero")
    return num / den


@_scalar("ees_over_een")
def _ees_over_een(run, q):
    en = run.energies(q)
    return _ratio(
        q,
        run.window_mean(q, en["Ees"], KINETIC_WINDOW),
        run.window_mean(q, en["Een"], KINETIC_WINDOW),
        "mean normal elastic energy over ε1 = 1–30 %",
    )


@_scalar("eps1_elastic_energy_peak")
def _ee_peak(run, q):
    r = run.rate(run.energies(q)["Ee"])
    rising = np.nonzero(r > 0)[0]
    if rising.size == 0:
        raise NotMeasurable(q, "Ee never rises")
    falls = np.nonzero(r[rising[0] :] <= 0)[0]
    if falls.size == 0:
        raise NotMeasurable(q, f"dEe/dε1 stays positive to the end of the run (ε1 = {100 * run.e_max:.1f} %)")
    i = rising[0] + int(falls[0])
    return 100.0 * _crossing(run.x, r, i - 1)


@_scalar("eps1_dissipation_dominant")
def _dissipation_dominant(run, q):
    en = run.energies(q)
    g = run.rate(en["Dp"] + en["Dn"]) - DISSIPATION_SHARE * run.rate(en["W"])
    bad = np.nonzero(g <= 0)[0]
    if bad.size == 0:
        return 100.0 * float(run.x[0])
    j = int(bad[-1])
    if j == g.size - 1:
        raise NotMeasurable(
            q, f"d(Dp + Dn)/dε1 is below 0.9·dW/dε1 at the end of the run (ε1 = {100 * run.e_max:.1f} %)"
        )
    return 100.0 * _crossing(run.x, g, j)


@_scalar("ek_mean")
def _ek_mean(run, q):
    en = run.energies(q)
    return run.window_mean(q, en["Ek"], KINETIC_WINDOW)


@_scalar("ek_trans_mean")
def _ek_trans(run, q):
    return run.window_mean(q, run.energies(q)["Ek_trans"], KINETIC_WINDOW)


@_scalar("ek_trans_over_rot")
def _ek_ratio(run, q):
    en = run.energies(q)
    return _ratio(
        q,
        run.window_mean(q, en["Ek_trans"], KINETIC_WINDOW),
        run.window_mean(q, en["Ek_rot"], KINETIC_WINDOW),
        "mean rotational kinetic energy over ε1 = 1–30 %",
    )


_SERIES = {
    "coordination": lambda run, q: (100.0 * run.x, run.series("coordination", q)),
    "n_contacts": lambda run, q: (100.0 * run.x, run.series("n_contacts", q)),
    "std_void_ratio_midsection": lambda run, q: tuple(
        (100.0 * a if i == 0 else a) for i, a in enumerate(run.std_void_ratio(q))
    ),
}

#: Quantities that need several runs; score_numbers computes them from results_by_study_case.
STUDY_LEVEL = {
    "phi_max_spread": "the range of phi_max over every case of the study",
    "eps1_at_peak_spread": "the relative range of eps1_at_peak over every case of the study",
    "eps1_std_void_ratio_exceeds_others": "the std of e of this case against every other case of its study",
    "total_energy_dense_over_loose": "a ratio of void_ratio/dense to void_ratio/loose",
    "plastic_dissipation_dense_over_loose": "a ratio of void_ratio/dense to void_ratio/loose",
    "elastic_energy_dense_over_loose": "a ratio of void_ratio/dense to void_ratio/loose",
    "ek_c6_dense_over_ek": "a ratio of void_ratio/dense to this case",
}
#: Grain-shape indexes of Table I: read from the shape library (`triax shapes -o`), not from a run.
SHAPE_INDEXES = {"aspect_index": 0, "convexity_c1": 1, "convexity_c2": 2}
_REAL_SAND = "a property of the real sand (Wu 1992), quoted as data, not simulated"
#: Quantities no result file of the project gives, and why.
NOT_FROM_RUNS = {
    "e0_loosest_reachable": "a property of the preparation over many trials, not of one run",
    "wave_speed": "the solver has no wave-propagation test; no result records a wave speed",
    "youngs_modulus_wave": "needs wave_speed, which no result records",
    "d50_over_h_size_effect_limit": "a threshold the paper states, not a measurement",
    "grain_d50": _REAL_SAND,
    "grain_d_min": _REAL_SAND,
    "grain_d_max": _REAL_SAND,
    "uniformity_coefficient": _REAL_SAND,
    "dry_unit_weight_max": _REAL_SAND,
    "dry_unit_weight_min": _REAL_SAND,
    "void_ratio_min": _REAL_SAND,
    "void_ratio_max": _REAL_SAND,
}


_RUNS = {}


def _run(path, reading=READING_SCORED) -> Run:
    """The Run of a file in a reading, cached while the file is unchanged."""
    p = Path(path).resolve()
    try:
        key = (str(p), p.stat().st_mtime_ns, reading)
    except OSError:
        raise ValueError(f"{path}: no such result file") from None
    if key not in _RUNS:
        if len(_RUNS) > 128:
            _RUNS.clear()
        _RUNS[key] = Run(p, reading)
    return _RUNS[key]


def _unknown(quantity):
    known = set(_SCALARS) | set(_SERIES) | set(STUDY_LEVEL) | set(SHAPE_INDEXES) | set(NOT_FROM_RUNS)
    if quantity not in known:
        raise ValueError(f"unknown quantity {quantity!r} (not in {QUANTITIES_FILE.name})")


def measure(quantity, result_path, reading=READING_SCORED) -> float:
    """One scalar quantity of one result file, in the unit of quantities.yaml,
    in the scored reading (quantities.yaml's `definition`) or the other
    (its `alternative`).

    Raises :class:`NotMeasurable` if the file cannot give it, ValueError for a
    quantity quantities.yaml does not know or a file that cannot be read.
    """
    _unknown(quantity)
    if quantity in _SERIES:
        raise NotMeasurable(quantity, "a series quantity, not a scalar (see measure_series)")
    if quantity in STUDY_LEVEL:
        raise NotMeasurable(quantity, f"needs several results: {STUDY_LEVEL[quantity]}")
    if quantity in SHAPE_INDEXES:
        raise NotMeasurable(quantity, "a grain-shape index of Table I, read from the shape library, not a run")
    if quantity in NOT_FROM_RUNS:
        raise NotMeasurable(quantity, NOT_FROM_RUNS[quantity])
    return float(_SCALARS[quantity](_run(result_path, reading), quantity))


def measure_series(quantity, result_path, reading=READING_SCORED):
    """A series quantity of one result file: ``(eps1 in %, values)``."""
    _unknown(quantity)
    if quantity not in _SERIES:
        raise NotMeasurable(quantity, "not a series quantity (see measure)")
    return _SERIES[quantity](_run(result_path, reading), quantity)


def shape_index(quantity, case, library):
    """Table I index of shape ``a``–``i`` (or ``C6``) or mixture ``A``–``C`` from the shape library."""
    group = "mixtures" if case in ("A", "B", "C") else "shapes"
    with h5py.File(library, "r") as f:
        if group not in f or case not in f[group]:
            raise NotMeasurable(quantity, f"{library}: no group /{group}/{case}")
        g = f[group][case]
        if "indexes_a_c1_c2" not in g.attrs:
            raise NotMeasurable(quantity, f"{library}: /{group}/{case} has no attribute 'indexes_a_c1_c2'")
        return float(np.asarray(g.attrs["indexes_a_c1_c2"]).reshape(-1)[SHAPE_INDEXES[quantity]])


# --------------------------------------------------------------------------- several runs


class Measurer:
    """Values of ``(quantity, study, case)`` from a results mapping, memoised.

    ``results_by_study_case`` maps ``(study, case)`` to a result file path, or to
    a mapping ``{quantity: value}`` of given values (a series as ``(eps1 %, values)``).
    """

    def __init__(self, results_by_study_case, shape_library=None, studies_dir=STUDIES_DIR, reading=READING_SCORED):
        self.results = dict(results_by_study_case)
        self.shape_library = shape_library
        self.studies_dir = studies_dir
        self.reading = reading
        self.memo = {}

    def other_reading(self) -> Measurer:
        """The same results measured in the alternative reading."""
        return Measurer(self.results, self.shape_library, self.studies_dir, READING_ALTERNATIVE)

    def value(self, quantity, study, case):
        key = (quantity, study, case)
        if key not in self.memo:
            try:
                self.memo[key] = (self._value(quantity, study, case), None)
            except NotMeasurable as err:
                self.memo[key] = (None, err.reason)
        v, reason = self.memo[key]
        if reason is not None:
            raise NotMeasurable(quantity, reason)
        return v

    def _given(self, quantity, study, case):
        entry = self.results.get((study, case))
        if entry is None:
            raise NotMeasurable(quantity, f"{study}/{case}: {NO_RUN}")
        return entry

    def _value(self, quantity, study, case):
        entry = self.results.get((study, case))
        if isinstance(entry, Mapping) and quantity in entry:
            return float(entry[quantity])
        if quantity in SHAPE_INDEXES:
            if study != "table1":
                raise NotMeasurable(quantity, "a grain-shape index is filed under study table1")
            if entry is not None:
                raise NotMeasurable(quantity, f"table1/{case}: no value given")
            if not self.shape_library or not Path(self.shape_library).exists():
                raise NotMeasurable(quantity, "no shape library (results/<scale>/figures/shape_library.h5)")
            return shape_index(quantity, case, self.shape_library)
        if quantity in NOT_FROM_RUNS:
            raise NotMeasurable(quantity, NOT_FROM_RUNS[quantity])
        if quantity in STUDY_LEVEL:
            return self._study_level(quantity, study, case)
        entry = self._given(quantity, study, case)
        if isinstance(entry, Mapping):
            raise NotMeasurable(quantity, f"{study}/{case}: no value given")
        return measure(quantity, entry, self.reading)

    def series(self, quantity, study, case):
        entry = self._given(quantity, study, case)
        if isinstance(entry, Mapping):
            if quantity not in entry:
                raise NotMeasurable(quantity, f"{study}/{case}: no series given")
            x, y = entry[quantity]
            return np.asarray(x, dtype=float), np.asarray(y, dtype=float)
        return measure_series(quantity, entry, self.reading)

    def _all_cases(self, quantity, study):
        cases = study_cases(study, self.studies_dir)
        missing = [c for c in cases if (study, c) not in self.results]
        if missing:
            raise NotMeasurable(quantity, f"needs every case of {study}; {NO_RUN}: {', '.join(missing)}")
        return cases

    def _study_level(self, quantity, study, case):
        if quantity in ("phi_max_spread", "eps1_at_peak_spread"):
            base = "phi_max" if quantity == "phi_max_spread" else "eps1_at_peak"
            values = np.array([self.value(base, study, c) for c in self._all_cases(quantity, study)])
            if quantity == "phi_max_spread":
                return float(np.ptp(values))
            return float(100.0 * _ratio(quantity, np.ptp(values), np.mean(values), "mean eps1_at_peak"))
        if quantity.endswith("_dense_over_loose"):
            part = {"total": "E", "plastic": "Dp", "elastic": "Ee"}[quantity.split("_")[0]]
            if (study, case) != ("void_ratio", "dense"):
                raise NotMeasurable(quantity, "filed under void_ratio/dense only")
            entries = [self._given(quantity, "void_ratio", c) for c in ("dense", "loose")]
            if any(isinstance(e, Mapping) for e in entries):
                raise NotMeasurable(quantity, "computed from result files only; no value given")
            runs = [_run(e, self.reading) for e in entries]
            means = [run.window_mean(quantity, run.energies(quantity)[part], RATIO_WINDOW) for run in runs]
            return _ratio(quantity, means[0], means[1], "loose case's mean over ε1 = 5–30 %")
        if quantity == "ek_c6_dense_over_ek":
            return _ratio(
                quantity,
                self.value("ek_mean", "void_ratio", "dense"),
                self.value("ek_mean", study, case),
                f"ek_mean of {study}/{case}",
            )
        if quantity == "eps1_std_void_ratio_exceeds_others":
            cases = self._all_cases(quantity, study)
            mine = self.series("std_void_ratio_midsection", study, case)
            others = [self.series("std_void_ratio_midsection", study, c) for c in cases if c != case]
            if not others:
                raise NotMeasurable(quantity, f"{study} has no other case")
            x = mine[0]
            lead = mine[1] - np.max([np.interp(x, o[0], o[1]) for o in others], axis=0)
            bad = np.nonzero(lead <= 0)[0]
            if bad.size == 0:
                return float(x[0])
            j = int(bad[-1])
            if j == x.size - 1:
                raise NotMeasurable(quantity, "this case's std of e is not above the others at the last snapshot")
            return _crossing(x, lead, j)
        raise AssertionError(quantity)


# --------------------------------------------------------------------------- scoring numbers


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


# --------------------------------------------------------------------------- writing


# A number is geometry when it follows from the grains' shapes alone (the
# shape indexes of Table I: no simulation), simulation otherwise. The
# headline counts the simulation numbers; geometry is reported apart.
KIND_SIMULATION, KIND_GEOMETRY = "simulation", "geometry"


def number_kind(quantity) -> str:
    return KIND_GEOMETRY if quantity in SHAPE_INDEXES else KIND_SIMULATION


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


def main(argv=None) -> int:
    p = argparse.ArgumentParser(prog="python -m triaxdem.scorecard", description=__doc__.split("\n")[0])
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


if __name__ == "__main__":
    sys.exit(main())
