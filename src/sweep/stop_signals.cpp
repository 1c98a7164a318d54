#include "hstdyn/sweep/stop_signals.hpp"

#include <cmath>
#include <csignal>

#include "hstdyn/sim/simulation.hpp"

namespace hstdyn::sweep {

namespace {

std::atomic<int> g_signal{0};
static_assert(std::atomic<int>::is_always_lock_free, "the flag is set from a signal handler");

extern "C" void on_stop_signal(int sig) {
  int none = 0;
  g_signal.compare_exchange_strong(none, sig);
}

}  // namespace

void install_stop_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;  // reads and writes resume; the flag is polled
  for (int sig : {SIGINT, SIGTERM, SIGHUP}) sigaction(sig, &sa, nullptr);
}

const std::atomic<int>& stop_signal() { return g_signal; }

void throw_if_stopped() {
  if (const int sig = g_signal.load()) throw RunStopped(std::nan(""), sig);
}

}  // namespace hstdyn::sweep
