#pragma once
// SIGINT/SIGTERM for the training commands: the first signal only sets a flag (the iteration in
// progress finishes and a checkpoint is written); a second one gets the default action
// (SA_RESETHAND), so a stuck run can still be killed.
#include <signal.h>

#include <atomic>

namespace sb::cli {

// Installs handlers that set *flag, and restores the previous ones when it goes. The flag
// lives in the command's frame; the handler reaches it through one process-wide pointer that is
// set only while a ScopedStopSignals lives (one at a time).
class ScopedStopSignals {
 public:
  explicit ScopedStopSignals(std::atomic<bool>* flag);
  ~ScopedStopSignals();
  ScopedStopSignals(const ScopedStopSignals&) = delete;
  ScopedStopSignals& operator=(const ScopedStopSignals&) = delete;

 private:
  struct sigaction old_int_ {};
  struct sigaction old_term_ {};
};

}  // namespace sb::cli
