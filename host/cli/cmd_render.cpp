#include "cli/commands.h"
namespace smoothrt::cli {
void add_render_command(CLI::App& app) { app.add_subcommand("render", "(not yet)"); }
}  // namespace smoothrt::cli
