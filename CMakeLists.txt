cmake_minimum_required(VERSION 3.25)
project(triax_dem VERSION 0.1.0 LANGUAGES C CXX)

# Release by default; results must not depend on the machine, so no
# -march=native unless asked for.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
option(TRIAX_NATIVE "Tune for this CPU (-march=native); changes result bits across machines" OFF)
# AVX2 code generation without FMA: wider registers and three-operand
# instructions give the same IEEE results as the SSE2 baseline (FMA, the one
# instruction that rounds differently, stays off), so the result bits do not
# change; a build without it is just slower (checked: solver/README.md,
# "Reproducibility"). On by default where the compiling machine has AVX2; a
# binary built so stops with a message on a CPU without it.
include(CheckCXXCompilerFlag)
include(CheckCXXSourceRuns)
set(TRIAX_AVX2_DEFAULT OFF)
check_cxx_compiler_flag("-mavx2 -mno-fma" TRIAX_COMPILER_HAS_AVX2)
if(TRIAX_COMPILER_HAS_AVX2 AND NOT CMAKE_CROSSCOMPILING)
  check_cxx_source_runs("int main() { return __builtin_cpu_supports(\"avx2\") ? 0 : 1; }" TRIAX_CPU_HAS_AVX2)
  if(TRIAX_CPU_HAS_AVX2)
    set(TRIAX_AVX2_DEFAULT ON)
  endif()
endif()
option(TRIAX_AVX2 "AVX2 code without FMA (-mavx2 -mno-fma; same result bits as without)" ${TRIAX_AVX2_DEFAULT})
option(TRIAX_BUILD_TESTS "Build the GoogleTest suite" ON)
option(TRIAX_BUILD_BENCHMARKS "Build the Google Benchmark kernels" ON)
# Sanitizer build (scripts/sanitize.sh): AddressSanitizer and UndefinedBehavior-
# Sanitizer on every target, any report fatal. Use a separate build folder.
option(TRIAX_SANITIZE "Build with -fsanitize=address,undefined (a separate build folder)" OFF)
# libFuzzer targets over the scene parser and the state-file reader (tests/fuzz;
# needs clang; scripts/sanitize.sh builds them with the sanitizers).
option(TRIAX_FUZZ "Build the libFuzzer targets (clang only)" OFF)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(GSL REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(Git QUIET)

if(TRIAX_SANITIZE OR TRIAX_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined -fno-sanitize-recover=all)
endif()
if(TRIAX_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "TRIAX_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

enable_testing()
add_subdirectory(solver)
if(TRIAX_BUILD_TESTS)
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(TRIAX_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(TRIAX_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
