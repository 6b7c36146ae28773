// smoothrt bench INPUT... [--backend cpu|vulkan|all|auto] [--json FILE]
#include <cstdio>

#include "cli/commands.h"
#include "cli/common_options.h"
#include "cli/scene_input.h"
#include "smoothrt/smoothrt.h"

namespace smoothrt::cli {

void add_bench_command(CLI::App& app) {
  struct Args {
    std::vector<std::string> inputs;
    std::string backend = "cpu", json;
    std::optional<std::uint32_t> device;
    unsigned threads = 0, repeat = 3;
    SceneCliOptions scene;
    GpuMathCliOption gpu_math;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("bench", "time preprocessing and tracing");
  cmd->add_option("INPUT", args->inputs, "scene files (.json) or meshes (.obj)")->required();
  cmd->add_option("--backend", args->backend, "cpu | vulkan | all | auto (auto: as render picks; default cpu)")
      ->check(CLI::IsMember({"cpu", "vulkan", "all", "auto"}));
  cmd->add_option("--device", args->device, "Vulkan device index");
  cmd->add_option("--threads", args->threads, "CPU threads (default or 0: all cores)");
  cmd->add_option("--repeat", args->repeat, "traces per figure; the fastest counts (default 3)")
      ->check(CLI::Range(1u, 100u));
  cmd->add_option("--json", args->json, "write the figures (SPEC section 7 keys) as JSON");
  add_scene_options(*cmd, args->scene);
  add_gpu_math_option(*cmd, args->gpu_math);
  cmd->callback([args] {
    BenchSettings settings;
    settings.render = args->scene.settings();
    settings.render.backend = args->backend;
    settings.render.device = args->device;
    settings.render.gpu_math = args->gpu_math.value;
    settings.render.threads = args->threads;
    settings.repeat = args->repeat;
    settings.json_output = args->json;
    // Each line as soon as it is measured: a long bench shows its progress.
    settings.print = [](const std::string& line) {
      std::printf("%s\n", line.c_str());
      std::fflush(stdout);
    };
    bench(args->inputs, settings);
  });
}

}  // namespace smoothrt::cli
