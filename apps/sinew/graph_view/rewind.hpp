// The graph debugger's rewind: the last `capacity` frames of one character, each the graph
// Instance's whole state (Instance::copy_state_from into a preallocated Instance), the actor's
// scene transform and the graph time. All Instances are made by the constructor (one block each);
// record() then allocates nothing, overwriting the oldest frame once the ring is full.
#pragma once

#include <cstddef>
#include <memory>
#include <vector>

#include "sinew/graph/binding.hpp"
#include "sinew/graph/instance.hpp"
#include "sinew/runtime/transform.hpp"

namespace sinew::cli {

class RewindRing {
 public:
  RewindRing(std::shared_ptr<const graph::Binding> binding, std::size_t capacity);

  // Appends the state after a frame's update (the oldest frame goes when full).
  void record(const graph::Instance& instance, const Transform& actor, double t_s);
  // Keeps frames 0..i, drops the later ones (resuming live from frame i discards its future).
  void discard_after(std::size_t i);
  void clear() { size_ = 0; }

  std::size_t size() const { return size_; }
  std::size_t capacity() const { return frames_.size(); }
  // 0 = the oldest kept frame, size() - 1 = the newest.
  const graph::Instance& instance(std::size_t i) const { return frames_[slot(i)].instance; }
  const Transform& actor(std::size_t i) const { return frames_[slot(i)].actor; }
  double time_s(std::size_t i) const { return frames_[slot(i)].t_s; }
  // Bytes held by the ring (the Instances' blocks).
  std::size_t state_bytes() const;

 private:
  struct Frame {
    graph::Instance instance;
    Transform actor;
    double t_s = 0.0;
  };
  std::size_t slot(std::size_t i) const { return (first_ + i) % frames_.size(); }

  std::vector<Frame> frames_;
  std::size_t first_ = 0;
  std::size_t size_ = 0;
};

}  // namespace sinew::cli
