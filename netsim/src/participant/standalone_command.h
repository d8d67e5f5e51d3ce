// `swarmsim-netsim standalone TRAFFIC.yaml POSITIONS.csv [--csv FILE]`: the channel
// without the other processes, for channel studies and benchmarks (docs/netsim.md).
#pragma once

namespace swarmsim::netsim {

/// Runs the standalone command; `argv[0]` is "standalone". Returns the exit code.
int StandaloneCommand(int argc, char** argv);

}  // namespace swarmsim::netsim
