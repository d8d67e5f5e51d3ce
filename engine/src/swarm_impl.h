// Private state of swarmsim::engine::Swarm (the "data" of the whole swarm).
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "autopilot.h"
#include "battery_bank.h"
#include "gauss_markov.h"
#include "ode_world.h"
#include "proximity.h"
#include "rotors.h"
#include "swarmsim/core/random.h"
#include "swarmsim/engine/swarm.h"
#include "terrain.h"

namespace swarmsim::engine {

// Precomputed per airframe type.
struct VehicleModel {
  VehicleParams params;
  RotorModel rotors;
  AutopilotModel autopilot;
};

// Everything that changes for one UAV.
struct Uav {
  int vehicle = 0;
  std::string owner;
  // Status.
  FlightMode mode = FlightMode::kDisarmed;
  bool armed = false;
  bool landed = true;
  bool failed = false;
  bool crashed = false;
  bool touched_down = false;
  double touchdown_timer_s = 0.0;
  bool in_terrain_contact = false;  // any terrain/roof contact this tick
  // Active command.
  bool has_command = false;
  std::uint64_t command_id = 0;
  CommandType command = CommandType::kHold;
  Vec3 goto_target_m = Vec3::Zero();
  bool goto_active = false;
  int goto_count = 0;       // go-to commands accepted so far (fault trigger goto_index)
  int goto_arrivals = 0;    // go-to commands completed so far (fault trigger at 0 m)
  std::string goto_module;  // module that issued the active (or last) go-to
  std::map<std::string, int> module_gotos;     // go-tos accepted per issuing module
  std::map<std::string, int> module_arrivals;  // go-tos completed, per issuing module
  // Truth (cached from ODE at the start of each tick).
  BodyState truth;
  Vec3 rate_body_rad_s = Vec3::Zero();
  // Control.
  AutopilotState ap;
  RotorState rotor_state;
  double electrical_power_w = 0.0;
  // Sensors and wind.
  RandomStream gnss_rng, baro_rng, vel_rng, wind_rng;                   // streams.h
  Vec3 gnss_error_m = Vec3::Zero(), velocity_error_m_s = Vec3::Zero();  // interpolated, this tick
  double baro_error_m = 0.0;
  Vec3 gnss_prev_m = Vec3::Zero(), gnss_next_m = Vec3::Zero();  // sensor-rate samples
  Vec3 vel_prev_m_s = Vec3::Zero(), vel_next_m_s = Vec3::Zero();
  SmoothGaussMarkovState gnss_state[3], baro_state;  // smoothed GM states
  double baro_prev_m = 0.0, baro_next_m = 0.0;
  double energy_accum_j = 0.0;  // electrical energy since the last battery update
  bool gnss_fix = true;
  Vec3 last_fix_m = Vec3::Zero();
  Vec3 gust_m_s = Vec3::Zero();
  Vec3 est_position_m = Vec3::Zero(), est_velocity_m_s = Vec3::Zero();  // estimate, every tick
  // Contacts of the previous tick: keys (kind << 24 | other+1), sorted.
  std::vector<std::uint32_t> contacts, new_contacts;
  // Metrics.
  UavMetrics metrics;
};

struct PendingFault {
  Fault fault;
  bool fired = false;
};

struct Swarm::Impl {
  EngineConfig config;
  std::uint64_t seed = 0;
  std::int64_t t_ns = 0;
  std::int64_t dt_ns = 0;
  double dt_s = 0.0;
  std::int64_t tick = 0;
  int proximity_every_ticks = 1;
  int sensor_every_ticks = 1;
  int wind_every_ticks = 1;
  int battery_every_ticks = 1;
  double wind_dt_s = 0.0;
  std::vector<VehicleModel> vehicles;
  std::vector<Uav> uavs;
  std::unique_ptr<OdeWorld> ode;
  std::unique_ptr<BatteryBank> battery;
  std::unique_ptr<Terrain> terrain;
  SmoothGaussMarkovModel gm_gnss_h, gm_gnss_v, gm_baro;
  GaussMarkovModel gm_vel;
  Vec3 mean_wind_m_s = Vec3::Zero();
  double turb_sigma_h = 0.0, turb_sigma_v = 0.0;
  std::vector<PendingFault> faults;
  std::vector<Event> events;
  ProximityGrid grid;
  std::vector<Vec3> prox_points;
  std::vector<std::uint8_t> prox_active;
  std::vector<ClosePair> close_now, close_prev;
  SwarmMetrics totals;  // swarm-wide metrics (pairs counted once)

  Impl(const EngineConfig& cfg, const std::vector<UavSpec>& specs, std::uint64_t seed);

  // Tick phases (swarm_step.cc).
  void Tick();
  void UpdateSensorsAndWind(int i, Uav& u);
  void ControlAndForces(int i, Uav& u);
  void HandleContacts(const std::vector<Contact>& contacts);
  void UpdateBatteries();
  void UpdateProximity();
  // Commands and modes (swarm_commands.cc).
  CommandResult Apply(std::string_view module, UavIndex i, const Command& c);
  void UpdateMode(int i, Uav& u);
  void FireDueFaults();
  void FireFault(const Fault& f);
  void Fail(int i, Uav& u, const std::string& why);
  void Disarm(int i, Uav& u, const std::string& why);
  void CompleteCommand(int i, Uav& u);
  void AbortCommand(int i, Uav& u, const std::string& why);
  // Helpers.
  NavState Nav(const Uav& u) const;
  UavState MakeTruth(int i) const;
  UavState MakeEstimate(int i) const;
  Event MakeEvent(EventType type, int i) const;
  void Emit(Event e) { events.push_back(std::move(e)); }
};

// Validates a config and specs; throws std::invalid_argument "key: problem, allowed".
void ValidateConfig(const EngineConfig& config, const std::vector<UavSpec>& specs);

}  // namespace swarmsim::engine
