// An XDMF description beside a result file, so that ParaView (or VisIt) opens
// the snapshots as point clouds with radius, velocity and displacement
// fluctuation, one time step per snapshot (time = eps1).
#pragma once

#include <string>

#include "../triaxial/triaxial_driver.hpp"

namespace triax {

// `h5_path` is the result file; the XDMF goes beside it with the suffix
// replaced by .xdmf, written to a temporary file and renamed.
std::string write_snapshot_xdmf(const std::string& h5_path, const TriaxialDriver& test);

}  // namespace triax
