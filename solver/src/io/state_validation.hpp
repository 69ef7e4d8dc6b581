// The geometry of a state read from a state file (state_file.hpp reads and
// checks its datasets), before the run that continues it.
#pragma once

#include <string>

namespace triax {

struct SimulationState;

// The geometry of a state read from `path`, against the scene that will
// continue it: no sphere's centre beyond a (not retired) wall, and no
// overlap of two spheres of different grains, or of a sphere and a wall,
// beyond max_overlap_fraction of the smaller radius (the rule the first step
// would stop on, blaming the time step). SceneError naming the file and the
// body, exit 2: the fault is the file (a grain moved or radii changed by hand).
// with_overlaps false (a checkpoint): the centres only, as a checkpoint may be
// written between two steps of the overlap guard (every 200 steps) and hold
// an overlap the run would have survived.
void check_state_geometry(const std::string& path, const SimulationState& state, double max_overlap_fraction,
                          bool with_overlaps = true);

}  // namespace triax
