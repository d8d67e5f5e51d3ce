#include "swarmsim/cli/run_plan.h"

#include <algorithm>
#include <charconv>
#include <chrono>
#include <filesystem>
#include <stdexcept>

#include "swarmsim/cli/catalogue.h"
#include "swarmsim/interface/channels.h"

namespace swarmsim::cli {

namespace {

namespace fs = std::filesystem;
using scenario::TransportKind;

// The LCM multicast group of every run; the port tells runs apart (and the run id in
// the channel names, when they share a port).
constexpr const char* kLcmGroup = "udpm://239.255.76.67:";

// The validated scenario with the options applied, on its own copy of the YAML
// (a YAML::Node copy would share the caller's tree).
scenario::Scenario WithOptions(const scenario::Scenario& validated, const RunOptions& options) {
  scenario::Scenario s{validated.path, YAML::Clone(validated.resolved), validated.warnings};
  if (options.seed) s.resolved["seed"] = *options.seed;
  if (options.transport) {
    s.resolved["cosim"]["transport"] = scenario::TransportKindNames().Name(*options.transport);
  }
  if (options.cpu_affinity) {
    s.resolved["cosim"]["cpu_affinity"] = scenario::CpuAffinityNames().Name(*options.cpu_affinity);
  }
  return s;
}

OutputFiles FilesOf(const std::string& dir, bool lcm_log) {
  OutputFiles f;
  f.dir = dir;
  f.logs_dir = dir + "/logs";
  f.resolved_scenario = dir + "/scenario.resolved.yaml";
  f.run_json = dir + "/run.json";
  f.events = dir + "/events.jsonl";
  f.trajectories = dir + "/trajectories.csv";
  f.radio = dir + "/radio.csv";
  f.lcm_log = lcm_log ? dir + "/lcm.log" : "";
  for (const char* stale :
       {"run.json", "events.jsonl", "trajectories.csv", "radio.csv", "lcm.log"}) {
    f.stale.push_back(dir + "/" + stale);
  }
  return f;
}

// Engine, netsim, then one participant per `modules:` entry, without their bus flags.
std::vector<ParticipantPlan> ParticipantsOf(const scenario::Scenario& s,
                                            const PlanEnvironment& environment,
                                            const OutputFiles& files) {
  const std::string& bin = environment.bin_dir;
  std::vector<ParticipantPlan> list;
  list.push_back({1, -1, false, {"engine", bin + "/swarmsim-engine", {}, ""}});
  list.push_back({2, -1, false, {"netsim", bin + "/swarmsim-netsim", {}, ""}});
  const scenario::LaunchContext context{s.path, bin, environment.env};
  const YAML::Node modules = s.resolved["modules"];
  for (std::size_t i = 0; i < modules.size(); ++i) {
    const scenario::ModuleDescriptor& m =
        *ScenarioCatalogue().Module(modules[i]["module"].as<std::string>());
    ParticipantPlan p{static_cast<std::int32_t>(3 + i),
                      static_cast<int>(i),
                      true,
                      {modules[i]["name"].as<std::string>(), bin + "/" + m.program, {}, ""}};
    if (m.launch) {
      scenario::Launch launch = m.launch(modules[i], context);
      p.process.program = std::move(launch.program);
      p.process.args = std::move(launch.leading_args);
    }
    list.push_back(std::move(p));
  }
  for (ParticipantPlan& p : list)
    p.process.log_path = files.logs_dir + "/" + p.process.name + ".log";
  return list;
}

// SWARMSIM_LCM_PORT pins the port (runs then share a multicast group; the run id keeps
// them apart); otherwise a free one. The coordinator's own bus is on the next port, so
// the highest port allowed is 65534.
int LcmPort(const PlanEnvironment& environment) {
  std::optional<std::string> pinned;
  if (environment.env) pinned = environment.env("SWARMSIM_LCM_PORT");
  if (pinned && !pinned->empty()) {
    int port = 0;
    const char* end = pinned->data() + pinned->size();
    const auto [ptr, error] = std::from_chars(pinned->data(), end, port);
    if (error != std::errc() || ptr != end || port < 1 || port > 65534) {
      throw std::runtime_error(
          "SWARMSIM_LCM_PORT: '" + *pinned +
          "' is not a UDP port of the bus (1 to 65534: the next port is used too)");
    }
    return port;
  }
  if (!environment.free_udp_port)
    throw std::runtime_error("cannot find a free UDP port for the bus");
  return environment.free_udp_port();
}

// `cosim.transport`: shm and lcm as asked; auto is shm, since every participant of a run
// (Python modules included) is started on this host.
BusPlan BusOf(TransportKind transport, bool from_option, const std::string& run_id,
              const PlanEnvironment& environment) {
  const std::string asked = (from_option ? "--transport " : "cosim.transport: ") +
                            scenario::TransportKindNames().Name(transport);
  BusPlan bus;
  if (transport == TransportKind::kLcm) {
    bus.kind = Bus::kLcm;
    bus.address = kLcmGroup + std::to_string(LcmPort(environment)) + "?ttl=0";
    bus.reason = asked;
  } else {
    bus.kind = Bus::kShm;
    bus.address = "swarmsim-" + run_id;
    bus.reason = transport == TransportKind::kShm ? asked : asked + ", one host";
  }
  return bus;
}

// The flags every participant takes after its leading arguments (participant_main.h).
void AddParticipantFlags(const RunPlan& plan, ParticipantPlan& p) {
  std::vector<std::string>& args = p.process.args;
  const bool shm = plan.bus.kind == Bus::kShm;
  args.insert(args.end(),
              {shm ? "--shm-bus" : "--lcm-url", plan.bus.address, "--run-id", plan.run_id, "--id",
               std::to_string(p.id), "--name", p.process.name, "--scenario",
               plan.files.resolved_scenario, "--out", plan.files.dir, "--coordinator-timeout",
               std::to_string(std::max(10.0, 2.5 * plan.cosim.timeout_s))});
  if (p.module_index >= 0) {
    args.push_back("--module-index");
    args.push_back(std::to_string(p.module_index));
  }
  if (plan.bus_loss > 0) {
    args.push_back("--bus-loss");
    args.push_back(std::to_string(plan.bus_loss));
  }
  if (!shm && plan.bus_chunk_bytes > 0) {
    args.push_back("--bus-chunk-bytes");
    args.push_back(std::to_string(plan.bus_chunk_bytes));
  }
}

std::chrono::milliseconds Millis(double seconds) {
  return std::chrono::round<std::chrono::milliseconds>(
      std::chrono::nanoseconds(SecondsToNs(seconds)));
}

cosim::CoordinatorOptions CoordinatorOf(const RunPlan& plan, double realtime_factor) {
  cosim::CoordinatorOptions co;
  co.run_id = plan.run_id;
  for (const ParticipantPlan& p : plan.participants) {
    co.participants.push_back({p.id, p.process.name, p.finisher});
  }
  co.step_ns = plan.cosim.step_ns;
  co.end_ns = SecondsToNs(plan.run.duration_s);
  co.end_when_done = plan.cosim.end_when_done;
  co.participant_timeout = Millis(plan.cosim.timeout_s);
  co.startup_timeout = Millis(plan.cosim.startup_timeout_s);
  co.realtime_factor = realtime_factor;
  co.observe = {std::string(channels::kEvents), std::string(channels::kSwarmState),
                std::string(channels::kMetrics)};
  co.observe_all = plan.outputs.lcm_log;
  return co;
}

}  // namespace

std::map<std::int32_t, std::string> RunPlan::NamesById() const {
  std::map<std::int32_t, std::string> names{{0, "swarmsim"}};
  for (const ParticipantPlan& p : participants) names[p.id] = p.process.name;
  return names;
}

std::string OutputDir(const RunOptions& options) {
  if (!options.out_dir.empty()) return options.out_dir;
  return "runs/" + fs::path(options.scenario_path).stem().string();
}

RunPlan PlanRun(const scenario::Scenario& validated, const RunOptions& options,
                const PlanEnvironment& environment) {
  RunPlan plan;
  plan.scenario = WithOptions(validated, options);
  const YAML::Node& resolved = plan.scenario.resolved;
  plan.run = scenario::RunTable().Bind(resolved);
  plan.cosim = scenario::CosimTable().Bind(resolved["cosim"]);
  plan.outputs = OutputsTable().Bind(resolved["outputs"]);
  plan.run_id = environment.run_id;
  plan.bus_loss = options.bus_loss;
  plan.bus_ring_bytes = options.bus_ring_bytes;
  plan.bus_chunk_bytes = options.bus_chunk_bytes;
  plan.pin_cpus = plan.cosim.cpu_affinity == scenario::CpuAffinity::kAuto;
  plan.progress = !options.quiet;
  plan.progress_mode = options.quiet ? ProgressMode::kNone : options.progress;
  plan.files = FilesOf(OutputDir(options), plan.outputs.lcm_log);
  plan.participants = ParticipantsOf(plan.scenario, environment, plan.files);
  plan.bus = BusOf(plan.cosim.transport, options.transport.has_value(), plan.run_id, environment);
  for (ParticipantPlan& p : plan.participants) AddParticipantFlags(plan, p);
  plan.coordinator = CoordinatorOf(plan, options.realtime_factor);
  return plan;
}

}  // namespace swarmsim::cli
