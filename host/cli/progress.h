// A progress bar on stderr when it is a terminal; nothing otherwise.
#pragma once

#include <string>

namespace smoothrt::cli {

class ProgressBar {
 public:
  ProgressBar(std::string label, bool quiet);
  ~ProgressBar();
  void update(double fraction);
  bool enabled() const { return enabled_; }

 private:
  std::string label_;
  bool enabled_;
  int last_percent_ = -1;
};

}  // namespace smoothrt::cli
