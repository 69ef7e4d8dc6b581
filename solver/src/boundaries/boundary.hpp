// The boundary seam: what the time step asks of a boundary, one call per
// stage (ARCHITECTURE.md). A boundary owns its contacts with the spheres,
// writes the load of each touching one into its own slot in the contact
// stage, and the force assembly adds a sphere's slots, in a fixed order,
// after its pair loads. Calls are per stage, never per contact; inside, an
// implementation visits the contact law once and runs a loop compiled for it.
//
// The six-wall box (wall_box.hpp) and the flexible membranes (membranes.hpp)
// implement it. To add one (a periodic cell's faces): a class here deriving
// from Boundary,
// owned by Simulation and listed by Simulation::boundaries(); its state in
// SimulationState (save/restore); its measurements for the test driver.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "../bodies/sphere_store.hpp"
#include "../contacts/contact_store.hpp"
#include "../laws/contact_law.hpp"
#include "../measurements/energy_ledger.hpp"

namespace triax {

// A boundary's loads as plain arrays: those on sphere i are the entries
// [sphere_offset[i], sphere_offset[i + 1]), each counted while active.
struct BoundaryLoadView {
  const std::int32_t* sphere_offset = nullptr;
  const std::uint8_t* active = nullptr;
  const BoundaryLoad* load = nullptr;
};

// The step's inputs a boundary stage reads.
struct BoundaryStepInputs {
  const SphereStore& spheres;
  const AnyContactLaw& law;
  double dt;
  double damping;  // alpha of the local damping, for a boundary that moves bodies of its own
  bool track_energy;
  std::size_t parallel_minimum;  // shorter loops run on one thread
};

class Boundary {
 public:
  virtual ~Boundary() = default;
  virtual const char* name() const = 0;

  // Stage 1, neighbours. True when a contact could be missing from the
  // candidates: the spheres have moved up to max_sphere_displacement_m since
  // the last build, the boundary by its own travel.
  virtual bool needs_rebuild(double max_sphere_displacement_m, double skin_m) const = 0;
  // Candidates closer than the skin, sorted by sphere; a contact that stays
  // keeps its history.
  virtual void build_candidates(const SphereStore& spheres, double skin_m) = 0;
  // Stage 2, contacts: evaluate every candidate into its slot.
  virtual void evaluate_contacts(const BoundaryStepInputs& in) = 0;
  // Stage 3, assembly: the slots.
  virtual BoundaryLoadView loads() const = 0;
  // Stage 4: the boundary's own rule (servo, pressure), and the work it did
  // on the grains over the step into ledger.boundary_work.
  virtual void control(const BoundaryStepInputs& in, EnergyLedger& ledger) = 0;
  // Stage 6: move by its velocities.
  virtual void advance(double dt) = 0;
  // Of the work booked by the last control(), the part after the time t of
  // its forces (half a step: Simulation::ledger()).
  virtual double work_after_t_J(double /*dt*/) const { return 0; }

  // Bookkeeping.
  virtual std::size_t contact_count() const = 0;  // touching now
  // Per contact (zeros for those not touching), for Simulation::energy_state.
  virtual void contact_elastic_energies(const SphereStore& spheres, const AnyContactLaw& law,
                                        std::vector<ContactElasticEnergy>& out) const = 0;
  // Energies of bodies and springs the boundary owns itself (membrane
  // spheres, their links), added to the scene's; the walls own none.
  virtual void add_own_energies(double /*dt*/, EnergySnapshot& /*e*/) const {}
  // "" or the first contact beyond the overlap limit, named.
  virtual std::string overlap_violation(const SphereStore& spheres, const AnyContactLaw& law,
                                        double max_overlap_fraction) const = 0;

  // What the test measures of the specimen it encloses.
  virtual double enclosed_volume_m3() const = 0;
  // Mean normal stress on its faces normal to `axis` (0 x, 1 y, 2 z),
  // compression positive, Pa.
  virtual double mean_normal_stress_Pa(int axis) const = 0;
  // Axis-aligned bounds of the enclosed specimen (min, max), m.
  virtual std::array<Vec3, 2> bounds_m() const = 0;
};

}  // namespace triax
