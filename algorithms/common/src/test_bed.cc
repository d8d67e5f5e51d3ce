#include "swarmsim/agent/test_bed.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <mutex>
#include <thread>
#include <tuple>

#include "swarmsim/agent/simulation_sections.h"
#include "swarmsim/core/check.h"
#include "swarmsim/cosim/memory_transport.h"
#include "swarmsim/cosim/participant.h"
#include "swarmsim/engine/participant.h"
#include "swarmsim/interface/channels.h"
#include "swarmsim/netsim/participant.h"
#include "swarmsim/sim_event_batch_t.hpp"

namespace swarmsim::agent {

namespace {

constexpr const char* kRunId = "test_bed";

// One participant of the run: its model, run on its own thread.
struct Member {
  cosim::ParticipantOptions options;
  std::unique_ptr<cosim::Model> model;
  bool finisher = false;
};

// An event with the keys that order the log as `swarmsim run` writes it.
struct Ordered {
  LoggedEvent event;
  std::int32_t sender = 0;
  std::int64_t step = 0;
  std::int32_t seq = 0;
  std::int32_t index = 0;
};

// The first error of a participant thread, for the coordinator to report.
class FirstError {
 public:
  void Set(const std::string& who, const std::string& what) {
    std::lock_guard lock(mutex_);
    if (failed_) return;
    who_ = who;
    what_ = what;
    failed_ = true;
  }
  // Throws cosim::RunFailure if a participant failed.
  void Throw() {
    if (!failed_) return;
    std::lock_guard lock(mutex_);
    throw cosim::RunFailure(who_, who_ + ": " + what_);
  }

 private:
  std::mutex mutex_;
  std::atomic<bool> failed_{false};
  std::string who_, what_;
};

}  // namespace

std::string RtkScenario(int seed, int duration_s, std::string_view uavs, std::string_view engine,
                        std::string_view modules) {
  const std::string engine_keys = engine.empty() ? "" : std::string(engine) + ", ";
  return "seed: " + std::to_string(seed) + "\nduration_s: " + std::to_string(duration_s) +
         "\nuavs: " + std::string(uavs) + "\nengine: {" + engine_keys +
         "sensors: {gnss_sigma_horizontal_m: 0.05, gnss_sigma_vertical_m: 0.1, baro_sigma_m: "
         "0.05}}\nradio: {model: ardusim_80211a}\nmodules:\n" +
         std::string(modules);
}

std::vector<const LoggedEvent*> TestBedRun::Events(std::string_view kind) const {
  std::vector<const LoggedEvent*> out;
  for (const LoggedEvent& e : events) {
    if (e.kind == kind) out.push_back(&e);
  }
  return out;
}

const nlohmann::json& TestBedRun::Metrics(const std::string& name) const {
  const auto it = metrics.find(name);
  SWARMSIM_DEMAND_MSG(it != metrics.end(), "no participant '" + name + "'");
  return it->second;
}

TestBed::TestBed(std::vector<TestBedModule> modules)
    : catalogue_(std::make_unique<scenario::Catalogue>()) {
  AddSimulationSections(*catalogue_);
  for (TestBedModule& m : modules) {
    SWARMSIM_DEMAND(m.descriptor != nullptr && m.make_host);
    catalogue_->AddModule(*m.descriptor);
    hosts_[m.descriptor->name] = std::move(m.make_host);
  }
}

TestBed::~TestBed() = default;

scenario::Scenario TestBed::Resolve(const std::string& yaml, const std::string& path) const {
  return catalogue_->LoadFromString(yaml, path);
}

TestBedRun TestBed::Run(const std::string& yaml, const std::string& path) const {
  TestBedRun run;
  run.scenario = Resolve(yaml, path);
  const scenario::Scenario& s = run.scenario;

  std::vector<Member> members;
  members.push_back({{"engine", 1, kRunId}, engine::MakeEngineModel(s), false});
  members.push_back({{"netsim", 2, kRunId}, netsim::MakeNetsimModel(s, ""), false});
  const YAML::Node modules = s.resolved["modules"];
  for (std::size_t i = 0; i < modules.size(); ++i) {
    cosim::ParticipantContext context{
        {modules[i]["name"].as<std::string>(), static_cast<std::int32_t>(3 + i), kRunId},
        s,
        "",
        static_cast<int>(i)};
    members.push_back(
        {context.options, hosts_.at(modules[i]["module"].as<std::string>())(context), true});
  }
  for (Member& m : members) m.options.coordinator_timeout = std::chrono::seconds(60);

  cosim::MemoryBus bus;
  std::unique_ptr<cosim::Transport> coordinator_bus = bus.Connect();
  std::vector<std::unique_ptr<cosim::Transport>> transports;
  for (std::size_t i = 0; i < members.size(); ++i) transports.push_back(bus.Connect());

  FirstError error;
  std::atomic<int> finished{0};
  std::vector<std::thread> threads;
  for (std::size_t i = 0; i < members.size(); ++i) {
    threads.emplace_back([&, i] {
      try {
        cosim::Participant participant(members[i].options, *transports[i]);
        participant.Run(*members[i].model);
      } catch (const std::exception& e) {
        error.Set(members[i].options.name, e.what());
      }
      ++finished;
    });
  }

  cosim::CoordinatorOptions co;
  co.run_id = kRunId;
  for (const Member& m : members)
    co.participants.push_back({m.options.id, m.options.name, m.finisher});
  co.step_ns = s.step_ns();
  co.end_ns = s.duration_ns();
  co.end_when_done = s.resolved["cosim"]["end_when_done"].as<bool>();
  // Threads of a loaded machine are slower than processes on an idle one: a silent
  // participant is one that failed (reported at once through on_poll), not a slow one.
  co.participant_timeout = std::chrono::seconds(60);
  co.startup_timeout = std::chrono::seconds(60);
  co.observe = {std::string(channels::kEvents), std::string(channels::kSwarmState)};

  std::vector<Ordered> events;
  cosim::Coordinator coordinator(co, *coordinator_bus);
  coordinator.on_step = [&](const cosim::Window&, const cosim::Inputs& inputs) {
    for (const cosim::Message& m : inputs.On(std::string(channels::kEvents))) {
      const sim_event_batch_t batch = m.Decode<sim_event_batch_t>();
      std::int32_t index = 0;
      for (const sim_event_t& e : batch.events) {
        events.push_back({{e.t_ns, batch.source, e.uav, e.kind, nlohmann::json::parse(e.detail)},
                          m.header.sender,
                          m.header.step,
                          m.header.seq,
                          index++});
      }
    }
    for (const cosim::Message& m : inputs.On(std::string(channels::kSwarmState)))
      run.states.push_back(m.Decode<swarm_state_t>());
  };
  coordinator.on_poll = [&] { error.Throw(); };
  const int count = static_cast<int>(members.size());
  auto stop = [&] {
    coordinator.Stop([&] { return finished.load() == count; }, std::chrono::seconds(70));
    for (std::thread& t : threads) t.join();
  };
  try {
    run.result = coordinator.Run();
  } catch (...) {
    stop();
    throw;
  }
  stop();
  error.Throw();

  std::stable_sort(events.begin(), events.end(), [](const Ordered& a, const Ordered& b) {
    return std::tie(a.event.t_ns, a.sender, a.step, a.seq, a.index) <
           std::tie(b.event.t_ns, b.sender, b.step, b.seq, b.index);
  });
  run.events.reserve(events.size());
  for (Ordered& e : events) run.events.push_back(std::move(e.event));
  for (const Member& m : members) run.metrics[m.options.name] = m.model->Metrics();
  return run;
}

}  // namespace swarmsim::agent
