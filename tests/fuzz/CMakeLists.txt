# libFuzzer targets (TRIAX_FUZZ=ON, clang): scripts/sanitize.sh runs each for a
# bounded time over the committed corpus in corpus/<target>/.
foreach(target scene state)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE triax_core)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
