#include "swarmsim/cosim/memory_transport.h"

#include <algorithm>
#include <condition_variable>
#include <deque>
#include <string>

namespace swarmsim::cosim {

// One endpoint: a queue filled by the bus, drained by Poll.
class MemoryEndpoint final : public Transport {
 public:
  explicit MemoryEndpoint(MemoryBus* bus) : bus_(bus) {}
  ~MemoryEndpoint() override { bus_->Detach(this); }

  void Publish(std::string_view channel, std::span<const std::uint8_t> data) override {
    bus_->Broadcast(channel, data);
  }

  void SetHandler(Handler handler) override { handler_ = std::move(handler); }

  // The in-memory bus delivers every message; handlers filter.
  void Subscribe(const std::string&) override {}

  int Poll(std::chrono::microseconds timeout) override {
    std::deque<Entry> taken;
    {
      std::unique_lock lock(mutex_);
      ready_.wait_for(lock, timeout, [this] { return !queue_.empty(); });
      taken.swap(queue_);
    }
    for (const Entry& e : taken) {
      if (handler_) handler_(e.channel, e.data);
    }
    return static_cast<int>(taken.size());
  }

  void Deliver(std::string_view channel, std::span<const std::uint8_t> data) {
    {
      std::lock_guard lock(mutex_);
      queue_.push_back({std::string(channel), {data.begin(), data.end()}});
    }
    ready_.notify_one();
  }

 private:
  struct Entry {
    std::string channel;
    std::vector<std::uint8_t> data;
  };
  MemoryBus* bus_;
  Handler handler_;
  std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<Entry> queue_;
};

MemoryBus::~MemoryBus() = default;

std::unique_ptr<Transport> MemoryBus::Connect() {
  auto endpoint = std::make_unique<MemoryEndpoint>(this);
  std::lock_guard lock(mutex_);
  endpoints_.push_back(endpoint.get());
  return endpoint;
}

void MemoryBus::Broadcast(std::string_view channel, std::span<const std::uint8_t> data) {
  std::lock_guard lock(mutex_);
  for (MemoryEndpoint* e : endpoints_) e->Deliver(channel, data);
}

void MemoryBus::Detach(MemoryEndpoint* endpoint) {
  std::lock_guard lock(mutex_);
  std::erase(endpoints_, endpoint);
}

}  // namespace swarmsim::cosim
