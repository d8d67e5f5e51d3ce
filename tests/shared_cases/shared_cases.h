// Test helper: the shared cases of tests/shared_cases/*.json, which the C++
// tests here and the Python tests of swarmsim.core (bindings/python/tests/
// test_core_shared_cases.py) both assert, so that the bindings give the same
// results as the libraries.
#pragma once

#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "swarmsim/formation/formation.h"
#include "swarmsim/formation/ground_layout.h"

namespace swarmsim::shared_cases {

using nlohmann::json;

// tests/shared_cases/<name>.json of the source tree, parsed.
inline json Load(const std::string& name) {
  const std::string path = std::string(SWARMSIM_SOURCE_DIR) + "/tests/shared_cases/" + name;
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  return json::parse(in);
}

// A point from [x, y, z], m.
inline Vec3 Point(const json& p) {
  return Vec3(p.at(0).get<double>(), p.at(1).get<double>(), p.at(2).get<double>());
}

// Positions of a layout: {"points": [[x, y, z], ...]}, or one of the formation
// library's generators with every parameter given: {"formation": {...}},
// {"random_ground": {...}}, {"two_clusters": {...}}.
inline std::vector<Vec3> Layout(const json& spec) {
  const std::string kind = spec.begin().key();
  const json& p = spec.begin().value();
  if (kind == "points") {
    std::vector<Vec3> points;
    for (const json& x : p) points.push_back(Point(x));
    return points;
  }
  if (kind == "formation") {
    return formation::MakeFormation({.shape = formation::ShapeNames().Parse(
                                         p.at("shape").get<std::string>(), "formation: shape"),
                                     .count = p.at("count"),
                                     .min_distance_m = p.at("min_distance_m"),
                                     .centre = Point(p.at("centre")),
                                     .heading_rad = p.at("heading_rad"),
                                     .altitude_m = p.at("altitude_m"),
                                     .seed = p.at("seed")});
  }
  if (kind == "random_ground") {
    return formation::MakeRandomGround(p.at("count"), p.at("min_distance_m"), Point(p.at("centre")),
                                       p.at("seed"));
  }
  if (kind == "two_clusters") {
    return formation::MakeTwoClusters(
        {.large_count = p.at("large_count"),
         .small_count = p.at("small_count"),
         .cluster_shape = formation::ShapeNames().Parse(p.at("cluster_shape").get<std::string>(),
                                                        "formation: shape"),
         .min_distance_m = p.at("min_distance_m"),
         .separation_m = p.at("separation_m"),
         .centre = Point(p.at("centre")),
         .heading_rad = p.at("heading_rad"),
         .altitude_m = p.at("altitude_m"),
         .seed = p.at("seed")});
  }
  throw std::invalid_argument("layout: unknown kind '" + kind + "'");
}

}  // namespace swarmsim::shared_cases
