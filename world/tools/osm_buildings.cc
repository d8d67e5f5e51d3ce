#include "osm_buildings.h"

#include <expat.h>
#include <fcntl.h>

#include <cmath>
#include <cstdio>
#include <cstring>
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
#include <stdexcept>
#include <string>

namespace swarmsim::world {

namespace {

using Index = osmium::index::map::FlexMem<osmium::unsigned_object_id_type, osmium::Location>;
using LocationHandler = osmium::handler::NodeLocationsForWays<Index>;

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
  BuildingCollector(const OsmImportOptions& options, std::set<osmium::object_id_type> bad_nodes)
      : options_(options), bad_nodes_(std::move(bad_nodes)) {}

  void way(const osmium::Way& way) {
    if (!IsBuilding(way.tags())) return;
    const osmium::WayNodeList& nodes = way.nodes();
    std::optional<OsmDrop> drop;
    std::set<osmium::object_id_type> distinct;
    for (const osmium::NodeRef& nr : nodes) {
      distinct.insert(nr.ref());
      if (bad_nodes_.count(nr.ref()) != 0) drop = OsmDrop::kBadNode;
      if (!drop && !nr.location().valid()) drop = OsmDrop::kMissingNodes;
    }
    if (!drop && (nodes.empty() || nodes.front().ref() != nodes.back().ref())) {
      drop = OsmDrop::kNotClosed;
    }
    if (!drop && distinct.size() < 3) drop = OsmDrop::kTooFewNodes;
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
  std::map<OsmDrop, int> Dropped() const {
    std::map<OsmDrop, int> out = dropped_;
    for (const auto id : ways_)
      if (assembled_ways_.count(id) == 0) ++out[OsmDrop::kWayRing];
    for (const auto id : relations_)
      if (assembled_relations_.count(id) == 0) ++out[OsmDrop::kRelation];
    return out;
  }

 private:
  OsmImportOptions options_;
  std::set<osmium::object_id_type> bad_nodes_;
  std::map<OsmDrop, int> dropped_;
  std::set<osmium::object_id_type> ways_, dropped_ways_, assembled_ways_;
  std::set<osmium::object_id_type> relations_, assembled_relations_;
  int without_height_ = 0;
  nlohmann::json features_ = nlohmann::json::array();
};

}  // namespace

const char* DropText(OsmDrop d) {
  switch (d) {
    case OsmDrop::kBadNode:
      return "ways using a node whose coordinates are not a latitude/longitude";
    case OsmDrop::kMissingNodes:
      return "ways with nodes missing from the extract (cut by its edge)";
    case OsmDrop::kNotClosed:
      return "ways that are not closed";
    case OsmDrop::kTooFewNodes:
      return "ways with fewer than 3 distinct nodes";
    case OsmDrop::kWayRing:
      return "ways whose ring cannot be assembled (self-intersecting or degenerate)";
    case OsmDrop::kRelation:
      return "multipolygon relations that cannot be assembled (members missing or rings "
             "not closed)";
  }
  return "";
}

namespace {

OsmImport Import(const osmium::io::File& file, const OsmImportOptions& options) {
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
  return OsmImport{
      nlohmann::json{{"type", "FeatureCollection"}, {"features", collector.Features()}},
      collector.WithoutHeight(), collector.Dropped()};
}

}  // namespace

OsmImport ImportOsmBuildings(const osmium::io::File& file, const OsmImportOptions& options) {
  const std::string name = file.filename().empty() ? "(buffer)" : file.filename();
  try {
    return Import(file, options);
  } catch (const osmium::xml_error& e) {
    if (e.line == 0) throw std::runtime_error(name + ": (xml): " + e.error_string);
    throw std::runtime_error(name + ":" + std::to_string(e.line) + ": (xml): " + e.error_string +
                             " (column " + std::to_string(e.column) + ")");
  } catch (const osmium::format_version_error& e) {
    throw std::runtime_error(name + ": (osm version): " + e.what());
  } catch (const osmium::pbf_error& e) {
    throw std::runtime_error(name + ": (pbf): " + e.what());
  } catch (const std::exception& e) {
    throw std::runtime_error(name + ": (input): " + e.what());
  }
}

}  // namespace swarmsim::world
