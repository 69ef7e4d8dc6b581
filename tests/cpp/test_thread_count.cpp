// Which thread count a run uses (app/thread_count.hpp): --threads over the
// scene, 0 meaning the cores this process may use (affinity mask, cgroup v2
// quota, SLURM_CPUS_PER_TASK). The decision is read back, never timed.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

#include "app/thread_count.hpp"

using namespace triax;

namespace {
CpuLimits machine(int affinity, int quota, int slurm, int online = 16) { return {affinity, quota, slurm, online}; }

// A cgroup tree under a temporary root of its own (ctest -j runs tests side
// by side): cpu.max text per directory.
struct FakeCgroups {
  std::filesystem::path root =
      std::filesystem::temp_directory_path() / ("triax_test_cgroups_" + std::to_string(getpid()) + "_" +
                                                ::testing::UnitTest::GetInstance()->current_test_info()->name());
  FakeCgroups() {
    std::filesystem::remove_all(root);
    std::filesystem::create_directories(root);
  }
  ~FakeCgroups() { std::filesystem::remove_all(root); }
  void cpu_max(const std::string& dir, const std::string& text) {
    std::filesystem::create_directories(root / dir);
    std::ofstream(root / dir / "cpu.max") << text << "\n";
  }
};
}  // namespace

TEST(ThreadCount, CommandLineWinsOverTheScene) {
  const CpuLimits l = machine(8, 0, 0);
  EXPECT_EQ(resolve_threads(3, 2, nullptr, l).threads, 3);
  EXPECT_EQ(resolve_threads(3, 2, nullptr, l).source, "--threads");
  EXPECT_EQ(resolve_threads(-1, 2, nullptr, l).threads, 2);  // not given: the scene's
  EXPECT_EQ(resolve_threads(-1, 2, "5", l).threads, 2);      // the scene's over the environment's
  // --threads 0 asks for the usable cores, whatever the scene says.
  EXPECT_EQ(resolve_threads(0, 2, nullptr, l).threads, 8);
}

TEST(ThreadCount, ZeroMeansTheUsersOmpNumThreadsElseTheUsableCores) {
  const CpuLimits l = machine(8, 0, 0);
  EXPECT_EQ(resolve_threads(-1, 0, "3", l).threads, 3);
  EXPECT_EQ(resolve_threads(-1, 0, "4,2", l).threads, 4);  // a nested list: its first level
  EXPECT_EQ(resolve_threads(-1, 0, "", l).threads, 8);     // empty or nonsense: ignored
  EXPECT_EQ(resolve_threads(-1, 0, "many", l).threads, 8);
  EXPECT_EQ(resolve_threads(-1, 0, "0", l).threads, 8);
}

TEST(ThreadCount, UsableCoresAreTheTightestLimit) {
  EXPECT_EQ(usable_cores(machine(0, 0, 0, 16)).threads, 16);
  EXPECT_EQ(usable_cores(machine(0, 0, 0, 16)).source, "all cores");
  EXPECT_EQ(usable_cores(machine(4, 0, 0)).threads, 4);
  EXPECT_EQ(usable_cores(machine(4, 2, 0)).threads, 2);
  EXPECT_EQ(usable_cores(machine(4, 2, 0)).source, "cgroup CPU quota");
  EXPECT_EQ(usable_cores(machine(4, 3, 1)).threads, 1);
  EXPECT_EQ(usable_cores(machine(4, 3, 1)).source, "SLURM_CPUS_PER_TASK");
  EXPECT_EQ(usable_cores(machine(2, 8, 6)).threads, 2);
}

TEST(ThreadCount, NegativeCountsAreRefused) {
  const CpuLimits l = machine(8, 0, 0);
  EXPECT_THROW(resolve_threads(-3, 0, nullptr, l), std::invalid_argument);
  EXPECT_THROW(resolve_threads(-1, -2, nullptr, l), std::invalid_argument);
}

TEST(ThreadCount, SlurmCpusPerTaskIsAPositiveWholeNumber) {
  EXPECT_EQ(slurm_cpus_per_task(nullptr), 0);
  EXPECT_EQ(slurm_cpus_per_task("4"), 4);
  EXPECT_EQ(slurm_cpus_per_task("0"), 0);
  EXPECT_EQ(slurm_cpus_per_task("-2"), 0);
  EXPECT_EQ(slurm_cpus_per_task("2(x3)"), 0);
  EXPECT_EQ(slurm_cpus_per_task("2,2"), 0);
}

TEST(ThreadCount, CgroupV2QuotaOfTheCgroupAndItsAncestors) {
  FakeCgroups fs;
  fs.cpu_max("", "max 100000");
  fs.cpu_max("job", "250000 100000");  // 2.5 CPUs: 3 threads
  fs.cpu_max("job/step", "max 100000");
  EXPECT_EQ(cgroup_cpu_quota("0::/job/step\n", fs.root), 3);
  fs.cpu_max("job/step", "100000 100000");  // the tighter one, below
  EXPECT_EQ(cgroup_cpu_quota("0::/job/step\n", fs.root), 1);
  fs.cpu_max("", "200000 100000");  // a container's limit at its root binds too
  fs.cpu_max("job/step", "max 100000");
  EXPECT_EQ(cgroup_cpu_quota("0::/job/step\n", fs.root), 2);
  EXPECT_EQ(cgroup_cpu_quota("0::/\n", fs.root), 2);
  EXPECT_EQ(cgroup_cpu_quota("0::/gone\n", fs.root), 2);  // no such directory: its ancestors still count
}

TEST(ThreadCount, NoQuotaOnCgroupV1OrWithoutALimit) {
  FakeCgroups fs;
  fs.cpu_max("", "max 100000");
  EXPECT_EQ(cgroup_cpu_quota("0::/\n", fs.root), 0);
  EXPECT_EQ(cgroup_cpu_quota("4:memory:/x\n1:cpu:/\n", fs.root), 0);  // v1 only: not read
  EXPECT_EQ(cgroup_cpu_quota("", fs.root), 0);
}

TEST(ThreadCount, ThisProcessHasAnAffinityMask) {
  const CpuLimits l = current_cpu_limits();
  EXPECT_GE(l.affinity, 1);
  EXPECT_LE(l.affinity, l.online);
  EXPECT_GE(usable_cores(l).threads, 1);
}
