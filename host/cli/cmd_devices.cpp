// smoothrt devices: the Vulkan physical devices and the one `auto` picks,
// through the public API alone.
#include <cstdio>

#include "cli/commands.h"
#include "smoothrt/smoothrt.h"

namespace smoothrt::cli {

void add_devices_command(CLI::App& app) {
  CLI::App* cmd = app.add_subcommand("devices", "list the Vulkan devices and the one auto picks");
  cmd->callback([] {
    const VulkanDevices found = vulkan_devices();
    if (!found.compiled_in) {
      std::printf("built without Vulkan\nauto picks: the CPU reference\n");
      return;
    }
    if (!found.no_vulkan_reason.empty()) {
      std::printf("no Vulkan: %s\nauto picks: the CPU reference\n", found.no_vulkan_reason.c_str());
      return;
    }
    std::printf("%-6s %-40s %-11s %-40s %s\n", "index", "name", "type", "driver", "api");
    for (const DeviceInfo& d : found.devices) {
      std::printf("%-6u %-40s %-11s %-40s %s%s\n", d.index, d.name.c_str(), d.type.c_str(),
                  d.driver.c_str(), d.api_version.c_str(),
                  d.unusable_reason.empty() ? "" : ("  (unusable: " + d.unusable_reason + ")").c_str());
      if (d.float_controls.empty()) continue;  // older than Vulkan 1.2
      // What the device guarantees for the tracer's floats, and so whether
      // it can give the CPU reference's bits (with --gpu-math exact).
      std::printf("       float controls: %s\n", d.float_controls.c_str());
      if (d.bit_identity_caveats.empty())
        std::printf("       bit identity with the CPU: promised\n");
      for (const std::string& caveat : d.bit_identity_caveats)
        std::printf("       bit identity with the CPU not promised: %s\n", caveat.c_str());
    }
    if (found.auto_pick)
      std::printf("auto picks: %u (%s)\n", *found.auto_pick,
                  found.devices[*found.auto_pick].name.c_str());
    else
      std::printf("auto picks: the CPU reference (no usable Vulkan device)\n");
  });
}

}  // namespace smoothrt::cli
