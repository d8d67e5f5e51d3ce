// Exact assignment benchmark: reads instances written by
// bench/assignment_vs_scipy.py, times the cost matrix and the
// exact solve (default LapInit::kAutomatic: Jonker–Volgenant initialisation
// up to 600 UAVs, auction prices above; then shortest augmenting paths) and,
// for comparison, the classic Jonker–Volgenant initialisation, prints one
// JSON line per instance. Times are process CPU time (the machine is shared),
// best of REPEATS.
//
// Instance file: int32 n, then n ground points and n air points, each three
// little-endian float64 (x, y, z) in metres.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <vector>

#include "swarmsim/assignment/lap.h"

namespace {

using swarmsim::Vec3;

// Process CPU time, ms.
double CpuMs() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return 1e3 * static_cast<double>(t.tv_sec) + 1e-6 * static_cast<double>(t.tv_nsec);
}

// n points of three float64 each.
bool ReadPoints(std::ifstream& in, std::int32_t n, std::vector<Vec3>& points) {
  std::vector<double> xyz(3 * static_cast<std::size_t>(n));
  in.read(reinterpret_cast<char*>(xyz.data()),
          static_cast<std::streamsize>(xyz.size() * sizeof(double)));
  points.resize(static_cast<std::size_t>(n));
  for (std::size_t i = 0; i < points.size(); ++i) points[i] = swarmsim::ToVec3(&xyz[3 * i]);
  return static_cast<bool>(in);
}

bool Read(const char* path, std::vector<Vec3>& ground, std::vector<Vec3>& air) {
  std::ifstream in(path, std::ios::binary);
  std::int32_t n = 0;
  if (!in.read(reinterpret_cast<char*>(&n), sizeof n) || n < 0) return false;
  return ReadPoints(in, n, ground) && ReadPoints(in, n, air);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: bench-assignment REPEATS INSTANCE.bin...\n");
    return 2;
  }
  const int repeats = std::max(1, std::atoi(argv[1]));
  for (int a = 2; a < argc; ++a) {
    std::vector<Vec3> ground, air;
    if (!Read(argv[a], ground, air)) {
      std::fprintf(stderr, "bench-assignment: %s: cannot read instance\n", argv[a]);
      return 1;
    }
    const int n = static_cast<int>(ground.size());
    double best_build = 1e300, best_solve = 1e300, best_jv = 1e300, total = 0.0, total_jv = 0.0;
    for (int r = 0; r < repeats; ++r) {
      const double t0 = CpuMs();
      const std::vector<double> cost = swarmsim::assignment::DistanceMatrix(ground, air);
      const double t1 = CpuMs();
      std::vector<int> col;
      total = swarmsim::assignment::SolveLap(n, cost, col);
      const double t2 = CpuMs();
      total_jv = swarmsim::assignment::SolveLap(n, cost, col,
                                                swarmsim::assignment::LapInit::kJonkerVolgenant);
      const double t3 = CpuMs();
      best_build = std::min(best_build, t1 - t0);
      best_solve = std::min(best_solve, t2 - t1);
      best_jv = std::min(best_jv, t3 - t2);
    }
    std::printf(
        "{\"file\": \"%s\", \"n\": %d, \"build_ms\": %.3f, \"solve_ms\": %.3f, "
        "\"solve_jv_init_ms\": %.3f, \"total_m\": %.10f, \"total_jv_init_m\": %.10f}\n",
        argv[a], n, best_build, best_solve, best_jv, total, total_jv);
  }
  return 0;
}
