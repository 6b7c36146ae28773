// Where an output path really leads. A symlink is followed to the file it
// names, so the link survives and its target is written; a device or FIFO
// is written in place, never replaced by a renamed file.
#pragma once

#include <filesystem>
#include <string>

namespace smoothrt {

struct OutputTarget {
  std::filesystem::path path;  // the file that receives the bytes (symlinks followed)
  bool special = false;        // it exists and is not a regular file: write it directly
};

// Follows `path` through any chain of symlinks (a dangling link leads to the
// file it would create). Throws InputError for a loop or a chain over 40 links.
OutputTarget resolve_output_target(const std::string& path);

// The path `path` names, absolute and with every symlink resolved, whether or
// not the file exists yet: two paths name the same file when these are equal.
std::filesystem::path canonical_output_path(const std::string& path);

}  // namespace smoothrt
