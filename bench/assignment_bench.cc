// Exact assignment benchmark: reads instances written by
// bench/assignment_vs_scipy.py, times the cost matrix and the exact solve
// with each of the comma-separated starting prices INITS (automatic, auction,
// jonker_volgenant, zero: LapInitNames()), prints one JSON line per instance
// with one solve time and total per init. Times are process CPU time (the
// machine is shared), best of REPEATS.
//
// Instance file: int32 n, then n ground points and n air points, each three
// little-endian float64 (x, y, z) in metres.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <string>
#include <vector>

#include "swarmsim/assignment/lap.h"
#include "swarmsim/core/text.h"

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
  if (argc < 4) {
    std::fprintf(stderr, "usage: bench-assignment REPEATS INIT[,INIT...] INSTANCE.bin...\n");
    return 2;
  }
  const int repeats = std::max(1, std::atoi(argv[1]));
  std::vector<swarmsim::assignment::LapInit> inits;
  try {
    for (const std::string& name : swarmsim::SplitAt(argv[2], ',')) {
      inits.push_back(swarmsim::assignment::LapInitNames().Parse(name, "bench-assignment: init"));
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  }
  for (int a = 3; a < argc; ++a) {
    std::vector<Vec3> ground, air;
    if (!Read(argv[a], ground, air)) {
      std::fprintf(stderr, "bench-assignment: %s: cannot read instance\n", argv[a]);
      return 1;
    }
    const int n = static_cast<int>(ground.size());
    double best_build = 1e300;
    std::vector<double> best_solve(inits.size(), 1e300), total(inits.size(), 0.0);
    for (int r = 0; r < repeats; ++r) {
      const double t0 = CpuMs();
      const std::vector<double> cost = swarmsim::assignment::DistanceMatrix(ground, air);
      best_build = std::min(best_build, CpuMs() - t0);
      for (std::size_t k = 0; k < inits.size(); ++k) {
        std::vector<int> col;
        const double t1 = CpuMs();
        total[k] = swarmsim::assignment::SolveLap(n, cost, col, inits[k]);
        best_solve[k] = std::min(best_solve[k], CpuMs() - t1);
      }
    }
    std::string solve_ms, total_m;
    for (std::size_t k = 0; k < inits.size(); ++k) {
      char buf[64];
      std::snprintf(buf, sizeof buf, "%s%.3f", k ? ", " : "", best_solve[k]);
      solve_ms += buf;
      std::snprintf(buf, sizeof buf, "%s%.10f", k ? ", " : "", total[k]);
      total_m += buf;
    }
    std::printf(
        "{\"file\": \"%s\", \"n\": %d, \"build_ms\": %.3f, \"solve_ms\": [%s], "
        "\"total_m\": [%s]}\n",
        argv[a], n, best_build, solve_ms.c_str(), total_m.c_str());
  }
  return 0;
}
