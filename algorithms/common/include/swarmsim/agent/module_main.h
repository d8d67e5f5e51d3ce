// The main() of every module program: a module's library builds its agents' host
// from the participant's context (MakeHost), and its src/main.cc is one line:
//
//   int main(int argc, char** argv) {
//     return swarmsim::agent::ModuleMain(argc, argv, swarmsim::takeoff::Descriptor(),
//                                        swarmsim::takeoff::MakeHost);
//   }
//
// The command line, the transport and the error reporting are cosim::ParticipantMain's.
#pragma once

#include <functional>
#include <memory>
#include <string>

#include "swarmsim/agent/agent_host.h"
#include "swarmsim/cosim/participant_main.h"
#include "swarmsim/scenario/module_descriptor.h"

namespace swarmsim::agent {

/// Builds a module's host from the participant's context (its scenario entry is
/// `context.module_entry()`); throws std::invalid_argument / std::runtime_error for
/// parameters the scenario check could not catch (e.g. an unreadable mission file).
using HostFactory =
    std::function<std::unique_ptr<AgentHost>(const cosim::ParticipantContext& context)>;

/// Runs the program of module `descriptor` (its `program`, e.g. "swarmsim-muscop") with the
/// host `make_host` builds; returns the process exit code (cosim::ParticipantMain).
int ModuleMain(int argc, char** argv, const scenario::ModuleDescriptor& descriptor,
               const HostFactory& make_host);

}  // namespace swarmsim::agent
