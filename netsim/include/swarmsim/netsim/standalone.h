// Standalone mode: drive a Network without the other processes, from fixed
// (or piecewise-constant) positions and a traffic description, in the same
// 10 ms windows the co-simulation uses. For channel studies and benchmarks.
//
// Traffic description (YAML):
//   seed: 1                 # scenario seed
//   duration_s: 10          # simulated time, (0, 86400]
//   window_ms: 10           # SetPositions / AdvanceTo step
//   radio: {...}            # ChannelConfig, see config_yaml.h
//   buildings: city.geojson # optional, local ENU metres (world/geojson.h)
//   buildings_wgs84: false  # true: [lon, lat] degrees around `origin`, as in a scenario
//   origin: {lat_deg: 39.4823, lon_deg: -0.3464, alt_m: 0}  # the scenario's `origin:`
//   default_building_height_m: 10  # height of buildings without height or levels
//   traffic:                # one or more flows
//     - nodes: all          # "all" or a list of node indices
//       bytes: 100          # payload per packet, [0, 65507]
//       rate_hz: 5          # packets per second per node, (0, 10000]
//       start_s: 0          # first packet at start_s + a random phase in [0, 1/rate)
// Positions file (CSV, '#' comments): lines "node,x_m,y_m,z_m" (static) or
// "t_s,node,x_m,y_m,z_m" (a node keeps a position until its next line); nodes are
// whole numbers below kMaxStandaloneNodes, and every node from 0 to the largest has a
// position at t_s 0.
// Limits, checked before anything is allocated: kMaxStandaloneNodes radios, flows that
// send at most kMaxStandaloneFrames frames in duration_s. Every error is
// "FILE:LINE: key: problem".
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "swarmsim/netsim/buildings.h"
#include "swarmsim/netsim/config.h"
#include "swarmsim/netsim/network.h"

namespace swarmsim::netsim {

// Most radios a standalone run holds.
inline constexpr int kMaxStandaloneNodes = 10000;
// Highest rate of one flow [Hz].
inline constexpr double kMaxStandaloneRateHz = 1e4;
// Longest simulated time [s] (one day).
inline constexpr double kMaxStandaloneDurationS = 86400;
// Most frames the flows of a traffic description may send in duration_s.
inline constexpr double kMaxStandaloneFrames = 1e8;

// One periodic broadcast flow.
struct TrafficFlow {
  std::vector<int> nodes;  // senders; empty = every node
  int bytes = 100;         // payload, bytes
  double rate_hz = 5.0;    // packets per second per sender
  TimeNs start_ns = 0;     // flows start at start_ns + phase
};

// Position of one node from a time on.
struct PositionSample {
  TimeNs t_ns = 0;                     // from this time
  int node = 0;                        // node index
  Vec3 position_enu_m = Vec3::Zero();  // local ENU metres
};

// Everything a standalone run needs.
struct StandaloneScenario {
  ChannelConfig config;                   // the channel
  int node_count = 0;                     // radios
  std::uint64_t seed = 1;                 // scenario seed
  TimeNs duration_ns = 10 * kNsPerS;      // simulated time
  TimeNs window_ns = 10 * kNsPerMs;       // co-simulation window
  std::vector<PositionSample> positions;  // sorted by time; every node at t = 0
  std::vector<TrafficFlow> traffic;       // flows
  std::vector<Building> buildings;        // may be empty
};

// What a standalone run produced.
struct StandaloneResult {
  Statistics statistics;            // per node and per link
  std::uint64_t deliveries = 0;     // frames delivered
  std::uint64_t transmissions = 0;  // Transmit() calls
  std::uint64_t events = 0;         // kernel events run
  std::uint64_t delivery_hash = 0;  // FNV-1a over (t_rx, receiver, sender, seq)
};

// Runs `scenario` window by window. Throws std::invalid_argument on bad input.
StandaloneResult RunStandalone(const StandaloneScenario& scenario);

// Reads a positions file (format above); node_count is 1 + the largest node.
std::vector<PositionSample> LoadPositionsCsv(const std::string& path, int* node_count);

// Reads a traffic description file; positions come from LoadPositionsCsv.
StandaloneScenario LoadStandaloneScenario(const std::string& traffic_yaml_path,
                                          const std::string& positions_csv_path);

}  // namespace swarmsim::netsim
