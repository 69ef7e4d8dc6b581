// One DEM scene and its time step.
//
// A step is a fixed sequence of stages (see ARCHITECTURE.md):
//   1. neighbours  rebuild the Verlet lists if the skin is used up
//   2. contacts    evaluate every candidate pair, then each boundary's contacts
//   3. assemble    sum contact forces onto each body, in a fixed order
//   4. walls       each boundary's own rule (wall forces, servo) and its work
//   5. integrate   local damping, kick (velocities), drift (positions) of
//                  free spheres; rigid clusters: member forces summed onto
//                  the cluster, then the same for translation and rotation
//                  (full inertia tensor), members placed from the cluster
//   6. move the boundaries
// The contact law (laws/contact_law.hpp: a type, with or without a contact
// moment) and energy bookkeeping are chosen once, by instantiating the step
// for them; no stage tests them per contact. The boundaries
// (boundaries/boundary.hpp) are called once per stage.
#pragma once

#include <array>
#include <chrono>
#include <cstdint>
#include <memory>
#include <vector>

#include "../bodies/cluster_shape.hpp"
#include "../bodies/cluster_store.hpp"
#include "../bodies/sphere_store.hpp"
#include "../boundaries/wall_box.hpp"
#include "../contacts/contact_store.hpp"
#include "../contacts/neighbor_list.hpp"
#include "../laws/contact_law.hpp"
#include "../measurements/energy_ledger.hpp"

namespace triax {

struct SimulationSettings {
  double time_step_s = 0;                 // 0: safety_factor x the critical estimate
  double time_step_safety_factor = 0.3;   // of a bare Simulation (the tests); scenes default to 0.8 (scene/scene.cpp)
  double coordination_bound = 12;         // z in the critical-step estimate
  double collision_steps = 0;             // steps a stiffest binary collision spans at safety 1; 0: no such bound
  double damping = 0;                     // alpha, local non-viscous damping
  double skin_m = 0;                      // Verlet skin, m; 0: skin_fraction x the smallest sphere radius
  double skin_fraction = 0.5;             //   (for clusters the smallest member: the contacts are between members)
  bool track_energy = true;               // plastic/damping dissipation every step
  bool track_sphere_orientation = false;  // free spheres' quaternions (no physics needs them)
  double max_overlap_fraction = 0.5;      // of the smaller radius, else unstable
  int stability_check_interval = 200;     // steps between instability checks
  // Bodies renumbered in their spatial order when a state is restored
  // without an order of its own (simulation/body_order.hpp; the driver also
  // orders a generated specimen): contact partners then sit close in
  // memory. Files keep the order the bodies were built in. Scenes: on.
  bool spatial_body_order = false;
  // Loops over fewer items run on one thread: for a few hundred bodies the
  // fork and barrier cost more than the work. Results do not depend on it.
  std::size_t parallel_minimum = 512;
};

enum Stage { kNeighbors, kContacts, kAssemble, kWalls, kIntegrate, kStageCount };
inline const char* stage_name(int s) {
  static const char* n[] = {"neighbours", "contacts", "assemble", "walls", "integrate"};
  return n[s];
}

// Everything needed to continue a run bit for bit (checkpoints, prepared
// specimens): bodies, contact histories, walls, clocks and the ledger.
struct SimulationState {
  std::vector<Vec3> position, velocity, angular_velocity, force, torque;
  std::vector<Quat> orientation;
  std::vector<double> radius;
  std::vector<std::int32_t> owner;  // per sphere: cluster, -1 free
  // Clusters: shape index and grain diameter fix the properties; then state.
  std::vector<int> cluster_shape;
  std::vector<double> cluster_diameter;
  std::vector<Vec3> cluster_position, cluster_velocity, cluster_angular_momentum, cluster_force, cluster_torque;
  std::vector<Quat> cluster_orientation;
  PairContacts pairs;
  WallContacts wall_contacts;  // the wall box's contacts
  std::array<Wall, kWallCount> walls;
  // The boundaries after the wall box (the membranes once placed), in order,
  // each as its kind's table records it (/state/KIND).
  struct BoundaryState {
    const BoundaryKind* kind;
    StateRecord record;
  };
  std::vector<BoundaryState> boundaries;
  EnergyLedger ledger;
  // Each body's index in the solver's arrays, per body as the state numbers
  // it (the order the scene built them in); empty: the same order.
  std::vector<std::int32_t> sphere_order, cluster_order;
  double time = 0, time_step = 0, friction_angle_deg = 0, energy_supplied_floor = 0;
  std::int64_t step = 0;
};

// Boundaries a Simulation owns, copied with it (Boundary::clone).
struct OwnedBoundaries {
  OwnedBoundaries() = default;
  OwnedBoundaries(const OwnedBoundaries& o) {
    for (const auto& b : o.items) items.push_back(b->clone());
  }
  OwnedBoundaries& operator=(const OwnedBoundaries& o) {
    if (this != &o) items = OwnedBoundaries(o).items_moved();
    return *this;
  }
  OwnedBoundaries(OwnedBoundaries&&) = default;
  OwnedBoundaries& operator=(OwnedBoundaries&&) = default;
  ~OwnedBoundaries() = default;
  std::vector<std::unique_ptr<Boundary>> items_moved() { return std::move(items); }
  std::vector<std::unique_ptr<Boundary>> items;
};

class Simulation {
 public:
  SphereStore spheres;
  ClusterStore clusters;
  WallBox walls;
  GrainMaterial material;
  SimulationSettings settings;

  // A rigid cluster of library shape `shape_index` with grain (enclosing)
  // diameter d, centre of mass x and orientation q (principal frame to
  // global); its members are appended to `spheres`, at rest.
  std::size_t add_cluster(int shape_index, double grain_diameter_m, const Vec3& x, const Quat& q);

  // Grains: free spheres plus clusters.
  std::size_t grain_count() const { return spheres.first_member() + clusters.size(); }
  // Solid volume: free spheres plus the union volume of every cluster.
  double solid_volume() const { return spheres.free_solid_volume() + clusters.solid_volume(); }
  // Per sphere: the factor that turns its volume into its share of the
  // solid (1 free; union / sum of member volumes for a cluster member).
  const std::vector<double>& sphere_volume_weight() const { return volume_weight_; }

  // Fix the time step and skin; call after bodies, walls and material are set.
  void initialise();

  void step();
  void run_steps(std::int64_t n) {
    for (std::int64_t i = 0; i < n; ++i) step();
  }

  double time_step() const { return dt_; }
  double time() const { return time_; }
  std::int64_t step_count() const { return step_; }

  // Change the grain friction (preparation uses a different one).
  // Change the Verlet skin and rebuild the candidate lists now (speed only:
  // the pairs that touch, and so the results, do not depend on it).
  void set_skin(double skin_m);
  // Multiply every mass and inertia by `factor` (density scaling); velocities
  // are divided by sqrt(factor) so the kinetic energy, and so the ledger, is
  // unchanged, and dt follows the new critical estimate (safety factor x it)
  // unless dt is fixed. keep_kinetic_energy = false: a restored state, whose
  // velocities and dt are saved as they were.
  void scale_density(double factor, bool keep_kinetic_energy = true);
  void set_time_step_safety_factor(double safety_factor);
  double critical_step() const;  // estimate over all bodies, s
  void set_friction_angle(double degrees);
  void set_wall_friction(int w, double degrees);

  // The ledger at the time t of the last force evaluation, the time of
  // energy_state(): each step books its boundary work and damping with the
  // forces at t and the mean of the velocities before and after t, so the
  // running sums reach half a step past t; that half step is taken off here
  // (what is left is the trapezoid rule, (F(t - dt) + F(t)) / 2 over each
  // step's displacement, exact for a linear spring). Booked as it was, the
  // half step showed as a closure error of about the elastic energy over the
  // number of steps a contact takes to load, which is large while walls and
  // grains meet fast (#35). The state file keeps the running sums.
  EnergyLedger ledger() const;
  EnergySnapshot energy_state() const;                              // elastic + kinetic, now
  double kinetic_energy() const;                                    // at the time of the last force evaluation
  std::array<double, 2> kinetic_energy_of(std::size_t body) const;  // translation, rotation

  std::size_t contact_count() const;       // sphere-sphere contacts touching
  std::size_t wall_contact_count() const;  // sphere-boundary contacts touching

  // The boundaries, in the order the step calls them: the wall box, then
  // those added (the membranes once placed: their platen contacts read the
  // box). Each is handed the box as it is listed (Boundary::attach).
  template <class B>
  class BoundaryList {
   public:
    class iterator {
     public:
      iterator(const BoundaryList* list, std::size_t k) : list_(list), k_(k) {}
      B* operator*() const { return (*list_)[k_]; }
      iterator& operator++() {
        ++k_;
        return *this;
      }
      bool operator!=(const iterator& o) const { return k_ != o.k_; }

     private:
      const BoundaryList* list_;
      std::size_t k_;
    };
    BoundaryList(B* box, const WallBox& walls, const std::vector<std::unique_ptr<Boundary>>& added)
        : box_(box), walls_(walls), added_(added) {}
    std::size_t size() const { return 1 + added_.size(); }
    B* operator[](std::size_t k) const {
      if (k == 0) return box_;
      B* b = added_[k - 1].get();
      b->attach(walls_);
      return b;
    }
    iterator begin() const { return {this, 0}; }
    iterator end() const { return {this, size()}; }

   private:
    B* box_;
    const WallBox& walls_;
    const std::vector<std::unique_ptr<Boundary>>& added_;
  };
  BoundaryList<Boundary> boundaries() { return {&walls, walls, added_boundaries_.items}; }
  BoundaryList<const Boundary> boundaries() const { return {&walls, walls, added_boundaries_.items}; }
  // The boundary whose geometry the test measures (volume, stresses,
  // bounds): the last one listed (the membranes once placed, else the box).
  const Boundary& specimen_boundary() const { return *boundaries()[boundaries().size() - 1]; }
  // A boundary after the wall box (placed by its owner, at rest), from the
  // next step on; the candidate lists are rebuilt with its own.
  void add_boundary(std::unique_ptr<Boundary> b);
  // The first added boundary of type B, nullptr if there is none.
  template <class B>
  const B* find_boundary() const {
    for (const Boundary* b : boundaries())
      if (const auto* x = dynamic_cast<const B*>(b)) return x;
    return nullptr;
  }
  template <class B>
  B* find_boundary() {
    for (Boundary* b : boundaries())
      if (auto* x = dynamic_cast<B*>(b)) return x;
    return nullptr;
  }
  // The four lateral walls stop taking part (a boundary added in their place
  // has taken the pressure over).
  void retire_lateral_walls();
  // The law the contacts follow (fixed by initialise() from the material).
  const AnyContactLaw& contact_law() const { return law_; }

  const PairContacts& pair_contacts() const { return pairs_; }
  const WallContacts& wall_contacts() const { return walls.contacts(); }
  const NeighborList& neighbor_list() const { return neighbors_; }
  const std::array<double, kStageCount>& stage_seconds() const { return stage_seconds_; }

  // The state with the bodies as the files number them (the order they
  // were built in) and the solver's order beside them (sphere_order), so a
  // restore continues bit for bit.
  SimulationState save_state() const;
  // Restore onto a Simulation with the same material and settings; the
  // neighbour lists are rebuilt (which never changes results). A state
  // without an order of its own is put in the spatial order if
  // settings.spatial_body_order.
  void restore_state(const SimulationState& state);
  // From now on the bodies in their spatial order (simulation/body_order.hpp);
  // files keep the order they were built in. Call before any density scaling
  // (it rebuilds the bodies from the material).
  void order_bodies_spatially();
  // Per sphere (cluster) as the files number it: its index in `spheres`
  // (`clusters`); empty while the two orders are the same.
  const std::vector<std::int32_t>& sphere_order() const { return sphere_order_; }
  const std::vector<std::int32_t>& cluster_order() const { return cluster_order_; }

  // Throws SimulationError naming the step and body if the state is unusable.
  void check_stability() const;

 private:
  template <class Law, bool Energy>
  void step_impl(const Law& law);
  template <class Law, bool Energy>
  void evaluate_pair_contacts(const Law& law);
  template <bool Energy, int Boundaries>
  void assemble_forces();
  BoundaryStepInputs boundary_inputs() const;
  template <bool Energy>
  void integrate();
  template <bool Energy, bool Orientation>
  void integrate_spheres();
  template <bool Energy>
  void integrate_clusters();
  std::array<double, 2> cluster_kinetic_energy_of(std::size_t c) const;
  void place_members(std::size_t c, const Quat& q_for_velocity);
  void rebuild_neighbors();
  SimulationState save_solver_order_state() const;
  void restore_solver_order_state(const SimulationState& state);
  void place_members(std::size_t c, const Mat3& R_pose, const Mat3& R_velocity, const Vec3& w);

  double dt_ = 0;
  double time_ = 0;
  std::int64_t step_ = 0;
  double tan_friction_ = 0;
  double energy_supplied_floor_ = 0;  // initial elastic + kinetic energy
  bool initialised_ = false;
  std::vector<std::int32_t> sphere_order_, cluster_order_;  // see sphere_order()

  AnyContactLaw law_{LinearContactLaw<false>(GrainMaterial{}, 0.5)};
  OwnedBoundaries added_boundaries_;  // after the wall box, in order
  NeighborList neighbors_;
  PairContacts pairs_;
  std::vector<BodyLoad> pair_load_;  // per entry of neighbors_.body_pair_entry
  // Per candidate pair, when the law's stiffnesses depend on the radii only
  // (kStiffnessOfRadiiOnly): computed when the lists are built, not per step.
  std::vector<ContactStiffness> pair_stiffness_;
  EnergyLedger ledger_;
  std::vector<double> body_damping_work_, body_plastic_slide_, body_plastic_roll_;  // per-step buffers
  std::vector<double> cluster_damping_work_;
  // The last step's damping work after t (see ledger()), per body and summed.
  std::vector<double> body_damping_after_t_, cluster_damping_after_t_;
  double damping_after_t_J_ = 0;
  // Per block of pairs: the springs' energy of the contacts that opened (slide, roll).
  std::vector<double> block_opening_;
  std::vector<double> volume_weight_;
  std::array<double, kStageCount> stage_seconds_{};
};

}  // namespace triax
