# Buildings converted from OpenStreetMap without heights (world/test/data/town_noheight.osm,
# converted by osm_buildings_test.cc next to this file): the default height stands in.
name: osm_town
seed: 3
duration_s: 2
origin: {lat_deg: 39.5, lon_deg: -0.4}
uavs: {count: 2, layout: line, spacing_m: 5, center_m: [-10, -10, 0]}
world:
  buildings: osm_town.geojson
  buildings_wgs84: true
  default_building_height_m: 8
