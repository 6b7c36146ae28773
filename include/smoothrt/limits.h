// The ranges that settings and scene files are checked against.
#pragma once

#include <cstdint>

namespace smoothrt {

inline constexpr std::uint32_t kMaxLevel = 256;        // tessellation level in [1, this]
inline constexpr std::uint32_t kMaxImageSide = 16384;  // width and height in [1, this]
inline constexpr std::uint32_t kMaxSpp = 1024;         // spp in [1, this]
inline constexpr std::uint32_t kMaxFrames = 100000;    // a turntable's frames in [1, this]

}  // namespace smoothrt
