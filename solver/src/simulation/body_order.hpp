// Bodies renumbered in a spatial order (#33): a contact's two bodies then
// sit close in every per-body array, so the pair loop finds its second body
// in a cache line it has just read instead of one a plane of the grid away.
//
// The order is a Morton (z-order) key of a cell grid, ties by id, so it is
// a pure function of the positions: free spheres by their centres, then
// clusters by their centres of mass, each cluster's members contiguous, in
// the shape's order, after their cluster's place.
#pragma once

#include <cstdint>
#include <vector>

#include "simulation.hpp"

namespace triax {

// new_id = sphere[old_id], new_cluster = cluster[old_cluster].
struct BodyPermutation {
  std::vector<BodyId> sphere;
  std::vector<std::int32_t> cluster;
};

// The Morton key of each point's cell (cells `cell_m` wide from the lowest
// corner of the points), 21 bits per axis.
std::vector<std::uint64_t> morton_keys(const std::vector<Vec3>& points, double cell_m);

// The spatial order of a state's bodies: free spheres on cells one mean free
// diameter wide, clusters on cells one mean grain diameter wide.
BodyPermutation spatial_order(const SimulationState& st);

BodyPermutation inverse(const BodyPermutation& p);

// The state with every body renumbered (per-body arrays moved, owners,
// contact pairs and wall contacts renamed and re-sorted; a pair whose ends
// swap has its history seen from the other body: normal, shear force and
// moment negated). The boundaries' records are kept as they are: none holds
// a grain's id (the membranes' name their own spheres only).
SimulationState permuted(const SimulationState& st, const BodyPermutation& p);

// A per-sphere array in the solver's order (sphere_order as Simulation
// keeps it: per body as the files number it, its solver index), in the
// files' order; unchanged where the order is empty.
template <class T>
std::vector<T> in_file_order(const std::vector<T>& solver, const std::vector<std::int32_t>& order) {
  if (order.empty() || solver.size() != order.size()) return solver;
  std::vector<T> out(solver.size());
  for (std::size_t i = 0; i < order.size(); ++i) out[i] = solver[static_cast<std::size_t>(order[i])];
  return out;
}

// Mean |a - b| over a state's candidate pairs (all, and those touching).
struct IdGap {
  double candidates = 0, contacts = 0;
};
IdGap mean_id_gap(const PairContacts& pairs);

}  // namespace triax
