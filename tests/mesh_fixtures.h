// Meshes the tests build as OBJ text: shapes whose smooth surface is known
// by hand.
#pragma once

#include <cmath>
#include <numbers>
#include <string>

#include "test_support.h"

namespace smoothrt::test {

// A cylinder of radius 1 from z = -1 to z = 1 around the z axis, `n` side
// quads, closed by two n-gon caps (or, with `fan_caps`, triangle fans around
// a centre vertex each): a closed, consistently wound mesh.
inline std::string capped_cylinder_obj(int n, bool fan_caps = false) {
  std::string obj = "# capped cylinder\n";
  for (int z : {-1, 1})
    for (int i = 0; i < n; ++i) {
      const double a = 2.0 * std::numbers::pi * i / n;
      obj += "v " + std::to_string(std::cos(a)) + " " + std::to_string(std::sin(a)) + " " +
             std::to_string(z) + "\n";
    }
  for (int i = 0; i < n; ++i) {
    const int j = (i + 1) % n;
    obj += "f " + std::to_string(i + 1) + " " + std::to_string(j + 1) + " " +
           std::to_string(n + j + 1) + " " + std::to_string(n + i + 1) + "\n";
  }
  if (fan_caps) {
    obj += "v 0 0 -1\nv 0 0 1\n";
    const int bottom = 2 * n + 1, top = 2 * n + 2;
    for (int i = 0; i < n; ++i) {
      const int j = (i + 1) % n;
      obj += "f " + std::to_string(top) + " " + std::to_string(n + i + 1) + " " +
             std::to_string(n + j + 1) + "\n";
      obj += "f " + std::to_string(bottom) + " " + std::to_string(j + 1) + " " +
             std::to_string(i + 1) + "\n";
    }
  } else {
    obj += "f";
    for (int i = 0; i < n; ++i) obj += " " + std::to_string(n + i + 1);
    obj += "\nf";
    for (int i = n - 1; i >= 0; --i) obj += " " + std::to_string(i + 1);
    obj += "\n";
  }
  return obj;
}

}  // namespace smoothrt::test
