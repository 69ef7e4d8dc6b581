// Scene files: YAML in SI units, validated against one schema table that also
// generates the documentation (`triax schema`).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "../laws/linear_contact_law.hpp"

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
};

const std::vector<KeySpec>& scene_schema();
std::string scene_schema_markdown();

// The triaxial test of the paper (spec section 2), every key resolved.
struct TriaxialScene {
  std::string file;       // path it was read from
  std::string yaml_text;  // the file as written
  std::uint64_t seed = 1;
  int threads = 0;  // 0: OpenMP default
  GrainMaterial material;
  // numerics
  double local_damping = 0.08;
  double max_overlap_fraction = 0.5;
  double preparation_damping = 0.08;  // stage 0 only; defaults to local_damping
  double loading_damping = 0.08;      // stage 2 only; defaults to local_damping
  double time_step_safety_factor = 0.3;
  double coordination_bound = 12;
  double time_step_s = 0;
  double skin_fraction = 0.5;
  bool track_energy = true;
  bool track_sphere_orientation = false;  // output.sphere_orientations
  // specimen
  std::string grains = "spheres";
  double side_m = 0.1;
  double d_min_m = 0.0025, d_max_m = 0.0075;
  double grid_spacing_m = 0;  // 0: d_min + d_max
  double void_ratio = 0.53;   // target e0, sets the grain count
  // preparation
  double preparation_friction_deg = 0;
  bool preparation_friction_search = true;  // find it so that e0 hits the target
  double preparation_search_max_deg = 89;   // upper end of the search bracket
  double void_ratio_tolerance = 0.005;
  std::string void_ratio_measure = "interior";  // or "box": which e the target means
  double preparation_wall_speed_m_s = 0.5;
  double servo_gain = 0.2;
  double settle_kinetic_ratio = 1e-4;
  double settle_void_ratio_change = 2e-4;  // 0 = only the kinetic rule
  double settle_window_crossings = 10;
  double settle_stress_tolerance = 0.01;
  double preparation_max_time_s = 10;
  double preparation_density_scaling = 1;  // mass factor during stages 0 and 1
  // test
  double confining_pressure_Pa = 2e5;
  double loading_speed_m_s = 0.01;
  double loading_time_step_safety_factor = 0;  // 0: keep the preparation's step
  double loading_density_scaling = 1;          // mass factor during loading
  double target_strain = 0.3;
  double lateral_max_speed_m_s = 0;  // 0: 2 x loading speed
  double loading_servo_gain = 0.5;
  double unload_at_strain = 0;  // 0: no unload-reload cycle
  double unload_by_strain = 0.001;
  double top_bottom_friction_deg = 0;
  double lateral_friction_deg = 0;
  // output
  double output_interval_strain = 0.001;
  double output_interval_preparation_s = 0.002;
  std::vector<double> snapshot_strains{0.0, 0.05, 0.10, 0.15, 0.20, 0.25, 0.30};
  double checkpoint_interval_s = 300;  // wall-clock seconds between checkpoints
};

// Throws SceneError "FILE:LINE: key 'a.b': ..." on any problem.
TriaxialScene load_scene(const std::string& path);
TriaxialScene parse_scene(const std::string& yaml_text, const std::string& file_name);

}  // namespace triax
