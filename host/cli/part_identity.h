// What a partial image's placement record (image/part_record.h) says about
// where it came from, so that `stitch` joins only parts of one render.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "cli/common_options.h"
#include "image/part_record.h"
#include "render/trace_backend.h"
#include "util/file_overlap.h"

namespace smoothrt::cli {

// The digest of the running executable's bytes: the same binary, not just
// the same version number, gives the same bits.
std::string binary_digest();

// The digest of the contents of `input_files` and of every option given to
// `cmd` that shapes the pixels: all but where the image goes and which part
// of it (-o, --tile, --frame, --stats), on what engine (--backend, --device,
// --gpu-math, --threads; the record's caveats cover the engine) and --quiet.
// An option added later is in it by default.
std::string render_hash(const CLI::App& cmd, const std::vector<NamedPath>& input_files);

// The conformance verdict of `backend` as it is set up: empty when it
// promises the CPU reference's bits (the CPU itself, or a Vulkan device with
// exact math and declared float controls), else the reasons it does not.
std::vector<std::string> bit_identity_caveats(const TraceBackend& backend);

// A record's fields of where it came from (version, binary, render hash) and
// of its engine; the caller fills in the placement.
PartRecord part_record(const CLI::App& cmd, const std::vector<NamedPath>& input_files,
                       const TraceBackend& backend, const GpuMathCliOption& gpu_math);

}  // namespace smoothrt::cli
