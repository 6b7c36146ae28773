#include "cli/part_identity.h"

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>

#include "util/digest.h"
#include "util/errors.h"

namespace smoothrt::cli {

namespace {

std::string file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in) throw RuntimeError(path + ": cannot read it");
  return text.str();
}

}  // namespace

std::string render_hash(const CLI::App& cmd, const std::vector<NamedPath>& input_files) {
  static const std::set<std::string> kPlacementAndEngine = {
      "--output", "--tile",    "--frame",    "--stats", "--backend",
      "--device", "--threads", "--gpu-math", "--quiet", "--help"};
  std::vector<std::string> given;
  for (const CLI::Option* opt : cmd.get_options()) {
    // The long name (hidden options have no get_name()).
    const std::string name = !opt->get_lnames().empty()   ? "--" + opt->get_lnames().front()
                             : !opt->get_snames().empty() ? "-" + opt->get_snames().front()
                                                          : opt->get_single_name();
    if (opt->count() == 0 || kPlacementAndEngine.count(name) || opt->get_positional()) continue;
    std::string field = name;
    for (const std::string& value : opt->results()) field += "\x1f" + value;
    given.push_back(field);
  }
  std::sort(given.begin(), given.end());  // the order on the command line does not matter
  Digest digest;
  digest.add_field(cmd.get_name());
  for (const std::string& field : given) digest.add_field(field);
  // The inputs by content, so that each machine may keep them anywhere.
  for (const NamedPath& file : input_files) digest.add_field(file_bytes(file.path));
  return digest.hex();
}

}  // namespace smoothrt::cli
