# What the `triax` solver needs to build and run, for `snakemake --sdm conda`
# (build it inside this environment: cmake -S . -B build && cmake --build build).
# The default set-up installs the Debian packages of scripts/bootstrap.sh instead.
channels: [conda-forge]
dependencies:
  - cmake>=3.25
  - cxx-compiler
  - eigen
  - hdf5
  - gsl
  - yaml-cpp
  - cli11
  - qhull
  - gtest
  - benchmark
