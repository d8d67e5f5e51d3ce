// Scene: ground texture lattices and the quads of every pad.
#include "swarmsim/camera/scene.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>
#include <string>

#include "swarmsim/engine/random.h"

namespace swarmsim::camera {
namespace {

// Lattice spacing (m) and amplitude of each texture octave, coarse to fine.
constexpr double kSpacingM[Scene::kOctaves] = {8.0, 2.0, 0.5, 0.12, 0.03, 0.008};
constexpr double kAmplitude[Scene::kOctaves] = {0.30, 0.22, 0.18, 0.12, 0.10, 0.08};

}  // namespace

Scene::Scene(const GroundParams& ground, std::vector<fiducial::PadSpec> pads, std::uint64_t seed)
    : ground_(ground), pads_(std::move(pads)) {
  engine::Rng rng(engine::StreamSeed(seed, engine::StreamId::kGround, 0));
  lattice_.resize(static_cast<std::size_t>(kOctaves) * kLatticeSize * kLatticeSize);
  for (float& v : lattice_) v = static_cast<float>(2.0 * rng.Uniform() - 1.0);

  std::set<std::pair<int, int>> used;  // (family, tag id)
  for (std::size_t i = 0; i < pads_.size(); ++i) {
    const fiducial::PadSpec& pad = pads_[i];
    const std::string where = "pads[" + std::to_string(i) + "]";
    if (pad.markers.empty())
      throw std::invalid_argument(where + ".markers: empty; allowed >= 1 marker");
    const fiducial::TagFamily family(pad.family);
    const double c = std::cos(pad.yaw_rad), s = std::sin(pad.yaw_rad);
    auto to_world_x = [&](double px, double py) { return pad.x_m + c * px - s * py; };
    auto to_world_y = [&](double px, double py) { return pad.y_m + s * px + c * py; };
    double lo_x = 1e300, hi_x = -1e300, lo_y = 1e300, hi_y = -1e300;
    std::vector<SceneQuad> markers;
    for (const fiducial::MarkerSpec& m : pad.markers) {
      if (!(m.size_m > 0.0)) {
        throw std::invalid_argument(where + ": tag " + std::to_string(m.tag_id) +
                                    " size_m: " + std::to_string(m.size_m) + "; allowed > 0");
      }
      if (!used.insert({static_cast<int>(pad.family), m.tag_id}).second) {
        throw std::invalid_argument(where + ": tag " + std::to_string(m.tag_id) +
                                    " used twice; allowed: each tag id once per family");
      }
      const fiducial::TagBitmap bm = family.Bitmap(m.tag_id);  // throws out_of_range
      const double half = fiducial::MarkerOuterWidthM(pad.family, m.size_m) / 2.0;
      lo_x = std::min(lo_x, m.offset_x_m - half);
      hi_x = std::max(hi_x, m.offset_x_m + half);
      lo_y = std::min(lo_y, m.offset_y_m - half);
      hi_y = std::max(hi_y, m.offset_y_m + half);
      SceneQuad q;
      q.pad_index = static_cast<int>(i);
      q.center_x_m = to_world_x(m.offset_x_m, m.offset_y_m);
      q.center_y_m = to_world_y(m.offset_x_m, m.offset_y_m);
      q.z_m = pad.z_m;
      q.yaw_rad = pad.yaw_rad;
      q.half_width_x_m = half;
      q.half_width_y_m = half;
      q.bitmap_cells = bm.width_cells;
      q.bitmap.resize(bm.pixels.size());
      for (std::size_t k = 0; k < bm.pixels.size(); ++k) {
        q.bitmap[k] = static_cast<float>(bm.pixels[k] ? ground_.paper_white : ground_.ink_black);
      }
      markers.push_back(std::move(q));
    }
    SceneQuad board;
    board.pad_index = static_cast<int>(i);
    const double bx = (lo_x + hi_x) / 2.0, by = (lo_y + hi_y) / 2.0;
    board.center_x_m = to_world_x(bx, by);
    board.center_y_m = to_world_y(bx, by);
    board.z_m = pad.z_m;
    board.yaw_rad = pad.yaw_rad;
    board.half_width_x_m = (hi_x - lo_x) / 2.0 + pad.board_margin_m;
    board.half_width_y_m = (hi_y - lo_y) / 2.0 + pad.board_margin_m;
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
