#include "cli/stop_signals.h"

namespace sb::cli {
namespace {

// why a global: a signal handler can reach nothing else; nothing but the handler reads it
std::atomic<std::atomic<bool>*> g_stop_target{nullptr};
static_assert(std::atomic<std::atomic<bool>*>::is_always_lock_free);
static_assert(std::atomic<bool>::is_always_lock_free);

extern "C" void HandleStopSignal(int) {
  if (std::atomic<bool>* flag = g_stop_target.load()) flag->store(true);
}

}  // namespace

ScopedStopSignals::ScopedStopSignals(std::atomic<bool>* flag) {
  g_stop_target.store(flag);
  struct sigaction sa {};
  sa.sa_handler = HandleStopSignal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESETHAND;
  sigaction(SIGINT, &sa, &old_int_);
  sigaction(SIGTERM, &sa, &old_term_);
}

ScopedStopSignals::~ScopedStopSignals() {
  sigaction(SIGINT, &old_int_, nullptr);
  sigaction(SIGTERM, &old_term_, nullptr);
  g_stop_target.store(nullptr);
}

}  // namespace sb::cli
