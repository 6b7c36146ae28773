// Output names of turntable frames (SPEC section 8): `-o frame%04d.png`
// holds one printf-style integer conversion that the frame number replaces.
#pragma once

#include <cstdint>
#include <string>

namespace smoothrt {

class FramePattern {
 public:
  // Throws InputError naming `pattern` unless it holds exactly one %d
  // conversion, optionally with the flags 0 or - and a width (%d, %4d,
  // %04d, %-3d); %% stands for a literal %, any other % is refused.
  explicit FramePattern(const std::string& pattern);

  // The name of frame `frame`, as printf would write it.
  std::string name(std::uint32_t frame) const;

 private:
  std::string prefix_, suffix_;
  bool zero_pad_ = false, left_align_ = false;
  std::size_t width_ = 0;
};

}  // namespace smoothrt
