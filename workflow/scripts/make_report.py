"""The report page of one scale, as Markdown under results/<scale>/report.md:
the reproduction scorecard (its summary line first, then the paper's numbers
and claims against these runs, triaxdem.scorecard), every run (grains, e0
reached, phi_max, psi, steps, wall time; a copy of an identical scene's
result is marked as a copy of its run, and that run is listed too) and every
paper figure 1-28 and Table I, each with its caption (the docstring of the
script that draws it): inline where its product is among --figures,
otherwise why it is missing; then the other figures (Table 2, the study
overviews). Reads only HDF5 results, the shape library (Table I indexes; by
default results/<scale>/figures/shape_library.h5 if it exists), the figure
files, the figure scripts' docstrings and studies/*.yaml. The scorecard's
tables are also written as CSV beside the page (report_scorecard.csv,
report_scorecard_claims.csv); the scorecard figure drawn from that CSV
(rule scorecard_figure) and a short table per study open the scorecard, and
every figure names the runs it is drawn from (triaxdem.report_page)."""

import argparse
import os
from pathlib import Path

import yaml

from figure_captions import FIGURE_DIR, caption
from triaxdem import analysis, profile_time, report_page, results, scorecard, summary
from triaxdem.scene import MISSING_FEATURES

REPO = Path(__file__).resolve().parents[2]
#: The paper's figures and tables, in its order: (id, name on the page).
PAPER_FIGURES = [(f"fig{n:02d}", f"Figure {n}") for n in range(1, 29)] + [("table1", "Table I")]


def run_row(path: Path, out_dir: Path, owner=None) -> str:
    """A row of the Runs table; owner: "study/case" whose result this one copies."""
    a = results.load_attrs(path)
    s = results.load_series(path)
    load = s["stage"] == 2
    phi = analysis.mobilised_friction_angle(s["sigma1"][load], 0.5 * (s["sigma2"][load] + s["sigma3"][load]))
    phi_max, at = analysis.peak_friction(s["eps1"][load], phi)
    try:
        psi = f"{analysis.dilatancy_angle(s['eps1'][load], s['epsv'][load])[0]:.1f}"
    except ValueError:  # a run too short for the dilatancy window (unload-reload in the elastic range)
        psi = "-"
    rel = os.path.relpath(path, out_dir)
    study, case = path.parent.parent.name, path.parent.name
    # The loading job's CPU time from the workflow's benchmark file beside the
    # result (wall time counts whatever else the machine did; see profile_time).
    cpu = "-"
    try:
        cpu = f"{profile_time.read_benchmark(path.parent / 'benchmark.tsv')['cpu_time']:.0f}"
    except (OSError, ValueError):
        pass
    made = f"copy of {owner}" if owner else "simulated"
    # Steps of the preparation (stages 0 and 1) and of the loading: the step at
    # the first loading row (results before the preparation_steps attribute too).
    prep = int(s["step"][int(a["loading_start_row"])])
    return (
        f"| {study} | {case} | {made} | {int(a['grain_count'])} | {a['void_ratio_interior_prepared']:.3f} | "
        f"{a['void_ratio_prepared']:.3f} | {phi_max:.1f} ({100 * at:.1f} %) | {psi} | "
        f"{prep} + {int(a['steps']) - prep} | "
        f"{a['wall_time_s']:.0f} | {cpu} | [h5]({rel}) |"
    )


def membrane_section(paths) -> list[str]:
    """The membrane correction of the runs with membranes (triaxdem.summary
    .membrane_correction): phi with sigma3 the stress on the grains (cell
    pressure + the rings' hoop stress: what the figures and the scorecard
    use) beside phi with sigma3 the cell pressure alone."""
    rows = [(p, m) for p in paths if (m := summary.membrane_correction(p)) is not None]
    if not rows:
        return []

    def deg(x):
        return "-" if x is None else f"{x:.1f}"

    out = [
        "",
        "Membrane correction: with membranes sigma3 is the cell pressure plus the rings' hoop stress (series column"
        " `membrane_hoop_stress`), the lateral stress acting on the grains, as a laboratory corrects for its"
        " membrane; the figures and the scorecard use it. Beside it, φ with sigma3 the cell pressure alone:",
        "",
        # one "run" column (study/case): the runs table's rows are the only
        # ones that start "| study | case |"
        "| run | hoop stress at the peak / end [kPa] | φmax corrected / uncorrected [°]"
        " | φcr corrected / uncorrected [°] |",
        "|---|---|---|---|",
    ]
    for p, m in rows:
        out.append(
            f"| {p.parent.parent.name}/{p.parent.name}"
            f" | {m['hoop_at_peak_Pa'] / 1e3:.2f} / {m['hoop_end_Pa'] / 1e3:.2f}"
            f" | {m['phi_max_corrected_deg']:.1f} / {m['phi_max_uncorrected_deg']:.1f}"
            f" | {deg(m['phi_cr_corrected_deg'])} / {deg(m['phi_cr_uncorrected_deg'])} |"
        )
    return out


def copied_from(path: Path):
    """study/case whose result this one copies (rule `run`: identical scenes), or None."""
    try:
        log = (path.parent / "run.log").read_text(errors="replace")
    except OSError:
        return None
    if not log.startswith("same scene as "):
        return None
    owner = Path(log.split()[3].rstrip(":"))
    return f"{owner.parent.parent.name}/{owner.parent.name}"


def with_owners(paths):
    """The given results plus, for each copy, the result it copies (the run
    that made it: an input of the copy, so on disk), sorted; and
    {path: owner "study/case"} of the copies."""
    paths = {Path(p) for p in paths}
    owners = {}
    for path in sorted(paths):
        owner = copied_from(path)
        if owner:
            owners[path] = owner
            source = path.parents[2] / owner / "result.h5"
            if source.exists():
                paths.add(source)
    return sorted(paths), owners


def figure_script(fig_id: str):
    """The stem of the script that draws a paper figure (figures/figNN_*.py,
    figures/table1_*.py), or None."""
    found = sorted(FIGURE_DIR.glob(f"{fig_id}_*.py"))
    return found[0].stem if found else None


def feeding_studies():
    """{figure id: [(study, its yaml)]} of the studies that list the figure under `figures:`."""
    out = {}
    for p in sorted((REPO / "studies").glob("*.yaml")):
        if p.stem == "base_sets":
            continue
        study = yaml.safe_load(p.read_text())
        for f in study.get("figures") or []:
            out.setdefault(f, []).append((p.stem, study))
    return out


def why_missing(fig_id: str, scale: str, studies) -> str:
    """Why a paper figure has no product at this scale."""
    if figure_script(fig_id) is None:
        return "no script draws it yet (`figures/" + fig_id + "_*.py`)."
    if not studies:
        return "no study lists it under `figures:`."
    blocked = [(s, d["requires"]) for s, d in studies if d.get("requires") in MISSING_FEATURES]
    if len(blocked) == len(studies):
        needs = "; ".join(f"study `{s}` needs {MISSING_FEATURES[r]} (`requires: {r}`)" for s, r in blocked)
        return f"the solver cannot run its studies yet: {needs}."
    key = "smoke" if scale == "smoke" else "cases"
    if not any(d.get(key) for s, d in studies if d.get("requires") not in MISSING_FEATURES):
        return f"none of its studies ({', '.join(s for s, _ in studies)}) has a case at scale `{scale}`."
    return (
        f"not made for this page (its studies: {', '.join(s for s, _ in studies)}); "
        f"`snakemake --cores N {fig_id} --config scale={scale}` makes it."
    )


def figure_section(figures, scale: str, out_dir: Path):
    """The Figures section: every paper figure and Table I (shown, or why it is
    missing), then the other products given."""
    by_stem = {Path(f).stem: Path(f) for f in figures}
    studies = feeding_studies()
    lines, missing, shown = [], [], set()
    for fig_id, name in PAPER_FIGURES:
        stems = sorted(s for s in by_stem if s.startswith(fig_id + "_"))
        script = stems[0] if stems else figure_script(fig_id)
        lines += [f"### {name}" + (f" (`{script}`)" if script else ""), ""]
        for stem in stems:
            shown.add(stem)
            rel = os.path.relpath(by_stem[stem], out_dir)
            lines += [f"![{name}: {stem}]({rel})", ""]
        text = caption(script or "")
        if not stems:
            missing.append(name)
            lines += [f"**Not made at scale `{scale}`:** {why_missing(fig_id, scale, studies.get(fig_id, []))}", ""]
        if text:
            lines += [text, ""]
    others = [s for s in sorted(by_stem) if s not in shown]
    if others:
        lines += ["### Other figures and tables", ""]
        for stem in others:
            rel = os.path.relpath(by_stem[stem], out_dir)
            lines += [f"#### {stem}", "", f"![{stem}]({rel})", ""]
            if text := caption(stem):
                lines += [text, ""]
    made = len(PAPER_FIGURES) - len(missing)
    head = [f"{made} of {len(PAPER_FIGURES)} paper figures and tables made at scale `{scale}`"]
    head[0] += f"; not made: {', '.join(missing)} (each says why)." if missing else "."
    return ["## Figures", "", *head, "", *lines]


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--scale", required=True)
    p.add_argument("--results", nargs="*", default=[])
    p.add_argument("--figures", nargs="*", default=[])
    p.add_argument("-o", "--output", required=True)
    p.add_argument(
        "--shape-library",
        default=None,
        help="shape library for the Table I indexes (default: figures/shape_library.h5 beside the page, if present)",
    )
    p.add_argument("--no-scorecard", action="store_true", help="leave the scorecard out")
    p.add_argument(
        "--planned",
        type=int,
        default=None,
        help="the number of runs the scale has: a page over fewer says it covers the runs so far",
    )
    a = p.parse_args(argv)
    out = Path(a.output)
    lines = [f"# triax-dem report: scale `{a.scale}`", ""]
    if a.planned is not None and len(a.results) < a.planned:
        lines += [
            f"The runs finished so far: {len(a.results)} of the {a.planned} of the scale, and the figures whose"
            " runs are all among them; the scorecard below is over these runs only.",
            "",
        ]
    if not a.no_scorecard:
        library = Path(a.shape_library) if a.shape_library else out.parent / "figures" / "shape_library.h5"
        runs = {(Path(r).parent.parent.name, Path(r).parent.name): Path(r) for r in a.results}
        runs = scorecard.with_copies(runs, a.scale)  # a case whose scene is a given run's is scored from it
        numbers, claims = scorecard.build(runs, library if library.exists() else None)
        lines += [scorecard.markdown_section(numbers, claims, a.scale)]  # its summary line leads the page
        stem = out.with_name(out.stem + "_scorecard")
        scorecard.write_csv(numbers, f"{stem}.csv")
        scorecard.write_csv(claims, f"{stem}_claims.csv", scorecard.CLAIM_CSV_COLUMNS)
    every, owners = with_owners(a.results)
    lines += [
        "## Runs",
        "",
        f"{len(every)} runs: {len(every) - len(owners)} simulated, {len(owners)} copies of an identical scene's"
        f" result (made once); made by `snakemake --cores N report --config scale={a.scale}`. A copy's wall time"
        " and steps are its run's; its CPU time is the copy's.",
        "",
        "| study | case | made | grains | e0 interior | e0 box | φmax (at ε1) [°] | ψ [°]"
        " | steps (preparation + loading) | wall [s] | CPU of the loading job [s] | file |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    lines += [run_row(r, out.parent, owners.get(r)) for r in every]
    copies = sorted(owners.items())
    if copies:
        lines += ["", "Copies of an identical scene's result (run once; their CPU time is the copy's):", ""]
        lines += [f"- {r.parent.parent.name}/{r.parent.name} = {o}" for r, o in copies]
    lines += membrane_section(every)
    changed = [(r, c) for r in every if (c := results.load_attrs(r).get("scene_changes"))]
    if changed:
        lines += [
            "",
            "Resumed with a changed scene (`triax run --resume-changed`; the file's `scene_yaml` is the last scene):",
            "",
        ]
        lines += [f"- {r.parent.parent.name}/{r.parent.name}: {c}" for r, c in changed]
    # The profile's time: every prepare and run job's CPU time (triaxdem.profile_time).
    try:
        jobs = profile_time.collect(out.parent)
    except (OSError, ValueError):
        jobs = []
    if jobs:
        lines += [
            "",
            "## Run time",
            "",
            f"`python -m triaxdem.profile_time results/{a.scale}` (copies of identical scenes count their copy):",
            "",
            profile_time.summary(jobs, 2),
        ]
    lines += ["", *figure_section(a.figures, a.scale, out.parent)]
    # The scorecard figure (rule scorecard_figure, from the CSV above) and a
    # short table per study open the scorecard; each figure names its runs.
    rows = None if a.no_scorecard else report_page.read_rows(f"{stem}.csv")
    text = report_page.lay_out("\n".join(lines) + "\n", rows, f"figures/{report_page.figure_name(out.stem)}.png")
    tmp = out.with_suffix(".md.tmp")
    tmp.write_text(text)
    tmp.rename(out)


if __name__ == "__main__":
    main()
