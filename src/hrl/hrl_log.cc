#include "hrl/hrl_log.h"

#include <cstdio>
#include <sstream>

namespace sb::hrl {

namespace {

const char* kRunColumns[] = {"iteration",   "env_steps",        "wall_s",        "steps_per_s",
                             "episodes",    "mean_successes",   "std_successes", "mean_return",
                             "mean_length", "physics_diverged", "lrmult"};
const char* kPrimitiveColumns[] = {"transitions",       "transition_success_rate",
                                   "transition_length", "proximity_reward",
                                   "predictor_loss",    "p_success",
                                   "p_failure",         "success_buffer",
                                   "failure_buffer",    "initiation_set",
                                   "ppo_rows",          "ppo_steps",
                                   "policy_loss",       "value_loss",
                                   "entropy",           "clipfrac"};

std::string Num(double x) {
  char buf[40];
  std::snprintf(buf, sizeof(buf), "%.6g", x);
  return buf;
}

}  // namespace

std::string HrlCsvHeader(const std::vector<std::string>& primitive_names) {
  std::ostringstream out;
  bool first = true;
  for (const char* c : kRunColumns) {
    out << (first ? "" : ",") << c;
    first = false;
  }
  for (const std::string& p : primitive_names)
    for (const char* c : kPrimitiveColumns) out << "," << p << "/" << c;
  return out.str();
}

std::string HrlCsvLine(const HrlIterationStats& s) {
  std::ostringstream out;
  out << s.iteration << "," << s.env_steps << "," << Num(s.wall_s) << "," << Num(s.steps_per_s)
      << "," << s.episodes << "," << Num(s.mean_successes) << "," << Num(s.std_successes) << ","
      << Num(s.mean_return) << "," << Num(s.mean_length) << "," << s.physics_diverged << ","
      << Num(s.lrmult);
  for (const PrimitiveIterationStats& p : s.primitives)
    out << "," << p.transitions << "," << Num(p.success_rate) << "," << Num(p.mean_length) << ","
        << Num(p.mean_reward) << "," << Num(p.predictor_loss) << "," << Num(p.mean_p_success) << ","
        << Num(p.mean_p_failure) << "," << p.success_buffer << "," << p.failure_buffer << ","
        << p.initiation_set << "," << p.update.rows << "," << p.update.adam_steps << ","
        << Num(p.update.policy_loss) << "," << Num(p.update.value_loss) << ","
        << Num(p.update.entropy) << "," << Num(p.update.clipfrac);
  return out.str();
}

std::string HrlSummaryLine(const HrlIterationStats& s) {
  std::ostringstream out;
  out << "it " << s.iteration << "  steps " << s.env_steps << "  episodes " << s.episodes
      << "  success " << Num(s.mean_successes) << " +- " << Num(s.std_successes) << "  ("
      << Num(s.steps_per_s) << " steps/s)";
  for (const PrimitiveIterationStats& p : s.primitives)
    out << "\n    " << p.name << ": " << p.transitions << " transitions, success "
        << Num(p.success_rate) << ", length " << Num(p.mean_length) << ", reward "
        << Num(p.mean_reward) << ", loss " << Num(p.predictor_loss) << ", P(S) "
        << Num(p.mean_p_success) << ", P(F) " << Num(p.mean_p_failure) << ", buffers "
        << p.success_buffer << "/" << p.failure_buffer << "/" << p.initiation_set;
  return out.str();
}

}  // namespace sb::hrl
