#include "swarmsim/heartbeat/heartbeat_agent.h"

#include <algorithm>
#include <cstring>

#include "swarmsim/agent/commands.h"
#include "swarmsim/uav_state_t.hpp"

namespace swarmsim::heartbeat {

namespace {

// Heartbeat layout: int32 sender id, int32 sequence number, zero padding.
std::vector<std::uint8_t> Encode(std::int32_t id, std::int32_t seq, int size) {
  std::vector<std::uint8_t> data(static_cast<std::size_t>(size), 0);
  std::memcpy(data.data(), &id, sizeof id);
  std::memcpy(data.data() + sizeof id, &seq, sizeof seq);
  return data;
}

}  // namespace

void HeartbeatAgent::Listen(const agent::Tick& tick, agent::Actions& act) {
  for (const agent::Received& rx : tick.received) {
    ++heard_[rx.src];
    ++received_;
    latency_sum_ns_ += rx.t_rx_ns - rx.t_tx_ns;
  }
  if (!heard_everyone_ && static_cast<int>(heard_.size()) == params_.uav_count - 1) {
    heard_everyone_ = true;
    act.Event(tick.t_begin_ns, "heard_everyone", {{"peers", heard_.size()}});
  }
}

void HeartbeatAgent::Step(const agent::Tick& tick, agent::Actions& act) {
  Listen(tick, act);
  const agent::OwnState& own = tick.own;
  switch (phase_) {
    case Phase::kGround:
      if (own.t_ns >= 0 && own.owned && own.mode == uav_state_t::MODE_HOLD) {
        phase_ = Phase::kClimbing;  // handed over in the air by an earlier phase
      } else if (own.t_ns >= 0 && own.owned) {
        uav_command_t takeoff = agent::SimpleCommand(uav_command_t::TAKEOFF);
        takeoff.altitude_m = params_.takeoff_altitude_m;
        act.Command(tick.t_begin_ns, agent::SimpleCommand(uav_command_t::ARM));
        act.Command(tick.t_begin_ns, takeoff);
        phase_ = Phase::kClimbing;
      }
      break;
    case Phase::kClimbing:
      if (own.mode == uav_state_t::MODE_HOLD) {
        phase_ = Phase::kBeating;
        // Spread the swarm over the period: UAVs that beat at the same instant would all
        // transmit at once on an idle medium and lose every frame (half duplex).
        next_beat_ns_ =
            tick.t_begin_ns + params_.period_ns * own.id / std::max(1, params_.uav_count);
        land_at_ns_ = tick.t_begin_ns + params_.hover_ns;
        act.Event(tick.t_begin_ns, "heartbeat_start", {{"altitude_m", own.position_m[2]}});
      }
      break;
    case Phase::kBeating:
      while (next_beat_ns_ < tick.t_end_ns && next_beat_ns_ < land_at_ns_) {
        act.Send(next_beat_ns_, Encode(own.id, sent_++, params_.payload_bytes));
        next_beat_ns_ += params_.period_ns;
      }
      if (tick.t_begin_ns >= land_at_ns_) {
        act.Command(tick.t_begin_ns, agent::SimpleCommand(uav_command_t::LAND));
        act.Event(tick.t_begin_ns, "land_sent", {{"heartbeats_sent", sent_}});
        phase_ = Phase::kLanding;
      }
      break;
    case Phase::kLanding:
      if (own.mode == uav_state_t::MODE_DISARMED) phase_ = Phase::kDone;
      break;
    case Phase::kDone:
      break;
  }
}

nlohmann::json HeartbeatAgent::Metrics() const {
  return {{"sent", sent_},
          {"received", received_},
          {"peers_heard", heard_.size()},
          {"mean_latency_ms",
           received_ > 0 ? NsToMillis(latency_sum_ns_) / static_cast<double>(received_) : 0.0}};
}

}  // namespace swarmsim::heartbeat
