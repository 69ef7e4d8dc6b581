"""The per-run quantities of the scorecard: a result file read once (Run),
its mid-section void-ratio maps, and each scalar and series quantity of
quantities.yaml measured on one run (measure, measure_series), with the
strain windows they are defined over."""

from __future__ import annotations

from pathlib import Path

import h5py
import numpy as np
import yaml

from .. import analysis, results
from .reference import QUANTITIES_FILE, NotMeasurable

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
