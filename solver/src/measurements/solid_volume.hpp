// Volume of the grains inside an axis-aligned box, counting each sphere's
// part that lies inside: the interior void ratio then varies continuously as
// grains cross the box (a centre-in-box count jumps by a whole grain, several
// hundredths of e in a small specimen, and breaks the preparation search).
#pragma once

#include "../bodies/sphere_store.hpp"

namespace triax {

// Exact for spheres wholly inside or outside; for spheres cut by the box, a
// 24 x 24 Gauss-Legendre quadrature over the two axes the cuts lie on, of the
// exact chord along the third (error below 2e-4 of the sphere's volume in the
// tests; continuous in the positions).
// `weight` (one per sphere, or empty for all 1) scales each sphere's part:
// cluster members carry union volume / sum of member volumes, exact for a
// cluster wholly inside or outside, approximate for one cut by the box.
double solid_volume_in_box(const SphereStore& spheres, const Vec3& lo, const Vec3& hi,
                           const std::vector<double>& weight = {});

// Volume of one sphere inside the box.
double sphere_volume_in_box(const Vec3& centre, double radius, const Vec3& lo, const Vec3& hi);

}  // namespace triax
