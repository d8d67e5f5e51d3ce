// Rendering and detection cost per frame of the downward camera and the pad
// detector (docs/performance.md, "camera and detection"). Not a test.
//
//   bench-vision [frames_per_altitude=40] [quad_decimate=1] [shadow=1] [markers=2]
// For each altitude: the UAV hovers above a two-marker pad (markers=3: the
// three-marker pad) (small tilt, yaw changing per frame) with the default
// camera (640x480, 45 deg, noise, blur, exposure, shadow on); prints ms per
// frame for rendering, for detection, and for encoding + decoding the frame
// as a camera_frame_t (the bus's share; process CPU time, single thread;
// OpenCV set to one thread), and how often the pad's smallest marker was seen.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <opencv2/core.hpp>
#include <vector>

#include "swarmsim/camera/renderer.h"
#include "swarmsim/camera/scene.h"
#include "swarmsim/camera_frame_t.hpp"
#include "swarmsim/landing/pad_detector.h"

namespace {

double CpuMs() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace swarmsim;
  const int frames = argc > 1 ? std::atoi(argv[1]) : 40;
  cv::setNumThreads(1);
  camera::CameraParams cam;
  cam.shadow = argc > 3 ? std::atoi(argv[3]) != 0 : true;
  fiducial::DetectorParams det_params;
  det_params.quad_decimate = argc > 2 ? std::atof(argv[2]) : 1.0;
  const bool three = argc > 4 && std::atoi(argv[4]) == 3;
  const std::vector<fiducial::PadSpec> pads =
      three ? std::vector<fiducial::PadSpec>{fiducial::SideBySidePad(0, 0, Vec3::Zero(), 0,
                                                                     {fiducial::kBigMarkerSizeM,
                                                                      fiducial::kSmallMarkerSizeM,
                                                                      fiducial::kTinyMarkerSizeM},
                                                                     0.04),
                                             fiducial::TwoMarkerPad(2, {4, 0, 0})}
            : std::vector<fiducial::PadSpec>{fiducial::TwoMarkerPad(0, Vec3::Zero()),
                                             fiducial::TwoMarkerPad(1, {4, 0, 0})};
  const int smallest_tag = pads[0].markers.back().tag_id;
  const camera::Scene scene(camera::GroundParams{}, pads, 1);
  landing::PadDetector detector(det_params, pads);
  camera::CameraState st = camera::MakeCameraState(1, 0);
  camera::Frame f;
  std::printf("quad_decimate %.1f, shadow %d, markers %d\n", det_params.quad_decimate,
              cam.shadow ? 1 : 0, three ? 3 : 2);
  std::printf("%8s %12s %12s %12s %10s %10s\n", "alt_m", "render_ms", "detect_ms", "bus_ms",
              "detected", "smallest");
  double all_r = 0, all_d = 0, all_b = 0;
  int n_all = 0;
  for (double h : {30.0, 20.0, 10.0, 5.0, 2.0, 1.0, 0.5, 0.3}) {
    double tr = 0, td = 0, tb = 0;
    int found = 0, smallest = 0;
    for (int i = 0; i < frames; ++i) {
      const double yaw = 0.1 * i;
      const Quat q = Quat(std::cos(yaw / 2), 0.01, -0.01, std::sin(yaw / 2)).normalized();
      const double t0 = CpuMs();
      camera::RenderFrame(cam, scene, {0.01, 0.0, h}, q, &st, &f);
      const double t1 = CpuMs();
      const auto fixes = detector.Detect(f.pixels.data(), f.intrinsics);
      const double t2 = CpuMs();
      camera_frame_t m;
      m.width = f.intrinsics.width_px;
      m.height = f.intrinsics.height_px;
      m.size = static_cast<std::int32_t>(f.pixels.size());
      m.pixels.assign(f.pixels.begin(), f.pixels.end());
      std::vector<std::uint8_t> bytes(static_cast<std::size_t>(m.getEncodedSize()));
      m.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
      camera_frame_t back;
      back.decode(bytes.data(), 0, static_cast<int>(bytes.size()));
      const double t3 = CpuMs();
      tr += t1 - t0, td += t2 - t1, tb += t3 - t2;
      found += !fixes.empty();
      for (const auto& fix : fixes) smallest += fix.tag_id == smallest_tag;
    }
    std::printf("%8.1f %12.2f %12.2f %12.2f %7d/%d %7d/%d\n", h, tr / frames, td / frames,
                tb / frames, found, frames, smallest, frames);
    all_r += tr, all_d += td, all_b += tb, n_all += frames;
  }
  std::printf("%8s %12.2f %12.2f %12.2f\n", "mean", all_r / n_all, all_d / n_all, all_b / n_all);
  return 0;
}
