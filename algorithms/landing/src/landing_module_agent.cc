#include "swarmsim/landing/landing_module_agent.h"

#include <cmath>

#include "swarmsim/agent/commands.h"
#include "swarmsim/swarm_state_t.hpp"

namespace swarmsim::landing {
namespace {

// The AprilTag settings with quad_decimate `quad_decimate`.
fiducial::DetectorParams Detector(double quad_decimate) {
  fiducial::DetectorParams d;
  d.quad_decimate = quad_decimate;
  return d;
}

// The vision logic of `strategy` for `pad`; none for the GPS baseline.
std::optional<LandingAgent> VisionLogic(Strategy strategy, const fiducial::PadSpec& pad) {
  if (strategy == Strategy::kGpsOnly) return std::nullopt;
  return LandingAgent(strategy, pad.pad_id, pad.position_m);
}

}  // namespace

LandingModuleAgent::LandingModuleAgent(std::shared_ptr<const LandingSetup> setup, int pad)
    : setup_(std::move(setup)),
      pad_(setup_->pads.at(static_cast<std::size_t>(pad))),
      landing_(setup_->params.landing),
      logic_(VisionLogic(setup_->params.strategy, pad_)),
      detector_high_(Detector(setup_->params.quad_decimate), setup_->pads),
      detector_low_(Detector(setup_->params.low_quad_decimate), setup_->pads) {
  if (landing_.handover_below_m < 0.0) {
    landing_.handover_below_m = AutoHandoverBelowM(pad_, landing_.z1_m, setup_->tan_half_short_fov);
  }
}

void LandingModuleAgent::Step(const agent::Tick& tick, agent::Actions& act) {
  const agent::OwnState& own = tick.own;
  const TimeNs t = tick.t_begin_ns;
  if (own.t_ns < 0 || !own.owned || stage_ == Stage::kDone) return;
  const double target_z = pad_.position_m.z() + setup_->params.altitude_m;
  switch (stage_) {
    case Stage::kStart:
      if (setup_->params.start == Start::kGround && own.mode == uav_state_t::MODE_DISARMED) {
        uav_command_t takeoff = agent::SimpleCommand(uav_command_t::TAKEOFF);
        takeoff.altitude_m = target_z - own.position_m.z();
        act.Command(t, agent::SimpleCommand(uav_command_t::ARM));
        act.Command(t, takeoff);
        stage_ = Stage::kClimb;
        return;
      }
      stage_ = Stage::kClimb;  // in the air already: straight to the approach
      [[fallthrough]];
    case Stage::kClimb: {
      const bool climbing = own.mode == uav_state_t::MODE_TAKEOFF ||
                            own.mode == uav_state_t::MODE_ARMED ||
                            own.mode == uav_state_t::MODE_DISARMED;
      if (climbing) return;
      act.Command(t, agent::GotoCommand(Vec3(pad_.position_m.x(), pad_.position_m.y(), target_z),
                                        setup_->params.speed_mps));
      approach_ns_ = t;
      stage_ = Stage::kApproach;
      return;
    }
    case Stage::kApproach: {
      // The go-to completes (HOLD) within 1 m of the target on the estimate.
      // (The state must be younger than the command's round trip: two windows.)
      const TimeNs round_trip_ns = 2 * (tick.t_end_ns - tick.t_begin_ns);
      const bool arrived = own.t_ns >= approach_ns_ + round_trip_ns &&
                           own.mode == uav_state_t::MODE_HOLD &&
                           std::hypot(own.position_m.x() - pad_.position_m.x(),
                                      own.position_m.y() - pad_.position_m.y()) < 1.5;
      if (!arrived) return;
      act.Event(
          t, "landing_start",
          {{"strategy", StrategyNames().Name(setup_->params.strategy)}, {"pad", pad_.pad_id}});
      if (setup_->params.strategy == Strategy::kGpsOnly) {
        act.Command(t, agent::SimpleCommand(uav_command_t::LAND));
        land_ns_ = t;
        stage_ = Stage::kFinal;
      } else {
        act.Camera(t, true);
        stage_ = Stage::kVision;
      }
      return;
    }
    case Stage::kVision:
      for (const camera_frame_t& f : tick.frames) {
        OnFrame(tick, f, act);
        if (stage_ != Stage::kVision) break;
      }
      return;
    case Stage::kFinal:
      if (own.mode == uav_state_t::MODE_DISARMED) {
        disarmed_ns_ = own.t_ns;
        act.Event(
            t, "landing_complete",
            {{"strategy", StrategyNames().Name(setup_->params.strategy)}, {"pad", pad_.pad_id}});
        stage_ = Stage::kDone;
      }
      return;
    case Stage::kDone:
      return;
  }
}

void LandingModuleAgent::OnFrame(const agent::Tick& tick, const camera_frame_t& frame,
                                 agent::Actions& act) {
  const agent::OwnState& own = tick.own;
  const Quat attitude(frame.attitude_wxyz[0], frame.attitude_wxyz[1], frame.attitude_wxyz[2],
                      frame.attitude_wxyz[3]);  // at exposure
  const fiducial::Intrinsics intr{.width_px = frame.width,
                                  .height_px = frame.height,
                                  .fx = frame.fx,
                                  .fy = frame.fy,
                                  .cx = frame.cx,
                                  .cy = frame.cy};
  // Height above the pad: vision's last, else the estimate's.
  const double height_m =
      logic_->VisionHeightM().value_or(own.position_m.z() - pad_.position_m.z());
  PadDetector& detector = height_m < setup_->params.low_below_m ? detector_low_ : detector_high_;
  const std::vector<MarkerFix> fixes = detector.Detect(frame.pixels.data(), intr);
  const std::optional<uav_command_t> cmd =
      logic_->Step(landing_, frame.header.t_ns, own.position_m, attitude, fixes);
  const TimeNs t = tick.t_begin_ns;
  if (setup_->params.trace_frames) {
    const Vec3 offset = logic_->LastOffsetM();
    act.Event(t, "landing_frame",
              {{"frame_ns", frame.header.t_ns},
               {"phase", PhaseNames().Name(logic_->CurrentPhase())},
               {"tag", logic_->ReferenceTag()},
               {"seen", logic_->LastFrameSawPad()},
               {"x_m", offset.x()},
               {"y_m", offset.y()},
               {"z_m", offset.z()}});
  }
  if (cmd) act.Command(t, *cmd);
  if (logic_->CurrentPhase() == Phase::kFinal || logic_->CurrentPhase() == Phase::kAborted) {
    act.Camera(t, false);
    land_ns_ = t;
    stage_ = Stage::kFinal;
  }
}

nlohmann::json LandingModuleAgent::Metrics() const {
  const LandingCounters c = logic_ ? logic_->Counters() : LandingCounters{};
  const bool landed = disarmed_ns_ >= 0;
  const TimeNs from =
      setup_->params.strategy == Strategy::kGpsOnly ? land_ns_ : c.first_detection_ns;
  nlohmann::json m = {
      {"strategy", StrategyNames().Name(setup_->params.strategy)},
      {"pad", pad_.pad_id},
      {"landed", landed},
      {"landing_time_s", landed && from >= 0
                             ? nlohmann::json(1e-9 * static_cast<double>(disarmed_ns_ - from))
                             : nlohmann::json(nullptr)},
      {"frames", c.frames},
      {"frames_without_pad", c.frames_without},
      {"longest_gap_frames", c.longest_gap_frames},
      {"marker_switches", c.marker_switches},
      {"aborted", c.aborted}};
  return m;
}

}  // namespace swarmsim::landing
