// What a participant keeps for resending: the last Outbox::kHistorySteps steps, whole.
#include "swarmsim/cosim/outbox.h"

#include <gtest/gtest.h>

#include <chrono>
#include <string>
#include <vector>

#include "swarmsim/cosim/memory_transport.h"

namespace swarmsim::cosim {
namespace {

using namespace std::chrono_literals;

// Publishes one 1 MB message on "DATA" in each of steps 0..9, then asks for each step
// again: the last four are resent byte for byte, older ones are no longer kept (a
// participant of a large swarm holds four steps of its messages, not 32).
TEST(Outbox, KeepsTheLastFourStepsForResending) {
  MemoryBus bus;
  std::unique_ptr<Transport> transport = bus.Connect();  // hears itself, as LCM does
  std::vector<std::vector<std::uint8_t>> heard;
  transport->SetHandler([&heard](std::string_view, std::span<const std::uint8_t> data) {
    heard.emplace_back(data.begin(), data.end());
  });
  Outbox out(*transport, "run", 2);
  std::vector<std::vector<std::uint8_t>> sent;
  for (std::int64_t step = 0; step < 10; ++step) {
    out.BeginStep(step);
    sent.emplace_back(1'000'000, static_cast<std::uint8_t>(step));
    out.PublishEncoded("DATA", out.NextHeader("DATA", step * 10'000'000), sent.back());
  }
  transport->Poll(0us);
  heard.clear();
  for (std::int64_t step = 0; step < 10; ++step) {
    EXPECT_EQ(out.Resend(step, "DATA", {0}), step >= 6) << step;
  }
  transport->Poll(0us);
  ASSERT_EQ(heard.size(), 4u);
  for (int k = 0; k < 4; ++k) EXPECT_EQ(heard[k], sent[6 + k]);
}

}  // namespace
}  // namespace swarmsim::cosim
