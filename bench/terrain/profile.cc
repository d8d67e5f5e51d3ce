// The data of thesis Figs. 7.13/7.14 from a run: UAV 0's altitude against the
// terrain under it (engine truth, sampled with the DEM library), its vertical speed,
// and the error statistics on the truth, as CSV on stdout:
//   bench-terrain-profile RUN_DIR DEM.asc [WANTED_AGL_M=20] [EVERY_S=1]
// Rows from leaving waypoint 0 to reaching the last waypoint; the summary goes to stderr.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "swarmsim/world/dem.h"

namespace {

std::vector<double> Cells(const std::string& line) {
  std::vector<double> f;
  std::istringstream cells(line);
  for (std::string c; std::getline(cells, c, ',');) f.push_back(std::stod(c));
  return f;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: bench-terrain-profile RUN_DIR DEM.asc [WANTED_AGL_M] [EVERY_S]\n");
    return 2;
  }
  const std::string run = argv[1];
  const swarmsim::world::DemGrid dem = swarmsim::world::LoadEsriAsciiGrid(argv[2]);
  const double wanted_m = argc > 3 ? std::stod(argv[3]) : 20.0;
  const double every_s = argc > 4 ? std::stod(argv[4]) : 1.0;
  double start_s = -1, end_s = -1;
  std::ifstream events(run + "/events.jsonl");
  for (std::string line; std::getline(events, line);) {
    const nlohmann::json e = nlohmann::json::parse(line);
    if (e["uav"] != 0) continue;
    if (e["kind"] == "muscop_wait_end" && e["waypoint"] == 0) start_s = e["t_s"];
    if (e["kind"] == "muscop_waypoint_reached") end_s = e["t_s"];
  }
  if (start_s < 0 || end_s < start_s) {
    std::fprintf(stderr, "%s: no complete mission leg of UAV 0\n", run.c_str());
    return 1;
  }
  std::ifstream rows(run + "/trajectories.csv");
  std::string line;
  std::getline(rows, line);  // t_s,uav,x_m,y_m,z_m,vx_mps,vy_mps,vz_mps,...
  std::printf("t_s,x_m,terrain_m,z_m,agl_m,vz_mps\n");
  double n = 0, sum = 0, sq = 0, within = 0, next_s = start_s;
  std::vector<int> histogram(21, 0);  // error bins of 1 m from -10 to +10 (ends open)
  while (std::getline(rows, line)) {
    const std::vector<double> f = Cells(line);
    if (f[1] != 0 || f[0] < start_s || f[0] > end_s) continue;
    const double ground = swarmsim::world::HeightAt(dem, f[2], f[3]), agl = f[4] - ground;
    const double error = wanted_m - agl;  // eq. 7.3: reference minus altitude
    ++n;
    sum += error;
    sq += error * error;
    within += std::fabs(error) < 5.0;
    ++histogram[static_cast<std::size_t>(std::lround(std::fmin(10.0, std::fmax(-10.0, error))) +
                                         10)];
    if (f[0] + 1e-9 >= next_s) {
      std::printf("%.1f,%.1f,%.2f,%.2f,%.2f,%.2f\n", f[0] - start_s, f[2], ground, f[4], agl, f[7]);
      next_s += every_s;
    }
  }
  const double mean = sum / n;
  std::fprintf(
      stderr,
      "truth: %g samples, error mean %.4f m, sigma %.4f m, within 5 m %.2f %%\nhistogram [m]:", n,
      mean, std::sqrt((sq - n * mean * mean) / (n - 1)), 100.0 * within / n);
  for (int b = 0; b <= 20; ++b)
    std::fprintf(stderr, " %d:%d", b - 10, histogram[static_cast<std::size_t>(b)]);
  std::fprintf(stderr, "\n");
  return 0;
}
