// sinew edit GRAPH.json [--asset PATH] [--frames N --screenshot PNG] [--size WxH]: the graph
// editor in the viewer (docs/editor.md). sinew edit GRAPH.json --format: rewrites the file in the
// canonical form and exits (no window).
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>

#include "cli_util.hpp"
#include "commands.hpp"
#include "sinew/editor/document.hpp"
#ifdef SINEW_HAVE_GRAPH_EDIT
#include "edit_app.hpp"
#endif

namespace sinew::cli {
namespace {

constexpr std::string_view kCommand = "edit";

struct EditArgs {
  std::string file;
  std::string asset;
  bool format = false;
  int frames = 0;
  std::string screenshot;
  std::string size = "1600x900";
};

int format_file(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return fail(kCommand, file + ": cannot open");
  std::ostringstream text;
  text << in.rdbuf();
  auto doc = editor::Document::from_text(text.str(), file);
  if (!doc) return fail(kCommand, doc.error().message);
  const std::string canonical = doc->text();
  if (canonical == text.str()) {
    std::cout << file << ": already canonical\n";
    return 0;
  }
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out << canonical;
  if (!out) return fail(kCommand, file + ": cannot write");
  std::cout << file << ": rewritten in the canonical form\n";
  return 0;
}

int run_edit(const EditArgs& args) {
  if (args.format) return format_file(args.file);
#ifdef SINEW_HAVE_GRAPH_EDIT
  const auto size = parse_size("--size", args.size, 8192);
  if (!size) return fail(kCommand, size.error().message);
  render::ViewerOptions options;
  options.frames = args.frames;
  options.screenshot = args.screenshot;
  options.width_px = size->first;
  options.height_px = size->second;
  return run_graph_edit(args.file, args.asset, options);
#else
  return fail(kCommand, "this build has no viewer (SINEW_BUILD_RENDER=OFF): only --format works");
#endif
}

}  // namespace

void register_edit(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<EditArgs>();
  CLI::App* command = app.add_subcommand("edit", "edit an animation graph with the character playing (docs/editor.md)");
  command->add_option("file", args->file, "the graph file (.json); a new one with --asset")->required();
  command->add_option("--asset", args->asset, "for a new file: the model it plays, relative to the graph file");
  command->add_flag("--format", args->format, "rewrite the file in the canonical form and exit");
  command->add_option("--frames", args->frames, "run N frames at 1/60 s steps, then exit")->check(CLI::Range(1, 1000000));
  command->add_option("--screenshot", args->screenshot, "PNG of the last frame (with --frames)");
  command->add_option("--size", args->size, "window WxH in pixels (default 1600x900)");
  command->callback([args, &exit_code] { exit_code = run_edit(*args); });
}

}  // namespace sinew::cli
