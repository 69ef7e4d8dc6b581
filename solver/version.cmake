# Writes generated/version.hpp at every build (not only at configure time), so
# that a binary names the commit it was built from, with "-dirty" when the
# solver's sources differ from that commit. Run by the triax_version target:
#   cmake -DSOURCE_DIR=... -DINPUT=version.hpp.in -DOUTPUT=... -DGIT=git
#         -DPROJECT_VERSION=... -P version.cmake
# The file is rewritten only when its text changes, so an unchanged tree
# rebuilds nothing.
set(TRIAX_GIT_COMMIT "unknown")
if(GIT)
  execute_process(COMMAND ${GIT} rev-parse --short=12 HEAD
                  WORKING_DIRECTORY ${SOURCE_DIR}
                  OUTPUT_VARIABLE commit OUTPUT_STRIP_TRAILING_WHITESPACE
                  RESULT_VARIABLE commit_rc ERROR_QUIET)
  if(commit_rc EQUAL 0 AND commit)
    set(TRIAX_GIT_COMMIT "${commit}")
    # What the binary is built from: the solver's sources and the build files.
    # Changes elsewhere (docs, Python, results) do not make it dirty.
    execute_process(COMMAND ${GIT} diff --quiet HEAD -- solver CMakeLists.txt
                    WORKING_DIRECTORY ${SOURCE_DIR}
                    RESULT_VARIABLE diff_rc ERROR_QUIET)
    execute_process(COMMAND ${GIT} ls-files --others --exclude-standard -- solver
                    WORKING_DIRECTORY ${SOURCE_DIR}
                    OUTPUT_VARIABLE untracked OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
    if(NOT diff_rc EQUAL 0 OR untracked)
      string(APPEND TRIAX_GIT_COMMIT "-dirty")
    endif()
  endif()
endif()
configure_file(${INPUT} ${OUTPUT}.tmp @ONLY)
file(COPY_FILE ${OUTPUT}.tmp ${OUTPUT} ONLY_IF_DIFFERENT)
file(REMOVE ${OUTPUT}.tmp)
