#include "swarmsim/agent/agent_host.h"

#include <algorithm>
#include <stdexcept>

#include "swarmsim/camera_control_t.hpp"
#include "swarmsim/interface/channels.h"
#include "swarmsim/phase_t.hpp"
#include "swarmsim/radio_rx_batch_t.hpp"
#include "swarmsim/radio_tx_batch_t.hpp"
#include "swarmsim/sim_event_batch_t.hpp"
#include "swarmsim/swarm_command_t.hpp"
#include "swarmsim/swarm_state_t.hpp"
#include "swarmsim/uav_command_batch_t.hpp"

namespace swarmsim::agent {

void Actions::Send(TimeNs t_ns, std::vector<std::uint8_t> data, std::int32_t dst) {
  packets_.push_back({t_ns, dst, std::move(data)});
}

void Actions::Command(TimeNs t_ns, uav_command_t command) {
  command.t_ns = t_ns;
  commands_.push_back(std::move(command));
}

void Actions::Event(TimeNs t_ns, std::string kind, nlohmann::json detail) {
  events_.push_back({t_ns, std::move(kind), std::move(detail)});
}

void Actions::Hand(TimeNs t_ns, HandOver hand_over) {
  hand_overs_.emplace_back(t_ns, std::move(hand_over));
}

void Actions::Camera(TimeNs t_ns, bool on) { camera_switches_.emplace_back(t_ns, on); }

void Actions::SendCommand(TimeNs t_ns, std::string module, std::string command,
                          nlohmann::json params) {
  sent_commands_.push_back({t_ns, std::move(module), std::move(command), std::move(params)});
}

AgentHost::AgentHost(std::string module, std::vector<std::unique_ptr<Agent>> agents, bool camera,
                     std::vector<std::string> bus_commands)
    : module_(std::move(module)),
      agents_(std::move(agents)),
      own_(agents_.size()),
      camera_(camera),
      received_(agents_.size()),
      handed_(agents_.size()),
      frames_(agents_.size()),
      bus_commands_(std::move(bus_commands)) {
  for (std::size_t i = 0; i < own_.size(); ++i) own_[i].id = static_cast<std::int32_t>(i);
}

std::vector<std::string> AgentHost::Subscriptions() const {
  std::vector<std::string> channels = {
      std::string(channels::kSwarmState), std::string(channels::kRadioRx),
      std::string(channels::kPhase), std::string(channels::kSwarmCommand)};
  if (camera_) channels.emplace_back(channels::kCamera);
  return channels;
}

void AgentHost::Step(const cosim::Window& window, const cosim::Inputs& inputs, cosim::Outbox& out) {
  // Only the estimate crosses into the agents' view.
  for (const cosim::Message& m : inputs.On(std::string(channels::kSwarmState))) {
    m.DecodeInto(&state_);
    const swarm_state_t& state = state_;
    for (const uav_state_t& uav : state.uavs) {
      if (uav.id < 0 || static_cast<std::size_t>(uav.id) >= own_.size()) continue;
      OwnState& own = own_[static_cast<std::size_t>(uav.id)];
      own.t_ns = state.header.t_ns;
      own.position_m = ToVec3(uav.estimate.position_m);
      own.velocity_mps = ToVec3(uav.estimate.velocity_mps);
      const double* q = uav.estimate.attitude_wxyz;
      own.attitude = Quat(q[0], q[1], q[2], q[3]);
      own.baro_altitude_m = uav.baro_altitude_m;
      own.battery_soc = uav.battery_soc;
      own.mode = uav.mode;
      own.gnss_valid = uav.gnss_valid;
      own.owned = uav.owner == module_;
    }
  }
  for (auto& inbox : received_) inbox.clear();
  for (auto& hand_overs : handed_) hand_overs.clear();
  for (auto& uav_frames : frames_) uav_frames.clear();
  const std::vector<cosim::Message>& rx_messages = inputs.On(std::string(channels::kRadioRx));
  if (rx_batches_.size() < rx_messages.size()) rx_batches_.resize(rx_messages.size());
  for (std::size_t k = 0; k < rx_messages.size(); ++k) {
    rx_messages[k].DecodeInto(&rx_batches_[k]);
    for (const radio_reception_t& rx : rx_batches_[k].receptions) {
      if (rx.dst < 0 || static_cast<std::size_t>(rx.dst) >= agents_.size()) continue;
      received_[static_cast<std::size_t>(rx.dst)].push_back(
          {rx.src, rx.t_tx_ns, rx.t_rx_ns, rx.data});
    }
  }

  for (const cosim::Message& m : inputs.On(std::string(channels::kPhase))) {
    phase_t phase = m.Decode<phase_t>();
    if (phase.to_module != module_ || phase.uav < 0 ||
        static_cast<std::size_t>(phase.uav) >= agents_.size())
      continue;
    HandOver h{phase.to_module, ToVec3(phase.slot_m), phase.master_candidates,
               nlohmann::json::parse(phase.detail, nullptr, false)};
    handed_[static_cast<std::size_t>(phase.uav)].push_back(std::move(h));
  }

  for (const cosim::Message& m : inputs.On(std::string(channels::kCamera))) {
    camera_frame_t frame = m.Decode<camera_frame_t>();
    if (frame.uav < 0 || static_cast<std::size_t>(frame.uav) >= agents_.size()) continue;
    frames_[static_cast<std::size_t>(frame.uav)].push_back(std::move(frame));
  }

  radio_tx_batch_t tx;
  uav_command_batch_t commands;
  sim_event_batch_t events;
  events.source = module_;

  // Bus commands: the same for every agent, in input order (time, sender).
  std::vector<BusCommand> bus_commands;
  for (const cosim::Message& m : inputs.On(std::string(channels::kSwarmCommand))) {
    swarm_command_t c = m.Decode<swarm_command_t>();
    if (c.module != module_) continue;
    nlohmann::json params = nlohmann::json::parse(c.params, nullptr, false);
    const bool known =
        std::find(bus_commands_.begin(), bus_commands_.end(), c.command) != bus_commands_.end();
    if (!known || !params.is_object()) {
      events.events.push_back(sim_event_t{
          window.t_begin_ns, -1, "command_rejected",
          nlohmann::json{
              {"command", c.command},
              {"sent_s", NsToSeconds(c.header.t_ns)},
              {"reason", !known ? "module '" + module_ + "' takes no command '" + c.command + "'"
                                : std::string("params is not a JSON object")},
              {"allowed", bus_commands_}}
              .dump()});
      continue;
    }
    events.events.push_back(sim_event_t{
        window.t_begin_ns, -1, "command_received",
        nlohmann::json{
            {"command", c.command}, {"sent_s", NsToSeconds(c.header.t_ns)}, {"params", params}}
            .dump()});
    bus_commands.push_back({c.header.t_ns, std::move(c.command), std::move(params)});
  }
  for (std::size_t i = 0; i < agents_.size(); ++i) {
    auto& inbox = received_[i];
    std::stable_sort(inbox.begin(), inbox.end(), [](const Received& a, const Received& b) {
      return a.t_rx_ns != b.t_rx_ns ? a.t_rx_ns < b.t_rx_ns : a.src < b.src;
    });
    Actions act;
    agents_[i]->Step(Tick{window.t_begin_ns, window.t_end_ns, own_[i], inbox, handed_[i],
                          frames_[i], bus_commands},
                     act);
    const auto uav = static_cast<std::int32_t>(i);
    for (auto& p : act.packets_) {
      radio_packet_t packet;
      packet.t_ns = std::clamp(p.t_ns, window.t_begin_ns, window.t_end_ns - 1);
      packet.src = uav;
      packet.dst = p.dst;
      packet.size = static_cast<std::int32_t>(p.data.size());
      packet.data = std::move(p.data);
      tx.packets.push_back(std::move(packet));
    }
    for (auto& c : act.commands_) {
      c.uav = uav;
      c.owner = module_;
      commands.commands.push_back(std::move(c));
    }
    for (auto& e : act.events_) {
      events.events.push_back(sim_event_t{e.t_ns, uav, e.kind, e.detail.dump()});
    }
    for (auto& [t_ns, h] : act.hand_overs_) {
      phase_t phase;
      phase.uav = uav;
      phase.from_module = module_;
      phase.to_module = h.to_module;
      CopyTo(h.slot_m, phase.slot_m);
      phase.master_candidates = h.master_candidates;
      phase.n_candidates = static_cast<std::int32_t>(h.master_candidates.size());
      phase.detail = h.detail.dump();
      out.Publish(channels::kPhase, t_ns, phase);
      events.events.push_back(
          sim_event_t{t_ns, uav, "hand_over", nlohmann::json{{"to", h.to_module}}.dump()});
    }
    for (const auto& [t_ns, on] : act.camera_switches_) {
      camera_control_t control;
      control.uav = uav;
      control.on = on;
      out.Publish(channels::kCameraControl, t_ns, control);
    }
    for (auto& s : act.sent_commands_) {
      if (refusal_) {
        const std::string refused = refusal_(s.module, s.command);
        if (!refused.empty()) throw std::invalid_argument("module_command: " + refused);
      }
      const TimeNs t_ns = std::clamp(s.t_ns, window.t_begin_ns, window.t_end_ns - 1);
      swarm_command_t command;
      command.module = s.module;
      command.command = s.command;
      command.params = s.params.dump();
      out.Publish(channels::kSwarmCommand, t_ns, command);
      events.events.push_back(sim_event_t{
          t_ns, -1, "command_sent",
          nlohmann::json{{"module", s.module}, {"command", s.command}, {"params", s.params}}
              .dump()});
    }
  }
  if (!tx.packets.empty()) {
    tx.n_packets = static_cast<std::int32_t>(tx.packets.size());
    out.Publish(channels::kRadioTx, window.t_begin_ns, tx);
  }
  if (!commands.commands.empty()) {
    commands.n_commands = static_cast<std::int32_t>(commands.commands.size());
    out.Publish(channels::kCommands, window.t_begin_ns, commands);
  }
  if (!events.events.empty()) {
    events.n_events = static_cast<std::int32_t>(events.events.size());
    out.Publish(channels::kEvents, window.t_begin_ns, events);
  }
}

bool AgentHost::Done() const {
  return std::all_of(agents_.begin(), agents_.end(), [](const auto& a) { return a->Done(); });
}

nlohmann::json AgentHost::Metrics() const {
  nlohmann::json metrics = nlohmann::json::object();
  nlohmann::json per_agent = nlohmann::json::array();
  for (const auto& a : agents_) per_agent.push_back(a->Metrics());
  metrics["agents"] = per_agent;
  if (summary_) summary_(metrics);
  return metrics;
}

}  // namespace swarmsim::agent
