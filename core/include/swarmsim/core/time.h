// Simulation time: signed 64-bit nanoseconds since the start of the run, and
// the one set of conversions from the seconds and milliseconds users write.
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>

namespace swarmsim {

/// A point in simulation time or a duration [ns].
using TimeNs = std::int64_t;

/// One microsecond [ns].
inline constexpr TimeNs kNsPerUs = 1'000;
/// One millisecond [ns].
inline constexpr TimeNs kNsPerMs = 1'000'000;
/// One second [ns].
inline constexpr TimeNs kNsPerS = 1'000'000'000;
/// A time later than any event ("never").
inline constexpr TimeNs kNeverNs = std::numeric_limits<TimeNs>::max();

/// `s` seconds as the nearest whole nanosecond. `s` must be finite and within
/// +-9.2e9 s (the caller's input validation guarantees it).
inline TimeNs SecondsToNs(double s) { return std::llround(s * 1e9); }
/// `ms` milliseconds as the nearest whole nanosecond.
inline TimeNs MillisToNs(double ms) { return std::llround(ms * 1e6); }
/// `us` microseconds as the nearest whole nanosecond.
inline TimeNs MicrosToNs(double us) { return std::llround(us * 1e3); }
/// `t_ns` in seconds (a division, so whole milliseconds give exact decimals).
inline constexpr double NsToSeconds(TimeNs t_ns) { return static_cast<double>(t_ns) / 1e9; }
/// `t_ns` in milliseconds.
inline constexpr double NsToMillis(TimeNs t_ns) { return static_cast<double>(t_ns) / 1e6; }

}  // namespace swarmsim
