#include "scene_changes.hpp"

#include <yaml-cpp/yaml.h>

#include <map>

#include "../core/core_types.hpp"

namespace triax {

namespace {

void flatten(const YAML::Node& node, const std::string& prefix, std::map<std::string, std::string>& out) {
  if (node.IsMap()) {
    for (const auto& kv : node)
      flatten(kv.second, prefix.empty() ? kv.first.as<std::string>() : prefix + "." + kv.first.as<std::string>(), out);
    return;
  }
  YAML::Emitter e;
  e << YAML::Flow << node;
  out[prefix] = e.c_str();
}

std::map<std::string, std::string> flat(const std::string& text, const char* which) {
  std::map<std::string, std::string> out;
  try {
    flatten(YAML::Load(text), "", out);
  } catch (const YAML::Exception& e) {
    throw SceneError(std::string(which) + " scene text is not YAML: " + e.what());
  }
  return out;
}

}  // namespace

std::vector<SceneChange> scene_changes(const std::string& old_yaml, const std::string& new_yaml) {
  const auto a = flat(old_yaml, "the checkpoint's"), b = flat(new_yaml, "the new");
  std::vector<SceneChange> out;
  for (const auto& [key, value] : a) {
    const auto it = b.find(key);
    if (it == b.end())
      out.push_back({key, value, "(absent)"});
    else if (it->second != value)
      out.push_back({key, value, it->second});
  }
  for (const auto& [key, value] : b)
    if (!a.count(key)) out.push_back({key, "(absent)", value});
  return out;
}

bool changeable_on_resume(const std::string& key) {
  const auto starts = [&](const char* p) { return key.rfind(p, 0) == 0; };
  return starts("output.") || key == "threads" || key == "loading.target_strain" || key == "preparation.max_time_s" ||
         starts("preparation.settle_");
}

std::string describe(const std::vector<SceneChange>& changes) {
  std::string s;
  for (const SceneChange& c : changes) s += (s.empty() ? "" : "; ") + c.key + ": " + c.old_value + " -> " + c.new_value;
  return s;
}

std::string check_resumable(const std::string& file, const std::string& saved, const std::string& scene_yaml,
                            bool allow_changes, long long step) {
  if (saved == scene_yaml) return "";
  const std::vector<SceneChange> changes = scene_changes(saved, scene_yaml);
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

}  // namespace triax
