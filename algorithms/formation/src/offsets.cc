#include "offsets.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "swarmsim/core/random.h"
#include "swarmsim/geometry/planning_streams.h"

namespace swarmsim::formation::detail {
namespace {

// An integer lattice cell.
struct Cell {
  long long i;
  long long j;
};

// Half-plane index for an exact counter-clockwise angle order from +x.
int AngleClass(const Cell& c) {
  if (c.j == 0 && c.i > 0) return 0;
  if (c.j > 0) return 1;
  if (c.j == 0 && c.i < 0) return 2;
  return 3;
}

// Exact order: by squared radius, then by counter-clockwise angle from +x
// (integer arithmetic only, so the order is the same on every platform).
bool CloserToCentre(const Cell& a, const Cell& b) {
  const long long ra = a.i * a.i + a.j * a.j;
  const long long rb = b.i * b.i + b.j * b.j;
  if (ra != rb) return ra < rb;
  const int qa = AngleClass(a);
  const int qb = AngleClass(b);
  if (qa != qb) return qa < qb;
  return a.i * b.j - a.j * b.i > 0;
}

}  // namespace

std::vector<Vec3> LinearOffsets(int count, double d) {
  std::vector<Vec3> out;
  out.reserve(count);
  for (int i = 0; i < count; ++i) {
    const double k = (i + 1) / 2;
    out.push_back({i % 2 == 1 ? -k * d : k * d, 0.0, 0.0});
  }
  return out;
}

std::vector<Vec3> CircleOffsets(int count, double d) {
  std::vector<Vec3> out{Vec3::Zero()};
  if (count == 1) return out;
  const int ring = count - 1;
  const double radius = count <= 7 ? d : d / (2.0 * std::sin(std::numbers::pi / ring));
  for (int i = 1; i < count; ++i) {
    const double angle = (i - 1) * 2.0 * std::numbers::pi / ring;
    out.push_back({radius * std::cos(angle), radius * std::sin(angle), 0.0});
  }
  return out;
}

std::vector<Vec3> MatrixOffsets(int count, double d) {
  const long long k = static_cast<long long>(std::ceil(std::sqrt(static_cast<double>(count))));
  std::vector<Cell> cells;
  cells.reserve((2 * k + 1) * (2 * k + 1));
  for (long long i = -k; i <= k; ++i) {
    for (long long j = -k; j <= k; ++j) cells.push_back({i, j});
  }
  // The count nearest cells all lie within radius sqrt(count) ≤ k.
  std::partial_sort(cells.begin(), cells.begin() + count, cells.end(), CloserToCentre);
  std::vector<Vec3> out;
  out.reserve(count);
  for (int n = 0; n < count; ++n) {
    out.push_back({static_cast<double>(cells[n].i) * d, static_cast<double>(cells[n].j) * d, 0.0});
  }
  return out;
}

std::vector<Vec3> MeshOffsets(int count, double d) {
  // Lattice directions at 0°, 60°, …, 300° in the basis e1 = (1, 0),
  // e2 = (1/2, √3/2).
  static constexpr int kDir[6][2] = {{1, 0}, {0, 1}, {-1, 1}, {-1, 0}, {0, -1}, {1, -1}};
  const double h = std::sqrt(3.0) / 2.0;
  std::vector<Vec3> out{Vec3::Zero()};
  for (int layer = 1; static_cast<int>(out.size()) < count; ++layer) {
    for (int m = 0; m < 6 && static_cast<int>(out.size()) < count; ++m) {
      for (int s = 0; s < layer && static_cast<int>(out.size()) < count; ++s) {
        const int a = layer * kDir[m][0] + s * kDir[(m + 2) % 6][0];
        const int b = layer * kDir[m][1] + s * kDir[(m + 2) % 6][1];
        out.push_back({(a + 0.5 * b) * d, b * h * d, 0.0});
      }
    }
  }
  out.resize(count);
  return out;
}

std::vector<Vec3> RandomOffsets(int count, double d, std::uint64_t seed) {
  RandomStream rng(seed, StreamComponent::kPlanning, geometry::PlanningPurpose::kFormation);
  const long long side =
      static_cast<long long>(std::ceil(std::sqrt(2.0 * static_cast<double>(count))));
  const double cell = 1.4 * d;    // cell size, m
  const double jitter = 0.2 * d;  // ± jitter per axis, m: 1.4·d − 2·0.2·d = d
  // Cells in doubled coordinates (centred grid, integer for even sides).
  std::vector<Cell> cells;
  cells.reserve(side * side);
  for (long long i = 0; i < side; ++i) {
    for (long long j = 0; j < side; ++j) cells.push_back({2 * i - (side - 1), 2 * j - (side - 1)});
  }
  // Partial Fisher–Yates: the first count cells are a uniform random subset.
  for (int n = 0; n < count; ++n) {
    const std::size_t pick = n + rng.UniformInt(cells.size() - n);
    std::swap(cells[n], cells[pick]);
  }
  std::sort(cells.begin(), cells.begin() + count, CloserToCentre);
  std::vector<Vec3> out;
  out.reserve(count);
  for (int n = 0; n < count; ++n) {
    const double jx = rng.Uniform(-jitter, jitter);
    const double jy = rng.Uniform(-jitter, jitter);
    out.push_back({0.5 * cells[n].i * cell + jx, 0.5 * cells[n].j * cell + jy, 0.0});
  }
  return out;
}

}  // namespace swarmsim::formation::detail
