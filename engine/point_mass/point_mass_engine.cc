#include "point_mass_engine.h"

#include <algorithm>
#include <cmath>

#include "swarmsim/interface/channels.h"
#include "swarmsim/swarm_state_t.hpp"
#include "swarmsim/uav_command_batch_t.hpp"
#include "swarmsim/uav_state_t.hpp"

namespace swarmsim::engine {

namespace {

const char* CommandName(std::int8_t kind) {
  static const char* kNames[] = {"arm", "takeoff", "goto", "velocity", "hold", "land", "disarm"};
  return kind >= 0 && kind < 7 ? kNames[kind] : "unknown";
}

void Log(sim_event_batch_t& events, std::int64_t t_ns, std::int32_t uav, const std::string& kind,
         const nlohmann::json& detail) {
  events.events.push_back(sim_event_t{t_ns, uav, kind, detail.dump()});
}

double Norm(const std::array<double, 3>& v) { return std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]); }

// Velocity that reaches `target` at `speed`, slowing so as to stop there under `accel`.
std::array<double, 3> ApproachVelocity(const std::array<double, 3>& from, const std::array<double, 3>& target,
                                       double speed, double accel) {
  std::array<double, 3> d{target[0] - from[0], target[1] - from[1], target[2] - from[2]};
  double dist = Norm(d);
  if (dist < 1e-9) return {0, 0, 0};
  double v = std::min(speed, std::sqrt(2 * accel * dist));
  return {d[0] / dist * v, d[1] / dist * v, d[2] / dist * v};
}

}  // namespace

PointMassEngine::PointMassEngine(const PointMassParams& params, std::vector<std::array<double, 3>> ground,
                                 std::string owner)
    : params_(params) {
  for (const auto& p : ground) {
    Uav uav;
    uav.position_m = p;
    uav.target_m = p;
    uav.ground_z_m = p[2];
    uav.mode = uav_state_t::MODE_DISARMED;
    uav.owner = owner;
    uavs_.push_back(uav);
  }
}

std::vector<std::string> PointMassEngine::Subscriptions() const { return {std::string(channels::kCommands)}; }

void PointMassEngine::Apply(std::int64_t t_ns, const uav_command_t& c, sim_event_batch_t& events) {
  auto reject = [&](const std::string& reason) {
    ++rejected_;
    Log(events, t_ns, c.uav, "command_rejected", {{"command_id", c.command_id}, {"command", CommandName(c.kind)}, {"reason", reason}});
  };
  if (c.uav < 0 || static_cast<std::size_t>(c.uav) >= uavs_.size()) return reject("no such UAV");
  Uav& uav = uavs_[static_cast<std::size_t>(c.uav)];
  if (c.owner != uav.owner) return reject("UAV is owned by '" + uav.owner + "', not '" + c.owner + "'");
  if (uav.mode == uav_state_t::MODE_FAILED) return reject("UAV has failed");
  const bool on_ground = uav.mode == uav_state_t::MODE_DISARMED || uav.mode == uav_state_t::MODE_ARMED;
  switch (c.kind) {
    case uav_command_t::ARM:
      if (uav.mode != uav_state_t::MODE_DISARMED) return reject("already armed");
      uav.mode = uav_state_t::MODE_ARMED;
      break;
    case uav_command_t::TAKEOFF:
      if (uav.mode != uav_state_t::MODE_ARMED) return reject("not armed on the ground");
      uav.mode = uav_state_t::MODE_TAKEOFF;
      uav.target_m = {uav.position_m[0], uav.position_m[1], uav.ground_z_m + c.altitude_m};
      uav.speed_mps = params_.climb_mps;
      break;
    case uav_command_t::GOTO:
      if (on_ground) return reject("on the ground");
      uav.mode = uav_state_t::MODE_GOTO;
      std::copy_n(c.target_m, 3, uav.target_m.begin());
      uav.speed_mps = c.speed_mps > 0 ? std::min(c.speed_mps, params_.max_speed_mps) : params_.max_speed_mps;
      break;
    case uav_command_t::VELOCITY:
      if (on_ground) return reject("on the ground");
      uav.mode = uav_state_t::MODE_VELOCITY;
      std::copy_n(c.velocity_mps, 3, uav.target_m.begin());
      break;
    case uav_command_t::HOLD:
      if (on_ground) return reject("on the ground");
      uav.mode = uav_state_t::MODE_HOLD;
      uav.target_m = uav.position_m;
      break;
    case uav_command_t::LAND:
      if (on_ground) return reject("on the ground");
      uav.mode = uav_state_t::MODE_LAND;
      uav.target_m = {uav.position_m[0], uav.position_m[1], uav.ground_z_m};
      uav.speed_mps = params_.descent_mps;
      break;
    case uav_command_t::DISARM:
      if (!on_ground) return reject("in the air");
      uav.mode = uav_state_t::MODE_DISARMED;
      break;
    default:
      return reject("unknown command kind");
  }
  uav.command_id = c.command_id;
  Log(events, t_ns, c.uav, "command_accepted", {{"command_id", c.command_id}, {"command", CommandName(c.kind)}});
}

void PointMassEngine::Integrate(Uav& uav, std::int32_t id, double dt, std::int64_t t_ns,
                                sim_event_batch_t& events) {
  std::array<double, 3> wanted{0, 0, 0};
  switch (uav.mode) {
    case uav_state_t::MODE_TAKEOFF:
    case uav_state_t::MODE_GOTO:
    case uav_state_t::MODE_LAND:
    case uav_state_t::MODE_HOLD:
      wanted = ApproachVelocity(uav.position_m, uav.target_m,
                                uav.mode == uav_state_t::MODE_HOLD ? params_.max_speed_mps : uav.speed_mps,
                                params_.accel_mps2);
      break;
    case uav_state_t::MODE_VELOCITY:
      wanted = uav.target_m;
      break;
    default:
      uav.velocity_mps = {0, 0, 0};
      return;
  }
  wanted[2] = std::clamp(wanted[2], -params_.descent_mps, params_.climb_mps);
  double horizontal = std::hypot(wanted[0], wanted[1]);
  if (horizontal > params_.max_speed_mps) {
    wanted[0] *= params_.max_speed_mps / horizontal;
    wanted[1] *= params_.max_speed_mps / horizontal;
  }
  std::array<double, 3> dv{wanted[0] - uav.velocity_mps[0], wanted[1] - uav.velocity_mps[1],
                           wanted[2] - uav.velocity_mps[2]};
  double dv_norm = Norm(dv), dv_max = params_.accel_mps2 * dt;
  double scale = dv_norm > dv_max ? dv_max / dv_norm : 1.0;
  for (int i = 0; i < 3; ++i) {
    uav.velocity_mps[i] += dv[i] * scale;
    double step = uav.velocity_mps[i] * dt;
    uav.position_m[i] += step;
  }
  uav.distance_m += Norm(uav.velocity_mps) * dt;
  std::array<double, 3> error{uav.target_m[0] - uav.position_m[0], uav.target_m[1] - uav.position_m[1],
                              uav.target_m[2] - uav.position_m[2]};
  const bool arrived = Norm(error) < 0.05 && Norm(uav.velocity_mps) < 0.1;
  if (uav.mode == uav_state_t::MODE_LAND && uav.position_m[2] <= uav.ground_z_m + 0.01) {
    uav.position_m[2] = uav.ground_z_m;
    uav.velocity_mps = {0, 0, 0};
    uav.mode = uav_state_t::MODE_DISARMED;
    Log(events, t_ns, id, "landed", {{"command_id", uav.command_id}});
  } else if (arrived && (uav.mode == uav_state_t::MODE_TAKEOFF || uav.mode == uav_state_t::MODE_GOTO)) {
    Log(events, t_ns, id, uav.mode == uav_state_t::MODE_TAKEOFF ? "takeoff_complete" : "goto_complete",
        {{"command_id", uav.command_id}});
    uav.mode = uav_state_t::MODE_HOLD;
  }
}

void PointMassEngine::Step(const cosim::Window& window, const cosim::Inputs& inputs, cosim::Outbox& out) {
  sim_event_batch_t events;
  events.source = "engine";
  for (const cosim::Message& m : inputs.On(std::string(channels::kCommands))) {
    for (const uav_command_t& c : m.Decode<uav_command_batch_t>().commands) Apply(window.t_begin_ns, c, events);
  }
  const auto substeps = static_cast<std::int64_t>(
      std::llround(static_cast<double>(window.t_end_ns - window.t_begin_ns) * 1e-9 * params_.physics_hz));
  const std::int64_t dt_ns = (window.t_end_ns - window.t_begin_ns) / std::max<std::int64_t>(substeps, 1);
  for (std::int64_t s = 0; s < std::max<std::int64_t>(substeps, 1); ++s) {
    const std::int64_t t_ns = window.t_begin_ns + (s + 1) * dt_ns;
    for (std::size_t i = 0; i < uavs_.size(); ++i) {
      Integrate(uavs_[i], static_cast<std::int32_t>(i), static_cast<double>(dt_ns) * 1e-9, t_ns, events);
    }
  }
  swarm_state_t state;
  state.n_uavs = static_cast<std::int32_t>(uavs_.size());
  for (std::size_t i = 0; i < uavs_.size(); ++i) {
    const Uav& u = uavs_[i];
    uav_state_t s{};
    s.id = static_cast<std::int32_t>(i);
    std::copy(u.position_m.begin(), u.position_m.end(), s.truth.position_m);
    std::copy(u.velocity_mps.begin(), u.velocity_mps.end(), s.truth.velocity_mps);
    s.truth.attitude_wxyz[0] = 1;
    s.estimate = s.truth;
    s.baro_altitude_m = u.position_m[2];
    s.battery_v = 12.6;
    s.battery_soc = 1;
    s.mode = u.mode;
    s.gnss_valid = true;
    s.owner = u.owner;
    state.uavs.push_back(s);
  }
  out.Publish(channels::kSwarmState, window.t_end_ns, state);
  if (!events.events.empty()) {
    events.n_events = static_cast<std::int32_t>(events.events.size());
    out.Publish(channels::kEvents, window.t_begin_ns, events);
  }
}

nlohmann::json PointMassEngine::Metrics() const {
  nlohmann::json distance = nlohmann::json::array();
  for (const Uav& u : uavs_) distance.push_back(u.distance_m);
  return {{"model", "point_mass"}, {"distance_flown_m", distance}, {"commands_rejected", rejected_}};
}

}  // namespace swarmsim::engine
