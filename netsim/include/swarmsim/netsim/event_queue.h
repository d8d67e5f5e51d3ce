// The discrete-event kernel: a priority queue of events ordered by
// (time, uid), where uid is a counter that increases with every scheduled
// event. Two events at the same nanosecond therefore run in the order they were
// scheduled, independent of the heap's internals. Events can be cancelled
// through the handle Schedule() returns.
//
// ScheduleSorted() schedules many events at once (a frame's arrivals at its
// receivers) with uids taken by TakeUids(): they run in the same order as if
// scheduled one by one, but wait sorted outside the heap, which holds only the
// earliest of each batch. The heap stays as small as the number of batches and
// single events, whatever the number of receivers.
#pragma once

#include <algorithm>
#include <cstdint>
#include <unordered_set>
#include <vector>

#include "swarmsim/core/check.h"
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
    Push(Entry{Event{t_ns, uid, payload}, kSingle});
    return EventHandle{uid};
  }

  // Takes `count` consecutive uids, as `count` Schedule() calls would; returns
  // the first. For events given to ScheduleSorted().
  std::uint64_t TakeUids(std::uint64_t count) {
    const std::uint64_t first = last_uid_ + 1;
    last_uid_ += count;
    return first;
  }

  // Schedules `events` (uids from TakeUids, each used once; times >= Now();
  // sorted by (time, uid)) as one batch; they run exactly as if each had been
  // scheduled alone with its uid. Takes the vector's contents; `events` is left
  // empty (with some capacity to reuse).
  void ScheduleSorted(std::vector<Event>& events) {
    if (events.empty()) return;
    SWARMSIM_ASSERT(std::is_sorted(events.begin(), events.end(), Earlier));
    std::uint32_t b = 0;
    if (free_batches_.empty()) {
      b = static_cast<std::uint32_t>(batches_.size());
      batches_.emplace_back();
    } else {
      b = free_batches_.back();
      free_batches_.pop_back();
    }
    Batch& batch = batches_[b];
    batch.events.swap(events);
    batch.next = 0;
    events.clear();
    Push(Entry{batch.events.front(), b});
  }

  // Cancels a scheduled, not yet popped event; an empty handle is ignored.
  void Cancel(EventHandle handle) {
    if (handle.Valid()) cancelled_.insert(handle.uid);
  }

  // Time of the earliest live event, or kNeverNs when there is none.
  TimeNs NextTime() {
    DropCancelled();
    return heap_.empty() ? kNeverNs : heap_.front().event.t_ns;
  }

  // Removes and returns the earliest live event; the queue must not be empty
  // (check NextTime() first). Advances Now() to its time.
  Event Pop() {
    DropCancelled();
    Event e = heap_.front().event;
    PopTop();
    now_ns_ = e.t_ns;
    return e;
  }

  // Time of the last popped event (or set by SetNow).
  TimeNs Now() const { return now_ns_; }
  // Moves the clock forward to `t_ns` without running events.
  void SetNow(TimeNs t_ns) { now_ns_ = t_ns; }
  // Total number of events ever scheduled.
  std::uint64_t ScheduledCount() const { return last_uid_; }

 private:
  static constexpr std::uint32_t kSingle = 0xffffffffu;  // Entry::batch of a single event
  // A heap entry: an event, and the batch it is the earliest waiting event of.
  struct Entry {
    Event event;
    std::uint32_t batch;  // index in batches_, or kSingle
  };
  // Events of one ScheduleSorted, sorted; events[next] is in the heap.
  struct Batch {
    std::vector<Event> events;
    std::size_t next = 0;
  };

  static bool Earlier(const Event& a, const Event& b) {
    return a.t_ns != b.t_ns ? a.t_ns < b.t_ns : a.uid < b.uid;
  }
  // Heap order: std::*_heap keep the "largest" first, so the later one is less.
  static bool Later(const Entry& a, const Entry& b) { return Earlier(b.event, a.event); }

  void Push(const Entry& entry) {
    heap_.push_back(entry);
    std::push_heap(heap_.begin(), heap_.end(), Later);
  }
  // Removes the earliest event; its batch's next event takes its place.
  void PopTop() {
    std::pop_heap(heap_.begin(), heap_.end(), Later);
    Entry& last = heap_.back();
    if (last.batch != kSingle) {
      Batch& batch = batches_[last.batch];
      if (++batch.next < batch.events.size()) {
        last.event = batch.events[batch.next];
        std::push_heap(heap_.begin(), heap_.end(), Later);
        return;
      }
      free_batches_.push_back(last.batch);
    }
    heap_.pop_back();
  }
  void DropCancelled() {
    while (!cancelled_.empty() && !heap_.empty()) {
      auto it = cancelled_.find(heap_.front().event.uid);
      if (it == cancelled_.end()) return;
      cancelled_.erase(it);
      PopTop();
    }
  }

  std::vector<Entry> heap_;  // binary heap under Later: the earliest event first
  std::vector<Batch> batches_;
  std::vector<std::uint32_t> free_batches_;  // indices of batches_ not in use
  std::unordered_set<std::uint64_t> cancelled_;
  std::uint64_t last_uid_ = 0;
  TimeNs now_ns_ = 0;
};

}  // namespace swarmsim::netsim
