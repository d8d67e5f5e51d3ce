// How the OFDM PHY and the DCF MAC of one radio talk (ns-3's WifiPhyListener,
// the PHY's receive callbacks and its Send): the PHY tells its listener when
// the medium turns busy or idle (CCA), when it locks on a frame and when that
// frame ends (decoded or not), when its own transmission ends and when the radio
// is switched; the MAC asks the PHY to transmit (OfdmPhy::StartTx). The PHY puts
// its frames on the Medium, which carries them to the other PHYs.
#pragma once

#include <cstdint>

#include "swarmsim/netsim/statistics.h"

namespace swarmsim::netsim {

// A frame the PHY decoded.
struct Reception {
  std::uint32_t frame = 0;     // slot in the FramePool
  TimeNs prop_ns = 0;          // propagation delay from the sender
  double rx_power_dbm = 0;     // received power
  double min_sinr_db = 0;      // minimum SINR over the frame
  RxCounters* link = nullptr;  // statistics of the link, not null
};

// What a PHY reports to the MAC above it. Every call happens at the time t_ns
// of the event that caused it.
class PhyListener {
 public:
  // The medium turned busy (own transmission, a locked frame, or energy >= CCA).
  virtual void NotifyCcaBusy(TimeNs t_ns) = 0;
  // The medium turned idle.
  virtual void NotifyCcaIdle(TimeNs t_ns) = 0;
  // The PHY locked on a frame of `duration_ns`.
  virtual void NotifyRxStart(TimeNs t_ns, TimeNs duration_ns) = 0;
  // The locked frame ended and was decoded (before the CCA update it causes).
  virtual void NotifyRxEndOk(TimeNs t_ns, const Reception& reception) = 0;
  // The locked frame ended with errors (before the CCA update it causes).
  virtual void NotifyRxEndError(TimeNs t_ns) = 0;
  // The PHY's own transmission ended (before the CCA update it causes).
  virtual void NotifyTxEnd(TimeNs t_ns) = 0;
  // The radio was switched off (before a reception in progress is dropped).
  virtual void NotifyOff(TimeNs t_ns) = 0;
  // The radio was switched on.
  virtual void NotifyOn(TimeNs t_ns) = 0;

 protected:
  ~PhyListener() = default;
};

// Where a PHY puts its frames: the channel that carries them to the other PHYs
// (ns-3's YansWifiChannel::Send).
class Medium {
 public:
  // Puts frame `frame` (its sender, start and duration set) on the air at t_ns.
  virtual void Radiate(TimeNs t_ns, std::uint32_t frame) = 0;

 protected:
  ~Medium() = default;
};

}  // namespace swarmsim::netsim
