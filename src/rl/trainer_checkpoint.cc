// Trainer checkpoints. Fields (all named, see checkpoint.h for the container):
//   kind, task, task_version, robot, obs_dim, act_dim, obs_groups.{names,starts,sizes}
//   config.names / config.values      every TrainerConfig field as text (Visit order)
//   policy.input_groups, policy.{pi,vf}.{layer_sizes,activations,params}, policy.logstd
//   normalizer.<group>.{sum,sumsq,count}
//   optimizer.{kind,m,v,t}             PPO's Adam over all parameters, or TRPO's value Adam
//   rng.update                         xoshiro state s0..s3, spare normal bits, has_spare
//   worker.<w>.{rng,started,episode_seed,actions,episode,obs}
//   counters.{iteration,env_steps,wall_s}

#include <cmath>

#include "common/error.h"
#include "rl/checkpoint.h"
#include "rl/checkpoint_fields.h"
#include "rl/trainer.h"
#include "rl/widen_inputs.h"

namespace sb::rl {

namespace {

std::vector<int64_t> ToI64(const std::vector<int>& v) { return {v.begin(), v.end()}; }

std::vector<std::string> ActivationNames(const Mlp& m) {
  std::vector<std::string> out;
  for (Activation a : m.activations()) out.push_back(ActivationName(a));
  return out;
}

std::string WorkerKey(int w, const char* field) {
  return "worker." + std::to_string(w) + "." + field;
}

void PutWorkerState(int i, const RolloutWorker::State& s, CheckpointWriter* out) {
  PutRngState(WorkerKey(i, "rng"), s.rng, out);
  out->PutInt(WorkerKey(i, "started"), s.started ? 1 : 0);
  out->PutU64s(WorkerKey(i, "episode_seed"), {s.episode_seed});
  out->PutDoubles(WorkerKey(i, "actions"), s.actions);
  out->PutDoubles(
      WorkerKey(i, "episode"),
      std::vector<double>{s.episode.episode_return, static_cast<double>(s.episode.length),
                          static_cast<double>(s.episode.successes)});
  out->PutDoubles(WorkerKey(i, "obs"), s.obs);
}

RolloutWorker::State GetWorkerState(const CheckpointReader& in, int i, int obs_dim) {
  RolloutWorker::State s;
  s.rng = GetRngState(in, WorkerKey(i, "rng"));
  s.started = in.GetInt(WorkerKey(i, "started")) != 0;
  s.episode_seed = in.GetU64s(WorkerKey(i, "episode_seed"), 1)[0];
  const Eigen::VectorXd actions = in.GetDoubles(WorkerKey(i, "actions"));
  s.actions.assign(actions.data(), actions.data() + actions.size());
  const Eigen::VectorXd episode = in.GetDoubles(WorkerKey(i, "episode"), 3);
  s.episode = {episode[0], static_cast<int>(episode[1]), static_cast<int>(episode[2])};
  s.obs = in.GetDoubles(WorkerKey(i, "obs"), s.started ? obs_dim : 0);
  return s;
}

}  // namespace

std::vector<RolloutWorker::State> Trainer::AllWorkerStates() const {
  std::vector<RolloutWorker::State> states;
  if (comm().size() == 1) {
    for (const auto& w : workers_) states.push_back(w->GetState());
    return states;
  }
  CheckpointWriter mine;
  for (const auto& w : workers_) PutWorkerState(w->index(), w->GetState(), &mine);
  const std::vector<std::string> all = comm().AllGather(mine.Serialize());
  const int local = static_cast<int>(workers_.size());
  for (int r = 0; r < static_cast<int>(all.size()); ++r) {
    const CheckpointReader in("rank " + std::to_string(r) + "'s workers", all[r]);
    for (int i = r * local; i < (r + 1) * local; ++i)
      states.push_back(GetWorkerState(in, i, spec_.obs_dim));
  }
  return states;
}

void Trainer::SaveCheckpoint(const std::string& path) const {
  // collective first: every rank takes part, whatever the checks below find
  const std::vector<RolloutWorker::State> worker_states = AllWorkerStates();
  if (comm().rank() != 0) return;
  RequireFiniteForCheckpoint(path, "policy.pi.params", ac_.pi().params(), iteration_);
  RequireFiniteForCheckpoint(path, "policy.logstd", ac_.logstd(), iteration_);
  RequireFiniteForCheckpoint(path, "policy.vf.params", ac_.vf().params(), iteration_);
  CheckpointWriter out;
  out.PutString("kind", "rl-trainer");
  PutEnvLayout(spec_, &out);
  out.PutString("robot", spec_.robot);

  PutTextPairs("config", ConfigToStrings(config_), &out);

  out.PutStrings("policy.input_groups", ac_.input_groups());
  out.PutInts("policy.pi.layer_sizes", ToI64(ac_.pi().layer_sizes()));
  out.PutStrings("policy.pi.activations", ActivationNames(ac_.pi()));
  out.PutDoubles("policy.pi.params", ac_.pi().params());
  out.PutDoubles("policy.logstd", ac_.logstd());
  out.PutInts("policy.vf.layer_sizes", ToI64(ac_.vf().layer_sizes()));
  out.PutStrings("policy.vf.activations", ActivationNames(ac_.vf()));
  out.PutDoubles("policy.vf.params", ac_.vf().params());

  PutObsNormalizer("normalizer.", ac_.normalizer(), &out);

  out.PutString("optimizer.kind", config_.algorithm == "ppo" ? "adam-all" : "adam-vf");
  out.PutDoubles("optimizer.m", adam_.m());
  out.PutDoubles("optimizer.v", adam_.v());
  out.PutInt("optimizer.t", adam_.t());
  PutRngState("rng.update", update_rng_.GetState(), &out);

  for (size_t i = 0; i < worker_states.size(); ++i)
    PutWorkerState(static_cast<int>(i), worker_states[i], &out);
  out.PutInt("counters.iteration", iteration_);
  out.PutInt("counters.env_steps", env_steps_);
  out.PutDouble("counters.wall_s", wall_s_);
  out.WriteAtomic(path);
}

TrainerConfig Trainer::ReadCheckpointConfig(const std::string& path) {
  const CheckpointReader in = CheckpointReader::Open(path);
  in.ExpectString("kind", "rl-trainer");
  TrainerConfig config;
  for (const auto& [name, value] : GetTextPairs(in, "config"))
    SetConfigField(path + ": config", name, value, &config);
  return config;
}

namespace {

// The checkpoint must have been written for this task, version and observation layout.
void ExpectSpec(const CheckpointReader& in, const env::EnvSpec& spec, bool any_version = false) {
  in.ExpectString("kind", "rl-trainer");
  ExpectEnvLayout(in, spec, any_version);
}

}  // namespace

ActorCritic Trainer::LoadPolicy(const std::string& path, const env::EnvSpec& spec,
                                bool any_task_version) {
  const CheckpointReader in = CheckpointReader::Open(path);
  ExpectSpec(in, spec, any_task_version);
  const TrainerConfig stored = ReadCheckpointConfig(path);
  Rng unused(0);
  ActorCritic ac = [&] {
    try {
      return ActorCritic(spec, in.GetStrings("policy.input_groups"), stored.network, &unused);
    } catch (const InputError& e) {  // e.g. a base controller the task no longer offers
      throw InputError(path + ": config " + e.what());
    }
  }();
  in.ExpectInts("policy.pi.layer_sizes", ToI64(ac.pi().layer_sizes()));
  in.ExpectStrings("policy.pi.activations", ActivationNames(ac.pi()));
  in.ExpectInts("policy.vf.layer_sizes", ToI64(ac.vf().layer_sizes()));
  in.ExpectStrings("policy.vf.activations", ActivationNames(ac.vf()));
  ac.mutable_pi().SetParams(in.GetFiniteDoubles("policy.pi.params", ac.pi().num_params()));
  ac.mutable_logstd() = in.GetFiniteDoubles("policy.logstd", ac.act_dim());
  ac.mutable_vf().SetParams(in.GetFiniteDoubles("policy.vf.params", ac.vf().num_params()));
  GetObsNormalizer(in, "normalizer.", &ac.mutable_normalizer());
  return ac;
}

namespace {

// The layout a checkpoint of another task was written for, so that its policy can be read;
// only the same robot and action size can warm-start this run.
env::EnvSpec DonorSpec(const CheckpointReader& in, const env::EnvSpec& run) {
  in.ExpectString("robot", run.robot);
  in.ExpectInts("act_dim", {run.act_dim});
  env::EnvSpec donor = run;
  donor.task = in.GetString("task");
  donor.version = static_cast<int>(in.GetInt("task_version"));
  donor.obs_dim = static_cast<int>(in.GetInt("obs_dim"));
  const std::vector<std::string> names = in.GetStrings("obs_groups.names");
  const std::vector<int64_t> starts = in.GetInts("obs_groups.starts", names.size());
  const std::vector<int64_t> sizes = in.GetInts("obs_groups.sizes", names.size());
  donor.obs_groups.clear();
  for (size_t k = 0; k < names.size(); ++k) {
    if (starts[k] < 0 || sizes[k] < 0 || starts[k] + sizes[k] > donor.obs_dim)
      in.Fail("obs_groups.starts",
              "group '" + names[k] + "' lies outside obs_dim " + std::to_string(donor.obs_dim));
    donor.obs_groups.push_back({names[k], static_cast<int>(starts[k]), static_cast<int>(sizes[k])});
  }
  donor.primitives.clear();
  return donor;
}

}  // namespace

void Trainer::InitPolicyFrom(const std::string& path, std::optional<double> logstd) {
  SB_CHECK(iteration_ == 0, "a warm start must come before the first iteration");
  const auto fail = [&](const std::string& field, const std::string& what) {
    throw InputError(path + ": field '" + field + "': " + what +
                     " (--init-from needs the network settings of this run)");
  };
  // why: a warm start is only an initialisation, so a policy trained under an earlier version
  // of the task (before a physics change) may start the run, and so may another task's policy
  // of the same robot (walker-forward's for walker-jump) if this run reads all its inputs
  const CheckpointReader in = CheckpointReader::Open(path);
  in.ExpectString("kind", "rl-trainer");
  const bool same_task = in.GetString("task") == spec_.task;
  ActorCritic loaded = LoadPolicy(path, same_task ? spec_ : DonorSpec(in, spec_),
                                  /*any_task_version=*/true);
  // another task's layout, or fewer input groups: onto this run's input layout
  if (!same_task || loaded.input_groups() != ac_.input_groups())
    loaded = WidenInputs(loaded, ac_, fail);
  if (loaded.base_controller() != ac_.base_controller())
    fail("config network.base_controller",
         "'" + loaded.base_controller() + "', not this run's '" + ac_.base_controller() + "'");
  if (loaded.pi().layer_sizes() != ac_.pi().layer_sizes())
    fail("policy.pi.layer_sizes", "not this run's policy network");
  if (loaded.vf().layer_sizes() != ac_.vf().layer_sizes())
    fail("policy.vf.layer_sizes", "not this run's value network");
  if (ActivationNames(loaded.pi()) != ActivationNames(ac_.pi()) ||
      ActivationNames(loaded.vf()) != ActivationNames(ac_.vf()))
    fail("policy.pi.activations", "not this run's activations");
  if (logstd) {
    SB_CHECK(std::isfinite(*logstd), "warm start: log sigma " << *logstd);
    loaded.mutable_logstd().setConstant(*logstd);
  }
  ac_ = std::move(loaded);
}

void Trainer::LoadCheckpoint(const std::string& path) {
  const CheckpointReader in = CheckpointReader::Open(path);
  // what the checkpoint is for: it must match this trainer exactly
  ExpectSpec(in, spec_);
  const TrainerConfig stored = ReadCheckpointConfig(path);
  if (stored.algorithm != config_.algorithm)
    in.Fail("config.algorithm",
            "value '" + stored.algorithm + "': expected '" + config_.algorithm + "'");
  if (stored.num_workers != config_.num_workers)
    in.Fail("config.num_workers", "value '" + std::to_string(stored.num_workers) + "': expected '" +
                                      std::to_string(config_.num_workers) + "'");
  in.ExpectStrings("policy.input_groups", ac_.input_groups());
  in.ExpectInts("policy.pi.layer_sizes", ToI64(ac_.pi().layer_sizes()));
  in.ExpectStrings("policy.pi.activations", ActivationNames(ac_.pi()));
  in.ExpectInts("policy.vf.layer_sizes", ToI64(ac_.vf().layer_sizes()));
  in.ExpectStrings("policy.vf.activations", ActivationNames(ac_.vf()));
  in.ExpectString("optimizer.kind", config_.algorithm == "ppo" ? "adam-all" : "adam-vf");

  // read everything before changing anything, so a bad field leaves the trainer intact
  const Eigen::VectorXd pi = in.GetFiniteDoubles("policy.pi.params", ac_.pi().num_params());
  const Eigen::VectorXd logstd = in.GetFiniteDoubles("policy.logstd", ac_.act_dim());
  const Eigen::VectorXd vf = in.GetFiniteDoubles("policy.vf.params", ac_.vf().num_params());
  ObsNormalizer norm = ac_.normalizer();  // a copy: applied only once everything is read
  GetObsNormalizer(in, "normalizer.", &norm);
  const Eigen::VectorXd m = in.GetDoubles("optimizer.m", adam_.num_params());
  const Eigen::VectorXd v = in.GetDoubles("optimizer.v", adam_.num_params());
  const int64_t t = in.GetInt("optimizer.t");
  const Rng::State update_rng = GetRngState(in, "rng.update");
  std::vector<RolloutWorker::State> worker_states;
  for (const auto& w : workers_)
    worker_states.push_back(GetWorkerState(in, w->index(), spec_.obs_dim));
  const int64_t iteration = in.GetInt("counters.iteration");
  const int64_t env_steps = in.GetInt("counters.env_steps");
  const double wall_s = in.GetDouble("counters.wall_s");

  // replay the workers' episodes first: the only step that can still fail (over ranks, all of
  // them learn whether any failed, so none trains on alone)
  std::string replay_problem;
  try {
    for (size_t k = 0; k < workers_.size(); ++k) workers_[k]->Restore(worker_states[k], path);
  } catch (const InputError& e) {
    if (comm().size() == 1) throw;
    replay_problem = e.what();
  }
  if (comm().size() > 1) RequireAllRanksOk(comm(), replay_problem);
  ac_.mutable_pi().SetParams(pi);
  ac_.mutable_logstd() = logstd;
  ac_.mutable_vf().SetParams(vf);
  ac_.mutable_normalizer().mutable_stats() = norm.stats();
  adam_.SetState(m, v, t);
  update_rng_.SetState(update_rng);
  iteration_ = static_cast<int>(iteration);
  env_steps_ = env_steps;
  wall_s_ = wall_s;
}

}  // namespace sb::rl
