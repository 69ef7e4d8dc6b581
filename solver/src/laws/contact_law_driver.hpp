// A single contact driven along prescribed paths through the solver's own
// contact law (the scene's ContactLaw), for figure 1 and for checking the law end
// to end: normal loading-unloading, tangential load reversal through the
// Coulomb cap, and rolling reversal through the moment cap.
#pragma once

#include <vector>

#include "linear_contact_law.hpp"

namespace triax {

struct ContactLawCurves {
  double radius_m = 0;  // both spheres
  ContactStiffness stiffness{};
  double tan_friction = 0, rolling_lever_m = 0;  // caps: Fn tan(mu), eta (Ra+Rb)/2 Fn
  double normal_overlap_for_shear_m = 0;         // fixed overlap of the tangential and rolling paths
  std::vector<double> normal_overlap_m, normal_force_N;
  std::vector<double> tangential_displacement_m, tangential_force_N;
  std::vector<double> rolling_rotation_rad, rolling_moment_Nm;
};

// Two equal spheres of radius `radius_m` of `material`, each path in `steps`
// increments per leg.
ContactLawCurves drive_single_contact(const GrainMaterial& material, double radius_m, int steps = 200);

}  // namespace triax
