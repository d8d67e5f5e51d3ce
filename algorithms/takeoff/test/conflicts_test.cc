#include "swarmsim/takeoff/conflicts.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "swarmsim/geometry/close_pairs.h"
#include "thesis_setup.h"

namespace swarmsim::takeoff {
namespace {

using formation::Shape;
using testing::ThesisSetup;

DetectorParams With(Detector d, double g = 2.0, double range = 8.0, bool conservative = true) {
  return {.detector = d,
          .safety_m = 8.0,
          .granularity_m = g,
          .search_range_m = range,
          .conservative = conservative};
}

DetectorParams Literal(Detector d, double g = 2.0, double range = 8.0) {
  return With(d, g, range, false);
}

// Pairs of `exact` missing from `found`.
int Missed(const std::vector<UavPair>& exact, const std::vector<UavPair>& found) {
  int missed = 0;
  for (const UavPair& p : exact) {
    if (!std::binary_search(found.begin(), found.end(), p, [](const UavPair& l, const UavPair& r) {
          return l.a != r.a ? l.a < r.a : l.b < r.b;
        })) {
      ++missed;
    }
  }
  return missed;
}

TEST(Conflicts, SamplesFollowAlgorithm51) {
  const FlightPath p = MakeFlightPath({0, 0, 0}, {0, 0, 30}, {});  // straight up, 30 m
  const auto s2 = SamplePath(p, 2.0);
  ASSERT_EQ(s2.size(), 14u);  // 2, 4, …, 28: the slot itself (30) is not sampled
  EXPECT_EQ(s2.front(), (Vec3{0, 0, 2}));
  EXPECT_EQ(s2.back(), (Vec3{0, 0, 28}));
  EXPECT_EQ(SamplePath(p, 10.0).size(), 2u);  // 10, 20
}

TEST(Conflicts, CrossingDiagonalsAreFoundByEveryDetector) {
  // Two UAVs swap sides: their diagonals cross at the same altitude.
  const std::vector<FlightPath> paths{MakeFlightPath({0, 0, 0}, {100, 0, 30}, {}),
                                      MakeFlightPath({100, 0, 0}, {0, 0, 30}, {}),
                                      MakeFlightPath({0, 500, 0}, {0, 520, 30}, {})};
  EXPECT_NEAR(PathDistance(paths[0], paths[1]), 0.0, 1e-12);
  for (Detector d : {Detector::kCsth, Detector::kCsthRsr, Detector::kCsthDtd, Detector::kCsthRsrDtd,
                     Detector::kEdCst}) {
    EXPECT_EQ(DetectConflicts(paths, With(d)), (std::vector<UavPair>{{0, 1}}))
        << DetectorNames().Name(d);
  }
}

TEST(Conflicts, EdCstPrunedEqualsAllPairs) {
  for (Shape shape : {Shape::kMatrix, Shape::kCircle, Shape::kLinear}) {
    const auto s = ThesisSetup(shape, 200, 1);
    std::vector<Vec3> v;
    for (const auto& p : s.paths) v.insert(v.end(), p.vertex.begin(), p.vertex.end());
    std::vector<UavPair> naive;
    for (const auto& q : geometry::ClosePathPairsNaive(v, 4, 8.0)) naive.push_back({q.a, q.b});
    EXPECT_EQ(DetectConflicts(s.paths, With(Detector::kEdCst)), naive)
        << formation::ShapeNames().Name(shape);
  }
}

// Thesis §5.2.1: with granularity ≤ 2 m CSTH misses no conflict that ED-CST
// finds (200 UAVs, ground 10 m, air 20 m, safety 8 m). Holds for the
// conservative CSTH (the default); every pair it reports is within
// √(8² + G²) m. The thesis's literal rule misses pairs just under 8 m: those
// are counted and printed, and its pairs are all true conflicts (≤ 8 m).
TEST(Conflicts, CsthAtTwoMetresMissesNothingInTheThesisSetup) {
  for (Shape shape : {Shape::kMatrix, Shape::kCircle, Shape::kLinear}) {
    for (std::uint64_t seed : {1, 2, 3}) {
      const auto s = ThesisSetup(shape, 200, seed);
      const auto exact = DetectConflicts(s.paths, With(Detector::kEdCst));
      for (double g : {1.0, 2.0}) {
        const Detector d = Detector::kCsth;
        const auto found = DetectConflicts(s.paths, With(d, g));
        const auto literal = DetectConflicts(s.paths, Literal(d, g));
        std::printf(
            "%s seed %llu G=%.0f: ED-CST %zu, %s conservative %zu (missed %d), "
            "literal %zu (missed %d)\n",
            formation::ShapeNames().Name(shape).c_str(), static_cast<unsigned long long>(seed), g,
            exact.size(), DetectorNames().Name(d).c_str(), found.size(), Missed(exact, found),
            literal.size(), Missed(exact, literal));
        EXPECT_EQ(Missed(exact, found), 0) << formation::ShapeNames().Name(shape) << " G=" << g;
        for (const UavPair& p : found) {
          EXPECT_LE(PathDistance(s.paths[p.a], s.paths[p.b]), std::sqrt(64.0 + g * g));
        }
        for (const UavPair& p : literal) EXPECT_LE(PathDistance(s.paths[p.a], s.paths[p.b]), 8.0);
      }
    }
  }
}

TEST(Conflicts, RsrWithRangeEqualToSafetyEqualsCsth) {
  for (Shape shape : {Shape::kMatrix, Shape::kCircle}) {
    const auto s = ThesisSetup(shape, 200, 4);
    EXPECT_EQ(DetectConflicts(s.paths, With(Detector::kCsthRsr, 2.0, 8.0)),
              DetectConflicts(s.paths, With(Detector::kCsth, 2.0)));
    EXPECT_EQ(DetectConflicts(s.paths, Literal(Detector::kCsthRsr, 2.0, 8.0)),
              DetectConflicts(s.paths, Literal(Detector::kCsth, 2.0)));
    // The box prefilter changes the cost, not the pairs.
    DetectorParams full = With(Detector::kCsth, 2.0);
    full.box_prefilter = false;
    EXPECT_EQ(DetectConflicts(s.paths, full), DetectConflicts(s.paths, With(Detector::kCsth, 2.0)));
  }
}

TEST(Conflicts, CoarseParametersMissConflicts) {
  // Thesis Figs. 5.9 and 5.10: coarse granularity or a narrow search range
  // leave conflicts undetected.
  int missed_g10 = 0, missed_r1 = 0;
  for (Shape shape : {Shape::kMatrix, Shape::kCircle, Shape::kLinear}) {
    const auto s = ThesisSetup(shape, 200, 1);
    const auto exact = DetectConflicts(s.paths, With(Detector::kEdCst));
    missed_g10 += Missed(exact, DetectConflicts(s.paths, Literal(Detector::kCsthRsr, 10.0)));
    missed_r1 += Missed(exact, DetectConflicts(s.paths, Literal(Detector::kCsthRsr, 2.0, 1.0)));
    // The conservative rule holds even at G = 10 m (at the price of more pairs).
    EXPECT_EQ(Missed(exact, DetectConflicts(s.paths, With(Detector::kCsthRsr, 10.0))), 0);
  }
  std::printf("missed at G = 10 m: %d; missed with range 1 m: %d\n", missed_g10, missed_r1);
  EXPECT_GT(missed_g10, 0);
  EXPECT_GT(missed_r1, 0);
}

TEST(Conflicts, DtdOnlySkipsPairs) {
  for (Shape shape : {Shape::kMatrix, Shape::kCircle, Shape::kLinear}) {
    const auto s = ThesisSetup(shape, 200, 1);
    const auto exact = DetectConflicts(s.paths, With(Detector::kEdCst));
    const auto rsr = DetectConflicts(s.paths, With(Detector::kCsthRsr));
    const auto both = DetectConflicts(s.paths, With(Detector::kCsthRsrDtd));
    EXPECT_EQ(Missed(both, rsr), 0);  // DTD ⊆ no-DTD
    std::printf("%s: ED-CST %zu, CSTH+RSR %zu, CSTH+RSR+DTD %zu (misses %d)\n",
                formation::ShapeNames().Name(shape).c_str(), exact.size(), rsr.size(), both.size(),
                Missed(exact, both));
  }
}

TEST(Conflicts, RejectsBadParameters) {
  const std::vector<FlightPath> paths;
  try {
    DetectConflicts(paths, {.detector = Detector::kCsth, .granularity_m = 0});
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(),
                 "takeoff: granularity_m: 0.000000 is not allowed, need a finite step > 0 m");
  }
  EXPECT_THROW(DetectConflicts(paths, {.safety_m = -1}), std::invalid_argument);
  EXPECT_EQ(DetectorNames().Find("csth_rsr_dtd"), Detector::kCsthRsrDtd);
  EXPECT_EQ(DetectorNames().Find("exact"), std::nullopt);
}

}  // namespace
}  // namespace swarmsim::takeoff
