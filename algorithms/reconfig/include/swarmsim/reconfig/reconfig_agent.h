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

#include "reconfig_messages.h"
#include "swarmsim/agent/agent.h"
#include "swarmsim/formation/formation.h"
#include "swarmsim/reconfig/encounters.h"
#include "swarmsim/reconfig/plan.h"

namespace swarmsim::reconfig {

/// Parameters of the reconfiguration module (scenario `modules[i].params` of module `reconfig`).
struct ReconfigAgentParams {
  int uav_count = 1;                                 ///< swarm size
  formation::Shape shape = formation::Shape::kMesh;  ///< the new formation
  double spacing_m = 10.0;                           ///< its minimum spacing [m]
  double heading_rad = 0.0;                     ///< its axis, counter-clockwise from east [rad]
  ReconfigParams plan;                          ///< approach, sectors, layer step, random seed
  double speed_mps = 5.0;                       ///< Move_XY speed [m/s]
  double vertical_speed_mps = 2.0;              ///< Move_Z, Move_Z_Initial speed [m/s]
  double arrival_tolerance_m = 1.0;             ///< estimate this close to a target = reached [m]
  double collision_distance_m = 5.0;            ///< planned pairs closer than this are counted [m]
  std::int64_t beacon_period_ns = 200'000'000;  ///< repetition period of every message [ns]
  std::int64_t trigger_ns = 0;                  ///< the master plans no earlier than this time [ns]
  bool trigger_on_command = false;  ///< the master plans only after a "reconfigure" bus command
  std::int64_t done_broadcast_ns =
      2'000'000'000;        ///< Stage 4 is repeated this long; then every UAV leaves [ns]
  std::string next_module;  ///< module the UAVs are handed to ("" = land)
};

/// One UAV's reconfiguration agent.
class ReconfigAgent : public agent::Agent {
 public:
  explicit ReconfigAgent(const ReconfigAgentParams& params) : params_(params) {}

  /// Receives, runs the protocol step of the current phase, broadcasts the beacon.
  void Step(const agent::Tick& tick, agent::Actions& act) override;
  /// True once the UAV is handed on, or landed and disarmed.
  bool Done() const override { return phase_ == Phase::kDone; }
  /// Role, target, stage times; the master adds the plan and the stage round times.
  nlohmann::json Metrics() const override;

 private:
  enum class Phase { kWaiting, kGather, kTargets, kMove, kFinish, kLanding, kDone };

  void Handle(const Message& m);
  void Begin(const agent::Tick& tick, agent::Actions& act);
  void Analyse(const agent::Tick& tick, agent::Actions& act);
  void StartStage(std::uint8_t stage, std::int64_t t_ns, agent::Actions& act);
  void Move(const agent::Tick& tick, agent::Actions& act);
  void Finish(const agent::Tick& tick, agent::Actions& act);
  void Beacon(const agent::Tick& tick, agent::Actions& act);
  std::vector<Message> BeaconMessages() const;
  void Send(std::int64_t t_ns, Message m, agent::Actions& act);
  void Command(std::int64_t t_ns, uav_command_t command, agent::Actions& act);
  bool Reached(const agent::Tick& tick, const Vec3& target) const;
  bool IsMaster() const { return master_ == id_; }

  ReconfigAgentParams params_;
  std::int32_t id_ = 0;
  bool started_ = false;
  Phase phase_ = Phase::kWaiting;
  std::int64_t next_beacon_ns_ = 0;
  std::int64_t command_ns_ = -1'000'000'000;           // when the last autopilot command was sent
  Vec3 position_m_ = Vec3::Zero();                     // latest own estimate
  std::optional<agent::HandOver> pending_;             // hand-over received, not yet owned
  nlohmann::json pass_on_ = nlohmann::json::object();  // hand-over detail for the next module
  std::vector<std::int32_t> candidates_;               // master candidates as handed over
  std::int32_t master_ = -1;

  // This UAV's target.
  bool have_target_ = false;
  Vec3 start_m_ = Vec3::Zero();   // where Move_Z began
  Vec3 target_m_ = Vec3::Zero();  // slot, at the start altitude
  double dz_m_ = 0;
  std::array<double, 2> slot_offset_m_{};
  std::vector<std::int32_t> new_candidates_;
  std::uint8_t stage_ = 0;          // stage being flown / last flown (0 none, 4 done)
  std::uint8_t pending_stage_ = 0;  // slave: highest Stage heard from the master
  std::int64_t leave_ns_ = -1;      // when the swarm leaves the module (from Stage 4)
  Vec3 goal_m_ = Vec3::Zero();      // where the current stage's move ends
  bool stage_done_ = false;         // own move of stage_ finished
  std::array<std::int64_t, kStages + 1> stage_start_ns_{-1, -1, -1,
                                                        -1};  // own move start per stage
  std::array<double, kStages> own_stage_s_{-1, -1, -1};

  // The master's bookkeeping.
  std::map<std::int32_t, Vec3> positions_m_;  // Ready positions, by UAV
  std::map<std::int32_t, Message> targets_;   // Target message, by UAV
  std::set<std::int32_t> target_acked_;
  std::set<std::int32_t> stage_acked_;
  std::int64_t trigger_ns_ = -1, planned_ns_ = -1, targets_done_ns_ = -1, done_ns_ = -1;
  std::int64_t commanded_ns_ = -1;  // when the "reconfigure" bus command was sent [ns]
  std::array<double, kStages> stage_s_{-1, -1, -1};  // Stage s sent -> every ack in [s]
  nlohmann::json plan_metrics_ = nlohmann::json::object();

  std::array<int, kMessageTypes> sent_{}, received_{};
};

}  // namespace swarmsim::reconfig
