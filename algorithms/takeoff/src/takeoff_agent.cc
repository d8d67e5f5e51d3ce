#include "swarmsim/takeoff/takeoff_agent.h"

#include <time.h>

#include <algorithm>
#include <cmath>

#include "swarmsim/agent/commands.h"
#include "swarmsim/core/angles.h"
#include "swarmsim/formation/ground_layout.h"
#include "swarmsim/formation/groups.h"
#include "swarmsim/uav_state_t.hpp"

namespace swarmsim::takeoff {

namespace {

double ThreadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return NsToSeconds(static_cast<TimeNs>(ts.tv_sec) * kNsPerS + ts.tv_nsec);
}

}  // namespace

void TakeoffAgent::Handle(const Message& m) {
  switch (m.type) {
    case MessageType::kHello:
      if (!elected_) heard_[m.sender] = m.ground_m;
      break;
    case MessageType::kPlan:
      if (have_plan_) break;
      chunk_count_ = m.chunks;
      release_ = m.release;
      steps_ = m.steps;
      chunks_.insert(m.chunk);
      for (const PlanEntry& e : m.entries) plan_[e.uav] = e;
      have_plan_ = chunks_.size() == chunk_count_;
      break;
    case MessageType::kPlanAck:
      acked_.insert(m.sender);
      break;
    case MessageType::kGo:
      released_ = std::max<std::uint16_t>(released_.value_or(0), m.released_step);
      break;
    case MessageType::kAtSa1:
      at_sa1_.insert(m.sender);
      break;
    case MessageType::kInSlot:
      in_slot_.insert(m.sender);
      at_sa1_.insert(m.sender);
      break;
    case MessageType::kDone:
      done_heard_ = true;
      break;
  }
}

void TakeoffAgent::Elect(const agent::Tick& tick, agent::Actions& act) {
  if (elected_ || have_plan_) return;
  const bool everyone = static_cast<int>(heard_.size()) == params_.uav_count;
  if (!everyone && tick.t_begin_ns - t_start_ns_ < params_.discovery_timeout_ns) return;
  std::vector<Vec3> ground;
  std::vector<std::int32_t> ids;
  for (const auto& [id, p] : heard_) {
    ids.push_back(id);
    ground.push_back(p);
  }
  elected_ = true;
  const std::int32_t master = ids[static_cast<std::size_t>(MasterUav(ground))];
  master_ = master == id_;
  act.Event(tick.t_begin_ns, "takeoff_discovered", {{"heard", ids.size()}, {"master", master}});
  if (master_) MakePlan(tick, act);
}

void TakeoffAgent::MakePlan(const agent::Tick& tick, agent::Actions& act) {
  const double cpu_start = ThreadCpuSeconds();
  std::vector<Vec3> ground;
  std::vector<std::int32_t> ids;
  for (const auto& [id, p] : heard_) {
    ids.push_back(id);
    ground.push_back(p);
  }
  formation::FormationParams air_params = params_.air;
  air_params.count = static_cast<int>(ground.size());
  air_params.heading_rad = DegToRad(params_.heading_deg);
  const swarmsim::Vec3 centre = formation::Centroid(ground);
  air_params.centre = swarmsim::Vec3(centre.x(), centre.y(), 0.0);
  const std::vector<Vec3> air = formation::MakeGroupedFormation(
      air_params, params_.air_groups, params_.air_groups > 1 ? params_.air_group_distance_m : 0.0);
  assignment::AssignmentParams assign;
  assign.method = params_.assignment;
  assignment::AssignmentResult slots = assignment::Assign(ground, air, assign);
  TakeoffParams plan_params = params_.plan;
  plan_params.master_uav = static_cast<int>(std::find(ids.begin(), ids.end(), id_) - ids.begin());
  TakeoffPlan plan = PlanTakeoff(ground, air, slots.slot_of_uav, plan_params);
  const double planning_cpu_s = ThreadCpuSeconds() - cpu_start;

  // Master candidates: by distance of the slot to the formation centre (its first slot), then id.
  const swarmsim::Vec3 formation_centre{centre.x(), centre.y(), params_.air.altitude_m};
  std::vector<std::size_t> order(ids.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  auto slot_of = [&](std::size_t i) { return air[static_cast<std::size_t>(slots.slot_of_uav[i])]; };
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return (slot_of(a) - formation_centre).norm() < (slot_of(b) - formation_centre).norm();
  });
  std::vector<PlanEntry> entries(ids.size());
  for (std::size_t rank = 0; rank < order.size(); ++rank)
    entries[order[rank]].rank = static_cast<std::uint16_t>(rank);
  step_members_.assign(plan.steps.size(), {});
  for (std::size_t s = 0; s < plan.steps.size(); ++s) {
    for (int i : plan.steps[s]) {
      entries[static_cast<std::size_t>(i)].step = static_cast<std::uint16_t>(s);
      step_members_[s].push_back(ids[static_cast<std::size_t>(i)]);
    }
  }
  for (std::size_t i = 0; i < ids.size(); ++i) {
    entries[i].uav = ids[i];
    entries[i].slot_m = slot_of(i);
  }
  const auto chunks =
      static_cast<std::uint16_t>((entries.size() + kEntriesPerChunk - 1) / kEntriesPerChunk);
  for (std::uint16_t c = 0; c < chunks; ++c) {
    Message m;
    m.type = MessageType::kPlan;
    m.sender = id_;
    m.chunk = c;
    m.chunks = chunks;
    m.release = plan.release == Release::kPreviousAtSa1 ? 1 : 0;
    m.steps = static_cast<std::uint16_t>(plan.steps.size());
    const std::size_t begin = static_cast<std::size_t>(c) * kEntriesPerChunk;
    m.entries.assign(
        entries.begin() + static_cast<long>(begin),
        entries.begin() + static_cast<long>(std::min(entries.size(), begin + kEntriesPerChunk)));
    Handle(m);
    plan_messages_.push_back(std::move(m));
  }
  acked_.insert(id_);
  plan_metrics_ = {{"uavs", ids.size()},
                   {"procedure", ProcedureNames().Name(plan.procedure)},
                   {"steps", plan.steps.size()},
                   {"conflicts", plan.conflicts.size()},
                   {"recursive_batches", plan.batching.recursive_batches},
                   {"dsatur_batches", plan.batching.dsatur_batches},
                   {"total_distance_m", slots.report.total_distance_m},
                   {"potential_collisions", slots.report.potential_collisions},
                   {"planning_cpu_s", planning_cpu_s}};
  nlohmann::json event = plan_metrics_;
  event.erase("planning_cpu_s");  // wall-clock figures stay out of the event log
  act.Event(tick.t_begin_ns, "takeoff_plan", event);
}

bool TakeoffAgent::StepComplete(int step) const {
  for (std::int32_t uav : step_members_[static_cast<std::size_t>(step)]) {
    if (!(release_ == 1 ? at_sa1_.count(uav) : in_slot_.count(uav))) return false;
  }
  return true;
}

void TakeoffAgent::Release(const agent::Tick& tick, agent::Actions& act) {
  if (!master_ || !have_plan_ || complete_ns_ >= 0) return;
  if (!released_) {
    if (acked_.size() < plan_.size()) return;
    released_ = 0;
    go_ns_ = tick.t_begin_ns;
    act.Event(tick.t_begin_ns, "takeoff_step_released", {{"step", 0}});
  }
  while (*released_ + 1 < steps_ && StepComplete(*released_)) {
    released_ = *released_ + 1;
    act.Event(tick.t_begin_ns, "takeoff_step_released", {{"step", *released_}});
  }
  if (in_slot_.size() == plan_.size()) {
    complete_ns_ = tick.t_begin_ns;
    plan_metrics_["takeoff_time_s"] = NsToSeconds(complete_ns_ - go_ns_);
    act.Event(tick.t_begin_ns, "takeoff_complete",
              {{"takeoff_time_s", plan_metrics_["takeoff_time_s"]}, {"uavs", plan_.size()}});
  }
}

bool TakeoffAgent::Reached(const agent::OwnState& own, const Vec3& vertex) const {
  return own.mode == uav_state_t::MODE_HOLD &&
         (own.position_m - vertex).norm() < params_.arrival_tolerance_m;
}

void TakeoffAgent::Fly(const agent::Tick& tick, agent::Actions& act) {
  const agent::OwnState& own = tick.own;
  const auto mine = plan_.find(id_);
  if (!have_plan_ || mine == plan_.end()) return;
  const TimeNs t = tick.t_begin_ns;
  switch (stage_) {
    case Stage::kGround: {
      if (!released_ || *released_ < mine->second.step) return;
      path_ = MakeFlightPath(ground_, mine->second.slot_m, params_.plan.path);
      uav_command_t takeoff = agent::SimpleCommand(uav_command_t::TAKEOFF);
      takeoff.altitude_m = path_.vertex[1].z() - own.position_m.z();
      act.Command(t, agent::SimpleCommand(uav_command_t::ARM));
      act.Command(t, takeoff);
      stage_ = Stage::kClimb;
      break;
    }
    case Stage::kClimb:
      if (!Reached(own, path_.vertex[1])) return;
      at_sa1_reported_ = true;
      if (master_) at_sa1_.insert(id_);
      act.Command(t, agent::GotoCommand(path_.vertex[2], params_.speed_mps));
      stage_ = Stage::kDiagonal;
      break;
    case Stage::kDiagonal:
      if (!Reached(own, path_.vertex[2])) return;
      act.Command(t, agent::GotoCommand(path_.vertex[3], params_.speed_mps));
      stage_ = Stage::kFinal;
      break;
    case Stage::kFinal: {
      if (!Reached(own, path_.vertex[3])) return;
      stage_ = Stage::kInSlot;
      in_slot_ns_ = t;
      if (master_) in_slot_.insert(id_);
      const swarmsim::Vec3& slot = mine->second.slot_m;
      act.Event(t, "takeoff_in_slot",
                {{"step", mine->second.step}, {"slot_m", {slot.x(), slot.y(), slot.z()}}});
      break;
    }
    case Stage::kInSlot: {
      const bool finished = master_
                                ? complete_ns_ >= 0 && t >= complete_ns_ + params_.done_broadcast_ns
                                : done_heard_;
      if (!finished) return;
      if (!params_.next_module.empty()) {
        agent::HandOver h;
        h.to_module = params_.next_module;
        const swarmsim::Vec3 centre = formation::Centroid([this] {
          std::vector<Vec3> slots;
          for (const auto& [uav, e] : plan_) slots.push_back(e.slot_m);
          return slots;
        }());
        h.slot_m = {mine->second.slot_m.x() - centre.x(), mine->second.slot_m.y() - centre.y(),
                    0.0};
        std::vector<std::pair<std::uint16_t, std::int32_t>> ranked;
        for (const auto& [uav, e] : plan_) ranked.emplace_back(e.rank, uav);
        std::sort(ranked.begin(), ranked.end());
        for (const auto& [rank, uav] : ranked) h.master_candidates.push_back(uav);
        h.detail = {{"formation_centre_m", {centre.x(), centre.y(), params_.air.altitude_m}},
                    {agent::kFormationSpacingKey, params_.air.min_distance_m}};
        act.Hand(t, std::move(h));
      }
      stage_ = Stage::kDone;
      break;
    }
    case Stage::kDone:
      break;
  }
}

std::vector<Message> TakeoffAgent::BeaconMessages() const {
  std::vector<Message> out;
  auto simple = [&](MessageType type) {
    Message m;
    m.type = type;
    m.sender = id_;
    out.push_back(m);
  };
  if (!have_plan_) {
    Message hello;
    hello.type = MessageType::kHello;
    hello.sender = id_;
    hello.ground_m = ground_;
    out.push_back(hello);
    return out;
  }
  if (master_) {
    if (acked_.size() < plan_.size())
      out.insert(out.end(), plan_messages_.begin(), plan_messages_.end());
    if (complete_ns_ >= 0) {
      simple(MessageType::kDone);
    } else if (released_) {
      Message go;
      go.type = MessageType::kGo;
      go.sender = id_;
      go.released_step = *released_;
      out.push_back(go);
    }
    return out;
  }
  if (done_heard_) return out;
  if (!released_) simple(MessageType::kPlanAck);
  if (stage_ >= Stage::kInSlot) {
    simple(MessageType::kInSlot);
  } else if (at_sa1_reported_ && release_ == 1) {
    simple(MessageType::kAtSa1);
  }
  return out;
}

void TakeoffAgent::Beacon(const agent::Tick& tick, agent::Actions& act) {
  while (next_beacon_ns_ < tick.t_end_ns) {
    if (stage_ == Stage::kDone && !(master_ && complete_ns_ >= 0 &&
                                    next_beacon_ns_ < complete_ns_ + params_.done_broadcast_ns)) {
      next_beacon_ns_ += params_.beacon_period_ns;
      continue;
    }
    TimeNs t = std::max(next_beacon_ns_, tick.t_begin_ns);
    for (const Message& m : BeaconMessages()) {
      act.Send(std::min(t, tick.t_end_ns - 1), Encode(m));
      t += 2 * kNsPerMs;  // between the messages of one beacon
    }
    next_beacon_ns_ += params_.beacon_period_ns;
  }
}

void TakeoffAgent::Step(const agent::Tick& tick, agent::Actions& act) {
  const agent::OwnState& own = tick.own;
  if (own.t_ns < 0) return;
  if (!started_) {
    started_ = true;
    id_ = own.id;
    t_start_ns_ = tick.t_begin_ns;
    ground_ = own.position_m;
    heard_[id_] = ground_;
    // Spread the swarm's beacons over the period.
    next_beacon_ns_ =
        tick.t_begin_ns + params_.beacon_period_ns * id_ / std::max(1, params_.uav_count);
  }
  for (const agent::Received& rx : tick.received) {
    if (auto m = Decode(rx.data)) Handle(*m);
  }
  Elect(tick, act);
  Release(tick, act);
  Fly(tick, act);
  Release(tick, act);
  Beacon(tick, act);
}

nlohmann::json TakeoffAgent::Metrics() const {
  nlohmann::json m = {{"master", master_},
                      {"step", plan_.count(id_) ? plan_.at(id_).step : -1},
                      {"in_slot_s", in_slot_ns_ >= 0 ? NsToSeconds(in_slot_ns_) : -1.0}};
  if (master_) m["plan"] = plan_metrics_;
  return m;
}

}  // namespace swarmsim::takeoff
