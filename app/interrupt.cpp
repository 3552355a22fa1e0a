#include "app/interrupt.h"

#include <signal.h>

namespace rlvsim::app {

namespace {

/// Set by the handler; lock-free, so a signal handler may store to it.
std::atomic<int> g_interrupt_signal{0};
static_assert(std::atomic<int>::is_always_lock_free);

extern "C" void on_interrupt(int signal_number) { g_interrupt_signal.store(signal_number); }

}  // namespace

const std::atomic<int>& install_interrupt_handlers() {
  struct sigaction action {};
  action.sa_handler = on_interrupt;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESETHAND;
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
  return g_interrupt_signal;
}

}  // namespace rlvsim::app
