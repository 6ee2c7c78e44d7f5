#include "rl/parallel_for.h"

#include <chrono>

#include "common/error.h"

namespace sb::rl {

WorkerPool::WorkerPool(int num_threads) {
  SB_CHECK(num_threads >= 1, "a worker pool needs at least one thread, got " << num_threads);
  const unsigned cores = std::thread::hardware_concurrency();
  spin_ = cores == 0 || static_cast<unsigned>(num_threads) <= cores;
  error_.resize(num_threads);
  error_task_.assign(num_threads, -1);
  threads_.reserve(num_threads - 1);
  for (int t = 1; t < num_threads; ++t) threads_.emplace_back([this, t] { Loop(t); });
}

WorkerPool::~WorkerPool() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    stop_.store(true);
  }
  start_cv_.notify_all();
  for (std::thread& t : threads_) t.join();
}

namespace {

// ~50 us of polling: longer than the gap between an update's jobs, short enough that a helper
// idle through a rollout phase costs nothing measurable
constexpr auto kSpin = std::chrono::microseconds(50);

inline void CpuRelax() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#endif
}

// Polls done() for kSpin when spin is set; returns whether it became true.
template <class Done>
bool SpinUntil(bool spin, Done done) {
  if (!spin) return done();
  const auto deadline = std::chrono::steady_clock::now() + kSpin;
  for (int k = 0;; ++k) {
    if (done()) return true;
    CpuRelax();
    if ((k & 63) == 63 && std::chrono::steady_clock::now() > deadline) return false;
  }
}

}  // namespace

void WorkerPool::RunShare(int thread) {
  for (int i = thread; i < num_tasks_; i += num_threads()) {
    try {
      invoke_(ctx_, i);
    } catch (...) {
      if (error_task_[thread] < 0) {
        error_[thread] = std::current_exception();
        error_task_[thread] = i;
      }
    }
  }
}

uint64_t WorkerPool::WaitForJob(uint64_t seen) {
  const auto ready = [&] {
    return stop_.load(std::memory_order_acquire) ||
           generation_.load(std::memory_order_acquire) != seen;
  };
  if (!SpinUntil(spin_, ready)) {
    std::unique_lock<std::mutex> lock(mu_);
    ++sleeping_helpers_;
    start_cv_.wait(lock, ready);
    --sleeping_helpers_;
  }
  return generation_.load(std::memory_order_acquire);
}

void WorkerPool::Loop(int thread) {
  uint64_t seen = 0;
  for (;;) {
    seen = WaitForJob(seen);
    if (stop_.load(std::memory_order_acquire)) return;
    RunShare(thread);
    if (pending_.fetch_sub(1, std::memory_order_acq_rel) == 1) {
      // the last helper: the caller re-checks pending_ under mu_ before it blocks, so taking
      // mu_ here means it is either not yet blocked or is woken
      std::lock_guard<std::mutex> lock(mu_);
      if (caller_waiting_) done_cv_.notify_one();
    }
  }
}

void WorkerPool::RunErased(int num_tasks, Invoke invoke, void* ctx) {
  invoke_ = invoke;
  ctx_ = ctx;
  num_tasks_ = num_tasks;
  for (size_t t = 0; t < error_.size(); ++t) {
    error_[t] = nullptr;
    error_task_[t] = -1;
  }
  pending_.store(static_cast<int>(threads_.size()), std::memory_order_relaxed);
  {
    // under mu_ so that a helper about to block sees either the new generation or the notify
    std::lock_guard<std::mutex> lock(mu_);
    generation_.fetch_add(1, std::memory_order_release);
    if (sleeping_helpers_ > 0) start_cv_.notify_all();
  }
  RunShare(0);
  const auto done = [&] { return pending_.load(std::memory_order_acquire) == 0; };
  if (!SpinUntil(spin_, done)) {
    std::unique_lock<std::mutex> lock(mu_);
    caller_waiting_ = true;
    done_cv_.wait(lock, done);
    caller_waiting_ = false;
  }
  int first = -1;
  for (size_t t = 0; t < error_.size(); ++t)
    if (error_task_[t] >= 0 && (first < 0 || error_task_[t] < error_task_[first]))
      first = static_cast<int>(t);
  if (first >= 0) std::rethrow_exception(error_[first]);
}

}  // namespace sb::rl
