// The declaration of `radio:` and the names of netsim's enumerations.
#include "swarmsim/netsim/channel_params.h"

namespace swarmsim::netsim {

const EnumTable<ChannelModel>& ChannelModelNames() {
  static const EnumTable<ChannelModel> table{{ChannelModel::kIdeal, "ideal"},
                                             {ChannelModel::kRange, "range"},
                                             {ChannelModel::kArdusim80211a, "ardusim_80211a"},
                                             {ChannelModel::kDcf80211, "dcf_80211"}};
  return table;
}

const EnumTable<PathLossModel>& PathLossModelNames() {
  static const EnumTable<PathLossModel> table{
      {PathLossModel::kFriis, "friis"},
      {PathLossModel::kLogDistance, "log_distance"},
      {PathLossModel::kTwoRayGround, "two_ray_ground"},
      {PathLossModel::kThreeLogDistance, "three_log_distance"}};
  return table;
}

const EnumTable<PhyStandard>& PhyStandardNames() {
  static const EnumTable<PhyStandard> table{{PhyStandard::k80211a, "80211a"},
                                            {PhyStandard::k80211p, "80211p"}};
  return table;
}

namespace {

using params::TimeUnit;

params::Table<IdealParams> IdealTable() {
  return params::Table<IdealParams>().Duration("latency_ms", &IdealParams::latency_ns,
                                               TimeUnit::kMillis, 0.0, 1000.0,
                                               "delay from send to reception [ms]");
}

params::Table<RangeParams> RangeTable() {
  using R = RangeParams;
  return params::Table<R>()
      .Number("range_m", &R::range_m, 0.0, 1e6, "maximum 3-D distance of a delivery [m]")
      .Duration("latency_ms", &R::latency_ns, TimeUnit::kMillis, 0.0, 1000.0,
                "delay of a delivery [ms]");
}

params::Table<ArdusimParams> ArdusimTable() {
  using A = ArdusimParams;
  return params::Table<A>()
      .Number("max_range_m", &A::max_range_m, 0.0, 1e6, "100 % loss beyond [m]")
      .Flag("carrier_sensing", &A::carrier_sensing, "wait while a UAV in range transmits")
      .Flag("collision_detection", &A::collision_detection, "overlapping receptions are both lost")
      .Integer("rx_buffer_bytes", &A::rx_buffer_bytes, 1, 1e9,
               "bytes that may be in reception at once")
      .Integer("queue_packets", &A::queue_packets, 1, 1e6, "sender queue limit [packets]")
      .Number("loss_a_per_m2", &A::loss_a_per_m2, 0.0, 1.0, "loss = a d^2 + b d: a [1/m^2]")
      .Number("loss_b_per_m", &A::loss_b_per_m, 0.0, 1.0, "b [1/m]");
}

params::Table<DcfParams> DcfTable() {
  using D = DcfParams;
  return params::Table<D>()
      .Choice("standard", &D::standard, PhyStandardNames(),
              "PHY: 802.11a (20 MHz) or 802.11p (10 MHz)")
      .Scaled("rate_mbps", &D::rate_bps, 1e6, 1.5, 54.0,
              "OFDM data rate of every frame [Mb/s] (a: 6..54, p: 3..27)")
      .Integer("mac_overhead_bytes", &D::mac_overhead_bytes, 0, 1000,
               "LLC/SNAP 8 + MAC header 24 + FCS 4 [bytes]")
      .Number("tx_power_dbm", &D::tx_power_dbm, -50.0, 50.0, "transmit power [dBm] (ns-3: 40 mW)")
      .Number("tx_gain_dbi", &D::tx_gain_dbi, -20.0, 30.0,
              "transmit antenna gain [dBi] (thesis: 5 dBi)")
      .Number("rx_gain_dbi", &D::rx_gain_dbi, -20.0, 30.0, "receive antenna gain [dBi]")
      .Number("noise_figure_db", &D::noise_figure_db, 0.0, 30.0, "receiver noise figure [dB]")
      .Number("cca_energy_dbm", &D::cca_energy_dbm, -150.0, 0.0,
              "CCA energy-detection threshold [dBm]")
      .Number("preamble_detection_dbm", &D::preamble_detection_dbm, -150.0, 0.0,
              "minimum power to synchronise on a frame [dBm]")
      .Number("sensitivity_dbm", &D::sensitivity_dbm, -150.0, 0.0,
              "weaker frames cannot be received [dBm]")
      .Number("interference_floor_dbm", &D::interference_floor_dbm, -200.0, 0.0,
              "weaker signals are ignored entirely [dBm]")
      .Integer("aifsn", &D::aifsn, 1, 15, "AIFS = SIFS + aifsn x slot (2 = DIFS)")
      .Integer("cw_min", &D::cw_min, -1, 1023, "contention window minimum (-1 = the standard's 15)")
      .Integer("queue_packets", &D::queue_packets, 1, 1e6,
               "transmit queue limit [packets] (ns-3: 500)")
      .Flag("capture", &D::capture, "switch to a frame at least capture_threshold_db stronger")
      .Number("capture_threshold_db", &D::capture_threshold_db, 0.0, 50.0, "capture margin [dB]")
      .Duration("capture_window_us", &D::capture_window_ns, TimeUnit::kMicros, 0.0, 1000.0,
                "capture only within this after the first frame [us]");
}

params::Table<PropagationParams> PropagationTable() {
  using P = PropagationParams;
  return params::Table<P>()
      .Choice("model", &P::model, PathLossModelNames(), "path-loss model")
      .Number("frequency_hz", &P::frequency_hz, 1e6, 1e11,
              "carrier frequency [Hz] (Friis, two-ray; 5.9e9 for 802.11p)")
      .Number("system_loss_db", &P::system_loss_db, 0.0, 100.0, "extra Friis/two-ray loss [dB]")
      .Number("min_distance_m", &P::min_distance_m, 0.0, 1e4, "shorter distances count as this [m]")
      .Number("reference_distance_m", &P::reference_distance_m, 0.001, 1e4,
              "d0 of the log-distance models [m]")
      .Number("reference_loss_db", &P::reference_loss_db, 0.0, 200.0,
              "loss at d0 [dB] (ns-3 at 5.15 GHz)")
      .Number("exponent", &P::exponent, 1.0, 8.0, "log-distance exponent")
      .Number("three_log_d1_m", &P::three_log_d1_m, 0.001, 1e6,
              "three-log-distance: first breakpoint [m]")
      .Number("three_log_d2_m", &P::three_log_d2_m, 0.001, 1e6,
              "three-log-distance: second breakpoint [m]")
      .Number("three_log_n0", &P::three_log_n0, 0.0, 10.0, "three-log-distance: exponent below d1")
      .Number("three_log_n1", &P::three_log_n1, 0.0, 10.0,
              "three-log-distance: exponent from d1 to d2")
      .Number("three_log_n2", &P::three_log_n2, 0.0, 10.0, "three-log-distance: exponent beyond d2")
      .Number("antenna_height_m", &P::antenna_height_m, 0.0, 100.0,
              "added to z for two-ray ground [m]")
      .Number("shadowing_sigma_db", &P::shadowing_sigma_db, 0.0, 30.0,
              "log-normal shadowing std [dB] (0 = off)")
      .Duration("shadowing_coherence_s", &P::shadowing_coherence_ns, TimeUnit::kSeconds, 0.001, 1e6,
                "a link keeps one shadowing draw this long [s]")
      .Flag("nakagami", &P::nakagami, "Nakagami-m fast fading per frame")
      .Number("nakagami_d1_m", &P::nakagami_d1_m, 0.0, 1e6, "Nakagami: m0 below this distance [m]")
      .Number("nakagami_d2_m", &P::nakagami_d2_m, 0.0, 1e6,
              "Nakagami: m1 below this distance, m2 beyond [m]")
      .Number("nakagami_m0", &P::nakagami_m0, 0.5, 100.0, "Nakagami m below d1")
      .Number("nakagami_m1", &P::nakagami_m1, 0.5, 100.0, "Nakagami m from d1 to d2")
      .Number("nakagami_m2", &P::nakagami_m2, 0.5, 100.0, "Nakagami m beyond d2");
}

params::Table<BuildingParams> BuildingsTable() {
  using B = BuildingParams;
  return params::Table<B>()
      .Number("wall_loss_db", &B::wall_loss_db, 0.0, 100.0,
              "per wall crossed below the roof [dB] (Veins)")
      .Number("inside_loss_db_per_m", &B::inside_loss_db_per_m, 0.0, 100.0,
              "per metre of ray inside a building [dB/m] (Veins)")
      .Number("grid_cell_m", &B::grid_cell_m, 1.0, 1e4, "spatial index cell [m]");
}

params::Table<CullingParams> CullingTable() {
  using K = CullingParams;
  return params::Table<K>()
      .Flag("enabled", &K::enabled,
            "skip receivers that cannot hear a frame (same results, faster)")
      .Number("grid_cell_m", &K::grid_cell_m, 1.0, 1e5, "node grid cell [m]")
      .Number("shadowing_sigmas", &K::shadowing_sigmas, 0.0, 20.0,
              "culling margin in shadowing std")
      .Number("fading_margin_db", &K::fading_margin_db, 0.0, 100.0,
              "culling margin for Nakagami fading [dB]");
}

params::Table<JammerConfig> JammerTable() {
  using J = JammerConfig;
  return params::Table<J>()
      .Number("x_m", &J::x_m, -1e7, 1e7, "position east [m]")
      .Number("y_m", &J::y_m, -1e7, 1e7, "position north [m]")
      .Number("z_m", &J::z_m, -1e4, 1e5, "position up [m]")
      .Number("tx_power_dbm", &J::tx_power_dbm, -50.0, 60.0, "radiated noise power [dBm] (0 dBi)")
      .Number("duty_cycle", &J::duty_cycle, 0.001, 1.0, "fraction of each period it is on")
      .Duration("period_ms", &J::period_ns, TimeUnit::kMillis, 0.01, 1e7, "on/off period [ms]")
      .Duration("start_s", &J::start_ns, TimeUnit::kSeconds, 0.0, 1e7, "first switch-on [s]")
      .Duration("stop_s", &J::stop_ns, TimeUnit::kSeconds, 0.0, 1e9,
                "no switch-on at or after this [s]");
}

}  // namespace

const params::Table<ChannelConfig>& ChannelTable() {
  using C = ChannelConfig;
  static const auto table =
      params::Table<C>()
          .Choice("model", &C::model, ChannelModelNames(), "channel model: docs/netsim.md")
          .Section("ideal", &C::ideal, IdealTable(), "model ideal: every packet to every UAV")
          .Section("range", &C::range, RangeTable(), "model range: delivered within a distance")
          .Section("ardusim", &C::ardusim, ArdusimTable(),
                   "model ardusim_80211a: the thesis's loss polynomial")
          .Section("dcf", &C::dcf, DcfTable(), "model dcf_80211: PHY and MAC")
          .Section("propagation", &C::propagation, PropagationTable(),
                   "model dcf_80211: path loss, shadowing, fading")
          .Section("buildings", &C::buildings, BuildingsTable(),
                   "model dcf_80211: obstruction by world.buildings")
          .Section("culling", &C::culling, CullingTable(), "receiver culling")
          .Integer("threads", &C::threads, 0, 256,
                   "model dcf_80211: threads that evaluate a frame's receivers (0 = one per "
                   "hardware thread); results are the same whatever the count")
          .Sequence("jammers", &C::jammers, JammerTable(), "model dcf_80211: noise sources");
  return table;
}

}  // namespace swarmsim::netsim
