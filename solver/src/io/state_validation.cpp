#include "state_validation.hpp"

#include <hdf5.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <sstream>
#include <vector>

#include "../bodies/cluster_shape.hpp"
#include "../boundaries/wall_box.hpp"
#include "../core_types.hpp"
#include "../simulation.hpp"
#include "../triaxial/triaxial_driver.hpp"
#include "hdf5_file.hpp"

namespace triax {

namespace {

constexpr double kMaxLength = 1000;  // m: no coordinate or radius of a state is beyond

// What to do about a file that is not a usable state file, by its role
// (from its name: the CLI's checkpoint and search files, else a specimen).
std::string remedy(const std::string& path) {
  auto ends_with = [&](const std::string& s) {
    return path.size() >= s.size() && path.compare(path.size() - s.size(), s.size(), s) == 0;
  };
  if (ends_with(".checkpoint")) return "; delete it or run with --no-resume to start afresh";
  if (ends_with(".search-trial") || ends_with(".search-best"))
    return "; delete it (and OUT.search) or run with --no-resume to start the search afresh";
  return "; --specimen takes a file written by `triax prepare`";
}

class Checker {
 public:
  explicit Checker(const std::string& path) : path_(path) {}

  [[noreturn]] void fail(const std::string& where, const std::string& what) const {
    throw SceneError(path_ + ": " + (where.empty() ? "" : where + ": ") + what);
  }

  // A dataset of `rows` x `cols` numbers (cols 0: 1-D); rows < 0: any, returned.
  std::size_t shape(hid_t g, const std::string& group, const std::string& name, long long rows, int cols,
                    bool integer = false) const {
    const std::string where = group + "/" + name;
    if (!h5::exists(g, name)) fail(where, "missing");
    h5::Handle d(H5Dopen2(g, name.c_str(), H5P_DEFAULT), H5Dclose);
    if (d.id() < 0) fail(where, "not a dataset");
    h5::Handle type(H5Dget_type(d.id()), H5Tclose);
    const H5T_class_t c = H5Tget_class(type.id());
    if (c != H5T_FLOAT && c != H5T_INTEGER) fail(where, "not numbers");
    if (integer && c != H5T_INTEGER) fail(where, "expected integers");
    h5::Handle space(H5Dget_space(d.id()), H5Sclose);
    const int rank = H5Sget_simple_extent_ndims(space.id());
    hsize_t dims[2] = {0, 0};
    if (rank < 1 || rank > 2) fail(where, "expected a 1-D or 2-D dataset");
    H5Sget_simple_extent_dims(space.id(), dims, nullptr);
    const std::size_t n = dims[0];
    const std::size_t k = rank == 2 ? dims[1] : 0;
    // A 1-D dataset may be written as N x 1 (owner, cluster_shape).
    const bool cols_ok = cols == 0 ? (rank == 1 || k == 1) : (rank == 2 && k == static_cast<std::size_t>(cols));
    if (!cols_ok)
      fail(where, "expected " + (cols == 0 ? std::string("one column") : std::to_string(cols) + " columns"));
    if (rows >= 0 && n != static_cast<std::size_t>(rows))
      fail(where, std::to_string(n) + " rows, expected " + std::to_string(rows) + " (" + row_meaning_ + ")");
    return n;
  }
  std::vector<double> finite(hid_t g, const std::string& group, const std::string& name) const {
    const std::vector<double> v = h5::read_doubles(g, name);
    for (std::size_t i = 0; i < v.size(); ++i)
      if (!std::isfinite(v[i])) fail(group + "/" + name, "non-finite value at element " + std::to_string(i));
    return v;
  }
  double attribute(hid_t g, const std::string& group, const std::string& name, std::size_t size = 1) const {
    if (H5Aexists(g, name.c_str()) <= 0) fail(group, "missing attribute " + name);
    {
      h5::Handle a(H5Aopen(g, name.c_str(), H5P_DEFAULT), H5Aclose);
      h5::Handle type(H5Aget_type(a.id()), H5Tclose);
      const H5T_class_t k = H5Tget_class(type.id());
      if (k != H5T_FLOAT && k != H5T_INTEGER) fail(group, "attribute " + name + " is not a number");
    }
    const std::vector<double> v = h5::read_doubles_attribute(g, name);
    if (v.size() != size)
      fail(group,
           "attribute " + name + " has " + std::to_string(v.size()) + " values, expected " + std::to_string(size));
    for (double x : v)
      if (!std::isfinite(x)) fail(group, "attribute " + name + " is not finite");
    return v[0];
  }
  // Coordinates within +-kMaxLength (a scene is at most 10 m across; beyond,
  // box extents overflow the neighbour grid's arithmetic).
  void within(hid_t g, const std::string& group, const std::string& name) const {
    const std::vector<double> v = h5::read_doubles(g, name);
    for (std::size_t i = 0; i < v.size(); ++i)
      if (std::abs(v[i]) > kMaxLength)
        fail(group + "/" + name, "coordinate beyond 1000 m at element " + std::to_string(i));
  }
  void rows_mean(const std::string& m) const { row_meaning_ = m; }

 private:
  std::string path_;
  mutable std::string row_meaning_;  // what the expected row count is, for messages
};

// Every row of an orientation dataset a quaternion that can be normalised
// (a zero one would be copied on as a rotation of nothing). `body`: "sphere"
// or "cluster", for the message.
void check_quaternions(const Checker& c, hid_t g, const std::string& group, const std::string& name, const char* body) {
  const auto q = h5::read_doubles(g, name);
  for (std::size_t i = 0; 4 * i + 3 < q.size(); ++i) {
    const double norm = std::hypot(std::hypot(q[4 * i], q[4 * i + 1]), std::hypot(q[4 * i + 2], q[4 * i + 3]));
    if (!(norm > 1e-6))
      c.fail(group + "/" + name, "row " + std::to_string(i) + " (" + body + " " + std::to_string(i) +
                                     "): the quaternion is zero and cannot be normalised");
  }
}

void check_state_group(const Checker& c, hid_t g) {
  const std::string G = "/state";
  // per sphere
  const std::size_t n = c.shape(g, G, "radius", -1, 0);
  c.rows_mean("one per sphere: /state/radius has " + std::to_string(n));
  for (const char* v : {"position", "velocity", "angular_velocity", "force", "torque"}) c.shape(g, G, v, n, 3);
  c.shape(g, G, "orientation", n, 4);
  for (const char* v : {"radius", "position", "velocity", "angular_velocity", "force", "torque", "orientation"})
    c.finite(g, G, v);
  check_quaternions(c, g, G, "orientation", "sphere");
  for (double r : h5::read_doubles(g, "radius"))
    if (!(r > 0) || r > kMaxLength) c.fail(G + "/radius", "a radius is not in (0, 1000] m");
  c.within(g, G, "position");
  // clusters
  std::size_t n_clusters = 0;
  if (h5::exists(g, "owner")) {
    c.shape(g, G, "owner", n, 0, true);
    n_clusters = c.shape(g, G, "cluster_shape", -1, 0, true);
    c.rows_mean("one per cluster: /state/cluster_shape has " + std::to_string(n_clusters));
    c.shape(g, G, "cluster_diameter", n_clusters, 0);
    for (const char* v :
         {"cluster_position", "cluster_velocity", "cluster_angular_momentum", "cluster_force", "cluster_torque"})
      c.shape(g, G, v, n_clusters, 3);
    c.shape(g, G, "cluster_orientation", n_clusters, 4);
    for (const char* v : {"cluster_diameter", "cluster_position", "cluster_velocity", "cluster_angular_momentum",
                          "cluster_force", "cluster_torque", "cluster_orientation"})
      c.finite(g, G, v);
    check_quaternions(c, g, G, "cluster_orientation", "cluster");
    for (double d : h5::read_doubles(g, "cluster_diameter"))
      if (!(d > 0) || d > kMaxLength) c.fail(G + "/cluster_diameter", "a diameter is not in (0, 1000] m");
    c.within(g, G, "cluster_position");
    const auto shapes = h5::read_ints(g, "cluster_shape");
    const auto& library = ShapeLibrary::instance().shapes();
    for (std::size_t k = 0; k < shapes.size(); ++k)
      if (shapes[k] < 0 || static_cast<std::size_t>(shapes[k]) >= library.size())
        c.fail(G + "/cluster_shape", "row " + std::to_string(k) + ": shape " + std::to_string(shapes[k]) +
                                         " is not in the library (0.." + std::to_string(library.size() - 1) + ")");
    // Free spheres first, then each cluster's members together, in cluster
    // order, as many as its shape has.
    const auto owner = h5::read_ints(g, "owner");
    std::size_t i = 0;
    while (i < owner.size() && owner[i] == -1) ++i;
    for (std::size_t k = 0; k < n_clusters; ++k) {
      const std::size_t members = library[static_cast<std::size_t>(shapes[k])].members.size();
      for (std::size_t m = 0; m < members; ++m, ++i)
        if (i >= owner.size() || owner[i] != static_cast<std::int64_t>(k))
          c.fail(G + "/owner", "cluster " + std::to_string(k) + " (shape " + library[shapes[k]].name + ") needs " +
                                   std::to_string(members) + " member spheres in a row; row " + std::to_string(i) +
                                   (i < owner.size() ? " has owner " + std::to_string(owner[i]) : " is past the end"));
    }
    if (i != owner.size())
      c.fail(G + "/owner", "row " + std::to_string(i) + ": owner " + std::to_string(owner[i]) +
                               " after the last cluster's members (free spheres come first, -1)");
  }
  // sphere-sphere contacts
  const std::size_t np = c.shape(g, G, "pair_normal_force", -1, 0);
  c.rows_mean("one per contact: /state/pair_normal_force has " + std::to_string(np));
  c.shape(g, G, "pair_bodies", np, 2, true);
  for (const char* v : {"pair_shear_force", "pair_moment", "pair_normal"}) c.shape(g, G, v, np, 3);
  for (const char* v : {"pair_normal_force", "pair_shear_force", "pair_moment", "pair_normal"}) c.finite(g, G, v);
  {
    const auto ab = h5::read_ints(g, "pair_bodies");
    for (std::size_t p = 0; p < np; ++p) {
      const std::int64_t a = ab[2 * p], b = ab[2 * p + 1];
      const std::string row = "row " + std::to_string(p) + " (" + std::to_string(a) + ", " + std::to_string(b) + ")";
      if (a < 0 || b < 0 || a >= static_cast<std::int64_t>(n) || b >= static_cast<std::int64_t>(n))
        c.fail(G + "/pair_bodies", row + ": a body index outside 0.." + std::to_string(n) + " - 1");
      if (a >= b) c.fail(G + "/pair_bodies", row + ": the first body must be the smaller");
      if (p > 0 && (ab[2 * p - 2] > a || (ab[2 * p - 2] == a && ab[2 * p - 1] >= b)))
        c.fail(G + "/pair_bodies", row + ": pairs must be sorted and unique");
    }
  }
  // sphere-wall contacts
  const std::size_t nq = c.shape(g, G, "wall_contact_normal_force", -1, 0);
  c.rows_mean("one per wall contact: /state/wall_contact_normal_force has " + std::to_string(nq));
  c.shape(g, G, "wall_contact_bodies", nq, 2, true);
  for (const char* v : {"wall_contact_shear_force", "wall_contact_normal"}) c.shape(g, G, v, nq, 3);
  for (const char* v : {"wall_contact_normal_force", "wall_contact_shear_force", "wall_contact_normal"})
    c.finite(g, G, v);
  {
    const auto sw = h5::read_ints(g, "wall_contact_bodies");
    for (std::size_t q = 0; q < nq; ++q) {
      const std::int64_t s = sw[2 * q], w = sw[2 * q + 1];
      const std::string row = "row " + std::to_string(q) + " (" + std::to_string(s) + ", " + std::to_string(w) + ")";
      if (s < 0 || s >= static_cast<std::int64_t>(n))
        c.fail(G + "/wall_contact_bodies", row + ": sphere index outside 0.." + std::to_string(n) + " - 1");
      if (w < 0 || w >= kWallCount) c.fail(G + "/wall_contact_bodies", row + ": wall index outside 0..5");
      if (q > 0 && (sw[2 * q - 2] > s || (sw[2 * q - 2] == s && sw[2 * q - 1] >= w)))
        c.fail(G + "/wall_contact_bodies", row + ": contacts must be sorted by sphere, then wall, and unique");
    }
  }
  // walls: position, velocity, previous velocity, control, target, friction
  c.rows_mean("one per wall");
  c.shape(g, G, "walls", kWallCount, 6);
  const auto walls = c.finite(g, G, "walls");
  for (int w = 0; w < kWallCount; ++w) {
    if (std::abs(walls[6 * w]) > kMaxLength)
      c.fail(G + "/walls", "row " + std::to_string(w) + ": position beyond 1000 m");
    const double mode = walls[6 * w + 3];
    if (mode != 0 && mode != 1 && mode != 2 && mode != 3)
      c.fail(G + "/walls",
             "row " + std::to_string(w) + ": control mode " + std::to_string(mode) + " is not 0, 1, 2 or 3");
  }
  if (h5::exists(g, "wall_servo_feed_forward")) {  // optional: files written before it have none
    c.shape(g, G, "wall_servo_feed_forward", kWallCount, 0);
    c.finite(g, G, "wall_servo_feed_forward");
  }
  c.attribute(g, G, "ledger", 4);
  c.attribute(g, G, "time");
  if (!(c.attribute(g, G, "time_step") > 0)) c.fail(G, "attribute time_step is not positive");
  c.attribute(g, G, "friction_angle_deg");
  c.attribute(g, G, "energy_supplied_floor");
  if (H5Aexists(g, "step") <= 0) c.fail(G, "missing attribute step");
  if (h5::read_int_attribute(g, "step") < 0) c.fail(G, "attribute step is negative");
}

}  // namespace

void validate_state_file(const std::string& path) {
  const Checker c(path);
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw SceneError(path + ": no such state file");
  if (!std::filesystem::is_regular_file(path, ec)) c.fail("", "not a regular file" + remedy(path));
  if (std::filesystem::file_size(path, ec) == 0) c.fail("", "the file is empty" + remedy(path));
  if (H5Fis_hdf5(path.c_str()) <= 0) c.fail("", "not an HDF5 file (damaged or cut short?)" + remedy(path));
  h5::Handle f = h5::open_file(path);
  if (H5Aexists(f.id(), "kind") <= 0) {
    const bool result = H5Aexists(f.id(), "status") > 0 && h5::exists(f.id(), "series");
    c.fail("", std::string("not a prepared specimen or checkpoint (no attribute 'kind')") +
                   (result ? ": it is a result file of `triax run`" : "") + remedy(path));
  }
  for (const char* a : {"scene_yaml", "specimen_key"})
    if (H5Aexists(f.id(), a) <= 0) c.fail("", std::string("missing attribute ") + a + remedy(path));
  for (const char* grp : {"state", "driver", "series", "snapshots"})
    if (!h5::exists(f.id(), grp)) c.fail(std::string("/") + grp, "missing group" + remedy(path));
  h5::Handle g = h5::open_group(f.id(), "state");
  check_state_group(c, g.id());
  const std::size_t spheres = h5::read_doubles(g.id(), "radius").size();
  const std::size_t clusters = h5::exists(g.id(), "cluster_shape") ? h5::read_ints(g.id(), "cluster_shape").size() : 0;
  std::size_t free_spheres = spheres;
  if (h5::exists(g.id(), "owner")) {
    free_spheres = 0;
    for (std::int64_t o : h5::read_ints(g.id(), "owner")) free_spheres += o == -1;
  }
  // driver
  {
    h5::Handle dg = h5::open_group(f.id(), "driver");
    // One attribute per field (DriverState::fields), each finite and in range.
    std::map<std::string, double> d;
    DriverState::Scalars names;
    DriverState::fields(names, [&](const char* name, auto&) {
      if (H5Aexists(dg.id(), name) <= 0)
        c.fail("/driver", std::string("driver state has no attribute '") + name + "'" + remedy(path));
      d[name] = h5::read_double_attribute(dg.id(), name);
      if (!std::isfinite(d[name])) c.fail("/driver", std::string("attribute ") + name + " is not finite");
    });
    if (d["stage"] != 0 && d["stage"] != 1 && d["stage"] != 2 && d["stage"] != 3)
      c.fail("/driver", "stage " + std::to_string(d["stage"]) + " is not 0..3");
    if (d["unload_phase"] != 0 && d["unload_phase"] != 1 && d["unload_phase"] != 2)
      c.fail("/driver", "unload_phase " + std::to_string(d["unload_phase"]) + " is not 0..2");
    if (d["loading_start_row"] < -1 || d["next_snapshot"] < 0 || d["settle_since_step"] < 0 || d["grid_cells"] < 0 ||
        d["next_snapshot"] > 1e9 || d["loading_start_row"] > 1e15 || d["settle_since_step"] > 1e18 ||
        d["grid_cells"] > 1e9)
      c.fail("/driver", "a row, snapshot, step or cell count out of range");
    if (d["grain_count"] != static_cast<double>(free_spheres + clusters))
      c.fail("/driver", "grain count " + std::to_string(static_cast<long long>(d["grain_count"])) +
                            ", but /state holds " + std::to_string(free_spheres + clusters) + " grains");
    for (const char* a : {"search_friction_deg", "search_void_ratio"})
      if (H5Aexists(dg.id(), a) <= 0) c.fail("/driver", std::string("missing attribute ") + a);
    if (h5::read_doubles_attribute(dg.id(), "search_friction_deg").size() !=
        h5::read_doubles_attribute(dg.id(), "search_void_ratio").size())
      c.fail("/driver", "search_friction_deg and search_void_ratio differ in length");
    if (H5Aexists(dg.id(), "search_steps") > 0 && h5::read_doubles_attribute(dg.id(), "search_steps").size() !=
                                                      h5::read_doubles_attribute(dg.id(), "search_friction_deg").size())
      c.fail("/driver", "search_steps and search_friction_deg differ in length");
  }
  // series: 1-D columns of one length, each with its unit
  {
    h5::Handle sg = h5::open_group(f.id(), "series");
    hsize_t n = 0;
    H5Gget_num_objs(sg.id(), &n);
    long long rows = -1;
    for (hsize_t i = 0; i < n; ++i) {
      char name[256];
      if (H5Gget_objname_by_idx(sg.id(), i, name, sizeof name) >= static_cast<ssize_t>(sizeof name))
        c.fail("/series", "a dataset name is too long");
      const std::size_t len = c.shape(sg.id(), "/series", name, rows, 0);
      rows = static_cast<long long>(len);
      h5::Handle d(H5Dopen2(sg.id(), name, H5P_DEFAULT), H5Dclose);
      if (H5Aexists(d.id(), "unit") <= 0) c.fail(std::string("/series/") + name, "missing attribute unit");
    }
  }
  // snapshots 0..n-1, each self-consistent
  {
    h5::Handle sn = h5::open_group(f.id(), "snapshots");
    hsize_t n = 0;
    H5Gget_num_objs(sn.id(), &n);
    for (hsize_t k = 0; k < n; ++k) {
      const std::string G = "/snapshots/" + std::to_string(k);
      if (!h5::exists(sn.id(), std::to_string(k))) c.fail(G, "missing (snapshots are numbered 0..n-1)");
      h5::Handle s = h5::open_group(sn.id(), std::to_string(k));
      for (const char* a : {"eps1", "time"}) c.attribute(s.id(), G, a);
      if (H5Aexists(s.id(), "step") <= 0) c.fail(G, "missing attribute step");
      c.attribute(s.id(), G, "box_min", 3);
      c.attribute(s.id(), G, "box_max", 3);
      const std::size_t ns = c.shape(s.id(), G, "radius", -1, 0);
      for (const char* v : {"position", "velocity", "angular_velocity"}) c.shape(s.id(), G, v, ns, 3);
      c.shape(s.id(), G, "orientation", ns, 4);
      if (h5::exists(s.id(), "cluster")) c.shape(s.id(), G, "cluster", ns, 0, true);
      const std::size_t m = c.shape(s.id(), G, "contact_bodies", -1, 2, true);
      for (const char* v : {"contact_normal_force", "contact_shear_force", "contact_point"})
        c.shape(s.id(), G, v, m, 3);
      if (h5::exists(s.id(), "displacement_fluctuation")) {
        c.shape(s.id(), G, "displacement_fluctuation", ns, 3);
        if (H5Aexists(s.id(), "fluctuation_steps") <= 0) c.fail(G, "missing attribute fluctuation_steps");
      }
    }
  }
}

namespace {
std::string where(const Vec3& p) {
  std::ostringstream o;
  o.precision(4);
  o << "(" << p.x() << ", " << p.y() << ", " << p.z() << ") m";
  return o.str();
}
}  // namespace

void check_state_geometry(const std::string& path, const SimulationState& st, double max_overlap_fraction,
                          bool with_overlaps) {
  const std::size_t n = st.radius.size();
  const auto grain = [&](std::size_t i) {
    return st.owner.empty() || st.owner[i] < 0
               ? "sphere " + std::to_string(i)
               : "sphere " + std::to_string(i) + " (cluster " + std::to_string(st.owner[i]) + ")";
  };
  static const char* kWallName[kWallCount] = {"x min", "x max", "y min", "y max", "z min", "z max"};
  for (std::size_t i = 0; i < n; ++i)
    for (int w = 0; w < kWallCount; ++w) {
      if (st.walls[w].control == WallControl::retired) continue;
      const int a = wall_axis(w);
      const double inside =
          wall_is_min(w) ? st.position[i][a] - st.walls[w].position_m : st.walls[w].position_m - st.position[i][a];
      if (inside < 0)
        throw SceneError(path + ": " + grain(i) + " at " + where(st.position[i]) +
                         " is outside the walls: its centre is " + std::to_string(-inside) + " m beyond the " +
                         kWallName[w] + " wall");
      if (with_overlaps && st.radius[i] - inside > max_overlap_fraction * st.radius[i])
        throw SceneError(path + ": " + grain(i) + " at " + where(st.position[i]) + " overlaps the " + kWallName[w] +
                         " wall by " + std::to_string(st.radius[i] - inside) +
                         " m, beyond numerics.max_overlap_fraction of its radius");
    }
  if (n < 2 || !with_overlaps) return;
  // Pairs on a cell grid of the largest diameter: each sphere against the
  // spheres of its own and the 26 cells around.
  const double cell = 2 * *std::max_element(st.radius.begin(), st.radius.end());
  Vec3 lo = st.position[0];
  for (const Vec3& p : st.position) lo = lo.cwiseMin(p);
  const auto index = [&](const Vec3& p, int k) { return static_cast<std::int64_t>(std::floor((p[k] - lo[k]) / cell)); };
  constexpr std::int64_t kSpan = 1 << 20;  // cells per axis in the key (positions are within 1000 m)
  const auto key = [&](std::int64_t x, std::int64_t y, std::int64_t z) { return (x * kSpan + y) * kSpan + z; };
  std::vector<std::pair<std::int64_t, std::size_t>> cells(n);
  for (std::size_t i = 0; i < n; ++i)
    cells[i] = {key(index(st.position[i], 0), index(st.position[i], 1), index(st.position[i], 2)), i};
  std::sort(cells.begin(), cells.end());
  for (std::size_t i = 0; i < n; ++i) {
    const std::int64_t cx = index(st.position[i], 0), cy = index(st.position[i], 1), cz = index(st.position[i], 2);
    for (std::int64_t dx = -1; dx <= 1; ++dx)
      for (std::int64_t dy = -1; dy <= 1; ++dy)
        for (std::int64_t dz = -1; dz <= 1; ++dz) {
          const std::int64_t k = key(cx + dx, cy + dy, cz + dz);
          auto it = std::lower_bound(cells.begin(), cells.end(), std::make_pair(k, std::size_t{0}));
          for (; it != cells.end() && it->first == k; ++it) {
            const std::size_t j = it->second;
            if (j <= i || (!st.owner.empty() && st.owner[i] >= 0 && st.owner[i] == st.owner[j])) continue;
            const double overlap = st.radius[i] + st.radius[j] - (st.position[i] - st.position[j]).norm();
            if (overlap > max_overlap_fraction * std::min(st.radius[i], st.radius[j]))
              throw SceneError(path + ": " + grain(i) + " and " + grain(j) + " overlap by " + std::to_string(overlap) +
                               " m, beyond numerics.max_overlap_fraction of the smaller radius (radii changed or "
                               "grains moved in the file?)");
          }
        }
  }
}

}  // namespace triax
