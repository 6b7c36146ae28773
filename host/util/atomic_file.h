// Outputs are never left half-written (SPEC section 1): they are written to a
// temporary file beside the target and renamed over it in one step.
#pragma once

#include <string>
#include <string_view>

namespace smoothrt {

// Throws InputError when the target's folder does not exist (bad usage, exit
// 2) and RuntimeError when writing fails (exit 1).
void write_file_atomically(const std::string& path, std::string_view bytes);

// Checks up front, before any long work, that `path` can be written later.
void check_output_path(const std::string& path);

// Removes a temporary file of write_file_atomically still in progress; safe
// to call from a signal handler.
void remove_pending_output_file();

}  // namespace smoothrt
