#include "camera_publisher.h"

namespace swarmsim::engine {

CameraPublisher::CameraPublisher(const camera::CameraSection& section, camera::Scene scene,
                                 int uav_count, std::uint64_t seed)
    : section_(section),
      scene_(std::move(scene)),
      period_ns_(camera::FramePeriodNs(section.camera)),
      on_(static_cast<std::size_t>(uav_count), false) {
  camera::ValidateCameraParams(section_.camera);
  for (int i = 0; i < uav_count; ++i)
    states_.push_back(camera::MakeCameraState(seed, static_cast<std::uint32_t>(i)));
}

void CameraPublisher::Switch(int uav, bool on) {
  if (uav >= 0 && static_cast<std::size_t>(uav) < on_.size())
    on_[static_cast<std::size_t>(uav)] = on;
}

TimeNs CameraPublisher::NextFrameAfter(TimeNs t_ns) const {
  return (t_ns / period_ns_ + 1) * period_ns_;
}

void CameraPublisher::Render(const Swarm& swarm, TimeNs t_ns, std::vector<camera_frame_t>* frames) {
  if (t_ns < section_.start_ns) return;
  for (int i = 0; i < swarm.Size(); ++i) {
    if (section_.trigger == camera::CameraTrigger::kOnRequest && !on_[static_cast<std::size_t>(i)])
      continue;
    const UavState truth = swarm.Truth(i);
    if (truth.landed || truth.mode == FlightMode::kFailed) continue;
    camera::RenderFrame(section_.camera, scene_, truth.position_m, truth.attitude,
                        &states_[static_cast<std::size_t>(i)], &frame_);
    ++frames_rendered_;
    const UavState estimate = swarm.Estimate(i);
    camera_frame_t m;
    m.uav = i;
    m.attitude_wxyz[0] = estimate.attitude.w();
    m.attitude_wxyz[1] = estimate.attitude.x();
    m.attitude_wxyz[2] = estimate.attitude.y();
    m.attitude_wxyz[3] = estimate.attitude.z();
    m.width = frame_.intrinsics.width_px;
    m.height = frame_.intrinsics.height_px;
    m.fx = frame_.intrinsics.fx;
    m.fy = frame_.intrinsics.fy;
    m.cx = frame_.intrinsics.cx;
    m.cy = frame_.intrinsics.cy;
    m.size = static_cast<std::int32_t>(frame_.pixels.size());
    m.pixels.assign(frame_.pixels.begin(), frame_.pixels.end());
    m.header.t_ns = t_ns;
    frames->push_back(std::move(m));
  }
}

}  // namespace swarmsim::engine
