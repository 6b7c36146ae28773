// The subcommands of the smoothrt program (SPEC section 1). Each add_*
// registers its options on the app and sets the callback that runs it.
#pragma once

#include <CLI/CLI.hpp>

namespace smoothrt::cli {

void add_tessellate_command(CLI::App& app);
void add_render_command(CLI::App& app);
void add_conform_command(CLI::App& app);
void add_devices_command(CLI::App& app);
void add_bench_command(CLI::App& app);

// Issue 15: mesh statistics before a render (cmd_info.cpp).
void add_info_command(CLI::App& app);

// Issue 16: joining the bands of `render --tile K/N` (cmd_stitch.cpp).
void add_stitch_command(CLI::App& app);

}  // namespace smoothrt::cli
