// swarmsim: validate and run co-simulation scenarios.
#include <CLI/CLI.hpp>
#include <iostream>
#include <string_view>

#include "swarmsim/cli/catalogue.h"
#include "swarmsim/cli/commands.h"
#include "swarmsim/cli/run_health.h"
#include "swarmsim/interface/version.h"
#include "swarmsim/scenario/run_params.h"

int main(int argc, char** argv) {
  // Sweeps and plots live in the Python package (bindings/python).
  if (argc > 1 && (std::string_view(argv[1]) == "sweep" || std::string_view(argv[1]) == "plot")) {
    return swarmsim::cli::DelegateToPython(argc, argv);
  }
  CLI::App app{
      "swarmsim: deterministic co-simulation of UAV swarms\n"
      "(also `swarmsim sweep SWEEP.yaml` and `swarmsim plot RUN_DIR`, from the Python package: "
      "docs/python.md)"};
  app.set_version_flag("--version", swarmsim::kVersion);
  app.require_subcommand(1);

  swarmsim::cli::RunOptions run;
  std::string transport, cpu_affinity, fail_on, progress;
  CLI::App* run_cmd = app.add_subcommand("run", "run a scenario and write its outputs");
  run_cmd->add_option("scenario", run.scenario_path, "scenario YAML file")
      ->required()
      ->check(CLI::ExistingFile);
  run_cmd->add_option("--out", run.out_dir,
                      "output folder (default: runs/<scenario file stem>, e.g. runs/quickstart for "
                      "quickstart.yaml)");
  // Signed, so that a negative seed is refused rather than wrapped.
  const CLI::Range seed_range(std::int64_t{0},
                              static_cast<std::int64_t>(swarmsim::scenario::kMaxSeed));
  std::int64_t seed = 0;
  CLI::Option* seed_opt =
      run_cmd->add_option("--seed", seed, "override the scenario's seed")->check(seed_range);
  run_cmd
      ->add_option("--realtime", run.realtime_factor,
                   "hold sim time to wall time x FACTOR (default: as fast as possible)")
      ->check(CLI::PositiveNumber);
  run_cmd
      ->add_option("--bus-loss", run.bus_loss,
                   "testing: drop this fraction of bus messages in every process")
      ->check(CLI::Range(0.0, 0.9));
  run_cmd
      ->add_option("--bus-ring-bytes", run.bus_ring_bytes,
                   "testing: size of the shared-memory bus's ring (default 64 MiB; messages "
                   "over a quarter of it go through side segments)")
      ->check(CLI::Range(std::size_t{1} << 16, std::size_t{1} << 34));
  run_cmd
      ->add_option("--bus-chunk-bytes", run.bus_chunk_bytes,
                   "testing: over LCM, messages larger than this travel in paced pieces, "
                   "reassembled and repaired by each receiver (default 256 KiB)")
      ->check(CLI::Range(std::size_t{1024}, std::size_t{1} << 30));
  run_cmd->add_flag("--quiet,-q", run.quiet, "no progress line and no summary");
  const char* set_help =
      "set a scenario value before validation, e.g. --set uavs.count=30 or --set "
      "modules.0.params.period_ms=100 (YAML value; repeatable)";
  run_cmd->add_option("--set", run.sets, set_help)->allow_extra_args(false);
  run_cmd
      ->add_option("--progress", progress,
                   "auto (default: tty on a terminal, else plain), tty (one line redrawn), plain "
                   "(a line every 10 % of the sim time or 30 s, for logs) or none")
      ->check(CLI::IsMember(swarmsim::cli::ProgressModeNames().Names()));
  run_cmd
      ->add_option("--transport", transport,
                   "override cosim.transport: auto, shm (shared memory) or lcm")
      ->check(CLI::IsMember(swarmsim::scenario::TransportKindNames().Names()));
  run_cmd
      ->add_option(
          "--cpu-affinity", cpu_affinity,
          "override cosim.cpu_affinity: auto (pin processes by their measured work) or none")
      ->check(CLI::IsMember(swarmsim::scenario::CpuAffinityNames().Names()));

  run_cmd
      ->add_option("--fail-on", fail_on,
                   "exit with 3 if the completed run had any of these (comma list): " +
                       swarmsim::cli::HealthConditionNames().Joined(", "))
      ->check(CLI::Validator(
          [](std::string& list) {
            try {
              swarmsim::cli::ParseFailOn(list);
              return std::string();
            } catch (const std::invalid_argument& e) {
              return std::string(e.what());
            }
          },
          "LIST"));

  std::string validate_path;
  bool print_resolved = false;
  CLI::App* validate_cmd = app.add_subcommand("validate", "check a scenario without running it");
  validate_cmd->add_option("scenario", validate_path, "scenario YAML file")
      ->required()
      ->check(CLI::ExistingFile);
  std::vector<std::string> validate_sets;
  validate_cmd->add_option("--set", validate_sets, set_help)->allow_extra_args(false);
  validate_cmd->add_flag("--resolved", print_resolved,
                         "print the scenario with every default filled in");

  bool schema_json = false;
  CLI::App* schema_cmd = app.add_subcommand(
      "schema",
      "print every scenario key as Markdown (docs/scenario.md), or with --json every "
      "section and module as JSON");
  schema_cmd->add_flag("--json", schema_json, "JSON: the schema and every module's descriptor");

  swarmsim::cli::CheckOptions check;
  CLI::App* check_cmd = app.add_subcommand(
      "check",
      "run scenarios and compare every metric with a baseline file, or record it (docs/check.md)");
  check_cmd
      ->add_option("scenario", check.scenarios,
                   "scenario YAML files (default: every scenario of the baseline file)")
      ->check(CLI::ExistingFile);
  check_cmd->add_option("--baseline", check.baseline_path, "baseline file (JSON)")->required();
  CLI::Option* record_opt =
      check_cmd->add_flag("--record", check.record,
                          "write or update the baseline file from the runs, keeping tolerances");
  check_cmd->add_option("--seeds", check.seeds, "runs per scenario (default: as recorded, else 1)")
      ->check(CLI::PositiveNumber);
  std::int64_t seed_base = 0;
  CLI::Option* seed_base_opt =
      check_cmd
          ->add_option("--seed-base", seed_base,
                       "first seed (default: as recorded, else the scenario's seed)")
          ->check(seed_range);
  check_cmd->add_option("--junit", check.junit_path, "write a JUnit XML report")
      ->excludes(record_opt);
  check_cmd->add_option("--out", check.out_dir, "folder of the runs (default: runs/check)");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // Help and version exit 0; a usage error of `check` exits 2 (docs/check.md).
    const int code = app.exit(e);
    return code != 0 && check_cmd->parsed() ? 2 : code;
  }
  if (*schema_cmd) {
    if (schema_json) {
      std::cout << swarmsim::cli::ScenarioCatalogue().Json().dump(1) << "\n";
    } else {
      std::cout << swarmsim::cli::ScenarioCatalogue().Markdown();
    }
    return 0;
  }
  if (*run_cmd) {
    if (*seed_opt) run.seed = static_cast<std::uint64_t>(seed);
    if (!transport.empty())
      run.transport = swarmsim::scenario::TransportKindNames().Find(transport);
    if (!cpu_affinity.empty()) {
      run.cpu_affinity = swarmsim::scenario::CpuAffinityNames().Find(cpu_affinity);
    }
    if (!fail_on.empty()) run.fail_on = swarmsim::cli::ParseFailOn(fail_on);
    if (!progress.empty()) run.progress = *swarmsim::cli::ProgressModeNames().Find(progress);
    return swarmsim::cli::RunScenario(run);
  }
  if (*check_cmd) {
    if (*seed_base_opt) check.seed_base = static_cast<std::uint64_t>(seed_base);
    return swarmsim::cli::CheckScenarios(check);
  }
  return swarmsim::cli::ValidateScenario(validate_path, print_resolved, validate_sets);
}
