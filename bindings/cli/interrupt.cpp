#include "interrupt.hpp"

#include <atomic>

namespace footfall::cli {

namespace {
volatile std::sig_atomic_t g_signal = 0;  // written only by the handler
extern "C" void on_signal(int) { g_signal = 1; }
}  // namespace

bool interrupted() { return g_signal != 0; }

InterruptGuard::InterruptGuard()
    : previous_int_(std::signal(SIGINT, on_signal)),
      previous_term_(std::signal(SIGTERM, on_signal)) {}

InterruptGuard::~InterruptGuard() {
  std::signal(SIGINT, previous_int_);
  std::signal(SIGTERM, previous_term_);
}

}  // namespace footfall::cli
