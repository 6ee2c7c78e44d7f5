#include "tasks/walker_obstacles.h"

#include <iterator>
#include <string>
#include <utility>

#include "tasks/walker_common.h"

namespace sb::tasks {

bool ObstacleTrack::Update(double x_agent) {
  if (stage_ >= num_real_) return false;
  const Obstacle& o = obstacles_[stage_];
  const double margin =
      o.kind == ObstacleKind::kCurb ? rules_.curb_pass_margin : rules_.ceiling_pass_margin;
  if (x_agent > o.x + o.half_size + margin) {
    ++stage_;
    return true;
  }
  return false;
}

Eigen::Vector2d ObstacleTrack::Observe(double x_agent) const {
  const Obstacle& o = obstacles_.at(stage_);
  const Eigen::Vector2d none(kNoObstacle0, o.kind == ObstacleKind::kCurb ? kNoCurb1 : kNoCeiling1);
  if (stage_ >= num_real_) return none;
  const double start = o.x - o.half_size - x_agent;
  const double end = o.x + o.half_size - x_agent;
  const bool near =
      rules_.detect_inclusive ? !(start > rules_.detect_dist) : start < rules_.detect_dist;
  return near ? Eigen::Vector2d(start, end) : none;
}

void AddCurbCrossingBonus(double curb_x, double half, double foot_x_before, double foot_x_after,
                          double x_before, double x_after, double y_vel, double pass_weight,
                          double jump_weight, double* pass, double* jump) {
  const double xs[3] = {curb_x - half, curb_x, curb_x + half};
  for (int k = 1; k <= 3; ++k) {
    const double x = xs[k - 1];
    if (foot_x_before <= x && x < foot_x_after) *pass += pass_weight * k / 3.0;
    if (x_before <= x && x < x_after) *jump += jump_weight * y_vel;
  }
}

void PassLog::Reset() {
  passed_.fill(false);
  count_ = 0;
  interval_steps_ = 0;
  interval_start_x_ = 0.0;
}

PassLog::Pass PassLog::Record(int stage_before, int stage_after, int num_real, double x_after,
                              double dt, double min_interval_speed, int max_success) {
  Pass p;
  if (!(stage_before < stage_after && stage_before < num_real && !passed_.at(stage_before)))
    return p;
  // why: mean speed over the interval (the reference divides by dt; docs/tasks.md)
  const double mean_speed = (x_after - interval_start_x_) / (interval_steps_ * dt);
  p.terminates = mean_speed < min_interval_speed;
  interval_start_x_ = x_after;
  interval_steps_ = 0;
  passed_[stage_before] = true;
  p.passed = true;
  if (++count_ >= max_success) p.terminates = true;
  return p;
}

env::RewardTerms ObstacleDenseTerms(const ObstacleDenseWeights& w, double action_sq_norm, double v,
                                    double nz, double foot_vel, double height, double pass,
                                    double collision, double jump) {
  // why: this runs every env step; copying the named terms from one table costs a fraction of
  // building nine strings from literals (through an initializer list, which copies them again).
  static const env::RewardTerms kNamed = [] {
    env::RewardTerms t;
    for (std::string& name : ObstacleDenseTermNames()) t.emplace_back(std::move(name), 0.0);
    return t;
  }();
  env::RewardTerms terms = kNamed;
  const double values[] = {w.alive,
                           -w.ctrl * action_sq_norm,
                           w.x_vel * VClip(v, w.x_vel_limit),
                           w.angle * nz,
                           height,
                           pass,
                           collision,
                           -w.foot * foot_vel,
                           jump};
  static_assert(std::size(values) == 9, "one value per ObstacleDenseTermNames() entry");
  for (size_t i = 0; i < terms.size(); ++i) terms[i].second = values[i];
  return terms;
}

}  // namespace sb::tasks
