file(GLOB TRIAX_TEST_SOURCES CONFIGURE_DEPENDS cpp/*.cpp)
add_executable(triax_tests ${TRIAX_TEST_SOURCES})
target_link_libraries(triax_tests PRIVATE triax_core GTest::gtest GTest::gtest_main)
include(GoogleTest)
gtest_discover_tests(triax_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "unit" ENVIRONMENT "OMP_WAIT_POLICY=PASSIVE")

# The pytest suite (analysis, HDF5 contract, CLI, workflow), with the venv
# the bootstrap script builds.
set(TRIAX_VENV_PYTHON ${PROJECT_SOURCE_DIR}/.venv/bin/python)
add_test(NAME pytest
         COMMAND ${TRIAX_VENV_PYTHON} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(pytest PROPERTIES LABELS "python"
  ENVIRONMENT "TRIAX_BIN=$<TARGET_FILE:triax>;PYTHONPATH=${PROJECT_SOURCE_DIR}/python;OMP_WAIT_POLICY=PASSIVE")
