// The boundary seam: what the time step asks of a boundary, one call per
// stage (ARCHITECTURE.md). A boundary owns its contacts with the spheres,
// writes the load of each touching one into its own slot in the contact
// stage, and the force assembly adds a sphere's slots, in a fixed order,
// after its pair loads. Calls are per stage, never per contact; inside, an
// implementation visits the contact law once and runs a loop compiled for it.
//
// The six-wall box (wall_box.hpp) and the flexible membranes (membranes.hpp)
// implement it. To add one (a periodic cell's faces): a class here deriving
// from Boundary, with its BoundaryKind (its state group's table, snapshot
// datasets and XDMF grids) and one line in boundary_registry.cpp; whoever
// places it hands it to Simulation::add_boundary. The wall box is the one
// boundary every scene has: its state is part of /state itself.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "../bodies/sphere_store.hpp"
#include "../contacts/contact_store.hpp"
#include "../core/state_table.hpp"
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

class Boundary;
class WallBox;

// A boundary's datasets in each snapshot: names unique in the snapshot group,
// `width` values a row; integers are written as int64, the others with `unit`.
struct SnapshotDataset {
  const char* name;
  const char* unit;
  int width;
  bool integer;
};
// An XDMF grid of a boundary's snapshot datasets (ParaView): elements of
// `topology` from dataset `elements`, nodes from `nodes` (XYZ), and one
// scalar per node for each (label, integer dataset).
struct XdmfGrid {
  const char* name;
  const char* topology;  // "Triangle"
  const char* elements;
  int nodes_per_element;
  const char* nodes;
  std::vector<std::array<const char*, 2>> node_scalars;
};
// What a kind of boundary is in the files, independent of any instance: the
// readers find its groups by these, and Simulation::restore_state makes one.
struct BoundaryKind {
  const char* name;  // its state group, /state/NAME
  StateTable state;
  std::unique_ptr<Boundary> (*make)();
  std::vector<SnapshotDataset> snapshot_datasets;
  std::vector<const char*> snapshot_attributes;  // one number each
  std::vector<XdmfGrid> xdmf_grids;
};
// A boundary's part of one snapshot: values in the order of its kind's lists.
struct BoundarySnapshot {
  const BoundaryKind* kind = nullptr;
  std::vector<std::vector<double>> datasets;
  std::vector<double> attributes;
};

class Boundary {
 public:
  virtual ~Boundary() = default;
  virtual const char* name() const = 0;
  // A copy (a Simulation copies its boundaries with it).
  virtual std::unique_ptr<Boundary> clone() const = 0;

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

  // Files. The kind (nullptr: the wall box, whose state and snapshot rows are
  // /state's and the snapshot's own); its state as its kind's table records
  // it, and back; its snapshot datasets.
  virtual const BoundaryKind* kind() const { return nullptr; }
  virtual StateRecord save_state() const { return {}; }
  virtual void restore_state(const StateRecord& /*record*/) {}
  virtual BoundarySnapshot snapshot() const { return {}; }
  // A boundary that reads the wall box (the membranes read the platens) keeps
  // a pointer to it; its owner hands it over before every use, so copies and
  // moves of the owner never read another's box.
  virtual void attach(const WallBox& /*box*/) const {}
};

}  // namespace triax
