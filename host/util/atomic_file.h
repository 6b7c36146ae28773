// Outputs are never left half-written (SPEC section 1): a regular file is
// written to a temporary file beside it and renamed over it in one step.
// What the path leads to decides how (see util/output_target.h): a symlink is
// followed and its target replaced, so the link stays; a device or FIFO
// (-o /dev/null, a pipe to another program) is written directly, since
// renaming over it would delete the node.
#pragma once

#include <string>
#include <string_view>

namespace smoothrt {

// Throws InputError when the target's folder does not exist (bad usage, exit
// 2) and RuntimeError when writing fails (exit 1).
void write_file_atomically(const std::string& path, std::string_view bytes);

// Checks up front, before any long work, that `path` can be written later.
// Never opens the path, so a FIFO without a reader cannot block the check.
void check_output_path(const std::string& path);

// Removes a temporary file of write_file_atomically still in progress; safe
// to call from a signal handler.
void remove_pending_output_file();

}  // namespace smoothrt
