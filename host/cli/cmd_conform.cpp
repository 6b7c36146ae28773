#include "cli/commands.h"
namespace smoothrt::cli {
void add_conform_command(CLI::App& app) { app.add_subcommand("conform", "(not yet)"); }
}  // namespace smoothrt::cli
