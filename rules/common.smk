# Helpers of the workflow: the job plan (triaxdem.plan: the studies, their
# cases at each scale, the specimens that loading runs share, the runs that are
# one simulation) turned into the rules' targets and inputs.
import os
import sys
from pathlib import Path

# This checkout's triaxdem first (a copy of the checkout plans its own studies).
sys.path.insert(0, str(Path(workflow.basedir) / "python"))
sys.path.insert(0, str(Path(workflow.basedir) / "workflow" / "scripts"))  # figure_captions (rules/figures.smk)
from triaxdem import plan as job_plan  # noqa: E402

# The one plan: every target function asks for scenes, composed once each and
# shared (read them, do not change them); python -m triaxdem.cost plans with it too.
PLAN = job_plan.of(Path(workflow.basedir))

def checkout_path(path):
    """A tool's path as the rules' params give it: relative to the checkout
    (the working directory) when the tool lies inside it, else as given. A
    param that changes reruns its jobs, so the same tool must give the same
    param whoever names it: `--config triax=$PWD/build/solver/triax` (the
    tests' TRIAX_BIN), the default `build/solver/triax`, and the same checkout
    moved or copied elsewhere all plan the same jobs."""
    given = Path(os.path.abspath(path))  # symlinks kept: .venv/bin/python is one
    for tool, here in ((given, Path(os.path.abspath("."))), (given.resolve(), Path.cwd().resolve())):
        try:
            rel = tool.relative_to(here)
        except ValueError:
            continue
        # a tool at the top of the checkout keeps a ./ (a bare name is looked up on PATH)
        return str(rel) if len(rel.parts) > 1 else f"./{rel}"
    return str(path)


# The interpreter of the rules' scripts: the checkout's venv by a relative
# path, so that a moved or copied checkout stays up to date; outside a
# bootstrapped checkout (a workflow copy in the tests), the one that runs
# snakemake. No environments per rule: the bootstrap's venv and the Debian
# packages are the one environment.
PYTHON = ".venv/bin/python" if Path(".venv/bin/python").exists() else checkout_path(sys.executable)
# The solver, named the same whoever calls (checkout_path).
TRIAX = checkout_path(config["triax"])


SCALES = list(job_plan.SCALES)
STUDIES = PLAN.studies
STUDY = PLAN.study
# The paper's studies (`all`, `smoke`, the figures); the others (the numerics
# study `convergence`) have targets of their own.
PAPER_STUDIES = PLAN.paper_studies
SCALE = PLAN.scale
compose = PLAN.compose
cases = PLAN.cases  # (study, scale) -> the cases that scale runs
runnable = PLAN.runnable  # (study, scale, case) -> whether the solver can run it
specimen_id = PLAN.specimen_id  # (study, case, scale) -> the specimen it loads
SPECIMEN_OWNER = PLAN.specimen_owner  # (scale, specimen id) -> (study, case) whose scene prepares it
RUN_OWNER = PLAN.run_owner  # (scale, study, case) -> (study, case) that runs the scene (rule `run` copies)


def run_owner(study, case, scale):
    return RUN_OWNER[(scale, study, case)]


def run_inputs(w):
    """A run's scene and specimen; for a duplicate scene, the owner's result."""
    owner = run_owner(w.study, w.case, w.scale)
    if owner != (w.study, w.case):
        return {"same_as": result_path(w.scale, *owner)}
    return {"scene": f"results/{w.scale}/{w.study}/{w.case}/scene.yaml",
            "specimen": f"results/{w.scale}/specimens/{specimen_id(w.study, w.case, w.scale)}.h5"}


def run_command(w, input, output, threads):
    checksum = f"{PYTHON} -m triaxdem.integrity write {output.result}"
    if "same_as" in input.keys():  # atomic copies: no half-written result
        src = Path(input.same_as)
        return (f"(echo 'same scene as {src}: copied' >&2"
                f" && cp {src} {output.result}.tmp && cp {src.with_suffix('.xdmf')} {output.xdmf}.tmp"
                f" && mv {output.xdmf}.tmp {output.xdmf} && mv {output.result}.tmp {output.result}"
                f" && {checksum})")
    return (f"{TRIAX} run {input.scene} --specimen {input.specimen} -o {output.result} --threads {threads}"
            f" && {checksum}")


def result_path(scale, study, case):
    return f"results/{scale}/{study}/{case}/result.h5"


def study_targets(scale, only=None):
    """Results and figures of every runnable case of the studies at `scale`."""
    out = []
    for study in PAPER_STUDIES if only is None else [only]:
        runs = [c for c in cases(study, scale) if runnable(study, scale, c)]
        if not runs:
            # Not runnable yet: asked for alone, its scene rule says why.
            if only is not None:
                out += [f"results/{scale}/{study}/{c}/scene.yaml" for c in cases(study, scale)]
            continue
        out += [result_path(scale, study, c) for c in runs]
        out += expand("results/{scale}/figures/overview_{study}.{ext}", scale=scale, study=study, ext=["png", "pdf"])
    return out


def overview_inputs(w):
    """The results a study's overview figure plots."""
    return [result_path(w.scale, w.study, c) for c in cases(w.study, w.scale) if runnable(w.study, w.scale, c)]


# The paper's figures and tables, each fed by the studies that list it under
# `figures:`; figure 1 (the contact law), figure 14 (the grain shapes) and
# Table I (their indexes) also have products that need no simulation.
PAPER_FIGURES = [f"fig{n:02d}" for n in range(1, 29)] + ["table1"]
FIGURE_STUDIES = {f: [] for f in PAPER_FIGURES}
for _study in STUDIES:
    for _fig in STUDY[_study].get("figures", []):
        FIGURE_STUDIES[_fig].append(_study)


# Figures drawn from runs: one script per figure, figures/figNN_<what>.py
# (figure 1 and 14 have rules of their own, they need no run). The generic
# rule `paper_figure` calls   script -o OUT.png RESULT.h5 ...   with the results
# of every runnable case of the studies that list the figure; a script reads
# the study and case of each result from its path results/<scale>/<study>/<case>/.
RUN_FIGURE_SCRIPTS = {
    p.stem[:5]: p.stem
    for p in sorted(Path("figures").glob("fig[0-9][0-9]_*.py"))
    if p.stem[:5] not in ("fig01", "fig14")
}


def run_figure_inputs(scale, figure):
    """The results a run-fed figure plots at `scale` (empty: nothing to plot yet)."""
    return [result_path(scale, study, c)
            for study in FIGURE_STUDIES[figure]
            for c in cases(study, scale) if runnable(study, scale, c)]


def run_figure_products(scale, figure):
    if figure not in RUN_FIGURE_SCRIPTS or not run_figure_inputs(scale, figure):
        return []
    return [f"results/{scale}/figures/{RUN_FIGURE_SCRIPTS[figure]}.{ext}" for ext in ("png", "pdf")]


def figure_targets(scale, figure, explain_missing=True):
    """What target `figure` builds at `scale`: the runs and overview plots of
    the studies that feed it, plus the figure's own product where it has one.
    With explain_missing, a study that cannot run yet contributes its scene
    files, whose rule says why (for the figure's own target, not for `all`)."""
    out = []
    for study in FIGURE_STUDIES[figure]:
        if explain_missing or any(runnable(study, scale, c) for c in cases(study, scale)):
            out += study_targets(scale, only=study)
    if figure == "table1":
        out += [f"results/{scale}/tables/table1_shape_indexes.{ext}" for ext in ("png", "pdf", "csv")]
    if figure == "fig14":
        out += [f"results/{scale}/figures/fig14_grain_shapes.{ext}" for ext in ("png", "pdf")]
    if figure == "fig01":
        out += [f"results/{scale}/figures/fig01_contact_law.{ext}" for ext in ("png", "pdf")]
    out += run_figure_products(scale, figure)
    return out


def report_inputs(scale):
    """Runs and figure PNGs of every paper figure target at `scale`, for the report page."""
    runs, figs = [], []
    for f in PAPER_FIGURES:
        for t in figure_targets(scale, f, explain_missing=False):
            if t.endswith("result.h5"):
                runs.append(t)
            elif t.endswith(".png"):
                figs.append(t)
    figs.append(table2_product(scale))
    return sorted(set(runs)), sorted(set(figs))


def table2_product(scale):
    """The table of the scalar results of every run of the scale."""
    return f"results/{scale}/tables/table2_study_results.png"


def runs_so_far(scale):
    """The report's runs that are on disk now."""
    return [r for r in report_inputs(scale)[0] if Path(r).exists()]


def figures_so_far(scale):
    """The PNGs of the paper figures (and their studies' overviews) whose runs
    are all on disk now; Table I, figures 1 and 14 need no run."""
    figs = [f"results/{scale}/tables/table1_shape_indexes.png", f"results/{scale}/figures/fig14_grain_shapes.png",
            f"results/{scale}/figures/fig01_contact_law.png"]
    for f in PAPER_FIGURES:
        targets = figure_targets(scale, f, explain_missing=False)
        if all(Path(t).exists() for t in targets if t.endswith("result.h5")):
            figs += [t for t in targets if t.endswith(".png")]
    return sorted(set(figs))


def report_products(scale, page="report"):
    """A report page (report or report_so_far) and the scorecard figure that
    heads it (rule scorecard_figure)."""
    return [f"results/{scale}/{page}.md", f"results/{scale}/figures/scorecard{page.removeprefix('report')}.png"]


def record_inputs(scale):
    """What the record takes its page from: the report page when every run is
    on disk, else the page of the runs finished so far."""
    return report_if_complete(scale) or report_products(scale, "report_so_far")


def report_if_complete(scale):
    """The report page of `scale` (and its scorecard figure) when every run it
    lists exists (else nothing)."""
    runs, _ = report_inputs(scale)
    return report_products(scale) if runs and all(Path(r).exists() for r in runs) else []


def convergence_targets():
    """The run-time-versus-error study: its runs (always at scale `exact`, the
    study sets its own small specimen) and the Pareto figure and table."""
    runs = [result_path("exact", "convergence", c) for c in cases("convergence", "exact")]
    return runs + [f"results/exact/figures/convergence_pareto.{ext}" for ext in ("png", "pdf", "csv")]


def estimated_runtime(rule):
    """The `runtime` (minutes) of a prepare or run job: its cost estimate
    (python -m triaxdem.cost, config/cost_model.yaml) x the model's margin, at
    least its floor. Without a solver to ask (not built yet) the flat 1 day
    (prepare) / 7 days (run) of before, said once."""
    from triaxdem import cost

    flat = 24 * 60 if rule == "prepare" else 7 * 24 * 60

    def runtime(wildcards, threads):
        name = wildcards.specimen if rule == "prepare" else f"{wildcards.study}/{wildcards.case}"
        try:
            return cost.job_runtime_minutes(wildcards.scale, rule, name, threads, TRIAX)
        except cost.CostError as e:
            if not _RUNTIME_WARNED:
                _RUNTIME_WARNED.append(True)
                print(f"runtime of {rule} {name}: no estimate ({e}); asking for {flat} min", file=sys.stderr)
            return flat

    return runtime


_RUNTIME_WARNED = []
