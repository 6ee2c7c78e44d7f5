#pragma once
// The fields that every Walker task's Config has (tasks.md 4): the weights of the upright-running
// reward, the random pushes and the reset; and the groups that some share (the primitives'
// pre-steps, the curb tasks' fields). A task's Config derives from WalkerConfigBase (or a group
// built on it), sets its own defaults where the reference's differ from these, and visits these
// fields where its Visit list has them, through the helpers below (one description each).

namespace sb::tasks {

struct WalkerConfigBase {
  double x_vel_reward = 2.0;      // weight of the speed term (per m/s)
  double alive_reward = 1.0;      // per step
  double angle_reward = 0.1;      // weight of cos(pitch)
  double foot_reward = 0.01;      // weight of the ankle angular speed penalty (per rad/s)
  double ctrl_reward = 1e-3;      // weight of -sum(a^2)
  double apply_force = 100.0;     // N and N*m, bound of each random wrench component
  double prob_apply_force = 0.2;  // per step
  double init_randomness = 0.01;  // U(+-r) on qpos and qvel at reset
  double min_height = 0.8;        // m, terminated below
  int max_episode_steps = 1000;

  // The complex tasks' default: no random pushes (p = 0).
  void NoPushes() {
    apply_force = 0.0;
    prob_apply_force = 0.0;
  }

  // x_vel_reward, alive_reward, angle_reward, foot_reward (every list starts with them).
  template <class V>
  void VisitRunning(V& v, const char* x_vel_what = "weight of vclip(v), per m/s") {
    v("x_vel_reward", x_vel_reward, x_vel_what);
    v("alive_reward", alive_reward, "reward per step");
    v("angle_reward", angle_reward, "weight of cos(pitch)");
    v("foot_reward", foot_reward, "weight of -(|ankle rates|), per rad/s");
  }
  template <class V>
  void VisitCtrl(V& v) {
    v("ctrl_reward", ctrl_reward, "weight of -sum(a^2) on the raw action");
  }
  template <class V>
  void VisitPushes(V& v, const char* what = "probability of a random wrench per step") {
    v("apply_force", apply_force, "N | N*m, bound of each random wrench component");
    v("prob_apply_force", prob_apply_force, what);
  }
  // init_randomness, min_height, max_episode_steps (every list ends with them).
  template <class V>
  void VisitReset(V& v, const char* min_height_what = "m, terminated when the torso is below") {
    v("init_randomness", init_randomness, "U(+-r) noise on qpos and qvel at reset");
    v("min_height", min_height, min_height_what);
    v("max_episode_steps", max_episode_steps, "episode limit (truncated)");
  }
};

// The primitive tasks' (forward, backward, balance, jump, crawl): random-action pre-steps at
// reset, listed between the pushes and the reset fields.
struct WalkerPrimitiveConfig : WalkerConfigBase {
  int random_steps = 5;  // random-action steps at reset

  template <class V>
  void VisitPushesAndReset(V& v,
                           const char* push_what = "probability of a random wrench per step") {
    VisitPushes(v, push_what);
    v("random_steps", random_steps, "random-action steps at reset");
    VisitReset(v);
  }
};

// What the curb tasks share (walker-jump, and walker-hurdle and walker-obstacle-course through
// WalkerObstacleLineConfig): the leap's reward terms, the speed clips, the curb and its pass
// rule, with the references' defaults.
struct WalkerCurbFields {
  double height_reward = 2.0;            // weight of -|1.1 - delta_h| (per m)
  double jump_reward = 100.0;            // per m/s of vertical torso speed at a torso crossing
  double pass_reward = 200.0;            // per obstacle passed; k/3 of it per curb foot crossing
  double collision_penalty = 10.0;       // on an obstacle contact
  double x_vel_limit = 3.0;              // m/s, peak of vclip
  double y_vel_limit = 2.0;              // m/s, clip of the vertical torso speed
  double curb_height = 0.2;              // m, curb half height
  double success_dist_after_curb = 1.5;  // m past a curb's back face to pass it
  bool done_when_collide = true;         // an obstacle contact terminates

  // height_reward, jump_reward, pass_reward.
  template <class V>
  void VisitLeapRewards(V& v, const char* pass_what,
                        const char* height_what = "weight of -|1.1 - delta_h|, per m") {
    v("height_reward", height_reward, height_what);
    v("jump_reward", jump_reward, "per m/s of vertical torso speed at each torso crossing");
    v("pass_reward", pass_reward, pass_what);
  }
  // x_vel_limit, y_vel_limit.
  template <class V>
  void VisitSpeedClips(V& v) {
    v("x_vel_limit", x_vel_limit, "m/s, peak of vclip");
    v("y_vel_limit", y_vel_limit, "m/s, clip of the vertical torso speed");
  }
};

// What Walker2dHurdle and Walker2dObstacleCourse (tasks.md 4.7, 4.8) share: the fields their
// ObstacleLineTask reads (tasks/walker_obstacle_line.h), with the defaults of both references.
// Each task's Visit lists them where its reference's list has them.
struct WalkerObstacleLineConfig : WalkerConfigBase, WalkerCurbFields {
  double min_interval_speed = 2.0;  // m/s mean speed between passes; slower ends (0 disables)
  int max_success = 5;              // passes that end the episode

  WalkerObstacleLineConfig() {
    NoPushes();
    max_episode_steps = 5000;
  }

  // The head of both lists: the running terms, the leap's terms (`pass_what`, `height_what`), the
  // collision penalty (`collision_what`), ctrl and the speed clips.
  template <class V>
  void VisitLineRewards(V& v, const char* pass_what, const char* collision_what,
                        const char* height_what = "weight of -|1.1 - delta_h|, per m") {
    VisitRunning(v);
    VisitLeapRewards(v, pass_what, height_what);
    v("collision_penalty", collision_penalty, collision_what);
    VisitCtrl(v);
    VisitSpeedClips(v);
  }
  // The tail of both lists: the collision rule (`collide_what`), the passes that end the episode
  // (`max_success_what`), the pushes and the reset fields.
  template <class V>
  void VisitLineEnd(V& v, const char* collide_what, const char* max_success_what,
                    const char* min_height_what = "m, terminated when the torso is below") {
    v("done_when_collide", done_when_collide, collide_what);
    v("max_success", max_success, max_success_what);
    VisitPushes(v);
    VisitReset(v, min_height_what);
  }
};

}  // namespace sb::tasks
