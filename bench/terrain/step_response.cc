// The thesis's PD tuning (§7.3.1, Figs. 7.11-7.12) on the engine, as CSV on stdout:
//   bench-terrain-step-response curves  # t_s and the rise [m] of a 10 m step for Fig. 7.11a
//                                       # (Kp 0..2, Kd 0), Fig. 7.11b (Kp 1.5, Kd 0..1.9),
//                                       # Fig. 7.12
//   bench-terrain-step-response grid    # Kp, Kd 0..2 in 0.1 steps (441 runs): overshoot,
//                                       # rise, settling
#include "swarmsim/terrain/step_response.h"

#include <cstdio>
#include <cstring>
#include <utility>
#include <vector>

namespace {

using swarmsim::terrain::FollowParams;
using swarmsim::terrain::RunStepResponse;
using swarmsim::terrain::StepResponse;

FollowParams Gains(double kp, double kd) {
  FollowParams p;
  p.kp = kp;
  p.kd = kd;
  return p;
}

void Curves() {
  const std::vector<std::pair<double, double>> gains = {{0.0, 0.0}, {0.5, 0.0}, {1.0, 0.0},
                                                        {1.5, 0.0}, {2.0, 0.0}, {1.5, 0.5},
                                                        {1.5, 1.0}, {1.5, 1.9}};
  std::vector<StepResponse> runs;
  std::printf("t_s");
  for (const auto& [kp, kd] : gains) {
    runs.push_back(RunStepResponse(Gains(kp, kd)));
    std::printf(",kp%.1f_kd%.1f", kp, kd);
  }
  std::printf("\n");
  for (std::size_t k = 0; k < runs[0].rise_m.size(); ++k) {
    std::printf("%.1f", 0.2 * static_cast<double>(k + 1));
    for (const StepResponse& r : runs) std::printf(",%.3f", r.rise_m[k]);
    std::printf("\n");
  }
}

void Grid() {
  std::printf("kp,kd,overshoot_percent,rise_s,settle_s\n");
  for (int i = 0; i <= 20; ++i)
    for (int j = 0; j <= 20; ++j) {
      const StepResponse r = RunStepResponse(Gains(0.1 * i, 0.1 * j));
      std::printf("%.1f,%.1f,%.2f,%.1f,%.1f\n", 0.1 * i, 0.1 * j, 100 * r.overshoot, r.rise_s,
                  r.settle_s);
    }
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 2 && std::strcmp(argv[1], "curves") == 0) {
    Curves();
  } else if (argc == 2 && std::strcmp(argv[1], "grid") == 0) {
    Grid();
  } else {
    std::fprintf(stderr, "usage: bench-terrain-step-response curves|grid\n");
    return 2;
  }
  return 0;
}
