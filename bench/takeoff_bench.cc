// Take-off planning benchmark: ED-CST over all pairs of 3-segment paths
// (swept and naive) and the CSTH variants against the number of UAVs, on
// the thesis's setup (§5.2: random ground ≥ 10 m apart, air formation 20 m
// apart, safety 8 m, G = 2 m, range 8 m; slots at 30 m, SA1 10 m, SA2 10 m
// below the slot). Prints Markdown tables.
//
// usage: bench-takeoff edcst [n...]      (default 200 1000 5000)
//        bench-takeoff csth [n...]       (default 50 100 200)
//        bench-takeoff batches [n...]    (default 200 1000)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "swarmsim/assignment/assignment.h"
#include "swarmsim/formation/formation.h"
#include "swarmsim/formation/ground_layout.h"
#include "swarmsim/geometry/close_pairs.h"
#include "swarmsim/takeoff/batches.h"
#include "swarmsim/takeoff/conflicts.h"

namespace {

using Clock = std::chrono::steady_clock;
using swarmsim::formation::Shape;
namespace takeoff = swarmsim::takeoff;

double Ms(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

struct Instance {
  std::vector<takeoff::FlightPath> paths;
  double assign_ms = 0.0;
};

Instance Make(Shape shape, int n, std::uint64_t seed) {
  namespace formation = swarmsim::formation;
  namespace assignment = swarmsim::assignment;
  const auto ground = formation::MakeRandomGround(n, 10.0, swarmsim::Vec3::Zero(), seed);
  const auto air = formation::MakeFormation({.shape = shape,
                                             .count = n,
                                             .min_distance_m = 20.0,
                                             .centre = formation::Centroid(ground),
                                             .altitude_m = 30.0});
  const auto t0 = Clock::now();
  const auto a = assignment::Assign(
      ground, air, {.method = assignment::Method::kKuhnMunkres, .count_collisions = false});
  Instance inst;
  inst.assign_ms = Ms(t0, Clock::now());
  inst.paths = takeoff::MakeFlightPaths(ground, air, a.slot_of_uav, {});
  return inst;
}

// What a timed call returned, and how long it took.
template <typename T>
struct Timed {
  T value;    // the result of the last call
  double ms;  // best wall time of the calls [ms]
};

// f() called `repeats` times: its result and the best wall time.
template <typename F>
auto Time(int repeats, F&& f) {
  Timed<decltype(f())> out{{}, 1e300};
  for (int r = 0; r < repeats; ++r) {
    const auto t0 = Clock::now();
    out.value = f();
    out.ms = std::min(out.ms, Ms(t0, Clock::now()));
  }
  return out;
}

std::vector<int> Sizes(int argc, char** argv, const std::vector<int>& fallback) {
  std::vector<int> out;
  for (int i = 2; i < argc; ++i) out.push_back(std::atoi(argv[i]));
  return out.empty() ? fallback : out;
}

// Calls f(shape, n, instance) for the instance (seed 1) of every benchmarked shape and size.
template <typename F>
void ForInstances(const std::vector<int>& sizes, F&& f) {
  for (Shape shape : {Shape::kMatrix, Shape::kCircle, Shape::kLinear}) {
    for (int n : sizes) f(shape, n, Make(shape, n, 1));
  }
}

void EdCst(const std::vector<int>& sizes) {
  std::printf(
      "| formation | n | path pairs | conflicts | ED-CST swept [ms] | ED-CST all pairs [ms] "
      "| same pairs |\n|---|---|---|---|---|---|---|\n");
  ForInstances(sizes, [](Shape shape, int n, const Instance& inst) {
    std::vector<swarmsim::Vec3> v;
    for (const auto& p : inst.paths) v.insert(v.end(), p.vertex.begin(), p.vertex.end());
    const auto swept = Time(5, [&] { return swarmsim::geometry::ClosePathPairs(v, 4, 8.0); });
    const auto naive =
        Time(n > 2000 ? 1 : 3, [&] { return swarmsim::geometry::ClosePathPairsNaive(v, 4, 8.0); });
    bool same = swept.value.size() == naive.value.size();
    for (std::size_t i = 0; same && i < swept.value.size(); ++i) {
      same = swept.value[i].a == naive.value[i].a && swept.value[i].b == naive.value[i].b;
    }
    std::printf("| %s | %d | %lld | %zu | %.2f | %.1f | %s |\n",
                swarmsim::formation::ShapeNames().Name(shape).c_str(), n,
                static_cast<long long>(n) * (n - 1) / 2, swept.value.size(), swept.ms, naive.ms,
                same ? "yes" : "NO");
    std::fflush(stdout);
  });
}

void Csth(const std::vector<int>& sizes) {
  using takeoff::Detector;
  std::printf(
      "| formation | n | detector | thesis rule, no prefilter [ms] | missed | "
      "conservative + prefilter [ms] | missed | pairs found |\n"
      "|---|---|---|---|---|---|---|---|\n");
  ForInstances(sizes, [](Shape shape, int n, const Instance& inst) {
    const auto exact = Time(3, [&] { return takeoff::DetectConflicts(inst.paths, {}); });
    const auto missed = [&](const std::vector<takeoff::UavPair>& found) {
      int m = 0;
      for (const auto& p : exact.value)
        m += std::find(found.begin(), found.end(), p) == found.end();
      return m;
    };
    for (Detector d :
         {Detector::kCsth, Detector::kCsthRsr, Detector::kCsthDtd, Detector::kCsthRsrDtd}) {
      const takeoff::DetectorParams literal{
          .detector = d, .conservative = false, .box_prefilter = false};
      const takeoff::DetectorParams fast{.detector = d};
      const auto a = Time(1, [&] { return takeoff::DetectConflicts(inst.paths, literal); });
      const auto b = Time(3, [&] { return takeoff::DetectConflicts(inst.paths, fast); });
      std::printf("| %s | %d | %s | %.1f | %d | %.2f | %d | %zu |\n",
                  swarmsim::formation::ShapeNames().Name(shape).c_str(), n,
                  takeoff::DetectorNames().Name(d).c_str(), a.ms, missed(a.value), b.ms,
                  missed(b.value), b.value.size());
      std::fflush(stdout);
    }
    std::printf("| %s | %d | ed_cst | | | %.2f | 0 | %zu |\n",
                swarmsim::formation::ShapeNames().Name(shape).c_str(), n, exact.ms,
                exact.value.size());
  });
}

void Batches(const std::vector<int>& sizes) {
  std::printf(
      "| formation | n | assignment (KMA) [ms] | ED-CST [ms] | conflicts | recursive batches "
      "| DSatur batches | batching both [ms] |\n|---|---|---|---|---|---|---|---|\n");
  ForInstances(sizes, [](Shape shape, int n, const Instance& inst) {
    const auto c = Time(3, [&] { return takeoff::DetectConflicts(inst.paths, {}); });
    const auto b =
        Time(3, [&] { return takeoff::MakeBatches(n, c.value, takeoff::BatchMethod::kBest); });
    std::printf("| %s | %d | %.1f | %.2f | %zu | %d | %d | %.2f |\n",
                swarmsim::formation::ShapeNames().Name(shape).c_str(), n, inst.assign_ms, c.ms,
                c.value.size(), b.value.recursive_batches, b.value.dsatur_batches, b.ms);
    std::fflush(stdout);
  });
}

}  // namespace

int main(int argc, char** argv) {
  const char* mode = argc > 1 ? argv[1] : "";
  if (std::strcmp(mode, "edcst") == 0) {
    EdCst(Sizes(argc, argv, {200, 1000, 5000}));
  } else if (std::strcmp(mode, "csth") == 0) {
    Csth(Sizes(argc, argv, {50, 100, 200}));
  } else if (std::strcmp(mode, "batches") == 0) {
    Batches(Sizes(argc, argv, {200, 1000}));
  } else {
    std::fprintf(stderr, "usage: bench-takeoff edcst|csth|batches [n...]\n");
    return 2;
  }
  return 0;
}
