// Table 8.3 in closed loop: Algorithm 8.1 against Algorithm 8.2 (closed_loop.h).
#include "closed_loop.h"

namespace swarmsim::landing {
namespace {

using closed_loop::Outcome;
using closed_loop::RunLanding;

// Table 8.3: Algorithm 8.1 is slower than Algorithm 8.2 from the same height
// (10 m; 8.1 descends at a constant 0.15 m/s, 8.2 by eq. 8.1 and climbs back
// when it loses the marker). Measured (seed 2): 8.1 switched markers 31 times
// and landed without abort, 0.16 m off, in 66.1 s; 8.2: 0.31 m, 57.0 s, one
// switch, no abort.
TEST(LandingAgent, StaticIsSlowerThanAdaptive) {
  const Outcome fixed = RunLanding(Strategy::kStatic, 2, 5.0, 150.0, 10.0);
  const Outcome adaptive = RunLanding(Strategy::kAdaptive, 2, 5.0, 150.0, 10.0);
  EXPECT_TRUE(fixed.landed);
  EXPECT_TRUE(adaptive.landed);
  EXPECT_FALSE(adaptive.counters.aborted);
  EXPECT_LT(adaptive.touchdown_error_m, 0.5);
  EXPECT_GT(fixed.time_s, adaptive.time_s);
}

}  // namespace
}  // namespace swarmsim::landing
