#include "swarmsim/netsim/standalone.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <fstream>
#include <sstream>

#include "swarmsim/netsim/config_yaml.h"

namespace swarmsim::netsim {
namespace {

const std::string kData = "netsim/test/data/";

TEST(Standalone, RunsTheExampleAndCountsEveryPacket) {
  const StandaloneScenario sc =
      LoadStandaloneScenario(kData + "traffic.yaml", kData + "positions.csv");
  EXPECT_EQ(sc.node_count, 4);
  ASSERT_EQ(sc.traffic.size(), 2u);
  const StandaloneResult r = RunStandalone(sc);
  // 4 nodes * 5 Hz * 2 s + 20 Hz * 1.5 s.
  EXPECT_EQ(r.transmissions, 40u + 30u);
  // 40 m apart, nobody is hidden: every frame reaches the 3 others.
  EXPECT_EQ(r.deliveries, 3 * r.transmissions);
  EXPECT_EQ(RunStandalone(sc).delivery_hash, r.delivery_hash);
  const StatisticsSummary sum = Summarize(r.statistics);
  EXPECT_EQ(sum.sent, 70u);
  EXPECT_EQ(sum.rx.delivered, 210u);
  // 100 B frames (208 us) and 500 B frames (744 us) on an idle channel.
  EXPECT_GT(sum.mean_delay_us, 208.0);
  EXPECT_LT(sum.mean_delay_us, 744.0 + 1.0);
  std::ostringstream csv;
  WriteStatisticsCsv(csv, r.statistics);
  std::string header;
  std::getline(std::istringstream(csv.str()) >> std::ws, header);
  EXPECT_EQ(header.rfind("kind,sender,receiver,enqueued,sent,", 0), 0u);
  // node 0: 10 + 30 frames sent, 3 * 10 received from the others.
  EXPECT_NE(csv.str().find("\nnode,0,0,40,40,0,0,30,"), std::string::npos) << csv.str();
}

TEST(Standalone, BadRateIsReportedWithFileAndKey) {
  try {
    LoadStandaloneScenario(kData + "bad_traffic.yaml", kData + "positions.csv");
    FAIL();
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("bad_traffic.yaml"), std::string::npos) << msg;
    EXPECT_NE(msg.find("rate_bps: 7000000 is not an OFDM rate"), std::string::npos) << msg;
  }
}

// Writes `text` to a file of the test's temporary folder; returns its path.
std::string Write(const std::string& name, const std::string& text) {
  std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}

// The error of loading traffic `yaml` with positions `csv`, "" when none.
std::string LoadError(const std::string& yaml, const std::string& csv = "0,0,0,10\n1,40,0,10\n") {
  try {
    LoadStandaloneScenario(Write("t.yaml", yaml), Write("p.csv", csv));
  } catch (const std::exception& e) {
    const std::string msg = e.what();
    const std::string dir = ::testing::TempDir();
    std::string out;
    for (std::size_t k = 0; k < msg.size();) {  // without the temporary folder
      if (msg.compare(k, dir.size(), dir) == 0) {
        k += dir.size();
      } else {
        out += msg[k++];
      }
    }
    return out;
  }
  return "";
}

TEST(Standalone, BadTrafficIsAnErrorAtItsLine) {
  EXPECT_EQ(LoadError("traffic:\n  - {rate_hz: 3e9}\n"),
            "t.yaml:2: traffic[0].rate_hz: 3e+09 is out of range [1e-06, 10000]");
  EXPECT_EQ(LoadError("traffic:\n  - rate_hz: .inf\n"),
            "t.yaml:2: traffic[0].rate_hz: expected a number");
  EXPECT_EQ(LoadError("duration_s: .nan\n"), "t.yaml:1: duration_s: expected a number");
  EXPECT_EQ(LoadError("seed: 1\nduration_s: 1e300\n"),
            "t.yaml:2: duration_s: 1e+300 is out of range [0.001, 86400]");
  EXPECT_EQ(LoadError("traffic: 5\n"), "t.yaml:1: traffic: expected a list of flows");
  EXPECT_EQ(LoadError(""),
            "t.yaml: (document): expected a map of seed, duration_s, window_ms, radio, "
            "buildings, buildings_wgs84, origin, traffic");
  EXPECT_EQ(LoadError("\x01\x7f garbage\n"),
            "t.yaml:1: (document): expected a map of seed, duration_s, window_ms, radio, "
            "buildings, buildings_wgs84, origin, traffic");
  // A key that is not plain text (a ':', a list) is quoted after its parent.
  EXPECT_EQ(LoadError("\"a:b\": 1\n"),
            "t.yaml:1: (document): unknown key 'a:b', allowed: seed, duration_s, window_ms, radio, "
            "buildings, buildings_wgs84, origin, default_building_height_m, traffic");
  EXPECT_EQ(LoadError("? [1]\n: 2\n"),
            "t.yaml:1: (document): unknown key '', allowed: seed, duration_s, window_ms, radio, "
            "buildings, buildings_wgs84, origin, default_building_height_m, traffic");
  EXPECT_EQ(LoadError("traffic:\n  - {\"x:y\": 1}\n"),
            "t.yaml:2: traffic[0]: unknown key 'x:y', allowed: nodes, bytes, rate_hz, start_s");
  EXPECT_EQ(LoadError("traffic:\n  - nodes: [0, 1.7]\n"),
            "t.yaml:2: traffic[0].nodes[1]: 1.7 is not a whole number");
  // 2 nodes * 10 kHz * 1 day: more frames than a run may send, refused before it starts.
  EXPECT_EQ(LoadError("duration_s: 86400\ntraffic:\n  - {nodes: all, rate_hz: 10000}\n"),
            "t.yaml:3: traffic[0]: the traffic sends up to 1728000000 frames in duration_s, "
            "more than the 100000000 allowed");
  EXPECT_EQ(LoadError("traffic:\n  - nodes: [0, 2]\n"),
            "t.yaml:2: traffic[0].nodes: 2 is not a node of p.csv");
  EXPECT_EQ(LoadError("buildings: /dev/zero\n"),
            "t.yaml:1: buildings: /dev/zero: cannot open (not a regular file)");
}

TEST(Standalone, BadPositionsAreAnErrorAtTheirLine) {
  const std::string ok = "traffic: [{rate_hz: 1}]\n";
  EXPECT_EQ(LoadError(ok, "0,0,0,1\n1.7,0,0,0\n"),
            "p.csv:2: node: 1.7 is not a node index, allowed: whole numbers 0 to 9999");
  EXPECT_EQ(LoadError(ok, "100000000,0,0,0\n"),
            "p.csv:1: node: 1e+08 is not a node index, allowed: whole numbers 0 to 9999");
  EXPECT_EQ(LoadError(ok, "0,nan,0,0\n"),
            "p.csv:1: (row): expected node,x_m,y_m,z_m or t_s,node,x_m,y_m,z_m");
  EXPECT_EQ(LoadError(ok, "0,1,0,0 junk\n"),
            "p.csv:1: (row): expected node,x_m,y_m,z_m or t_s,node,x_m,y_m,z_m");
  // Every node up to the largest needs a position from t = 0 (the run reads them there).
  EXPECT_EQ(LoadError(ok, "0,0,0,1\n2,0,0,1\n"),
            "p.csv: node: 1 has no position; every node from 0 to 2 needs one at t_s 0");
  EXPECT_EQ(LoadError(ok, "0,0,0,0,1\n3,1,0,0,1\n2.5,1,5,0,1\n"),
            "p.csv:3: t_s: node 1 has no position before 2.5 s; every node needs one at t_s 0");
}

TEST(Standalone, ARateBeyondTheClockIsRefusedNotACrash) {
  StandaloneScenario sc;
  sc.node_count = 1;
  sc.positions = {PositionSample{}};
  sc.traffic.resize(1);
  sc.traffic[0].rate_hz = 3e9;
  EXPECT_THROW(RunStandalone(sc), std::invalid_argument);
}

TEST(Standalone, Wgs84BuildingsAroundTheOriginAsInAScenario) {
  // The square of geojson_test.cc's Wgs84 case: 0.001 deg east = 86.013 m at 39.5 deg.
  Write("city.geojson", R"({"type": "FeatureCollection", "features": [
    {"type": "Feature", "properties": {},
     "geometry": {"type": "Polygon", "coordinates": [[[-0.4,39.5],[-0.399,39.5],[-0.399,39.501]]]}}]})");
  const std::string yaml = "buildings: " + ::testing::TempDir() +
                           "city.geojson\nbuildings_wgs84: true\n"
                           "origin: {lat_deg: 39.5, lon_deg: -0.4}\n"
                           "default_building_height_m: 12\ntraffic: [{rate_hz: 1}]\n";
  const StandaloneScenario sc =
      LoadStandaloneScenario(Write("t.yaml", yaml), Write("p.csv", "0,0,0,1\n"));
  ASSERT_EQ(sc.buildings.size(), 1u);
  EXPECT_NEAR(sc.buildings[0].footprint_m[1].x(), 86.013, 0.002);
  EXPECT_DOUBLE_EQ(sc.buildings[0].height_m, 12.0);
  EXPECT_EQ(LoadError("origin: {lat_deg: 91}\n"),
            "t.yaml:1: origin.lat_deg: 91 is out of range [-90, 90]");
}

TEST(ConfigYaml, UnknownKeyListsTheAllowedOnes) {
  const YAML::Node n = YAML::Load("model: dcf_80211\ndcf: {rate: 6}\n");
  try {
    ParseChannelConfig(n, "s.yaml");
    FAIL();
  } catch (const std::invalid_argument& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("s.yaml:2: radio.dcf.rate: unknown key (allowed: standard, rate_mbps, "),
              std::string::npos)
        << msg;
  }
  const ChannelConfig c = ParseChannelConfig(
      YAML::Load("model: ardusim_80211a\nardusim: {carrier_sensing: false}\n"), "s.yaml");
  EXPECT_EQ(c.model, ChannelModel::kArdusim80211a);
  EXPECT_FALSE(c.ardusim.carrier_sensing);
}

TEST(ConfigYaml, ChecksTheRangesOfTheScenarioSection) {
  try {
    ParseChannelConfig(YAML::Load("dcf: {tx_power_dbm: 99}\n"), "s.yaml");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "s.yaml:1: radio.dcf.tx_power_dbm: 99 is out of range [-50, 50]");
  }
}

}  // namespace
}  // namespace swarmsim::netsim
