#include "scene.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <type_traits>
#include <variant>

#include "../core/core_types.hpp"
#include "../measurements/energy_health.hpp"
#include "output_paths.hpp"
#include "scene_limits.hpp"

namespace triax {

namespace {
// A key that shapes stage 0: part of the specimen key.
KeySpec shaping(KeySpec k) {
  k.shapes_specimen = true;
  return k;
}
constexpr std::uintmax_t kMaxSceneBytes = 1 << 20;  // a scene is a few kB
KeySpec real(std::string path, std::string unit, std::string def, double lo, double hi, std::string meaning,
             bool lo_exclusive = false) {
  KeySpec k{std::move(path), KeyType::real, std::move(unit), std::move(def), lo, hi, std::move(meaning), {},
            lo_exclusive};
  return k;
}
}  // namespace

namespace {
// A key (or a section, "membranes.") read only in one mode of the scene: a
// key given where it does not apply is refused (it would be ignored without a
// word). `mode` is the key that chooses; `holds` tells from the resolved scene.
struct KeyCondition {
  const char* keys;
  const char* mode;
  std::string when;
  bool (*holds)(const TriaxialScene&);
};
const std::vector<KeyCondition>& key_conditions() {
  using S = TriaxialScene;
  static const std::vector<KeyCondition> table = {
      {"material.poisson_ratio", "material.contact_law",
       "material.contact_law: " + contact_law_names([](const ContactLawInfo& l) { return l.reads_poisson_ratio; }),
       [](const S& s) { return contact_law_info(s.material.contact_law).reads_poisson_ratio; }},
      {"material.rolling_limit_coefficient", "material.rolling_stiffness_coefficient",
       "material.rolling_stiffness_coefficient > 0", [](const S& s) { return s.material.has_rolling_resistance(); }},
      {"material.rolling_limit_radius", "material.rolling_stiffness_coefficient",
       "material.rolling_stiffness_coefficient > 0", [](const S& s) { return s.material.has_rolling_resistance(); }},
      {"material.moment_form", "material.rolling_stiffness_coefficient", "material.rolling_stiffness_coefficient > 0",
       [](const S& s) { return s.material.has_rolling_resistance(); }},
      {"material.twisting_stiffness_coefficient", "material.twisting", "material.twisting: separate",
       [](const S& s) { return s.material.twisting == Twisting::separate; }},
      {"material.twisting_limit_coefficient", "material.twisting", "material.twisting: separate",
       [](const S& s) { return s.material.twisting == Twisting::separate; }},
      {"walls.contact_stiffness", "material.contact_law",
       "material.contact_law: " + contact_law_names([](const ContactLawInfo& l) { return l.wall_stiffness_choice; }),
       [](const S& s) { return contact_law_info(s.material.contact_law).wall_stiffness_choice; }},
      {"membranes.", "walls.lateral", "walls.lateral: membranes",
       [](const S& s) { return s.lateral_boundary == LateralBoundary::membranes; }},
      {"loading.speed_m_s", "loading.control", "loading.control: platen_speed",
       [](const S& s) { return s.loading_control == LoadingControl::platen_speed; }},
      {"loading.strain_rate_per_s", "loading.control", "loading.control: strain_rate",
       [](const S& s) { return s.loading_control == LoadingControl::strain_rate; }},
      {"preparation.friction_angle_deg", "preparation.friction_search", "preparation.friction_search: false",
       [](const S& s) { return !s.preparation_friction_search; }},
      {"preparation.search_max_friction_deg", "preparation.friction_search", "preparation.friction_search: true",
       [](const S& s) { return s.preparation_friction_search; }},
      {"preparation.void_ratio_tolerance", "preparation.friction_search", "preparation.friction_search: true",
       [](const S& s) { return s.preparation_friction_search; }},
      {"loading.unload_by_strain", "loading.unload_at_strain", "loading.unload_at_strain > 0",
       [](const S& s) { return s.unload_at_strain > 0; }},
  };
  return table;
}
bool condition_covers(const KeyCondition& c, const std::string& path) {
  const std::string keys = c.keys;
  return keys.back() == '.' ? path.rfind(keys, 0) == 0 : path == keys;
}
std::vector<KeySpec> with_conditions(std::vector<KeySpec> schema) {
  for (KeySpec& k : schema)
    for (const KeyCondition& c : key_conditions())
      if (condition_covers(c, k.path)) k.applies_when = c.when;
  return schema;
}
}  // namespace

const std::vector<KeySpec>& scene_schema() {
  static const std::vector<KeySpec> schema = with_conditions({
      shaping(KeySpec{"seed",
                      KeyType::integer,
                      "1",
                      "1",
                      0,
                      4294967295.0,
                      "seed of the GSL random generator (grain sizes); fixes the run",
                      {}}),
      {"threads",
       KeyType::integer,
       "1",
       "0",
       0,
       1024,
       "OpenMP threads; 0 = the cores this process may use (OMP_NUM_THREADS, else the affinity mask, cgroup quota "
       "and SLURM_CPUS_PER_TASK); --threads overrides it. Results do not depend on it",
       {}},
      shaping(real("material.contact_modulus_Pa", "Pa", "3.0e8", 1e3, 1e13, "Ec: Kn = Ec 2RaRb/(Ra+Rb)")),
      shaping(real("material.stiffness_ratio", "1", "0.3", 0, 1, "nu_c = Ks/Kn", true)),
      real("material.friction_angle_deg", "deg", "30", 0, 89, "mu, inter-particle friction angle during the test"),
      shaping(real("material.rolling_stiffness_coefficient", "1", "0", 0, 100,
                   "beta: Kr = beta Ks Ra Rb; 0 switches contact moments off")),
      shaping(real("material.rolling_limit_coefficient", "1", "0", 0, 10,
                   "eta: |M| <= eta (Ra+Rb)/2 |Fn| (the lever's radius: rolling_limit_radius)")),
      shaping({"material.rolling_limit_radius", KeyType::text, "", "mean", 0, 0,
               "the radius in the moment caps (rolling, and the twist cap of twisting: separate): mean (Ra+Rb)/2, the "
               "paper's eq. 7, or min min(Ra, Rb), YADE's CohFrictPhys (maxRollPl = etaRoll min(Ra, Rb))",
               choice_names<RollingLimitRadius>()}),
      shaping({"material.moment_form", KeyType::text, "", "incremental", 0, 0,
               "how the contact moment remembers: incremental (M <- M - Kr dtheta, capped and kept capped: the "
               "paper's eqs. 5 and 7, YADE's useIncrementalForm) or total (M = -Kr theta since the contact formed, "
               "capped where applied only: reversible, YADE's CohFrict default; D_plastic_roll is then the work "
               "beyond the caps, which comes back when the rotation does)",
               choice_names<MomentForm>()}),
      shaping({"material.twisting", KeyType::text, "", "with_rolling", 0, 0,
               "the contact moment and the twist (relative rotation about the normal): with_rolling (Kr and its cap on "
               "the whole rotation, the paper's eq. 5), off (Kr and its cap on the bending part only, twist free) or "
               "separate (bending as off, twist on its own spring and cap; counted in E_el_roll and D_plastic_roll). "
               "off and separate need rolling_stiffness_coefficient > 0",
               choice_names<Twisting>()}),
      shaping(real("material.twisting_stiffness_coefficient", "1", "0", 0, 100,
                   "twisting: separate only: Kt = coefficient Ks Ra Rb (YADE's alphaKtw); must be > 0")),
      shaping(real("material.twisting_limit_coefficient", "1", "0", 0, 10,
                   "twisting: separate only: |Mt| <= coefficient (Ra+Rb)/2 |Fn| (YADE's etaTwist); must be > 0")),
      shaping(real("material.density_kg_m3", "kg/m^3", "2600", 1, 1e6, "rho, grain density", true)),
      shaping({"material.contact_law", KeyType::text, "", "linear", 0, 0,
               "contact law: linear (the paper's, eqs. 3-5) or hertz_mindlin (no contact moment; contact_modulus_Pa "
               "is then Young's modulus E of the grains' solid)",
               choice_names<ContactLawKind>()}),
      shaping(real("material.poisson_ratio", "1", "0.25", 0, 0.5,
                   "Poisson's ratio of the grains' solid (hertz_mindlin only)", false)),
      real("numerics.local_damping", "1", "0.08", 0, 0.99, "alpha of Cundall's local non-viscous damping"),
      // 0.8: stable below 1.2-1.4 under the coordination bound, and within the
      // scatter of the run-time-versus-error study (docs/benchmarks.md)
      shaping(real("numerics.time_step_safety_factor", "1", "0.8", 0, 2,
                   "dt = factor x critical estimate (see solver/README.md)", true)),
      shaping(real("numerics.coordination_bound", "1", "12", 1, 100,
                   "bound on contacts per sphere used by the critical-step estimate")),
      // 12: equal grains prepare at the default safety factor (their step
      // 0.72 of the stability bound's: the ledger's closure 3.7e-3 against
      // its tolerance 5e-3; 11 steps gave 4.5e-3), and every grading wider
      // than d_max/d_min of about 1.5 (all the studies') keeps its step
      // (integration/time_step.hpp).
      shaping(real("numerics.collision_steps", "1", "12", 0, 1000,
                   "the critical-step estimate also spans a collision of the stiffest pair of spheres by this many "
                   "steps at safety factor 1 (it binds only for gradings narrower than d_max/d_min of about 1.5 at "
                   "the default coordination_bound); 0 = no such bound")),
      real("numerics.max_overlap_fraction", "1", "0.5", 0, 10,
           "an overlap above this fraction of the smaller radius (of the sphere at a wall) stops the run as unstable",
           true),
      shaping(real("numerics.time_step_s", "s", "0", 0, 1, "fixed time step; 0 = from the safety factor")),
      real("numerics.skin_fraction", "1", "0.5", 0, 10,
           "Verlet skin as a fraction of the smallest sphere radius, a cluster's smallest member for clusters (speed "
           "only, never results)",
           true),
      shaping(KeySpec{"numerics.energy",
                      KeyType::boolean,
                      "1",
                      "true",
                      0,
                      0,
                      "track plastic and damping dissipation every step",
                      {}}),
      {"output.sphere_orientations",
       KeyType::boolean,
       "1",
       "false",
       0,
       0,
       "integrate the orientation of free spheres (no physics depends on it; off, they stay at identity)",
       {}},
      shaping(KeySpec{
          "specimen.grains",
          KeyType::text,
          "",
          "spheres",
          0,
          0,
          "grain model: spheres (with contact moments: model 2), rigid clusters C6, one shape shape_a..shape_i, or a "
          "mixture (model 1)",
          {"spheres", "C6", "mixture_A", "mixture_B", "mixture_C", "shape_a", "shape_b", "shape_c", "shape_d",
           "shape_e", "shape_f", "shape_g", "shape_h", "shape_i"}}),
      shaping(real("specimen.side_m", "m", "0.1", 1e-4, 10, "edge of the cubic specimen after preparation", true)),
      shaping(real("specimen.d_min_m", "m", "0.0025", 1e-6, 1, "smallest grain diameter (linear grading)", true)),
      shaping(real("specimen.d_max_m", "m", "0.0075", 1e-6, 1, "largest grain diameter", true)),
      shaping(real("specimen.grid_spacing_m", "m", "0", 0, 1,
                   "spacing of the generation grid; 0 = d_min + d_max (10 mm for 2.5-7.5 mm)")),
      shaping(real("specimen.void_ratio", "1", "0.53", 0.2, 3,
                   "target initial void ratio e0; sets the grain count (solid volume = side^3/(1+e0))")),
      shaping(real("preparation.friction_angle_deg", "deg", "0", 0, 89,
                   "inter-particle friction during isotropic compression when the search is off")),
      shaping(
          KeySpec{"preparation.friction_search",
                  KeyType::boolean,
                  "1",
                  "true",
                  0,
                  0,
                  "find the preparation friction (Brent root search) so that the prepared e0 meets specimen.void_ratio",
                  {}}),
      shaping(real("preparation.search_max_friction_deg", "deg", "89", 0, 89,
                   "upper end of the friction bracket of the search (lower end 0)", true)),
      shaping(
          real("preparation.void_ratio_tolerance", "1", "0.005", 0, 0.5, "|e0 - target| accepted by the search", true)),
      shaping(KeySpec{"preparation.void_ratio_measure", KeyType::text, "", "interior", 0, 0,
                      "which void ratio the target means: interior (away from the walls) or box (whole specimen)",
                      choice_names<VoidRatioMeasure>()}),
      shaping(real("preparation.wall_speed_m_s", "m/s", "0.5", 1e-6, 100,
                   "largest wall speed of the servo during compression", true)),
      shaping(real("preparation.servo_gain", "1", "0.2", 0, 1,
                   "fraction of the stiffness-estimated correction applied per step", true)),
      shaping(real("preparation.settle_kinetic_ratio", "1", "1e-4", 0, 1,
                   "settled when E_kin < ratio x E_el (and stresses within tolerance)", true)),
      shaping(real(
          "preparation.settle_void_ratio_change", "1", "2e-4", 0, 1,
          "or settled when the box e changed by less than this over the window (and E_kin < 10 x ratio x E_el); 0 = "
          "off")),
      shaping(real("preparation.settle_window_crossings", "1", "10", 1, 1e6,
                   "length of that window in p-wave crossings of the specimen", true)),
      shaping(real("preparation.local_damping", "1", "numerics.local_damping", 0, 0.99,
                   "alpha during isotropic compression (stage 0) only")),
      shaping(real("preparation.settle_stress_tolerance", "1", "0.01", 0, 1,
                   "settled when every wall stress is within this fraction of the confining pressure", true)),
      real("preparation.max_time_s", "s", "10", 0, 1e6, "simulated time allowed to settle, else error", true),
      shaping(real("preparation.density_scaling", "1", "1", 1, 1e8,
                   "masses and inertias multiplied by this during preparation (stages 0 and 1: only the state at rest "
                   "matters); the critical step grows by its square root; loading uses loading.density_scaling")),
      shaping(real("test.confining_pressure_Pa", "Pa", "2.0e5", 1, 1e9,
                   "sigma_c, isotropic during preparation, lateral during loading", true)),
      real("loading.speed_m_s", "m/s", "0.01", 1e-7, 100,
           "rate of shortening of the specimen height (each platen moves at half) with loading.control: "
           "platen_speed",
           true),
      {"loading.control", KeyType::text, "", "platen_speed", 0, 0,
       "how the platens are driven: platen_speed (the height shortens at loading.speed_m_s, the paper's constant "
       "speed) or strain_rate (at loading.strain_rate_per_s of the current height, as YADE's triaxial controller: "
       "h = h0 exp(-rate t))",
       choice_names<LoadingControl>()},
      real("loading.strain_rate_per_s", "1/s", "0.1", 0, 1e4,
           "true (logarithmic) axial strain rate -d(ln h)/dt with loading.control: strain_rate (0.1/s: the paper's "
           "10 mm/s on a 10 cm specimen at its start)",
           true),
      real("loading.target_strain", "1", "0.3", 0, 0.8, "eps1 at which the test ends", true),
      // Off by default: the paper's platens move at a constant speed from the start.
      real("loading.platen_ramp_strain", "1", "0", 0, 0.8,
           "eps1 over which the platens accelerate uniformly from rest to their loading speed (with "
           "loading.control: strain_rate, to their rate; the ramp takes twice the time full speed would); 0 = none"),
      real("loading.local_damping", "1", "numerics.local_damping", 0, 0.99,
           "alpha during the loading (stage 2) only: runs that differ only in it share one prepared specimen"),
      real("loading.lateral_max_speed_m_s", "m/s", "0", 0, 100,
           "lateral walls' speed cap during loading, the floor of a cap that grows inward as sigma_c accelerates the "
           "grains against a wall (outward none); 0 = 2 x loading.speed_m_s"),
      // 1.0 with the feed-forward below (the proportional servo alone at 1.0 let the fast
      // loose C6 specimen blow up at 16 %, so it was 0.5 until the feed-forward came)
      real("loading.servo_gain", "1", "1.0", 0, 1,
           "proportional gain of the lateral walls' servo during loading: the fraction of the stiffness-estimated "
           "correction of the force error applied per step",
           true),
      // 0.25: within 0.2 % of sigma_c after 0.5 % strain on small_dense and the
      // fast C6 and SM cases (0.7-1.5 % without); 0.1-1 do as well (solver/README.md, "Servo")
      real("loading.servo_feed_forward_crossings", "1", "0.25", 0, 1000,
           "time T over which the lateral servo averages each wall's own speed into its feed-forward, in p-wave "
           "crossings of the specimen h0 / sqrt(Ec / (rho density_scaling)) (at least 4 time steps); 0 = none "
           "(the proportional servo alone)"),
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
      {"walls.lateral", KeyType::text, "", "rigid", 0, 0,
       "lateral boundary during loading: rigid (four servo walls) or membranes (spheres confined by sigma_c; "
       "membranes.*); the preparation always uses the six walls",
       choice_names<LateralBoundary>()},
      // A stage-0 key: the preparation's walls press with the same stiffness.
      shaping({"walls.contact_stiffness", KeyType::text, "", "virtual_sphere", 0, 0,
               "stiffness of a grain's contact with a wall (linear law): virtual_sphere (the wall as a sphere of the "
               "grain's radius, Kn = Ec R, as in YADE) or flat (the Rb -> infinity limit, Kn = 2 Ec R, Ks, Kr and Kt "
               "doubled alike); in preparation and loading",
               choice_names<WallContactStiffness>()}),
      real("membranes.sphere_diameter_ratio", "1", "1.1", 0.2, 5, "membrane sphere diameter / d50 (the paper: 1.1)",
           true),
      real("membranes.spacing_ratio", "1", "1.0", 0.1, 5,
           "spacing of the triangular grid / d50; below the diameter ratio, so neighbours overlap", true),
      real("membranes.stiffness_ratio", "1", "0.01", 0, 1,
           "membrane contact modulus / material.contact_modulus_Pa (the paper: 0.01)", true),
      {"membranes.pressure_parts",
       KeyType::integer,
       "1",
       "8",
       1,
       100,
       "bands along the height, each receiving sigma_c x its current area (the paper: 8); at most one per row of "
       "membrane spheres",
       {}},
      {"membranes.links",
       KeyType::boolean,
       "1",
       "true",
       0,
       0,
       "bonded membrane: each row a closed ring of links (neighbours along it, and across each corner) with a latex "
       "membrane's hoop stiffness (E_m 1.4 MPa, t_m 0.3 mm; tension only) and a stiff spring on each link's deviation "
       "from the ring's mean strain; neighbours along a row and in adjacent rows resist an offset normal to the face; "
       "no axial load; false: free spheres",
       {}},
      {"membranes.link_contacts",
       KeyType::boolean,
       "1",
       "false",
       0,
       0,
       "bonded membranes only: the grains touch the ring links' capsules (each link's segment swept by the spheres' "
       "radius), so a stretched ring opens no gap; false: the membrane spheres only, as the paper",
       {}},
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
  });
  return schema;
}

namespace {
// The type's name in solver/schema.json (the Markdown table spells real_list out).
const char* key_type_name(KeyType t) {
  switch (t) {
    case KeyType::real:
      return "real";
    case KeyType::integer:
      return "integer";
    case KeyType::boolean:
      return "bool";
    case KeyType::text:
      return "text";
    case KeyType::real_list:
      break;
  }
  return "real_list";
}
}  // namespace

std::string scene_schema_markdown() {
  std::ostringstream o;
  o << "| key | type | unit | default | range | applies when | meaning |\n|---|---|---|---|---|---|---|\n";
  for (const auto& k : scene_schema()) {
    const char* type = k.type == KeyType::real_list ? "list of reals" : key_type_name(k.type);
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
      << (k.applies_when.empty() ? "always" : "`" + k.applies_when + "`") << " | " << k.meaning << " |\n";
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

  bool has(const std::string& path) const { return values_.count(path) > 0; }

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
      } else if (key == "<<") {
        // yaml-cpp reads a merge key as an ordinary key; the workflow's
        // reader (triaxdem.strict_yaml) merges it. Say which, not "unknown".
        fail_at(key_node, path,
                "a YAML merge key: scene files are read without merges (write the keys out; the workflow's "
                "config files may merge, and the scenes it composes have none)");
      } else {
        fail_at(key_node, path, "unknown key (see `triax schema` or solver/README.md)");
      }
    }
  }

  std::string file_;
  std::map<std::string, Value> values_;
};

// The member of TriaxialScene (or of its material) each key sets; a closed
// choice is its enum, read and written through the enum's name table.
using SceneMember =
    std::variant<std::uint64_t TriaxialScene::*, int TriaxialScene::*, double TriaxialScene::*, bool TriaxialScene::*,
                 std::string TriaxialScene::*, std::vector<double> TriaxialScene::*, LateralBoundary TriaxialScene::*,
                 LoadingControl TriaxialScene::*, VoidRatioMeasure TriaxialScene::*, double GrainMaterial::*,
                 ContactLawKind GrainMaterial::*, Twisting GrainMaterial::*, RollingLimitRadius GrainMaterial::*,
                 MomentForm GrainMaterial::*, WallContactStiffness GrainMaterial::*>;

// The field a member pointer names in a scene.
template <class T>
T& field(TriaxialScene& s, T TriaxialScene::*m) {
  return s.*m;
}
template <class T>
T& field(TriaxialScene& s, T GrainMaterial::*m) {
  return s.material.*m;
}
template <class T>
const T& field(const TriaxialScene& s, T TriaxialScene::*m) {
  return s.*m;
}
template <class T>
const T& field(const TriaxialScene& s, T GrainMaterial::*m) {
  return s.material.*m;
}

const std::map<std::string, SceneMember>& scene_members() {
  using S = TriaxialScene;
  using M = GrainMaterial;
  static const std::map<std::string, SceneMember> members = {
      {"seed", &S::seed},
      {"threads", &S::threads},
      {"material.contact_modulus_Pa", &M::contact_modulus_Pa},
      {"material.stiffness_ratio", &M::stiffness_ratio},
      {"material.friction_angle_deg", &M::friction_angle_deg},
      {"material.rolling_stiffness_coefficient", &M::rolling_stiffness_coefficient},
      {"material.rolling_limit_coefficient", &M::rolling_limit_coefficient},
      {"material.rolling_limit_radius", &M::rolling_limit_radius},
      {"material.moment_form", &M::moment_form},
      {"material.twisting", &M::twisting},
      {"material.twisting_stiffness_coefficient", &M::twisting_stiffness_coefficient},
      {"material.twisting_limit_coefficient", &M::twisting_limit_coefficient},
      {"material.density_kg_m3", &M::density_kg_m3},
      {"material.contact_law", &M::contact_law},
      {"material.poisson_ratio", &M::poisson_ratio},
      {"numerics.local_damping", &S::local_damping},
      {"numerics.time_step_safety_factor", &S::time_step_safety_factor},
      {"numerics.coordination_bound", &S::coordination_bound},
      {"numerics.collision_steps", &S::collision_steps},
      {"numerics.max_overlap_fraction", &S::max_overlap_fraction},
      {"numerics.time_step_s", &S::time_step_s},
      {"numerics.skin_fraction", &S::skin_fraction},
      {"numerics.energy", &S::track_energy},
      {"output.sphere_orientations", &S::track_sphere_orientation},
      {"specimen.grains", &S::grains},
      {"specimen.side_m", &S::side_m},
      {"specimen.d_min_m", &S::d_min_m},
      {"specimen.d_max_m", &S::d_max_m},
      {"specimen.grid_spacing_m", &S::grid_spacing_m},
      {"specimen.void_ratio", &S::void_ratio},
      {"preparation.friction_angle_deg", &S::preparation_friction_deg},
      {"preparation.friction_search", &S::preparation_friction_search},
      {"preparation.search_max_friction_deg", &S::preparation_search_max_deg},
      {"preparation.void_ratio_tolerance", &S::void_ratio_tolerance},
      {"preparation.void_ratio_measure", &S::void_ratio_measure},
      {"preparation.wall_speed_m_s", &S::preparation_wall_speed_m_s},
      {"preparation.servo_gain", &S::servo_gain},
      {"preparation.settle_kinetic_ratio", &S::settle_kinetic_ratio},
      {"preparation.settle_void_ratio_change", &S::settle_void_ratio_change},
      {"preparation.settle_window_crossings", &S::settle_window_crossings},
      {"preparation.local_damping", &S::preparation_damping},
      {"preparation.settle_stress_tolerance", &S::settle_stress_tolerance},
      {"preparation.max_time_s", &S::preparation_max_time_s},
      {"preparation.density_scaling", &S::preparation_density_scaling},
      {"test.confining_pressure_Pa", &S::confining_pressure_Pa},
      {"loading.speed_m_s", &S::loading_speed_m_s},
      {"loading.control", &S::loading_control},
      {"loading.strain_rate_per_s", &S::loading_strain_rate_per_s},
      {"loading.target_strain", &S::target_strain},
      {"loading.platen_ramp_strain", &S::platen_ramp_strain},
      {"loading.local_damping", &S::loading_damping},
      {"loading.lateral_max_speed_m_s", &S::lateral_max_speed_m_s},
      {"loading.servo_gain", &S::loading_servo_gain},
      {"loading.servo_feed_forward_crossings", &S::loading_servo_feed_forward_crossings},
      {"loading.time_step_safety_factor", &S::loading_time_step_safety_factor},
      {"loading.density_scaling", &S::loading_density_scaling},
      {"loading.unload_at_strain", &S::unload_at_strain},
      {"loading.unload_by_strain", &S::unload_by_strain},
      {"walls.top_bottom_friction_deg", &S::top_bottom_friction_deg},
      {"walls.lateral_friction_deg", &S::lateral_friction_deg},
      {"walls.lateral", &S::lateral_boundary},
      {"walls.contact_stiffness", &M::wall_contact_stiffness},
      {"membranes.sphere_diameter_ratio", &S::membrane_sphere_diameter_ratio},
      {"membranes.spacing_ratio", &S::membrane_spacing_ratio},
      {"membranes.stiffness_ratio", &S::membrane_stiffness_ratio},
      {"membranes.pressure_parts", &S::membrane_pressure_parts},
      {"membranes.links", &S::membrane_links},
      {"membranes.link_contacts", &S::membrane_link_contacts},
      {"output.interval_strain", &S::output_interval_strain},
      {"output.preparation_interval_s", &S::output_interval_preparation_s},
      {"output.snapshot_strains", &S::snapshot_strains},
      {"output.checkpoint_interval_s", &S::checkpoint_interval_s},
  };
  return members;
}

const SceneMember& member_of(const std::string& path) {
  const auto it = scene_members().find(path);
  if (it == scene_members().end()) throw std::logic_error("scene key '" + path + "' has no member of TriaxialScene");
  return it->second;
}

const KeySpec& key_spec(const std::string& path) {
  for (const auto& k : scene_schema())
    if (k.path == path) return k;
  throw std::logic_error("'" + path + "' is not a scene key");
}

// Key `path` of the file, or its schema default; a default that names
// another key is that key's value.
struct Resolver {
  const Reader& r;
  const KeySpec& spec(const std::string& path) const { return key_spec(path); }
  bool names_key(const KeySpec& k) const {
    for (const auto& other : scene_schema())
      if (other.path == k.default_value) return true;
    return false;
  }
  double number(const std::string& path) const {
    const KeySpec& k = spec(path);
    if (r.has(path)) return r.real(path, 0);
    return names_key(k) ? number(k.default_value) : std::stod(k.default_value);
  }
  bool flag(const std::string& path) const {
    const KeySpec& k = spec(path);
    return r.has(path) ? r.boolean(path, false) : k.default_value == "true";
  }
  std::string text(const std::string& path) const {
    const KeySpec& k = spec(path);
    return r.has(path) ? r.text(path, "") : k.default_value;
  }
  std::vector<double> list(const std::string& path) const {
    const KeySpec& k = spec(path);
    return r.has(path) ? r.list(path, {}) : YAML::Load(k.default_value).as<std::vector<double>>();
  }
};

// Where each document of a YAML stream starts; nothing else is kept.
struct DocumentStarts : YAML::EventHandler {
  std::vector<YAML::Mark> starts;
  void OnDocumentStart(const YAML::Mark& m) override { starts.push_back(m); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

// How deep the text nests (indentation levels, "- " entries, open brackets
// outside quotes and comments), and the line where it is deepest first
// exceeds `limit` (0 if never). A scene nests 3 deep (section, key, list);
// yaml-cpp refuses 500 levels as 'bad file', which names nothing.
constexpr int kMaxNesting = 64;
int line_nesting_beyond(const std::string& text, int limit) {
  std::vector<std::size_t> indents;
  int flow = 0, line = 1;
  std::size_t i = 0;
  while (i < text.size()) {
    std::size_t indent = 0;
    while (i + indent < text.size() && text[i + indent] == ' ') ++indent;
    i += indent;
    int block = 0;
    if (flow == 0 && i < text.size() && text[i] != '\n' && text[i] != '#') {
      while (!indents.empty() && indents.back() >= indent) indents.pop_back();
      indents.push_back(indent);
      block = static_cast<int>(indents.size());
      while (i + 1 < text.size() && text[i] == '-' && text[i + 1] == ' ') {  // "- - x": one level each
        ++block;
        i += 2;
        while (i < text.size() && text[i] == ' ') ++i;
      }
    }
    char quote = 0;
    for (; i < text.size() && text[i] != '\n'; ++i) {
      const char c = text[i];
      if (quote) {
        if (c == quote) quote = 0;
      } else if (c == '\'' || c == '"') {
        quote = c;
      } else if (c == '#') {
        while (i < text.size() && text[i] != '\n') ++i;
        break;
      } else if (c == '[' || c == '{') {
        if (block + ++flow > limit) return line;
      } else if ((c == ']' || c == '}') && flow > 0) {
        --flow;
      }
    }
    if (block + flow > limit) return line;
    ++i;
    ++line;
  }
  return 0;
}

// The one YAML document of a scene: an empty file (or one of comments only)
// and a second document are refused; `{}` is a scene of all defaults.
// The documents are counted by the event parser first, two at most: yaml-cpp
// 0.7's LoadAll never returns on a ',' outside a flow collection (the parser
// yields empty documents without moving on; found by fuzz_scene), so a
// document that starts where the previous one did is malformed.
YAML::Node load_document(const std::string& text, const std::string& file) {
  const auto where = [&](const YAML::Mark& m) { return file + ":" + std::to_string(m.line + 1); };
  if (const int line = line_nesting_beyond(text, kMaxNesting); line > 0)
    throw SceneError(file + ":" + std::to_string(line) + ": the YAML nests deeper than " + std::to_string(kMaxNesting) +
                     " levels (a scene nests 3: section, key, list)");
  DocumentStarts docs;
  YAML::Node root;
  try {
    std::istringstream in(text);
    YAML::Parser parser(in);
    while (docs.starts.size() < 2 && parser.HandleNextDocument(docs)) {
      const auto& s = docs.starts;
      if (s.size() == 2 && s[1].pos == s[0].pos)
        throw SceneError(where(s[0]) + ": malformed YAML: the parser cannot get past column " +
                         std::to_string(s[0].column + 1) + " (a ',' outside [ ] or { }?)");
    }
    if (docs.starts.size() > 1)
      throw SceneError(where(docs.starts[1]) + ": a second YAML document ('---'): a scene file holds one");
    if (!docs.starts.empty()) root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw SceneError(where(e.mark) + ": malformed YAML: " + clipped(e.msg));
  }
  if (docs.starts.empty() || root.IsNull())
    throw SceneError(file + ": the scene is empty (no keys; write {} for a scene of all defaults)");
  return root;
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
  const Resolver value{r};
  for (const KeySpec& k : scene_schema()) {
    const std::string& p = k.path;
    std::visit(
        [&](auto member) {
          auto& f = field(s, member);
          using T = std::remove_reference_t<decltype(f)>;
          if constexpr (std::is_same_v<T, bool>) {
            f = value.flag(p);
          } else if constexpr (std::is_same_v<T, std::string>) {
            f = value.text(p);
          } else if constexpr (std::is_same_v<T, std::vector<double>>) {
            f = value.list(p);
          } else if constexpr (std::is_enum_v<T>) {
            // The reader refused a word not among the key's choices, which
            // are this table's names; only a schema default can miss it.
            const std::string word = value.text(p);
            const std::optional<T> kind = choice_kind<T>(word);
            if (!kind) throw std::logic_error("scene key '" + p + "': default '" + word + "' is not in its table");
            f = *kind;
          } else {
            f = static_cast<T>(value.number(p));
          }
        },
        member_of(p));
  }

  // Relations between keys.
  if (const MaterialProblem p = material_problem(s.material)) r.fail(p.key, p.what);
  const std::string twisting = clipped(choice_name(s.material.twisting));
  if (s.material.twisting != Twisting::with_rolling && !s.material.has_rolling_resistance())
    r.fail("material.twisting",
           twisting + " splits the contact moment: it needs material.rolling_stiffness_coefficient > 0");
  for (const char* key : {"material.twisting_stiffness_coefficient", "material.twisting_limit_coefficient"})
    if (r.has(key) && s.material.twisting != Twisting::separate)
      r.fail(key, "is read only with material.twisting: separate (the scene has " + twisting + ")");
  if (s.material.twisting == Twisting::separate && !(s.material.twisting_stiffness_coefficient > 0)) {
    if (r.has("material.twisting_stiffness_coefficient"))
      r.fail("material.twisting_stiffness_coefficient",
             "must be > 0 with material.twisting: separate (no twist spring is material.twisting: off)");
    r.fail("material.twisting",
           "'separate' needs material.twisting_stiffness_coefficient > 0 (Kt = coefficient Ks Ra Rb)");
  }
  // An uncapped twist spring would keep its moment, and its energy, to the
  // moment its contact opens, and that energy would leave the ledger there.
  if (s.material.twisting == Twisting::separate && !(s.material.twisting_limit_coefficient > 0)) {
    if (r.has("material.twisting_limit_coefficient"))
      r.fail(
          "material.twisting_limit_coefficient",
          "must be > 0 with material.twisting: separate (the twist cap must vanish with Fn, as the rolling cap does)");
    r.fail("material.twisting",
           "'separate' needs material.twisting_limit_coefficient > 0 (|Mt| <= coefficient (Ra+Rb)/2 |Fn|)");
  }
  if (r.has("walls.contact_stiffness") && !contact_law_info(s.material.contact_law).wall_stiffness_choice)
    r.fail("walls.contact_stiffness",
           "is read with material.contact_law: " +
               contact_law_names([](const ContactLawInfo& l) { return l.wall_stiffness_choice; }) + " only (" +
               contact_law_info(s.material.contact_law).name + "'s wall is flat)");
  // Every other key given where it does not apply (key_conditions()).
  for (const KeyCondition& c : key_conditions()) {
    if (c.holds(s)) continue;
    for (const KeySpec& k : scene_schema())
      if (condition_covers(c, k.path) && r.has(k.path)) {
        std::string mode = scene_value_text(s, c.mode);
        if (key_spec(c.mode).type == KeyType::boolean) mode = mode == "1" ? "true" : "false";
        r.fail(k.path, std::string("applies only with ") + c.when + "; the scene has " + c.mode + ": " + mode +
                           " (remove the key)");
      }
  }
  if (s.d_max_m < s.d_min_m) r.fail("specimen.d_max_m", "must not be smaller than specimen.d_min_m");
  if (s.membrane_spacing_ratio >= s.membrane_sphere_diameter_ratio)
    r.fail("membranes.spacing_ratio", "must be below membranes.sphere_diameter_ratio (the spheres overlap)");
  if (s.lateral_boundary == LateralBoundary::membranes && !contact_law_info(s.material.contact_law).membranes)
    r.fail("walls.lateral", "membranes need material.contact_law: " +
                                contact_law_names([](const ContactLawInfo& l) { return l.membranes; }));
  const double spacing = s.grid_spacing_m > 0 ? s.grid_spacing_m : s.d_min_m + s.d_max_m;
  if (spacing < s.d_max_m) r.fail("specimen.grid_spacing_m", "must be at least specimen.d_max_m");
  if (s.side_m < 2 * s.d_max_m) r.fail("specimen.side_m", "must hold at least two of the largest grains");
  if (const std::string too_big = size_problem(s); !too_big.empty()) r.fail("specimen.side_m", too_big);
  if (const double e_grid = grid_void_ratio(s); s.void_ratio >= e_grid) {
    std::ostringstream m;
    m << s.void_ratio << " is out of reach: the grains are generated on a grid at e = " << e_grid
      << " (specimen.grid_spacing_m over the grains of specimen.d_min_m to d_max_m), the loosest the preparation can "
         "reach "
         "(its walls only close in)";
    r.fail("specimen.void_ratio", m.str());
  }
  if (expected_overlap_fraction(s.material.contact_modulus_Pa, s.confining_pressure_Pa) > s.max_overlap_fraction)
    r.fail("material.contact_modulus_Pa",
           overlap_cause(s.material.contact_modulus_Pa, s.confining_pressure_Pa, s.max_overlap_fraction));
  if (s.unload_at_strain > 0 && s.unload_by_strain >= s.unload_at_strain)
    r.fail("loading.unload_by_strain", "must be smaller than loading.unload_at_strain");
  if (s.unload_at_strain >= s.target_strain && s.unload_at_strain > 0)
    r.fail("loading.unload_at_strain", "must be below loading.target_strain");
  if (s.platen_ramp_strain > 0 && s.platen_ramp_strain >= s.target_strain)
    r.fail("loading.platen_ramp_strain", "must be below loading.target_strain");
  if (s.platen_ramp_strain > 0 && s.unload_at_strain > 0 && s.platen_ramp_strain >= s.unload_at_strain)
    r.fail("loading.platen_ramp_strain", "must be below loading.unload_at_strain (the ramp ends before the cycle)");
  return s;
}

std::string scene_value_text(const TriaxialScene& s, const std::string& path) {
  std::ostringstream o;
  o.precision(17);
  std::visit(
      [&](auto member) {
        const auto& f = field(s, member);
        using T = std::remove_cvref_t<decltype(f)>;
        if constexpr (std::is_same_v<T, std::vector<double>>) {
          o << "[";
          for (std::size_t i = 0; i < f.size(); ++i) o << (i ? ", " : "") << f[i];
          o << "]";
        } else if constexpr (std::is_enum_v<T>) {
          o << choice_name(f);  // the word the file has
        } else {
          o << f;
        }
      },
      member_of(path));
  return o.str();
}

const void* scene_member_address(const TriaxialScene& s, const std::string& path) {
  return std::visit([&](auto member) -> const void* { return &field(s, member); }, member_of(path));
}

namespace {
std::string json_string(const std::string& t) {
  std::string o = "\"";
  for (const char c : t) {
    if (c == '"' || c == '\\') {
      o += '\\';
      o += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char b[8];
      std::snprintf(b, sizeof b, "\\u%04x", c);
      o += b;
    } else {
      o += c;
    }
  }
  return o + "\"";
}
std::string json_number(double v) {
  char b[32];
  const auto r = std::to_chars(b, b + sizeof b, v);  // shortest text that reads back as v
  return std::string(b, r.ptr);
}
}  // namespace

std::string scene_schema_json() {
  std::ostringstream o;
  o << "[\n";
  const auto& schema = scene_schema();
  for (std::size_t i = 0; i < schema.size(); ++i) {
    const KeySpec& k = schema[i];
    const char* type = key_type_name(k.type);
    std::string choices;
    for (const auto& c : k.choices) choices += (choices.empty() ? "" : ", ") + json_string(c);
    o << "  {\"path\": " << json_string(k.path) << ", \"type\": \"" << type << "\", \"unit\": " << json_string(k.unit)
      << ", \"default\": " << json_string(k.default_value) << ", \"min\": " << json_number(k.min)
      << ", \"max\": " << json_number(k.max) << ", \"min_exclusive\": " << (k.min_exclusive ? "true" : "false")
      << ", \"choices\": [" << choices << "], \"shapes_specimen\": " << (k.shapes_specimen ? "true" : "false")
      << ", \"applies_when\": " << json_string(k.applies_when) << ", \"meaning\": " << json_string(k.meaning) << "}"
      << (i + 1 < schema.size() ? "," : "") << "\n";
  }
  o << "]\n";
  return o.str();
}

TriaxialScene load_scene(const std::string& path) {
  check_path_length(path, "the scene path");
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

std::string specimen_key(const TriaxialScene& s) {
  std::string out;
  for (const KeySpec& k : scene_schema())
    if (k.shapes_specimen) out += k.path + "=" + scene_value_text(s, k.path) + "\n";
  return out;
}

}  // namespace triax
