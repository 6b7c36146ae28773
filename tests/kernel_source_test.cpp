// Checks on the kernel's source text: division and square root, the two
// operations whose precision Vulkan leaves to the device, appear only in
// math.glsl's k_div and k_sqrt, so there is one place to make them exact.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>
#include <string>

#include "test_support.h"

namespace smoothrt {
namespace {

// The text without // comments.
std::string code_of(const std::string& text) {
  std::istringstream in(text);
  std::string line, code;
  while (std::getline(in, line)) code += line.substr(0, line.find("//")) + "\n";
  return code;
}

TEST(KernelSource, DividesAndTakesRootsOnlyInMath) {
  const std::filesystem::path dir = test::source_path("shaders/kernel");
  int files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.path().extension() != ".glsl" || entry.path().filename() == "math.glsl") continue;
    ++files;
    const std::string code = code_of(test::read_file(entry.path().string()));
    std::istringstream lines(code);
    std::string line;
    for (int number = 1; std::getline(lines, line); ++number) {
      if (line.rfind("#include", 0) == 0) continue;
      EXPECT_EQ(line.find('/'), std::string::npos)
          << entry.path().filename() << ":" << number << ": a division outside k_div: " << line;
      const std::size_t root = line.find("sqrt(");
      EXPECT_TRUE(root == std::string::npos || (root >= 2 && line.compare(root - 2, 2, "k_") == 0))
          << entry.path().filename() << ":" << number << ": a root outside k_sqrt: " << line;
    }
  }
  EXPECT_GE(files, 5);
}

}  // namespace
}  // namespace smoothrt
