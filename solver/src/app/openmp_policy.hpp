// How the solver's OpenMP threads wait. By default libgomp's idle threads
// spin (busy-wait) between parallel loops; on a shared machine (another job
// on the second core, a laptop, a SLURM node) a spinning thread steals the
// core its partner needs, and `--threads 2` ran the smoke scene 60x slower
// than one thread (45.8 s against 0.73 s; 1.42 s with a passive policy).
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
