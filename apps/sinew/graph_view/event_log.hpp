// The graph debugger's event log: (time, name, weight) entries in a ring of fixed capacity, drawn
// as a Dear ImGui list (newest last). add() copies the name into preallocated storage (truncated
// to kMaxNameBytes), so logging allocates nothing once constructed.
//
// Today the viewer logs the transitions it sees taken (EventSource::kTransition, weight = the
// machine's share of the output); clip events (Instance::events(), another helper's work) go in
// with EventSource::kClipEvent and their weight.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

namespace sinew::cli {

enum class EventSource : std::uint8_t { kTransition, kClipEvent, kRewind };

struct EventLogEntry {
  double t_s = 0.0;     // graph time (the debugger's timeline)
  float weight = 1.0f;  // the event's weight in the output when it happened
  EventSource source = EventSource::kTransition;
  std::uint8_t name_bytes = 0;
  std::array<char, 63> name{};  // not terminated; name_bytes long

  std::string_view text() const { return {name.data(), name_bytes}; }
};

class EventLog {
 public:
  static constexpr std::size_t kMaxNameBytes = 63;

  explicit EventLog(std::size_t capacity = 512) : entries_(capacity) {}

  // Appends, dropping the oldest entry when full.
  void add(double t_s, std::string_view name, float weight, EventSource source = EventSource::kClipEvent);
  // Drops the entries later than t_s (a rewind resumed there: that future did not happen).
  void discard_after(double t_s);
  void clear() { size_ = 0; }

  std::size_t size() const { return size_; }
  std::size_t capacity() const { return entries_.size(); }
  std::size_t dropped() const { return dropped_; }  // entries pushed out by the ring
  // 0 = the oldest kept entry.
  const EventLogEntry& entry(std::size_t i) const { return entries_[(first_ + i) % entries_.size()]; }

  // The list, newest at the bottom (scrolled there while it grows), in a child region of the
  // given height. Allocates nothing (formats into stack buffers).
  void draw(float height_px) const;

 private:
  std::vector<EventLogEntry> entries_;
  std::size_t first_ = 0;
  std::size_t size_ = 0;
  std::size_t dropped_ = 0;
};

}  // namespace sinew::cli
