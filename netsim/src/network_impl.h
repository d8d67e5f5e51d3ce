// Private state of Network (the data half of the model/data split).
#pragma once

#include <deque>
#include <unordered_map>
#include <vector>

#include "node_grid.h"
#include "swarmsim/netsim/event_queue.h"
#include "swarmsim/netsim/network.h"
#include "swarmsim/netsim/phy.h"
#include "swarmsim/netsim/random.h"

namespace swarmsim::netsim {

// What an event does.
enum class EventKind : std::uint8_t {
  kSetPositions,   // apply pending_positions_.front()
  kTransmit,       // enqueue frame `frame` at `node`
  kRadioOn,        // switch node's radio on
  kRadioOff,       // switch node's radio off
  kAccess,         // DCF: backoff / IFS of `node` complete
  kTxEnd,          // DCF: `node` finished sending `frame`
  kRxStart,        // DCF: strong signal `frame` reaches `node` with `power_mw`
  kRxEnd,          // DCF: strong signal `frame` ends at `node`
  kJammerOn,       // DCF: jammer `node` (index >= node count) switches on
  kSimpleDeliver,  // ideal/range: deliver `frame` to its receivers
  kArdusimTry,     // ardusim: `node` tries to start its head frame
  kArdusimEnd,     // ardusim: `frame` ends, decide at every receiver
};

// Payload of one kernel event.
struct EventData {
  EventKind kind;
  std::int32_t node = 0;
  std::uint32_t frame = 0;  // slot in Impl::frames_
  double power_mw = 0;
  RxCounters* link = nullptr;  // kRxStart/kRxEnd: statistics of the link
};

// One frame (or jammer burst) on the air or queued.
struct Frame {
  std::uint64_t uid = 0;  // unique over the run, from 1
  int sender = 0;         // node index; >= node count for a jammer
  std::uint64_t seq = 0;  // sender's sequence number
  Payload payload;        // bytes (null for a jammer)
  bool jammer = false;
  TimeNs enqueue_ns = 0, head_ns = 0, tx_start_ns = 0, duration_ns = 0;
  int refs = 0;                                   // pending events and queue entries holding it
  std::vector<std::pair<int, double>> receivers;  // ideal/range/ardusim: (node, distance)
  std::vector<char> rx_overflow;                  // ardusim: receiver buffer overflowed
};

// A signal present (or about to be) at a receiver.
struct Signal {
  std::uint64_t uid;        // frame uid
  TimeNs start_ns, end_ns;  // at this receiver
  double power_mw;
};

// A receiver in a sender's cached neighbour list.
struct Neighbour {
  int node;
  double mean_dbm;  // tx power + gains - path loss - buildings
  TimeNs prop_ns;   // propagation delay
  double distance_m;
  double mean_mw;    // DbmToMw(mean_dbm)
  RxCounters* link;  // links_ entry, looked up on first use
};

// Mutable state of one radio.
struct NodeState {
  Vec3 pos;
  bool radio_on = true;
  // MAC
  std::deque<std::uint32_t> queue;  // frames waiting, head first
  int backoff = -1;                 // remaining slots; -1: no backoff running
  bool draw_on_busy = false;        // draw a backoff if busy before the IFS ends
  EventHandle access;               // pending kAccess
  bool transmitting = false;
  std::uint32_t tx_frame = 0;
  TimeNs last_tx_end_ns = -1;  // ardusim half duplex
  TimeNs last_tx_start_ns = -1;
  Rng backoff_rng{0};
  std::uint64_t next_seq = 0;
  // PHY
  std::vector<Signal> signals;   // every signal >= floor, for SINR
  std::vector<Signal> strong;    // strong signals present now, for CCA energy
  std::uint64_t synced_uid = 0;  // frame being received, 0 = none
  std::uint32_t synced_frame = 0;
  TimeNs synced_start_ns = 0, synced_end_ns = 0;
  double synced_power_mw = 0;
  RxCounters* synced_link = nullptr;  // link statistics of the synced frame
  bool busy = false;                  // CCA busy
  TimeNs busy_since_ns = 0;
  TimeNs idle_since_ns = -kSecondNs;  // medium idle since
  TimeNs ifs_ns = 0;                  // IFS of the current idle period
  bool use_eifs = false;              // last synced frame had errors
  std::int64_t rx_buffer_bytes = 0;   // ardusim
  // Caches
  std::uint64_t cache_epoch = 0;  // position epoch of `neighbours`; 0 = none
  std::vector<Neighbour> neighbours;
  NodeStats stats;
};

struct Network::Impl {
  Impl(const ChannelConfig& config, int node_count, std::uint64_t seed, Buildings buildings);

  // Kernel
  void Run(TimeNs t_end_ns, std::vector<Delivery>& out);
  void Dispatch(TimeNs t, const EventData& e, std::vector<Delivery>& out);
  std::uint32_t NewFrame();
  void Release(std::uint32_t slot);
  RxCounters& Link(int sender, int receiver);
  void CountLost(int sender, int receiver, std::uint64_t RxCounters::*field);
  void CountLost(RxCounters* link, int receiver, std::uint64_t RxCounters::*field);
  void Deliver(TimeNs t_rx, int receiver, const Frame& f, TimeNs prop_ns, double rx_dbm,
               double sinr_db, std::vector<Delivery>& out, RxCounters* link = nullptr);
  void ApplyPositions(const std::vector<Vec3>& positions);
  std::vector<Neighbour>& NeighboursOf(int sender);
  double CullRangeOf(int sender) const;
  std::size_t MaxPayloadBytes() const;  // per model, see Network::Transmit
  // Deterministic received power, dBm; exact when >= min_dbm, otherwise
  // some value < min_dbm (the building search stops early).
  double MeanDbm(int sender, int receiver, double distance_m, double min_dbm = -INFINITY) const;

  // dcf_80211 (dcf.cc)
  void DcfEnqueue(TimeNs t, int n, std::uint32_t slot);
  void DcfStartAccess(TimeNs t, int n);
  void DcfScheduleAccess(TimeNs t, int n);
  void DcfOnBusy(TimeNs t, int n);
  void DcfOnIdle(TimeNs t, int n);
  void DcfAccess(TimeNs t, int n);
  void DcfStartTx(TimeNs t, int n, std::uint32_t slot);
  void DcfRadiate(TimeNs t, std::uint32_t slot);
  void DcfTxEnd(TimeNs t, int n, std::uint32_t slot);
  void DcfRxStart(TimeNs t, int r, std::uint32_t slot, double power_mw, RxCounters* link);
  void DcfRxEnd(TimeNs t, int r, std::uint32_t slot, std::vector<Delivery>& out);
  void DcfJammerOn(TimeNs t, int jammer_node);
  void DcfRadioOff(TimeNs t, int n);
  void DcfRadioOn(TimeNs t, int n);
  void UpdateCca(TimeNs t, int n);
  void PruneSignals(TimeNs t, NodeState& node);
  int DrawBackoff(int n);

  // ideal, range, ardusim_80211a (simple_models.cc)
  void SimpleTransmit(TimeNs t, int n, std::uint32_t slot);
  void SimpleDeliver(TimeNs t, std::uint32_t slot, std::vector<Delivery>& out);
  void ArdusimEnqueue(TimeNs t, int n, std::uint32_t slot);
  void ArdusimTry(TimeNs t, int n);
  void ArdusimEnd(TimeNs t, std::uint32_t slot, std::vector<Delivery>& out);

  ChannelConfig config_;
  int node_count_;
  std::uint64_t seed_;
  Buildings buildings_;
  EventQueue<EventData> queue_;
  std::uint64_t events_run_ = 0;
  std::vector<NodeState> nodes_;  // node_count_ radios, then one per jammer
  std::vector<Frame> frames_;
  std::vector<std::uint32_t> free_frames_;
  std::uint64_t next_frame_uid_ = 1;
  std::deque<std::vector<Vec3>> pending_positions_;
  std::uint64_t position_epoch_ = 1;
  NodeGrid grid_;
  std::vector<Vec3> radio_positions_;  // positions of the node_count_ radios
  std::unordered_map<std::uint64_t, RxCounters> links_;
  // Direct sender x receiver table of links_ entries (node_count_ <= kDenseLinkNodes).
  static constexpr int kDenseLinkNodes = 2048;
  std::vector<std::vector<RxCounters*>> dense_links_;
  std::vector<std::uint32_t> active_tx_;  // ardusim: frames on the air
  std::vector<TimeNs> scratch_bounds_;    // DcfRxEnd chunk boundaries

  // Derived constants
  PhyStandard standard_ = PhyStandard::k80211a;
  PhyTiming timing_{};
  OfdmMode mode_{};
  OfdmMode basic_mode_{};
  TimeNs aifs_ns_ = 0, eifs_ns_ = 0;
  int cw_min_ = 15;
  double noise_mw_ = 0;
  double cca_mw_ = 0;
  double sync_dbm_ = 0;  // max(sensitivity, preamble detection)
  double floor_dbm_ = 0;
  double margin_db_ = 0;  // culling margin for shadowing and fading
  double node_cull_range_m_ = 0;
  std::vector<double> jammer_cull_range_m_;
};

}  // namespace swarmsim::netsim
