// Every closed choice of a scene (an enum and its one name table,
// core/named_choice.hpp) is read straight into its enum: the schema's choices
// are the table's names, each name parses to its own value and prints back as
// written (specimen_key, the applies-when messages), and a word not in the
// table is refused with the key and the choices.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "scene/scene.hpp"

using namespace triax;

namespace {
const KeySpec& key(const std::string& path) {
  for (const KeySpec& k : scene_schema())
    if (k.path == path) return k;
  throw std::runtime_error("no " + path + " in the schema");
}

// "a.b" set to `word`, in a scene where the key applies (`extra`: the keys it
// needs, "" for a key that needs none; material.twisting's depend on the word).
std::string scene_with(const std::string& path, const std::string& word, const std::string& extra) {
  const std::string section = path.substr(0, path.find('.')), name = path.substr(path.find('.') + 1);
  return section + ": {" + name + ": " + word + extra + "}";
}

template <class E, class Get>
void check_choice(const std::string& path, const std::string& extra, Get get, const std::string& separate_extra = "") {
  SCOPED_TRACE(path);
  EXPECT_EQ(key(path).type, KeyType::text);
  EXPECT_EQ(key(path).choices, choice_names<E>());
  std::vector<E> seen;
  for (const auto& row : choice_table(E{})) {
    const TriaxialScene s = parse_scene(
        scene_with(path, row.name, extra + (std::string(row.name) == "separate" ? separate_extra : "")), "choice.yaml");
    EXPECT_EQ(get(s), row.kind) << row.name;
    EXPECT_EQ(scene_value_text(s, path), row.name);
    for (const E other : seen) EXPECT_NE(other, row.kind) << "two names, one value";
    seen.push_back(row.kind);
  }
  // The default is a name of the table, and what a scene without the key gets.
  EXPECT_EQ(scene_value_text(parse_scene("{}", "empty.yaml"), path), key(path).default_value);
  std::string all;
  for (const std::string& c : choice_names<E>()) all += (all.empty() ? "" : ", ") + c;
  for (const std::string& bad : {std::string("bogus"), std::string(choice_table(E{})[0].name) + "s"}) {
    try {
      parse_scene(scene_with(path, bad, extra), "choice.yaml");
      ADD_FAILURE() << bad << " was accepted";
    } catch (const SceneError& e) {
      EXPECT_EQ(std::string(e.what()), "choice.yaml:1: key '" + path + "': '" + bad + "' is not one of: " + all);
    }
  }
}
}  // namespace

TEST(SceneChoices, EachClosedChoiceParsesIntoItsEnumAndPrintsBackItsName) {
  const std::string moments = ", rolling_stiffness_coefficient: 0.5, rolling_limit_coefficient: 0.4";
  check_choice<ContactLawKind>("material.contact_law", "",
                               [](const TriaxialScene& s) { return s.material.contact_law; });
  check_choice<Twisting>(
      "material.twisting", moments, [](const TriaxialScene& s) { return s.material.twisting; },
      ", twisting_stiffness_coefficient: 0.5, twisting_limit_coefficient: 0.5");
  check_choice<RollingLimitRadius>("material.rolling_limit_radius", moments,
                                   [](const TriaxialScene& s) { return s.material.rolling_limit_radius; });
  check_choice<MomentForm>("material.moment_form", moments,
                           [](const TriaxialScene& s) { return s.material.moment_form; });
  check_choice<WallContactStiffness>("walls.contact_stiffness", "",
                                     [](const TriaxialScene& s) { return s.material.wall_contact_stiffness; });
  check_choice<LateralBoundary>("walls.lateral", "", [](const TriaxialScene& s) { return s.lateral_boundary; });
  check_choice<LoadingControl>("loading.control", "", [](const TriaxialScene& s) { return s.loading_control; });
  check_choice<VoidRatioMeasure>("preparation.void_ratio_measure", "",
                                 [](const TriaxialScene& s) { return s.void_ratio_measure; });
}
