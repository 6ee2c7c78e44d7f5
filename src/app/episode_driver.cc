#include "app/episode_driver.h"

#include "common/error.h"
#include "tasks/task.h"

namespace sb::app {

PrimitiveSequencer::PrimitiveSequencer(env::ComplexEnv* env) : env_(env) {
  SB_CHECK(env_ != nullptr, "PrimitiveSequencer needs a complex env");
}

int PrimitiveSequencer::Choose(const Eigen::VectorXd& obs) {
  previous_ = current_;
  const int next = env_->NextPrimitive(obs, previous_);
  // the reference keeps the previous primitive when get_next_primitive returns None
  if (next >= 0) current_ = next;
  const int count = static_cast<int>(env_->spec().primitives.size());
  SB_CHECK(current_ >= 0 && current_ < count, env_->spec().task << ": NextPrimitive gave "
                                                                << current_ << " at the start, or "
                                                                << "outside [0, " << count << ")");
  return current_;
}

void PrimitiveSequencer::Begin(const Eigen::VectorXd& obs) {
  SB_CHECK(current_ >= 0, "PrimitiveSequencer::Begin before Choose");
  env_->PrimitiveDone(current_, obs, /*init=*/true);
}

bool PrimitiveSequencer::Completed(const Eigen::VectorXd& obs, bool done, bool success) {
  SB_CHECK(current_ >= 0, "PrimitiveSequencer::Completed before Choose");
  // is_terminate first, as the reference evaluates it on every step
  const bool terminated = env_->PrimitiveDone(current_, obs, /*init=*/false);
  return terminated || (done && success);
}

FixedPolicy ParseFixedPolicy(const std::string& name) {
  if (name == "zero") return FixedPolicy::kZero;
  if (name == "random") return FixedPolicy::kRandom;
  throw InputError("--policy: value '" + name + "': expected 'zero' or 'random'");
}

const char* FixedPolicyName(FixedPolicy policy) {
  return policy == FixedPolicy::kZero ? "zero" : "random";
}

SingleEnvDriver::SingleEnvDriver(const env::Env* env) : env_(env) {
  SB_CHECK(env_ != nullptr, "an episode driver needs an env");
  const auto* task = dynamic_cast<const tasks::SimulatedTask*>(env_);
  if (task == nullptr)
    throw InputError("task '" + env_->spec().task + "': not built on a physics simulation");
  simulation_ = &task->simulation();
}

FixedPolicyDriver::FixedPolicyDriver(std::unique_ptr<env::Env> env, FixedPolicy policy)
    : SingleEnvDriver(env.get()), env_(std::move(env)), policy_(policy) {
  complex_ = dynamic_cast<env::ComplexEnv*>(env_.get());
  if (complex_ != nullptr) {
    SB_CHECK(!env_->spec().primitives.empty(),
             env_->spec().task << ": complex task without primitives");
    sequencer_.emplace(complex_);
  }
  action_ = Eigen::VectorXd::Zero(env_->spec().act_dim);
}

void FixedPolicyDriver::Annotate() {
  annotation_ = StepAnnotation{};
  annotation_.controller =
      sequencer_ ? spec().primitives[sequencer_->current()] : env_->spec().task;
}

void FixedPolicyDriver::Reset(uint64_t seed) {
  rng_.Seed(MixSeed(seed, 0x5eed));
  action_.setZero();
  const Eigen::VectorXd obs = env_->Reset(seed);
  if (sequencer_) {
    sequencer_->StartEpisode();
    sequencer_->Choose(obs);
    sequencer_->Begin(obs);  // the first primitive of an episode never has a transition
  }
  Annotate();
}

env::StepResult FixedPolicyDriver::Step() {
  const env::EnvSpec& s = spec();
  if (policy_ == FixedPolicy::kRandom)
    for (int i = 0; i < s.act_dim; ++i) action_[i] = rng_.Uniform(s.act_low, s.act_high);
  env::StepResult r = env_->Step(action_);
  const bool done = r.terminated || r.truncated;
  if (sequencer_ && sequencer_->Completed(r.obs, done, r.info.success) && !done) {
    // the next meta-step starts from this observation (with no transition phase here)
    sequencer_->Choose(r.obs);
    sequencer_->Begin(r.obs);
    Annotate();
  }
  return r;
}

}  // namespace sb::app
