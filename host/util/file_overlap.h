// Refuses a command whose outputs would overwrite one of its inputs or each
// other (`render m.obj -o m.obj`, `-o same.png --stats same.png`), before
// any work is done.
#pragma once

#include <string>
#include <vector>

namespace smoothrt {

struct NamedPath {
  std::string role;  // how the message names it: "the input", "-o", "the mesh of /objects/0"
  std::string path;
};

// Throws InputError (exit 2) naming both paths when an output is the same
// file as an input or as an earlier output. Same file: the same inode where
// both exist (std::filesystem::equivalent), otherwise the same absolute path
// with every symlink resolved. Outputs that are devices or FIFOs are exempt:
// `-o /dev/null --stats /dev/null` overwrites nothing.
void check_outputs_distinct(const std::vector<NamedPath>& inputs,
                            const std::vector<NamedPath>& outputs);

}  // namespace smoothrt
