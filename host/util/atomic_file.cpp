#include "util/atomic_file.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "util/errors.h"
#include "util/output_target.h"

namespace smoothrt {
namespace {

// The temporary file being written, for the SIGINT handler. One output is
// written at a time, from the main thread.
char g_pending_path[4096];
std::atomic<bool> g_pending{false};

std::filesystem::path parent_of(const std::filesystem::path& path) {
  std::filesystem::path parent = path.parent_path();
  return parent.empty() ? std::filesystem::path(".") : parent;
}

// Writes all of `bytes` to `fd` and closes it; false (errno set) on failure.
bool write_and_close(int fd, std::string_view bytes) {
  std::size_t written = 0;
  while (written < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + written, bytes.size() - written);
    if (n < 0) {
      if (errno == EINTR) continue;
      const int saved = errno;
      ::close(fd);
      errno = saved;
      return false;
    }
    written += static_cast<std::size_t>(n);
  }
  return ::close(fd) == 0;
}

[[noreturn]] void throw_io_error(const std::string& path, const char* what) {
  throw RuntimeError(path + ": " + what + ": " + std::strerror(errno));
}

// A device or FIFO: opened as it is (no O_CREAT, no O_TRUNC) and written; a
// FIFO's open waits for a reader, as a shell's `>` does.
void write_in_place(const std::string& path, const std::filesystem::path& target,
                    std::string_view bytes) {
  int fd;
  do fd = ::open(target.c_str(), O_WRONLY | O_CLOEXEC);
  while (fd < 0 && errno == EINTR);
  if (fd < 0) throw_io_error(path, "cannot open for writing");
  if (!write_and_close(fd, bytes)) throw_io_error(path, "write error");
}

// A regular file, or one yet to be made: a temporary beside the target,
// renamed over it.
void write_by_rename(const std::string& path, const std::filesystem::path& target,
                     std::string_view bytes) {
  const std::string temp = target.string() + ".tmp." + std::to_string(::getpid());
  if (temp.size() < sizeof g_pending_path) {
    std::memcpy(g_pending_path, temp.c_str(), temp.size() + 1);
    g_pending = true;
  }
  auto fail = [&](const char* what) {
    const int saved = errno;
    ::unlink(temp.c_str());
    g_pending = false;
    errno = saved;
    throw_io_error(path, what);
  };
  const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) fail("cannot create the file");
  if (!write_and_close(fd, bytes)) fail("write error");
  if (std::rename(temp.c_str(), target.c_str()) != 0) fail("cannot rename the finished file");
  g_pending = false;
}

}  // namespace

void check_output_path(const std::string& path) {
  namespace fs = std::filesystem;
  if (path.empty()) throw InputError("the output path is empty");
  const OutputTarget target = resolve_output_target(path);
  std::error_code ec;
  const fs::file_status status = fs::status(target.path, ec);
  if (fs::is_directory(status)) throw InputError(path, 0, "cannot write here: it is a directory");
  if (fs::is_socket(status)) throw InputError(path, 0, "cannot write here: it is a socket");
  if (target.special) return;  // a device or FIFO that exists: written in place
  const fs::path parent = parent_of(target.path);
  if (!fs::is_directory(parent, ec))
    throw InputError(path, 0, "cannot write here: the folder '" + parent.string() +
                                  "' does not exist");
}

void write_file_atomically(const std::string& path, std::string_view bytes) {
  check_output_path(path);
  const OutputTarget target = resolve_output_target(path);
  if (target.special)
    write_in_place(path, target.path, bytes);
  else
    write_by_rename(path, target.path, bytes);
}

void remove_pending_output_file() {
  if (g_pending.load()) ::unlink(g_pending_path);
}

}  // namespace smoothrt
