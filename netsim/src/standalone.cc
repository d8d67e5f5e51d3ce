#include "swarmsim/netsim/standalone.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <queue>
#include <sstream>
#include <stdexcept>

#include "swarmsim/core/random.h"
#include "swarmsim/core/schema.h"
#include "swarmsim/core/text.h"
#include "swarmsim/netsim/config_yaml.h"
#include "swarmsim/netsim/streams.h"
#include "swarmsim/world/world.h"

namespace swarmsim::netsim {

StandaloneResult RunStandalone(const StandaloneScenario& sc) {
  if (sc.window_ns <= 0) throw std::invalid_argument("window_ms: must be > 0");
  if (sc.node_count < 0 || sc.node_count > kMaxStandaloneNodes)
    throw std::invalid_argument("node_count: must be in [0, " +
                                std::to_string(kMaxStandaloneNodes) + "]");
  Network net(sc.config, sc.node_count, sc.seed,
              Buildings(sc.buildings, sc.config.buildings.grid_cell_m));
  // Next send time per (flow, node), in a min-heap ordered by (time, flow, node).
  struct Next {
    TimeNs t;
    std::size_t flow;
    int node;
    bool operator>(const Next& o) const {
      return t != o.t ? t > o.t : flow != o.flow ? flow > o.flow : node > o.node;
    }
  };
  std::priority_queue<Next, std::vector<Next>, std::greater<>> sends;
  std::vector<TimeNs> period(sc.traffic.size());
  for (std::size_t f = 0; f < sc.traffic.size(); ++f) {
    const TrafficFlow& flow = sc.traffic[f];
    if (!(flow.rate_hz > 0 && flow.rate_hz <= kMaxStandaloneRateHz))
      throw std::invalid_argument(
          "traffic[" + std::to_string(f) +
          "].rate_hz: must be > 0 and <= " + params::ShortestText(kMaxStandaloneRateHz));
    period[f] = SecondsToNs(1.0 / flow.rate_hz);
    std::vector<int> nodes = flow.nodes;
    if (nodes.empty())
      for (int n = 0; n < sc.node_count; ++n) nodes.push_back(n);
    for (int n : nodes) {
      if (n < 0 || n >= sc.node_count)
        throw std::invalid_argument("traffic[" + std::to_string(f) +
                                    "].nodes: " + std::to_string(n) + " is not a node");
      RandomStream phase_draw(sc.seed, StreamComponent::kNetsim, NetsimPurpose::kTraffic,
                              static_cast<std::uint64_t>(n), f);
      const TimeNs phase =
          static_cast<TimeNs>(phase_draw.UniformInt(static_cast<std::uint64_t>(period[f])));
      sends.push(Next{flow.start_ns + phase, f, n});
    }
  }
  std::vector<Vec3> pos(static_cast<std::size_t>(sc.node_count), Vec3::Zero());
  std::size_t next_pos = 0;
  StandaloneResult result;
  std::uint64_t hash = 1469598103934665603ULL;
  const auto mix = [&hash](std::uint64_t v) {
    for (int i = 0; i < 8; ++i) {
      hash ^= (v >> (8 * i)) & 0xff;
      hash *= 1099511628211ULL;
    }
  };
  std::vector<Delivery> out;
  for (TimeNs t = 0; t < sc.duration_ns; t += sc.window_ns) {
    const TimeNs t_end = std::min(t + sc.window_ns, sc.duration_ns);
    bool moved = t == 0;
    while (next_pos < sc.positions.size() && sc.positions[next_pos].t_ns <= t) {
      pos[sc.positions[next_pos].node] = sc.positions[next_pos].position_enu_m;
      ++next_pos;
      moved = true;
    }
    if (moved) net.SetPositions(t, pos);
    while (!sends.empty() && sends.top().t < t_end) {
      Next s = sends.top();
      sends.pop();
      net.Transmit(
          s.t, s.node,
          std::vector<std::uint8_t>(static_cast<std::size_t>(sc.traffic[s.flow].bytes), 0));
      ++result.transmissions;
      s.t += period[s.flow];
      sends.push(s);
    }
    out.clear();
    net.AdvanceTo(t_end, out);
    for (const Delivery& d : out) {
      mix(static_cast<std::uint64_t>(d.t_rx_ns));
      mix(static_cast<std::uint64_t>(d.receiver));
      mix(static_cast<std::uint64_t>(d.sender));
      mix(d.seq);
    }
    result.deliveries += out.size();
  }
  result.statistics = net.GetStatistics();
  result.events = net.EventCount();
  result.delivery_hash = hash;
  return result;
}

namespace {

// "FILE:LINE: key: problem" for `node`.
std::invalid_argument ErrorAt(const std::string& file, const YAML::Node& node,
                              const std::string& key, const std::string& problem) {
  return std::invalid_argument(params::Location(file, node) + ": " + key + ": " + problem);
}

// "FILE:LINE: PARENT.KEY: unknown key, allowed: ALLOWED" for the key `at` (text `key`) of
// the map at `parent` ("" for the document), the key quoted after PARENT when it cannot
// stand in the KEY place (IsPlainKey).
std::invalid_argument UnknownKey(const std::string& file, const YAML::Node& at,
                                 const std::string& parent, const std::string& key,
                                 const std::string& allowed) {
  if (IsPlainKey(key)) {
    return ErrorAt(file, at, parent.empty() ? key : parent + "." + key,
                   "unknown key, allowed: " + allowed);
  }
  return ErrorAt(file, at, parent.empty() ? "(document)" : parent,
                 "unknown key '" + Excerpt(key) + "', allowed: " + allowed);
}

// The number `v` (key `key`), finite and within [lo, hi].
double NumberIn(const std::string& file, const YAML::Node& v, const std::string& key, double lo,
                double hi) {
  double x = NAN;
  if (!v.IsScalar() || !YAML::convert<double>::decode(v, x) || !std::isfinite(x)) {
    throw ErrorAt(file, v, key, "expected a number");
  }
  if (x < lo || x > hi) {
    throw ErrorAt(file, v, key,
                  params::ShortestText(x) + " is out of range [" + params::ShortestText(lo) + ", " +
                      params::ShortestText(hi) + "]");
  }
  return x;
}

// The whole number `v` (key `key`) within [lo, hi].
std::int64_t WholeIn(const std::string& file, const YAML::Node& v, const std::string& key,
                     double lo, double hi) {
  const double x = NumberIn(file, v, key, lo, hi);
  if (x != std::floor(x)) throw ErrorAt(file, v, key, v.Scalar() + " is not a whole number");
  return static_cast<std::int64_t>(x);
}

// Throws unless `path` is a regular file.
void RequireRegularFile(const std::string& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) {
    throw std::runtime_error(path + ": cannot open (not a regular file)");
  }
}

TrafficFlow ParseFlow(const std::string& file, const YAML::Node& f, const std::string& key) {
  if (!f.IsMap()) throw ErrorAt(file, f, key, "expected a map of nodes, bytes, rate_hz, start_s");
  TrafficFlow flow;
  for (const auto& fk : f) {
    const std::string k = fk.first.Scalar();  // "" for a key that is not a scalar
    const YAML::Node& v = fk.second;
    if (k == "nodes") {
      if (v.IsScalar() && v.Scalar() == "all") continue;
      if (!v.IsSequence())
        throw ErrorAt(file, v, key + ".nodes", "expected all or a list of nodes");
      for (std::size_t n = 0; n < v.size(); ++n) {
        flow.nodes.push_back(static_cast<int>(WholeIn(
            file, v[n], key + ".nodes[" + std::to_string(n) + "]", 0, kMaxStandaloneNodes - 1)));
      }
    } else if (k == "bytes") {
      flow.bytes = static_cast<int>(WholeIn(file, v, key + ".bytes", 0, 65507));
    } else if (k == "rate_hz") {
      flow.rate_hz = NumberIn(file, v, key + ".rate_hz", 1e-6, kMaxStandaloneRateHz);
    } else if (k == "start_s") {
      flow.start_ns = SecondsToNs(NumberIn(file, v, key + ".start_s", 0, kMaxStandaloneDurationS));
    } else {
      throw UnknownKey(file, fk.first, key, k, "nodes, bytes, rate_hz, start_s");
    }
  }
  return flow;
}

}  // namespace

std::vector<PositionSample> LoadPositionsCsv(const std::string& path, int* node_count) {
  RequireRegularFile(path);
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  std::vector<PositionSample> out;
  std::vector<int> first_line;  // per node: the line of its earliest sample, 0 if none yet
  std::vector<TimeNs> first_t_ns;
  std::string line;
  int line_no = 0, max_node = -1;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line[0] == '#') continue;
    const std::string at = path + ":" + std::to_string(line_no) + ": ";
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream ss(line);
    std::vector<double> v;
    double x;
    while (ss >> x) v.push_back(x);
    if (!(ss >> std::ws).eof() || (v.size() != 4 && v.size() != 5)) {
      throw std::invalid_argument(at + "(row): expected node,x_m,y_m,z_m or t_s,node,x_m,y_m,z_m");
    }
    const std::size_t k = v.size() - 4;  // index of the node
    if (k == 1 && !(v[0] >= 0 && v[0] <= kMaxStandaloneDurationS)) {
      throw std::invalid_argument(at + "t_s: " + params::ShortestText(v[0]) +
                                  " is out of range [0, " +
                                  params::ShortestText(kMaxStandaloneDurationS) + "]");
    }
    if (v[k] != std::floor(v[k]) || v[k] < 0 || v[k] >= kMaxStandaloneNodes) {
      throw std::invalid_argument(at + "node: " + params::ShortestText(v[k]) +
                                  " is not a node index, allowed: whole numbers 0 to " +
                                  std::to_string(kMaxStandaloneNodes - 1));
    }
    PositionSample p;
    if (k == 1) p.t_ns = SecondsToNs(v[0]);
    p.node = static_cast<int>(v[k]);
    p.position_enu_m = Vec3{v[k + 1], v[k + 2], v[k + 3]};
    max_node = std::max(max_node, p.node);
    if (p.node >= static_cast<int>(first_line.size())) {
      first_line.resize(p.node + 1, 0);
      first_t_ns.resize(p.node + 1, 0);
    }
    if (first_line[p.node] == 0 || p.t_ns < first_t_ns[p.node]) {
      first_line[p.node] = line_no;
      first_t_ns[p.node] = p.t_ns;
    }
    out.push_back(p);
  }
  for (int n = 0; n <= max_node; ++n) {
    if (first_line[n] == 0) {
      throw std::invalid_argument(path + ": node: " + std::to_string(n) +
                                  " has no position; every node from 0 to " +
                                  std::to_string(max_node) + " needs one at t_s 0");
    }
    if (first_t_ns[n] != 0) {
      throw std::invalid_argument(path + ":" + std::to_string(first_line[n]) + ": t_s: node " +
                                  std::to_string(n) + " has no position before " +
                                  params::ShortestText(NsToSeconds(first_t_ns[n])) +
                                  " s; every node needs one at t_s 0");
    }
  }
  std::stable_sort(out.begin(), out.end(), [](const PositionSample& a, const PositionSample& b) {
    return a.t_ns < b.t_ns;
  });
  if (node_count) *node_count = max_node + 1;
  return out;
}

StandaloneScenario LoadStandaloneScenario(const std::string& traffic_yaml_path,
                                          const std::string& positions_csv_path) {
  StandaloneScenario sc;
  sc.positions = LoadPositionsCsv(positions_csv_path, &sc.node_count);
  const std::string& file = traffic_yaml_path;
  YAML::Node doc;
  try {
    doc = params::LoadYamlFile(file);
  } catch (const params::ValidationError& e) {
    throw std::invalid_argument(e.what());
  }
  if (!doc.IsMap()) {
    // An empty file's document has no line.
    throw std::invalid_argument((doc.Mark().is_null() ? file : params::Location(file, doc)) +
                                ": (document): expected a map of seed, duration_s, window_ms, "
                                "radio, buildings, buildings_wgs84, origin, traffic");
  }
  world::WorldParams world;
  world::OriginParams origin;
  YAML::Node traffic_node, buildings_node;
  for (const auto& kv : doc) {
    const std::string key = kv.first.Scalar();  // "" for a key that is not a scalar
    const YAML::Node& v = kv.second;
    if (key == "seed") {
      sc.seed = static_cast<std::uint64_t>(WholeIn(file, v, key, 0, 9007199254740992.0));
    } else if (key == "duration_s") {
      sc.duration_ns = SecondsToNs(NumberIn(file, v, key, 1e-3, kMaxStandaloneDurationS));
    } else if (key == "window_ms") {
      sc.window_ns = MillisToNs(NumberIn(file, v, key, 1e-3, 1e6));
    } else if (key == "radio") {
      sc.config = ParseChannelConfig(v, file);
    } else if (key == "buildings") {
      if (!v.IsScalar()) throw ErrorAt(file, v, key, "expected a GeoJSON file name");
      world.buildings = v.Scalar();
      buildings_node = v;
    } else if (key == "buildings_wgs84") {
      if (!v.IsScalar() || !YAML::convert<bool>::decode(v, world.buildings_wgs84)) {
        throw ErrorAt(file, v, key, "expected true or false");
      }
    } else if (key == "origin") {
      try {
        origin = world::OriginTable().Parse(v, {file, "origin"});
      } catch (const params::ValidationError& e) {
        throw std::invalid_argument(e.what());
      }
    } else if (key == "default_building_height_m") {
      world.default_building_height_m = NumberIn(file, v, key, 0, 1000);
    } else if (key == "traffic") {
      if (!v.IsSequence()) throw ErrorAt(file, v, key, "expected a list of flows");
      traffic_node = v;
    } else {
      throw UnknownKey(file, kv.first, "", key,
                       "seed, duration_s, window_ms, radio, buildings, buildings_wgs84, origin, "
                       "default_building_height_m, traffic");
    }
  }
  double frames = 0;
  for (std::size_t f = 0; f < traffic_node.size(); ++f) {
    const std::string key = "traffic[" + std::to_string(f) + "]";
    sc.traffic.push_back(ParseFlow(file, traffic_node[f], key));
    const TrafficFlow& flow = sc.traffic.back();
    for (const int n : flow.nodes) {
      if (n >= sc.node_count) {
        throw ErrorAt(file, traffic_node[f]["nodes"], key + ".nodes",
                      std::to_string(n) + " is not a node of " + positions_csv_path);
      }
    }
    const double senders = flow.nodes.empty() ? sc.node_count : flow.nodes.size();
    frames += senders * std::ceil(flow.rate_hz * NsToSeconds(sc.duration_ns));
    if (frames > kMaxStandaloneFrames) {
      throw ErrorAt(file, traffic_node[f], key,
                    "the traffic sends up to " + std::to_string(static_cast<long long>(frames)) +
                        " frames in duration_s, more than the " +
                        std::to_string(static_cast<long long>(kMaxStandaloneFrames)) + " allowed");
    }
  }
  if (!world.buildings.empty()) {
    try {
      sc.buildings = world::LoadWorld(world, origin).buildings;
    } catch (const std::exception& e) {
      throw ErrorAt(file, buildings_node, "buildings", e.what());
    }
  }
  return sc;
}

}  // namespace swarmsim::netsim
