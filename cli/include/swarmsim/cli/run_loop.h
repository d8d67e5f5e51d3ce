// The coordinator loop of one run: drives the lockstep of a planned run whose
// participants a Launcher started, hands every completed step to the outputs, the
// report and the progress line, places the processes on CPUs (cosim.cpu_affinity:
// auto, cosim/cpu_placement.h), and at the end, or on a failure, stops the
// participants and finishes the outputs.
#pragma once

#include <functional>
#include <memory>

#include "swarmsim/cli/launcher.h"
#include "swarmsim/cli/run_outputs.h"
#include "swarmsim/cli/run_plan.h"
#include "swarmsim/cli/run_summary.h"
#include "swarmsim/cosim/transport.h"

namespace swarmsim::cli {

/// What the loop asks of its caller while it runs.
struct LoopHooks {
  /// A signal number that asks the run to stop (e.g. SIGINT), 0 for none; asked
  /// between bus polls. Null: never.
  std::function<int()> pending_signal;
  /// How to show progress on stderr (resolved: not kAuto).
  ProgressMode progress = ProgressMode::kNone;
};

/// The bus of `plan` for its coordinator: shared memory (after removing the segments
/// of runs whose coordinator died) or LCM, behind --bus-loss's LossyTransport when
/// `plan.bus_loss` > 0; LCM is wrapped in a ChunkedTransport (`plan.bus_chunk_bytes`).
std::unique_ptr<cosim::Transport> MakeCoordinatorTransport(const RunPlan& plan);

/// Runs `plan` to its end over `transport` (whose participants `launcher` runs),
/// filling `report` (steps, sim time, wall time, busy time, CPUs, events, metrics)
/// and rewriting run.json with it (status "running") every second of wall time.
/// When it returns or throws, the participants have stopped and `outputs` is
/// finished. Throws cosim::RunFailure naming the failed participant ("" for a
/// signal: "interrupted by Interrupt"; a participant that exits: "<name> exited with
/// code 3"), OutputError (core/output_file.h) when an output cannot be written.
void DriveRun(const RunPlan& plan, cosim::Transport& transport, Launcher& launcher,
              RunOutputs& outputs, RunReport& report, const LoopHooks& hooks);

}  // namespace swarmsim::cli
