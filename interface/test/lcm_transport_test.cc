// The LCM bus: what one process publishes on a run's channels reaches another
// LcmTransport subscribed to them, on the main bus and on the coordinator's.
#include "swarmsim/cosim/lcm_transport.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <string>
#include <utility>
#include <vector>

#include "swarmsim/interface/channels.h"

namespace swarmsim::cosim {
namespace {

using namespace std::chrono_literals;
using Bytes = std::vector<std::uint8_t>;

// A port no run picks (runs count up from 7667) and channels named after this process.
constexpr const char* kUrl = "udpm://239.255.76.67:7991?ttl=0";

std::string Channel(std::string_view what) {
  return "SWARMSIM/lcmtest" + std::to_string(::getpid()) + "/" + std::string(what);
}

// (channel, bytes) of the first `count` messages `t` receives within 2 s.
std::vector<std::pair<std::string, Bytes>> Receive(LcmTransport& t, std::size_t count) {
  std::vector<std::pair<std::string, Bytes>> got;
  t.SetHandler([&got](std::string_view channel, std::span<const std::uint8_t> data) {
    got.emplace_back(channel, Bytes(data.begin(), data.end()));
  });
  for (int i = 0; i < 200 && got.size() < count; ++i) t.Poll(10ms);
  return got;
}

TEST(LcmTransport, DeliversSubscribedChannelsToTheHandler) {
  LcmTransport participant(kUrl);
  LcmTransport coordinator(kUrl, LcmTransport::Role::kCoordinator);
  const std::string data = Channel("STATE");
  const std::string ready = Channel(channels::kReady);
  participant.Subscribe(data);
  coordinator.Subscribe(ready);
  const Bytes bytes{1, 2, 3, 250};

  coordinator.Publish(data, bytes);
  EXPECT_EQ(Receive(participant, 1), (std::vector<std::pair<std::string, Bytes>>{{data, bytes}}));
  participant.Publish(ready, bytes);
  EXPECT_EQ(Receive(coordinator, 1), (std::vector<std::pair<std::string, Bytes>>{{ready, bytes}}));
}

}  // namespace
}  // namespace swarmsim::cosim
