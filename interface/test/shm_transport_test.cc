// The shared-memory bus: delivery, subscriptions, the ring's wrap-around and
// overrun, messages larger than the ring, errors, and delivery between real processes.
#include "swarmsim/cosim/shm_transport.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace swarmsim::cosim {
namespace {

using namespace std::chrono_literals;

struct Received {
  std::string channel;
  std::vector<std::uint8_t> data;
};

std::string UniqueName(const char* what) {
  return "swarmsim-test-" + std::string(what) + "-" + std::to_string(::getpid());
}

std::vector<std::uint8_t> Bytes(std::size_t n, std::uint8_t seed) {
  std::vector<std::uint8_t> b(n);
  for (std::size_t i = 0; i < n; ++i) b[i] = static_cast<std::uint8_t>(seed + 31 * i);
  return b;
}

void Collect(ShmTransport& t, std::vector<Received>& into) {
  t.SetHandler([&into](std::string_view channel, std::span<const std::uint8_t> data) {
    into.push_back({std::string(channel), {data.begin(), data.end()}});
  });
}

// A coordinator-side bus of 1 MiB named after `what`, collecting `channels`
// (an LCM regular expression) into `got`.
struct Listener {
  Listener(const char* what, const std::string& channels)
      : name(UniqueName(what)), bus(name, ShmTransport::Role::kCoordinator, 1 << 20) {
    Collect(bus, got);
    bus.Subscribe(channels);
  }
  std::string name;
  ShmTransport bus;
  std::vector<Received> got;
};

// A coordinator with a 64 KiB ring named after `what`, and a participant on it
// collecting what it receives into `got` (subscribed to nothing yet).
struct LocalPair {
  explicit LocalPair(const char* what)
      : name(UniqueName(what)),
        coordinator(name, ShmTransport::Role::kCoordinator, 1 << 16),
        participant(name, ShmTransport::Role::kParticipant) {
    Collect(participant, got);
  }
  std::string name;
  ShmTransport coordinator;
  ShmTransport participant;
  std::vector<Received> got;
};

TEST(ShmTransport, DeliversSubscribedChannelsOnlyInOrder) {
  LocalPair pair("order");
  auto& [name, coordinator, participant, got] = pair;
  participant.Subscribe("SWARMSIM/r1/STEP");
  participant.Subscribe("SWARMSIM/r1/DATA.*");
  coordinator.Publish("SWARMSIM/r1/STEP", Bytes(10, 1));
  coordinator.Publish("SWARMSIM/r1/READY", Bytes(10, 2));  // not subscribed
  coordinator.Publish("SWARMSIM/r1/DATA_A", Bytes(0, 3));  // empty payload
  coordinator.Publish("SWARMSIM/r2/STEP", Bytes(10, 4));   // another run
  coordinator.Publish("SWARMSIM/r1/DATA_B", Bytes(5000, 5));
  EXPECT_EQ(participant.Poll(0us), 3);
  ASSERT_EQ(got.size(), 3u);
  EXPECT_EQ(got[0].channel, "SWARMSIM/r1/STEP");
  EXPECT_EQ(got[0].data, Bytes(10, 1));
  EXPECT_EQ(got[1].channel, "SWARMSIM/r1/DATA_A");
  EXPECT_TRUE(got[1].data.empty());
  EXPECT_EQ(got[2].data, Bytes(5000, 5));
  EXPECT_EQ(participant.Poll(1ms), 0);
  EXPECT_EQ(participant.overrun_count(), 0u);
}

TEST(ShmTransport, WrapsAroundTheRingWithoutLosingBytes) {
  LocalPair pair("wrap");
  auto& [name, coordinator, participant, got] = pair;
  participant.Subscribe("C.*");
  // 200 messages of odd sizes through a 64 KiB ring, read every few messages.
  std::size_t expected = 0;
  for (int k = 0; k < 200; ++k) {
    coordinator.Publish("C" + std::to_string(k),
                        Bytes(997 + 13 * (k % 7), static_cast<std::uint8_t>(k)));
    if (k % 5 == 4) expected += participant.Poll(0us);
  }
  expected += participant.Poll(0us);
  ASSERT_EQ(expected, 200u);
  for (int k = 0; k < 200; ++k) {
    EXPECT_EQ(got[k].channel, "C" + std::to_string(k));
    EXPECT_EQ(got[k].data, Bytes(997 + 13 * (k % 7), static_cast<std::uint8_t>(k))) << k;
  }
  EXPECT_EQ(participant.overrun_count(), 0u);
}

TEST(ShmTransport, AReaderOvertakenByTheRingLosesMessagesNotTheBus) {
  LocalPair pair("overrun");
  auto& [name, coordinator, participant, got] = pair;
  participant.Subscribe(".*");
  for (int k = 0; k < 100; ++k) coordinator.Publish("X", Bytes(4000, 0));  // 400 KB through 64 KiB
  participant.Poll(0us);
  EXPECT_GT(participant.overrun_count(), 0u);
  for (const Received& r : got) EXPECT_EQ(r.data, Bytes(4000, 0));  // whatever arrived is intact
  got.clear();
  coordinator.Publish("Y", Bytes(10, 9));
  EXPECT_EQ(participant.Poll(0us), 1);
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].channel, "Y");
}

TEST(ShmTransport, ErrorsNameTheSegment) {
  const std::string name = UniqueName("errors");
  try {
    ShmTransport missing(name, ShmTransport::Role::kParticipant);
    FAIL() << "opened a segment that does not exist";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()),
              "cannot open the shared-memory bus /dev/shm/" + name + ": No such file or directory");
  }
  ShmTransport coordinator(name, ShmTransport::Role::kCoordinator, 1 << 16);
  try {
    ShmTransport twice(name, ShmTransport::Role::kCoordinator, 1 << 16);
    FAIL() << "created the same segment twice";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(std::string(e.what()),
              "cannot create the shared-memory bus /dev/shm/" + name + ": File exists");
  }
}

bool SegmentExists(const std::string& name) { return std::filesystem::exists("/dev/shm/" + name); }

// Three rings' worth in one message: it goes through a side segment, arrives whole
// and in order with the small ones around it, and is removed once every reader
// (the writer's own slot included) has read past it.
TEST(ShmTransport, AMessageThreeTimesTheRingArrivesWhole) {
  LocalPair pair("big");
  auto& [name, coordinator, participant, got] = pair;
  participant.Subscribe("B.*");
  coordinator.Publish("BEFORE", Bytes(100, 1));
  coordinator.Publish("BIG", Bytes(3 << 16, 2));
  coordinator.Publish("BAFTER", Bytes(100, 3));
  EXPECT_TRUE(SegmentExists(name + ".0"));
  EXPECT_EQ(participant.Poll(0us), 3);
  ASSERT_EQ(got.size(), 3u);
  EXPECT_EQ(got[0].data, Bytes(100, 1));
  EXPECT_EQ(got[1].channel, "BIG");
  EXPECT_EQ(got[1].data, Bytes(3 << 16, 2));
  EXPECT_EQ(got[2].data, Bytes(100, 3));
  EXPECT_EQ(participant.overrun_count(), 0u);
  coordinator.Poll(0us);
  coordinator.Publish("BNEXT", Bytes(10, 4));
  EXPECT_FALSE(SegmentExists(name + ".0"));
  // Spilled messages past the ring's wrap-around, read every few messages.
  for (int k = 0; k < 20; ++k) {
    coordinator.Publish("B" + std::to_string(k), Bytes(20000 + k, static_cast<std::uint8_t>(k)));
    if (k % 3 == 2) participant.Poll(0us);
  }
  participant.Poll(0us);
  ASSERT_EQ(got.size(), 24u);
  for (int k = 0; k < 20; ++k) EXPECT_EQ(got[4 + k].data, Bytes(20000 + k, static_cast<std::uint8_t>(k)));
  EXPECT_EQ(participant.overrun_count(), 0u);
}

TEST(ShmTransport, TheCoordinatorRemovesUnreadSideSegments) {
  const std::string name = UniqueName("unread");
  {
    ShmTransport coordinator(name, ShmTransport::Role::kCoordinator, 1 << 16);
    ShmTransport participant(name, ShmTransport::Role::kParticipant);
    participant.Publish("BIG", Bytes(1 << 16, 0));  // then exits, before anyone read it
  }
  EXPECT_FALSE(SegmentExists(name + ".0"));
}

TEST(ShmTransport, TheCoordinatorRemovesTheSegment) {
  const std::string name = UniqueName("unlink");
  { ShmTransport coordinator(name, ShmTransport::Role::kCoordinator, 1 << 16); }
  EXPECT_THROW(ShmTransport(name, ShmTransport::Role::kParticipant), std::runtime_error);
}

// A coordinator that dies without its destructor (SIGKILL) leaves its segment;
// the next coordinator removes it, and leaves the segments of live ones alone.
TEST(ShmTransport, AbandonedSegmentsAreRemoved) {
  const std::string live = UniqueName("live");
  const std::string dead = UniqueName("dead");
  ShmTransport mine(live, ShmTransport::Role::kCoordinator, 1 << 16);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    auto* bus = new ShmTransport(dead, ShmTransport::Role::kCoordinator, 1 << 16);  // never destroyed
    bus->Publish("BIG", Bytes(1 << 16, 0));  // and a side segment
    ::_exit(0);
  }
  ASSERT_EQ(::waitpid(child, nullptr, 0), child);
  ASSERT_NO_THROW(ShmTransport(dead, ShmTransport::Role::kParticipant));  // still there
  ASSERT_TRUE(SegmentExists(dead + ".0"));
  EXPECT_GE(ShmTransport::RemoveAbandoned(), 2);
  EXPECT_THROW(ShmTransport(dead, ShmTransport::Role::kParticipant), std::runtime_error);
  EXPECT_FALSE(SegmentExists(dead + ".0"));
  EXPECT_NO_THROW(ShmTransport(live, ShmTransport::Role::kParticipant));
}

// A child process answers every STEP with a data message and a READY; the
// parent sleeps in Poll and must be woken by each READY, 1000 round trips, and
// must find the data that came before it.
TEST(ShmTransport, ControlMessagesWakeASleepingProcessAndDataComesWithThem) {
  Listener listener("pingpong", "R/READY|R/HELLO|R/DATA");
  auto& [name, parent, got] = listener;
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    int code = 0;
    {
      ShmTransport echo(name, ShmTransport::Role::kParticipant);
      int steps = 0;
      echo.SetHandler([&](std::string_view, std::span<const std::uint8_t> data) {
        echo.Publish("R/DATA", data);
        echo.Publish("R/READY", {});
        ++steps;
      });
      echo.Subscribe("R/STEP");
      echo.Publish("R/HELLO", {});
      while (steps < 1000) {
        if (echo.Poll(5s) == 0) {
          code = 3;
          break;
        }
      }
    }
    ::_exit(code);
  }
  ASSERT_GT(parent.Poll(10s), 0);
  ASSERT_EQ(got.at(0).channel, "R/HELLO");
  for (int k = 0; k < 1000; ++k) {
    got.clear();
    const std::vector<std::uint8_t> payload = Bytes(100, static_cast<std::uint8_t>(k));
    parent.Publish("R/STEP", payload);
    const auto start = std::chrono::steady_clock::now();
    while (got.empty() || got.back().channel != "R/READY") {
      ASSERT_LT(std::chrono::steady_clock::now() - start, 5s) << "no READY for step " << k;
      parent.Poll(5s);
    }
    ASSERT_EQ(got.size(), 2u);
    EXPECT_EQ(got[0].channel, "R/DATA");
    ASSERT_EQ(got[0].data, payload);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  EXPECT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
}

// Forks a process that joins bus `name`, waits 50 ms (for the parent to fall
// asleep), then runs `send` on it and exits.
pid_t SendLater(const std::string& name, const std::function<void(ShmTransport&)>& send) {
  const pid_t child = ::fork();
  if (child == 0) {
    {
      ShmTransport sender(name, ShmTransport::Role::kParticipant);
      ::usleep(50'000);
      send(sender);
    }
    ::_exit(0);
  }
  return child;
}

// Polls bus `what` with `poll` while a child publishes one data message 50 ms in;
// returns how long the poll took.
std::chrono::steady_clock::duration TimeDataPoll(const char* what,
                                                 const std::function<int(ShmTransport&)>& poll) {
  Listener listener(what, "R/DATA");
  const pid_t child =
      SendLater(listener.name, [](ShmTransport& t) { t.Publish("R/DATA", Bytes(10, 1)); });
  EXPECT_GE(child, 0);
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(poll(listener.bus), 1);
  const auto waited = std::chrono::steady_clock::now() - start;
  EXPECT_EQ(listener.got.size(), 1u);
  if (!listener.got.empty()) {
    EXPECT_EQ(listener.got[0].data, Bytes(10, 1));
  }
  ::waitpid(child, nullptr, 0);
  return waited;
}

// Data alone does not wake a sleeper waiting for control messages (PollFor: the
// lockstep's next STEP or READY), but the next poll delivers it.
TEST(ShmTransport, DataAloneDoesNotWakeASleeper) {
  // Slept its whole timeout: nothing woke it.
  EXPECT_GE(TimeDataPoll("nowake", [](ShmTransport& bus) { return bus.PollFor(400ms, 1); }),
            400ms);
}

// Poll waits for any message: a resent data message wakes the process that asked for it.
TEST(ShmTransport, DataWakesASleeperInPoll) {
  // Woken by the message, not by the timeout.
  EXPECT_LT(TimeDataPoll("datawake", [](ShmTransport& bus) { return bus.Poll(5s); }), 4s);
}

// PollFor(n) sleeps through the first n - 1 control messages and wakes at the
// n-th: the coordinator waiting for four READYs wakes once, not four times.
TEST(ShmTransport, PollForWakesAtTheNthControlMessage) {
  Listener listener("pollfor", "R/READY");
  auto& [name, parent, got] = listener;
  const pid_t child = SendLater(name, [](ShmTransport& t) {
    t.Publish("R/READY", Bytes(4, 1));
    t.Publish("R/READY", Bytes(4, 2));
    ::usleep(200'000);
    t.Publish("R/READY", Bytes(4, 3));
  });
  ASSERT_GE(child, 0);
  const auto start = std::chrono::steady_clock::now();
  EXPECT_EQ(parent.PollFor(5s, 3), 3);
  const auto waited = std::chrono::steady_clock::now() - start;
  ASSERT_EQ(got.size(), 3u);
  EXPECT_EQ(got[2].data, Bytes(4, 3));
  // The third comes 200 ms after the first two; the clock started after fork(), when the
  // child may already be on its way, so only the 200 ms are certain: waking at one of the
  // first two would return within a few ms of them.
  EXPECT_GE(waited, 150ms);  // the first two did not wake it
  EXPECT_LT(waited, 4s);     // the third did
  ::waitpid(child, nullptr, 0);
}

}  // namespace
}  // namespace swarmsim::cosim
