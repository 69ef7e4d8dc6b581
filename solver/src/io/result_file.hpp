// The files the solver writes (contract in solver/README.md):
//  - results: root attributes, /series, /snapshots/<k>
//  - the contact-law curves (figure 1) and the shape library (figure 14)
// State files, to continue a run, are state_file.hpp's. Every file is written
// to "<path>.tmp" and renamed (file_groups.hpp), so a reader never sees half
// a file.
#pragma once

#include <algorithm>
#include <chrono>
#include <string>

#include "../laws/contact_law_driver.hpp"
#include "../triaxial/triaxial_driver.hpp"

namespace triax {

// What a run carries from state file to state file over its processes: the
// wall time of the earlier processes (kept in every state file) and the scene
// keys changed when it resumed (triax run --resume-changed).
class RunHistory {
 public:
  double elapsed_s() const {
    return earlier_s_ + std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  void add_earlier(double s) { earlier_s_ = std::max(earlier_s_, s); }
  std::string scene_changes;  // "at step N: key: old -> new; ..." joined by " | "; "" if none

 private:
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
  double earlier_s_ = 0;
};

struct RunInfo {
  double wall_time_s = 0;
  int threads = 1;
  std::string command;
  std::string scene_changes;         // keys changed on resume (triax run --resume-changed); "" if none
  std::string quasi_static_warning;  // quasi_static_warning(series); "" if the loading was quasi-static
};

void write_result_file(const std::string& path, const TriaxialDriver& test, const RunInfo& info);

// Before a run: the scene's text goes whole into the attribute scene_yaml of
// its result and state files; SceneError naming the file if it would not
// read back equal (tried in memory, so no run ends without its result).
void check_scene_storable(const TriaxialScene& scene);

// Figure 1's curves from the single-contact driver: /normal, /tangential,
// /rolling with unit-tagged datasets; stiffnesses and caps as attributes.
void write_contact_law_file(const std::string& path, const ContactLawCurves& curves, const GrainMaterial& material);

// The cluster shapes (fig. 14, Table I): /shapes/<name> with member centres
// (principal frame, unit grain diameter), radii and the computed indexes as
// attributes; /mixtures/<name> with its shapes.
void write_shape_library_file(const std::string& path, const ShapeLibrary& library);

}  // namespace triax
