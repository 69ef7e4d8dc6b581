# Figures: plotting only reads results, so restyling never reruns a simulation.
#
# Every figure and table PNG is marked for `snakemake --report`: its caption is
# the docstring of the script that draws it (workflow/scripts/figure_captions.py,
# through the param `caption` and workflow/report/figure.rst), its category the
# kind of product. The page results/<scale>/report.md (rule report_page) is the
# project's own report, with the scorecard and the runs.
from figure_captions import rst_caption

CAPTION = "../workflow/report/figure.rst"  # relative to this file


rule overview:
    input:
        overview_inputs,
    output:
        png=report("results/{scale}/figures/overview_{study}.png", caption=CAPTION, category="Study overviews"),
        pdf="results/{scale}/figures/overview_{study}.pdf",
    log:
        "results/{scale}/figures/overview_{study}.log",
    params:
        python=PYTHON,
        caption=lambda w: rst_caption(f"overview_{w.study}"),
    localrule: True
    shell:
        "{params.python} figures/study_overview.py --title {wildcards.study} -o {output.png} {input} 2> {log}"


rule shape_library:
    """The cluster shapes of the solver's library (computed, not copied)."""
    output:
        "results/{scale}/figures/shape_library.h5",
    log:
        "results/{scale}/figures/shape_library.log",
    params:
        triax=TRIAX,
    localrule: True
    shell:
        "{params.triax} shapes -o {output} > {log} 2>&1"


rule table1_shape_indexes:
    input:
        "results/{scale}/figures/shape_library.h5",
    output:
        png=report("results/{scale}/tables/table1_shape_indexes.png", caption=CAPTION, category="Paper tables"),
        pdf="results/{scale}/tables/table1_shape_indexes.pdf",
        csv="results/{scale}/tables/table1_shape_indexes.csv",
    log:
        "results/{scale}/tables/table1_shape_indexes.log",
    params:
        python=PYTHON,
        caption=rst_caption("table1_shape_indexes"),
    localrule: True
    shell:
        "{params.python} figures/table1_shape_indexes.py {input} -o {output.png} 2> {log}"


rule fig14_grain_shapes:
    input:
        "results/{scale}/figures/shape_library.h5",
    output:
        png=report("results/{scale}/figures/fig14_grain_shapes.png", caption=CAPTION, category="Paper figures"),
        pdf="results/{scale}/figures/fig14_grain_shapes.pdf",
    log:
        "results/{scale}/figures/fig14_grain_shapes.log",
    params:
        python=PYTHON,
        caption=rst_caption("fig14_grain_shapes"),
    localrule: True
    shell:
        "{params.python} figures/fig14_grain_shapes.py {input} -o {output.png} 2> {log}"


rule contact_law_curves:
    """Figure 1's data: one contact through the solver's own law."""
    output:
        "results/{scale}/figures/fig01_contact_law.h5",
    log:
        "results/{scale}/figures/fig01_contact_law.h5.log",
    params:
        triax=TRIAX,
    localrule: True
    shell:
        "{params.triax} contact-law -o {output} > {log} 2>&1"


rule fig01_contact_law:
    input:
        "results/{scale}/figures/fig01_contact_law.h5",
    output:
        png=report("results/{scale}/figures/fig01_contact_law.png", caption=CAPTION, category="Paper figures"),
        pdf="results/{scale}/figures/fig01_contact_law.pdf",
    log:
        "results/{scale}/figures/fig01_contact_law.log",
    params:
        python=PYTHON,
        caption=rst_caption("fig01_contact_law"),
    localrule: True
    shell:
        "{params.python} figures/fig01_contact_law.py {input} -o {output.png} 2> {log}"


rule report_page:
    """results/<scale>/report.md: every run and figure of the scale."""
    input:
        runs=lambda w: report_inputs(w.scale)[0],
        figures=lambda w: report_inputs(w.scale)[1],
        shapes="results/{scale}/figures/shape_library.h5",
    output:
        page="results/{scale}/report.md",
        scorecard="results/{scale}/report_scorecard.csv",
    log:
        "results/{scale}/report.log",
    params:
        python=PYTHON,
    localrule: True
    shell:
        "{params.python} workflow/scripts/make_report.py --scale {wildcards.scale} --results {input.runs}"
        " --figures {input.figures} --shape-library {input.shapes} -o {output.page} 2> {log}"


rule scorecard_figure:
    """The scorecard as a figure (figures/scorecard_figure.py), from the
    scorecard CSV a report page writes beside it; it heads that page."""
    input:
        script="figures/scorecard_figure.py",
        scorecard=lambda w: f"results/{w.scale}/report{w.name.removeprefix('scorecard')}_scorecard.csv",
    output:
        png=report("results/{scale}/figures/{name}.png", caption=CAPTION, category="Scorecard"),
        pdf="results/{scale}/figures/{name}.pdf",
    log:
        "results/{scale}/figures/{name}.log",
    wildcard_constraints:
        name="scorecard|scorecard_so_far",
    params:
        python=PYTHON,
        caption=rst_caption("scorecard_figure"),
    localrule: True
    shell:
        "{params.python} {input.script} -o {output.png} {input.scorecard} 2> {log}"


rule paper_figure:
    """A paper figure drawn from runs (see RUN_FIGURE_SCRIPTS in common.smk)."""
    input:
        script="figures/{stem}.py",
        results=lambda w: run_figure_inputs(w.scale, w.stem[:5]),
    output:
        png=report("results/{scale}/figures/{stem}.png", caption=CAPTION, category="Paper figures"),
        pdf="results/{scale}/figures/{stem}.pdf",
    log:
        "results/{scale}/figures/{stem}.log",
    wildcard_constraints:
        stem="|".join(RUN_FIGURE_SCRIPTS.values()) or "(?!)",
    params:
        python=PYTHON,
        caption=lambda w: rst_caption(w.stem),
    localrule: True
    shell:
        "{params.python} {input.script} -o {output.png} {input.results} 2> {log}"


rule report_so_far:
    """results/<scale>/report_so_far.md: the report page of the runs finished
    so far (a scale run over several sittings) and of the figures whose runs
    are all among them; the record takes it while the scale is unfinished."""
    input:
        runs=lambda w: runs_so_far(w.scale),
        figures=lambda w: figures_so_far(w.scale),
        shapes="results/{scale}/figures/shape_library.h5",
    output:
        page="results/{scale}/report_so_far.md",
        scorecard="results/{scale}/report_so_far_scorecard.csv",
    log:
        "results/{scale}/report_so_far.log",
    params:
        python=PYTHON,
        planned=lambda w: len(report_inputs(w.scale)[0]),
    localrule: True
    shell:
        "{params.python} workflow/scripts/make_report.py --scale {wildcards.scale} --results {input.runs}"
        " --figures {input.figures} --shape-library {input.shapes} --planned {params.planned} -o {output.page} 2> {log}"


rule table2_study_results:
    """The scalar results of every runnable study run of the scale, one row each."""
    input:
        lambda w: [t for t in study_targets(w.scale) if t.endswith("result.h5")],
    output:
        png=report("results/{scale}/tables/table2_study_results.png", caption=CAPTION, category="Study results"),
        pdf="results/{scale}/tables/table2_study_results.pdf",
        csv="results/{scale}/tables/table2_study_results.csv",
    log:
        "results/{scale}/tables/table2_study_results.log",
    params:
        python=PYTHON,
        caption=rst_caption("table2_study_results"),
    localrule: True
    shell:
        "{params.python} figures/table2_study_results.py -o {output.png} {input} 2> {log}"


rule convergence_pareto:
    """Error of each numerics case against the study's reference, against its CPU time."""
    input:
        script="figures/convergence_pareto.py",
        results=lambda w: [result_path(w.scale, "convergence", c) for c in cases("convergence", w.scale)],
    output:
        png=report("results/{scale}/figures/convergence_pareto.png", caption=CAPTION, category="Numerics"),
        pdf="results/{scale}/figures/convergence_pareto.pdf",
        csv="results/{scale}/figures/convergence_pareto.csv",
    log:
        "results/{scale}/figures/convergence_pareto.log",
    params:
        python=PYTHON,
        reference=STUDY["convergence"]["reference"],
        caption=rst_caption("convergence_pareto"),
    localrule: True
    shell:
        "{params.python} {input.script} --reference {params.reference} -o {output.png} {input.results} 2> {log}"
