// Robustness of the inputs (issue 17): the scene parser refuses what it used
// to accept or crash on, and the energy check catches an unstable run.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "core/core_types.hpp"
#include "measurements/energy_health.hpp"
#include "measurements/series_recorder.hpp"
#include "scene/output_paths.hpp"
#include "scene/scene.hpp"
#include "scene/scene_limits.hpp"
#include "scenes.hpp"

using namespace triax;

namespace {

// The SceneError message of parsing `text` as scene "s.yaml" ("" if it parses).
std::string scene_error(const std::string& text) {
  try {
    parse_scene(text, "s.yaml");
  } catch (const SceneError& e) {
    return e.what();
  }
  return "";
}

std::string energy_error(const EnergySnapshot& e, const EnergyLedger& l, const EnergyRow& at) {
  try {
    check_energy_health(e, l, at);
  } catch (const SimulationError& x) {
    return x.what();
  }
  return "";
}

}  // namespace

TEST(SceneParser, RefusesDuplicateKeysNamingFileLineAndKey) {
  std::string m = scene_error("seed: 1\nseed: 2\n");
  EXPECT_NE(m.find("s.yaml:2: key 'seed': duplicate key (first given at line 1)"), std::string::npos) << m;
  m = scene_error("material:\n  friction_angle_deg: 10\n  friction_angle_deg: 20\n");
  EXPECT_NE(m.find("s.yaml:3: key 'material.friction_angle_deg': duplicate key"), std::string::npos) << m;
  // A repeated section (yaml-cpp would merge it, PyYAML replace it).
  m = scene_error("material:\n  friction_angle_deg: 10\nseed: 3\nmaterial:\n  density_kg_m3: 2000\n");
  EXPECT_NE(m.find("s.yaml:4: key 'material': duplicate key (first given at line 1)"), std::string::npos) << m;
}

TEST(SceneParser, NamesAYamlMergeKeyAsSuch) {
  // The workflow's reader merges `<<`; the solver reads scenes without
  // merges, and says so rather than "unknown key".
  const std::string m = scene_error("seed: 1\nmaterial:\n  <<: {friction_angle_deg: 10}\n");
  EXPECT_NE(m.find("s.yaml:3: key 'material.<<': a YAML merge key: scene files are read without merges"),
            std::string::npos)
      << m;
}

TEST(SceneParser, RefusesEmptyScenesAndSecondDocuments) {
  EXPECT_NE(scene_error("").find("s.yaml: the scene is empty"), std::string::npos);
  EXPECT_NE(scene_error("# only a comment\n\n").find("the scene is empty"), std::string::npos);
  EXPECT_NE(scene_error("~\n").find("the scene is empty"), std::string::npos);
  EXPECT_EQ(scene_error("{}\n"), "");  // all defaults, on purpose
  const std::string m = scene_error("seed: 1\n---\nseed: 2\n");
  EXPECT_NE(m.find("s.yaml:2: a second YAML document"), std::string::npos) << m;                      // the --- line
  EXPECT_NE(scene_error(",").find("malformed YAML: the parser cannot get past"), std::string::npos);  // no hang
}

TEST(SceneParser, KeyThatIsAListNamesFileAndLine) {
  const std::string m = scene_error("seed: 1\n[a, b]: 3\n");
  EXPECT_NE(m.find("s.yaml:2: key '(root)'"), std::string::npos) << m;
  EXPECT_NE(m.find("a key must be a plain word, not a list"), std::string::npos) << m;
  EXPECT_NE(scene_error("material:\n  {a: 1}: 2\n").find("s.yaml:2: key 'material.?'"), std::string::npos);
}

TEST(SceneParser, IntegersOutOfRangePrintedExactly) {
  const std::string m = scene_error("seed: 4294967296\n");
  EXPECT_NE(m.find("value 4294967296 is outside the allowed range [0, 4294967295]"), std::string::npos) << m;
}

TEST(SceneParser, MessagesStayOnOneShortLine) {
  std::string rest;
  for (int i = 0; i < 40; ++i) rest += "key" + std::to_string(i) + ": some value that goes on\n";
  for (const std::string& text :
       {"material:\n  friction_angle_deg: \"30\n" + rest, "specimen:\n  grains: '" + rest, "seed: [1, 2\n" + rest}) {
    const std::string m = scene_error(text);
    ASSERT_FALSE(m.empty());
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
    EXPECT_LT(m.size(), 300u) << m;  // was 500 and more: the whole swallowed rest
    EXPECT_EQ(m.rfind("s.yaml:", 0), 0u) << m;
  }
}

TEST(SceneParser, RefusesSpecimensBeyondTheGrainCap) {
  // 1 m of 0.2-0.6 mm grains: about 1.6e10 grains.
  const std::string m = scene_error("specimen:\n  side_m: 1\n  d_min_m: 0.0002\n  d_max_m: 0.0006\n");
  EXPECT_NE(m.find("s.yaml:2: key 'specimen.side_m': about "), std::string::npos) << m;
  for (const char* key : {"specimen.d_min_m", "specimen.d_max_m", "specimen.void_ratio", "grains"})
    EXPECT_NE(m.find(key), std::string::npos) << m;
  // The estimate: 0.1 m of 2.5-7.5 mm spheres at e0 = 0.53, about 8000 grains.
  const SizeEstimate e = estimate_size(parse_scene("{}", "d.yaml"));
  EXPECT_GT(e.grains, 7000);
  EXPECT_LT(e.grains, 9000);
}

TEST(SceneParser, RefusesAContactTooSoftForThePressure) {
  const std::string m = scene_error("material:\n  contact_modulus_Pa: 1.0e5\n");
  EXPECT_NE(m.find("key 'material.contact_modulus_Pa': contact too soft for the confining pressure"), std::string::npos)
      << m;
  EXPECT_EQ(scene_error("material:\n  contact_modulus_Pa: 1.0e8\n"), "");
}

TEST(SceneParser, LoadSceneRefusesADirectory) {
  const auto dir = triax::testing::scratch_path("scene_dir");
  std::filesystem::create_directories(dir);
  try {
    load_scene(dir.string());
    FAIL() << "a directory was accepted as a scene";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("is a directory"), std::string::npos) << e.what();
  }
  std::filesystem::remove(dir);
}

TEST(EnergyHealth, QuietForAHealthyRow) {
  EnergySnapshot e;
  e.elastic_normal = 1.0;
  e.kinetic_trans = 0.01;
  e.kinetic_rot = 1e-12;
  EnergyLedger l;
  l.boundary_work = 1.5;
  l.damping = 0.49;
  EXPECT_EQ(energy_error(e, l, {}), "");
  EXPECT_EQ(energy_error(EnergySnapshot{}, EnergyLedger{}, {}), "");  // the grid at rest
}

TEST(EnergyHealth, NegativeKineticEnergyIsANumericalInstability) {
  EnergySnapshot e;
  e.elastic_normal = 1.0;
  e.kinetic_rot = -0.004;  // as tiny.yaml with coordination_bound 1, safety factor 2
  EnergyLedger l;
  l.boundary_work = 1.0;
  const std::string m = energy_error(e, l, {12, 3400, true, 3e8, 2e5, 0.5});
  EXPECT_NE(m.find("unstable at step 3400 (row 12 of /series): rotational kinetic energy is negative"),
            std::string::npos)
      << m;
  for (const char* key : {"numerics.time_step_safety_factor", "numerics.coordination_bound", "numerics.time_step_s"})
    EXPECT_NE(m.find(key), std::string::npos) << m;
  e.kinetic_rot = -1e-9;  // rounding
  EXPECT_EQ(energy_error(e, l, {}), "");
}

TEST(EnergyHealth, LedgerThatDoesNotClose) {
  EnergySnapshot e;
  e.elastic_normal = 1.0;
  EnergyLedger l;
  l.boundary_work = 1.011;  // 1.1e-2 of W unaccounted
  const std::string m = energy_error(e, l, {5, 100, true, 3e8, 2e5, 0.5});
  EXPECT_NE(m.find("unstable at step 100 (row 5 of /series): the energy ledger does not close"), std::string::npos)
      << m;
  EXPECT_NE(m.find("numerics.time_step_safety_factor"), std::string::npos) << m;
  // Without dissipation tracking (numerics.energy false) the ledger cannot close.
  EXPECT_EQ(energy_error(e, l, {5, 100, false, 3e8, 2e5, 0.5}), "");
  // A soft contact under high pressure: the physical cause is named instead.
  const std::string soft = energy_error(e, l, {5, 100, true, 1e5, 2e5, 0.5});
  EXPECT_NE(soft.find("contact too soft for the confining pressure"), std::string::npos) << soft;
}

TEST(EnergyHealth, QuasiStaticWarningFromTheLoadingRows) {
  SeriesRecorder s;
  for (const char* c : {"stage", "eps1", "E_el_normal", "E_el_shear", "E_el_roll", "E_kin_trans", "E_kin_rot"})
    s.declare(c, "1");
  s.row()(0)(0)(1)(0)(0)(0.5)(0);  // preparation: not counted
  s.row()(2)(0.01)(1)(0)(0)(0.05)(0);
  EXPECT_EQ(quasi_static_warning(s), "");
  s.row()(2)(0.02)(1)(0)(0)(0.2)(0.05);
  const std::string w = quasi_static_warning(s);
  EXPECT_NE(w.find("E_kin/E_el reached 0.25 at eps1 = 0.02"), std::string::npos) << w;
}

TEST(OutputPaths, RefusesOutputsThatAreInputsOrUnwritable) {
  namespace fs = std::filesystem;
  const fs::path dir = triax::testing::scratch_path("output_paths");
  fs::create_directories(dir);
  const std::string scene = (dir / "s.yaml").string();
  { std::ofstream(scene) << "{}\n"; }
  auto error = [&](const std::string& out, const std::vector<std::pair<std::string, std::string>>& in) {
    try {
      check_output_paths(out, true, in);
    } catch (const SceneError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(error(scene, {{scene, "scene file"}}).find("is the scene file"), std::string::npos);
  EXPECT_NE(error((dir / "s.h5").string(), {{(dir / "." / "s.xdmf").string(), "scene file"}}).find("XDMF"),
            std::string::npos);
  EXPECT_NE(error((dir / "r.xdmf").string(), {}).find("XDMF"), std::string::npos);
  EXPECT_NE(error("", {}).find("empty"), std::string::npos);
  EXPECT_NE(error(dir.string(), {}).find("directory"), std::string::npos);
  EXPECT_NE(error((dir / "missing" / "r.h5").string(), {}).find("does not exist"), std::string::npos);
  EXPECT_EQ(error((dir / "r.h5").string(), {{scene, "scene file"}, {"", "specimen"}}), "");
  EXPECT_EQ(fs::directory_iterator(dir) != fs::directory_iterator(), true);
  fs::remove_all(dir);
}

// At write time (something may appear at a path after the check before the
// run): a temporary file's path that is not a regular file is refused, a
// stale regular one removed; a file to be replaced must be absent or regular.
TEST(OutputPaths, AtWriteTimeOnlyRegularFilesAreCreatedOrReplaced) {
  namespace fs = std::filesystem;
  const fs::path dir = triax::testing::scratch_path("write_time");
  fs::remove_all(dir);
  fs::create_directories(dir);
  const auto refused = [](auto&& f) {
    try {
      f();
    } catch (const SceneError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  const std::string fifo = (dir / "r.h5.tmp").string(), stale = (dir / "s.h5.tmp").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  { std::ofstream(stale) << "half a file"; }
  EXPECT_NE(refused([&] { claim_temporary(fifo); }).find("is a FIFO"), std::string::npos);
  EXPECT_EQ(refused([&] { claim_temporary(stale); }), "");
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_EQ(refused([&] { claim_temporary((dir / "none.tmp").string()); }), "");
  fs::create_directory(dir / "d.h5");
  EXPECT_NE(refused([&] { check_replaceable((dir / "d.h5").string()); }).find("is a directory"), std::string::npos);
  EXPECT_NE(refused([&] { check_replaceable(fifo); }).find("is a FIFO"), std::string::npos);
  EXPECT_EQ(refused([&] { check_replaceable((dir / "absent.h5").string()); }), "");
  fs::remove_all(dir);
}
