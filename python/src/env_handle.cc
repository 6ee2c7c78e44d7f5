#include "env_handle.h"

#include <random>

#include "common/error.h"
#include "tasks/registry.h"

namespace sb::py {

tasks::TaskOptions ToTaskOptions(const MakeOptions& options) {
  tasks::TaskOptions o;
  if (options.reward == "dense")
    o.dense_reward = true;
  else if (options.reward != "sparse")
    throw InputError("reward: value '" + options.reward + "': expected 'sparse' or 'dense'");
  for (const auto& [key, value] : options.config)
    o.overrides.push_back(env::ConfigOverride{key, value, "config", 0});
  o.randomize = options.randomize;
  return o;
}

namespace {

uint64_t EntropySeed() {
  std::random_device device;
  return (static_cast<uint64_t>(device()) << 32) ^ device();
}

}  // namespace

EnvHandle::EnvHandle(const std::string& task, const MakeOptions& options)
    : env_(tasks::MakeTask(task, ToTaskOptions(options))),
      spec_(env_->spec()),
      seeds_(EntropySeed()) {
  simulated_ = dynamic_cast<tasks::SimulatedTask*>(env_.get());
  complex_ = dynamic_cast<env::ComplexEnv*>(env_.get());
  if (simulated_ != nullptr) term_names_ = simulated_->RewardTermNames();
}

void EnvHandle::CheckOpen(const char* what) const {
  if (closed())
    throw InputError(std::string(what) + ": the env of task '" + spec_.task +
                     "' is closed (make a new one)");
}

const Eigen::VectorXd& EnvHandle::Reset(std::optional<uint64_t> seed) {
  CheckOpen("reset");
  if (seed) {
    seeds_.Seed(MixSeed(*seed, kSeedStream));
    episode_seed_ = *seed;
  } else {
    episode_seed_ = seeds_.NextU64();
  }
  obs_ = env_->Reset(episode_seed_);
  started_ = true;
  over_ = false;
  return obs_;
}

const env::StepResult& EnvHandle::Step(const Eigen::VectorXd& action) {
  CheckOpen("step");
  if (!started_) throw InputError("step: call reset() before the first step");
  if (over_)
    throw InputError("step: the episode has ended (terminated or truncated); call reset()");
  last_ = env_->Step(action);
  over_ = last_.terminated || last_.truncated;
  if (term_names_.empty())  // tasks without a SimulatedTask view: names from the first step
    for (const auto& term : last_.info.reward_terms) term_names_.push_back(term.first);
  return last_;
}

void EnvHandle::Close() {
  env_.reset();
  simulated_ = nullptr;
  complex_ = nullptr;
}

tasks::SimulatedTask& EnvHandle::simulated() {
  CheckOpen("physics access");
  if (simulated_ == nullptr)
    throw InputError("task '" + spec_.task + "' has no simulation view (physics access)");
  return *simulated_;
}

env::ComplexEnv& EnvHandle::complex() {
  CheckOpen("meta-policy");
  if (complex_ == nullptr)
    throw InputError("task '" + spec_.task +
                     "' is a primitive: it has no meta-policy or completion tests");
  return *complex_;
}

}  // namespace sb::py
