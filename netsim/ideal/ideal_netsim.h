// The `ideal` channel as a participant: every packet reaches every other UAV
// after a fixed latency. It stands in for the 802.11 netsim of issue 4 until
// that lands, with the same bus contract.
//
// Subscribes: RADIO_TX. Publishes: RADIO_RX, EVENTS (none yet). Writes radio.csv at the end.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "swarmsim/cosim/participant.h"
#include "swarmsim/radio_reception_t.hpp"

namespace swarmsim::netsim {

/// Every packet to every other UAV after `latency_ns`.
class IdealNetsim : public cosim::Model {
 public:
  /// `radio_csv` is the file written after the final window.
  IdealNetsim(int uav_count, std::int64_t latency_ns, std::string radio_csv);

  std::vector<std::string> Subscriptions() const override;
  void Step(const cosim::Window& window, const cosim::Inputs& inputs, cosim::Outbox& out) override;
  /// {"model", "packets_sent", "receptions"}.
  nlohmann::json Metrics() const override;

 private:
  struct LinkStats {
    std::int64_t sent = 0;
    std::int64_t delivered = 0;
    double delay_sum_ns = 0;
  };
  void WriteRadioCsv() const;

  int uav_count_;
  std::int64_t latency_ns_;
  std::string radio_csv_;
  std::vector<radio_reception_t> in_flight_;  // ordered by (t_rx_ns, dst, src) when published
  std::map<std::pair<std::int32_t, std::int32_t>, LinkStats> links_;  // (src, dst)
  std::int64_t packets_sent_ = 0;
  std::int64_t receptions_ = 0;
};

}  // namespace swarmsim::netsim
