# triax-dem workflow: every parameter study of Kozicki, Tejchman & Muehlhaus
# (2014), from scene files to HDF5 results to figures.
#   snakemake --cores 2 smoke          the CI-sized reproduction
#   snakemake --cores 2 <study>        one study at config scale (default smoke)
#   snakemake --cores 2 all --config scale=paper
from snakemake.utils import min_version, validate

min_version("9.0")

configfile: "config/config.yaml"
validate(config, "config/schema.yaml")

include: "rules/common.smk"
include: "rules/simulate.smk"
include: "rules/figures.smk"


rule all:
    default_target: True
    input:
        study_targets(config["scale"]),
        [figure_targets(config["scale"], f, explain_missing=False) for f in PAPER_FIGURES],
        table2_product(config["scale"]),


rule smoke:
    input:
        study_targets("smoke"),
        [figure_targets("smoke", f, explain_missing=False) for f in PAPER_FIGURES],
        table2_product("smoke"),
        report_products("smoke"),


# One target per study: its runs, its overview plot and the paper figures it
# feeds, so a rerun of one study leaves none of them stale. A figure that other
# studies feed too (fig03, fig24) brings their runs along. The report page
# links the figure files, so it shows the new ones; its scorecard and runs
# table are remade too when every run the page lists is on disk (the scale
# has been run), rather than running the whole scale for it.
for _study in PAPER_STUDIES:

    rule:
        name:
            _study
        input:
            study_targets(config["scale"], only=_study),
            [figure_targets(config["scale"], f, explain_missing=False)
             for f in STUDY[_study].get("figures", []) if f in PAPER_FIGURES],
            report_if_complete(config["scale"]),


rule report:
    input:
        report_products(config["scale"]),


# One target per paper figure and table (fig01 ... fig28, table1).
for _figure in PAPER_FIGURES:

    rule:
        name:
            _figure
        input:
            figure_targets(config["scale"], _figure),


rule record:
    """reproduction/<scale>/: the scale's finished runs (attributes and series,
    no snapshots), its report page, scorecard and figures, compact, to commit
    (python -m triaxdem.record add; a later sitting adds to it, and it refuses
    other bits for a recorded scene). Runs no simulation: it records what the
    scale has run, with the report page remade first when every run is there
    (else the page of the runs so far, results/<scale>/report_so_far.md):
    scripts/snakemake.sh --cores 2 record --config scale=fast."""
    input:
        record_inputs(config["scale"]),
    params:
        python=PYTHON,
        scale=config["scale"],
    log:
        f"results/{config['scale']}/record.log",
    localrule: True
    shell:
        "{params.python} -m triaxdem.record add --scale {params.scale} --results results/{params.scale}"
        " --record reproduction/{params.scale} 2>&1 | tee {log}"


rule convergence:
    """Run time against error of the numerics (figures/convergence_pareto.py)."""
    input:
        convergence_targets(),


rule cost:
    """The estimated CPU hours and wall time of `all` at the configured scale
    on --cores (python -m triaxdem.cost estimate; config/cost_model.yaml):
    scripts/snakemake.sh --cores 2 cost --config scale=paper. Runs nothing else."""
    localrule: True
    params:
        python=PYTHON,
        triax=TRIAX,
        scale=config["scale"],
        threads=config["threads_per_run"],
        cores=lambda w: workflow.cores,  # at job time: a --report or lint run gives no --cores
    log:
        f"results/{config['scale']}/cost.log",
    shell:
        "{params.python} -m triaxdem.cost --triax {params.triax} estimate --scale {params.scale}"
        " --cores {params.cores} --threads-per-run {params.threads} 2>&1 | tee {log}"
