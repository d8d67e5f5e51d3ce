// The quick-start module: every UAV takes off, broadcasts a heartbeat at a
// fixed period, counts the heartbeats of every other UAV, and lands.
#pragma once

#include <cstdint>
#include <map>

#include "swarmsim/agent/agent.h"
#include "swarmsim/heartbeat/heartbeat_params.h"

namespace swarmsim::heartbeat {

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
  TimeNs next_beat_ns_ = 0;
  TimeNs land_at_ns_ = 0;
  std::int32_t sent_ = 0;
  std::int64_t received_ = 0;
  TimeNs latency_sum_ns_ = 0;  // summed reception latency [ns]
  bool heard_everyone_ = false;
  std::map<std::int32_t, std::int64_t> heard_;  // heartbeats by sender
};

}  // namespace swarmsim::heartbeat
