// The quick-start module: every UAV takes off, broadcasts a heartbeat at a
// fixed period, counts the heartbeats of every other UAV, and lands.
#pragma once

#include <cstdint>
#include <map>

#include "swarmsim/agent/agent.h"

namespace swarmsim::heartbeat {

/// Parameters (scenario `modules[i].params` of module `heartbeat`).
struct HeartbeatParams {
  double takeoff_altitude_m = 20;  ///< climb to this altitude [m]
  std::int64_t period_ns = 200'000'000;  ///< broadcast period [ns]
  int payload_bytes = 64;          ///< heartbeat size [bytes], >= 16
  std::int64_t hover_ns = 30'000'000'000;  ///< time at altitude before landing [ns]
  int uav_count = 1;               ///< swarm size, for "heard everyone"
};

/// One UAV's heartbeat behaviour.
class HeartbeatAgent : public agent::Agent {
 public:
  explicit HeartbeatAgent(const HeartbeatParams& params) : params_(params) {}

  void Step(const agent::Tick& tick, agent::Actions& act) override;
  bool Done() const override { return phase_ == Phase::kDone; }
  /// {"sent", "received", "peers_heard", "mean_latency_ms"}.
  nlohmann::json Metrics() const override;

 private:
  enum class Phase { kGround, kClimbing, kBeating, kLanding, kDone };
  void Listen(const agent::Tick& tick, agent::Actions& act);

  HeartbeatParams params_;
  Phase phase_ = Phase::kGround;
  std::int64_t next_beat_ns_ = 0;
  std::int64_t land_at_ns_ = 0;
  std::int32_t sent_ = 0;
  std::int64_t received_ = 0;
  double latency_sum_ns_ = 0;
  bool heard_everyone_ = false;
  std::map<std::int32_t, std::int64_t> heard_;  // heartbeats by sender
};

}  // namespace swarmsim::heartbeat
