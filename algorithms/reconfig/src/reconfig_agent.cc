#include "swarmsim/reconfig/reconfig_agent.h"

#include <algorithm>
#include <cmath>

#include "swarmsim/agent/commands.h"
#include "swarmsim/core/angles.h"
#include "swarmsim/formation/formation.h"
#include "swarmsim/reconfig/encounters.h"
#include "swarmsim/uav_state_t.hpp"

namespace swarmsim::reconfig {

const EnumTable<AgentPhase>& AgentPhaseNames() {
  static const EnumTable<AgentPhase> table{
      {AgentPhase::kWaiting, "waiting"}, {AgentPhase::kGather, "gather"},
      {AgentPhase::kTargets, "targets"}, {AgentPhase::kMove, "move"},
      {AgentPhase::kFinish, "finish"},   {AgentPhase::kLanding, "landing"},
      {AgentPhase::kDone, "done"}};
  return table;
}

void ReconfigAgent::Command(TimeNs t_ns, uav_command_t command, agent::Actions& act) {
  command_ns_ = t_ns;
  act.Command(t_ns, std::move(command));
}

bool ReconfigAgent::Reached(const agent::Tick& tick, const swarmsim::Vec3& target) const {
  // The state must be one the engine produced after the last command (one step there, one back).
  const agent::OwnState& own = tick.own;
  if (own.t_ns < command_ns_ + 2 * (tick.t_end_ns - tick.t_begin_ns)) return false;
  return own.mode == uav_state_t::MODE_HOLD &&
         (own.position_m - target).norm() < params_.arrival_tolerance_m;
}

void ReconfigAgent::Send(TimeNs t_ns, Message m, agent::Actions& act) {
  m.sender = id_;
  act.Send(t_ns, Encode(m));
  sent_.Add(m.type);
}

void ReconfigAgent::Handle(const Message& m) {
  received_.Add(m.type);
  switch (m.type) {
    case MessageType::kReady:
      if (IsMaster() && phase_ == Phase::kGather) {
        positions_m_[m.sender] = m.position_m;
      }
      break;
    case MessageType::kTarget:
      if (m.sender == master_ && m.uav == id_ && !have_target_ && phase_ == Phase::kGather) {
        have_target_ = true;
        target_m_ = swarmsim::Vec3(m.target_m.x(), m.target_m.y(), position_m_.z());
        dz_m_ = m.dz_m;
        slot_offset_m_ = m.slot_offset_m;
        new_candidates_ = m.candidates;
        phase_ = Phase::kTargets;
      }
      break;
    case MessageType::kTargetAck:
      if (IsMaster()) target_acked_.insert(m.sender);
      break;
    case MessageType::kStage:
      if (m.sender == master_ && !IsMaster() && have_target_ && m.stage > pending_stage_) {
        pending_stage_ = m.stage;
        if (m.stage == kStageDone) leave_ns_ = m.leave_ns;
      }
      break;
    case MessageType::kStageAck:
      if (IsMaster() && m.stage == stage_) stage_acked_.insert(m.sender);
      break;
  }
}

void ReconfigAgent::Begin(const agent::Tick& tick, agent::Actions& act) {
  if (!tick.handed_over.empty()) pending_ = tick.handed_over.back();
  if (!pending_ || !tick.own.owned)
    return;  // commands only once the engine lets this module fly it
  candidates_ = pending_->master_candidates;
  if (candidates_.empty()) candidates_ = {id_};
  master_ = candidates_.front();
  if (pending_->detail.is_object() && pending_->detail.contains("resume_waypoint")) {
    pass_on_["resume_waypoint"] = pending_->detail["resume_waypoint"];
  }
  phase_ = Phase::kGather;
  Command(tick.t_begin_ns, agent::SimpleCommand(uav_command_t::HOLD), act);
  act.Event(tick.t_begin_ns, "reconfig_start", {{"master", master_}, {"uavs", candidates_.size()}});
}

// The master's analysis phase: slots, layers, targets.
void ReconfigAgent::Analyse(const agent::Tick& tick, agent::Actions& act) {
  const TimeNs t = tick.t_begin_ns;
  positions_m_[id_] = position_m_;
  for (std::int32_t uav : candidates_) {
    if (!positions_m_.count(uav)) return;
  }
  if (t < params_.trigger_ns || (params_.trigger == Trigger::kCommand && commanded_ns_ < 0)) return;
  trigger_ns_ = t;
  std::vector<Vec3> start;  // the planners' points
  std::vector<std::int32_t> ids;
  swarmsim::Vec3 centre = swarmsim::Vec3::Zero();
  for (const auto& [uav, p] : positions_m_) {
    if (std::find(candidates_.begin(), candidates_.end(), uav) == candidates_.end()) continue;
    ids.push_back(uav);
    start.push_back(p);
    centre += p;
  }
  centre = (1.0 / static_cast<double>(start.size())) * centre;
  const std::vector<Vec3> slots =
      formation::MakeFormation({.shape = params_.shape,
                                .count = static_cast<int>(start.size()),
                                .min_distance_m = params_.spacing_m,
                                .centre = centre,
                                .heading_rad = DegToRad(params_.heading_deg),
                                .altitude_m = centre.z()});
  const std::vector<UavTarget> plan = PlanReconfiguration(start, slots, params_.plan);
  // The new master candidates: by distance of the slot to the centre, ties by id.
  std::vector<std::pair<double, std::int32_t>> ranked;
  for (std::size_t i = 0; i < ids.size(); ++i) {
    const swarmsim::Vec3 s = slots[static_cast<std::size_t>(plan[i].slot)];
    ranked.emplace_back(std::hypot(s.x() - centre.x(), s.y() - centre.y()), ids[i]);
  }
  std::sort(ranked.begin(), ranked.end());
  std::vector<std::int32_t> order;
  for (const auto& [d, uav] : ranked) order.push_back(uav);
  nlohmann::json sectors = nlohmann::json::array();
  for (std::size_t i = 0; i < ids.size(); ++i) {
    Message m;
    m.type = MessageType::kTarget;
    m.uav = ids[i];
    const swarmsim::Vec3 target = plan[i].target_m;
    m.target_m = target.head<2>();
    m.dz_m = plan[i].dz_m;
    m.slot_offset_m = target.head<2>() - centre.head<2>();
    m.candidates = order;
    targets_[ids[i]] = m;
    sectors.push_back(plan[i].sector);
  }
  const Encounters planned =
      StageEncounters(StageWaypoints(start, plan), {params_.speed_mps, params_.vertical_speed_mps},
                      params_.collision_distance_m);
  plan_metrics_ = {{"uavs", ids.size()},
                   {"sectors", sectors},
                   {"planned_potential_collisions", planned.potential_collisions},
                   {"planned_min_distance_xy_m", planned.min_distance_m[1]},
                   {"centre_m", {centre.x(), centre.y(), centre.z()}}};
  // The master's own target: taken as if received.
  const Message& own = targets_.at(id_);
  have_target_ = true;
  target_m_ = swarmsim::Vec3(own.target_m.x(), own.target_m.y(), position_m_.z());
  dz_m_ = own.dz_m;
  slot_offset_m_ = own.slot_offset_m;
  new_candidates_ = order;
  target_acked_.insert(id_);
  planned_ns_ = t;
  phase_ = Phase::kTargets;
  act.Event(t, "reconfig_plan", plan_metrics_);
  for (const auto& [uav, m] : targets_) {
    if (uav != id_) Send(t, m, act);
  }
}

void ReconfigAgent::StartStage(std::uint8_t stage, TimeNs t_ns, agent::Actions& act) {
  stage_ = stage;
  stage_done_ = false;
  phase_ = Phase::kMove;
  stage_start_ns_[stage - 1] = t_ns;
  if (stage == 1) start_m_ = position_m_;
  const swarmsim::Vec3 up(0.0, 0.0, dz_m_);
  const swarmsim::Vec3 slot(target_m_.x(), target_m_.y(), start_m_.z());
  goal_m_ = stage == 1   ? swarmsim::Vec3(start_m_ + up)
            : stage == 2 ? swarmsim::Vec3(slot + up)
                         : slot;
  Command(t_ns,
          agent::GotoCommand(goal_m_, stage == 2 ? params_.speed_mps : params_.vertical_speed_mps),
          act);
  act.Event(t_ns, "reconfig_stage_start",
            {{"stage", StageNames().Name(static_cast<Stage>(stage - 1))}});
  if (IsMaster()) {
    stage_acked_ = {};
    Message m;
    m.type = MessageType::kStage;
    m.stage = stage;
    Send(t_ns, m, act);
  }
}

void ReconfigAgent::Move(const agent::Tick& tick, agent::Actions& act) {
  const TimeNs t = tick.t_begin_ns;
  if (!stage_done_ && Reached(tick, goal_m_)) {
    stage_done_ = true;
    own_stage_s_[stage_ - 1] = NsToSeconds(t - stage_start_ns_[stage_ - 1]);
    act.Event(t, "reconfig_stage_done",
              {{"stage", StageNames().Name(static_cast<Stage>(stage_ - 1))},
               {"time_s", own_stage_s_[stage_ - 1]}});
    if (IsMaster()) {
      stage_acked_.insert(id_);
    } else {
      Message m;
      m.type = MessageType::kStageAck;
      m.stage = stage_;
      Send(t, m, act);  // at once; the beacon repeats it
    }
  }
  if (!IsMaster()) {
    if (pending_stage_ > stage_ && stage_done_) {
      if (pending_stage_ == kStageDone) {
        stage_ = kStageDone;
        phase_ = Phase::kFinish;
        Finish(tick, act);
      } else {
        StartStage(pending_stage_, t, act);
      }
    }
    return;
  }
  for (std::int32_t uav : candidates_) {
    if (!stage_acked_.count(uav)) return;
  }
  stage_s_[stage_ - 1] = NsToSeconds(t - stage_start_ns_[stage_ - 1]);
  act.Event(t, "reconfig_stage_complete",
            {{"stage", StageNames().Name(static_cast<Stage>(stage_ - 1))},
             {"time_s", stage_s_[stage_ - 1]}});
  if (stage_ < kStages) {
    StartStage(static_cast<std::uint8_t>(stage_ + 1), t, act);
    return;
  }
  stage_ = kStageDone;
  done_ns_ = t;
  leave_ns_ = t + params_.done_broadcast_ns;
  phase_ = Phase::kFinish;
  Message m;
  m.type = MessageType::kStage;
  m.stage = kStageDone;
  m.leave_ns = leave_ns_;
  Send(t, m, act);
  act.Event(t, "reconfig_complete",
            {{"stage_s", stage_s_}, {"total_s", NsToSeconds(t - trigger_ns_)}});
}

// Hands the UAV on in its new slot, or lands it there.
void ReconfigAgent::Finish(const agent::Tick& tick, agent::Actions& act) {
  const TimeNs t = tick.t_begin_ns;
  if (t < leave_ns_) return;
  if (params_.next_module.empty()) {
    Command(t, agent::SimpleCommand(uav_command_t::LAND), act);
    phase_ = Phase::kLanding;
    return;
  }
  agent::HandOver h;
  h.to_module = params_.next_module;
  h.slot_m = swarmsim::Vec3(slot_offset_m_.x(), slot_offset_m_.y(), 0.0);
  h.master_candidates = new_candidates_;
  h.detail = pass_on_;
  h.detail[agent::kFormationSpacingKey] = params_.spacing_m;
  act.Hand(t, std::move(h));
  phase_ = Phase::kDone;
}

std::vector<Message> ReconfigAgent::BeaconMessages() const {
  std::vector<Message> out;
  Message m;
  if (IsMaster()) {
    if (phase_ == Phase::kTargets) {
      for (const auto& [uav, target] : targets_) {
        if (!target_acked_.count(uav)) out.push_back(target);
      }
    } else if (phase_ == Phase::kMove || phase_ == Phase::kFinish) {
      m.type = MessageType::kStage;
      m.stage = stage_;
      m.leave_ns = stage_ == kStageDone ? leave_ns_ : 0;
      out.push_back(m);
    }
    return out;
  }
  if (phase_ == Phase::kGather) {
    m.type = MessageType::kReady;
    m.position_m = position_m_;
    out.push_back(m);
  } else if (phase_ == Phase::kTargets) {
    m.type = MessageType::kTargetAck;
    out.push_back(m);
  } else if (phase_ == Phase::kMove && stage_done_) {
    m.type = MessageType::kStageAck;
    m.stage = stage_;
    out.push_back(m);
  }
  return out;
}

void ReconfigAgent::Beacon(const agent::Tick& tick, agent::Actions& act) {
  while (next_beacon_ns_ < tick.t_end_ns) {
    const TimeNs t = std::max(next_beacon_ns_, tick.t_begin_ns);
    for (const Message& m : BeaconMessages()) Send(t, m, act);
    next_beacon_ns_ += params_.beacon_period_ns;
  }
}

void ReconfigAgent::Step(const agent::Tick& tick, agent::Actions& act) {
  const agent::OwnState& own = tick.own;
  // The first "reconfigure" command counts (the host passes on no other).
  if (commanded_ns_ < 0 && !tick.commands.empty()) commanded_ns_ = tick.commands.front().t_ns;
  if (own.t_ns < 0 || phase_ == Phase::kDone) return;
  if (!started_) {
    started_ = true;
    id_ = own.id;
    // Spread the swarm's beacons over the period.
    next_beacon_ns_ =
        tick.t_begin_ns + params_.beacon_period_ns * id_ / std::max(1, params_.uav_count);
  }
  position_m_ = own.position_m;
  for (const agent::Received& rx : tick.received) {
    if (auto m = Decode(rx.data)) Handle(*m);
  }
  const TimeNs t = tick.t_begin_ns;
  switch (phase_) {
    case Phase::kWaiting:
      Begin(tick, act);
      break;
    case Phase::kGather:
      if (IsMaster()) Analyse(tick, act);
      break;
    case Phase::kTargets:
      if (IsMaster()) {
        bool all = true;
        for (std::int32_t uav : candidates_) all = all && target_acked_.count(uav);
        if (all) {
          targets_done_ns_ = t;
          act.Event(t, "reconfig_targets_acknowledged", {{"time_s", NsToSeconds(t - planned_ns_)}});
          StartStage(1, t, act);
        }
      } else if (pending_stage_ == 1) {
        StartStage(1, t, act);
      }
      break;
    case Phase::kMove:
      Move(tick, act);
      break;
    case Phase::kFinish:
      Finish(tick, act);
      break;
    case Phase::kLanding:
      if (own.mode == uav_state_t::MODE_DISARMED) {
        phase_ = Phase::kDone;
        act.Event(t, "reconfig_landed", {{"position_m", {position_m_.x(), position_m_.y()}}});
      }
      break;
    case Phase::kDone:
      break;
  }
  if (phase_ != Phase::kDone) Beacon(tick, act);
}

nlohmann::json ReconfigAgent::Metrics() const {
  nlohmann::json m = {{"uav", id_},
                      {"phase", AgentPhaseNames().Name(phase_)},
                      {"master", master_},
                      {"target_m", {target_m_.x(), target_m_.y()}},
                      {"dz_m", dz_m_},
                      {"own_stage_s", own_stage_s_},
                      {"finished", stage_ == kStageDone},
                      {"sent", sent_.Json()},
                      {"received", received_.Json()}};
  if (IsMaster()) {
    m["plan"] = plan_metrics_;
    m["stage_s"] = stage_s_;
    m["targets_s"] = targets_done_ns_ >= 0 ? NsToSeconds(targets_done_ns_ - planned_ns_) : -1.0;
    m["total_s"] = done_ns_ >= 0 ? NsToSeconds(done_ns_ - trigger_ns_) : -1.0;
    m["trigger_s"] = trigger_ns_ >= 0 ? NsToSeconds(trigger_ns_) : -1.0;
    m["command_sent_s"] = commanded_ns_ >= 0 ? NsToSeconds(commanded_ns_) : -1.0;
  }
  return m;
}

}  // namespace swarmsim::reconfig
