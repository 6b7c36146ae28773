// What a long command is doing, on stderr when it is a terminal; nothing
// otherwise (SPEC section 1). One line, rewritten in place: a stage line
// ("smoothrt: bunny.obj: smoothing...") for each stage before the trace,
// then the trace's bar; clear() erases it so that a warning or the summary
// gets a line of its own.
#pragma once

#include <string>

namespace smoothrt::cli {

class ProgressBar {
 public:
  ProgressBar(std::string label, bool quiet);
  ~ProgressBar();
  // A stage begins (loading, smoothing, tessellating, the BVH).
  void stage(const std::string& label);
  void update(double fraction);
  // Erases the line (the destructor does too, so an error starts a clean line).
  void clear();
  bool enabled() const { return enabled_; }

 private:
  std::string label_;
  bool enabled_;
  bool shown_ = false;  // something is on the line
  int last_percent_ = -1;
};

}  // namespace smoothrt::cli
