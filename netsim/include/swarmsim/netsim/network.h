// swarmsim::netsim::Network — the radio channel the swarmsim-netsim process
// drives. Pure C++, no LCM: the process wrapper subscribes to the swarm
// state and radio transmissions, calls the methods below in timestamp
// order, and publishes the returned deliveries.
//
// Time: every method takes an exact simulation time t_ns that must be >= the
// clock (the time of the last AdvanceTo). Inputs at t_ns take effect after
// the events already scheduled for t_ns. AdvanceTo(t_end) runs every event
// with time < t_end and sets the clock to t_end; a co-simulation window
// [t_k, t_k + dt) is therefore: SetPositions(t_k, ...), Transmit(t, ...) for
// each transmission in the window, AdvanceTo(t_k + dt).
//
// Positions are held constant between SetPositions calls (a frame uses the
// positions current at its start; propagation delay from that distance).
//
// Determinism: same config, node count, seed and call sequence give a
// bit-identical delivery list and statistics (docs/netsim.md).
// Not thread-safe: one thread drives a Network. Errors in arguments throw
// std::invalid_argument naming the method and what is allowed.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "swarmsim/core/time.h"
#include "swarmsim/core/vec.h"
#include "swarmsim/netsim/buildings.h"
#include "swarmsim/netsim/config.h"
#include "swarmsim/netsim/statistics.h"

namespace swarmsim::netsim {

// A frame payload, shared by every receiver of one transmission.
using Payload = std::shared_ptr<const std::vector<std::uint8_t>>;

// One frame received by one node.
struct Delivery {
  int receiver = 0;         // node index
  int sender = 0;           // node index
  TimeNs t_rx_ns = 0;       // end of the frame's reception at the receiver
  std::uint64_t seq = 0;    // the sender's Transmit() count before this one (from 0; a
                            // dropped frame also uses a number, so gaps mean drops)
  Payload payload;          // the bytes given to Transmit(), never null
  double rx_power_dbm = 0;  // received power (NaN for ideal/range)
  double sinr_db = 0;       // minimum SINR over the frame (NaN for ideal/range/ardusim)
  // The payload bytes.
  std::span<const std::uint8_t> Bytes() const { return *payload; }
};

// The channel simulation of `node_count` radios.
class Network {
 public:
  // Validates `config` (throws std::invalid_argument) and starts at t = 0
  // with every node at the origin and every radio on. `buildings` may be
  // empty; it is only used by dcf_80211.
  Network(const ChannelConfig& config, int node_count, std::uint64_t seed,
          Buildings buildings = {});
  ~Network();
  Network(const Network&) = delete;
  Network& operator=(const Network&) = delete;

  // Sets every node's position (local ENU metres) from t_ns on;
  // positions.size() must equal NodeCount(); every coordinate finite.
  void SetPositions(TimeNs t_ns, std::span<const Vec3> positions_enu_m);

  // Broadcasts `payload` from `node` at t_ns; returns the sequence number
  // the delivery will carry. A full queue or radio off is counted, not thrown;
  // a payload above the model's maximum throws (dcf_80211: PSDU <= 4095 B,
  // i.e. 4059 B with the default overhead; ardusim_80211a: 1472 B;
  // ideal/range: 65 507 B).
  std::uint64_t Transmit(TimeNs t_ns, int node, std::vector<std::uint8_t> payload);

  // Switches `node`'s radio off or on at t_ns. Off: the queue is flushed
  // (counted as tx_radio_off), a reception in progress is lost, a
  // transmission in progress finishes.
  void SetRadioEnabled(TimeNs t_ns, int node, bool enabled);

  // Runs every event with time < t_end_ns; returns the deliveries whose
  // reception ended in that span, ordered by (t_rx_ns, receiver, sender, seq).
  std::vector<Delivery> AdvanceTo(TimeNs t_end_ns);
  // Same, appending to `out` (sorted among themselves).
  void AdvanceTo(TimeNs t_end_ns, std::vector<Delivery>& out);

  // Statistics up to the clock.
  Statistics GetStatistics() const;

  // The clock, ns.
  TimeNs Now() const;
  // Number of radios.
  int NodeCount() const;
  // Events run so far (for benchmarks).
  std::uint64_t EventCount() const;
  // Maximum distance at which a frame can still matter, m (culling radius;
  // +inf for ideal).
  double CullingRangeM() const;
  // Deterministic received power from `sender` to `receiver` at the current
  // positions (path loss, gains and buildings; no shadowing or fading), dBm.
  double MeanRxPowerDbm(int sender, int receiver) const;

  struct Impl;  // private

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace swarmsim::netsim
