// swarmsim engine: the swarm physics library (ODE rigid bodies, autopilots,
// sensors, wind, batteries, terrain, buildings, faults). No LCM here: the
// `swarmsim-engine` main drives this API once per exchange step:
//   1. ApplyCommand(...) / InjectFault(...) for the inputs of the previous step,
//   2. Step(t_end_ns),
//   3. Truth()/Estimate() for every UAV, DrainEvents(), publish.
// Deterministic: same config + specs + seed + call sequence => bit-identical
// states and events. Physics ticks are at k * dt (dt = 1/physics_rate_hz); a
// Step runs every tick with k*dt <= t_end_ns. A command or fault applied
// between Steps acts from TimeNs() (the last tick) on, so two runs that apply
// the same inputs at the same TimeNs() are bit-identical however the time line
// is cut into exchange steps (with 10 ms windows and 4 ms ticks, TimeNs() lags
// the window boundary by 0 or 2 ms).
// Threading: a Swarm is used from one thread at a time; several Swarms may
// live in one process (each keeps its own ODE random state), but ODE's global
// initialisation means they must not be stepped concurrently.
// Units and frames: see swarmsim/core/vec.h; equations and defaults: docs/engine.md.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "swarmsim/engine/command.h"
#include "swarmsim/engine/engine_config.h"
#include "swarmsim/engine/event.h"
#include "swarmsim/engine/fault.h"
#include "swarmsim/engine/state.h"
#include "swarmsim/engine/uav_index.h"

namespace swarmsim::engine {

// The whole simulated swarm in one ODE world.
class Swarm {
 public:
  // Builds the world. Throws std::invalid_argument on an invalid config/spec.
  Swarm(const EngineConfig& config, const std::vector<UavSpec>& uavs, std::uint64_t seed);
  ~Swarm();
  Swarm(const Swarm&) = delete;
  Swarm& operator=(const Swarm&) = delete;

  // Advances physics through every tick at or before t_end_ns (>= TimeNs()).
  void Step(std::int64_t t_end_ns);
  // Sim time of the last physics tick, ns.
  std::int64_t TimeNs() const;
  // Physics step, ns.
  std::int64_t PhysicsStepNs() const;
  // Number of UAVs.
  int Size() const;

  // Applies a command from `module` to `uav` at the current time; also emits
  // kCommandAccepted or kCommandRejected (no event for a non-existent uav,
  // reason kNoSuchUav). Non-owner commands are counted in the UAV's metrics.
  CommandResult ApplyCommand(std::string_view module, UavIndex uav, const Command& command);
  // Hands `uav` to `module` (phase change); throws std::out_of_range on a bad index.
  void SetOwner(UavIndex uav, std::string module);
  // The module that owns `uav`.
  const std::string& Owner(UavIndex uav) const;

  // Schedules a fault (fires at the next tick if already due); emits kFault when
  // it fires. Throws std::out_of_range / std::invalid_argument on a bad uav/motor.
  void InjectFault(const Fault& fault);

  // Ground truth (for logs and metrics only).
  UavState Truth(UavIndex uav) const;
  // What the UAV itself knows (GNSS/baro estimate); what agents may see.
  UavState Estimate(UavIndex uav) const;
  // Events since the last call, in deterministic order.
  std::vector<Event> DrainEvents();

  // Metrics of one UAV so far.
  UavMetrics Metrics(UavIndex uav) const;
  // Swarm-wide metrics so far: UAV-UAV collisions and near misses by pair, minimum separation.
  SwarmMetrics Totals() const;
  // Minimum separation between any two UAVs seen so far (inf if never below near_miss_distance_m).
  double MinSeparationM() const;
  // Terrain height under (x, y), m (DEM bilinear or flat ground).
  double TerrainHeightM(double x_m, double y_m) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;  // ODE/SUNDIALS state lives here only
};

}  // namespace swarmsim::engine
