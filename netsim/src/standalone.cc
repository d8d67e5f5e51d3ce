#include "swarmsim/netsim/standalone.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <queue>
#include <sstream>
#include <stdexcept>

#include "swarmsim/core/random.h"
#include "swarmsim/netsim/config_yaml.h"
#include "swarmsim/netsim/streams.h"
#include "swarmsim/world/geojson.h"

namespace swarmsim::netsim {

StandaloneResult RunStandalone(const StandaloneScenario& sc) {
  if (sc.window_ns <= 0) throw std::invalid_argument("window_ms: must be > 0");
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
    if (!(flow.rate_hz > 0))
      throw std::invalid_argument("traffic[" + std::to_string(f) + "].rate_hz: must be > 0");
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
  std::vector<Vec3> pos(static_cast<std::size_t>(sc.node_count));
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

std::vector<PositionSample> LoadPositionsCsv(const std::string& path, int* node_count) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open");
  std::vector<PositionSample> out;
  std::string line;
  int line_no = 0, max_node = -1;
  while (std::getline(in, line)) {
    ++line_no;
    if (line.empty() || line[0] == '#') continue;
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream ss(line);
    std::vector<double> v;
    double x;
    while (ss >> x) v.push_back(x);
    PositionSample p;
    if (v.size() == 4) {
      p.node = static_cast<int>(v[0]);
      p.position_enu_m = Vec3{v[1], v[2], v[3]};
    } else if (v.size() == 5) {
      p.t_ns = SecondsToNs(v[0]);
      p.node = static_cast<int>(v[1]);
      p.position_enu_m = Vec3{v[2], v[3], v[4]};
    } else {
      throw std::invalid_argument(path + ":" + std::to_string(line_no) +
                                  ": expected node,x_m,y_m,z_m or t_s,node,x_m,y_m,z_m");
    }
    if (p.node < 0)
      throw std::invalid_argument(path + ":" + std::to_string(line_no) + ": node must be >= 0");
    max_node = std::max(max_node, p.node);
    out.push_back(p);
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
  YAML::Node doc;
  try {
    doc = YAML::LoadFile(traffic_yaml_path);
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(traffic_yaml_path + ": " + e.what());
  }
  const auto at = [&](const YAML::Node& n, const std::string& key) {
    return traffic_yaml_path + ":" + std::to_string(n.Mark().line + 1) + ": " + key;
  };
  for (const auto& kv : doc) {
    const std::string key = kv.first.as<std::string>();
    const YAML::Node& v = kv.second;
    try {
      if (key == "seed")
        sc.seed = v.as<std::uint64_t>();
      else if (key == "duration_s")
        sc.duration_ns = SecondsToNs(v.as<double>());
      else if (key == "window_ms")
        sc.window_ns = MillisToNs(v.as<double>());
      else if (key == "radio")
        sc.config = ParseChannelConfig(v, traffic_yaml_path);
      else if (key == "buildings")
        sc.buildings = world::LoadGeoJsonBuildings(v.as<std::string>());
      else if (key == "traffic") {
        for (const auto& f : v) {
          TrafficFlow flow;
          for (const auto& fk : f) {
            const std::string k = fk.first.as<std::string>();
            if (k == "nodes") {
              if (fk.second.IsScalar() && fk.second.as<std::string>() == "all") continue;
              flow.nodes = fk.second.as<std::vector<int>>();
            } else if (k == "bytes")
              flow.bytes = fk.second.as<int>();
            else if (k == "rate_hz")
              flow.rate_hz = fk.second.as<double>();
            else if (k == "start_s")
              flow.start_ns = SecondsToNs(fk.second.as<double>());
            else
              throw std::invalid_argument(at(fk.first, "traffic." + k) +
                                          ": unknown key, allowed: nodes, bytes, rate_hz, start_s");
          }
          sc.traffic.push_back(flow);
        }
      } else {
        throw std::invalid_argument(
            at(kv.first, key) +
            ": unknown key, allowed: seed, duration_s, window_ms, radio, buildings, traffic");
      }
    } catch (const YAML::Exception&) {
      throw std::invalid_argument(at(v, key) + ": wrong type");
    }
  }
  return sc;
}

}  // namespace swarmsim::netsim
