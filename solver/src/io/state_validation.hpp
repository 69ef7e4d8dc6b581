// A state file (prepared specimen, checkpoint, search trial) is checked
// before anything in it is used: a file altered by hand or by a tool, cut
// short or of another kind must be refused with the file and the dataset
// named (SceneError, exit 2), never overflow a buffer or start a run that
// then fails as "unstable".
#pragma once

#include <string>

namespace triax {

// Throws SceneError "PATH: DATASET: what is wrong" unless the file is an HDF5
// state file of the solver whose datasets agree with each other:
//  - root attributes kind, scene_yaml, specimen_key; groups state, driver,
//    series, snapshots;
//  - per-sphere datasets (position, velocity, angular_velocity, force,
//    torque, orientation, radius, owner) with one row per sphere, per-cluster
//    ones with one row per cluster, pair and wall-contact datasets with one
//    row per contact, walls 6 x 6, each with its column count;
//  - indices in range: pair bodies 0 <= a < b < spheres, strictly increasing
//    (a, b); wall contacts' sphere in range and wall 0..5, increasing; owner
//    -1 (free spheres, first) or a cluster, members of each cluster
//    contiguous and as many as its shape has; shapes in the library;
//  - every value finite, radii and diameters positive, time step positive,
//    wall control a known mode; driver values finite, its grain count that
//    of the state; series columns of one length; snapshots consistent.
void validate_state_file(const std::string& path);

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
