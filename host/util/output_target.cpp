#include "util/output_target.h"

#include "util/errors.h"

namespace smoothrt {

OutputTarget resolve_output_target(const std::string& path) {
  namespace fs = std::filesystem;
  // Linux's own limit on the links followed in one lookup (MAXSYMLINKS).
  constexpr int kMaxLinks = 40;
  // Whatever the kernel's own lookup reaches that is neither a regular file
  // nor a folder is written through the path as given: /dev/stdout leads via
  // /proc/self/fd/1 to "pipe:[N]", a link no path lookup of ours can follow.
  std::error_code ec;
  const fs::file_status followed = fs::status(path, ec);
  if (fs::exists(followed) && !fs::is_regular_file(followed) && !fs::is_directory(followed))
    return {path, true};
  fs::path at = path;
  for (int links = 0;; ++links) {
    const fs::file_status status = fs::symlink_status(at, ec);
    if (ec || !fs::exists(status)) return {at, false};
    if (!fs::is_symlink(status)) return {at, !fs::is_regular_file(status)};
    if (links == kMaxLinks)
      throw InputError(path, 0, "cannot write here: too many levels of symbolic links");
    const fs::path link = fs::read_symlink(at, ec);
    if (ec) throw InputError(path, 0, "cannot write here: unreadable symbolic link");
    at = link.is_absolute() ? link : at.parent_path() / link;
  }
}

std::filesystem::path canonical_output_path(const std::string& path) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::path target = fs::absolute(resolve_output_target(path).path, ec);
  // weakly_canonical resolves the folders that exist and normalises the rest.
  const fs::path canonical = fs::weakly_canonical(target, ec);
  return ec ? target.lexically_normal() : canonical;
}

}  // namespace smoothrt
