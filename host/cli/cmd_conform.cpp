// smoothrt conform INPUT... [--out-dir DIR]: Vulkan against the CPU reference,
// through the public API (smoothrt::Conformance).
#include <cstdio>
#include <filesystem>
#include <functional>
#include <memory>

#include "cli/commands.h"
#include "cli/common_options.h"
#include "cli/scene_input.h"
#include "smoothrt/smoothrt.h"
#include "util/output_names.h"

namespace smoothrt::cli {
namespace {

// Up front: whether this device, with these settings, can promise the CPU's
// bits at all, and if not why (section "Floating point on every device").
void print_bit_identity_promise(const Conformance& conformance) {
  if (!conformance.float_controls().empty())
    std::printf("float controls: %s\n", conformance.float_controls().c_str());
  if (conformance.bit_identity_caveats().empty()) {
    std::printf("bit identity: promised (exact division and square root, float controls declared)\n");
    return;
  }
  std::printf("bit identity: not promised:\n");
  for (const std::string& caveat : conformance.bit_identity_caveats())
    std::printf("  - %s\n", caveat.c_str());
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
  cmd->add_option("--out-dir", args->out_dir, "where NAME.gpu.png, NAME.cpu.png, NAME.diff.png go (default ./conform)");
  cmd->add_option("--device", args->device, "Vulkan device index");
  cmd->add_option("--aov", args->aovs, "AOVs compared: color depth normal primid objid (default all)")
      ->check(CLI::IsMember(kAovNames));
  add_scene_options(*cmd, args->scene);
  add_gpu_math_option(*cmd, args->gpu_math);
  cmd->add_flag("--bit-identical", args->bit_identical,
                "pass only scenes whose every pixel (colour, AOVs, ray count) has the same bits");
  cmd->add_flag("--quiet", args->quiet, "print only the table");
  cmd->callback([args] {
    // The folder is made, and the images written, only once every input has
    // been compared: a bad input later on the line leaves nothing behind.
    // Whether it can be made is known now, before any work.
    std::error_code ec;
    std::filesystem::path existing = std::filesystem::absolute(args->out_dir, ec);
    while (!ec && !std::filesystem::exists(existing, ec) && existing != existing.parent_path())
      existing = existing.parent_path();
    if (ec || args->out_dir.empty() || !std::filesystem::is_directory(existing, ec))
      throw InputError(args->out_dir, 0, "cannot create the output folder");
    auto wants = [&](const char* aov) {
      if (args->aovs.empty()) return true;
      for (const auto& a : args->aovs)
        if (a == aov) return true;
      return false;
    };
    const ConformanceAovs aovs{wants("color"), wants("depth"), wants("normal"), wants("primid"),
                               wants("objid")};
    RenderSettings settings = args->scene.settings();
    settings.device = args->device;
    settings.gpu_math = args->gpu_math.value;
    settings.quiet = args->quiet;
    Conformance conformance(settings);
    std::printf("device: %s\n", conformance.device().c_str());
    print_bit_identity_promise(conformance);
    std::printf("%-28s %9s %8s %7s %6s %7s %8s %11s %10s %12s  %s\n", "scene", "pixels", "primid",
                "objid", "max", "p99.9", "over_tol", "depth_rel", "normal", "rays_diff", "result");
    bool all_passed = true;
    // Inputs sharing a file name (ca/x.json, cb/x.json) get distinct outputs.
    const std::vector<std::string> names = distinct_output_names(args->inputs);
    std::vector<std::function<void()>> writes;
    for (std::size_t k = 0; k < args->inputs.size(); ++k) {
      auto r = std::make_shared<const ConformanceResult>(
          conformance.compare(load_scene(args->inputs[k], args->quiet), aovs, args->bit_identical));
      all_passed = all_passed && r->passed;
      const std::string& name = names[k];
      const std::string base = (std::filesystem::path(args->out_dir) / name).string();
      writes.push_back([r, base] {
        save_image(r->vulkan, base + ".gpu.png");
        save_image(r->cpu, base + ".cpu.png");
        save_png(r->vulkan.width, r->vulkan.height, r->diff_rgb8, base + ".diff.png");
      });
      std::printf("%-28s %9llu %8llu %7llu %6d %7.1f %8llu %11.3g %10.3g %12lld  %s %s\n",
                  name.c_str(), (unsigned long long)r->pixels,
                  (unsigned long long)r->primid_mismatches, (unsigned long long)r->objid_mismatches,
                  r->max_color_diff, r->p999_color_diff, (unsigned long long)r->over_tolerance,
                  r->max_depth_rel_diff, r->max_normal_diff, (long long)r->ray_count_difference,
                  r->passed ? "PASS" : "FAIL", r->passed ? "" : (base + ".diff.png").c_str());
    }
    std::fflush(stdout);
    std::filesystem::create_directories(args->out_dir, ec);
    if (!std::filesystem::is_directory(args->out_dir, ec))
      throw InputError(args->out_dir, 0, "cannot create the output folder");
    for (const auto& write : writes) write();
    if (const std::uint64_t messages = Conformance::validation_messages())
      throw RuntimeError("the Vulkan validation layer reported " + std::to_string(messages) +
                         " message(s)");
    if (!all_passed) throw RuntimeError("conformance failed");
  });
}

}  // namespace smoothrt::cli
