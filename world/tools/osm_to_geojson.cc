// swarmsim-osm-to-geojson: converts the buildings of an OpenStreetMap
// extract (.osm, .osm.bz2, .pbf; anything libosmium reads) into the GeoJSON
// that netsim and the engine load (WGS84 [lon, lat], one Polygon per outer
// ring). Closed ways and multipolygon relations tagged building=* become
// features; `height` and `building:levels` are copied as given, so the
// loader applies the documented rules (GeoJsonOptions). Uses libosmium's
// two-pass multipolygon assembly.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <osmium/area/assembler.hpp>
#include <osmium/area/multipolygon_manager.hpp>
#include <osmium/handler/node_locations_for_ways.hpp>
#include <osmium/index/map/flex_mem.hpp>
#include <osmium/io/any_input.hpp>
#include <osmium/relations/manager_util.hpp>
#include <osmium/tags/tags_filter.hpp>
#include <osmium/visitor.hpp>

namespace {

using Index = osmium::index::map::FlexMem<osmium::unsigned_object_id_type, osmium::Location>;
using LocationHandler = osmium::handler::NodeLocationsForWays<Index>;

// Collects building areas as GeoJSON features.
class BuildingCollector : public osmium::handler::Handler {
 public:
  void area(const osmium::Area& area) {
    const char* building = area.tags()["building"];
    if (building == nullptr || std::string(building) == "no") return;
    nlohmann::json props = nlohmann::json::object();
    props["building"] = building;
    if (const char* h = area.tags()["height"]) props["height"] = h;
    if (const char* l = area.tags()["building:levels"]) props["building:levels"] = l;
    props["osm_id"] = area.orig_id();
    props["osm_type"] = area.from_way() ? "way" : "relation";
    for (const osmium::OuterRing& outer : area.outer_rings()) {
      nlohmann::json ring = nlohmann::json::array();
      for (const osmium::NodeRef& nr : outer) {
        if (!nr.location().valid()) return;
        ring.push_back({nr.location().lon(), nr.location().lat()});
      }
      features_.push_back({{"type", "Feature"},
                           {"properties", props},
                           {"geometry", {{"type", "Polygon"}, {"coordinates", {ring}}}}});
    }
  }
  // The collected features.
  const nlohmann::json& Features() const { return features_; }

 private:
  nlohmann::json features_ = nlohmann::json::array();
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"Convert OpenStreetMap buildings to GeoJSON (WGS84)"};
  std::string input, output;
  app.add_option("input", input, "OSM extract (.osm, .osm.bz2, .pbf)")->required();
  app.add_option("output", output, "GeoJSON file to write")->required();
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
    BuildingCollector collector;
    osmium::io::Reader reader{file};
    osmium::apply(reader, locations, manager.handler([&collector](osmium::memory::Buffer&& buffer) {
      osmium::apply(buffer, collector);
    }));
    reader.close();
    std::ofstream out(output);
    if (!out) throw std::runtime_error(output + ": cannot write");
    out << nlohmann::json{{"type", "FeatureCollection"}, {"features", collector.Features()}}.dump(1)
        << '\n';
    std::printf("%zu buildings written to %s\n", collector.Features().size(), output.c_str());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "swarmsim-osm-to-geojson: %s\n", e.what());
    return 1;
  }
  return 0;
}
