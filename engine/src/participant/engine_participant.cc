#include "engine_participant.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "swarmsim/camera_control_t.hpp"
#include "swarmsim/fault_t.hpp"
#include "swarmsim/interface/channels.h"
#include "swarmsim/phase_t.hpp"
#include "swarmsim/sim_event_batch_t.hpp"
#include "swarmsim/swarm_state_t.hpp"
#include "swarmsim/uav_command_batch_t.hpp"

namespace swarmsim::engine {

namespace {

std::int8_t ModeOf(FlightMode mode) {
  // uav_state_t's mode of each FlightMode, in FlightMode's order.
  static constexpr std::int8_t kModes[] = {uav_state_t::MODE_DISARMED, uav_state_t::MODE_ARMED,
                                           uav_state_t::MODE_TAKEOFF,  uav_state_t::MODE_GOTO,
                                           uav_state_t::MODE_VELOCITY, uav_state_t::MODE_HOLD,
                                           uav_state_t::MODE_LAND,     uav_state_t::MODE_FAILED};
  return kModes[static_cast<int>(mode)];
}

Command CommandOf(const uav_command_t& c) {
  static constexpr CommandType kTypes[] = {
      CommandType::kArm,  CommandType::kTakeoff, CommandType::kGoto,  CommandType::kVelocity,
      CommandType::kHold, CommandType::kLand,    CommandType::kDisarm};
  Command command;
  command.type = kTypes[c.kind];
  command.id = static_cast<std::uint64_t>(c.command_id);
  command.altitude_m = c.altitude_m;
  command.target_m = ToVec3(c.target_m);
  command.speed_m_s = c.speed_mps;
  command.velocity_m_s = ToVec3(c.velocity_mps);
  return command;
}

void Fill(const UavState& s, uav_kinematics_t& k) {
  CopyTo(s.position_m, k.position_m);
  CopyTo(s.velocity_m_s, k.velocity_mps);
  k.attitude_wxyz[0] = s.attitude.w();
  k.attitude_wxyz[1] = s.attitude.x();
  k.attitude_wxyz[2] = s.attitude.y();
  k.attitude_wxyz[3] = s.attitude.z();
  CopyTo(s.angular_rate_rad_s, k.angular_rate_rps);
}

nlohmann::json Detail(const Event& e) {
  nlohmann::json d = nlohmann::json::object();
  switch (e.type) {
    case EventType::kCommandAccepted:
    case EventType::kCommandCompleted:
    case EventType::kCommandAborted:
      d["command"] = CommandTypeNames().Name(e.command);
      d["command_id"] = e.command_id;
      break;
    case EventType::kCommandRejected:
      d["command"] = CommandTypeNames().Name(e.command);
      d["command_id"] = e.command_id;
      d["reason"] = RejectReasonNames().Name(e.reason);
      break;
    case EventType::kCollision:
    case EventType::kCrash:
      d["with"] = ObstacleKindNames().Name(e.obstacle);
      if (e.other_uav >= 0) d["other_uav"] = e.other_uav;
      if (e.obstacle_index >= 0) d["building"] = e.obstacle_index;
      d["speed_mps"] = e.speed_m_s;
      break;
    case EventType::kTouchdown:
      d["speed_mps"] = e.speed_m_s;
      break;
    case EventType::kFault:
      d["fault"] = FaultTypeNames().Name(e.fault);
      break;
    case EventType::kNearMiss:
      d["other_uav"] = e.other_uav;
      break;
    default:
      break;
  }
  d["x_m"] = e.position_m.x();
  d["y_m"] = e.position_m.y();
  d["z_m"] = e.position_m.z();
  if (!e.detail.empty()) d["detail"] = e.detail;
  return d;
}

}  // namespace

EngineParticipant::EngineParticipant(std::unique_ptr<Swarm> swarm,
                                     std::unique_ptr<CameraPublisher> cameras,
                                     std::vector<fiducial::PadSpec> pads)
    : swarm_(std::move(swarm)),
      cameras_(std::move(cameras)),
      pads_(std::move(pads)),
      flown_(static_cast<std::size_t>(swarm_->Size()), false) {}

std::vector<std::string> EngineParticipant::Subscriptions() const {
  std::vector<std::string> channels = {std::string(channels::kCommands),
                                       std::string(channels::kFaults),
                                       std::string(channels::kPhase)};
  if (cameras_) channels.emplace_back(channels::kCameraControl);
  return channels;
}

void EngineParticipant::Step(const cosim::Window& window, const cosim::Inputs& inputs,
                             cosim::Outbox& out) {
  sim_event_batch_t events;
  events.source = "engine";
  for (const cosim::Message& m : inputs.On(std::string(channels::kPhase))) {
    phase_t phase = m.Decode<phase_t>();
    if (phase.uav >= 0 && phase.uav < swarm_->Size()) swarm_->SetOwner(phase.uav, phase.to_module);
  }
  for (const cosim::Message& m : inputs.On(std::string(channels::kCommands))) {
    for (const uav_command_t& c : m.Decode<uav_command_batch_t>().commands) {
      if (c.kind < uav_command_t::ARM || c.kind > uav_command_t::DISARM) {
        events.events.push_back(sim_event_t{window.t_begin_ns, c.uav, "command_rejected",
                                            R"({"reason":"unknown_command_kind"})"});
        continue;
      }
      swarm_->ApplyCommand(c.owner, c.uav, CommandOf(c));
    }
  }
  for (const cosim::Message& m : inputs.On(std::string(channels::kFaults))) {
    fault_t f = m.Decode<fault_t>();
    Fault fault;
    fault.uav = f.uav;
    fault.at_ns = f.at_ns;
    if (f.kind == "motor_failure") {
      fault.type = FaultType::kMotorFailure;
      fault.motor = -1;
    } else if (f.kind == "battery_depleted") {
      fault.type = FaultType::kBatteryDrain;
    } else if (f.kind == "gnss_loss") {
      fault.type = FaultType::kGnssLoss;
    } else {
      continue;  // radio faults are netsim's
    }
    if (f.uav < 0 || f.uav >= swarm_->Size()) {
      ++bad_faults_;
      continue;
    }
    swarm_->InjectFault(fault);
  }

  if (cameras_) {
    for (const cosim::Message& m : inputs.On(std::string(channels::kCameraControl))) {
      const camera_control_t c = m.Decode<camera_control_t>();
      cameras_->Switch(c.uav, c.on);
    }
    std::vector<camera_frame_t> frames;
    for (std::int64_t t = cameras_->NextFrameAfter(window.t_begin_ns - 1); t < window.t_end_ns;
         t += cameras_->PeriodNs()) {
      swarm_->Step(t);
      cameras_->Render(*swarm_, t, &frames);
    }
    for (camera_frame_t& f : frames) out.Publish(channels::kCamera, f.header.t_ns, f);
  }
  swarm_->Step(window.t_end_ns);

  swarm_state_t state;
  state.n_uavs = swarm_->Size();
  state.uavs.resize(static_cast<std::size_t>(state.n_uavs));
  for (int i = 0; i < state.n_uavs; ++i) {
    const UavState truth = swarm_->Truth(i);
    const UavState estimate = swarm_->Estimate(i);
    uav_state_t& s = state.uavs[static_cast<std::size_t>(i)];
    s.id = i;
    Fill(truth, s.truth);
    Fill(estimate, s.estimate);
    s.baro_altitude_m = estimate.position_m.z();
    s.battery_v = truth.battery_voltage_v;
    s.battery_soc = truth.battery_soc;
    s.energy_used_wh = truth.energy_used_wh;
    s.mode = ModeOf(truth.mode);
    s.gnss_valid = estimate.gnss_fix;
    s.owner = swarm_->Owner(i);
    if (!truth.landed) flown_[static_cast<std::size_t>(i)] = true;
  }
  out.Publish(channels::kSwarmState, window.t_end_ns, state);

  for (const Event& e : swarm_->DrainEvents()) {
    events.events.push_back(
        sim_event_t{e.t_ns, e.uav, EventTypeNames().Name(e.type), Detail(e).dump()});
  }
  if (!events.events.empty()) {
    events.n_events = static_cast<std::int32_t>(events.events.size());
    out.Publish(channels::kEvents, window.t_begin_ns, events);
  }
}

nlohmann::json EngineParticipant::Metrics() const {
  nlohmann::json energy = nlohmann::json::array(), distance = nlohmann::json::array();
  std::int64_t collisions = 0, crashes = 0, rejected_owner = 0, failed = 0, airborne = 0,
               landing = 0;
  for (int i = 0; i < swarm_->Size(); ++i) {
    UavMetrics m = swarm_->Metrics(i);
    energy.push_back(m.energy_wh);
    distance.push_back(m.distance_flown_m);
    collisions += m.collisions;
    crashes += m.crashes;
    rejected_owner += m.rejected_not_owner;
    failed += m.failed;
    const UavState truth = swarm_->Truth(i);
    if (flown_[static_cast<std::size_t>(i)] && !m.failed && !truth.landed) {
      ++airborne;
      landing += truth.mode == FlightMode::kLand;
    }
  }
  const SwarmMetrics totals = swarm_->Totals();
  const double min_sep = totals.min_separation_m;
  nlohmann::json metrics = {{"model", "ode_rigid_body"},
                            {"energy_wh", energy},
                            {"distance_flown_m", distance},
                            {"collisions", collisions},
                            {"uav_collisions", totals.uav_collisions},
                            {"crashes", crashes},
                            {"near_misses", totals.near_misses},
                            {"min_separation_m", std::isfinite(min_sep) ? nlohmann::json(min_sep)
                                                                        : nlohmann::json(nullptr)},
                            {"commands_rejected_not_owner", rejected_owner},
                            {"failed_uavs", failed},
                            {"airborne_uavs", airborne},
                            {"landing_uavs", landing},
                            {"bad_fault_messages", bad_faults_}};
  if (cameras_) metrics["camera_frames"] = cameras_->FramesRendered();
  if (!pads_.empty()) metrics["landing"] = LandingErrors();
  return metrics;
}

nlohmann::json EngineParticipant::LandingErrors() const {
  nlohmann::json error = nlohmann::json::array(), pad = nlohmann::json::array(),
                 on_pad = nlohmann::json::array();
  for (int i = 0; i < swarm_->Size(); ++i) {
    const UavState truth = swarm_->Truth(i);
    if (!flown_[static_cast<std::size_t>(i)] || !truth.landed) {
      error.push_back(nullptr);
      pad.push_back(nullptr);
      on_pad.push_back(nullptr);
      continue;
    }
    double best = std::numeric_limits<double>::infinity();
    int best_pad = -1;
    const swarmsim::Vec2 xy = truth.position_m.head<2>();
    for (const fiducial::PadSpec& p : pads_) {
      const double d = (xy - p.position_m.head<2>()).norm();
      if (d < best) best = d, best_pad = p.pad_id;
    }
    error.push_back(best);
    pad.push_back(best_pad);
    on_pad.push_back(fiducial::OnBoard(pads_[static_cast<std::size_t>(best_pad)], xy));
  }
  return {{"error_m", error}, {"pad", pad}, {"on_pad", on_pad}};
}

}  // namespace swarmsim::engine
