#include "swarmsim/netsim/standalone.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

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
