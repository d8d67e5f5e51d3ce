#include "ground_layout_from_scenario.h"

#include <numbers>
#include <stdexcept>
#include <string>

#include "swarmsim/formation/formation.h"
#include "swarmsim/formation/ground_layout.h"
#include "swarmsim/geometry/random_stream.h"

namespace swarmsim::engine {

namespace {

// Stream id of the random ground layouts (independent of every other stream of the run).
constexpr std::uint64_t kGroundLayoutStream = 0x67726f756e64ULL;  // "ground"

constexpr double kRadPerDeg = std::numbers::pi / 180.0;

}  // namespace

std::vector<std::array<double, 3>> GroundPositionsFromScenario(const scenario::Scenario& scenario) {
  const YAML::Node& uavs = scenario.resolved["uavs"];
  const std::string layout = uavs["layout"].as<std::string>();
  if (layout == "grid" || layout == "line") return scenario::InitialPositions(scenario);

  const int n = uavs["count"].as<int>();
  const double d = uavs["spacing_m"].as<double>();
  const auto c = uavs["center_m"].as<std::array<double, 3>>();
  const double heading_rad = uavs["heading_deg"].as<double>() * kRadPerDeg;
  const std::uint64_t seed = geometry::DeriveSeed(scenario.seed(), kGroundLayoutStream);
  const formation::Vec3 centre{c[0], c[1], 0.0};

  std::vector<formation::Vec3> points;
  if (layout == "two_clusters") {
    const YAML::Node& k = uavs["clusters"];
    const int small = k["small_count"].as<int>();
    if (small >= n) {
      throw std::invalid_argument(
          scenario.path + ": uavs.clusters.small_count: " + std::to_string(small) +
          " is not allowed, it must be below uavs.count (" + std::to_string(n) + ")");
    }
    try {
      points = formation::MakeTwoClusters(
          {.large_count = n - small,
           .small_count = small,
           .cluster_shape = formation::ParseShape(k["shape"].as<std::string>()),
           .min_distance_m = d,
           .separation_m = k["separation_m"].as<double>(),
           .centre = centre,
           .heading_rad = heading_rad,
           .seed = seed});
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(scenario.path + ": uavs.clusters: " + e.what());
    }
  } else {
    points = formation::MakeFormation({.shape = formation::ParseShape(layout),
                                       .count = n,
                                       .min_distance_m = d,
                                       .centre = centre,
                                       .heading_rad = heading_rad,
                                       .seed = seed});
  }
  std::vector<std::array<double, 3>> out;
  out.reserve(points.size());
  for (const auto& p : points) out.push_back({p.x, p.y, c[2]});
  return out;
}

}  // namespace swarmsim::engine
