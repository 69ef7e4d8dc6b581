// How many threads a run uses. `--threads N` wins, then the scene's
// `threads: N`; 0 (the default of both) means the cores this process may use:
// the OpenMP runtime's OMP_NUM_THREADS when the user set it, else the
// smallest of the CPUs in the affinity mask (taskset, a SLURM cpuset), the
// cgroup v2 CPU quota (cpu.max: a container's --cpus, systemd's CPUQuota) and
// SLURM_CPUS_PER_TASK. Without this the runtime counts the affinity mask only
// and starts more threads than a quota lets run, which then wait for each
// other at every barrier. Results do not depend on the count.
#pragma once

#include <filesystem>
#include <string>

namespace triax {

// Each limit on the usable cores, 0 where there is none (or it is unknown).
struct CpuLimits {
  int affinity = 0;      // CPUs in this process's affinity mask
  int cgroup_quota = 0;  // cgroup v2 cpu.max quota / period, rounded up
  int slurm = 0;         // SLURM_CPUS_PER_TASK
  int online = 0;        // CPUs the system has (the fallback)
};

struct ThreadChoice {
  int threads = 1;
  std::string source;  // what decided it, for messages: "--threads", "affinity mask", ...
};

// CPUs in this process's affinity mask; 0 when it cannot be read.
int affinity_cpu_count();
// The tightest cgroup v2 CPU quota on the cgroup that `proc_self_cgroup` (the
// text of /proc/self/cgroup) names and its ancestors, read from cpu.max under
// `cgroup_root` (/sys/fs/cgroup), rounded up to whole CPUs; 0 when none is set
// (cpu.max "max ..."), or on cgroup v1.
int cgroup_cpu_quota(const std::string& proc_self_cgroup, const std::filesystem::path& cgroup_root);
// A positive whole number of CPUs from SLURM_CPUS_PER_TASK's value; 0 when
// absent or not one.
int slurm_cpus_per_task(const char* value);
// The limits of this process, read now.
CpuLimits current_cpu_limits();

// The cores this process may use: the smallest limit that is set.
ThreadChoice usable_cores(const CpuLimits& limits);
// The threads of a run: `command_line` is --threads (-1 when not given),
// `scene` the scene's threads key, `omp_num_threads` the environment's
// OMP_NUM_THREADS (nullptr when unset). Counts below -1 are refused
// (std::invalid_argument); the parsers refuse them first.
ThreadChoice resolve_threads(int command_line, int scene, const char* omp_num_threads, const CpuLimits& limits);

}  // namespace triax
