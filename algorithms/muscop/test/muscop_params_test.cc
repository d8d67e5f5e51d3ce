// Where MUSCOP's slaves land: the safe spacing and the landing scale derived from it.
#include "swarmsim/muscop/muscop_params.h"

#include <gtest/gtest.h>

#include <cmath>

namespace swarmsim::muscop {
namespace {

TEST(MuscopParams, TheSafeLandingSpacingIsTheVehiclePlusThreeSigmasBetweenTwoEstimates) {
  EXPECT_NEAR(SafeLandingSpacingM(1.5, 0.5), 0.5 + 3 * std::sqrt(2.0) * 1.5, 1e-12);  // 6.86 m
  EXPECT_NEAR(SafeLandingSpacingM(0.05, 0.7), 0.7 + 3 * std::sqrt(2.0) * 0.05, 1e-12);
}

TEST(MuscopParams, TheLandingScaleKeepsSlavesTheLandingSpacingApart) {
  MuscopParams p;  // landing_scale 0.2
  p.landing_spacing_m = 6.0;
  EXPECT_DOUBLE_EQ(LandingScale(p, 20.0), 0.3);  // the take-off's 20 m: 6 m apart
  EXPECT_DOUBLE_EQ(LandingScale(p, 50.0), 0.2);  // the thesis's 0.2 is farther
  EXPECT_DOUBLE_EQ(LandingScale(p, 4.0), 1.0);   // never wider than the formation
  EXPECT_DOUBLE_EQ(LandingScale(p, 0.0), 1.0);   // spacing unknown: the formation itself
  p.landing_spacing_m = 0.0;                     // landing_scale alone
  EXPECT_DOUBLE_EQ(LandingScale(p, 20.0), 0.2);
}

}  // namespace
}  // namespace swarmsim::muscop
