// The editor's canvas drawn headless (a Dear ImGui context without a window or GL: its draw lists
// are built, not rasterised): on the 500-node graph it lays out once per document revision, draws
// only the boxes and wires that cross the visible canvas, and builds a frame well within 16 ms.
#include "edit_canvas.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

#include "../editor/generated_graph.hpp"

namespace sinew::cli {
namespace {

using editor::Document;
using editor::kGraph;
using graph::NodeKind;

class Headless : public ::testing::Test {
 protected:
  void SetUp() override {
    ImGui::CreateContext();
    ImGuiIO& io = ImGui::GetIO();
    io.IniFilename = nullptr;
    unsigned char* pixels = nullptr;
    int w = 0, h = 0;
    io.Fonts->GetTexDataAsRGBA32(&pixels, &w, &h);  // builds the font atlas (no texture upload)
    io.DisplaySize = {1600.0f, 900.0f};
    io.DeltaTime = 1.0f / 60.0f;
  }
  void TearDown() override { ImGui::DestroyContext(); }
  // One frame: a 1000 x 860 px window holding the canvas (the editor's canvas at 1600 x 900).
  // Returns the vertices Dear ImGui built for it.
  int frame(EditCanvas& canvas, Document& doc) {
    ImGui::NewFrame();
    ImGui::SetNextWindowPos({600.0f, 40.0f});
    ImGui::SetNextWindowSize({1000.0f, 860.0f});
    ImGui::Begin("canvas", nullptr, ImGuiWindowFlags_NoScrollbar);
    canvas.draw(doc, std::nullopt, {});
    ImGui::End();
    ImGui::Render();
    return ImGui::GetDrawData()->TotalVtxCount;
  }
};

TEST_F(Headless, FiveHundredNodesDrawOnlyWhatCrossesTheCanvas) {
  auto loaded = Document::from_text(editor::test::generated_graph(), "generated.json");
  ASSERT_TRUE(loaded.ok());
  Document& doc = *loaded;
  EditCanvas canvas;
  const int vertices = frame(canvas, doc);
  const CanvasStats s = canvas.stats();
  EXPECT_EQ(s.boxes, 501u);  // the output and 500 nodes
  // Wires: root -> top, top's 103 states -> 99 machines and 4 blends, 99 x 4 states -> blends.
  EXPECT_EQ(s.wires, 1u + 103u + 396u);
  // Laid out by depth (column 0: the output, 1: top, 2: the 99 machines and 4 blends, 3: the
  // 396 other blends), 240 units apart: the 984 x 844 px canvas shows columns 0 to 3, top (its
  // 103 rows run off the bottom), of column 2's boxes (98 + 16 units apart) the first 8, of
  // column 3's (62 + 16) the first 11: 21 of 501.
  EXPECT_EQ(s.boxes_drawn, 21u);
  EXPECT_LT(s.wires_drawn, s.wires / 4);
  std::printf("500-node graph, default view: %zu of %zu boxes, %zu of %zu wires, %d vertices\n", s.boxes_drawn, s.boxes,
              s.wires_drawn, s.wires, vertices);

  // Panned far away: nothing crosses the canvas, nothing but its background is drawn.
  canvas.set_view({-100000.0f, -100000.0f}, 1.0f);
  const int empty = frame(canvas, doc);
  EXPECT_EQ(canvas.stats().boxes_drawn, 0u);
  EXPECT_EQ(canvas.stats().wires_drawn, 0u);
  EXPECT_LT(empty, 200);
  // Zoomed out (0.3x) more is visible, and costs more: the work follows what is drawn.
  canvas.set_view({20.0f, 20.0f}, 0.3f);
  const int zoomed_out = frame(canvas, doc);
  EXPECT_GT(canvas.stats().boxes_drawn, s.boxes_drawn * 2);
  EXPECT_GT(zoomed_out, vertices);
  std::printf("zoomed out to 0.3x: %zu boxes, %zu wires, %d vertices\n", canvas.stats().boxes_drawn, canvas.stats().wires_drawn,
              zoomed_out);
}

TEST_F(Headless, TheLayoutIsBuiltOncePerDocumentRevision) {
  auto loaded = Document::from_text(editor::test::generated_graph(), "generated.json");
  ASSERT_TRUE(loaded.ok());
  Document& doc = *loaded;
  EditCanvas canvas;
  for (int i = 0; i < 10; ++i) frame(canvas, doc);
  EXPECT_EQ(canvas.stats().layouts, 1u);
  const editor::NodeId top = doc.find(NodeKind::kMachine, "top");
  const auto at = canvas.node_screen_position(top);
  ASSERT_TRUE(at.has_value());
  ASSERT_FALSE(doc.add_state(top, "extra", editor::Motion{NodeKind::kClip, "Idle"}));
  frame(canvas, doc);
  frame(canvas, doc);
  EXPECT_EQ(canvas.stats().layouts, 2u);
  EXPECT_EQ(canvas.stats().boxes, 501u);
  EXPECT_EQ(canvas.stats().wires, 500u);  // the new state plays a clip: no wire
  EXPECT_EQ(canvas.node_screen_position(top)->x, at->x);  // a placed box stays where it is
  EXPECT_EQ(canvas.node_screen_position(top)->y, at->y);
  ASSERT_TRUE(doc.undo());
  frame(canvas, doc);
  EXPECT_EQ(canvas.stats().layouts, 3u);
}

TEST_F(Headless, DraggingABoxSavesEveryPositionAsOneStep) {
  auto loaded = Document::from_text(editor::test::generated_graph(), "generated.json");
  ASSERT_TRUE(loaded.ok());
  Document& doc = *loaded;
  EditCanvas canvas;
  frame(canvas, doc);
  const editor::NodeId m1 = doc.find(NodeKind::kMachine, "m1");
  const ImVec2 start = *canvas.node_screen_position(m1);
  ImGuiIO& io = ImGui::GetIO();
  io.MousePos = {start.x + 20.0f, start.y + 8.0f};  // on the title
  frame(canvas, doc);
  io.MouseDown[0] = true;
  frame(canvas, doc);
  for (int i = 0; i < 4; ++i) {
    io.MousePos.x += 10.0f;
    io.MousePos.y += 5.0f;
    frame(canvas, doc);
  }
  io.MouseDown[0] = false;
  frame(canvas, doc);
  frame(canvas, doc);
  // The move is one step holding every box (501), m1 where it was dropped (the drag moves it by
  // the mouse's motion once past Dear ImGui's 6 px drag threshold: 30 of 40 and 15 of 20 px).
  ASSERT_TRUE(doc.can_undo());
  EXPECT_EQ(doc.undo_label(), "move 501 box(es)");
  ASSERT_TRUE(doc.position(m1).has_value());
  ASSERT_TRUE(doc.position(kGraph).has_value());
  EXPECT_EQ(doc.position(kGraph)->x, 0.0);
  const ImVec2 moved = *canvas.node_screen_position(m1);
  EXPECT_GT(moved.x - start.x, 20.0f);
  EXPECT_EQ(static_cast<double>(moved.x - start.x), doc.position(m1)->x - 480.0);  // column 2, 240 units each
  // Undone, the boxes are laid out by depth again: m1 back where it started.
  ASSERT_TRUE(doc.undo());
  frame(canvas, doc);
  EXPECT_FALSE(doc.position(m1).has_value());
  EXPECT_EQ(canvas.node_screen_position(m1)->x, start.x);
  EXPECT_EQ(canvas.node_screen_position(m1)->y, start.y);
}

TEST_F(Headless, AFrameOfTheFiveHundredNodeCanvasTakesWellUnder16ms) {
  auto loaded = Document::from_text(editor::test::generated_graph(), "generated.json");
  ASSERT_TRUE(loaded.ok());
  EditCanvas canvas;
  frame(canvas, *loaded);  // the layout
  std::vector<double> ms;
  for (int i = 0; i < 31; ++i) {
    const auto start = std::chrono::steady_clock::now();
    frame(canvas, *loaded);
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  }
  std::nth_element(ms.begin(), ms.begin() + 15, ms.end());
  std::printf("500-node canvas frame (CPU, draw lists built): %.3f ms median of 31\n", ms[15]);
  // The goal is 16 ms a frame; the median was 0.1-0.3 ms on the 2-core build machine. Sanitizer
  // builds are many times slower by design: there the figure is printed, not asserted.
#if defined(__SANITIZE_ADDRESS__)
  constexpr bool kSanitized = true;
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
  constexpr bool kSanitized = true;
#else
  constexpr bool kSanitized = false;
#endif
#else
  constexpr bool kSanitized = false;
#endif
  if (!kSanitized) {
    EXPECT_LE(ms[15], 16.0);
  }
}

}  // namespace
}  // namespace sinew::cli
