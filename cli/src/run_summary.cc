#include "swarmsim/cli/run_summary.h"

#include <lcm/lcm.h>

#include <cstdio>

#include "swarmsim/camera_control_t.hpp"
#include "swarmsim/camera_frame_t.hpp"
#include "swarmsim/core/output_file.h"
#include "swarmsim/cosim_step_t.hpp"
#include "swarmsim/fault_t.hpp"
#include "swarmsim/interface/version.h"
#include "swarmsim/metrics_t.hpp"
#include "swarmsim/phase_t.hpp"
#include "swarmsim/radio_rx_batch_t.hpp"
#include "swarmsim/radio_tx_batch_t.hpp"
#include "swarmsim/sim_event_batch_t.hpp"
#include "swarmsim/swarm_state_t.hpp"
#include "swarmsim/uav_command_batch_t.hpp"
#include "swarmsim/world/world.h"

namespace swarmsim::cli {

namespace {

template <class T>
void Fingerprint(nlohmann::ordered_json& out) {
  char hex[20];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(T::getHash()));
  out[T::getTypeName()] = hex;
}

// The fingerprint of each top-level type on the bus is the interface version.
nlohmann::ordered_json InterfaceFingerprints() {
  nlohmann::ordered_json out;
  Fingerprint<cosim_step_t>(out);
  Fingerprint<swarm_state_t>(out);
  Fingerprint<uav_command_batch_t>(out);
  Fingerprint<radio_tx_batch_t>(out);
  Fingerprint<radio_rx_batch_t>(out);
  Fingerprint<sim_event_batch_t>(out);
  Fingerprint<fault_t>(out);
  Fingerprint<phase_t>(out);
  Fingerprint<camera_frame_t>(out);
  Fingerprint<camera_control_t>(out);
  Fingerprint<metrics_t>(out);
  return out;
}

}  // namespace

RunReport StartReport(const RunPlan& plan, const std::string& scenario_path) {
  RunReport r;
  r.scenario_path = scenario_path;
  r.scenario_name = plan.run.name;
  r.run_id = plan.run_id;
  r.bus = plan.bus.Uri();
  r.seed = plan.run.seed;
  r.uav_count = plan.scenario.uav_count();
  r.step_ns = plan.cosim.step_ns;
  world::WorldParams world = world::WorldTable().Bind(plan.scenario.resolved["world"]);
  if (!world.buildings.empty()) {
    world.dem.clear();
    const world::BuildingHeightCounts heights =
        world::LoadWorld(world, world::OriginTable().Bind(plan.scenario.resolved["origin"]))
            .heights;
    r.buildings = heights.total();
    r.default_height_buildings = heights.from_default;
    r.default_building_height_m = world.default_building_height_m;
  }
  for (const ParticipantPlan& p : plan.participants) {
    r.participants.push_back({p.id, p.process.name, p.process.program, 0});
  }
  return r;
}

nlohmann::ordered_json RunJson(const RunReport& r) {
  nlohmann::ordered_json j;
  j["status"] = r.status;
  if (!r.failure.empty()) {
    j["failure"] = {{"participant", r.failed_participant}, {"reason", r.failure}};
  }
  const double sim_time_s = NsToSeconds(r.sim_time_ns);
  j["scenario"] = r.scenario_path;
  j["name"] = r.scenario_name;
  j["seed"] = r.seed;
  j["uav_count"] = r.uav_count;
  j["sim_time_s"] = sim_time_s;
  j["wall_time_s"] = r.wall_time_s;
  j["real_time_factor"] = r.wall_time_s > 0 ? sim_time_s / r.wall_time_s : 0.0;
  j["steps"] = r.steps;
  j["step_s"] = NsToSeconds(r.step_ns);
  j["ended_early"] = r.ended_early;
  j["run_id"] = r.run_id;
  j["bus"] = r.bus;
  j["versions"] = {
      {"swarmsim", kVersion},
      {"lcm", std::to_string(LCM_MAJOR_VERSION) + "." + std::to_string(LCM_MINOR_VERSION) + "." +
                  std::to_string(LCM_MICRO_VERSION)},
      {"interface", InterfaceFingerprints()}};
  nlohmann::ordered_json participants = nlohmann::ordered_json::array();
  for (const ParticipantReport& p : r.participants) {
    participants.push_back(
        {{"id", p.id}, {"name", p.name}, {"program", p.program}, {"busy_s", p.busy_s}});
  }
  j["participants"] = participants;
  nlohmann::ordered_json cpus = nlohmann::ordered_json::object();
  for (const auto& [name, cpu] : r.cpus) cpus[name] = cpu;
  j["cpus"] = cpus;
  nlohmann::ordered_json metrics;
  metrics["events"] = r.events;
  for (const auto& [name, text] : r.participant_metrics) {
    metrics[name] = nlohmann::ordered_json::parse(text, nullptr, false);
  }
  if (r.default_height_buildings > 0) {
    j["world"] = {{"buildings", r.buildings},
                  {"default_height_buildings", r.default_height_buildings},
                  {"default_building_height_m", r.default_building_height_m}};
  }
  j["metrics"] = metrics;
  if (const std::optional<RunHealth> health = Health(r)) j["health"] = health->Json();
  return j;
}

std::optional<RunHealth> Health(const RunReport& r) {
  const auto engine = r.participant_metrics.find("engine");
  if (engine == r.participant_metrics.end()) return std::nullopt;
  return HealthOf(engine->second);
}

void WriteRunJson(const std::string& path, const RunReport& report) {
  WriteFileAtomically(path, RunJson(report).dump(2) + '\n');
}

std::string CompletionSummary(const RunReport& r, const OutputFiles& files) {
  const double sim_time_s = NsToSeconds(r.sim_time_ns);
  const double rtf = r.wall_time_s > 0 ? sim_time_s / r.wall_time_s : 0;
  char line[256];
  std::snprintf(line, sizeof line,
                "swarmsim: %d UAVs, %.1f s simulated in %.2f s (%.1fx real time)%s\n", r.uav_count,
                sim_time_s, r.wall_time_s, rtf, r.ended_early ? ", every module done" : "");
  const std::optional<RunHealth> health = Health(r);
  const std::string world = r.default_height_buildings == 0
                                ? ""
                                : "swarmsim: world: " + std::to_string(r.default_height_buildings) +
                                      " of " + std::to_string(r.buildings) +
                                      " buildings without height or building:levels stood " +
                                      params::ShortestText(r.default_building_height_m) +
                                      " m tall (world.default_building_height_m)\n";
  return line + (health ? "swarmsim: health: " + health->Text() + "\n" : "") + world +
         ("swarmsim: outputs in " + files.dir +
          "/ (run.json, events.jsonl, trajectories.csv, radio.csv" +
          (files.lcm_log.empty() ? "" : ", lcm.log") + ")\n");
}

std::string FailureSummary(const RunReport& r, const OutputFiles& files,
                           const std::string& log_tail) {
  std::string text = "swarmsim: run " + r.status + ": " + r.failure + "\n";
  if (!r.failed_participant.empty()) {
    text += "swarmsim: last lines of " + files.logs_dir + "/" + r.failed_participant + ".log:\n" +
            log_tail;
  }
  return text + "swarmsim: what was written so far is in " + files.dir + "\n";
}

}  // namespace swarmsim::cli
