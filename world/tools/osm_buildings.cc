#include "osm_buildings.h"

#include <osmium/area/assembler.hpp>
#include <osmium/area/multipolygon_manager.hpp>
#include <osmium/handler/node_locations_for_ways.hpp>
#include <osmium/index/map/flex_mem.hpp>
#include <osmium/io/any_input.hpp>
#include <osmium/relations/manager_util.hpp>
#include <osmium/tags/tags_filter.hpp>
#include <osmium/visitor.hpp>

namespace swarmsim::world {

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

nlohmann::json OsmBuildingsGeoJson(const osmium::io::File& file) {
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
  return nlohmann::json{{"type", "FeatureCollection"}, {"features", collector.Features()}};
}

}  // namespace swarmsim::world
