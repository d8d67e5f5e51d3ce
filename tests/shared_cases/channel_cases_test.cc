// The shared channel cases (channel.json) against the netsim library.
#include <gtest/gtest.h>

#include <cmath>

#include "shared_cases.h"
#include "swarmsim/netsim/config.h"
#include "swarmsim/netsim/error_model.h"
#include "swarmsim/netsim/phy.h"
#include "swarmsim/netsim/propagation.h"

namespace swarmsim::shared_cases {
namespace {

using netsim::PhyStandard;

PhyStandard Standard(const json& name) {
  return netsim::PhyStandardNames().Parse(name.get<std::string>(), "standard");
}

netsim::Modulation Modulation(const std::string& name) {
  if (name == "bpsk") return netsim::Modulation::kBpsk;
  if (name == "qpsk") return netsim::Modulation::kQpsk;
  if (name == "qam16") return netsim::Modulation::kQam16;
  return netsim::Modulation::kQam64;
}

// The fields a case sets on the defaults (the Python PropagationParams(**params)).
netsim::PropagationParams Propagation(const json& fields) {
  netsim::PropagationParams p;
  for (const auto& [key, value] : fields.items()) {
    if (key == "model") {
      p.model = netsim::PathLossModelNames().Parse(value.get<std::string>(), "model");
    } else if (key == "frequency_hz") {
      p.frequency_hz = value;
    } else if (key == "reference_loss_db") {
      p.reference_loss_db = value;
    } else {
      ADD_FAILURE() << "channel.json: propagation field " << key << " is not read by this test";
    }
  }
  return p;
}

class SharedCasesChannel : public ::testing::Test {
 protected:
  const json doc_ = Load("channel.json");
  const double rel_ = doc_.at("relative_tolerance");

  void ExpectClose(double got, double want) const { EXPECT_NEAR(got, want, rel_ * std::abs(want)); }
};

TEST_F(SharedCasesChannel, FrameDurationsAndInterFrameSpaces) {
  for (const json& c : doc_.at("frame_durations")) {
    const PhyStandard s = Standard(c.at("standard"));
    EXPECT_EQ(netsim::FrameDurationNs(s, netsim::ModeOf(s, c.at("rate_bps")), c.at("psdu_bytes")),
              c.at("duration_ns").get<TimeNs>())
        << c.dump();
  }
  for (const json& c : doc_.at("inter_frame_spaces")) {
    const PhyStandard s = Standard(c.at("standard"));
    EXPECT_EQ(netsim::AifsNs(s, c.at("aifsn")), c.at("aifs_ns").get<TimeNs>());
    EXPECT_EQ(netsim::EifsNs(s), c.at("eifs_ns").get<TimeNs>());
  }
  for (const json& c : doc_.at("ardusim_airtimes")) {
    EXPECT_EQ(netsim::ArdusimAirtimeNs(c.at("payload_bytes")), c.at("airtime_ns").get<TimeNs>());
  }
}

TEST_F(SharedCasesChannel, PacketAndBitErrorRates) {
  for (const json& c : doc_.at("packet_error_rates")) {
    SCOPED_TRACE(c.at("standard").get<std::string>() + " " + c.at("rate_bps").dump());
    const PhyStandard s = Standard(c.at("standard"));
    const netsim::OfdmMode mode = netsim::ModeOf(s, c.at("rate_bps"));
    const auto sinr = c.at("sinr").get<std::vector<double>>();
    const auto per = c.at("per").get<std::vector<double>>();
    ASSERT_EQ(sinr.size(), per.size());
    for (std::size_t i = 0; i < sinr.size(); ++i) {
      ExpectClose(netsim::FramePacketErrorRate(s, mode, c.at("psdu_bytes"), sinr[i]), per[i]);
    }
  }
  for (const json& c : doc_.at("uncoded_bers")) {
    const auto sinr = c.at("sinr").get<std::vector<double>>();
    const auto ber = c.at("ber").get<std::vector<double>>();
    ASSERT_EQ(sinr.size(), ber.size());
    for (std::size_t i = 0; i < sinr.size(); ++i) {
      ExpectClose(netsim::UncodedBer(Modulation(c.at("modulation")), sinr[i]), ber[i]);
    }
  }
}

TEST_F(SharedCasesChannel, PathLossAndMaximumRange) {
  for (const json& c : doc_.at("path_losses")) {
    SCOPED_TRACE(c.at("params").dump());
    const netsim::PropagationParams p = Propagation(c.at("params"));
    const auto d = c.at("distance_m").get<std::vector<double>>();
    const auto loss = c.at("loss_db").get<std::vector<double>>();
    ASSERT_EQ(d.size(), loss.size());
    for (std::size_t i = 0; i < d.size(); ++i) {
      ExpectClose(netsim::PathLossAtDistanceDb(p, d[i], c.at("height_tx_m"), c.at("height_rx_m")),
                  loss[i]);
    }
    ExpectClose(netsim::MaxRangeM(p, c.at("budget_db")), c.at("max_range_m"));
  }
}

}  // namespace
}  // namespace swarmsim::shared_cases
