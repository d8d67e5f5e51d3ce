// Simulation time for netsim: signed 64-bit nanoseconds since the run start.
#pragma once

#include <cstdint>
#include <limits>

namespace swarmsim::netsim {

// A point in simulation time or a duration, in nanoseconds.
using TimeNs = std::int64_t;

// One microsecond in nanoseconds.
inline constexpr TimeNs kMicrosecondNs = 1'000;
// One millisecond in nanoseconds.
inline constexpr TimeNs kMillisecondNs = 1'000'000;
// One second in nanoseconds.
inline constexpr TimeNs kSecondNs = 1'000'000'000;
// A time later than any event; used as "never".
inline constexpr TimeNs kNeverNs = std::numeric_limits<TimeNs>::max();
// Speed of light in vacuum, metres per second.
inline constexpr double kSpeedOfLightMps = 299'792'458.0;

}  // namespace swarmsim::netsim
