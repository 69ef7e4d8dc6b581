"""The report page of one scale: every run (grains, e0 reached, phi_max, psi,
steps, wall time) and every figure inline, as Markdown under
results/<scale>/report.md. Reads only HDF5 results and the figure files.
The paper-number scorecard of [figures] will extend this page."""
import argparse
import os
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "python"))

from triaxdem import analysis, results  # noqa: E402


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
    return (f"| {study} | {case} | {int(a['grain_count'])} | {a['void_ratio_interior_prepared']:.3f} | "
            f"{a['void_ratio_prepared']:.3f} | {phi_max:.1f} ({100 * at:.1f} %) | {psi} | {int(a['steps'])} | "
            f"{a['wall_time_s']:.0f} | [h5]({rel}) |")


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("--scale", required=True)
    p.add_argument("--results", nargs="*", default=[])
    p.add_argument("--figures", nargs="*", default=[])
    p.add_argument("-o", "--output", required=True)
    a = p.parse_args(argv)
    out = Path(a.output)
    lines = [f"# triax-dem report: scale `{a.scale}`", "",
             f"{len(a.results)} runs; made by `snakemake --cores N report --config scale={a.scale}`.", "",
             "| study | case | grains | e0 interior | e0 box | φmax (at ε1) [°] | ψ [°] | steps | wall [s] | file |",
             "|---|---|---|---|---|---|---|---|---|---|"]
    lines += [run_row(Path(r), out.parent) for r in sorted(a.results)]
    lines += ["", "## Figures", ""]
    for f in sorted(a.figures):
        rel = os.path.relpath(f, out.parent)
        lines += [f"### {Path(f).stem}", "", f"![{Path(f).stem}]({rel})", ""]
    tmp = out.with_suffix(".md.tmp")
    tmp.write_text("\n".join(lines) + "\n")
    tmp.rename(out)


if __name__ == "__main__":
    main()
