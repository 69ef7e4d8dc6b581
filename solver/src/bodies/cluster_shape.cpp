// Cluster shapes: union mass properties, enclosing sphere, convex hull,
// shape indexes and the compiled-in shape library (see cluster_shape.hpp;
// the conventions are those of python/triaxdem/shapes.py).
#include "cluster_shape.hpp"

#include <gsl/gsl_multimin.h>
#include <gsl/gsl_vector.h>
#include <libqhull_r/qhull_ra.h>
#include <yaml-cpp/yaml.h>

#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <utility>

#include "cluster_shapes_yaml.hpp"  // generated: the YAML text (solver/CMakeLists.txt)

namespace triax {

namespace {

void check_members(const std::vector<MemberSphere>& members, const char* what) {
  if (members.empty()) throw SceneError(std::string(what) + ": a cluster needs at least one sphere");
  for (const MemberSphere& m : members) {
    if (!(m.radius > 0) || !std::isfinite(m.radius) || !m.centre.allFinite())
      throw SceneError(std::string(what) + ": member spheres need finite centres and positive radii");
  }
}

// Axis-aligned bounding box of the union.
std::pair<Vec3, Vec3> bounding_box(const std::vector<MemberSphere>& members) {
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 hi = -lo;
  for (const MemberSphere& m : members) {
    lo = lo.cwiseMin(m.centre - Vec3::Constant(m.radius));
    hi = hi.cwiseMax(m.centre + Vec3::Constant(m.radius));
  }
  return {lo, hi};
}

}  // namespace

// --------------------------------------------------------------------------- union

UnionMassProperties union_mass_properties(const std::vector<MemberSphere>& members, int n) {
  check_members(members, "union_mass_properties");
  if (n < 1) throw SceneError("union_mass_properties: the grid needs n >= 1");
  const auto [lo, hi] = bounding_box(members);
  // Integrate about the centre of the box (keeps the second moments about
  // the centre of mass free of cancellation for clusters far from the origin).
  const Vec3 o = 0.5 * (lo + hi);
  const double hx = (hi.x() - lo.x()) / n, hy = (hi.y() - lo.y()) / n;
  const std::size_t k = members.size();
  std::vector<Vec3> c(k);
  std::vector<double> r2(k);
  for (std::size_t i = 0; i < k; ++i) {
    c[i] = members[i].centre - o;
    r2[i] = members[i].radius * members[i].radius;
  }
  std::vector<std::pair<double, double>> cut;  // intervals [z0, z1] on one line
  cut.reserve(k);
  // m, Sx, Sy, Sz, Sxx, Syy, Szz, Sxy, Sxz, Syz (cell area applied at the end)
  std::array<double, 10> acc{};
  for (int ix = 0; ix < n; ++ix) {
    const double px = lo.x() - o.x() + hx * (ix + 0.5);
    std::array<double, 10> row{};  // one column of lines, summed first (less rounding)
    for (int iy = 0; iy < n; ++iy) {
      const double py = lo.y() - o.y() + hy * (iy + 0.5);
      cut.clear();
      for (std::size_t i = 0; i < k; ++i) {
        const double dx = px - c[i].x(), dy = py - c[i].y();
        const double rho2 = dx * dx + dy * dy;
        if (rho2 < r2[i]) {
          const double half = std::sqrt(r2[i] - rho2);
          cut.emplace_back(c[i].z() - half, c[i].z() + half);
        }
      }
      if (cut.empty()) continue;
      std::sort(cut.begin(), cut.end());
      double L = 0, Z1 = 0, Z2 = 0;
      auto add = [&](double z0, double z1) {
        const double len = z1 - z0;
        L += len;
        Z1 += 0.5 * len * (z1 + z0);
        Z2 += len * (z0 * z0 + z0 * z1 + z1 * z1) / 3.0;
      };
      double a = cut[0].first, b = cut[0].second;
      for (std::size_t j = 1; j < cut.size(); ++j) {
        if (cut[j].first > b) {
          add(a, b);
          a = cut[j].first;
          b = cut[j].second;
        } else {
          b = std::max(b, cut[j].second);
        }
      }
      add(a, b);
      row[0] += L;
      row[1] += px * L;
      row[2] += py * L;
      row[3] += Z1;
      row[4] += px * px * L;
      row[5] += py * py * L;
      row[6] += Z2;
      row[7] += px * py * L;
      row[8] += px * Z1;
      row[9] += py * Z1;
    }
    for (int q = 0; q < 10; ++q) acc[q] += row[q];
  }
  const double cell = hx * hy;
  for (double& v : acc) v *= cell;

  UnionMassProperties out;
  out.volume = acc[0];
  const Vec3 g(acc[1] / acc[0], acc[2] / acc[0], acc[3] / acc[0]);  // relative to o
  out.centre_of_mass = o + g;
  Mat3 S;  // second moments about the centre of mass
  S << acc[4], acc[7], acc[8], acc[7], acc[5], acc[9], acc[8], acc[9], acc[6];
  S -= acc[0] * g * g.transpose();
  out.inertia = S.trace() * Mat3::Identity() - S;
  const Eigen::SelfAdjointEigenSolver<Mat3> es(out.inertia);
  out.principal_moments = es.eigenvalues();
  out.principal_axes = es.eigenvectors();
  if (out.principal_axes.determinant() < 0) out.principal_axes.col(2) *= -1.0;
  return out;
}

// --------------------------------------------------------------------------- enclosing sphere

namespace {

double reach(const std::vector<MemberSphere>& members, const Vec3& c) {
  double f = 0;
  for (const MemberSphere& m : members) f = std::max(f, (c - m.centre).norm() + m.radius);
  return f;
}

double farthest_reach(const gsl_vector* v, void* params) {
  const auto& members = *static_cast<const std::vector<MemberSphere>*>(params);
  return reach(members, Vec3(gsl_vector_get(v, 0), gsl_vector_get(v, 1), gsl_vector_get(v, 2)));
}

struct GslVectorFree {
  void operator()(gsl_vector* v) const { gsl_vector_free(v); }
};
struct GslMinimizerFree {
  void operator()(gsl_multimin_fminimizer* s) const { gsl_multimin_fminimizer_free(s); }
};

// One Nelder-Mead run from `start` with initial steps `step`, until the
// simplex is smaller than `size_tol` (or no progress is possible).
Vec3 nelder_mead(const std::vector<MemberSphere>& members, const Vec3& start, double step, double size_tol) {
  gsl_multimin_function fn;
  fn.f = &farthest_reach;
  fn.n = 3;
  fn.params = const_cast<std::vector<MemberSphere>*>(&members);
  std::unique_ptr<gsl_vector, GslVectorFree> x(gsl_vector_alloc(3)), steps(gsl_vector_alloc(3));
  for (int i = 0; i < 3; ++i) gsl_vector_set(x.get(), i, start[i]);
  gsl_vector_set_all(steps.get(), step);
  std::unique_ptr<gsl_multimin_fminimizer, GslMinimizerFree> s(
      gsl_multimin_fminimizer_alloc(gsl_multimin_fminimizer_nmsimplex2, 3));
  gsl_multimin_fminimizer_set(s.get(), &fn, x.get(), steps.get());
  // Stop when the simplex is below size_tol, or when the best value has not
  // dropped for `patience` iterations: along directions in which the max is
  // flat to second order (a ridge, e.g. across the axis of a chain) f cannot
  // resolve the centre below ~sqrt(epsilon), and the simplex stops shrinking.
  const int patience = 200;
  double best_f = gsl_multimin_fminimizer_minimum(s.get());
  int since_progress = 0;
  for (int iter = 0; iter < 100000; ++iter) {
    if (gsl_multimin_fminimizer_iterate(s.get()) != GSL_SUCCESS) break;
    if (gsl_multimin_fminimizer_size(s.get()) < size_tol) break;
    const double f = gsl_multimin_fminimizer_minimum(s.get());
    if (f < best_f) {
      best_f = f;
      since_progress = 0;
    } else if (++since_progress >= patience) {
      break;
    }
  }
  const gsl_vector* best = gsl_multimin_fminimizer_x(s.get());
  return Vec3(gsl_vector_get(best, 0), gsl_vector_get(best, 1), gsl_vector_get(best, 2));
}

}  // namespace

EnclosingSphere enclosing_sphere(const std::vector<MemberSphere>& members) {
  check_members(members, "enclosing_sphere");
  if (members.size() == 1) return {members[0].centre, members[0].radius};
  const auto [lo, hi] = bounding_box(members);
  Vec3 c = 0.5 * (lo + hi);
  double R = reach(members, c);
  const double scale = R;  // the box-centre guess: within a factor sqrt(3) of the answer
  // A first run with a large simplex, then restarts from the point found
  // (a fresh simplex escapes a collapse onto a ridge of the max function),
  // for as long as a restart still improves the radius (at least once).
  double step = 0.25 * scale;
  for (int run = 0; run < 8; ++run) {
    const Vec3 next = nelder_mead(members, c, step, 1e-12 * scale);
    const double Rn = reach(members, next);
    const bool improved = Rn < R;
    if (improved) {
      c = next;
      R = Rn;
    }
    if (run >= 1 && !improved) break;  // a restart found nothing better: converged
    step = 0.05 * scale;
  }
  return {c, R};
}

// --------------------------------------------------------------------------- convex hull

std::vector<Vec3> fibonacci_sphere(int n) {
  if (n < 4) throw SceneError("fibonacci_sphere: need at least 4 points");
  std::vector<Vec3> d(static_cast<std::size_t>(n));
  const double golden = kPi * (1.0 + std::sqrt(5.0));
  for (int k = 0; k < n; ++k) {
    const double i = k + 0.5;
    const double z = 1.0 - 2.0 * i / n;
    const double phi = golden * i;
    const double s = std::sqrt(std::max(0.0, 1.0 - z * z));
    d[static_cast<std::size_t>(k)] = Vec3(s * std::cos(phi), s * std::sin(phi), z);
  }
  return d;
}

namespace {

// Convex hull of `points` with Qhull (reentrant API): its volume, and the
// smallest distance of a facet plane from the origin.
struct HullResult {
  double volume = 0;
  double min_plane_distance = 0;
};

HullResult qhull(const std::vector<Vec3>& points) {
  if (points.size() < 4) throw SceneError("convex hull: need at least 4 points");
  std::vector<coordT> coords;
  coords.reserve(3 * points.size());
  for (const Vec3& p : points) coords.insert(coords.end(), {p.x(), p.y(), p.z()});
  auto qh_storage = std::make_unique<qhT>();
  qhT* qh = qh_storage.get();
  QHULL_LIB_CHECK
  qh_zero(qh, stderr);
  char options[] = "qhull Qt";
  const int status =
      qh_new_qhull(qh, 3, static_cast<int>(points.size()), coords.data(), False, options, nullptr, stderr);
  HullResult out;
  if (status == 0) {
    qh_getarea(qh, qh->facet_list);
    out.volume = qh->totvol;
    double dmin = std::numeric_limits<double>::infinity();
    facetT* facet;
    FORALLfacets { dmin = std::min(dmin, -facet->offset); }
    out.min_plane_distance = dmin;
  }
  qh_freeqhull(qh, !qh_ALL);
  int curlong = 0, totlong = 0;
  qh_memfreeshort(qh, &curlong, &totlong);
  if (status != 0) throw SimulationError("convex hull: Qhull failed (exit code " + std::to_string(status) + ")");
  return out;
}

}  // namespace

double covering_cosine(const std::vector<Vec3>& directions) { return qhull(directions).min_plane_distance; }

namespace {
// covering_cosine(fibonacci_sphere(n)), computed once per n.
double fibonacci_covering_cosine(int n) {
  static std::mutex mutex;
  static std::map<int, double> cache;
  const std::lock_guard<std::mutex> lock(mutex);
  const auto it = cache.find(n);
  if (it != cache.end()) return it->second;
  const double c = covering_cosine(fibonacci_sphere(n));
  cache.emplace(n, c);
  return c;
}
}  // namespace

HullVolumeBracket convex_hull_volume_bracket(const std::vector<MemberSphere>& members, int points_per_sphere) {
  check_members(members, "convex_hull_volume");
  const std::vector<Vec3> d = fibonacci_sphere(points_per_sphere);
  const double cos_t = fibonacci_covering_cosine(points_per_sphere);
  // The polytope of the points x_i + scale r_i d_j; a point strictly inside
  // another member sphere of radius keep_depth r_j lies inside that sphere's
  // own polytope, so dropping it changes nothing.
  auto polytope = [&](double scale, double keep_depth) {
    std::vector<Vec3> pts;
    pts.reserve(members.size() * d.size());
    for (std::size_t i = 0; i < members.size(); ++i) {
      for (const Vec3& u : d) {
        const Vec3 p = members[i].centre + (scale * members[i].radius) * u;
        bool inside = false;
        for (std::size_t j = 0; j < members.size() && !inside; ++j)
          inside = j != i && (p - members[j].centre).norm() < keep_depth * members[j].radius;
        if (!inside) pts.push_back(p);
      }
    }
    return qhull(pts).volume;
  };
  HullVolumeBracket b;
  b.lower = polytope(1.0, cos_t);
  b.upper = polytope(1.0 / cos_t, 1.0);
  b.volume = 0.5 * (b.lower + b.upper);
  return b;
}

double convex_hull_volume(const std::vector<MemberSphere>& members, int points_per_sphere) {
  return convex_hull_volume_bracket(members, points_per_sphere).volume;
}

// --------------------------------------------------------------------------- axes and indexes

double width_along(const std::vector<MemberSphere>& members, const Vec3& u) {
  check_members(members, "width_along");
  const Vec3 e = u.normalized();
  double top = -std::numeric_limits<double>::infinity(), bottom = std::numeric_limits<double>::infinity();
  for (const MemberSphere& m : members) {
    const double p = m.centre.dot(e);
    top = std::max(top, p + m.radius);
    bottom = std::min(bottom, p - m.radius);
  }
  return top - bottom;
}

namespace {

using Basis = Eigen::Matrix<double, 3, Eigen::Dynamic>;

// The unit vector of span(basis) along which the union is widest: the width
// along u is max_ij (x_i - x_j).u + r_i + r_j, whose maximum over the unit
// vectors of the subspace with projector P is max_ij |P (x_i - x_j)| + r_i + r_j,
// attained at u = P (x_i - x_j) / |...|. Ties go to the first pair in index
// order (i major); if the widest pair has no extent in the subspace (one
// sphere, or centres on a line across it), any direction will do: basis col 0.
Vec3 widest_pair_direction(const std::vector<MemberSphere>& members, const Basis& basis) {
  const Mat3 P = basis * basis.transpose();
  const std::size_t k = members.size();
  double wmax = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < k; ++i)
    for (std::size_t j = 0; j < k; ++j)
      wmax =
          std::max(wmax, (P * (members[i].centre - members[j].centre)).norm() + members[i].radius + members[j].radius);
  for (std::size_t i = 0; i < k; ++i) {
    for (std::size_t j = 0; j < k; ++j) {
      const Vec3 d = P * (members[i].centre - members[j].centre);
      const double nd = d.norm();
      const double w = nd + members[i].radius + members[j].radius;
      if (w >= wmax - 1e-12 * wmax && nd > 1e-9 * wmax) return d / nd;
    }
  }
  return basis.col(0);
}

}  // namespace

Mat3 principal_frame(const std::vector<MemberSphere>& members, const Mat3& inertia, double rtol) {
  check_members(members, "principal_frame");
  const Eigen::SelfAdjointEigenSolver<Mat3> es(inertia);
  const Vec3 w = es.eigenvalues();
  const Mat3 v = es.eigenvectors();
  const double wmax = w.cwiseAbs().maxCoeff();
  std::vector<std::vector<int>> groups;
  for (int i = 0; i < 3; ++i) {
    if (!groups.empty() && std::abs(w[i] - w[groups.back().back()]) <= rtol * wmax)
      groups.back().push_back(i);
    else
      groups.push_back({i});
  }
  Mat3 R;
  int col = 0;
  for (const std::vector<int>& g : groups) {
    Basis basis(3, static_cast<Eigen::Index>(g.size()));
    for (std::size_t q = 0; q < g.size(); ++q) basis.col(static_cast<Eigen::Index>(q)) = v.col(g[q]);
    while (basis.cols() > 1) {
      const Vec3 u = widest_pair_direction(members, basis);
      R.col(col++) = u;
      // the rest of the eigenspace: the orthogonal complement of u in span(basis)
      const Basis rest = basis - u * (u.transpose() * basis);
      const Eigen::JacobiSVD<Basis> svd(rest, Eigen::ComputeThinU);
      basis = svd.matrixU().leftCols(basis.cols() - 1);
    }
    R.col(col++) = basis.col(0);
  }
  if (R.determinant() < 0) R.col(2) *= -1.0;
  return R;
}

ShapeIndexes shape_indexes(const std::vector<MemberSphere>& members, const UnionMassProperties& mass,
                           int points_per_sphere) {
  const Mat3 axes = principal_frame(members, mass.inertia);
  Vec3 e;
  for (int j = 0; j < 3; ++j) e[j] = width_along(members, axes.col(j));
  const EnclosingSphere enc = enclosing_sphere(members);
  ShapeIndexes ix;
  ix.a = e.maxCoeff() / e.minCoeff();
  ix.c1 = 4.0 / 3.0 * kPi * enc.radius * enc.radius * enc.radius / mass.volume;
  ix.c2 = convex_hull_volume(members, points_per_sphere) / mass.volume;
  return ix;
}

ShapeIndexes shape_indexes(const std::vector<MemberSphere>& members) {
  return shape_indexes(members, union_mass_properties(members));
}

// --------------------------------------------------------------------------- the library

namespace {

constexpr const char* kSource = "cluster_shapes.yaml (compiled in)";

std::string mark(const YAML::Node& node) {
  const YAML::Mark m = node.Mark();
  return m.line >= 0 ? std::string(kSource) + " line " + std::to_string(m.line + 1) : std::string(kSource);
}

YAML::Node required(const YAML::Node& parent, const std::string& key, const std::string& where) {
  const YAML::Node n = parent[key];
  if (!n) throw SceneError(mark(parent) + ": " + where + ": missing key '" + key + "'");
  return n;
}

void read_target(const YAML::Node& node, const std::string& where, double& a, double& c1, double& c2) {
  const YAML::Node t = required(node, "target", where);
  a = required(t, "a", where + ".target").as<double>();
  c1 = required(t, "c1", where + ".target").as<double>();
  c2 = required(t, "c2", where + ".target").as<double>();
}

template <class T>
std::string known_names(const std::vector<T>& items) {
  std::string s;
  for (const T& x : items) s += (s.empty() ? "" : ", ") + x.name;
  return s;
}

}  // namespace

std::string_view ShapeLibrary::embedded_yaml() { return std::string_view(embedded::kClusterShapesYaml); }

ShapeLibrary::ShapeLibrary() {
  YAML::Node root;
  try {
    root = YAML::Load(std::string(embedded_yaml()));
    const YAML::Node shapes = required(root, "shapes", "top level");
    if (!shapes.IsMap()) throw SceneError(mark(shapes) + ": 'shapes' must be a map");
    for (const auto& entry : shapes) {
      ClusterShape s;
      s.name = entry.first.as<std::string>();
      const YAML::Node& node = entry.second;
      const std::string where = "shapes." + s.name;
      if (node["description"]) s.description = node["description"].as<std::string>();
      const YAML::Node spheres = required(node, "spheres", where);
      if (!spheres.IsSequence() || spheres.size() == 0)
        throw SceneError(mark(spheres) + ": " + where + ".spheres must be a non-empty list");
      for (const YAML::Node& row : spheres) {
        if (!row.IsSequence() || row.size() != 4)
          throw SceneError(mark(row) + ": " + where + ".spheres: each sphere is [x, y, z, r]");
        MemberSphere m;
        m.centre = Vec3(row[0].as<double>(), row[1].as<double>(), row[2].as<double>());
        m.radius = row[3].as<double>();
        if (!(m.radius > 0)) throw SceneError(mark(row) + ": " + where + ".spheres: radius must be positive");
        s.members.push_back(m);
      }
      read_target(node, where, s.target_a, s.target_c1, s.target_c2);
      for (const ClusterShape& other : shapes_)
        if (other.name == s.name) throw SceneError(mark(node) + ": shape '" + s.name + "' defined twice");
      shapes_.push_back(std::move(s));
    }
    const YAML::Node mixtures = required(root, "mixtures", "top level");
    if (!mixtures.IsMap()) throw SceneError(mark(mixtures) + ": 'mixtures' must be a map");
    for (const auto& entry : mixtures) {
      ShapeMixture m;
      m.name = entry.first.as<std::string>();
      const YAML::Node& node = entry.second;
      const std::string where = "mixtures." + m.name;
      const YAML::Node list = required(node, "shapes", where);
      if (!list.IsSequence() || list.size() == 0)
        throw SceneError(mark(list) + ": " + where + ".shapes must be a non-empty list");
      for (const YAML::Node& n : list) {
        const std::string name = n.as<std::string>();
        if (std::none_of(shapes_.begin(), shapes_.end(), [&](const ClusterShape& s) { return s.name == name; }))
          throw SceneError(mark(n) + ": " + where + ": unknown cluster shape '" + name + "'");
        m.shapes.push_back(name);
      }
      read_target(node, where, m.target_a, m.target_c1, m.target_c2);
      mixtures_.push_back(std::move(m));
    }
  } catch (const YAML::Exception& e) {
    throw SceneError(std::string(kSource) + ": " + e.what());
  }
  // The stored volumes and indexes are not used: everything is computed
  // from the members. The file's coordinates are rounded to 6 decimals,
  // which leaves the grain diameter 1 only to ~1e-6 (shape f: 1 + 1.3e-6);
  // the members are rescaled so that it is 1 to the enclosing sphere's
  // accuracy (the indexes do not depend on the scale).
  for (std::size_t k = 0; k < shapes_.size(); ++k) {
    ClusterShape& s = shapes_[k];
    const double d = 2.0 * enclosing_sphere(s.members).radius;
    if (std::abs(d - 1.0) > 1e-4)
      throw SceneError(std::string(kSource) + ": shape '" + s.name +
                       "' is not at unit grain diameter (enclosing diameter " + std::to_string(d) + ")");
    for (MemberSphere& m : s.members) {
      m.centre /= d;
      m.radius /= d;
    }
    // An identical cluster (C6 = c) shares the computed properties.
    const auto same =
        std::find_if(shapes_.begin(), shapes_.begin() + static_cast<std::ptrdiff_t>(k), [&](const ClusterShape& o) {
          return o.members.size() == s.members.size() &&
                 std::equal(o.members.begin(), o.members.end(), s.members.begin(),
                            [](const MemberSphere& p, const MemberSphere& q) {
                              return p.centre == q.centre && p.radius == q.radius;
                            });
        });
    if (same != shapes_.begin() + static_cast<std::ptrdiff_t>(k)) s.computed_ = same->computed_;
  }
}

const UnionMassProperties& ClusterShape::mass() const {
  std::call_once(computed_->mass_once, [&] { computed_->mass = union_mass_properties(members); });
  return computed_->mass;
}

const ShapeIndexes& ClusterShape::indexes() const {
  std::call_once(computed_->indexes_once, [&] { computed_->indexes = shape_indexes(members, mass()); });
  return computed_->indexes;
}

const ShapeLibrary& ShapeLibrary::instance() {
  static const ShapeLibrary library;  // built on first use; thread-safe (C++11 magic static)
  return library;
}

const ClusterShape& ShapeLibrary::shape(const std::string& name) const {
  for (const ClusterShape& s : shapes_)
    if (s.name == name) return s;
  throw SceneError("unknown cluster shape '" + name + "' (known: " + known_names(shapes_) + ")");
}

const ShapeMixture& ShapeLibrary::mixture(const std::string& name) const {
  for (const ShapeMixture& m : mixtures_)
    if (m.name == name) return m;
  throw SceneError("unknown shape mixture '" + name + "' (known: " + known_names(mixtures_) + ")");
}

ShapeIndexes ShapeLibrary::mixture_indexes(const ShapeMixture& m) const {
  ShapeIndexes mean{0, 0, 0};
  if (m.shapes.empty()) return ShapeIndexes{};
  for (const std::string& name : m.shapes) {
    const ShapeIndexes& ix = shape(name).indexes();
    mean.a += ix.a;
    mean.c1 += ix.c1;
    mean.c2 += ix.c2;
  }
  const double k = static_cast<double>(m.shapes.size());
  mean.a /= k;
  mean.c1 /= k;
  mean.c2 /= k;
  return mean;
}

std::string ShapeLibrary::index_table_csv() const {
  std::string out = "shape,a,c1,c2\n";
  auto row = [&](const std::string& name, const ShapeIndexes& ix) {
    char buf[128];
    std::snprintf(buf, sizeof buf, ",%.4f,%.4f,%.4f\n", ix.a, ix.c1, ix.c2);
    out += name + buf;
  };
  for (const ClusterShape& s : shapes_) row(s.name, s.indexes());
  for (const ShapeMixture& m : mixtures_) row(m.name, mixture_indexes(m));
  return out;
}

}  // namespace triax
