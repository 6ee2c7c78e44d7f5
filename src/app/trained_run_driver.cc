#include "app/trained_run_driver.h"

#include <cmath>
#include <filesystem>

#include "common/error.h"
#include "hrl/hrl_method.h"
#include "hrl/skill_library.h"
#include "rl/trainer.h"
#include "tasks/registry.h"
#include "tasks/task.h"
#include "tasks/task_options.h"

namespace sb::app {
namespace {

namespace fs = std::filesystem;

std::string RunConfigPath(const std::string& run) { return run + "/" + hrl::kRunConfigFile; }

// --task must agree with the run's task.
void CheckTask(const TrainedRunArgs& args, const std::string& run_task) {
  if (!args.task.empty() && args.task != run_task)
    throw InputError("--task: value '" + args.task + "': the run " + args.run + " is of task '" +
                     run_task + "' (" + RunConfigPath(args.run) +
                     "); leave --task out to render the run's task");
}

void CheckMethod(const TrainedRunArgs& args, const std::string& run_method,
                 const std::string& kind) {
  if (!args.method.empty() && args.method != run_method)
    throw InputError("--method: value '" + args.method + "': the run " + args.run +
                     " was trained with method '" + run_method + "' (" + RunConfigPath(args.run) +
                     ", kind " + kind + "); leave --method out or pass --method " + run_method);
}

std::string Sampling(bool sampled, const char* what) {
  return std::string(sampled ? "sampled " : "mean ") + what;
}

}  // namespace

tasks::TaskOptions SkillRunOptions(const hrl::RunConfig& config, bool no_noise) {
  tasks::TaskOptions options = tasks::MakeTaskOptions(config.reward, {}, no_noise);
  options.overrides = config.task_overrides;
  return options;
}

PolicyDriver::PolicyDriver(std::unique_ptr<env::Env> env,
                           std::shared_ptr<const rl::ActorCritic> policy, bool deterministic,
                           std::string controller, std::string description)
    : SingleEnvDriver(env.get()),
      env_(std::move(env)),
      policy_(std::move(policy)),
      deterministic_(deterministic),
      description_(std::move(description)) {
  SB_CHECK(policy_ != nullptr, "PolicyDriver needs a policy");
  SB_CHECK(policy_->obs_dim() == env_->spec().obs_dim && policy_->act_dim() == env_->spec().act_dim,
           "policy of shape " << policy_->obs_dim() << " -> " << policy_->act_dim() << " for "
                              << env_->spec().task);
  action_ = Eigen::VectorXd::Zero(env_->spec().act_dim);
  annotation_.controller = std::move(controller);
}

void PolicyDriver::Reset(uint64_t seed) {
  rng_.Seed(MixSeed(seed, kActionStream));
  obs_ = env_->Reset(seed);
}

env::StepResult PolicyDriver::Step() {
  policy_->Act(obs_, deterministic_, &rng_, &ws_, action_);
  env::StepResult r = env_->Step(action_);
  obs_ = r.obs;
  return r;
}

CompositeDriver::CompositeDriver(hrl::CompositeWorkerParts parts, hrl::HrlModelSet models,
                                 const hrl::CompositeOptions& options, std::string description)
    : SingleEnvDriver(parts.env.get()),
      parts_(std::move(parts)),
      models_(std::move(models)),
      description_(std::move(description)) {
  std::vector<hrl::Primitive*> prims;
  for (auto& p : parts_.primitives) prims.push_back(p.get());
  controller_ = std::make_unique<hrl::CompositeController>(parts_.env.get(), prims,
                                                           models_.models(), options, &rng_);
}

void CompositeDriver::Annotate() {
  const hrl::CompositeAnnotation a = controller_->annotation();  // built on demand
  annotation_.controller = spec().primitives[a.primitive];
  annotation_.in_transition = a.in_transition;
  annotation_.proximity.reset();
  if (a.in_transition && std::isfinite(a.proximity)) annotation_.proximity = a.proximity;
}

void CompositeDriver::Reset(uint64_t seed) {
  rng_.Seed(MixSeed(seed, kActionStream));
  controller_->Reset(seed);
  Annotate();
}

env::StepResult CompositeDriver::Step() {
  env::StepResult r = controller_->Step();
  if (!controller_->done()) Annotate();  // after the last step: who acted last
  return r;
}

ResolvedRun ResolveTrainedRun(const TrainedRunArgs& args) {
  ResolvedRun out;
  if (args.run.empty()) {
    if (args.method != "no-tp")
      throw InputError("--method: value '" + args.method +
                       "': needs --run DIR, a trained run (only no-tp, which trains nothing, "
                       "runs without one: --method no-tp --skills DIR)");
    if (!args.checkpoint.empty())
      throw InputError("--checkpoint: value '" + args.checkpoint + "': needs --run DIR");
    if (args.task.empty())
      throw InputError("--task: missing (--method no-tp needs a complex task)");
    const tasks::TaskEntry& entry = tasks::FindTask(args.task);
    if (!entry.complex)
      throw InputError("--task: value '" + args.task +
                       "': a primitive; --method no-tp runs a complex task's primitives");
    return {"skills", args.task, "no-tp"};
  }
  if (!fs::is_directory(args.run))
    throw InputError("--run: value '" + args.run + "': not a directory");
  if (!args.checkpoint.empty() && !fs::exists(args.checkpoint))
    throw InputError("--checkpoint: value '" + args.checkpoint + "': no such file");
  out.kind = hrl::ReadRunKind(args.run);
  if (out.kind == hrl::kSkillKind) {
    if (!args.skills.empty())
      throw InputError("--skills: value '" + args.skills + "': " + RunConfigPath(args.run) +
                       " is a skill run, one policy (--skills is for hrl runs, or --method no-tp "
                       "without --run)");
    const hrl::RunConfig config = hrl::ReadRunConfig(args.run);
    out.task = config.task;
    out.method = config.trainer.algorithm;
  } else if (out.kind == kHrlKind) {
    const HrlRunConfig config = ReadHrlRunConfig(args.run);
    out.task = config.task;
    out.method = config.hrl.method;
  } else {
    throw InputError(RunConfigPath(args.run) + ": key 'kind': value '" + out.kind +
                     "': cannot render this kind of run (known: skill, hrl)");
  }
  CheckTask(args, out.task);
  CheckMethod(args, out.method, out.kind);
  tasks::FindTask(out.task);  // a run of a task this build does not have
  return out;
}

std::unique_ptr<EpisodeDriver> MakeTrainedRunDriver(const TrainedRunArgs& args) {
  const ResolvedRun run = ResolveTrainedRun(args);
  const std::string sampling = Sampling(
      args.sampled, run.kind == hrl::kSkillKind ? "actions" : "transitions, mean primitives");
  if (run.kind == hrl::kSkillKind) {
    const hrl::RunConfig config = hrl::ReadRunConfig(args.run);
    auto env = tasks::MakeTask(config.task, SkillRunOptions(config, args.no_noise));
    const std::string checkpoint =
        args.checkpoint.empty() ? args.run + "/" + hrl::kLatestCheckpointFile : args.checkpoint;
    auto policy =
        std::make_shared<const rl::ActorCritic>(rl::Trainer::LoadPolicy(checkpoint, env->spec()));
    const bool flat = tasks::FindTask(config.task).complex;
    return std::make_unique<PolicyDriver>(std::move(env), std::move(policy), !args.sampled,
                                          flat ? "flat " + config.trainer.algorithm : config.task,
                                          "skill run " + args.run + " (" +
                                              config.trainer.algorithm + ", " + checkpoint + "), " +
                                              sampling);
  }
  const tasks::TaskOptions options = tasks::MakeTaskOptions("sparse", {}, args.no_noise);
  if (run.kind == kHrlKind) {
    std::unique_ptr<HrlEpisodeRig> rig =
        LoadHrlEpisodeRig(args.run, args.checkpoint, 0, options, args.skills);
    rig->options.deterministic_transitions = !args.sampled;
    const std::string checkpoint =
        args.checkpoint.empty() ? args.run + "/" + hrl::kLatestCheckpointFile : args.checkpoint;
    return std::make_unique<CompositeDriver>(
        std::move(rig->parts), std::move(rig->models), rig->options,
        "method " + run.method + " from run " + args.run + " (" + checkpoint + "), " + sampling +
            (args.skills.empty() ? "" : ", primitives from " + args.skills));
  }
  // no-tp from a skills directory: the primitives back to back, no transition policy
  const env::EnvSpec spec = tasks::FindTask(run.task).spec(tasks::TaskOptions{});
  const std::string skills_dir =
      args.skills.empty() ? hrl::DefaultSkillsDir(spec.robot) : args.skills;
  const LoadedSkills skills = LoadSkillsFor(spec, skills_dir, false);
  hrl::HrlModelSet models;
  models.config.method = "no-tp";
  hrl::CompositeOptions composite = CompositeOptionsOf(models.config);
  return std::make_unique<CompositeDriver>(
      MakeHrlWorkerParts(run.task, skills, options), std::move(models), composite,
      "method no-tp (primitives back to back) from skills " + skills_dir);
}

}  // namespace sb::app
