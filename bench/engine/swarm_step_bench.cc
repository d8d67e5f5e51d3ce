// Swarm step cost against N UAVs at 250 Hz with autopilots, wind, turbulence,
// GNSS noise and collision/proximity checks on; prints the engine's real-time
// factor (simulated seconds per wall second). Not a test. Usage:
//   bench-engine [sim_seconds=10] [N ...]
// Wall time is measured here only (the engine itself never reads a clock).
#include <time.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "swarmsim/engine/swarm.h"

using namespace swarmsim::engine;

namespace {

double CpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

struct Result {
  double wall_rtf, cpu_rtf;
};

Result RunOnce(int n, double sim_s) {
  EngineConfig c;
  c.wind.mean_speed_m_s = 5.0;  // default turbulence (0.19 * mean)
  std::vector<UavSpec> specs;
  const int side = static_cast<int>(std::ceil(std::sqrt(n)));
  for (int i = 0; i < n; ++i) {
    UavSpec s;
    s.position_m =
        swarmsim::Vec3(10.0 * (i % side), 10.0 * (i / side), 20.0);  // airborne, 10 m grid
    s.owner = "bench";
    specs.push_back(s);
  }
  Swarm swarm(c, specs, 1234);
  // Every UAV flies a 10 m/s go-to across the grid (autopilot fully active).
  for (int i = 0; i < n; ++i) {
    Command g;
    g.type = CommandType::kGoto;
    g.target_m = swarmsim::Vec3(specs[i].position_m.x() + 200.0, specs[i].position_m.y(), 20.0);
    g.speed_m_s = 10.0;
    swarm.ApplyCommand("bench", i, g);
  }
  const auto steps = static_cast<std::int64_t>(sim_s * 100);  // 10 ms exchange steps
  const auto t0 = std::chrono::steady_clock::now();
  const double c0 = CpuSeconds();
  for (std::int64_t k = 1; k <= steps; ++k) {
    swarm.Step(k * 10'000'000);
    swarm.DrainEvents();
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double cpu = CpuSeconds() - c0;
  return {sim_s / wall, sim_s / cpu};
}

}  // namespace

int main(int argc, char** argv) {
  const double sim_s = argc > 1 ? std::atof(argv[1]) : 10.0;
  std::vector<int> ns;
  for (int i = 2; i < argc; ++i) ns.push_back(std::atoi(argv[i]));
  if (ns.empty()) ns = {1, 10, 100, 1000};
  std::printf("%6s %7s %14s %13s %18s\n", "N", "sim_s", "wall_rt_factor", "cpu_rt_factor",
              "cpu_us_per_uav_step");
  for (int n : ns) {
    const double sim = n >= 1000 ? std::min(sim_s, 5.0) : sim_s;
    const Result r = RunOnce(n, sim);
    std::printf("%6d %7.1f %14.1f %13.1f %18.3f\n", n, sim, r.wall_rtf, r.cpu_rtf,
                1e6 / (r.cpu_rtf * 250.0 * n));
    std::fflush(stdout);
  }
  return 0;
}
