// Volume of spheres inside a box against closed forms.
#include <gtest/gtest.h>

#include <cmath>

#include "measurements/solid_volume.hpp"

using namespace triax;

namespace {
const double kR = 1e-3;
const double kFull = 4.0 / 3.0 * kPi * kR * kR * kR;
const Vec3 kLo(0, 0, 0), kHi(1, 1, 1);
}  // namespace

TEST(SolidVolume, WholeOutsideHalfQuarterEighth) {
  EXPECT_DOUBLE_EQ(sphere_volume_in_box(Vec3(0.5, 0.5, 0.5), kR, kLo, kHi), kFull);
  EXPECT_EQ(sphere_volume_in_box(Vec3(-2 * kR, 0.5, 0.5), kR, kLo, kHi), 0.0);
  EXPECT_NEAR(sphere_volume_in_box(Vec3(0, 0.5, 0.5), kR, kLo, kHi), kFull / 2, 1e-4 * kFull);  // face
  EXPECT_NEAR(sphere_volume_in_box(Vec3(0.5, 0, 0), kR, kLo, kHi), kFull / 4, 1e-4 * kFull);    // edge
  EXPECT_NEAR(sphere_volume_in_box(Vec3(0, 0, 0), kR, kLo, kHi), kFull / 8, 1e-4 * kFull);      // corner
}

TEST(SolidVolume, CapCutByEachFaceMatchesTheCapFormula) {
  // A cap of height h: pi h^2 (3R - h) / 3, for planes normal to x, y and z.
  for (double h : {0.2 * kR, 0.7 * kR, 1.5 * kR}) {
    const double cap = kPi * h * h * (3 * kR - h) / 3;
    for (int k = 0; k < 3; ++k) {
      Vec3 c(0.5, 0.5, 0.5);
      c[k] = h - kR;  // the part with coordinate > 0 is a cap of height h
      EXPECT_NEAR(sphere_volume_in_box(c, kR, kLo, kHi), cap, 2e-4 * kFull) << "h = " << h << ", axis " << k;
    }
  }
}

TEST(SolidVolume, ContinuousAsASphereCrossesAFace) {
  double previous = sphere_volume_in_box(Vec3(-kR, 0.5, 0.5), kR, kLo, kHi);
  for (int i = 1; i <= 200; ++i) {
    const double v = sphere_volume_in_box(Vec3(-kR + i * 0.01 * kR, 0.5, 0.5), kR, kLo, kHi);
    EXPECT_GE(v, previous - 1e-6 * kFull);
    EXPECT_LT(v - previous, 0.03 * kFull);  // no jump: at most the change of a 1 % move
    previous = v;
  }
}
