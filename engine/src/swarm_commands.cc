// Command validation and acceptance, flight-mode transitions, faults.
#include <algorithm>
#include <cmath>
#include <string>

#include "swarm_impl.h"

namespace swarmsim::engine {

namespace {
std::string Num(double v) {
  std::string s = std::to_string(v);
  while (s.size() > 1 && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s;
}
}  // namespace

CommandResult Swarm::Impl::Apply(std::string_view module, UavIndex i, const Command& c) {
  CommandResult r;
  auto reject = [&](RejectReason reason, std::string msg) {
    r.accepted = false;
    r.reason = reason;
    r.message = std::move(msg);
    if (i >= 0 && i < static_cast<int>(uavs.size())) {
      Uav& u = uavs[i];
      if (reason == RejectReason::kNotOwner)
        ++u.metrics.rejected_not_owner;
      else
        ++u.metrics.rejected_other;
      Event e = MakeEvent(EventType::kCommandRejected, i);
      e.command = c.type;
      e.command_id = c.id;
      e.reason = reason;
      e.detail = r.message;
      Emit(e);
    }
    return r;
  };
  if (i < 0 || i >= static_cast<int>(uavs.size()))
    return reject(RejectReason::kNoSuchUav, "uav " + std::to_string(i) +
                                                " does not exist; allowed 0.." +
                                                std::to_string(static_cast<int>(uavs.size()) - 1));
  Uav& u = uavs[i];
  if (module != u.owner)
    return reject(RejectReason::kNotOwner, "module '" + std::string(module) +
                                               "' does not own uav " + std::to_string(i) +
                                               " (owner '" + u.owner + "')");
  if (u.failed) return reject(RejectReason::kFailed, "uav " + std::to_string(i) + " has failed");
  const AutopilotParams& ap = config.autopilot;
  const VehicleModel& vm = vehicles[u.vehicle];
  const bool airborne = !u.landed;
  switch (c.type) {
    case CommandType::kArm:
      if (u.armed) return reject(RejectReason::kAlreadyArmed, "already armed");
      if (airborne) return reject(RejectReason::kAirborne, "arm: not on the ground");
      break;
    case CommandType::kDisarm:
      if (!u.armed) return reject(RejectReason::kNotArmed, "disarm: not armed");
      if (airborne) return reject(RejectReason::kAirborne, "disarm: airborne; land first");
      break;
    case CommandType::kTakeoff:
      if (!u.armed) return reject(RejectReason::kNotArmed, "takeoff: arm first");
      if (airborne) return reject(RejectReason::kAirborne, "takeoff: already airborne");
      if (!(c.altitude_m > 0.0) || !std::isfinite(c.altitude_m))
        return reject(RejectReason::kInvalidArgument,
                      "takeoff: altitude_m " + Num(c.altitude_m) + " must be > 0");
      break;
    case CommandType::kGoto:
      if (!u.armed) return reject(RejectReason::kNotArmed, "goto: not armed");
      if (!airborne)
        return reject(RejectReason::kNotAirborne, "goto: on the ground; take off first");
      if (!c.target_m.allFinite())
        return reject(RejectReason::kInvalidArgument, "goto: target_m must be finite");
      if (!(c.speed_m_s > 0.0) || c.speed_m_s > ap.max_horizontal_speed_m_s)
        return reject(RejectReason::kInvalidArgument, "goto: speed_m_s " + Num(c.speed_m_s) +
                                                          "; allowed (0, " +
                                                          Num(ap.max_horizontal_speed_m_s) + "]");
      break;
    case CommandType::kVelocity:
      if (!u.armed) return reject(RejectReason::kNotArmed, "velocity: not armed");
      if (!airborne)
        return reject(RejectReason::kNotAirborne, "velocity: on the ground; take off first");
      if (!c.velocity_m_s.allFinite() || NormXy(c.velocity_m_s) > ap.max_horizontal_speed_m_s ||
          c.velocity_m_s.z() > ap.max_climb_rate_m_s ||
          -c.velocity_m_s.z() > ap.max_descent_rate_m_s)
        return reject(RejectReason::kInvalidArgument,
                      "velocity: allowed |v_xy| <= " + Num(ap.max_horizontal_speed_m_s) + ", -" +
                          Num(ap.max_descent_rate_m_s) +
                          " <= v_z <= " + Num(ap.max_climb_rate_m_s) + " m/s");
      break;
    case CommandType::kHold:
    case CommandType::kLand:
      if (!u.armed)
        return reject(RejectReason::kNotArmed, CommandTypeNames().Name(c.type) + ": not armed");
      if (!airborne)
        return reject(RejectReason::kNotAirborne,
                      CommandTypeNames().Name(c.type) + ": on the ground");
      break;
  }
  // Accepted.
  if (u.has_command) AbortCommand(i, u, "superseded by command " + std::to_string(c.id));
  r.accepted = true;
  Event acc = MakeEvent(EventType::kCommandAccepted, i);
  acc.command = c.type;
  acc.command_id = c.id;
  Emit(acc);
  u.has_command = true;
  u.command = c.type;
  u.command_id = c.id;
  if (std::isfinite(c.yaw_rad)) u.ap.yaw_sp_rad = c.yaw_rad;
  u.goto_active = false;
  switch (c.type) {
    case CommandType::kArm:
      u.armed = true;
      u.mode = FlightMode::kIdle;
      CompleteCommand(i, u);
      break;
    case CommandType::kDisarm:
      Disarm(i, u, "command");
      CompleteCommand(i, u);
      break;
    case CommandType::kTakeoff: {
      const Vec3 p = u.truth.position_m;
      ode->SetEnabled(i, true);
      u.landed = false;
      u.touched_down = false;
      ResetCarrot(Nav(u), u.ap);  // climb from where the UAV believes it is
      const Vec3 nav_p = Nav(u).position_m;
      const double surface = terrain->SurfaceBelowM(p.x(), p.y(), p.z());  // ground or roof
      const Vec3 target(nav_p.x(), nav_p.y(), nav_p.z() - (p.z() - surface) + c.altitude_m);
      StartPath(vm.autopilot, target, ap.max_climb_rate_m_s, u.ap);
      u.goto_target_m = target;
      u.mode = FlightMode::kTakeoff;
      break;
    }
    case CommandType::kGoto:
      StartPath(vm.autopilot, c.target_m, c.speed_m_s, u.ap);
      u.goto_target_m = c.target_m;
      u.goto_active = true;
      ++u.goto_count;
      u.goto_module = u.owner;
      ++u.module_gotos[u.owner];
      u.mode = FlightMode::kGoto;
      break;
    case CommandType::kVelocity:
      StartVelocity(c.velocity_m_s, u.ap);
      u.mode = FlightMode::kVelocity;
      CompleteCommand(i, u);
      break;
    case CommandType::kHold:
      StartVelocity(Vec3::Zero(), u.ap);
      u.mode = FlightMode::kHold;
      CompleteCommand(i, u);
      break;
    case CommandType::kLand:
      StartVelocity(Vec3(0.0, 0.0, -ap.max_descent_rate_m_s), u.ap);
      u.mode = FlightMode::kLand;
      u.touched_down = false;
      break;
  }
  return r;
}

void Swarm::Impl::UpdateMode(int i, Uav& u) {
  if (u.failed) return;
  const AutopilotParams& ap = config.autopilot;
  const NavState nav = Nav(u);
  switch (u.mode) {
    case FlightMode::kTakeoff:
      if (PathDone(u.ap) &&
          std::fabs(nav.position_m.z() - u.goto_target_m.z()) < ap.takeoff_tolerance_m) {
        u.mode = FlightMode::kHold;
        if (u.has_command) CompleteCommand(i, u);
      }
      break;
    case FlightMode::kGoto:
      if (PathDone(u.ap) && (nav.position_m - u.goto_target_m).norm() < ap.waypoint_radius_m) {
        u.mode = FlightMode::kHold;
        ++u.goto_arrivals;
        ++u.module_arrivals[u.goto_module];
        if (u.has_command) CompleteCommand(i, u);
      }
      break;
    case FlightMode::kLand: {
      if (u.touched_down) {
        u.touchdown_timer_s += dt_s;
        if (u.touchdown_timer_s >= ap.disarm_delay_s) {
          Disarm(i, u, "auto-disarm after landing");
          u.landed = true;
          ode->SetEnabled(i, false);
          u.truth = ode->State(i);
          if (u.has_command) CompleteCommand(i, u);
        }
        break;
      }
      const VehicleModel& vm = vehicles[u.vehicle];
      const Vec3& p = u.truth.position_m;  // downward rangefinder: ground or roof
      const double agl =
          p.z() - vm.params.collision_radius_m - terrain->SurfaceBelowM(p.x(), p.y(), p.z());
      const double vz =
          agl > ap.land_final_altitude_m ? -ap.max_descent_rate_m_s : -ap.land_final_speed_m_s;
      StartVelocity(Vec3(0.0, 0.0, vz), u.ap);
      break;
    }
    default:
      break;
  }
}

void Swarm::Impl::CompleteCommand(int i, Uav& u) {
  Event e = MakeEvent(EventType::kCommandCompleted, i);
  e.command = u.command;
  e.command_id = u.command_id;
  Emit(e);
  u.has_command = false;
}

void Swarm::Impl::AbortCommand(int i, Uav& u, const std::string& why) {
  if (!u.has_command) return;
  Event e = MakeEvent(EventType::kCommandAborted, i);
  e.command = u.command;
  e.command_id = u.command_id;
  e.detail = why;
  Emit(e);
  u.has_command = false;
}

void Swarm::Impl::Disarm(int i, Uav& u, const std::string& why) {
  u.armed = false;
  u.touched_down = false;
  u.mode = u.failed ? FlightMode::kFailed : FlightMode::kDisarmed;
  Event e = MakeEvent(EventType::kDisarmed, i);
  e.detail = why;
  Emit(e);
}

void Swarm::Impl::Fail(int i, Uav& u, const std::string& why) {
  AbortCommand(i, u, why);
  u.failed = true;
  u.metrics.failed = true;
  u.rotor_state.failed_mask = 0xffffffffu;
  if (u.armed) Disarm(i, u, why);
  u.mode = FlightMode::kFailed;
  u.goto_active = false;
}

void Swarm::Impl::FireDueFaults() {
  for (PendingFault& pf : faults) {
    if (pf.fired) continue;
    const Fault& f = pf.fault;
    const Uav& u = uavs[f.uav];
    bool due = false;
    switch (f.trigger) {
      case FaultTrigger::kAtTime:
        due = f.at_ns <= t_ns;
        break;
      case FaultTrigger::kNearWaypoint: {
        // goto_module: count only that module's go-tos (its N-th, whatever came before).
        auto count_in = [&](const std::map<std::string, int>& counts) {
          const auto it = counts.find(f.goto_module);
          return it == counts.end() ? 0 : it->second;
        };
        const bool any_module = f.goto_module.empty();
        if (f.distance_m > 0.0) {
          const int index = any_module ? u.goto_count : count_in(u.module_gotos);
          due = u.goto_active && (any_module || u.goto_module == f.goto_module) &&
                (f.goto_index <= 0 || index == f.goto_index) &&
                (u.truth.position_m - u.goto_target_m).norm() <= f.distance_m;
        } else {  // on arrival: when the autopilot completes the go-to (N-th, or any)
          due = (any_module ? u.goto_arrivals : count_in(u.module_arrivals)) >=
                std::max(1, f.goto_index);
        }
        break;
      }
      case FaultTrigger::kNearPosition:
        due = (u.truth.position_m - f.position_m).norm() <= f.distance_m;
        break;
    }
    if (due) {
      pf.fired = true;
      FireFault(f);
    }
  }
}

void Swarm::Impl::FireFault(const Fault& f) {
  Uav& u = uavs[f.uav];
  Event e = MakeEvent(EventType::kFault, f.uav);
  e.fault = f.type;
  e.detail = FaultTypeNames().Name(f.type);
  if (f.type == FaultType::kMotorFailure)
    e.detail += f.motor < 0 ? " (all rotors)" : " (rotor " + std::to_string(f.motor) + ")";
  Emit(e);
  switch (f.type) {
    case FaultType::kMotorFailure:
      if (f.motor < 0) {
        if (!u.failed) Fail(f.uav, u, "motor failure (all rotors)");
      } else {
        u.rotor_state.failed_mask |= 1u << f.motor;
      }
      break;
    case FaultType::kBatteryDrain:
      battery->SetSoc(f.uav, 0.0);  // the next battery check fails the UAV
      break;
    case FaultType::kGnssLoss:
      u.gnss_fix = false;
      if (!u.failed && !u.landed) {
        AbortCommand(f.uav, u, "gnss lost: failsafe land");
        u.mode = FlightMode::kLand;
        u.touched_down = false;
        StartVelocity(Vec3(0.0, 0.0, -config.autopilot.max_descent_rate_m_s), u.ap);
      }
      break;
  }
}

}  // namespace swarmsim::engine
