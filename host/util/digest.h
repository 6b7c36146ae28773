// A 64-bit FNV-1a digest, for telling whether two runs saw the same inputs
// (the placement record of `render --tile`). Not cryptographic: it guards
// against mistakes, not against forgery.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

namespace smoothrt {

class Digest {
 public:
  Digest& add(std::string_view bytes) {
    for (const char c : bytes) {
      state_ ^= std::uint8_t(c);
      state_ *= 0x100000001b3ull;
    }
    return *this;
  }
  // A field of a list: its length first, so ("ab","c") and ("a","bc") differ.
  Digest& add_field(std::string_view bytes) {
    return add(std::to_string(bytes.size()) + ":").add(bytes);
  }
  std::string hex() const {
    char text[17];
    std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(state_));
    return text;
  }

 private:
  std::uint64_t state_ = 0xcbf29ce484222325ull;
};

}  // namespace smoothrt
