#include "util/file_overlap.h"

#include <filesystem>

#include "util/errors.h"
#include "util/output_target.h"

namespace smoothrt {
namespace {

bool same_file(const std::string& a, const std::string& b) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(a, ec) && fs::exists(b, ec)) return fs::equivalent(a, b, ec);
  return canonical_output_path(a) == canonical_output_path(b);
}

[[noreturn]] void refuse(const NamedPath& output, const NamedPath& other) {
  throw InputError(output.path, 0,
                   output.role + " is the same file as " + other.role + " '" + other.path +
                       "', which it would overwrite; choose another output name");
}

}  // namespace

void check_outputs_distinct(const std::vector<NamedPath>& inputs,
                            const std::vector<NamedPath>& outputs) {
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    const NamedPath& out = outputs[i];
    if (out.path.empty() || resolve_output_target(out.path).special) continue;
    for (const NamedPath& in : inputs)
      if (!in.path.empty() && same_file(out.path, in.path)) refuse(out, in);
    for (std::size_t j = 0; j < i; ++j)
      if (!outputs[j].path.empty() && same_file(out.path, outputs[j].path)) refuse(out, outputs[j]);
  }
}

}  // namespace smoothrt
