#include "swarmsim/cli/tolerance.h"

#include <algorithm>
#include <cmath>

#include "swarmsim/core/check.h"

namespace swarmsim::cli {

double Tolerance::Bound(double baseline) const {
  return std::max(abs.value_or(0), rel.value_or(0) * std::abs(baseline));
}

bool Tolerance::Allows(double baseline, double measured) const {
  return std::abs(measured - baseline) <= Bound(baseline);
}

Tolerance DefaultTolerance(const MetricClass& metric, double baseline, double step_s) {
  using scenario::MetricKind;
  SWARMSIM_DEMAND_MSG(metric.kind != MetricKind::kHost,
                      "a host measurement has no tolerance: it is not compared");
  switch (metric.kind) {
    case MetricKind::kCount:
      return {.abs = 0};
    case MetricKind::kTime: {
      const double step = step_s * metric.units_per_s;
      if (baseline == 0 || std::abs(baseline) >= step) return {.abs = step};
      return {.rel = kRateTolerance};
    }
    case MetricKind::kRate:
      return {.rel = kRateTolerance};
    case MetricKind::kValue:
    case MetricKind::kHost:
      break;
  }
  return {.rel = kValueTolerance};
}

}  // namespace swarmsim::cli
