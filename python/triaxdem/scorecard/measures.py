"""Quantities over several runs (Measurer): a study's cases, a case's
realisations, the ratios and spreads of one study, the shape indexes."""

from __future__ import annotations

from collections.abc import Mapping
from pathlib import Path

import numpy as np

from .quantities import (
    NOT_FROM_RUNS,
    RATIO_WINDOW,
    READING_ALTERNATIVE,
    READING_SCORED,
    SHAPE_INDEXES,
    STUDY_LEVEL,
    _crossing,
    _ratio,
    _run,
    measure,
    measure_series,
    shape_index,
)
from .reference import NO_RUN, STUDIES_DIR, NotMeasurable, study_cases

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
