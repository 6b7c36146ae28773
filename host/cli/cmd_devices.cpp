#include "cli/commands.h"
namespace smoothrt::cli {
void add_devices_command(CLI::App& app) { app.add_subcommand("devices", "(not yet)"); }
}  // namespace smoothrt::cli
