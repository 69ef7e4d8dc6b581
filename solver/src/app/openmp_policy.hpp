// How the solver's OpenMP threads wait. By default libgomp's idle threads
// spin (busy-wait) between parallel loops; on a shared machine (another job
// on the second core, a laptop, a SLURM node) a spinning thread steals the
// core its partner needs: tests/data/tiny.yaml to 0.4 % strain on
// `--threads 2` beside `yes > /dev/null` took 71 s and 295 s spinning, 4.5 s
// waiting passively (2026-12-19, the 2-core development machine).
// The runtime reads OMP_WAIT_POLICY once, when it loads, before main(): so the
// solver re-executes itself once with OMP_WAIT_POLICY=PASSIVE unless the user
// set a policy of their own (which wins). Results do not depend on it.
#pragma once

#include <unistd.h>

#include <cstdlib>

namespace triax {

inline void ensure_passive_openmp_wait(char** argv) {
  if (std::getenv("OMP_WAIT_POLICY") != nullptr) return;  // the user's choice, or already re-executed
  if (setenv("OMP_WAIT_POLICY", "PASSIVE", 0) != 0) return;
  execv("/proc/self/exe", argv);  // returns only if it failed: go on with the runtime's default
}

}  // namespace triax
