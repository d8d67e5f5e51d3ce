// An in-process bus for unit tests: every endpoint receives every message
// published by any endpoint (itself included, as with LCM's multicast loopback).
#pragma once

#include <memory>
#include <mutex>
#include <vector>

#include "swarmsim/cosim/transport.h"

namespace swarmsim::cosim {

class MemoryEndpoint;

/// The shared medium. Thread-safe; endpoints may live in different threads.
class MemoryBus {
 public:
  MemoryBus() = default;
  MemoryBus(const MemoryBus&) = delete;
  MemoryBus& operator=(const MemoryBus&) = delete;
  ~MemoryBus();

  /// A new endpoint on this bus. The bus must outlive it.
  std::unique_ptr<Transport> Connect();

 private:
  friend class MemoryEndpoint;
  void Broadcast(std::string_view channel, std::span<const std::uint8_t> data);
  void Detach(MemoryEndpoint* endpoint);

  std::mutex mutex_;
  std::vector<MemoryEndpoint*> endpoints_;  // not owned
};

}  // namespace swarmsim::cosim
