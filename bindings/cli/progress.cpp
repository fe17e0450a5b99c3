#include "progress.hpp"

#include <unistd.h>

#include <cstdio>

namespace footfall::cli {

Progress::Progress(std::string label, int total, bool quiet)
    : label_(std::move(label)), total_(total), quiet_(quiet), tty_(::isatty(STDERR_FILENO) == 1) {}

void Progress::update(int done) {
  if (quiet_ || total_ <= 0) return;
  if (tty_) {
    constexpr int kWidth = 30;
    const int filled = done * kWidth / total_;
    std::fprintf(stderr, "\r%s [%.*s%*s] %d/%d", label_.c_str(), filled,
                 "==============================", kWidth - filled, "", done, total_);
    std::fflush(stderr);
    return;
  }
  const int tenth = done * 10 / total_;
  if (tenth != last_tenth_) {
    last_tenth_ = tenth;
    std::fprintf(stderr, "%s: %d/%d\n", label_.c_str(), done, total_);
  }
}

void Progress::finish() {
  if (quiet_ || finished_) return;
  finished_ = true;
  if (tty_) std::fprintf(stderr, "\n");
}

}  // namespace footfall::cli
