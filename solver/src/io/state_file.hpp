// State files (prepared specimens, checkpoints, search trials): everything a
// run needs to continue bit for bit. Each group is described once, as a table
// of its fields (state_file.cpp: name, unit, rows, columns, the struct member,
// the feature whose older files lack it), in the spirit of
// DriverState::fields(); writing, reading and the checks of a file all walk
// that table. A file is read once: every dataset is checked as it is read,
// and a file altered by hand or by a tool, cut short or of another kind is
// refused with the file and the dataset named (SceneError, exit 2), never
// overflows a buffer or starts a run that then fails as "unstable".
#pragma once

#include <string>
#include <vector>

#include "../triaxial/triaxial_driver.hpp"

namespace triax {

// `kind` is "checkpoint" or "specimen".
// wall_time_s: the run's wall time so far (all its processes), so that a
// resumed run reports the time of the whole run.
// scene_changes: the keys changed when the run resumed (kept from file to
// file; not written when empty).
void write_state_file(const std::string& path, const TriaxialDriver& test, const std::string& kind,
                      double wall_time_s = 0, const std::string& scene_changes = "");

struct LoadedState {
  std::string kind, scene_yaml, specimen_key;
  double wall_time_s = 0;     // of the run up to this state (0 in files from before it was kept)
  std::string scene_changes;  // "" if the scene was never changed on resume
  SimulationState simulation;
  DriverState driver;
  SeriesRecorder series;
  std::vector<Snapshot> snapshots;
};
// Throws SceneError "PATH: DATASET: what is wrong" unless the file is an HDF5
// state file of the solver whose datasets agree with each other:
//  - root attributes kind, scene_yaml, specimen_key; groups state, driver,
//    series, snapshots;
//  - every field of the tables with its rows and columns (per sphere, per
//    cluster, per contact, per wall, per membrane sphere, per link);
//  - indices in range: pair bodies 0 <= a < b < spheres, strictly increasing
//    (a, b); wall contacts' sphere in range and wall 0..5, increasing; owner
//    -1 (free spheres, first) or a cluster, members of each cluster
//    contiguous and as many as its shape has; shapes in the library;
//    membrane faces, parts, rows and links in range;
//  - every value finite, radii and diameters positive, time step positive,
//    wall control a known mode; driver values finite, its grain count that
//    of the state; series columns of one length; snapshots consistent.
LoadedState read_state_file(const std::string& path);
// Only the wall time kept in a state file (0 if it has none).
double read_state_wall_time(const std::string& path);
// Only its scene changes ("" if it has none).
std::string read_state_scene_changes(const std::string& path);

}  // namespace triax
