#include "frame.h"

namespace swarmsim::netsim {

std::uint32_t FramePool::New() {
  std::uint32_t slot;
  if (!free_.empty()) {
    slot = free_.back();
    free_.pop_back();
    frames_[slot] = Frame{};
  } else {
    slot = static_cast<std::uint32_t>(frames_.size());
    frames_.emplace_back();
  }
  frames_[slot].uid = next_uid_++;
  frames_[slot].refs = 1;
  return slot;
}

void FramePool::Release(std::uint32_t slot) {
  Frame& f = frames_[slot];
  if (--f.refs == 0) {
    f.payload.reset();
    f.receivers.clear();
    f.receivers.shrink_to_fit();
    free_.push_back(slot);
  }
}

}  // namespace swarmsim::netsim
