// Basic vocabulary shared by every part of the solver: vectors, indices, errors.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <stdexcept>
#include <string>

namespace triax {

using Vec3 = Eigen::Vector3d;
using Quat = Eigen::Quaterniond;
using Mat3 = Eigen::Matrix3d;
using BodyId = std::int32_t;

// A run that cannot go on (instability, unreachable target, ...). The message
// names the step and the body where that applies; the CLI turns it into a
// one-line error and a non-zero exit.
struct SimulationError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A scene that is malformed or out of range; the message names file, line, key.
struct SceneError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

constexpr double kPi = 3.14159265358979323846;
inline double degrees_to_radians(double deg) { return deg * kPi / 180.0; }

}  // namespace triax
