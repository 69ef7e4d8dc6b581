#include "scene.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "../core_types.hpp"
#include "../measurements/energy_health.hpp"
#include "scene_limits.hpp"

namespace triax {

namespace {
constexpr double kInf = 1e300;
constexpr std::uintmax_t kMaxSceneBytes = 1 << 20;  // a scene is a few kB
KeySpec real(std::string path, std::string unit, std::string def, double lo, double hi, std::string meaning,
             bool lo_exclusive = false) {
  KeySpec k{std::move(path), KeyType::real, std::move(unit), std::move(def), lo, hi, std::move(meaning), {},
            lo_exclusive};
  return k;
}
}  // namespace

const std::vector<KeySpec>& scene_schema() {
  static const std::vector<KeySpec> schema = {
      {"seed",
       KeyType::integer,
       "1",
       "1",
       0,
       4294967295.0,
       "seed of the GSL random generator (grain sizes); fixes the run",
       {}},
      {"threads",
       KeyType::integer,
       "1",
       "0",
       0,
       1024,
       "OpenMP threads; 0 = OMP_NUM_THREADS or all cores. Results do not depend on it",
       {}},
      real("material.contact_modulus_Pa", "Pa", "3.0e8", 1e3, 1e13, "Ec: Kn = Ec 2RaRb/(Ra+Rb)"),
      real("material.stiffness_ratio", "1", "0.3", 0, 1, "nu_c = Ks/Kn", true),
      real("material.friction_angle_deg", "deg", "30", 0, 89, "mu, inter-particle friction angle during the test"),
      real("material.rolling_stiffness_coefficient", "1", "0", 0, 100,
           "beta: Kr = beta Ks Ra Rb; 0 switches contact moments off"),
      real("material.rolling_limit_coefficient", "1", "0", 0, 10, "eta: |M| <= eta (Ra+Rb)/2 |Fn|"),
      real("material.density_kg_m3", "kg/m^3", "2600", 1, 1e6, "rho, grain density", true),
      real("numerics.local_damping", "1", "0.08", 0, 0.99, "alpha of Cundall's local non-viscous damping"),
      real("numerics.time_step_safety_factor", "1", "0.3", 0, 2,
           "dt = factor x critical estimate (see solver/README.md)", true),
      real("numerics.coordination_bound", "1", "12", 1, 100,
           "bound on contacts per sphere used by the critical-step estimate"),
      real("numerics.max_overlap_fraction", "1", "0.5", 0, 10,
           "an overlap above this fraction of the smaller radius (of the sphere at a wall) stops the run as unstable",
           true),
      real("numerics.time_step_s", "s", "0", 0, 1, "fixed time step; 0 = from the safety factor"),
      real("numerics.skin_fraction", "1", "0.5", 0, 10,
           "Verlet skin as a fraction of the smallest sphere radius, a cluster's smallest member for clusters (speed "
           "only, never results)",
           true),
      {"numerics.energy", KeyType::boolean, "1", "true", 0, 0, "track plastic and damping dissipation every step", {}},
      {"output.sphere_orientations",
       KeyType::boolean,
       "1",
       "false",
       0,
       0,
       "integrate the orientation of free spheres (no physics depends on it; off, they stay at identity)",
       {}},
      {"specimen.grains",
       KeyType::text,
       "",
       "spheres",
       0,
       0,
       "grain model: spheres (with contact moments: model 2), rigid clusters C6, one shape shape_a..shape_i, or a "
       "mixture (model 1)",
       {"spheres", "C6", "mixture_A", "mixture_B", "mixture_C", "shape_a", "shape_b", "shape_c", "shape_d", "shape_e",
        "shape_f", "shape_g", "shape_h", "shape_i"}},
      real("specimen.side_m", "m", "0.1", 1e-4, 10, "edge of the cubic specimen after preparation", true),
      real("specimen.d_min_m", "m", "0.0025", 1e-6, 1, "smallest grain diameter (linear grading)", true),
      real("specimen.d_max_m", "m", "0.0075", 1e-6, 1, "largest grain diameter", true),
      real("specimen.grid_spacing_m", "m", "0", 0, 1,
           "spacing of the generation grid; 0 = d_min + d_max (10 mm for 2.5-7.5 mm)"),
      real("specimen.void_ratio", "1", "0.53", 0.2, 3,
           "target initial void ratio e0; sets the grain count (solid volume = side^3/(1+e0))"),
      real("preparation.friction_angle_deg", "deg", "0", 0, 89,
           "inter-particle friction during isotropic compression when the search is off"),
      {"preparation.friction_search",
       KeyType::boolean,
       "1",
       "true",
       0,
       0,
       "find the preparation friction (Brent root search) so that the prepared e0 meets specimen.void_ratio",
       {}},
      real("preparation.search_max_friction_deg", "deg", "89", 0, 89,
           "upper end of the friction bracket of the search (lower end 0)", true),
      real("preparation.void_ratio_tolerance", "1", "0.005", 0, 0.5, "|e0 - target| accepted by the search", true),
      {"preparation.void_ratio_measure",
       KeyType::text,
       "",
       "interior",
       0,
       0,
       "which void ratio the target means: interior (away from the walls) or box (whole specimen)",
       {"interior", "box"}},
      real("preparation.wall_speed_m_s", "m/s", "0.5", 1e-6, 100, "largest wall speed of the servo during compression",
           true),
      real("preparation.servo_gain", "1", "0.2", 0, 1,
           "fraction of the stiffness-estimated correction applied per step", true),
      real("preparation.settle_kinetic_ratio", "1", "1e-4", 0, 1,
           "settled when E_kin < ratio x E_el (and stresses within tolerance)", true),
      real("preparation.settle_void_ratio_change", "1", "2e-4", 0, 1,
           "or settled when the box e changed by less than this over the window (and E_kin < 10 x ratio x E_el); 0 = "
           "off"),
      real("preparation.settle_window_crossings", "1", "10", 1, 1e6,
           "length of that window in p-wave crossings of the specimen", true),
      real("preparation.local_damping", "1", "numerics.local_damping", 0, 0.99,
           "alpha during isotropic compression (stage 0) only"),
      real("preparation.settle_stress_tolerance", "1", "0.01", 0, 1,
           "settled when every wall stress is within this fraction of the confining pressure", true),
      real("preparation.max_time_s", "s", "10", 0, 1e6, "simulated time allowed to settle, else error", true),
      real("preparation.density_scaling", "1", "1", 1, 1e8,
           "masses and inertias multiplied by this during preparation (stages 0 and 1: only the state at rest "
           "matters); the critical step grows by its square root; loading uses loading.density_scaling"),
      real("test.confining_pressure_Pa", "Pa", "2.0e5", 1, 1e9,
           "sigma_c, isotropic during preparation, lateral during loading", true),
      real("loading.speed_m_s", "m/s", "0.01", 1e-7, 100,
           "rate of shortening of the specimen height (each platen moves at half)", true),
      real("loading.target_strain", "1", "0.3", 0, 0.8, "eps1 at which the test ends", true),
      real("loading.local_damping", "1", "numerics.local_damping", 0, 0.99,
           "alpha during the loading (stage 2) only: runs that differ only in it share one prepared specimen"),
      real("loading.lateral_max_speed_m_s", "m/s", "0", 0, 100,
           "largest lateral wall speed of the servo during loading; 0 = 2 x loading.speed_m_s"),
      real("loading.servo_gain", "1", "0.5", 0, 1, "servo gain of the lateral walls during loading", true),
      real("loading.time_step_safety_factor", "1", "0", 0, 2,
           "dt during loading = factor x critical estimate; 0 = the preparation's safety factor (the "
           "run-time-versus-error study varies it on one specimen)"),
      real("loading.density_scaling", "1", "1", 1, 1e8,
           "masses and inertias multiplied by this during loading (velocities scaled so no kinetic energy appears); "
           "the critical step grows by its square root"),
      real("loading.unload_at_strain", "1", "0", 0, 0.8, "eps1 where an unload-reload cycle starts; 0 = none"),
      real("loading.unload_by_strain", "1", "0.001", 0, 0.8, "how far eps1 goes back in the unload-reload cycle", true),
      real("walls.top_bottom_friction_deg", "deg", "0", 0, 89, "friction angle of the loading platens (0 = smooth)"),
      real("walls.lateral_friction_deg", "deg", "0", 0, 89, "friction angle of the four lateral walls"),
      real("output.interval_strain", "1", "0.001", 0, 0.1, "eps1 between rows of /series during loading", true),
      real("output.preparation_interval_s", "s", "0.002", 0, 10,
           "simulated time between rows of /series during preparation", true),
      {"output.snapshot_strains",
       KeyType::real_list,
       "1",
       "[0, 0.05, 0.10, 0.15, 0.20, 0.25, 0.30]",
       0,
       0.8,
       "eps1 values at which /snapshots/<k> are written",
       {}},
      real("output.checkpoint_interval_s", "s", "300", 0, 1e6,
           "wall-clock time between checkpoints (resume after a kill); 0 = none"),
  };
  return schema;
}

std::string scene_schema_markdown() {
  std::ostringstream o;
  o << "| key | type | unit | default | range | meaning |\n|---|---|---|---|---|---|\n";
  for (const auto& k : scene_schema()) {
    const char* type = k.type == KeyType::real      ? "real"
                       : k.type == KeyType::integer ? "integer"
                       : k.type == KeyType::boolean ? "bool"
                       : k.type == KeyType::text    ? "text"
                                                    : "list of reals";
    std::string range;
    if (k.type == KeyType::real || k.type == KeyType::integer || k.type == KeyType::real_list) {
      std::ostringstream r;
      if (k.type == KeyType::integer) r.precision(17);
      r << (k.min_exclusive ? "(" : "[") << k.min << ", " << k.max << "]";
      range = r.str();
    } else if (k.type == KeyType::text) {
      for (const auto& c : k.choices) range += (range.empty() ? "" : ", ") + c;
    }
    o << "| `" << k.path << "` | " << type << " | " << k.unit << " | `" << k.default_value << "` | " << range << " | "
      << k.meaning << " |\n";
  }
  return o.str();
}

namespace {

// A scalar as it goes into a one-line message: at most 40 characters, line
// breaks shown as \n (an unterminated quote swallows the rest of the file).
std::string clipped(const std::string& text) {
  std::string out;
  for (char c : text.substr(0, 40)) out += c == '\n' ? std::string("\\n") : std::string(1, c);
  return "'" + out + (text.size() > 40 ? "...' (" + std::to_string(text.size()) + " characters)" : "'");
}

class Reader {
 public:
  Reader(const std::string& file, const YAML::Node& root) : file_(file) { walk(root, ""); }

  double real(const std::string& path, double fallback) const {
    auto it = values_.find(path);
    return it == values_.end() ? fallback : it->second.number;
  }
  bool boolean(const std::string& path, bool fallback) const {
    auto it = values_.find(path);
    return it == values_.end() ? fallback : it->second.flag;
  }
  std::string text(const std::string& path, const std::string& fallback) const {
    auto it = values_.find(path);
    return it == values_.end() ? fallback : it->second.text;
  }
  std::vector<double> list(const std::string& path, const std::vector<double>& fallback) const {
    auto it = values_.find(path);
    return it == values_.end() ? fallback : it->second.list;
  }
  [[noreturn]] void fail(const std::string& path, const std::string& what) const {
    auto it = values_.find(path);
    const int line = it == values_.end() ? 0 : it->second.line;
    throw SceneError(file_ + ":" + std::to_string(line) + ": key '" + path + "': " + what);
  }

 private:
  struct Value {
    double number = 0;
    bool flag = false;
    std::string text;
    std::vector<double> list;
    int line = 0;
  };
  [[noreturn]] void fail_at(const YAML::Node& n, const std::string& path, const std::string& what) const {
    throw SceneError(file_ + ":" + std::to_string(n.Mark().line + 1) + ": key '" + path + "': " + what);
  }
  static const KeySpec* find(const std::string& path) {
    for (const auto& k : scene_schema())
      if (k.path == path) return &k;
    return nullptr;
  }
  static bool is_section(const std::string& path) {
    for (const auto& k : scene_schema())
      if (k.path.rfind(path + ".", 0) == 0) return true;
    return false;
  }
  double number(const YAML::Node& n, const std::string& path, const KeySpec& k) const {
    if (!n.IsScalar()) fail_at(n, path, "expected a number");
    double v;
    try {
      v = n.as<double>();
    } catch (const YAML::Exception&) {
      fail_at(n, path, "expected a number, got " + clipped(n.Scalar()));
    }
    if (!std::isfinite(v)) fail_at(n, path, "value is not finite");
    const bool below = k.min_exclusive ? v <= k.min : v < k.min;
    if (below || v > k.max) {
      std::ostringstream o;
      if (k.type == KeyType::integer) o.precision(17);  // 4294967296, not 4.29497e+09
      o << "value " << v << " is outside the allowed range " << (k.min_exclusive ? "(" : "[") << k.min << ", " << k.max
        << "]";
      fail_at(n, path, o.str());
    }
    return v;
  }
  // Each mapping's keys must be plain words, each given once (yaml-cpp would
  // keep the last of a repeated key, PyYAML too, and a repeated section would
  // be merged here but replaced in the workflow's Python).
  void walk(const YAML::Node& node, const std::string& prefix) {
    if (!node.IsMap()) fail_at(node, prefix.empty() ? "(root)" : prefix, "expected a mapping of keys");
    std::map<std::string, int> seen;  // key -> line of its first occurrence
    for (auto it = node.begin(); it != node.end(); ++it) {
      // Copies, not references: the iterator's pair is a temporary, and a
      // Node is a handle (cheap to copy).
      const YAML::Node key_node = it->first;
      const YAML::Node v = it->second;
      if (!key_node.IsScalar())
        fail_at(key_node, prefix.empty() ? "(root)" : prefix + ".?",
                std::string("a key must be a plain word, not a ") + (key_node.IsSequence() ? "list" : "mapping"));
      const std::string key = key_node.Scalar();
      const std::string path = prefix.empty() ? key : prefix + "." + key;
      const int line = key_node.Mark().line + 1;
      if (const auto [first, inserted] = seen.emplace(key, line); !inserted)
        fail_at(key_node, path, "duplicate key (first given at line " + std::to_string(first->second) + ")");
      if (const KeySpec* k = find(path)) {
        Value out;
        out.line = v.Mark().line + 1;
        switch (k->type) {
          case KeyType::real:
            out.number = number(v, path, *k);
            break;
          case KeyType::integer: {
            out.number = number(v, path, *k);
            if (out.number != std::floor(out.number)) fail_at(v, path, "expected a whole number");
            break;
          }
          case KeyType::boolean:
            if (!v.IsScalar()) fail_at(v, path, "expected true or false");
            try {
              out.flag = v.as<bool>();
            } catch (const YAML::Exception&) {
              fail_at(v, path, "expected true or false, got " + clipped(v.Scalar()));
            }
            break;
          case KeyType::text: {
            if (!v.IsScalar()) fail_at(v, path, "expected a word");
            out.text = v.Scalar();
            bool ok = k->choices.empty();
            for (const auto& c : k->choices) ok = ok || c == out.text;
            if (!ok) {
              std::string all;
              for (const auto& c : k->choices) all += (all.empty() ? "" : ", ") + c;
              fail_at(v, path, clipped(out.text) + " is not one of: " + all);
            }
            break;
          }
          case KeyType::real_list:
            if (!v.IsSequence()) fail_at(v, path, "expected a list of numbers");
            for (const auto& e : v) out.list.push_back(number(e, path, *k));
            break;
        }
        values_[path] = out;
      } else if (is_section(path)) {
        walk(v, path);
      } else {
        fail_at(key_node, path, "unknown key (see `triax schema` or solver/README.md)");
      }
    }
  }

  std::string file_;
  std::map<std::string, Value> values_;
};

// The one YAML document of a scene: an empty file (or one of comments only)
// and a second document are refused; `{}` is a scene of all defaults.
YAML::Node load_document(const std::string& text, const std::string& file) {
  std::vector<YAML::Node> docs;
  try {
    docs = YAML::LoadAll(text);
  } catch (const YAML::Exception& e) {
    throw SceneError(file + ":" + std::to_string(e.mark.line + 1) + ": malformed YAML: " + clipped(e.msg));
  }
  if (docs.empty() || (docs.size() == 1 && docs[0].IsNull()))
    throw SceneError(file + ": the scene is empty (no keys; write {} for a scene of all defaults)");
  if (docs.size() > 1)
    throw SceneError(file + ":" + std::to_string(docs[1].Mark().line + 1) +
                     ": a second YAML document ('---'): a scene file holds one");
  return docs[0];
}

Reader read_keys(const std::string& file, const YAML::Node& root) {
  try {
    return Reader(file, root);
  } catch (const YAML::Exception& e) {  // anything the checks above did not foresee
    throw SceneError(file + ":" + std::to_string(e.mark.line + 1) + ": " + clipped(e.msg));
  }
}

}  // namespace

TriaxialScene parse_scene(const std::string& text, const std::string& file) {
  const Reader r = read_keys(file, load_document(text, file));
  TriaxialScene s;
  s.file = file;
  s.yaml_text = text;
  s.seed = static_cast<std::uint64_t>(r.real("seed", 1));
  s.threads = static_cast<int>(r.real("threads", 0));
  GrainMaterial& m = s.material;
  m.contact_modulus_Pa = r.real("material.contact_modulus_Pa", 3e8);
  m.stiffness_ratio = r.real("material.stiffness_ratio", 0.3);
  m.friction_angle_deg = r.real("material.friction_angle_deg", 30);
  m.rolling_stiffness_coefficient = r.real("material.rolling_stiffness_coefficient", 0);
  m.rolling_limit_coefficient = r.real("material.rolling_limit_coefficient", 0);
  m.density_kg_m3 = r.real("material.density_kg_m3", 2600);
  s.local_damping = r.real("numerics.local_damping", s.local_damping);
  s.time_step_safety_factor = r.real("numerics.time_step_safety_factor", s.time_step_safety_factor);
  s.coordination_bound = r.real("numerics.coordination_bound", s.coordination_bound);
  s.max_overlap_fraction = r.real("numerics.max_overlap_fraction", s.max_overlap_fraction);
  s.time_step_s = r.real("numerics.time_step_s", s.time_step_s);
  s.skin_fraction = r.real("numerics.skin_fraction", s.skin_fraction);
  s.track_energy = r.boolean("numerics.energy", s.track_energy);
  s.track_sphere_orientation = r.boolean("output.sphere_orientations", s.track_sphere_orientation);
  s.grains = r.text("specimen.grains", s.grains);
  s.side_m = r.real("specimen.side_m", s.side_m);
  s.d_min_m = r.real("specimen.d_min_m", s.d_min_m);
  s.d_max_m = r.real("specimen.d_max_m", s.d_max_m);
  s.grid_spacing_m = r.real("specimen.grid_spacing_m", s.grid_spacing_m);
  s.void_ratio = r.real("specimen.void_ratio", s.void_ratio);
  s.preparation_friction_deg = r.real("preparation.friction_angle_deg", s.preparation_friction_deg);
  s.preparation_friction_search = r.boolean("preparation.friction_search", s.preparation_friction_search);
  s.preparation_search_max_deg = r.real("preparation.search_max_friction_deg", s.preparation_search_max_deg);
  s.void_ratio_tolerance = r.real("preparation.void_ratio_tolerance", s.void_ratio_tolerance);
  s.void_ratio_measure = r.text("preparation.void_ratio_measure", s.void_ratio_measure);
  s.preparation_wall_speed_m_s = r.real("preparation.wall_speed_m_s", s.preparation_wall_speed_m_s);
  s.servo_gain = r.real("preparation.servo_gain", s.servo_gain);
  s.settle_kinetic_ratio = r.real("preparation.settle_kinetic_ratio", s.settle_kinetic_ratio);
  s.settle_void_ratio_change = r.real("preparation.settle_void_ratio_change", s.settle_void_ratio_change);
  s.settle_window_crossings = r.real("preparation.settle_window_crossings", s.settle_window_crossings);
  s.preparation_damping = r.real("preparation.local_damping", s.local_damping);
  s.settle_stress_tolerance = r.real("preparation.settle_stress_tolerance", s.settle_stress_tolerance);
  s.preparation_max_time_s = r.real("preparation.max_time_s", s.preparation_max_time_s);
  s.preparation_density_scaling = r.real("preparation.density_scaling", s.preparation_density_scaling);
  s.confining_pressure_Pa = r.real("test.confining_pressure_Pa", s.confining_pressure_Pa);
  s.loading_speed_m_s = r.real("loading.speed_m_s", s.loading_speed_m_s);
  s.loading_damping = r.real("loading.local_damping", s.local_damping);
  s.loading_time_step_safety_factor = r.real("loading.time_step_safety_factor", s.loading_time_step_safety_factor);
  s.loading_density_scaling = r.real("loading.density_scaling", s.loading_density_scaling);
  s.target_strain = r.real("loading.target_strain", s.target_strain);
  s.lateral_max_speed_m_s = r.real("loading.lateral_max_speed_m_s", s.lateral_max_speed_m_s);
  s.loading_servo_gain = r.real("loading.servo_gain", s.loading_servo_gain);
  s.unload_at_strain = r.real("loading.unload_at_strain", s.unload_at_strain);
  s.unload_by_strain = r.real("loading.unload_by_strain", s.unload_by_strain);
  s.top_bottom_friction_deg = r.real("walls.top_bottom_friction_deg", s.top_bottom_friction_deg);
  s.lateral_friction_deg = r.real("walls.lateral_friction_deg", s.lateral_friction_deg);
  s.output_interval_strain = r.real("output.interval_strain", s.output_interval_strain);
  s.output_interval_preparation_s = r.real("output.preparation_interval_s", s.output_interval_preparation_s);
  s.snapshot_strains = r.list("output.snapshot_strains", s.snapshot_strains);
  s.checkpoint_interval_s = r.real("output.checkpoint_interval_s", s.checkpoint_interval_s);

  // Relations between keys.
  if (s.d_max_m < s.d_min_m) r.fail("specimen.d_max_m", "must not be smaller than specimen.d_min_m");
  const double spacing = s.grid_spacing_m > 0 ? s.grid_spacing_m : s.d_min_m + s.d_max_m;
  if (spacing < s.d_max_m) r.fail("specimen.grid_spacing_m", "must be at least specimen.d_max_m");
  if (s.side_m < 2 * s.d_max_m) r.fail("specimen.side_m", "must hold at least two of the largest grains");
  if (const std::string too_big = size_problem(s); !too_big.empty()) r.fail("specimen.side_m", too_big);
  if (expected_overlap_fraction(m.contact_modulus_Pa, s.confining_pressure_Pa) > s.max_overlap_fraction)
    r.fail("material.contact_modulus_Pa",
           overlap_cause(m.contact_modulus_Pa, s.confining_pressure_Pa, s.max_overlap_fraction));
  if (s.unload_at_strain > 0 && s.unload_by_strain >= s.unload_at_strain)
    r.fail("loading.unload_by_strain", "must be smaller than loading.unload_at_strain");
  if (s.unload_at_strain >= s.target_strain && s.unload_at_strain > 0)
    r.fail("loading.unload_at_strain", "must be below loading.target_strain");
  return s;
}

TriaxialScene load_scene(const std::string& path) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (std::filesystem::is_directory(status)) throw SceneError(path + ": is a directory, not a scene file");
  if (std::filesystem::exists(status) && !std::filesystem::is_regular_file(status))
    throw SceneError(path + ": not a regular file (a scene is a YAML file)");
  if (std::filesystem::exists(status) && std::filesystem::file_size(path, ec) > kMaxSceneBytes)
    throw SceneError(path + ": " + std::to_string(std::filesystem::file_size(path, ec)) +
                     " bytes: too large for a scene file (at most 1 MiB)");
  std::ifstream in(path);
  if (!in) throw SceneError(path + ": cannot open the scene file");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_scene(ss.str(), path);
}

}  // namespace triax
