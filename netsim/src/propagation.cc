#include "swarmsim/netsim/propagation.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace swarmsim::netsim {
namespace {

double FriisDb(const PropagationParams& p, double d) {
  const double lambda = kSpeedOfLightMps / p.frequency_hz;
  return 20.0 * std::log10(4.0 * std::numbers::pi * d / lambda) + p.system_loss_db;
}

}  // namespace

double PathLossAtDistanceDb(const PropagationParams& p, double d_m, double height_tx_m,
                            double height_rx_m) {
  const double d = std::max(d_m, p.min_distance_m);
  switch (p.model) {
    case PathLossModel::kFriis:
      return FriisDb(p, d);
    case PathLossModel::kLogDistance: {
      const double r = std::max(d / p.reference_distance_m, 1.0);
      return p.reference_loss_db + 10.0 * p.exponent * std::log10(r);
    }
    case PathLossModel::kTwoRayGround: {
      const double lambda = kSpeedOfLightMps / p.frequency_hz;
      const double ht = std::max(height_tx_m, 0.0), hr = std::max(height_rx_m, 0.0);
      const double crossover = 4.0 * std::numbers::pi * ht * hr / lambda;
      if (d <= crossover) return FriisDb(p, d);
      return 40.0 * std::log10(d) - 20.0 * std::log10(ht * hr) + p.system_loss_db;
    }
    case PathLossModel::kThreeLogDistance: {
      const double d0 = p.reference_distance_m, d1 = p.three_log_d1_m, d2 = p.three_log_d2_m;
      double loss = p.reference_loss_db;
      if (d <= d0) return loss;
      loss += 10.0 * p.three_log_n0 * std::log10(std::min(d, d1) / d0);
      if (d > d1) loss += 10.0 * p.three_log_n1 * std::log10(std::min(d, d2) / d1);
      if (d > d2) loss += 10.0 * p.three_log_n2 * std::log10(d / d2);
      return loss;
    }
  }
  return 0.0;
}

double PathLossDb(const PropagationParams& p, const Vec3& tx, const Vec3& rx) {
  return PathLossAtDistanceDb(p, (tx - rx).norm(), tx.z() + p.antenna_height_m,
                              rx.z() + p.antenna_height_m);
}

double MaxRangeM(const PropagationParams& p, double budget_db) {
  PropagationParams bound = p;
  if (bound.model == PathLossModel::kTwoRayGround) bound.model = PathLossModel::kFriis;
  const auto loss = [&](double d) { return PathLossAtDistanceDb(bound, d, 0, 0); };
  double lo = 0.0, hi = 1.0;
  while (loss(hi) <= budget_db && hi < 1e9) hi *= 2.0;
  if (loss(hi) <= budget_db) return hi;
  for (int i = 0; i < 200 && hi - lo > 1e-9 * hi; ++i) {
    const double mid = 0.5 * (lo + hi);
    (loss(mid) <= budget_db ? lo : hi) = mid;
  }
  return hi * (1.0 + 1e-6) + 1e-3;
}

double NoiseDbm(double bandwidth_hz, double noise_figure_db) {
  return -174.0 + 10.0 * std::log10(bandwidth_hz) + noise_figure_db;
}

}  // namespace swarmsim::netsim
