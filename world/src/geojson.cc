#include "swarmsim/world/geojson.h"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

namespace swarmsim::world {
namespace {

// A number or a numeric string ("12", "12.5 m"); NaN when neither.
double NumberOf(const nlohmann::json& v) {
  if (v.is_number()) return v.get<double>();
  if (v.is_string()) {
    const std::string s = v.get<std::string>();
    char* end = nullptr;
    const double x = std::strtod(s.c_str(), &end);
    if (end != s.c_str()) {
      std::string rest(end);
      if (rest.empty() || rest == "m" || rest == " m") return x;
    }
  }
  return NAN;
}

}  // namespace

std::vector<Building> ParseGeoJsonBuildings(const std::string& text, const std::string& where,
                                            const GeoJsonOptions& options) {
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw std::invalid_argument(where + ": not valid JSON: " + e.what());
  }
  if (!doc.is_object() || doc.value("type", "") != "FeatureCollection" ||
      !doc.contains("features") || !doc["features"].is_array()) {
    throw std::invalid_argument(where + ": expected a FeatureCollection with a features array");
  }
  std::vector<Building> out;
  const auto& features = doc["features"];
  for (std::size_t i = 0; i < features.size(); ++i) {
    const std::string key = where + ": features[" + std::to_string(i) + "]";
    const auto& f = features[i];
    if (!f.contains("geometry") || !f["geometry"].is_object()) {
      throw std::invalid_argument(key + ": missing geometry");
    }
    const nlohmann::json props = f.contains("properties") && f["properties"].is_object()
                                     ? f["properties"]
                                     : nlohmann::json::object();
    double height = NAN;
    if (props.contains("height")) height = NumberOf(props["height"]);
    if (std::isnan(height) && props.contains("building:levels")) {
      height = NumberOf(props["building:levels"]) * options.level_height_m;
    }
    if (std::isnan(height)) {
      if (options.default_height_m < 0) {
        throw std::invalid_argument(key + ": no height or building:levels and no default height");
      }
      height = options.default_height_m;
    }
    if (height < 0) throw std::invalid_argument(key + ": height must be >= 0");
    const auto& g = f["geometry"];
    const std::string type = g.value("type", "");
    std::vector<nlohmann::json> polygons;
    if ((type == "Polygon" || type == "MultiPolygon") &&
        (!g.contains("coordinates") || !g["coordinates"].is_array())) {
      throw std::invalid_argument(key + ": geometry '" + type + "' without a coordinates array");
    }
    if (type == "Polygon") {
      polygons.push_back(g["coordinates"]);
    } else if (type == "MultiPolygon") {
      for (const auto& p : g["coordinates"]) polygons.push_back(p);
    } else {
      throw std::invalid_argument(key + ": geometry type '" + type +
                                  "' not supported, allowed: Polygon, MultiPolygon");
    }
    for (const auto& poly : polygons) {
      if (!poly.is_array() || poly.empty() || !poly[0].is_array()) {
        throw std::invalid_argument(key + ": polygon without an outer ring");
      }
      Building b;
      b.height_m = height;
      for (const auto& c : poly[0]) {
        if (!c.is_array() || c.size() < 2 || !c[0].is_number() || !c[1].is_number()) {
          throw std::invalid_argument(key + ": a coordinate is not [x, y]");
        }
        const double u = c[0].get<double>(), v = c[1].get<double>();
        b.footprint_m.push_back(options.frame ? options.frame->ToEnuXy(v, u) : Vec2(u, v));
      }
      // GeoJSON rings repeat the first vertex at the end.
      if (b.footprint_m.size() > 1 && b.footprint_m.front() == b.footprint_m.back()) {
        b.footprint_m.pop_back();
      }
      if (b.footprint_m.size() < 3)
        throw std::invalid_argument(key + ": ring has fewer than 3 vertices");
      out.push_back(std::move(b));
    }
  }
  return out;
}

std::vector<Building> LoadGeoJsonBuildings(const std::string& path, const GeoJsonOptions& options) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  std::stringstream ss;
  ss << in.rdbuf();
  return ParseGeoJsonBuildings(ss.str(), path, options);
}

}  // namespace swarmsim::world
