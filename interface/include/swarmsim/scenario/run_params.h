// The parts of a scenario the interface itself owns: the run (name, seed, length),
// the lockstep (`cosim:`) and the fault schedule (`faults:`, carried out by the
// engine for physical faults and by the channel for radio faults).
#pragma once

#include <string>

#include "swarmsim/core/params.h"
#include "swarmsim/scenario/catalogue.h"

namespace swarmsim::scenario {

/// The largest seed a run takes (`seed:`, `--seed`, `--seed-base`); seeds are 0 to this.
constexpr std::uint64_t kMaxSeed = 9'200'000'000'000'000'000;

/// The run: top-level keys of a scenario.
struct RunParams {
  std::string name;          ///< scenario name, for humans
  std::uint64_t seed = 1;    ///< seed of every random stream of the run
  double duration_s = 60.0;  ///< simulated time to run [s]
};

/// Which bus carries a run.
enum class TransportKind { kAuto, kShm, kLcm };
/// Names of TransportKind: "auto", "shm", "lcm".
const EnumTable<TransportKind>& TransportKindNames();

/// Whether the processes are pinned to CPUs.
enum class CpuAffinity { kAuto, kNone };
/// Names of CpuAffinity: "auto", "none".
const EnumTable<CpuAffinity>& CpuAffinityNames();

/// The lockstep (`cosim:`).
struct CosimParams {
  TimeNs step_ns = 10 * kNsPerMs;   ///< exchange step
  double timeout_s = 3.0;           ///< a participant silent this long fails the run [s]
  double startup_timeout_s = 30.0;  ///< time every participant has to join [s]
  bool end_when_done = true;        ///< end once every algorithm module is done
  TransportKind transport = TransportKind::kAuto;  ///< the bus
  CpuAffinity cpu_affinity = CpuAffinity::kAuto;   ///< CPU placement
};

/// What an injected fault breaks.
enum class FaultKind {
  kMotorFailure,     ///< every rotor of the UAV stops (engine)
  kBatteryDepleted,  ///< the battery is empty: the cut-off stops the motors (engine)
  kGnssLoss,         ///< the GNSS fix is lost: the autopilot lands (engine)
  kRadioOff,         ///< the UAV's radio goes off (channel)
  kRadioOn,          ///< the UAV's radio comes back (channel)
};
/// Names of FaultKind: "motor_failure", "battery_depleted", "gnss_loss", "radio_off", "radio_on".
const EnumTable<FaultKind>& FaultKindNames();
/// True for the faults the radio channel carries out (radio_off, radio_on).
bool IsRadioFault(FaultKind kind);

/// One scheduled fault (`faults[i]`).
struct FaultParams {
  int uav = 0;                                ///< UAV id (required)
  FaultKind kind = FaultKind::kMotorFailure;  ///< what fails (required)
  double at_s = -1.0;                         ///< when [s]; -1 = use near_waypoint_m
  double near_waypoint_m = -1.0;              ///< within this of the go-to target [m]; -1 = at_s
  int goto_index = 0;                         ///< only during the UAV's N-th go-to (0 = any)
  std::string goto_module;                    ///< count only this module's go-tos ("" = all)
};

/// Declarations of the top-level run keys, of `cosim:` and of one `faults:` entry.
const params::Table<RunParams>& RunTable();
const params::Table<CosimParams>& CosimTable();
const params::Table<FaultParams>& FaultTable();

/// The faults of a resolved scenario.
std::vector<FaultParams> FaultsOf(const Scenario& scenario);

/// The whole-scenario check of `faults:`: existing UAVs and modules, exactly one
/// trigger, radio faults at a time only.
void CheckFaults(CheckContext& context);

}  // namespace swarmsim::scenario
