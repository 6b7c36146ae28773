// smoothrt stitch PARTS... -o OUT: joins the bands of `render --tile K/N`
// into the image a one-machine render writes, byte for byte (SPEC section 8).
#include <iostream>

#include "cli/commands.h"
#include "smoothrt/smoothrt.h"

namespace smoothrt::cli {

void add_stitch_command(CLI::App& app) {
  struct Args {
    std::vector<std::string> parts;
    std::string output;
    bool quiet = false;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "stitch", "join the partial images of `render --tile K/N` into the whole image");
  cmd->add_option("PARTS", args->parts,
                  "the partial images, in any order (each with its placement record "
                  "PART.json beside it)")
      ->required();
  cmd->add_option("-o,--output", args->output,
                  "the whole image, in the parts' format (.png, .pfm or .exr)")
      ->required();
  cmd->add_flag("--quiet", args->quiet, "print nothing but errors");
  cmd->callback([args] {
    const StitchedImage joined = stitch(args->parts, args->output);
    if (!args->quiet)
      std::cerr << "smoothrt: " << args->output << ": " << joined.width << "x" << joined.height
                << " " << joined.aov << " from " << joined.parts << " tiles\n";
  });
}

}  // namespace smoothrt::cli
