# Figures: plotting only reads results, so restyling never reruns a simulation.


rule overview:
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
