# The Python side of the workflow (scene composition, figures) for
# `snakemake --sdm conda`; the same pins as requirements.txt, which the
# default set-up (scripts/bootstrap.sh, a venv) uses instead.
channels: [conda-forge]
dependencies:
  - python=3.11
  - numpy=2.4.6
  - h5py=3.16.0
  - matplotlib=3.11.2
  - pyyaml=6.0.4
  - scipy=1.17.1
