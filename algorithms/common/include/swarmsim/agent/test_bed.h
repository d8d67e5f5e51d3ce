// The in-process test bed: one process runs the agents of one or more modules, the
// engine's swarm and the radio channel over the in-memory bus, in the real lockstep
// (a cosim::Coordinator and one cosim::Participant per model, each on its own
// thread). The participants hand their models inputs sorted by (time, sender,
// sequence), so a run is byte-for-byte deterministic whatever the threads do.
//
// Input: scenario YAML text, validated and resolved through a catalogue of the
// simulation sections (simulation_sections.h) and the modules the test names.
// Output: the event log, the swarm state of every step, every participant's
// metrics and how the run ended.
//
//   agent::TestBed bed({{&takeoff::Descriptor(), takeoff::MakeHost}});
//   agent::TestBedRun run = bed.Run(yaml_text);
//   EXPECT_EQ(run.Events("takeoff_in_slot").size(), 10u);
//
// RtkScenario writes the scenario of a protocol test: the sensors and radio every
// such test flies with, around the UAVs and modules the test names.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "swarmsim/agent/module_main.h"
#include "swarmsim/core/time.h"
#include "swarmsim/cosim/coordinator.h"
#include "swarmsim/scenario/catalogue.h"
#include "swarmsim/swarm_state_t.hpp"

namespace swarmsim::agent {

/// A module the test bed can run: its descriptor (for the scenario) and its host.
struct TestBedModule {
  const scenario::ModuleDescriptor* descriptor = nullptr;  ///< not null; static
  HostFactory make_host;                                   ///< the module library's MakeHost
};

/// One event of the run's log (what events.jsonl holds).
struct LoggedEvent {
  TimeNs t_ns = 0;                                   ///< when it happened [ns]
  std::string source;                                ///< participant that logged it
  std::int32_t uav = -1;                             ///< UAV it concerns, or -1
  std::string kind;                                  ///< event name, e.g. "takeoff_in_slot"
  nlohmann::json detail = nlohmann::json::object();  ///< its fields
};

/// What a test bed run produced.
struct TestBedRun {
  scenario::Scenario scenario;                    ///< the resolved scenario
  cosim::RunResult result;                        ///< steps, end time, ended early
  std::vector<LoggedEvent> events;                ///< every event, by time (stable)
  std::vector<swarm_state_t> states;              ///< SWARM_STATE at the end of every step
  std::map<std::string, nlohmann::json> metrics;  ///< each participant's metrics, by name

  /// The events of `kind`, by time (pointers into `events`).
  std::vector<const LoggedEvent*> Events(std::string_view kind) const;
  /// The metrics of participant `name` (e.g. "engine", "muscop"); aborts if there are none.
  const nlohmann::json& Metrics(const std::string& name) const;
};

/// The scenario text of a test of a protocol's positions: `seed`, `duration_s` [s], the
/// uavs section `uavs` (flow style, e.g. "{count: 9, layout: grid, spacing_m: 10}"), an
/// engine with the keys `engine` (flow-style pairs without braces, e.g. "near_miss_m: 8";
/// may be empty) and RTK-sized GNSS and barometer errors (sigma 0.05 m horizontal,
/// 0.1 m vertical, barometer 0.05 m, so that "within 1 m of the slot" tests the protocol,
/// not the GNSS), the ArduSim 802.11a radio, and then `modules`: the items of the modules
/// list, block style (more top-level keys may follow them).
std::string RtkScenario(int seed, int duration_s, std::string_view uavs, std::string_view engine,
                        std::string_view modules);

/// Runs scenarios of the given modules in one process.
class TestBed {
 public:
  /// `modules`: every module a scenario of this bed may name (descriptors not null).
  explicit TestBed(std::vector<TestBedModule> modules);
  ~TestBed();
  TestBed(const TestBed&) = delete;
  TestBed& operator=(const TestBed&) = delete;

  /// The scenario catalogue: the simulation sections and the bed's modules.
  const scenario::Catalogue& catalogue() const { return *catalogue_; }

  /// Validates and resolves `yaml` as if it were the file `path` (relative files are
  /// found from the working folder). Throws scenario::ScenarioError.
  scenario::Scenario Resolve(const std::string& yaml,
                             const std::string& path = "test_bed.yaml") const;

  /// Resolves `yaml` and runs it to its end (or until every module is done, with
  /// cosim.end_when_done). Throws scenario::ScenarioError for an invalid scenario,
  /// cosim::RunFailure when a model fails (its error as the reason).
  TestBedRun Run(const std::string& yaml, const std::string& path = "test_bed.yaml") const;

 private:
  std::unique_ptr<scenario::Catalogue> catalogue_;
  std::map<std::string, HostFactory> hosts_;  // by module name
};

}  // namespace swarmsim::agent
