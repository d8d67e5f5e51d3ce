// The scenario's `radio:` section.
#include "swarmsim/netsim/scenario_section.h"

namespace swarmsim::netsim {

namespace {

using params::Schema;

// Keys and defaults mirror netsim's ChannelConfig (netsim/include/swarmsim/netsim/config.h,
// parsed by ParseChannelConfig); a netsim test checks that the two agree.
std::shared_ptr<Schema> RadioSchema() {
  auto ideal = std::make_shared<Schema>();
  ideal->Double("latency_ms", 1.0, 0.0, 1000.0, "delay from send to reception [ms]");
  auto range = std::make_shared<Schema>();
  range->Double("range_m", 800.0, 0.0, 1e6, "maximum 3-D distance of a delivery [m]")
      .Double("latency_ms", 1.0, 0.0, 1000.0, "delay of a delivery [ms]");
  auto ardusim = std::make_shared<Schema>();
  ardusim->Double("max_range_m", 1350.0, 0.0, 1e6, "100 % loss beyond [m]")
      .Bool("carrier_sensing", true, "wait while a UAV in range transmits")
      .Bool("collision_detection", true, "overlapping receptions are both lost")
      .Int("rx_buffer_bytes", 163840, 1, 1e9, "bytes that may be in reception at once")
      .Int("queue_packets", 350, 1, 1e6, "sender queue limit [packets]")
      .Double("loss_a_per_m2", 5.335e-7, 0.0, 1.0, "loss = a d^2 + b d: a [1/m^2]")
      .Double("loss_b_per_m", 3.395e-5, 0.0, 1.0, "b [1/m]");
  auto dcf = std::make_shared<Schema>();
  dcf->Enum("standard", "80211a", {"80211a", "80211p"}, "PHY: 802.11a (20 MHz) or 802.11p (10 MHz)")
      .Double("rate_mbps", 6.0, 1.5, 54.0,
              "OFDM data rate of every frame [Mb/s] (a: 6..54, p: 3..27)")
      .Int("mac_overhead_bytes", 36, 0, 1000, "LLC/SNAP 8 + MAC header 24 + FCS 4 [bytes]")
      .Double("tx_power_dbm", 16.0206, -50.0, 50.0, "transmit power [dBm] (ns-3: 40 mW)")
      .Double("tx_gain_dbi", 5.0, -20.0, 30.0, "transmit antenna gain [dBi] (thesis: 5 dBi)")
      .Double("rx_gain_dbi", 5.0, -20.0, 30.0, "receive antenna gain [dBi]")
      .Double("noise_figure_db", 7.0, 0.0, 30.0, "receiver noise figure [dB]")
      .Double("cca_energy_dbm", -62.0, -150.0, 0.0, "CCA energy-detection threshold [dBm]")
      .Double("preamble_detection_dbm", -82.0, -150.0, 0.0,
              "minimum power to synchronise on a frame [dBm]")
      .Double("sensitivity_dbm", -101.0, -150.0, 0.0, "weaker frames cannot be received [dBm]")
      .Double("interference_floor_dbm", -101.0, -200.0, 0.0,
              "weaker signals are ignored entirely [dBm]")
      .Int("aifsn", 2, 1, 15, "AIFS = SIFS + aifsn x slot (2 = DIFS)")
      .Int("cw_min", -1, -1, 1023, "contention window minimum (-1 = the standard's 15)")
      .Int("queue_packets", 500, 1, 1e6, "transmit queue limit [packets] (ns-3: 500)")
      .Bool("capture", false, "switch to a frame at least capture_threshold_db stronger")
      .Double("capture_threshold_db", 5.0, 0.0, 50.0, "capture margin [dB]")
      .Double("capture_window_us", 16.0, 0.0, 1000.0,
              "capture only within this after the first frame [us]");
  auto propagation = std::make_shared<Schema>();
  propagation
      ->Enum("model", "log_distance",
             {"friis", "log_distance", "two_ray_ground", "three_log_distance"}, "path-loss model")
      .Double("frequency_hz", 5.18e9, 1e6, 1e11,
              "carrier frequency [Hz] (Friis, two-ray; 5.9e9 for 802.11p)")
      .Double("system_loss_db", 0.0, 0.0, 100.0, "extra Friis/two-ray loss [dB]")
      .Double("min_distance_m", 1.0, 0.0, 1e4, "shorter distances count as this [m]")
      .Double("reference_distance_m", 1.0, 0.001, 1e4, "d0 of the log-distance models [m]")
      .Double("reference_loss_db", 46.6777, 0.0, 200.0, "loss at d0 [dB] (ns-3 at 5.15 GHz)")
      .Double("exponent", 3.0, 1.0, 8.0, "log-distance exponent")
      .Double("three_log_d1_m", 200.0, 0.001, 1e6, "three-log-distance: first breakpoint [m]")
      .Double("three_log_d2_m", 500.0, 0.001, 1e6, "three-log-distance: second breakpoint [m]")
      .Double("three_log_n0", 1.9, 0.0, 10.0, "three-log-distance: exponent below d1")
      .Double("three_log_n1", 3.8, 0.0, 10.0, "three-log-distance: exponent from d1 to d2")
      .Double("three_log_n2", 3.8, 0.0, 10.0, "three-log-distance: exponent beyond d2")
      .Double("antenna_height_m", 0.0, 0.0, 100.0, "added to z for two-ray ground [m]")
      .Double("shadowing_sigma_db", 0.0, 0.0, 30.0, "log-normal shadowing std [dB] (0 = off)")
      .Double("shadowing_coherence_s", 1.0, 0.001, 1e6,
              "a link keeps one shadowing draw this long [s]")
      .Bool("nakagami", false, "Nakagami-m fast fading per frame")
      .Double("nakagami_d1_m", 80.0, 0.0, 1e6, "Nakagami: m0 below this distance [m]")
      .Double("nakagami_d2_m", 200.0, 0.0, 1e6, "Nakagami: m1 below this distance, m2 beyond [m]")
      .Double("nakagami_m0", 1.5, 0.5, 100.0, "Nakagami m below d1")
      .Double("nakagami_m1", 0.75, 0.5, 100.0, "Nakagami m from d1 to d2")
      .Double("nakagami_m2", 0.75, 0.5, 100.0, "Nakagami m beyond d2");
  auto buildings = std::make_shared<Schema>();
  buildings->Double("wall_loss_db", 9.0, 0.0, 100.0, "per wall crossed below the roof [dB] (Veins)")
      .Double("inside_loss_db_per_m", 0.4, 0.0, 100.0,
              "per metre of ray inside a building [dB/m] (Veins)")
      .Double("grid_cell_m", 50.0, 1.0, 1e4, "spatial index cell [m]");
  auto culling = std::make_shared<Schema>();
  culling->Bool("enabled", true, "skip receivers that cannot hear a frame (same results, faster)")
      .Double("grid_cell_m", 100.0, 1.0, 1e5, "node grid cell [m]")
      .Double("shadowing_sigmas", 5.0, 0.0, 20.0, "culling margin in shadowing std")
      .Double("fading_margin_db", 12.0, 0.0, 100.0, "culling margin for Nakagami fading [dB]");
  auto jammer = std::make_shared<Schema>();
  jammer->Double("x_m", 0.0, -1e7, 1e7, "position east [m]")
      .Double("y_m", 0.0, -1e7, 1e7, "position north [m]")
      .Double("z_m", 0.0, -1e4, 1e5, "position up [m]")
      .Double("tx_power_dbm", 20.0, -50.0, 60.0, "radiated noise power [dBm] (0 dBi)")
      .Double("duty_cycle", 1.0, 0.001, 1.0, "fraction of each period it is on")
      .Double("period_ms", 100.0, 0.01, 1e7, "on/off period [ms]")
      .Double("start_s", 0.0, 0.0, 1e7, "first switch-on [s]")
      .Double("stop_s", 1e9, 0.0, 1e9, "no switch-on at or after this [s]");
  auto s = std::make_shared<Schema>();
  s->Enum("model", "dcf_80211", {"ideal", "range", "ardusim_80211a", "dcf_80211"},
          "channel model: docs/netsim.md")
      .Map("ideal", ideal, "model ideal: every packet to every UAV")
      .Map("range", range, "model range: delivered within a distance")
      .Map("ardusim", ardusim, "model ardusim_80211a: the thesis's loss polynomial")
      .Map("dcf", dcf, "model dcf_80211: PHY and MAC")
      .Map("propagation", propagation, "model dcf_80211: path loss, shadowing, fading")
      .Map("buildings", buildings, "model dcf_80211: obstruction by world.buildings")
      .Map("culling", culling, "receiver culling")
      .List("jammers", jammer, "model dcf_80211: noise sources");
  return s;
}

}  // namespace

std::shared_ptr<const params::Schema> RadioSectionSchema() {
  static const std::shared_ptr<const params::Schema> schema = RadioSchema();
  return schema;
}

}  // namespace swarmsim::netsim
