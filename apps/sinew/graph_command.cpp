// sinew graph: being written (this placeholder is replaced in the next commit).
#include "commands.hpp"
namespace sinew::cli {
void register_graph(CLI::App& app, int& exit_code) { (void)app; (void)exit_code; }
}  // namespace sinew::cli
