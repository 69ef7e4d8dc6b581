#include "app/thread_count.hpp"

#include <sched.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace triax {

namespace {
// A positive whole number at the start of `text` (digits only up to the end
// or a comma: OMP_NUM_THREADS may be a list, "4,2"); 0 otherwise.
int leading_count(const char* text) {
  if (text == nullptr) return 0;
  char* end = nullptr;
  errno = 0;
  const long n = std::strtol(text, &end, 10);
  if (end == text || errno != 0 || n <= 0 || n > 1 << 20) return 0;
  if (*end != '\0' && *end != ',') return 0;
  return static_cast<int>(n);
}
}  // namespace

int affinity_cpu_count() {
  // A set sized for many CPUs: the fixed cpu_set_t holds 1024, and a larger
  // machine's mask would not fit (sched_getaffinity then fails).
  for (int cpus = 1024; cpus <= 1 << 20; cpus *= 4) {
    cpu_set_t* set = CPU_ALLOC(cpus);
    if (set == nullptr) return 0;
    const std::size_t size = CPU_ALLOC_SIZE(cpus);
    CPU_ZERO_S(size, set);
    const int ok = sched_getaffinity(0, size, set);
    const int count = ok == 0 ? CPU_COUNT_S(size, set) : 0;
    CPU_FREE(set);
    if (ok == 0) return count;
    if (errno != EINVAL) return 0;
  }
  return 0;
}

int cgroup_cpu_quota(const std::string& proc_self_cgroup, const std::filesystem::path& cgroup_root) {
  // The unified (v2) hierarchy's line is "0::/path".
  std::istringstream lines(proc_self_cgroup);
  std::string line, path;
  bool found = false;
  while (std::getline(lines, line))
    if (line.rfind("0::", 0) == 0) {
      path = line.substr(3);
      found = true;
    }
  if (!found) return 0;
  // The cgroup's own limit and every ancestor's bind: take the tightest.
  std::filesystem::path below_root = std::filesystem::path(path).relative_path();
  for (const auto& part : below_root)
    if (part == "..") below_root.clear();  // outside this namespace's view: the root's limit only
  int tightest = 0;
  while (true) {
    std::ifstream f(cgroup_root / below_root / "cpu.max");
    std::string quota;
    double period = 0;
    if (f >> quota >> period && quota != "max" && period > 0) {
      const double q = std::strtod(quota.c_str(), nullptr);
      if (q > 0) {
        const int cpus = std::max(1, static_cast<int>(std::ceil(q / period)));
        tightest = tightest == 0 ? cpus : std::min(tightest, cpus);
      }
    }
    if (below_root.empty()) break;
    below_root = below_root.parent_path();
  }
  return tightest;
}

int slurm_cpus_per_task(const char* value) {
  if (value == nullptr || std::string(value).find(',') != std::string::npos) return 0;
  return leading_count(value);
}

CpuLimits current_cpu_limits() {
  CpuLimits l;
  l.affinity = affinity_cpu_count();
  std::ifstream f("/proc/self/cgroup");
  std::stringstream text;
  text << f.rdbuf();
  l.cgroup_quota = cgroup_cpu_quota(text.str(), "/sys/fs/cgroup");
  l.slurm = slurm_cpus_per_task(std::getenv("SLURM_CPUS_PER_TASK"));
  l.online = static_cast<int>(std::max(1L, sysconf(_SC_NPROCESSORS_ONLN)));
  return l;
}

ThreadChoice usable_cores(const CpuLimits& limits) {
  ThreadChoice c{std::max(1, limits.online), "all cores"};
  const std::pair<int, const char*> each[] = {{limits.affinity, "affinity mask"},
                                              {limits.cgroup_quota, "cgroup CPU quota"},
                                              {limits.slurm, "SLURM_CPUS_PER_TASK"}};
  bool any = false;
  for (const auto& [n, source] : each)
    if (n > 0 && (!any || n < c.threads)) {
      c = {n, source};
      any = true;
    }
  return c;
}

ThreadChoice resolve_threads(int command_line, int scene, const char* omp_num_threads, const CpuLimits& limits) {
  if (command_line < -1 || scene < 0) throw std::invalid_argument("a thread count is negative");
  if (command_line > 0) return {command_line, "--threads"};
  // --threads 0 asks for the usable cores whatever the scene says.
  if (command_line == -1 && scene > 0) return {scene, "scene key threads"};
  if (const int n = leading_count(omp_num_threads); n > 0) return {n, "OMP_NUM_THREADS"};
  return usable_cores(limits);
}

}  // namespace triax
