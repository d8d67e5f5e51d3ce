#include "landing_module_agent.h"

#include <cmath>

#include "swarmsim/swarm_state_t.hpp"

namespace swarmsim::landing {
namespace {

uav_command_t CommandOf(const engine::Command& c) {
  uav_command_t out{};
  out.command_id = static_cast<std::int64_t>(c.id);
  if (c.type == engine::CommandType::kLand) {
    out.kind = uav_command_t::LAND;
  } else {
    out.kind = uav_command_t::VELOCITY;
    out.velocity_mps[0] = c.velocity_m_s.x();
    out.velocity_mps[1] = c.velocity_m_s.y();
    out.velocity_mps[2] = c.velocity_m_s.z();
  }
  return out;
}

fiducial::DetectorParams LowDetector(const LandingModuleParams& p) {
  fiducial::DetectorParams d = p.detector;
  d.quad_decimate = p.low_quad_decimate;
  return d;
}

const char* StrategyName(Strategy s) {
  return s == Strategy::kGpsOnly ? "gps" : s == Strategy::kStatic ? "static" : "adaptive";
}

}  // namespace

LandingModuleAgent::LandingModuleAgent(std::shared_ptr<const LandingModuleParams> params, int pad)
    : params_(std::move(params)),
      pad_(params_->pads.at(static_cast<std::size_t>(pad))),
      landing_(params_->landing),
      logic_(params_->strategy, pad_.pad_id, pad_.position_m.x(), pad_.position_m.y(),
             pad_.position_m.z()),
      detector_high_(params_->detector, params_->pads),
      detector_low_(LowDetector(*params_), params_->pads) {
  if (landing_.handover_below_m < 0.0) {
    // Auto: vision down to z1 if the pad's smallest marker, centred, fits the
    // view there at any heading (three_marker pads); otherwise hand over from
    // 0.6 m when centred, before the marker leaves the view (docs/landing.md).
    const double smallest_m = pad_.markers.back().size_m;
    const double diagonal_m = fiducial::MarkerOuterWidthM(pad_.family, smallest_m) * std::sqrt(2.0);
    const double view_m = 2.0 * landing_.z1_m * params_->view_tan_half_short;
    landing_.handover_below_m = diagonal_m <= view_m ? 0.0 : 0.6;
  }
}

void LandingModuleAgent::Step(const agent::Tick& tick, agent::Actions& act) {
  const agent::OwnState& own = tick.own;
  const std::int64_t t = tick.t_begin_ns;
  if (own.t_ns < 0 || !own.owned || stage_ == Stage::kDone) return;
  const double target_z = pad_.position_m.z() + params_->altitude_m;
  switch (stage_) {
    case Stage::kStart:
      if (params_->start_on_ground && own.mode == uav_state_t::MODE_DISARMED) {
        uav_command_t arm{}, takeoff{};
        arm.kind = uav_command_t::ARM;
        takeoff.kind = uav_command_t::TAKEOFF;
        takeoff.altitude_m = target_z - own.position_m[2];
        act.Command(t, arm);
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
      uav_command_t go{};
      go.kind = uav_command_t::GOTO;
      go.target_m[0] = pad_.position_m.x();
      go.target_m[1] = pad_.position_m.y();
      go.target_m[2] = target_z;
      go.speed_mps = params_->speed_mps;
      act.Command(t, go);
      approach_ns_ = t;
      stage_ = Stage::kApproach;
      return;
    }
    case Stage::kApproach: {
      // The go-to completes (HOLD) within 1 m of the target on the estimate.
      // (The state must be younger than the command's round trip: two windows.)
      const std::int64_t round_trip_ns = 2 * (tick.t_end_ns - tick.t_begin_ns);
      const bool arrived = own.t_ns >= approach_ns_ + round_trip_ns &&
                           own.mode == uav_state_t::MODE_HOLD &&
                           std::hypot(own.position_m[0] - pad_.position_m.x(),
                                      own.position_m[1] - pad_.position_m.y()) < 1.5;
      if (!arrived) return;
      act.Event(t, "landing_start",
                {{"strategy", StrategyName(params_->strategy)}, {"pad", pad_.pad_id}});
      if (params_->strategy == Strategy::kGpsOnly) {
        uav_command_t land{};
        land.kind = uav_command_t::LAND;
        act.Command(t, land);
        land_ns_ = t;
        stage_ = Stage::kFinal;
      } else {
        act.Camera(t, true);
        vision_ns_ = t;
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
        act.Event(t, "landing_complete",
                  {{"strategy", StrategyName(params_->strategy)}, {"pad", pad_.pad_id}});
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
  engine::UavState est;
  est.t_ns = frame.header.t_ns;
  est.position_m = {own.position_m[0], own.position_m[1], own.position_m[2]};
  est.velocity_m_s = {own.velocity_mps[0], own.velocity_mps[1], own.velocity_mps[2]};
  est.attitude = {frame.attitude_wxyz[0], frame.attitude_wxyz[1], frame.attitude_wxyz[2],
                  frame.attitude_wxyz[3]};
  fiducial::Intrinsics intr;
  intr.width_px = frame.width;
  intr.height_px = frame.height;
  intr.fx = frame.fx;
  intr.fy = frame.fy;
  intr.cx = frame.cx;
  intr.cy = frame.cy;
  // Height above the pad: vision's last, else the estimate's.
  const double height_m = logic_.Counters().first_detection_ns >= 0
                              ? logic_.LastOffsetM()[2]
                              : est.position_m.z() - pad_.position_m.z();
  PadDetector& detector = height_m < params_->low_below_m ? detector_low_ : detector_high_;
  const std::vector<MarkerFix> fixes = detector.Detect(frame.pixels.data(), intr);
  const std::optional<engine::Command> cmd = logic_.Step(landing_, est, fixes);
  const std::int64_t t = tick.t_begin_ns;
  if (params_->trace_frames) {
    const auto offset = logic_.LastOffsetM();
    act.Event(t, "landing_frame",
              {{"frame_ns", frame.header.t_ns},
               {"phase", PhaseName(logic_.CurrentPhase())},
               {"tag", logic_.ReferenceTag()},
               {"seen", logic_.LastFrameSawPad()},
               {"x_m", offset[0]},
               {"y_m", offset[1]},
               {"z_m", offset[2]}});
  }
  if (cmd) act.Command(t, CommandOf(*cmd));
  if (logic_.CurrentPhase() == Phase::kFinal || logic_.CurrentPhase() == Phase::kAborted) {
    act.Camera(t, false);
    land_ns_ = t;
    stage_ = Stage::kFinal;
  }
}

nlohmann::json LandingModuleAgent::Metrics() const {
  const LandingCounters& c = logic_.Counters();
  const bool landed = disarmed_ns_ >= 0;
  const std::int64_t from =
      params_->strategy == Strategy::kGpsOnly ? land_ns_ : c.first_detection_ns;
  nlohmann::json m = {
      {"strategy", StrategyName(params_->strategy)},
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
