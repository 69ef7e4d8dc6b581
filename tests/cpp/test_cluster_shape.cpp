// Cluster shapes (bodies/cluster_shape.hpp): the union's mass properties, the
// enclosing sphere and the convex hull against closed forms, and the compiled-in
// library against Table I and against the numbers stored in
// solver/shapes/cluster_shapes.yaml (computed there by python/triaxdem/shapes.py).
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "bodies/cluster_shape.hpp"

using namespace triax;

namespace {

constexpr double kBall = 4.0 / 3.0 * kPi;  // volume of the unit ball

double rel(double x, double ref) { return std::abs(x - ref) / std::abs(ref); }

MemberSphere sphere(double x, double y, double z, double r) { return MemberSphere{Vec3(x, y, z), r}; }

// A fixed, generic rotation.
Mat3 some_rotation() {
  return Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()).toRotationMatrix() *
         Eigen::AngleAxisd(-1.1, Vec3(-2, 0.5, 1).normalized()).toRotationMatrix();
}

// Polynomials in one variable, for exact integrals of the closed forms.
using Poly = std::vector<double>;  // coefficients, lowest degree first
Poly operator*(const Poly& p, const Poly& q) {
  Poly out(p.size() + q.size() - 1, 0.0);
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = 0; j < q.size(); ++j) out[i + j] += p[i] * q[j];
  return out;
}
Poly operator+(Poly p, const Poly& q) {
  if (q.size() > p.size()) p.resize(q.size(), 0.0);
  for (std::size_t i = 0; i < q.size(); ++i) p[i] += q[i];
  return p;
}
Poly operator*(double a, Poly p) {
  for (double& c : p) c *= a;
  return p;
}
double integral(const Poly& p, double lo, double hi) {
  double s = 0;
  for (std::size_t i = 0; i < p.size(); ++i)
    s += p[i] * (std::pow(hi, static_cast<double>(i + 1)) - std::pow(lo, static_cast<double>(i + 1))) /
         static_cast<double>(i + 1);
  return s;
}

// Union of two spheres of radius r at distance s < 2r along x, about its
// centre of mass: a solid of revolution whose section radius at x is
// R(x)^2 = r^2 - (|x| - s/2)^2 for |x| <= s/2 + r. With t = |x| - s/2 and
// the two mirror halves: V = 2 int pi R^2, Ixx = 2 int (pi/2) R^4,
// Iyy = Izz = 2 int (pi/4 R^4 + pi R^2 x^2), t from -s/2 to r.
struct Revolution {
  double volume, ixx, iyy;
};
Revolution two_sphere_union(double r, double s) {
  const Poly R2{r * r, 0.0, -1.0};  // r^2 - t^2
  const Poly x{0.5 * s, 1.0};       // x = t + s/2
  const Poly R4 = R2 * R2;
  const double lo = -0.5 * s, hi = r;
  Revolution out;
  out.volume = 2.0 * integral(kPi * R2, lo, hi);
  out.ixx = 2.0 * integral(0.5 * kPi * R4, lo, hi);
  out.iyy = 2.0 * integral(0.25 * kPi * R4 + kPi * (R2 * x * x), lo, hi);
  return out;
}

// The YAML as stored (the numbers the Python code computed).
YAML::Node stored_yaml() { return YAML::Load(std::string(ShapeLibrary::embedded_yaml())); }

std::vector<std::string> table_order() { return {"a", "b", "c", "d", "e", "f", "g", "h", "i", "C6"}; }

}  // namespace

// ------------------------------------------------------------------ closed forms

TEST(ClusterShape, SingleSphereGivesOnes) {
  const double r = 0.7;
  const std::vector<MemberSphere> m{sphere(0.3, -0.2, 0.1, r)};
  const UnionMassProperties u = union_mass_properties(m);
  const double V = kBall * r * r * r;
  EXPECT_LT(rel(u.volume, V), 2e-5);
  EXPECT_LT((u.centre_of_mass - Vec3(0.3, -0.2, 0.1)).norm(), 1e-9);
  const double I = 0.4 * V * r * r;  // (2/5) m r^2
  for (int a = 0; a < 3; ++a) {
    EXPECT_LT(rel(u.inertia(a, a), I), 1e-4) << a;
    EXPECT_LT(rel(u.principal_moments[a], I), 1e-4) << a;
    for (int b = 0; b < 3; ++b)
      if (a != b) {
        EXPECT_LT(std::abs(u.inertia(a, b)), 1e-6 * I) << a << b;
      }
  }
  EXPECT_NEAR(u.principal_axes.determinant(), 1.0, 1e-12);
  EXPECT_TRUE((u.principal_axes.transpose() * u.principal_axes).isIdentity(1e-12));

  const EnclosingSphere e = enclosing_sphere(m);
  EXPECT_EQ(e.radius, r);
  EXPECT_EQ(e.centre, Vec3(0.3, -0.2, 0.1));

  const HullVolumeBracket h = convex_hull_volume_bracket(m);
  EXPECT_LT(h.lower, V);
  EXPECT_GT(h.upper, V);
  EXPECT_LT(rel(h.volume, V), 1e-3);
  EXPECT_EQ(convex_hull_volume(m), h.volume);

  const ShapeIndexes ix = shape_indexes(m);
  EXPECT_NEAR(ix.a, 1.0, 1e-12);
  EXPECT_NEAR(ix.c1, 1.0, 1e-3);
  EXPECT_NEAR(ix.c2, 1.0, 1e-3);
}

TEST(ClusterShape, TwoTouchingEqualSpheres) {
  const double r = 0.8;
  const std::vector<MemberSphere> m{sphere(0, 0, 0, r), sphere(2 * r, 0, 0, r)};
  const double union_volume = 2.0 * kBall * r * r * r;                   // (8/3) pi r^3
  const double hull_volume = kBall * r * r * r + kPi * r * r * (2 * r);  // (10/3) pi r^3
  const UnionMassProperties u = union_mass_properties(m);
  EXPECT_LT(rel(u.volume, union_volume), 1e-4);
  EXPECT_LT((u.centre_of_mass - Vec3(r, 0, 0)).norm(), 1e-9);

  const EnclosingSphere e = enclosing_sphere(m);
  EXPECT_LT(rel(e.radius, 2 * r), 1e-10);
  EXPECT_LT((e.centre - Vec3(r, 0, 0)).norm(), 1e-6 * r);

  const HullVolumeBracket h = convex_hull_volume_bracket(m);
  EXPECT_LT(h.lower, hull_volume);  // the bracket is strict
  EXPECT_GT(h.upper, hull_volume);
  EXPECT_LT(rel(h.volume, hull_volume), 1e-3);

  const ShapeIndexes ix = shape_indexes(m);
  EXPECT_NEAR(ix.a, 2.0, 1e-3);  // length 4r over width 2r
  EXPECT_NEAR(ix.c1, 4.0, 1e-3 * 4.0);
  EXPECT_NEAR(ix.c2, 1.25, 1e-3 * 1.25);
}

TEST(ClusterShape, TwoOverlappingEqualSpheresMatchTheSolidOfRevolution) {
  const double r = 0.6;
  const Vec3 offset(0.25, -0.4, 1.3);  // away from the origin: the moments are about the centre of mass
  for (double s_over_r : {0.4, 1.0, 1.7}) {
    const double s = s_over_r * r;
    const std::vector<MemberSphere> m{MemberSphere{offset + Vec3(-0.5 * s, 0, 0), r},
                                      MemberSphere{offset + Vec3(0.5 * s, 0, 0), r}};
    const Revolution exact = two_sphere_union(r, s);
    // the closed form agrees with the ball-minus-lens formula for the volume
    const double cap = r - 0.5 * s;
    ASSERT_LT(rel(exact.volume, 2 * kBall * r * r * r - 2 * kPi * cap * cap * (3 * r - cap) / 3), 1e-13);

    const UnionMassProperties u = union_mass_properties(m);  // default n = 480
    SCOPED_TRACE("s/r = " + std::to_string(s_over_r));
    EXPECT_LT(rel(u.volume, exact.volume), 2e-4);
    EXPECT_LT((u.centre_of_mass - offset).norm(), 1e-9);
    EXPECT_LT(rel(u.inertia(0, 0), exact.ixx), 2e-4);
    EXPECT_LT(rel(u.inertia(1, 1), exact.iyy), 2e-4);
    EXPECT_LT(rel(u.inertia(2, 2), exact.iyy), 2e-4);
    // ascending: the axis of revolution has the smallest moment
    EXPECT_LT(rel(u.principal_moments[0], exact.ixx), 2e-4);
    EXPECT_LT(rel(u.principal_moments[1], exact.iyy), 2e-4);
    EXPECT_LT(rel(u.principal_moments[2], exact.iyy), 2e-4);
    EXPECT_GT(std::abs(u.principal_axes(0, 0)), 1.0 - 1e-9);
    EXPECT_NEAR(u.principal_axes.determinant(), 1.0, 1e-12);
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b)
        if (a != b) {
          EXPECT_LT(std::abs(u.inertia(a, b)), 1e-6 * exact.iyy) << a << b;
        }

    // the midpoint rule converges: a finer grid is closer
    const double err_120 = rel(union_mass_properties(m, 120).volume, exact.volume);
    const double err_480 = rel(u.volume, exact.volume);
    EXPECT_LT(err_480, err_120);
    const double ierr_120 = rel(union_mass_properties(m, 120).inertia(1, 1), exact.iyy);
    const double ierr_480 = rel(u.inertia(1, 1), exact.iyy);
    EXPECT_LT(ierr_480, ierr_120);
    std::printf("two spheres s/r = %.1f: volume error %.2e (n=120), %.2e (n=480); Iyy error %.2e, %.2e\n", s_over_r,
                err_120, err_480, ierr_120, ierr_480);
  }
}

TEST(ClusterShape, EnclosingSphereOfSpheresOnALine) {
  // along u from p: spheres at t = 0 (r 1), 2 (r 0.5), 5 (r 2): the ends
  // reach t = -1 and t = 7, so the answer is t = 3, radius 4.
  const Vec3 p(0.3, -1.2, 2.0);
  const Vec3 u = Vec3(1, 2, 2) / 3.0;
  const std::vector<MemberSphere> m{MemberSphere{p + 2.0 * u, 0.5}, MemberSphere{p + 5.0 * u, 2.0},
                                    MemberSphere{p, 1.0}};
  const EnclosingSphere e = enclosing_sphere(m);
  EXPECT_LT(rel(e.radius, 4.0), 1e-10);
  EXPECT_LT((e.centre - (p + 3.0 * u)).norm(), 1e-6);
}

TEST(ClusterShape, EnclosingSphereOfAnEquilateralTriangle) {
  // three equal spheres at the corners of an equilateral triangle of
  // circumradius rho (a tilted plane, off the origin): the centre is the
  // triangle's centre, the radius rho + r.
  const double rho = 1.0, r = 0.4;
  const Mat3 q = some_rotation();
  const Vec3 centre(-0.7, 0.2, 0.9);
  std::vector<MemberSphere> m;
  for (int k = 0; k < 3; ++k) {
    const double t = 2.0 * kPi * k / 3.0 + 0.3;
    m.push_back(MemberSphere{centre + q * Vec3(rho * std::cos(t), rho * std::sin(t), 0), r});
  }
  const EnclosingSphere e = enclosing_sphere(m);
  EXPECT_LT(rel(e.radius, rho + r), 1e-10);
  EXPECT_LT((e.centre - centre).norm(), 1e-6);
}

TEST(ClusterShape, EnclosingSphereIgnoresASphereInsideAnother) {
  const std::vector<MemberSphere> m{sphere(0.2, 0.1, 0, 0.3), sphere(0, 0, 0, 1.0)};
  const EnclosingSphere e = enclosing_sphere(m);
  EXPECT_LT(rel(e.radius, 1.0), 1e-10);
  EXPECT_LT(e.centre.norm(), 1e-6);
}

TEST(ClusterShape, AspectIndexDoesNotDependOnOrientation) {
  // the rule (principal axes, degenerate eigenspaces laid along the widest
  // directions) is intrinsic: rotating and moving a cluster changes nothing
  const ShapeLibrary& lib = ShapeLibrary::instance();
  const Mat3 q = some_rotation();
  const Vec3 shift(0.4, -0.3, 0.2);
  for (const std::string name : {"c", "d", "e", "g"}) {
    const ClusterShape& s = lib.shape(name);
    std::vector<MemberSphere> moved = s.members;
    for (MemberSphere& m : moved) m.centre = q * m.centre + shift;
    const ShapeIndexes ix = shape_indexes(moved);
    EXPECT_LT(rel(ix.a, s.indexes().a), 1e-4) << name;
    EXPECT_LT(rel(ix.c1, s.indexes().c1), 1e-4) << name;
    EXPECT_LT(rel(ix.c2, s.indexes().c2), 1e-3) << name;
    const Mat3 axes = principal_frame(moved, union_mass_properties(moved).inertia);
    EXPECT_NEAR(axes.determinant(), 1.0, 1e-9) << name;
  }
}

TEST(ClusterShape, OctahedralClusterHasAspectOneAlthoughFeretWidthsDiffer) {
  const ClusterShape& c6 = ShapeLibrary::instance().shape("C6");
  EXPECT_NEAR(c6.indexes().a, 1.0, 1e-9);
  // the width across two arms is smaller than along an arm
  const double diagonal = width_along(c6.members, Vec3(1, 1, 0));
  EXPECT_LT(diagonal, 0.9 * width_along(c6.members, Vec3::UnitX()));
  EXPECT_NEAR(width_along(c6.members, Vec3::UnitX()), 1.0, 1e-12);
  EXPECT_NEAR(diagonal, 0.25 * std::sqrt(2.0) + 0.5, 1e-12);
}

// ------------------------------------------------------------------ the library

TEST(ShapeLibrary, EmbeddedYamlIsTheFileOnDisk) {
  std::ifstream in(TRIAX_CLUSTER_SHAPES_YAML_FILE, std::ios::binary);
  ASSERT_TRUE(in) << TRIAX_CLUSTER_SHAPES_YAML_FILE;
  std::ostringstream text;
  text << in.rdbuf();
  EXPECT_EQ(std::string(ShapeLibrary::embedded_yaml()), text.str());
}

TEST(ShapeLibrary, HasTheShapesOfTableIInOrder) {
  const ShapeLibrary& lib = ShapeLibrary::instance();
  ASSERT_EQ(lib.shapes().size(), table_order().size());
  for (std::size_t k = 0; k < table_order().size(); ++k) EXPECT_EQ(lib.shapes()[k].name, table_order()[k]);
  ASSERT_EQ(lib.mixtures().size(), 3u);
  EXPECT_EQ(lib.mixture("A").shapes, (std::vector<std::string>{"a", "b", "c"}));
  EXPECT_EQ(lib.mixture("B").shapes, (std::vector<std::string>{"d", "e", "f"}));
  EXPECT_EQ(lib.mixture("C").shapes, (std::vector<std::string>{"g", "h", "i"}));
}

TEST(ShapeLibrary, C6IsShapeC) {
  const ShapeLibrary& lib = ShapeLibrary::instance();
  const ClusterShape& c6 = lib.shape("C6");
  const ClusterShape& c = lib.shape("c");
  ASSERT_EQ(c6.members.size(), 6u);
  ASSERT_EQ(c6.members.size(), c.members.size());
  for (std::size_t k = 0; k < c.members.size(); ++k) {
    EXPECT_EQ(c6.members[k].centre, c.members[k].centre);
    EXPECT_EQ(c6.members[k].radius, c.members[k].radius);
  }
  EXPECT_EQ(c6.indexes().a, c.indexes().a);
  EXPECT_EQ(c6.indexes().c1, c.indexes().c1);
  EXPECT_EQ(c6.indexes().c2, c.indexes().c2);
  EXPECT_EQ(c6.mass().volume, c.mass().volume);
}

TEST(ShapeLibrary, ShapesReproduceTableIAndThePythonIndexes) {
  const ShapeLibrary& lib = ShapeLibrary::instance();
  const YAML::Node stored = stored_yaml()["shapes"];
  for (const std::string& name : table_order()) {
    SCOPED_TRACE("shape " + name);
    const ClusterShape& s = lib.shape(name);
    const YAML::Node y = stored[name];
    ASSERT_TRUE(y.IsMap());
    // Table I targets as read by the library
    EXPECT_EQ(s.target_a, y["target"]["a"].as<double>());
    EXPECT_EQ(s.target_c1, y["target"]["c1"].as<double>());
    EXPECT_EQ(s.target_c2, y["target"]["c2"].as<double>());
    // within 3 % of Table I
    EXPECT_LT(rel(s.indexes().a, s.target_a), 0.03);
    EXPECT_LT(rel(s.indexes().c1, s.target_c1), 0.03);
    EXPECT_LT(rel(s.indexes().c2, s.target_c2), 0.03);
    // within 0.2 % of what the Python code computed
    EXPECT_LT(rel(s.indexes().a, y["a"].as<double>()), 2e-3);
    EXPECT_LT(rel(s.indexes().c1, y["c1"].as<double>()), 2e-3);
    EXPECT_LT(rel(s.indexes().c2, y["c2"].as<double>()), 2e-3);
    // volume and principal moments per volume as stored (the same quadrature)
    EXPECT_LT(rel(s.mass().volume, y["volume"].as<double>()), 1e-4);
    for (int a = 0; a < 3; ++a)
      EXPECT_LT(rel(s.mass().inertia(a, a) / s.mass().volume, y["inertia_per_volume"][a].as<double>()), 1e-4) << a;
    std::printf("%-2s a %.5f (stored %.4f) c1 %.5f (stored %.4f) c2 %.5f (stored %.4f) V %.7f (stored %.7f)\n",
                name.c_str(), s.indexes().a, y["a"].as<double>(), s.indexes().c1, y["c1"].as<double>(), s.indexes().c2,
                y["c2"].as<double>(), s.mass().volume, y["volume"].as<double>());
  }
}

TEST(ShapeLibrary, ShapesAreNormalised) {
  const ShapeLibrary& lib = ShapeLibrary::instance();
  const YAML::Node stored = stored_yaml()["shapes"];
  for (const ClusterShape& s : lib.shapes()) {
    SCOPED_TRACE("shape " + s.name);
    // members are the file's (up to the rescaling to diameter 1, ~1e-6)
    const YAML::Node spheres = stored[s.name]["spheres"];
    ASSERT_EQ(spheres.size(), s.members.size());
    for (std::size_t k = 0; k < s.members.size(); ++k) {
      for (int a = 0; a < 3; ++a) EXPECT_NEAR(s.members[k].centre[a], spheres[k][a].as<double>(), 2e-6);
      EXPECT_NEAR(s.members[k].radius, spheres[k][3].as<double>(), 2e-6);
    }
    // origin at the centre of mass, axes principal
    EXPECT_LT(s.mass().centre_of_mass.norm(), 1e-4);
    const double largest = s.mass().principal_moments.maxCoeff();
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b)
        if (a != b) {
          EXPECT_LT(std::abs(s.mass().inertia(a, b)), 1e-4 * largest) << a << b;
        }
    // grain diameter = enclosing diameter = 1, about the origin
    const EnclosingSphere e = enclosing_sphere(s.members);
    EXPECT_NEAR(2.0 * e.radius, 1.0, 1e-6);
    EXPECT_LT(e.centre.norm(), 1e-6);
    double reach = 0;  // from the origin, independent of the minimiser
    for (const MemberSphere& m : s.members) reach = std::max(reach, m.centre.norm() + m.radius);
    EXPECT_NEAR(2.0 * reach, 1.0, 1e-6);
    // x is the longest extent (= the diameter up to the file's 6 decimals:
    // shape f's outer ring reaches 1 + 1.3e-6 off the x axis), z the shortest
    EXPECT_NEAR(width_along(s.members, Vec3::UnitX()), 1.0, 3e-6);
    EXPECT_LE(width_along(s.members, Vec3::UnitZ()), width_along(s.members, Vec3::UnitY()) + 1e-12);
  }
}

TEST(ShapeLibrary, MixturesReproduceTableI) {
  const ShapeLibrary& lib = ShapeLibrary::instance();
  const YAML::Node stored = stored_yaml()["mixtures"];
  for (const std::string name : {"A", "B", "C"}) {
    SCOPED_TRACE("mixture " + name);
    const ShapeMixture& m = lib.mixture(name);
    const ShapeIndexes ix = lib.mixture_indexes(m);
    EXPECT_LT(rel(ix.a, m.target_a), 0.03);
    EXPECT_LT(rel(ix.c1, m.target_c1), 0.03);
    EXPECT_LT(rel(ix.c2, m.target_c2), 0.03);
    EXPECT_EQ(m.target_c1, stored[name]["target"]["c1"].as<double>());
    EXPECT_LT(rel(ix.a, stored[name]["mean"]["a"].as<double>()), 2e-3);
    EXPECT_LT(rel(ix.c1, stored[name]["mean"]["c1"].as<double>()), 2e-3);
    EXPECT_LT(rel(ix.c2, stored[name]["mean"]["c2"].as<double>()), 2e-3);
    // the number-weighted mean of the members
    double c1 = 0;
    for (const std::string& s : m.shapes) c1 += lib.shape(s).indexes().c1;
    EXPECT_NEAR(ix.c1, c1 / 3.0, 1e-12);
  }
}

TEST(ShapeLibrary, IndexTableCsv) {
  const ShapeLibrary& lib = ShapeLibrary::instance();
  std::istringstream csv(lib.index_table_csv());
  std::string line;
  ASSERT_TRUE(std::getline(csv, line));
  EXPECT_EQ(line, "shape,a,c1,c2");
  std::vector<std::string> names = table_order();
  for (const std::string m : {"A", "B", "C"}) names.push_back(m);
  for (const std::string& name : names) {
    ASSERT_TRUE(std::getline(csv, line)) << name;
    std::istringstream row(line);
    std::string field;
    std::vector<std::string> f;
    while (std::getline(row, field, ',')) f.push_back(field);
    ASSERT_EQ(f.size(), 4u) << line;
    EXPECT_EQ(f[0], name);
    const bool mixture = name.size() == 1 && std::isupper(static_cast<unsigned char>(name[0]));
    const ShapeIndexes ix = mixture ? lib.mixture_indexes(lib.mixture(name)) : lib.shape(name).indexes();
    char expect[96];
    std::snprintf(expect, sizeof expect, "%s,%.4f,%.4f,%.4f", name.c_str(), ix.a, ix.c1, ix.c2);
    EXPECT_EQ(line, expect);
    for (int k = 1; k <= 3; ++k)
      EXPECT_EQ(f[static_cast<std::size_t>(k)].size(), f[static_cast<std::size_t>(k)].find('.') + 5) << line;
  }
  EXPECT_FALSE(std::getline(csv, line)) << "extra row: " << line;
}

TEST(ShapeLibrary, UnknownNamesThrowSceneError) {
  const ShapeLibrary& lib = ShapeLibrary::instance();
  try {
    lib.shape("x");
    FAIL() << "no exception";
  } catch (const SceneError& e) {
    EXPECT_EQ(std::string(e.what()), "unknown cluster shape 'x' (known: a, b, c, d, e, f, g, h, i, C6)");
  }
  EXPECT_THROW(lib.shape("A"), SceneError);  // a mixture, not a shape
  EXPECT_THROW(lib.mixture("a"), SceneError);
}

TEST(ShapeLibrary, InstanceIsBuiltOnce) {
  const ShapeLibrary* first = &ShapeLibrary::instance();
  EXPECT_EQ(first, &ShapeLibrary::instance());
  EXPECT_EQ(&first->shape("b"), &first->shapes()[1]);
}
