// sinew edit's session without a window (apps/sinew/graph_edit/edit_session.hpp): each valid
// edit is swapped into the live instance keeping parameters and the machine's state, an invalid
// one keeps the last valid graph playing with its error placed, saving, autosave and changes on
// disk. On a copy of examples/robot-locomotion.json beside the RobotExpressive asset.
#include "edit_session.hpp"

#include <algorithm>
#include <array>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "blend_space_plot.hpp"
#include "mask_editor.hpp"
#include "sinew/graph/trace.hpp"

namespace sinew::cli {
namespace {

namespace fs = std::filesystem;
using editor::NodeId;
using graph::NodeKind;

std::string read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

class EditSessionTest : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = fs::temp_directory_path() / ("sinew-edit-session-" + std::to_string(::getpid()));
    fs::create_directories(folder_);
    std::string text = read(fs::path(SINEW_SOURCE_DIR) / "examples/robot-locomotion.json");
    const std::string from = "\"../assets/", to = "\"" + std::string(SINEW_ASSETS_DIR) + "/";
    text.replace(text.find(from), from.size(), to);
    file_ = folder_ / "loco.json";
    std::ofstream(file_, std::ios::binary) << text;
  }
  void TearDown() override { fs::remove_all(folder_); }
  fs::path folder_, file_;
};

TEST_F(EditSessionTest, AValidEditSwapsTheGraphKeepingParametersAndState) {
  auto opened = EditSession::open(file_, "");
  ASSERT_TRUE(opened.ok()) << opened.error().message;
  EditSession& s = **opened;
  ASSERT_FALSE(s.load_asset());
  s.refresh();
  ASSERT_NE(s.instance(), nullptr) << s.issue()->message;
  const auto speed = s.instance()->definition().find_parameter("speed");
  s.instance()->set_number(*speed, 1.0);
  for (int i = 0; i < 30; ++i) s.instance()->update(1.0 / 30.0);
  ASSERT_EQ(graph::state_path(*s.instance()), "walk");
  const graph::Instance* before = s.instance();

  // Lengthen a transition: a new graph, in walk still, speed still 1.
  const NodeId machine = s.document().find(NodeKind::kMachine, "locomotion");
  ASSERT_FALSE(s.document().set_property(machine, "/transitions/1/duration", 0.5));
  s.refresh();
  EXPECT_FALSE(s.issue().has_value());
  EXPECT_NE(s.instance(), before);
  EXPECT_EQ(graph::state_path(*s.instance()), "walk");
  EXPECT_DOUBLE_EQ(s.instance()->param(*s.instance()->definition().find_parameter("speed")), 1.0);
  EXPECT_EQ(s.rebuilds(), 2u);
  EXPECT_LE(s.last_rebuild_ms(), 50.0);
  std::printf("rebuild of robot-locomotion after an edit: %.2f ms\n", s.last_rebuild_ms());

  // An unknown clip: the error at the state, the last valid graph still playing.
  const graph::Instance* valid = s.instance();
  ASSERT_FALSE(s.document().connect({machine, "/states/2"}, {NodeKind::kClip, "Runing"}));
  s.refresh();
  ASSERT_TRUE(s.issue().has_value());
  EXPECT_EQ(s.issue()->node, machine);
  EXPECT_EQ(s.issue()->field, "/states/2/clip");
  EXPECT_EQ(s.instance(), valid);
  // Undone, it plays again.
  ASSERT_TRUE(s.document().undo());
  s.refresh();
  EXPECT_FALSE(s.issue().has_value());
}

TEST_F(EditSessionTest, SaveSaysWhenItWritesAnInvalidFileAndAutosaveGoesBeside) {
  auto opened = EditSession::open(file_, "");
  ASSERT_TRUE(opened.ok());
  EditSession& s = **opened;
  ASSERT_FALSE(s.load_asset());
  EXPECT_FALSE(s.dirty());
  ASSERT_FALSE(s.document().remove_property(s.document().find(NodeKind::kMachine, "locomotion"), "/states"));
  EXPECT_TRUE(s.dirty());
  s.autosave(std::chrono::steady_clock::now(), std::chrono::seconds(0));
  EXPECT_TRUE(fs::exists(s.autosave_path()));
  EXPECT_EQ(read(s.autosave_path()), s.document().text());
  auto saved = s.save();
  ASSERT_TRUE(saved.ok());
  EXPECT_NE(saved->find("with an error: /machines/0/states: a machine needs at least one state"), std::string::npos) << *saved;
  EXPECT_FALSE(fs::exists(s.autosave_path()));
  EXPECT_EQ(read(file_), s.document().text());
  EXPECT_FALSE(s.changed_on_disk());
  std::ofstream(file_, std::ios::binary | std::ios::app) << "\n";
  EXPECT_TRUE(s.changed_on_disk());
  ASSERT_FALSE(s.reload());
  EXPECT_FALSE(s.changed_on_disk());
}

TEST_F(EditSessionTest, AFileThatIsNotJsonOpensEmptyWithItsError) {
  std::ofstream(file_, std::ios::binary | std::ios::trunc) << "{\"format\": ";
  auto opened = EditSession::open(file_, "");
  ASSERT_TRUE(opened.ok());
  EXPECT_NE((*opened)->load_error().find("loco.json: "), std::string::npos);
  EXPECT_EQ(read(file_), "{\"format\": ");  // not overwritten by opening
  EXPECT_FALSE(EditSession::open(folder_ / "missing.json", "").ok());
  EXPECT_TRUE(EditSession::open(folder_ / "missing.json", "x.glb").ok());
}

// The triangles as sorted index triples, in sorted order (to compare sets by hand).
std::vector<std::array<std::uint32_t, 3>> sorted(std::vector<std::array<std::uint32_t, 3>> t) {
  for (auto& tri : t) std::sort(tri.begin(), tri.end());
  std::sort(t.begin(), t.end());
  return t;
}

TEST(EditBlendSpacePlot, ShowsTheBindingsTriangulationAndFollowsADraggedSample) {
  const fs::path folder = fs::temp_directory_path() / ("sinew-edit-plot-" + std::to_string(::getpid()));
  fs::create_directories(folder);
  std::string text = read(fs::path(SINEW_SOURCE_DIR) / "examples/robot-blendspace-2d.json");
  const std::string from = "\"../assets/", to = "\"" + std::string(SINEW_ASSETS_DIR) + "/";
  text.replace(text.find(from), from.size(), to);
  std::ofstream(folder / "mood.json", std::ios::binary) << text;
  auto opened = EditSession::open(folder / "mood.json", "");
  ASSERT_TRUE(opened.ok()) << opened.error().message;
  EditSession& s = **opened;
  ASSERT_FALSE(s.load_asset());
  s.refresh();
  ASSERT_NE(s.binding(), nullptr);
  const NodeId mood = s.document().find(NodeKind::kBlendSpace, "mood");
  // Samples Idle (0,0), Walking (1.5,0), Running (3,0), Dance (0,1), WalkJump (2,1): Delaunay by
  // hand gives Idle-Walking-Dance, Walking-Running-WalkJump and Walking-WalkJump-Dance (each
  // circumcircle empty: e.g. Idle-Walking-Dance's, centre (0.75, 0.5), r^2 0.8125, leaves
  // WalkJump at 1.8125 outside).
  BlendSpacePlot plot = blend_space_plot(s.document(), mood, s.binding());
  EXPECT_TRUE(plot.bound);
  EXPECT_TRUE(plot.two_d);
  ASSERT_EQ(plot.points.size(), 5u);
  EXPECT_EQ(plot.points[4][0], 2.0);
  EXPECT_EQ(plot.triangles, s.binding()->blend_space_layout(0).triangles);  // the runtime's own
  using T = std::vector<std::array<std::uint32_t, 3>>;
  EXPECT_EQ(sorted(plot.triangles), (T{{0, 1, 3}, {1, 2, 4}, {1, 3, 4}}));
  // WalkJump dragged to (0.5, 1): inside Idle-Walking-Dance's circle (0.3125 < 0.8125), so the
  // triangulation becomes Idle-Walking-WalkJump, Idle-WalkJump-Dance, Walking-Running-WalkJump.
  ASSERT_FALSE(s.document().set_property(mood, "/samples/4/position", editor::json::array({0.5, 1.0})));
  s.refresh();
  ASSERT_FALSE(s.issue().has_value());
  plot = blend_space_plot(s.document(), mood, s.binding());
  EXPECT_EQ(plot.points[4][0], 0.5);
  EXPECT_EQ(sorted(plot.triangles), (T{{0, 1, 4}, {0, 3, 4}, {1, 2, 4}}));
  // Three samples in a line: an error; the plot shows the file's points and no triangles (the
  // binding playing is an older graph's).
  ASSERT_FALSE(s.document().set_property(mood, "/samples/3/position", editor::json::array({4.5, 0.0})));
  ASSERT_FALSE(s.document().set_property(mood, "/samples/4/position", editor::json::array({6.0, 0.0})));
  s.refresh();
  ASSERT_TRUE(s.issue().has_value());
  plot = blend_space_plot(s.document(), mood, nullptr);
  EXPECT_FALSE(plot.bound);
  EXPECT_TRUE(plot.triangles.empty());
  EXPECT_EQ(plot.points[4][0], 6.0);
  fs::remove_all(folder);
}

TEST(EditMaskEditor, ListsJointsAsOneStepAndShowsTheBindingsWeights) {
  const fs::path folder = fs::temp_directory_path() / ("sinew-edit-mask-" + std::to_string(::getpid()));
  fs::create_directories(folder);
  std::string text = read(fs::path(SINEW_SOURCE_DIR) / "examples/robot-layers.json");
  const std::string from = "\"../assets/", to = "\"" + std::string(SINEW_ASSETS_DIR) + "/";
  text.replace(text.find(from), from.size(), to);
  std::ofstream(folder / "layers.json", std::ios::binary) << text;
  auto opened = EditSession::open(folder / "layers.json", "");
  ASSERT_TRUE(opened.ok()) << opened.error().message;
  EditSession& s = **opened;
  ASSERT_FALSE(s.load_asset());
  s.refresh();
  ASSERT_FALSE(s.issue().has_value());
  const Skeleton& skeleton = s.asset()->skeleton;
  const auto abdomen = static_cast<std::size_t>(skeleton.find("Abdomen"));
  const auto neck = static_cast<std::size_t>(skeleton.find("Neck"));
  // upper_body: branch Abdomen, blend depth 1: 1/2 at Abdomen, 1 below, 0 outside (Hips).
  auto w = live_mask_weights(s.binding(), "/masks/0");
  ASSERT_TRUE(w.has_value());
  EXPECT_FLOAT_EQ((*w)[abdomen], 0.5f);
  EXPECT_FLOAT_EQ((*w)[neck], 1.0f);
  EXPECT_FLOAT_EQ((*w)[static_cast<std::size_t>(skeleton.find("Hips"))], 0.0f);
  EXPECT_FALSE(live_mask_weights(s.binding(), "/masks/7").has_value());
  EXPECT_FALSE(live_mask_weights(nullptr, "/masks/0").has_value());
  // Neck listed at 0.25: one step writing "joints"; the rebound weights show it.
  editor::Document& d = s.document();
  const std::string before = d.text();
  ASSERT_FALSE(set_mask_joint(d, editor::kGraph, "/masks/0", "Neck", 0.25));
  EXPECT_EQ(d.data()["masks"][0]["joints"], editor::json::parse(R"([{"joint": "Neck", "weight": 0.25}])"));
  ASSERT_FALSE(set_mask_joint(d, editor::kGraph, "/masks/0", "Head", 0.0));
  ASSERT_FALSE(set_mask_joint(d, editor::kGraph, "/masks/0", "Neck", 0.75));  // replaces, keeps the order
  EXPECT_EQ(d.data()["masks"][0]["joints"], editor::json::parse(R"([{"joint": "Neck", "weight": 0.75}, {"joint": "Head", "weight": 0.0}])"));
  s.refresh();
  ASSERT_FALSE(s.issue().has_value());
  w = live_mask_weights(s.binding(), "/masks/0");
  EXPECT_FLOAT_EQ((*w)[neck], 0.75f);
  EXPECT_FLOAT_EQ((*w)[static_cast<std::size_t>(skeleton.find("Head"))], 0.0f);
  EXPECT_FLOAT_EQ((*w)[abdomen], 0.5f);  // the branch elsewhere
  // Unlisting both removes "joints"; undoing the five steps gives the file back.
  ASSERT_FALSE(set_mask_joint(d, editor::kGraph, "/masks/0", "Neck", std::nullopt));
  ASSERT_FALSE(set_mask_joint(d, editor::kGraph, "/masks/0", "Head", std::nullopt));
  EXPECT_FALSE(d.data()["masks"][0].contains("joints"));
  for (int i = 0; i < 5; ++i) ASSERT_TRUE(d.undo());
  EXPECT_EQ(d.text(), before);
  EXPECT_TRUE(set_mask_joint(d, editor::kGraph, "/masks/9", "Neck", 1.0).has_value());
  fs::remove_all(folder);
}

}  // namespace
}  // namespace sinew::cli
