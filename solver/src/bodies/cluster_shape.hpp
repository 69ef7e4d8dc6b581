// Rigid clusters of overlapping spheres (model 1 of the paper): the geometry
// of one shape, its mass properties as the UNION of its members, and its
// shape indexes (aspect a, convexities c1 and c2).
//
// A shape is stored at unit grain diameter: the grain diameter d of a cluster
// is the diameter of its smallest enclosing sphere (what the grading's d
// means for a cluster); a grain of diameter d scales lengths by d.
#pragma once

#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <vector>

#include "../core/core_types.hpp"

namespace triax {

struct MemberSphere {
  Vec3 centre;  // body frame
  double radius = 0;
};

// Mass properties of the union of the members at unit density.
struct UnionMassProperties {
  double volume = 0;       // overlaps counted once
  Vec3 centre_of_mass;     // in the frame of the given members
  Mat3 inertia;            // about the centre of mass, unit density
  Vec3 principal_moments;  // ascending eigenvalues of `inertia`
  Mat3 principal_axes;     // columns: the eigenvectors, right-handed
};

// Exact line integrals along z of the union of intervals each member cuts
// from a line, midpoint rule on an n x n grid of lines over the bounding box
// in x and y. Relative error below 1e-4 at n = 480 for the library shapes
// (tested against the closed form of two overlapping spheres).
UnionMassProperties union_mass_properties(const std::vector<MemberSphere>& members, int n = 480);

// Smallest sphere enclosing every member (GSL Nelder-Mead on the max of
// |c - c_i| + r_i, started from the bounding-box centre).
struct EnclosingSphere {
  Vec3 centre;
  double radius = 0;
};
EnclosingSphere enclosing_sphere(const std::vector<MemberSphere>& members);

// Volume of the convex hull of the union (Qhull on points spread over every
// member's surface; `points_per_sphere` controls the error, which is below
// 1e-3 relative at the default).
double convex_hull_volume(const std::vector<MemberSphere>& members, int points_per_sphere = 4000);

// The bracket behind convex_hull_volume (as hull_volume in shapes.py): the
// hull of the points x_i + r_i d_j (inscribed, `lower`) and of the points
// x_i + (r_i / cos t) d_j (circumscribed, `upper`), where d_j are the
// Fibonacci directions and t their covering radius; `volume` is the midpoint.
struct HullVolumeBracket {
  double volume = 0, lower = 0, upper = 0;
  double rel_error() const { return 0.5 * (upper - lower) / volume; }  // strict bound
};
HullVolumeBracket convex_hull_volume_bracket(const std::vector<MemberSphere>& members, int points_per_sphere = 4000);

// `n` nearly uniform unit vectors on a golden-angle spiral (deterministic),
// and the cosine of their covering radius (every unit vector lies within
// that angle of one of them).
std::vector<Vec3> fibonacci_sphere(int n);
double covering_cosine(const std::vector<Vec3>& directions);

// Caliper width of the union along the unit direction u.
double width_along(const std::vector<MemberSphere>& members, const Vec3& u);

struct ShapeIndexes {
  double a = 1;   // aspect: largest / smallest caliper width along the principal axes of inertia
  double c1 = 1;  // volume of the smallest enclosing sphere / union volume
  double c2 = 1;  // volume of the convex hull / union volume
};
// Measuring rule of a: the widths along the three principal axes of inertia;
// where principal moments coincide (relative 1e-3) the axes within the
// degenerate eigenspace are chosen widest first (the widest direction in it,
// then the widest orthogonal to that), as in python/triaxdem/shapes.py.
ShapeIndexes shape_indexes(const std::vector<MemberSphere>& members);
// The same with the union's mass properties already computed.
ShapeIndexes shape_indexes(const std::vector<MemberSphere>& members, const UnionMassProperties& mass,
                           int points_per_sphere = 4000);

// The axes a is measured along (columns, right-handed): the eigenvectors of
// `inertia` in ascending order of the moments, with every degenerate
// eigenspace (moments equal to `rtol` of the largest) laid along the widest
// directions of the union as described above.
Mat3 principal_frame(const std::vector<MemberSphere>& members, const Mat3& inertia, double rtol = 1e-3);

// One shape of the library, normalised: origin at the centre of mass of the
// union, axes the principal axes, grain (enclosing) diameter 1.
struct ClusterShape {
  std::string name;  // "a".."i" (Table I); "C6" is shape c
  std::string description;
  std::vector<MemberSphere> members;
  double target_a = 0, target_c1 = 0, target_c2 = 0;  // Table I

  // Computed from the members on first use, once (thread-safe): a scene
  // pays only for the shapes it uses (all of them cost about 1.5 s, most of
  // it the convex hulls of the indexes).
  const UnionMassProperties& mass() const;  // at unit diameter and unit density
  const ShapeIndexes& indexes() const;

 private:
  friend class ShapeLibrary;
  struct Computed {
    std::once_flag mass_once, indexes_once;
    UnionMassProperties mass;
    ShapeIndexes indexes;
  };
  // Shared by identical shapes (C6 and c).
  std::shared_ptr<Computed> computed_ = std::make_shared<Computed>();
};

struct ShapeMixture {
  std::string name;                                   // "A", "B", "C"
  std::vector<std::string> shapes;                    // equal parts by number of grains
  double target_a = 0, target_c1 = 0, target_c2 = 0;  // Table I mixture rows
};

// The library of solver/shapes/cluster_shapes.yaml, compiled into the
// solver; mass properties and indexes computed once per shape, on first use.
class ShapeLibrary {
 public:
  static const ShapeLibrary& instance();
  const ClusterShape& shape(const std::string& name) const;  // throws SceneError on an unknown name
  const std::vector<ClusterShape>& shapes() const { return shapes_; }
  const std::vector<ShapeMixture>& mixtures() const { return mixtures_; }
  const ShapeMixture& mixture(const std::string& name) const;
  // Mean indexes of a mixture (number-weighted).
  ShapeIndexes mixture_indexes(const ShapeMixture& m) const;

  // The CSV of `triax shapes`: header "shape,a,c1,c2", rows a..i, C6, A, B, C.
  std::string index_table_csv() const;

  // The text of solver/shapes/cluster_shapes.yaml as embedded at build time.
  static std::string_view embedded_yaml();

 private:
  ShapeLibrary();
  std::vector<ClusterShape> shapes_;
  std::vector<ShapeMixture> mixtures_;
};

}  // namespace triax
