#include "swarmsim/netsim/config.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace swarmsim::netsim {
namespace {

void Require(bool ok, const std::string& key, const std::string& what) {
  if (!ok) throw std::invalid_argument(key + ": " + what);
}

}  // namespace

void Validate(const ChannelConfig& c) {
  Require(c.ideal.latency_ns >= 0, "radio.ideal.latency_ns", "must be >= 0");
  Require(c.range.range_m > 0, "radio.range.range_m", "must be > 0");
  Require(c.range.latency_ns >= 0, "radio.range.latency_ns", "must be >= 0");
  Require(c.ardusim.max_range_m > 0, "radio.ardusim.max_range_m", "must be > 0");
  Require(c.ardusim.queue_packets > 0, "radio.ardusim.queue_packets", "must be > 0");
  Require(c.ardusim.rx_buffer_bytes > 0, "radio.ardusim.rx_buffer_bytes", "must be > 0");
  const DcfParams& d = c.dcf;
  ModeOf(d.standard, d.rate_bps);  // throws with the allowed rates
  Require(d.mac_overhead_bytes >= 0, "radio.dcf.mac_overhead_bytes", "must be >= 0");
  Require(d.aifsn >= 1, "radio.dcf.aifsn", "must be >= 1");
  Require(d.cw_min == -1 || d.cw_min >= 0, "radio.dcf.cw_min", "must be -1 (standard) or >= 0");
  Require(d.queue_packets > 0, "radio.dcf.queue_packets", "must be > 0");
  Require(d.interference_floor_dbm <= d.sensitivity_dbm, "radio.dcf.interference_floor_dbm",
          "must be <= sensitivity_dbm");
  Require(d.capture_window_ns >= 0, "radio.dcf.capture_window_ns", "must be >= 0");
  const PropagationParams& p = c.propagation;
  Require(p.frequency_hz > 0, "radio.propagation.frequency_hz", "must be > 0");
  Require(p.min_distance_m > 0, "radio.propagation.min_distance_m", "must be > 0");
  Require(p.reference_distance_m > 0, "radio.propagation.reference_distance_m", "must be > 0");
  Require(p.exponent > 0, "radio.propagation.exponent", "must be > 0");
  Require(p.three_log_d1_m > p.reference_distance_m && p.three_log_d2_m > p.three_log_d1_m,
          "radio.propagation.three_log_d1_m", "needs reference_distance_m < d1 < d2");
  Require(p.shadowing_sigma_db >= 0, "radio.propagation.shadowing_sigma_db", "must be >= 0");
  Require(p.shadowing_coherence_ns > 0, "radio.propagation.shadowing_coherence_ns", "must be > 0");
  Require(p.nakagami_m0 > 0 && p.nakagami_m1 > 0 && p.nakagami_m2 > 0,
          "radio.propagation.nakagami_m0", "m values must be > 0");
  Require(c.buildings.wall_loss_db >= 0, "radio.buildings.wall_loss_db", "must be >= 0");
  Require(c.buildings.inside_loss_db_per_m >= 0, "radio.buildings.inside_loss_db_per_m",
          "must be >= 0");
  Require(c.buildings.grid_cell_m > 0, "radio.buildings.grid_cell_m", "must be > 0");
  Require(c.culling.grid_cell_m > 0, "radio.culling.grid_cell_m", "must be > 0");
  Require(c.culling.shadowing_sigmas >= 0 && c.culling.fading_margin_db >= 0,
          "radio.culling.shadowing_sigmas", "margins must be >= 0");
  Require(c.threads >= 0 && c.threads <= 256, "radio.threads", "must be in [0, 256]");
  for (std::size_t i = 0; i < c.jammers.size(); ++i) {
    const JammerConfig& j = c.jammers[i];
    const std::string key = "radio.jammers[" + std::to_string(i) + "]";
    Require(c.model == ChannelModel::kDcf80211, key, "jammers need model dcf_80211");
    Require(j.duty_cycle > 0 && j.duty_cycle <= 1, key + ".duty_cycle", "must be in (0, 1]");
    Require(j.period_ns > 0, key + ".period_ns", "must be > 0");
    Require(j.start_ns >= 0, key + ".start_ns", "must be >= 0");
  }
}

}  // namespace swarmsim::netsim
