// Angles: degrees (what users write) and radians (what the models compute in).
#pragma once

#include <cmath>
#include <numbers>

namespace swarmsim {

/// pi.
inline constexpr double kPi = std::numbers::pi;

/// `deg` degrees in radians.
inline constexpr double DegToRad(double deg) { return deg * (kPi / 180.0); }
/// `rad` radians in degrees.
inline constexpr double RadToDeg(double rad) { return rad * (180.0 / kPi); }

/// `rad` wrapped into (-pi, pi].
inline double WrapPi(double rad) {
  double a = std::remainder(rad, 2.0 * kPi);
  if (a <= -kPi) a += 2.0 * kPi;
  return a;
}

}  // namespace swarmsim
