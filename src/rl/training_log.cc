#include "rl/training_log.h"

#include <cstdio>

namespace sb::rl {

std::string CsvHeader() {
  return "iteration,env_steps,wall_s,steps_per_s,mean_return,mean_length,success_rate,kl,entropy,"
         "value_loss,policy_loss,clipfrac,explained_variance,episodes,mean_successes,lrmult,"
         "physics_diverged,step_accepted";
}

std::string CsvLine(const IterationStats& s) {
  char buf[512];
  std::snprintf(buf, sizeof(buf),
                "%d,%lld,%.3f,%.1f,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%d,%.6g,%.6g,%d,%d",
                s.iteration, static_cast<long long>(s.env_steps), s.wall_s, s.steps_per_s,
                s.mean_return, s.mean_length, s.success_rate, s.update.kl, s.update.entropy,
                s.update.value_loss, s.update.policy_loss, s.update.clipfrac,
                s.update.explained_variance, s.episodes, s.mean_successes, s.lrmult,
                s.physics_diverged, s.update.step_accepted ? 1 : 0);
  return buf;
}

}  // namespace sb::rl
