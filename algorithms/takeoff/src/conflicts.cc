#include "swarmsim/takeoff/conflicts.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "csth.h"
#include "swarmsim/geometry/close_pairs.h"
#include "swarmsim/geometry/planning_input.h"

namespace swarmsim::takeoff {

std::vector<Vec3> SamplePath(const FlightPath& path, double granularity_m, bool with_vertices) {
  geometry::CheckLength(granularity_m, "takeoff: granularity_m", "step", false);
  const double length_m = PathLength(path);
  if (length_m / granularity_m > kMaxSamplesPerPath) {
    char buf[160];
    std::snprintf(buf, sizeof buf,
                  "takeoff: granularity_m: %g m samples a %g m path at more than %g points; need "
                  "a step >= path length / %g",
                  granularity_m, length_m, kMaxSamplesPerPath, kMaxSamplesPerPath);
    throw std::invalid_argument(buf);
  }
  std::vector<Vec3> out;
  if (with_vertices) {
    for (int k = 0; k < 3; ++k) {
      const Vec3& a = path.vertex[k];
      const Vec3& b = path.vertex[k + 1];
      const double len = (a - b).norm();
      out.push_back(a);
      for (long long j = 1; static_cast<double>(j) * granularity_m < len; ++j) {
        out.push_back(a + (static_cast<double>(j) * granularity_m / len) * (b - a));
      }
    }
    out.push_back(path.vertex[3]);
    return out;
  }
  for (long long k = 1; static_cast<double>(k) * granularity_m < length_m; ++k) {
    out.push_back(PointAt(path, static_cast<double>(k) * granularity_m));
  }
  return out;
}

double PathDistance(const FlightPath& a, const FlightPath& b) {
  return geometry::PolylineDistance(a.vertex.data(), b.vertex.data(), 4);
}

std::vector<UavPair> DetectConflicts(std::span<const FlightPath> paths, const DetectorParams& p) {
  // The CSTH parameters are checked for ED-CST too: a bad value is a bad input even where unused.
  geometry::CheckLength(p.safety_m, "takeoff: safety_m", "distance", false);
  geometry::CheckLength(p.granularity_m, "takeoff: granularity_m", "step", false);
  geometry::CheckLength(p.search_range_m, "takeoff: search_range_m", "range", true);
  for (std::size_t i = 0; i < paths.size(); ++i) {
    geometry::CheckPositions(paths[i].vertex, "takeoff: paths: path " + std::to_string(i));
  }
  switch (p.detector) {
    case Detector::kCsth:
      return detail::Csth(paths, p, false, false);
    case Detector::kCsthRsr:
      return detail::Csth(paths, p, true, false);
    case Detector::kCsthDtd:
      return detail::Csth(paths, p, false, true);
    case Detector::kCsthRsrDtd:
      return detail::Csth(paths, p, true, true);
    case Detector::kEdCst:
      break;
  }
  // ED-CST: exact segment distances over all pairs, with a bounding-box sweep
  // that only skips pairs provably ≥ safety apart.
  std::vector<Vec3> vertices;
  vertices.reserve(4 * paths.size());
  for (const FlightPath& f : paths)
    vertices.insert(vertices.end(), f.vertex.begin(), f.vertex.end());
  std::vector<UavPair> out;
  for (const geometry::PathPair& q : geometry::ClosePathPairs(vertices, 4, p.safety_m)) {
    out.push_back({q.a, q.b});
  }
  return out;
}

const EnumTable<Detector>& DetectorNames() {
  static const EnumTable<Detector> names{{Detector::kCsth, "csth"},
                                         {Detector::kCsthRsr, "csth_rsr"},
                                         {Detector::kCsthDtd, "csth_dtd"},
                                         {Detector::kCsthRsrDtd, "csth_rsr_dtd"},
                                         {Detector::kEdCst, "ed_cst"}};
  return names;
}

}  // namespace swarmsim::takeoff
