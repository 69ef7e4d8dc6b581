#include "search_journal.hpp"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "../io/state_file.hpp"
#include "../scene/output_paths.hpp"
#include "../scene/scene_changes.hpp"
#include "friction_search.hpp"

namespace triax {

SearchJournal::SearchJournal(const std::string& output, const TriaxialScene& scene, const ResumeOptions& options,
                             RunHistory& history, const std::atomic<int>& signal)
    : scene_(scene),
      options_(options),
      history_(history),
      signal_(signal),
      journal_file_(output + ".search"),
      best_file_(output + ".search-best"),
      trial_file_(output + ".search-trial"),
      last_checkpoint_(std::chrono::steady_clock::now()) {
  if (options_.no_resume) {
    remove_search_files(output);
  } else if (std::ifstream in(journal_file_); in) {
    for (std::string line; std::getline(in, line);) {
      std::istringstream fields(line);
      double mu, e, steps = -1;
      if (!(fields >> mu >> e)) break;
      fields >> steps;
      done_[mu] = Trial{e, steps};
    }
    if (!done_.empty() && std::filesystem::exists(best_file_)) {
      history_.add_earlier(read_state_wall_time(best_file_));
      history_.scene_changes = read_state_scene_changes(best_file_);  // changes made in an earlier process
    }
    if (!done_.empty() && !options_.quiet)
      std::fprintf(stderr, "triax: resuming the preparation search from %s (%zu trials done)\n", journal_file_.c_str(),
                   done_.size());
  }
}

std::optional<SearchJournal::Trial> SearchJournal::finished(double mu) const {
  auto it = done_.find(mu);
  return it == done_.end() ? std::nullopt : std::optional<Trial>(it->second);
}

void SearchJournal::record(double mu, double e0, double steps, const TriaxialDriver& trial, bool best) {
  if (best) write_state_file(best_file_, trial, "search-best", history_.elapsed_s(), history_.scene_changes);
  done_[mu] = Trial{e0, steps};
  const std::string tmp = journal_file_ + ".tmp";
  claim_temporary(tmp);
  {
    std::ofstream out(tmp);
    out.precision(17);
    for (const auto& [m, v] : done_) out << m << " " << v.void_ratio << " " << v.steps << "\n";
  }
  check_replaceable(journal_file_);
  std::filesystem::rename(tmp, journal_file_);
}

void SearchJournal::checkpoint(const TriaxialDriver& trial) {
  const auto now = std::chrono::steady_clock::now();
  const double since = std::chrono::duration<double>(now - last_checkpoint_).count();
  const bool due = signal_ != 0 || (scene_.checkpoint_interval_s > 0 && since >= scene_.checkpoint_interval_s);
  if (!due || !trial.checkpoint_safe()) return;
  write_state_file(trial_file_, trial, "search-trial", history_.elapsed_s(), history_.scene_changes);
  last_checkpoint_ = now;
}

std::optional<TriaxialDriver> SearchJournal::resume(double mu) {
  if (options_.no_resume || !std::filesystem::exists(trial_file_)) return std::nullopt;
  LoadedState st = read_state_file(trial_file_);
  if (st.driver.scalars.preparation_friction_deg != mu) return std::nullopt;
  // A trial of another scene (other keys or values, not just other layout)
  // starts afresh, unless its scene may change on resume.
  if (!options_.resume_changed && !scene_changes(st.scene_yaml, scene_.yaml_text).empty()) return std::nullopt;
  const std::string now = check_resumable(trial_file_, st.scene_yaml, scene_.yaml_text, options_.resume_changed,
                                          static_cast<long long>(st.simulation.step));
  history_.scene_changes = join_changes(st.scene_changes, now);
  if (!now.empty() && !options_.quiet)
    std::fprintf(stderr, "triax: resuming the trial with scene changes %s\n", now.c_str());
  TriaxialDriver t(search_trial_scene(scene_, mu));
  t.restore(st.simulation, st.driver, st.series, st.snapshots);
  t.stop_after_preparation();
  history_.add_earlier(st.wall_time_s);
  if (!options_.quiet)
    std::fprintf(stderr, "triax: resuming the search trial at %.4g deg from %s (step %lld)\n", mu, trial_file_.c_str(),
                 static_cast<long long>(t.simulation().step_count()));
  return t;
}

TriaxialDriver SearchJournal::load_best(double mu) const {
  LoadedState st = read_state_file(best_file_);
  TriaxialDriver best(search_trial_scene(scene_, mu));
  best.restore(st.simulation, st.driver, st.series, st.snapshots);
  best.stop_after_preparation();
  return best;
}

}  // namespace triax
