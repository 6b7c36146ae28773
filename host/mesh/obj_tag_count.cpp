#include "mesh/obj_tag_count.h"

#include <cstdlib>
#include <set>
#include <sstream>

namespace smoothrt {

ObjTagCounts count_obj_tags(const std::string& text) {
  ObjTagCounts out;
  std::set<long long> groups;
  std::istringstream lines(text);
  std::string line;
  while (std::getline(lines, line)) {
    std::istringstream words(line);
    std::string keyword;
    words >> keyword;
    if (keyword == "s") {
      std::string group;
      words >> group;
      ++out.smoothing_statements;
      char* end = nullptr;
      const long long id = std::strtoll(group.c_str(), &end, 10);
      if (group == "off" || (end != group.c_str() && *end == '\0' && id == 0))
        ++out.smoothing_off;
      else if (end != group.c_str() && *end == '\0')
        groups.insert(id);
    } else if (keyword == "t") {
      // t NAME INTS/FLOATS/STRINGS args...: a crease's ints are the chain of
      // vertices it runs along.
      std::string name, counts;
      words >> name >> counts;
      if (name != "crease") continue;
      ++out.crease_tags;
      const long long ints = std::strtoll(counts.c_str(), nullptr, 10);
      if (ints > 1) out.crease_edges += std::size_t(ints - 1);
    }
  }
  out.smoothing_groups = groups.size();
  return out;
}

}  // namespace smoothrt
