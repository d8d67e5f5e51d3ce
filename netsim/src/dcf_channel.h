// `dcf_80211`: a DcfMac over an OfdmPhy per radio, the medium between them
// (ns-3's YansWifiChannel) with its propagation-loss chain, and jammers.
//
// When a PHY radiates a frame the medium computes, for every receiver that can
// matter, the received power: the chain's position-only part (path loss,
// buildings) cached per sender until a position changes, then its random part
// (shadowing, fading) per frame. Signals >= the interference floor interfere at
// the receiver; those >= the sync threshold also get RxStart/RxEnd events (the
// receiver may lock on them); signals between the floor and the sync threshold
// count as lost_range at the receiver (heard as interference only).
//
// Culling: the link budget with the chain's culling margins gives the range
// beyond which no signal reaches the floor; a grid of the radios' positions
// returns the candidates within it, and those whose cached power + margin is
// below the floor are dropped (their building search may stop early). Without
// random models the margin is 0 and culling changes nothing; with them it changes
// a result only if a draw exceeds the margin.
//
// Bulk evaluation: a neighbour list's mean powers and a frame's random draws
// are computed for all its receivers at once, on `radio.threads` threads
// (worker_pool.h: a fixed cut into contiguous slices, each receiver's value
// written to its own place), then applied to the PHYs and the event queue in
// receiver order on the calling thread. Every value is computed by the same
// code whatever the thread, so results do not depend on the thread count. A
// frame's receiver events go to the event queue as one batch, sorted by arrival
// through the neighbour list's arrival order (EventQueue::ScheduleSorted).
#pragma once

#include <memory>
#include <vector>

#include "channel.h"
#include "dcf_mac.h"
#include "ofdm_phy.h"
#include "propagation_loss.h"
#include "swarmsim/core/grid_index.h"
#include "worker_pool.h"

namespace swarmsim::netsim {

// The dcf_80211 model.
class DcfChannel final : public Channel, public Medium {
 public:
  DcfChannel(const ChannelConfig& config, Kernel& kernel, Buildings buildings);
  DcfChannel(const DcfChannel&) = delete;
  DcfChannel& operator=(const DcfChannel&) = delete;

  void Enqueue(TimeNs t_ns, int node, std::uint32_t frame) override;
  void SetRadio(TimeNs t_ns, int node, bool on) override;
  void Handle(TimeNs t_ns, const Event& event) override;
  void PositionsChanged() override;
  // PSDU <= 4095 B.
  std::size_t MaxPayloadBytes() const override;
  double CullingRangeM() const override { return node_cull_range_m_; }
  double MeanRxPowerDbm(int sender, int receiver) const override;
  TimeNs OpenBusyNs(int node, TimeNs now_ns) const override;

  void Radiate(TimeNs t_ns, std::uint32_t frame) override;

 private:
  // A receiver in a sender's cached neighbour list.
  struct Neighbour {
    int node;           // receiver
    double mean_dbm;    // position-only received power
    TimeNs prop_ns;     // propagation delay
    double distance_m;  // 3-D
    double mean_mw;     // DbmToMw(mean_dbm)
    RxCounters* link;   // link statistics, looked up on first use
  };
  // A sender's neighbour list and the position epoch it was made at (0: none).
  struct Neighbours {
    std::uint64_t epoch = 0;
    std::vector<Neighbour> list;
    // Indices of `list` whose mean power + margin reaches the sync threshold,
    // by (prop_ns, index).
    std::vector<std::uint32_t> by_arrival;
  };
  // An event as the queue holds it.
  using QueuedEvent = EventQueue<Event>::Event;

  const Vec3& PositionOf(int node) const;
  double TxPowerDbm(int sender) const;
  double CullRangeOf(int sender) const;
  // Position-only received power [dBm]; exact when >= cutoff_dbm, otherwise some
  // value below it. `visits`: the building search's storage on this thread (or null).
  double MeanDbm(int sender, int receiver, double distance_m, double cutoff_dbm,
                 Buildings::Visits* visits = nullptr) const;
  // Received power of frame `f` from `sender` at every neighbour of `list`
  // after the random models, into rx_dbm_ (same order) [dBm].
  void DrawRxDbm(TimeNs t, const Frame& f, int sender, const std::vector<Neighbour>& list);
  Neighbours& NeighboursOf(int sender);
  void JammerOn(TimeNs t, int jammer);
  void IndexPositions();

  ChannelConfig config_;
  Kernel& kernel_;
  Buildings buildings_;
  std::unique_ptr<PropagationLoss> loss_;         // the whole chain
  const PropagationLoss* random_loss_ = nullptr;  // its first random model, or null
  OfdmPhyConfig phy_config_;
  DcfMacConfig mac_config_;
  std::vector<TimeNs> scratch_;  // the PHYs' working storage
  std::vector<OfdmPhy> phys_;    // per radio; never resized (the MACs point into it)
  std::vector<DcfMac> macs_;     // per radio; never resized (the PHYs point into it)
  std::vector<Vec3> jammer_positions_m_;
  std::vector<Neighbours> neighbours_;     // per sender: radios, then jammers
  GridIndex grid_;                         // the radios by position
  std::vector<Box2> points_;               // IndexPositions working storage
  std::vector<int> candidates_;            // NeighboursOf working storage
  std::vector<double> rx_dbm_;             // DrawRxDbm output, by neighbour
  std::vector<double> rx_mw_;              // Radiate: received power, by neighbour [mW]
  std::vector<std::uint32_t> sync_rank_;   // Radiate: k for the k-th receiver >= sync, by neighbour
  std::vector<QueuedEvent> starts_;        // Radiate: the kRxStart events by arrival
  std::vector<QueuedEvent> arrivals_;      // Radiate: every kRxStart/kRxEnd event by arrival
  WorkerPool pool_;                        // radio.threads threads
  std::vector<Buildings::Visits> visits_;  // per pool slice
  double sync_dbm_ = 0;                    // max(sensitivity, preamble detection)
  double floor_dbm_ = 0;                   // interference floor
  double margin_db_ = 0;                   // culling margin of the random models
  double node_cull_range_m_ = 0;
  std::vector<double> jammer_cull_range_m_;
};

}  // namespace swarmsim::netsim
