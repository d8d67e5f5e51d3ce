#include "swarmsim/netsim/propagation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace swarmsim::netsim {
namespace {

TEST(Propagation, LogDistanceIsNs3Default) {
  PropagationParams p;  // log-distance, n = 3, 46.6777 dB at 1 m
  EXPECT_NEAR(PathLossAtDistanceDb(p, 1.0, 0, 0), 46.6777, 1e-9);
  EXPECT_NEAR(PathLossAtDistanceDb(p, 100.0, 0, 0), 46.6777 + 60.0, 1e-9);
}

TEST(Propagation, FriisAndTwoRayGround) {
  PropagationParams p;
  p.model = PathLossModel::kFriis;
  p.frequency_hz = 5.9e9;
  const double lambda = kSpeedOfLightMps / 5.9e9;
  EXPECT_NEAR(PathLossAtDistanceDb(p, 100.0, 0, 0),
              20 * std::log10(4 * std::numbers::pi * 100 / lambda), 1e-9);
  p.model = PathLossModel::kTwoRayGround;
  // Above the crossover distance 4 pi ht hr / lambda: 40 log d - 20 log(ht hr).
  EXPECT_NEAR(PathLossAtDistanceDb(p, 2000.0, 1.5, 1.5),
              40 * std::log10(2000.0) - 20 * std::log10(2.25), 1e-9);
  // Below it: Friis.
  PropagationParams f = p;
  f.model = PathLossModel::kFriis;
  EXPECT_NEAR(PathLossAtDistanceDb(p, 10.0, 1.5, 1.5), PathLossAtDistanceDb(f, 10.0, 0, 0), 1e-9);
}

TEST(Propagation, ThreeLogDistanceBreakpoints) {
  PropagationParams p;
  p.model = PathLossModel::kThreeLogDistance;
  EXPECT_NEAR(PathLossAtDistanceDb(p, 200.0, 0, 0), 46.6777 + 19.0 * std::log10(200.0), 1e-9);
  EXPECT_NEAR(PathLossAtDistanceDb(p, 1000.0, 0, 0),
              46.6777 + 19.0 * std::log10(200.0) + 38.0 * std::log10(2.5) + 38.0 * std::log10(2.0),
              1e-9);
}

TEST(Propagation, MaxRangeInvertsTheLoss) {
  for (auto model :
       {PathLossModel::kFriis, PathLossModel::kLogDistance, PathLossModel::kThreeLogDistance}) {
    PropagationParams p;
    p.model = model;
    const double r = MaxRangeM(p, 120.0);
    EXPECT_LE(PathLossAtDistanceDb(p, r * (1 - 1e-5), 0, 0), 120.0 + 1e-6);
    EXPECT_GT(PathLossAtDistanceDb(p, r * 1.001, 0, 0), 120.0);
  }
  // Default dcf budget: 16.02 + 5 + 5 + 101 dB -> about 476 m.
  EXPECT_NEAR(MaxRangeM(PropagationParams{}, 16.0206 + 10.0 + 101.0), 476.0, 2.0);
}

TEST(Propagation, NoiseAt20MHz) { EXPECT_NEAR(NoiseDbm(20e6, 7.0), -93.99, 0.01); }

}  // namespace
}  // namespace swarmsim::netsim
