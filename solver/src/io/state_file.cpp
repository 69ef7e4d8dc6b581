#include "state_file.hpp"

#include <hdf5.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <functional>
#include <limits>
#include <map>
#include <type_traits>

#include "../bodies/cluster_shape.hpp"
#include "../boundaries/boundary_registry.hpp"
#include "../core/state_table.hpp"
#include "file_groups.hpp"
#include "hdf5_file.hpp"
#include "version.hpp"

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

// The checks of one file, each failure "PATH: WHERE: what".
class Checker {
 public:
  explicit Checker(const std::string& path) : path_(path) {}

  [[noreturn]] void fail(const std::string& where, const std::string& what) const {
    throw SceneError(path_ + ": " + (where.empty() ? "" : where + ": ") + what);
  }
  const std::string& path() const { return path_; }

  // A dataset of `rows` x `cols` numbers (cols 0: 1-D); rows < 0: any. Returns
  // its rows. `meaning`: what the expected row count is, for the message.
  std::size_t shape(hid_t g, const std::string& where, const std::string& name, long long rows, int cols, bool integer,
                    const std::string& meaning) const {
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
      fail(where, std::to_string(n) + " rows, expected " + std::to_string(rows) + " (" + meaning + ")");
    return n;
  }
  // A numeric attribute of `size` finite values.
  std::vector<double> attribute(hid_t g, const std::string& where, const std::string& name,
                                std::size_t size = 1) const {
    if (H5Aexists(g, name.c_str()) <= 0) fail(where, "missing attribute " + name);
    {
      h5::Handle a(H5Aopen(g, name.c_str(), H5P_DEFAULT), H5Aclose);
      h5::Handle type(H5Aget_type(a.id()), H5Tclose);
      const H5T_class_t k = H5Tget_class(type.id());
      if (k != H5T_FLOAT && k != H5T_INTEGER) fail(where, "attribute " + name + " is not a number");
    }
    const std::vector<double> v = h5::read_doubles_attribute(g, name);
    if (v.size() != size)
      fail(where,
           "attribute " + name + " has " + std::to_string(v.size()) + " values, expected " + std::to_string(size));
    for (double x : v)
      if (!std::isfinite(x)) fail(where, "attribute " + name + " is not finite");
    return v;
  }

 private:
  std::string path_;
};

// The contacts in the file: the touching ones only (inactive candidates carry
// no history), every one active when read.
template <class Contacts, class Row>
std::vector<double> touching(const Contacts& c, int width, Row row) {
  std::vector<double> v;
  for (std::size_t p = 0; p < c.size(); ++p)
    if (c.active[p]) {
      const std::size_t at = v.size();
      v.resize(at + width);
      row(p, v.data() + at);
    }
  return v;
}
template <class Contacts, class Row>
void put_touching(Contacts& c, const std::vector<double>& v, int width, Row row) {
  const std::size_t n = v.size() / std::max(width, 1);
  if (c.size() != n) c.resize(n);
  for (std::size_t p = 0; p < n; ++p) {
    c.active[p] = 1;
    row(p, v.data() + width * p);
  }
}
template <class Contacts, class Get, class Set>
Field<SimulationState> contact_vector(const char* name, const char* unit, int rows, Contacts SimulationState::*m,
                                      Get get, Set set) {
  return {name,
          unit,
          rows,
          3,
          false,
          Check::none,
          nullptr,
          [=](const SimulationState& s) {
            return touching(s.*m, 3, [&](std::size_t p, double* out) {
              const Vec3 x = get(s.*m, p);
              for (int k = 0; k < 3; ++k) out[k] = x[k];
            });
          },
          [=](SimulationState& s, const std::vector<double>& v) {
            put_touching(s.*m, v, 3, [&](std::size_t p, const double* in) { set(s.*m, p, Vec3(in[0], in[1], in[2])); });
          }};
}

// The columns of /state/walls, one row per wall: no index by number.
struct WallField {
  const char* name;
  double (*get)(const Wall&);
  void (*set)(Wall&, double);
};
const std::array<WallField, 6> kWallFields = {{
    {"position", [](const Wall& w) { return w.position_m; }, [](Wall& w, double x) { w.position_m = x; }},
    {"velocity", [](const Wall& w) { return w.velocity_m_s; }, [](Wall& w, double x) { w.velocity_m_s = x; }},
    {"previous velocity", [](const Wall& w) { return w.previous_velocity_m_s; },
     [](Wall& w, double x) { w.previous_velocity_m_s = x; }},
    {"control", [](const Wall& w) { return static_cast<double>(static_cast<int>(w.control)); },
     [](Wall& w, double x) { w.control = static_cast<WallControl>(static_cast<int>(x)); }},
    {"target", [](const Wall& w) { return w.target_stress_Pa; }, [](Wall& w, double x) { w.target_stress_Pa = x; }},
    {"friction", [](const Wall& w) { return w.friction_angle_deg; },
     [](Wall& w, double x) { w.friction_angle_deg = x; }},
}};
std::size_t wall_field(const char* name) {
  for (std::size_t k = 0; k < kWallFields.size(); ++k)
    if (std::string(kWallFields[k].name) == name) return k;
  throw SimulationError(std::string("no wall field ") + name);
}

std::vector<double> order_or_identity(const std::vector<std::int32_t>& order, std::size_t n) {
  std::vector<double> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = order.size() == n ? order[i] : static_cast<double>(i);
  return v;
}

// /state: the bodies, their contacts, the walls, clocks and ledger.
enum StateRows { kSphere, kCluster, kPair, kWallContact, kWallRow };
const std::vector<RowKind> kStateRows = {
    {"sphere", -1}, {"cluster", -1}, {"contact", -1}, {"wall contact", -1}, {"wall", kWallCount}};

const std::vector<Field<SimulationState>>& state_fields() {
  using S = SimulationState;
  using P = PairContacts;
  using W = WallContacts;
  static const std::vector<Field<S>> table = {
      // per sphere; the first field of a kind sets its rows
      values("radius", "m", kSphere, &S::radius, Check::length),
      vectors("position", "m", kSphere, &S::position, Check::coordinate),
      vectors("velocity", "m/s", kSphere, &S::velocity),
      vectors("angular_velocity", "rad/s", kSphere, &S::angular_velocity),
      vectors("force", "N", kSphere, &S::force),
      vectors("torque", "N m", kSphere, &S::torque),
      vectors("orientation", "1", kSphere, &S::orientation, Check::quaternion),
      // clusters: shape and diameter rebuild the properties, then the state
      values("owner", "", kSphere, &S::owner, Check::none, "clusters"),
      values("cluster_shape", "", kCluster, &S::cluster_shape, Check::none, "clusters"),
      values("cluster_diameter", "m", kCluster, &S::cluster_diameter, Check::length, "clusters"),
      vectors("cluster_position", "m", kCluster, &S::cluster_position, Check::coordinate, "clusters"),
      vectors("cluster_velocity", "m/s", kCluster, &S::cluster_velocity, Check::none, "clusters"),
      vectors("cluster_angular_momentum", "kg m^2/s", kCluster, &S::cluster_angular_momentum, Check::none, "clusters"),
      vectors("cluster_force", "N", kCluster, &S::cluster_force, Check::none, "clusters"),
      vectors("cluster_torque", "N m", kCluster, &S::cluster_torque, Check::none, "clusters"),
      vectors("cluster_orientation", "1", kCluster, &S::cluster_orientation, Check::quaternion, "clusters"),
      // the solver's body order (Simulation::sphere_order): each body's index
      // there, per body in this file's order; written whole (the identity
      // where the two orders are the same)
      {"sphere_order", "", kSphere, 0, true, Check::none, "the body order",
       [](const S& s) { return order_or_identity(s.sphere_order, s.radius.size()); },
       [](S& s, const std::vector<double>& v) { s.sphere_order.assign(v.begin(), v.end()); }},
      {"cluster_order", "", kCluster, 0, true, Check::none, "the body order",
       [](const S& s) { return order_or_identity(s.cluster_order, s.cluster_shape.size()); },
       [](S& s, const std::vector<double>& v) { s.cluster_order.assign(v.begin(), v.end()); }},
      // sphere-sphere contacts
      {"pair_normal_force", "N", kPair, 0, false, Check::none, nullptr,
       [](const S& s) {
         return touching(s.pairs, 1, [&](std::size_t p, double* o) { *o = s.pairs.history[p].normal_force; });
       },
       [](S& s, const std::vector<double>& v) {
         put_touching(s.pairs, v, 1, [&](std::size_t p, const double* i) { s.pairs.history[p].normal_force = *i; });
       }},
      {"pair_bodies", "", kPair, 2, true, Check::none, nullptr,
       [](const S& s) {
         return touching(s.pairs, 2, [&](std::size_t p, double* o) {
           o[0] = s.pairs.a[p];
           o[1] = s.pairs.b[p];
         });
       },
       [](S& s, const std::vector<double>& v) {
         put_touching(s.pairs, v, 2, [&](std::size_t p, const double* i) {
           s.pairs.a[p] = static_cast<BodyId>(i[0]);
           s.pairs.b[p] = static_cast<BodyId>(i[1]);
         });
       }},
      contact_vector(
          "pair_shear_force", "N", kPair, &S::pairs, [](const P& c, std::size_t p) { return c.history[p].shear_force; },
          [](P& c, std::size_t p, const Vec3& x) { c.history[p].shear_force = x; }),
      contact_vector(
          "pair_moment", "N m", kPair, &S::pairs, [](const P& c, std::size_t p) { return c.history[p].moment; },
          [](P& c, std::size_t p, const Vec3& x) { c.history[p].moment = x; }),
      contact_vector(
          "pair_normal", "1", kPair, &S::pairs, [](const P& c, std::size_t p) { return c.history[p].normal; },
          [](P& c, std::size_t p, const Vec3& x) { c.history[p].normal = x; }),
      // sphere-wall contacts (they carry no moment)
      {"wall_contact_normal_force", "N", kWallContact, 0, false, Check::none, nullptr,
       [](const S& s) {
         return touching(s.wall_contacts, 1,
                         [&](std::size_t q, double* o) { *o = s.wall_contacts.history[q].normal_force; });
       },
       [](S& s, const std::vector<double>& v) {
         put_touching(s.wall_contacts, v, 1,
                      [&](std::size_t q, const double* i) { s.wall_contacts.history[q].normal_force = *i; });
       }},
      {"wall_contact_bodies", "", kWallContact, 2, true, Check::none, nullptr,
       [](const S& s) {
         return touching(s.wall_contacts, 2, [&](std::size_t q, double* o) {
           o[0] = s.wall_contacts.sphere[q];
           o[1] = s.wall_contacts.wall[q];
         });
       },
       [](S& s, const std::vector<double>& v) {
         put_touching(s.wall_contacts, v, 2, [&](std::size_t q, const double* i) {
           s.wall_contacts.sphere[q] = static_cast<BodyId>(i[0]);
           // outside 0..5 kept as -1, which check_contacts refuses (an int8
           // cannot hold every 32-bit value)
           s.wall_contacts.wall[q] = i[1] >= 0 && i[1] < kWallCount ? static_cast<std::int8_t>(i[1]) : std::int8_t{-1};
         });
       }},
      contact_vector(
          "wall_contact_shear_force", "N", kWallContact, &S::wall_contacts,
          [](const W& c, std::size_t q) { return c.history[q].shear_force; },
          [](W& c, std::size_t q, const Vec3& x) { c.history[q].shear_force = x; }),
      contact_vector(
          "wall_contact_normal", "1", kWallContact, &S::wall_contacts,
          [](const W& c, std::size_t q) { return c.history[q].normal; },
          [](W& c, std::size_t q, const Vec3& x) { c.history[q].normal = x; }),
      // walls: one row each, the columns of kWallFields
      {"walls", "", kWallRow, static_cast<int>(kWallFields.size()), false, Check::none, nullptr,
       [](const S& s) {
         std::vector<double> v;
         for (const Wall& w : s.walls)
           for (const WallField& f : kWallFields) v.push_back(f.get(w));
         return v;
       },
       [](S& s, const std::vector<double>& v) {
         for (std::size_t w = 0; w < s.walls.size(); ++w)
           for (std::size_t k = 0; k < kWallFields.size(); ++k)
             kWallFields[k].set(s.walls[w], v[kWallFields.size() * w + k]);
       }},
      // the stress servo's feed-forward speed of each wall; files written
      // before it have none, and read as zeros
      {"wall_servo_feed_forward", "m/s", kWallRow, 0, false, Check::none, "the servo's feed-forward",
       [](const S& s) {
         std::vector<double> v;
         for (const Wall& w : s.walls) v.push_back(w.servo_feed_forward_m_s);
         return v;
       },
       [](S& s, const std::vector<double>& v) {
         for (std::size_t w = 0; w < s.walls.size(); ++w) s.walls[w].servo_feed_forward_m_s = v[w];
       }},
  };
  return table;
}

const std::vector<Attribute<SimulationState>>& state_attributes() {
  using S = SimulationState;
  static const std::vector<Attribute<S>> table = {
      {"ledger", 4, false, -HUGE_VAL, false, nullptr,
       [](const S& s) {
         return std::vector<double>{s.ledger.boundary_work, s.ledger.plastic_slide, s.ledger.plastic_roll,
                                    s.ledger.damping};
       },
       [](S& s, const std::vector<double>& v) {
         s.ledger = EnergyLedger{v[0], v[1], v[2], v[3]};
       }},
      scalar("time", &S::time),
      scalar("time_step", &S::time_step, 0, true),
      scalar("friction_angle_deg", &S::friction_angle_deg),
      scalar("energy_supplied_floor", &S::energy_supplied_floor),
      scalar("step", &S::step, 0),
  };
  return table;
}

// ---- writing and reading a group by its tables -------------------------------

template <class S>
void write_group(hid_t g, const S& s, const std::vector<Field<S>>& fields,
                 const std::vector<Attribute<S>>& attributes) {
  for (const Field<S>& f : fields) {
    const std::vector<double> v = f.get(s);
    if (f.integer)
      h5::write_matrix(g, f.name, std::vector<std::int64_t>(v.begin(), v.end()), std::max(f.width, 1));
    else if (f.width == 0)
      h5::write_series(g, f.name, v, f.unit);
    else
      h5::write_matrix(g, f.name, v, static_cast<std::size_t>(f.width), f.unit);
  }
  for (const Attribute<S>& a : attributes) {
    const std::vector<double> v = a.get(s);
    if (a.size != 1)
      h5::write_attribute(g, a.name, v);
    else if (a.integer)
      h5::write_attribute(g, a.name, static_cast<std::int64_t>(v[0]));
    else
      h5::write_attribute(g, a.name, v[0]);
  }
}

// A field's own check (Check) on its values, row-major; `one`: what a row is.
void check_values(const Checker& c, const std::string& where, Check check, const std::vector<double>& v,
                  const char* one) {
  switch (check) {
    case Check::none:
      break;
    case Check::length:
      for (double r : v)
        if (!(r > 0) || r > kMaxLength)
          c.fail(where,
                 std::string("a ") + (std::string(one) == "sphere" ? "radius" : "diameter") + " is not in (0, 1000] m");
      break;
    case Check::coordinate:
      // Within +-kMaxLength (a scene is at most 10 m across; beyond, box
      // extents overflow the neighbour grid's arithmetic).
      for (std::size_t i = 0; i < v.size(); ++i)
        if (std::abs(v[i]) > kMaxLength) c.fail(where, "coordinate beyond 1000 m at element " + std::to_string(i));
      break;
    case Check::quaternion:
      // Each row a quaternion that can be normalised (a zero one would be
      // copied on as a rotation of nothing).
      for (std::size_t i = 0; 4 * i + 3 < v.size(); ++i) {
        const double norm = std::hypot(std::hypot(v[4 * i], v[4 * i + 1]), std::hypot(v[4 * i + 2], v[4 * i + 3]));
        if (!(norm > 1e-6))
          c.fail(where, "row " + std::to_string(i) + " (" + one + " " + std::to_string(i) +
                            "): the quaternion is zero and cannot be normalised");
      }
      break;
  }
}

// Reads and checks every field and attribute of the tables: shape (rows of
// its kind, columns, integers), finite values, its own check.
template <class S>
void read_group(const Checker& c, hid_t g, const std::string& G, S& s, const std::vector<Field<S>>& fields,
                const std::vector<Attribute<S>>& attributes, const std::vector<RowKind>& kinds,
                std::vector<long long>& rows) {
  rows.assign(kinds.size(), -1);
  std::vector<std::string> meaning(kinds.size());
  for (std::size_t k = 0; k < kinds.size(); ++k)
    if (kinds[k].fixed >= 0) {
      rows[k] = kinds[k].fixed;
      meaning[k] = std::string("one per ") + kinds[k].one;
    }
  std::map<std::string, bool> present;  // per `since`: decided by its first field
  for (const Field<S>& f : fields) {
    if (f.since) {
      const auto it = present.try_emplace(f.since, h5::exists(g, f.name)).first;
      if (!it->second) continue;
    }
    const std::string where = G + "/" + f.name;
    const std::size_t n = c.shape(g, where, f.name, rows[f.rows], f.width, f.integer, meaning[f.rows]);
    if (rows[f.rows] < 0) {
      rows[f.rows] = static_cast<long long>(n);
      meaning[f.rows] = std::string("one per ") + kinds[f.rows].one + ": " + where + " has " + std::to_string(n);
    }
    std::vector<double> v;
    if (f.integer) {
      const auto ints = h5::read_ints(g, f.name);
      // Every integer member is 32 bits or narrower: a value beyond that
      // range would make the conversion undefined (found by fuzz_state).
      for (std::size_t i = 0; i < ints.size(); ++i)
        if (ints[i] < std::numeric_limits<std::int32_t>::min() || ints[i] > std::numeric_limits<std::int32_t>::max())
          c.fail(where, "value " + std::to_string(ints[i]) + " at element " + std::to_string(i) +
                            " is beyond a 32-bit integer");
      v.assign(ints.begin(), ints.end());
    } else {
      v = h5::read_doubles(g, f.name);
      for (std::size_t i = 0; i < v.size(); ++i)
        if (!std::isfinite(v[i])) c.fail(where, "non-finite value at element " + std::to_string(i));
    }
    check_values(c, where, f.check, v, kinds[f.rows].one);
    f.put(s, v);
  }
  for (const Attribute<S>& a : attributes) {
    if (a.since && H5Aexists(g, a.name) <= 0) continue;
    std::vector<double> v = c.attribute(g, G, a.name, a.size);
    if (a.integer) v[0] = static_cast<double>(h5::read_int_attribute(g, a.name));
    for (double x : v)
      if (a.above ? !(x > a.minimum) : !(x >= a.minimum))
        c.fail(G, std::string("attribute ") + a.name + " is " +
                      (a.minimum == 0 ? (a.above ? "not positive" : "negative")
                                      : "below " + std::to_string(static_cast<long long>(a.minimum))));
    a.put(s, v);
  }
}

// ---- what the tables cannot say: indices between fields ----------------------

void check_clusters(const Checker& c, const SimulationState& st) {
  if (st.owner.empty()) return;
  const std::string G = "/state";
  const auto& library = ShapeLibrary::instance().shapes();
  for (std::size_t k = 0; k < st.cluster_shape.size(); ++k)
    if (st.cluster_shape[k] < 0 || static_cast<std::size_t>(st.cluster_shape[k]) >= library.size())
      c.fail(G + "/cluster_shape", "row " + std::to_string(k) + ": shape " + std::to_string(st.cluster_shape[k]) +
                                       " is not in the library (0.." + std::to_string(library.size() - 1) + ")");
  // Free spheres first, then each cluster's members together, in cluster
  // order, as many as its shape has.
  const auto& owner = st.owner;
  std::size_t i = 0;
  while (i < owner.size() && owner[i] == -1) ++i;
  for (std::size_t k = 0; k < st.cluster_shape.size(); ++k) {
    const ClusterShape& shape = library[static_cast<std::size_t>(st.cluster_shape[k])];
    const std::size_t members = shape.members.size();
    for (std::size_t m = 0; m < members; ++m, ++i)
      if (i >= owner.size() || owner[i] != static_cast<std::int64_t>(k))
        c.fail(G + "/owner", "cluster " + std::to_string(k) + " (shape " + shape.name + ") needs " +
                                 std::to_string(members) + " member spheres in a row; row " + std::to_string(i) +
                                 (i < owner.size() ? " has owner " + std::to_string(owner[i]) : " is past the end"));
  }
  if (i != owner.size())
    c.fail(G + "/owner", "row " + std::to_string(i) + ": owner " + std::to_string(owner[i]) +
                             " after the last cluster's members (free spheres come first, -1)");
}

// The body order: a permutation of the spheres that keeps free spheres
// first and moves each cluster's members as a block, in the shape's order,
// to its cluster's place in the permutation of the clusters.
void check_body_order(const Checker& c, const SimulationState& st) {
  const std::string G = "/state";
  const auto check_permutation = [&](const std::vector<std::int32_t>& order, const char* name) {
    std::vector<std::uint8_t> seen(order.size(), 0);
    for (std::size_t i = 0; i < order.size(); ++i) {
      const std::int64_t k = order[i];
      if (k < 0 || k >= static_cast<std::int64_t>(order.size()) || seen[static_cast<std::size_t>(k)]++)
        c.fail(G + "/" + name, "row " + std::to_string(i) + ": " + std::to_string(k) +
                                   " is out of range or repeated (a permutation of the rows is needed)");
    }
  };
  if (st.sphere_order.empty()) return;  // a file from before the body order
  check_permutation(st.sphere_order, "sphere_order");
  check_permutation(st.cluster_order, "cluster_order");
  if (st.owner.empty()) return;
  const std::size_t n = st.sphere_order.size(), n_clusters = st.cluster_order.size();
  std::size_t n_free = 0;
  while (n_free < n && st.owner[n_free] < 0) ++n_free;
  std::vector<std::size_t> members(n_clusters, 0), begin(n_clusters + 1, n_free), solver_begin(n_clusters + 1, n_free);
  for (std::size_t i = n_free; i < n; ++i) ++members[static_cast<std::size_t>(st.owner[i])];
  for (std::size_t k = 0; k < n_clusters; ++k) begin[k + 1] = begin[k] + members[k];
  std::vector<std::size_t> solver_members(n_clusters, 0);
  for (std::size_t k = 0; k < n_clusters; ++k)
    solver_members[static_cast<std::size_t>(st.cluster_order[k])] = members[k];
  for (std::size_t j = 0; j < n_clusters; ++j) solver_begin[j + 1] = solver_begin[j] + solver_members[j];
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t expected = static_cast<std::size_t>(st.sphere_order[i]);
    if (i >= n_free) {
      const std::size_t k = static_cast<std::size_t>(st.owner[i]);
      expected = solver_begin[static_cast<std::size_t>(st.cluster_order[k])] + (i - begin[k]);
    }
    if (i < n_free ? static_cast<std::size_t>(st.sphere_order[i]) >= n_free
                   : static_cast<std::size_t>(st.sphere_order[i]) != expected)
      c.fail(G + "/sphere_order", "row " + std::to_string(i) +
                                      ": does not keep free spheres first and each cluster's members together "
                                      "after their cluster's place in cluster_order");
  }
}

void check_contacts(const Checker& c, const SimulationState& st) {
  const auto n = static_cast<std::int64_t>(st.radius.size());
  const PairContacts& pc = st.pairs;
  for (std::size_t p = 0; p < pc.size(); ++p) {
    const std::int64_t a = pc.a[p], b = pc.b[p];
    const std::string row = "row " + std::to_string(p) + " (" + std::to_string(a) + ", " + std::to_string(b) + ")";
    if (a < 0 || b < 0 || a >= n || b >= n)
      c.fail("/state/pair_bodies", row + ": a body index outside 0.." + std::to_string(n) + " - 1");
    if (a >= b) c.fail("/state/pair_bodies", row + ": the first body must be the smaller");
    if (p > 0 && (pc.a[p - 1] > a || (pc.a[p - 1] == a && pc.b[p - 1] >= b)))
      c.fail("/state/pair_bodies", row + ": pairs must be sorted and unique");
  }
  const WallContacts& wc = st.wall_contacts;
  for (std::size_t q = 0; q < wc.size(); ++q) {
    const std::int64_t s = wc.sphere[q], w = wc.wall[q];
    const std::string row = "row " + std::to_string(q) + " (" + std::to_string(s) + ", " + std::to_string(w) + ")";
    if (s < 0 || s >= n)
      c.fail("/state/wall_contact_bodies", row + ": sphere index outside 0.." + std::to_string(n) + " - 1");
    if (w < 0 || w >= kWallCount) c.fail("/state/wall_contact_bodies", row + ": wall index outside 0..5");
    if (q > 0 && (wc.sphere[q - 1] > s || (wc.sphere[q - 1] == s && wc.wall[q - 1] >= w)))
      c.fail("/state/wall_contact_bodies", row + ": contacts must be sorted by sphere, then wall, and unique");
  }
}

void check_walls(const Checker& c, const SimulationState& st) {
  for (int w = 0; w < kWallCount; ++w) {
    const Wall& x = st.walls[w];
    if (std::abs(kWallFields[wall_field("position")].get(x)) > kMaxLength)
      c.fail("/state/walls", "row " + std::to_string(w) + ": position beyond 1000 m");
    const double mode = kWallFields[wall_field("control")].get(x);
    if (mode != 0 && mode != 1 && mode != 2 && mode != 3)
      c.fail("/state/walls",
             "row " + std::to_string(w) + ": control mode " + std::to_string(mode) + " is not 0, 1, 2 or 3");
  }
}

// ---- the other groups ------------------------------------------------------

void read_driver_group(const Checker& c, hid_t f, DriverState& d, std::size_t grains) {
  const std::string& path = c.path();
  h5::Handle dg = h5::open_group(f, "driver");
  // One attribute per field (DriverState::fields), each finite and in range.
  DriverState::fields(d.scalars, [&](const char* name, auto& value) {
    if (H5Aexists(dg.id(), name) <= 0)
      c.fail("/driver", std::string("driver state has no attribute '") + name + "'" + remedy(path));
    const double x = h5::read_double_attribute(dg.id(), name);
    if (!std::isfinite(x)) c.fail("/driver", std::string("attribute ") + name + " is not finite");
    if constexpr (std::is_same_v<std::remove_reference_t<decltype(value)>, double>)
      value = x;
    else
      value = h5::read_int_attribute(dg.id(), name);
  });
  const DriverState::Scalars& s = d.scalars;
  if (s.stage < 0 || s.stage > 3)
    c.fail("/driver", "stage " + std::to_string(static_cast<double>(s.stage)) + " is not 0..3");
  if (s.unload_phase < 0 || s.unload_phase > 2)
    c.fail("/driver", "unload_phase " + std::to_string(static_cast<double>(s.unload_phase)) + " is not 0..2");
  if (s.loading_start_row < -1 || s.next_snapshot < 0 || s.settle_since_step < 0 || s.grid_cells < 0 ||
      s.next_snapshot > 1e9 || s.loading_start_row > 1e15 || s.settle_since_step > 1e18 || s.grid_cells > 1e9)
    c.fail("/driver", "a row, snapshot, step or cell count out of range");
  if (s.grain_count != static_cast<std::int64_t>(grains))
    c.fail("/driver", "grain count " + std::to_string(static_cast<long long>(s.grain_count)) + ", but /state holds " +
                          std::to_string(grains) + " grains");
  for (const char* a : {"search_friction_deg", "search_void_ratio"})
    if (H5Aexists(dg.id(), a) <= 0) c.fail("/driver", std::string("missing attribute ") + a);
  d.search.friction_deg = h5::read_doubles_attribute(dg.id(), "search_friction_deg");
  d.search.void_ratio = h5::read_doubles_attribute(dg.id(), "search_void_ratio");
  if (d.search.friction_deg.size() != d.search.void_ratio.size())
    c.fail("/driver", "search_friction_deg and search_void_ratio differ in length");
  // state files of older builds have no steps: unknown
  if (H5Aexists(dg.id(), "search_steps") > 0) {
    d.search.steps = h5::read_doubles_attribute(dg.id(), "search_steps");
    if (d.search.steps.size() != d.search.friction_deg.size())
      c.fail("/driver", "search_steps and search_friction_deg differ in length");
  } else {
    d.search.steps.assign(d.search.friction_deg.size(), -1.0);
  }
}

// 1-D columns of one length, each with its unit.
void read_series_group(const Checker& c, hid_t f, SeriesRecorder& series) {
  h5::Handle sg = h5::open_group(f, "series");
  hsize_t n = 0;
  H5Gget_num_objs(sg.id(), &n);
  long long rows = -1;
  // Columns are re-read in the solver's declaration order by the caller's
  // recorder: read every dataset by name.
  for (hsize_t i = 0; i < n; ++i) {
    char name[256];
    if (H5Gget_objname_by_idx(sg.id(), i, name, sizeof name) >= static_cast<ssize_t>(sizeof name))
      c.fail("/series", "a dataset name is too long");
    const std::string where = std::string("/series/") + name;
    const std::size_t len = c.shape(sg.id(), where, name, rows, 0, false, "the length of the columns before it");
    rows = static_cast<long long>(len);
    h5::Handle d(H5Dopen2(sg.id(), name, H5P_DEFAULT), H5Dclose);
    if (H5Aexists(d.id(), "unit") <= 0) c.fail(where, "missing attribute unit");
    series.declare(name, h5::read_string_attribute(d.id(), "unit"));
    series.columns().back().values = h5::read_doubles(sg.id(), name);
  }
}

// Snapshots 0..n-1, each self-consistent.
void read_snapshots_group(const Checker& c, hid_t f, std::vector<Snapshot>& out) {
  h5::Handle sn = h5::open_group(f, "snapshots");
  hsize_t n = 0;
  H5Gget_num_objs(sn.id(), &n);
  for (hsize_t k = 0; k < n; ++k) {
    const std::string G = "/snapshots/" + std::to_string(k);
    if (!h5::exists(sn.id(), std::to_string(k))) c.fail(G, "missing (snapshots are numbered 0..n-1)");
    {
      h5::Handle s = h5::open_group(sn.id(), std::to_string(k));
      for (const char* a : {"eps1", "time"}) c.attribute(s.id(), G, a);
      if (H5Aexists(s.id(), "step") <= 0) c.fail(G, "missing attribute step");
      c.attribute(s.id(), G, "box_min", 3);
      c.attribute(s.id(), G, "box_max", 3);
      const auto shape = [&](const char* name, long long rows, int cols, bool integer = false) {
        return c.shape(s.id(), G + "/" + name, name, rows, cols, integer, "one per sphere of the snapshot");
      };
      const auto ns = static_cast<long long>(shape("radius", -1, 0));
      for (const char* v : {"position", "velocity", "angular_velocity"}) shape(v, ns, 3);
      shape("orientation", ns, 4);
      if (h5::exists(s.id(), "cluster")) shape("cluster", ns, 0, true);
      const auto m = static_cast<long long>(c.shape(s.id(), G + "/contact_bodies", "contact_bodies", -1, 2, true, ""));
      for (const char* v : {"contact_normal_force", "contact_shear_force", "contact_point"})
        c.shape(s.id(), G + "/" + v, v, m, 3, false, "one per contact of the snapshot");
      if (h5::exists(s.id(), "displacement_fluctuation")) {
        shape("displacement_fluctuation", ns, 3);
        if (H5Aexists(s.id(), "fluctuation_steps") <= 0) c.fail(G, "missing attribute fluctuation_steps");
      }
    }
    out.push_back(read_snapshot(sn.id(), std::to_string(k)));
  }
}

// State files from before the wall time was kept have none: 0.
double wall_time_attribute(hid_t f) {
  return H5Aexists(f, "wall_time_s") > 0 ? h5::read_double_attribute(f, "wall_time_s") : 0.0;
}

}  // namespace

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
    {
      h5::Handle g = h5::create_group(f, "state");
      write_group(g.id(), st, state_fields(), state_attributes());
      for (const SimulationState::BoundaryState& b : st.boundaries) {  // /state/KIND, by its kind's table
        h5::Handle m = h5::create_group(g.id(), b.kind->name);
        write_group(m.id(), b.record, b.kind->state.fields, b.kind->state.attributes);
      }
    }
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

double read_state_wall_time(const std::string& path) {
  h5::Handle f = h5::open_file(path);
  return wall_time_attribute(f.id());
}

std::string read_state_scene_changes(const std::string& path) {
  h5::Handle f = h5::open_file(path);
  return H5Aexists(f.id(), "scene_changes") > 0 ? h5::read_string_attribute(f.id(), "scene_changes") : "";
}

LoadedState read_state_file(const std::string& path) {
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

  LoadedState out;
  out.kind = h5::read_string_attribute(f.id(), "kind");
  out.scene_yaml = h5::read_string_attribute(f.id(), "scene_yaml");
  out.specimen_key = h5::read_string_attribute(f.id(), "specimen_key");
  out.wall_time_s = wall_time_attribute(f.id());
  if (H5Aexists(f.id(), "scene_changes") > 0) out.scene_changes = h5::read_string_attribute(f.id(), "scene_changes");
  SimulationState& st = out.simulation;
  {
    h5::Handle g = h5::open_group(f.id(), "state");
    std::vector<long long> rows;
    read_group(c, g.id(), "/state", st, state_fields(), state_attributes(), kStateRows, rows);
    check_clusters(c, st);
    check_body_order(c, st);
    check_contacts(c, st);
    check_walls(c, st);
    for (const BoundaryKind* kind : boundary_kinds()) {
      if (!h5::exists(g.id(), kind->name)) continue;
      const std::string G = std::string("/state/") + kind->name;
      h5::Handle m = h5::open_group(g.id(), kind->name);
      SimulationState::BoundaryState b{kind, {}};
      read_group(c, m.id(), G, b.record, kind->state.fields, kind->state.attributes, kind->state.rows, rows);
      if (const std::string wrong = kind->state.check ? kind->state.check(b.record) : ""; !wrong.empty())
        c.fail(G, wrong);
      st.boundaries.push_back(std::move(b));
    }
  }
  std::size_t grains = st.radius.size();
  if (!st.owner.empty()) grains = std::count(st.owner.begin(), st.owner.end(), -1) + st.cluster_shape.size();
  read_driver_group(c, f.id(), out.driver, grains);
  read_series_group(c, f.id(), out.series);
  read_snapshots_group(c, f.id(), out.snapshots);
  return out;
}

}  // namespace triax
