# The solver: a core library (physics, I/O) and the `triax` executable.
set(TRIAX_GIT_COMMIT "unknown")
if(GIT_FOUND)
  execute_process(COMMAND ${GIT_EXECUTABLE} rev-parse --short=12 HEAD
                  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                  OUTPUT_VARIABLE TRIAX_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(NOT TRIAX_GIT_COMMIT)
    set(TRIAX_GIT_COMMIT "unknown")
  endif()
endif()
configure_file(src/version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/version.hpp @ONLY)

file(GLOB_RECURSE TRIAX_CORE_SOURCES CONFIGURE_DEPENDS src/*.cpp)
list(FILTER TRIAX_CORE_SOURCES EXCLUDE REGEX ".*/app/main\\.cpp$")
add_library(triax_core STATIC ${TRIAX_CORE_SOURCES})
target_include_directories(triax_core PUBLIC src ${CMAKE_CURRENT_BINARY_DIR}/generated ${HDF5_INCLUDE_DIRS})
target_link_libraries(triax_core PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX GSL::gsl yaml-cpp ${HDF5_C_LIBRARIES})
# -fno-math-errno lets sqrt compile to one instruction; it changes no result bits.
target_compile_options(triax_core PUBLIC -Wall -Wextra -Wno-unknown-pragmas -fno-math-errno)
if(TRIAX_NATIVE)
  target_compile_options(triax_core PUBLIC -march=native)
endif()

add_executable(triax src/app/main.cpp)
target_link_libraries(triax PRIVATE triax_core CLI11::CLI11)

# GCC 12 warns inside yaml-cpp's own headers (a false positive).
set_source_files_properties(src/io/scene.cpp PROPERTIES COMPILE_OPTIONS -Wno-dangling-pointer)
