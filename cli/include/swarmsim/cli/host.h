// What a run takes from the machine it runs on: the programs' folder, a fresh run
// id, a free UDP port and the environment. Everything else in a run plan is computed
// from the scenario and the options (run_plan.h); these are its only impure inputs.
#pragma once

#include <string>

#include "swarmsim/cli/run_plan.h"

namespace swarmsim::cli {

/// The directory holding the running executable (e.g. build/bin); "." if unknown.
std::string ExecutableDir();

/// A fresh run id: 8 lower-case hex digits from std::random_device.
std::string NewRunId();

/// A UDP port no socket on this host is bound to right now. Throws
/// std::runtime_error when there is none.
int FreeUdpPort();

/// The process environment (std::getenv).
std::optional<std::string> HostEnv(const std::string& name);

/// The plan inputs of this process: ExecutableDir(), NewRunId(), HostEnv, FreeUdpPort.
PlanEnvironment HostEnvironment();

}  // namespace swarmsim::cli
