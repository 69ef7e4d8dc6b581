// The six flat walls of the specimen box, each axis-aligned, each driven by
// its own rule: fixed, prescribed velocity (strain control) or servo-controlled
// to a target normal stress (stress control). A Boundary: it owns the
// sphere-wall contacts and evaluates them with the scene's contact law (a
// wall acts on a sphere as the law's wall contact; no contact moment).
#pragma once

#include <array>
#include <string>

#include "../contacts/contact_store.hpp"
#include "../core/core_types.hpp"
#include "boundary.hpp"

namespace triax {

enum class WallId : int { x_min = 0, x_max = 1, y_min = 2, y_max = 3, z_min = 4, z_max = 5 };
constexpr int kWallCount = 6;
constexpr int wall_index(WallId w) { return static_cast<int>(w); }
inline int wall_axis(int w) { return w / 2; }
inline bool wall_is_min(int w) { return w % 2 == 0; }
inline const char* wall_name(int w) {
  static const char* names[] = {"x_min", "x_max", "y_min", "y_max", "z_min", "z_max"};
  return names[w];
}

// retired: the wall is gone (the membranes took its place); it has no
// contacts, does not move and does no work.
enum class WallControl { fixed, velocity, stress, retired };

struct Wall {
  double position_m = 0;    // plane coordinate along the wall's axis
  double velocity_m_s = 0;  // along the axis (+ = toward increasing coordinate)
  double previous_velocity_m_s = 0;
  WallControl control = WallControl::fixed;
  double target_stress_Pa = 0;  // for stress control, compression positive
  double friction_angle_deg = 0;
  double tan_friction = 0;
  // Stress control's feed-forward: the exponential mean of the wall's own
  // outward speed over the servo's feed_forward_time_s (0 while that is off).
  double servo_feed_forward_m_s = 0;
  // Measured at the last force evaluation:
  Vec3 force_N = Vec3::Zero();       // total force exerted by the grains on the wall
  double contact_stiffness_N_m = 0;  // sum of dFn/dU of its contacts (servo gain)
};

// Sphere-wall candidates (sorted by sphere, then wall).
struct WallContacts {
  std::vector<BodyId> sphere;
  std::vector<std::int8_t> wall;
  std::vector<ContactHistory> history;
  std::vector<std::uint8_t> active;
  std::vector<BoundaryLoad> load;  // valid while active

  std::size_t size() const { return sphere.size(); }
  void resize(std::size_t n) {
    sphere.resize(n);
    wall.resize(n);
    history.resize(n);
    active.resize(n);
    load.assign(n, BoundaryLoad{});
  }
};

// Servo parameters shared by the stress-controlled walls. Each step a wall's
// outward speed is
//   v = clamp(v_ff + gain (F - sigma A) / (K dt), +-max_speed)
// (F the grains' push, A the wall's area, K the stiffness of its contacts):
// the proportional part moves it by the fraction `gain` of the displacement
// that would cancel the force error through its contacts; the feed-forward
// v_ff is the mean of the wall's own speed v over the last
// feed_forward_time_s (v_ff += dt / T (v - v_ff)), the speed at which the
// grains have been pushing it, so that the proportional part needs no error
// to keep up with them. T = 0: no feed-forward (the proportional servo).
// T is never taken below 4 dt (the weight dt/T at most 1/4): with the
// grains as a spring behind the wall, the loop's error then obeys
// e' = (1 - gain) e - w, w' = w + (dt/T) gain e, whose roots are real
// (no ringing) for gain = 1 up to dt/T = 1/4 and inside the unit circle for
// any 0 < gain <= 1, dt/T < 1 (solver/README.md, "Servo").
//
// The cap follows the specimen when layer_areal_mass_kg_m2 > 0: a wall may
// go faster than max_speed_m_s by what the stress error would give the layer
// of grains against it (that mass per unit area) in one step,
//   cap = max(max_speed, |v_previous| + |F - sigma A| dt / (m_layer A)),
// so a wall whose grains give way follows them as fast as they fall away
// (a small specimen collapsing sideways moved at 4x the platen speed, above
// a fixed cap of 2x: the lateral stress strayed 55 %), and is back at
// max_speed once the error is gone.
constexpr double kServoFeedForwardMaxWeight = 0.25;
struct ServoSettings {
  double gain = 0.05;          // fraction of the stiffness-estimated correction applied per step
  double max_speed_m_s = 0.5;  // |wall velocity| cap (the floor of the cap with a layer mass)
  double feed_forward_time_s = 0;
  double layer_areal_mass_kg_m2 = 0;  // mass per unit wall area the stress error accelerates; 0: fixed cap
};

class WallBox final : public Boundary {
 public:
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
  void set_friction(int w, double degrees);

  // The sphere-wall contacts (candidates, histories) and, for a restored
  // state, setting them: the next build_candidates carries their history over.
  const WallContacts& contacts() const { return contacts_; }
  void set_contacts(const WallContacts& c) { contacts_ = c; }

  // Boundary
  const char* name() const override { return "walls"; }
  std::unique_ptr<Boundary> clone() const override { return std::make_unique<WallBox>(*this); }
  bool needs_rebuild(double max_sphere_displacement_m, double skin_m) const override;
  void build_candidates(const SphereStore& spheres, double skin_m) override;
  void evaluate_contacts(const BoundaryStepInputs& in) override;
  BoundaryLoadView loads() const override {
    return {sphere_offset_.data(), contacts_.active.data(), contacts_.load.data()};
  }
  void control(const BoundaryStepInputs& in, EnergyLedger& ledger) override;
  void advance(double dt) override;
  double work_after_t_J(double dt) const override;
  std::size_t contact_count() const override;
  void contact_elastic_energies(const SphereStore& spheres, const AnyContactLaw& law,
                                std::vector<ContactElasticEnergy>& out) const override;
  std::string overlap_violation(const SphereStore& spheres, const AnyContactLaw& law,
                                double max_overlap_fraction) const override;
  double enclosed_volume_m3() const override { return volume(); }
  double mean_normal_stress_Pa(int axis) const override {
    return 0.5 * (normal_stress(2 * axis) + normal_stress(2 * axis + 1));
  }
  std::array<Vec3, 2> bounds_m() const override;

 private:
  template <class Law, bool Energy, bool Friction>
  void evaluate(const Law& law, const BoundaryStepInputs& in);
  template <class Law>
  void measure_forces(const Law& law, const SphereStore& spheres);

  WallContacts contacts_;
  // The tangential springs' energy of the contacts that opened in this
  // step's evaluation (per contact, summed), booked by control().
  std::vector<double> opening_;
  double opening_slide_J_ = 0;
  std::vector<std::int32_t> sphere_offset_;  // contacts of sphere i: [offset[i], offset[i + 1])
  std::array<double, kWallCount> position_at_build_{};
  std::size_t builds_ = 0;
};

}  // namespace triax
