"""The report page of one scale, as Markdown under results/<scale>/report.md:
the reproduction scorecard (its summary line first, then the paper's numbers
and claims against these runs, triaxdem.scorecard), every run (grains, e0
reached, phi_max, psi, steps, wall time) and every figure inline. Reads only
HDF5 results, the shape library (Table I indexes; by default
results/<scale>/figures/shape_library.h5 if it exists) and the figure files.
The scorecard's tables are also written as CSV beside the page
(report_scorecard.csv, report_scorecard_claims.csv)."""

import argparse
import os
from pathlib import Path

from triaxdem import analysis, profile_time, results, scorecard


def run_row(path: Path, out_dir: Path) -> str:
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
    return (
        f"| {study} | {case} | {int(a['grain_count'])} | {a['void_ratio_interior_prepared']:.3f} | "
        f"{a['void_ratio_prepared']:.3f} | {phi_max:.1f} ({100 * at:.1f} %) | {psi} | {int(a['steps'])} | "
        f"{a['wall_time_s']:.0f} | {cpu} | [h5]({rel}) |"
    )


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
    a = p.parse_args(argv)
    out = Path(a.output)
    lines = [f"# triax-dem report: scale `{a.scale}`", ""]
    if not a.no_scorecard:
        library = Path(a.shape_library) if a.shape_library else out.parent / "figures" / "shape_library.h5"
        runs = {(Path(r).parent.parent.name, Path(r).parent.name): Path(r) for r in a.results}
        numbers, claims = scorecard.build(runs, library if library.exists() else None)
        lines += [scorecard.markdown_section(numbers, claims, a.scale)]  # its summary line leads the page
        stem = out.with_name(out.stem + "_scorecard")
        scorecard.write_csv(numbers, f"{stem}.csv")
        scorecard.write_csv(claims, f"{stem}_claims.csv", scorecard.CLAIM_CSV_COLUMNS)
    lines += [
        "## Runs",
        "",
        f"{len(a.results)} runs; made by `snakemake --cores N report --config scale={a.scale}`.",
        "",
        "| study | case | grains | e0 interior | e0 box | φmax (at ε1) [°] | ψ [°] | steps | wall [s] | CPU of the "
        "loading job [s] | file |",
        "|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    lines += [run_row(Path(r), out.parent) for r in sorted(a.results)]
    copies = [(Path(r), o) for r in sorted(a.results) if (o := copied_from(Path(r)))]
    if copies:
        lines += ["", "Copies of an identical scene's result (run once; their CPU time is the copy's):", ""]
        lines += [f"- {r.parent.parent.name}/{r.parent.name} = {o}" for r, o in copies]
    changed = [(Path(r), c) for r in sorted(a.results) if (c := results.load_attrs(Path(r)).get("scene_changes"))]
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
    lines += ["", "## Figures", ""]
    for f in sorted(a.figures):
        rel = os.path.relpath(f, out.parent)
        lines += [f"### {Path(f).stem}", "", f"![{Path(f).stem}]({rel})", ""]
    tmp = out.with_suffix(".md.tmp")
    tmp.write_text("\n".join(lines) + "\n")
    tmp.rename(out)


if __name__ == "__main__":
    main()
