// What differs between two scene texts, key by key, and which differences a
// run may take on when it resumes from a checkpoint (`triax run
// --resume-changed`): only keys that decide what is recorded or when a stage
// ends from now on, never one that has shaped the state reached so far.
#pragma once

#include <string>
#include <vector>

namespace triax {

struct SceneChange {
  std::string key;        // dotted, e.g. "loading.target_strain"
  std::string old_value;  // as YAML text; "(absent)" when the key is not set
  std::string new_value;
};

// Keys (flattened to dotted paths; a list is one value) whose values differ.
// Throws SceneError if a text is not YAML.
std::vector<SceneChange> scene_changes(const std::string& old_yaml, const std::string& new_yaml);

// output.*, threads, loading.target_strain, preparation.max_time_s and the
// settle rule (preparation.settle_*).
bool changeable_on_resume(const std::string& key);

// "key: old -> new" joined by "; ".
std::string describe(const std::vector<SceneChange>& changes);

// A state file to resume from (`file`, at `step`) was written with scene text
// `saved`. The same keys and values as `scene_yaml`: "" (nothing to record).
// Different: a SceneError naming the first key, unless allow_changes
// (--resume-changed) and every changed key is changeable_on_resume; then the
// changes, "at step N: key: old -> new; ...".
std::string check_resumable(const std::string& file, const std::string& saved, const std::string& scene_yaml,
                            bool allow_changes, long long step);

// Changes of several resumes, joined by " | ".
std::string join_changes(const std::string& earlier, const std::string& now);

}  // namespace triax
