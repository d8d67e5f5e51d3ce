// Reading ChannelConfig from a YAML `radio:` mapping (scenario files and the
// standalone traffic description). Keys (all optional, defaults in config.h):
//   model: ideal | range | ardusim_80211a | dcf_80211
//   ideal: {latency_ms}
//   range: {range_m, latency_ms}
//   ardusim: {max_range_m, carrier_sensing, collision_detection,
//             rx_buffer_bytes, queue_packets, loss_a_per_m2, loss_b_per_m}
//   dcf: {standard: 80211a | 80211p, rate_mbps, mac_overhead_bytes,
//         tx_power_dbm, tx_gain_dbi, rx_gain_dbi, noise_figure_db,
//         cca_energy_dbm, preamble_detection_dbm, sensitivity_dbm,
//         interference_floor_dbm, aifsn, cw_min, queue_packets, capture,
//         capture_threshold_db, capture_window_us}
//   propagation: {model: friis | log_distance | two_ray_ground |
//         three_log_distance, frequency_hz, system_loss_db, min_distance_m,
//         reference_distance_m, reference_loss_db, exponent, antenna_height_m,
//         shadowing_sigma_db, shadowing_coherence_s, nakagami, three_log_d1_m,
//         three_log_d2_m, three_log_n0..n2, nakagami_d1_m, nakagami_d2_m,
//         nakagami_m0..m2}
//   buildings: {wall_loss_db, inside_loss_db_per_m, grid_cell_m}
//   culling: {enabled, grid_cell_m, shadowing_sigmas, fading_margin_db}
//   jammers: [{x_m, y_m, z_m, tx_power_dbm, duty_cycle, period_ms, start_s, stop_s}]
// An unknown key or a value of the wrong type is an error.
#pragma once

#include <string>

#include "swarmsim/netsim/config.h"

namespace YAML {
class Node;
}

namespace swarmsim::netsim {

// Parses `node` (a mapping); `where` prefixes error messages, e.g.
// "scenario.yaml:12: radio". Throws std::invalid_argument.
ChannelConfig ParseChannelConfig(const YAML::Node& node, const std::string& where);

}  // namespace swarmsim::netsim
