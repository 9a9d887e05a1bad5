// The clip kind's row: a reference plays an asset clip ({"clip": "walk", "mode", "speed",
// "start_time", "sync_group"}); clips have no entries of their own (their settings, "clips", are
// shared: compile_clips.cpp, bind_root_motion.cpp, bind_events.cpp).
#include <utility>

#include "compiler.hpp"
#include "nodes/kind_table.hpp"
#include "sinew/graph/instance.hpp"

namespace sinew::graph {

// The C++ builder's functions for the kind (sinew/graph/desc.hpp).
MotionDesc clip_motion(std::string clip, PlayMode mode, double speed, double start_time_s) {
  MotionDesc m;
  m.kind = MotionDesc::Kind::kClip;
  m.name = std::move(clip);
  m.mode = mode;
  m.speed = speed;
  m.start_time_s = start_time_s;
  return m;
}

}  // namespace sinew::graph

namespace sinew::graph::detail {

extern const NodeOps kClipOps;

namespace {

void check_reference(Compiler&, const MotionDesc& m, const std::string& base) { check_clip_playback(m, base); }

NodeIndex expand(Compiler& c, const MotionDesc& m, const std::string& path) {
  ClipNode clip{m.name, path, m.mode, m.speed, m.start_time_s};
  if (!m.sync_group.empty()) clip.sync_group = c.sync_group(m.sync_group);
  c.out().clips_.push_back(std::move(clip));
  return c.add_node(NodeKind::kClip, static_cast<std::uint32_t>(c.out().clips_.size() - 1), path);
}

std::optional<Error> bind(Binding&) { return std::nullopt; }

void sketch(const Definition& def, std::uint32_t index, NodeSketch& out) {
  out.shape = NodeSketch::Shape::kNone;
  out.sublabel = def.clips()[index].clip;
}

}  // namespace

extern const KindRow kClipKind = {
    NodeKind::kClip, "clip", "clip", "clip", nullptr, 1, "", true, &kClipOps,
    nullptr,                                                      // read_items
    nullptr, nullptr, nullptr, nullptr, check_reference, nullptr, expand,  // compile
    bind, nullptr, nullptr, sketch, nullptr, nullptr};

}  // namespace sinew::graph::detail
