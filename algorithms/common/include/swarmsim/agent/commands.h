// Builders of the autopilot commands agents send through agent::Actions::Command.
#pragma once

#include <cstdint>

#include "swarmsim/core/vec.h"
#include "swarmsim/uav_command_t.hpp"

namespace swarmsim::agent {

/// A command of `kind` (uav_command_t::ARM, TAKEOFF, HOLD, LAND, ...) with every other field zero.
inline uav_command_t SimpleCommand(std::int8_t kind) {
  uav_command_t c{};
  c.kind = kind;
  return c;
}

/// Fly straight to `target_m` (ENU [m]) at `speed_mps` [m/s] and stop there.
inline uav_command_t GotoCommand(const Vec3& target_m, double speed_mps) {
  uav_command_t c = SimpleCommand(uav_command_t::GOTO);
  CopyTo(target_m, c.target_m);
  c.speed_mps = speed_mps;
  return c;
}

/// Track the ENU velocity `velocity_mps` [m/s] until the next command.
inline uav_command_t VelocityCommand(const Vec3& velocity_mps) {
  uav_command_t c = SimpleCommand(uav_command_t::VELOCITY);
  CopyTo(velocity_mps, c.velocity_mps);
  return c;
}

}  // namespace swarmsim::agent
