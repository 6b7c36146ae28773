// Shared helpers of the test suite: paths, temporary folders, running the CLI.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "mesh/obj_loader.h"
#include "tessellate/tri_mesh.h"
#include "util/errors.h"

namespace smoothrt::test {

inline std::string source_path(const std::string& relative) {
  return std::string(SMOOTHRT_SOURCE_DIR) + "/" + relative;
}

inline bool contains(const std::string& text, const std::string& part) {
  return text.find(part) != std::string::npos;
}

inline std::string mesh_path(const std::string& name) {
  return source_path("scenes/meshes/" + name);
}

// A fresh folder per test, removed with the object.
class TempDir {
 public:
  explicit TempDir(const std::string& tag) {
    path_ = std::filesystem::temp_directory_path() /
            ("smoothrt_test_" + tag + "_" + std::to_string(::getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() { std::filesystem::remove_all(path_); }
  std::string file(const std::string& name) const { return (path_ / name).string(); }
  std::string write(const std::string& name, const std::string& text) const {
    std::ofstream(file(name), std::ios::binary) << text;
    return file(name);
  }
  bool empty() const { return std::filesystem::is_empty(path_); }
  std::size_t count() const {
    std::size_t n = 0;
    for ([[maybe_unused]] auto& e : std::filesystem::directory_iterator(path_)) ++n;
    return n;
  }

 private:
  std::filesystem::path path_;
};

struct CommandResult {
  int exit_code;
  std::string output;  // stdout and stderr together
};

// Runs the smoothrt binary with `args` (already shell-quoted where needed).
inline CommandResult run_smoothrt(const std::string& args, const std::string& env = "") {
  const std::string capture = std::filesystem::temp_directory_path() /
                              ("smoothrt_cmd_" + std::to_string(::getpid()) + ".txt");
  const std::string command =
      env + " " + SMOOTHRT_BINARY + " " + args + " > " + capture + " 2>&1 < /dev/null";
  const int status = std::system(command.c_str());
  std::ifstream in(capture);
  std::stringstream text;
  text << in.rdbuf();
  std::filesystem::remove(capture);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status), text.str()};
}

// The message parse_obj rejects `text` with (as file "bad.obj"), or "" when it is accepted.
inline std::string obj_error_of(const std::string& text) {
  try {
    parse_obj(text, "bad.obj");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

inline std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// Every undirected edge of `mesh` used by exactly two triangles, once in each
// direction: a closed, consistently wound, crack-free surface.
inline void expect_watertight(const TriMesh& mesh, const std::string& name) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> directed;
  for (const glm::uvec3& t : mesh.triangles)
    for (int c = 0; c < 3; ++c) directed[{t[c], t[(c + 1) % 3]}]++;
  std::size_t bad = 0;
  for (const auto& [edge, count] : directed) {
    const auto back = directed.find({edge.second, edge.first});
    if (count != 1 || back == directed.end() || back->second != 1) ++bad;
  }
  EXPECT_EQ(bad, 0u) << name << ": edges not shared by exactly two triangles";
}

}  // namespace smoothrt::test
