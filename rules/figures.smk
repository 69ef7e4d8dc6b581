# Figures: plotting only reads results, so restyling never reruns a simulation.


rule overview:
    conda:
        "../workflow/envs/python.yaml"
    input:
        overview_inputs,
    output:
        png="results/{scale}/figures/overview_{study}.png",
        pdf="results/{scale}/figures/overview_{study}.pdf",
    log:
        "results/{scale}/figures/overview_{study}.log",
    params:
        python=PYTHON,
    localrule: True
    shell:
        "{params.python} figures/study_overview.py --title {wildcards.study} -o {output.png} {input} 2> {log}"


rule table1_shape_indexes:
    """Table I from the solver's own shape library (computed, not copied)."""
    conda:
        "../workflow/envs/solver.yaml"
    output:
        "results/{scale}/tables/table1_shape_indexes.csv",
    log:
        "results/{scale}/tables/table1_shape_indexes.log",
    params:
        triax=config["triax"],
    localrule: True
    shell:
        "{params.triax} shapes > {output}.tmp 2> {log} && mv {output}.tmp {output}"
