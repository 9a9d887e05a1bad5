#include "rewind.hpp"

#include <utility>

namespace sinew::cli {

RewindRing::RewindRing(std::shared_ptr<const graph::Binding> binding, std::size_t capacity) {
  frames_.reserve(capacity);
  for (std::size_t i = 0; i < capacity; ++i) frames_.push_back(Frame{graph::Instance(binding), Transform{}, 0.0});
}

void RewindRing::record(const graph::Instance& instance, const Transform& actor, double t_s) {
  if (frames_.empty()) return;
  Frame* frame = nullptr;
  if (size_ < frames_.size()) {
    frame = &frames_[slot(size_)];
    ++size_;
  } else {
    frame = &frames_[first_];
    first_ = (first_ + 1) % frames_.size();
  }
  frame->instance.copy_state_from(instance);
  frame->actor = actor;
  frame->t_s = t_s;
}

void RewindRing::discard_after(std::size_t i) {
  if (i + 1 < size_) size_ = i + 1;
}

std::size_t RewindRing::state_bytes() const {
  std::size_t bytes = 0;
  for (const Frame& frame : frames_) bytes += frame.instance.state_bytes();
  return bytes;
}

}  // namespace sinew::cli
