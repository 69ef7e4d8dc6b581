// Scene files: YAML in SI units, validated against one schema table that also
// generates the documentation (`triax schema`).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "../core/named_choice.hpp"
#include "../laws/contact_types.hpp"

namespace triax {

enum class KeyType { real, integer, boolean, text, real_list };

struct KeySpec {
  std::string path;  // dotted, e.g. "material.contact_modulus_Pa"
  KeyType type;
  std::string unit;
  std::string default_value;  // as written in YAML
  double min = 0, max = 0;    // allowed range for numbers (inclusive)
  std::string meaning;
  std::vector<std::string> choices;  // for text keys
  bool min_exclusive = false;
  bool shapes_specimen = false;  // shapes stage 0: part of specimen_key() (below)
  // When the key is read at all ("" always): from key_conditions() in
  // scene.cpp, the table parse_scene refuses a key by when it does not apply.
  std::string applies_when;
};

// The one source of the scene keys, their ranges and their defaults (a
// default may name another key: it takes that key's value).
const std::vector<KeySpec>& scene_schema();
std::string scene_schema_markdown();
// The table as JSON (`triax schema --json`, committed as solver/schema.json
// for the workflow's specimen id, python/triaxdem/specimen_key.py).
std::string scene_schema_json();

// The scene's own closed choices, each with its one name table (the
// material's are in laws/contact_types.hpp): the parse, the schema's choices
// and scene_value_text all read these.
// walls.lateral: four servo walls, or membranes confined by sigma_c (boundaries/membranes.hpp)
enum class LateralBoundary { rigid, membranes };
inline constexpr std::array<NamedChoice<LateralBoundary>, 2> kLateralBoundaries = {{
    {LateralBoundary::rigid, "rigid"},
    {LateralBoundary::membranes, "membranes"},
}};
constexpr const auto& choice_table(LateralBoundary) { return kLateralBoundaries; }
// loading.control: the height shortens at a constant speed, or at a constant true strain rate
enum class LoadingControl { platen_speed, strain_rate };
inline constexpr std::array<NamedChoice<LoadingControl>, 2> kLoadingControls = {{
    {LoadingControl::platen_speed, "platen_speed"},
    {LoadingControl::strain_rate, "strain_rate"},
}};
constexpr const auto& choice_table(LoadingControl) { return kLoadingControls; }
// preparation.void_ratio_measure: which e the target means (away from the walls, or the whole box)
enum class VoidRatioMeasure { interior, box };
inline constexpr std::array<NamedChoice<VoidRatioMeasure>, 2> kVoidRatioMeasures = {{
    {VoidRatioMeasure::interior, "interior"},
    {VoidRatioMeasure::box, "box"},
}};
constexpr const auto& choice_table(VoidRatioMeasure) { return kVoidRatioMeasures; }

// The triaxial test of the paper (spec section 2), every key resolved.
// parse_scene() sets every member from the file or the schema default; the
// members have no defaults of their own (a default-constructed scene is not
// a scene: use parse_scene("{}", name) for the defaults). GrainMaterial's own
// initialisers (laws/) are not the scene's defaults either.
struct TriaxialScene {
  std::string file{};       // path it was read from
  std::string yaml_text{};  // the file as written
  std::uint64_t seed{};
  int threads{};  // 0: OpenMP default
  GrainMaterial material;
  // numerics
  double local_damping{};
  double max_overlap_fraction{};
  double preparation_damping{};  // stage 0 only; defaults to local_damping
  double loading_damping{};      // stage 2 only; defaults to local_damping
  double time_step_safety_factor{};
  double coordination_bound{};
  double collision_steps{};
  double time_step_s{};
  double skin_fraction{};
  bool track_energy{};
  bool track_sphere_orientation{};  // output.sphere_orientations
  // specimen
  // A name into the shape library (bodies/cluster_shape.hpp), resolved by
  // grain_kinds() (preparation/): an open set that grows with the library, so
  // a string and not a closed choice (the schema lists today's names).
  std::string grains{};
  double side_m{};
  double d_min_m{}, d_max_m{};
  double grid_spacing_m{};  // 0: d_min + d_max
  double void_ratio{};      // target e0, sets the grain count
  // preparation
  double preparation_friction_deg{};
  bool preparation_friction_search{};   // find it so that e0 hits the target
  double preparation_search_max_deg{};  // upper end of the search bracket
  double void_ratio_tolerance{};
  VoidRatioMeasure void_ratio_measure{};
  double preparation_wall_speed_m_s{};
  double servo_gain{};
  double settle_kinetic_ratio{};
  double settle_void_ratio_change{};  // 0 = only the kinetic rule
  double settle_window_crossings{};
  double settle_stress_tolerance{};
  double preparation_max_time_s{};
  double preparation_density_scaling{};  // mass factor during stages 0 and 1
  // test
  double confining_pressure_Pa{};
  double loading_speed_m_s{};  // loading.control: platen_speed
  LoadingControl loading_control{};
  double loading_strain_rate_per_s{};        // loading.control: strain_rate (true strain rate)
  double loading_time_step_safety_factor{};  // 0: keep the preparation's step
  double loading_density_scaling{};          // mass factor during loading
  double target_strain{};
  double platen_ramp_strain{};     // 0: the platens start at full speed
  double lateral_max_speed_m_s{};  // 0: 2 x loading speed
  double loading_servo_gain{};
  double loading_servo_feed_forward_crossings{};  // 0: the proportional servo alone
  double unload_at_strain{};                      // 0: no unload-reload cycle
  double unload_by_strain{};
  double top_bottom_friction_deg{};
  double lateral_friction_deg{};
  LateralBoundary lateral_boundary{};       // walls.lateral
  double membrane_sphere_diameter_ratio{};  // x d50
  double membrane_spacing_ratio{};          // x d50
  double membrane_stiffness_ratio{};
  int membrane_pressure_parts{};
  bool membrane_links{};
  bool membrane_link_contacts{};  // grains touch the ring links' capsules (Membranes::set_link_contacts)
  // output
  double output_interval_strain{};
  double output_interval_preparation_s{};
  std::vector<double> snapshot_strains{};
  double checkpoint_interval_s{};  // wall-clock seconds between checkpoints
};

// Throws SceneError "FILE:LINE: key 'a.b': ..." on any problem.
TriaxialScene load_scene(const std::string& path);
TriaxialScene parse_scene(const std::string& yaml_text, const std::string& file_name);

// The value of key `path` in a resolved scene as specimen_key() writes it:
// reals with 17 significant digits, booleans 1 or 0, lists "[a, b]".
std::string scene_value_text(const TriaxialScene& scene, const std::string& path);
// The member of `scene` that key `path` sets (for the test that every key
// has a member of its own).
const void* scene_member_address(const TriaxialScene& scene, const std::string& path);

// The scene keys a prepared specimen depends on (every key of the schema
// that shapes_specimen), as "key=value" lines in schema order; two scenes may
// share a specimen when these agree.
std::string specimen_key(const TriaxialScene& scene);

}  // namespace triax
