// The 802.11a/p OFDM PHY of one radio (ns-3's YansWifiPhy with the NIST error
// model and the preamble-detection and CCA thresholds):
//
// - it locks on a frame whose power is >= the sync threshold when it is idle
//   (radio on, not transmitting, not locked on another), optionally switching
//   to a frame >= capture_threshold_db stronger within capture_window_ns;
// - at the frame's end it evaluates the SINR on every interval between changes
//   of the interference set (every other signal >= the floor overlapping it) and
//   decides with one uniform draw per (frame, receiver) against the product of
//   the chunks' success rates: the SIGNAL field at the basic mode, the data at
//   the frame's mode (error_model.h). Stream (seed, netsim, packet error,
//   entity = frame uid, counter = receiver);
// - CCA is busy while it transmits, while it is locked on a frame, or while the
//   summed power of the signals >= the sync threshold present is >= cca_energy;
// - half duplex: transmitting abandons a reception.
#pragma once

#include <cstdint>
#include <vector>

#include "kernel.h"
#include "phy_listener.h"
#include "swarmsim/netsim/phy.h"

namespace swarmsim::netsim {

// The constants every PHY of a run shares (from DcfParams).
struct OfdmPhyConfig {
  PhyStandard standard = PhyStandard::k80211a;  // 802.11a or p
  PhyTiming timing{};                           // of the standard
  OfdmMode mode{};                              // data rate of every frame
  OfdmMode basic_mode{};                        // rate of the SIGNAL field
  int mac_overhead_bytes = 36;                  // added to the payload for the PSDU
  double noise_mw = 0;                          // thermal noise + noise figure [mW]
  double cca_mw = 0;                            // CCA energy threshold [mW]
  bool capture = false;                         // frame capture on
  double capture_threshold_db = 5.0;            // ... by a frame this much stronger
  TimeNs capture_window_ns = 16'000;            // ... arriving within this of the first
};

// A signal present (or about to be) at a receiver.
struct Signal {
  std::uint64_t uid;  // frame uid
  TimeNs start_ns;    // first arrival at this receiver
  TimeNs end_ns;      // end at this receiver
  double power_mw;    // received power
};

// One radio's PHY.
class OfdmPhy {
 public:
  // The PHY of radio `node`; `config`, `kernel`, `medium` and `scratch` (shared
  // working storage) must outlive it.
  OfdmPhy(int node, const OfdmPhyConfig& config, Kernel& kernel, Medium& medium,
          std::vector<TimeNs>& scratch)
      : node_(node), config_(config), kernel_(kernel), medium_(medium), scratch_(scratch) {}

  // The MAC that listens (not null; set once, before the first event).
  void SetListener(PhyListener* listener) { listener_ = listener; }

  // MAC -> PHY: puts `frame` on the air at t_ns (the MAC's queue reference stays
  // the MAC's); the PHY ends it with a kTxEnd event.
  void StartTx(TimeNs t_ns, std::uint32_t frame);

  // The medium: a signal that reaches this radio (>= the interference floor).
  void AddSignal(TimeNs t_ns, const Signal& signal);
  // Events: a signal >= the sync threshold starts / ends here; the frame's own
  // transmission ends.
  void RxStart(TimeNs t_ns, std::uint32_t frame, double power_mw, RxCounters* link);
  void RxEnd(TimeNs t_ns, std::uint32_t frame);
  void TxEnd(TimeNs t_ns, std::uint32_t frame);
  // Switches the radio off: a reception in progress is lost (radio_off).
  void TurnOff(TimeNs t_ns);
  // Switches the radio on.
  void TurnOn(TimeNs t_ns);

  // True when CCA reports the medium busy.
  bool Busy() const { return busy_; }
  // True while the PHY transmits.
  bool Transmitting() const { return transmitting_; }
  // True when the radio is on.
  bool RadioOn() const { return radio_on_; }
  // Busy time since the medium last turned busy, up to now_ns (0 when idle) [ns].
  TimeNs OpenBusyNs(TimeNs now_ns) const { return busy_ ? now_ns - busy_since_ns_ : 0; }

 private:
  void UpdateCca(TimeNs t);
  void PruneSignals(TimeNs t);

  int node_;
  const OfdmPhyConfig& config_;
  Kernel& kernel_;
  Medium& medium_;
  std::vector<TimeNs>& scratch_;  // chunk boundaries of RxEnd
  PhyListener* listener_ = nullptr;
  bool radio_on_ = true;
  bool transmitting_ = false;
  std::vector<Signal> signals_;   // every signal >= the floor, for SINR
  std::vector<Signal> strong_;    // signals >= the sync threshold present now, for CCA
  std::uint64_t synced_uid_ = 0;  // frame being received, 0 = none
  TimeNs synced_start_ns_ = 0, synced_end_ns_ = 0;
  double synced_power_mw_ = 0;
  RxCounters* synced_link_ = nullptr;  // link statistics of the synced frame
  bool busy_ = false;                  // CCA
  TimeNs busy_since_ns_ = 0;
};

}  // namespace swarmsim::netsim
