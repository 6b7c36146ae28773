// Scene texts made up on the fly, for the tests and benchmarks that need
// large ones.
#pragma once

#include <cstddef>
#include <cstdio>
#include <string>

namespace smoothrt::test {

// A scene with one object and `lights` point lights, one per line after the
// first two lines: light i is on line i + 3, its intensity is i + 1.
inline std::string scene_with_point_lights(std::size_t lights) {
  std::string text = "{\"objects\": [{\"mesh\": \"a.obj\"}],\n\"lights\": [\n";
  text.reserve(text.size() + lights * 100);
  char line[160];
  for (std::size_t i = 0; i < lights; ++i) {
    const int n = std::snprintf(line, sizeof line,
                                "  {\"type\": \"point\", \"position\": [%zu, 2.5, -%zu], "
                                "\"color\": [1, 0.5, 0.25], \"intensity\": %zu}%s\n",
                                i, i, i + 1, i + 1 < lights ? "," : "");
    text.append(line, static_cast<std::size_t>(n));
  }
  return text + "]}\n";
}

// A scene whose "materials" object has `materials` members m0, m1, ...
inline std::string scene_with_materials(std::size_t materials) {
  std::string text = "{\"objects\": [], \"materials\": {\n";
  for (std::size_t i = 0; i < materials; ++i)
    text += "  \"m" + std::to_string(i) + "\": {\"diffuse\": [0.5, 0.5, 0.5]}" +
            (i + 1 < materials ? ",\n" : "\n");
  return text + "}}\n";
}

}  // namespace smoothrt::test
