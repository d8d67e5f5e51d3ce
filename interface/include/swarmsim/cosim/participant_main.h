// The main() shared by every participant program (engine, netsim, modules):
// command-line options, the transport, the resolved scenario, error reporting.
//
//   swarmsim-<x> (--shm-bus NAME | --lcm-url URL) --run-id ID --id N --name NAME --scenario FILE
//   --out DIR
//                [--module-index I] [--bus-loss P] [--bus-chunk-bytes N]
//
// The coordinator (`swarmsim run`) passes these; users do not start participants by hand.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "swarmsim/cosim/participant.h"
#include "swarmsim/scenario/scenario.h"

namespace swarmsim::cosim {

/// What a participant program knows when it builds its model.
struct ParticipantContext {
  ParticipantOptions options;   ///< name, id, run id
  scenario::Scenario scenario;  ///< the resolved scenario of the run
  std::string out_dir;          ///< the run's output folder (files may be written here)
  int module_index = -1;        ///< index in `modules:` for algorithm modules, else -1

  /// This module's entry of `modules:` (algorithm modules only; aborts otherwise).
  YAML::Node module_entry() const { return scenario.module(module_index); }
  /// This module's `params:` (algorithm modules only).
  YAML::Node module_params() const { return module_entry()["params"]; }
};

/// Builds the model of a participant program.
using ModelFactory = std::function<std::unique_ptr<Model>(const ParticipantContext&)>;

/// Parses the command line, joins the bus and runs the model until STOP. Returns the
/// process exit code; errors go to stderr as "<program>: error: <what>".
int ParticipantMain(int argc, char** argv, const std::string& program, const ModelFactory& factory);

}  // namespace swarmsim::cosim
