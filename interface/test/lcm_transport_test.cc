// The LCM bus: what one process publishes on a run's channels reaches another
// LcmTransport subscribed to them, on the main bus and on the coordinator's.
#include "swarmsim/cosim/lcm_transport.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <string>
#include <vector>

#include "swarmsim/interface/channels.h"

namespace swarmsim::cosim {
namespace {

using namespace std::chrono_literals;

struct Received {
  std::string channel;
  std::vector<std::uint8_t> data;
};

// A port no run picks (runs count up from 7667) and channels named after this process.
constexpr const char* kUrl = "udpm://239.255.76.67:7991?ttl=0";

std::string Channel(std::string_view what) {
  return "SWARMSIM/lcmtest" + std::to_string(::getpid()) + "/" + std::string(what);
}

std::vector<Received> Receive(LcmTransport& t, std::size_t count) {
  std::vector<Received> got;
  t.SetHandler([&got](std::string_view channel, std::span<const std::uint8_t> data) {
    got.push_back({std::string(channel), {data.begin(), data.end()}});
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
  const std::vector<std::uint8_t> bytes{1, 2, 3, 250};

  coordinator.Publish(data, bytes);
  std::vector<Received> at_participant = Receive(participant, 1);
  ASSERT_EQ(at_participant.size(), 1u);
  EXPECT_EQ(at_participant[0].channel, data);
  EXPECT_EQ(at_participant[0].data, bytes);

  participant.Publish(ready, bytes);
  std::vector<Received> at_coordinator = Receive(coordinator, 1);
  ASSERT_EQ(at_coordinator.size(), 1u);
  EXPECT_EQ(at_coordinator[0].channel, ready);
  EXPECT_EQ(at_coordinator[0].data, bytes);
}

}  // namespace
}  // namespace swarmsim::cosim
