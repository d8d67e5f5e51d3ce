// swarmsim-osm-to-geojson: converts the buildings of an OpenStreetMap
// extract (.osm, .osm.bz2, .pbf; anything libosmium reads) into the GeoJSON
// that netsim and the engine load (WGS84 [lon, lat], one Polygon per outer
// ring). Closed ways and multipolygon relations tagged building=* become
// features; `height` and `building:levels` are copied as given, so the
// loader applies the documented rules (GeoJsonOptions), unless --levels-height
// or --default-height turn them into a `height` here. Uses libosmium's
// two-pass multipolygon assembly.
//
// What is left out is counted per reason on stderr: building ways with nodes
// outside the extract, not closed, with fewer than 3 distinct nodes or whose ring
// cannot be assembled; relations that cannot be assembled; nodes whose coordinates
// are not a latitude/longitude (XML input; they are dropped with a warning, and so
// is every building that uses them).
#include <expat.h>
#include <fcntl.h>

#include <CLI/CLI.hpp>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <osmium/area/assembler.hpp>
#include <osmium/area/multipolygon_manager.hpp>
#include <osmium/handler/node_locations_for_ways.hpp>
#include <osmium/index/map/flex_mem.hpp>
#include <osmium/io/any_input.hpp>
#include <osmium/relations/manager_util.hpp>
#include <osmium/tags/tags_filter.hpp>
#include <osmium/visitor.hpp>
#include <set>
#include <string>

namespace {

using Index = osmium::index::map::FlexMem<osmium::unsigned_object_id_type, osmium::Location>;
using LocationHandler = osmium::handler::NodeLocationsForWays<Index>;

// What the user asked for besides input and output.
struct Options {
  double levels_height_m = -1;   // > 0: building:levels become height = levels * this
  double default_height_m = -1;  // >= 0: height of buildings with neither
};

// Why a building was left out, in the order they are reported.
enum class Drop { kBadNode, kMissingNodes, kNotClosed, kTooFewNodes, kWayRing, kRelation };
const char* DropText(Drop d) {
  switch (d) {
    case Drop::kBadNode:
      return "ways using a node whose coordinates are not a latitude/longitude";
    case Drop::kMissingNodes:
      return "ways with nodes missing from the extract (cut by its edge)";
    case Drop::kNotClosed:
      return "ways that are not closed";
    case Drop::kTooFewNodes:
      return "ways with fewer than 3 distinct nodes";
    case Drop::kWayRing:
      return "ways whose ring cannot be assembled (self-intersecting or degenerate)";
    case Drop::kRelation:
      return "multipolygon relations that cannot be assembled (members missing or rings "
             "not closed)";
  }
  return "";
}

bool IsBuilding(const osmium::TagList& tags) {
  const char* b = tags["building"];
  return b != nullptr && std::strcmp(b, "no") != 0;
}

// The ids of the nodes of an XML extract whose lat or lon is not a number in range
// (libosmium reads an overflowing "1e999" as 0); a warning on stderr for each.
std::set<osmium::object_id_type> BadXmlNodes(const osmium::io::File& file) {
  std::set<osmium::object_id_type> bad;
  if (file.format() != osmium::io::file_format::xml) return bad;
  const int fd = ::open(file.filename().c_str(), O_RDONLY);
  if (fd < 0) return bad;  // the reader reports it
  const auto decompressor =
      osmium::io::CompressionFactory::instance().create_decompressor(file.compression(), fd);
  XML_Parser parser = XML_ParserCreate(nullptr);
  XML_SetUserData(parser, &bad);
  XML_SetStartElementHandler(parser, [](void* data, const XML_Char* name, const XML_Char** attrs) {
    if (std::strcmp(name, "node") != 0) return;
    const char *id = nullptr, *lat = nullptr, *lon = nullptr;
    for (int k = 0; attrs[k] != nullptr; k += 2) {
      if (std::strcmp(attrs[k], "id") == 0) id = attrs[k + 1];
      if (std::strcmp(attrs[k], "lat") == 0) lat = attrs[k + 1];
      if (std::strcmp(attrs[k], "lon") == 0) lon = attrs[k + 1];
    }
    const auto in_range = [](const char* text, double limit) {
      if (text == nullptr) return true;  // a deleted node, or the reader's error
      char* end = nullptr;
      const double v = std::strtod(text, &end);
      return end != text && *end == '\0' && std::isfinite(v) && std::abs(v) <= limit;
    };
    if (id == nullptr || (in_range(lat, 90) && in_range(lon, 180))) return;
    std::fprintf(stderr,
                 "swarmsim-osm-to-geojson: warning: node %s: lat '%s' lon '%s' is not a "
                 "latitude/longitude; the node is dropped\n",
                 id, lat ? lat : "", lon ? lon : "");
    static_cast<std::set<osmium::object_id_type>*>(data)->insert(std::strtoll(id, nullptr, 10));
  });
  for (std::string chunk = decompressor->read(); !chunk.empty(); chunk = decompressor->read()) {
    if (XML_Parse(parser, chunk.data(), static_cast<int>(chunk.size()), 0) == XML_STATUS_ERROR)
      break;  // the reader reports it
  }
  XML_Parse(parser, nullptr, 0, 1);
  XML_ParserFree(parser);
  decompressor->close();
  return bad;
}

// Classifies building ways, counts building relations and collects building areas
// as GeoJSON features.
class BuildingCollector : public osmium::handler::Handler {
 public:
  BuildingCollector(const Options& options, std::set<osmium::object_id_type> bad_nodes)
      : options_(options), bad_nodes_(std::move(bad_nodes)) {}

  void way(const osmium::Way& way) {
    if (!IsBuilding(way.tags())) return;
    const osmium::WayNodeList& nodes = way.nodes();
    std::optional<Drop> drop;
    std::set<osmium::object_id_type> distinct;
    for (const osmium::NodeRef& nr : nodes) {
      distinct.insert(nr.ref());
      if (bad_nodes_.count(nr.ref()) != 0) drop = Drop::kBadNode;
      if (!drop && !nr.location().valid()) drop = Drop::kMissingNodes;
    }
    if (!drop && (nodes.empty() || nodes.front().ref() != nodes.back().ref())) {
      drop = Drop::kNotClosed;
    }
    if (!drop && distinct.size() < 3) drop = Drop::kTooFewNodes;
    if (drop) {
      ++dropped_[*drop];
      dropped_ways_.insert(way.id());
    } else {
      ways_.insert(way.id());
    }
  }

  void relation(const osmium::Relation& relation) {
    const char* type = relation.tags()["type"];
    if (type != nullptr && std::strcmp(type, "multipolygon") == 0 && IsBuilding(relation.tags()))
      relations_.insert(relation.id());
  }

  void area(const osmium::Area& area) {
    if (!IsBuilding(area.tags())) return;
    if (area.from_way() && dropped_ways_.count(area.orig_id()) != 0) return;
    nlohmann::json props = nlohmann::json::object();
    props["building"] = area.tags()["building"];
    const char* height = area.tags()["height"];
    const char* levels = area.tags()["building:levels"];
    if (height != nullptr) {
      props["height"] = height;
    } else if (levels != nullptr && options_.levels_height_m > 0 &&
               std::isfinite(std::strtod(levels, nullptr))) {
      props["height"] = std::strtod(levels, nullptr) * options_.levels_height_m;
    } else if (levels == nullptr && options_.default_height_m >= 0) {
      props["height"] = options_.default_height_m;
    }
    if (levels != nullptr) props["building:levels"] = levels;
    props["osm_id"] = area.orig_id();
    props["osm_type"] = area.from_way() ? "way" : "relation";
    for (const osmium::OuterRing& outer : area.outer_rings()) {
      nlohmann::json ring = nlohmann::json::array();
      for (const osmium::NodeRef& nr : outer) {
        if (!nr.location().valid() || bad_nodes_.count(nr.ref()) != 0) return;
        ring.push_back({nr.location().lon(), nr.location().lat()});
      }
      if (height == nullptr && levels == nullptr) ++without_height_;
      features_.push_back({{"type", "Feature"},
                           {"properties", props},
                           {"geometry", {{"type", "Polygon"}, {"coordinates", {ring}}}}});
    }
    (area.from_way() ? assembled_ways_ : assembled_relations_).insert(area.orig_id());
  }

  // The collected features.
  const nlohmann::json& Features() const { return features_; }
  // Features with neither height nor building:levels in the extract.
  int WithoutHeight() const { return without_height_; }

  // Buildings left out, by reason (none listed: nothing left out).
  std::map<Drop, int> Dropped() const {
    std::map<Drop, int> out = dropped_;
    for (const auto id : ways_)
      if (assembled_ways_.count(id) == 0) ++out[Drop::kWayRing];
    for (const auto id : relations_)
      if (assembled_relations_.count(id) == 0) ++out[Drop::kRelation];
    return out;
  }

 private:
  Options options_;
  std::set<osmium::object_id_type> bad_nodes_;
  std::map<Drop, int> dropped_;
  std::set<osmium::object_id_type> ways_, dropped_ways_, assembled_ways_;
  std::set<osmium::object_id_type> relations_, assembled_relations_;
  int without_height_ = 0;
  nlohmann::json features_ = nlohmann::json::array();
};

// Writes `text` to `path`, checking every write and the close; throws
// std::runtime_error "PATH: cannot write: REASON".
void WriteFile(const std::string& path, const std::string& text) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) throw std::runtime_error(path + ": cannot write: " + std::strerror(errno));
  const bool written =
      std::fwrite(text.data(), 1, text.size(), f) == text.size() && std::fflush(f) == 0;
  const int error = errno;
  if (std::fclose(f) != 0 || !written) {
    throw std::runtime_error(path + ": cannot write: " + std::strerror(written ? errno : error));
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Convert OpenStreetMap buildings to GeoJSON (WGS84)"};
  std::string input, output;
  Options options;
  app.add_option("input", input, "OSM extract (.osm, .osm.bz2, .pbf)")->required();
  app.add_option("output", output, "GeoJSON file to write")->required();
  app.add_option("--levels-height", options.levels_height_m,
                 "write height = building:levels * M for buildings without a height [m]")
      ->check(CLI::Range(0.5, 20.0));
  app.add_option("--default-height", options.default_height_m,
                 "write height = M for buildings with neither height nor building:levels [m]")
      ->check(CLI::Range(0.0, 1000.0));
  CLI11_PARSE(app, argc, argv);
  try {
    const osmium::io::File file{input};
    osmium::TagsFilter filter{false};
    filter.add_rule(true, osmium::TagMatcher{"building"});
    osmium::area::Assembler::config_type config;
    osmium::area::MultipolygonManager<osmium::area::Assembler> manager{config, filter};
    osmium::relations::read_relations(file, manager);
    Index index;
    LocationHandler locations{index};
    locations.ignore_errors();
    BuildingCollector collector{options, BadXmlNodes(file)};
    osmium::io::Reader reader{file};
    osmium::apply(reader, locations, collector,
                  manager.handler([&collector](osmium::memory::Buffer&& buffer) {
                    osmium::apply(buffer, collector);
                  }));
    reader.close();
    WriteFile(
        output,
        nlohmann::json{{"type", "FeatureCollection"}, {"features", collector.Features()}}.dump(1) +
            "\n");
    for (const auto& [reason, count] : collector.Dropped()) {
      std::fprintf(stderr, "swarmsim-osm-to-geojson: left out %d %s\n", count, DropText(reason));
    }
    std::printf("%zu buildings written to %s\n", collector.Features().size(), output.c_str());
    if (collector.WithoutHeight() > 0) {
      if (options.default_height_m >= 0) {
        std::printf(
            "%d of them have neither height nor building:levels: written %g m tall "
            "(--default-height)\n",
            collector.WithoutHeight(), options.default_height_m);
      } else {
        std::printf(
            "%d of them have neither height nor building:levels: give --default-height "
            "or world.default_building_height_m\n",
            collector.WithoutHeight());
      }
    }
    if (std::fflush(stdout) != 0) throw std::runtime_error("stdout: cannot write");
  } catch (const std::exception& e) {
    std::fprintf(stderr, "swarmsim-osm-to-geojson: %s\n", e.what());
    return 1;
  }
  return 0;
}
