// Time-step throughput on a dense packing of spheres with contact moments
// under sigma_c (Google Benchmark). The packing is prepared once with the
// triaxial driver and cached beside the binary (bench_packing_<N>.h5).
//   build/bench/triax_bench --benchmark_filter=DenseStep
#include <benchmark/benchmark.h>
#include <omp.h>

#include <cmath>
#include <filesystem>
#include <map>

#include "io/result_file.hpp"

using namespace triax;

namespace {

TriaxialScene packing_scene(int grains) {
  TriaxialScene s;
  s.seed = 17;
  s.material.friction_angle_deg = 18;
  s.material.rolling_stiffness_coefficient = 0.7;
  s.material.rolling_limit_coefficient = 0.4;
  s.d_min_m = 0.0025;
  s.d_max_m = 0.0075;
  s.void_ratio = 0.53;
  // Edge for `grains` grains of mean volume pi/6 E[d^3] at e0.
  const double mean_volume = 3.14159265358979 / 6 * (std::pow(s.d_max_m, 4) - std::pow(s.d_min_m, 4)) /
                             (4 * (s.d_max_m - s.d_min_m));
  s.side_m = std::cbrt(grains * mean_volume * (1 + s.void_ratio));
  s.preparation_friction_search = false;
  s.preparation_friction_deg = 3.5;
  s.preparation_wall_speed_m_s = 1.0;
  s.settle_kinetic_ratio = 1e-3;
  return s;
}

// A dense packing at the end of preparation (all six walls servo-controlled).
const TriaxialTest& packing(int grains) {
  static std::map<int, TriaxialTest> cache;
  if (auto it = cache.find(grains); it != cache.end()) return it->second;
  const TriaxialScene scene = packing_scene(grains);
  TriaxialTest test(scene);
  const std::string file = "bench_packing_" + std::to_string(grains) + ".h5";
  if (std::filesystem::exists(file)) {
    LoadedState st = read_state_file(file);
    test.restore_prepared(st.simulation, st.driver);
  } else {
    test.stop_after_preparation();
    test.generate();
    while (test.advance(10000)) {
    }
    write_state_file(file, test, "specimen");
    LoadedState st = read_state_file(file);
    TriaxialTest fresh(scene);
    fresh.restore_prepared(st.simulation, st.driver);
    test = fresh;
  }
  return cache.emplace(grains, test).first->second;
}

void DenseStep(benchmark::State& state) {
  const int grains = static_cast<int>(state.range(0));
  omp_set_num_threads(static_cast<int>(state.range(1)));
  Simulation sim = packing(grains).simulation();
  sim.run_steps(10);  // settle the neighbour lists
  for (auto _ : state) sim.step();
  const double steps = static_cast<double>(state.iterations());
  state.counters["particle_steps_per_s"] =
      benchmark::Counter(steps * static_cast<double>(sim.spheres.size()), benchmark::Counter::kIsRate);
  state.counters["contacts_per_s"] =
      benchmark::Counter(steps * static_cast<double>(sim.contact_count()), benchmark::Counter::kIsRate);
  state.counters["grains"] = static_cast<double>(sim.spheres.size());
  state.counters["contacts"] = static_cast<double>(sim.contact_count());
  omp_set_num_threads(2);
}

}  // namespace

BENCHMARK(DenseStep)->Args({5000, 1})->Args({5000, 2})->Unit(benchmark::kMicrosecond)->UseRealTime()->MinTime(3.0);

BENCHMARK_MAIN();
