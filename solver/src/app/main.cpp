// triax: the command-line front end.
//   triax run SCENE.yaml -o OUT.h5 [--specimen PREPARED.h5]
//   triax prepare SCENE.yaml -o PREPARED.h5
//   triax check SCENE.yaml
//   triax schema [--json]
//   triax shapes          cluster shape indexes (a, c1, c2) as CSV
//   triax contact-law -o F.h5 [--scene S.yaml]   one contact along fig. 1's paths
// Exit status: 0 done, 2 bad input (scene, files), 3 the simulation failed
// (unstable, unreachable target), 129/130/143 interrupted by SIGHUP/SIGINT/SIGTERM (a checkpoint is kept).
#include <gsl/gsl_errno.h>
#include <omp.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <sstream>
#include <utility>

#include "app/openmp_policy.hpp"
#include "app/thread_count.hpp"
#include "io/result_file.hpp"
#include "io/state_file.hpp"
#include "io/state_validation.hpp"
#include "io/xdmf.hpp"
#include "measurements/energy_health.hpp"
#include "scene/output_paths.hpp"
#include "scene/scene.hpp"
#include "scene/scene_changes.hpp"
#include "search/friction_search.hpp"
#include "search/search_journal.hpp"
#include "version.hpp"

using namespace triax;

namespace {

#if defined(__AVX2__)
// A build with AVX2 (the CMake option TRIAX_AVX2, on where the building
// machine has it) on a CPU without it: one line and exit 2 instead of an
// illegal instruction (a SLURM job on an older node than the login node). It
// runs before the other constructors and is itself compiled without AVX.
[[gnu::constructor(101), gnu::target("no-avx")]] void require_avx2() {
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx2")) return;
  std::fputs(
      "triax: error: this triax was built for AVX2, which this CPU lacks: build it here (cmake -DTRIAX_AVX2=OFF)\n",
      stderr);
  _exit(2);
}
#endif

std::atomic<int> g_signal{0};
void on_signal(int s) { g_signal = s; }
struct Interrupted {};  // a signal arrived during the preparation search

std::string duration_text(double s) {
  char b[64];
  s = std::round(s);  // whole seconds, so 59.6 s shows as 1m00s, not 0m60s
  if (s < 120)
    std::snprintf(b, sizeof b, "%.0fs", s);
  else if (s < 7200)
    std::snprintf(b, sizeof b, "%.0fm%02.0fs", std::floor(s / 60), std::fmod(s, 60));
  else
    std::snprintf(b, sizeof b, "%.0fh%02.0fm", std::floor(s / 3600), std::fmod(s / 60, 60));
  return b;
}

// One progress line on stderr: strain reached, speed, time left.
class Progress {
 public:
  explicit Progress(bool quiet) : quiet_(quiet), tty_(isatty(STDERR_FILENO)), start_(now()), last_(start_) {}
  void update(const TriaxialDriver& t, bool force = false) {
    if (quiet_) return;
    const double wall = seconds(now() - start_);
    const Simulation& s = t.simulation();
    if (last_step_ < 0) {  // the first call: a resumed run counts its speed from here
      last_step_ = s.step_count();
      last_ = now();
      if (!force) return;
    }
    if (!force && seconds(now() - last_) < (tty_ ? 1.0 : 30.0)) return;
    // A new search trial counts its steps from zero again.
    const std::int64_t steps = s.step_count() >= last_step_ ? s.step_count() - last_step_ : s.step_count();
    const double steps_per_s = static_cast<double>(steps) / std::max(1e-9, seconds(now() - last_));
    last_ = now();
    last_step_ = s.step_count();
    char line[256];
    if (t.loading_start_row() >= 0) {
      // Time left from the progress made since the previous line.
      const double p = t.progress();
      const double rate = (p - last_progress_) / std::max(1e-9, wall - last_wall_);
      last_progress_ = p;
      last_wall_ = wall;
      const double eta = rate > 0 ? (1 - p) / rate : 0;
      std::snprintf(line, sizeof line,
                    "loading: eps1 %5.2f %% of %.0f %% | %8.3g steps/s | %8.3g particle-steps/s | ETA %s",
                    100 * t.eps1(), 100 * t.scene().target_strain, steps_per_s, steps_per_s * s.grain_count(),
                    rate > 0 ? duration_text(eta).c_str() : "?");
    } else {
      // A stage of the preparation ends when it has settled: the ETA
      // extrapolates the decay of Ek/Ee since the previous line to the settle
      // ratio (a guess: "?" while it does not decay); t_max bounds it.
      const EnergySnapshot e = s.energy_state();
      const TriaxialScene& sc = t.scene();
      const double ratio = e.kinetic() / std::max(e.elastic(), 1e-300);
      const double log_rate = (std::log(last_ratio_) - std::log(ratio)) / std::max(1e-9, wall - last_wall_);
      const bool decaying = last_ratio_ > 0 && ratio > 0 && log_rate > 0 && t.stage() == last_stage_;
      const double eta = decaying ? std::log(ratio / sc.settle_kinetic_ratio) / log_rate : 0;
      last_ratio_ = ratio;
      last_wall_ = wall;
      last_stage_ = t.stage();
      std::snprintf(line, sizeof line,
                    "%s (mu_prep %.3g deg): t %.4f of at most %.3g s | e %.3f | sigma_z %.0f %% of sigma_c | "
                    "Ek/Ee %.2e to %.0e | %8.3g steps/s | ETA %s",
                    test_stage_name(t.stage()), t.preparation_friction_deg(), s.time(), sc.preparation_max_time_s,
                    t.void_ratio(), 100 * t.axial_stress() / sc.confining_pressure_Pa, ratio, sc.settle_kinetic_ratio,
                    steps_per_s,
                    t.stage() == TestStage::done       ? "0s"
                    : ratio <= sc.settle_kinetic_ratio ? "settling"
                    : decaying                         ? ("~" + duration_text(eta)).c_str()
                                                       : "?");
    }
    if (tty_)
      std::fprintf(stderr, "\r\033[K%s", line);
    else
      std::fprintf(stderr, "%s\n", line);
    std::fflush(stderr);
  }
  void finish() {
    if (!quiet_ && tty_) std::fprintf(stderr, "\n");
  }

 private:
  using clock = std::chrono::steady_clock;
  static clock::time_point now() { return clock::now(); }
  static double seconds(clock::duration d) { return std::chrono::duration<double>(d).count(); }
  bool quiet_, tty_;
  clock::time_point start_, last_;
  std::int64_t last_step_ = -1;  // -1: no line yet
  double last_progress_ = 0, last_wall_ = 0;
  double last_ratio_ = 0;  // Ek/Ee at the previous preparation line
  TestStage last_stage_ = TestStage::done;
};

// A count given in decimal digits only: CLI11 alone reads 0x1 as 1 and 1e0 as 1.
const CLI::Validator kDecimal(
    [](std::string& v) {
      const bool digits =
          !v.empty() && v.size() <= 9 && std::all_of(v.begin(), v.end(), [](char c) { return c >= '0' && c <= '9'; });
      return digits ? std::string() : "'" + v.substr(0, 40) + "' is not a whole number in decimal digits";
    },
    "DECIMAL");

// A real number that is finite and in [lo, hi] (CLI::Range lets NaN through).
CLI::Validator finite_in(double lo, double hi) {
  return CLI::Validator(
      [lo, hi](std::string& v) {
        double x = 0;
        std::size_t used = 0;
        try {
          x = std::stod(v, &used);
        } catch (const std::exception&) {
          used = 0;
        }
        if (used != v.size() || v.empty()) return "'" + v.substr(0, 40) + "' is not a number";
        if (!std::isfinite(x)) return "'" + v.substr(0, 40) + "' is not finite";
        if (x < lo || x > hi) {
          std::ostringstream o;
          o << "'" << v.substr(0, 40) << "' is outside [" << lo << ", " << hi << "]";
          return o.str();
        }
        return std::string();
      },
      "FINITE");
}

// An option given with an empty value: refused, not taken as absent.
const CLI::Validator kNonEmpty([](std::string& v) { return v.empty() ? std::string("the path is empty") : ""; },
                               "PATH");

struct RunOptions {
  std::string scene, output, specimen;
  int threads = -1;  // --threads; -1: not given
  bool prepare_only = false;
  ResumeOptions resume;
};

// Stage 0 of another scene cannot start this one: name the first key of the
// specimen key that differs. A key the specimen file lacks was added to the
// solver after it was made, so the file was made at that key's default: the
// scene must have the default too (so specimens outlive new stage-0 keys).
void check_specimen(const std::string& file, const LoadedState& st, const TriaxialScene& scene) {
  if (st.kind != "specimen") throw SceneError(file + ": not a prepared specimen (kind " + st.kind + ")");
  if (st.specimen_key == specimen_key(scene)) return;
  std::map<std::string, std::string> made;
  std::istringstream a(st.specimen_key);
  for (std::string line; std::getline(a, line);)
    if (const auto eq = line.find('='); eq != std::string::npos) made[line.substr(0, eq)] = line.substr(eq + 1);
  const TriaxialScene defaults = parse_scene("{}", "(defaults)");
  std::istringstream b(specimen_key(scene));
  for (std::string line; std::getline(b, line);) {
    const auto eq = line.find('=');
    if (eq == std::string::npos) continue;
    const std::string key = line.substr(0, eq), value = line.substr(eq + 1);
    const auto it = made.find(key);
    if (it == made.end()) {
      if (value != scene_value_text(defaults, key))
        throw SceneError(file + ": prepared before " + key + " existed (at its default " +
                         scene_value_text(defaults, key) + "), but the scene has " + line);
    } else if (it->second != value) {
      throw SceneError(file + ": prepared with " + key + "=" + it->second + ", but the scene has " + line);
    }
    made.erase(key);
  }
  if (!made.empty())
    throw SceneError(file + ": prepared with " + made.begin()->first + ", a key this solver does not know");
}

// The driver a run starts with: from its checkpoint (OUT.h5.checkpoint), from
// a prepared specimen (--specimen), from the preparation search (resumed from
// its journal, io/search_journal.hpp) or from the grid.
TriaxialDriver start_driver(const RunOptions& o, const TriaxialScene& scene, Progress& progress, RunHistory& history) {
  const std::string checkpoint = o.output + ".checkpoint";
  if (!o.resume.no_resume && std::filesystem::exists(checkpoint)) {
    LoadedState st = read_state_file(checkpoint);
    check_state_geometry(checkpoint, st.simulation, scene.max_overlap_fraction, false);
    const std::string now = check_resumable(checkpoint, st.scene_yaml, scene.yaml_text, o.resume.resume_changed,
                                            static_cast<long long>(st.simulation.step));
    history.scene_changes = join_changes(st.scene_changes, now);
    if (!now.empty() && !o.resume.quiet) std::fprintf(stderr, "triax: resuming with scene changes %s\n", now.c_str());
    TriaxialDriver driver(scene);
    driver.restore(st.simulation, st.driver, st.series, st.snapshots);
    history.add_earlier(st.wall_time_s);
    std::fprintf(stderr, "triax: resuming from %s at step %lld (%s)\n", checkpoint.c_str(),
                 static_cast<long long>(driver.simulation().step_count()), test_stage_name(driver.stage()));
    return driver;
  }
  if (!o.specimen.empty()) {
    LoadedState st = read_state_file(o.specimen);
    check_specimen(o.specimen, st, scene);
    check_state_geometry(o.specimen, st.simulation, scene.max_overlap_fraction);
    TriaxialDriver driver(scene);
    driver.restore_prepared(st.simulation, st.driver);
    return driver;
  }
  SearchJournal journal(o.output, scene, o.resume, history, g_signal);
  if (!scene.preparation_friction_search) {
    TriaxialDriver driver(scene);
    driver.start();
    return driver;
  }
  // A target the search proves out of reach (SceneError) leaves nothing:
  // rerunning the same scene cannot reach it either.
  TriaxialDriver driver = [&] {
    try {
      return search_preparation_friction(
          scene,
          [&](const TriaxialDriver& trial) {
            progress.update(trial);
            if (g_signal != 0) throw Interrupted{};
          },
          &journal);
    } catch (const SceneError&) {
      progress.finish();
      remove_search_files(o.output);
      throw;
    }
  }();
  if (!o.resume.quiet) {
    progress.finish();
    double trial_steps = 0;  // -1 entries: trials of an older journal
    for (double n : driver.search_log().steps) trial_steps += std::max(n, 0.0);
    std::fprintf(stderr, "triax: preparation friction %.3f deg gives e0 = %.4f (%zu trials, %.0f steps)\n",
                 driver.preparation_friction_deg(), driver.targeted_void_ratio(),
                 driver.search_log().friction_deg.size(), trial_steps);
  }
  return driver;
}

// Advances to the end of the test, checkpointing to OUT.h5.checkpoint every
// output.checkpoint_interval_s and on a signal; returns 0 when the test is
// done, 128 + the signal when interrupted.
int advance_to_end(TriaxialDriver& driver, const RunOptions& o, Progress& progress, const RunHistory& history) {
  const std::string checkpoint = o.output + ".checkpoint";
  const double interval = driver.scene().checkpoint_interval_s;
  auto last_checkpoint = std::chrono::steady_clock::now();
  while (driver.advance(500)) {
    progress.update(driver);
    const bool interrupted = g_signal != 0;
    const double since = std::chrono::duration<double>(std::chrono::steady_clock::now() - last_checkpoint).count();
    if (driver.checkpoint_safe() && (interrupted || (interval > 0 && since > interval))) {
      write_state_file(checkpoint, driver, "checkpoint", history.elapsed_s(), history.scene_changes);
      last_checkpoint = std::chrono::steady_clock::now();
      if (interrupted) {
        progress.finish();
        std::fprintf(stderr, "triax: interrupted; checkpoint written to %s (run the same command to resume)\n",
                     checkpoint.c_str());
        return 128 + g_signal;
      }
    }
    // Interrupted while a measurement is pending: a few more steps to finish it.
  }
  return 0;
}

void print_summary(const TriaxialDriver& driver, const std::string& output, double wall_time_s) {
  const Simulation& sim = driver.simulation();
  const auto& st = sim.stage_seconds();
  double total = 0;
  for (double s : st) total += s;
  std::fprintf(stderr, "triax: wrote %s (%lld steps, %.1f s", output.c_str(), static_cast<long long>(sim.step_count()),
               wall_time_s);
  for (int s = 0; s < kStageCount; ++s) std::fprintf(stderr, "; %s %.0f %%", stage_name(s), 100 * st[s] / total);
  // Builds of this process's last simulation (the last trial of a search, then the loading).
  std::fprintf(stderr, "; %zu neighbour-list builds)\n", sim.neighbor_list().build_count());
  std::fprintf(stderr, "triax: prepared e = %.4f (interior %.4f)\n", driver.prepared_void_ratio(),
               driver.prepared_void_ratio_interior());
  // Last: the steps (a `triax prepare` has no loading), as the result's attributes
  // preparation_steps and loading_steps hold them.
  const std::int64_t loading_start = driver.loading_start_step();
  if (loading_start >= 0)
    std::fprintf(stderr, "triax: steps: %lld preparation (stages 0 and 1), %lld loading; wall time %.1f s\n",
                 static_cast<long long>(loading_start), static_cast<long long>(sim.step_count() - loading_start),
                 wall_time_s);
  else
    std::fprintf(stderr, "triax: steps: %lld preparation (stage 0); wall time %.1f s\n",
                 static_cast<long long>(sim.step_count()), wall_time_s);
}

// `triax check SCENE --estimate [--specimen S.h5]`: what a run of the scene
// will take, without stepping it, as one JSON object on stdout: the grains
// generated from the seed, the time steps of the preparation and of the
// loading (the same critical-step estimate and safety factors the run uses),
// the loading's steps (TriaxialDriver::loading_step_estimate, from the
// specimen's platen gap, or before a preparation from specimen.side_m, the
// target box edge) and what the preparation's steps scale with: it settles,
// so its steps are known only after it ran (python -m triaxdem.cost models
// them from measured runs).
void print_estimate(const TriaxialScene& scene, const std::string& specimen) {
  TriaxialDriver driver(scene);
  std::string h0_from = "specimen.side_m (the target box edge; the prepared gap differs by a few %)";
  double grid_side = 0;
  if (specimen.empty()) {
    driver.start();  // the grid of the seed: grains, masses, the preparation's step
    const DriverState::Scalars g = driver.driver_state().scalars;
    grid_side = static_cast<double>(g.grid_cells) * g.grid_spacing;
  } else {
    LoadedState st = read_state_file(specimen);
    check_specimen(specimen, st, scene);
    driver.restore_prepared(st.simulation, st.driver);
    h0_from = "the prepared specimen's platen gap";
  }
  Simulation& sim = driver.simulation();
  const double dt_prep = sim.time_step();
  const double h0 = specimen.empty() ? scene.side_m : driver.platen_gap();
  const std::int64_t friction_switch = driver.friction_switch_min_steps();  // at the preparation's masses
  driver.apply_loading_numerics();
  const double dt_load = sim.time_step();
  const std::int64_t loading = TriaxialDriver::loading_step_estimate(scene, h0, dt_load);
  std::printf("{\n");
  std::printf("  \"scene\": \"%s\",\n", scene.file.c_str());
  std::printf("  \"grains\": \"%s\",\n", scene.grains.c_str());
  std::printf("  \"grain_count\": %zu,\n", sim.grain_count());
  std::printf("  \"sphere_count\": %zu,\n", sim.spheres.size());
  std::printf("  \"time_step_preparation_s\": %.17g,\n", dt_prep);
  std::printf("  \"time_step_loading_s\": %.17g,\n", dt_load);
  std::printf("  \"loading_height_m\": %.17g,\n", h0);
  std::printf("  \"loading_height_from\": \"%s\",\n", h0_from.c_str());
  std::printf("  \"loading_steps\": %lld,\n", static_cast<long long>(loading));
  std::printf("  \"friction_switch_min_steps\": %lld,\n", static_cast<long long>(friction_switch));
  std::printf("  \"preparation_search\": %s,\n", scene.preparation_friction_search ? "true" : "false");
  // Stage 0 closes the grid box onto the specimen at up to the wall speed.
  std::printf("  \"preparation_compression_steps\": %.17g\n",
              specimen.empty() ? (grid_side - scene.side_m) / (scene.preparation_wall_speed_m_s * dt_prep) : 0.0);
  std::printf("}\n");
}

// `triax run` and `triax prepare`.
int run(const RunOptions& o, const std::string& command) {
  const TriaxialScene scene = load_scene(o.scene);
  check_scene_storable(scene);
  if (!o.specimen.empty()) check_path_length(o.specimen, "--specimen: the path");
  check_output_paths(o.output, !o.prepare_only, {{o.scene, "scene file"}, {o.specimen, "specimen"}});
  // --threads, else the scene's threads, else the cores this process may use (app/thread_count.hpp).
  const ThreadChoice threads =
      resolve_threads(o.threads, scene.threads, std::getenv("OMP_NUM_THREADS"), current_cpu_limits());
  omp_set_num_threads(threads.threads);
  Progress progress(o.resume.quiet);
  RunHistory history;
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  std::signal(SIGHUP, on_signal);  // a closed terminal or ssh session: checkpoint, as on SIGTERM
  TriaxialDriver driver = start_driver(o, scene, progress, history);
  if (o.prepare_only) driver.stop_after_preparation();
  if (!o.resume.quiet)
    std::fprintf(stderr, "triax: %zu grains, dt = %.3g s, %d threads (%s), inertial number %.2g\n",
                 driver.simulation().grain_count(), driver.simulation().time_step(), omp_get_max_threads(),
                 threads.source.c_str(), driver.inertial_number());
  if (driver.inertial_number() > kQuasiStaticInertialNumber)
    std::fprintf(stderr,
                 "triax: warning: inertial number %.2g is above %.0e, the quasi-static bound: the loading will be "
                 "dynamic (lower loading.speed_m_s, loading.strain_rate_per_s or loading.density_scaling)\n",
                 driver.inertial_number(), kQuasiStaticInertialNumber);
  if (const int status = advance_to_end(driver, o, progress, history); status != 0) return status;
  progress.update(driver, true);
  progress.finish();
  const double wall_time_s = history.elapsed_s();
  if (o.prepare_only) {
    write_state_file(o.output, driver, "specimen", wall_time_s, history.scene_changes);
  } else {
    const std::string warning = quasi_static_warning(driver.series());  // in the file and on the terminal
    write_result_file(o.output, driver,
                      RunInfo{wall_time_s, omp_get_max_threads(), command, history.scene_changes, warning});
    write_snapshot_xdmf(o.output, driver);
    if (!warning.empty()) std::fprintf(stderr, "triax: warning: %s\n", warning.c_str());
  }
  std::error_code ignored;
  std::filesystem::remove(o.output + ".checkpoint", ignored);
  remove_search_files(o.output);
  if (!o.resume.quiet) print_summary(driver, o.output, wall_time_s);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  ensure_passive_openmp_wait(argv);  // idle threads must not spin (app/openmp_policy.hpp)
  gsl_set_error_handler_off();       // GSL reports through return codes, never aborts
  CLI::App app{"triax: DEM triaxial tests (Kozicki, Tejchman & Muehlhaus 2014)"};
  app.set_version_flag("--version", std::string("triax ") + kVersion + " (" + kGitCommit + ")");
  app.require_subcommand(1);
  RunOptions o;
  // `run` and `prepare` share their options; `run` may start from a specimen.
  auto add_run_options = [&](CLI::App* cmd, const char* output_what) {
    cmd->add_option("scene", o.scene, "scene file (YAML)")->required();
    cmd->add_option("-o,--output", o.output, output_what)->required();
    cmd->add_option("--threads", o.threads,
                    "OpenMP threads, 0..1024 (wins over the scene's threads key); 0: the cores this process may use "
                    "(OMP_NUM_THREADS if set, else the smallest of the affinity mask, the cgroup CPU quota and "
                    "SLURM_CPUS_PER_TASK)")
        ->check(kDecimal)
        ->check(CLI::Range(0, 1024));
    cmd->add_flag("--no-resume", o.resume.no_resume, "ignore an existing checkpoint or search journal");
    cmd->add_flag("--resume-changed", o.resume.resume_changed,
                  "resume a checkpoint whose scene differs only in output.*, threads, loading.target_strain, "
                  "preparation.max_time_s or preparation.settle_* (recorded as the attribute scene_changes)");
    cmd->add_flag("-q,--quiet", o.resume.quiet, "no progress output");
  };
  auto* run_cmd = app.add_subcommand("run", "run a scene and write its result file");
  add_run_options(run_cmd, "result file (HDF5)");
  run_cmd->add_option("--specimen", o.specimen, "start from a prepared specimen (from `triax prepare`)")
      ->check(kNonEmpty);
  add_run_options(app.add_subcommand("prepare", "generate and prepare a specimen, write its state file"),
                  "specimen state file (HDF5)");
  auto* check_cmd = app.add_subcommand("check", "validate a scene file, write nothing");
  std::string check_scene;
  check_cmd->add_option("scene", check_scene, "scene file (YAML)")->required();
  bool check_estimate = false;
  std::string check_specimen_file;
  check_cmd->add_flag("--estimate", check_estimate,
                      "print, as JSON, the grains, the time steps of preparation and loading and the steps of the "
                      "loading this scene will take (the preparation settles: its steps are not known before)");
  check_cmd
      ->add_option("--specimen", check_specimen_file,
                   "with --estimate: from this prepared specimen (its grains and platen gap)")
      ->check(kNonEmpty)
      ->needs("--estimate");
  auto* schema_cmd = app.add_subcommand("schema", "print the scene keys as a Markdown table");
  auto* openmp_cmd = app.add_subcommand(
      "openmp", "print the OpenMP runtime's settings (wait policy, threads) and the thread count a run would use");
  int openmp_threads = -1;
  openmp_cmd->add_option("--threads", openmp_threads, "as for run: the count to resolve, 0..1024")
      ->check(kDecimal)
      ->check(CLI::Range(0, 1024));
  bool schema_json = false;
  schema_cmd->add_flag("--json", schema_json,
                       "print them as JSON instead (path, type, unit, default, min, max, min_exclusive, choices, "
                       "shapes_specimen, meaning), as solver/schema.json holds them");
  auto* shapes_cmd =
      app.add_subcommand("shapes", "print the computed shape indexes of the cluster library as CSV (shape,a,c1,c2)");
  std::string shapes_out;
  shapes_cmd
      ->add_option("-o,--output", shapes_out, "also write each shape's member spheres and indexes to this HDF5 file")
      ->check(kNonEmpty);
  auto* law_cmd = app.add_subcommand("contact-law", "drive one contact through the contact law (figure 1), write HDF5");
  std::string law_out, law_scene;
  double law_radius = 0.0025;
  law_cmd->add_option("-o,--output", law_out, "output file (HDF5)")->required();
  law_cmd->add_option("--scene", law_scene, "take the material from this scene (default: set SM)")->check(kNonEmpty);
  law_cmd->add_option("--radius", law_radius, "radius of both spheres, m, in [1e-6, 1]")->check(finite_in(1e-6, 1.0));
  // Name an unknown subcommand (CLI11 alone says only that one is required).
  std::string known;
  bool is_known = false;
  for (const CLI::App* sub : std::as_const(app).get_subcommands(nullptr)) {
    known += (known.empty() ? "" : ", ") + sub->get_name();
    is_known = is_known || (argc > 1 && sub->get_name() == argv[1]);
  }
  if (argc > 1 && argv[1][0] != '-' && !is_known) {
    std::fprintf(stderr, "triax: unknown subcommand '%s' (one of: %s; see triax --help)\n", argv[1], known.c_str());
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  std::string command;
  for (int i = 0; i < argc; ++i) command += (i ? " " : "") + std::string(argv[i]);
  try {
    if (app.got_subcommand("schema")) {
      std::cout << (schema_json ? scene_schema_json() : scene_schema_markdown());
      return 0;
    }
    if (app.got_subcommand("openmp")) {
      omp_display_env(0);  // on stderr, as OPENMP DISPLAY ENVIRONMENT ... OMP_WAIT_POLICY = '...'
      // The decision a run with no threads key would take, and what it rests on.
      const CpuLimits l = current_cpu_limits();
      const ThreadChoice t = resolve_threads(openmp_threads, 0, std::getenv("OMP_NUM_THREADS"), l);
      std::printf("threads: %d (%s)\n", t.threads, t.source.c_str());
      std::printf("limits: affinity mask %d, cgroup CPU quota %d, SLURM_CPUS_PER_TASK %d, online %d (0: none)\n",
                  l.affinity, l.cgroup_quota, l.slurm, l.online);
      return 0;
    }
    if (app.got_subcommand("shapes")) {
      if (!shapes_out.empty()) check_output_paths(shapes_out, false, {});
      std::cout << ShapeLibrary::instance().index_table_csv();
      if (!shapes_out.empty()) write_shape_library_file(shapes_out, ShapeLibrary::instance());
      return 0;
    }
    if (app.got_subcommand("contact-law")) {
      GrainMaterial m;  // set SM: Ec 0.3 GPa, nu_c 0.3, mu 18 deg, beta 0.7, eta 0.4
      m.contact_modulus_Pa = 3e8;
      m.stiffness_ratio = 0.3;
      m.friction_angle_deg = 18;
      m.density_kg_m3 = 2600;
      m.rolling_stiffness_coefficient = 0.7;
      m.rolling_limit_coefficient = 0.4;
      if (!law_scene.empty()) m = load_scene(law_scene).material;
      check_output_paths(law_out, false, {{law_scene, "scene file"}});
      write_contact_law_file(law_out, drive_single_contact(m, law_radius), m);
      std::cout << law_out << "\n";
      return 0;
    }
    if (app.got_subcommand("check")) {
      const TriaxialScene s = load_scene(check_scene);
      check_scene_storable(s);
      if (check_estimate) {
        print_estimate(s, check_specimen_file);
        return 0;
      }
      std::cout << s.file << ": ok\n";
      return 0;
    }
    o.prepare_only = app.got_subcommand("prepare");
    try {
      return run(o, command);
    } catch (const Interrupted&) {
      std::fprintf(stderr,
                   "\ntriax: interrupted during the preparation search; its finished trials are kept in %s.search "
                   "and the trial in progress in %s.search-trial (run the same command to resume)\n",
                   o.output.c_str(), o.output.c_str());
      return 128 + g_signal;
    }
  } catch (const SceneError& e) {
    std::cerr << "triax: error: " << e.what() << "\n";
    return 2;
  } catch (const SimulationError& e) {
    std::cerr << "\ntriax: error: " << e.what() << "\n";
    remove_search_files(o.output);  // a failed search is not resumed; an interrupted one keeps them
    return 3;
  } catch (const std::exception& e) {
    std::cerr << "triax: error: " << e.what() << "\n";
    return 2;
  }
}
