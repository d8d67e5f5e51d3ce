// The `module: landing` descriptor.
#include "swarmsim/landing/descriptor.h"

#include <string>

#include "swarmsim/landing/landing_params.h"
#include "swarmsim/scenario/catalogue.h"

namespace swarmsim::landing {

namespace {

// The pads the UAVs land on must exist, and the vision strategies need the camera.
void Check(scenario::CheckContext& c, int i) {
  const YAML::Node& scenario = c.resolved();
  const std::string entry = "modules[" + std::to_string(i) + "].params";
  const YAML::Node params = scenario["modules"][i]["params"];
  const int pads = static_cast<int>(scenario["world"]["pads"].size());
  const int uavs = scenario["uavs"]["count"].as<int>();
  const int pad = params["pad"].as<int>();
  if (pads == 0) {
    c.Error("world.pads", "is empty; the landing UAVs have nowhere to land");
  } else if (pad >= pads) {
    c.Error(entry + ".pad",
            std::to_string(pad) + " but world.pads has " + std::to_string(pads) + " pads");
  } else if (pad < 0 && uavs > pads) {
    c.Error(entry + ".pad", "-1 (UAV i on pad i): " + std::to_string(uavs) +
                                " UAVs land on pads 0.." + std::to_string(uavs - 1) +
                                " but world.pads has " + std::to_string(pads) +
                                " (add pads or set params.pad)");
  }
  const std::string strategy = params["strategy"].as<std::string>();
  if (strategy != StrategyNames().Name(Strategy::kGpsOnly) &&
      !scenario["engine"]["camera"]["enabled"].as<bool>()) {
    c.Error(entry + ".strategy", strategy + " needs engine.camera.enabled: true");
  }
}

}  // namespace

const scenario::ModuleDescriptor& Descriptor() {
  static const scenario::ModuleDescriptor descriptor = [] {
    scenario::ModuleDescriptor d;
    d.name = "landing";
    d.doc =
        "Vision landing on AprilTag pads with the downward camera (the thesis §8, docs/landing.md).";
    d.program = "swarmsim-landing";
    d.params = LandingModuleTable().schema();
    d.check = Check;
    using scenario::MetricKind;
    d.metrics = {
        {"uavs_landed", MetricKind::kCount, "UAVs disarmed on the ground at the end"},
        {"aborts", MetricKind::kCount, "landings that timed out to a GPS landing (abort_after_s)"},
        {"longest_gap_frames", MetricKind::kCount,
         "longest run of frames without the target pad, any UAV"},
        {"mean_landing_time_s", MetricKind::kTime,
         "mean landing time [s]: from the first detection of the pad (gps: from the land "
         "command) to the disarm; null if none landed"}};
    return d;
  }();
  return descriptor;
}

}  // namespace swarmsim::landing
