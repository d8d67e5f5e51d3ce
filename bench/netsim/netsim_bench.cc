// bench-netsim: events per second and real-time factor of dcf_80211 against
// the number of broadcasting nodes (every node 100 B at 5 Hz, nodes on a
// square 20 m grid at 30 m altitude by default), with and without culling, with
// and without buildings, on `--threads` channel threads. Results go into
// docs/performance.md.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>

#include "swarmsim/netsim/standalone.h"

using namespace swarmsim::netsim;
using swarmsim::TimeNs;
using swarmsim::Vec3;

namespace {

// Blocks of 20 m x 20 m, 25..45 m tall, every 60 m, under and around the swarm.
std::vector<Building> City(double extent_m) {
  std::vector<Building> city;
  int k = 0;
  for (double x = -100; x < extent_m + 100; x += 60) {
    for (double y = -100; y < extent_m + 100; y += 60) {
      const double h = 25.0 + 20.0 * ((k++ * 7) % 10) / 10.0;
      city.push_back(Building{{{x, y}, {x + 20, y}, {x + 20, y + 20}, {x, y + 20}}, 0.0, h});
    }
  }
  return city;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"netsim dcf_80211 scaling benchmark"};
  std::vector<int> counts = {10, 35, 100, 300, 1000};
  double duration_s = 0;  // 0: 20 s up to 100 nodes, 10 s for 300, 4 s for 1000
  bool moving = false;
  std::string model = "dcf_80211";
  double spacing_m = 20.0;
  int bytes = 100;
  int threads = 1;
  std::string culling_runs = "both", building_runs = "both";
  app.add_option("--nodes", counts, "broadcasting node counts");
  app.add_option("--duration", duration_s, "simulated seconds per run (0 = by size)");
  app.add_flag("--moving", moving,
               "move every node every 10 ms window (defeats neighbour caching)");
  app.add_option("--model", model, "channel model");
  app.add_option("--spacing", spacing_m, "grid spacing [m]")->check(CLI::Range(0.1, 1e4));
  app.add_option("--bytes", bytes, "payload per packet [B]")->check(CLI::Range(0, 4000));
  app.add_option("--threads", threads, "radio.threads (0 = one per hardware thread)")
      ->check(CLI::Range(0, 256));
  app.add_option("--culling", culling_runs, "runs with culling: on, off or both")
      ->check(CLI::IsMember({"on", "off", "both"}));
  app.add_option("--buildings", building_runs, "runs with buildings: yes, no or both")
      ->check(CLI::IsMember({"yes", "no", "both"}));
  CLI11_PARSE(app, argc, argv);

  std::printf(
      "| nodes | culling | buildings | sim s | wall s | CPU s | RTF (wall) | RTF (CPU) | events | "
      "events/s (CPU) | frames sent | deliveries | busy frac |\n");
  std::printf("|---:|:---:|:---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n");
  for (int n : counts) {
    for (bool buildings : {false, true}) {
      if (building_runs != "both" && buildings != (building_runs == "yes")) continue;
      for (bool culling : {true, false}) {
        if (culling_runs != "both" && culling != (culling_runs == "on")) continue;
        StandaloneScenario sc;
        sc.config.model = ChannelModelNames().Parse(model, "--model");
        sc.config.culling.enabled = culling;
        sc.config.threads = threads;
        sc.node_count = n;
        sc.seed = 1;
        const double d = duration_s > 0 ? duration_s : n <= 100 ? 20.0 : n <= 300 ? 10.0 : 4.0;
        sc.duration_ns = swarmsim::SecondsToNs(d);
        const int side = static_cast<int>(std::ceil(std::sqrt(n)));
        const TimeNs windows = moving ? sc.duration_ns / sc.window_ns : 1;
        for (TimeNs w = 0; w < windows; ++w) {
          for (int i = 0; i < n; ++i) {
            const double drift = moving ? 0.05 * static_cast<double>(w) : 0.0;  // 5 m/s east
            sc.positions.push_back(
                PositionSample{w * sc.window_ns, i,
                               Vec3{spacing_m * (i % side) + drift, spacing_m * (i / side), 30.0}});
          }
        }
        sc.traffic.push_back(TrafficFlow{{}, bytes, 5.0, 0});
        if (buildings) sc.buildings = City(spacing_m * side);
        // Wall time and this process's CPU time: the machine is shared, so
        // CPU time is the steadier measure of the work done.
        timespec c0{}, c1{};
        clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &c0);
        const auto t0 = std::chrono::steady_clock::now();
        const StandaloneResult r = RunStandalone(sc);
        const double wall =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &c1);
        const double cpu = static_cast<double>(c1.tv_sec - c0.tv_sec) +
                           1e-9 * static_cast<double>(c1.tv_nsec - c0.tv_nsec);
        std::uint64_t sent = 0;
        double busy = 0;
        for (const auto& s : r.statistics.nodes) {
          sent += s.sent;
          busy += s.observed_ns
                      ? static_cast<double>(s.busy_ns) / static_cast<double>(s.observed_ns)
                      : 0.0;
        }
        std::printf(
            "| %d | %s | %s | %.0f | %.3f | %.3f | %.1f | %.1f | %llu | %.3g | %llu | %llu | %.3f "
            "|\n",
            n, culling ? "on" : "off", buildings ? "yes" : "no", d, wall, cpu, d / wall, d / cpu,
            static_cast<unsigned long long>(r.events), static_cast<double>(r.events) / cpu,
            static_cast<unsigned long long>(sent), static_cast<unsigned long long>(r.deliveries),
            busy / n);
        std::fflush(stdout);
      }
    }
  }
  return 0;
}
