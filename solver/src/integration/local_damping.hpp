// Cundall's local non-viscous damping of one component: the damped force is
// f - alpha sign(v) |f|, v the velocity component it acts on.
#pragma once

#include <cmath>

namespace triax {

// alpha |f| against the sign of v, none where v is 0 (or not a number): the
// same bits as alpha * sign(v) * |f| with sign in {-1, 0, 1} (alpha >= 0, so
// alpha |f| has no sign of its own, and -1 or 0 times it is exact), without
// turning an integer sign into a double. GCC keeps one jump, for v == 0,
// which skips the subtraction and is never mispredicted in practice (a
// velocity component is exactly 0 only for a grain at rest since the start).
[[gnu::always_inline]] inline double local_damping(double alpha, double f, double v) {
  const double magnitude = alpha * std::abs(f);
  return ((v > 0) | (v < 0)) ? std::copysign(magnitude, v) : 0.0;
}

}  // namespace triax
