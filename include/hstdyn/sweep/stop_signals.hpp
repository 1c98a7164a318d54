#pragma once
// SIGINT, SIGTERM and SIGHUP ask the command to stop: the handler only records the signal; a run
// polls it at every step (RunControl::stop), the command at its checkpoints, and the staging files
// are removed as the stack unwinds. The exit status is 128 + the signal's number (130 for SIGINT).

#include <atomic>

namespace hstdyn::sweep {

void install_stop_handlers();

/// The number of the first stop signal received, 0 before.
const std::atomic<int>& stop_signal();

/// Throws hstdyn::RunStopped if a stop signal has arrived.
void throw_if_stopped();

}  // namespace hstdyn::sweep
