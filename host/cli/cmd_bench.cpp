#include "cli/commands.h"
namespace smoothrt::cli {
void add_bench_command(CLI::App& app) { app.add_subcommand("bench", "(not yet)"); }
}  // namespace smoothrt::cli
