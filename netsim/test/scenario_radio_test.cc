// The scenario's `radio:` section (ChannelTable, channel_params.cc) binds to netsim's
// ChannelConfig: an empty scenario resolves to the library's defaults.
#include <gtest/gtest.h>

#include "swarmsim/netsim/channel_params.h"
#include "swarmsim/netsim/config_yaml.h"
#include "swarmsim/scenario/catalogue.h"

namespace swarmsim::netsim {
namespace {

const scenario::Catalogue& RadioOnly() {
  static scenario::Catalogue* c = [] {
    auto* catalogue = new scenario::Catalogue;
    catalogue->AddSection("radio", ChannelTable().schema(), "radio");
    return catalogue;
  }();
  return *c;
}

TEST(ScenarioRadio, ResolvedDefaultsAreTheLibraryDefaults) {
  scenario::Scenario s = RadioOnly().LoadFromString("{}", "empty.yaml");
  const ChannelConfig c = ParseChannelConfig(s.resolved["radio"], "empty.yaml: radio");
  const ChannelConfig d;
  EXPECT_EQ(c.model, d.model);
  EXPECT_EQ(c.ideal.latency_ns, d.ideal.latency_ns);
  EXPECT_EQ(c.range.range_m, d.range.range_m);
  EXPECT_EQ(c.range.latency_ns, d.range.latency_ns);
  EXPECT_EQ(c.ardusim.loss_a_per_m2, d.ardusim.loss_a_per_m2);
  EXPECT_EQ(c.ardusim.loss_b_per_m, d.ardusim.loss_b_per_m);
  EXPECT_EQ(c.ardusim.max_range_m, d.ardusim.max_range_m);
  EXPECT_EQ(c.ardusim.carrier_sensing, d.ardusim.carrier_sensing);
  EXPECT_EQ(c.ardusim.collision_detection, d.ardusim.collision_detection);
  EXPECT_EQ(c.ardusim.rx_buffer_bytes, d.ardusim.rx_buffer_bytes);
  EXPECT_EQ(c.ardusim.queue_packets, d.ardusim.queue_packets);
  EXPECT_EQ(c.dcf.standard, d.dcf.standard);
  EXPECT_EQ(c.dcf.rate_bps, d.dcf.rate_bps);
  EXPECT_EQ(c.dcf.mac_overhead_bytes, d.dcf.mac_overhead_bytes);
  EXPECT_EQ(c.dcf.tx_power_dbm, d.dcf.tx_power_dbm);
  EXPECT_EQ(c.dcf.tx_gain_dbi, d.dcf.tx_gain_dbi);
  EXPECT_EQ(c.dcf.rx_gain_dbi, d.dcf.rx_gain_dbi);
  EXPECT_EQ(c.dcf.noise_figure_db, d.dcf.noise_figure_db);
  EXPECT_EQ(c.dcf.cca_energy_dbm, d.dcf.cca_energy_dbm);
  EXPECT_EQ(c.dcf.preamble_detection_dbm, d.dcf.preamble_detection_dbm);
  EXPECT_EQ(c.dcf.sensitivity_dbm, d.dcf.sensitivity_dbm);
  EXPECT_EQ(c.dcf.interference_floor_dbm, d.dcf.interference_floor_dbm);
  EXPECT_EQ(c.dcf.aifsn, d.dcf.aifsn);
  EXPECT_EQ(c.dcf.cw_min, d.dcf.cw_min);
  EXPECT_EQ(c.dcf.queue_packets, d.dcf.queue_packets);
  EXPECT_EQ(c.dcf.capture, d.dcf.capture);
  EXPECT_EQ(c.dcf.capture_threshold_db, d.dcf.capture_threshold_db);
  EXPECT_EQ(c.dcf.capture_window_ns, d.dcf.capture_window_ns);
  EXPECT_EQ(c.propagation.model, d.propagation.model);
  EXPECT_EQ(c.propagation.frequency_hz, d.propagation.frequency_hz);
  EXPECT_EQ(c.propagation.system_loss_db, d.propagation.system_loss_db);
  EXPECT_EQ(c.propagation.min_distance_m, d.propagation.min_distance_m);
  EXPECT_EQ(c.propagation.reference_distance_m, d.propagation.reference_distance_m);
  EXPECT_EQ(c.propagation.reference_loss_db, d.propagation.reference_loss_db);
  EXPECT_EQ(c.propagation.exponent, d.propagation.exponent);
  EXPECT_EQ(c.propagation.antenna_height_m, d.propagation.antenna_height_m);
  EXPECT_EQ(c.propagation.shadowing_sigma_db, d.propagation.shadowing_sigma_db);
  EXPECT_EQ(c.propagation.shadowing_coherence_ns, d.propagation.shadowing_coherence_ns);
  EXPECT_EQ(c.propagation.nakagami, d.propagation.nakagami);
  EXPECT_EQ(c.propagation.three_log_d1_m, d.propagation.three_log_d1_m);
  EXPECT_EQ(c.propagation.three_log_d2_m, d.propagation.three_log_d2_m);
  EXPECT_EQ(c.propagation.three_log_n0, d.propagation.three_log_n0);
  EXPECT_EQ(c.propagation.three_log_n1, d.propagation.three_log_n1);
  EXPECT_EQ(c.propagation.three_log_n2, d.propagation.three_log_n2);
  EXPECT_EQ(c.propagation.nakagami_d1_m, d.propagation.nakagami_d1_m);
  EXPECT_EQ(c.propagation.nakagami_d2_m, d.propagation.nakagami_d2_m);
  EXPECT_EQ(c.propagation.nakagami_m0, d.propagation.nakagami_m0);
  EXPECT_EQ(c.propagation.nakagami_m1, d.propagation.nakagami_m1);
  EXPECT_EQ(c.propagation.nakagami_m2, d.propagation.nakagami_m2);
  EXPECT_EQ(c.buildings.wall_loss_db, d.buildings.wall_loss_db);
  EXPECT_EQ(c.buildings.inside_loss_db_per_m, d.buildings.inside_loss_db_per_m);
  EXPECT_EQ(c.buildings.grid_cell_m, d.buildings.grid_cell_m);
  EXPECT_EQ(c.culling.enabled, d.culling.enabled);
  EXPECT_EQ(c.culling.grid_cell_m, d.culling.grid_cell_m);
  EXPECT_EQ(c.culling.shadowing_sigmas, d.culling.shadowing_sigmas);
  EXPECT_EQ(c.culling.fading_margin_db, d.culling.fading_margin_db);
  EXPECT_EQ(c.threads, d.threads);
  EXPECT_TRUE(c.jammers.empty());
}

TEST(ScenarioRadio, JammerDefaultsAreTheLibraryDefaults) {
  scenario::Scenario s = RadioOnly().LoadFromString("radio: {jammers: [{x_m: 5}]}", "j.yaml");
  const ChannelConfig c = ParseChannelConfig(s.resolved["radio"], "j.yaml: radio");
  const JammerConfig d;
  ASSERT_EQ(c.jammers.size(), 1u);
  EXPECT_EQ(c.jammers[0].x_m, 5.0);
  EXPECT_EQ(c.jammers[0].tx_power_dbm, d.tx_power_dbm);
  EXPECT_EQ(c.jammers[0].duty_cycle, d.duty_cycle);
  EXPECT_EQ(c.jammers[0].period_ns, d.period_ns);
  EXPECT_EQ(c.jammers[0].start_ns, d.start_ns);
  EXPECT_EQ(c.jammers[0].stop_ns, d.stop_ns);
}

}  // namespace
}  // namespace swarmsim::netsim
