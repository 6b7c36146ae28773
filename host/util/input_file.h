// Reading an input file whole, with the errors every input shares.
#pragma once

#include <string>

namespace smoothrt {

// The bytes of `path`. Throws InputError (exit 2) naming the file when it is
// missing, not a regular file (a directory, device or FIFO: never opened, so
// a FIFO cannot hang us), unreadable, or fails while being read.
std::string read_input_file(const std::string& path);

}  // namespace smoothrt
