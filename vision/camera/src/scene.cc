// Scene: ground texture lattices and the quads of every pad.
#include "swarmsim/camera/scene.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>
#include <string>

#include "swarmsim/camera/streams.h"
#include "swarmsim/core/check.h"
#include "swarmsim/core/random.h"

namespace swarmsim::camera {
namespace {

// Lattice spacing (m) and amplitude of each texture octave, coarse to fine.
constexpr double kSpacingM[Scene::kOctaves] = {8.0, 2.0, 0.5, 0.12, 0.03, 0.008};
constexpr double kAmplitude[Scene::kOctaves] = {0.30, 0.22, 0.18, 0.12, 0.10, 0.08};

}  // namespace

Scene::Scene(const GroundParams& ground, std::vector<fiducial::PadSpec> pads, std::uint64_t seed)
    : ground_(ground), pads_(std::move(pads)) {
  RandomStream rng(seed, StreamComponent::kVision, VisionPurpose::kGroundTexture, 0);
  lattice_.resize(static_cast<std::size_t>(kOctaves) * kLatticeSize * kLatticeSize);
  for (float& v : lattice_) v = static_cast<float>(rng.Uniform(-1.0, 1.0));

  std::set<std::pair<int, int>> used;  // (family, tag id)
  for (std::size_t i = 0; i < pads_.size(); ++i) {
    const fiducial::PadSpec& pad = pads_[i];
    const std::string where = "pads[" + std::to_string(i) + "]";
    SWARMSIM_THROW_UNLESS(!pad.markers.empty(), where + ".markers: empty; allowed >= 1 marker");
    const fiducial::TagFamily family(pad.family);
    std::vector<SceneQuad> markers;
    for (const fiducial::MarkerSpec& m : pad.markers) {
      const std::string tag = where + ": tag " + std::to_string(m.tag_id);
      SWARMSIM_THROW_UNLESS(m.size_m > 0.0,
                            tag + " size_m: " + std::to_string(m.size_m) + "; allowed > 0");
      const bool first_use = used.insert({static_cast<int>(pad.family), m.tag_id}).second;
      SWARMSIM_THROW_UNLESS(first_use, tag + " used twice; allowed: each tag id once per family");
      const fiducial::TagBitmap bm = family.Bitmap(m.tag_id);  // throws out_of_range
      SceneQuad q;
      q.pad_index = static_cast<int>(i);
      q.center_m << fiducial::PadToWorld(pad, m.offset_m), pad.position_m.z();
      q.yaw_rad = pad.yaw_rad;
      q.half_size_m = Vec2::Constant(fiducial::MarkerOuterWidthM(pad.family, m.size_m) / 2.0);
      q.bitmap_cells = bm.width_cells;
      q.bitmap.resize(bm.pixels.size());
      for (std::size_t k = 0; k < bm.pixels.size(); ++k) {
        q.bitmap[k] = static_cast<float>(bm.pixels[k] ? ground_.paper_white : ground_.ink_black);
      }
      markers.push_back(std::move(q));
    }
    const fiducial::PadBoard pad_board = fiducial::BoardOf(pad);
    SceneQuad board;
    board.pad_index = static_cast<int>(i);
    board.center_m << fiducial::PadToWorld(pad, pad_board.center_m), pad.position_m.z();
    board.yaw_rad = pad.yaw_rad;
    board.half_size_m = pad_board.half_size_m;
    board.bitmap_cells = 1;
    board.bitmap = {static_cast<float>(ground_.paper_white)};
    quads_.push_back(std::move(board));
    for (SceneQuad& q : markers) quads_.push_back(std::move(q));
  }
}

void Scene::OctaveWeights(double footprint_m, float* weights) const {
  double total = 0.0;
  for (double a : kAmplitude) total += a;
  for (int k = 0; k < kOctaves; ++k) {
    const double spacing_px = kSpacingM[k] / std::max(footprint_m, 1e-9);
    const double fade = std::clamp((spacing_px - 2.0) / 2.0, 0.0, 1.0);
    weights[k] = static_cast<float>(ground_.contrast * kAmplitude[k] / total * fade);
  }
}

double Scene::OctaveSpacingM(int k) { return kSpacingM[k]; }

float Scene::GroundReflectance(double x_m, double y_m, const float* w, bool clamp) const {
  const double value = ground_.mean_grey + GroundDetail(x_m, y_m, w);
  return static_cast<float>(clamp ? std::clamp(value, 0.02, 0.98) : value);
}

float Scene::GroundDetail(double x_m, double y_m, const float* w) const {
  constexpr int kMask = kLatticeSize - 1;
  double value = 0.0;
  for (int k = 0; k < kOctaves; ++k) {
    if (w[k] == 0.0f) continue;
    const double gx = x_m / kSpacingM[k] + 37.25 * k;
    const double gy = y_m / kSpacingM[k] - 19.5 * k;
    const double fx = std::floor(gx), fy = std::floor(gy);
    double tx = gx - fx, ty = gy - fy;
    tx = tx * tx * (3.0 - 2.0 * tx);
    ty = ty * ty * (3.0 - 2.0 * ty);
    const int ix = static_cast<int>(static_cast<long long>(fx) & kMask);
    const int iy = static_cast<int>(static_cast<long long>(fy) & kMask);
    const int ix1 = (ix + 1) & kMask, iy1 = (iy + 1) & kMask;
    const float* lat = &lattice_[static_cast<std::size_t>(k) * kLatticeSize * kLatticeSize];
    const double a = lat[iy * kLatticeSize + ix], b = lat[iy * kLatticeSize + ix1];
    const double c = lat[iy1 * kLatticeSize + ix], d = lat[iy1 * kLatticeSize + ix1];
    value += w[k] * ((a + (b - a) * tx) * (1.0 - ty) + (c + (d - c) * tx) * ty);
  }
  return static_cast<float>(value);
}

}  // namespace swarmsim::camera
