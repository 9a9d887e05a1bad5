// Each `sinew` subcommand registers itself on the CLI11 app; main() wires them together.
#pragma once

#include <CLI/CLI.hpp>

namespace sinew::cli {

// Each register_* adds one subcommand to `app`. The callback it installs sets `exit_code`.
void register_inspect(CLI::App& app, int& exit_code);
void register_pose(CLI::App& app, int& exit_code);
void register_bench(CLI::App& app, int& exit_code);
void register_convert(CLI::App& app, int& exit_code);
void register_mm(CLI::App& app, int& exit_code);
void register_retarget(CLI::App& app, int& exit_code);
#ifdef SINEW_HAVE_RENDER
void register_render(CLI::App& app, int& exit_code);
void register_view(CLI::App& app, int& exit_code);
#endif
#ifdef SINEW_HAVE_GRAPH
void register_graph(CLI::App& app, int& exit_code);
void register_edit(CLI::App& app, int& exit_code);
#endif

}  // namespace sinew::cli
