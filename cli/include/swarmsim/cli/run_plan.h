// The run plan: everything `swarmsim run` will do, computed from the validated
// scenario and the command-line options without doing any of it. Which processes
// start (ids, names, programs, every argument, log files), on which bus and why,
// which files the run writes, and how the coordinator drives the lockstep.
//
// PlanRun has no side effects: the machine's part (the programs' folder, the run
// id, a free port, the environment) comes in as a PlanEnvironment (host.h gives
// the real one), so a test can plan any run without starting a process.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "swarmsim/cli/launcher.h"
#include "swarmsim/cli/outputs_section.h"
#include "swarmsim/cli/progress.h"
#include "swarmsim/cli/run_health.h"
#include "swarmsim/cosim/coordinator.h"
#include "swarmsim/scenario/module_descriptor.h"
#include "swarmsim/scenario/run_params.h"
#include "swarmsim/scenario/scenario.h"

namespace swarmsim::cli {

/// Options of `swarmsim run` (its command line).
struct RunOptions {
  std::string scenario_path;          ///< scenario YAML, as given
  std::string out_dir;                ///< output folder ("" = runs/<scenario file stem>)
  std::optional<std::uint64_t> seed;  ///< overrides the scenario's seed
  double realtime_factor = 0;         ///< > 0: pace sim time to wall time x factor
  double bus_loss = 0;                ///< testing: fraction of bus messages every process drops
  std::size_t bus_ring_bytes = 0;     ///< testing: shared-memory ring size [bytes] (0: default)
  std::size_t bus_chunk_bytes = 0;    ///< testing: LCM chunking threshold [bytes] (0: default)
  bool quiet = false;                 ///< no progress line, no summary
  std::vector<std::string> sets;      ///< --set key.path=value, applied before validation
  ProgressMode progress = ProgressMode::kAuto;        ///< how progress is shown (--progress)
  std::optional<scenario::TransportKind> transport;   ///< overrides cosim.transport
  std::optional<scenario::CpuAffinity> cpu_affinity;  ///< overrides cosim.cpu_affinity
  std::vector<HealthCondition> fail_on;  ///< a completed run where one held exits with 3
};

/// The machine's part of a plan.
struct PlanEnvironment {
  std::string bin_dir;      ///< folder of swarmsim-engine, swarmsim-netsim and the module programs
  std::string run_id;       ///< id of this run on the bus (8 hex digits)
  scenario::EnvLookup env;  ///< SWARMSIM_LCM_PORT, SWARMSIM_PYTHON (null: nothing is set)
  /// A free UDP port; asked only for an LCM bus when SWARMSIM_LCM_PORT is unset (null:
  /// such a plan throws).
  std::function<int()> free_udp_port;
};

/// One participant process.
struct ParticipantPlan {
  std::int32_t id = 0;    ///< participant id: engine 1, netsim 2, modules[i] 3 + i
  int module_index = -1;  ///< index in `modules:`; -1 for engine and netsim
  bool finisher = false;  ///< an algorithm module: the run may end once every one is done
  ChildSpec process;      ///< name, program, every argument, log file
};

/// Which bus carries the run.
enum class Bus { kShm, kLcm };

/// The bus of a run.
struct BusPlan {
  Bus kind = Bus::kShm;  ///< shared memory or LCM
  std::string reason;    ///< why, e.g. "cosim.transport: auto, one host"
  std::string address;   ///< shm: the segment name "swarmsim-<run id>"; lcm: the URL
  /// The bus as run.json names it: "shm://<segment>" or the LCM URL.
  std::string Uri() const { return kind == Bus::kShm ? "shm://" + address : address; }
};

/// The files of a run, every path inside `dir`.
struct OutputFiles {
  std::string dir;                 ///< the output folder
  std::string logs_dir;            ///< <dir>/logs: one <participant>.log each
  std::string resolved_scenario;   ///< scenario.resolved.yaml, read by every participant
  std::string run_json;            ///< run.json
  std::string events;              ///< events.jsonl
  std::string trajectories;        ///< trajectories.csv
  std::string radio;               ///< radio.csv (written by netsim)
  std::string lcm_log;             ///< lcm.log ("" unless outputs.lcm_log)
  std::vector<std::string> stale;  ///< files of an earlier run, removed before the start
};

/// Everything one run will do.
struct RunPlan {
  scenario::Scenario scenario;  ///< validated, the options applied; its own copy of the YAML
  scenario::RunParams run;      ///< name, seed, duration (after --seed)
  scenario::CosimParams cosim;  ///< the lockstep (after --transport, --cpu-affinity)
  OutputsParams outputs;        ///< what the run writes
  std::string run_id;           ///< id of the run on the bus
  BusPlan bus;                  ///< the bus
  std::vector<ParticipantPlan> participants;  ///< in id order: engine, netsim, modules
  OutputFiles files;                          ///< the files
  /// The coordinator's settings (the participants, step, end, timeouts, end_when_done,
  /// pacing, observed channels: every one with outputs.lcm_log).
  cosim::CoordinatorOptions coordinator;
  double bus_loss = 0;              ///< fraction of messages every process drops (0: none)
  std::size_t bus_ring_bytes = 0;   ///< shared-memory ring size [bytes] (0: ShmTransport's default)
  std::size_t bus_chunk_bytes = 0;  ///< LCM chunking threshold [bytes] (0: ChunkingOptions')
  bool pin_cpus = false;            ///< cosim.cpu_affinity auto: pin processes by measured work
  bool progress = false;            ///< draw the progress line and print the summary (not --quiet)
  ProgressMode progress_mode = ProgressMode::kNone;  ///< how (kNone with --quiet)

  /// Participant name by id, the coordinator (0) as "swarmsim".
  std::map<std::int32_t, std::string> NamesById() const;
};

/// The output folder of `options`: --out, else runs/<scenario file stem>.
std::string OutputDir(const RunOptions& options);

/// The plan of running `scenario` (validated by the catalogue) with `options` on
/// `environment`. Throws std::runtime_error when the run cannot be made, e.g.
/// "<file>: cosim.transport: shm cannot carry a `module: python` participant (...)".
RunPlan PlanRun(const scenario::Scenario& scenario, const RunOptions& options,
                const PlanEnvironment& environment);

}  // namespace swarmsim::cli
