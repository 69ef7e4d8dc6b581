file(GLOB TRIAX_TEST_SOURCES CONFIGURE_DEPENDS cpp/*.cpp)
add_executable(triax_tests ${TRIAX_TEST_SOURCES})
target_link_libraries(triax_tests PRIVATE triax_core GTest::gtest GTest::gtest_main)
# test_cluster_shape.cpp checks the compiled-in shape library against the file.
target_compile_definitions(triax_tests PRIVATE
  TRIAX_CLUSTER_SHAPES_YAML_FILE="${PROJECT_SOURCE_DIR}/solver/shapes/cluster_shapes.yaml")
include(GoogleTest)
gtest_discover_tests(triax_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "unit" ENVIRONMENT "OMP_WAIT_POLICY=PASSIVE")

# The fuzz targets (tests/fuzz) built without libFuzzer and replayed over
# their committed corpus: every build compiles them (the fuzzers themselves
# need clang, TRIAX_FUZZ) and every test run feeds them the kept inputs.
if(NOT TRIAX_FUZZ)
  foreach(target scene state)
    add_executable(fuzz_${target}_replay fuzz/fuzz_${target}.cpp fuzz/replay_main.cpp)
    target_link_libraries(fuzz_${target}_replay PRIVATE triax_core)
    add_test(NAME fuzz_${target}_replay COMMAND fuzz_${target}_replay ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus/${target})
    set_tests_properties(fuzz_${target}_replay PROPERTIES LABELS "unit;fuzz")
  endforeach()
endif()

# The pytest suite, with the venv the bootstrap script builds, in two entries
# that ctest -j2 runs side by side: `pytest_workflow` runs the smoke workflow
# (once, in a copy of the checkout: conftest.py smoke_run; the checkout's
# results/ stay untouched) and what reads its outputs (figures, scorecard,
# the README's next commands finding nothing to do); `pytest` all the rest
# (analysis, HDF5 contract, CLI, triaxial and cluster runs, dry runs).
set(TRIAX_VENV_PYTHON ${PROJECT_SOURCE_DIR}/.venv/bin/python)
set(TRIAX_SMOKE_TESTS python/test_workflow.py python/test_figures_c6.py python/test_figures_sm.py
    python/test_scorecard.py python/test_readme_commands.py python/test_figures_look.py
    python/test_figures_report.py)
set(TRIAX_PYTEST ${TRIAX_VENV_PYTHON} -m pytest -q -p no:cacheprovider --durations=8)
# triaxdem is the editable install scripts/bootstrap.sh makes in the venv (no PYTHONPATH).
set(TRIAX_PYTEST_ENV "TRIAX_BIN=$<TARGET_FILE:triax>;OMP_WAIT_POLICY=PASSIVE")
set(TRIAX_PYTEST_IGNORE "")
foreach(t ${TRIAX_SMOKE_TESTS})
  list(APPEND TRIAX_PYTEST_IGNORE "--ignore=${CMAKE_CURRENT_SOURCE_DIR}/${t}")
endforeach()
add_test(NAME pytest
         COMMAND ${TRIAX_PYTEST} -m "not slurm" ${TRIAX_PYTEST_IGNORE} ${CMAKE_CURRENT_SOURCE_DIR}/python
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(pytest PROPERTIES LABELS "python" ENVIRONMENT "${TRIAX_PYTEST_ENV}")
list(TRANSFORM TRIAX_SMOKE_TESTS PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
add_test(NAME pytest_workflow
         COMMAND ${TRIAX_PYTEST} -m "not slurm" ${TRIAX_SMOKE_TESTS}
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(pytest_workflow PROPERTIES LABELS "python;workflow" ENVIRONMENT "${TRIAX_PYTEST_ENV}")

# The smoke workflow through a real single-node SLURM on localhost
# (scripts/slurm_localhost.sh installs and starts it; the test skips with the
# script's reason where that cannot be done, TRIAX_REQUIRE_SLURM=1 fails instead).
add_test(NAME pytest_slurm
         COMMAND ${TRIAX_PYTEST} -rs -m slurm ${CMAKE_CURRENT_SOURCE_DIR}/python/test_slurm.py
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(pytest_slurm PROPERTIES LABELS "python;slurm" TIMEOUT 1200 ENVIRONMENT "${TRIAX_PYTEST_ENV}")

# Formatting and lint (scripts/lint.sh): a mis-formatted file fails the suite.
add_test(NAME lint COMMAND ${PROJECT_SOURCE_DIR}/scripts/lint.sh WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(lint PROPERTIES LABELS "lint")
