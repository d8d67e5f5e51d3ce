// The radio channel as a co-simulation participant. It runs one window behind
// the others: in step k it takes the transmissions of window k-1 (with their
// exact times) and the swarm state at the start of that window, runs the
// discrete-event channel through the window, and publishes the receptions
// that ended in it. radio.csv is written after the final window.
//
// Subscribes: RADIO_TX, SWARM_STATE, FAULTS. Publishes: RADIO_RX, EVENTS.
#pragma once

#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "swarmsim/cosim/participant.h"
#include "swarmsim/netsim/network.h"
#include "swarmsim/radio_rx_batch_t.hpp"
#include "swarmsim/swarm_state_t.hpp"

namespace swarmsim::netsim {

/// A radio on/off switch at an exact time.
struct RadioSwitch {
  std::int64_t t_ns;  ///< when [ns]
  int uav;            ///< which radio
  bool on;            ///< on (true) or off
};

/// One Network driven by the lockstep.
class NetsimParticipant : public cosim::Model {
 public:
  /// `network` is owned and runs channel model `model_name`; `switches` are the scenario's
  /// radio faults; radio.csv goes to `radio_csv`.
  NetsimParticipant(std::unique_ptr<Network> network, std::string model_name,
                    std::vector<RadioSwitch> switches, std::string radio_csv);

  std::vector<std::string> Subscriptions() const override;
  void Step(const cosim::Window& window, const cosim::Inputs& inputs, cosim::Outbox& out) override;
  /// Totals of radio.csv: sent, delivered, lost by cause, delivery ratio, mean delays.
  nlohmann::json Metrics() const override;

 private:
  struct Pending {  // a transmission or a radio switch, in time order
    std::int64_t t_ns;
    int order;  // switches (0) before transmissions (1) at the same time
    int uav;
    std::int64_t index;  // arrival order among inputs, for a stable order
    std::vector<std::uint8_t> payload;
    bool on = true;
  };
  void Run(std::int64_t t_begin_ns, std::int64_t t_end_ns, std::vector<Pending> pending,
           cosim::Outbox& out, std::int64_t publish_ns);

  std::unique_ptr<Network> network_;
  std::string model_name_;
  std::vector<RadioSwitch> switches_;  // not yet applied, by time
  std::string radio_csv_;
  std::optional<std::vector<Vec3>> positions_;  // swarm truth at the start of the next window
  std::vector<std::deque<std::pair<std::uint64_t, std::int64_t>>> sent_at_;  // per UAV: (seq, t_tx)
  // Kept between steps so that decoding and publishing reuse their storage.
  swarm_state_t state_;
  std::vector<Delivery> deliveries_;
  radio_rx_batch_t rx_batch_;
};

}  // namespace swarmsim::netsim
