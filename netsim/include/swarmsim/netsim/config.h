// Channel parameters (the model half of netsim's model/data split). Plain
// structs with documented units and defaults; validated by Validate().
// Sources of defaults: docs/netsim.md (ns-3 wifi model, IEEE 802.11-2016, the thesis, ArduSim).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "swarmsim/core/enum_table.h"
#include "swarmsim/core/time.h"
#include "swarmsim/netsim/phy.h"

namespace swarmsim::netsim {

// Which channel model a scenario uses (`radio.model`).
enum class ChannelModel {
  kIdeal,          // "ideal": every packet to every UAV after a fixed latency
  kRange,          // "range": delivered within a fixed 3-D distance
  kArdusim80211a,  // "ardusim_80211a": the thesis polynomial loss model
  kDcf80211,       // "dcf_80211": 802.11 OFDM PHY + DCF broadcast MAC
};

// The scenario names of the channel models: "ideal", "range", "ardusim_80211a", "dcf_80211".
const EnumTable<ChannelModel>& ChannelModelNames();

// Path-loss models of dcf_80211 (ns-3 names and defaults).
enum class PathLossModel {
  kFriis,             // free space, 20 dB/decade
  kLogDistance,       // L0 + 10 n log10(d / d0)
  kTwoRayGround,      // Friis below the crossover distance, d^4 above
  kThreeLogDistance,  // three exponents over [d0, d1), [d1, d2), [d2, inf)
};

// The names of the path-loss models: "friis", "log_distance", "two_ray_ground",
// "three_log_distance".
const EnumTable<PathLossModel>& PathLossModelNames();

// `ideal` parameters.
struct IdealParams {
  TimeNs latency_ns = kNsPerMs;  // fixed sender-to-receiver latency
};

// `range` parameters.
struct RangeParams {
  double range_m = 800.0;        // maximum 3-D distance of a delivery
  TimeNs latency_ns = kNsPerMs;  // fixed latency of a delivery
};

// `ardusim_80211a` parameters (ArduSim, thesis section 3.4).
struct ArdusimParams {
  double loss_a_per_m2 = 5.335e-7;         // loss = a d^2 + b d
  double loss_b_per_m = 3.395e-5;          // (d in metres)
  double max_range_m = 1350.0;             // 100 % loss beyond
  bool carrier_sensing = true;             // wait while a node in range transmits
  bool collision_detection = true;         // overlapping receptions are both lost
  std::int64_t rx_buffer_bytes = 163'840;  // bytes that may be in reception at once
  int queue_packets = 350;                 // sender queue limit
};

// Propagation of dcf_80211.
struct PropagationParams {
  PathLossModel model = PathLossModel::kLogDistance;  // path-loss model
  double frequency_hz = 5.18e9;                       // carrier (Friis, two-ray); 5.9e9 for 11p
  double system_loss_db = 0.0;                        // extra Friis/two-ray loss L
  double min_distance_m = 1.0;                        // distances below are taken as this
  double reference_distance_m = 1.0;                  // d0 of the log-distance models
  double reference_loss_db = 46.6777;                 // L0 at d0 (ns-3: 5.15 GHz)
  double exponent = 3.0;                              // log-distance exponent n
  double three_log_d1_m = 200.0;                      // three-log-distance: first breakpoint d1, m
  double three_log_d2_m = 500.0;                      // second breakpoint d2, m
  double three_log_n0 = 1.9;                          // exponent over [d0, d1)
  double three_log_n1 = 3.8;                          // exponent over [d1, d2)
  double three_log_n2 = 3.8;                          // exponent beyond d2
  double antenna_height_m = 0.0;                      // added to z for two-ray ground
  double shadowing_sigma_db = 0.0;                    // log-normal shadowing; 0 = off
  TimeNs shadowing_coherence_ns = kNsPerS;            // a link keeps one draw this long
  bool nakagami = false;                              // Nakagami-m fast fading per frame
  double nakagami_d1_m = 80.0;                        // Nakagami: m0 below d1, m
  double nakagami_d2_m = 200.0;                       // m1 in [d1, d2), m2 beyond, m
  double nakagami_m0 = 1.5;                           // shape m below d1 (ns-3)
  double nakagami_m1 = 0.75;                          // shape m in [d1, d2)
  double nakagami_m2 = 0.75;                          // shape m beyond d2
};

// PHY and MAC of dcf_80211.
struct DcfParams {
  PhyStandard standard = PhyStandard::k80211a;  // 802.11a 20 MHz or 802.11p 10 MHz
  std::int64_t rate_bps = 6'000'000;            // data rate of every frame
  int mac_overhead_bytes = 36;                  // LLC/SNAP 8 + MAC header 24 + FCS 4
  double tx_power_dbm = 16.0206;                // ns-3 default (40 mW)
  double tx_gain_dbi = 5.0;                     // transmit antenna gain, dBi (thesis: 5 dBi)
  double rx_gain_dbi = 5.0;                     // receive antenna gain, dBi
  double noise_figure_db = 7.0;                 // receiver noise figure
  double cca_energy_dbm = -62.0;                // CCA energy detection threshold
  double preamble_detection_dbm = -82.0;        // minimum RSSI to synchronise on a frame
  double sensitivity_dbm = -101.0;              // weaker frames cannot be received
  double interference_floor_dbm = -101.0;       // weaker signals are ignored entirely
  int aifsn = 2;                                // AIFS = SIFS + aifsn * slot; 2 = DIFS
  int cw_min = -1;                              // -1: the standard's aCWmin (15)
  int queue_packets = 500;                      // per-node transmit queue limit (ns-3 500p)
  bool capture = false;                         // switch to a stronger frame
  double capture_threshold_db = 5.0;            // ... at least this much stronger
  TimeNs capture_window_ns = 16'000;            // ... arriving within this after the first
};

// Building obstruction (applies to dcf_80211).
struct BuildingParams {
  double wall_loss_db = 9.0;          // per wall crossed below the roof (Veins)
  double inside_loss_db_per_m = 0.4;  // per metre of ray inside, below the roof
  double grid_cell_m = 50.0;          // spatial index cell size
};

// A jammer: a fixed node emitting noise (dcf_80211 only).
struct JammerConfig {
  double x_m = 0, y_m = 0, z_m = 0;          // position, local ENU metres
  double tx_power_dbm = 20.0;                // radiated power (gain 0 dBi)
  double duty_cycle = 1.0;                   // fraction of each period it is on, (0, 1]
  TimeNs period_ns = 100 * kNsPerMs;         // on/off period
  TimeNs start_ns = 0;                       // first switch-on
  TimeNs stop_ns = 1'000'000'000 * kNsPerS;  // no switch-on at or after this (1e9 s: never)
};

// Culling of receivers that cannot hear a transmission.
struct CullingParams {
  bool enabled = true;             // use the spatial grid and maximum range
  double grid_cell_m = 100.0;      // node grid cell size
  double shadowing_sigmas = 5.0;   // margin: this many sigma of shadowing
  double fading_margin_db = 12.0;  // margin for Nakagami fading
};

// Every channel parameter of a run.
struct ChannelConfig {
  ChannelModel model = ChannelModel::kDcf80211;  // which model
  IdealParams ideal;                             // model "ideal"
  RangeParams range;                             // model "range"
  ArdusimParams ardusim;                         // model "ardusim_80211a"
  DcfParams dcf;                                 // model "dcf_80211"
  PropagationParams propagation;                 // model "dcf_80211"
  BuildingParams buildings;                      // model "dcf_80211", when buildings are given
  std::vector<JammerConfig> jammers;             // model "dcf_80211"
  CullingParams culling;                         // every model with a range
  int threads = 1;  // dcf_80211: threads that evaluate a frame's receivers (0 = one per core)
};

// Throws std::invalid_argument("<key>: <what is wrong>, <what is allowed>")
// for the first invalid parameter.
void Validate(const ChannelConfig& config);

}  // namespace swarmsim::netsim
