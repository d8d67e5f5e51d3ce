// The discrete-event kernel: a priority queue of events ordered by
// (time, uid), where uid is a counter that increases with every Schedule().
// Two events at the same nanosecond therefore run in the order they were
// scheduled, independent of the heap's internals. Events can be cancelled
// through the handle Schedule() returns.
#pragma once

#include <cstdint>
#include <queue>
#include <unordered_set>
#include <vector>

#include "swarmsim/core/time.h"

namespace swarmsim::netsim {

// Identifies one scheduled event; 0 is "no event".
struct EventHandle {
  std::uint64_t uid = 0;  // the event's uid, 0 when empty
  // True when the handle refers to an event.
  bool Valid() const { return uid != 0; }
};

// Priority queue of events carrying a plain `Payload` value.
template <typename Payload>
class EventQueue {
 public:
  // One event as returned by Pop().
  struct Event {
    TimeNs t_ns;        // when it happens
    std::uint64_t uid;  // tie-breaker, increasing in scheduling order
    Payload payload;    // what happens
  };

  // Schedules `payload` at `t_ns` (must be >= Now()); returns its handle.
  EventHandle Schedule(TimeNs t_ns, const Payload& payload) {
    const std::uint64_t uid = ++last_uid_;
    heap_.push(Event{t_ns, uid, payload});
    return EventHandle{uid};
  }

  // Cancels a scheduled, not yet popped event; an empty handle is ignored.
  void Cancel(EventHandle handle) {
    if (handle.Valid()) cancelled_.insert(handle.uid);
  }

  // Time of the earliest live event, or kNeverNs when there is none.
  TimeNs NextTime() {
    DropCancelled();
    return heap_.empty() ? kNeverNs : heap_.top().t_ns;
  }

  // Removes and returns the earliest live event; the queue must not be empty
  // (check NextTime() first). Advances Now() to its time.
  Event Pop() {
    DropCancelled();
    Event e = heap_.top();
    heap_.pop();
    now_ns_ = e.t_ns;
    return e;
  }

  // Time of the last popped event (or set by SetNow).
  TimeNs Now() const { return now_ns_; }
  // Moves the clock forward to `t_ns` without running events.
  void SetNow(TimeNs t_ns) { now_ns_ = t_ns; }
  // Number of events popped or pending, including cancelled ones not yet dropped.
  std::size_t PendingCount() const { return heap_.size(); }
  // Total number of events ever scheduled.
  std::uint64_t ScheduledCount() const { return last_uid_; }

 private:
  struct Later {
    bool operator()(const Event& a, const Event& b) const {
      return a.t_ns != b.t_ns ? a.t_ns > b.t_ns : a.uid > b.uid;
    }
  };
  void DropCancelled() {
    while (!cancelled_.empty() && !heap_.empty()) {
      auto it = cancelled_.find(heap_.top().uid);
      if (it == cancelled_.end()) return;
      cancelled_.erase(it);
      heap_.pop();
    }
  }

  std::priority_queue<Event, std::vector<Event>, Later> heap_;
  std::unordered_set<std::uint64_t> cancelled_;
  std::uint64_t last_uid_ = 0;
  TimeNs now_ns_ = 0;
};

}  // namespace swarmsim::netsim
