#pragma once
// Ranks as threads of one process behind an in-memory rl::Collective, for the tests of training
// over ranks without MPI (tests/dist, tests/hrl).
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "rl/collective.h"

namespace sb::testing {

// An all-gather among n threads.
class ThreadGroup {
 public:
  explicit ThreadGroup(int n) : slots_(n) {}
  int size() const { return static_cast<int>(slots_.size()); }
  std::vector<std::string> AllGather(int rank, const std::string& mine) {
    std::unique_lock<std::mutex> lock(mutex_);
    const uint64_t round = round_;
    slots_[rank] = mine;
    if (++arrived_ == size()) {
      result_ = slots_;
      arrived_ = 0;
      ++round_;
      done_.notify_all();
      return result_;
    }
    done_.wait(lock, [&] { return round_ != round; });
    return result_;  // not overwritten before every thread has arrived again
  }

 private:
  std::mutex mutex_;
  std::condition_variable done_;
  std::vector<std::string> slots_, result_;
  int arrived_ = 0;
  uint64_t round_ = 0;
};

class ThreadRank final : public rl::Collective {
 public:
  ThreadRank(ThreadGroup* group, int rank) : group_(group), rank_(rank) {}
  int rank() const override { return rank_; }
  int size() const override { return group_->size(); }
  std::vector<std::string> AllGather(const std::string& mine) override {
    return group_->AllGather(rank_, mine);
  }

 private:
  ThreadGroup* group_;
  int rank_;
};

// Runs body(comm) on each of n thread ranks of one new group and waits for them all.
inline void OnThreadRanks(int n, const std::function<void(ThreadRank&)>& body) {
  ThreadGroup group(n);
  std::vector<std::thread> ranks;
  for (int r = 0; r < n; ++r)
    ranks.emplace_back([&, r] {
      ThreadRank comm(&group, r);
      body(comm);
    });
  for (auto& t : ranks) t.join();
}

}  // namespace sb::testing
