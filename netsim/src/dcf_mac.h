// The 802.11 DCF of one radio for broadcast frames (ns-3's ChannelAccessManager
// with one Txop): a frame arriving at an empty MAC on an idle medium goes once
// the medium has been idle for the IFS; if the medium is busy on arrival or
// turns busy first, a backoff is drawn uniformly in [0, CWmin]. The backoff
// counts down one slot per idle slot after the IFS, freezes while the medium is
// busy (whole elapsed slots are kept) and resumes after the next IFS: AIFS, or
// EIFS after a frame received with errors. Every transmission is followed by a
// post-transmission backoff. No ACK, no retry, CW stays CWmin. Backoff draws
// come from the stream (seed, netsim, backoff, entity = node).
#pragma once

#include <deque>

#include "kernel.h"
#include "ofdm_phy.h"
#include "phy_listener.h"
#include "swarmsim/core/random.h"

namespace swarmsim::netsim {

// The constants every MAC of a run shares (from DcfParams and the PHY timing).
struct DcfMacConfig {
  TimeNs slot_ns = 9'000;   // aSlotTime
  TimeNs aifs_ns = 34'000;  // SIFS + aifsn slots
  TimeNs eifs_ns = 94'000;  // EIFS with the same AIFS
  int cw_min = 15;          // contention window
  int queue_packets = 500;  // transmit queue limit
};

// One radio's MAC, listening to its PHY.
class DcfMac final : public PhyListener {
 public:
  // The MAC of radio `node` above `phy`; `config`, `kernel` and `phy` must outlive it.
  DcfMac(int node, const DcfMacConfig& config, Kernel& kernel, OfdmPhy& phy);

  // Frame `frame` (one reference, now the MAC's) arrives from above at t_ns:
  // queued, or dropped (radio off, queue full) and counted.
  void Enqueue(TimeNs t_ns, std::uint32_t frame);
  // The kAccess event: the IFS and backoff are over; sends the head frame.
  void Access(TimeNs t_ns);

  void NotifyCcaBusy(TimeNs t_ns) override;
  void NotifyCcaIdle(TimeNs t_ns) override;
  // Broadcast needs nothing at the start of a reception (CCA covers the deferral).
  void NotifyRxStart(TimeNs, TimeNs) override {}
  void NotifyRxEndOk(TimeNs t_ns, const Reception& reception) override;
  void NotifyRxEndError(TimeNs t_ns) override;
  void NotifyTxEnd(TimeNs t_ns) override;
  void NotifyOff(TimeNs t_ns) override;
  void NotifyOn(TimeNs t_ns) override;

 private:
  int DrawBackoff();
  void StartAccess(TimeNs t);
  void ScheduleAccess(TimeNs t);

  int node_;
  const DcfMacConfig& config_;
  Kernel& kernel_;
  OfdmPhy& phy_;
  RandomStream backoff_rng_;         // stream (backoff, node)
  std::deque<std::uint32_t> queue_;  // frames waiting, head first
  std::uint32_t in_flight_ = 0;      // frame the PHY is sending
  int backoff_ = -1;                 // remaining slots; -1: no backoff running
  bool draw_on_busy_ = false;        // draw a backoff if busy before the IFS ends
  EventHandle access_;               // pending kAccess
  TimeNs idle_since_ns_ = -kNsPerS;  // medium idle since
  TimeNs ifs_ns_ = 0;                // IFS of the current idle period
  bool use_eifs_ = false;            // the last locked frame had errors
};

}  // namespace swarmsim::netsim
