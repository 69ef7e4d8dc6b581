// The files a preparation search keeps next to its result OUT.h5, so that a
// search killed half-way resumes with the same command (protocol in
// ARCHITECTURE.md, "Checkpoints and the search journal"):
//   OUT.h5.search        one line "mu e0 steps" per finished trial (17 digits;
//                        journals of older builds lack the steps)
//   OUT.h5.search-best   the state file of the best finished trial
//   OUT.h5.search-trial  the state file of the trial in progress, written
//                        every output.checkpoint_interval_s and on a signal
// Finished trials are deterministic: a resumed search replays them from
// OUT.h5.search instantly and loads the best one from OUT.h5.search-best.
// All three go when the result is written (remove_search_files, io/output_paths.hpp).
#pragma once

#include <atomic>
#include <chrono>
#include <map>
#include <optional>
#include <string>

#include "../io/result_file.hpp"

namespace triax {

struct ResumeOptions {
  bool no_resume = false;       // ignore (and delete) what an earlier process left
  bool resume_changed = false;  // resume a state whose scene differs in keys that may change
  bool quiet = false;
};

class SearchJournal {
 public:
  // Reads OUT.h5.search if there is one (or deletes the three files with
  // no_resume); `history` takes the earlier processes' wall time and scene
  // changes; `signal` nonzero makes the next checkpoint() write at once.
  SearchJournal(const std::string& output, const TriaxialScene& scene, const ResumeOptions& options,
                RunHistory& history, const std::atomic<int>& signal);

  struct Trial {
    double void_ratio = 0;
    double steps = -1;  // -1: unknown (a journal line without them)
  };
  // e0 and steps of a finished trial at friction mu.
  std::optional<Trial> finished(double mu) const;
  // A finished trial: into OUT.h5.search, and its state into
  // OUT.h5.search-best when it is the best so far.
  void record(double mu, double e0, double steps, const TriaxialDriver& trial, bool best);
  // The best trial, at friction mu, from OUT.h5.search-best.
  TriaxialDriver load_best(double mu) const;
  // The running trial into OUT.h5.search-trial, when an interval has passed
  // or a signal came (and the trial can be checkpointed now).
  void checkpoint(const TriaxialDriver& trial);
  // The trial at friction mu from OUT.h5.search-trial, if that file holds it.
  std::optional<TriaxialDriver> resume(double mu);

 private:
  const TriaxialScene& scene_;
  ResumeOptions options_;
  RunHistory& history_;
  const std::atomic<int>& signal_;
  std::string journal_file_, best_file_, trial_file_;
  std::map<double, Trial> done_;  // mu -> e0, steps
  std::chrono::steady_clock::time_point last_checkpoint_;
};

}  // namespace triax
