#include "swarmsim/core/params.h"

namespace swarmsim::params {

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

}  // namespace swarmsim::params
