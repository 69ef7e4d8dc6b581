// Time-step throughput on dense packings under sigma_c (Google Benchmark):
// spheres with contact moments (set SM) and six-sphere clusters (set C6).
// Each packing is prepared once with the triaxial driver and cached in the
// working directory (bench_packing_<model>_<N>.h5).
//   build/bench/triax_bench --benchmark_filter=DenseStep
//   (DenseStep/8000 and DenseStepC6/11000 are the paper-size specimens.)
// FeatureCost switches one feature of the SM step off at a time (rolling
// resistance, energy bookkeeping), or one that is off by default on (sphere
// orientations, wall friction), to show what each costs.
// Two builds compared: bench/compare_builds.py (alternated, wall clock, on a
// quiet machine); bench/callgrind_step.sh (instructions per step, anywhere).
#include <benchmark/benchmark.h>
#include <omp.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>

#include "io/result_file.hpp"
#include "io/state_file.hpp"
#include "simulation/body_order.hpp"

using namespace triax;

namespace {

TriaxialScene packing_scene(int grains, const std::string& model) {
  TriaxialScene s = parse_scene("{}", "bench_step.cpp");  // the schema defaults
  s.seed = 17;
  s.grains = model;
  s.material.friction_angle_deg = 18;
  s.material.rolling_stiffness_coefficient = 0.7;
  s.material.rolling_limit_coefficient = 0.4;
  s.d_min_m = 0.0025;
  s.d_max_m = 0.0075;
  s.void_ratio = 0.53;
  // Edge for `grains` grains of mean volume pi/6 E[d^3] at e0.
  const double unit_volume =
      model == "spheres" ? 3.14159265358979 / 6 : ShapeLibrary::instance().shape(model).mass().volume;
  const double mean_volume =
      unit_volume * (std::pow(s.d_max_m, 4) - std::pow(s.d_min_m, 4)) / (4 * (s.d_max_m - s.d_min_m));
  if (model != "spheres") {  // set C6: no contact moments, mu = 30 deg
    s.material.friction_angle_deg = 30;
    s.material.rolling_stiffness_coefficient = 0;
    s.material.rolling_limit_coefficient = 0;
  }
  s.side_m = std::cbrt(grains * mean_volume * (1 + s.void_ratio));
  s.preparation_friction_search = false;
  s.preparation_friction_deg = 3.5;
  s.preparation_wall_speed_m_s = 1.0;
  s.settle_kinetic_ratio = 1e-3;
  if (grains >= 8000) {
    // The paper-size packings (SM 10 cm, about 8,000 spheres; C6 about 11,000
    // clusters): prepared at 100x the density and, for clusters, with the
    // cluster sets' settle rule, as scenes/paper_size/ does, or the one-off
    // preparation takes hours. The smaller packings keep their settings, so
    // their cached files stay what earlier measurements used.
    s.preparation_density_scaling = 100;
    if (model != "spheres") {
      s.settle_kinetic_ratio = 3e-3;
      s.settle_void_ratio_change = 3e-3;
    }
  }
  return s;
}

// A dense packing at the end of preparation (all six walls servo-controlled).
const TriaxialDriver& packing(int grains, const std::string& model = "spheres") {
  static std::map<std::pair<int, std::string>, TriaxialDriver> cache;
  if (auto it = cache.find({grains, model}); it != cache.end()) return it->second;
  const TriaxialScene scene = packing_scene(grains, model);
  TriaxialDriver test(scene);
  const std::string file = "bench_packing_" + model + "_" + std::to_string(grains) + ".h5";
  if (std::filesystem::exists(file)) {
    LoadedState st = read_state_file(file);
    test.restore_prepared(st.simulation, st.driver);
  } else {
    test.stop_after_preparation();
    test.start();
    while (test.advance(10000)) {
    }
    write_state_file(file, test, "specimen");
    LoadedState st = read_state_file(file);
    TriaxialDriver fresh(scene);
    fresh.restore_prepared(st.simulation, st.driver);
    test = fresh;
  }
  return cache.emplace(std::make_pair(grains, model), test).first->second;
}

void time_steps(benchmark::State& state, Simulation& sim) {
  sim.run_steps(10);  // settle the neighbour lists
  const auto before = sim.stage_seconds();
  for (auto _ : state) sim.step();
  const double steps = static_cast<double>(state.iterations());
  // Where the step goes: microseconds per step in each stage.
  static const char* stage_name[kStageCount] = {"us_neighbours", "us_contacts", "us_assemble", "us_walls",
                                                "us_integrate"};
  for (int k = 0; k < kStageCount; ++k)
    state.counters[stage_name[k]] = 1e6 * (sim.stage_seconds()[k] - before[k]) / steps;
  state.counters["particle_steps_per_s"] =
      benchmark::Counter(steps * static_cast<double>(sim.spheres.size()), benchmark::Counter::kIsRate);
  state.counters["contacts_per_s"] =
      benchmark::Counter(steps * static_cast<double>(sim.contact_count()), benchmark::Counter::kIsRate);
  state.counters["grains"] = static_cast<double>(sim.grain_count());
  state.counters["spheres"] = static_cast<double>(sim.spheres.size());
  state.counters["contacts"] = static_cast<double>(sim.contact_count());
  state.counters["candidate_pairs"] = static_cast<double>(sim.pair_contacts().size());
  // How far apart in memory a pair's two bodies are (mean |a - b|): each far
  // partner costs a cache miss per per-body array the pair loop reads.
  const IdGap gap = mean_id_gap(sim.pair_contacts());
  state.counters["mean_id_gap_candidates"] = gap.candidates;
  state.counters["mean_id_gap_contacts"] = gap.contacts;
  omp_set_num_threads(2);
}

// Args: grains, threads.
void DenseStep(benchmark::State& state) {
  omp_set_num_threads(static_cast<int>(state.range(1)));
  Simulation sim = packing(static_cast<int>(state.range(0))).simulation();
  time_steps(state, sim);
}

// Args: clusters, threads. Particle-steps count member spheres.
void DenseStepC6(benchmark::State& state) {
  omp_set_num_threads(static_cast<int>(state.range(1)));
  Simulation sim = packing(static_cast<int>(state.range(0)), "C6").simulation();
  time_steps(state, sim);
}

// The same packings with the bodies in the order they were built in (the
// generator's grid rows), not renumbered in their spatial order as runs now
// are (simulation/body_order.hpp): what the order gains.
// Args: grains (clusters for C6), threads.
void in_built_order(Simulation& sim) {
  SimulationState st = sim.save_state();  // the bodies as the files number them
  st.sphere_order.clear();
  st.cluster_order.clear();
  sim.settings.spatial_body_order = false;
  sim.restore_state(st);
}
void DenseStepBuiltOrder(benchmark::State& state) {
  omp_set_num_threads(static_cast<int>(state.range(1)));
  Simulation sim = packing(static_cast<int>(state.range(0))).simulation();
  in_built_order(sim);
  time_steps(state, sim);
}
void DenseStepC6BuiltOrder(benchmark::State& state) {
  omp_set_num_threads(static_cast<int>(state.range(1)));
  Simulation sim = packing(static_cast<int>(state.range(0)), "C6").simulation();
  in_built_order(sim);
  time_steps(state, sim);
}

// Args: feature switched (0 none, 1 rolling resistance off, 2 energy bookkeeping off,
// 3 sphere orientations on: off by default, no physics needs them; 4 wall friction on
// at the platens), threads.
void FeatureCost(benchmark::State& state) {
  omp_set_num_threads(static_cast<int>(state.range(1)));
  Simulation sim = packing(5000).simulation();
  if (state.range(0) == 1) {
    sim.material.rolling_stiffness_coefficient = 0;
    sim.material.rolling_limit_coefficient = 0;
  }
  if (state.range(0) == 2) sim.settings.track_energy = false;
  if (state.range(0) == 3) sim.settings.track_sphere_orientation = true;
  if (state.range(0) == 4)  // rough platens (the wall roughness study): the tangential law at the z walls
    for (int w : {4, 5}) sim.set_wall_friction(w, 18.0);
  static const char* label[] = {"all features", "no rolling resistance", "no energy bookkeeping",
                                "plus sphere orientations", "plus wall friction"};
  state.SetLabel(label[state.range(0)]);
  time_steps(state, sim);
}

// Args: Verlet skin in percent of the smallest radius, threads (SM, 5000).
void Skin(benchmark::State& state) {
  omp_set_num_threads(static_cast<int>(state.range(1)));
  Simulation sim = packing(5000).simulation();
  sim.set_skin(0.01 * static_cast<double>(state.range(0)) * sim.spheres.min_radius());
  state.SetLabel("skin " + std::to_string(state.range(0)) + " % of r_min");
  time_steps(state, sim);
}

// How long each benchmark runs: 3 s of steps, or exactly TRIAX_BENCH_STEPS
// steps when that is set (for instruction counts under valgrind's callgrind,
// where a timed run would be 50 times longer and its length would vary).
void run_length(benchmark::internal::Benchmark* b) {
  if (const char* steps = std::getenv("TRIAX_BENCH_STEPS"); steps != nullptr && std::atoi(steps) > 0)
    b->Iterations(std::atoi(steps));
  else
    b->MinTime(3.0);
}

}  // namespace

BENCHMARK(DenseStep)->Args({5000, 1})->Args({5000, 2})->Unit(benchmark::kMicrosecond)->UseRealTime()->Apply(run_length);
BENCHMARK(DenseStepC6)
    ->Args({1000, 1})
    ->Args({1000, 2})
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime()
    ->Apply(run_length);
// At the paper's size ([performance]: the SM baseline's 10 cm cube and about
// 11,000 six-sphere clusters); their packings are prepared on first use (tens
// of minutes), so filter them out for a quick run.
BENCHMARK(DenseStep)->Args({8000, 1})->Args({8000, 2})->Unit(benchmark::kMicrosecond)->UseRealTime()->Apply(run_length);
BENCHMARK(DenseStepC6)
    ->Args({11000, 1})
    ->Args({11000, 2})
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime()
    ->Apply(run_length);
BENCHMARK(DenseStepBuiltOrder)
    ->Args({5000, 1})
    ->Args({5000, 2})
    ->Args({8000, 1})
    ->Args({8000, 2})
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime()
    ->Apply(run_length);
BENCHMARK(DenseStepC6BuiltOrder)
    ->Args({1000, 1})
    ->Args({1000, 2})
    ->Args({11000, 1})
    ->Args({11000, 2})
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime()
    ->Apply(run_length);
BENCHMARK(FeatureCost)
    ->Args({0, 1})
    ->Args({1, 1})
    ->Args({2, 1})
    ->Args({3, 1})
    ->Args({4, 1})
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime()
    ->Apply(run_length);

BENCHMARK(Skin)
    ->Args({10, 1})
    ->Args({25, 1})
    ->Args({50, 1})
    ->Args({100, 1})
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime()
    ->Apply(run_length);

BENCHMARK_MAIN();
