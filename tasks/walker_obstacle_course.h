#pragma once
// Walker2dObstacleCourse-v1 (tasks.md 4.8): three curbs and two ceilings in random order, about
// 11 m apart; a complex task over walker-forward, walker-jump and walker-crawl.
#include "tasks/task_factory.h"
#include "tasks/walker_config.h"
#include "tasks/walker_obstacles.h"

namespace sb::tasks {

// The obstacles are three curbs and two ceilings in five slots (WalkerObstacleLineConfig has the
// rewards, the pass rule and the curb height; the height term applies near ceilings only).
struct WalkerObstacleCourseConfig : WalkerObstacleLineConfig {
  double first_slot_x = 8.0;             // m, nominal centre of slot 1
  double slot_spacing = 11.0;            // m between nominal slot centres (8, 19, 30, 41, 52)
  double obs_randomness = 0.5;           // m, U(+-) on each slot centre
  double ceil_height = 1.0;              // m, ceiling centre height (underside 0.9 m)
  double ceil_size = 1.5;                // m, ceiling half length along x
  double ob_detect_dist = 3.0;           // m, detection range of the obstacle observation
  double ceiling_pass_margin = 0.15;     // m past a ceiling's far end to pass it
  double min_height_near_ceiling = 0.3;  // m, terminated below while near a ceiling

  template <class V>
  void Visit(V& v) {
    VisitLineRewards(v, "per obstacle passed; k/3 of it per curb foot crossing",
                     "on a curb or ceiling contact",
                     "weight of -|1.1 - delta_h| near ceilings, per m");
    v("first_slot_x", first_slot_x, "m, nominal centre of slot 1");
    v("slot_spacing", slot_spacing, "m between nominal slot centres");
    v("obs_randomness", obs_randomness, "m, U(+-) on each slot centre");
    v("curb_height", curb_height, "m, curb half height");
    v("ceil_height", ceil_height, "m, ceiling centre height");
    v("ceil_size", ceil_size, "m, ceiling half length");
    v("ob_detect_dist", ob_detect_dist, "m, detection range of the obstacle observation");
    v("success_dist_after_curb", success_dist_after_curb, "m past a curb's back face to pass");
    v("ceiling_pass_margin", ceiling_pass_margin, "m past a ceiling's far end to pass");
    v("min_interval_speed", min_interval_speed, "m/s, mean speed between passes (0 disables)");
    v("min_height_near_ceiling", min_height_near_ceiling, "m, fall height near ceilings");
    VisitLineEnd(v, "an obstacle contact terminates", "obstacles that end the episode",
                 "m, terminated when the torso is below (away from ceilings)");
  }
};

enum ObstacleCoursePrimitive { kCourseForward = 0, kCourseJump = 1, kCourseCrawl = 2 };

// The meta-policy rule: forward whenever the obstacle stage changed since the last call,
// otherwise jump for a curb and crawl for a ceiling.
int ObstacleCourseNextPrimitive(int stage, ObstacleKind current, int* last_stage);

// The five slot kinds from a permutation of the slots: the slots at permutation positions 3 and
// 4 become ceilings (tasks.md 4.8).
std::array<ObstacleKind, 5> ObstacleKindsFromPermutation(const std::array<int, 5>& permutation);

extern const ComplexFactory kWalkerObstacleCourseTask;

}  // namespace sb::tasks
