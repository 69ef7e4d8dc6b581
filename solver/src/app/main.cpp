// triax: the command-line front end.
//   triax run SCENE.yaml -o OUT.h5 [--specimen PREPARED.h5]
//   triax prepare SCENE.yaml -o PREPARED.h5
//   triax check SCENE.yaml
//   triax schema
//   triax shapes          cluster shape indexes (a, c1, c2) as CSV
//   triax contact-law -o F.h5 [--scene S.yaml]   one contact along fig. 1's paths
// Exit status: 0 done, 2 bad input (scene, files), 3 the simulation failed
// (unstable, unreachable target), 130/143 interrupted (a checkpoint is kept).
#include <gsl/gsl_errno.h>
#include <omp.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>

#include "io/output_paths.hpp"
#include "io/result_file.hpp"
#include "io/scene.hpp"
#include "io/scene_changes.hpp"
#include "io/xdmf.hpp"
#include "measurements/energy_health.hpp"
#include "version.hpp"

using namespace triax;

namespace {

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
  void update(const TriaxialTest& t, bool force = false) {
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
      const EnergySnapshot e = s.energy_state();
      std::snprintf(line, sizeof line,
                    "%s (mu_prep %.3g deg): t %.4f s | e %.3f | sigma_z %.3g Pa | Ek/Ee %.2e | %8.3g steps/s",
                    test_stage_name(t.stage()), t.preparation_friction_deg(), s.time(), t.void_ratio(),
                    s.walls.normal_stress(4), e.kinetic() / std::max(e.elastic(), 1e-300), steps_per_s);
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
  // Wall time of the whole run: this process plus what earlier processes of
  // a resumed run spent (kept in its state files).
  double elapsed() const { return earlier_s_ + seconds(now() - start_); }
  void add_earlier(double s) { earlier_s_ = std::max(earlier_s_, s); }

 private:
  using clock = std::chrono::steady_clock;
  static clock::time_point now() { return clock::now(); }
  static double seconds(clock::duration d) { return std::chrono::duration<double>(d).count(); }
  bool quiet_, tty_;
  clock::time_point start_, last_;
  std::int64_t last_step_ = -1;  // -1: no line yet
  double last_progress_ = 0, last_wall_ = 0;
  double earlier_s_ = 0;
};

struct RunOptions {
  std::string scene, output, specimen;
  int threads = 0;
  bool no_resume = false, quiet = false, prepare_only = false;
  bool resume_changed = false;  // accept a checkpoint whose scene differs in keys that may change
};

// A state file to resume from was written with scene text `saved`. Equal to
// the scene: nothing to record. Different: refused, naming the first key,
// unless --resume-changed is given and every changed key is one that may
// change on resume; then the changes, "at step N: key: old -> new; ...".
std::string check_resumable(const std::string& file, const std::string& saved, const TriaxialScene& scene,
                            bool allow_changes, long long step) {
  if (saved == scene.yaml_text) return "";
  const std::vector<SceneChange> changes = scene_changes(saved, scene.yaml_text);
  if (changes.empty()) return "";  // the same keys and values, written differently
  if (!allow_changes)
    throw SceneError(file + ": checkpoint of another scene (" + describe({changes.front()}) +
                     "); delete it, pass --no-resume, or --resume-changed if only output.*, threads, "
                     "loading.target_strain, preparation.max_time_s or preparation.settle_* differ");
  for (const SceneChange& c : changes)
    if (!changeable_on_resume(c.key))
      throw SceneError(file + ": --resume-changed cannot change " + c.key + " (" + c.old_value + " -> " + c.new_value +
                       "): it shaped the state reached");
  return "at step " + std::to_string(step) + ": " + describe(changes);
}

std::string join_changes(const std::string& earlier, const std::string& now) {
  if (now.empty()) return earlier;
  return earlier.empty() ? now : earlier + " | " + now;
}

int run(const RunOptions& o, const std::string& command) {
  const TriaxialScene scene = load_scene(o.scene);
  check_output_paths(o.output, !o.prepare_only, {{o.scene, "scene file"}, {o.specimen, "specimen"}});
  if (o.threads > 0) omp_set_num_threads(o.threads);
  TriaxialTest test(scene);
  if (o.threads <= 0 && scene.threads > 0) omp_set_num_threads(scene.threads);
  const std::string checkpoint = o.output + ".checkpoint";
  Progress progress(o.quiet);
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  bool resumed = false;
  std::string changes_log;  // scene keys changed on resume, carried from state file to state file
  if (!o.no_resume && std::filesystem::exists(checkpoint)) {
    LoadedState st = read_state_file(checkpoint);
    const std::string now =
        check_resumable(checkpoint, st.scene_yaml, scene, o.resume_changed, static_cast<long long>(st.simulation.step));
    changes_log = join_changes(st.scene_changes, now);
    if (!now.empty() && !o.quiet) std::fprintf(stderr, "triax: resuming with scene changes %s\n", now.c_str());
    test.restore(st.simulation, st.driver, st.series, st.snapshots);
    progress.add_earlier(st.wall_time_s);
    std::fprintf(stderr, "triax: resuming from %s at step %lld (%s)\n", checkpoint.c_str(),
                 static_cast<long long>(test.simulation().step_count()), test_stage_name(test.stage()));
    resumed = true;
  }
  if (!resumed) {
    if (!o.specimen.empty()) {
      LoadedState st = read_state_file(o.specimen);
      if (st.kind != "specimen") throw SceneError(o.specimen + ": not a prepared specimen (kind " + st.kind + ")");
      if (st.specimen_key != specimen_key(scene)) {
        // Name the first key that differs.
        std::istringstream a(st.specimen_key), b(specimen_key(scene));
        std::string la, lb;
        while (std::getline(a, la) && std::getline(b, lb))
          if (la != lb) break;
        throw SceneError(o.specimen + ": prepared with " + la + ", but the scene has " + lb);
      }
      test.restore_prepared(st.simulation, st.driver);
    } else {
      // The search keeps its finished trials in OUT.search (mu, e0 per line)
      // and the best trial's state in OUT.search-best, both removed once the
      // result is written; a killed search picks them up.
      const std::string journal_file = o.output + ".search", best_file = o.output + ".search-best";
      const std::string trial_file = o.output + ".search-trial";  // the trial in progress
      std::map<double, double> done;
      if (o.no_resume) {
        std::filesystem::remove(journal_file);
        std::filesystem::remove(best_file);
        std::filesystem::remove(trial_file);
      } else if (std::ifstream in(journal_file); in) {
        double mu, e;
        while (in >> mu >> e) done[mu] = e;
        if (!done.empty() && std::filesystem::exists(best_file)) {
          progress.add_earlier(read_state_wall_time(best_file));
          changes_log = read_state_scene_changes(best_file);  // changes made in an earlier process
        }
        if (!done.empty() && !o.quiet)
          std::fprintf(stderr, "triax: resuming the preparation search from %s (%zu trials done)\n",
                       journal_file.c_str(), done.size());
      }
      TriaxialTest::SearchJournal journal;
      journal.lookup = [&](double mu) -> std::optional<double> {
        auto it = done.find(mu);
        return it == done.end() ? std::nullopt : std::optional<double>(it->second);
      };
      journal.record = [&](double mu, double e, const TriaxialTest& trial, bool best) {
        if (best) write_state_file(best_file, trial, "search-best", progress.elapsed(), changes_log);
        done[mu] = e;
        const std::string tmp = journal_file + ".tmp";
        {
          std::ofstream out(tmp);
          out.precision(17);
          for (const auto& [m, v] : done) out << m << " " << v << "\n";
        }
        std::filesystem::rename(tmp, journal_file);
      };
      auto last_trial_checkpoint = std::chrono::steady_clock::now();
      journal.checkpoint_trial = [&](double, const TriaxialTest& trial) {
        const auto now = std::chrono::steady_clock::now();
        const double since = std::chrono::duration<double>(now - last_trial_checkpoint).count();
        const bool due = g_signal != 0 || (scene.checkpoint_interval_s > 0 && since >= scene.checkpoint_interval_s);
        if (!due || !trial.checkpoint_safe()) return;
        write_state_file(trial_file, trial, "search-trial", progress.elapsed(), changes_log);
        last_trial_checkpoint = now;
      };
      journal.resume_trial = [&](double mu) -> std::optional<TriaxialTest> {
        if (o.no_resume || !std::filesystem::exists(trial_file)) return std::nullopt;
        LoadedState st = read_state_file(trial_file);
        if (st.driver.preparation_friction_deg != mu) return std::nullopt;
        // A trial of another scene (other keys or values, not just other
        // layout) starts afresh, unless its scene may change on resume.
        if (!o.resume_changed && !scene_changes(st.scene_yaml, scene.yaml_text).empty()) return std::nullopt;
        const std::string now = check_resumable(trial_file, st.scene_yaml, scene, o.resume_changed,
                                                static_cast<long long>(st.simulation.step));
        changes_log = join_changes(st.scene_changes, now);
        if (!now.empty() && !o.quiet)
          std::fprintf(stderr, "triax: resuming the trial with scene changes %s\n", now.c_str());
        TriaxialTest t(test.trial_scene(mu));
        t.restore(st.simulation, st.driver, st.series, st.snapshots);
        t.stop_after_preparation();
        progress.add_earlier(st.wall_time_s);
        if (!o.quiet)
          std::fprintf(stderr, "triax: resuming the search trial at %.4g deg from %s (step %lld)\n", mu,
                       trial_file.c_str(), static_cast<long long>(t.simulation().step_count()));
        return t;
      };
      journal.load_best = [&](double mu) {
        LoadedState st = read_state_file(best_file);
        TriaxialTest best(test.trial_scene(mu));
        best.restore(st.simulation, st.driver, st.series, st.snapshots);
        best.stop_after_preparation();
        return best;
      };
      test.generate(
          [&](const TriaxialTest& trial) {
            progress.update(trial);
            if (g_signal != 0) throw Interrupted{};
          },
          &journal);
      if (!o.quiet && !test.search_log().first.empty()) {
        progress.finish();
        std::fprintf(stderr, "triax: preparation friction %.3f deg gives e0 = %.4f (%zu trials)\n",
                     test.preparation_friction_deg(), test.targeted_void_ratio(), test.search_log().first.size());
      }
    }
  }
  if (o.prepare_only) test.stop_after_preparation();
  if (!o.quiet)
    std::fprintf(stderr, "triax: %zu grains, dt = %.3g s, %d threads, inertial number %.2g\n",
                 test.simulation().grain_count(), test.simulation().time_step(), omp_get_max_threads(),
                 test.inertial_number());
  auto last_checkpoint = std::chrono::steady_clock::now();
  while (test.advance(500)) {
    progress.update(test);
    const bool interrupted = g_signal != 0;
    const double since = std::chrono::duration<double>(std::chrono::steady_clock::now() - last_checkpoint).count();
    if (test.checkpoint_safe() &&
        (interrupted || (scene.checkpoint_interval_s > 0 && since > scene.checkpoint_interval_s))) {
      write_state_file(checkpoint, test, "checkpoint", progress.elapsed(), changes_log);
      last_checkpoint = std::chrono::steady_clock::now();
      if (interrupted) {
        progress.finish();
        std::fprintf(stderr, "triax: interrupted; checkpoint written to %s (run the same command to resume)\n",
                     checkpoint.c_str());
        return 128 + g_signal;
      }
    } else if (interrupted && !test.checkpoint_safe()) {
      continue;  // a few more steps to finish the pending measurement
    }
  }
  progress.update(test, true);
  progress.finish();
  RunInfo info;
  info.wall_time_s = progress.elapsed();
  info.threads = omp_get_max_threads();
  info.command = command;
  info.scene_changes = changes_log;
  if (o.prepare_only)
    write_state_file(o.output, test, "specimen", progress.elapsed(), changes_log);
  else {
    write_result_file(o.output, test, info);
    write_snapshot_xdmf(o.output, test);
    if (const std::string w = quasi_static_warning(test.series()); !w.empty())
      std::fprintf(stderr, "triax: warning: %s\n", w.c_str());
  }
  std::error_code ignored;
  std::filesystem::remove(checkpoint, ignored);
  std::filesystem::remove(o.output + ".search", ignored);
  std::filesystem::remove(o.output + ".search-best", ignored);
  std::filesystem::remove(o.output + ".search-trial", ignored);
  if (!o.quiet) {
    const auto& st = test.simulation().stage_seconds();
    double total = 0;
    for (double s : st) total += s;
    std::fprintf(stderr, "triax: wrote %s (%lld steps, %.1f s", o.output.c_str(),
                 static_cast<long long>(test.simulation().step_count()), info.wall_time_s);
    for (int s = 0; s < kStageCount; ++s) std::fprintf(stderr, "; %s %.0f %%", stage_name(s), 100 * st[s] / total);
    // Builds of this process's last simulation (the last trial of a search, then the loading).
    std::fprintf(stderr, "; %zu neighbour-list builds)\n", test.simulation().neighbor_list().build_count());
    std::fprintf(stderr, "triax: prepared e = %.4f (interior %.4f)\n", test.prepared_void_ratio(),
                 test.prepared_void_ratio_interior());
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  gsl_set_error_handler_off();  // GSL reports through return codes, never aborts
  CLI::App app{"triax: DEM triaxial tests (Kozicki, Tejchman & Muehlhaus 2014)"};
  app.set_version_flag("--version", std::string("triax ") + kVersion + " (" + kGitCommit + ")");
  app.require_subcommand(1);
  RunOptions o;
  // `run` and `prepare` share their options; `run` may start from a specimen.
  auto add_run_options = [&](CLI::App* cmd, const char* output_what) {
    cmd->add_option("scene", o.scene, "scene file (YAML)")->required();
    cmd->add_option("-o,--output", o.output, output_what)->required();
    cmd->add_option("--threads", o.threads, "OpenMP threads (overrides the scene), 0..1024")
        ->check(CLI::Range(0, 1024));
    cmd->add_flag("--no-resume", o.no_resume, "ignore an existing checkpoint or search journal");
    cmd->add_flag("--resume-changed", o.resume_changed,
                  "resume a checkpoint whose scene differs only in output.*, threads, loading.target_strain, "
                  "preparation.max_time_s or preparation.settle_* (recorded as the attribute scene_changes)");
    cmd->add_flag("-q,--quiet", o.quiet, "no progress output");
  };
  auto* run_cmd = app.add_subcommand("run", "run a scene and write its result file");
  add_run_options(run_cmd, "result file (HDF5)");
  run_cmd->add_option("--specimen", o.specimen, "start from a prepared specimen (from `triax prepare`)");
  add_run_options(app.add_subcommand("prepare", "generate and prepare a specimen, write its state file"),
                  "specimen state file (HDF5)");
  auto* check_cmd = app.add_subcommand("check", "validate a scene file, write nothing");
  std::string check_scene;
  check_cmd->add_option("scene", check_scene, "scene file (YAML)")->required();
  app.add_subcommand("schema", "print the scene keys as a Markdown table");
  auto* shapes_cmd =
      app.add_subcommand("shapes", "print the computed shape indexes of the cluster library as CSV (shape,a,c1,c2)");
  std::string shapes_out;
  shapes_cmd->add_option("-o,--output", shapes_out,
                         "also write each shape's member spheres and indexes to this HDF5 file");
  auto* law_cmd = app.add_subcommand("contact-law", "drive one contact through the contact law (figure 1), write HDF5");
  std::string law_out, law_scene;
  double law_radius = 0.0025;
  law_cmd->add_option("-o,--output", law_out, "output file (HDF5)")->required();
  law_cmd->add_option("--scene", law_scene, "take the material from this scene (default: set SM)");
  law_cmd->add_option("--radius", law_radius, "radius of both spheres, m, in [1e-6, 1]")->check(CLI::Range(1e-6, 1.0));
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }
  std::string command;
  for (int i = 0; i < argc; ++i) command += (i ? " " : "") + std::string(argv[i]);
  try {
    if (app.got_subcommand("schema")) {
      std::cout << scene_schema_markdown();
      return 0;
    }
    if (app.got_subcommand("shapes")) {
      std::cout << ShapeLibrary::instance().index_table_csv();
      if (!shapes_out.empty()) check_output_paths(shapes_out, false, {});
      if (!shapes_out.empty()) write_shape_library_file(shapes_out, ShapeLibrary::instance());
      return 0;
    }
    if (app.got_subcommand("contact-law")) {
      GrainMaterial m;  // set SM: Ec 0.3 GPa, nu_c 0.3, mu 18 deg, beta 0.7, eta 0.4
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
