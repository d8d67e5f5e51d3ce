// One UAV's part in the distributed take-off (thesis ch. 5), talking only over
// the simulated radio:
//   1. discovery: every UAV broadcasts its id and GNSS ground position; once it
//      has heard the whole swarm (or a timeout passed), each UAV computes the
//      master, the UAV closest to the centre of the ground positions;
//   2. the master assigns the air slots, plans the take-off (procedure,
//      conflict detection, batches) and broadcasts the plan until every UAV
//      has acknowledged it;
//   3. the master releases the plan's steps one by one (GO), each when the
//      previous step's UAVs are in their slots (or, fast-sequential, at SA1);
//      each UAV flies its 3-segment path: vertical to SA1, diagonal to SA2,
//      vertical into the slot, and reports IN_SLOT;
//   4. when every UAV is in its slot the master broadcasts DONE; each UAV hands
//      itself to the next phase's module with its slot and the master-candidate
//      order (by distance of the slots to the formation centre, §6.2).
// Every message is repeated each beacon period until what it asks for is seen,
// so that the take-off completes over a lossy channel.
#pragma once

#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "swarmsim/agent/agent.h"
#include "swarmsim/takeoff/plan.h"
#include "swarmsim/takeoff/takeoff_agent_params.h"
#include "swarmsim/takeoff/takeoff_messages.h"

namespace swarmsim::takeoff {

/// One UAV's take-off agent.
class TakeoffAgent : public agent::Agent {
 public:
  explicit TakeoffAgent(const TakeoffAgentParams& params) : params_(params) {}

  void Step(const agent::Tick& tick, agent::Actions& act) override;
  bool Done() const override { return stage_ == Stage::kDone; }
  /// Role, step, times; the master adds the plan's figures.
  nlohmann::json Metrics() const override;

 private:
  enum class Stage { kGround, kClimb, kDiagonal, kFinal, kInSlot, kDone };

  void Handle(const Message& m);
  void Elect(const agent::Tick& tick, agent::Actions& act);
  void MakePlan(const agent::Tick& tick, agent::Actions& act);
  void Release(const agent::Tick& tick, agent::Actions& act);
  void Fly(const agent::Tick& tick, agent::Actions& act);
  void Beacon(const agent::Tick& tick, agent::Actions& act);
  std::vector<Message> BeaconMessages() const;
  bool Reached(const agent::OwnState& own, const Vec3& vertex) const;  // a path vertex
  bool StepComplete(int step) const;

  TakeoffAgentParams params_;
  std::int32_t id_ = 0;
  bool started_ = false;
  TimeNs t_start_ns_ = 0;
  TimeNs next_beacon_ns_ = 0;
  Vec3 ground_{};                       // own ground position (the planners' point type)
  std::map<std::int32_t, Vec3> heard_;  // announced ground positions, by UAV id (self included)
  bool elected_ = false;
  bool master_ = false;

  // The plan, as every UAV holds it.
  std::map<std::int32_t, PlanEntry> plan_;  // by UAV id
  std::set<std::uint16_t> chunks_;
  std::uint16_t chunk_count_ = 0;
  std::uint8_t release_ = 0;
  std::uint16_t steps_ = 0;
  bool have_plan_ = false;
  std::optional<std::uint16_t> released_;  // highest step allowed to fly (GO seen)
  bool done_heard_ = false;

  // The master's bookkeeping.
  std::vector<Message> plan_messages_;
  std::vector<std::vector<std::int32_t>> step_members_;
  std::set<std::int32_t> acked_, at_sa1_, in_slot_;
  TimeNs go_ns_ = -1, complete_ns_ = -1;
  nlohmann::json plan_metrics_ = nlohmann::json::object();

  // This UAV's flight.
  Stage stage_ = Stage::kGround;
  FlightPath path_{};
  bool at_sa1_reported_ = false;
  TimeNs in_slot_ns_ = -1;
};

}  // namespace swarmsim::takeoff
