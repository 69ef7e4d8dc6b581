// Instability seen in the energies, at every recorded row: an integration
// that has gone unstable can keep positions finite and overlaps small while
// its energies stop making sense (the leapfrog kinetic energy
// 1/2 m v(t-dt/2).v(t+dt/2) turns negative when a mode oscillates faster
// than the step resolves; the ledger stops closing).
#pragma once

#include <cstdint>
#include <string>

#include "energy_ledger.hpp"
#include "series_recorder.hpp"

namespace triax {

// A kinetic energy (translational or rotational) below
// -kNegativeKineticTolerance x the energy scale is not rounding.
inline constexpr double kNegativeKineticTolerance = 1e-6;
// W_boundary = E_el + E_kin + D_plastic + D_damping closes to second order in
// dt, about 1e-4 of W in stable runs (solver/README.md): a closure error above
// this fraction of the energy scale means the step is too large.
inline constexpr double kLedgerClosureTolerance = 5e-3;
// During the loading E_kin / E_el above this: the test is not quasi-static
// (a warning, and the result attribute quasi_static_warning).
inline constexpr double kQuasiStaticKineticRatio = 0.1;

struct EnergyRow {
  std::size_t row = 0;        // row of /series being recorded
  std::int64_t step = 0;      // step of the simulation
  bool ledger_closes = true;  // numerics.energy: dissipation tracked, so the ledger must close
  // To tell a physical cause from a numerical one (overlap_cause).
  double contact_modulus_Pa = 0, confining_pressure_Pa = 0, max_overlap_fraction = 0.5;
  double inertial_number = 0;  // of the loading (0 before it): above the bound, the cause is the loading's speed
};

// Above it a loading is a flow, not a quasi-static test (GDR MiDi 2004:
// dense flows from about 1e-3; the scales run at most 3.6e-3, the
// convergence study goes up to 0.5 on purpose): warned before the run, and
// named as the cause when such a loading fails its energy check.
inline constexpr double kQuasiStaticInertialNumber = 1e-2;

// Throws SimulationError naming the row, the step and the cause (with the
// keys to change: overlap_cause) when a kinetic energy is negative beyond
// rounding or the ledger closure error is above kLedgerClosureTolerance.
// The energy scale is max(W, E_el + |E_kin| + D_plastic + D_damping).
void check_energy_health(const EnergySnapshot& e, const EnergyLedger& l, const EnergyRow& at);

// "" or the warning text: the largest E_kin / E_el over the loading rows
// (stage 2) of `series` when above kQuasiStaticKineticRatio.
std::string quasi_static_warning(const SeriesRecorder& series);

// A contact overlap estimate for the scene at rest under the confining
// pressure: about 3.5 sigma_c / Ec of the radius (mean contact force
// pi d^2 sigma / (z phi) with z phi ~ 3.6, over Kn = Ec R). Above the overlap
// limit the cause of an overlap failure is physical, not numerical.
double expected_overlap_fraction(double contact_modulus_Pa, double confining_pressure_Pa);
// The cause to name in an overlap failure: "contact too soft for the
// confining pressure (...)" when expected_overlap_fraction reaches half the
// limit, else the numerical cause and its keys.
std::string overlap_cause(double contact_modulus_Pa, double confining_pressure_Pa, double max_overlap_fraction);

}  // namespace triax
