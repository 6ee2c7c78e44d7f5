#pragma once
// The obstacle line of Hurdle and ObstacleCourse (tasks.md 4.7, 4.8): obstacles in x order plus
// a sentinel, a persistent stage that advances by at most one per Update, and the 2-number
// obstacle observation (start - x_agent, end - x_agent) or a "nothing ahead" constant.
#include <array>
#include <vector>

#include <Eigen/Core>

#include "env/reward_terms.h"
#include "physics/simulation.h"

namespace sb::tasks {

enum class ObstacleKind { kCurb, kCeiling };

struct Obstacle {
  double x = 0.0;          // centre (m)
  double half_size = 0.1;  // half extent along x (m): curb 0.1, ceiling 1.5
  ObstacleKind kind = ObstacleKind::kCurb;
  physics::BodyId body = -1;  // -1 for the sentinel
};

struct ObstacleTrackRules {
  double detect_dist = 4.0;           // m: Hurdle 4.0, ObstacleCourse 3.0
  bool detect_inclusive = true;       // Hurdle: relative when start - x <= d; Course: < d
  double curb_pass_margin = 1.5;      // m past the curb's back face (success_dist_after_curb)
  double ceiling_pass_margin = 0.15;  // m past the ceiling's far end
};

class ObstacleTrack {
 public:
  ObstacleTrack() = default;
  // `obstacles` in x order; a sentinel is appended by the caller (it is never passed).
  ObstacleTrack(std::vector<Obstacle> obstacles, int num_real, const ObstacleTrackRules& rules)
      : obstacles_(std::move(obstacles)), num_real_(num_real), rules_(rules) {}

  // Advances the stage by one if the agent is past the current obstacle; true if it did.
  bool Update(double x_agent);
  Eigen::Vector2d Observe(double x_agent) const;
  int stage() const { return stage_; }
  int num_real() const { return num_real_; }
  const Obstacle& current() const { return obstacles_.at(stage_); }
  const std::vector<Obstacle>& obstacles() const { return obstacles_; }
  void ResetStage() { stage_ = 0; }

 private:
  std::vector<Obstacle> obstacles_;
  int num_real_ = 0;
  ObstacleTrackRules rules_;
  int stage_ = 0;
};

// The foot- and torso-crossing bonuses of tasks.md 4.4 step 8 for one curb at `curb_x` with
// half thickness `half`: for the faces and centre x_k (k = 1, 2, 3), a foot crossing
// (foot_x_before <= x_k < foot_x_after) adds pass_weight * k / 3 to *pass, and a torso-root
// crossing (x_before <= x_k < x_after) adds jump_weight * y_vel to *jump.
void AddCurbCrossingBonus(double curb_x, double half, double foot_x_before, double foot_x_after,
                          double x_before, double x_after, double y_vel, double pass_weight,
                          double jump_weight, double* pass, double* jump);

// The pass bookkeeping of Hurdle and ObstacleCourse: an obstacle counts once, when the stage
// advances past it; a pass whose mean speed since the previous pass (or the reset) is below the
// task's minimum ends the episode but still counts.
class PassLog {
 public:
  static constexpr int kMaxObstacles = 5;
  struct Pass {
    bool passed = false;      // this step passed an obstacle (a subgoal success)
    bool terminates = false;  // too slow, or the max_success-th pass
  };
  void Reset();
  void Tick() { ++interval_steps_; }  // once per env step, before Record
  Pass Record(int stage_before, int stage_after, int num_real, double x_after, double dt,
              double min_interval_speed, int max_success);
  int count() const { return count_; }

 private:
  std::array<bool, kMaxObstacles> passed_{};
  int count_ = 0;
  int interval_steps_ = 0;         // env steps since the last pass (or reset)
  double interval_start_x_ = 0.0;  // m, rootx at the last pass (or 0)
};

// The dense reward of Hurdle and ObstacleCourse in RewardTermNames() order (the reference's nine
// terms); `height` is passed in because ObstacleCourse pays it only near a ceiling.
inline std::vector<std::string> ObstacleDenseTermNames() {
  return {"alive", "ctrl", "x_vel", "angle", "height", "pass", "collision", "foot", "jump"};
}
struct ObstacleDenseWeights {
  double alive, ctrl, x_vel, x_vel_limit, angle, foot;
};
template <class Config>
ObstacleDenseWeights ObstacleWeightsOf(const Config& c) {
  return {c.alive_reward, c.ctrl_reward,  c.x_vel_reward,
          c.x_vel_limit,  c.angle_reward, c.foot_reward};
}
env::RewardTerms ObstacleDenseTerms(const ObstacleDenseWeights& w, double action_sq_norm, double v,
                                    double nz, double foot_vel, double height, double pass,
                                    double collision, double jump);

}  // namespace sb::tasks
