#include "swarmsim/scenario/run_params.h"

#include <set>

namespace swarmsim::scenario {

const EnumTable<TransportKind>& TransportKindNames() {
  static const EnumTable<TransportKind> table{
      {TransportKind::kAuto, "auto"}, {TransportKind::kShm, "shm"}, {TransportKind::kLcm, "lcm"}};
  return table;
}

const EnumTable<CpuAffinity>& CpuAffinityNames() {
  static const EnumTable<CpuAffinity> table{{CpuAffinity::kAuto, "auto"},
                                            {CpuAffinity::kNone, "none"}};
  return table;
}

const EnumTable<FaultKind>& FaultKindNames() {
  static const EnumTable<FaultKind> table{{FaultKind::kMotorFailure, "motor_failure"},
                                          {FaultKind::kBatteryDepleted, "battery_depleted"},
                                          {FaultKind::kGnssLoss, "gnss_loss"},
                                          {FaultKind::kRadioOff, "radio_off"},
                                          {FaultKind::kRadioOn, "radio_on"}};
  return table;
}

bool IsRadioFault(FaultKind kind) {
  return kind == FaultKind::kRadioOff || kind == FaultKind::kRadioOn;
}

const params::Table<RunParams>& RunTable() {
  using R = RunParams;
  static const auto table =
      params::Table<R>()
          .Text("name", &R::name, "scenario name, for humans")
          .Integer("seed", &R::seed, 0, static_cast<double>(kMaxSeed),
                   "seed of every random stream of the run")
          .Number("duration_s", &R::duration_s, 0.001, 1e7, "simulated time to run");
  return table;
}

const params::Table<CosimParams>& CosimTable() {
  using C = CosimParams;
  static const auto table =
      params::Table<C>()
          .Duration("step_ms", &C::step_ns, params::TimeUnit::kMillis, 0.1, 1000,
                    "exchange step of the lockstep")
          .Number("timeout_s", &C::timeout_s, 0.1, 3600,
                  "a participant silent this long during a step fails the run")
          .Number("startup_timeout_s", &C::startup_timeout_s, 1, 3600,
                  "time every participant has to join")
          .Flag("end_when_done", &C::end_when_done,
                "end the run early once every algorithm module is done")
          .Choice("transport", &C::transport, TransportKindNames(),
                  "bus between the processes: shared memory (this host), LCM over UDP multicast, "
                  "or auto = shm (every participant runs on this host)")
          .Choice("cpu_affinity", &C::cpu_affinity, CpuAffinityNames(),
                  "auto = pin the coordinator and the participants to the CPUs the run may use, "
                  "balanced by their measured work per step, once the steps hold real work (wall "
                  "time only, never results); none = leave placement to the scheduler (for "
                  "several runs at once)");
  return table;
}

const params::Table<FaultParams>& FaultTable() {
  using F = FaultParams;
  static const auto table =
      params::Table<F>()
          .Integer("uav", &F::uav, 0, 1e6, "UAV id")
          .Required()
          .Choice("kind", &F::kind, FaultKindNames(), "what fails")
          .Required()
          .Number("at_s", &F::at_s, -1, 1e7, "when; -1 = use near_waypoint_m")
          .Number("near_waypoint_m", &F::near_waypoint_m, -1, 1e6,
                  "when the UAV comes within this distance of its go-to target (0 = when the "
                  "go-to completes); -1 = use at_s")
          .Integer("goto_index", &F::goto_index, 0, 1e6,
                   "near_waypoint_m: only during the UAV's N-th go-to command, counted from 1 over "
                   "the run (0 = any)")
          .Text("goto_module", &F::goto_module,
                "goto_index counts only this module's go-tos (muscop: go-to k+1 = mission "
                "waypoint k, whatever the take-off flew before; \"\" = every go-to)");
  return table;
}

std::vector<FaultParams> FaultsOf(const Scenario& scenario) {
  std::vector<FaultParams> faults;
  for (const YAML::Node& f : scenario.resolved["faults"]) faults.push_back(FaultTable().Bind(f));
  return faults;
}

void CheckFaults(CheckContext& c) {
  const YAML::Node faults = c.resolved()["faults"];
  const int uavs = c.resolved()["uavs"]["count"].as<int>();
  std::set<std::string> modules;
  for (const YAML::Node& m : c.resolved()["modules"]) modules.insert(m["name"].as<std::string>());
  for (std::size_t i = 0; i < faults.size(); ++i) {
    const FaultParams f = FaultTable().Bind(faults[i]);
    const std::string at = "faults[" + std::to_string(i) + "].";
    if (f.uav >= uavs) {
      c.Error(at + "uav",
              "no UAV " + std::to_string(f.uav) + " (uavs.count is " + std::to_string(uavs) + ")");
    }
    const bool timed = f.at_s >= 0, near = f.near_waypoint_m >= 0;
    if (timed == near) c.Error(at + "at_s", "give exactly one of at_s and near_waypoint_m");
    if (near && IsRadioFault(f.kind))
      c.Error(at + "near_waypoint_m", "radio faults take at_s only");
    if (!f.goto_module.empty() && !modules.contains(f.goto_module)) {
      c.Error(at + "goto_module", "no module named '" + f.goto_module + "' in modules");
    }
  }
}

}  // namespace swarmsim::scenario
