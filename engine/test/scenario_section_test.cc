// The scenario's `engine:` section (EngineTable) binds to the engine's own
// parameter structs: its defaults are the engine's, and each key sets the member
// it names.
#include "swarmsim/engine/scenario_section.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "swarmsim/engine/engine_config.h"

namespace swarmsim::engine {
namespace {

EngineSection Parse(const std::string& yaml) {
  return EngineTable().Parse(YAML::Load(yaml), {"e.yaml", "engine"});
}

TEST(EngineSection, ItsDefaultsAreTheEngineDefaults) {
  // The section holds the engine's own parameter structs, so their defaults are its
  // defaults; these are the members it declares itself.
  const EngineSection s;
  const EngineConfig d;
  EXPECT_EQ(s.physics_hz, d.physics_rate_hz);
  EXPECT_EQ(AirframeNames().Name(s.vehicle), "quad_x");
  EXPECT_EQ(d.vehicles.at(0).name, IrisQuadXParams().name);
  EXPECT_EQ(s.wind.from_deg, d.wind.from_direction_rad);  // 0 in either unit
}

TEST(EngineSection, EachKeySetsItsMember) {
  const EngineSection s = Parse(
      "{vehicle: hexa_x, physics_hz: 400, max_speed_mps: 9, near_miss_m: 20,"
      " sensors: {velocity_sigma_mps: 0.07}, wind: {speed_mps: 4.5, from_deg: 23},"
      " battery: {series_cells: 4, cutoff_v: 12.5}, camera: {enabled: true}}");
  EXPECT_EQ(s.vehicle, Airframe::kHexaX);
  EXPECT_EQ(s.physics_hz, 400.0);
  EXPECT_EQ(s.autopilot.max_horizontal_speed_m_s, 9.0);
  EXPECT_EQ(s.world.near_miss_distance_m, 20.0);
  EXPECT_EQ(s.sensors.velocity_sigma_m_s, 0.07);
  EXPECT_EQ(s.wind.wind.mean_speed_m_s, 4.5);
  EXPECT_EQ(s.wind.from_deg, 23.0);
  EXPECT_EQ(s.battery.series_cells, 4);
  EXPECT_EQ(s.battery.cutoff_voltage_v, 12.5);
  EXPECT_TRUE(s.camera.enabled);
}

TEST(EngineSection, AnOutOfRangeValueNamesFileLineAndKey) {
  try {
    Parse("{wind: {from_deg: 400}}");
    FAIL();
  } catch (const params::ValidationError& e) {
    EXPECT_STREQ(e.what(), "e.yaml:1: engine.wind.from_deg: 400 is out of range [0, 360]");
  }
}

}  // namespace
}  // namespace swarmsim::engine
