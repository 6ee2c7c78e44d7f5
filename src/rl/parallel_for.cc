#include "rl/parallel_for.h"

#include "common/error.h"

namespace sb::rl {

WorkerPool::WorkerPool(int num_threads) {
  SB_CHECK(num_threads >= 1, "a worker pool needs at least one thread, got " << num_threads);
  error_.resize(num_threads);
  error_task_.assign(num_threads, -1);
  threads_.reserve(num_threads - 1);
  for (int t = 1; t < num_threads; ++t) threads_.emplace_back([this, t] { Loop(t); });
}

WorkerPool::~WorkerPool() {
  {
    std::lock_guard<std::mutex> lock(mu_);
    stop_ = true;
  }
  start_cv_.notify_all();
  for (std::thread& t : threads_) t.join();
}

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

void WorkerPool::Loop(int thread) {
  uint64_t seen = 0;
  for (;;) {
    {
      std::unique_lock<std::mutex> lock(mu_);
      start_cv_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
    }
    RunShare(thread);
    bool last;
    {
      std::lock_guard<std::mutex> lock(mu_);
      last = --pending_ == 0;
    }
    if (last) done_cv_.notify_one();
  }
}

void WorkerPool::RunErased(int num_tasks, Invoke invoke, void* ctx) {
  {
    std::lock_guard<std::mutex> lock(mu_);
    invoke_ = invoke;
    ctx_ = ctx;
    num_tasks_ = num_tasks;
    pending_ = static_cast<int>(threads_.size());
    for (size_t t = 0; t < error_.size(); ++t) {
      error_[t] = nullptr;
      error_task_[t] = -1;
    }
    ++generation_;
  }
  start_cv_.notify_all();
  RunShare(0);
  {
    std::unique_lock<std::mutex> lock(mu_);
    done_cv_.wait(lock, [&] { return pending_ == 0; });
  }
  int first = -1;
  for (size_t t = 0; t < error_.size(); ++t)
    if (error_task_[t] >= 0 && (first < 0 || error_task_[t] < error_task_[first]))
      first = static_cast<int>(t);
  if (first >= 0) std::rethrow_exception(error_[first]);
}

}  // namespace sb::rl
