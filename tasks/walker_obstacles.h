#pragma once
// The obstacle line of Hurdle and ObstacleCourse (tasks.md 4.7, 4.8): obstacles in x order plus
// a sentinel, a persistent stage that advances by at most one per Update, and the 2-number
// obstacle observation (start - x_agent, end - x_agent) or a "nothing ahead" constant.
#include <vector>

#include <Eigen/Core>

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

}  // namespace sb::tasks
