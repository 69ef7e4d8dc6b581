// The local damping term is bit for bit alpha * sign(v) * |f|, the form the
// results were computed with before it lost its integer sign, for every sign
// and zero of f and v and for alpha = 0.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

#include "integration/local_damping.hpp"

using namespace triax;

TEST(LocalDamping, SameBitsAsAlphaTimesSignTimesMagnitude) {
  const auto sign = [](double x) { return static_cast<double>((x > 0) - (x < 0)); };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double values[] = {0.0, -0.0, 1e-300, -1e-300, 0.3, -0.3, 7.25e4, -7.25e4, 5e-324, -5e-324};
  for (double alpha : {0.0, 0.08, 0.7, 0.99})
    for (double f : values)
      for (double v : values) {
        const double expected = f - alpha * sign(v) * std::abs(f);
        const double got = f - local_damping(alpha, f, v);
        EXPECT_EQ(std::bit_cast<std::uint64_t>(got), std::bit_cast<std::uint64_t>(expected))
            << "alpha " << alpha << " f " << f << " v " << v;
      }
  // A velocity that is not a number damps nothing, as sign(NaN) = 0 did.
  EXPECT_EQ(local_damping(0.08, 2.0, nan), 0.0);
}
