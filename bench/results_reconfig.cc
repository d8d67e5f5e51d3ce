// The planning experiments of the thesis's §7.1.2 on swarmsim's reconfiguration
// library (docs/results-ch7.md, section "Reconfiguration"). Each mode prints one
// CSV table on stdout; bench/results/plot_reconfig.py draws docs/results/*.png.
//
// usage: bench-results-reconfig table7_1     Table 7.1: 9 UAVs linear -> mesh, 10 m, 3 sectors,
//                                             A-D
//        bench-results-reconfig sectors      Fig. 7.3: minimum sectors, linear -> {matrix, mesh,
//                                             circle}, N = 9..25
//        bench-results-reconfig transitions  Fig. 7.4: minimum sectors, 15 UAVs, every transition
//
// Setup: formations 10 m apart at 30 m, the new one centred on the start positions' centroid
// (as the master places it), the start formation's
// axis along east; the master's view of the start positions carries GNSS noise
// in table7_1 (σ 0 and 0.5 m per horizontal axis, seeded). Ideal stage motion: all
// UAVs of a stage start together at one speed; potential collision < 5 m;
// layers 5 m apart. table7_1: seeds 1..RESULTS_SEEDS (default 50), one line per seed.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "swarmsim/core/random.h"
#include "swarmsim/formation/formation.h"
#include "swarmsim/formation/ground_layout.h"
#include "swarmsim/geometry/planning_streams.h"
#include "swarmsim/reconfig/min_sectors.h"

namespace {

namespace formation = swarmsim::formation;
namespace reconfig = swarmsim::reconfig;
using formation::Shape;
using swarmsim::Vec3;

constexpr double kSpacingM = 10.0;
constexpr double kAltitudeM = 30.0;
constexpr double kCollisionM = 5.0;
constexpr double kGnssSigmasM[] = {0.0, 0.5};
constexpr int kMaxSectors = 64;

int Seeds() {
  const char* s = std::getenv("RESULTS_SEEDS");
  return s ? std::atoi(s) : 50;
}

std::vector<Vec3> Formation(Shape shape, int n) {
  return formation::MakeFormation(
      {.shape = shape, .count = n, .min_distance_m = kSpacingM, .altitude_m = kAltitudeM});
}

// The new formation as the master places it: centred on the centroid of the start positions.
std::vector<Vec3> Target(Shape shape, const std::vector<Vec3>& start) {
  return formation::MakeFormation({.shape = shape,
                                   .count = static_cast<int>(start.size()),
                                   .min_distance_m = kSpacingM,
                                   .centre = formation::Centroid(start),
                                   .altitude_m = kAltitudeM});
}

// The start positions as the master sees them: truth plus seeded GNSS noise of σ `sigma_m`.
std::vector<Vec3> Observed(const std::vector<Vec3>& truth, double sigma_m, std::uint64_t seed) {
  if (sigma_m == 0) return truth;
  swarmsim::RandomStream rng(seed, swarmsim::StreamComponent::kPlanning,
                             swarmsim::geometry::PlanningPurpose::kInstances);
  std::vector<Vec3> out = truth;
  for (Vec3& p : out) {
    p.x() += sigma_m * rng.Normal();
    p.y() += sigma_m * rng.Normal();
  }
  return out;
}

// Plans on the observed positions; the UAVs fly from where they truly are.
reconfig::Encounters Run(const std::vector<Vec3>& truth, const std::vector<Vec3>& slots,
                         const reconfig::ReconfigParams& params, double sigma_m,
                         std::uint64_t seed) {
  const auto plan = reconfig::PlanReconfiguration(Observed(truth, sigma_m, seed), slots, params);
  return reconfig::StageEncounters(reconfig::StageWaypoints(truth, plan), {}, kCollisionM);
}

void Table71() {
  std::printf("gnss_sigma_m,approach,seed,collisions,min_distance_xy_m\n");
  const auto start = Formation(Shape::kLinear, 9), slots = Target(Shape::kMesh, start);
  for (double sigma : kGnssSigmasM) {
    for (reconfig::Approach a : {reconfig::Approach::kA, reconfig::Approach::kB,
                                 reconfig::Approach::kC, reconfig::Approach::kD}) {
      for (int seed = 1; seed <= Seeds(); ++seed) {
        const reconfig::ReconfigParams params{.approach = a,
                                              .sectors = 3,
                                              .sector_offset_m = 5.0,
                                              .seed = static_cast<std::uint64_t>(seed)};
        const auto e = Run(start, slots, params, sigma, static_cast<std::uint64_t>(seed));
        std::printf("%.1f,%s,%d,%d,%.3f\n", sigma, reconfig::ApproachNames().Name(a).c_str(), seed,
                    e.potential_collisions, e.min_distance_m[1]);
      }
    }
  }
}

// On the true positions (no GNSS noise): the figures' setups are deterministic.
int MinSectors(Shape from, Shape to, int n) {
  const auto start = Formation(from, n), slots = Target(to, start);
  return reconfig::MinSectorsCollisionFree(start, slots, {}, {}, kCollisionM, kMaxSectors);
}

void SectorsVsN() {
  std::printf("from,to,n,min_sectors\n");
  for (Shape to : {Shape::kMatrix, Shape::kMesh, Shape::kCircle}) {
    for (int n = 9; n <= 25; ++n) {
      std::printf("linear,%s,%d,%d\n", formation::ShapeNames().Name(to).c_str(), n,
                  MinSectors(Shape::kLinear, to, n));
    }
  }
}

void Transitions() {
  std::printf("from,to,n,min_sectors\n");
  const Shape shapes[] = {Shape::kLinear, Shape::kMatrix, Shape::kMesh, Shape::kCircle};
  for (Shape from : shapes) {
    for (Shape to : shapes) {
      if (from == to) continue;
      std::printf("%s,%s,15,%d\n", formation::ShapeNames().Name(from).c_str(),
                  formation::ShapeNames().Name(to).c_str(), MinSectors(from, to, 15));
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "";
  if (mode == "table7_1") {
    Table71();
  } else if (mode == "sectors") {
    SectorsVsN();
  } else if (mode == "transitions") {
    Transitions();
  } else {
    std::fprintf(stderr, "usage: bench-results-reconfig table7_1|sectors|transitions\n");
    return 2;
  }
  return 0;
}
