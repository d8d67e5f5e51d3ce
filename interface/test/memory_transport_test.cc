// The in-memory bus carries a message of any size whole, as the real buses do
// (shm_transport_test.cc: three rings' worth through the shared-memory bus).
#include "swarmsim/cosim/memory_transport.h"

#include <gtest/gtest.h>

#include <chrono>
#include <string>
#include <vector>

namespace swarmsim::cosim {
namespace {

using namespace std::chrono_literals;

TEST(MemoryTransport, AMessageThreeTimesTheOldSharedMemoryLimitArrivesWhole) {
  MemoryBus bus;
  std::unique_ptr<Transport> sender = bus.Connect();
  std::unique_ptr<Transport> receiver = bus.Connect();
  std::vector<std::uint8_t> got;
  receiver->SetHandler([&got](std::string_view channel, std::span<const std::uint8_t> data) {
    if (channel == "BIG") got.assign(data.begin(), data.end());
  });
  std::vector<std::uint8_t> big(3 * (std::size_t{16} << 20));  // 3 x a quarter of 64 MiB
  for (std::size_t i = 0; i < big.size(); ++i) big[i] = static_cast<std::uint8_t>(i * 31 + i / 4096);
  sender->Publish("BIG", big);
  EXPECT_EQ(receiver->Poll(0us), 1);
  EXPECT_TRUE(got == big);
}

}  // namespace
}  // namespace swarmsim::cosim
