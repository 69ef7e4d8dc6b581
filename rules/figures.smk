# Figures: plotting only reads results, so restyling never reruns a simulation.


def overview_inputs(w):
    return [result_path(w.scale, w.study, c) for c in cases(w.study, w.scale) if runnable(w.study, w.scale, c)]


rule overview:
    input:
        overview_inputs,
    output:
        png="results/{scale}/figures/overview_{study}.png",
        pdf="results/{scale}/figures/overview_{study}.pdf",
    log:
        "results/{scale}/figures/overview_{study}.log",
    localrule: True
    shell:
        "{PYTHON} figures/study_overview.py --title {wildcards.study} -o {output.png} {input} 2> {log}"
