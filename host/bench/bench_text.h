// `smoothrt bench`'s table lines: printf-formatted, handed to the caller's
// sink (BenchSettings::print) rather than written to stdout by the library.
#pragma once

#include <cstdarg>
#include <cstdio>
#include <functional>
#include <string>

namespace smoothrt::benchmarks {

using LineSink = std::function<void(const std::string&)>;

// One line (without its newline) to `print`, when there is one.
[[gnu::format(printf, 2, 3)]] inline void print_line(const LineSink& print, const char* format,
                                                     ...) {
  if (!print) return;
  std::va_list args, again;
  va_start(args, format);
  va_copy(again, args);
  const int size = std::vsnprintf(nullptr, 0, format, args);
  va_end(args);
  std::string line(size > 0 ? std::size_t(size) : 0, '\0');
  if (size > 0) std::vsnprintf(line.data(), line.size() + 1, format, again);
  va_end(again);
  print(line);
}

}  // namespace smoothrt::benchmarks
