// sinew: the command-line program (inspect, pose, bench, convert, mm, render, view, graph).
#include <exception>
#include <iostream>

#include "commands.hpp"

// The exit code of a malformed command line (the footer of --help, README "Exit codes").
constexpr int kUsageExitCode = 2;

int main(int argc, char** argv) {
  CLI::App app{"sinew: skeletal animation toolkit (import, sample, blend, skin, render)"};
  app.set_version_flag("--version", "sinew " SINEW_VERSION);
  app.require_subcommand(1);
  int exit_code = 0;
  sinew::cli::register_inspect(app, exit_code);
  sinew::cli::register_pose(app, exit_code);
  sinew::cli::register_bench(app, exit_code);
  sinew::cli::register_convert(app, exit_code);
  sinew::cli::register_mm(app, exit_code);
  sinew::cli::register_retarget(app, exit_code);
#ifdef SINEW_HAVE_RENDER
  sinew::cli::register_render(app, exit_code);
  sinew::cli::register_view(app, exit_code);
#endif
#ifdef SINEW_HAVE_GRAPH
  sinew::cli::register_graph(app, exit_code);
  sinew::cli::register_edit(app, exit_code);
#endif
  // After the subcommands: CLI11 copies the parent's footer into subcommands made after it.
  app.footer(
      "Examples:\n"
      "  sinew inspect assets/Fox/Fox.glb\n"
      "  sinew render assets/Fox/Fox.glb --clip Run --frames 28 --fps 24 --out fox.gif\n"
      "  sinew view examples/robot-locomotion.json\n"
      "Each command has its own --help with examples.\n"
      "Exit codes: 0 success; 1 an input or a run failed (the message names the file, the item or the\n"
      "option); 2 the command line is malformed (an unknown option, a missing or extra argument, a value\n"
      "that is not of the option's type).");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // CLI11 prints the message (and --help / --version their text, exit 0); every usage error
    // exits with one documented code, not CLI11's 101-115 per kind.
    return app.exit(e) == 0 ? 0 : kUsageExitCode;
  } catch (const std::exception& e) {
    // Every input problem is reported by the command with the file and the item; reaching here
    // means a failure nobody named (tests/hostile asserts that no input gets here).
    std::cerr << "sinew: internal error (please report it): " << e.what() << "\n";
    return 1;
  }
  return exit_code;
}
