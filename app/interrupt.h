#pragma once
// SIGINT and SIGTERM for the commands that run (run, montecarlo): the first
// sets a flag that the integrator polls between steps, so the run ends
// cleanly with its file complete up to then; a second one kills at once
// (SA_RESETHAND).

#include <atomic>

namespace rlvsim::app {

/// Installs the handlers; returns the flag they set (the signal number, 0 until one comes).
const std::atomic<int>& install_interrupt_handlers();

}  // namespace rlvsim::app
