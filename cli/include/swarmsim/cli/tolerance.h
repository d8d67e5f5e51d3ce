// How far a metric may move from its baseline unnoticed (`swarmsim check`,
// docs/check.md): an absolute and/or a relative tolerance per metric, and the
// default a newly recorded metric gets from its kind.
#pragma once

#include <optional>
#include <string>

#include "swarmsim/scenario/module_descriptor.h"

namespace swarmsim::cli {

/// A metric's tolerance, `{"abs": a, "rel": r}` in a baseline file: a measured value m
/// passes against baseline b if |m - b| <= max(a, r * |b|). At least one is set.
struct Tolerance {
  std::optional<double> abs{};  ///< absolute, in the metric's unit (>= 0; none: 0)
  std::optional<double> rel{};  ///< relative to |b| (>= 0, 0.01 = 1 %; none: 0)

  /// The largest accepted |m - b| for baseline `baseline`: max(abs, rel * |baseline|).
  double Bound(double baseline) const;
  /// True if `measured` is within Bound(baseline) of `baseline`.
  bool Allows(double baseline, double measured) const;
};

/// What a check needs to know about a metric besides its value.
struct MetricClass {
  scenario::MetricKind kind = scenario::MetricKind::kValue;  ///< count, time, rate, value, host
  double units_per_s = 1;  ///< kTime: the metric's units in one second (1e3 for `*_ms`); else 1
};

/// Relative default of rates, ratios and fractions: 1 %.
inline constexpr double kRateTolerance = 0.01;
/// Relative default of every other measured value: 0.1 %.
inline constexpr double kValueTolerance = 0.001;

/// The tolerance a metric of class `metric` with baseline `baseline` gets when it is
/// first recorded, in a scenario whose lockstep step is `step_s` [s]: counts exact
/// ({"abs": 0}); times one step in the metric's unit, except a time below one step but
/// not zero (a mean of sub-step delays), which is relative like a rate; rates
/// {"rel": kRateTolerance}; values {"rel": kValueTolerance}. kHost metrics are never
/// recorded (aborts).
Tolerance DefaultTolerance(const MetricClass& metric, double baseline, double step_s);

}  // namespace swarmsim::cli
