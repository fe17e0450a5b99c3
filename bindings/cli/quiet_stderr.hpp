#pragma once
// OctoMap prints progress chatter (" done.") with fprintf(stderr) and has no
// switch for it. The tool is single-threaded where it reads and writes
// octrees, so it points file descriptor 2 at /dev/null for the duration.

#include <fcntl.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>

namespace footfall::cli {

class QuietStderr {
 public:
  QuietStderr() {
    if (std::getenv("FOOTFALL_VERBOSE") != nullptr) return;
    std::fflush(stderr);
    saved_ = ::dup(2);
    const int null = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
    if (saved_ >= 0 && null >= 0) ::dup2(null, 2);
    if (null >= 0) ::close(null);
  }
  ~QuietStderr() {
    if (saved_ < 0) return;
    std::fflush(stderr);
    ::dup2(saved_, 2);
    ::close(saved_);
  }
  QuietStderr(const QuietStderr&) = delete;
  QuietStderr& operator=(const QuietStderr&) = delete;

 private:
  int saved_{-1};
};

}  // namespace footfall::cli
