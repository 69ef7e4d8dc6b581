#include "result_file.hpp"

#include <cstdio>
#include <filesystem>
#include <sstream>
#include <type_traits>
#include <utility>

#include "../boundaries/boundary_registry.hpp"
#include "../scene/output_paths.hpp"
#include "file_groups.hpp"
#include "hdf5_file.hpp"
#include "version.hpp"

namespace triax {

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
  for (const BoundarySnapshot& b : s.boundaries) {  // each boundary's own, by its kind's lists
    const auto& sets = b.kind->snapshot_datasets;
    for (std::size_t k = 0; k < sets.size(); ++k) {
      const std::vector<double>& v = b.datasets[k];
      const auto width = static_cast<std::size_t>(sets[k].width);
      if (sets[k].integer)
        h5::write_matrix(g.id(), sets[k].name, std::vector<std::int64_t>(v.begin(), v.end()), width);
      else
        h5::write_matrix(g.id(), sets[k].name, v, width, sets[k].unit);
    }
    for (std::size_t k = 0; k < b.kind->snapshot_attributes.size(); ++k)
      h5::write_attribute(g.id(), b.kind->snapshot_attributes[k], b.attributes[k]);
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
  for (const BoundaryKind* kind : boundary_kinds()) {  // a kind's datasets are there together
    if (kind->snapshot_datasets.empty() || !h5::exists(g.id(), kind->snapshot_datasets[0].name)) continue;
    BoundarySnapshot b{kind, {}, {}};
    for (const SnapshotDataset& d : kind->snapshot_datasets) {
      if (!d.integer) {
        b.datasets.push_back(h5::read_doubles(g.id(), d.name));
        continue;
      }
      const auto v = h5::read_ints(g.id(), d.name);
      b.datasets.emplace_back(v.begin(), v.end());
    }
    for (const char* a : kind->snapshot_attributes) b.attributes.push_back(h5::read_double_attribute(g.id(), a));
    s.boundaries.push_back(std::move(b));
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

}  // namespace triax
