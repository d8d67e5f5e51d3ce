// One UAV's part in the mid-air reconfiguration (thesis §7.1.1, Fig. 7.1),
// talking only over the simulated radio:
//   1. hand-over: a module (take-off, MUSCOP) hands the UAV over with the
//      master-candidate order; the first candidate is the master; every slave
//      broadcasts Ready with its GNSS position;
//   2. analysis: once every UAV is heard (and the trigger time has come, or with
//      trigger_on_command the "reconfigure" command on the bus has arrived) the
//      master assigns the slots of the new formation, centred on the swarm's
//      current centroid (KMA or random, approaches A-D), and the layers
//      (Algorithm 7.1); it sends each slave its Target (x, y, Δz) until the
//      slave's TargetAck;
//   3. mobility: the master broadcasts Stage 1 (Move_Z), 2 (Move_XY),
//      3 (Move_Z_Initial), each once every UAV acknowledged the previous stage's
//      move (StageAck) and the master finished its own, then Stage 4 (done);
//   4. end: Stage 4 names the moment the swarm leaves (done_broadcast later), so
//      that every UAV hands itself to the next module with its new slot and the
//      new master-candidate order, or lands in its slot, at the same time.
// Every message repeats each beacon period until what it asks for is seen.
// There is no resilience: the thesis's protocol waits for every UAV.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "swarmsim/agent/agent.h"
#include "swarmsim/agent/message_counts.h"
#include "swarmsim/core/enum_table.h"
#include "swarmsim/reconfig/plan.h"
#include "swarmsim/reconfig/reconfig_agent_params.h"
#include "swarmsim/reconfig/reconfig_messages.h"

namespace swarmsim::reconfig {

/// Where a reconfiguration agent is in the protocol (its metrics' `phase`).
enum class AgentPhase {
  kWaiting,  ///< "waiting": not handed over yet
  kGather,   ///< "gather": slaves announce themselves, the master waits for everyone
  kTargets,  ///< "targets": the master's targets are being acknowledged
  kMove,     ///< "move": flying the stages Move_Z, Move_XY, Move_Z_Initial
  kFinish,   ///< "finish": every stage done, waiting for the moment to leave
  kLanding,  ///< "landing": no next module, landing in the new slot
  kDone,     ///< "done": handed on, or landed and disarmed
};
/// Names of AgentPhase: "waiting", "gather", ..., "done".
const EnumTable<AgentPhase>& AgentPhaseNames();

/// One UAV's reconfiguration agent.
class ReconfigAgent : public agent::Agent {
 public:
  explicit ReconfigAgent(const ReconfigAgentParams& params) : params_(params) {}

  /// Receives, runs the protocol step of the current phase, broadcasts the beacon.
  void Step(const agent::Tick& tick, agent::Actions& act) override;
  /// True once the UAV is handed on, or landed and disarmed.
  bool Done() const override { return phase_ == Phase::kDone; }
  /// Phase, role, target, stage times; the master adds the plan and the stage round times.
  nlohmann::json Metrics() const override;

 private:
  using Phase = AgentPhase;

  void Handle(const Message& m);
  void Begin(const agent::Tick& tick, agent::Actions& act);
  void Analyse(const agent::Tick& tick, agent::Actions& act);
  void StartStage(std::uint8_t stage, TimeNs t_ns, agent::Actions& act);
  void Move(const agent::Tick& tick, agent::Actions& act);
  void Finish(const agent::Tick& tick, agent::Actions& act);
  void Beacon(const agent::Tick& tick, agent::Actions& act);
  std::vector<Message> BeaconMessages() const;
  void Send(TimeNs t_ns, Message m, agent::Actions& act);
  void Command(TimeNs t_ns, uav_command_t command, agent::Actions& act);
  bool Reached(const agent::Tick& tick, const swarmsim::Vec3& target) const;
  bool IsMaster() const { return master_ == id_; }

  ReconfigAgentParams params_;
  std::int32_t id_ = 0;
  bool started_ = false;
  Phase phase_ = Phase::kWaiting;
  TimeNs next_beacon_ns_ = 0;
  TimeNs command_ns_ = -kNsPerS;                        // when the last autopilot command was sent
  swarmsim::Vec3 position_m_ = swarmsim::Vec3::Zero();  // latest own estimate
  std::optional<agent::HandOver> pending_;              // hand-over received, not yet owned
  nlohmann::json pass_on_ = nlohmann::json::object();   // hand-over detail for the next module
  std::vector<std::int32_t> candidates_;                // master candidates as handed over
  std::int32_t master_ = -1;

  // This UAV's target.
  bool have_target_ = false;
  swarmsim::Vec3 start_m_ = swarmsim::Vec3::Zero();   // where Move_Z began
  swarmsim::Vec3 target_m_ = swarmsim::Vec3::Zero();  // slot, at the start altitude
  double dz_m_ = 0;
  swarmsim::Vec2 slot_offset_m_ = swarmsim::Vec2::Zero();
  std::vector<std::int32_t> new_candidates_;
  std::uint8_t stage_ = 0;          // stage being flown / last flown (0 none, 4 done)
  std::uint8_t pending_stage_ = 0;  // slave: highest Stage heard from the master
  TimeNs leave_ns_ = -1;            // when the swarm leaves the module (from Stage 4)
  swarmsim::Vec3 goal_m_ = swarmsim::Vec3::Zero();  // where the current stage's move ends
  bool stage_done_ = false;                         // own move of stage_ finished
  std::array<TimeNs, kStages + 1> stage_start_ns_{-1, -1, -1, -1};  // own move start per stage
  std::array<double, kStages> own_stage_s_{-1, -1, -1};

  // The master's bookkeeping.
  std::map<std::int32_t, swarmsim::Vec3> positions_m_;  // Ready positions, by UAV
  std::map<std::int32_t, Message> targets_;             // Target message, by UAV
  std::set<std::int32_t> target_acked_;
  std::set<std::int32_t> stage_acked_;
  TimeNs trigger_ns_ = -1, planned_ns_ = -1, targets_done_ns_ = -1, done_ns_ = -1;
  TimeNs commanded_ns_ = -1;  // when the "reconfigure" bus command was sent [ns]
  std::array<double, kStages> stage_s_{-1, -1, -1};  // Stage s sent -> every ack in [s]
  nlohmann::json plan_metrics_ = nlohmann::json::object();

  // Messages broadcast and received, by type.
  agent::MessageCounts<MessageType> sent_{MessageTypeNames()}, received_{MessageTypeNames()};
};

}  // namespace swarmsim::reconfig
