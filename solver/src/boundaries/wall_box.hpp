// The six flat walls of the specimen box, each axis-aligned, each driven by
// its own rule: fixed, prescribed velocity (strain control) or servo-controlled
// to a target normal stress (stress control).
#pragma once

#include <array>
#include <string>

#include "../core_types.hpp"

namespace triax {

enum class WallId : int { x_min = 0, x_max = 1, y_min = 2, y_max = 3, z_min = 4, z_max = 5 };
constexpr int kWallCount = 6;
inline int wall_axis(int w) { return w / 2; }
inline bool wall_is_min(int w) { return w % 2 == 0; }
inline const char* wall_name(int w) {
  static const char* names[] = {"x_min", "x_max", "y_min", "y_max", "z_min", "z_max"};
  return names[w];
}

enum class WallControl { fixed, velocity, stress };

struct Wall {
  double position_m = 0;    // plane coordinate along the wall's axis
  double velocity_m_s = 0;  // along the axis (+ = toward increasing coordinate)
  double previous_velocity_m_s = 0;
  WallControl control = WallControl::fixed;
  double target_stress_Pa = 0;  // for stress control, compression positive
  double friction_angle_deg = 0;
  double tan_friction = 0;
  // Measured at the last force evaluation:
  Vec3 force_N = Vec3::Zero();       // total force exerted by the grains on the wall
  double contact_stiffness_N_m = 0;  // sum of Kn of its contacts (servo gain)
};

// Servo parameters shared by the stress-controlled walls.
struct ServoSettings {
  double gain = 0.05;          // fraction of the stiffness-estimated correction applied per step
  double max_speed_m_s = 0.5;  // |wall velocity| cap
};

struct WallBox {
  std::array<Wall, kWallCount> wall;
  ServoSettings servo;

  double length(int axis) const { return wall[2 * axis + 1].position_m - wall[2 * axis].position_m; }
  double volume() const { return length(0) * length(1) * length(2); }
  double area(int w) const {
    const int a = wall_axis(w);
    return length((a + 1) % 3) * length((a + 2) % 3);
  }
  // Outward push of the grains on wall w (N): compression positive.
  double normal_push(int w) const {
    const double f = wall[w].force_N[wall_axis(w)];
    return wall_is_min(w) ? -f : f;
  }
  double normal_stress(int w) const { return normal_push(w) / area(w); }
  // Inward unit normal (pointing into the box) along the axis: +1 or -1.
  static double inward_sign(int w) { return wall_is_min(w) ? 1.0 : -1.0; }
};

}  // namespace triax
