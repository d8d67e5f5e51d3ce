// Conflict detection between take-off flight paths (thesis §5.1.3.1): the
// CSTH heuristic with its RSR and DTD optimisations (Algorithms 5.1–5.5) and
// the exact ED-CST.
#pragma once

#include <span>
#include <vector>

#include "swarmsim/core/enum_table.h"
#include "swarmsim/takeoff/flight_path.h"

namespace swarmsim::takeoff {

// Detection algorithms.
enum class Detector {
  kCsth,        // Algorithm 5.1: every sampled point against every sampled point
  kCsthRsr,     // Algorithm 5.2: only points within ±search_range_m in altitude
  kCsthDtd,     // Algorithm 5.3/5.4: pairs whose first step diverges are skipped
  kCsthRsrDtd,  // Algorithm 5.5: both
  kEdCst,       // exact minimum distance between the paths' segments
};

// Parameters of a detection run.
struct DetectorParams {
  Detector detector = Detector::kEdCst;  // algorithm
  double safety_m = 8.0;                 // paths closer than this conflict, m (thesis: 8 m), > 0
  double granularity_m = 2.0;            // CSTH step between sampled points, m, > 0
                                         // (thesis: ≤ 2 m misses nothing)
  double search_range_m = 8.0;           // RSR altitude window ±, m, ≥ 0 (thesis: = safety)
  bool conservative = true;              // CSTH: sample every vertex too and compare against
                                         // √(safety² + G²) (RSR window + G), which provably
                                         // misses no conflict; false: the thesis's literal rule
                                         // (points kG only, ≤ safety), which can miss pairs just
                                         // under the safety distance
  bool box_prefilter = true;             // CSTH: skip a pair at once when the bounding boxes of
                                         // its two sample sets are farther apart than the
                                         // threshold (same pairs; false = the thesis's cost)
};

// Two UAVs whose paths conflict, a < b.
struct UavPair {
  int a = 0;  // lower UAV index
  int b = 0;  // higher UAV index
  friend bool operator==(const UavPair&, const UavPair&) = default;
};

// All conflicting pairs, sorted by (a, b). CSTH variants report a pair when
// two sampled points are within the threshold (see `conservative`); ED-CST
// when the exact minimum distance is < safety_m. Throws
// std::invalid_argument on bad parameters or a vertex that fails
// geometry::CheckPositions.
std::vector<UavPair> DetectConflicts(std::span<const FlightPath> paths,
                                     const DetectorParams& params);

// Exact minimum distance between two 3-segment paths (ED-CST for one pair), m.
double PathDistance(const FlightPath& a, const FlightPath& b);

// Most points SamplePath takes along one path (a step finer than length / 1e6
// is rejected rather than filling the memory).
inline constexpr double kMaxSamplesPerPath = 1e6;

// CSTH's sampled points of one path. Literal: arc lengths G, 2G, … < length
// (Algorithm 5.1 lines 6–7: displace while more than G from the slot).
// With vertices: each segment's start, then every G along it, then the slot,
// so every point of the path is within G/2 of a sample. Throws
// std::invalid_argument unless granularity_m is a finite step > 0 m of at least
// PathLength / kMaxSamplesPerPath.
std::vector<Vec3> SamplePath(const FlightPath& path, double granularity_m,
                             bool with_vertices = false);

// The names used in scenario files: "csth", "csth_rsr", "csth_dtd",
// "csth_rsr_dtd", "ed_cst".
const EnumTable<Detector>& DetectorNames();

}  // namespace swarmsim::takeoff
