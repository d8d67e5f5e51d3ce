#include "swarmsim/core/params.h"

namespace swarmsim::params {

double DurationIn(TimeNs t_ns, TimeUnit unit) {
  switch (unit) {
    case TimeUnit::kSeconds:
      return NsToSeconds(t_ns);
    case TimeUnit::kMillis:
      return NsToMillis(t_ns);
    case TimeUnit::kMicros:
      return static_cast<double>(t_ns) / 1e3;
  }
  return 0;
}

TimeNs DurationFrom(double value, TimeUnit unit) {
  switch (unit) {
    case TimeUnit::kSeconds:
      return SecondsToNs(value);
    case TimeUnit::kMillis:
      return MillisToNs(value);
    case TimeUnit::kMicros:
      return MicrosToNs(value);
  }
  return 0;
}

}  // namespace swarmsim::params
