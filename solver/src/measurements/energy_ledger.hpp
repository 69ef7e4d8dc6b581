// Energy bookkeeping (paper eqs. 10-13): the path quantities accumulated every
// step (boundary work, plastic and damping dissipation) and the state
// quantities computed on demand (elastic, kinetic).
#pragma once

namespace triax {

struct EnergyLedger {
  double boundary_work = 0;  // W: work of the wall forces on the grains, J
  double plastic_slide = 0;  // Dp, Coulomb slip part, J
  double plastic_roll = 0;   // Dp, rolling part, J
  double damping = 0;        // Dn: work removed by local damping, J
  double plastic() const { return plastic_slide + plastic_roll; }
};

struct EnergySnapshot {
  double elastic_normal = 0, elastic_shear = 0, elastic_roll = 0;  // J
  double kinetic_trans = 0, kinetic_rot = 0;                       // J
  double elastic() const { return elastic_normal + elastic_shear + elastic_roll; }
  double kinetic() const { return kinetic_trans + kinetic_rot; }
};

// The balance W_boundary - (E_el + E_kin + D_plastic + D_damping), J: zero
// when every joule the walls put in is accounted for (the energy check and
// the energy tests read it).
inline double ledger_closure_J(const EnergySnapshot& e, const EnergyLedger& l) {
  return l.boundary_work - (e.elastic() + e.kinetic() + l.plastic() + l.damping);
}

}  // namespace triax
