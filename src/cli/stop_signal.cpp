#include "cli/stop_signal.hpp"

namespace uno::cli {
namespace {

// Lock-free, so raising it is async-signal-safe.
std::atomic<bool> g_stop_requested{false};
static_assert(std::atomic<bool>::is_always_lock_free);

extern "C" void raise_stop(int) { g_stop_requested.store(true, std::memory_order_release); }

}  // namespace

StopSignal::StopSignal() {
  g_stop_requested.store(false, std::memory_order_release);
  struct sigaction action {};
  action.sa_handler = raise_stop;
  sigemptyset(&action.sa_mask);
  // SA_RESTART: a blocking call of a sink or a server thread the signal
  // happens to land in carries on rather than failing with EINTR.
  action.sa_flags = SA_RESTART;
  sigaction(SIGINT, &action, &previous_int_);
  sigaction(SIGTERM, &action, &previous_term_);
}

StopSignal::~StopSignal() {
  sigaction(SIGINT, &previous_int_, nullptr);
  sigaction(SIGTERM, &previous_term_, nullptr);
}

const std::atomic<bool>* StopSignal::flag() const { return &g_stop_requested; }

}  // namespace uno::cli
