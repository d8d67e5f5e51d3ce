// Checks of the planning libraries' inputs (assignment, formation, take-off):
// positions finite and within kMaxCoordinateM of the origin on every axis,
// lengths finite, of the right sign and at most kMaxCoordinateM. Each check
// throws std::invalid_argument "<key>: <what is wrong>, <what is allowed>";
// the Python bindings raise it as ValueError. Inside these bounds every
// distance, squared distance and segment-distance product the planners
// compute stays finite, so no planning input can overflow.
#pragma once

#include <span>
#include <string_view>

#include "swarmsim/core/vec.h"

namespace swarmsim::geometry {

/// Largest |coordinate| and length a planning function accepts, m: far beyond
/// any swarm (about 2.6 times the Moon's distance), small enough that the
/// fourth powers in the segment distances (≈ 1e38 m⁴) cannot overflow.
inline constexpr double kMaxCoordinateM = 1e9;

/// Throws unless every coordinate of every point is finite and within
/// ±kMaxCoordinateM. Message: "<key>: position <i> has a coordinate that is not
/// finite" or "<key>: position <i> has a coordinate beyond ±1e9 m (<value>)".
void CheckPositions(std::span<const Vec3> points, std::string_view key);

/// One point, as CheckPositions: "<key> has a coordinate that is not finite".
void CheckPosition(const Vec3& point, std::string_view key);

/// Throws unless angle_rad is finite: "<key>: must be finite" (any finite angle is allowed).
void CheckAngle(double angle_rad, std::string_view key);

/// Throws unless length_m is finite, > 0 (>= 0 if allow_zero) and at most
/// kMaxCoordinateM. `what` names the quantity in the message ("distance",
/// "step", "height", "range"): "<key>: <value> is not allowed, need a finite
/// <what> > 0 m" (">= 0 m"), or "..., need a <what> of at most 1e9 m".
void CheckLength(double length_m, std::string_view key, std::string_view what, bool allow_zero);

}  // namespace swarmsim::geometry
