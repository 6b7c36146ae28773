#include "util/frame_pattern.h"

#include "util/errors.h"

namespace smoothrt {
namespace {

bool is_digit(char c) { return c >= '0' && c <= '9'; }

}  // namespace

FramePattern::FramePattern(const std::string& pattern) {
  auto fail = [&](const std::string& what) {
    throw InputError(pattern, 0,
                     what +
                         ": with --frames, -o names each frame with one printf-style "
                         "integer such as %d or %04d (frame%04d.png)");
  };
  bool found = false;
  std::string* out = &prefix_;
  for (std::size_t i = 0; i < pattern.size(); ++i) {
    if (pattern[i] != '%') {
      out->push_back(pattern[i]);
      continue;
    }
    if (i + 1 < pattern.size() && pattern[i + 1] == '%') {
      out->push_back('%');
      ++i;
      continue;
    }
    std::size_t j = i + 1;
    bool zero = false, left = false;
    for (; j < pattern.size() && (pattern[j] == '0' || pattern[j] == '-'); ++j)
      (pattern[j] == '0' ? zero : left) = true;
    std::size_t width = 0;
    for (; j < pattern.size() && is_digit(pattern[j]); ++j) {
      width = width * 10 + std::size_t(pattern[j] - '0');
      if (width > 64) fail("the frame number's width is over 64");
    }
    if (j >= pattern.size() || pattern[j] != 'd')
      fail("'" + pattern.substr(i, j + 1 - i) + "' is not an integer conversion");
    if (found) fail("more than one %d");
    found = true;
    zero_pad_ = zero && !left;
    left_align_ = left;
    width_ = width;
    out = &suffix_;
    i = j;
  }
  if (!found) fail("no %d in the output name");
}

std::string FramePattern::name(std::uint32_t frame) const {
  std::string digits = std::to_string(frame);
  if (digits.size() < width_) {
    const std::string pad(width_ - digits.size(), zero_pad_ ? '0' : ' ');
    digits = left_align_ ? digits + pad : pad + digits;
  }
  return prefix_ + digits + suffix_;
}

}  // namespace smoothrt
