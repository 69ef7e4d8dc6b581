#include "solid_volume.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "deterministic_sum.hpp"

namespace triax {

namespace {

// 24-point Gauss-Legendre nodes and weights on [-1, 1] (computed once).
struct GaussLegendre24 {
  std::array<double, 24> x{}, w{};
  GaussLegendre24() {
    const int n = 24;
    for (int i = 0; i < n; ++i) {
      double z = std::cos(kPi * (i + 0.75) / (n + 0.5)), dp = 0;
      for (int it = 0; it < 100; ++it) {  // Newton on P_n
        double p1 = 1, p2 = 0;
        for (int j = 1; j <= n; ++j) {
          const double p3 = p2;
          p2 = p1;
          p1 = ((2.0 * j - 1) * z * p2 - (j - 1.0) * p3) / j;
        }
        dp = n * (z * p1 - p2) / (z * z - 1);
        const double dz = p1 / dp;
        z -= dz;
        if (std::abs(dz) < 1e-15) break;
      }
      x[i] = z;
      w[i] = 2.0 / ((1 - z * z) * dp * dp);
    }
  }
};
const GaussLegendre24 kGauss;

}  // namespace

double sphere_volume_in_box(const Vec3& centre, double r, const Vec3& box_lo, const Vec3& box_hi) {
  int uncut = -1, cuts = 0;
  for (int k = 0; k < 3; ++k) {
    if (centre[k] + r <= box_lo[k] || centre[k] - r >= box_hi[k]) return 0.0;
    if (centre[k] - r >= box_lo[k] && centre[k] + r <= box_hi[k])
      uncut = k;
    else
      ++cuts;
  }
  if (cuts == 0) return 4.0 / 3.0 * kPi * r * r * r;
  // Take the chord along an axis the box does not cut (when there is one), so
  // that the cuts fall on the integration limits rather than inside.
  const int a = uncut >= 0 ? uncut : 1;
  const int order[3] = {(a + 1) % 3, a, (a + 2) % 3};  // (x, y, z) of the integration
  const Vec3 c(centre[order[0]], centre[order[1]], centre[order[2]]);
  const Vec3 lo(box_lo[order[0]], box_lo[order[1]], box_lo[order[2]]);
  const Vec3 hi(box_hi[order[0]], box_hi[order[1]], box_hi[order[2]]);
  // Integrate the chord in y over the (x, z) region the sphere and box share,
  // with z = cz + r sin(phi) and x = cx + rho sin(theta) (rho the radius of
  // the slice) so that the integrand has no square-root edge left.
  auto angle = [](double t) { return std::asin(std::clamp(t, -1.0, 1.0)); };
  const double p0 = angle((lo.z() - c.z()) / r), p1 = angle((hi.z() - c.z()) / r);
  const double hp = 0.5 * (p1 - p0), mp = 0.5 * (p1 + p0);
  double v = 0;
  for (int i = 0; i < 24; ++i) {
    const double phi = mp + hp * kGauss.x[i];
    const double rho = r * std::cos(phi);
    if (rho <= 0) continue;
    const double t0 = angle((lo.x() - c.x()) / rho), t1 = angle((hi.x() - c.x()) / rho);
    if (t1 <= t0) continue;
    const double ht = 0.5 * (t1 - t0), mt = 0.5 * (t1 + t0);
    double slice = 0;
    for (int j = 0; j < 24; ++j) {
      const double theta = mt + ht * kGauss.x[j];
      const double h = rho * std::cos(theta);
      const double chord = std::min(hi.y(), c.y() + h) - std::max(lo.y(), c.y() - h);
      if (chord > 0) slice += kGauss.w[j] * h * chord;  // dx = rho cos(theta) d theta = h d theta
    }
    v += kGauss.w[i] * rho * slice * ht;  // dz = r cos(phi) d phi = rho d phi
  }
  return v * hp;
}

double solid_volume_in_box(const SphereStore& s, const Vec3& lo, const Vec3& hi, const std::vector<double>& weight) {
  return deterministic_sum(s.size(), [&](std::size_t i) {
    const double v = sphere_volume_in_box(s.position[i], s.radius[i], lo, hi);
    return weight.empty() ? v : weight[i] * v;
  });
}

}  // namespace triax
