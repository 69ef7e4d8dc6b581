// The kinds of boundary beyond the wall box, as the files know them: the
// state and result readers look for each kind's groups, and a restored
// Simulation makes its boundaries from them. A new kind is one line in
// boundary_registry.cpp.
#pragma once

#include <string>
#include <vector>

#include "boundary.hpp"

namespace triax {

const std::vector<const BoundaryKind*>& boundary_kinds();
// nullptr if no kind has that name.
const BoundaryKind* find_boundary_kind(const std::string& name);

}  // namespace triax
