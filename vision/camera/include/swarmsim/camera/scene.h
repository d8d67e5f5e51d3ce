// What the cameras look at: the textured ground and the landing pads at their
// true pose, with the marker bitmaps built once from the AprilTag codes.
// Immutable after construction; one Scene serves every UAV's camera.
#pragma once

#include <cstdint>
#include <vector>

#include "swarmsim/camera/camera_params.h"
#include "swarmsim/core/vec.h"
#include "swarmsim/fiducial/pad.h"
#include "swarmsim/fiducial/tag_family.h"

namespace swarmsim::camera {

// One square of the scene lying on the ground: the white pad board or a marker.
struct SceneQuad {
  int pad_index = 0;                ///< index into Scene::Pads()
  Vec3 center_m = Vec3::Zero();     ///< centre, ENU [m] (z: the pad's surface)
  double yaw_rad = 0.0;             ///< rotation about up [rad] (bitmap columns along +x at 0)
  Vec2 half_size_m = Vec2::Zero();  ///< half extents along the quad's x and y [m]
  int bitmap_cells = 1;             ///< bitmap is bitmap_cells x bitmap_cells
  std::vector<float> bitmap;        ///< reflectance per cell, row 0 at the quad's +y edge
};

// The ground texture tables and the pads.
class Scene {
 public:
  // Builds the scene; `seed` is the scenario seed (the texture draws from
  // stream (seed, kVision, VisionPurpose::kGroundTexture, 0), streams.h). Throws
  // std::invalid_argument for a pad without markers, a tag id outside its family, or a tag id used
  // twice.
  Scene(const GroundParams& ground, std::vector<fiducial::PadSpec> pads, std::uint64_t seed);

  // Ground parameters.
  const GroundParams& Ground() const { return ground_; }
  // Pads as given.
  const std::vector<fiducial::PadSpec>& Pads() const { return pads_; }
  // Quads to draw, in drawing order (each pad's board, then its markers).
  const std::vector<SceneQuad>& Quads() const { return quads_; }
  // Ground reflectance at (x, y) m with the texture octaves weighted by
  // `octave_weights` (kOctaves entries, from OctaveWeights). With `clamp`
  // the result is limited to [0.02, 0.98].
  float GroundReflectance(double x_m, double y_m, const float* octave_weights,
                          bool clamp = true) const;
  // The texture part only (no mean grey, no clamp) for the given octave weights.
  float GroundDetail(double x_m, double y_m, const float* octave_weights) const;
  // Lattice spacing of octave `k` (0 = coarsest), m.
  static double OctaveSpacingM(int k);
  // Per-octave weights for a pixel footprint (m); `weights` has kOctaves entries.
  void OctaveWeights(double footprint_m, float* weights) const;

  // Number of texture octaves.
  static constexpr int kOctaves = 6;
  // Side of each octave's random lattice (a power of two), cells.
  static constexpr int kLatticeSize = 256;

 private:
  GroundParams ground_;                  // ground parameters
  std::vector<fiducial::PadSpec> pads_;  // the pads
  std::vector<SceneQuad> quads_;         // boards and markers to draw
  std::vector<float> lattice_;           // kOctaves lattices of kLatticeSize^2 values in [-1, 1]
};

}  // namespace swarmsim::camera
