#include "swarmsim/netsim/config_yaml.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <functional>
#include <map>
#include <stdexcept>

namespace swarmsim::netsim {
namespace {

using Setter = std::function<void(const YAML::Node&)>;

std::string Where(const std::string& where, const YAML::Node& n, const std::string& key) {
  const YAML::Mark m = n.Mark();
  return where + (m.line >= 0 ? ":" + std::to_string(m.line + 1) : "") + ": " + key;
}

template <typename T>
T As(const YAML::Node& n, const std::string& where) {
  try {
    return n.as<T>();
  } catch (const YAML::Exception&) {
    throw std::invalid_argument(where + ": wrong type");
  }
}

void ParseMap(const YAML::Node& node, const std::string& where, const std::string& prefix,
              const std::map<std::string, Setter>& setters) {
  if (!node.IsMap())
    throw std::invalid_argument(Where(where, node, prefix) + ": expected a mapping");
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    auto it = setters.find(key);
    if (it == setters.end()) {
      std::string allowed;
      for (const auto& [k, _] : setters) allowed += (allowed.empty() ? "" : ", ") + k;
      throw std::invalid_argument(Where(where, kv.first, prefix + "." + key) +
                                  ": unknown key, allowed: " + allowed);
    }
    try {
      it->second(kv.second);
    } catch (const std::invalid_argument& e) {
      const std::string msg = e.what();
      if (msg.rfind(where, 0) == 0) throw;
      throw std::invalid_argument(Where(where, kv.second, prefix + "." + key) + ": " + msg);
    }
  }
}

#define NUM(field) [&](const YAML::Node& x_) { field = As<double>(x_, ""); }
#define INT(field) [&](const YAML::Node& x_) { field = As<long long>(x_, ""); }
#define BOOL(field) [&](const YAML::Node& x_) { field = As<bool>(x_, ""); }
#define MS(field) [&](const YAML::Node& x_) { field = std::llround(As<double>(x_, "") * 1e6); }
#define US(field) [&](const YAML::Node& x_) { field = std::llround(As<double>(x_, "") * 1e3); }
#define SEC(field) [&](const YAML::Node& x_) { field = std::llround(As<double>(x_, "") * 1e9); }

}  // namespace

ChannelConfig ParseChannelConfig(const YAML::Node& node, const std::string& where) {
  ChannelConfig c;
  const std::string p = "radio";
  ParseMap(
      node, where, p,
      {
          {"model", [&](const YAML::Node& v) { c.model = ParseModelName(As<std::string>(v, "")); }},
          {"ideal",
           [&](const YAML::Node& v) {
             ParseMap(v, where, p + ".ideal", {{"latency_ms", MS(c.ideal.latency_ns)}});
           }},
          {"range",
           [&](const YAML::Node& v) {
             ParseMap(v, where, p + ".range",
                      {{"range_m", NUM(c.range.range_m)}, {"latency_ms", MS(c.range.latency_ns)}});
           }},
          {"ardusim",
           [&](const YAML::Node& v) {
             auto& a = c.ardusim;
             ParseMap(v, where, p + ".ardusim",
                      {{"max_range_m", NUM(a.max_range_m)},
                       {"carrier_sensing", BOOL(a.carrier_sensing)},
                       {"collision_detection", BOOL(a.collision_detection)},
                       {"rx_buffer_bytes", INT(a.rx_buffer_bytes)},
                       {"queue_packets", INT(a.queue_packets)},
                       {"loss_a_per_m2", NUM(a.loss_a_per_m2)},
                       {"loss_b_per_m", NUM(a.loss_b_per_m)}});
           }},
          {"dcf",
           [&](const YAML::Node& v) {
             auto& d = c.dcf;
             ParseMap(v, where, p + ".dcf",
                      {{"standard",
                        [&](const YAML::Node& s) {
                          const std::string name = As<std::string>(s, "");
                          if (name == "80211a")
                            d.standard = PhyStandard::k80211a;
                          else if (name == "80211p")
                            d.standard = PhyStandard::k80211p;
                          else
                            throw std::invalid_argument("'" + name + "', allowed: 80211a, 80211p");
                        }},
                       {"rate_mbps",
                        [&](const YAML::Node& s) {
                          d.rate_bps = std::llround(As<double>(s, "") * 1e6);
                        }},
                       {"mac_overhead_bytes", INT(d.mac_overhead_bytes)},
                       {"tx_power_dbm", NUM(d.tx_power_dbm)},
                       {"tx_gain_dbi", NUM(d.tx_gain_dbi)},
                       {"rx_gain_dbi", NUM(d.rx_gain_dbi)},
                       {"noise_figure_db", NUM(d.noise_figure_db)},
                       {"cca_energy_dbm", NUM(d.cca_energy_dbm)},
                       {"preamble_detection_dbm", NUM(d.preamble_detection_dbm)},
                       {"sensitivity_dbm", NUM(d.sensitivity_dbm)},
                       {"interference_floor_dbm", NUM(d.interference_floor_dbm)},
                       {"aifsn", INT(d.aifsn)},
                       {"cw_min", INT(d.cw_min)},
                       {"queue_packets", INT(d.queue_packets)},
                       {"capture", BOOL(d.capture)},
                       {"capture_threshold_db", NUM(d.capture_threshold_db)},
                       {"capture_window_us", US(d.capture_window_ns)}});
           }},
          {"propagation",
           [&](const YAML::Node& v) {
             auto& q = c.propagation;
             ParseMap(v, where, p + ".propagation",
                      {{"model",
                        [&](const YAML::Node& s) {
                          q.model = ParsePathLossName(As<std::string>(s, ""));
                        }},
                       {"frequency_hz", NUM(q.frequency_hz)},
                       {"system_loss_db", NUM(q.system_loss_db)},
                       {"min_distance_m", NUM(q.min_distance_m)},
                       {"reference_distance_m", NUM(q.reference_distance_m)},
                       {"reference_loss_db", NUM(q.reference_loss_db)},
                       {"exponent", NUM(q.exponent)},
                       {"antenna_height_m", NUM(q.antenna_height_m)},
                       {"shadowing_sigma_db", NUM(q.shadowing_sigma_db)},
                       {"shadowing_coherence_s", SEC(q.shadowing_coherence_ns)},
                       {"nakagami", BOOL(q.nakagami)},
                       {"three_log_d1_m", NUM(q.three_log_d1_m)},
                       {"three_log_d2_m", NUM(q.three_log_d2_m)},
                       {"three_log_n0", NUM(q.three_log_n0)},
                       {"three_log_n1", NUM(q.three_log_n1)},
                       {"three_log_n2", NUM(q.three_log_n2)},
                       {"nakagami_d1_m", NUM(q.nakagami_d1_m)},
                       {"nakagami_d2_m", NUM(q.nakagami_d2_m)},
                       {"nakagami_m0", NUM(q.nakagami_m0)},
                       {"nakagami_m1", NUM(q.nakagami_m1)},
                       {"nakagami_m2", NUM(q.nakagami_m2)}});
           }},
          {"buildings",
           [&](const YAML::Node& v) {
             auto& b = c.buildings;
             ParseMap(v, where, p + ".buildings",
                      {{"wall_loss_db", NUM(b.wall_loss_db)},
                       {"inside_loss_db_per_m", NUM(b.inside_loss_db_per_m)},
                       {"grid_cell_m", NUM(b.grid_cell_m)}});
           }},
          {"culling",
           [&](const YAML::Node& v) {
             auto& k = c.culling;
             ParseMap(v, where, p + ".culling",
                      {{"enabled", BOOL(k.enabled)},
                       {"grid_cell_m", NUM(k.grid_cell_m)},
                       {"shadowing_sigmas", NUM(k.shadowing_sigmas)},
                       {"fading_margin_db", NUM(k.fading_margin_db)}});
           }},
          {"jammers",
           [&](const YAML::Node& v) {
             if (!v.IsSequence()) throw std::invalid_argument("expected a list");
             for (std::size_t i = 0; i < v.size(); ++i) {
               JammerConfig j;
               ParseMap(v[i], where, p + ".jammers[" + std::to_string(i) + "]",
                        {{"x_m", NUM(j.x_m)},
                         {"y_m", NUM(j.y_m)},
                         {"z_m", NUM(j.z_m)},
                         {"tx_power_dbm", NUM(j.tx_power_dbm)},
                         {"duty_cycle", NUM(j.duty_cycle)},
                         {"period_ms", MS(j.period_ns)},
                         {"start_s", SEC(j.start_ns)},
                         {"stop_s", SEC(j.stop_ns)}});
               c.jammers.push_back(j);
             }
           }},
      });
  try {
    Validate(c);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(Where(where, node, "") + e.what());
  }
  return c;
}

}  // namespace swarmsim::netsim
