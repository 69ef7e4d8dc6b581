# Scenes, specimen preparation and loading runs.


rule scene:
    output:
        "results/{scale}/{study}/{case}/scene.yaml",
    log:
        "results/{scale}/{study}/{case}/scene.log",
    params:
        python=PYTHON,
        triax=TRIAX,
    localrule: True
    shell:
        "({params.python} workflow/scripts/make_scene.py {wildcards.study} {wildcards.case} {wildcards.scale} -o {output}"
        " && {params.triax} check {output}) > {log} 2>&1 || (cat {log} >&2; exit 1)"


rule specimen_scene:
    output:
        "results/{scale}/specimens/{specimen}.yaml",
    log:
        "results/{scale}/specimens/{specimen}.scene.log",
    params:
        owner=lambda w: SPECIMEN_OWNER[(w.scale, w.specimen)],
        python=PYTHON,
    localrule: True
    shell:
        "{params.python} workflow/scripts/make_scene.py {params.owner[0]} {params.owner[1]} {wildcards.scale}"
        " -o {output} 2> {log}"


rule prepare:
    input:
        "results/{scale}/specimens/{specimen}.yaml",
    output:
        specimen="results/{scale}/specimens/{specimen}.h5",
        # its SHA-256, checked when the workflow starts (triaxdem.integrity)
        checksum="results/{scale}/specimens/{specimen}.h5.sha256",
    log:
        "results/{scale}/specimens/{specimen}.log",
    benchmark:
        "results/{scale}/specimens/{specimen}.benchmark.tsv"
    params:
        triax=TRIAX,
        python=PYTHON,
    threads: config["threads_per_run"]
    resources:
        mem_mb=2000,
        runtime=estimated_runtime("prepare"),
    shell:
        "{params.triax} prepare {input} -o {output.specimen} --threads {threads} 2> {log}"
        " && {params.python} -m triaxdem.integrity write {output.specimen}"


rule run:
    input:
        unpack(run_inputs),
    output:
        result="results/{scale}/{study}/{case}/result.h5",
        # the snapshots for ParaView; it points into result.h5, so it goes with it
        xdmf="results/{scale}/{study}/{case}/result.xdmf",
        checksum="results/{scale}/{study}/{case}/result.h5.sha256",
    log:
        "results/{scale}/{study}/{case}/run.log",
    benchmark:
        "results/{scale}/{study}/{case}/benchmark.tsv"
    params:
        command=run_command,
    threads: config["threads_per_run"]
    resources:
        mem_mb=2000,
        runtime=estimated_runtime("run"),
    shell:
        "( {params.command} ) 2> {log}"  # spaced: "((" would be arithmetic
