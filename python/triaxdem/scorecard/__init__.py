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

The modules, one job each: :mod:`.reference` (the reference files, a results
folder's runs), :mod:`.quantities` (one run's quantities), :mod:`.measures`
(quantities over several runs), :mod:`.scoring` (the numbers scored),
:mod:`.claims` (the claims checked), :mod:`.render` (the summary, Markdown,
CSVs, :func:`build` and the command line). This module gathers their public
names: ``from triaxdem import scorecard`` is the entry point.
"""

# ruff: noqa: F401  (the public names of the modules, gathered)
from .claims import check_claims
from .measures import Measurer
from .quantities import (
    DISSIPATION_SHARE,
    END_OF_LOADING,
    ENERGY_RATE_SMOOTHING,
    FLUCTUATION_AVERAGE,
    FLUCTUATION_WINDOW,
    KINETIC_WINDOW,
    LATE_MAP_STRAIN,
    LATE_WINDOW,
    MAP_STRAIN,
    MAPS_GROUP,
    NOT_FROM_RUNS,
    RATIO_WINDOW,
    READING_ALTERNATIVE,
    READING_SCORED,
    READINGS,
    SHAPE_INDEXES,
    SNAPSHOT_SLACK,
    STRAIN_SLACK,
    STUDY_LEVEL,
    Run,
    measure,
    measure_series,
    midsection_map,
    midsection_maps,
    shape_index,
    stored_maps,
)
from .reference import (
    CLAIM_COMMON,
    CLAIM_KINDS,
    CLAIMS_FILE,
    NO_RUN,
    NUMBER_COLUMNS,
    NUMBERS_FILE,
    QUANTITIES_FILE,
    REFERENCE_DIR,
    REPO,
    ROLE_COMPARISON,
    ROLE_CONTRADICTED,
    ROLE_PASS_MARK,
    ROLES,
    SERIES_KINDS,
    STATUS_FAILS,
    STATUS_HOLDS,
    STATUS_UNCHECKABLE,
    STUDIES_DIR,
    NotMeasurable,
    collect_results,
    load_claims,
    load_numbers,
    load_quantities,
    study_cases,
    validate_claims,
    with_copies,
)
from .render import (
    CLAIM_CSV_COLUMNS,
    DESCRIPTION,
    NUMBER_CSV_COLUMNS,
    build,
    main,
    markdown_section,
    role_of,
    summary_line,
    write_csv,
    write_outputs,
)
from .scoring import (
    KIND_GEOMETRY,
    KIND_SIMULATION,
    PAPER_COUNT_SIDE_M,
    SPECIMEN_COUNTS,
    number_kind,
    score_numbers,
    tolerance_of,
)
