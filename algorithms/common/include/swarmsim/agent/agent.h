// One agent per UAV: what it may know and what it may do. An agent sees only
// its own UAV's on-board estimate and what its radio received; it acts through
// commands to its own autopilot, radio packets and log events. Agents never
// share memory, even inside one process (AgentHost keeps them apart).
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <vector>

#include "swarmsim/camera_frame_t.hpp"
#include "swarmsim/core/time.h"
#include "swarmsim/core/vec.h"
#include "swarmsim/uav_command_t.hpp"

namespace swarmsim::agent {

/// The on-board view of the agent's own UAV at the end of the previous window.
struct OwnState {
  std::int32_t id = 0;               ///< UAV id
  TimeNs t_ns = -1;                  ///< time of this estimate [ns]; -1 = none yet
  Vec3 position_m = Vec3::Zero();    ///< GNSS position estimate, ENU [m]
  Vec3 velocity_mps = Vec3::Zero();  ///< velocity estimate, ENU [m/s]
  Quat attitude = Quat::Identity();  ///< attitude estimate (IMU), body FLU -> ENU
  double baro_altitude_m = 0;        ///< barometric altitude [m]
  double battery_soc = 1;            ///< state of charge [0, 1]
  std::int8_t mode = 0;              ///< uav_state_t::MODE_*
  bool gnss_valid = true;            ///< GNSS fix present
  bool owned = false;                ///< this module commands the UAV now
};

/// A packet the agent's radio received.
struct Received {
  std::int32_t src;                    ///< sending UAV id
  TimeNs t_tx_ns;                      ///< when the sender enqueued it [ns]
  TimeNs t_rx_ns;                      ///< when its reception ended [ns]
  std::span<const std::uint8_t> data;  ///< payload (valid during the tick)
};

/// Handing the UAV to the next phase's module (thesis: the take-off hands over to MUSCOP).
struct HandOver {
  std::string to_module;       ///< module that commands the UAV from now on
  Vec3 slot_m = Vec3::Zero();  ///< formation slot, offset from the formation centre, ENU [m]
  std::vector<std::int32_t> master_candidates;  ///< UAV ids by distance to the formation centre
  nlohmann::json detail = nlohmann::json::object();  ///< phase-specific data for the next module
};

/// Key of HandOver::detail: the smallest distance between two slots of the formation the
/// UAVs are handed over in [m] (sent by the modules that build formations).
inline constexpr char kFormationSpacingKey[] = "formation_spacing_m";

/// A command to the agent's module from the bus (swarm_command_t, e.g. from a Python module):
/// every agent of the module gets it in the same tick.
struct BusCommand {
  TimeNs t_ns = 0;      ///< when it was sent [ns]
  std::string command;  ///< what to do, one the module accepts (AgentHost)
  nlohmann::json params = nlohmann::json::object();  ///< its parameters
};

/// What an agent does in one window; collected by the host.
class Actions {
 public:
  /// Broadcasts `data` at time `t_ns` (inside the current window), or to `dst` if >= 0.
  void Send(TimeNs t_ns, std::vector<std::uint8_t> data, std::int32_t dst = -1);
  /// Sends `command` (kind and targets filled in) to the agent's own autopilot at `t_ns`.
  void Command(TimeNs t_ns, uav_command_t command);
  /// Logs event `kind` with fields `detail` (a JSON object) at `t_ns`.
  void Event(TimeNs t_ns, std::string kind, nlohmann::json detail = nlohmann::json::object());
  /// Hands the agent's UAV to another module at `t_ns` (the engine switches its owner).
  void Hand(TimeNs t_ns, HandOver hand_over);
  /// Switches the UAV's downward camera on or off at `t_ns` (engine.camera.trigger on_request).
  void Camera(TimeNs t_ns, bool on);
  /// Sends bus command `command` with `params` (a JSON object) to the module named `module`
  /// at `t_ns` (clamped into the window): every agent of that module gets it one step later.
  /// The host logs it as a `command_sent` event.
  void SendCommand(TimeNs t_ns, std::string module, std::string command,
                   nlohmann::json params = nlohmann::json::object());

 private:
  friend class AgentHost;
  struct Packet {
    TimeNs t_ns;
    std::int32_t dst;
    std::vector<std::uint8_t> data;
  };
  struct LoggedEvent {
    TimeNs t_ns;
    std::string kind;
    nlohmann::json detail;
  };
  std::vector<Packet> packets_;
  std::vector<uav_command_t> commands_;
  std::vector<LoggedEvent> events_;
  std::vector<std::pair<TimeNs, HandOver>> hand_overs_;
  std::vector<std::pair<TimeNs, bool>> camera_switches_;
  struct SentCommand {
    TimeNs t_ns;
    std::string module;
    std::string command;
    nlohmann::json params;
  };
  std::vector<SentCommand> sent_commands_;
};

/// The window an agent advances through, and its inputs.
struct Tick {
  TimeNs t_begin_ns;                      ///< window start [ns]
  TimeNs t_end_ns;                        ///< window end, exclusive [ns]
  const OwnState& own;                    ///< own UAV, as estimated at t_begin_ns
  const std::vector<Received>& received;  ///< receptions since the last tick, by time
  const std::vector<HandOver>&
      handed_over;  ///< hand-overs of this UAV to this module since the last tick
  const std::vector<camera_frame_t>&
      frames;  ///< own camera's frames since the last tick, by time (camera hosts)
  const std::vector<BusCommand>& commands;  ///< bus commands to this module since the last tick
};

/// The behaviour of one UAV.
class Agent {
 public:
  virtual ~Agent() = default;
  /// Advances through `tick`; acts through `act`.
  virtual void Step(const Tick& tick, Actions& act) = 0;
  /// True once this agent has finished its part.
  virtual bool Done() const = 0;
  /// This agent's metrics (a JSON object), gathered into the module's metrics.
  virtual nlohmann::json Metrics() const { return nlohmann::json::object(); }
};

}  // namespace swarmsim::agent
