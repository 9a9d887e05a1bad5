// The property of the command log: 1,000 random operations on each example graph (valid and
// invalid ones, undo and redo among them), then undo-all gives the loaded text byte for byte and
// redo-all the text before the undo.
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "sinew/editor/document.hpp"
#include "sinew/editor/kind_schema.hpp"

namespace sinew::editor {
namespace {

using graph::NodeKind;
namespace fs = std::filesystem;

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<fs::path> example_graphs() {
  std::vector<fs::path> out;
  for (const auto& e : fs::directory_iterator(fs::path(SINEW_SOURCE_DIR) / "examples")) {
    if (e.path().extension() != ".json") continue;
    if (read(e.path()).find("\"sinew-graph\"") == std::string::npos) continue;
    out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

class RandomEditor {
 public:
  RandomEditor(Document& d, unsigned seed) : d_(d), rng_(seed) {}

  void step() {
    const auto ids = d_.nodes();
    switch (pick(25)) {
      case 0: (void)d_.create_node(any_kind(), name()); break;
      case 1: if (!ids.empty()) (void)d_.delete_nodes({one(ids)}); break;
      case 2: if (!ids.empty()) (void)d_.duplicate_node(one(ids)); break;
      case 3: if (!ids.empty()) (void)d_.paste(d_.copy({one(ids), one(ids)})); break;
      case 4: { const Slot s = any_slot(ids); (void)d_.connect(s, any_motion(ids)); break; }
      case 5: (void)d_.disconnect(any_slot(ids)); break;
      case 6: if (!ids.empty()) (void)d_.rename_node(one(ids), name()); break;
      case 7: set_some_property(ids); break;
      case 8: remove_some_property(ids); break;
      case 9: if (auto m = of(ids, NodeKind::kMachine)) (void)d_.add_state(m, name(), any_motion(ids)); break;
      case 10: if (auto m = of(ids, NodeKind::kMachine)) (void)d_.remove_state(m, state_of(m)); break;
      case 11: if (auto m = of(ids, NodeKind::kMachine)) (void)d_.rename_state(m, state_of(m), name()); break;
      case 12:
        if (auto m = of(ids, NodeKind::kMachine)) {
          (void)d_.add_transition(m, {{"from", pick(4) == 0 ? "*" : state_of(m)}, {"to", state_of(m)},
                                      {"when", "speed > 0." + std::to_string(pick(10))}, {"duration", 0.1 * pick(5)}});
        }
        break;
      case 13: if (auto m = of(ids, NodeKind::kMachine)) (void)d_.remove_transition(m, pick(4)); break;
      case 14: (void)d_.add_parameter(name(), pick(2) == 0 ? "float" : "trigger", std::nullopt); break;
      case 15: (void)d_.remove_parameter(list_name("parameters")); break;
      case 16: (void)d_.add_mask({{"name", name()}, {"branch", "Head"}}); break;
      case 17: (void)d_.remove_mask(list_name("masks")); break;
      case 18: if (auto s = of(ids, NodeKind::kBlendSpace)) (void)d_.add_sample(s, clip(), 0.5 * pick(8)); break;
      case 19: if (auto s = of(ids, NodeKind::kBlendSpace)) (void)d_.remove_sample(s, pick(4)); break;
      case 20: if (auto l = of(ids, NodeKind::kLayer)) (void)d_.add_layer(l, any_motion(ids), {{"weight", 0.5}}); break;
      case 21: if (auto l = of(ids, NodeKind::kLayer)) (void)d_.remove_layer(l, pick(3)); break;
      case 22: d_.undo(); break;
      case 23: {  // a move: some boxes' positions (renames and deletes then carry them)
        std::vector<std::pair<NodeId, Position>> at{{kGraph, {0.0, 0.0}}};
        for (std::size_t i = 0; i < pick(4) && !ids.empty(); ++i) at.push_back({one(ids), {10.0 * pick(50), 10.0 * pick(50)}});
        (void)d_.set_positions(at);
        break;
      }
      default: d_.redo(); break;
    }
  }

 private:
  std::size_t pick(std::size_t n) { return std::uniform_int_distribution<std::size_t>(0, n - 1)(rng_); }
  NodeId one(const std::vector<NodeId>& ids) { return ids[pick(ids.size())]; }
  NodeKind any_kind() { return static_cast<NodeKind>(1 + pick(graph::kNodeKindCount - 1)); }
  std::string name() { return std::string(1, static_cast<char>('a' + pick(6))) + std::to_string(pick(4)); }
  std::string clip() { return pick(2) == 0 ? "Idle" : "Walking"; }
  NodeId of(const std::vector<NodeId>& ids, NodeKind k) {
    std::vector<NodeId> some;
    for (NodeId id : ids) {
      if (d_.kind(id) == k) some.push_back(id);
    }
    return some.empty() ? kGraph : one(some);
  }
  Slot any_slot(const std::vector<NodeId>& ids) {
    if (ids.empty() || pick(8) == 0) return Slot{};
    const NodeId id = one(ids);
    auto s = d_.slots(id);
    return s.empty() ? Slot{} : s[pick(s.size())];
  }
  Motion any_motion(const std::vector<NodeId>& ids) {
    if (ids.empty() || pick(2) == 0) return {NodeKind::kClip, clip()};
    const NodeId id = one(ids);
    return {d_.kind(id), d_.name(id)};
  }
  std::string state_of(NodeId m) {
    const json& e = d_.entry(m);
    if (!e.contains("states") || !e["states"].is_array() || e["states"].empty()) return name();
    const json& s = e["states"][pick(e["states"].size())];
    return s.contains("name") && s["name"].is_string() ? s["name"].get<std::string>() : name();
  }
  std::string list_name(const char* key) {
    const json& l = d_.data().contains(key) ? d_.data()[key] : json::array();
    if (!l.is_array() || l.empty() || pick(5) == 0) return name();
    const json& item = l[pick(l.size())];
    return item.contains("name") && item["name"].is_string() ? item["name"].get<std::string>() : name();
  }
  void set_some_property(const std::vector<NodeId>& ids) {
    const json values[] = {0.25, 2, true, "speed", json::array({0.0, 1.0}), "x", json::object()};
    if (ids.empty() || pick(6) == 0) {
      (void)d_.set_property(kGraph, pick(2) == 0 ? "/event_min_weight" : "/asset", values[pick(std::size(values))]);
      return;
    }
    const NodeId id = one(ids);
    std::vector<std::string> keys;
    for (const auto& [k, v] : d_.entry(id).items()) keys.push_back(k);
    keys.push_back("speed");
    const std::string key = keys[pick(keys.size())];
    (void)d_.set_property(id, "/" + key, key == "name" ? json(name()) : values[pick(std::size(values))]);
  }
  void remove_some_property(const std::vector<NodeId>& ids) {
    if (ids.empty()) return;
    const NodeId id = one(ids);
    std::vector<std::string> keys;
    for (const auto& [k, v] : d_.entry(id).items()) keys.push_back(k);
    if (!keys.empty()) (void)d_.remove_property(id, "/" + keys[pick(keys.size())]);
  }

  Document& d_;
  std::mt19937 rng_;
};

TEST(EditorRandomOperations, UndoAllGivesTheLoadedBytesAndRedoAllTheEditedGraph) {
  const auto files = example_graphs();
  ASSERT_GE(files.size(), 10u);
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.filename().string());
    auto loaded = Document::from_text(read(file), file.string());
    ASSERT_TRUE(loaded.ok()) << loaded.error().message;
    Document d = std::move(loaded).value();
    const std::string original = d.text();
    const auto original_ids = d.nodes();
    RandomEditor editor(d, static_cast<unsigned>(std::hash<std::string>{}(file.filename().string()) & 0xffff));
    for (int i = 0; i < 1000; ++i) {
      editor.step();
      // The ids always match the arrays they name.
      if (i % 100 == 0) {
        for (NodeId id : d.nodes()) ASSERT_TRUE(d.entry(id).is_object()) << "step " << i;
      }
    }
    const std::string edited = d.text();
    const auto edited_ids = d.nodes();
    EXPECT_NE(edited, original);
    std::size_t undone = 0;
    while (d.undo()) ++undone;
    EXPECT_GT(undone, 100u);
    EXPECT_EQ(d.text(), original);
    EXPECT_EQ(d.nodes(), original_ids);
    // Redo the steps that were done before the undo (later ones were undone by the random run).
    for (std::size_t i = 0; i < undone; ++i) ASSERT_TRUE(d.redo());
    EXPECT_EQ(d.text(), edited);
    EXPECT_EQ(d.nodes(), edited_ids);
  }
}

}  // namespace
}  // namespace sinew::editor

namespace sinew::editor {
namespace {

// The examples are stored in the canonical form (docs/editor.md): loading and saving any of them
// gives its bytes. `sinew edit FILE --format` rewrites a file that is not.
TEST(EditorExamples, AreStoredInTheCanonicalForm) {
  for (const fs::path& file : example_graphs()) {
    const std::string text = read(file);
    auto d = Document::from_text(text, file.string());
    ASSERT_TRUE(d.ok()) << d.error().message;
    EXPECT_EQ(d->text(), text) << file.filename().string() << " is not canonical: run sinew edit " << file.string() << " --format";
  }
}

}  // namespace
}  // namespace sinew::editor
