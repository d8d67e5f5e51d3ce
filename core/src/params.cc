#include "swarmsim/core/params.h"

#include <cmath>

namespace swarmsim::params {

namespace {

// Nanoseconds in one `unit`.
double NsPer(TimeUnit unit) {
  switch (unit) {
    case TimeUnit::kSeconds:
      return 1e9;
    case TimeUnit::kMillis:
      return 1e6;
    case TimeUnit::kMicros:
      return 1e3;
  }
  return 1;
}

}  // namespace

double DurationIn(TimeNs t_ns, TimeUnit unit) { return static_cast<double>(t_ns) / NsPer(unit); }

TimeNs DurationFrom(double value, TimeUnit unit) { return std::llround(value * NsPer(unit)); }

}  // namespace swarmsim::params
