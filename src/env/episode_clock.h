#pragma once
// The episode limit (Gymnasium's TimeLimit), kept apart from termination: reaching the limit
// gives `truncated`, never `terminated`, so learners bootstrap from the last observation.
#include "common/error.h"

namespace sb::env {

class EpisodeClock {
 public:
  explicit EpisodeClock(int max_steps) : max_steps_(max_steps) {
    SB_CHECK(max_steps > 0, "max_steps = " << max_steps);
  }
  void Reset() {
    steps_ = 0;
    over_ = false;
  }
  // Counts one step; returns true (truncated) when the limit is reached.
  bool Tick() {
    SB_CHECK(!over_, "Step after the episode ended; call Reset");
    ++steps_;
    return steps_ >= max_steps_;
  }
  // Marks the episode as finished (terminated or truncated); further Ticks are errors.
  void End() { over_ = true; }
  bool over() const { return over_; }
  int steps() const { return steps_; }
  int max_steps() const { return max_steps_; }

 private:
  int max_steps_;
  int steps_ = 0;
  bool over_ = false;
};

}  // namespace sb::env
