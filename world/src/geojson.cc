#include "swarmsim/world/geojson.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

namespace swarmsim::world {
namespace {

using Json = nlohmann::json;

// A number or a numeric string ("12", "12.5 m"); NaN when neither.
double NumberOf(const Json& v) {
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

// "LINE:COLUMN" of the 0-based byte offset `at` of `text`.
std::string LineColumn(const std::string& text, std::size_t at) {
  at = std::min(at, text.size());
  std::size_t line = 1, line_start = 0;
  for (std::size_t k = 0; k < at; ++k) {
    if (text[k] == '\n') {
      ++line;
      line_start = k + 1;
    }
  }
  return std::to_string(line) + ":" + std::to_string(at - line_start + 1);
}

// The text of a nlohmann exception without its "[json.exception.x.n] " tag and the
// position it adds itself.
std::string Plain(const std::string& what) {
  std::size_t from = what.find("] ");
  from = from == std::string::npos ? 0 : from + 2;
  const std::size_t column = what.find("column ", from);
  if (column != std::string::npos) {
    const std::size_t colon = what.find(": ", column);
    if (colon != std::string::npos) from = colon + 2;
  }
  return what.substr(from);
}

Json Parse(const std::string& text, const std::string& where) {
  try {
    return Json::parse(text);
  } catch (const Json::parse_error& e) {
    const std::size_t at = e.byte > 0 ? e.byte - 1 : 0;
    throw std::invalid_argument(where + ":" + LineColumn(text, at) +
                                ": not valid JSON: " + Plain(e.what()));
  } catch (const Json::exception& e) {
    // A number too large for a double: nlohmann names the literal, not its place.
    const std::string msg = Plain(e.what());
    const std::size_t quote = msg.find('\'');
    const std::size_t end = quote == std::string::npos ? quote : msg.find('\'', quote + 1);
    const std::size_t at = end == std::string::npos
                               ? std::string::npos
                               : text.find(msg.substr(quote + 1, end - quote - 1));
    throw std::invalid_argument(where +
                                (at == std::string::npos ? "" : ":" + LineColumn(text, at)) +
                                ": not valid JSON: " + msg);
  }
}

// The JSON type of `v` in words.
std::string TypeOf(const Json& v) { return v.is_null() ? "null" : v.type_name(); }

// One building per polygon of feature `f`; `key` is "WHERE: features[i]".
void AddFeature(const Json& f, const std::string& key, const GeoJsonOptions& options,
                std::vector<Building>& out, BuildingHeightCounts& counts) {
  if (!f.is_object()) throw std::invalid_argument(key + ": expected an object, got " + TypeOf(f));
  const auto geometry = f.find("geometry");
  if (geometry == f.end() || !geometry->is_object()) {
    throw std::invalid_argument(key + ": missing geometry");
  }
  const Json& g = *geometry;
  Json props = Json::object();
  if (const auto p = f.find("properties"); p != f.end() && p->is_object()) props = *p;
  double height = NAN;
  int* source = &counts.given;
  if (const auto h = props.find("height"); h != props.end()) height = NumberOf(*h);
  if (const auto l = props.find("building:levels"); std::isnan(height) && l != props.end()) {
    height = NumberOf(*l) * options.level_height_m;
    source = &counts.from_levels;
  }
  if (std::isnan(height)) {
    if (options.default_height_m < 0) {
      throw std::invalid_argument(key + ": no height or building:levels and no default height");
    }
    height = options.default_height_m;
    source = &counts.from_default;
  }
  if (!(height >= 0) || !std::isfinite(height)) {
    throw std::invalid_argument(key + ": height must be >= 0 and finite");
  }
  const auto type_it = g.find("type");
  if (type_it == g.end() || !type_it->is_string()) {
    throw std::invalid_argument(key + ": geometry.type: missing or not a string");
  }
  const std::string type = type_it->get<std::string>();
  if (type != "Polygon" && type != "MultiPolygon") {
    throw std::invalid_argument(key + ": geometry type '" + type +
                                "' not supported, allowed: Polygon, MultiPolygon");
  }
  const auto coordinates = g.find("coordinates");
  if (coordinates == g.end() || !coordinates->is_array()) {
    throw std::invalid_argument(key + ": geometry '" + type + "' without a coordinates array");
  }
  std::vector<const Json*> polygons;
  if (type == "Polygon") {
    polygons.push_back(&*coordinates);
  } else {
    for (const Json& p : *coordinates) polygons.push_back(&p);
  }
  for (const Json* poly : polygons) {
    if (!poly->is_array() || poly->empty() || !(*poly)[0].is_array()) {
      throw std::invalid_argument(key + ": polygon without an outer ring");
    }
    Building b;
    b.height_m = height;
    for (const Json& c : (*poly)[0]) {
      if (!c.is_array() || c.size() < 2 || !c[0].is_number() || !c[1].is_number()) {
        throw std::invalid_argument(key + ": a coordinate is not [x, y]");
      }
      const double u = c[0].get<double>(), v = c[1].get<double>();
      if (options.frame && !(std::abs(u) <= 180 && std::abs(v) <= 90)) {
        throw std::invalid_argument(key + ": a coordinate is not [lon, lat] in degrees");
      }
      if (!std::isfinite(u) || !std::isfinite(v)) {
        throw std::invalid_argument(key + ": a coordinate is not finite");
      }
      b.footprint_m.push_back(options.frame ? options.frame->ToEnuXy(v, u) : Vec2(u, v));
    }
    // GeoJSON rings repeat the first vertex at the end.
    if (b.footprint_m.size() > 1 && b.footprint_m.front() == b.footprint_m.back()) {
      b.footprint_m.pop_back();
    }
    if (b.footprint_m.size() < 3)
      throw std::invalid_argument(key + ": ring has fewer than 3 vertices");
    out.push_back(std::move(b));
    ++*source;
  }
}

}  // namespace

std::vector<Building> ParseGeoJsonBuildings(const std::string& text, const std::string& where,
                                            const GeoJsonOptions& options,
                                            BuildingHeightCounts* counts) {
  const Json doc = Parse(text, where);
  const auto type = doc.is_object() ? doc.find("type") : doc.end();
  const auto features = doc.is_object() ? doc.find("features") : doc.end();
  if (!doc.is_object() || type == doc.end() || *type != "FeatureCollection" ||
      features == doc.end() || !features->is_array()) {
    throw std::invalid_argument(where + ": (document): expected a FeatureCollection with a features array");
  }
  std::vector<Building> out;
  BuildingHeightCounts local;
  for (std::size_t i = 0; i < features->size(); ++i) {
    AddFeature((*features)[i], where + ": features[" + std::to_string(i) + "]", options, out,
               local);
  }
  if (counts != nullptr) *counts = local;
  return out;
}

std::vector<Building> LoadGeoJsonBuildings(const std::string& path, const GeoJsonOptions& options,
                                           BuildingHeightCounts* counts) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw std::runtime_error(path + ": cannot open (not a regular file)");
  }
  const std::uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) throw std::runtime_error(path + ": cannot open");
  if (size > kMaxGeoJsonBytes) {
    throw std::runtime_error(path + ": " + std::to_string(size) + " bytes, larger than the " +
                             std::to_string(kMaxGeoJsonBytes >> 20) +
                             " MiB a buildings file may be");
  }
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  std::stringstream ss;
  ss << in.rdbuf();
  return ParseGeoJsonBuildings(ss.str(), path, options, counts);
}

}  // namespace swarmsim::world
