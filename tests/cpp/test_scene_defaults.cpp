// The schema table is the one source of the scene defaults and of the
// specimen key; the driver state is saved by name.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <set>
#include <sstream>

#include "io/result_file.hpp"
#include "io/state_file.hpp"
#include "scene/scene.hpp"
#include "scenes.hpp"

using namespace triax;

namespace {
bool names_key(const std::string& text) {
  for (const KeySpec& k : scene_schema())
    if (k.path == text) return true;
  return false;
}
}  // namespace

TEST(SceneDefaults, AnEmptySceneHasEverySchemaDefault) {
  const TriaxialScene s = parse_scene("{}", "empty.yaml");
  for (const KeySpec& k : scene_schema()) {
    const std::string value = scene_value_text(s, k.path);
    switch (k.type) {
      case KeyType::real:
      case KeyType::integer: {
        const std::string def = names_key(k.default_value) ? scene_value_text(s, k.default_value) : k.default_value;
        EXPECT_EQ(std::stod(value), std::stod(def)) << k.path;
        break;
      }
      case KeyType::boolean:
        EXPECT_EQ(value, k.default_value == "true" ? "1" : "0") << k.path;
        break;
      case KeyType::text:
        EXPECT_EQ(value, k.default_value) << k.path;
        break;
      case KeyType::real_list:
        EXPECT_EQ(YAML::Load(value).as<std::vector<double>>(), YAML::Load(k.default_value).as<std::vector<double>>())
            << k.path;
        break;
    }
  }
  // A default that names a key follows that key.
  EXPECT_EQ(parse_scene("numerics: {local_damping: 0.3}", "x.yaml").preparation_damping, 0.3);
}

TEST(SceneDefaults, EveryKeySetsAMemberOfItsOwn) {
  const TriaxialScene s = parse_scene("{}", "empty.yaml");
  std::set<const void*> seen;
  const auto* begin = reinterpret_cast<const char*>(&s);
  for (const KeySpec& k : scene_schema()) {
    const void* a = scene_member_address(s, k.path);
    EXPECT_TRUE(seen.insert(a).second) << k.path << " shares its member with another key";
    EXPECT_GE(static_cast<const char*>(a), begin) << k.path;
    EXPECT_LT(static_cast<const char*>(a), begin + sizeof s) << k.path;
  }
}

TEST(SpecimenKey, IsEveryKeyThatShapesTheSpecimenInSchemaOrder) {
  const TriaxialScene s = parse_scene("preparation: {local_damping: 0.2}", "x.yaml");
  std::istringstream key(specimen_key(s));
  std::vector<std::string> keys;
  for (std::string line; std::getline(key, line);) {
    keys.push_back(line.substr(0, line.find('=')));
    if (keys.back() == "preparation.local_damping") {
      EXPECT_EQ(line, "preparation.local_damping=0.20000000000000001");
    }
  }
  std::vector<std::string> shaping;
  for (const KeySpec& k : scene_schema())
    if (k.shapes_specimen) shaping.push_back(k.path);
  EXPECT_EQ(keys, shaping);
  // The test friction, the loading, the walls and the output do not shape it.
  const TriaxialScene t = parse_scene(
      "material: {friction_angle_deg: 10}\nloading: {speed_m_s: 0.5}\nwalls: {lateral_friction_deg: 5}\n"
      "output: {interval_strain: 0.01}\nthreads: 3\nnumerics: {skin_fraction: 0.2}\n",
      "y.yaml");
  EXPECT_EQ(specimen_key(t), specimen_key(parse_scene("{}", "z.yaml")));
}

TEST(DriverStateFile, SavesEveryFieldByNameAndNamesAMissingOne) {
  const TriaxialScene scene = parse_scene(
      "specimen: {side_m: 0.015, d_min_m: 0.00125, d_max_m: 0.00375}\n"
      "preparation: {friction_search: false}\n",
      "tiny.yaml");
  TriaxialDriver driver(scene);
  driver.start();
  driver.advance(10);
  const std::string file = triax::testing::scratch_path("driver_state.h5").string();
  write_state_file(file, driver, "checkpoint");
  const LoadedState st = read_state_file(file);
  DriverState expected = driver.driver_state(), got = st.driver;
  DriverState::fields(expected.scalars, [&](const char* name, auto& value) {
    DriverState::fields(got.scalars, [&](const char* other, auto& saved) {
      if (std::string(name) == other) {
        EXPECT_EQ(static_cast<double>(value), static_cast<double>(saved)) << name;
      }
    });
  });
  {
    const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDWR, H5P_DEFAULT);
    const hid_t g = H5Gopen2(f, "driver", H5P_DEFAULT);
    ASSERT_GE(H5Adelete(g, "settle_anchor_time"), 0);
    H5Gclose(g);
    H5Fclose(f);
  }
  try {
    read_state_file(file);
    ADD_FAILURE() << "a state file without settle_anchor_time was read";
  } catch (const SceneError& e) {
    // The state file is checked as it is read (io/state_file.cpp).
    EXPECT_EQ(std::string(e.what()).rfind(file + ": /driver: driver state has no attribute 'settle_anchor_time'", 0),
              0u)
        << e.what();
  }
  std::filesystem::remove(file);
}

TEST(SceneDefaults, ADefaultMaterialIsTheDefaultScenesMaterial) {
  const GrainMaterial scene = parse_scene("{}", "empty.yaml").material, plain{};
  EXPECT_EQ(plain.contact_modulus_Pa, scene.contact_modulus_Pa);
  EXPECT_EQ(plain.stiffness_ratio, scene.stiffness_ratio);
  EXPECT_EQ(plain.friction_angle_deg, scene.friction_angle_deg);
  EXPECT_EQ(plain.rolling_stiffness_coefficient, scene.rolling_stiffness_coefficient);
  EXPECT_EQ(plain.rolling_limit_coefficient, scene.rolling_limit_coefficient);
  EXPECT_EQ(plain.rolling_limit_radius, scene.rolling_limit_radius);
  EXPECT_EQ(plain.moment_form, scene.moment_form);
  EXPECT_EQ(plain.twisting, scene.twisting);
  EXPECT_EQ(plain.twisting_stiffness_coefficient, scene.twisting_stiffness_coefficient);
  EXPECT_EQ(plain.twisting_limit_coefficient, scene.twisting_limit_coefficient);
  EXPECT_EQ(plain.density_kg_m3, scene.density_kg_m3);
  EXPECT_EQ(plain.contact_law, scene.contact_law);
  EXPECT_EQ(plain.poisson_ratio, scene.poisson_ratio);
}
