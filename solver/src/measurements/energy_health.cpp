#include "energy_health.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "../core/core_types.hpp"

namespace triax {

namespace {
constexpr const char* kStepKeys =
    "the time step is too large for the stiffness: lower numerics.time_step_safety_factor (and "
    "loading.time_step_safety_factor), raise numerics.coordination_bound or numerics.collision_steps, or set a smaller "
    "numerics.time_step_s";
}

void check_energy_health(const EnergySnapshot& e, const EnergyLedger& l, const EnergyRow& at) {
  const double state = e.elastic() + std::abs(e.kinetic_trans) + std::abs(e.kinetic_rot);
  const double scale = std::max(std::abs(l.boundary_work), state + l.plastic() + l.damping);
  if (!(scale > 0)) return;  // nothing has happened yet (the grid at rest)
  auto fail = [&](const char* what, double value) {
    char fast[400];
    std::snprintf(fast, sizeof fast,
                  "the loading is not quasi-static: inertial number %.2g is above %g (lower loading.speed_m_s, "
                  "loading.strain_rate_per_s or loading.density_scaling)",
                  at.inertial_number, kQuasiStaticInertialNumber);
    char b[1024];
    std::snprintf(
        b, sizeof b, "unstable at step %lld (row %zu of /series): %s (%.3g of the energy scale %.3g J); %s",
        static_cast<long long>(at.step), at.row, what, value, scale,
        at.inertial_number > kQuasiStaticInertialNumber
            ? fast
            : overlap_cause(at.contact_modulus_Pa, at.confining_pressure_Pa, at.max_overlap_fraction).c_str());
    throw SimulationError(b);
  };
  if (e.kinetic_trans < -kNegativeKineticTolerance * scale)
    fail("translational kinetic energy is negative", e.kinetic_trans / scale);
  if (e.kinetic_rot < -kNegativeKineticTolerance * scale)
    fail("rotational kinetic energy is negative", e.kinetic_rot / scale);
  if (at.ledger_closes) {
    const double closure = ledger_closure_J(e, l);
    if (std::abs(closure) > kLedgerClosureTolerance * scale)
      fail("the energy ledger does not close (W_boundary - E_el - E_kin - D_plastic - D_damping)", closure / scale);
  }
}

std::string quasi_static_warning(const SeriesRecorder& series) {
  auto column = [&](const std::string& name) -> const std::vector<double>* {
    for (const auto& c : series.columns())
      if (c.name == name) return &c.values;
    return nullptr;
  };
  const auto *stage = column("stage"), *kt = column("E_kin_trans"), *kr = column("E_kin_rot");
  const auto *en = column("E_el_normal"), *es = column("E_el_shear"), *er = column("E_el_roll");
  const auto* eps = column("eps1");
  if (!stage || !kt || !kr || !en || !es || !er || !eps) return "";
  double worst = 0, at_eps = 0;
  for (std::size_t i = 0; i < stage->size(); ++i) {
    if ((*stage)[i] != 2) continue;
    const double el = (*en)[i] + (*es)[i] + (*er)[i];
    const double ratio = ((*kt)[i] + (*kr)[i]) / std::max(el, 1e-300);
    if (ratio > worst) worst = ratio, at_eps = (*eps)[i];
  }
  if (worst <= kQuasiStaticKineticRatio) return "";
  char b[400];
  std::snprintf(b, sizeof b,
                "not quasi-static: E_kin/E_el reached %.3g at eps1 = %.4g during the loading (above %.2g); lower "
                "loading.speed_m_s or loading.density_scaling",
                worst, at_eps, kQuasiStaticKineticRatio);
  return b;
}

double expected_overlap_fraction(double contact_modulus_Pa, double confining_pressure_Pa) {
  return 3.5 * confining_pressure_Pa / contact_modulus_Pa;
}

std::string overlap_cause(double contact_modulus_Pa, double confining_pressure_Pa, double max_overlap_fraction) {
  const double expected = expected_overlap_fraction(contact_modulus_Pa, confining_pressure_Pa);
  char b[400];
  if (contact_modulus_Pa > 0 && expected >= 0.5 * max_overlap_fraction) {
    std::snprintf(b, sizeof b,
                  "contact too soft for the confining pressure: material.contact_modulus_Pa = %g under "
                  "test.confining_pressure_Pa = %g gives overlaps of about %.2g of the radius at rest (limit "
                  "numerics.max_overlap_fraction = %g); raise the modulus or lower the pressure",
                  contact_modulus_Pa, confining_pressure_Pa, expected, max_overlap_fraction);
    return b;
  }
  return kStepKeys;
}

}  // namespace triax
