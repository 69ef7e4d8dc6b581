# Which scale `all` and the study targets run (smoke, fast, paper); override
# with `--config scale=paper`.
scale: smoke
triax: build/solver/triax
threads_per_run: 1
