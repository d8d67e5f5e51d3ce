// The planning experiments of the thesis's chapters 4 and 5 on swarmsim's
// libraries (docs/results-takeoff.md). Each mode prints one CSV table on
// stdout; bench/results/plot_results.py turns them into docs/results/*.png.
// Times are process CPU time (the machine is shared), ms.
//
// usage: bench-results-planning assignment [n...]   Figs. 4.2–4.9: heuristic vs KMA
//        bench-results-planning irregular           Tables 4.1, 4.2: Figs. 4.10, 4.11
//        bench-results-planning granularity         Figs. 5.8, 5.9: CSTH, G = 1..10 m
//        bench-results-planning range               Fig. 5.10: CSTH+RSR, range 0..10 m
//        bench-results-planning variants [n...]     Figs. 5.11–5.16: CSTH variants, ED-CST
//
// Setups (thesis §4.2, §5.2): ground random ≥ 10 m apart (chapter 4 does not
// give its ground layout; the chapter-5 one is used), air formation 20 m apart
// at 30 m centred above the ground centroid, potential collision < 5 m,
// take-off safety 8 m, 3-segment paths with SA1 10 m and SA2 10 m below the
// slot, KMA assignment for chapter 5. Seeds 1..kSeeds, one line per seed.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <numbers>
#include <string>
#include <vector>

#include "swarmsim/assignment/assignment.h"
#include "swarmsim/formation/formation.h"
#include "swarmsim/formation/ground_layout.h"
#include "swarmsim/takeoff/conflicts.h"
#include "swarmsim/takeoff/flight_path.h"

namespace {

namespace assignment = swarmsim::assignment;
namespace formation = swarmsim::formation;
namespace takeoff = swarmsim::takeoff;
using formation::Shape;
using swarmsim::Vec3;
using takeoff::Detector;

constexpr Shape kShapes[] = {Shape::kCircle, Shape::kLinear, Shape::kMatrix};

// Process CPU time, ms.
double CpuMs() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

// CPU time of f(), ms: repeated until 50 ms have been spent (at least once), mean.
template <typename F>
double Time(F&& f) {
  int runs = 0;
  const double t0 = CpuMs();
  double t = t0;
  do {
    f();
    ++runs;
    t = CpuMs();
  } while (t - t0 < 50.0 && runs < 1000);
  return (t - t0) / runs;
}

std::vector<int> Sizes(int argc, char** argv, const std::vector<int>& fallback) {
  std::vector<int> out;
  for (int i = 2; i < argc; ++i) out.push_back(std::atoi(argv[i]));
  return out.empty() ? fallback : out;
}

const char* Name(Shape s) { return formation::ShapeNames().Name(s).c_str(); }

struct Setup {
  std::vector<Vec3> ground, air;
};

// The thesis's §5.2 setup: n UAVs randomly ≥ 10 m apart, air `shape` 20 m apart at 30 m.
Setup Thesis(Shape shape, int n, std::uint64_t seed) {
  Setup s;
  s.ground = formation::MakeRandomGround(n, 10.0, Vec3::Zero(), seed);
  s.air = formation::MakeFormation({.shape = shape,
                                    .count = n,
                                    .min_distance_m = 20.0,
                                    .centre = formation::Centroid(s.ground),
                                    .altitude_m = 30.0});
  return s;
}

std::vector<takeoff::FlightPath> KmaPaths(const Setup& s) {
  const auto a = assignment::Assign(
      s.ground, s.air, {.method = assignment::Method::kKuhnMunkres, .count_collisions = false});
  return takeoff::MakeFlightPaths(s.ground, s.air, a.slot_of_uav, {});
}

int Missed(const std::vector<takeoff::UavPair>& exact, const std::vector<takeoff::UavPair>& found) {
  int m = 0;
  for (const auto& p : exact)
    m += !std::binary_search(found.begin(), found.end(), p, [](const auto& x, const auto& y) {
      return x.a != y.a ? x.a < y.a : x.b < y.b;
    });
  return m;
}

// Figs. 4.2–4.9: calculation time, total distance, potential collisions.
void AssignmentSweep(const std::vector<int>& sizes, int seeds) {
  std::printf(
      "formation,n,seed,heuristic_ms,kma_ms,heuristic_distance_m,kma_distance_m,"
      "heuristic_collisions,kma_collisions\n");
  for (Shape shape : kShapes) {
    for (int n : sizes) {
      for (int seed = 1; seed <= seeds; ++seed) {
        const Setup s = Thesis(shape, n, seed);
        assignment::AssignmentResult h, k;
        const assignment::AssignmentParams no_count{.count_collisions = false};
        auto hp = no_count, kp = no_count;
        hp.method = assignment::Method::kHeuristic;
        kp.method = assignment::Method::kKuhnMunkres;
        const double th = Time([&] { h = assignment::Assign(s.ground, s.air, hp); });
        const double tk = Time([&] { k = assignment::Assign(s.ground, s.air, kp); });
        const auto rh = assignment::Evaluate(s.ground, s.air, h.slot_of_uav, 5.0);
        const auto rk = assignment::Evaluate(s.ground, s.air, k.slot_of_uav, 5.0);
        std::printf("%s,%d,%d,%.4f,%.4f,%.1f,%.1f,%d,%d\n", Name(shape), n, seed, th, tk,
                    rh.total_distance_m, rk.total_distance_m, rh.potential_collisions,
                    rk.potential_collisions);
        std::fflush(stdout);
      }
    }
  }
}

// Tables 4.1 and 4.2: 25 UAVs. Table 4.1: ground linear 50 m apart, air 10 m
// apart, shifted by (0, 0), (50, 0), (0, 50) m. Table 4.2: two clusters (20 + 5,
// matrices 50 m apart inside, centres 500 m apart), the air formation 10 m apart
// between them.
void Irregular() {
  std::printf(
      "table,air,shift,heuristic_ms,kma_ms,heuristic_distance_m,kma_distance_m,"
      "heuristic_collisions,kma_collisions\n");
  const auto row = [](const char* table, Shape shape, const char* shift,
                      const std::vector<Vec3>& ground, const std::vector<Vec3>& air) {
    assignment::AssignmentResult h, k;
    const double th = Time([&] {
      h = assignment::Assign(ground, air,
                             {.method = assignment::Method::kHeuristic, .count_collisions = false});
    });
    const double tk = Time([&] {
      k = assignment::Assign(
          ground, air, {.method = assignment::Method::kKuhnMunkres, .count_collisions = false});
    });
    const auto rh = assignment::Evaluate(ground, air, h.slot_of_uav, 5.0);
    const auto rk = assignment::Evaluate(ground, air, k.slot_of_uav, 5.0);
    std::printf("%s,%s,%s,%.4f,%.4f,%.1f,%.1f,%d,%d\n", table, Name(shape), shift, th, tk,
                rh.total_distance_m, rk.total_distance_m, rh.potential_collisions,
                rk.potential_collisions);
  };
  const auto ground =
      formation::MakeFormation({.shape = Shape::kLinear, .count = 25, .min_distance_m = 50.0});
  const struct {
    const char* name;
    Vec3 shift;
  } shifts[] = {{"0", {0, 0, 0}}, {"x50", {50, 0, 0}}, {"y50", {0, 50, 0}}};
  for (Shape shape : kShapes) {
    for (const auto& sh : shifts) {
      const auto air = formation::MakeShiftedAir(
          ground, {.shape = shape, .count = 25, .min_distance_m = 10.0, .altitude_m = 30.0},
          sh.shift);
      row("4.1", shape, sh.name, ground, air);
    }
  }
  const auto clusters = formation::MakeTwoClusters(
      {.large_count = 20, .small_count = 5, .min_distance_m = 50.0, .separation_m = 500.0});
  for (Shape shape : kShapes) {
    const auto air = formation::MakeFormation(
        {.shape = shape, .count = 25, .min_distance_m = 10.0, .altitude_m = 30.0});
    row("4.2", shape, "0", clusters, air);
  }
}

// The thesis's rule and cost for `p`: neither the conservative bound nor the box prefilter.
takeoff::DetectorParams ThesisRule(takeoff::DetectorParams p) {
  p.conservative = false;
  p.box_prefilter = false;
  return p;
}

// Calls f(shape, seed, paths, exact) for the KMA paths of the §5.2 setup of 200 UAVs, every
// shape and seed 1..seeds, with their exact (ED-CST) conflicts.
template <typename F>
void ForThesisPaths(int seeds, F&& f) {
  for (Shape shape : kShapes) {
    for (int seed = 1; seed <= seeds; ++seed) {
      const auto paths = KmaPaths(Thesis(shape, 200, seed));
      f(shape, seed, paths, takeoff::DetectConflicts(paths, {}));
    }
  }
}

// The conflicts a detector found and its CPU time.
struct Detection {
  std::vector<takeoff::UavPair> pairs;
  double ms = 0.0;  // as Time()
};

// DetectConflicts(paths, params), timed.
Detection Detect(const std::vector<takeoff::FlightPath>& paths,
                 const takeoff::DetectorParams& params) {
  Detection d;
  d.ms = Time([&] { d.pairs = takeoff::DetectConflicts(paths, params); });
  return d;
}

// Figs. 5.8, 5.9: CSTH (thesis rule and cost) against the granularity, 200 UAVs.
void Granularity(int seeds) {
  std::printf(
      "formation,seed,granularity_m,exact_conflicts,csth_ms,csth_missed,"
      "conservative_ms,conservative_missed,conservative_extra\n");
  ForThesisPaths(seeds, [](Shape shape, int seed, const auto& paths, const auto& exact) {
    for (int g = 1; g <= 10; ++g) {
      const takeoff::DetectorParams csth{.detector = Detector::kCsth, .granularity_m = double(g)};
      const Detection lit = Detect(paths, ThesisRule(csth));
      const Detection con = Detect(paths, csth);
      const int con_missed = Missed(exact, con.pairs);
      std::printf("%s,%d,%d,%zu,%.3f,%d,%.3f,%d,%zu\n", Name(shape), seed, g, exact.size(), lit.ms,
                  Missed(exact, lit.pairs), con.ms, con_missed,
                  con.pairs.size() - (exact.size() - con_missed));
      std::fflush(stdout);
    }
  });
}

// Fig. 5.10: CSTH+RSR (thesis rule and cost, G = 2 m) against the search range.
void Range(int seeds) {
  std::printf(
      "formation,seed,search_range_m,exact_conflicts,rsr_ms,rsr_missed,conservative_missed\n");
  ForThesisPaths(seeds, [](Shape shape, int seed, const auto& paths, const auto& exact) {
    for (int r = 0; r <= 10; ++r) {
      const takeoff::DetectorParams rsr{.detector = Detector::kCsthRsr,
                                        .search_range_m = double(r)};
      const Detection lit = Detect(paths, ThesisRule(rsr));
      std::printf("%s,%d,%d,%zu,%.3f,%d,%d\n", Name(shape), seed, r, exact.size(), lit.ms,
                  Missed(exact, lit.pairs), Missed(exact, takeoff::DetectConflicts(paths, rsr)));
      std::fflush(stdout);
    }
  });
}

// Figs. 5.11–5.16: the CSTH variants (thesis rule and cost, G = 2 m, range 8 m)
// and ED-CST against the number of UAVs.
void Variants(const std::vector<int>& sizes) {
  std::printf("formation,n,detector,ms,conflicts,missed\n");
  for (Shape shape : kShapes) {
    for (int n : sizes) {
      const auto paths = KmaPaths(Thesis(shape, n, 1));
      const Detection exact = Detect(paths, {});
      for (Detector d :
           {Detector::kCsth, Detector::kCsthRsr, Detector::kCsthDtd, Detector::kCsthRsrDtd}) {
        const Detection found = Detect(paths, ThesisRule({.detector = d}));
        std::printf("%s,%d,%s,%.3f,%zu,%d\n", Name(shape), n,
                    takeoff::DetectorNames().Name(d).c_str(), found.ms, found.pairs.size(),
                    Missed(exact.pairs, found.pairs));
        std::fflush(stdout);
      }
      std::printf("%s,%d,ed_cst,%.3f,%zu,0\n", Name(shape), n, exact.ms, exact.pairs.size());
      std::fflush(stdout);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  const char* mode = argc > 1 ? argv[1] : "";
  const char* env = std::getenv("RESULTS_SEEDS");
  const int seeds = env != nullptr ? std::max(1, std::atoi(env)) : 1;
  if (std::strcmp(mode, "assignment") == 0) {
    AssignmentSweep(Sizes(argc, argv, {10, 25, 50, 100, 250, 500, 750, 1000, 1500, 2000}), seeds);
  } else if (std::strcmp(mode, "irregular") == 0) {
    Irregular();
  } else if (std::strcmp(mode, "granularity") == 0) {
    Granularity(seeds);
  } else if (std::strcmp(mode, "range") == 0) {
    Range(seeds);
  } else if (std::strcmp(mode, "variants") == 0) {
    Variants(Sizes(argc, argv, {25, 50, 75, 100, 150, 200}));
  } else {
    std::fprintf(stderr,
                 "usage: bench-results-planning assignment|irregular|granularity|range|variants "
                 "[n...]\n  (RESULTS_SEEDS=k: seeds 1..k, default 1)\n");
    return 2;
  }
  return 0;
}
