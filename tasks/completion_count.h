#pragma once
// The count that the hold and balance completion tests share: steps that meet the test, counted
// from the primitive's start, with a latch for the run that can no longer complete.

namespace sb::tasks {

class CompletionCount {
 public:
  explicit CompletionCount(int length) : length_(length) {}

  void Restart() {
    count_ = 0;
    ok_ = true;
  }
  void Count() { ++count_; }
  void Fail() { ok_ = false; }
  // `length` counted steps and no failure since Restart.
  bool Done() const { return ok_ && count_ >= length_; }
  int count() const { return count_; }

 private:
  int length_;
  int count_ = 0;
  bool ok_ = true;
};

}  // namespace sb::tasks
