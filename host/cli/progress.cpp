#include "cli/progress.h"

#include <unistd.h>

#include <cstdio>

namespace smoothrt::cli {

ProgressBar::ProgressBar(std::string label, bool quiet)
    : label_(std::move(label)), enabled_(!quiet && ::isatty(2)) {}

ProgressBar::~ProgressBar() { clear(); }

void ProgressBar::stage(const std::string& label) {
  if (!enabled_) return;
  // \r\033[K: back to the start of the line and erase it.
  std::fprintf(stderr, "\r\033[Ksmoothrt: %s...", label.c_str());
  std::fflush(stderr);
  shown_ = true;
}

void ProgressBar::update(double fraction) {
  if (!enabled_) return;
  const int percent = int(fraction * 100.0);
  if (percent == last_percent_) return;
  last_percent_ = percent;
  const int width = 30, filled = percent * width / 100;
  std::fprintf(stderr, "\r\033[K%s [%.*s%*s] %3d%%", label_.c_str(), filled,
               "##############################", width - filled, "", percent);
  std::fflush(stderr);
  shown_ = true;
}

void ProgressBar::clear() {
  if (!shown_) return;
  std::fprintf(stderr, "\r\033[K");
  std::fflush(stderr);
  shown_ = false;
  last_percent_ = -1;
}

}  // namespace smoothrt::cli
