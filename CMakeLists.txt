cmake_minimum_required(VERSION 3.25)
project(triax_dem VERSION 0.1.0 LANGUAGES C CXX)

# Release by default; results must not depend on the machine, so no
# -march=native unless asked for.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
option(TRIAX_NATIVE "Tune for this CPU (-march=native); changes result bits across machines" OFF)
option(TRIAX_BUILD_TESTS "Build the GoogleTest suite" ON)
option(TRIAX_BUILD_BENCHMARKS "Build the Google Benchmark kernels" ON)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(GSL REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(yaml-cpp REQUIRED)
find_package(Git QUIET)

enable_testing()
add_subdirectory(solver)
if(TRIAX_BUILD_TESTS)
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(TRIAX_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
