#pragma once
// A small fixed pool of threads for the data-parallel parts of an update (rl/trainer.h owns
// one of W threads). Work is split into tasks whose number and contents the caller derives from
// the configuration only (e.g. one task per worker segment of the batch); each task writes its
// own output slot, and the caller reduces the slots in task order afterwards. Which thread runs
// which task is fixed too (task i on thread i mod num_threads, the calling thread being thread
// 0), but the results do not depend on it: a pool of any size, or none, gives the same bits.
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <mutex>
#include <thread>
#include <type_traits>
#include <utility>
#include <vector>

namespace sb::rl {

class WorkerPool {
 public:
  // num_threads >= 1 counts the calling thread: num_threads - 1 helper threads are started.
  explicit WorkerPool(int num_threads);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  int num_threads() const { return static_cast<int>(threads_.size()) + 1; }

  // Runs task(i) for every i in [0, num_tasks) and returns when all have finished. If tasks
  // throw, the exception of the lowest task index is rethrown here. Not reentrant: call it
  // from one thread at a time. Allocates nothing.
  template <class F>
  void Run(int num_tasks, F&& task) {
    using Fn = std::remove_reference_t<F>;
    RunErased(
        num_tasks, [](void* ctx, int i) { (*static_cast<Fn*>(ctx))(i); },
        const_cast<void*>(static_cast<const void*>(&task)));
  }

 private:
  using Invoke = void (*)(void*, int);
  void RunErased(int num_tasks, Invoke invoke, void* ctx);
  // Runs tasks t, t + num_threads(), ... of the current job; records the first failure.
  void RunShare(int thread);
  void Loop(int thread);
  // Returns the generation of the next job after `seen` (or any value once stop_ is set).
  uint64_t WaitForJob(uint64_t seen);

  std::vector<std::thread> threads_;
  // why spin first: an update hands the pool one job per minibatch (over a thousand per PPO
  // iteration) with a few microseconds between them; waking a helper through the kernel costs
  // tens of microseconds on a busy virtual machine, so helpers and the caller poll an atomic
  // for a short while (kSpin) before they block on the condition variables
  std::mutex mu_;
  std::condition_variable start_cv_, done_cv_;
  std::atomic<uint64_t> generation_{0};  // job counter; bumped under mu_ to publish a job
  std::atomic<int> pending_{0};          // helpers still running the current job
  std::atomic<bool> stop_{false};
  // polling only pays when every thread has a core: with more threads than cores a polling
  // thread takes the core from one that has work
  bool spin_ = true;
  int sleeping_helpers_ = 0;     // blocked in start_cv_ (guarded by mu_)
  bool caller_waiting_ = false;  // blocked in done_cv_ (guarded by mu_)
  // the current job (written before generation_ is bumped, read after)
  Invoke invoke_ = nullptr;
  void* ctx_ = nullptr;
  int num_tasks_ = 0;
  std::vector<std::exception_ptr> error_;  // per thread: its first failure
  std::vector<int> error_task_;            // and that task's index
};

// task(i) for i in [0, n): on pool when it has more than one thread, else in order here.
template <class F>
void ParallelFor(WorkerPool* pool, int n, F&& task) {
  if (pool != nullptr && pool->num_threads() > 1 && n > 1) {
    pool->Run(n, task);
    return;
  }
  for (int i = 0; i < n; ++i) task(i);
}

}  // namespace sb::rl
