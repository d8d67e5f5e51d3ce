// Closed-loop harness shared by the landing agent tests: engine physics with
// GNSS error and 3 m/s wind with turbulence, the camera rendering the truth
// pose, the pad detector, and the landing agent commanding its UAV on its
// estimate only (one process, no LCM), for Algorithms 8.1 / 8.2 (the GPS baseline
// is the module's: landing_module_test.cc). LANDING_TRACE=1 prints each command.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "swarmsim/camera/renderer.h"
#include "swarmsim/camera/scene.h"
#include "swarmsim/engine/swarm.h"
#include "swarmsim/landing/landing_agent.h"

namespace swarmsim::landing {
namespace closed_loop {

constexpr std::int64_t kStepNs = 10'000'000;  // 10 ms exchange step

// The agent's VELOCITY or LAND command as the engine takes it (what the engine
// participant does with a uav_command_t).
inline engine::Command EngineCommand(const uav_command_t& c) {
  engine::Command out;
  out.type = c.kind == uav_command_t::LAND ? engine::CommandType::kLand
                                           : engine::CommandType::kVelocity;
  EXPECT_TRUE(c.kind == uav_command_t::LAND || c.kind == uav_command_t::VELOCITY);
  out.id = static_cast<std::uint64_t>(c.command_id);
  out.velocity_m_s = ToVec3(c.velocity_mps);
  return out;
}

struct Outcome {
  double error_m = 1e9;            // truth horizontal distance to the landing point at disarm, m
  double touchdown_error_m = 1e9;  // the same at the first tick on the ground, m
  double time_s = 0.0;             // from the start (or the first detection) to the disarm, s
  bool landed = false;             // disarmed on the ground within the time limit
  LandingCounters counters;        // the agent's counters
};

inline Outcome RunLanding(Strategy strategy, std::uint64_t seed, double camera_rate_hz,
                          double limit_s, double start_z_m = 20.0) {
  engine::EngineConfig cfg;
  cfg.wind.mean_speed_m_s = 3.0;  // + the default turbulence (gusts)
  cfg.wind.from_direction_rad = 0.7;
  // Height: a rangefinder-aided estimate rather than the raw baro (whose
  // 0.5 m / 20 s Gauss-Markov error moves the UAV up and down by about the
  // 0.15 m/s final descent speed). GNSS error stays at the engine default.
  cfg.sensors.baro_sigma_m = 0.1;
  engine::UavSpec spec;
  spec.position_m = {0.8, -0.6, start_z_m};  // over the pad's coordinates (GPS approach done)
  spec.owner = "landing";
  engine::Swarm swarm(cfg, {spec}, seed);
  const std::vector<fiducial::PadSpec> pads = {fiducial::TwoMarkerPad(0, Vec3::Zero(), 0.3)};
  camera::CameraParams cam;
  cam.rate_hz = camera_rate_hz;
  const camera::Scene scene(camera::GroundParams{}, pads, seed);
  camera::CameraState cam_state = camera::MakeCameraState(seed, 0);
  fiducial::DetectorParams det_params;
  det_params.quad_decimate =
      start_z_m <= 10.0 ? 2.0 : 1.0;  // 2: full detection rate at <= 10 m, 4x faster
  PadDetector detector(det_params, pads);
  LandingAgent agent(strategy, 0, Vec3::Zero());
  LandingParams params;
  params.handover_below_m = 0.6;  // the two-marker pad's 18 cm marker leaves the view below it
  const std::int64_t period = camera::FramePeriodNs(cam);
  std::int64_t next_frame = 0;
  camera::Frame frame;
  Outcome out;
  for (std::int64_t t = kStepNs; t <= static_cast<std::int64_t>(limit_s * 1e9); t += kStepNs) {
    swarm.Step(t);
    const engine::UavState truth = swarm.Truth(0);
    if (truth.landed && out.touchdown_error_m > 1e8) {
      out.touchdown_error_m = std::hypot(truth.position_m.x(), truth.position_m.y());
    }
    if (truth.landed && !truth.armed) {
      out.landed = true;
      out.error_m = std::hypot(truth.position_m.x(), truth.position_m.y());
      const std::int64_t from =
          agent.Counters().first_detection_ns >= 0 ? agent.Counters().first_detection_ns : 0;
      out.time_s = static_cast<double>(t - from) * 1e-9;
      break;
    }
    if (std::getenv("LANDING_TRACE") && agent.CurrentPhase() == Phase::kFinal) {
      const engine::UavState e = swarm.Estimate(0);
      std::printf(
          "final t %.2f truth (%.3f %.3f %.3f) v (%.2f %.2f %.2f) est (%.3f %.3f %.3f) landed %d\n",
          t * 1e-9, truth.position_m.x(), truth.position_m.y(), truth.position_m.z(),
          truth.velocity_m_s.x(), truth.velocity_m_s.y(), truth.velocity_m_s.z(), e.position_m.x(),
          e.position_m.y(), e.position_m.z(), truth.landed);
    }
    std::optional<uav_command_t> cmd;
    if (t >= next_frame) {
      next_frame += period;
      camera::RenderFrame(cam, scene, truth.position_m, truth.attitude, &cam_state, &frame);
      const engine::UavState estimate = swarm.Estimate(0);
      cmd = agent.Step(params, estimate.t_ns, estimate.position_m, estimate.attitude,
                       detector.Detect(frame.pixels.data(), frame.intrinsics));
    }
    if (cmd && std::getenv("LANDING_TRACE")) {
      std::printf(
          "t %.2f truth (%.2f %.2f %.2f) est z %.2f phase %s ref %d cmd %d v (%.2f %.2f %.2f)\n",
          t * 1e-9, truth.position_m.x(), truth.position_m.y(), truth.position_m.z(),
          swarm.Estimate(0).position_m.z(), PhaseNames().Name(agent.CurrentPhase()).c_str(),
          agent.ReferenceTag(), static_cast<int>(cmd->kind), cmd->velocity_mps[0],
          cmd->velocity_mps[1], cmd->velocity_mps[2]);
    }
    if (cmd) {
      const engine::CommandResult r = swarm.ApplyCommand("landing", 0, EngineCommand(*cmd));
      EXPECT_TRUE(r.accepted) << r.message;
    }
  }
  out.counters = agent.Counters();
  std::printf(
      "%s seed %llu: landed %d, touchdown error %.3f m, error %.3f m, time %.1f s, frames %d, "
      "without %d, longest gap %d, switches %d, aborted %d\n",
      strategy == Strategy::kStatic ? "alg8.1" : "alg8.2",
      static_cast<unsigned long long>(seed), out.landed, out.touchdown_error_m, out.error_m,
      out.time_s, out.counters.frames, out.counters.frames_without, out.counters.longest_gap_frames,
      out.counters.marker_switches, out.counters.aborted);
  return out;
}

}  // namespace closed_loop
}  // namespace swarmsim::landing
