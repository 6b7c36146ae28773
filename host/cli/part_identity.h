// The render hash of a partial image's placement record
// (Renderer::save_part), so that `stitch` joins only parts of one render.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "util/file_overlap.h"

namespace smoothrt::cli {

// The digest of the contents of `input_files` and of every option given to
// `cmd` that shapes the pixels: all but where the image goes and which part
// of it (-o, --tile, --frame, --stats), on what engine (--backend, --device,
// --gpu-math, --threads; the record's caveats cover the engine) and --quiet.
// An option added later is in it by default.
std::string render_hash(const CLI::App& cmd, const std::vector<NamedPath>& input_files);

}  // namespace smoothrt::cli
