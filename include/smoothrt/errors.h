// The two kinds of failure smoothrt reports, as exceptions. The CLI maps them
// to its exit codes (SPEC section 1) and the Python module to its exception
// classes; every entry point throws them with the CLI's own messages.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>

#include "smoothrt/export.h"

namespace smoothrt {

// Bad usage or bad input: exit code 2. The message names the file, the line
// where there is one, and what is wrong.
class SMOOTHRT_API InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
  InputError(const std::string& file, std::size_t line, const std::string& what)
      : std::runtime_error(line > 0 ? file + ":" + std::to_string(line) + ": " + what
                                    : file + ": " + what) {}
};

// A failure of the machine rather than the input (device lost, out of
// memory, I/O error): exit code 1.
class SMOOTHRT_API RuntimeError : public std::runtime_error {
 public:
  explicit RuntimeError(const std::string& message) : std::runtime_error(message) {}
};

}  // namespace smoothrt
