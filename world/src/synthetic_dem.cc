// The synthetic landscapes: a smooth large-scale profile along x plus fractal value
// noise (hashed lattice values, quintic interpolation). Only +, -, *, / and floor:
// the same bits on every IEEE-754 machine.
#include "swarmsim/world/synthetic_dem.h"

#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "swarmsim/core/random.h"
#include "swarmsim/core/schema.h"

namespace swarmsim::world {

namespace {

// What the lattice draws are for (the stream key's purpose; entity and counter
// are the lattice coordinates, so every value is counter-based).
enum class LatticePurpose : std::uint32_t { kOctave0 = 1 };

// Lattice value in [-1, 1] of octave `octave` at integer (i, j).
double Lattice(std::uint64_t seed, int octave, std::int64_t i, std::int64_t j) {
  const std::uint64_t h = RandomStream::Key(
      seed, StreamComponent::kWorld, static_cast<std::uint32_t>(LatticePurpose::kOctave0) + octave,
      static_cast<std::uint64_t>(i), static_cast<std::uint64_t>(j));
  return static_cast<double>(h >> 11) * (2.0 / 9007199254740992.0) - 1.0;
}

// 6t^5 - 15t^4 + 10t^3: C2-continuous interpolation weight.
double Quintic(double t) { return t * t * t * (t * (t * 6.0 - 15.0) + 10.0); }

// Value noise in [-1, 1] with lattice spacing `wavelength_m`.
double Noise(std::uint64_t seed, int octave, double x, double y, double wavelength_m) {
  const double fx = x / wavelength_m, fy = y / wavelength_m;
  const double ix = std::floor(fx), iy = std::floor(fy);
  const double tx = Quintic(fx - ix), ty = Quintic(fy - iy);
  const auto i = static_cast<std::int64_t>(ix), j = static_cast<std::int64_t>(iy);
  const double v00 = Lattice(seed, octave, i, j), v10 = Lattice(seed, octave, i + 1, j);
  const double v01 = Lattice(seed, octave, i, j + 1), v11 = Lattice(seed, octave, i + 1, j + 1);
  return (1 - ty) * ((1 - tx) * v00 + tx * v10) + ty * ((1 - tx) * v01 + tx * v11);
}

// 0 below a, 1 above b, quintic in between.
double Step(double x, double a, double b) {
  if (x <= a) return 0.0;
  if (x >= b) return 1.0;
  return Quintic((x - a) / (b - a));
}

// 1 at c, 0 beyond c +- half_width: (1 - u^2)^2.
double Bump(double x, double c, double half_width) {
  const double u = (x - c) / half_width;
  if (u <= -1.0 || u >= 1.0) return 0.0;
  return (1 - u * u) * (1 - u * u);
}

struct Octave {
  double amplitude_m;
  double wavelength_m;
};

double RuralHills(std::uint64_t seed, double x, double y) {
  // The hill: 60 m in the west, a gentle 150 m rise over 1.9 km to ~210 m, a steep
  // 130 m fall over 450 m in the east.
  double h = 60.0 + 150.0 * Step(x, 150.0, 2050.0) - 130.0 * Step(x, 2150.0, 2700.0);
  // Everywhere: low rolling relief.
  h += 20.0 * Noise(seed, 0, x, y, 400.0) + 20.0 * Noise(seed, 1, x, y, 150.0);
  // Centre of the mission: abrupt peaks and troughs.
  const double rough = Bump(x, 1100.0, 550.0);
  h += rough * (10.0 * Noise(seed, 2, x, y, 60.0) + 3.0 * Noise(seed, 3, x, y, 25.0));
  return h;
}

double Mountain(std::uint64_t seed, double x, double y) {
  static constexpr Octave kOctaves[] = {
      {250.0, 1500.0}, {125.0, 600.0}, {50.0, 250.0}, {16.0, 90.0}, {4.0, 30.0}};
  double h = 2600.0;
  int octave = 0;
  for (const Octave& o : kOctaves) h += o.amplitude_m * Noise(seed, octave++, x, y, o.wavelength_m);
  return h;
}

}  // namespace

SyntheticDemSpec FullSizeSpec(SyntheticTerrain terrain) {
  SyntheticDemSpec s;
  s.terrain = terrain;
  s.x_max_m = terrain == SyntheticTerrain::kRuralHills ? 3400.0 : 6400.0;
  return s;
}

double SyntheticHeightM(SyntheticTerrain terrain, std::uint64_t seed, double x, double y) {
  return terrain == SyntheticTerrain::kRuralHills ? RuralHills(seed, x, y) : Mountain(seed, x, y);
}

DemGrid GenerateSyntheticDem(const SyntheticDemSpec& spec) {
  if (!(spec.cell_size_m > 0.0)) throw std::invalid_argument("cell_size_m: must be > 0");
  if (!(spec.cell_size_m >= kMinDemCellSizeM && spec.cell_size_m <= kMaxDemCellSizeM)) {
    throw std::invalid_argument("cell_size_m: " + params::ShortestText(spec.cell_size_m) +
                                " is outside the DEM spacings [0.01, 10000] m");
  }
  for (const double v : {spec.x_min_m, spec.x_max_m, spec.y_min_m, spec.y_max_m}) {
    if (!(std::abs(v) <= kMaxDemExtentM))
      throw std::invalid_argument("window: every bound must be finite and within 1e7 m");
  }
  // Counted in double first: the window and spacing above bound them, an int may not.
  const double cols = std::floor((spec.x_max_m - spec.x_min_m) / spec.cell_size_m + 1e-9) + 1;
  const double rows = std::floor((spec.y_max_m - spec.y_min_m) / spec.cell_size_m + 1e-9) + 1;
  if (cols < 2 || rows < 2)
    throw std::invalid_argument(
        "window: needs at least 2 x 2 samples (x_max > x_min, y_max > y_min)");
  if (cols * rows > static_cast<double>(kMaxDemSamples)) {
    throw std::invalid_argument(
        "window: " + std::to_string(static_cast<std::int64_t>(cols * rows)) +
        " samples, more than the maximum " + std::to_string(kMaxDemSamples) + " of a DEM");
  }
  DemGrid g;
  g.cell_size_m = spec.cell_size_m;
  g.xll_m = spec.x_min_m;
  g.yll_m = spec.y_min_m;
  g.ncols = static_cast<int>(cols);
  g.nrows = static_cast<int>(rows);
  g.heights_m.reserve(static_cast<std::size_t>(g.ncols) * g.nrows);
  for (int r = 0; r < g.nrows; ++r) {
    const double y = spec.y_min_m + (g.nrows - 1 - r) * spec.cell_size_m;  // row 0 = north
    for (int c = 0; c < g.ncols; ++c)
      g.heights_m.push_back(
          SyntheticHeightM(spec.terrain, spec.seed, spec.x_min_m + c * spec.cell_size_m, y));
  }
  return g;
}

const EnumTable<SyntheticTerrain>& SyntheticTerrainNames() {
  static const EnumTable<SyntheticTerrain> table{{SyntheticTerrain::kRuralHills, "rural-hills"},
                                                 {SyntheticTerrain::kMountain, "mountain"}};
  return table;
}

}  // namespace swarmsim::world
