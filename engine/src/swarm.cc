// Swarm construction and the public accessors.
#include "swarmsim/engine/swarm.h"

#include <cmath>
#include <stdexcept>

#include "streams.h"
#include "swarm_impl.h"

namespace swarmsim::engine {

namespace {
constexpr std::uint32_t kTerrainKey = (static_cast<std::uint32_t>(ObstacleKind::kTerrain) << 24);
}  // namespace

Swarm::Impl::Impl(const EngineConfig& cfg, const std::vector<UavSpec>& specs, std::uint64_t seed_in)
    : config(cfg), seed(seed_in) {
  ValidateConfig(config, specs);
  if (config.battery.ocv_table_v_per_cell.empty())
    config.battery.ocv_table_v_per_cell = DefaultLipoOcvTable();
  dt_ns = static_cast<std::int64_t>(std::llround(1e9 / config.physics_rate_hz));
  dt_s = static_cast<double>(dt_ns) * 1e-9;
  proximity_every_ticks = std::max(
      1, static_cast<int>(std::lround(config.physics_rate_hz / config.world.proximity_rate_hz)));
  auto every = [&](double rate_hz) {
    return std::max(1, static_cast<int>(std::lround(config.physics_rate_hz / rate_hz)));
  };
  sensor_every_ticks = every(config.sensors.update_rate_hz);
  wind_every_ticks = every(config.wind.update_rate_hz);
  battery_every_ticks = every(config.battery.update_rate_hz);
  wind_dt_s = wind_every_ticks * dt_s;
  for (const auto& v : config.vehicles)
    vehicles.push_back(
        {v, MakeRotorModel(v, dt_s),
         MakeAutopilotModel(config.autopilot, v, dt_s, every(config.autopilot.position_rate_hz),
                            config.gravity_m_s2, config.air_density_kg_m3)});
  const int n = static_cast<int>(specs.size());
  ode = std::make_unique<OdeWorld>(
      config.gravity_m_s2, config.ode_iterations,
      ContactParams{config.world.contact_friction, config.world.contact_bounce,
                    config.world.contact_rolling_m},
      n);
  terrain = std::make_unique<Terrain>(config.world);
  if (config.world.dem.ncols > 0) {
    ode->AddHeightfield(config.world.dem);
  } else {
    ode->AddGroundPlane(config.world.ground_height_m);
  }
  for (std::size_t b = 0; b < config.world.buildings.size(); ++b)
    ode->AddBuilding(config.world.buildings[b], static_cast<int>(b));

  const auto& sp = config.sensors;
  const double sensor_dt_s = sensor_every_ticks * dt_s;
  const double smooth_s = sp.smoothing_time_constant_s;
  gm_gnss_h = MakeSmoothGaussMarkov(sp.gnss_sigma_horizontal_m, sp.gnss_time_constant_s, smooth_s,
                                    sensor_dt_s);
  gm_gnss_v = MakeSmoothGaussMarkov(sp.gnss_sigma_vertical_m, sp.gnss_time_constant_s, smooth_s,
                                    sensor_dt_s);
  gm_baro = MakeSmoothGaussMarkov(sp.baro_sigma_m, sp.baro_time_constant_s, smooth_s, sensor_dt_s);
  gm_vel = MakeGaussMarkov(sp.velocity_sigma_m_s, sp.velocity_time_constant_s, sensor_dt_s);
  const auto& w = config.wind;
  mean_wind_m_s = Vec3(-w.mean_speed_m_s * std::sin(w.from_direction_rad),
                       -w.mean_speed_m_s * std::cos(w.from_direction_rad), 0.0);
  turb_sigma_h = w.turbulence_sigma_horizontal_m_s >= 0.0
                     ? w.turbulence_sigma_horizontal_m_s
                     : 0.1 * w.mean_speed_m_s / std::pow(0.204, 0.4);
  turb_sigma_v = w.turbulence_sigma_vertical_m_s >= 0.0 ? w.turbulence_sigma_vertical_m_s
                                                        : 0.1 * w.mean_speed_m_s;

  uavs.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    Uav& u = uavs[i];
    const UavSpec& s = specs[i];
    const VehicleModel& vm = vehicles[s.vehicle];
    u.vehicle = s.vehicle;
    u.owner = s.owner;
    const auto entity = static_cast<std::uint64_t>(i);
    u.gnss_rng = RandomStream(seed, StreamComponent::kEngine, EnginePurpose::kGnss, entity);
    u.baro_rng = RandomStream(seed, StreamComponent::kEngine, EnginePurpose::kBaro, entity);
    u.vel_rng = RandomStream(seed, StreamComponent::kEngine, EnginePurpose::kVelocity, entity);
    u.wind_rng = RandomStream(seed, StreamComponent::kEngine, EnginePurpose::kWind, entity);
    SmoothGaussMarkovInit(gm_gnss_h, u.gnss_state[0], u.gnss_rng);
    SmoothGaussMarkovInit(gm_gnss_h, u.gnss_state[1], u.gnss_rng);
    SmoothGaussMarkovInit(gm_gnss_v, u.gnss_state[2], u.gnss_rng);
    SmoothGaussMarkovInit(gm_baro, u.baro_state, u.baro_rng);
    u.gnss_next_m = Vec3(u.gnss_state[0].e2, u.gnss_state[1].e2, u.gnss_state[2].e2);
    u.baro_next_m = u.baro_state.e2;
    // One draw per axis, x first (the order of the stream).
    for (int axis = 0; axis < 3; ++axis) u.vel_next_m_s[axis] = GaussMarkovInit(gm_vel, u.vel_rng);
    u.gnss_error_m = u.gnss_next_m;
    u.baro_error_m = u.baro_next_m;
    u.velocity_error_m_s = u.vel_next_m_s;
    for (int axis = 0; axis < 3; ++axis)
      u.gust_m_s[axis] = (axis < 2 ? turb_sigma_h : turb_sigma_v) * u.wind_rng.Normal();
    // On the ground or a roof if z is at most 5 cm above resting height there.
    const double rest_z =
        terrain->SurfaceBelowM(s.position_m.x(), s.position_m.y(), s.position_m.z()) +
        vm.params.collision_radius_m;
    Vec3 p = s.position_m;
    const bool on_ground = p.z() <= rest_z + 0.05;
    if (on_ground) p.z() = rest_z;
    const Quat q = YawRotation(s.yaw_rad);
    ode->AddBody(vm.params.mass_kg, vm.params.inertia_kg_m2, vm.params.collision_radius_m, p, q);
    u.truth = ode->State(i);
    u.ap.yaw_sp_rad = s.yaw_rad;
    NavState nav;
    nav.position_m = p;
    ResetCarrot(nav, u.ap);
    if (on_ground) {
      ode->SetEnabled(i, false);
      u.contacts = {kTerrainKey};
      u.in_terrain_contact = true;
    } else {
      // Starts flying: armed, holding, rotors at hover speed.
      u.landed = false;
      u.armed = true;
      u.mode = FlightMode::kHold;
      const double w_hover =
          std::sqrt(vm.params.mass_kg * config.gravity_m_s2 / (vm.rotors.count * vm.rotors.kf));
      for (int r = 0; r < vm.rotors.count; ++r) u.rotor_state.w_rad_s[r] = w_hover;
    }
    u.est_position_m = p;
    u.last_fix_m = p;
  }
  battery = std::make_unique<BatteryBank>(config.battery, std::max(1, n));
  for (const Fault& f : config.faults) faults.push_back({f, false});
}

Swarm::Swarm(const EngineConfig& config, const std::vector<UavSpec>& uavs, std::uint64_t seed)
    : impl_(std::make_unique<Impl>(config, uavs, seed)) {}

Swarm::~Swarm() = default;

void Swarm::Step(std::int64_t t_end_ns) {
  if (t_end_ns < impl_->t_ns)
    throw std::invalid_argument("Step: t_end_ns " + std::to_string(t_end_ns) + " is before now " +
                                std::to_string(impl_->t_ns));
  while (impl_->t_ns + impl_->dt_ns <= t_end_ns) impl_->Tick();
}

std::int64_t Swarm::TimeNs() const { return impl_->t_ns; }
std::int64_t Swarm::PhysicsStepNs() const { return impl_->dt_ns; }
int Swarm::Size() const { return static_cast<int>(impl_->uavs.size()); }

CommandResult Swarm::ApplyCommand(std::string_view module, UavIndex uav, const Command& command) {
  return impl_->Apply(module, uav, command);
}

void Swarm::SetOwner(UavIndex uav, std::string module) {
  impl_->uavs.at(static_cast<std::size_t>(uav)).owner = std::move(module);
}

const std::string& Swarm::Owner(UavIndex uav) const {
  return impl_->uavs.at(static_cast<std::size_t>(uav)).owner;
}

void Swarm::InjectFault(const Fault& fault) {
  if (fault.uav < 0 || fault.uav >= Size())
    throw std::out_of_range("InjectFault: uav " + std::to_string(fault.uav) + " out of range");
  const int rotors = impl_->vehicles[impl_->uavs[fault.uav].vehicle].rotors.count;
  if (fault.motor < -1 || fault.motor >= rotors)
    throw std::invalid_argument("InjectFault: motor " + std::to_string(fault.motor) +
                                " is invalid; allowed -1 (all) .. " + std::to_string(rotors - 1));
  if (!(fault.distance_m >= 0.0))
    throw std::invalid_argument("InjectFault: distance_m must be >= 0");
  impl_->faults.push_back({fault, false});
}

UavState Swarm::Truth(UavIndex uav) const {
  if (uav < 0 || uav >= Size())
    throw std::out_of_range("Truth: uav " + std::to_string(uav) + " out of range");
  return impl_->MakeTruth(uav);
}

UavState Swarm::Estimate(UavIndex uav) const {
  if (uav < 0 || uav >= Size())
    throw std::out_of_range("Estimate: uav " + std::to_string(uav) + " out of range");
  return impl_->MakeEstimate(uav);
}

std::vector<Event> Swarm::DrainEvents() {
  std::vector<Event> out;
  out.swap(impl_->events);
  return out;
}

UavMetrics Swarm::Metrics(UavIndex uav) const {
  UavMetrics m = impl_->uavs.at(static_cast<std::size_t>(uav)).metrics;
  m.energy_wh = impl_->battery->EnergyWh(uav);
  return m;
}

SwarmMetrics Swarm::Totals() const { return impl_->totals; }

double Swarm::MinSeparationM() const { return impl_->totals.min_separation_m; }

double Swarm::TerrainHeightM(double x_m, double y_m) const {
  return impl_->terrain->HeightM(x_m, y_m);
}

UavState Swarm::Impl::MakeTruth(int i) const {
  const Uav& u = uavs[i];
  UavState s;
  s.t_ns = t_ns;
  s.position_m = u.truth.position_m;
  s.velocity_m_s = u.truth.velocity_m_s;
  s.attitude = u.truth.attitude;
  s.angular_rate_rad_s = u.rate_body_rad_s;
  s.gnss_altitude_m = u.truth.position_m.z();
  s.gnss_fix = true;
  s.battery_voltage_v = battery->TerminalVoltage(i);
  s.battery_soc = battery->Soc(i);
  s.energy_used_wh = battery->EnergyWh(i);
  s.armed = u.armed;
  s.landed = u.landed;
  s.mode = u.mode;
  return s;
}

UavState Swarm::Impl::MakeEstimate(int i) const {
  const Uav& u = uavs[i];
  UavState s = MakeTruth(i);
  s.position_m = u.est_position_m;
  s.velocity_m_s = u.est_velocity_m_s;
  s.gnss_altitude_m = u.gnss_fix ? u.truth.position_m.z() + u.gnss_error_m.z() : u.last_fix_m.z();
  s.gnss_fix = u.gnss_fix;
  return s;
}

Event Swarm::Impl::MakeEvent(EventType type, int i) const {
  Event e;
  e.t_ns = t_ns;
  e.type = type;
  e.uav = i;
  if (i >= 0 && i < static_cast<int>(uavs.size())) e.position_m = uavs[i].truth.position_m;
  return e;
}

NavState Swarm::Impl::Nav(const Uav& u) const {
  NavState n;
  if (config.autopilot.control_on_estimate) {
    n.position_m = u.est_position_m;
    n.velocity_m_s = u.est_velocity_m_s;
  } else {
    n.position_m = u.truth.position_m;
    n.velocity_m_s = u.truth.velocity_m_s;
  }
  n.attitude = u.truth.attitude;
  n.rate_body_rad_s = u.rate_body_rad_s;
  n.position_valid = u.gnss_fix;
  n.on_ground = u.in_terrain_contact;
  return n;
}

}  // namespace swarmsim::engine
