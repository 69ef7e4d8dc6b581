#include "result_file.hpp"

#include <cstdio>
#include <filesystem>
#include <sstream>
#include <type_traits>
#include <utility>

#include "hdf5_file.hpp"
#include "output_paths.hpp"
#include "state_validation.hpp"
#include "version.hpp"

namespace triax {

namespace {

template <class Write>
void write_atomically(const std::string& path, Write&& write) {
  const std::string tmp = path + ".tmp";
  claim_temporary(tmp);
  try {
    {
      h5::Handle f = h5::create_file(tmp);
      write(f.id());
    }
    check_replaceable(path);
    std::filesystem::rename(tmp, path);
  } catch (...) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    throw;
  }
}

// The membranes (loading with walls.lateral: membranes): /state/membranes.
void write_membrane_state(hid_t parent, const MembraneState& m) {
  h5::Handle g = h5::create_group(parent, "membranes");
  h5::write_attribute(g.id(), "radius_m", m.radius_m);
  h5::write_attribute(g.id(), "mass_kg", m.mass_kg);
  h5::write_attribute(g.id(), "contact_modulus_Pa", m.contact_modulus_Pa);
  h5::write_attribute(g.id(), "confining_pressure_Pa", m.confining_pressure_Pa);
  h5::write_attribute(g.id(), "pressure_parts", m.pressure_parts);
  h5::write_attribute(g.id(), "rows", m.rows);
  h5::write_attribute(g.id(), "seating", std::int64_t{m.seating ? 1 : 0});
  h5::write_attribute(g.id(), "pressure_fraction", m.pressure_fraction);
  h5::write_attribute(g.id(), "contact_depth_m", m.contact_depth_m);
  h5::write_vectors(g.id(), "position", m.position, "m");
  h5::write_vectors(g.id(), "velocity", m.velocity, "m/s");
  h5::write_vectors(g.id(), "force", m.force, "N");
  const auto ints = [](const std::vector<std::int32_t>& v) { return std::vector<std::int64_t>(v.begin(), v.end()); };
  h5::write_matrix(g.id(), "face", ints(m.face), 1);
  h5::write_matrix(g.id(), "part", ints(m.part), 1);
  h5::write_matrix(g.id(), "row", ints(m.row), 1);
  h5::write_matrix(g.id(), "column_end", ints(m.column_end), 1);
  h5::write_matrix(g.id(), "link_a", ints(m.link_a), 1);
  h5::write_matrix(g.id(), "link_b", ints(m.link_b), 1);
  h5::write_series(g.id(), "link_rest", m.link_rest_m, "m");
  h5::write_series(g.id(), "height_fraction", m.height_fraction, "1");
  // The rings' latex hoop law (Membranes::ring_tensions).
  h5::write_attribute(g.id(), "latex_modulus_Pa", m.latex_modulus_Pa);
  h5::write_attribute(g.id(), "latex_thickness_m", m.latex_thickness_m);
  h5::write_attribute(g.id(), "ring_band_m", m.ring_band_m);
  h5::write_attribute(g.id(), "released_energy_J", m.released_energy_J);
  h5::write_series(g.id(), "hoop_reference", m.hoop_reference_m, "m");
}

MembraneState read_membrane_state(hid_t parent) {
  h5::Handle g = h5::open_group(parent, "membranes");
  MembraneState m;
  m.placed = true;
  m.radius_m = h5::read_double_attribute(g.id(), "radius_m");
  m.mass_kg = h5::read_double_attribute(g.id(), "mass_kg");
  m.contact_modulus_Pa = h5::read_double_attribute(g.id(), "contact_modulus_Pa");
  m.confining_pressure_Pa = h5::read_double_attribute(g.id(), "confining_pressure_Pa");
  m.pressure_parts = h5::read_int_attribute(g.id(), "pressure_parts");
  m.rows = h5::read_int_attribute(g.id(), "rows");
  m.position = h5::read_vectors(g.id(), "position");
  m.velocity = h5::read_vectors(g.id(), "velocity");
  m.force = h5::read_vectors(g.id(), "force");
  const auto ints = [&](const char* name) {
    const auto v = h5::read_ints(g.id(), name);
    return std::vector<std::int32_t>(v.begin(), v.end());
  };
  m.face = ints("face");
  m.part = ints("part");
  m.row = ints("row");
  m.column_end = ints("column_end");
  m.link_a = ints("link_a");
  m.link_b = ints("link_b");
  m.link_rest_m = h5::read_doubles(g.id(), "link_rest");
  // Older state files (clamped membranes) have neither: seated, and the
  // fractions from the heights (Membranes::restore).
  if (H5Aexists(g.id(), "seating") > 0) m.seating = h5::read_int_attribute(g.id(), "seating") != 0;
  if (H5Aexists(g.id(), "pressure_fraction") > 0)
    m.pressure_fraction = h5::read_double_attribute(g.id(), "pressure_fraction");
  if (H5Aexists(g.id(), "contact_depth_m") > 0)
    m.contact_depth_m = h5::read_double_attribute(g.id(), "contact_depth_m");
  if (h5::exists(g.id(), "height_fraction")) m.height_fraction = h5::read_doubles(g.id(), "height_fraction");
  // Written before the latex hoop law: its defaults (Membranes::restore).
  if (H5Aexists(g.id(), "latex_modulus_Pa") > 0) {
    m.latex_modulus_Pa = h5::read_double_attribute(g.id(), "latex_modulus_Pa");
    m.latex_thickness_m = h5::read_double_attribute(g.id(), "latex_thickness_m");
    m.ring_band_m = h5::read_double_attribute(g.id(), "ring_band_m");
    m.released_energy_J = h5::read_double_attribute(g.id(), "released_energy_J");
  }
  if (h5::exists(g.id(), "hoop_reference")) m.hoop_reference_m = h5::read_doubles(g.id(), "hoop_reference");
  const std::size_t n = m.position.size();
  if (m.velocity.size() != n || m.force.size() != n || m.face.size() != n || m.part.size() != n || m.row.size() != n ||
      m.column_end.size() != n || m.link_a.size() != m.link_b.size() || m.link_rest_m.size() != m.link_a.size() ||
      (!m.height_fraction.empty() && m.height_fraction.size() != n) ||
      (!m.hoop_reference_m.empty() && m.hoop_reference_m.size() != static_cast<std::size_t>(m.rows)) ||
      m.pressure_parts < 1 || m.rows < 2 || !(m.mass_kg > 0))
    throw SceneError("/state/membranes: the arrays do not match (damaged state file)");
  for (std::size_t i = 0; i < n; ++i)
    if (m.face[i] < 0 || m.face[i] > 3 || m.part[i] < 0 || m.part[i] >= m.pressure_parts || m.row[i] < 0 ||
        m.row[i] >= m.rows)
      throw SceneError("/state/membranes: sphere " + std::to_string(i) + " has a face, part or row out of range");
  for (std::size_t l = 0; l < m.link_a.size(); ++l)
    if (m.link_a[l] < 0 || m.link_b[l] < 0 || static_cast<std::size_t>(m.link_a[l]) >= n ||
        static_cast<std::size_t>(m.link_b[l]) >= n)
      throw SceneError("/state/membranes: link " + std::to_string(l) + " names a sphere out of range");
  return m;
}

void write_snapshot(hid_t parent, const std::string& name, const Snapshot& s) {
  h5::Handle g = h5::create_group(parent, name);
  h5::write_attribute(g.id(), "eps1", s.eps1);
  h5::write_attribute(g.id(), "time", s.time);
  h5::write_attribute(g.id(), "step", s.step);
  h5::write_attribute(g.id(), "box_min", std::vector<double>{s.box_min[0], s.box_min[1], s.box_min[2]});
  h5::write_attribute(g.id(), "box_max", std::vector<double>{s.box_max[0], s.box_max[1], s.box_max[2]});
  h5::write_vectors(g.id(), "position", s.position, "m");
  h5::write_series(g.id(), "radius", s.radius, "m");
  h5::write_vectors(g.id(), "velocity", s.velocity, "m/s");
  h5::write_vectors(g.id(), "angular_velocity", s.angular_velocity, "rad/s");
  h5::write_quaternions(g.id(), "orientation", s.orientation);
  if (!s.cluster.empty()) h5::write_matrix(g.id(), "cluster", s.cluster, 1);
  if (!s.membrane_position.empty()) {  // figure 28 draws them (figures/sm_panels.py)
    h5::write_vectors(g.id(), "membrane_nodes", s.membrane_position, "m");
    h5::write_matrix(g.id(), "membrane_side", s.membrane_side, 1);
    h5::write_matrix(g.id(), "membrane_faces", s.membrane_faces, 3);
    h5::write_attribute(g.id(), "membrane_radius", s.membrane_radius);
  }
  h5::write_matrix(g.id(), "contact_bodies", s.contact_bodies, 2);
  h5::write_vectors(g.id(), "contact_normal_force", s.contact_normal_force, "N");
  h5::write_vectors(g.id(), "contact_shear_force", s.contact_shear_force, "N");
  h5::write_vectors(g.id(), "contact_point", s.contact_point, "m");
  if (!s.displacement_fluctuation.empty()) {
    h5::write_vectors(g.id(), "displacement_fluctuation", s.displacement_fluctuation, "m");
    h5::write_attribute(g.id(), "fluctuation_steps", static_cast<std::int64_t>(s.fluctuation_steps));
    h5::describe(g.id(), "displacement_fluctuation",
                 "displacement over the next fluctuation_steps steps minus the affine displacement of the box's "
                 "homogeneous strain (paper fig. 8)");
  }
  for (const auto& [name, text] : {
           std::pair{"position", "sphere centres (cluster members for clusters)"},
           {"radius", "sphere radii"},
           {"velocity", "sphere velocities"},
           {"angular_velocity", "sphere angular velocities"},
           {"orientation", "unit quaternion w, x, y, z, body to global"},
           {"contact_bodies",
            "the two bodies of each touching contact; body -1-w is wall w (x_min, x_max, y_min, "
            "y_max, z_min, z_max); grain pairs first, then wall contacts"},
           {"contact_normal_force", "normal force of each contact on its second body"},
           {"contact_shear_force", "shear force of each contact on its second body"},
           {"contact_point", "contact point of each contact"},
       })
    h5::describe(g.id(), name, text);
  if (!s.cluster.empty()) h5::describe(g.id(), "cluster", "the cluster (grain) each sphere belongs to");
}

Snapshot read_snapshot(hid_t parent, const std::string& name) {
  h5::Handle g = h5::open_group(parent, name);
  Snapshot s;
  s.eps1 = h5::read_double_attribute(g.id(), "eps1");
  s.time = h5::read_double_attribute(g.id(), "time");
  s.step = h5::read_int_attribute(g.id(), "step");
  s.position = h5::read_vectors(g.id(), "position");
  s.radius = h5::read_doubles(g.id(), "radius");
  s.velocity = h5::read_vectors(g.id(), "velocity");
  s.angular_velocity = h5::read_vectors(g.id(), "angular_velocity");
  s.orientation = h5::read_quaternions(g.id(), "orientation");
  if (h5::exists(g.id(), "cluster")) s.cluster = h5::read_ints(g.id(), "cluster");
  if (h5::exists(g.id(), "membrane_nodes")) {
    s.membrane_position = h5::read_vectors(g.id(), "membrane_nodes");
    s.membrane_side = h5::read_ints(g.id(), "membrane_side");
    s.membrane_faces = h5::read_ints(g.id(), "membrane_faces");
    s.membrane_radius = h5::read_double_attribute(g.id(), "membrane_radius");
  }
  s.contact_bodies = h5::read_ints(g.id(), "contact_bodies");
  s.contact_normal_force = h5::read_vectors(g.id(), "contact_normal_force");
  s.contact_shear_force = h5::read_vectors(g.id(), "contact_shear_force");
  s.contact_point = h5::read_vectors(g.id(), "contact_point");
  if (h5::exists(g.id(), "displacement_fluctuation")) {
    s.displacement_fluctuation = h5::read_vectors(g.id(), "displacement_fluctuation");
    s.fluctuation_steps = static_cast<int>(h5::read_int_attribute(g.id(), "fluctuation_steps"));
  }
  const auto lo = h5::read_doubles_attribute(g.id(), "box_min"), hi = h5::read_doubles_attribute(g.id(), "box_max");
  s.box_min = Vec3(lo[0], lo[1], lo[2]);
  s.box_max = Vec3(hi[0], hi[1], hi[2]);
  return s;
}

void write_series_group(hid_t file, const SeriesRecorder& series) {
  h5::Handle g = h5::create_group(file, "series");
  for (const auto& c : series.columns()) {
    if (c.integer)
      h5::write_int_series(g.id(), c.name, std::vector<std::int64_t>(c.values.begin(), c.values.end()), c.unit);
    else
      h5::write_series(g.id(), c.name, c.values, c.unit);
    if (!c.description.empty()) h5::describe(g.id(), c.name, c.description);
  }
}

}  // namespace

std::string specimen_key(const TriaxialScene& s) {
  std::string out;
  for (const KeySpec& k : scene_schema())
    if (k.shapes_specimen) out += k.path + "=" + scene_value_text(s, k.path) + "\n";
  return out;
}

void check_scene_storable(const TriaxialScene& scene) {
  if (!h5::string_attribute_round_trips(scene.yaml_text))
    throw SceneError(scene.file + ": the scene's text (" + std::to_string(scene.yaml_text.size()) +
                     " bytes) cannot be stored whole in the attribute scene_yaml of the result");
}

void write_result_file(const std::string& path, const TriaxialDriver& test, const RunInfo& info) {
  write_atomically(path, [&](hid_t f) {
    const Simulation& sim = test.simulation();
    h5::write_attribute(f, "solver_version", std::string(kVersion));
    h5::write_attribute(f, "git_commit", std::string(kGitCommit));
    h5::write_attribute(f, "scene_yaml", test.scene().yaml_text);
    h5::write_attribute(f, "scene_file", test.scene().file);
    h5::write_attribute(f, "command", info.command);
    h5::write_attribute(f, "test", std::string("triaxial"));
    h5::write_attribute(f, "seed", static_cast<std::int64_t>(test.scene().seed));
    h5::write_attribute(f, "threads", static_cast<std::int64_t>(info.threads));
    h5::write_attribute(f, "wall_time_s", info.wall_time_s);
    if (!info.scene_changes.empty()) h5::write_attribute(f, "scene_changes", info.scene_changes);
    h5::write_attribute(f, "steps", sim.step_count());
    // Of `steps`: stages 0 and 1 (of the last search trial: each trial counts
    // from zero), and the loading.
    h5::write_attribute(f, "preparation_steps", test.loading_start_step());
    h5::write_attribute(f, "loading_steps", sim.step_count() - test.loading_start_step());
    h5::write_attribute(f, "time_step_s", sim.time_step());
    h5::write_attribute(f, "status", std::string("complete"));
    h5::write_attribute(f, "grain_count", static_cast<std::int64_t>(sim.grain_count()));
    h5::write_attribute(f, "sphere_count", static_cast<std::int64_t>(sim.spheres.size()));
    h5::write_attribute(f, "void_ratio_prepared", test.prepared_void_ratio());
    h5::write_attribute(f, "void_ratio_interior_prepared", test.prepared_void_ratio_interior());
    h5::write_attribute(f, "void_ratio_loading_start", test.loading_start_void_ratio());
    h5::write_attribute(f, "preparation_friction_deg", test.preparation_friction_deg());
    h5::write_attribute(f, "preparation_search_friction_deg", test.search_log().friction_deg);
    h5::write_attribute(f, "preparation_search_void_ratio", test.search_log().void_ratio);
    // the trials' steps (-1: unknown); the run's `steps` holds only the chosen trial's
    h5::write_attribute(f, "preparation_search_steps", test.search_log().steps);
    h5::write_attribute(f, "loading_start_row", test.loading_start_row());
    h5::write_attribute(f, "inertial_number", test.inertial_number());
    h5::write_attribute(f, "energy_tracked", static_cast<std::int64_t>(test.scene().track_energy));
    if (!info.quasi_static_warning.empty()) h5::write_attribute(f, "quasi_static_warning", info.quasi_static_warning);
    write_series_group(f, test.series());
    h5::Handle snaps = h5::create_group(f, "snapshots");
    for (std::size_t k = 0; k < test.snapshots().size(); ++k)
      write_snapshot(snaps.id(), std::to_string(k), test.snapshots()[k]);
  });
}

void write_state_file(const std::string& path, const TriaxialDriver& test, const std::string& kind, double wall_time_s,
                      const std::string& scene_changes) {
  write_atomically(path, [&](hid_t f) {
    const SimulationState st = test.simulation().save_state();
    DriverState d = test.driver_state();
    h5::write_attribute(f, "kind", kind);
    h5::write_attribute(f, "wall_time_s", wall_time_s);
    if (!scene_changes.empty()) h5::write_attribute(f, "scene_changes", scene_changes);
    h5::write_attribute(f, "solver_version", std::string(kVersion));
    h5::write_attribute(f, "scene_yaml", test.scene().yaml_text);
    h5::write_attribute(f, "specimen_key", specimen_key(test.scene()));
    h5::Handle g = h5::create_group(f, "state");
    h5::write_vectors(g.id(), "position", st.position, "m");
    h5::write_vectors(g.id(), "velocity", st.velocity, "m/s");
    h5::write_vectors(g.id(), "angular_velocity", st.angular_velocity, "rad/s");
    h5::write_vectors(g.id(), "force", st.force, "N");
    h5::write_vectors(g.id(), "torque", st.torque, "N m");
    h5::write_quaternions(g.id(), "orientation", st.orientation);
    h5::write_series(g.id(), "radius", st.radius, "m");
    // clusters: shape and diameter rebuild the properties, then the state
    h5::write_matrix(g.id(), "owner", std::vector<std::int64_t>(st.owner.begin(), st.owner.end()), 1);
    h5::write_matrix(g.id(), "cluster_shape",
                     std::vector<std::int64_t>(st.cluster_shape.begin(), st.cluster_shape.end()), 1);
    h5::write_series(g.id(), "cluster_diameter", st.cluster_diameter, "m");
    h5::write_vectors(g.id(), "cluster_position", st.cluster_position, "m");
    h5::write_vectors(g.id(), "cluster_velocity", st.cluster_velocity, "m/s");
    h5::write_vectors(g.id(), "cluster_angular_momentum", st.cluster_angular_momentum, "kg m^2/s");
    h5::write_vectors(g.id(), "cluster_force", st.cluster_force, "N");
    h5::write_vectors(g.id(), "cluster_torque", st.cluster_torque, "N m");
    h5::write_quaternions(g.id(), "cluster_orientation", st.cluster_orientation);
    // contacts
    std::vector<std::int64_t> ab, flags;
    std::vector<Vec3> fs, mo, nn;
    std::vector<double> fn;
    for (std::size_t p = 0; p < st.pairs.size(); ++p) {
      if (!st.pairs.active[p]) continue;  // inactive candidates carry no history
      ab.push_back(st.pairs.a[p]);
      ab.push_back(st.pairs.b[p]);
      fs.push_back(st.pairs.history[p].shear_force);
      mo.push_back(st.pairs.history[p].moment);
      nn.push_back(st.pairs.history[p].normal);
      fn.push_back(st.pairs.history[p].normal_force);
    }
    h5::write_matrix(g.id(), "pair_bodies", ab, 2);
    h5::write_vectors(g.id(), "pair_shear_force", fs, "N");
    h5::write_vectors(g.id(), "pair_moment", mo, "N m");
    h5::write_vectors(g.id(), "pair_normal", nn, "1");
    h5::write_series(g.id(), "pair_normal_force", fn, "N");
    ab.clear();
    fs.clear();
    nn.clear();
    fn.clear();
    for (std::size_t q = 0; q < st.wall_contacts.size(); ++q) {
      if (!st.wall_contacts.active[q]) continue;
      ab.push_back(st.wall_contacts.sphere[q]);
      ab.push_back(st.wall_contacts.wall[q]);
      fs.push_back(st.wall_contacts.history[q].shear_force);
      nn.push_back(st.wall_contacts.history[q].normal);
      fn.push_back(st.wall_contacts.history[q].normal_force);
    }
    h5::write_matrix(g.id(), "wall_contact_bodies", ab, 2);
    h5::write_vectors(g.id(), "wall_contact_shear_force", fs, "N");
    h5::write_vectors(g.id(), "wall_contact_normal", nn, "1");
    h5::write_series(g.id(), "wall_contact_normal_force", fn, "N");
    // walls: position, velocity, previous velocity, control, target, friction
    std::vector<double> walls;
    for (const Wall& w : st.walls)
      walls.insert(walls.end(),
                   {w.position_m, w.velocity_m_s, w.previous_velocity_m_s,
                    static_cast<double>(static_cast<int>(w.control)), w.target_stress_Pa, w.friction_angle_deg});
    h5::write_matrix(g.id(), "walls", walls, 6, "");
    // the stress servo's feed-forward speed of each wall (a dataset of its
    // own: files written before it have none, and read as zeros)
    std::vector<double> feed_forward;
    for (const Wall& w : st.walls) feed_forward.push_back(w.servo_feed_forward_m_s);
    h5::write_series(g.id(), "wall_servo_feed_forward", feed_forward, "m/s");
    h5::write_attribute(g.id(), "ledger",
                        std::vector<double>{st.ledger.boundary_work, st.ledger.plastic_slide, st.ledger.plastic_roll,
                                            st.ledger.damping});
    h5::write_attribute(g.id(), "time", st.time);
    h5::write_attribute(g.id(), "time_step", st.time_step);
    h5::write_attribute(g.id(), "friction_angle_deg", st.friction_angle_deg);
    h5::write_attribute(g.id(), "energy_supplied_floor", st.energy_supplied_floor);
    h5::write_attribute(g.id(), "step", st.step);
    if (st.membranes.placed) write_membrane_state(g.id(), st.membranes);
    // driver
    h5::Handle dg = h5::create_group(f, "driver");
    DriverState::fields(d.scalars, [&](const char* name, auto& value) { h5::write_attribute(dg.id(), name, value); });
    h5::write_attribute(dg.id(), "search_friction_deg", d.search.friction_deg);
    h5::write_attribute(dg.id(), "search_void_ratio", d.search.void_ratio);
    h5::write_attribute(dg.id(), "search_steps", d.search.steps);
    write_series_group(f, test.series());
    h5::Handle snaps = h5::create_group(f, "snapshots");
    for (std::size_t k = 0; k < test.snapshots().size(); ++k)
      write_snapshot(snaps.id(), std::to_string(k), test.snapshots()[k]);
  });
}

void write_contact_law_file(const std::string& path, const ContactLawCurves& c, const GrainMaterial& m) {
  write_atomically(path, [&](hid_t f) {
    h5::write_attribute(f, "kind", std::string("contact_law"));
    h5::write_attribute(f, "solver_version", std::string(kVersion));
    h5::write_attribute(f, "radius_m", c.radius_m);
    h5::write_attribute(f, "contact_modulus_Pa", m.contact_modulus_Pa);
    h5::write_attribute(f, "normal_stiffness_N_m", c.stiffness.normal);
    h5::write_attribute(f, "shear_stiffness_N_m", c.stiffness.shear);
    h5::write_attribute(f, "rolling_stiffness_Nm_rad", c.stiffness.rolling);
    h5::write_attribute(f, "tan_friction", c.tan_friction);
    h5::write_attribute(f, "rolling_lever_m", c.rolling_lever_m);
    h5::write_attribute(f, "overlap_of_shear_paths_m", c.normal_overlap_for_shear_m);
    h5::Handle n = h5::create_group(f, "normal");
    h5::write_series(n.id(), "overlap", c.normal_overlap_m, "m");
    h5::write_series(n.id(), "force", c.normal_force_N, "N");
    h5::Handle t = h5::create_group(f, "tangential");
    h5::write_series(t.id(), "displacement", c.tangential_displacement_m, "m");
    h5::write_series(t.id(), "force", c.tangential_force_N, "N");
    h5::Handle r = h5::create_group(f, "rolling");
    h5::write_series(r.id(), "rotation", c.rolling_rotation_rad, "rad");
    h5::write_series(r.id(), "moment", c.rolling_moment_Nm, "N m");
  });
}

void write_shape_library_file(const std::string& path, const ShapeLibrary& lib) {
  write_atomically(path, [&](hid_t f) {
    h5::write_attribute(f, "kind", std::string("shape_library"));
    h5::write_attribute(f, "solver_version", std::string(kVersion));
    h5::Handle shapes = h5::create_group(f, "shapes");
    for (const ClusterShape& s : lib.shapes()) {
      h5::Handle g = h5::create_group(shapes.id(), s.name);
      std::vector<Vec3> centre;
      std::vector<double> radius;
      for (const MemberSphere& m : s.members) {
        centre.push_back(s.mass().principal_axes.transpose() * (m.centre - s.mass().centre_of_mass));
        radius.push_back(m.radius);
      }
      h5::write_vectors(g.id(), "centre", centre, "grain diameters");
      h5::write_series(g.id(), "radius", radius, "grain diameters");
      h5::write_attribute(g.id(), "description", s.description);
      h5::write_attribute(g.id(), "volume", s.mass().volume);
      h5::write_attribute(g.id(), "indexes_a_c1_c2",
                          std::vector<double>{s.indexes().a, s.indexes().c1, s.indexes().c2});
      h5::write_attribute(g.id(), "table_i_a_c1_c2", std::vector<double>{s.target_a, s.target_c1, s.target_c2});
    }
    h5::Handle mixtures = h5::create_group(f, "mixtures");
    for (const ShapeMixture& m : lib.mixtures()) {
      h5::Handle g = h5::create_group(mixtures.id(), m.name);
      std::string names;
      for (const std::string& n : m.shapes) names += (names.empty() ? "" : ",") + n;
      h5::write_attribute(g.id(), "shapes", names);
      const ShapeIndexes x = lib.mixture_indexes(m);
      h5::write_attribute(g.id(), "indexes_a_c1_c2", std::vector<double>{x.a, x.c1, x.c2});
      h5::write_attribute(g.id(), "table_i_a_c1_c2", std::vector<double>{m.target_a, m.target_c1, m.target_c2});
    }
  });
}

namespace {
// State files from before the wall time was kept have none: 0.
double wall_time_attribute(hid_t f) {
  return H5Aexists(f, "wall_time_s") > 0 ? h5::read_double_attribute(f, "wall_time_s") : 0.0;
}
}  // namespace

double read_state_wall_time(const std::string& path) {
  h5::Handle f = h5::open_file(path);
  return wall_time_attribute(f.id());
}

std::string read_state_scene_changes(const std::string& path) {
  h5::Handle f = h5::open_file(path);
  return H5Aexists(f.id(), "scene_changes") > 0 ? h5::read_string_attribute(f.id(), "scene_changes") : "";
}

LoadedState read_state_file(const std::string& path) {
  validate_state_file(path);  // shapes, indices and values checked before any is used
  LoadedState out;
  h5::Handle f = h5::open_file(path);
  out.kind = h5::read_string_attribute(f.id(), "kind");
  out.scene_yaml = h5::read_string_attribute(f.id(), "scene_yaml");
  out.specimen_key = h5::read_string_attribute(f.id(), "specimen_key");
  out.wall_time_s = wall_time_attribute(f.id());
  if (H5Aexists(f.id(), "scene_changes") > 0) out.scene_changes = h5::read_string_attribute(f.id(), "scene_changes");
  h5::Handle g = h5::open_group(f.id(), "state");
  SimulationState& st = out.simulation;
  st.position = h5::read_vectors(g.id(), "position");
  st.velocity = h5::read_vectors(g.id(), "velocity");
  st.angular_velocity = h5::read_vectors(g.id(), "angular_velocity");
  st.force = h5::read_vectors(g.id(), "force");
  st.torque = h5::read_vectors(g.id(), "torque");
  st.orientation = h5::read_quaternions(g.id(), "orientation");
  st.radius = h5::read_doubles(g.id(), "radius");
  if (h5::exists(g.id(), "owner")) {  // state files before clusters have none: all free spheres
    const auto owner = h5::read_ints(g.id(), "owner");
    st.owner.assign(owner.begin(), owner.end());
    const auto shape = h5::read_ints(g.id(), "cluster_shape");
    st.cluster_shape.assign(shape.begin(), shape.end());
    st.cluster_diameter = h5::read_doubles(g.id(), "cluster_diameter");
    st.cluster_position = h5::read_vectors(g.id(), "cluster_position");
    st.cluster_velocity = h5::read_vectors(g.id(), "cluster_velocity");
    st.cluster_angular_momentum = h5::read_vectors(g.id(), "cluster_angular_momentum");
    st.cluster_force = h5::read_vectors(g.id(), "cluster_force");
    st.cluster_torque = h5::read_vectors(g.id(), "cluster_torque");
    st.cluster_orientation = h5::read_quaternions(g.id(), "cluster_orientation");
  }
  {
    const auto ab = h5::read_ints(g.id(), "pair_bodies");
    const auto fs = h5::read_vectors(g.id(), "pair_shear_force");
    const auto mo = h5::read_vectors(g.id(), "pair_moment");
    const auto nn = h5::read_vectors(g.id(), "pair_normal");
    const auto fn = h5::read_doubles(g.id(), "pair_normal_force");
    st.pairs.resize(fn.size());
    for (std::size_t p = 0; p < fn.size(); ++p) {
      st.pairs.a[p] = static_cast<BodyId>(ab[2 * p]);
      st.pairs.b[p] = static_cast<BodyId>(ab[2 * p + 1]);
      st.pairs.history[p] = ContactHistory{fs[p], mo[p], nn[p], fn[p]};
      st.pairs.active[p] = 1;
    }
  }
  {
    const auto ab = h5::read_ints(g.id(), "wall_contact_bodies");
    const auto fs = h5::read_vectors(g.id(), "wall_contact_shear_force");
    const auto nn = h5::read_vectors(g.id(), "wall_contact_normal");
    const auto fn = h5::read_doubles(g.id(), "wall_contact_normal_force");
    st.wall_contacts.resize(fn.size());
    for (std::size_t q = 0; q < fn.size(); ++q) {
      st.wall_contacts.sphere[q] = static_cast<BodyId>(ab[2 * q]);
      st.wall_contacts.wall[q] = static_cast<std::int8_t>(ab[2 * q + 1]);
      st.wall_contacts.history[q] = ContactHistory{fs[q], Vec3::Zero(), nn[q], fn[q]};
      st.wall_contacts.active[q] = 1;
    }
  }
  const auto walls = h5::read_doubles(g.id(), "walls");
  for (int w = 0; w < kWallCount; ++w) {
    Wall& x = st.walls[w];
    x.position_m = walls[6 * w];
    x.velocity_m_s = walls[6 * w + 1];
    x.previous_velocity_m_s = walls[6 * w + 2];
    x.control = static_cast<WallControl>(static_cast<int>(walls[6 * w + 3]));
    x.target_stress_Pa = walls[6 * w + 4];
    x.friction_angle_deg = walls[6 * w + 5];
  }
  if (h5::exists(g.id(), "wall_servo_feed_forward")) {
    const auto feed_forward = h5::read_doubles(g.id(), "wall_servo_feed_forward");
    for (int w = 0; w < kWallCount; ++w) st.walls[w].servo_feed_forward_m_s = feed_forward.at(w);
  }
  {
    const auto l = h5::read_doubles_attribute(g.id(), "ledger");
    st.ledger = EnergyLedger{l.at(0), l.at(1), l.at(2), l.at(3)};
  }
  st.time = h5::read_double_attribute(g.id(), "time");
  st.time_step = h5::read_double_attribute(g.id(), "time_step");
  st.friction_angle_deg = h5::read_double_attribute(g.id(), "friction_angle_deg");
  st.energy_supplied_floor = h5::read_double_attribute(g.id(), "energy_supplied_floor");
  st.step = h5::read_int_attribute(g.id(), "step");
  if (h5::exists(g.id(), "membranes")) st.membranes = read_membrane_state(g.id());
  {
    h5::Handle dg = h5::open_group(f.id(), "driver");
    DriverState& d = out.driver;
    // validate_state_file has checked that every attribute is there.
    DriverState::fields(d.scalars, [&](const char* name, auto& value) {
      if constexpr (std::is_same_v<std::remove_reference_t<decltype(value)>, double>)
        value = h5::read_double_attribute(dg.id(), name);
      else
        value = h5::read_int_attribute(dg.id(), name);
    });

    d.search.friction_deg = h5::read_doubles_attribute(dg.id(), "search_friction_deg");
    d.search.void_ratio = h5::read_doubles_attribute(dg.id(), "search_void_ratio");
    // state files of older builds have no steps: unknown
    d.search.steps = H5Aexists(dg.id(), "search_steps") > 0 ? h5::read_doubles_attribute(dg.id(), "search_steps")
                                                            : std::vector<double>(d.search.friction_deg.size(), -1.0);
  }
  {
    h5::Handle sg = h5::open_group(f.id(), "series");
    hsize_t n = 0;
    H5Gget_num_objs(sg.id(), &n);
    // Columns are re-read in the solver's declaration order by the caller's
    // recorder: read every dataset by name.
    for (hsize_t i = 0; i < n; ++i) {
      char name[256];
      H5Gget_objname_by_idx(sg.id(), i, name, sizeof name);
      h5::Handle d(H5Dopen2(sg.id(), name, H5P_DEFAULT), H5Dclose);
      out.series.declare(name, h5::read_string_attribute(d.id(), "unit"));
      out.series.columns().back().values = h5::read_doubles(sg.id(), name);
    }
  }
  {
    h5::Handle sn = h5::open_group(f.id(), "snapshots");
    hsize_t n = 0;
    H5Gget_num_objs(sn.id(), &n);
    for (hsize_t k = 0; k < n; ++k) out.snapshots.push_back(read_snapshot(sn.id(), std::to_string(k)));
  }
  return out;
}

}  // namespace triax
