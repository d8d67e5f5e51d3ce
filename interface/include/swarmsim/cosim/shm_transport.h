// The same-host bus: one shared-memory ring that every process of a run maps.
// A publish is a copy into the ring and, for each process that subscribed to
// the channel and sleeps waiting for it (a control message in PollFor, any
// message in Poll), one futex wake; nothing else wakes a process. It is
// the default when every participant is a C++ process on this host; LCM
// (lcm_transport.h) stays for Python participants and multi-host runs.
#pragma once

#include <memory>
#include <string>

#include "swarmsim/cosim/transport.h"

namespace swarmsim::cosim {

/// Shared-memory transport of one run. The coordinator creates the segment
/// (`/dev/shm/<name>`), participants open it; it holds a byte ring of messages
/// and one slot per reader (its subscriptions, its wake word, how far it has read).
/// A message larger than a quarter of the ring goes to a side segment of its own
/// (`/dev/shm/<name>.<serial>`), referenced from the ring, which its writer removes
/// once every reader has read past it. A reader that falls a whole ring behind
/// loses the overwritten messages, which the lockstep protocol re-requests like
/// lost datagrams.
class ShmTransport final : public Transport {
 public:
  /// Who creates the segment.
  enum class Role { kParticipant, kCoordinator };

  /// Default ring size [bytes]. Every process maps it whole up front (MAP_POPULATE), so
  /// a run takes no page faults on the bus; a 4096 x 4096 camera frame still fits.
  static constexpr std::size_t kDefaultRingBytes = std::size_t{64} << 20;
  /// Most readers (processes) one segment serves.
  static constexpr int kMaxReaders = 64;

  /// Coordinator: creates segment `name` (a single path component, e.g.
  /// "swarmsim-<run_id>") with a ring of `ring_bytes`, failing if it exists.
  /// Participant: opens the existing segment. Throws std::runtime_error naming
  /// the segment and the system error.
  ShmTransport(const std::string& name, Role role, std::size_t ring_bytes = kDefaultRingBytes);
  /// Frees this process's reader slot and removes its side segments that every reader
  /// has read; the coordinator also removes the name and every side segment left.
  ~ShmTransport() override;

  /// Copies the message into the ring (or, if larger than a quarter of the ring, into a
  /// side segment); wakes the sleeping readers subscribed to `channel` that wait for it
  /// (a data message wakes only those in Poll). Throws
  /// std::runtime_error if /dev/shm has no room for it.
  void Publish(std::string_view channel, std::span<const std::uint8_t> data) override;
  void SetHandler(Handler handler) override;
  /// `channel` is an LCM-style regular expression matched against whole channel names.
  void Subscribe(const std::string& channel) override;
  /// Sleeps until a message on a subscribed channel, data included, is published or
  /// `timeout` passes (a requester waiting for resent data).
  int Poll(std::chrono::microseconds timeout) override;
  /// Sleeps until `control_messages` control messages for this reader have been
  /// published since it went to sleep (not at the first), or `timeout` passes.
  int PollFor(std::chrono::microseconds timeout, int control_messages) override;

  /// Removes the segments in /dev/shm ("swarmsim-*") whose creating process has
  /// died without removing them (a coordinator killed by SIGKILL), and the side
  /// segments ("swarmsim-*.<serial>") of buses that are gone. Returns how many.
  static int RemoveAbandoned();

  /// Messages this reader lost because the ring overtook it or their side segment was
  /// gone (for tests and logs).
  std::uint64_t overrun_count() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace swarmsim::cosim
