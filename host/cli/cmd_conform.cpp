// smoothrt conform INPUT... [--out-dir DIR]: Vulkan against the CPU reference.
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "api/backend_factory.h"
#include "cli/commands.h"
#include "cli/common_options.h"
#include "cli/scene_input.h"
#include "cpu_ref/cpu_backend.h"
#include "image/image_io.h"
#include "render/aov.h"
#include "render/conformance.h"
#include "util/atomic_file.h"
#include "util/errors.h"
#include "util/output_names.h"
#ifdef SMOOTHRT_HAVE_VULKAN
#include "vulkan/vulkan_backend.h"
#endif

namespace smoothrt::cli {
namespace {

// Up front: whether this device, with these settings, can promise the CPU's
// bits at all, and if not why (section "Floating point on every device").
void print_bit_identity_promise(const TraceBackend& gpu) {
  std::vector<std::string> caveats;
#ifdef SMOOTHRT_HAVE_VULKAN
  if (const std::optional<VulkanMathReport> report = vulkan_math_report(gpu)) {
    std::printf("float controls: %s\n", report->float_controls.c_str());
    caveats = report->bit_identity_caveats;
  }
#else
  (void)gpu;
#endif
  if (caveats.empty()) {
    std::printf("bit identity: promised (exact division and square root, float controls declared)\n");
    return;
  }
  std::printf("bit identity: not promised:\n");
  for (const std::string& caveat : caveats) std::printf("  - %s\n", caveat.c_str());
}

}  // namespace

void add_conform_command(CLI::App& app) {
  struct Args {
    std::vector<std::string> inputs;
    std::string out_dir = "conform";
    std::optional<std::uint32_t> device;
    std::vector<std::string> aovs;
    SceneCliOptions scene;
    GpuMathCliOption gpu_math;
    bool bit_identical = false;
    bool quiet = false;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "conform", "render each input on Vulkan and on the CPU reference and compare pixel by pixel");
  cmd->add_option("INPUT", args->inputs, "scene files (.json) or meshes (.obj)")->required();
  cmd->add_option("--out-dir", args->out_dir, "where NAME.gpu.png, NAME.cpu.png, NAME.diff.png go");
  cmd->add_option("--device", args->device, "Vulkan device index");
  cmd->add_option("--aov", args->aovs, "AOVs compared: color depth normal primid objid (default all)")
      ->check(CLI::IsMember(aov_names()));
  add_scene_options(*cmd, args->scene);
  add_gpu_math_option(*cmd, args->gpu_math);
  cmd->add_flag("--bit-identical", args->bit_identical,
                "pass only scenes whose every pixel (colour, AOVs, ray count) has the same bits");
  cmd->add_flag("--quiet", args->quiet, "print only the table");
  cmd->callback([args] {
    std::error_code ec;
    std::filesystem::create_directories(args->out_dir, ec);
    if (!std::filesystem::is_directory(args->out_dir))
      throw InputError(args->out_dir, 0, "cannot create the output folder");
    auto wants = [&](const char* aov) {
      if (args->aovs.empty()) return true;
      for (const auto& a : args->aovs)
        if (a == aov) return true;
      return false;
    };
    const ConformanceCriteria criteria{wants("color"), wants("depth"), wants("normal"),
                                       wants("primid"), wants("objid")};
    std::unique_ptr<TraceBackend> gpu =
        create_backend("vulkan", args->device, args->quiet, args->gpu_math.exact());
    CpuBackend cpu;
    std::printf("device: %s\n", gpu->device_name().c_str());
    print_bit_identity_promise(*gpu);
    std::printf("%-28s %9s %8s %7s %6s %7s %8s %11s %10s %12s  %s\n", "scene", "pixels", "primid",
                "objid", "max", "p99.9", "over_tol", "depth_rel", "normal", "rays_diff", "result");
    bool all_passed = true;
    // Inputs sharing a file name (ca/x.json, cb/x.json) get distinct outputs.
    const std::vector<std::string> names = distinct_output_names(args->inputs);
    for (std::size_t k = 0; k < args->inputs.size(); ++k) {
      const std::string& input = args->inputs[k];
      const SceneDesc desc = load_scene_input(input, args->quiet);
      SceneStats stats;
      SceneOverrides overrides = args->scene.overrides(false);
      overrides.check_size = scene_size_check(gpu, false, args->quiet);
      const PackedScene scene = build_scene(desc, overrides, stats);
      const TraceResult on_gpu = gpu->trace(scene, {});
      const TraceResult on_cpu = cpu.trace(scene, {});
      const ConformanceReport r = compare_traces(on_gpu, on_cpu);
      const bool passed = conforms(r, criteria) && (!args->bit_identical || r.bit_different == 0);
      all_passed = all_passed && passed;
      const std::string& name = names[k];
      const std::string base = (std::filesystem::path(args->out_dir) / name).string();
      write_file_atomically(base + ".gpu.png", encode_aov(on_gpu, Aov::Color, base + ".gpu.png"));
      write_file_atomically(base + ".cpu.png", encode_aov(on_cpu, Aov::Color, base + ".cpu.png"));
      write_file_atomically(base + ".diff.png",
                            encode_png_rgb8(on_gpu.width, on_gpu.height, diff_image(on_gpu, on_cpu)));
      std::printf("%-28s %9llu %8llu %7llu %6d %7.1f %8llu %11.3g %10.3g %12lld  %s %s\n",
                  name.c_str(), (unsigned long long)r.pixels,
                  (unsigned long long)r.primid_mismatches, (unsigned long long)r.objid_mismatches,
                  r.max_color_diff, r.p999_color_diff, (unsigned long long)r.over_tolerance,
                  r.max_depth_rel_diff, r.max_normal_diff,
                  (long long)r.rays_a - (long long)r.rays_b, passed ? "PASS" : "FAIL",
                  passed ? "" : (base + ".diff.png").c_str());
    }
    std::fflush(stdout);
#ifdef SMOOTHRT_HAVE_VULKAN
    if (vulkan_validation_requested() && vulkan_validation_message_count() > 0)
      throw RuntimeError("the Vulkan validation layer reported " +
                         std::to_string(vulkan_validation_message_count()) + " message(s)");
#endif
    if (!all_passed) throw RuntimeError("conformance failed");
  });
}

}  // namespace smoothrt::cli
