#pragma once
// SIGINT and SIGTERM during a long run: the handler only sets a flag; the run
// checks it between trajectories, saves its checkpoint and stops cleanly.

#include <csignal>

namespace footfall::cli {

/// True once SIGINT or SIGTERM arrived while an InterruptGuard was alive.
[[nodiscard]] bool interrupted();

/// Installs the flag-setting handlers; restores the previous ones when gone.
class InterruptGuard {
 public:
  InterruptGuard();
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;

 private:
  void (*previous_int_)(int);
  void (*previous_term_)(int);
};

}  // namespace footfall::cli
