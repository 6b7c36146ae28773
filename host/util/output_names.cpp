#include "util/output_names.h"

#include <filesystem>
#include <map>
#include <set>

namespace smoothrt {
namespace {

std::string stem_of(const std::string& input) {
  const std::string stem = std::filesystem::path(input).stem().string();
  return stem.empty() ? "demo" : stem;  // no INPUT: the embedded demo
}

// The name of the folder holding `input` ("ca" for "ca/x.json", the current
// folder's name for "x.json"); empty when there is none (the root).
std::string folder_of(const std::string& input) {
  std::error_code ec;
  const std::filesystem::path absolute = std::filesystem::absolute(input, ec).lexically_normal();
  return absolute.parent_path().filename().string();
}

}  // namespace

std::vector<std::string> distinct_output_names(const std::vector<std::string>& inputs) {
  std::map<std::string, std::size_t> stem_count;
  for (const std::string& input : inputs) ++stem_count[stem_of(input)];
  std::vector<std::string> names;
  std::set<std::string> taken;
  for (const std::string& input : inputs) {
    std::string name = stem_of(input);
    if (stem_count[name] > 1 && !folder_of(input).empty()) name = folder_of(input) + "_" + name;
    std::string unique = name;
    for (int k = 2; taken.count(unique); ++k) unique = name + "-" + std::to_string(k);
    taken.insert(unique);
    names.push_back(unique);
  }
  return names;
}

}  // namespace smoothrt
