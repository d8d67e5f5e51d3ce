// Plain value types shared by the engine's public API: vectors, quaternions, ids.
// Frames: world is local ENU (x east, y north, z up) in metres from the scenario
// origin; body is FLU (x forward, y left, z up). Time is int64 nanoseconds.
#pragma once

#include <cstdint>

namespace swarmsim::engine {

// A 3-vector of doubles; the unit is given by the field that holds it.
struct Vec3 {
  double x = 0.0;  // east (world) or forward (body) component
  double y = 0.0;  // north (world) or left (body) component
  double z = 0.0;  // up component
};

// A unit quaternion (w, x, y, z) rotating body (FLU) vectors into world (ENU).
struct Quat {
  double w = 1.0;  // scalar part
  double x = 0.0;  // vector part, x
  double y = 0.0;  // vector part, y
  double z = 0.0;  // vector part, z
};

// Index of a UAV in the swarm, 0 .. Size()-1.
using UavIndex = std::int32_t;

// Nanoseconds per second, for converting integer sim time.
inline constexpr std::int64_t kNsPerS = 1'000'000'000;

}  // namespace swarmsim::engine
