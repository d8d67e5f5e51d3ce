// A kinematic point-mass swarm that follows autopilot commands with speed and
// acceleration limits. It stands in for the rigid-body engine of issue 3 until
// that lands, with the same bus contract.
//
// Subscribes: COMMANDS. Publishes: SWARM_STATE (every step, at the window's end), EVENTS.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "swarmsim/cosim/participant.h"
#include "swarmsim/sim_event_batch_t.hpp"
#include "swarmsim/uav_command_t.hpp"

namespace swarmsim::engine {

/// Limits of the point-mass autopilot (scenario `engine:`).
struct PointMassParams {
  double physics_hz = 250;     ///< integration rate [Hz]
  double max_speed_mps = 15;   ///< horizontal speed limit [m/s]
  double climb_mps = 2.5;      ///< climb rate limit [m/s]
  double descent_mps = 1.5;    ///< descent rate limit [m/s]
  double accel_mps2 = 2.5;     ///< acceleration limit [m/s^2]
};

/// The swarm as a participant model.
class PointMassEngine : public cosim::Model {
 public:
  /// `ground` gives each UAV's start position (ENU m); `owner` commands every UAV at first.
  PointMassEngine(const PointMassParams& params, std::vector<std::array<double, 3>> ground,
                  std::string owner);

  std::vector<std::string> Subscriptions() const override;
  void Step(const cosim::Window& window, const cosim::Inputs& inputs, cosim::Outbox& out) override;
  /// {"distance_flown_m": [...], "commands_rejected": n}.
  nlohmann::json Metrics() const override;

 private:
  // One UAV's state.
  struct Uav {
    std::array<double, 3> position_m{};   // ENU [m]
    std::array<double, 3> velocity_mps{};  // ENU [m/s]
    std::array<double, 3> target_m{};     // where the current mode goes [m]
    double speed_mps = 0;                  // cruise speed of the current mode [m/s]
    double ground_z_m = 0;                 // ground level below the UAV [m]
    std::int8_t mode = 0;                  // uav_state_t::MODE_*
    std::int64_t command_id = 0;           // command being executed
    std::string owner;                     // module that commands it
    double distance_m = 0;                 // distance flown [m]
  };
  void Apply(std::int64_t t_ns, const uav_command_t& command, sim_event_batch_t& events);
  void Integrate(Uav& uav, std::int32_t id, double dt, std::int64_t t_ns, sim_event_batch_t& events);

  PointMassParams params_;
  std::vector<Uav> uavs_;
  std::int64_t rejected_ = 0;
};

}  // namespace swarmsim::engine
