#include "boundary_registry.hpp"

#include "membranes.hpp"

namespace triax {

const std::vector<const BoundaryKind*>& boundary_kinds() {
  static const std::vector<const BoundaryKind*> kinds = {
      &membranes_kind(),
  };
  return kinds;
}

const BoundaryKind* find_boundary_kind(const std::string& name) {
  for (const BoundaryKind* k : boundary_kinds())
    if (name == k->name) return k;
  return nullptr;
}

}  // namespace triax
