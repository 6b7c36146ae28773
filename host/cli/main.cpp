// smoothrt: smooth coarse quad, triangle and mixed meshes and ray trace them.
#include <csignal>
#include <cstdio>
#include <iostream>
#include <string>

#include "cli/commands.h"
#include "smoothrt/smoothrt.h"
#include "util/atomic_file.h"
#include "util/errors.h"
#include "util/memory_policy.h"

namespace {

// SIGINT/SIGTERM: drop any output file being written and leave at once, so an
// interrupted run never leaves a partial file behind.
extern "C" void on_interrupt(int signal_number) {
  smoothrt::remove_pending_output_file();
  static const char message[] = "smoothrt: interrupted\n";
  [[maybe_unused]] auto ignored = ::write(2, message, sizeof message - 1);
  ::_exit(128 + signal_number);
}

}  // namespace

int main(int argc, char** argv) {
  std::signal(SIGINT, on_interrupt);
  std::signal(SIGTERM, on_interrupt);
  smoothrt::keep_freed_memory();

  CLI::App app{"smoothrt: automatic smoothing of quad & triangle meshes, ray traced on Vulkan or the CPU"};
  app.set_version_flag("--version", std::string("smoothrt ") + smoothrt::version());
  app.require_subcommand(1);
  smoothrt::cli::add_render_command(app);
  smoothrt::cli::add_tessellate_command(app);
  smoothrt::cli::add_conform_command(app);
  smoothrt::cli::add_devices_command(app);
  smoothrt::cli::add_bench_command(app);
  smoothrt::cli::add_info_command(app);
  smoothrt::cli::add_stitch_command(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // A first word that names no command: CLI11 would only say that one is
    // required.
    if (app.get_subcommands().empty() && argc > 1 && argv[1][0] != '-') {
      std::string names;
      for (const CLI::App* command : app.get_subcommands([](CLI::App*) { return true; }))
        names += (names.empty() ? "" : ", ") + command->get_name();
      const std::string word = argv[1];
      std::cerr << "smoothrt: error: unknown command '" << word << "' (the commands: " << names
                << ")";
      if (word.find_first_of("./") != std::string::npos)
        std::cerr << "; to render a file: smoothrt render " << word;
      std::cerr << "\n";
      return 2;
    }
    app.exit(e);  // prints the message
    return 2;
  } catch (const smoothrt::InputError& e) {
    std::cerr << "smoothrt: error: " << e.what() << "\n";
    return 2;
  } catch (const smoothrt::RuntimeError& e) {
    std::cerr << "smoothrt: error: " << e.what() << "\n";
    return 1;
  } catch (const std::bad_alloc&) {
    std::cerr << "smoothrt: error: out of memory\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "smoothrt: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
