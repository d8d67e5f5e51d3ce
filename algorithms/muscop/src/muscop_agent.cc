#include "swarmsim/muscop/muscop_agent.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "swarmsim/agent/commands.h"
#include "swarmsim/uav_state_t.hpp"

namespace swarmsim::muscop {

const EnumTable<AgentStage>& AgentStageNames() {
  static const EnumTable<AgentStage> table{{AgentStage::kStart, "start"},
                                           {AgentStage::kDiscovery, "discovery"},
                                           {AgentStage::kSetup, "setup"},
                                           {AgentStage::kClimb, "climb"},
                                           {AgentStage::kFly, "fly"},
                                           {AgentStage::kAtWaypoint, "at_waypoint"},
                                           {AgentStage::kToLanding, "to_landing"},
                                           {AgentStage::kLanding, "landing"},
                                           {AgentStage::kReconfiguring, "reconfiguring"},
                                           {AgentStage::kDone, "done"},
                                           {AgentStage::kOutOfMission, "out_of_mission"}};
  return table;
}

namespace {

// The smallest horizontal distance between two of `points` (0 for fewer than two): a
// sweep along x, O(n log n) for evenly spread points.
double NearestPairDistanceM(std::vector<Vec3> points) {
  std::sort(points.begin(), points.end(),
            [](const Vec3& a, const Vec3& b) { return a.x() < b.x(); });
  double best = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < points.size(); ++i) {
    for (std::size_t j = i + 1; j < points.size() && points[j].x() - points[i].x() < best; ++j)
      best =
          std::min(best, std::hypot(points[j].x() - points[i].x(), points[j].y() - points[i].y()));
  }
  return std::isfinite(best) ? best : 0.0;
}

// The formation spacing a hand-over carries (0 = none).
double FormationSpacingM(const agent::HandOver& h) {
  return h.detail.is_object() ? h.detail.value(agent::kFormationSpacingKey, 0.0) : 0.0;
}

}  // namespace

std::uint32_t MissionFingerprint(const Mission& mission) {
  std::uint32_t h = 2166136261u;
  auto mix = [&h](std::int64_t v) {
    for (int i = 0; i < 8; ++i) {
      h ^= static_cast<std::uint8_t>(v >> (8 * i));
      h *= 16777619u;
    }
  };
  mix(static_cast<std::int64_t>(mission.waypoints_m.size()));
  for (const Vec3& w : mission.waypoints_m) {
    for (int i = 0; i < 3; ++i) mix(std::llround(w[i] * 100.0));
  }
  return h;
}

MuscopAgent::MuscopAgent(const MuscopParams& params)
    : params_(params),
      fingerprint_(MissionFingerprint(params.mission)),
      positions_m_(static_cast<std::size_t>(std::max(params.uav_count, 1))),
      data_acked_(static_cast<std::size_t>(std::max(params.uav_count, 1))),
      rtf_acked_(static_cast<std::size_t>(std::max(params.uav_count, 1))),
      reached_(static_cast<std::size_t>(std::max(params.uav_count, 1)), kNoReport),
      wait_s_(params.mission.waypoints_m.size(), -1.0) {
  if (params.terrain_following.enabled) terrain_.emplace(params.terrain_following, params.dem);
}

void MuscopAgent::FlyTo(TimeNs t_ns, const Vec3& target, agent::Actions& act) {
  if (terrain_) {
    command_ns_ = t_ns;
    terrain_->FlyTo(target);
  } else {
    Command(t_ns, agent::GotoCommand(target, params_.speed_mps), act);
  }
}

double MuscopAgent::AltitudeError(const Vec3& target) const {
  const double ground = terrain_ ? terrain_->GroundM(position_m_.x(), position_m_.y()) : 0.0;
  return position_m_.z() - ground - target.z();
}

bool MuscopAgent::IsMaster() const { return master_ == id_; }

void MuscopAgent::TakeSlot(TimeNs t_ns, const Vec3& slot_m, const char* event,
                           nlohmann::json detail, agent::Actions& act) {
  slot_m_ = slot_m;
  master_ = candidates_.empty() ? id_ : candidates_.front();
  waypoints_m_ = OwnWaypoints(params_.mission, slot_m_);
  detail["master"] = master_;
  detail["slot_m"] = {slot_m_.x(), slot_m_.y(), slot_m_.z()};
  act.Event(t_ns, event, std::move(detail));
}

bool MuscopAgent::Reached(const agent::Tick& tick, const Vec3& target) const {
  // The state must be one the engine produced after the last command: a command sent at
  // t reaches the engine one step later, and its effect comes back one step after that.
  const agent::OwnState& own = tick.own;
  if (own.t_ns < command_ns_ + 2 * (tick.t_end_ns - tick.t_begin_ns)) return false;
  if (terrain_ && terrain_->Active()) return terrain_->Reached(own, params_.arrival_tolerance_m);
  const Vec3 off = own.position_m - target;
  const double d = std::hypot(off.x(), off.y(), off.z());
  return own.mode == uav_state_t::MODE_HOLD && d < params_.arrival_tolerance_m;
}

void MuscopAgent::Command(TimeNs t_ns, uav_command_t command, agent::Actions& act) {
  command_ns_ = t_ns;
  act.Command(t_ns, std::move(command));
}

void MuscopAgent::Send(TimeNs t_ns, const Message& m, agent::Actions& act) {
  Message out = m;
  out.sender = id_;
  out.position_m = position_m_.cast<float>();
  act.Send(t_ns, Encode(out));
  sent_.Add(out.type);
}

// What this UAV broadcasts now (nothing before it has a role).
std::optional<Message> MuscopAgent::Current() const {
  Message m;
  switch (stage_) {
    case Stage::kDiscovery:
      m.type = MessageType::kHello;
      return m;
    case Stage::kSetup:
      if (IsMaster()) {
        m.type =
            data_acked_.size() < candidates_.size() ? MessageType::kData : MessageType::kReadyToFly;
        m.mission = fingerprint_;
        return m;
      }
      if (rtf_heard_) {
        m.type = MessageType::kReadyToFlyAck;
      } else if (data_heard_) {
        m.type = MessageType::kDataAck;
        m.mission = fingerprint_;
      } else if (params_.start == Start::kGround) {
        m.type = MessageType::kHello;  // still announcing the ground position
      } else {
        return std::nullopt;
      }
      return m;
    case Stage::kClimb:
    case Stage::kFly:
    case Stage::kAtWaypoint:
    case Stage::kToLanding:
    case Stage::kLanding:
      if (IsMaster()) {
        m.type = MessageType::kMoveToWaypoint;
        m.waypoint = static_cast<std::int16_t>(released_);
      } else {
        m.type = MessageType::kReachWaypointAck;
        m.waypoint = static_cast<std::int16_t>(last_reached_);
      }
      return m;
    default:
      return std::nullopt;
  }
}

void MuscopAgent::Beacon(const agent::Tick& tick, agent::Actions& act) {
  while (next_beacon_ns_ < tick.t_end_ns) {
    const TimeNs t = std::max(next_beacon_ns_, tick.t_begin_ns);
    if (auto m = Current()) Send(t, *m, act);
    next_beacon_ns_ += params_.beacon_period_ns;
  }
}

void MuscopAgent::Report(std::int32_t uav, int waypoint) {
  int& r = reached_[static_cast<std::size_t>(uav)];
  r = r == kNoReport ? waypoint : std::max(r, waypoint);  // -1: nothing reached yet
}

void MuscopAgent::Handle(const agent::Received& rx, const Message& m) {
  if (m.sender < 0 || static_cast<std::size_t>(m.sender) >= positions_m_.size())
    return;  // not of this swarm
  received_.Add(m.type);
  positions_m_.Set(m.sender, m.position_m.cast<double>());
  if (live_) live_->Heard(m.sender, rx.t_rx_ns);
  switch (m.type) {
    case MessageType::kHello:
      break;
    case MessageType::kData:
      if (m.sender == master_ && m.mission == fingerprint_) data_heard_ = true;
      break;
    case MessageType::kDataAck:
      if (m.mission == fingerprint_) data_acked_.insert(m.sender);
      break;
    case MessageType::kReadyToFly:
      if (m.sender == master_ && data_heard_) rtf_heard_ = true;
      break;
    case MessageType::kReadyToFlyAck:
      rtf_acked_.insert(m.sender);
      break;
    case MessageType::kReachWaypointAck:
      Report(m.sender, m.waypoint);
      break;
    case MessageType::kMoveToWaypoint:
      // Accepted from any UAV still considered alive: in a connected sub-swarm that is its master.
      if (m.waypoint >= 0 && (!live_ || live_->IsAlive(m.sender))) {
        released_ = std::max(released_, static_cast<int>(m.waypoint));
        Report(m.sender, m.waypoint - 1);
      }
      break;
  }
}

void MuscopAgent::Begin(const agent::Tick& tick, agent::Actions& act) {
  if (params_.start == Start::kGround) {
    stage_ = Stage::kDiscovery;
    positions_m_.Set(id_, position_m_);
    act.Event(tick.t_begin_ns, "muscop_start", {{"start", "ground"}});
    return;
  }
  if (!tick.handed_over.empty()) pending_ = tick.handed_over.back();
  if (!pending_ || !tick.own.owned)
    return;  // commands only once the engine lets this module fly it
  const agent::HandOver h = *pending_;
  formation_spacing_m_ = FormationSpacingM(h);
  candidates_ = h.master_candidates;
  if (candidates_.empty()) candidates_ = {id_};
  TakeSlot(tick.t_begin_ns, h.slot_m, "muscop_start", {{"start", "hand_over"}}, act);
  data_acked_.insert(id_);
  rtf_acked_.insert(id_);
  stage_ = Stage::kSetup;
}

void MuscopAgent::Discover(const agent::Tick& tick, agent::Actions& act) {
  const int heard = positions_m_.known_count();
  const bool everyone = heard >= params_.uav_count;
  if (!everyone && tick.t_begin_ns - t_start_ns_ < params_.discovery_timeout_ns) return;
  // Slots: offsets from the centroid of the announced ground positions; candidates by
  // horizontal distance to it rounded to whole metres (so that GNSS noise cannot reorder
  // symmetric UAVs), ties by id. Every UAV computes the same from the same values.
  std::vector<std::pair<std::int32_t, Vec3>> ground_by_id;  // the known positions, by id
  for (std::int32_t uav = 0; uav < static_cast<std::int32_t>(positions_m_.size()); ++uav) {
    if (const std::optional<Vec3> p = positions_m_.Get(uav)) ground_by_id.emplace_back(uav, *p);
  }
  double cx = 0, cy = 0;
  for (const auto& [uav, p] : ground_by_id) {
    cx += p.x();
    cy += p.y();
  }
  cx /= static_cast<double>(heard);
  cy /= static_cast<double>(heard);
  std::vector<std::pair<double, std::int32_t>> by_distance;
  by_distance.reserve(ground_by_id.size());
  for (const auto& [uav, p] : ground_by_id) {
    by_distance.emplace_back(std::round(std::hypot(p.x() - cx, p.y() - cy)), uav);
  }
  std::sort(by_distance.begin(), by_distance.end());
  candidates_.clear();
  for (const auto& [d, uav] : by_distance) candidates_.push_back(uav);
  const Vec3 own = *positions_m_.Get(id_);
  std::vector<Vec3> ground;
  ground.reserve(ground_by_id.size());
  for (const auto& [uav, p] : ground_by_id) ground.push_back(p);
  formation_spacing_m_ = NearestPairDistanceM(std::move(ground));
  TakeSlot(tick.t_begin_ns, Vec3(own.x() - cx, own.y() - cy, 0.0), "muscop_discovered",
           {{"heard", heard}}, act);
  data_acked_.insert(id_);
  rtf_acked_.insert(id_);
  stage_ = Stage::kSetup;
}

void MuscopAgent::Setup(const agent::Tick& tick, agent::Actions& act) {
  if (IsMaster()) {
    if (rtf_acked_.size() < candidates_.size()) return;
    released_ = 0;
    act.Event(tick.t_begin_ns, "muscop_setup_done", {{"uavs", candidates_.size()}});
    Message m;
    m.type = MessageType::kMoveToWaypoint;
    m.waypoint = 0;
    Send(tick.t_begin_ns, m, act);
  }
  if (released_ >= 0) StartFlight(tick.t_begin_ns, act);
}

void MuscopAgent::StartFlight(TimeNs t_ns, agent::Actions& act) {
  live_.emplace(id_, candidates_, t_ns);  // Algorithm 6.1, setup phase: everyone heard now
  flight_start_ns_ = t_ns;
  current_ = 0;
  const Vec3& wp0 = waypoints_m_.front();
  if (params_.start == Start::kGround) {
    uav_command_t takeoff = agent::SimpleCommand(uav_command_t::TAKEOFF);
    takeoff.altitude_m = -AltitudeError(wp0);
    Command(t_ns, agent::SimpleCommand(uav_command_t::ARM), act);
    Command(t_ns, takeoff, act);
    stage_ = Stage::kClimb;
  } else {
    FlyTo(t_ns, wp0, act);
    stage_ = Stage::kFly;
  }
}

void MuscopAgent::Fly(const agent::Tick& tick, agent::Actions& act) {
  const TimeNs t = tick.t_begin_ns;
  if (stage_ == Stage::kClimb) {
    if (tick.own.t_ns < command_ns_ + 2 * (tick.t_end_ns - tick.t_begin_ns) ||
        tick.own.mode != uav_state_t::MODE_HOLD ||
        std::fabs(AltitudeError(waypoints_m_.front())) > params_.arrival_tolerance_m) {
      return;
    }
    FlyTo(t, waypoints_m_.front(), act);
    stage_ = Stage::kFly;
    return;
  }
  if (!Reached(tick, waypoints_m_[static_cast<std::size_t>(current_)])) return;
  last_reached_ = current_;
  stage_ = Stage::kAtWaypoint;
  arrived_ns_ = t;
  act.Event(t, "muscop_waypoint_reached",
            {{"waypoint", current_},
             {"position_m", {position_m_.x(), position_m_.y(), position_m_.z()}}});
  if (IsMaster()) return;  // the master checks the others' reports in AtWaypoint
  Message m;
  m.type = MessageType::kReachWaypointAck;
  m.waypoint = static_cast<std::int16_t>(last_reached_);
  Send(t, m, act);  // report at once; the beacon repeats it
}

void MuscopAgent::AtWaypoint(const agent::Tick& tick, agent::Actions& act) {
  const TimeNs t = tick.t_begin_ns;
  // Algorithm 6.1, lines 18-27.
  for (std::int32_t uav : live_->Prune(t, params_.time_to_live_ns)) {
    dropped_.push_back(uav);
    act.Event(t, "muscop_uav_dropped", {{"dropped", uav}, {"waypoint", current_}});
  }
  if (live_->Master() != master_) {
    act.Event(t, "muscop_master_change",
              {{"from", master_}, {"to", live_->Master()}, {"waypoint", current_}});
    master_ = live_->Master();
    ++master_changes_;
  }
  if (IsMaster() && released_ <= current_) {
    bool all = true;
    for (std::int32_t uav : live_->Alive()) {
      if (uav == id_) continue;
      const int r = reached_[static_cast<std::size_t>(uav)];
      if (r == kNoReport || r < current_) {
        all = false;
        break;
      }
    }
    if (all) {
      released_ = current_ + 1;
      act.Event(t, "muscop_release", {{"waypoint", released_}, {"alive", live_->Alive().size()}});
      Message m;
      m.type = MessageType::kMoveToWaypoint;
      m.waypoint = static_cast<std::int16_t>(released_);
      Send(t, m, act);
    }
  }
  if (released_ > current_) Leave(tick, act);
}

void MuscopAgent::Leave(const agent::Tick& tick, agent::Actions& act) {
  const TimeNs t = tick.t_begin_ns;
  const double wait_s = NsToSeconds(t - arrived_ns_);
  wait_s_[static_cast<std::size_t>(current_)] = wait_s;
  act.Event(t, "muscop_wait_end",
            {{"waypoint", current_}, {"wait_s", wait_s}, {"master", master_}});
  if (current_ == params_.reconfigure_at_waypoint && !reconfigured_ &&
      current_ + 1 < static_cast<int>(waypoints_m_.size())) {
    reconfigured_ = true;
    ++current_;
    HandToReconfiguration(t, current_, act);
    return;
  }
  if (current_ + 1 < static_cast<int>(waypoints_m_.size())) {
    ++current_;
    FlyTo(t, waypoints_m_[static_cast<std::size_t>(current_)], act);
    stage_ = Stage::kFly;
    return;
  }
  // The end of the mission: land (the thesis: slaves near their current master).
  land_ns_ = t;
  landing_target_m_ = position_m_;
  const std::optional<Vec3> master_at =
      master_ >= 0 && static_cast<std::size_t>(master_) < positions_m_.size()
          ? positions_m_.Get(master_)
          : std::nullopt;
  if (!IsMaster() && params_.land_at == LandAt::kNearMaster && master_at) {
    const Vec3& mp = *master_at;
    const double scale = LandingScale(params_, formation_spacing_m_);
    for (int i = 0; i < 2; ++i) landing_target_m_[i] = mp[i] + scale * (position_m_[i] - mp[i]);
    if (terrain_) landing_target_m_.z() = waypoints_m_.back().z();  // above the ground
    FlyTo(t, landing_target_m_, act);
    stage_ = Stage::kToLanding;
  } else {
    if (terrain_) terrain_->Stop();
    Command(t, agent::SimpleCommand(uav_command_t::LAND), act);
    stage_ = Stage::kLanding;
  }
  act.Event(t, "muscop_landing",
            {{"master", master_},
             {"target_m", {landing_target_m_.x(), landing_target_m_.y()}},
             {"alive", live_->Alive()}});
}

void MuscopAgent::Land(const agent::Tick& tick, agent::Actions& act) {
  const TimeNs t = tick.t_begin_ns;
  if (stage_ == Stage::kToLanding) {
    if (!Reached(tick, landing_target_m_)) return;
    if (terrain_) terrain_->Stop();
    Command(t, agent::SimpleCommand(uav_command_t::LAND), act);
    stage_ = Stage::kLanding;
    return;
  }
  if (tick.own.mode != uav_state_t::MODE_DISARMED) return;
  landed_ns_ = t;
  stage_ = Stage::kDone;
  act.Event(t, "muscop_landed", {{"position_m", {position_m_.x(), position_m_.y()}}});
}

void MuscopAgent::HandToReconfiguration(TimeNs t_ns, int resume_waypoint, agent::Actions& act) {
  agent::HandOver h;
  h.to_module = params_.reconfigure_module;
  h.master_candidates = live_->Alive();
  std::stable_partition(h.master_candidates.begin(), h.master_candidates.end(),
                        [this](std::int32_t uav) { return uav == master_; });
  h.detail = {{"resume_waypoint", resume_waypoint}};
  if (terrain_) terrain_->Stop();  // the reconfiguration flies the UAV now
  act.Hand(t_ns, std::move(h));
  stage_ = Stage::kReconfiguring;
}

// "reconfigure" commands from the bus: the same for every UAV of the module, in the same step.
void MuscopAgent::TakeCommands(const agent::Tick& tick, agent::Actions& act) {
  for (const agent::BusCommand& c : tick.commands) {
    const char* ignored = nullptr;
    if (stage_ == Stage::kReconfiguring) {
      ignored = "the swarm is reconfiguring";
    } else if (stage_ == Stage::kToLanding || stage_ == Stage::kLanding) {
      ignored = "the swarm is landing";
    } else if (commanded_ns_ >= 0) {
      ignored = "a reconfiguration is already pending";
    }
    if (ignored) {
      act.Event(tick.t_begin_ns, "muscop_command_ignored",
                {{"command", c.command}, {"sent_s", NsToSeconds(c.t_ns)}, {"reason", ignored}});
    } else {
      commanded_ns_ = c.t_ns;
    }
  }
}

// Hands the UAV to the reconfiguration at once, hovering, where it is. Every UAV of the
// module got the command at the same moment, so they all go, whatever MUSCOP state each is
// in: a slave that has not yet heard the master's latest release comes back to the waypoint
// it was at, and the release it then hears sends it on (docs/reconfig.md). Before waypoint 0
// the command waits (the slaves must hear the master's release of waypoint 0). Held at the
// last waypoint, it waits five beacon periods, in which a slave hears the master's landing
// release if there was one: then this UAV lands like the master and drops the command.
void MuscopAgent::ReconfigureOnCommand(const agent::Tick& tick, agent::Actions& act) {
  const TimeNs t = tick.t_begin_ns;
  if (stage_ == Stage::kToLanding || stage_ == Stage::kLanding) {
    act.Event(t, "muscop_command_ignored",
              {{"command", "reconfigure"},
               {"sent_s", NsToSeconds(commanded_ns_)},
               {"reason", "the swarm is landing"}});
    commanded_ns_ = -1;
    return;
  }
  const bool flying = (stage_ == Stage::kFly && last_reached_ >= 0) || stage_ == Stage::kAtWaypoint;
  if (!flying) return;
  const bool at_last =
      stage_ == Stage::kAtWaypoint && current_ + 1 == static_cast<int>(waypoints_m_.size());
  if (at_last && t < std::max(commanded_ns_, arrived_ns_) + 5 * params_.beacon_period_ns) return;
  act.Event(t, "muscop_reconfigure",
            {{"waypoint", current_}, {"sent_s", NsToSeconds(commanded_ns_)}, {"master", master_}});
  commanded_ns_ = -1;
  HandToReconfiguration(t, current_, act);
}

// Back from the reconfiguration: the new slot and candidates, on to the released waypoint.
void MuscopAgent::Resume(const agent::Tick& tick, agent::Actions& act) {
  if (!tick.handed_over.empty()) pending_ = tick.handed_over.back();
  if (!pending_ || !pending_->detail.contains("resume_waypoint") || !tick.own.owned) return;
  const agent::HandOver h = *pending_;
  pending_.reset();
  formation_spacing_m_ = FormationSpacingM(h);
  candidates_ = h.master_candidates;
  TakeSlot(tick.t_begin_ns, h.slot_m, "muscop_resume", {{"waypoint", current_}}, act);
  live_.emplace(id_, candidates_, tick.t_begin_ns);
  FlyTo(tick.t_begin_ns, waypoints_m_[static_cast<std::size_t>(current_)], act);
  stage_ = Stage::kFly;
}

void MuscopAgent::Step(const agent::Tick& tick, agent::Actions& act) {
  const agent::OwnState& own = tick.own;
  if (own.t_ns < 0 || stage_ == Stage::kDone || stage_ == Stage::kOutOfMission) return;
  if (stage_ == Stage::kStart && t_start_ns_ == 0) {
    id_ = own.id;
    t_start_ns_ = tick.t_begin_ns;
    // Spread the swarm's beacons over the period.
    next_beacon_ns_ =
        tick.t_begin_ns + params_.beacon_period_ns * id_ / std::max(1, params_.uav_count);
  }
  position_m_ = own.position_m;
  // The aircraft left the mission (motor or battery failure, GNSS failsafe): the
  // companion computer shares its fate and goes silent.
  const bool airborne = stage_ >= Stage::kClimb;
  if (own.mode == uav_state_t::MODE_FAILED || (airborne && !own.gnss_valid)) {
    out_reason_ = own.mode == uav_state_t::MODE_FAILED ? "aircraft failed" : "gnss lost";
    stage_ = Stage::kOutOfMission;
    act.Event(tick.t_begin_ns, "muscop_out_of_mission",
              {{"reason", out_reason_}, {"waypoint", current_}});
    return;
  }
  for (const agent::Received& rx : tick.received) {
    if (auto m = Decode(rx.data)) Handle(rx, *m);
  }
  TakeCommands(tick, act);
  if (commanded_ns_ >= 0) ReconfigureOnCommand(tick, act);
  if (stage_ == Stage::kStart) Begin(tick, act);
  if (stage_ == Stage::kDiscovery) Discover(tick, act);
  if (stage_ == Stage::kSetup) Setup(tick, act);
  if (stage_ == Stage::kClimb || stage_ == Stage::kFly) Fly(tick, act);
  if (stage_ == Stage::kAtWaypoint) AtWaypoint(tick, act);
  if (stage_ == Stage::kToLanding || stage_ == Stage::kLanding) Land(tick, act);
  if (stage_ == Stage::kReconfiguring) Resume(tick, act);
  if (terrain_ && stage_ != Stage::kOutOfMission) terrain_->Step(tick, act);
  Beacon(tick, act);
}

nlohmann::json MuscopAgent::Metrics() const {
  auto time_s = [](TimeNs ns) { return ns >= 0 ? NsToSeconds(ns) : -1.0; };
  return {{"uav", id_},
          {"stage", AgentStageNames().Name(stage_)},
          {"master", master_},
          {"alive", live_ ? live_->Alive() : candidates_},
          {"dropped", dropped_},
          {"master_changes", master_changes_},
          {"out_of_mission", out_reason_},
          {"last_reached", last_reached_},
          {"wait_s", wait_s_},
          {"flight_start_s", time_s(flight_start_ns_)},
          {"land_s", time_s(land_ns_)},
          {"landed_s", time_s(landed_ns_)},
          {"sent", sent_.Json()},
          {"received", received_.Json()},
          {"terrain", terrain_ ? terrain_->Metrics() : nlohmann::json(nullptr)}};
}

}  // namespace swarmsim::muscop
