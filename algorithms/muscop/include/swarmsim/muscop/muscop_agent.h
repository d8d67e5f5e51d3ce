// One UAV's part in MUSCOP with the resilience mechanism (thesis ch. 6), talking
// only over the simulated radio:
//   1. start: the take-off module hands the UAV over in the air with its slot
//      and the master-candidate order (`start: hand_over`), or the UAVs start
//      on the ground, announce their positions (Hello) and derive slots and
//      candidates from them (`start: ground`);
//   2. setup (§6.1): the master broadcasts Data (its mission fingerprint) until
//      every UAV has answered DataAck, then ReadyToFly until every ReadyToFlyAck,
//      then MoveToWaypoint 0 (on the ground: everyone climbs to waypoint 0);
//   3. flight: each UAV flies its own mission (the user's waypoints plus its
//      formation offset); at waypoint k it reports ReachWaypointAck k; the master
//      releases k+1 (MoveToWaypoint) once every UAV it considers alive reported k;
//   4. resilience (§6.2, Algorithm 6.1): at a waypoint every UAV drops the UAVs it
//      has not heard for TimeToLive; the first alive candidate is the master;
//   5. end: MoveToWaypoint n (n = waypoint count) lands the swarm: the master
//      where it is, the slaves near it (or at their own last waypoint);
//   reconfiguration (thesis §7.1): at waypoint `reconfigure_at_waypoint`, once the
//   next waypoint is released, every UAV hands itself to the reconfiguration
//   module; it comes back with a new slot and master-candidate order and flies
//   on to the released waypoint in the new formation. A "reconfigure" command on
//   the bus (docs/reconfig.md) hands every UAV over at once, hovering, and it
//   comes back to the waypoint it was flying to or holding at.
// Every UAV broadcasts its current message every beacon period, and at once on
// a state change. A UAV whose aircraft failed (motor, battery, GNSS) goes silent.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "swarmsim/agent/agent.h"
#include "swarmsim/agent/message_counts.h"
#include "swarmsim/core/enum_table.h"
#include "swarmsim/muscop/liveness.h"
#include "swarmsim/muscop/mission.h"
#include "swarmsim/muscop/muscop_messages.h"
#include "swarmsim/muscop/muscop_params.h"
#include "swarmsim/muscop/position_book.h"
#include "swarmsim/muscop/terrain_flight.h"
#include "swarmsim/muscop/uav_set.h"

namespace swarmsim::muscop {

/// Where a MUSCOP agent is in the protocol (its metrics' `stage`).
enum class AgentStage {
  kStart,          ///< "start": waiting for the hand-over (or the first state)
  kDiscovery,      ///< "discovery": ground start, announcing the ground position
  kSetup,          ///< "setup": Data / ReadyToFly exchange (§6.1)
  kClimb,          ///< "climb": ground start, climbing to waypoint 0
  kFly,            ///< "fly": flying to the current waypoint
  kAtWaypoint,     ///< "at_waypoint": holding at a waypoint until the next is released
  kToLanding,      ///< "to_landing": slave flying to its landing point near the master
  kLanding,        ///< "landing": descending
  kReconfiguring,  ///< "reconfiguring": handed to the reconfiguration module
  kDone,           ///< "done": landed and disarmed
  kOutOfMission,   ///< "out_of_mission": the aircraft failed (motor, battery, GNSS)
};
/// Names of AgentStage: "start", "discovery", ..., "out_of_mission".
const EnumTable<AgentStage>& AgentStageNames();

/// Fingerprint of a mission (FNV-1a over the waypoints at cm resolution).
std::uint32_t MissionFingerprint(const Mission& mission);

/// One UAV's MUSCOP agent.
class MuscopAgent : public agent::Agent {
 public:
  explicit MuscopAgent(const MuscopParams& params);

  /// Receives, runs the protocol step of the current stage, broadcasts the beacon.
  void Step(const agent::Tick& tick, agent::Actions& act) override;
  /// True once the UAV has landed and disarmed, or left the mission (failure).
  bool Done() const override { return stage_ == Stage::kDone || stage_ == Stage::kOutOfMission; }
  /// Stage, waits per waypoint, message counts, final master and alive list, times.
  nlohmann::json Metrics() const override;

 private:
  using Stage = AgentStage;

  static constexpr int kNoReport = std::numeric_limits<int>::min();  // reached_: no report yet

  void Begin(const agent::Tick& tick, agent::Actions& act);
  void Discover(const agent::Tick& tick, agent::Actions& act);
  void Handle(const agent::Received& rx, const Message& m);
  void Setup(const agent::Tick& tick, agent::Actions& act);
  void StartFlight(TimeNs t_ns, agent::Actions& act);
  void Fly(const agent::Tick& tick, agent::Actions& act);
  void AtWaypoint(const agent::Tick& tick, agent::Actions& act);
  void Leave(const agent::Tick& tick, agent::Actions& act);
  void Land(const agent::Tick& tick, agent::Actions& act);
  void Resume(const agent::Tick& tick, agent::Actions& act);
  void TakeCommands(const agent::Tick& tick, agent::Actions& act);
  void ReconfigureOnCommand(const agent::Tick& tick, agent::Actions& act);
  void HandToReconfiguration(TimeNs t_ns, int resume_waypoint, agent::Actions& act);
  bool IsMaster() const;
  // Takes slot `slot_m` under the first of candidates_ (itself if there is none): the own
  // waypoints follow the slot. Logs `event` with `detail` plus the master and the slot.
  void TakeSlot(TimeNs t_ns, const Vec3& slot_m, const char* event, nlohmann::json detail,
                agent::Actions& act);
  void Report(std::int32_t uav, int waypoint);  // raises reached_[uav] to waypoint (from 0)
  std::optional<Message> Current() const;
  void Send(TimeNs t_ns, const Message& m, agent::Actions& act);
  void Beacon(const agent::Tick& tick, agent::Actions& act);
  void Command(TimeNs t_ns, uav_command_t command, agent::Actions& act);
  bool Reached(const agent::Tick& tick, const Vec3& target) const;
  void FlyTo(TimeNs t_ns, const Vec3& target, agent::Actions& act);  // go-to or terrain following
  double AltitudeError(const Vec3& target) const;  // own z minus the target's (or above ground)

  MuscopParams params_;
  std::uint32_t fingerprint_ = 0;
  std::int32_t id_ = 0;
  Stage stage_ = Stage::kStart;
  TimeNs t_start_ns_ = 0;
  TimeNs next_beacon_ns_ = 0;
  TimeNs command_ns_ = -kNsPerS;    // when the last autopilot command was sent
  Vec3 position_m_ = Vec3::Zero();  // latest own estimate

  // Formation and roles.
  std::optional<agent::HandOver> pending_;  // hand-over received, not yet owned
  Vec3 slot_m_ = Vec3::Zero();              // offset from the formation centre
  double formation_spacing_m_ = 0.0;        // smallest slot distance (0 = unknown)
  std::vector<std::int32_t> candidates_;    // master candidates (setup order)
  std::vector<Vec3> waypoints_m_;           // own mission
  std::optional<Liveness> live_;            // from the start of the flight
  std::int32_t master_ = -1;                // current master, as this UAV sees it
  PositionBook positions_m_;                // last reported, by UAV id

  // Setup.
  bool data_heard_ = false, rtf_heard_ = false;
  UavSet data_acked_, rtf_acked_;  // UAVs that acknowledged Data, ReadyToFly (by id)

  // Flight.
  int current_ = 0;             // waypoint flown to / held
  int released_ = -1;           // highest MoveToWaypoint known
  int last_reached_ = -1;       // own last reached waypoint
  std::vector<int> reached_;    // last reported waypoint by UAV id (kNoReport: none)
  std::vector<double> wait_s_;  // per waypoint, -1 = not waited
  TimeNs arrived_ns_ = 0;
  TimeNs flight_start_ns_ = -1, land_ns_ = -1, landed_ns_ = -1;
  Vec3 landing_target_m_ = Vec3::Zero();
  std::vector<std::int32_t> dropped_;
  int master_changes_ = 0;
  std::string out_reason_;
  bool reconfigured_ = false;  // handed to the reconfiguration module once
  TimeNs commanded_ns_ = -1;   // a "reconfigure" bus command pending since [ns]

  std::optional<TerrainFlight> terrain_;  // set when terrain following is on

  // Messages broadcast and received, by type.
  agent::MessageCounts<MessageType> sent_{MessageTypeNames()}, received_{MessageTypeNames()};
};

}  // namespace swarmsim::muscop
