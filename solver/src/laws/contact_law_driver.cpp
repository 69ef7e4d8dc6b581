#include "contact_law_driver.hpp"

#include <cmath>

#include "contact_law.hpp"

namespace triax {

namespace {
// Sphere a at the origin, b on +x at distance 2R - U; the contact point in
// the middle of the overlap.
ContactKinematics pair_at_overlap(double radius, double overlap) {
  ContactKinematics k;
  k.normal = Vec3::UnitX();
  k.overlap = overlap;
  k.lever_a = k.lever_b = radius - 0.5 * overlap;
  k.velocity_a = k.velocity_b = Vec3::Zero();
  k.angular_velocity_a = k.angular_velocity_b = Vec3::Zero();
  return k;
}

// The paths through one law type (the scene's, contact_law.hpp).
template <class Law>
ContactLawCurves drive(const Law& law, const GrainMaterial& m, double radius, int steps) {
  ContactLawCurves c;
  c.radius_m = radius;
  c.tan_friction = std::tan(degrees_to_radians(m.friction_angle_deg));
  c.rolling_lever_m = m.rolling_limit_coefficient * radius;  // equal radii: mean and min alike
  const double dt = 1.0;                                     // the law is rate-independent: velocities are increments
  const double u_max = 0.02 * radius;
  c.normal_overlap_for_shear_m = 0.5 * u_max;
  // The stiffnesses at the tangential and rolling paths' overlap.
  c.stiffness = law.pair_stiffness(radius, radius, c.normal_overlap_for_shear_m);

  // Normal: load to u_max, unload to u_max/2, reload, unload into separation.
  {
    const double legs[][2] = {{0, u_max}, {u_max, 0.5 * u_max}, {0.5 * u_max, u_max}, {u_max, -0.2 * u_max}};
    ContactHistory h;
    bool touching = false;
    for (const auto& leg : legs)
      for (int i = 0; i <= steps; ++i) {
        const double u = leg[0] + (leg[1] - leg[0]) * i / steps;
        double fn = 0;
        if (u > 0) {
          law.template evaluate<false, false>(pair_at_overlap(radius, u), law.pair_stiffness(radius, radius, u),
                                              c.tan_friction, 0, dt, !touching, h);
          fn = h.normal_force;
        }
        touching = u > 0;
        c.normal_overlap_m.push_back(u);
        c.normal_force_N.push_back(fn);
      }
  }
  // Tangential and rolling paths at a fixed overlap, each a reversal
  // 0 -> +max -> -max -> +max of one displacement. `step` applies the
  // increment d to the kinematics, evaluates and returns the reaction.
  const double fn = c.stiffness.normal * c.normal_overlap_for_shear_m;
  auto reversal = [&](double max, auto&& step, std::vector<double>& path, std::vector<double>& reaction) {
    const double legs[][2] = {{0, max}, {max, -max}, {-max, max}};
    ContactHistory h;
    bool is_new = true;
    double x = 0;
    path.push_back(0);
    reaction.push_back(0);
    for (const auto& leg : legs)
      for (int i = 1; i <= steps; ++i) {
        const double x_next = leg[0] + (leg[1] - leg[0]) * i / steps;
        ContactKinematics k = pair_at_overlap(radius, c.normal_overlap_for_shear_m);
        reaction.push_back(step(k, x_next - x, is_new, h));
        is_new = false;
        x = x_next;
        path.push_back(x);
      }
  };
  // Sliding of b along y, to three times the elastic range; the force on b
  // resists its displacement, so the spring's reaction is -Fs.
  reversal(
      3.0 * c.tan_friction * fn / c.stiffness.shear,
      [&](ContactKinematics& k, double d, bool is_new, ContactHistory& h) {
        k.velocity_b = Vec3(0, d / dt, 0);
        law.template evaluate<false, false>(k, c.stiffness, c.tan_friction, 0, dt, is_new, h);
        return -h.shear_force.y();
      },
      c.tangential_displacement_m, c.tangential_force_N);
  // Rolling without slip: the two spheres turn in opposite senses about z.
  if constexpr (Law::kHasMoment)
    reversal(
        3.0 * c.rolling_lever_m * fn / c.stiffness.rolling,
        [&](ContactKinematics& k, double d, bool is_new, ContactHistory& h) {
          const double w = 0.5 * d / dt;
          k.angular_velocity_b = Vec3(0, 0, w);
          k.angular_velocity_a = Vec3(0, 0, -w);
          // the applied moment (with MomentForm::total h holds the springs' uncapped one)
          return -law.template evaluate<false, true>(k, c.stiffness, c.tan_friction, c.rolling_lever_m, dt, is_new, h)
                      .moment_on_b.z();
        },
        c.rolling_rotation_rad, c.rolling_moment_Nm);
  return c;
}

}  // namespace

ContactLawCurves drive_single_contact(const GrainMaterial& m, double radius, int steps) {
  return std::visit([&](const auto& law) { return drive(law, m, radius, steps); }, make_contact_law(m, 0.5));
}

}  // namespace triax
