#include "util/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "util/errors.h"

namespace smoothrt {
namespace {

// The temporary file being written, for the SIGINT handler. One output is
// written at a time, from the main thread.
char g_pending_path[4096];
std::atomic<bool> g_pending{false};

std::filesystem::path parent_of(const std::string& path) {
  std::filesystem::path parent = std::filesystem::path(path).parent_path();
  return parent.empty() ? std::filesystem::path(".") : parent;
}

}  // namespace

void check_output_path(const std::string& path) {
  if (path.empty()) throw InputError("the output path is empty");
  std::error_code ec;
  const auto parent = parent_of(path);
  if (!std::filesystem::is_directory(parent, ec))
    throw InputError(path, 0, "cannot write here: the folder '" + parent.string() +
                                  "' does not exist");
  if (std::filesystem::is_directory(path, ec))
    throw InputError(path, 0, "cannot write here: it is a directory");
}

void write_file_atomically(const std::string& path, std::string_view bytes) {
  check_output_path(path);
  const std::string temp = path + ".tmp." + std::to_string(::getpid());
  if (temp.size() < sizeof g_pending_path) {
    std::memcpy(g_pending_path, temp.c_str(), temp.size() + 1);
    g_pending = true;
  }
  auto fail = [&](const char* what) {
    const std::string reason = std::strerror(errno);
    ::unlink(temp.c_str());
    g_pending = false;
    throw RuntimeError(path + ": " + what + ": " + reason);
  };
  const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail("cannot create the file");
  std::size_t written = 0;
  while (written < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      ::close(fd);
      fail("write error");
    }
    written += static_cast<std::size_t>(n);
  }
  if (::close(fd) != 0) fail("write error");
  if (std::rename(temp.c_str(), path.c_str()) != 0) fail("cannot rename the finished file");
  g_pending = false;
}

void remove_pending_output_file() {
  if (g_pending.load()) ::unlink(g_pending_path);
}

}  // namespace smoothrt
