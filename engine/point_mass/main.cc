// swarmsim-engine: the swarm's physics as a co-simulation participant.
#include "point_mass_engine.h"
#include "swarmsim/cosim/participant_main.h"

int main(int argc, char** argv) {
  return swarmsim::cosim::ParticipantMain(
      argc, argv, "swarmsim-engine", [](const swarmsim::cosim::ParticipantContext& context) {
        const YAML::Node e = context.scenario.resolved["engine"];
        swarmsim::engine::PointMassParams params;
        params.physics_hz = e["physics_hz"].as<double>();
        params.max_speed_mps = e["max_speed_mps"].as<double>();
        params.climb_mps = e["climb_mps"].as<double>();
        params.descent_mps = e["descent_mps"].as<double>();
        params.accel_mps2 = e["accel_mps2"].as<double>();
        const YAML::Node modules = context.scenario.resolved["modules"];
        std::string owner = modules.size() > 0 ? modules[0]["name"].as<std::string>() : "";
        return std::make_unique<swarmsim::engine::PointMassEngine>(
            params, swarmsim::scenario::InitialPositions(context.scenario), owner);
      });
}
