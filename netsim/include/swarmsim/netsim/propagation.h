// Deterministic path loss and its inverse (the maximum range for culling).
#pragma once

#include "swarmsim/core/vec.h"
#include "swarmsim/netsim/config.h"

namespace swarmsim::netsim {

/// Speed of light in vacuum [m/s] (propagation delay = distance / c).
inline constexpr double kSpeedOfLightMps = 299'792'458.0;

// Path loss in dB from `tx` to `rx` (both ENU metres) for `p` (no shadowing,
// fading or buildings). Distances below p.min_distance_m count as that.
// Two-ray ground uses z + antenna_height_m as the antenna heights and is
// never below Friis, so Friis bounds it for culling.
double PathLossDb(const PropagationParams& p, const Vec3& tx, const Vec3& rx);

// Path loss in dB at 3-D distance `d_m` with both antennas at `height_m`
// (height only matters for two-ray ground).
double PathLossAtDistanceDb(const PropagationParams& p, double d_m, double height_tx_m,
                            double height_rx_m);

// Smallest distance beyond which the path loss of `p` exceeds `budget_db`
// for any antenna heights (bisection on the monotone loss; two-ray ground
// uses Friis as the bound). Returned with a small safety factor.
double MaxRangeM(const PropagationParams& p, double budget_db);

// Thermal noise plus noise figure over `bandwidth_hz`, dBm (-174 dBm/Hz).
double NoiseDbm(double bandwidth_hz, double noise_figure_db);

// dBm to milliwatts.
inline double DbmToMw(double dbm) { return std::exp(dbm * 0.23025850929940458); }  // ln(10)/10
// Milliwatts to dBm.
inline double MwToDbm(double mw) { return 10.0 * std::log10(mw); }

}  // namespace swarmsim::netsim
