#include "util/input_file.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "util/errors.h"

namespace smoothrt {

std::string read_input_file(const std::string& path) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) throw InputError(path, 0, "no such file");
  if (!std::filesystem::is_regular_file(status))
    throw InputError(path, 0, "not a regular file (a directory, device or FIFO)");
  std::ifstream file(path, std::ios::binary);
  if (!file) throw InputError(path, 0, std::string("cannot open: ") + std::strerror(errno));
  std::ostringstream buffer;
  buffer << file.rdbuf();
  if (file.bad()) throw InputError(path, 0, "read error");
  return buffer.str();
}

}  // namespace smoothrt
