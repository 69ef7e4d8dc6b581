// Flexible membranes (the paper's one study with them, spec section 2): the
// four lateral walls replaced by four flat triangular grids of overlapping
// spheres, one per face, confined by the cell pressure sigma_c. A Boundary:
// it owns its spheres (not in SphereStore: the pair loop never sees them),
// finds its own grain-membrane candidates on a cell grid, evaluates them by
// the normal part of the linear law at membrane.stiffness_ratio of the
// grains' stiffness (frictionless, no moment), applies the pressure and
// moves its spheres (translation only: no contact turns them) in control().
//
// The pressure: each face is split into `pressure_parts` bands along the
// height; every step a part receives sigma_c x its current vector area
// (part_vector_area), shared equally by its spheres.
//
// The rules at the edges (ARCHITECTURE.md, "Flexible membranes"):
//   - heights: no sphere is clamped; every membrane sphere's height follows
//     the platens affinely, z_i = z_bottom + s_i (z_top - z_bottom) with s_i
//     fixed at placement (a membrane attached to both end caps shortens with
//     the specimen: rubber has no useful axial stiffness). The vertical
//     forces on a membrane sphere are taken by this constraint, and its work
//     goes into ledger.boundary_work. The bottom and top rows start a radius
//     from their platen and stay at their fraction, so a membrane sphere
//     never reaches a platen: there is no membrane-platen contact.
//   - where two faces meet, each face's grid ends with a column of spheres on
//     the corner line of the box (its row ends); spheres of different faces
//     never touch each other. With links (the bonded variant) each row is a
//     closed ring: neighbours along the row and, across each corner, the end
//     spheres of the two faces' rows. No links between rows. The ring law
//     (ring_tensions) has two parts: the ring's perimeter strain carries a
//     latex membrane's hoop stiffness (E_m t_m per unit height, tension only:
//     a membrane wrinkles), measured from the seated ring (end_seating resets
//     the reference perimeter); the links' deviation from the ring's mean
//     strain, which a continuous membrane loaded only normally does not have
//     (grains pushing spheres along the row), is held by a stiff linear
//     spring both ways, whose length-weighted sum is zero: it keeps the
//     spacing without adding to the hoop force, and nothing ratchets.
//   - the part vector areas do not close exactly: the mean horizontal
//     pressure force per sphere is subtracted from every sphere, so the
//     pressure's resultant is zero and the specimen cannot drift sideways.
//   - seating: from placement until the driver ends it (end_seating) the
//     membrane settles onto the specimen under sigma_c with the platens held;
//     the loading's reference state is taken after it.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "../core/core_types.hpp"
#include "boundary.hpp"
#include "wall_box.hpp"

namespace triax {

// The scene's choice of membrane (scene keys membranes.*).
struct MembraneSettings {
  double sphere_diameter_m = 0;   // 1.1 d50 in the paper
  double spacing_m = 0;           // grid spacing (target; each face gets a whole number of columns)
  double stiffness_ratio = 0.01;  // of the grains' contact modulus
  double grain_contact_modulus_Pa = 0;
  double density_kg_m3 = 0;  // of the membrane spheres (the grains', with the loading's mass scaling)
  double confining_pressure_Pa = 0;
  int pressure_parts = 8;      // bands along the height
  bool links = false;          // ring links around each row (bonded variant)
  bool link_contacts = false;  // bonded: grains touch the links' capsules, not only the spheres
  // The latex membrane whose hoop stiffness the rings carry: E_m 1.4 MPa, the
  // value ASTM D4767 and D7181 give for latex in their membrane correction,
  // and t_m 0.3 mm, a usual latex membrane for a 100 mm sand specimen (the
  // paper's Karlsruhe tests do not state theirs). Not scene keys.
  double latex_modulus_Pa = 1.4e6;
  double latex_thickness_m = 0.3e-3;
};

// Everything a state file needs to continue a run bit for bit.
struct MembraneState {
  bool placed = false;
  double radius_m = 0, mass_kg = 0, contact_modulus_Pa = 0, confining_pressure_Pa = 0;
  std::int64_t pressure_parts = 0, rows = 0;
  bool seating = false;  // settling onto the specimen before the loading's reference state
  double pressure_fraction = 1;
  double contact_depth_m = 0;  // of the grains' contacts beyond the inner surface (Membranes::contact_depth_m)
  std::vector<Vec3> position, velocity, force;            // force: the damped resultant of the last step
  std::vector<double> height_fraction;                    // s_i: z_i = z_bottom + s_i (z_top - z_bottom)
  std::vector<std::int32_t> face, part, row, column_end;  // column_end: -1 first, +1 last, 0 inside
  std::vector<std::int32_t> link_a, link_b;
  std::vector<double> link_rest_m;
  // The rings' latex hoop law: E_m, t_m, the membrane height one ring stands
  // for (platen gap at placement / rows), each ring's reference perimeter
  // (reset at the end of the seating) and the hoop energy that reset
  // released, not yet booked in the ledger (the next control() does).
  double latex_modulus_Pa = 1.4e6, latex_thickness_m = 0.3e-3, ring_band_m = 0, released_energy_J = 0;
  std::vector<double> hoop_reference_m;
};

// The membranes as the files know them (membranes_state.cpp).
const BoundaryKind& membranes_kind();

class Membranes final : public Boundary {
 public:
  // The platens (z walls of the box) are read from `box`; its owner sets it
  // before every use (Simulation::boundaries(), through attach), so copies and moves of the
  // owner never read another's box.
  void set_box(const WallBox* box) const { box_ = box; }

  // The grids on the four lateral faces of the box, inner surface on the wall
  // planes, at rest; the box's lateral walls are then retired by the caller.
  void place(const MembraneSettings& s);
  bool placed() const { return placed_; }
  // Bonded only: the grains touch the ring links' capsules instead of the
  // spheres (scene key membranes.link_contacts; see evaluate_contacts).
  void set_link_contacts(bool on) {
    link_contacts_ = on;
    built_ = false;
  }

  MembraneState state() const;
  void restore(const MembraneState& st);

  std::size_t size() const { return position_.size(); }
  double radius_m() const { return radius_; }
  const std::vector<Vec3>& positions() const { return position_; }
  const std::vector<std::int32_t>& faces() const { return face_; }
  std::size_t link_count() const { return link_a_.size(); }
  // Triangles of each face's grid (sphere indices), row by row: for the
  // pictures (figure 28), not for the physics.
  std::vector<std::int64_t> triangles() const;

  // Geometry of the membrane now.
  // Vector area of part p of face f (pointing into the specimen), m^2: the
  // part's width vector (mean of its last-column spheres minus mean of its
  // first-column spheres) crossed with its height direction (mean of its top
  // row minus mean of its bottom row, vertical for a one-row part), scaled so
  // its vertical extent is the current platen gap / pressure_parts.
  Vec3 part_vector_area(int face, int part) const;
  // Area of the horizontal section at mid-height, m^2.
  double mid_height_area_m2() const;
  // The pressure's force on each membrane sphere now (sigma_c x its part's
  // vector area over the part's count, less the mean horizontal force per
  // sphere: the horizontal resultant is zero to rounding), N.
  void pressure_forces(std::vector<Vec3>& out) const;
  const std::vector<double>& height_fractions() const { return height_fraction_; }
  // Seating (see the header comment): the driver ends it.
  bool seating() const { return seating_; }
  // How far beyond the spheres' inner surface the grains touch the
  // membrane: the force-weighted mean, along each face's outward normal, of
  // the contact points' offset from their membrane sphere's inner tip. The
  // grains sink into the hollows of the sphere grid, so the specimen's
  // lateral surface (its volume, widths and sections; the area the pressure
  // acts on) lies this far outside the inner surface. Zero before any
  // contact; updated every step from that step's contacts.
  double contact_depth_m() const { return contact_depth_; }
  // Ends the seating: each ring's hoop reference perimeter becomes its
  // length now (a laboratory measures its membrane's strain from the
  // consolidated specimen); the hoop energy released is booked as boundary
  // work by the next control().
  void end_seating();
  // Tension of each link (N, tension positive): the ring's latex hoop
  // tension plus the spacing spring's (see the header comment).
  void ring_tensions(std::vector<double>& out) const;
  // The stress the links add to the grains' lateral stress along axis (0 x,
  // 1 y), Pa: Love's sum over the links of force x branch (ring tension,
  // kink and shear springs; tension adds confinement) over the distance of
  // the two faces' sphere centres and their area: the membrane correction
  // of triaxial testing. For a square ring of side L, row band b and uniform
  // tension T it is 2T/(b L) (the lab's 2 E_m t_m eps / D for a cylinder).
  double hoop_stress_Pa(int axis) const;
  double latex_hoop_stiffness_N() const { return latex_modulus_ * latex_thickness_ * ring_band_; }
  double ring_hoop_energy_J(int j) const;
  // The membrane's force balance at the last control(): per face, the net
  // force of the grains, the links and the pressure along the face normal
  // over the pressure's, the largest of the four faces (0 at rest). A
  // heavily damped membrane creeps with little kinetic energy while the
  // grains still push it out (or it pushes them in): the seating's rest
  // test reads this, not E_kin alone. Not in the state files: every step
  // recomputes it before the driver reads it.
  double unbalanced_force_ratio() const { return unbalanced_ratio_; }
  // The share of sigma_c applied (the seating's hand-over from the walls: 0
  // at placement, then 1).
  void set_pressure_fraction(double f) { pressure_fraction_ = f; }
  double pressure_fraction() const { return pressure_fraction_; }
  // Grains that have left the membrane tube: centre outside the polygon of
  // the membrane's inner surface at its height (the test counts them).
  std::size_t escaped_grains(const SphereStore& spheres) const;
  // The active grain-membrane contacts: the grain, the force on it and the
  // vector from its centre to the contact point (for the grains' stress).
  struct GrainContact {
    std::int32_t grain;
    Vec3 force_on_grain, branch_m;
  };
  std::vector<GrainContact> grain_contacts(const SphereStore& spheres) const;
  // Elastic energy of the stretched links, kinetic energy (product form of
  // the half-step velocities, as the grains'), J.
  double own_elastic_energy() const;
  double own_kinetic_energy(double dt) const;

  // Boundary
  const char* name() const override { return "membranes"; }
  std::unique_ptr<Boundary> clone() const override { return std::make_unique<Membranes>(*this); }
  bool needs_rebuild(double max_sphere_displacement_m, double skin_m) const override;
  void build_candidates(const SphereStore& spheres, double skin_m) override;
  void evaluate_contacts(const BoundaryStepInputs& in) override;
  BoundaryLoadView loads() const override { return {sphere_offset_.data(), active_.data(), load_.data()}; }
  void control(const BoundaryStepInputs& in, EnergyLedger& ledger) override;
  void advance(double) override {}  // moved in control(), where the ledger is
  std::size_t contact_count() const override;
  void contact_elastic_energies(const SphereStore& spheres, const AnyContactLaw& law,
                                std::vector<ContactElasticEnergy>& out) const override;
  std::string overlap_violation(const SphereStore& spheres, const AnyContactLaw& law,
                                double max_overlap_fraction) const override;
  void add_own_energies(double dt, EnergySnapshot& e) const override {
    e.elastic_normal += own_elastic_energy();
    e.kinetic_trans += own_kinetic_energy(dt);
  }
  // Slices at the rows' mean heights, each the rectangle between the four
  // faces' mean inner surfaces in that row, summed by the trapezoid rule and
  // held constant from the first and last rows to the platens.
  double enclosed_volume_m3() const override;
  // Lateral: the applied pressure plus the links' hoop stress
  // (hoop_stress_Pa: the lateral stress acting on the grains); axial: the grains' push on the platens
  // (the membrane spheres never touch them) over the current mid-height
  // section.
  double mean_normal_stress_Pa(int axis) const override;
  std::array<Vec3, 2> bounds_m() const override;
  // Files (membranes_state.cpp).
  const BoundaryKind* kind() const override { return &membranes_kind(); }
  StateRecord save_state() const override;
  void restore_state(const StateRecord& record) override;
  BoundarySnapshot snapshot() const override;
  void attach(const WallBox& box) const override { set_box(&box); }

 private:
  double platen_position(int top) const;
  double platen_velocity(int top) const;
  // Rectangle between the four faces' mean inner surfaces in each row, and
  // the row's mean height, sorted by height.
  struct Slice {
    double z, area;
  };
  std::vector<Slice> slices() const;
  void index_parts();  // part_count_, part_spheres_ from face_ and part_
  void index_rings();  // link_ring_, ring_rest_sum_, ring_links_ from the links; shear_a_, shear_b_ from the grid
  double platen_next_position(int top, double dt) const;
  std::pair<double, Vec3> closest_on_link(std::size_t l, const Vec3& x) const;
  bool capsules() const { return link_contacts_ && !link_a_.empty(); }
  double contact_stiffness(double grain_radius_m) const;

  mutable const WallBox* box_ = nullptr;
  bool placed_ = false;
  bool link_contacts_ = false;
  double radius_ = 0, mass_ = 0, contact_modulus_ = 0, pressure_ = 0;
  int parts_ = 8, rows_ = 0;
  // Per membrane sphere.
  std::vector<Vec3> position_, velocity_, force_;
  std::vector<std::int32_t> face_, part_, row_, column_end_;
  std::vector<double> height_fraction_;  // s_i, fixed at placement
  bool seating_ = false;
  double pressure_fraction_ = 1;
  double contact_depth_ = 0;     // m, contact_depth_m()
  double unbalanced_ratio_ = 0;  // unbalanced_force_ratio()
  // Links (bonded variant): sphere pairs and rest lengths.
  std::vector<std::int32_t> link_a_, link_b_;
  std::vector<double> link_rest_;
  double latex_modulus_ = 1.4e6, latex_thickness_ = 0.3e-3, ring_band_ = 0, released_energy_ = 0;
  std::vector<double> hoop_reference_;  // per ring (row), m
  // Derived from the links: each link's ring, each ring's placed perimeter
  // and link count.
  std::vector<std::int32_t> link_ring_, ring_links_;
  // Neighbours in adjacent rows of one face (the triangular grid's slanted
  // edges), for the shear spring between rows (derived from the layout).
  std::vector<std::int32_t> shear_a_, shear_b_;
  std::vector<double> ring_rest_sum_;
  mutable std::vector<double> ring_length_, ring_deviation_, tension_;
  // Per part (face * parts_ + part): the count of its spheres, which share
  // its force, and their indices (for its geometry).
  std::vector<std::int32_t> part_count_;
  std::vector<std::vector<std::int32_t>> part_spheres_;
  // Grain-membrane candidates, sorted by grain then element: a membrane
  // sphere (unbonded) or a ring link (bonded: its capsule).
  std::vector<std::int32_t> grain_, sphere_;
  std::vector<double> along_;  // bonded: the contact's place t along its link (0 at link_a, 1 at link_b)
  std::vector<std::uint8_t> active_;
  std::vector<BoundaryLoad> load_;
  std::vector<double> normal_force_;  // N, for the energies and the overlap guard
  std::vector<double> depth_;         // m, each contact point beyond its membrane sphere's inner tip
  std::vector<std::int32_t> sphere_offset_;
  std::vector<Vec3> position_at_build_;
  bool built_ = false;
  // Scratch of control(), kept to avoid allocations in the step: per sphere,
  // the force of grains and links, the pressure's, the work terms.
  std::vector<Vec3> contact_force_, pressure_force_;
  std::vector<double> work_, damping_work_;
  mutable std::vector<Vec3> part_force_;
};

}  // namespace triax
