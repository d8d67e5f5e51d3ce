#include "swarmsim/formation/ground_layout_section.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "swarmsim/core/angles.h"
#include "swarmsim/core/random.h"
#include "swarmsim/formation/ground_layout.h"
#include "swarmsim/geometry/planning_streams.h"

namespace swarmsim::formation {

namespace {

// grid / line: rows from the south-west corner, centred on `c`.
std::vector<Vec3> Rows(int n, int columns, double d, const Vec3& c) {
  const int rows = (n + columns - 1) / columns;
  std::vector<Vec3> out;
  out.reserve(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    const int row = i / columns, col = i % columns;
    out.emplace_back(c.x() + d * (col - 0.5 * (columns - 1)), c.y() + d * (row - 0.5 * (rows - 1)),
                     c.z());
  }
  return out;
}

}  // namespace

const EnumTable<GroundLayout>& GroundLayoutNames() {
  static const EnumTable<GroundLayout> table{
      {GroundLayout::kGrid, "grid"},     {GroundLayout::kLine, "line"},
      {GroundLayout::kLinear, "linear"}, {GroundLayout::kCircle, "circle"},
      {GroundLayout::kMatrix, "matrix"}, {GroundLayout::kMesh, "mesh"},
      {GroundLayout::kRandom, "random"}, {GroundLayout::kTwoClusters, "two_clusters"}};
  return table;
}

// The largest swarm: the largest that has been run, a 3000-UAV MUSCOP swarm under the
// all-hearing radio (docs/performance.md, "Memory against the swarm's size"). Every UAV's agent
// keeps a view of every other and netsim counts every pair that heard each other, so memory
// grows with the count squared: 10 000 such UAVs passed 9 GB in netsim before their first step.
constexpr int kMaxUavs = 3000;

const params::Table<GroundLayoutParams>& UavsTable() {
  using G = GroundLayoutParams;
  using C = ClusterParams;
  static const auto table =
      params::Table<G>()
          .Integer("count", &G::count, 1, kMaxUavs,
                   "number of UAVs (at most what has been run: docs/performance.md)")
          .Choice("layout", &G::layout, GroundLayoutNames(),
                  "ground layout before take-off: grid (ceil(sqrt(count)) columns east-west, "
                  "ids row by row from the south-west corner, eastwards then northwards, "
                  "centred on center_m), line (one row of count, ids eastwards), the formation "
                  "shapes linear/circle/matrix/mesh/random (ArduSim's rules, "
                  "docs/algorithms-planning.md) or two_clusters (thesis Fig. 4.11)")
          .Number("spacing_m", &G::spacing_m, 0.5, 1e5,
                  "distance between neighbours on the ground (formation shapes: minimum distance)")
          .Point("center_m", &G::center_m, "centre of the ground layout, ENU")
          .Number("heading_deg", &G::heading_deg, -360, 360,
                  "formation shapes: layout axis; two_clusters: direction from the large to the "
                  "small cluster; counter-clockwise from east")
          .Section("clusters", &G::clusters,
                   params::Table<C>()
                       .Integer("small_count", &C::small_count, 1, kMaxUavs,
                                "UAVs in the small cluster (the last ids; the large one holds the "
                                "rest, >= 1)")
                       .Choice("shape", &C::shape, ShapeNames(),
                               "layout inside each cluster, spacing_m apart")
                       .Number("separation_m", &C::separation_m, 1, 1e6,
                               "distance between the two cluster centres"),
                   "layout two_clusters: the second, smaller cluster")
          .Points("positions_m", &G::positions_m,
                  "every UAV's ground position by id, ENU; written by `swarmsim run` from the "
                  "layout when empty (given: the layout keys are ignored)");
  return table;
}

std::vector<Vec3> GroundPositions(const GroundLayoutParams& p, std::uint64_t seed) {
  const int n = p.count;
  const double d = p.spacing_m;
  if (p.layout == GroundLayout::kGrid) {
    return Rows(n, static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n)))), d, p.center_m);
  }
  if (p.layout == GroundLayout::kLine) return Rows(n, n, d, p.center_m);
  const double heading_rad = DegToRad(p.heading_deg);
  const std::uint64_t layout_seed =
      RandomStream::Key(seed, StreamComponent::kPlanning,
                        static_cast<std::uint32_t>(geometry::PlanningPurpose::kGroundLayout));
  const Vec3 centre(p.center_m.x(), p.center_m.y(), 0.0);
  std::vector<Vec3> points;
  if (p.layout == GroundLayout::kTwoClusters) {
    if (p.clusters.small_count >= n) {
      throw std::invalid_argument(
          "uavs.clusters.small_count: " + std::to_string(p.clusters.small_count) +
          " is not allowed, it must be below uavs.count (" + std::to_string(n) + ")");
    }
    try {
      points = MakeTwoClusters({.large_count = n - p.clusters.small_count,
                                .small_count = p.clusters.small_count,
                                .cluster_shape = p.clusters.shape,
                                .min_distance_m = d,
                                .separation_m = p.clusters.separation_m,
                                .centre = centre,
                                .heading_rad = heading_rad,
                                .seed = layout_seed});
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(std::string("uavs.clusters: ") + e.what());
    }
  } else {
    const Shape shape = *ShapeNames().Find(GroundLayoutNames().Name(p.layout));
    points = MakeFormation({.shape = shape,
                            .count = n,
                            .min_distance_m = d,
                            .centre = centre,
                            .heading_rad = heading_rad,
                            .seed = layout_seed});
  }
  for (Vec3& q : points) q.z() = p.center_m.z();
  return points;
}

void ResolveGroundPositions(scenario::CheckContext& c) {
  YAML::Node uavs = c.resolved()["uavs"];
  const GroundLayoutParams p = UavsTable().Bind(uavs);
  if (!p.positions_m.empty()) {
    if (static_cast<int>(p.positions_m.size()) != p.count) {
      c.Error("uavs.positions_m", std::to_string(p.positions_m.size()) +
                                      " positions for uavs.count " + std::to_string(p.count) +
                                      " UAVs; give one per UAV or none");
    }
    return;
  }
  try {
    GroundLayoutParams with = p;
    with.positions_m = GroundPositions(p, c.resolved()["seed"].as<std::uint64_t>());
    uavs["positions_m"] = UavsTable().Emit(with)["positions_m"];
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    const std::size_t colon = what.find(": ");
    c.Error(what.substr(0, colon), what.substr(colon + 2));
  }
}

}  // namespace swarmsim::formation
